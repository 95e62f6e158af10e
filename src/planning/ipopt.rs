//! IPOPT (Wächter and Biegler 2006, "On the implementation of an interior-point filter
//! line-search algorithm for large-scale nonlinear programming") through its C interface,
//! `IpStdCInterface.h` of Debian's coinor-libipopt-dev (3.11, with MUMPS). Ten functions are
//! all the planner needs, so they are declared here rather than taken from the thinly kept
//! `ipopt` crate, whose build script downloads IPOPT when it finds none. In 3.11 `Bool` is
//! an `int`.
//!
//! Debian's IPOPT solves with sequential MUMPS, whose Fortran state is global: two solves at
//! once in one process abort it, so [`solve`] takes one at a time.
//!
//! Every callback catches panics and reports a non-finite value as an evaluation error, which
//! makes IPOPT shorten its step instead of carrying on with NaN.

use std::cell::Cell;
use std::ffi::{CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::time::Instant;

type Number = f64;
type Index = c_int;
type Bool = c_int;

#[repr(C)]
struct ProblemInfo {
    _opaque: [u8; 0],
}

type EvalF = unsafe extern "C" fn(Index, *mut Number, Bool, *mut Number, *mut c_void) -> Bool;
type EvalGradF = unsafe extern "C" fn(Index, *mut Number, Bool, *mut Number, *mut c_void) -> Bool;
type EvalG =
    unsafe extern "C" fn(Index, *mut Number, Bool, Index, *mut Number, *mut c_void) -> Bool;
type EvalJacG = unsafe extern "C" fn(
    Index,
    *mut Number,
    Bool,
    Index,
    Index,
    *mut Index,
    *mut Index,
    *mut Number,
    *mut c_void,
) -> Bool;
type EvalH = unsafe extern "C" fn(
    Index,
    *mut Number,
    Bool,
    Number,
    Index,
    *mut Number,
    Bool,
    Index,
    *mut Index,
    *mut Index,
    *mut Number,
    *mut c_void,
) -> Bool;
type Intermediate = unsafe extern "C" fn(
    Index,
    Index,
    Number,
    Number,
    Number,
    Number,
    Number,
    Number,
    Number,
    Number,
    Index,
    *mut c_void,
) -> Bool;

#[link(name = "ipopt")]
unsafe extern "C" {
    fn CreateIpoptProblem(
        n: Index,
        x_l: *mut Number,
        x_u: *mut Number,
        m: Index,
        g_l: *mut Number,
        g_u: *mut Number,
        nele_jac: Index,
        nele_hess: Index,
        index_style: Index,
        eval_f: EvalF,
        eval_g: EvalG,
        eval_grad_f: EvalGradF,
        eval_jac_g: EvalJacG,
        eval_h: EvalH,
    ) -> *mut ProblemInfo;
    fn FreeIpoptProblem(problem: *mut ProblemInfo);
    fn AddIpoptStrOption(problem: *mut ProblemInfo, key: *mut c_char, value: *mut c_char) -> Bool;
    fn AddIpoptNumOption(problem: *mut ProblemInfo, key: *mut c_char, value: Number) -> Bool;
    fn AddIpoptIntOption(problem: *mut ProblemInfo, key: *mut c_char, value: Index) -> Bool;
    fn SetIntermediateCallback(problem: *mut ProblemInfo, callback: Intermediate) -> Bool;
    fn IpoptSolve(
        problem: *mut ProblemInfo,
        x: *mut Number,
        g: *mut Number,
        obj_val: *mut Number,
        mult_g: *mut Number,
        mult_x_l: *mut Number,
        mult_x_u: *mut Number,
        user_data: *mut c_void,
    ) -> c_int;
}

/// A nonlinear program min f(w) s.t. g(w) = 0, lower ≤ w ≤ upper, with a sparse constraint
/// Jacobian. Evaluations return false where a value is not finite.
pub trait Nlp {
    fn variables(&self) -> usize;
    fn constraints(&self) -> usize;
    fn bounds(&self) -> (Vec<f64>, Vec<f64>);
    fn objective(&self, w: &[f64]) -> f64;
    fn gradient(&self, w: &[f64], grad: &mut [f64]);
    fn constraint_values(&self, w: &[f64], g: &mut [f64]);
    fn jacobian_structure(&self) -> (&[i32], &[i32]);
    fn jacobian_values(&self, w: &[f64], values: &mut [f64]);
    /// The Lagrangian's Hessian sparsity (lower triangle), or None for IPOPT's
    /// limited-memory approximation.
    fn hessian_structure(&self) -> Option<(&[i32], &[i32])>;
    /// ∇²(σf f + λᵀg) in the order of [`Nlp::hessian_structure`].
    fn hessian_values(&self, w: &[f64], objective_factor: f64, lambda: &[f64], values: &mut [f64]);
}

/// IPOPT's settings for one solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// `tol` and `constr_viol_tol`.
    pub tolerance: f64,
    pub max_iterations: i32,
    /// IPOPT's `print_level` (0 silent, 5 its usual log).
    pub print_level: i32,
    /// Start near a solution: a small barrier parameter and bound push, so that the
    /// iterates are not pushed away from the start (`mu_init`, `bound_push`, `bound_frac`).
    pub warm: bool,
}

