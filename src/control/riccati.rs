//! The continuous algebraic Riccati equation (CARE) of the LQR design, and the Lyapunov
//! equation that refines it.
//!
//! [`solve_care`] returns the stabilising solution P = Pᵀ ⪰ 0 of
//!
//! ```text
//! AᵀP + PA − PGP + Q = 0,   G = BR⁻¹Bᵀ,   A − GP Hurwitz,
//! ```
//!
//! for Q = Qᵀ ⪰ 0 and R = Rᵀ ≻ 0 with (A, B) stabilisable and (Q, A) detectable, and the LQR
//! gain K = R⁻¹BᵀP. It is written for the forearm's design (n = 8, m = 2, eigenvalues of A
//! from −800 to +30, entries up to 2·10⁵, r down to 10⁻⁴), the larger muscle sets' (n = 20
//! for six muscles, 38 for twelve) and dense systems of up to a few hundred states in
//! general: every step costs O(n³).
//!
//! # Method
//!
//! 1. **Checks**: dimensions, finite entries, Q and R symmetric (their symmetric parts are
//!    used), R ≻ 0 (Cholesky R = LLᵀ, so G = B̂B̂ᵀ with B̂ = BL⁻ᵀ), Q ⪰ 0.
//! 2. **Symplectic balancing** (Benner 2001): the change of state x = Dx̃, D diagonal of
//!    powers of two (so exact), gives Ã = D⁻¹AD, B̃ = D⁻¹B, Q̃ = DQD and P̃ = DPD. D balances
//!    each row of the Hamiltonian H̃ = [Ã −G̃; −Q̃ −Ãᵀ] against its column by a
//!    Parlett–Reinsch iteration (state i scales row i of [Ã −G̃] by 1/dᵢ and column i of
//!    [Ã; −Q̃] by dᵢ, which keeps H̃ Hamiltonian), then a common factor makes ‖G̃‖ = ‖Q̃‖.
//! 3. **Hypotheses** (Hautus's PBH tests, on the balanced system): every eigenvalue λ of Ã
//!    with Re λ ≥ −τ‖Ã‖ must be controllable, σ_min[(Ã − λI)/‖Ã‖, B̂/‖B̂‖] > τ, and seen by
//!    Q, σ_min[(Ã − λI)/‖Ã‖; Ĉ/‖Ĉ‖] > τ with ĈᵀĈ = Q̃; τ = [`TOL`]. Else
//!    [`RiccatiError::NotStabilisable`] or [`RiccatiError::NotDetectable`]. Detectability
//!    is required, not only the absence of unobserved modes on the imaginary axis: with an
//!    unobserved unstable mode a stabilising solution still exists (scipy and Matlab return
//!    it), but the cost does not see that mode and P is not the unique solution ⪰ 0 — for an
//!    LQR design that is a modelling error.
//! 4. **Matrix sign function** of H̃ by Newton's iteration Z ← (cZ + (cZ)⁻¹)/2 with
//!    determinant scaling c = |det Z|^(−1/2n) until the iterate is accurate to rounding
//!    level (in the quadratic phase its error is about the square of the last change;
//!    Roberts 1980; Byers 1987; Kenney & Laub 1991, 1995), each iterate made exactly
//!    Hamiltonian again. The stable invariant subspace of H̃ is the range of [I; P̃] and of
//!    I − sign(H̃); with an orthonormal basis [U₁; U₂] of the latter (QR with column
//!    pivoting), P̃ = U₂U₁⁻¹ as in Laub's method (Byers's least-squares formula for P̃ from
//!    the blocks of sign(H̃) loses digits when P̃ is large or anisotropic, and then Newton
//!    can end on a non-stabilising solution). A singular U₁ means no stabilising solution.
//! 5. **Newton refinement** (Kleinman 1968; Kenney, Laub & Wette 1990): Newton's method on
//!    Res(P̃) = ÃᵀP̃ + P̃Ã − P̃G̃P̃ + Q̃ in defect-correction form,
//!    (Ã − G̃P̃)ᵀΔ + Δ(Ã − G̃P̃) = −Res(P̃), P̃ ← P̃ + Δ, until the residual stops falling.
//!    Res is a small difference of large terms, so it is summed in about twice the working
//!    precision (Dot2 of Ogita, Rump & Oishi 2005), with P̃G̃P̃ = WᵀW, W = B̂ᵀP̃: the refinement
//!    then converges to P̃ correct to the data's rounding, not to the residual's. Each
//!    Lyapunov equation is solved by Bartels & Stewart's method (1972) on the real Schur
//!    form of the closed loop, with one step of iterative refinement ([`lyapunov`]).
//! 6. **Result**: P = D⁻¹P̃D⁻¹, K = R⁻¹BᵀP, the residual and the closed-loop abscissa, which
//!    must be negative beyond rounding, below −nε‖Ã − B̃KD‖ (else
//!    [`RiccatiError::NoStabilisingSolution`]).
//!
//! Why not an ordered Schur method (Laub 1979; scipy's `solve_continuous_are` is its QZ
//! variant)? nalgebra cannot reorder a Schur form, and the refinement makes the first
//! method's accuracy matter little. Why nalgebra and not faer for the Schur forms? At these
//! sizes (n ≤ 40, the Hamiltonian 2n ≤ 80) the decompositions take microseconds to a few
//! hundred; faer's blocked, vectorised kernels pay off for matrices of hundreds of rows,
//! and the FMU libraries would carry a second linear-algebra crate for it.
//!
//! # Accuracy
//!
//! [`CareSolution::residual`] is ‖Res(P)‖_F / (‖Q‖_F + 2‖AᵀP‖_F + ‖PGP‖_F) in the original
//! coordinates (summed as in step 5), a backward error: ≤ 2e-15 on the test cases. The
//! forward error of P is up to the CARE's condition number times the data's rounding; it
//! grows as the closed loop nears the imaginary axis or a mode nears uncontrollability or
//! unobservability. On the test cases (`tests/data/care_cases.json`) P agrees with scipy's
//! to scipy's own accuracy (≤ 6e-12), and on badly scaled cases with rank-1 Q where scipy
//! is wrong from the 8th digit on (kind `hard`), with an exactly refined reference to 1e-14.
//! Far beyond the design range (D spanning 10⁷, r = 10⁻⁸) the closed loop's poles span so
//! many decades that the Lyapunov solves lose digits and P may be good to 1e-8 only.
//!
//! # References
//!
//! - R. H. Bartels, G. W. Stewart, "Solution of the matrix equation AX + XB = C", Commun.
//!   ACM 15(9), 820–826, 1972.
//! - P. Benner, "Symplectic balancing of Hamiltonian matrices", SIAM J. Sci. Comput. 22(5),
//!   1885–1904, 2001.
//! - R. Byers, "Solving the algebraic Riccati equation with the matrix sign function",
//!   Linear Algebra Appl. 85, 267–279, 1987.
//! - M. L. J. Hautus, "Controllability and observability conditions of linear autonomous
//!   systems", Proc. KNAW A 72, 443–448, 1969.
//! - C. S. Kenney, A. J. Laub, "Rational iterative methods for the matrix sign function",
//!   SIAM J. Matrix Anal. Appl. 12(2), 273–291, 1991; "The matrix sign function", IEEE
//!   Trans. Autom. Control 40(8), 1330–1348, 1995.
//! - C. S. Kenney, A. J. Laub, M. Wette, "Error bounds for Newton refinement of solutions
//!   to algebraic Riccati equations", Math. Control Signals Systems 3, 211–224, 1990.
//! - D. L. Kleinman, "On an iterative technique for Riccati equation computations", IEEE
//!   Trans. Autom. Control 13(1), 114–115, 1968.
//! - A. J. Laub, "A Schur method for solving algebraic Riccati equations", IEEE Trans.
//!   Autom. Control 24(6), 913–921, 1979.
//! - T. Ogita, S. M. Rump, S. Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput.
//!   26(6), 1955–1988, 2005.
//! - J. D. Roberts, "Linear model reduction and solution of the algebraic Riccati equation
//!   by use of the sign function", Int. J. Control 32(4), 677–687, 1980.

