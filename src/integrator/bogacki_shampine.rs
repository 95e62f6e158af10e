//! The Bogacki–Shampine 3(2) pair, for the landing step of a doStep whose inputs changed.
//!
//! P. Bogacki and L. F. Shampine, "A 3(2) pair of Runge–Kutta formulas", *Appl. Math. Lett.*
//! 2 (1989) 321–325 (the tableau below; MATLAB's `ode23`). Four stages, the last the first of
//! the next step (FSAL), so a step costs three evaluations against Dormand–Prince's six. The
//! third-order solution is propagated; the error estimate is its difference from the embedded
//! second-order one. Its dense output is the cubic Hermite interpolant of the step's ends, of
//! the method's own order.
//!
//! Why for landing: a closed loop's 1 ms step is shorter than the step the tolerance allows
//! (about 2.5 ms at the FMU's rtol 1e-6), so a fifth-order step there buys accuracy nobody
//! asked for. The landing tries this pair first and takes the Dormand–Prince step when its
//! estimate is not within a tenth of the tolerance ([`super::Integrator`]), so that the FMU's
//! global error stays what Dormand–Prince gives: never a step outside the tolerance.

use super::{OdeSystem, Segment, Settings, stage};
use crate::integrator::Mode;

const C2: f64 = 1.0 / 2.0;
const C3: f64 = 3.0 / 4.0;
const A21: f64 = 1.0 / 2.0;
const A32: f64 = 3.0 / 4.0;
const B1: f64 = 2.0 / 9.0;
const B2: f64 = 1.0 / 3.0;
const B3: f64 = 4.0 / 9.0;
// Third minus second order weights: b̂ = (7/24, 1/4, 1/3, 1/8).
const E1: f64 = 2.0 / 9.0 - 7.0 / 24.0;
const E2: f64 = 1.0 / 3.0 - 1.0 / 4.0;
const E3: f64 = 4.0 / 9.0 - 1.0 / 3.0;
const E4: f64 = -1.0 / 8.0;

/// One accepted-or-not step of the pair.
pub(super) struct Step<const N: usize> {
    pub x: [f64; N],
    /// The RMS error norm of the embedded estimate (1 is the tolerance).
    pub error: f64,
    /// f at the step's end: the next step's first stage.
    pub last_stage: [f64; N],
    pub segment: Segment<N>,
}

/// A step of size `h` from `t`, `x` with the first stage `k1` = f(t, x) in `mode`; None when
/// a stage or the estimate is not finite.
pub(super) fn step<S: OdeSystem<N>, const N: usize>(
    system: &S,
    settings: &Settings<N>,
    (t, x, mode): (f64, &[f64; N], Mode),
    k1: &[f64; N],
    h: f64,
) -> Option<Step<N>> {
    let k2 = system.derivative(t + C2 * h, &stage(x, h, [A21], [k1]), mode);
    let k3 = system.derivative(t + C3 * h, &stage(x, h, [A32], [&k2]), mode);
    let x1 = stage(x, h, [B1, B2, B3], [k1, &k2, &k3]);
    let k4 = system.derivative(t + h, &x1, mode);
    let mut sum = 0.0;
    for i in 0..N {
        let e = h * (E1 * k1[i] + E2 * k2[i] + E3 * k3[i] + E4 * k4[i]);
        let scale = settings.atol[i] + settings.rtol * x[i].abs().max(x1[i].abs());
        sum += (e / scale).powi(2);
    }
    let error = (sum / N as f64).sqrt();
    if !error.is_finite() || k4.iter().any(|v| !v.is_finite()) {
        return None;
    }
    Some(Step {
        x: x1,
        error,
        last_stage: k4,
        segment: Segment::hermite(t, h, mode, x, &x1, k1, &k4),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x' = x cos t: x = exp(sin t).
    struct Exponential;
    impl OdeSystem<1> for Exponential {
        fn derivative(&self, t: f64, x: &[f64; 1], _mode: Mode) -> [f64; 1] {
            [x[0] * t.cos()]
        }
    }

    /// `n` steps to `t_end` with the pair alone.
    fn fixed_steps(t_end: f64, n: usize) -> (f64, f64) {
        let h = t_end / n as f64;
        let settings = Settings::<1>::default();
        let (mut t, mut x) = (0.0, [1.0]);
        let mut k1 = Exponential.derivative(t, &x, 0);
        let mut mid_error: f64 = 0.0;
        for _ in 0..n {
            let s = step(&Exponential, &settings, (t, &x, 0), &k1, h).unwrap();
            let mid = t + 0.5 * h;
            mid_error = mid_error.max((s.segment.eval(mid)[0] - mid.sin().exp()).abs());
            (t, x, k1) = (t + h, s.x, s.last_stage);
        }
        ((x[0] - t_end.sin().exp()).abs(), mid_error)
    }

    #[test]
    fn third_order_convergence_at_the_ends_and_in_the_interior() {
        let errors: Vec<(f64, f64)> = [16, 32, 64, 128]
            .iter()
            .map(|&n| fixed_steps(3.0, n))
            .collect();
        for pair in errors.windows(2) {
            let end_order = (pair[0].0 / pair[1].0).log2();
            let mid_order = (pair[0].1 / pair[1].1).log2();
            assert!((end_order - 3.0).abs() < 0.3, "end {end_order}: {errors:?}");
            assert!(mid_order > 2.7, "interior {mid_order}: {errors:?}");
        }
    }

    #[test]
    fn the_estimate_is_third_order_in_the_step() {
        // The local error estimate of the embedded second-order solution scales as h³.
        let settings = Settings::<1>::default();
        let k1 = Exponential.derivative(0.3, &[1.2], 0);
        let estimates: Vec<f64> = [0.1, 0.05, 0.025]
            .iter()
            .map(|&h| {
                step(&Exponential, &settings, (0.3, &[1.2], 0), &k1, h)
                    .unwrap()
                    .error
            })
            .collect();
        for pair in estimates.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!((order - 3.0).abs() < 0.2, "{order}: {estimates:?}");
        }
    }
}
