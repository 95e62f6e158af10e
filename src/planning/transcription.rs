//! Direct collocation of a movement (Betts 2010, "Practical Methods for Optimal Control",
//! ch. 4): the NLP's variables, constraints and objective, with their exact first
//! derivatives from the model's analytic Jacobians ([`jacobians`]).
//!
//! The dynamics are the force–velocity formulation's, x = [θ, θ̇, Ft, l̇m, a], taut, with a
//! slack rate σ ≥ 0 per tendon added to dFt/dt. With Ft ≥ 0 and the complementarity
//! Ft·σ = 0 (an exact penalty in the objective), σ > 0 only while a tendon sits at its slack
//! length: its force then stays 0 however its fibre moves, the project's slack guard
//! (src/formulation.rs) posed without a discrete mode.
//!
//! Variables, point by point: the state x/x_nominal, σ/σ_nominal and, at mesh nodes, the
//! excitations u; the duration last when it is free.

use super::mesh;
use super::problem::{Duration, Problem, Scheme};
use crate::control::linearize::{InputMatrix, StateMatrix, jacobians};
use crate::formulation::{ForceVelocity, ForearmSystem, Formulation, Inputs};
use crate::integrator::OdeSystem;
use crate::params::Params;
use std::collections::BTreeMap;

/// The first weight of the complementarity penalty ρ Σ (Ft/Fo)(σ/σ_nominal), relative to the
/// scaled cost (of order one). Both factors are non-negative, so a ρ above the bound
/// multipliers makes the penalty exact (Ralph and Wright 2004, "Some properties of
/// regularization and penalization schemes for MPECs"); the planner raises ρ until it is.
pub const COMPLEMENTARITY_WEIGHT: f64 = 1000.0;

/// The time over which a slack rate σ = Fo/τσ would build a tendon's full force: σ's nominal
/// size is Fo/τσ.
const SLACK_RATE_TIME: f64 = 0.01;

/// The node fractions of a uniform mesh of `intervals`.
pub fn uniform_mesh(intervals: usize) -> Vec<f64> {
    (0..=intervals)
        .map(|k| k as f64 / intervals as f64)
        .collect()
}

/// The cubic Hermite interpolant through (xa, fa) and (xb, fb) over an interval of length h,
/// and its derivative, at the fraction s.
fn hermite<const N: usize>(
    xa: &[f64; N],
    xb: &[f64; N],
    fa: &[f64; N],
    fb: &[f64; N],
    h: f64,
    s: f64,
) -> ([f64; N], [f64; N]) {
    let (s2, s3) = (s * s, s * s * s);
    let (h00, h10, h01, h11) = (
        2.0 * s3 - 3.0 * s2 + 1.0,
        s3 - 2.0 * s2 + s,
        3.0 * s2 - 2.0 * s3,
        s3 - s2,
    );
    let (d00, d10, d01, d11) = (
        6.0 * s2 - 6.0 * s,
        3.0 * s2 - 4.0 * s + 1.0,
        6.0 * s - 6.0 * s2,
        3.0 * s2 - 2.0 * s,
    );
    let x = std::array::from_fn(|j| h00 * xa[j] + h10 * h * fa[j] + h01 * xb[j] + h11 * h * fb[j]);
    let dx = std::array::from_fn(|j| (d00 * xa[j] + d01 * xb[j]) / h + d10 * fa[j] + d11 * fb[j]);
    (x, dx)
}

/// The quadratic from xa with slopes fa at the start and fb at the end of an interval of
/// length h, and its derivative, at the fraction s.
fn quadratic<const N: usize>(
    xa: &[f64; N],
    fa: &[f64; N],
    fb: &[f64; N],
    h: f64,
    s: f64,
) -> ([f64; N], [f64; N]) {
    let x = std::array::from_fn(|j| xa[j] + h * (fa[j] * s + 0.5 * (fb[j] - fa[j]) * s * s));
    let dx = std::array::from_fn(|j| fa[j] + (fb[j] - fa[j]) * s);
    (x, dx)
}

/// One block of N equality constraints: Σ c·x_p + τ Σ d·f(x_p, u_p, σ_p) = 0, with τ the
/// duration (`timed`) or 1.
struct Block {
    states: Vec<(usize, f64)>,
    rates: Vec<(usize, f64)>,
    timed: bool,
}

/// The right-hand side and its Jacobians at one collocation point.
pub(crate) struct PointEval<const N: usize, const M: usize> {
    pub rate: [f64; N],
    pub a: StateMatrix<N>,
    pub b: InputMatrix<N, M>,
}

/// The collocation NLP of one [`Problem`] for the parameters `p`.
pub struct Transcription<'a, const N: usize, const M: usize> {
    p: &'a Params<M>,
    problem: Problem,
    start: [f64; N],
    points: usize,
    /// Each collocation point's time as a fraction of the duration.
    position: Vec<f64>,
    x_scale: [f64; N],
    sigma_scale: [f64; M],
    x_offset: Vec<usize>,
    sigma_offset: Vec<usize>,
    u_offset: Vec<usize>,
    duration_column: Option<usize>,
    variables: usize,
    blocks: Vec<Block>,
    quadrature: Vec<f64>,
    jacobian_rows: Vec<i32>,
    jacobian_columns: Vec<i32>,
    sequence: Vec<usize>,
    hessian: Option<(Vec<i32>, Vec<i32>, Vec<usize>)>,
    cost_scale: f64,
    complementarity_weight: f64,
    slack_allowed: bool,
}

impl<'a, const N: usize, const M: usize> Transcription<'a, N, M> {
    /// The NLP from the rest state `start` at `problem.from` on the uniform mesh of
    /// `problem.intervals`.
    pub fn new(p: &'a Params<M>, problem: Problem, start: [f64; N]) -> Self {
        Self::with_mesh(p, problem, start, &mesh::uniform(problem.intervals))
    }

