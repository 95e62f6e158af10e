//! The LQR strategies of Chapter VIII and the feedback law u = un − K (x̂ − xn), for any
//! muscle set.
//!
//! Minimise ∫ zᵀQz + vᵀRv, z = x − xn, v = u − un, R = r·diag(R1 … RM); K = R⁻¹BᵀP with P
//! the stabilising solution of AᵀP + PA − PBR⁻¹BᵀP + Q = 0. The strategies choose Q
//! (simulation.m): joint position Q(1,1) = 1/π; muscle length Q(1,1) = Σ ri(0)²/0.2 (the
//! thesis's (r1(0)² + r2(0)²)/0.2); full state Q = CᵀC.

use super::linearize::{InputMatrix, Linearization, StateMatrix, linearize};
use super::riccati::{RiccatiError, solve_care};
use crate::formulation::{ForceVelocity, ForearmSystem, Formulation, Inputs};
use crate::integrator::{Mode, OdeSystem};
use crate::operating_point::{OperatingPointError, operating_point};
use crate::params::Params;
use nalgebra::{DMatrix, SMatrix, SVector};
use std::f64::consts::PI;
use thiserror::Error;

/// The gain matrix K, M × N (2 × 8 for the forearm).
pub type Gain<const N: usize = 8, const M: usize = 2> = SMatrix<f64, M, N>;

/// The three feedback strategies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Strategy {
    JointPosition,
    MuscleLength,
    FullState,
}

impl Strategy {
    pub const ALL: [Self; 3] = [Self::JointPosition, Self::MuscleLength, Self::FullState];

    /// The name of the controller FMU's parameter `strategy`.
    pub fn name(self) -> &'static str {
        match self {
            Self::JointPosition => "joint_position",
            Self::MuscleLength => "muscle_length",
            Self::FullState => "full_state",
        }
    }

    /// The state weight Q for the linear model `lin` of the plant `p`.
    pub fn state_weight<const N: usize, const M: usize>(
        self,
        p: &Params<M>,
        lin: &Linearization<N, M>,
    ) -> StateMatrix<N> {
        let mut q = StateMatrix::<N>::zeros();
        match self {
            Self::JointPosition => q[(0, 0)] = 1.0 / PI,
            Self::MuscleLength => {
                let mut sum = 0.0;
                for i in 0..M {
                    let r = p.geometry(i, 0.0).moment_arm;
                    sum += r * r;
                }
                q[(0, 0)] = sum / 0.2;
            }
            Self::FullState => q = lin.c.transpose() * lin.c,
        }
        q
    }
}

/// The weights of the input cost: R = r·diag(R1 … RM).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputWeights<const M: usize = 2> {
    pub r: f64,
    /// R1 … RM, one per muscle.
    pub muscle: [f64; M],
}

impl Default for InputWeights {
    /// The thesis's r = 0.01, R1 = 100, R2 = 150.
    fn default() -> Self {
        Self {
            r: 0.01,
            muscle: [100.0, 150.0],
        }
    }
}

impl<const M: usize> InputWeights<M> {
    /// r = 0.01 and every Ri = `weight`.
    pub fn uniform(weight: f64) -> Self {
        Self {
            r: 0.01,
            muscle: [weight; M],
        }
    }
}

