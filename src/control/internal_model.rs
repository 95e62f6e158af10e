//! The controller's internal model of the nominal closed loop (a two-degree-of-freedom,
//! model-following design): the plant's equations with the controller's own parameters,
//! started at the first signals' state and driven by the law without integral action (state
//! xm, excitation um), its excitation held over each communication step as the master holds
//! the real one. The real law acts about it, u = um − K (x̂ − xm) − Kξ ξ with ξ = ∫(θ − θm),
//! and the deviation's dynamics are then the LQI design's own: an arm the model predicts
//! responds as without integral action, and ξ gathers only what the model does not predict
//! (a load, a different arm).

use super::law::{Law, Reference};
use super::lqr::{Limits, nominal};
use crate::formulation::{ForceVelocity, ForearmSystem, Inputs};
use crate::integrator::{IntegrationError, Integrator, Mode, OdeSystem, Settings};
use crate::params::Params;

/// The model's state: the force–velocity state and the tendons' mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InternalModel<const N: usize> {
    pub x: [f64; N],
    pub mode: Mode,
}

/// Tolerances two orders below the plant FMU's default rtol = 1e-6, so that the model's own
/// error stays well below any mismatch it is there to reveal.
fn settings<const N: usize, const M: usize>(p: &Params<M>) -> Settings<N> {
    Settings {
        rtol: 1e-8,
        atol: nominal::<N, M>(p).map(|n| 1e-10 * n),
        ..Settings::default()
    }
}

impl<const N: usize> InternalModel<N> {
    /// The model at the state `x`.
    pub fn start<const M: usize>(p: &Params<M>, t: f64, x: [f64; N]) -> Self {
        let system = held(p, [0.0; M]);
        Self {
            x,
            mode: system.next_mode(t, &x, 0),
        }
    }

    /// Advances the model from `t` to `t_end` under the law's excitation at its state, held.
    pub fn advance<const M: usize>(
        &mut self,
        p: &Params<M>,
        law: &Law<N, M>,
        reference: Option<Reference>,
        limits: Limits,
        (t, t_end): (f64, f64),
    ) -> Result<(), IntegrationError> {
        let u = law.excitation(&self.x, reference, 0.0, limits).applied;
        let system = held(p, u);
        let mut integrator = Integrator::new(t, self.x, self.mode, settings(p));
        integrator.advance_to(&system, t_end)?;
        self.x = *integrator.state();
        self.mode = integrator.mode();
        Ok(())
    }
}

fn held<const M: usize>(
    p: &Params<M>,
    excitation: [f64; M],
) -> ForearmSystem<'_, ForceVelocity, M> {
    ForearmSystem {
        params: p,
        inputs: Inputs {
            excitation,
            external_moment: 0.0,
        },
        formulation: ForceVelocity,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::lqr::{InputWeights, PERTURBATION, Strategy, design};

    #[test]
    fn the_model_follows_the_sampled_nominal_loop() {
        // Against the plant's equations integrated here step by step with the same held law
        // and an independent integrator setting (rtol 1e-10): the model's state after 1 s of
        // 1 ms steps from the thesis's perturbation.
        let p = Params::default();
        let d = design::<8, 2>(&p, 0.0, Strategy::FullState, InputWeights::default()).unwrap();
        let law = Law::of(&d);
        let limits = Limits::default();
        let x0: [f64; 8] = std::array::from_fn(|k| d.linearization.x[k] + PERTURBATION[k]);
        let mut model = InternalModel::start(&p, 0.0, x0);
        let mut x = x0;
        let fine = Settings {
            rtol: 1e-10,
            atol: nominal::<8, 2>(&p).map(|n| 1e-12 * n),
            ..Settings::default()
        };
        let mut mode = held(&p, [0.0; 2]).next_mode(0.0, &x, 0);
        for k in 0..1000 {
            let (t, t_end) = (k as f64 * 1e-3, (k + 1) as f64 * 1e-3);
            model.advance(&p, &law, None, limits, (t, t_end)).unwrap();
            let system = held(&p, law.excitation(&x, None, 0.0, limits).applied);
            let mut integrator = Integrator::new(t, x, mode, fine);
            integrator.advance_to(&system, t_end).unwrap();
            x = *integrator.state();
            mode = integrator.mode();
        }
        let scale = nominal::<8, 2>(&p);
        for k in 0..8 {
            assert!(
                (model.x[k] - x[k]).abs() < 1e-6 * scale[k],
                "state {k}: {} vs {}",
                model.x[k],
                x[k]
            );
        }
        // And it has returned towards the operating point, as the loop does.
        assert!((model.x[0] - d.linearization.x[0]).abs() < 0.01);
    }
}
