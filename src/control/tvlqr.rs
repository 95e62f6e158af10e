//! The time-varying LQR along a planned movement (issue 17): the gains K(t) that minimise
//! ∫ zᵀQz + vᵀRv about the plan, z = x − x_d(t), v = u − u_d(t), for the linearisation along
//! it.
//!
//! The plan's intervals are cut into equal steps of at most [`STEP`]; over each step the
//! linear model is the Jacobians at the plan's interpolated state and excitation at the step's
//! middle (slack tendons, Ft ≤ 0, in the slack mode), held with a zero-order hold
//! ([`super::delay::discretize`]: z⁺ = Φ z + Γ v), and the discrete Riccati recursion with the
//! cost of one step, Q h and R h,
//!
//! ```text
//! K = (R h + ΓᵀPΓ)⁻¹ ΓᵀPΦ,   P ← Q h + KᵀRhK + (Φ − ΓK)ᵀ P (Φ − ΓK)   (Joseph form)
//! ```
//!
//! runs backward from the infinite-horizon design's P at the plan's end state (the continuous
//! CARE there: the end is held at rest). As h → 0 the discrete design tends to the continuous
//! one; at [`STEP`] the stationary gains differ from it by the tests' measured first-order
//! amount.
//!
//! With integral action the state is augmented by ξ = ∫(θ − θ_d) dt, ξ̇ = e₁ᵀz, weighted
//! w·Q(1,1) as in [`super::lqi`], and the recursion starts from the LQI's P at the end: the
//! gains are [K(t), Kξ(t)].

use super::delay::discretize;
use super::linearize::{Linearization, jacobians, state_vector};
use super::lqr::{DesignError, Gain, InputWeights, Strategy, input_weight};
use super::riccati::solve_care;
use crate::formulation::{PhysicalState, slack_bit};
use crate::integrator::Mode;
use crate::movement::Movement;
use crate::params::Params;
use crate::sensors::output_matrix;
use nalgebra::DMatrix;
use thiserror::Error;

/// The longest step of the discretisation, s: a quarter of the masters' 1 ms communication
/// step, so that the gains do not depend on how the plan's rows are spaced.
pub const STEP: f64 = 2.5e-4;

/// The longest plan designed for, s: 240 000 steps of [`STEP`] (about 4 s of design time
/// for the forearm, 30 s for elbow6, measured; a movement lasts seconds).
pub const MAX_SPAN: f64 = 60.0;

/// The gains at the plan's rows (the last the infinite-horizon design's at its end).
#[derive(Debug, Clone, PartialEq)]
pub struct Gains<const N: usize, const M: usize> {
    pub time: Vec<f64>,
    pub gain: Vec<Gain<N, M>>,
    /// Kξ at each row (zero without integral action).
    pub integral: Vec<[f64; M]>,
}

/// Why no time-varying design exists along a plan.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TvlqrError {
    #[error("the plan's end state (t = {time} s) admits no infinite-horizon design: {source}")]
    End { time: f64, source: DesignError },
    #[error("the plan's linearisation at t = {time} s is not finite")]
    NotFinite { time: f64 },
    #[error("the plan spans {span:.6e} s: at most {MAX_SPAN} s are designed for")]
    Span { span: f64 },
    #[error(
        "the Riccati recursion broke down at t = {time} s (R h + ΓᵀPΓ is not positive definite)"
    )]
    Breakdown { time: f64 },
}

impl<const N: usize, const M: usize> Gains<N, M> {
    /// K and Kξ at `t`, interpolated linearly between rows and held outside them.
    pub fn at(&self, t: f64) -> (Gain<N, M>, [f64; M]) {
        let n = self.time.len();
        let k = self.time.partition_point(|&s| s <= t).clamp(1, n - 1);
        let (t0, t1) = (self.time[k - 1], self.time[k]);
        let w = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        let (a, b) = (&self.integral[k - 1], &self.integral[k]);
        (
            self.gain[k - 1] + (self.gain[k] - self.gain[k - 1]) * w,
            std::array::from_fn(|i| a[i] + (b[i] - a[i]) * w),
        )
    }
}

/// The slack mode of a plan's state: the tendons that carry no force.
fn mode<const M: usize>(s: &PhysicalState<M>) -> Mode {
    (0..M)
        .filter(|&i| s.tendon_force[i] <= 0.0)
        .fold(0, |m, i| m | slack_bit(i))
}

