//! Gain scheduling (the thesis's future work 9.1): designs on a grid of angles, each entry
//! of the law (xn, un, K, Kξ) interpolated between them by a cubic spline, so that the
//! gains are twice continuously differentiable in the reference angle; the operating point
//! itself through a finer grid of its own.

use super::law::Law;
use super::linearize::state_vector;
use super::lqr::{DesignError, InputWeights, Strategy, design_with};
use crate::operating_point::operating_point;
use crate::params::Params;

/// Designs of a grid of angles and the splines through them.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule<const N: usize, const M: usize> {
    /// The grid, evenly spaced, ascending.
    pub angles: Vec<f64>,
    /// The law of each grid angle.
    pub laws: Vec<Law<N, M>>,
    /// Every entry of the laws ([`flatten`]) through the grid.
    gains: Spline,
    /// The operating state and excitation through a grid [`REFINEMENT`] times finer: they
    /// steepen towards the flexion stop, and an operating point is cheap beside a design.
    operating: Spline,
}

/// How many times finer the operating point's grid is than the designs'.
pub const REFINEMENT: usize = 8;

/// A cubic spline of vectors over an evenly spaced grid.
#[derive(Debug, Clone, PartialEq)]
struct Spline {
    start: f64,
    step: f64,
    values: Vec<Vec<f64>>,
    curvature: Vec<Vec<f64>>,
}

impl Spline {
    fn new(start: f64, step: f64, values: Vec<Vec<f64>>) -> Self {
        Self {
            curvature: curvature(&values, step),
            start,
            step,
            values,
        }
    }

    /// The spline at `x`, inside the grid.
    fn at(&self, x: f64) -> Vec<f64> {
        let (n, h) = (self.values.len(), self.step);
        let j = (((x - self.start) / h).floor().max(0.0) as usize).min(n - 2);
        let b = ((x - (self.start + h * j as f64)) / h).clamp(0.0, 1.0);
        let a = 1.0 - b;
        let (y0, y1) = (&self.values[j], &self.values[j + 1]);
        let (m0, m1) = (&self.curvature[j], &self.curvature[j + 1]);
        (0..y0.len())
            .map(|e| {
                a * y0[e]
                    + b * y1[e]
                    + ((a * a * a - a) * m0[e] + (b * b * b - b) * m1[e]) * h * h / 6.0
            })
            .collect()
    }
}

/// The controller FMU's default grid: 43 angles 0.05 rad apart over [−0.85, 1.25] rad,
/// inside the nominal forearm's operating range [−1.004, 1.707] rad, where the operating
/// point changes smoothly enough for the spline (it steepens at the passive flexion stop
/// and where the triceps takes over near hanging).
pub const DEFAULT_GRID: Grid = Grid {
    min: -0.85,
    max: 1.25,
    points: 43,
};

/// The largest grid the controller FMU offers (its calculated parameters have room for it).
pub const MAX_POINTS: usize = 48;

/// The grid's design settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub min: f64,
    pub max: f64,
    pub points: usize,
}

impl Grid {
    /// The grid's angles, `points` of them from `min` to `max`.
    pub fn angles(&self) -> Vec<f64> {
        let step = (self.max - self.min) / (self.points - 1) as f64;
        (0..self.points)
            .map(|j| {
                if j + 1 == self.points {
                    self.max
                } else {
                    self.min + step * j as f64
                }
            })
            .collect()
    }
}

/// Why no schedule could be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScheduleError {
    #[error("the grid needs min < max and at least 2 points, not [{min}, {max}] with {points}")]
    Grid { min: f64, max: f64, points: usize },
    #[error("at the grid angle {angle} rad: {error}")]
    Design { angle: f64, error: DesignError },
}

/// The entries of a law in one order: xn, un, K (column-major), Kξ.
fn flatten<const N: usize, const M: usize>(law: &Law<N, M>) -> Vec<f64> {
    let mut v = Vec::with_capacity(N + 2 * M + M * N);
    v.extend_from_slice(&law.x_op);
    v.extend_from_slice(&law.u_op);
    v.extend_from_slice(law.gain.as_slice());
    v.extend_from_slice(&law.integral_gain);
    v
}

fn unflatten<const N: usize, const M: usize>(v: &[f64]) -> Law<N, M> {
    let gain = &v[N + M..N + M + M * N];
    Law {
        x_op: std::array::from_fn(|k| v[k]),
        u_op: std::array::from_fn(|i| v[N + i]),
        gain: super::lqr::Gain::<N, M>::from_column_slice(gain),
        integral_gain: std::array::from_fn(|i| v[N + M + M * N + i]),
    }
}

