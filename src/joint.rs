//! Passive joint moment of the ligaments and the joint capsule (4.1), asys.m.

use std::f64::consts::{FRAC_PI_2, PI};

/// Lower limit of the forearm angle θmin = −3π/10 rad (flexion of 144°).
pub const THETA_MIN: f64 = -3.0 * PI / 10.0;
/// Upper limit of the forearm angle θmax = π/2 rad (full extension).
pub const THETA_MAX: f64 = FRAC_PI_2;
/// Passive joint viscosity in N·m·s/rad.
pub const VISCOSITY: f64 = 0.7;

/// The passive moment Mp(θ, θ̇) in N·m, positive in +θ, with ∂Mp/∂θ and ∂Mp/∂θ̇.
pub fn passive_moment(theta: f64, theta_dot: f64) -> (f64, f64, f64) {
    let flexion_stop = 10.0 * (-25.0 * (theta - THETA_MIN)).exp();
    let extension_stop = (-25.0 * (THETA_MAX - theta)).exp();
    (
        flexion_stop - extension_stop - VISCOSITY * theta_dot,
        -25.0 * (flexion_stop + extension_stop),
        -VISCOSITY,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{assert_close, central_difference};

    #[test]
    fn printed_stiffness_and_viscosity_at_horizontal() {
        // model.md: ∂Mp/∂θ(0) = −1.463e-8 (A(2,1) of simulation.m), ∂Mp/∂θ̇ = −0.7.
        let (_, d_theta, d_theta_dot) = passive_moment(0.0, 0.0);
        assert_close(d_theta, -1.463e-8, 1e-3);
        assert_eq!(d_theta_dot, -0.7);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for &theta in &[-0.9, -0.5, 0.0, 1.0, 1.5] {
            let (_, d_theta, _) = passive_moment(theta, 0.0);
            let fd = central_difference(|t| passive_moment(t, 0.0).0, theta);
            assert_close(d_theta, fd, 1e-6);
        }
    }
}