/// `m`, with integral action bordered by `extra` zero rows and columns.
fn dynamic<const R: usize, const C: usize>(
    m: &nalgebra::SMatrix<f64, R, C>,
    (rows, columns): (usize, usize),
) -> DMatrix<f64> {
    let mut d = DMatrix::zeros(R + rows, C + columns);
    d.view_mut((0, 0), (R, C)).copy_from(m);
    d
}

/// A, B of `lin`, augmented by ξ̇ = θ − θ_d when `integral`.
fn augmented<const N: usize, const M: usize>(
    lin: &Linearization<N, M>,
    integral: bool,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let extra = usize::from(integral);
    let mut a = dynamic(&lin.a, (extra, extra));
    if integral {
        a[(N, 0)] = 1.0;
    }
    (a, dynamic(&lin.b, (extra, 0)))
}

/// The linear model of `p` at the plan's excitation `u` and state `s` (time `t`, for errors).
fn linear_model<const N: usize, const M: usize>(
    p: &Params<M>,
    (u, s): ([f64; M], PhysicalState<M>),
    t: f64,
    mode: Mode,
) -> Result<Linearization<N, M>, TvlqrError> {
    let x = state_vector::<N, M>(&s);
    let (a, b) = jacobians(p, &x, u, mode);
    if !(a.iter().chain(b.iter()).all(|v| v.is_finite())) {
        return Err(TvlqrError::NotFinite { time: t });
    }
    Ok(Linearization {
        a,
        b,
        c: output_matrix(p),
        x,
        u,
    })
}