    /// The NLP on the mesh whose nodes lie at the fractions `mesh` of the duration (from 0 to
    /// 1, increasing).
    pub fn with_mesh(p: &'a Params<M>, problem: Problem, start: [f64; N], mesh: &[f64]) -> Self {
        let k = mesh.len() - 1;
        let problem = Problem {
            intervals: k,
            ..problem
        };
        let hs = problem.scheme == Scheme::HermiteSimpson;
        let points = if hs { 2 * k + 1 } else { k + 1 };
        let x_scale = <ForceVelocity as Formulation<N, M>>::nominal(p);
        let sigma_scale =
            std::array::from_fn(|i| p.muscles[i].max_isometric_force / SLACK_RATE_TIME);
        let (mut x_offset, mut sigma_offset, mut u_offset) = (vec![], vec![], vec![]);
        let mut cursor = 0;
        for point in 0..points {
            x_offset.push(cursor);
            sigma_offset.push(cursor + N);
            cursor += N + M;
            if !hs || point.is_multiple_of(2) {
                u_offset.push(cursor);
                cursor += M;
            }
        }
        let duration_column = matches!(problem.duration, Duration::Free { .. }).then_some(cursor);
        let variables = cursor + usize::from(duration_column.is_some());
        let mut blocks = Vec::new();
        let mut quadrature = vec![0.0; points];
        for interval in 0..k {
            let fraction = mesh[interval + 1] - mesh[interval];
            if hs {
                let (a, m, b) = (2 * interval, 2 * interval + 1, 2 * interval + 2);
                blocks.push(Block {
                    states: vec![(m, 1.0), (a, -0.5), (b, -0.5)],
                    rates: vec![(a, -fraction / 8.0), (b, fraction / 8.0)],
                    timed: true,
                });
                blocks.push(Block {
                    states: vec![(b, 1.0), (a, -1.0)],
                    rates: vec![
                        (a, -fraction / 6.0),
                        (m, -4.0 * fraction / 6.0),
                        (b, -fraction / 6.0),
                    ],
                    timed: true,
                });
                for (point, w) in [(a, 1.0), (m, 4.0), (b, 1.0)] {
                    quadrature[point] += w * fraction / 6.0;
                }
            } else {
                let (a, b) = (interval, interval + 1);
                blocks.push(Block {
                    states: vec![(b, 1.0), (a, -1.0)],
                    rates: vec![(a, -0.5 * fraction), (b, -0.5 * fraction)],
                    timed: true,
                });
                quadrature[a] += 0.5 * fraction;
                quadrature[b] += 0.5 * fraction;
            }
        }
        // The end held at rest: f(x, u, σ) = 0, scaled like a defect over one interval.
        blocks.push(Block {
            states: vec![],
            rates: vec![(points - 1, problem.duration.guess() / k as f64)],
            timed: false,
        });
        let position = (0..points)
            .map(|point| match (hs, point % 2) {
                (false, _) => mesh[point],
                (true, 0) => mesh[point / 2],
                (true, _) => 0.5 * (mesh[point / 2] + mesh[point / 2 + 1]),
            })
            .collect();
        let mut t = Self {
            p,
            problem,
            position,
            start,
            points,
            x_scale,
            sigma_scale,
            x_offset,
            sigma_offset,
            u_offset,
            duration_column,
            variables,
            blocks,
            quadrature,
            jacobian_rows: vec![],
            jacobian_columns: vec![],
            sequence: vec![],
            hessian: None,
            cost_scale: 1.0,
            complementarity_weight: COMPLEMENTARITY_WEIGHT,
            slack_allowed: true,
        };
        t.build_structure();
        if t.has_hessian() {
            t.hessian = Some(t.hessian_structure());
        }
        t
    }

    pub fn variables(&self) -> usize {
        self.variables
    }

    pub fn constraints(&self) -> usize {
        self.blocks.len() * N
    }

    /// Collocation points: mesh nodes and, for Hermite–Simpson, interval midpoints.
    pub fn points(&self) -> usize {
        self.points
    }

    fn is_node(&self, point: usize) -> bool {
        self.problem.scheme == Scheme::Trapezoidal || point.is_multiple_of(2)
    }

    /// The mesh nodes whose excitations make up the excitation at `point`, with weights.
    fn excitation_nodes(&self, point: usize) -> [(usize, f64); 2] {
        match self.problem.scheme {
            Scheme::Trapezoidal => [(point, 1.0), (point, 0.0)],
            Scheme::HermiteSimpson if point.is_multiple_of(2) => {
                [(point / 2, 1.0), (point / 2, 0.0)]
            }
            Scheme::HermiteSimpson => [(point / 2, 0.5), (point / 2 + 1, 0.5)],
        }
    }

    /// The duration at `w`.
    pub fn duration(&self, w: &[f64]) -> f64 {
        match self.duration_column {
            Some(c) => w[c],
            None => self.problem.duration.guess(),
        }
    }

    /// The time of each collocation point at `w`.
    pub fn times(&self, w: &[f64]) -> Vec<f64> {
        let t = self.duration(w);
        self.position.iter().map(|s| t * s).collect()
    }

    /// State, excitations and slack rates at `point`, in SI units.
    pub fn unpack(&self, w: &[f64], point: usize) -> ([f64; N], [f64; M], [f64; M]) {
        let xo = self.x_offset[point];
        let x = std::array::from_fn(|j| w[xo + j] * self.x_scale[j]);
        let so = self.sigma_offset[point];
        let sigma = std::array::from_fn(|i| w[so + i] * self.sigma_scale[i]);
        let mut u = [0.0; M];
        for (node, weight) in self.excitation_nodes(point) {
            for (i, u) in u.iter_mut().enumerate() {
                *u += weight * w[self.u_offset[node] + i];
            }
        }
        (x, u, sigma)
    }