mod lyapunov;

use lyapunov::{SchurLyapunov, real_schur};
use nalgebra::linalg::balancing::balance_parlett_reinsch;
use nalgebra::{ColPivQR, Complex, DMatrix, SVD, SymmetricEigen};
use thiserror::Error;

/// Relative size below which a quantity counts as zero: the asymmetry of Q and R, a negative
/// eigenvalue of Q, and the distance of a mode of A to the imaginary axis, to
/// uncontrollability or to unobservability.
pub const TOL: f64 = 1e-10;
/// Largest relative residual that the Newton refinement must reach (balanced coordinates).
const RESIDUAL_TOL: f64 = 1e-8;
/// Relative change of the sign iterates that ends the iteration.
const SIGN_TOL: f64 = 1e-12;
const SIGN_MAX_ITER: usize = 100;
const NEWTON_MAX_ITER: usize = 50;
const BALANCE_MAX_SWEEPS: usize = 100;
/// QR (Schur, SVD, symmetric eigen) sweeps allowed per matrix dimension.
const QR_SWEEPS_PER_DIM: usize = 100;

/// The stabilising solution of the CARE and what follows from it.
#[derive(Debug, Clone, PartialEq)]
pub struct CareSolution {
    /// P = Pᵀ ⪰ 0 with A − BK Hurwitz.
    pub p: DMatrix<f64>,
    /// The LQR gain K = R⁻¹BᵀP (u = −Kx).
    pub gain: DMatrix<f64>,
    /// ‖AᵀP + PA − PGP + Q‖_F / (‖Q‖_F + 2‖AᵀP‖_F + ‖PGP‖_F).
    pub residual: f64,
    /// Largest real part of the eigenvalues of A − BK (negative).
    pub closed_loop_abscissa: f64,
}

/// Why [`solve_care`] or [`solve_lyapunov`] returned no solution.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RiccatiError {
    /// Matrix sizes that do not fit together, or an empty system.
    #[error("dimensions: {0}")]
    Dimensions(String),
    /// An input with a NaN or infinite entry.
    #[error("{matrix} has a non-finite entry (NaN or infinity)")]
    NonFinite { matrix: &'static str },
    /// Q or R is not symmetric: ‖M − Mᵀ‖_F/‖M‖_F above [`TOL`].
    #[error("{matrix} is not symmetric (relative asymmetry {asymmetry:.1e})")]
    NotSymmetric {
        matrix: &'static str,
        asymmetry: f64,
    },
    /// R is not positive definite.
    #[error("R is not positive definite (its Cholesky factorisation fails)")]
    RNotPositiveDefinite,
    /// Q has a negative eigenvalue beyond rounding (ratio to its largest, after balancing).
    #[error("Q is not positive semidefinite (eigenvalue ratio λmin/λmax = {ratio:.1e})")]
    QNotPositiveSemidefinite { ratio: f64 },
    /// An eigenvalue re + i·im of A that is not stable is uncontrollable.
    #[error(
        "(A, B) is not stabilisable: the eigenvalue {re:.6e} {im:+.6e}i of A is not stable \
         and uncontrollable (relative PBH distance {distance:.1e})"
    )]
    NotStabilisable { re: f64, im: f64, distance: f64 },
    /// An eigenvalue re + i·im of A that is not stable is not seen by Q.
    #[error(
        "(Q, A) is not detectable: the eigenvalue {re:.6e} {im:+.6e}i of A is not stable \
         and Q does not see it (relative PBH distance {distance:.1e}); weight that mode in Q"
    )]
    NotDetectable { re: f64, im: f64, distance: f64 },
    /// The Hamiltonian has eigenvalues on or near the imaginary axis, or its stable subspace
    /// is not the graph of a matrix.
    #[error("no stabilising solution: {0}")]
    NoStabilisingSolution(String),
    /// An iteration did not reach rounding level; `last` is its last `quantity`.
    #[error("{method} did not converge in {iterations} iterations (last {quantity} {last:.1e})")]
    NoConvergence {
        method: &'static str,
        iterations: usize,
        quantity: &'static str,
        last: f64,
    },
    /// A matrix decomposition (QR algorithm) did not converge.
    #[error("the {0} did not converge")]
    Decomposition(&'static str),
    /// AᵀX + XA + Q = 0 has no unique solution: λᵢ + λⱼ ≈ 0 for eigenvalues of A.
    #[error(
        "the Lyapunov equation is singular: min |λi + λj| over eigenvalues of A is \
         {separation:.1e} relative to ‖A‖"
    )]
    SingularLyapunov { separation: f64 },
}

/// The stabilising solution of AᵀP + PA − PBR⁻¹BᵀP + Q = 0 (see the module docs for the
/// method, the checks and the errors).
pub fn solve_care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<CareSolution, RiccatiError> {
    let (n, m) = b.shape();
    check_dimensions(a, b, q, r)?;
    for (name, x) in [("A", a), ("B", b), ("Q", q), ("R", r)] {
        check_finite(name, x)?;
    }
    let q = symmetric_part("Q", q)?;
    let r = symmetric_part("R", r)?;
    let chol = r.cholesky().ok_or(RiccatiError::RNotPositiveDefinite)?;
    let b_hat = chol
        .l()
        .solve_lower_triangular(&b.transpose())
        .ok_or(RiccatiError::RNotPositiveDefinite)?
        .transpose();
    let g = &b_hat * b_hat.transpose();

    let d = symplectic_balance(a, &g, &q);
    let ab = DMatrix::from_fn(n, n, |i, j| a[(i, j)] * d[j] / d[i]);
    let b_hat_b = DMatrix::from_fn(n, m, |i, j| b_hat[(i, j)] / d[i]);
    let gb = &b_hat_b * b_hat_b.transpose();
    let qb = DMatrix::from_fn(n, n, |i, j| q[(i, j)] * d[i] * d[j]);
    check_modes(&ab, &b_hat_b, &psd_factor(&qb)?)?;

    let sign = matrix_sign(&hamiltonian(&ab, &gb, &qb))?;
    let pb = newton_refine(&ab, &b_hat_b, &qb, stable_graph(&sign)?)?;
    // The closed loop D⁻¹(A − BK)D = Ã − B̂B̂ᵀP̃ must be stable beyond its eigenvalues'
    // rounding errors (~nε‖Ã − B̂B̂ᵀP̃‖; near cheap control the fast poles make that norm
    // huge, so no coarser tolerance).
    let closed = &ab - &b_hat_b * b_hat_b.tr_mul(&pb);
    let closed_loop_abscissa = eigenvalues(&closed, "eigenvalue decomposition of A − BK")?
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max);
    if closed_loop_abscissa >= -(n as f64) * f64::EPSILON * closed.norm() {
        return Err(RiccatiError::NoStabilisingSolution(format!(
            "A − BK has an eigenvalue with real part {closed_loop_abscissa:.3e}"
        )));
    }

    let p = DMatrix::from_fn(n, n, |i, j| pb[(i, j)] / (d[i] * d[j]));
    let gain = chol.solve(&b.tr_mul(&p));
    let (_, residual) = riccati_residual(a, &b_hat, &q, &p);
    Ok(CareSolution {
        p,
        gain,
        residual,
        closed_loop_abscissa,
    })
}