/// What IPOPT returned.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    pub w: Vec<f64>,
    pub iterations: u32,
    /// IPOPT's ApplicationReturnStatus.
    pub status: i32,
    /// Wall time of `IpoptSolve`, in s.
    pub seconds: f64,
}

impl Solution {
    /// Solve_Succeeded or Solved_To_Acceptable_Level.
    pub fn converged(&self) -> bool {
        matches!(self.status, 0 | 1)
    }
}

/// IPOPT's Invalid_Option status.
const INVALID_OPTION: i32 = -12;

/// IPOPT's name of an ApplicationReturnStatus (IpReturnCodes_inc.h).
pub fn status_name(status: i32) -> &'static str {
    match status {
        0 => "Solve_Succeeded",
        1 => "Solved_To_Acceptable_Level",
        2 => "Infeasible_Problem_Detected",
        3 => "Search_Direction_Becomes_Too_Small",
        4 => "Diverging_Iterates",
        5 => "User_Requested_Stop",
        6 => "Feasible_Point_Found",
        -1 => "Maximum_Iterations_Exceeded",
        -2 => "Restoration_Failed",
        -3 => "Error_In_Step_Computation",
        -4 => "Maximum_CpuTime_Exceeded",
        -10 => "Not_Enough_Degrees_Of_Freedom",
        -11 => "Invalid_Problem_Definition",
        -12 => "Invalid_Option",
        -13 => "Invalid_Number_Detected",
        -100 => "Unrecoverable_Exception",
        -101 => "NonIpopt_Exception_Thrown",
        -102 => "Insufficient_Memory",
        _ => "Internal_Error",
    }
}

struct Context<'a> {
    nlp: &'a dyn Nlp,
    iterations: Cell<u32>,
}

/// # Safety
/// `data` is the `Context` handed to `IpoptSolve`; `x` holds `n` numbers.
unsafe fn with<'a>(data: *mut c_void, n: Index, x: *mut Number) -> (&'a Context<'a>, &'a [f64]) {
    // SAFETY: IPOPT passes back the user data pointer, a Context that outlives the solve,
    // and an x of length n; both are only read.
    unsafe {
        (
            &*(data as *const Context),
            std::slice::from_raw_parts(x, n as usize),
        )
    }
}

/// # Safety
/// `data` is the `Context` handed to `IpoptSolve`.
unsafe fn context<'a>(data: *mut c_void) -> &'a Context<'a> {
    // SAFETY: as in `with`.
    unsafe { &*(data as *const Context) }
}

fn guarded(f: impl FnOnce() -> bool) -> Bool {
    Bool::from(catch_unwind(AssertUnwindSafe(f)).unwrap_or(false))
}

unsafe extern "C" fn eval_f(
    n: Index,
    x: *mut Number,
    _: Bool,
    out: *mut Number,
    data: *mut c_void,
) -> Bool {
    guarded(|| {
        // SAFETY: see `with`; `out` is one number.
        let (c, w) = unsafe { with(data, n, x) };
        let f = c.nlp.objective(w);
        unsafe { *out = f };
        f.is_finite()
    })
}