    /// Writes the state, excitations (at nodes) and slack rates of `point` into `w`.
    pub fn pack(&self, w: &mut [f64], point: usize, x: &[f64; N], u: &[f64; M], sigma: &[f64; M]) {
        let xo = self.x_offset[point];
        for j in 0..N {
            w[xo + j] = x[j] / self.x_scale[j];
        }
        for i in 0..M {
            w[self.sigma_offset[point] + i] = sigma[i] / self.sigma_scale[i];
        }
        if self.is_node(point) {
            let node = self.excitation_nodes(point)[0].0;
            w[self.u_offset[node]..self.u_offset[node] + M].copy_from_slice(u);
        }
    }

    /// Sets the duration of a free-duration problem.
    pub fn pack_duration(&self, w: &mut [f64], t: f64) {
        if let Some(c) = self.duration_column {
            w[c] = t;
        }
    }

    /// The right-hand side with the slack rates: the taut dynamics plus σ on dFt/dt.
    pub fn rate(&self, x: &[f64; N], u: &[f64; M], sigma: &[f64; M]) -> [f64; N] {
        let system = ForearmSystem {
            params: self.p,
            inputs: Inputs {
                excitation: *u,
                external_moment: 0.0,
            },
            formulation: ForceVelocity,
        };
        let mut f = system.derivative(0.0, x, 0);
        for i in 0..M {
            f[2 + i] += sigma[i];
        }
        f
    }

    pub(crate) fn evaluate(&self, w: &[f64], point: usize, derivatives: bool) -> PointEval<N, M> {
        let (x, u, sigma) = self.unpack(w, point);
        let rate = self.rate(&x, &u, &sigma);
        let (a, b) = if derivatives {
            jacobians(self.p, &x, u, 0)
        } else {
            (StateMatrix::zeros(), InputMatrix::zeros())
        };
        PointEval { rate, a, b }
    }

    fn evaluate_all(&self, w: &[f64], derivatives: bool) -> Vec<PointEval<N, M>> {
        (0..self.points)
            .map(|p| self.evaluate(w, p, derivatives))
            .collect()
    }

