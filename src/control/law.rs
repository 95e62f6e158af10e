//! The controller's law at one point: u = un − K (x̂ − x*) − Kξ ξ within [u_min, u_max],
//! x* the operating state with the reference's angle and velocity, ξ = ∫(θ − θr) dt; and the
//! conditional integration that keeps ξ from winding up where the excitations saturate.

use super::lqr::{Design, Gain, Limits};
use nalgebra::SVector;

/// Where the law holds the limb and its gains: a design's, or a schedule's interpolation.
#[derive(Debug, Clone, PartialEq)]
pub struct Law<const N: usize, const M: usize> {
    pub x_op: [f64; N],
    pub u_op: [f64; M],
    pub gain: Gain<N, M>,
    pub integral_gain: [f64; M],
}

/// A reference to follow: θr (rad) and θ̇r (rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    pub angle: f64,
    pub velocity: f64,
}

/// The law's excitations before and after the limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excitation<const M: usize> {
    pub applied: [f64; M],
    pub unsaturated: [f64; M],
}

impl<const N: usize, const M: usize> Law<N, M> {
    pub fn of(design: &Design<N, M>) -> Self {
        Self {
            x_op: design.linearization.x,
            u_op: design.linearization.u,
            gain: design.gain,
            integral_gain: design.integral_gain,
        }
    }

    /// The target x*: the operating state, with θ and θ̇ of `reference` when there is one.
    pub fn target(&self, reference: Option<Reference>) -> [f64; N] {
        let mut x = self.x_op;
        if let Some(r) = reference {
            x[0] = r.angle;
            x[1] = r.velocity;
        }
        x
    }

    /// u = un − K (x − x*) − Kξ ξ, and the same clamped to `limits`.
    pub fn excitation(
        &self,
        x: &[f64; N],
        reference: Option<Reference>,
        integral: f64,
        limits: Limits,
    ) -> Excitation<M> {
        self.about(x, (&self.target(reference), &self.u_op), integral, limits)
    }

    /// u = um − K (x − xm) − Kξ ξ: the law about a model's state xm and excitation um (the
    /// model-following design of [`super::internal_model`]), clamped to `limits`.
    pub fn about(
        &self,
        x: &[f64; N],
        model: (&[f64; N], &[f64; M]),
        integral: f64,
        limits: Limits,
    ) -> Excitation<M> {
        let z = SVector::from(*x) - SVector::from(*model.0);
        let v = self.gain * z;
        let unsaturated: [f64; M] =
            std::array::from_fn(|i| model.1[i] - v[i] - self.integral_gain[i] * integral);
        Excitation {
            applied: unsaturated.map(|u| u.clamp(limits.min, limits.max)),
            unsaturated,
        }
    }

    /// Whether ξ may grow by `error` (θ − θr) now: not when every excitation it moves is held
    /// at a limit that the growth would push it further beyond (conditional integration).
    pub fn integrates(&self, excitation: &Excitation<M>, error: f64, limits: Limits) -> bool {
        (0..M).any(|i| {
            let push = -self.integral_gain[i] * error;
            let u = excitation.unsaturated[i];
            push != 0.0 && !((u >= limits.max && push > 0.0) || (u <= limits.min && push < 0.0))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::lqr::{InputWeights, Strategy, design, design_with};
    use crate::params::Params;

    #[test]
    fn without_reference_and_integral_the_law_is_the_designs() {
        let p = Params::default();
        let d = design::<8, 2>(&p, 0.0, Strategy::FullState, InputWeights::default()).unwrap();
        let mut x = d.linearization.x;
        x[0] += 0.1;
        x[3] += 7.0;
        let law = Law::of(&d);
        let u = law.excitation(&x, None, 0.0, Limits::default());
        assert_eq!(u.applied, d.control(&x, Limits::default()));
    }

    #[test]
    fn the_reference_shifts_the_angle_and_velocity_targets_only() {
        let p = Params::default();
        let d = design::<8, 2>(&p, 0.0, Strategy::FullState, InputWeights::default()).unwrap();
        let law = Law::of(&d);
        let reference = Reference {
            angle: -0.3,
            velocity: 1.5,
        };
        let target = law.target(Some(reference));
        assert_eq!(target[..2], [-0.3, 1.5]);
        assert_eq!(target[2..], d.linearization.x[2..]);
        // At the target the law gives the operating excitation.
        let u = law.excitation(&target, Some(reference), 0.0, Limits::default());
        assert_eq!(u.unsaturated, d.linearization.u);
    }

    #[test]
    fn integration_stops_only_when_every_excitation_it_moves_is_saturated_that_way() {
        let p = Params::default();
        let d = design_with::<8, 2>(
            &p,
            0.0,
            Strategy::FullState,
            InputWeights::default(),
            Some(10.0),
        )
        .unwrap();
        let law = Law::of(&d);
        let limits = Limits::default();
        let [k1, k2] = law.integral_gain;
        assert!(k1 < 0.0 && k2 > 0.0, "{k1}, {k2}");
        // θ > θr: the integral raises u1 and lowers u2.
        let both = |u1, u2| Excitation {
            applied: [u1, u2],
            unsaturated: [u1, u2],
        };
        assert!(law.integrates(&both(0.5, 0.5), 0.1, limits));
        assert!(law.integrates(&both(0.5, -0.2), 0.1, limits));
        assert!(!law.integrates(&both(1.3, -0.2), 0.1, limits));
        // The other way the same saturations release it.
        assert!(law.integrates(&both(1.3, -0.2), -0.1, limits));
    }
}