/// The time-varying LQR of the plant `p` along `plan` under the weights of `strategy` and
/// `weights`, with integral action of relative weight `integral_weight` if given,
/// discretised at steps of at most `step`.
pub fn design<const N: usize, const M: usize>(
    p: &Params<M>,
    plan: &Movement<M>,
    (strategy, weights, integral_weight): (Strategy, InputWeights<M>, Option<f64>),
    step: f64,
) -> Result<Gains<N, M>, TvlqrError> {
    let rows = plan.time.len();
    let end = plan.time[rows - 1];
    let span = end - plan.time[0];
    if span > MAX_SPAN {
        return Err(TvlqrError::Span { span });
    }
    let last = (plan.excitation[rows - 1], plan.state[rows - 1]);
    // The end held at rest is designed taut, as the controller's posture designs are: in the
    // slack mode a slack tendon's held force would be an uncontrollable mode.
    let lin = linear_model::<N, M>(p, last, end, 0)?;
    let integral = integral_weight.is_some();
    let extra = usize::from(integral);
    let state_weight = strategy.state_weight(p, &lin);
    let mut q = dynamic(&state_weight, (extra, extra));
    let at_end = |source| TvlqrError::End { time: end, source };
    if let Some(w) = integral_weight {
        q[(N, N)] = w * state_weight[(0, 0)];
        if !(q[(N, N)].is_finite() && q[(N, N)] > 0.0) {
            return Err(at_end(DesignError::IntegralWeight(w)));
        }
    }
    let r = input_weight(weights).map_err(at_end)?;
    let (a, b) = augmented(&lin, integral);
    let care = solve_care(&a, &b, &q, &r).map_err(|e| at_end(DesignError::from(e)))?;
    let split = |k: &DMatrix<f64>| -> (Gain<N, M>, [f64; M]) {
        (
            Gain::from_fn(|i, j| k[(i, j)]),
            std::array::from_fn(|i| if integral { k[(i, N)] } else { 0.0 }),
        )
    };
    let (end_gain, end_integral) = split(&care.gain);
    let mut gain = vec![end_gain; rows];
    let mut integral_gain = vec![end_integral; rows];
    let mut pm = care.p;
    for k in (0..rows - 1).rev() {
        let (t0, t1) = (plan.time[k], plan.time[k + 1]);
        // Rounding must not cut an interval of a whole number of steps into one more.
        let steps = ((t1 - t0) / step - 1e-9).ceil().max(1.0) as usize;
        let h = (t1 - t0) / steps as f64;
        let (qh, rh) = (&q * h, &r * h);
        for s in (0..steps).rev() {
            let t = t0 + (s as f64 + 0.5) * h;
            let row = plan.at(t);
            let lin = linear_model::<N, M>(p, row, t, mode(&row.1))?;
            let (a, b) = augmented(&lin, integral);
            let (phi, gamma) = discretize(&a, &b, h);
            let gp = gamma.tr_mul(&pm);
            let cholesky = (&rh + &gp * &gamma)
                .cholesky()
                .ok_or(TvlqrError::Breakdown { time: t })?;
            let kk = cholesky.solve(&(&gp * &phi));
            let closed = &phi - &gamma * &kk;
            let next = &qh + kk.tr_mul(&(&rh * &kk)) + closed.tr_mul(&(&pm * &closed));
            pm = (&next + next.transpose()) * 0.5;
            if s == 0 {
                (gain[k], integral_gain[k]) = split(&kk);
            }
        }
        if !pm.iter().all(|v| v.is_finite()) {
            return Err(TvlqrError::NotFinite { time: t0 });
        }
    }
    Ok(Gains {
        time: plan.time.clone(),
        gain,
        integral: integral_gain,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::lqi::integral_gains;
    use crate::control::lqr::{design as stationary, design_with, optimal_gain};
    use crate::operating_point::operating_point;

    /// A "plan" that holds the operating point at `angle` for `duration` s, rows `spacing`
    /// apart.
    fn hold(p: &Params<2>, angle: f64, duration: f64, spacing: f64) -> Movement<2> {
        let op = operating_point(p, angle).unwrap();
        let rows = (duration / spacing).round() as usize + 1;
        Movement {
            time: (0..rows).map(|k| k as f64 * spacing).collect(),
            excitation: vec![op.excitation; rows],
            state: vec![op.state; rows],
        }
    }

    fn relative(a: &Gain<8, 2>, b: &Gain<8, 2>) -> f64 {
        (a - b).norm() / b.norm()
    }

    /// The stationary gain of the discretised system at step h: the fixed point of the same
    /// recursion, reached on a long horizon, checked against the continuous design's gain
    /// with an error that falls in proportion to h (a first-order discretisation: 5.2 % at
    /// 1 ms, 2.6 % at 0.5 ms for the thesis's full-state design, whose fast tendon and fibre
    /// modes the zero-order hold sees first).
    #[test]
    fn a_held_posture_gives_the_stationary_gain_within_first_order_of_the_continuous_one() {
        let p = Params::default();
        let weights = InputWeights::default();
        let continuous = stationary::<8, 2>(&p, 0.0, Strategy::FullState, weights).unwrap();
        let gains = |h: f64| {
            design::<8, 2>(
                &p,
                &hold(&p, 0.0, 5.0, 0.01),
                (Strategy::FullState, weights, None),
                h,
            )
            .unwrap()
        };
        let (coarse, fine) = (gains(1e-3), gains(5e-4));
        let e_coarse = relative(&coarse.gain[0], &continuous.gain);
        let e_fine = relative(&fine.gain[0], &continuous.gain);
        // Converged: 5 s before the end the slowest closed-loop mode (−3.2/s) has decayed
        // e^(−2·3.2·5) ≈ 1e-14 of the way, and neighbouring rows agree.
        assert!(relative(&fine.gain[0], &fine.gain[1]) < 1e-9);
        let ratio = e_coarse / e_fine;
        assert!((1.8..2.2).contains(&ratio), "{e_coarse:e} / {e_fine:e}");
        // The last row is the infinite-horizon design itself.
        assert!(relative(&fine.gain[500], &continuous.gain) < 1e-9);
    }

    /// At [`STEP`] the stationary gain is that of the continuous design to within the
    /// first-order error measured above, extrapolated: e(h) ≈ e(1 ms) · h / 1 ms.
    #[test]
    fn at_the_design_step_the_gains_match_the_continuous_design() {
        let p = Params::default();
        for strategy in Strategy::ALL {
            let weights = InputWeights::default();
            let continuous = stationary::<8, 2>(&p, -0.5, strategy, weights).unwrap();
            let plan = hold(&p, -0.5, 1.0, 0.005);
            let coarse = design::<8, 2>(&p, &plan, (strategy, weights, None), 1e-3).unwrap();
            let at_step = design::<8, 2>(&p, &plan, (strategy, weights, None), STEP).unwrap();
            let bound = 1.2 * relative(&coarse.gain[0], &continuous.gain) * STEP / 1e-3;
            let e = relative(&at_step.gain[0], &continuous.gain);
            assert!(e < bound, "{strategy:?}: {e:e} against {bound:e}");
        }
    }

    /// Near the end the gains leave the stationary value for the terminal one smoothly,
    /// and between rows they are interpolated.
    #[test]
    fn gains_interpolate_between_rows_and_hold_outside() {
        let p = Params::default();
        let plan = hold(&p, 0.0, 0.05, 0.01);
        let weights = InputWeights::default();
        let g = design::<8, 2>(
            &p,
            &plan,
            (Strategy::JointPosition, weights, Some(10.0)),
            STEP,
        )
        .unwrap();
        assert_eq!(g.gain.len(), plan.time.len());
        let (mid, mid_integral) = g.at(0.015);
        assert!(relative(&mid, &((g.gain[1] + g.gain[2]) * 0.5)) < 1e-12);
        let (a, b) = (g.integral[1][0], g.integral[2][0]);
        assert!((mid_integral[0] - (a + b) / 2.0).abs() <= 1e-12 * a.abs());
        assert_eq!(g.at(-1.0), (g.gain[0], g.integral[0]));
        assert_eq!(g.at(1.0), (g.gain[5], g.integral[5]));
    }

    /// The recursion starts from the end's continuous design, whatever the plan before:
    /// the gain of the last row is the CARE's at the end state, computed independently by
    /// [`optimal_gain`] on the plant's own linearisation there.
    #[test]
    fn the_last_gain_is_the_end_postures_infinite_horizon_design() {
        let p = Params::default();
        let start = operating_point(&p, 0.0).unwrap();
        let end = operating_point(&p, -0.7).unwrap();
        let plan = Movement {
            time: vec![0.0, 0.1, 0.3],
            excitation: vec![start.excitation, end.excitation, end.excitation],
            state: vec![start.state, end.state, end.state],
        };
        let weights = InputWeights::default();
        let g = design::<8, 2>(&p, &plan, (Strategy::MuscleLength, weights, None), STEP).unwrap();
        let lin = crate::control::linearize::linearize::<8, 2>(&p, &end);
        let q = Strategy::MuscleLength.state_weight(&p, &lin);
        let (expected, _) = optimal_gain(&lin.a, &lin.b, &q, weights).unwrap();
        assert!(relative(&g.gain[2], &expected) < 1e-12);
        assert_eq!(g.integral[2], [0.0; 2]);
        assert!(g.gain.iter().all(|k| k.iter().all(|v| v.is_finite())));
        // With integral action the end is the LQI design of super::lqi.
        let g = design::<8, 2>(
            &p,
            &plan,
            (Strategy::MuscleLength, weights, Some(30.0)),
            STEP,
        )
        .unwrap();
        let (k, k_xi, _) = integral_gains(&lin.a, &lin.b, &q, weights, 30.0).unwrap();
        assert!(relative(&g.gain[2], &k) < 1e-12);
        for (got, expected) in g.integral[2].iter().zip(k_xi) {
            assert!((got - expected).abs() <= 1e-12 * expected.abs());
        }
    }

    /// A plan longer than [`MAX_SPAN`] is refused before any design work.
    #[test]
    fn a_plan_longer_than_the_limit_is_refused() {
        let p = Params::default();
        let mut plan = hold(&p, 0.0, 0.01, 0.01);
        plan.time[1] = 2.0 * MAX_SPAN;
        let weights = InputWeights::default();
        let e = design::<8, 2>(&p, &plan, (Strategy::FullState, weights, None), STEP).unwrap_err();
        assert_eq!(
            e,
            TvlqrError::Span {
                span: 2.0 * MAX_SPAN
            }
        );
    }

    /// With integral action a held posture's gains converge, as without, to within the
    /// discretisation's first-order error of the continuous LQI design's [K, Kξ].
    #[test]
    fn with_integral_action_a_held_posture_gives_the_lqi_gains() {
        let p = Params::default();
        let weights = InputWeights::default();
        let plan = hold(&p, 0.0, 5.0, 0.01);
        let continuous =
            design_with::<8, 2>(&p, 0.0, Strategy::FullState, weights, Some(1000.0)).unwrap();
        let error = |h: f64| {
            let g =
                design::<8, 2>(&p, &plan, (Strategy::FullState, weights, Some(1000.0)), h).unwrap();
            let k_xi = nalgebra::Vector2::from(g.integral[0]);
            let expected = nalgebra::Vector2::from(continuous.integral_gain);
            (
                relative(&g.gain[0], &continuous.gain),
                (k_xi - expected).norm() / expected.norm(),
            )
        };
        let (coarse, fine) = (error(1e-3), error(5e-4));
        for (c, f) in [(coarse.0, fine.0), (coarse.1, fine.1)] {
            assert!((1.8..2.2).contains(&(c / f)), "{c:e} / {f:e}");
        }
    }
}