unsafe extern "C" fn eval_grad_f(
    n: Index,
    x: *mut Number,
    _: Bool,
    out: *mut Number,
    data: *mut c_void,
) -> Bool {
    guarded(|| {
        // SAFETY: see `with`; `out` holds n numbers.
        let (c, w) = unsafe { with(data, n, x) };
        let grad = unsafe { std::slice::from_raw_parts_mut(out, n as usize) };
        c.nlp.gradient(w, grad);
        grad.iter().all(|v| v.is_finite())
    })
}

unsafe extern "C" fn eval_g(
    n: Index,
    x: *mut Number,
    _: Bool,
    m: Index,
    out: *mut Number,
    data: *mut c_void,
) -> Bool {
    guarded(|| {
        // SAFETY: see `with`; `out` holds m numbers.
        let (c, w) = unsafe { with(data, n, x) };
        let g = unsafe { std::slice::from_raw_parts_mut(out, m as usize) };
        c.nlp.constraint_values(w, g);
        g.iter().all(|v| v.is_finite())
    })
}

unsafe extern "C" fn eval_jac_g(
    n: Index,
    x: *mut Number,
    _: Bool,
    _: Index,
    nele: Index,
    rows: *mut Index,
    columns: *mut Index,
    values: *mut Number,
    data: *mut c_void,
) -> Bool {
    guarded(|| {
        // SAFETY: `data` is the Context; the arrays hold nele entries; x is null when IPOPT
        // asks for the structure.
        let c = unsafe { context(data) };
        let nele = nele as usize;
        if values.is_null() {
            let (r, k) = c.nlp.jacobian_structure();
            unsafe {
                std::slice::from_raw_parts_mut(rows, nele).copy_from_slice(r);
                std::slice::from_raw_parts_mut(columns, nele).copy_from_slice(k);
            }
            return true;
        }
        let (_, w) = unsafe { with(data, n, x) };
        let v = unsafe { std::slice::from_raw_parts_mut(values, nele) };
        c.nlp.jacobian_values(w, v);
        v.iter().all(|v| v.is_finite())
    })
}

unsafe extern "C" fn eval_h(
    n: Index,
    x: *mut Number,
    _: Bool,
    objective_factor: Number,
    m: Index,
    lambda: *mut Number,
    _: Bool,
    nele: Index,
    rows: *mut Index,
    columns: *mut Index,
    values: *mut Number,
    data: *mut c_void,
) -> Bool {
    guarded(|| {
        // SAFETY: `data` is the Context; the arrays hold nele entries, lambda m; x and lambda
        // are null when IPOPT asks for the structure.
        let c = unsafe { context(data) };
        let Some((r, k)) = c.nlp.hessian_structure() else {
            return false;
        };
        let nele = nele as usize;
        if values.is_null() {
            unsafe {
                std::slice::from_raw_parts_mut(rows, nele).copy_from_slice(r);
                std::slice::from_raw_parts_mut(columns, nele).copy_from_slice(k);
            }
            return true;
        }
        let (_, w) = unsafe { with(data, n, x) };
        let lambda = unsafe { std::slice::from_raw_parts(lambda, m as usize) };
        let v = unsafe { std::slice::from_raw_parts_mut(values, nele) };
        c.nlp.hessian_values(w, objective_factor, lambda, v);
        v.iter().all(|v| v.is_finite())
    })
}

unsafe extern "C" fn intermediate(
    _: Index,
    iteration: Index,
    _: Number,
    _: Number,
    _: Number,
    _: Number,
    _: Number,
    _: Number,
    _: Number,
    _: Number,
    _: Index,
    data: *mut c_void,
) -> Bool {
    guarded(|| {
        // SAFETY: `data` is the Context.
        let c = unsafe { context(data) };
        c.iterations.set(iteration.max(0) as u32);
        true
    })
}