    /// Lower and upper bounds of the variables (scaled).
    pub fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        const INFINITE: f64 = 1e20;
        let mut lower = vec![-INFINITE; self.variables];
        let mut upper = vec![INFINITE; self.variables];
        for point in 0..self.points {
            let xo = self.x_offset[point];
            for i in 0..M {
                lower[xo + 2 + i] = 0.0;
                lower[xo + 2 + 2 * M + i] = 0.0;
                upper[xo + 2 + 2 * M + i] = 1.0;
                lower[self.sigma_offset[point] + i] = 0.0;
                if !self.slack_allowed {
                    upper[self.sigma_offset[point] + i] = 0.0;
                }
            }
        }
        for &uo in &self.u_offset {
            for i in 0..M {
                lower[uo + i] = 0.0;
                upper[uo + i] = 1.0;
            }
        }
        for j in 0..N {
            let v = self.start[j] / self.x_scale[j];
            lower[j] = v;
            upper[j] = v;
        }
        let end = self.x_offset[self.points - 1];
        lower[end] = self.problem.to;
        upper[end] = self.problem.to;
        if let (Some(c), Duration::Free { min, max, .. }) =
            (self.duration_column, self.problem.duration)
        {
            lower[c] = min;
            upper[c] = max;
        }
        (lower, upper)
    }

    /// The equality constraints at `w` (defects and the end's rest), scaled by each state's
    /// nominal size.
    pub fn constraint_values(&self, w: &[f64], g: &mut [f64]) {
        let evals = self.evaluate_all(w, false);
        let t = self.duration(w);
        for (b, block) in self.blocks.iter().enumerate() {
            let tau = if block.timed { t } else { 1.0 };
            for r in 0..N {
                let mut v = 0.0;
                for &(point, c) in &block.states {
                    v += c * w[self.x_offset[point] + r] * self.x_scale[r];
                }
                for &(point, d) in &block.rates {
                    v += tau * d * evals[point].rate[r];
                }
                g[b * N + r] = v / self.x_scale[r];
            }
        }
    }

    /// Walks the constraint Jacobian's entries in a fixed order, scaled values included.
    fn assemble(
        &self,
        w: &[f64],
        evals: &[PointEval<N, M>],
        add: &mut impl FnMut(usize, usize, f64),
    ) {
        let t = self.duration(w);
        for (b, block) in self.blocks.iter().enumerate() {
            let row = |r: usize| b * N + r;
            let tau = if block.timed { t } else { 1.0 };
            for &(point, c) in &block.states {
                for r in 0..N {
                    add(row(r), self.x_offset[point] + r, c);
                }
            }
            for &(point, d) in &block.rates {
                let e = &evals[point];
                let k = tau * d;
                for r in 0..N {
                    let s = 1.0 / self.x_scale[r];
                    for j in 0..N {
                        add(
                            row(r),
                            self.x_offset[point] + j,
                            k * e.a[(r, j)] * s * self.x_scale[j],
                        );
                    }
                    for (node, weight) in self.excitation_nodes(point) {
                        if weight != 0.0 {
                            for i in 0..M {
                                add(
                                    row(r),
                                    self.u_offset[node] + i,
                                    k * weight * e.b[(r, i)] * s,
                                );
                            }
                        }
                    }
                    if let (true, Some(c)) = (block.timed, self.duration_column) {
                        add(row(r), c, d * e.rate[r] * s);
                    }
                }
                for i in 0..M {
                    let s = self.sigma_scale[i] / self.x_scale[2 + i];
                    add(row(2 + i), self.sigma_offset[point] + i, k * s);
                }
            }
        }
    }

    fn build_structure(&mut self) {
        let w = vec![0.5; self.variables];
        let evals = self.evaluate_all(&w, true);
        let mut positions = BTreeMap::new();
        let mut walked = Vec::new();
        self.assemble(&w, &evals, &mut |r, c, _| walked.push((r, c)));
        for &(r, c) in &walked {
            let n = positions.len();
            positions.entry((r, c)).or_insert(n);
        }
        // Entries numbered row by row, so the triplets come sorted.
        let order: BTreeMap<(usize, usize), usize> = positions
            .keys()
            .enumerate()
            .map(|(i, &key)| (key, i))
            .collect();
        self.sequence = walked.iter().map(|key| order[key]).collect();
        self.jacobian_rows = order.keys().map(|&(r, _)| r as i32).collect();
        self.jacobian_columns = order.keys().map(|&(_, c)| c as i32).collect();
    }

    /// The constraint Jacobian's sparsity: row and column of each entry (0-based).
    pub fn jacobian_structure(&self) -> (&[i32], &[i32]) {
        (&self.jacobian_rows, &self.jacobian_columns)
    }

    /// The constraint Jacobian's values, in the order of [`Self::jacobian_structure`].
    pub fn jacobian_values(&self, w: &[f64], values: &mut [f64]) {
        values.fill(0.0);
        let evals = self.evaluate_all(w, true);
        let mut next = 0;
        self.assemble(w, &evals, &mut |_, _, v| {
            values[self.sequence[next]] += v;
            next += 1;
        });
    }

    /// The integrand of the running cost at one point, without the jerk.
    fn running(&self, x: &[f64; N], u: &[f64; M]) -> f64 {
        let c = &self.problem.cost;
        (0..M)
            .map(|i| {
                let f = x[2 + i] / self.p.muscles[i].max_isometric_force;
                let a = x[2 + 2 * M + i];
                c.excitation * u[i] * u[i] + c.activation * a * a + c.tendon_force * f * f
            })
            .sum()
    }

    /// The NLP's objective: the cost times [`Self::set_cost_scale`]'s factor, plus the
    /// complementarity penalty.
    pub fn objective(&self, w: &[f64]) -> f64 {
        let penalty: f64 = (0..self.points).map(|p| self.complementarity(w, p)).sum();
        self.cost_scale * self.cost(w) + self.complementarity_weight * penalty
    }

    /// Scales the cost in the objective (to order one, so that IPOPT's tolerances mean the
    /// same for every cost) and with it the penalty's weight relative to the cost.
    pub fn set_cost_scale(&mut self, scale: f64) {
        self.cost_scale = scale;
    }

    /// Allows the slack rates σ, or holds them at 0 (every tendon taut, Ft ≥ 0).
    pub fn allow_slack(&mut self, allowed: bool) {
        self.slack_allowed = allowed;
    }

    /// Sets the complementarity penalty's weight ρ.
    pub fn set_complementarity_weight(&mut self, weight: f64) {
        self.complementarity_weight = weight;
    }

    /// The cost J: the running cost by the scheme's quadrature, the jerk by differences of
    /// θ̈ between points and the duration's price.
    pub fn cost(&self, w: &[f64]) -> f64 {
        let t = self.duration(w);
        let c = &self.problem.cost;
        let mut j = c.final_time * t;
        let mut previous_acceleration = None;
        for point in 0..self.points {
            let (x, u, _) = self.unpack(w, point);
            j += t * self.quadrature[point] * self.running(&x, &u);
            if c.jerk > 0.0 {
                let acceleration = self.evaluate(w, point, false).rate[1];
                if let Some(before) = previous_acceleration {
                    let d: f64 = acceleration - before;
                    j += c.jerk * d * d / self.spacing(t, point);
                }
                previous_acceleration = Some(acceleration);
            }
        }
        j
    }

    /// The time from the point before `point` to it, for the duration `t`.
    fn spacing(&self, t: f64, point: usize) -> f64 {
        t * (self.position[point] - self.position[point - 1])
    }

    /// Σ (σ/σ_nominal) Σ (Ft/Fo) at `point`, the forces summed over it and its neighbours.
    fn complementarity(&self, w: &[f64], point: usize) -> f64 {
        let so = self.sigma_offset[point];
        (0..M)
            .map(|i| {
                w[so + i]
                    * self
                        .neighbours(point)
                        .map(|q| w[self.x_offset[q] + 2 + i])
                        .sum::<f64>()
            })
            .sum()
    }

    /// The point and its neighbours: a slack rate at a point must find no force there nor at
    /// the points beside it. Complementarity at the point alone would let σ pump force into
    /// the next point through the defects (a tendon saw-toothing between 0 at the nodes and
    /// its load between them) at no penalty.
    fn neighbours(&self, point: usize) -> std::ops::RangeInclusive<usize> {
        point.saturating_sub(1)..=(point + 1).min(self.points - 1)
    }

    /// Each mesh interval's local error estimate: the largest residual ẋ − f of the
    /// scheme's interpolant (Hermite–Simpson: the Hermite cubic of the interval's ends, which
    /// passes through the midpoint; trapezoidal: the quadratic with the ends' slopes) between
    /// its collocation points, times the interval's length, relative to each state's nominal
    /// size.
    pub fn interval_errors(&self, w: &[f64]) -> Vec<f64> {
        let t = self.duration(w);
        let hs = self.problem.scheme == Scheme::HermiteSimpson;
        let step = if hs { 2 } else { 1 };
        let fractions: &[f64] = if hs { &[0.25, 0.75] } else { &[0.5] };
        (0..self.problem.intervals)
            .map(|interval| {
                let (a, b) = (step * interval, step * interval + step);
                let h = t * (self.position[b] - self.position[a]);
                let (xa, ua, sa) = self.unpack(w, a);
                let (xb, ub, sb) = self.unpack(w, b);
                let (fa, fb) = (self.rate(&xa, &ua, &sa), self.rate(&xb, &ub, &sb));
                let sm = if hs { self.unpack(w, a + 1).2 } else { sa };
                let mut largest = 0.0f64;
                for &s in fractions {
                    let (x, dx) = if hs {
                        hermite(&xa, &xb, &fa, &fb, h, s)
                    } else {
                        quadratic(&xa, &fa, &fb, h, s)
                    };
                    let u = std::array::from_fn(|i| ua[i] + s * (ub[i] - ua[i]));
                    let sigma = std::array::from_fn(|i| {
                        if !hs {
                            sa[i] + s * (sb[i] - sa[i])
                        } else if s < 0.5 {
                            sa[i] + 2.0 * s * (sm[i] - sa[i])
                        } else {
                            sm[i] + (2.0 * s - 1.0) * (sb[i] - sm[i])
                        }
                    });
                    let f = self.rate(&x, &u, &sigma);
                    for j in 0..N {
                        largest = largest.max((dx[j] - f[j]).abs() * h / self.x_scale[j]);
                    }
                }
                largest
            })
            .collect()
    }

    /// The smallest Ft/Fo over the muscles and points at `w`.
    pub fn smallest_relative_force(&self, w: &[f64]) -> f64 {
        (0..self.points)
            .flat_map(|p| (0..M).map(move |i| w[self.x_offset[p] + 2 + i]))
            .fold(f64::INFINITY, f64::min)
    }

    /// The largest (Ft/Fo)(σ/σ_nominal) at `w`, each point's slack rates against the forces
    /// at it and at its neighbours.
    pub fn complementarity_residual(&self, w: &[f64]) -> f64 {
        let mut largest = 0.0f64;
        for point in 0..self.points {
            let so = self.sigma_offset[point];
            for i in 0..M {
                for q in self.neighbours(point) {
                    largest = largest.max(w[self.x_offset[q] + 2 + i] * w[so + i]);
                }
            }
        }
        largest
    }

    /// The objective's gradient in the scaled variables.
    pub fn gradient(&self, w: &[f64], grad: &mut [f64]) {
        grad.fill(0.0);
        let t = self.duration(w);
        let c = self.problem.cost;
        let mut running_total = 0.0;
        for point in 0..self.points {
            let (x, u, _) = self.unpack(w, point);
            let q = t * self.quadrature[point];
            running_total += self.quadrature[point] * self.running(&x, &u);
            let xo = self.x_offset[point];
            for i in 0..M {
                let fo = self.p.muscles[i].max_isometric_force;
                grad[xo + 2 + i] += q * c.tendon_force * 2.0 * x[2 + i] / fo;
                grad[xo + 2 + 2 * M + i] += q * c.activation * 2.0 * x[2 + 2 * M + i];
                for (node, weight) in self.excitation_nodes(point) {
                    grad[self.u_offset[node] + i] += q * c.excitation * 2.0 * u[i] * weight;
                }
            }
        }
        let mut jerk_total = 0.0;
        if c.jerk > 0.0 {
            let evals = self.evaluate_all(w, true);
            for point in 1..self.points {
                let spacing = self.spacing(t, point);
                let d = evals[point].rate[1] - evals[point - 1].rate[1];
                jerk_total += c.jerk * d * d / spacing;
                let k = 2.0 * c.jerk * d / spacing;
                self.add_acceleration_gradient(&evals[point], point, k, grad);
                self.add_acceleration_gradient(&evals[point - 1], point - 1, -k, grad);
            }
        }
        if let Some(col) = self.duration_column {
            grad[col] += running_total + c.final_time - jerk_total / t;
        }
        for g in grad.iter_mut() {
            *g *= self.cost_scale;
        }
        for point in 0..self.points {
            let so = self.sigma_offset[point];
            for i in 0..M {
                for q in self.neighbours(point) {
                    let force = self.x_offset[q] + 2 + i;
                    grad[force] += self.complementarity_weight * w[so + i];
                    grad[so + i] += self.complementarity_weight * w[force];
                }
            }
        }
    }

    /// Adds k·∂θ̈/∂w at `point` to `grad`.
    fn add_acceleration_gradient(
        &self,
        e: &PointEval<N, M>,
        point: usize,
        k: f64,
        grad: &mut [f64],
    ) {
        for j in 0..N {
            grad[self.x_offset[point] + j] += k * e.a[(1, j)] * self.x_scale[j];
        }
        for (node, weight) in self.excitation_nodes(point) {
            for i in 0..M {
                grad[self.u_offset[node] + i] += k * weight * e.b[(1, i)];
            }
        }
    }
}