/// Why a controller could not be designed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    #[error("no operating point: {0}")]
    OperatingPoint(#[from] OperatingPointError),
    #[error("input weights {0}: all must be finite and positive")]
    Weights(String),
    #[error("no stabilising LQR gain: {0}")]
    Riccati(#[from] RiccatiError),
    #[error("integral_weight = {0}: it must be finite and positive")]
    IntegralWeight(f64),
}

/// An LQR design at an operating point, made by [`design`]; its fields are the design's
/// results, to read (the law uses C⁻¹ of `linearization` as designed).
#[derive(Debug, Clone, PartialEq)]
pub struct Design<const N: usize = 8, const M: usize = 2> {
    pub strategy: Strategy,
    pub weights: InputWeights<M>,
    pub linearization: Linearization<N, M>,
    pub gain: Gain<N, M>,
    /// The gain of the angle error's integral ξ = ∫(θ − θr) dt, zero without integral action
    /// (u = un − K (x − xn) − Kξ ξ).
    pub integral_gain: [f64; M],
    /// The largest real part of the eigenvalues of A − BK (of the augmented loop with integral
    /// action).
    pub closed_loop_abscissa: f64,
    /// C⁻¹, formed once: the controller FMU reconstructs x̂ from y at every read of u.
    output_inverse: StateMatrix<N>,
}

/// Designs the controller holding the limb at `angle` for the plant `p`.
pub fn design<const N: usize, const M: usize>(
    p: &Params<M>,
    angle: f64,
    strategy: Strategy,
    weights: InputWeights<M>,
) -> Result<Design<N, M>, DesignError> {
    design_with(p, angle, strategy, weights, None)
}

/// [`design`], with integral action when `integral_weight` is given: the LQI design of
/// [`super::lqi::integral_gains`] with that weight.
pub fn design_with<const N: usize, const M: usize>(
    p: &Params<M>,
    angle: f64,
    strategy: Strategy,
    weights: InputWeights<M>,
    integral_weight: Option<f64>,
) -> Result<Design<N, M>, DesignError> {
    let lin: Linearization<N, M> = linearize(p, &operating_point(p, angle)?);
    let q = strategy.state_weight(p, &lin);
    let (gain, integral_gain, closed_loop_abscissa) = match integral_weight {
        None => {
            let (gain, abscissa) = optimal_gain(&lin.a, &lin.b, &q, weights)?;
            (gain, [0.0; M], abscissa)
        }
        Some(w) => super::lqi::integral_gains(&lin.a, &lin.b, &q, weights, w)?,
    };
    let output_inverse = DMatrix::from_column_slice(N, N, lin.c.as_slice())
        .lu()
        .try_inverse()
        .map(|inverse| StateMatrix::<N>::from_column_slice(inverse.as_slice()))
        .expect("C is invertible (block triangular with a non-zero diagonal)");
    Ok(Design {
        strategy,
        weights,
        gain,
        integral_gain,
        closed_loop_abscissa,
        linearization: lin,
        output_inverse,
    })
}

/// The LQR gain K = R⁻¹BᵀP of the linear model (A, B) under the state weight Q and the input
/// weights, with the largest real part of the eigenvalues of A − BK.
pub fn optimal_gain<const N: usize, const M: usize>(
    a: &StateMatrix<N>,
    b: &InputMatrix<N, M>,
    q: &StateMatrix<N>,
    weights: InputWeights<M>,
) -> Result<(Gain<N, M>, f64), DesignError> {
    let weight = input_weight(weights)?;
    let dynamic = |m: &[f64], rows, cols| DMatrix::from_column_slice(rows, cols, m);
    let solution = solve_care(
        &dynamic(a.as_slice(), N, N),
        &dynamic(b.as_slice(), N, M),
        &dynamic(q.as_slice(), N, N),
        &weight,
    )?;
    Ok((
        Gain::from_column_slice(solution.gain.as_slice()),
        solution.closed_loop_abscissa,
    ))
}

/// The input weight R = r·diag(R1 … RM), checked.
pub(super) fn input_weight<const M: usize>(
    weights: InputWeights<M>,
) -> Result<DMatrix<f64>, DesignError> {
    let InputWeights { r, muscle } = weights;
    if !std::iter::once(r)
        .chain(muscle)
        .all(|w| w.is_finite() && w > 0.0)
    {
        return Err(DesignError::Weights(describe(&weights)));
    }
    Ok(DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        M,
        muscle.iter().map(|w| r * w),
    )))
}

/// `r = …, R1 = …, R2 = …` as the thesis names the weights.
fn describe<const M: usize>(weights: &InputWeights<M>) -> String {
    let mut text = format!("r = {}", weights.r);
    for (i, w) in weights.muscle.iter().enumerate() {
        text += &format!(", R{} = {w}", i + 1);
    }
    text
}

/// Excitation bounds: u is clamped to [min, max] (excitation cannot be negative).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    pub min: f64,
    pub max: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self { min: 0.0, max: 1.0 }
    }
}

impl<const N: usize, const M: usize> Design<N, M> {
    /// The state estimate x̂ = C⁻¹ y from the proprioceptor signals.
    pub fn reconstruct(&self, y: &[f64; N]) -> [f64; N] {
        (self.output_inverse * SVector::from(*y)).into()
    }

    /// u = un − K (x − xn), clamped to `limits`, for the force–velocity state `x`.
    pub fn control(&self, x: &[f64; N], limits: Limits) -> [f64; M] {
        let lin = &self.linearization;
        let z = SVector::from(*x) - SVector::from(lin.x);
        let v = self.gain * z;
        std::array::from_fn(|i| (lin.u[i] - v[i]).clamp(limits.min, limits.max))
    }
}

/// The plant under continuous state feedback, as one ODE in the force–velocity states.
pub struct ClosedLoop<'a, const N: usize = 8, const M: usize = 2> {
    pub params: &'a Params<M>,
    pub design: &'a Design<N, M>,
    pub limits: Limits,
}