/// The solution X of the Lyapunov equation AᵀX + XA + Q = 0 (symmetric when Q is), unique
/// when no two eigenvalues of A add up to zero. After a Parlett–Reinsch balancing of A, it
/// solves it by Bartels & Stewart's method on the real Schur form of A, with one step of
/// iterative refinement: O(n³).
pub fn solve_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let n = a.nrows();
    if n == 0 || a.ncols() != n {
        return Err(RiccatiError::Dimensions(format!(
            "A must be square and not empty, got {}×{}",
            n,
            a.ncols()
        )));
    }
    if q.shape() != (n, n) {
        return Err(RiccatiError::Dimensions(format!(
            "Q must be {n}×{n} like A, got {}×{}",
            q.nrows(),
            q.ncols()
        )));
    }
    check_finite("A", a)?;
    check_finite("Q", q)?;
    let mut ab = a.clone();
    let d = balance_parlett_reinsch(&mut ab);
    let norm = ab.norm();
    let lambda = eigenvalues(&ab, "eigenvalue decomposition of A")?;
    let separation = lambda
        .iter()
        .flat_map(|x| lambda.iter().map(move |y| (x + y).norm()))
        .fold(f64::INFINITY, f64::min)
        / norm;
    // A = 0 gives 0/0: singular too.
    if separation.is_nan() || separation <= TOL {
        return Err(RiccatiError::SingularLyapunov {
            separation: if separation.is_nan() { 0.0 } else { separation },
        });
    }
    let qb = DMatrix::from_fn(n, n, |i, j| q[(i, j)] * d[i] * d[j]);
    let xb = SchurLyapunov::new(&ab)?
        .solve(&qb)
        .ok_or(RiccatiError::SingularLyapunov { separation })?;
    Ok(DMatrix::from_fn(n, n, |i, j| xb[(i, j)] / (d[i] * d[j])))
}

fn check_dimensions(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<(), RiccatiError> {
    let (n, m) = b.shape();
    let error = |text: String| Err(RiccatiError::Dimensions(text));
    if a.nrows() == 0 || a.ncols() != a.nrows() {
        return error(format!(
            "A must be square and not empty, got {}×{}",
            a.nrows(),
            a.ncols()
        ));
    }
    if n != a.nrows() || m == 0 {
        return error(format!(
            "B must be {}×m with m ≥ 1 (A is {0}×{0}), got {n}×{m}",
            a.nrows()
        ));
    }
    if q.shape() != (n, n) {
        return error(format!(
            "Q must be {n}×{n} like A, got {}×{}",
            q.nrows(),
            q.ncols()
        ));
    }
    if r.shape() != (m, m) {
        return error(format!(
            "R must be {m}×{m} (B has {m} columns), got {}×{}",
            r.nrows(),
            r.ncols()
        ));
    }
    Ok(())
}

fn check_finite(matrix: &'static str, x: &DMatrix<f64>) -> Result<(), RiccatiError> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(RiccatiError::NonFinite { matrix })
    }
}

/// (M + Mᵀ)/2, if M is symmetric to [`TOL`].
fn symmetric_part(matrix: &'static str, x: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let asymmetry = (x - x.transpose()).norm();
    if asymmetry > TOL * x.norm() {
        return Err(RiccatiError::NotSymmetric {
            matrix,
            asymmetry: asymmetry / x.norm(),
        });
    }
    Ok((x + x.transpose()) * 0.5)
}

/// C with CᵀC = Q, from the eigendecomposition of Q, once Q ⪰ 0 is checked.
fn psd_factor(q: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let n = q.nrows();
    let eig = SymmetricEigen::try_new(q.clone(), f64::EPSILON, QR_SWEEPS_PER_DIM * n)
        .ok_or(RiccatiError::Decomposition("eigenvalue decomposition of Q"))?;
    let largest = eig.eigenvalues.amax();
    let smallest = eig.eigenvalues.min();
    if smallest < -TOL * largest {
        return Err(RiccatiError::QNotPositiveSemidefinite {
            ratio: smallest / largest,
        });
    }
    Ok(DMatrix::from_fn(n, n, |i, j| {
        eig.eigenvalues[i].max(0.0).sqrt() * eig.eigenvectors[(j, i)]
    }))
}

/// Powers of two d (x = diag(d)x̃) balancing each row of the Hamiltonian [A −G; −Q −Aᵀ]
/// against its column (Benner 2001); state i scales row i of [A G] by 1/dᵢ and column i of
/// [A; Q] by dᵢ (and G's column by 1/dᵢ, Q's row by dᵢ, which keeps them symmetric).
fn symplectic_balance(a: &DMatrix<f64>, g: &DMatrix<f64>, q: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let (mut a, mut g, mut q) = (a.clone(), g.clone(), q.clone());
    let mut d = vec![1.0; n];
    for _ in 0..BALANCE_MAX_SWEEPS {
        let mut changed = false;
        for i in 0..n {
            let off = |x: f64, j: usize| if j == i { 0.0 } else { x * x };
            let row: f64 = (0..n).map(|j| off(a[(i, j)], j) + g[(i, j)].powi(2)).sum();
            let col: f64 = (0..n).map(|j| off(a[(j, i)], j) + q[(j, i)].powi(2)).sum();
            if row == 0.0 || col == 0.0 {
                continue;
            }
            // The squared norms row and col scale by 1/f² and f²: balanced at f⁴ = row/col.
            let f = ((row / col).log2() / 4.0).round().exp2();
            if row / (f * f) + col * f * f >= 0.95 * (row + col) {
                continue;
            }
            d[i] *= f;
            a.row_mut(i).unscale_mut(f);
            a.column_mut(i).scale_mut(f);
            g.row_mut(i).unscale_mut(f);
            g.column_mut(i).unscale_mut(f);
            q.row_mut(i).scale_mut(f);
            q.column_mut(i).scale_mut(f);
            changed = true;
        }
        if !changed {
            break;
        }
    }
    // A common factor γ leaves Ã alone and scales G̃ by 1/γ², Q̃ by γ²: make them equal.
    let (norm_g, norm_q) = (g.norm(), q.norm());
    if norm_g > 0.0 && norm_q > 0.0 {
        let gamma = ((norm_g / norm_q).log2() / 4.0).round().exp2();
        d.iter_mut().for_each(|x| *x *= gamma);
    }
    d
}

