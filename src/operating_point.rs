//! The operating point (6.29)–(6.31): the forearm held still at an angle by the biceps alone.
//!
//! With θ̇ = l̇m = 0 and a2 = u2 = 0, the unknowns z = [Ft1, Ft2, a1, u1] solve
//!
//! - torque balance: m g (l − c) cos θ + Mw g l cos θ − r1 Ft1 − r2 Ft2 + Mp(θ, 0) = 0;
//! - fibre force balances: Ft_i = Fm_i(ltm_i(θ) − lt_i(Ft_i), 0, a_i) for both groups;
//! - activation equilibrium: da1/dt(a1, u1) = 0,
//!
//! by Newton's method with the analytic Jacobian.

use crate::Muscle;
use crate::activation::{
    activation_rate, activation_rate_d_activation, activation_rate_d_excitation,
};
use crate::formulation::PhysicalState;
use crate::geometry::geometry;
use crate::joint::passive_moment;
use crate::limb::gravity_moment;
use crate::muscle::{fiber_force, force_length};
use crate::params::{InvalidValue, Params};
use crate::tendon;
use nalgebra::{Matrix4, Vector4};
use thiserror::Error;

/// An equilibrium of the forearm with its holding excitation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatingPoint {
    pub state: PhysicalState,
    /// Excitations [u1, u2] that hold it.
    pub excitation: [f64; 2],
    /// Newton iterations used.
    pub iterations: usize,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum OperatingPointError {
    #[error(transparent)]
    Invalid(#[from] InvalidValue),
    #[error("no equilibrium at θ = {angle} rad: {reason}")]
    NoEquilibrium { angle: f64, reason: String },
}

const MAX_ITERATIONS: usize = 50;

/// Residuals and Jacobian of the equilibrium conditions at z = [Ft1, Ft2, a1, u1].
fn residual(p: &Params, theta: f64, z: &Vector4<f64>) -> (Vector4<f64>, Matrix4<f64>) {
    let (gravity, _) = gravity_moment(p, theta);
    let (passive, _, _) = passive_moment(theta, 0.0);
    let g = Muscle::ALL.map(|m| geometry(m, theta));
    let activation = [z[2], 0.0];
    let mut r = Vector4::zeros();
    let mut j = Matrix4::zeros();
    r[0] = gravity + passive - g[0].moment_arm * z[0] - g[1].moment_arm * z[1];
    j[(0, 0)] = -g[0].moment_arm;
    j[(0, 1)] = -g[1].moment_arm;
    for m in Muscle::ALL {
        let i = m.index();
        let mp = p.muscle(m);
        let ft = z[i];
        let lm =
            g[i].path_length - tendon::length(ft, mp.tendon_slack_length, mp.max_isometric_force);
        let fiber = fiber_force(mp, p.options.passive_force_units, lm, 0.0, activation[i]);
        // dlm/dFt = −1/Kt(Ft).
        let kt = tendon::stiffness(ft, mp.tendon_slack_length, mp.max_isometric_force);
        r[1 + i] = ft - fiber.total;
        j[(1 + i, i)] = 1.0 + fiber.d_length / kt;
        if m == Muscle::Biceps {
            j[(1, 2)] = -fiber.d_activation;
        }
    }
    r[3] = activation_rate(&p.biceps, z[2], z[3]);
    j[(3, 2)] = activation_rate_d_activation(&p.biceps, z[3]);
    j[(3, 3)] = activation_rate_d_excitation(&p.biceps, z[2]);
    (r, j)
}

/// The equilibrium at the angle `theta` (rad) for the parameters `p` (hand mass included).
pub fn operating_point(p: &Params, theta: f64) -> Result<OperatingPoint, OperatingPointError> {
    p.validate()?;
    if !theta.is_finite() {
        return Err(InvalidValue::new("operating_angle", theta, "must be finite").into());
    }
    let no = |reason: String| OperatingPointError::NoEquilibrium {
        angle: theta,
        reason,
    };
    // Start from the biceps carrying the whole load at its geometric fibre length.
    let (gravity, _) = gravity_moment(p, theta);
    let (passive, _, _) = passive_moment(theta, 0.0);
    let biceps = geometry(Muscle::Biceps, theta);
    let ft1 = (gravity + passive) / biceps.moment_arm;
    let l1 = (biceps.path_length - p.biceps.tendon_slack_length) / p.biceps.optimal_length;
    let (fl1, _) = force_length(l1);
    let a1 = if fl1 > 0.0 {
        (ft1 / (p.biceps.max_isometric_force * fl1)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let mut z = Vector4::new(ft1.max(0.0), 0.0, a1, 0.0);
    let scale = Vector4::new(
        p.biceps.max_isometric_force,
        p.triceps.max_isometric_force,
        1.0,
        1.0,
    );
    for iteration in 1..=MAX_ITERATIONS {
        let (r, j) = residual(p, theta, &z);
        let step = j
            .lu()
            .solve(&r)
            .ok_or_else(|| no("the equilibrium conditions are singular".into()))?;
        z -= step;
        // Tendon forces below −a·Fo have no tendon length; keep the iterate where it has one.
        for i in 0..2 {
            let floor = -0.5 * tendon::EXP_SCALE * scale[i];
            z[i] = z[i].max(floor);
        }
        if !z.iter().all(|v| v.is_finite()) {
            return Err(no("Newton's method diverged".into()));
        }
        let converged = (0..4).all(|i| step[i].abs() <= 1e-13 * (z[i].abs() + 1e-3 * scale[i]));
        if converged {
            return accept(p, theta, &z, iteration).map_err(no);
        }
    }
    Err(no(format!(
        "Newton's method did not converge in {MAX_ITERATIONS} iterations"
    )))
}

/// Checks that the solution is physical and builds the operating point.
fn accept(
    p: &Params,
    theta: f64,
    z: &Vector4<f64>,
    iterations: usize,
) -> Result<OperatingPoint, String> {
    let (ft1, ft2, a1, u1) = (z[0], z[1], z[2], z[3]);
    if ft1 < 0.0 || ft2 < 0.0 {
        return Err(format!(
            "the balance needs a pushing tendon (Ft1 = {ft1} N, Ft2 = {ft2} N): the biceps \
             cannot hold this angle with the triceps relaxed"
        ));
    }
    if !(0.0..1.0).contains(&a1) || !(0.0..=1.0).contains(&u1) {
        return Err(format!(
            "holding it takes a biceps activation of {a1} (excitation {u1}), outside [0, 1)"
        ));
    }
    let state = PhysicalState::from_tendon_forces(p, theta, 0.0, [ft1, ft2], [0.0; 2], [a1, 0.0]);
    let l1 = state.fiber_length[0] / p.biceps.optimal_length;
    if force_length(l1).0 <= 0.0 && a1 > 0.0 {
        return Err(format!(
            "the biceps fibre is at {l1} lo, outside its force–length range (0.5, 1.5)"
        ));
    }
    Ok(OperatingPoint {
        state,
        excitation: [u1, 0.0],
        iterations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulation::{ForceVelocity, ForearmSystem, Formulation, Inputs};
    use crate::integrator::OdeSystem;
    use crate::test_support::assert_close;
    use crate::thesis;

    const PRINTED_FT1: f64 = thesis::NOMINAL_TENDON_FORCE[0];
    const PRINTED_FT2: f64 = thesis::NOMINAL_TENDON_FORCE[1];
    const PRINTED_A1: f64 = thesis::NOMINAL_ACTIVATION;
    const PRINTED_U1: f64 = thesis::NOMINAL_EXCITATION;

    #[test]
    fn reproduces_the_printed_operating_point() {
        let p = Params::default();
        let op = operating_point(&p, 0.0).unwrap();
        assert!(op.iterations < 10);
        // The printed Ft2 is 0.3 % below what the equations give (a loose tolerance in the
        // thesis's solver; model.md).
        assert_close(op.state.tendon_force[1], PRINTED_FT2, 1e-2);
        assert_close(op.state.tendon_force[1], 0.005813, 1e-3);
        // That error reaches Ft1 through the torque balance, ΔFt1 = −r2 ΔFt2 / r1
        // = 6.6e-6 N (1.35e-7 relative), and a1, u1 in proportion: within 2e-7 relative.
        let r = |m| geometry(m, 0.0).moment_arm;
        let shift =
            -r(Muscle::Triceps) * (op.state.tendon_force[1] - PRINTED_FT2) / r(Muscle::Biceps);
        assert_close(op.state.tendon_force[0] - shift, PRINTED_FT1, 1e-9);
        assert_close(op.state.tendon_force[0], PRINTED_FT1, 2e-7);
        assert_close(op.state.activation[0], PRINTED_A1, 2e-7);
        assert_close(op.excitation[0], PRINTED_U1, 2e-7);
    }

    #[test]
    fn with_the_printed_triceps_force_ft1_a1_u1_agree_to_1e_7() {
        // Pin Ft2 at the printed value and solve the remaining balances directly, not by
        // Newton: the thesis's Ft1, a1 and u1 then follow to 1e-7 relative.
        let p = Params::default();
        let r = |m| geometry(m, 0.0).moment_arm;
        let (gravity, _) = gravity_moment(&p, 0.0);
        let (passive, _, _) = passive_moment(0.0, 0.0);
        let ft1 = (gravity + passive - r(Muscle::Triceps) * PRINTED_FT2) / r(Muscle::Biceps);
        let b = &p.biceps;
        let lm1 = geometry(Muscle::Biceps, 0.0).path_length
            - tendon::length(ft1, b.tendon_slack_length, b.max_isometric_force);
        let fiber = fiber_force(b, p.options.passive_force_units, lm1, 0.0, 1.0);
        let a1 = (ft1 - fiber.passive) / fiber.d_activation;
        let u1 = crate::activation::holding_excitation(b, a1);
        assert_close(ft1, PRINTED_FT1, 1e-7);
        assert_close(a1, PRINTED_A1, 1e-7);
        assert_close(u1, PRINTED_U1, 1e-7);
    }

    #[test]
    fn the_right_hand_side_vanishes_there() {
        for (hand_mass, theta) in [(0.0, 0.0), (0.0, 0.6), (2.0, -0.4), (5.0, 0.2)] {
            let p = Params {
                hand_mass,
                ..Params::default()
            };
            let op = operating_point(&p, theta).unwrap();
            let system = ForearmSystem {
                params: &p,
                inputs: Inputs {
                    excitation: op.excitation,
                    external_moment: 0.0,
                },
                formulation: ForceVelocity,
            };
            let x = ForceVelocity::state(&op.state);
            let dx = system.derivative(0.0, &x, 0);
            // Each rate against the size its terms have: round-off of forces of ~Fo·fl.
            let scale = [1.0, 1e3, 1e3, 1e3, 1e4, 1e4, 1.0, 1.0];
            for i in 0..8 {
                assert!(
                    dx[i].abs() <= 1e-12 * scale[i],
                    "θ = {theta}: rate {i} is {}",
                    dx[i]
                );
            }
        }
    }

    #[test]
    fn the_jacobian_matches_finite_differences() {
        let p = Params::default();
        let z = Vector4::new(60.0, 0.01, 0.05, 0.01);
        let (_, j) = residual(&p, 0.3, &z);
        for k in 0..4 {
            let h = 1e-6 * z[k].abs().max(1e-3);
            let mut plus = z;
            let mut minus = z;
            plus[k] += h;
            minus[k] -= h;
            let fd = (residual(&p, 0.3, &plus).0 - residual(&p, 0.3, &minus).0) / (2.0 * h);
            for i in 0..4 {
                let tolerance = 1e-6 * j[(i, k)].abs().max(1e-6);
                assert!(
                    (j[(i, k)] - fd[i]).abs() <= tolerance,
                    "J[{i},{k}] = {} vs {}",
                    j[(i, k)],
                    fd[i]
                );
            }
        }
    }

    #[test]
    fn an_impossible_posture_is_a_clear_error() {
        // 60 kg in the hand at horizontal: the biceps cannot hold it.
        let p = Params {
            hand_mass: 60.0,
            ..Params::default()
        };
        let err = operating_point(&p, 0.0).unwrap_err();
        assert!(
            matches!(err, OperatingPointError::NoEquilibrium { .. }),
            "{err}"
        );
        assert!(err.to_string().contains("θ = 0"), "{err}");
        let err = operating_point(&Params::default(), f64::NAN).unwrap_err();
        assert!(err.to_string().contains("operating_angle"), "{err}");
    }
}