/// Held while IPOPT runs: MUMPS is not reentrant.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// Solves `nlp` from `start` (within its bounds).
pub fn solve(nlp: &dyn Nlp, start: &[f64], options: Options) -> Solution {
    let _only = ONE_AT_A_TIME
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    let (n, m) = (nlp.variables(), nlp.constraints());
    let (mut lower, mut upper) = nlp.bounds();
    let (rows, columns) = nlp.jacobian_structure();
    // IPOPT reads and writes these lengths through raw pointers.
    assert!(
        start.len() == n && lower.len() == n && upper.len() == n && rows.len() == columns.len(),
        "the NLP's start, bounds and Jacobian structure must match its dimensions"
    );
    assert!(
        nlp.hessian_structure()
            .is_none_or(|(r, c)| r.len() == c.len()),
        "the Hessian's structure must have as many rows as columns"
    );
    let (mut g_lower, mut g_upper) = (vec![0.0; m], vec![0.0; m]);
    let nele = nlp.jacobian_structure().0.len();
    let hessian = nlp.hessian_structure().map_or(0, |(r, _)| r.len());
    let mut w = start.to_vec();
    let mut g = vec![0.0; m];
    let mut objective = f64::NAN;
    let context = Context {
        nlp,
        iterations: Cell::new(0),
    };
    let started = Instant::now();
    // SAFETY: the arrays outlive the problem, which is freed before they are; IPOPT copies
    // the bounds at creation; the callbacks get the Context through the user data pointer.
    let status = unsafe {
        let problem = CreateIpoptProblem(
            n as Index,
            lower.as_mut_ptr(),
            upper.as_mut_ptr(),
            m as Index,
            g_lower.as_mut_ptr(),
            g_upper.as_mut_ptr(),
            nele as Index,
            hessian as Index,
            0,
            eval_f,
            eval_g,
            eval_grad_f,
            eval_jac_g,
            eval_h,
        );
        assert!(
            !problem.is_null(),
            "IPOPT rejected the problem's dimensions"
        );
        let text = |s: &str| CString::new(s).expect("option names have no NUL");
        let approximation = if hessian > 0 {
            "exact"
        } else {
            "limited-memory"
        };
        // Every option is the planner's: no ipopt.opt from the working directory.
        let mut accepted = true;
        for (key, value) in [
            ("hessian_approximation", approximation),
            ("linear_solver", "mumps"),
            ("sb", "yes"),
            ("option_file_name", ""),
        ] {
            let (key, value) = (text(key), text(value));
            accepted &=
                AddIpoptStrOption(problem, key.as_ptr().cast_mut(), value.as_ptr().cast_mut()) != 0;
        }
        // No relaxed bounds: Ft ≥ 0 exactly, or the complementarity penalty could go negative.
        let mut numbers = vec![
            ("tol", options.tolerance),
            ("constr_viol_tol", options.tolerance),
            ("bound_relax_factor", 0.0),
        ];
        if options.warm {
            numbers.extend([
                ("mu_init", 1e-6),
                ("bound_push", 1e-8),
                ("bound_frac", 1e-8),
            ]);
        }
        for (key, value) in numbers {
            let key = text(key);
            accepted &= AddIpoptNumOption(problem, key.as_ptr().cast_mut(), value) != 0;
        }
        for (key, value) in [
            ("max_iter", options.max_iterations),
            ("print_level", options.print_level),
        ] {
            let key = text(key);
            accepted &= AddIpoptIntOption(problem, key.as_ptr().cast_mut(), value) != 0;
        }
        if !accepted {
            FreeIpoptProblem(problem);
            return Solution {
                w,
                iterations: 0,
                status: INVALID_OPTION,
                seconds: 0.0,
            };
        }
        SetIntermediateCallback(problem, intermediate);
        let status = IpoptSolve(
            problem,
            w.as_mut_ptr(),
            g.as_mut_ptr(),
            &mut objective,
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            (&context as *const Context).cast_mut().cast(),
        );
        FreeIpoptProblem(problem);
        status
    };
    Solution {
        w,
        iterations: context.iterations.get(),
        status,
        seconds: started.elapsed().as_secs_f64(),
    }
}