/// Hautus's tests of the modes of A that are not stable (Re λ ≥ −TOL‖A‖): controllable
/// through B and seen through C, each block scaled to unit norm.
fn check_modes(a: &DMatrix<f64>, b: &DMatrix<f64>, c: &DMatrix<f64>) -> Result<(), RiccatiError> {
    let n = a.nrows();
    let unit = |x: &DMatrix<f64>| {
        let norm = x.norm();
        let x = if norm > 0.0 { x / norm } else { x.clone() };
        x.map(|v| Complex::new(v, 0.0))
    };
    let norm_a = a.norm();
    let (a_unit, b_unit, c_unit) = (unit(a), unit(b), unit(c));
    for lambda in eigenvalues(a, "eigenvalue decomposition of A")? {
        if lambda.re < -TOL * norm_a {
            continue;
        }
        let shift = if norm_a > 0.0 {
            lambda / norm_a
        } else {
            lambda
        };
        let mut shifted = a_unit.clone();
        for i in 0..n {
            shifted[(i, i)] -= shift;
        }
        let mut controllability = DMatrix::zeros(n, n + b.ncols());
        controllability.columns_mut(0, n).copy_from(&shifted);
        controllability.columns_mut(n, b.ncols()).copy_from(&b_unit);
        let distance = smallest_singular_value(controllability)?;
        if distance <= TOL {
            return Err(RiccatiError::NotStabilisable {
                re: lambda.re,
                im: lambda.im,
                distance,
            });
        }
        let mut observability = DMatrix::zeros(n + c.nrows(), n);
        observability.rows_mut(0, n).copy_from(&shifted);
        observability.rows_mut(n, c.nrows()).copy_from(&c_unit);
        let distance = smallest_singular_value(observability)?;
        if distance <= TOL {
            return Err(RiccatiError::NotDetectable {
                re: lambda.re,
                im: lambda.im,
                distance,
            });
        }
    }
    Ok(())
}

fn eigenvalues(x: &DMatrix<f64>, what: &'static str) -> Result<Vec<Complex<f64>>, RiccatiError> {
    real_schur(x)
        .map(|s| s.complex_eigenvalues().iter().copied().collect())
        .ok_or(RiccatiError::Decomposition(what))
}

fn smallest_singular_value(x: DMatrix<Complex<f64>>) -> Result<f64, RiccatiError> {
    let sweeps = QR_SWEEPS_PER_DIM * x.nrows().max(x.ncols());
    SVD::try_new(x, false, false, f64::EPSILON, sweeps)
        .map(|svd| svd.singular_values.min())
        .ok_or(RiccatiError::Decomposition(
            "singular value decomposition of a PBH matrix",
        ))
}

/// H = [A −G; −Q −Aᵀ].
fn hamiltonian(a: &DMatrix<f64>, g: &DMatrix<f64>, q: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&-g);
    h.view_mut((n, 0), (n, n)).copy_from(&-q);
    h.view_mut((n, n), (n, n)).copy_from(&-a.transpose());
    h
}

/// Makes Z = [E F; G −Eᵀ] with F and G symmetric again (JZ symmetric), as rounding erodes it.
fn make_hamiltonian(z: &mut DMatrix<f64>) {
    let n = z.nrows() / 2;
    let e = (z.view((0, 0), (n, n)) - z.view((n, n), (n, n)).transpose()) * 0.5;
    z.view_mut((n, n), (n, n)).copy_from(&-e.transpose());
    z.view_mut((0, 0), (n, n)).copy_from(&e);
    for (r0, c0) in [(0, n), (n, 0)] {
        let block = z.view((r0, c0), (n, n));
        let sym = (block + block.transpose()) * 0.5;
        z.view_mut((r0, c0), (n, n)).copy_from(&sym);
    }
}

/// sign(H) by Newton's iteration with determinant scaling while far from convergence.
fn matrix_sign(h: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let dim = h.nrows() as f64;
    let mut z = h.clone();
    let mut scaled = true;
    let mut last = f64::INFINITY;
    for _ in 0..SIGN_MAX_ITER {
        let lu = z.clone().lu();
        let log_det: f64 = lu.u().diagonal().iter().map(|u| u.abs().ln()).sum();
        let inverse = lu
            .try_inverse()
            .filter(|_| log_det.is_finite())
            .ok_or_else(|| {
                RiccatiError::NoStabilisingSolution(
                    "a sign-function iterate of the Hamiltonian is singular \
                     (an eigenvalue on the imaginary axis)"
                        .into(),
                )
            })?;
        let c = if scaled { (-log_det / dim).exp() } else { 1.0 };
        let mut next = (&z * c + inverse / c) * 0.5;
        make_hamiltonian(&mut next);
        let change = (&next - &z).norm() / next.norm();
        z = next;
        if !change.is_finite() {
            break;
        }
        // Converged: the change estimates the error of the last iterate, and in the
        // quadratic phase (unscaled) that of the new one is about its square. Or no longer
        // converging quadratically: at rounding level.
        let converged = change <= SIGN_TOL || (!scaled && change * change <= SIGN_TOL);
        if converged || (change < 1e-6 && change > 0.5 * last) {
            return Ok(z);
        }
        if change < 1e-2 {
            scaled = false;
        }
        last = change;
    }
    Err(RiccatiError::NoConvergence {
        method: "Newton's iteration for the sign of the Hamiltonian",
        iterations: SIGN_MAX_ITER,
        quantity: "relative change",
        last,
    })
}

/// P with range [I; P] the stable invariant subspace of H, from S = sign(H): QR with
/// column pivoting gives an orthonormal basis [U₁; U₂] of the range of I − S (twice the
/// projector onto that subspace), and P = U₂U₁⁻¹, symmetrised. As in Laub's Schur method,
/// its accuracy degrades only as U₁ becomes singular, whereas Byers's least-squares formula
/// [S₁₂; S₂₂ + I]P = −[S₁₁ + I; S₂₁] loses digits when P is large or anisotropic.
fn stable_graph(s: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let n = s.nrows() / 2;
    let basis = ColPivQR::new(DMatrix::identity(2 * n, 2 * n) - s).q();
    let top_t = basis.view((0, 0), (n, n)).transpose();
    let svd = SVD::try_new(top_t, true, true, f64::EPSILON, QR_SWEEPS_PER_DIM * n).ok_or(
        RiccatiError::Decomposition("singular value decomposition of the subspace basis"),
    )?;
    let (smallest, largest) = (svd.singular_values.min(), svd.singular_values.max());
    if smallest <= f64::EPSILON * largest {
        return Err(RiccatiError::NoStabilisingSolution(format!(
            "the stable invariant subspace of the Hamiltonian has a (numerically) singular top \
             block (σmin/σmax = {:.1e})",
            smallest / largest
        )));
    }
    // U₁ᵀPᵀ = U₂ᵀ.
    let p = svd
        .solve(&basis.view((n, 0), (n, n)).transpose(), 0.0)
        .map_err(|_| RiccatiError::Decomposition("solve with the subspace basis"))?;
    Ok((&p + p.transpose()) * 0.5)
}