impl<const N: usize, const M: usize> ClosedLoop<'_, N, M> {
    fn plant(&self, x: &[f64; N]) -> ForearmSystem<'_, ForceVelocity, M> {
        ForearmSystem {
            params: self.params,
            inputs: Inputs {
                excitation: self.design.control(x, self.limits),
                external_moment: 0.0,
            },
            formulation: ForceVelocity,
        }
    }
}

impl<const N: usize, const M: usize> OdeSystem<N> for ClosedLoop<'_, N, M> {
    fn derivative(&self, t: f64, x: &[f64; N], mode: Mode) -> [f64; N] {
        self.plant(x).derivative(t, x, mode)
    }

    fn next_mode(&self, t: f64, x: &[f64; N], mode: Mode) -> Mode {
        self.plant(x).next_mode(t, x, mode)
    }
}

/// The thesis's perturbation z0 of Figures 8.11–8.14 (linsimulation.m): 0.2 rad, +30 N in
/// each tendon, and biceps activation +0.2.
pub const PERTURBATION: [f64; 8] = [0.2, 0.0, 30.0, 30.0, 0.0, 0.0, 0.2, 0.0];

/// The nominal state plus `scale` times [`PERTURBATION`].
pub fn perturbed(design: &Design, scale: f64) -> [f64; 8] {
    std::array::from_fn(|i| design.linearization.x[i] + scale * PERTURBATION[i])
}

/// The force–velocity formulation's nominal state sizes (for tolerances and scaling).
pub fn nominal<const N: usize, const M: usize>(p: &Params<M>) -> [f64; N] {
    <ForceVelocity as Formulation<N, M>>::nominal(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrator::{Integrator, Settings};

    #[test]
    fn every_strategy_stabilises_the_linear_model() {
        let p = Params::default();
        for strategy in Strategy::ALL {
            let d: Design = design(&p, 0.0, strategy, InputWeights::default()).unwrap();
            assert!(d.closed_loop_abscissa < 0.0, "{strategy:?}");
            assert!(d.gain.iter().all(|k| k.is_finite()));
        }
    }

    #[test]
    fn the_gain_sweep_stabilises_over_r_in_0_1() {
        // Figures 8.1–8.10 sweep r over (0, 1]: every design stabilises, and a cheaper
        // excitation (smaller r) buys larger gains.
        let p = Params::default();
        let rs: Vec<f64> = (0..=12)
            .map(|k| 10f64.powf(-3.0 + 0.25 * k as f64))
            .collect();
        for strategy in Strategy::ALL {
            let norms: Vec<f64> = rs
                .iter()
                .map(|&r| {
                    let weights = InputWeights {
                        r,
                        ..InputWeights::default()
                    };
                    let d: Design = design(&p, 0.0, strategy, weights).unwrap();
                    assert!(d.closed_loop_abscissa < 0.0, "{strategy:?} at r = {r}");
                    d.gain.norm()
                })
                .collect();
            for pair in norms.windows(2) {
                assert!(pair[1] < pair[0], "{strategy:?}: |K| {norms:?}");
            }
        }
    }

    #[test]
    fn bad_weights_are_a_named_error() {
        let p = Params::default();
        let weights = InputWeights {
            r: 0.0,
            ..InputWeights::default()
        };
        let err = design::<8, 2>(&p, 0.0, Strategy::FullState, weights).unwrap_err();
        assert!(err.to_string().contains("r = 0"), "{err}");
    }

    #[test]
    fn the_nonlinear_closed_loop_returns_to_the_operating_point() {
        let p = Params::default();
        for strategy in Strategy::ALL {
            let d: Design = design(&p, 0.0, strategy, InputWeights::default()).unwrap();
            let system = ClosedLoop {
                params: &p,
                design: &d,
                limits: Limits::default(),
            };
            let x0 = perturbed(&d, 1.0);
            let settings = Settings {
                rtol: 1e-8,
                atol: nominal(&p).map(|n| 1e-10 * n),
                ..Settings::default()
            };
            let mut integrator = Integrator::new(0.0, x0, system.next_mode(0.0, &x0, 0), settings);
            integrator.advance_to(&system, 3.0).unwrap();
            // The criterion: |θ| < 1e-3 rad and |Ft1 − Ft1n| < 0.5 N by 3 s
            // (measured: 2e-14 rad, 7.5e-7 rad for the full-state strategy).
            let x = integrator.state();
            assert!(x[0].abs() < 1e-3, "{strategy:?}: θ = {}", x[0]);
            let force = x[2] - d.linearization.x[2];
            assert!(force.abs() < 0.5, "{strategy:?}: Ft1 − Ft1n = {force}");
        }
    }
}
