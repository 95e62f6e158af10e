//! Proprioceptor signals y = C x (simulation.m, (7.6)), on the force–velocity state
//! [θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2].

use crate::formulation::{ForceVelocity, Formulation, PhysicalState};
use crate::geometry::geometry;
use crate::params::Params;
use crate::{Muscle, tendon};
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

/// The 8 × 8 output matrix C.
pub type OutputMatrix = SMatrix<f64, 8, 8>;

/// Tendon force at which simulation.m evaluates Kt for the spindle rows, in N.
const SPINDLE_REFERENCE_FORCE: f64 = 6000.0;

/// What each row of C senses, as the plant FMU describes y1 … y8.
pub const SIGNAL_DESCRIPTIONS: [&str; 8] = [
    "joint angle receptor, θ/π",
    "joint velocity receptor, θ̇/10",
    "biceps Golgi tendon organ, Ft1/6000",
    "triceps Golgi tendon organ, Ft2/6000",
    "biceps spindle, r1(0) θ/π − Ft1/Kt1(6000 N) + l̇m1/10",
    "triceps spindle, r2(0) θ/π − Ft2/Kt2(6000 N) + l̇m2/10",
    "biceps Renshaw cell, a1",
    "triceps Renshaw cell, a2",
];

/// C of simulation.m for the parameters `p`: joint receptors, Golgi tendon organs, spindles
/// and Renshaw cells (rows as in model.md).
pub fn output_matrix(p: &Params) -> OutputMatrix {
    let mut c = OutputMatrix::zeros();
    c[(0, 0)] = 1.0 / PI;
    c[(1, 1)] = 0.1;
    c[(2, 2)] = 1.0 / SPINDLE_REFERENCE_FORCE;
    c[(3, 3)] = 1.0 / SPINDLE_REFERENCE_FORCE;
    for m in Muscle::ALL {
        let i = m.index();
        let mp = p.muscle(m);
        c[(4 + i, 0)] = geometry(m, 0.0).moment_arm / PI;
        c[(4 + i, 2 + i)] = -1.0
            / tendon::stiffness(
                SPINDLE_REFERENCE_FORCE,
                mp.tendon_slack_length,
                mp.max_isometric_force,
            );
        c[(4 + i, 4 + i)] = 0.1;
        c[(6 + i, 6 + i)] = 1.0;
    }
    c
}

/// The eight signals at a physical state.
pub fn signals(c: &OutputMatrix, s: &PhysicalState) -> [f64; 8] {
    (c * SVector::from(ForceVelocity::state(s))).into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_match_simulation_m() {
        let p = Params::default();
        let c = output_matrix(&p);
        assert_eq!(c[(0, 0)], 1.0 / PI);
        // Kt(6000 N) is on the linear branch: 37.5 Fo/lts.
        assert!((c[(4, 2)] + 0.198 / (37.5 * 1950.0)).abs() < 1e-18);
        assert!((c[(5, 3)] + 0.1793 / (37.5 * 2200.0)).abs() < 1e-18);
        assert!((c[(4, 0)] - 0.048283 / PI).abs() < 1e-6);
        assert!((c[(5, 0)] + 0.019004 / PI).abs() < 1e-6);
        // C is invertible: the controller reconstructs the state from y.
        assert!(c.determinant().abs() > 1e-12);
        let nonzero = c.iter().filter(|v| **v != 0.0).count();
        assert_eq!(nonzero, 12);
    }

    #[test]
    fn signals_are_c_times_the_force_velocity_state() {
        let p = Params::default();
        let s =
            PhysicalState::from_tendon_forces(&p, 0.2, 0.5, [100.0, 20.0], [0.01, 0.0], [0.3, 0.0]);
        let y = signals(&output_matrix(&p), &s);
        assert!((y[0] - 0.2 / PI).abs() < 1e-15);
        assert!((y[2] - 100.0 / 6000.0).abs() < 1e-15);
        assert!((y[6] - 0.3).abs() < 1e-15);
    }
}