/// The Lagrangian's Hessian (exact IPOPT Newton steps instead of a quasi-Newton
/// approximation): the cost's second derivatives analytically, the dynamics' by central
/// differences of their analytic Jacobians (the transposed Jacobian–multiplier product), step
/// 1e-6 of each variable's nominal size, symmetrised. Lower triangle, variables of one
/// collocation point (its state and the excitations it is made of) per block, and the
/// duration's row when it is free. Not with a jerk cost, whose squared differences couple
/// neighbouring points: that takes the limited-memory approximation.
impl<const N: usize, const M: usize> Transcription<'_, N, M> {
    /// Whether the exact Hessian is available for this problem.
    pub fn has_hessian(&self) -> bool {
        self.problem.cost.jerk == 0.0
    }

    /// The variables of `point`'s block: its state, then the excitations of its nodes, with
    /// their weight in the point's excitation (1 for states).
    fn hessian_variables(&self, point: usize) -> Vec<(usize, f64)> {
        let mut v: Vec<(usize, f64)> = (0..N).map(|j| (self.x_offset[point] + j, 1.0)).collect();
        for (node, weight) in self.excitation_nodes(point) {
            if weight != 0.0 {
                v.extend((0..M).map(|i| (self.u_offset[node] + i, weight)));
            }
        }
        v
    }

    /// Multipliers of f at each point: μ_p (all blocks, τ included) and ν_p (timed blocks,
    /// without τ).
    fn rate_multipliers(&self, w: &[f64], lambda: &[f64]) -> (Vec<[f64; N]>, Vec<[f64; N]>) {
        let t = self.duration(w);
        let mut mu = vec![[0.0; N]; self.points];
        let mut nu = vec![[0.0; N]; self.points];
        for (b, block) in self.blocks.iter().enumerate() {
            for &(point, d) in &block.rates {
                for r in 0..N {
                    let l = lambda[b * N + r] * d / self.x_scale[r];
                    mu[point][r] += if block.timed { t * l } else { l };
                    if block.timed {
                        nu[point][r] += l;
                    }
                }
            }
        }
        (mu, nu)
    }

    /// Aᵀμ and Bᵀμ at point state `x` and excitation `u`, in scaled state units.
    fn transposed_product(&self, x: &[f64; N], u: [f64; M], mu: &[f64; N]) -> Vec<f64> {
        let (a, b) = jacobians(self.p, x, u, 0);
        let mut g = vec![0.0; N + M];
        for r in 0..N {
            for j in 0..N {
                g[j] += a[(r, j)] * mu[r] * self.x_scale[j];
            }
            for i in 0..M {
                g[N + i] += b[(r, i)] * mu[r];
            }
        }
        g
    }

    /// ∂(J(z)ᵀμ)/∂z over z = (x/x_nominal, u) by central differences, symmetrised.
    fn rate_hessian(&self, x: &[f64; N], u: &[f64; M], mu: &[f64; N]) -> Vec<f64> {
        let n = N + M;
        let mut h = vec![0.0; n * n];
        if mu.iter().all(|&m| m == 0.0) {
            return h;
        }
        for j in 0..n {
            let step = 1e-6;
            let shifted = |s: f64| {
                let (mut x, mut u) = (*x, *u);
                if j < N {
                    x[j] += s * self.x_scale[j];
                } else {
                    u[j - N] += s;
                }
                self.transposed_product(&x, u, mu)
            };
            let (plus, minus) = (shifted(step), shifted(-step));
            for i in 0..n {
                h[i * n + j] = (plus[i] - minus[i]) / (2.0 * step);
            }
        }
        for i in 0..n {
            for j in 0..i {
                let s = 0.5 * (h[i * n + j] + h[j * n + i]);
                h[i * n + j] = s;
                h[j * n + i] = s;
            }
        }
        h
    }

    /// Walks the Hessian's lower-triangle entries in a fixed order.
    fn assemble_hessian(
        &self,
        w: &[f64],
        objective_factor: f64,
        lambda: &[f64],
        add: &mut impl FnMut(usize, usize, f64),
    ) {
        let t = self.duration(w);
        let c = self.problem.cost;
        let (mu, nu) = self.rate_multipliers(w, lambda);
        let mut lower = |r: usize, k: usize, v: f64| add(r.max(k), r.min(k), v);
        for point in 0..self.points {
            let (x, u, _) = self.unpack(w, point);
            let vars = self.hessian_variables(point);
            let h = self.rate_hessian(&x, &u, &mu[point]);
            let n = N + M;
            let local = |v: usize| if v < N { v } else { N + (v - N) % M };
            // The running cost's curvature, per unit of the point's variables.
            let q = objective_factor * self.cost_scale * t * self.quadrature[point];
            let curvature = |v: usize| -> f64 {
                if v >= N {
                    2.0 * c.excitation
                } else if (2..2 + M).contains(&v) {
                    2.0 * c.tendon_force
                } else if v >= 2 + 2 * M {
                    2.0 * c.activation
                } else {
                    0.0
                }
            };
            for (a, &(va, wa)) in vars.iter().enumerate() {
                for (b, &(vb, wb)) in vars.iter().enumerate().take(a + 1) {
                    let (la, lb) = (local(a), local(b));
                    let mut v = wa * wb * h[la * n + lb];
                    if la == lb {
                        v += q * wa * wb * curvature(la);
                    }
                    lower(va, vb, v);
                }
            }
            for i in 0..M {
                for q in self.neighbours(point) {
                    lower(
                        self.x_offset[q] + 2 + i,
                        self.sigma_offset[point] + i,
                        objective_factor * self.complementarity_weight,
                    );
                }
            }
            if let Some(col) = self.duration_column {
                let g = self.transposed_product(&x, u, &nu[point]);
                for (a, &(va, wa)) in vars.iter().enumerate() {
                    let la = local(a);
                    let mut v = wa * g[la];
                    // ∂²(T q L)/∂T∂z = q ∂L/∂z.
                    let z = if la < N {
                        x[la] / self.x_scale[la]
                    } else {
                        u[la - N]
                    };
                    v += objective_factor
                        * self.cost_scale
                        * self.quadrature[point]
                        * curvature(la)
                        * wa
                        * z;
                    lower(col, va, v);
                }
                for i in 0..M {
                    // The slack rates enter the timed defects linearly, times τ.
                    let r = 2 + i;
                    let v = nu[point][r] * self.sigma_scale[i];
                    lower(col, self.sigma_offset[point] + i, v);
                }
            }
        }
    }

    /// The Hessian's sparsity (lower triangle, 0-based), if the problem has one.
    pub fn hessian_entries(&self) -> Option<(&[i32], &[i32])> {
        self.hessian
            .as_ref()
            .map(|(r, c, _)| (r.as_slice(), c.as_slice()))
    }

    /// The Hessian's sparsity and the walk's order, built once.
    fn hessian_structure(&self) -> (Vec<i32>, Vec<i32>, Vec<usize>) {
        let w = vec![0.5; self.variables];
        let lambda = vec![1.0; self.constraints()];
        let mut walked = Vec::new();
        self.assemble_hessian(&w, 1.0, &lambda, &mut |r, c, _| walked.push((r, c)));
        let keys: std::collections::BTreeSet<(usize, usize)> = walked.iter().copied().collect();
        let order: BTreeMap<(usize, usize), usize> =
            keys.iter().enumerate().map(|(i, &key)| (key, i)).collect();
        let sequence = walked.iter().map(|key| order[key]).collect();
        (
            order.keys().map(|&(r, _)| r as i32).collect(),
            order.keys().map(|&(_, c)| c as i32).collect(),
            sequence,
        )
    }

    /// The Hessian's values for the objective factor and the constraint multipliers, in the
    /// order of [`Self::hessian_entries`].
    pub fn hessian_values(
        &self,
        w: &[f64],
        objective_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) {
        let Some((_, _, sequence)) = &self.hessian else {
            return;
        };
        values.fill(0.0);
        let mut next = 0;
        self.assemble_hessian(w, objective_factor, lambda, &mut |_, _, v| {
            values[sequence[next]] += v;
            next += 1;
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::muscle_set::forearm;
    use crate::planning::problem::Cost;

    fn problem(scheme: Scheme, duration: Duration, cost: Cost) -> Problem {
        Problem {
            from: 0.0,
            to: -std::f64::consts::FRAC_PI_4,
            duration,
            cost,
            scheme,
            intervals: 4,
            tolerance: 1e-8,
        }
    }

    const FREE: Duration = Duration::Free {
        guess: 0.5,
        min: 0.2,
        max: 1.0,
    };

    fn every_cost() -> Cost {
        Cost {
            excitation: 1.0,
            activation: 0.3,
            tendon_force: 0.2,
            jerk: 1e-7,
            final_time: 0.01,
        }
    }

    /// Deterministic values of the size the variables take, within their bounds.
    fn sample(t: &Transcription<8, 2>) -> Vec<f64> {
        let mut seed = 12345u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut w = vec![0.0; t.variables()];
        for point in 0..t.points() {
            let x = [
                -0.8 * next(),
                2.0 * next() - 1.0,
                200.0 + 300.0 * next(),
                20.0 + 100.0 * next(),
                0.05 * (next() - 0.5),
                0.05 * (next() - 0.5),
                0.1 + 0.5 * next(),
                0.1 + 0.5 * next(),
            ];
            let u = [0.1 + 0.8 * next(), 0.1 + 0.8 * next()];
            let sigma = [1e3 * next(), 1e3 * next()];
            t.pack(&mut w, point, &x, &u, &sigma);
        }
        t.pack_duration(&mut w, 0.45);
        w
    }

    fn central(f: impl Fn(&[f64]) -> f64, w: &[f64], k: usize) -> f64 {
        let step = 1e-6 * w[k].abs().max(1e-2);
        let (mut plus, mut minus) = (w.to_vec(), w.to_vec());
        plus[k] += step;
        minus[k] -= step;
        (f(&plus) - f(&minus)) / (2.0 * step)
    }

    /// ∂f/∂w_k by central differences, step `relative` times |w_k| (at least 1e-2).
    fn central_column(
        f: impl Fn(&[f64]) -> Vec<f64>,
        w: &[f64],
        k: usize,
        relative: f64,
    ) -> Vec<f64> {
        let step = relative * w[k].abs().max(1e-2);
        let (mut plus, mut minus) = (w.to_vec(), w.to_vec());
        plus[k] += step;
        minus[k] -= step;
        let (fp, fm) = (f(&plus), f(&minus));
        fp.iter()
            .zip(&fm)
            .map(|(a, b)| (a - b) / (2.0 * step))
            .collect()
    }

    fn cases() -> Vec<Problem> {
        let mut v = vec![];
        for scheme in [Scheme::Trapezoidal, Scheme::HermiteSimpson] {
            for duration in [Duration::Fixed(0.5), FREE] {
                v.push(problem(scheme, duration, every_cost()));
            }
        }
        v
    }

    fn transcription(p: &Params<2>, problem: Problem) -> Transcription<'_, 8, 2> {
        let start = crate::control::linearize::state_vector(
            &crate::operating_point::operating_point(p, 0.0)
                .unwrap()
                .state,
        );
        let mut t = Transcription::new(p, problem, start);
        t.set_cost_scale(1e3);
        t
    }

    /// Relative agreement with a floor at `floor` times the largest entry.
    fn assert_close(analytic: &[f64], numeric: &[f64], tolerance: f64, what: &str) {
        let scale = numeric.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (k, (a, n)) in analytic.iter().zip(numeric).enumerate() {
            let error = (a - n).abs() / (n.abs() + 1e-6 * scale);
            assert!(
                error < tolerance,
                "{what}[{k}]: analytic {a}, differences {n}"
            );
        }
    }

    #[test]
    fn gradient_matches_finite_differences() {
        let p = forearm();
        for case in cases() {
            let t = transcription(p, case);
            let w = sample(&t);
            let mut grad = vec![0.0; t.variables()];
            t.gradient(&w, &mut grad);
            let numeric: Vec<f64> = (0..t.variables())
                .map(|k| central(|w| t.objective(w), &w, k))
                .collect();
            assert_close(&grad, &numeric, 1e-5, "gradient");
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let p = forearm();
        for case in cases() {
            let t = transcription(p, case);
            let w = sample(&t);
            let mut values = vec![0.0; t.jacobian_structure().0.len()];
            t.jacobian_values(&w, &mut values);
            let (rows, columns) = t.jacobian_structure();
            let mut dense = vec![0.0; t.constraints() * t.variables()];
            for ((&r, &c), v) in rows.iter().zip(columns).zip(&values) {
                dense[r as usize * t.variables() + c as usize] += v;
            }
            let constraints = |w: &[f64]| {
                let mut g = vec![0.0; t.constraints()];
                t.constraint_values(w, &mut g);
                g
            };
            for k in 0..t.variables() {
                let numeric = central_column(constraints, &w, k, 1e-6);
                let analytic: Vec<f64> = (0..t.constraints())
                    .map(|r| dense[r * t.variables() + k])
                    .collect();
                assert_close(&analytic, &numeric, 1e-5, &format!("jacobian column {k}"));
            }
        }
    }

    #[test]
    fn hessian_matches_finite_differences_of_the_lagrangian_gradient() {
        let p = forearm();
        let cost = Cost {
            jerk: 0.0,
            ..every_cost()
        };
        for scheme in [Scheme::Trapezoidal, Scheme::HermiteSimpson] {
            for duration in [Duration::Fixed(0.5), FREE] {
                let t = transcription(p, problem(scheme, duration, cost));
                let w = sample(&t);
                let lambda: Vec<f64> = (0..t.constraints())
                    .map(|r| ((r * 7919) % 13) as f64 / 13.0 - 0.4)
                    .collect();
                let sigma_f = 0.7;
                let lagrangian_gradient = |w: &[f64]| {
                    let mut g = vec![0.0; t.variables()];
                    t.gradient(w, &mut g);
                    g.iter_mut().for_each(|g| *g *= sigma_f);
                    let mut values = vec![0.0; t.jacobian_structure().0.len()];
                    t.jacobian_values(w, &mut values);
                    let (rows, columns) = t.jacobian_structure();
                    for ((&r, &c), v) in rows.iter().zip(columns).zip(&values) {
                        g[c as usize] += lambda[r as usize] * v;
                    }
                    g
                };
                let (rows, columns) = t.hessian_entries().expect("no jerk: exact Hessian");
                let mut values = vec![0.0; rows.len()];
                t.hessian_values(&w, sigma_f, &lambda, &mut values);
                let n = t.variables();
                let mut dense = vec![0.0; n * n];
                for ((&r, &c), v) in rows.iter().zip(columns).zip(&values) {
                    assert!(r >= c, "lower triangle");
                    dense[r as usize * n + c as usize] += v;
                    if r != c {
                        dense[c as usize * n + r as usize] += v;
                    }
                }
                for k in 0..n {
                    let numeric = central_column(lagrangian_gradient, &w, k, 1e-5);
                    let analytic: Vec<f64> = (0..n).map(|r| dense[r * n + k]).collect();
                    assert_close(&analytic, &numeric, 1e-4, &format!("hessian column {k}"));
                }
            }
        }
    }

    #[test]
    fn an_equilibrium_held_satisfies_every_defect() {
        let p = forearm();
        let op = crate::operating_point::operating_point(p, 0.0).unwrap();
        let x: [f64; 8] = crate::control::linearize::state_vector(&op.state);
        for scheme in [Scheme::Trapezoidal, Scheme::HermiteSimpson] {
            let mut case = problem(scheme, Duration::Fixed(0.5), Cost::default());
            case.to = 0.0;
            let t = Transcription::<8, 2>::new(p, case, x);
            let mut w = vec![0.0; t.variables()];
            for point in 0..t.points() {
                t.pack(&mut w, point, &x, &op.excitation, &[0.0; 2]);
            }
            let mut g = vec![0.0; t.constraints()];
            t.constraint_values(&w, &mut g);
            let worst = g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(worst < 1e-12, "{scheme:?}: largest defect {worst}");
            // ∫Σu² dt of constant excitations.
            let expected = 0.5 * op.excitation.iter().map(|u| u * u).sum::<f64>();
            assert!((t.cost(&w) - expected).abs() < 1e-15 * expected.max(1.0));
        }
    }

    #[test]
    fn simpson_integrates_the_squared_linear_excitation_exactly() {
        let p = forearm();
        let x = [0.0; 8];
        for (scheme, exact) in [(Scheme::HermiteSimpson, true), (Scheme::Trapezoidal, false)] {
            let t = Transcription::<8, 2>::new(
                p,
                problem(scheme, Duration::Fixed(0.5), Cost::default()),
                x,
            );
            let mut w = vec![0.0; t.variables()];
            let times = t.times(&w);
            for (point, &time) in times.iter().enumerate() {
                let u = time / 0.5;
                t.pack(&mut w, point, &x, &[u, 0.0], &[0.0; 2]);
            }
            // ∫0^T (t/T)² dt = T/3; the trapezoid overestimates by T h²/(6 T²)·… = T/(6K²).
            let error = t.cost(&w) - 0.5 / 3.0;
            if exact {
                assert!(error.abs() < 1e-15, "{error}");
            } else {
                assert!((error - 0.5 / (6.0 * 16.0)).abs() < 1e-15, "{error}");
            }
        }
    }
}
