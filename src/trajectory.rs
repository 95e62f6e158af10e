//! The minimum-jerk point-to-point movement of Flash and Hogan (1985, "The coordination of arm
//! movements", J. Neurosci. 5(7), eq. 2): the angle path that minimises the integrated
//! squared jerk between rest at `from` and rest at `to`,
//! θ(s) = θ0 + (θ1 − θ0)(10s³ − 15s⁴ + 6s⁵), s = (t − t0)/T clamped to [0, 1],
//! with θ̇ = (θ1 − θ0)/T · (30s² − 60s³ + 30s⁴) and θ̈ = (θ1 − θ0)/T² · (60s − 180s² + 120s³).
//! Before t0 and after t0 + T the angle rests at θ0 and θ1.

/// A movement from rest at `from` (rad) at `start` (s) to rest at `to` (rad) `duration` (s)
/// later. `duration` must be positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinimumJerk {
    pub from: f64,
    pub to: f64,
    pub start: f64,
    pub duration: f64,
}

/// The reference at one instant: angle (rad), angular velocity (rad/s) and acceleration
/// (rad/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub angle: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

impl MinimumJerk {
    /// The movement at time `t` (s).
    pub fn at(&self, t: f64) -> Point {
        let s = ((t - self.start) / self.duration).clamp(0.0, 1.0);
        let (s2, s3) = (s * s, s * s * s);
        let distance = self.to - self.from;
        let rate = distance / self.duration;
        Point {
            angle: self.from + distance * s3 * (10.0 - 15.0 * s + 6.0 * s2),
            velocity: rate * 30.0 * s2 * (1.0 - 2.0 * s + s2),
            acceleration: rate / self.duration * 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{assert_close, central_difference};
    use std::f64::consts::PI;

    const REACH: MinimumJerk = MinimumJerk {
        from: 0.0,
        to: -PI / 4.0,
        start: 0.25,
        duration: 0.5,
    };

    #[test]
    fn it_rests_at_the_ends_before_and_after_the_movement() {
        for t in [-1.0, 0.0, 0.25] {
            let p = REACH.at(t);
            assert_eq!(
                (p.angle, p.velocity, p.acceleration),
                (0.0, 0.0, 0.0),
                "t = {t}"
            );
        }
        for t in [0.75, 1.0, 10.0] {
            let p = REACH.at(t);
            assert_close(p.angle, -PI / 4.0, 1e-15);
            assert_eq!((p.velocity, p.acceleration), (0.0, 0.0), "t = {t}");
        }
    }

    #[test]
    fn it_is_point_symmetric_about_the_midpoint() {
        // θ(t0 + T/2 + τ) − θm = −(θ(t0 + T/2 − τ) − θm): velocity even, acceleration odd.
        let middle = REACH.start + REACH.duration / 2.0;
        let centre = (REACH.from + REACH.to) / 2.0;
        assert_close(REACH.at(middle).angle, centre, 1e-15);
        for tau in [0.01, 0.1, 0.2, 0.25] {
            let (late, early) = (REACH.at(middle + tau), REACH.at(middle - tau));
            assert_close(late.angle - centre, -(early.angle - centre), 1e-12);
            assert_close(late.velocity, early.velocity, 1e-12);
            assert_close(late.acceleration, -early.acceleration, 1e-12);
        }
    }

    #[test]
    fn velocity_and_acceleration_are_the_derivatives_of_the_angle() {
        for k in 1..50 {
            let t = REACH.start + REACH.duration * k as f64 / 50.0;
            let p = REACH.at(t);
            let velocity = central_difference(|t| REACH.at(t).angle, t);
            let acceleration = central_difference(|t| REACH.at(t).velocity, t);
            // Central differences with h = 1e-6 s: truncation ~h²·θ⁽³⁾ and rounding
            // ~1e-16/h, both below 1e-8 of the peak values (1.6 rad/s, 7.3 rad/s²).
            assert!(
                (p.velocity - velocity).abs() < 1e-7,
                "t = {t}: {p:?} vs {velocity}"
            );
            assert!(
                (p.acceleration - acceleration).abs() < 1e-6,
                "t = {t}: {p:?} vs {acceleration}"
            );
        }
    }

    #[test]
    fn the_peak_velocity_is_15_8_of_the_mean_at_the_midpoint() {
        // Flash & Hogan: θ̇max = 1.875 (θ1 − θ0)/T, at s = 1/2, where θ̈ = 0.
        let middle = REACH.at(REACH.start + REACH.duration / 2.0);
        let mean = (REACH.to - REACH.from) / REACH.duration;
        assert_close(middle.velocity, 1.875 * mean, 1e-15);
        assert_eq!(middle.acceleration, 0.0);
        let fastest = (0..=1000)
            .map(|k| {
                REACH
                    .at(REACH.start + REACH.duration * k as f64 / 1000.0)
                    .velocity
                    .abs()
            })
            .fold(0.0, f64::max);
        assert_close(fastest, 1.875 * mean.abs(), 1e-15);
    }

    #[test]
    fn the_peak_acceleration_is_at_the_analytic_instant() {
        // θ⃛ = 0 at s = 1/2 ∓ √3/6, where |θ̈| = (10/√3) |Δθ|/T².
        let s = 0.5 - 3.0_f64.sqrt() / 6.0;
        let p = REACH.at(REACH.start + s * REACH.duration);
        let expected = 10.0 / 3.0_f64.sqrt() * (REACH.to - REACH.from) / REACH.duration.powi(2);
        assert_close(p.acceleration, expected, 1e-12);
    }
}