/// Res(P) = AᵀP + PA − PGP + Q and ‖Res‖_F / (‖Q‖_F + 2‖AᵀP‖_F + ‖PGP‖_F), with G = B̂B̂ᵀ,
/// for symmetric P and Q (so Res is symmetric: its upper triangle is computed).
///
/// Res is a small difference of large terms (near cheap control BᵀP ≪ |B||P| too, as P
/// tends to a P₀ with P₀B = 0), so each entry is summed in about twice the working
/// precision ([`Dot2`]) from PGP = WᵀW with W = B̂ᵀP kept as W + δW: the Newton refinement
/// is then limited by the data, not by the rounding errors of its residual.
fn riccati_residual(
    a: &DMatrix<f64>,
    b_hat: &DMatrix<f64>,
    q: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> (DMatrix<f64>, f64) {
    let (n, m) = b_hat.shape();
    let mut w = DMatrix::zeros(m, n);
    let mut w_low = DMatrix::zeros(m, n);
    for i in 0..m {
        for j in 0..n {
            let mut sum = Dot2::default();
            sum.add_products(b_hat.column(i).as_slice(), p.column(j).as_slice());
            (w[(i, j)], w_low[(i, j)]) = sum.value();
        }
    }
    // Res is symmetric: its upper triangle, from columns only, so every product runs over
    // contiguous memory ((PA)ᵢⱼ = Pᵢ · Aⱼ with P = Pᵀ).
    let mut res = DMatrix::zeros(n, n);
    for j in 0..n {
        for i in 0..=j {
            let mut sum = Dot2::default();
            sum.add_products(a.column(i).as_slice(), p.column(j).as_slice());
            sum.add_products(p.column(i).as_slice(), a.column(j).as_slice());
            for k in 0..m {
                sum.add(-w[(k, i)], w[(k, j)]);
                sum.add(-w[(k, i)], w_low[(k, j)]);
                sum.add(-w_low[(k, i)], w[(k, j)]);
            }
            sum.add(q[(i, j)], 1.0);
            let (high, low) = sum.value();
            res[(i, j)] = high + low;
            res[(j, i)] = high + low;
        }
    }
    let scale = q.norm() + 2.0 * a.tr_mul(p).norm() + w.tr_mul(&w).norm();
    let relative = if scale > 0.0 { res.norm() / scale } else { 0.0 };
    (res, relative)
}

/// Σ xᵢyᵢ as if in twice the working precision, as an unevaluated sum high + low: Dot2 of
/// Ogita, Rump & Oishi (2005), with Knuth's TwoSum and the FMA's exact product error.
#[derive(Default)]
struct Dot2 {
    sum: f64,
    error: f64,
}

impl Dot2 {
    #[inline]
    fn add(&mut self, x: f64, y: f64) {
        let product = x * y;
        let product_error = x.mul_add(y, -product);
        let next = self.sum + product;
        let z = next - self.sum;
        self.error += (self.sum - (next - z)) + (product - z) + product_error;
        self.sum = next;
    }

    fn add_products(&mut self, x: &[f64], y: &[f64]) {
        for (x, y) in x.iter().zip(y) {
            self.add(*x, *y);
        }
    }

    fn value(&self) -> (f64, f64) {
        let high = self.sum + self.error;
        (high, self.error - (high - self.sum))
    }
}

/// Newton's method (Kleinman 1968) on the Riccati residual from p, in defect-correction
/// form; returns the iterate of least residual once the residual has stopped halving.
fn newton_refine(
    a: &DMatrix<f64>,
    b_hat: &DMatrix<f64>,
    q: &DMatrix<f64>,
    p: DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    let (mut res, mut relative) = riccati_residual(a, b_hat, q, &p);
    let (mut p, mut best, mut best_relative) = (p.clone(), p, relative);
    for _ in 0..NEWTON_MAX_ITER {
        let closed = a - b_hat * b_hat.tr_mul(&p);
        let Some(step) = SchurLyapunov::new(&closed)
            .ok()
            .and_then(|lyapunov| lyapunov.solve(&res))
        else {
            break;
        };
        p += step;
        p = (&p + p.transpose()) * 0.5;
        let previous = relative;
        (res, relative) = riccati_residual(a, b_hat, q, &p);
        if relative < best_relative {
            best.copy_from(&p);
            best_relative = relative;
        }
        // False for a NaN residual too.
        let halved = relative < 0.5 * previous;
        if !halved && best_relative <= RESIDUAL_TOL {
            break;
        }
    }
    if best_relative <= RESIDUAL_TOL {
        Ok(best)
    } else {
        Err(RiccatiError::NoConvergence {
            method: "Newton's method on the Riccati residual",
            iterations: NEWTON_MAX_ITER,
            quantity: "relative residual",
            last: best_relative,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;
    use serde_json::Value;
    use std::time::Instant;

    /// Written by `tests/python/make_care_cases.py` (see its docs for the screening of scipy).
    const CASES: &str = include_str!("../../tests/data/care_cases.json");

    /// serde_json's default float parsing can be one unit in the last place off; that moves P
    /// by ~1e-16 times its condition number, far below the tolerances here.
    fn matrix(v: &Value) -> DMatrix<f64> {
        let rows: Vec<Vec<f64>> = v
            .as_array()
            .expect("matrix: array of rows")
            .iter()
            .map(|row| {
                let row = row.as_array().expect("row: array of numbers");
                row.iter().map(|x| x.as_f64().expect("number")).collect()
            })
            .collect();
        DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
    }

    fn relative_error(x: &DMatrix<f64>, reference: &DMatrix<f64>) -> f64 {
        (x - reference).norm() / reference.norm()
    }

    fn m(rows: usize, cols: usize, entries: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(rows, cols, entries)
    }

    #[test]
    fn matches_the_scipy_reference_cases() {
        let data: Value = serde_json::from_str(CASES).expect("care_cases.json parses");
        let cases = data["cases"].as_array().expect("cases");
        assert!(cases.len() >= 20, "{} cases", cases.len());
        let (mut worst_error, mut worst_residual) = (0.0_f64, 0.0_f64);
        let start = Instant::now();
        for case in cases {
            let name = case["name"].as_str().expect("name");
            let [a, b, q, r, p_ref] = ["a", "b", "q", "r", "p"].map(|k| matrix(&case[k]));
            assert_eq!((a.nrows(), b.ncols()), (8, 2), "{name}");
            let sol = solve_care(&a, &b, &q, &r).unwrap_or_else(|e| panic!("{name}: {e}"));
            let error = relative_error(&sol.p, &p_ref);
            let scipy = case
                .get("p_scipy")
                .map(|p| {
                    format!(
                        ", scipy's own error {:.1e}",
                        relative_error(&matrix(p), &p_ref)
                    )
                })
                .unwrap_or_default();
            println!(
                "{name}: error {error:.1e}, residual {:.1e}, abscissa {:.3e}{scipy}",
                sol.residual, sol.closed_loop_abscissa
            );
            assert!(error <= 1e-9, "{name}: ‖P − P_ref‖/‖P_ref‖ = {error:e}");
            // The exactly refined references of the `hard` cases measure this solver alone.
            if case["reference"] == "scipy+newton" {
                assert!(error <= 1e-12, "{name}: ‖P − P_ref‖/‖P_ref‖ = {error:e}");
            }
            // Measured ≤ 2e-15: the residual of P's own rounding (it is summed exactly enough).
            assert!(sol.residual <= 1e-13, "{name}: residual {:e}", sol.residual);
            assert!(sol.closed_loop_abscissa < 0.0, "{name}");
            let lowest = sol.p.clone().symmetric_eigenvalues().min();
            assert!(
                lowest >= -1e-12 * sol.p.norm(),
                "{name}: P ⪰ 0 ({lowest:e})"
            );
            let gain = r
                .clone()
                .lu()
                .solve(&(b.transpose() * &sol.p))
                .expect("R invertible");
            assert!(
                relative_error(&sol.gain, &gain) <= 1e-12,
                "{name}: K = R⁻¹BᵀP"
            );
            assert_eq!(sol.p, sol.p.transpose(), "{name}: P symmetric");
            worst_error = worst_error.max(error);
            worst_residual = worst_residual.max(sol.residual);
        }
        println!(
            "{} cases in {:.1?}: max error {worst_error:.1e}, max residual {worst_residual:.1e}",
            cases.len(),
            start.elapsed()
        );
    }

    #[test]
    fn thesis_linearisation_over_the_r_sweep() {
        // The printed (7.1) of the thesis (model.md), B(7,1) = B(8,2) = 100, Q(1,1) = 1/π,
        // R = r·diag(100, 150), r from 1 down to 1e-8 in half decades.
        let a = DMatrix::from_column_slice(8, 8, crate::thesis::state_matrix().as_slice());
        let b = DMatrix::from_column_slice(8, 2, crate::thesis::input_matrix().as_slice());
        let mut q = DMatrix::zeros(8, 8);
        q[(0, 0)] = 1.0 / std::f64::consts::PI;
        for k in 0..=16 {
            let r_scale = 10f64.powf(-0.5 * k as f64);
            let r = m(2, 2, &[100.0 * r_scale, 0.0, 0.0, 150.0 * r_scale]);
            let sol = solve_care(&a, &b, &q, &r).unwrap_or_else(|e| panic!("r = {r_scale:e}: {e}"));
            let min_eigenvalue = sol.p.clone().symmetric_eigenvalues().min();
            println!(
                "r = {r_scale:.0e}: residual {:.1e}, abscissa {:.3e}, |K| = {:.3e}",
                sol.residual,
                sol.closed_loop_abscissa,
                sol.gain.norm()
            );
            assert!(
                sol.residual <= 1e-13,
                "r = {r_scale:e}: residual {:e}",
                sol.residual
            );
            assert!(sol.closed_loop_abscissa < 0.0);
            assert!(
                min_eigenvalue >= -1e-12 * sol.p.norm(),
                "r = {r_scale:e}: P ⪰ 0"
            );
        }
    }

    #[test]
    fn scalar_closed_form() {
        // p = (a + √(a² + b²q/r)) r / b², closed loop a − b²p/r = −√(a² + b²q/r).
        for (a, b, q, r) in [
            (1.0, 1.0, 1.0, 1.0),
            (-2.0, 0.5, 3.0, 0.1),
            (27.3, 100.0, 1.0 / std::f64::consts::PI, 1e-3 * 100.0),
            (-800.0, 2.0, 0.0, 1.0),
            (0.0, 1.0, 4.0, 1.0),
        ] {
            let root = (a * a + b * b * q / r).sqrt();
            let p = (a + root) * r / (b * b);
            let sol = solve_care(
                &m(1, 1, &[a]),
                &m(1, 1, &[b]),
                &m(1, 1, &[q]),
                &m(1, 1, &[r]),
            )
            .expect("scalar CARE");
            let scale = p.abs().max(f64::MIN_POSITIVE);
            assert!(
                (sol.p[(0, 0)] - p).abs() <= 1e-14 * scale,
                "{:?}",
                (a, b, q, r, sol.p)
            );
            assert!((sol.gain[(0, 0)] - b * p / r).abs() <= 1e-14 * (b * p / r).abs().max(1.0));
            assert!((sol.closed_loop_abscissa + root).abs() <= 1e-12 * root);
            assert!(sol.residual <= 1e-15);
        }
    }

    #[test]
    fn double_integrator() {
        // ẍ = u, Q = I, R = 1: P = [√3 1; 1 √3], K = [1 √3], closed-loop poles (−√3 ± i)/2.
        let s3 = 3.0_f64.sqrt();
        let sol = solve_care(
            &m(2, 2, &[0.0, 1.0, 0.0, 0.0]),
            &m(2, 1, &[0.0, 1.0]),
            &DMatrix::identity(2, 2),
            &m(1, 1, &[1.0]),
        )
        .expect("double integrator");
        assert!(relative_error(&sol.p, &m(2, 2, &[s3, 1.0, 1.0, s3])) <= 1e-15);
        assert!(relative_error(&sol.gain, &m(1, 2, &[1.0, s3])) <= 1e-15);
        assert!((sol.closed_loop_abscissa + s3 / 2.0).abs() <= 1e-14);
    }

    /// Householder reflection I − 2vvᵀ/vᵀv of v = (1, 2, …, n): orthogonal, no zero entry.
    fn reflection(n: usize) -> DMatrix<f64> {
        let v = DMatrix::from_fn(n, 1, |i, _| 1.0 + i as f64);
        DMatrix::identity(n, n) - &v * v.transpose() * (2.0 / v.norm_squared())
    }

    #[test]
    fn ten_double_integrators_in_rotated_coordinates() {
        // n = 20: ten decoupled double integrators ẍ = u (as `double_integrator`), Q = I,
        // R = I, in coordinates x = Hz rotated by an orthogonal H. Q stays I, so
        // P = H blockdiag([√3 1; 1 √3]) Hᵀ and K = blockdiag([1 √3]) Hᵀ.
        let (n, m) = (20, 10);
        let s3 = 3.0_f64.sqrt();
        let (mut a, mut b, mut p, mut k) = (
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, m),
            DMatrix::zeros(n, n),
            DMatrix::zeros(m, n),
        );
        for i in 0..m {
            let (x, v) = (2 * i, 2 * i + 1);
            a[(x, v)] = 1.0;
            b[(v, i)] = 1.0;
            p[(x, x)] = s3;
            p[(v, v)] = s3;
            p[(x, v)] = 1.0;
            p[(v, x)] = 1.0;
            k[(i, x)] = 1.0;
            k[(i, v)] = s3;
        }
        let h = reflection(n);
        let sol = solve_care(
            &(&h * a * h.transpose()),
            &(&h * b),
            &DMatrix::identity(n, n),
            &DMatrix::identity(m, m),
        )
        .expect("ten double integrators");
        let (p, k) = (&h * p * h.transpose(), k * h.transpose());
        // The rotation's own rounding is a few ε.
        assert!(
            relative_error(&sol.p, &p) <= 1e-14,
            "{:e}",
            relative_error(&sol.p, &p)
        );
        assert!(relative_error(&sol.gain, &k) <= 1e-14);
        assert!((sol.closed_loop_abscissa + s3 / 2.0).abs() <= 1e-13);
        assert!(sol.residual <= 1e-15, "{:e}", sol.residual);
    }

    /// elbow6's A, B and Q of `strategy` at `angle` (n = 20, m = 6).
    fn elbow6(
        angle: f64,
        strategy: crate::control::lqr::Strategy,
    ) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        use crate::control::linearize::linearize;
        let params = crate::muscle_set::elbow6_set()
            .params::<6>()
            .expect("elbow6");
        let op = crate::operating_point::operating_point(&params, angle).expect("holds");
        let lin = linearize::<20, 6>(&params, &op);
        let dynamic = |x: &[f64], rows, cols| DMatrix::from_column_slice(rows, cols, x);
        let q = strategy.state_weight(&params, &lin);
        (
            dynamic(lin.a.as_slice(), 20, 20),
            dynamic(lin.b.as_slice(), 20, 6),
            dynamic(q.as_slice(), 20, 20),
        )
    }

    #[test]
    fn elbow6_linearisation_of_twenty_states() {
        // The six-muscle elbow's design (n = 20, m = 6) as its controller FMU makes it by
        // default: full state, θ = 0, r = 0.01, every Rᵢ = 100. scipy's P for the same
        // linearisation is tests/python/test_elbow6_design.py's check; here what P must be.
        let (a, b, q) = elbow6(0.0, crate::control::lqr::Strategy::FullState);
        let r = DMatrix::identity(6, 6);
        let sol = solve_care(&a, &b, &q, &r).expect("elbow6 design");
        println!(
            "elbow6: residual {:.1e}, abscissa {:.3e}",
            sol.residual, sol.closed_loop_abscissa
        );
        assert!(sol.residual <= 1e-13, "residual {:e}", sol.residual);
        assert_eq!(sol.p, sol.p.transpose());
        let lowest = sol.p.clone().symmetric_eigenvalues().min();
        assert!(lowest >= -1e-12 * sol.p.norm(), "P ⪰ 0 ({lowest:e})");
        let gain = r.clone().lu().solve(&(b.transpose() * &sol.p)).expect("R");
        assert!(relative_error(&sol.gain, &gain) <= 1e-12);
        // The abscissa of A − BK, formed here from K, agrees with the solver's.
        let closed = &a - &b * &sol.gain;
        let abscissa = closed
            .complex_eigenvalues()
            .iter()
            .fold(f64::NEG_INFINITY, |m, l| m.max(l.re));
        assert!(abscissa < 0.0);
        assert!(
            (abscissa - sol.closed_loop_abscissa).abs() <= 1e-9 * abscissa.abs(),
            "{abscissa} vs {}",
            sol.closed_loop_abscissa
        );
        // The closed loop's Lyapunov equation at n = 20.
        let x = solve_lyapunov(&closed, &q).expect("Hurwitz closed loop");
        let res = closed.tr_mul(&x) + &x * &closed + &q;
        let scale = 2.0 * closed.abs().tr_mul(&x.abs()).norm() + q.norm();
        assert!(res.norm() <= 1e-13 * scale, "{:e}", res.norm() / scale);
    }

    #[test]
    fn elbow6_near_cheap_control_where_the_schur_iteration_needs_a_looser_deflation() {
        // The joint-position design at θ = −0.7 rad with r = 1e-5 (the planner's gains,
        // xtask/python/movement.py): nalgebra's QR iteration on this closed loop ran out at
        // the deflation threshold ε, and the design failed ([`lyapunov::real_schur`]).
        let (a, b, q) = elbow6(-0.7, crate::control::lqr::Strategy::JointPosition);
        let r = DMatrix::identity(6, 6) * (1e-5 * 100.0);
        let sol = solve_care(&a, &b, &q, &r).expect("elbow6 at −0.7 rad, r = 1e-5");
        assert!(sol.residual <= 1e-13, "residual {:e}", sol.residual);
        // Formed from K in the original coordinates (nalgebra's own complex_eigenvalues
        // iterates without limit where the QR iteration cannot deflate).
        let abscissa = eigenvalues(&(&a - &b * &sol.gain), "A − BK")
            .expect("eigenvalues")
            .iter()
            .fold(f64::NEG_INFINITY, |m, l| m.max(l.re));
        assert!(abscissa < 0.0 && sol.closed_loop_abscissa < 0.0);
    }

    #[test]
    fn uncontrollable_or_unobserved_stable_modes_are_allowed() {
        // Decoupled modes: −1 uncontrollable but weighted (p = 1/2 from −2p + 1 = 0), +2
        // controlled and weighted (the scalar case: p = 2 + √5), −3 neither (p = 0).
        let a = DMatrix::from_diagonal(&DVector::from_row_slice(&[-1.0, 2.0, -3.0]));
        let b = m(3, 1, &[0.0, 1.0, 0.0]);
        let q = DMatrix::from_diagonal(&DVector::from_row_slice(&[1.0, 1.0, 0.0]));
        let sol = solve_care(&a, &b, &q, &m(1, 1, &[1.0])).expect("stabilisable, detectable");
        let p = DMatrix::from_diagonal(&DVector::from_row_slice(&[0.5, 2.0 + 5f64.sqrt(), 0.0]));
        assert!(relative_error(&sol.p, &p) <= 1e-15, "{}", sol.p);
        assert!((sol.closed_loop_abscissa + 1.0).abs() <= 1e-14);
    }

    #[test]
    fn unstable_uncontrollable_mode_is_not_stabilisable() {
        // x₁' = x₁, x₂' = x₁ − x₂ + u, in coordinates rotated by 30° so no entry is zero.
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let t = m(2, 2, &[c, -s, s, c]);
        let a = &t * m(2, 2, &[1.0, 0.0, 1.0, -1.0]) * t.transpose();
        let b = &t * m(2, 1, &[0.0, 1.0]);
        let err = solve_care(&a, &b, &DMatrix::identity(2, 2), &m(1, 1, &[1.0])).unwrap_err();
        match err {
            RiccatiError::NotStabilisable { re, im, .. } => {
                assert!((re - 1.0).abs() < 1e-12 && im == 0.0, "{err}")
            }
            other => panic!("expected NotStabilisable, got {other}"),
        }
        // A marginal mode (an integrator) without input is not stabilisable either.
        let err = solve_care(
            &m(2, 2, &[0.0, 0.0, 0.0, -1.0]),
            &m(2, 1, &[0.0, 1.0]),
            &DMatrix::identity(2, 2),
            &m(1, 1, &[1.0]),
        );
        assert!(
            matches!(err, Err(RiccatiError::NotStabilisable { .. })),
            "{err:?}"
        );
    }

    #[test]
    fn unstable_unobserved_mode_is_not_detectable() {
        // The unstable mode +1 is not weighted; Q sees only the stable one.
        let a = m(2, 2, &[1.0, 0.0, 0.0, -2.0]);
        let b = m(2, 2, &[1.0, 0.0, 0.0, 1.0]);
        let q = m(2, 2, &[0.0, 0.0, 0.0, 1.0]);
        let r = m(2, 2, &[100.0, 0.0, 0.0, 150.0]);
        let err = solve_care(&a, &b, &q, &r).unwrap_err();
        assert!(
            matches!(err, RiccatiError::NotDetectable { re, .. } if (re - 1.0).abs() < 1e-12),
            "{err}"
        );
        // Q = 0 with an unobserved integrator: the Hamiltonian has an eigenvalue at 0.
        let err = solve_care(
            &m(1, 1, &[0.0]),
            &m(1, 1, &[1.0]),
            &m(1, 1, &[0.0]),
            &m(1, 1, &[1.0]),
        );
        assert!(
            matches!(err, Err(RiccatiError::NotDetectable { .. })),
            "{err:?}"
        );
    }

    #[test]
    fn rejects_bad_inputs() {
        let (a, b, q, r) = (
            DMatrix::<f64>::identity(2, 2),
            m(2, 1, &[0.0, 1.0]),
            DMatrix::<f64>::identity(2, 2),
            m(1, 1, &[1.0]),
        );
        let dims =
            |x: Result<CareSolution, RiccatiError>| matches!(x, Err(RiccatiError::Dimensions(_)));
        assert!(dims(solve_care(&m(2, 3, &[0.0; 6]), &b, &q, &r)));
        assert!(dims(solve_care(&a, &m(3, 1, &[0.0; 3]), &q, &r)));
        assert!(dims(solve_care(&a, &m(2, 0, &[]), &q, &m(0, 0, &[]))));
        assert!(dims(solve_care(&a, &b, &DMatrix::identity(3, 3), &r)));
        assert!(dims(solve_care(&a, &b, &q, &DMatrix::identity(2, 2))));
        assert!(dims(solve_care(
            &m(0, 0, &[]),
            &m(0, 1, &[]),
            &m(0, 0, &[]),
            &r
        )));
        let mut nan = a.clone();
        nan[(0, 1)] = f64::NAN;
        assert_eq!(
            solve_care(&nan, &b, &q, &r),
            Err(RiccatiError::NonFinite { matrix: "A" })
        );
        let inf = m(1, 1, &[f64::INFINITY]);
        assert_eq!(
            solve_care(&a, &b, &q, &inf),
            Err(RiccatiError::NonFinite { matrix: "R" })
        );
        let asymmetric = m(2, 2, &[1.0, 0.5, 0.0, 1.0]);
        assert!(matches!(
            solve_care(&a, &b, &asymmetric, &r),
            Err(RiccatiError::NotSymmetric { matrix: "Q", .. })
        ));
        assert_eq!(
            solve_care(&a, &b, &q, &m(1, 1, &[0.0])),
            Err(RiccatiError::RNotPositiveDefinite)
        );
        assert!(matches!(
            solve_care(&a, &b, &m(2, 2, &[1.0, 0.0, 0.0, -1e-3]), &r),
            Err(RiccatiError::QNotPositiveSemidefinite { .. })
        ));
        // Messages say what failed.
        let text = solve_care(&a, &b, &q, &DMatrix::identity(2, 2))
            .unwrap_err()
            .to_string();
        assert!(text.contains("R must be 1×1"), "{text}");
    }

    #[test]
    fn lyapunov_closed_forms_and_residual() {
        // a x + x a + q = 0: x = −q / (2a).
        let x = solve_lyapunov(&m(1, 1, &[-4.0]), &m(1, 1, &[2.0])).expect("scalar");
        assert!((x[(0, 0)] - 0.25).abs() <= 1e-16);
        // Aᵀ X + X A + I = 0 for A = [0 1; −2 −3]: X = [5/4 1/4; 1/4 1/4].
        let a = m(2, 2, &[0.0, 1.0, -2.0, -3.0]);
        let x = solve_lyapunov(&a, &DMatrix::identity(2, 2)).expect("2×2");
        assert!(relative_error(&x, &m(2, 2, &[1.25, 0.25, 0.25, 0.25])) <= 1e-15);
        // The closed loops of the reference cases: badly scaled, n = 8.
        let data: Value = serde_json::from_str(CASES).expect("care_cases.json parses");
        for case in data["cases"].as_array().expect("cases") {
            let [a, b, q, r] = ["a", "b", "q", "r"].map(|k| matrix(&case[k]));
            let sol = solve_care(&a, &b, &q, &r).expect("reference case");
            let closed = &a - &b * &sol.gain;
            let x = solve_lyapunov(&closed, &q).expect("Hurwitz closed loop");
            let res = closed.tr_mul(&x) + &x * &closed + &q;
            // Relative to the size of the rounding errors in forming AᵀX (|A|ᵀ|X|), which
            // exceeds |AᵀX| by orders of magnitude in the badly scaled cases.
            let scale = 2.0 * closed.abs().tr_mul(&x.abs()).norm() + q.norm();
            println!(
                "{}: Lyapunov residual {:.1e}",
                case["name"],
                res.norm() / scale
            );
            assert!(
                res.norm() <= 1e-13 * scale,
                "{}: {:e}",
                case["name"],
                res.norm() / scale
            );
        }
    }

    #[test]
    fn lyapunov_rejects_singular_and_bad_inputs() {
        // Eigenvalues ±1 add up to zero; so do those of A = 0.
        for a in [m(2, 2, &[1.0, 0.0, 0.0, -1.0]), DMatrix::zeros(2, 2)] {
            let err = solve_lyapunov(&a, &DMatrix::identity(2, 2));
            assert!(
                matches!(err, Err(RiccatiError::SingularLyapunov { .. })),
                "{err:?}"
            );
        }
        let err = solve_lyapunov(&m(2, 3, &[0.0; 6]), &DMatrix::identity(2, 2));
        assert!(matches!(err, Err(RiccatiError::Dimensions(_))));
        let err = solve_lyapunov(&-DMatrix::identity(2, 2), &DMatrix::identity(3, 3));
        assert!(matches!(err, Err(RiccatiError::Dimensions(_))));
        let err = solve_lyapunov(&m(1, 1, &[f64::NAN]), &m(1, 1, &[1.0]));
        assert_eq!(err, Err(RiccatiError::NonFinite { matrix: "A" }));
    }
}