impl<const N: usize, const M: usize> Schedule<N, M> {
    /// Designs the law at every angle of `grid`, with integral action if `integral_weight`.
    pub fn design(
        p: &Params<M>,
        strategy: Strategy,
        weights: InputWeights<M>,
        integral_weight: Option<f64>,
        grid: Grid,
    ) -> Result<Self, ScheduleError> {
        if !(grid.min < grid.max
            && grid.points >= 2
            && grid.min.is_finite()
            && grid.max.is_finite())
        {
            return Err(ScheduleError::Grid {
                min: grid.min,
                max: grid.max,
                points: grid.points,
            });
        }
        let angles = grid.angles();
        let laws = angles
            .iter()
            .map(|&angle| {
                design_with(p, angle, strategy, weights, integral_weight)
                    .map(|d| Law::of(&d))
                    .map_err(|error| ScheduleError::Design { angle, error })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let h = angles[1] - angles[0];
        let fine = Grid {
            points: (grid.points - 1) * REFINEMENT + 1,
            ..grid
        };
        let operating = fine
            .angles()
            .iter()
            .map(|&angle| {
                let op = operating_point(p, angle).map_err(|e| ScheduleError::Design {
                    angle,
                    error: e.into(),
                })?;
                let x: [f64; N] = state_vector(&op.state);
                Ok([&x[..], &op.excitation[..]].concat())
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            gains: Spline::new(angles[0], h, laws.iter().map(flatten).collect()),
            operating: Spline::new(angles[0], h / REFINEMENT as f64, operating),
            angles,
            laws,
        })
    }

    /// The angles the schedule covers.
    pub fn range(&self) -> (f64, f64) {
        (self.angles[0], self.angles[self.angles.len() - 1])
    }

    /// The law at `angle`, which must lie in [`Self::range`] (the caller clamps it).
    pub fn at(&self, angle: f64) -> Law<N, M> {
        let n = self.angles.len();
        let h = self.angles[1] - self.angles[0];
        let j = (((angle - self.angles[0]) / h).floor().max(0.0) as usize).min(n - 2);
        // At a grid angle, its own design exactly.
        for k in [j, j + 1] {
            if angle == self.angles[k] {
                return self.laws[k].clone();
            }
        }
        let mut law: Law<N, M> = unflatten(&self.gains.at(angle));
        let operating = self.operating.at(angle);
        law.x_op = std::array::from_fn(|k| operating[k]);
        law.u_op = std::array::from_fn(|i| operating[N + i]);
        law
    }
}

/// The second derivatives m of the cubic spline through `values` (one vector per grid point)
/// on a grid of spacing `h`: m_{j−1} + 4 m_j + m_{j+1} = 6 (y_{j−1} − 2 y_j + y_{j+1}) / h²
/// inside, with parabolic run-out at the ends (m₀ = m₁, mₙ = mₙ₋₁: the end intervals are
/// parabolas, where a natural spline's m = 0 would be wrong for the operating point's
/// curvature near the flexion stop), solved by the Thomas algorithm.
fn curvature(values: &[Vec<f64>], h: f64) -> Vec<Vec<f64>> {
    let n = values.len();
    let width = values[0].len();
    let mut m = vec![vec![0.0; width]; n];
    if n < 3 {
        return m;
    }
    // Forward sweep on the interior rows 1 … n−2 (diagonal 4, off-diagonals 1; the run-out
    // adds m₀ = m₁ and mₙ = mₙ₋₁ to the first and last diagonal).
    let mut diagonal = vec![4.0; n];
    diagonal[1] += 1.0;
    diagonal[n - 2] += 1.0;
    let mut rhs: Vec<Vec<f64>> = (0..n)
        .map(|j| {
            if j == 0 || j == n - 1 {
                vec![0.0; width]
            } else {
                (0..width)
                    .map(|e| {
                        6.0 * (values[j - 1][e] - 2.0 * values[j][e] + values[j + 1][e]) / (h * h)
                    })
                    .collect()
            }
        })
        .collect();
    for j in 2..n - 1 {
        let factor = 1.0 / diagonal[j - 1];
        diagonal[j] -= factor;
        let (before, after) = rhs.split_at_mut(j);
        for (r, p) in after[0].iter_mut().zip(&before[j - 1]) {
            *r -= factor * p;
        }
    }
    for j in (1..n - 1).rev() {
        for e in 0..width {
            let next = if j + 1 == n - 1 { 0.0 } else { m[j + 1][e] };
            m[j][e] = (rhs[j][e] - next) / diagonal[j];
        }
    }
    m[0] = m[1].clone();
    m[n - 1] = m[n - 2].clone();
    m
}

/// The angles around `from` at which the plant `p` has an operating point: the interval,
/// to within `tolerance`, found by stepping out from `from` by 0.01 rad and bisecting at
/// the first angle without one (the passive flexion stop and the limits of the excitations
/// bound it). None if `from` itself has none.
pub fn operating_range<const M: usize>(
    p: &Params<M>,
    from: f64,
    tolerance: f64,
) -> Option<(f64, f64)> {
    let holds =
        |angle: f64| angle.abs() <= std::f64::consts::PI && operating_point(p, angle).is_ok();
    if !holds(from) {
        return None;
    }
    let edge = |direction: f64| {
        let mut inside = from;
        loop {
            let next = inside + direction * 0.01;
            if !holds(next) {
                let mut outside = next;
                while (outside - inside).abs() > tolerance {
                    let mid = 0.5 * (inside + outside);
                    if holds(mid) {
                        inside = mid;
                    } else {
                        outside = mid;
                    }
                }
                return inside;
            }
            inside = next;
        }
    };
    Some((edge(-1.0), edge(1.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_spline_meets_the_designs_at_the_grid_and_between_it_closely() {
        let p = Params::default();
        let s: Schedule<8, 2> = Schedule::design(
            &p,
            Strategy::FullState,
            InputWeights::default(),
            Some(10.0),
            DEFAULT_GRID,
        )
        .unwrap();
        for (angle, law) in s.angles.iter().zip(&s.laws) {
            assert_eq!(&s.at(*angle), law);
        }
        // Half-way between grid points, against a design made there, relative to the
        // largest entry (the biceps tendon force): the operating point steepens towards the
        // passive flexion stop, so the error grows from 1e-9 near θ = 0 to 1.1e-4 in the
        // grid's first interval (measured; 1.8e-2 there with the operating point on the
        // designs' grid, before REFINEMENT).
        let h = s.angles[1] - s.angles[0];
        for (j, pair) in s.angles.windows(2).enumerate() {
            let angle = 0.5 * (pair[0] + pair[1]);
            let direct = Law::of(
                &design_with::<8, 2>(
                    &p,
                    angle,
                    Strategy::FullState,
                    InputWeights::default(),
                    Some(10.0),
                )
                .unwrap(),
            );
            let (a, b) = (flatten(&s.at(angle)), flatten(&direct));
            let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let worst = a
                .iter()
                .zip(&b)
                .map(|(x, y)| (x - y).abs() / scale)
                .fold(0.0, f64::max);
            let bound = if (-0.5..=1.0).contains(&angle) {
                2e-7
            } else {
                2e-4
            };
            assert!(worst < bound, "{angle} (interval {j}, h = {h}): {worst:e}");
        }
    }

    #[test]
    fn the_spline_reproduces_a_cubic_inside() {
        // A natural spline is exact for a straight line and second-order accurate
        // otherwise: for y = x³ on 41 points the error halves twice per halving of h.
        let error = |points: usize| {
            let h = 2.0 / (points - 1) as f64;
            let xs: Vec<f64> = (0..points).map(|j| -1.0 + h * j as f64).collect();
            let values: Vec<Vec<f64>> = xs.iter().map(|x| vec![x * x * x, 2.0 * x]).collect();
            let m = curvature(&values, h);
            // Evaluate at the middle of each interval around x = 0.
            let j = points / 2;
            let (a, b) = (0.5, 0.5);
            let y = a * values[j][0]
                + b * values[j + 1][0]
                + ((a * a * a - a) * m[j][0] + (b * b * b - b) * m[j + 1][0]) * h * h / 6.0;
            let x = xs[j] + 0.5 * h;
            let line = a * values[j][1] + b * values[j + 1][1];
            assert!((line - 2.0 * x).abs() < 1e-14);
            (y - x * x * x).abs()
        };
        let (coarse, fine) = (error(21), error(41));
        assert!(fine < coarse / 3.5, "{coarse} → {fine}");
    }

    #[test]
    fn the_forearm_has_operating_points_from_deep_flexion_to_near_hanging() {
        // Measured: [−1.0042, 1.7069] rad with the thesis's geometry (the biceps saturates
        // against the passive flexion stop; past 1.707 rad no activations in [0, 1] hold),
        // [−0.9446, 1.6915] rad with the consistent one (its full biceps activation holds
        // −0.945 rad: docs/reproduction.md's erratum).
        let (low, high) = operating_range(&Params::default(), 0.0, 1e-4).unwrap();
        assert!(
            (low + 1.0042).abs() < 1e-3 && (high - 1.7069).abs() < 1e-3,
            "[{low}, {high}]"
        );
        let mut p = Params::default();
        p.options.geometry = crate::geometry::GeometryKind::Consistent;
        let (low, high) = operating_range(&p, 0.0, 1e-4).unwrap();
        assert!(
            (low + 0.9446).abs() < 1e-3 && (high - 1.6915).abs() < 1e-3,
            "[{low}, {high}]"
        );
    }

    #[test]
    fn a_bad_grid_is_named() {
        let p = Params::default();
        let grid = Grid {
            min: 0.5,
            max: 0.5,
            points: 3,
        };
        let err =
            Schedule::<8, 2>::design(&p, Strategy::FullState, InputWeights::default(), None, grid)
                .unwrap_err();
        assert!(err.to_string().contains("[0.5, 0.5]"), "{err}");
    }
}
