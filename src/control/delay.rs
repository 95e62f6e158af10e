//! The sampled LQR loop with a feedback delay, on the linear model: how large a delay d the
//! controller FMU's parameter `feedback_delay` can take before the loop turns unstable.
//!
//! A co-simulation master reads the plant every communication step h and holds the
//! controller's excitation over the step (zero-order hold). In deviation coordinates
//! (z = x − xn, v = u − un) the plant then moves as z_{n+1} = Φ z_n + Γ v_n
//! ([`discretize`]), and with d = (k + f) h, k whole and 0 ≤ f < 1, the controller applies
//! the gain to the signals of t_n − d, linearly interpolated between the neighbouring
//! samples:
//!
//! ```text
//! v_n = −K ((1 − f) z_{n−k} + f z_{n−k−1}).
//! ```
//!
//! The excitation's clamp to [0, 1] is left out: these are small-signal predictions.

use super::analysis::eigenvalues;
use super::lqr::Design;
use nalgebra::DMatrix;

/// Zero-order-hold discretisation of ż = A z + B v over a step `h`:
///
/// ```text
/// Φ = e^{Ah},   Γ = ∫₀ʰ e^{As} ds B,
/// ```
///
/// read off the exponential of the block matrix [[A, B], [0, 0]]·h, which is
/// [[Φ, Γ], [0, I]] (Van Loan 1978).
pub fn discretize(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = b.shape();
    assert_eq!(a.shape(), (n, n), "A is n × n for B n × m");
    let mut block = DMatrix::zeros(n + m, n + m);
    block.view_mut((0, 0), (n, n)).copy_from(&(a * h));
    block.view_mut((0, n), (n, m)).copy_from(&(b * h));
    let e = block.exp();
    (
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    )
}

/// The closed loop z_{n+1} = Φ z_n + Γ v_n with v_n = −K ((1 − f) z_{n−k} + f z_{n−k−1}),
/// `samples` = k + f ≥ 0, as one linear map on the lifted state
///
/// ```text
/// ξ_n = [z_n, w_{n−1}, …, w_{n−L}],   w_j = −K z_j,   L = k + ⌈f⌉,
/// ```
///
/// of size N + M·L: the plant's state and the feedbacks the controller has yet to apply. It
/// moves as z_{n+1} = Φ z_n + Γ ((1 − f) w_{n−k} + f w_{n−k−1}) (w_n = −K z_n when the
/// index is n), w_n = −K z_n, and the other blocks shift by one. The lift on past states
/// [z_n, …, z_{n−L}] (size N·(L + 1)) has the same eigenvalues plus zeros, since only
/// K z_j of a past state matters: this one is smaller when M < N (N + 2L against 8L + 8 for
/// the forearm).
pub fn delayed_closed_loop(
    phi: &DMatrix<f64>,
    gamma: &DMatrix<f64>,
    gain: &DMatrix<f64>,
    samples: f64,
) -> DMatrix<f64> {
    let (n, m) = gamma.shape();
    assert_eq!(phi.shape(), (n, n), "Φ is n × n for Γ n × m");
    assert_eq!(gain.shape(), (m, n), "K is m × n for Γ n × m");
    assert!(
        samples.is_finite() && samples >= 0.0,
        "delay of {samples} samples: must be finite and ≥ 0"
    );
    let whole = samples.floor() as usize;
    let fraction = samples - whole as f64;
    let stored = whole + usize::from(fraction > 0.0);
    let size = n + m * stored;
    let mut lifted = DMatrix::zeros(size, size);
    lifted.view_mut((0, 0), (n, n)).copy_from(phi);
    // The feedback w_{n−j} enters the plant with weight c_j: (1 − f) at j = k, f at k + 1.
    let mut feed = |j: usize, weight: f64| {
        if weight == 0.0 {
            return;
        }
        if j == 0 {
            let term = gamma * gain * weight;
            let mut top = lifted.view_mut((0, 0), (n, n));
            top -= term;
        } else {
            let mut top = lifted.view_mut((0, n + m * (j - 1)), (n, m));
            top += gamma * weight;
        }
    };
    feed(whole, 1.0 - fraction);
    feed(whole + 1, fraction);
    if stored > 0 {
        lifted.view_mut((n, 0), (m, n)).copy_from(&(-gain));
        for j in 1..stored {
            lifted
                .view_mut((n + m * j, n + m * (j - 1)), (m, m))
                .fill_with_identity();
        }
    }
    lifted
}

/// The spectral radius of [`delayed_closed_loop`], max |λ|: the loop is asymptotically
/// stable iff it is below 1.
pub fn delayed_spectral_radius(
    phi: &DMatrix<f64>,
    gamma: &DMatrix<f64>,
    gain: &DMatrix<f64>,
    samples: f64,
) -> f64 {
    eigenvalues(&delayed_closed_loop(phi, gamma, gain, samples))
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
}

/// Width in samples below which the bisection of [`largest_stable_delay`] stops.
const BISECTION_SAMPLES: f64 = 1e-9;

/// The largest delay d ≤ `d_max` up to which the loop of `(Φ, Γ, K)` sampled every `h` is
/// stable at every d = k·h on the way, the edge found by bisection on the fraction f inside
/// the first whole step where it is not (to 1e-9 h); `None` if unstable at d = 0.
///
/// It returns the first crossing of |λ| = 1 only: the loop may regain stability at larger
/// delays, and a crossing and a recrossing between two samples k·h are missed.
pub fn largest_stable_delay_sampled(
    phi: &DMatrix<f64>,
    gamma: &DMatrix<f64>,
    gain: &DMatrix<f64>,
    h: f64,
    d_max: f64,
) -> Option<f64> {
    assert!(h > 0.0 && h.is_finite(), "h = {h}: must be finite and > 0");
    assert!(
        d_max >= 0.0 && d_max.is_finite(),
        "d_max = {d_max}: must be finite and ≥ 0"
    );
    let stable = |samples: f64| delayed_spectral_radius(phi, gamma, gain, samples) < 1.0;
    if !stable(0.0) {
        return None;
    }
    let last = d_max / h;
    let mut good = 0.0;
    let bad = loop {
        let next = (good + 1.0_f64).min(last);
        if next <= good {
            return Some(d_max);
        }
        if !stable(next) {
            break next;
        }
        good = next;
    };
    let mut bad = bad;
    while bad - good > BISECTION_SAMPLES {
        let middle = 0.5 * (good + bad);
        if stable(middle) {
            good = middle;
        } else {
            bad = middle;
        }
    }
    Some(good * h)
}

/// [`largest_stable_delay_sampled`] for a design's linear model and gain.
pub fn largest_stable_delay<const N: usize, const M: usize>(
    design: &Design<N, M>,
    h: f64,
    d_max: f64,
) -> Option<f64> {
    let lin = &design.linearization;
    let (phi, gamma) = discretize(
        &DMatrix::from_column_slice(N, N, lin.a.as_slice()),
        &DMatrix::from_column_slice(N, M, lin.b.as_slice()),
        h,
    );
    let gain = DMatrix::from_column_slice(M, N, design.gain.as_slice());
    largest_stable_delay_sampled(&phi, &gamma, &gain, h, d_max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn scalar(value: f64) -> DMatrix<f64> {
        DMatrix::from_element(1, 1, value)
    }

    #[test]
    fn a_scalar_lag_discretizes_to_its_closed_form() {
        // ż = −a z + b v: Φ = e^{−ah}, Γ = b (1 − e^{−ah})/a.
        let (a, b, h) = (3.0, 2.0, 0.1);
        let (phi, gamma) = discretize(&scalar(-a), &scalar(b), h);
        let decay = (-a * h).exp();
        assert!((phi[(0, 0)] - decay).abs() < 1e-15);
        assert!((gamma[(0, 0)] - b * (1.0 - decay) / a).abs() < 1e-15);
    }

    #[test]
    fn a_double_integrator_discretizes_to_its_closed_form() {
        // z̈ = v: Φ = [[1, h], [0, 1]], Γ = [h²/2, h].
        let h = 0.25;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_column_slice(2, 1, &[0.0, 1.0]);
        let (phi, gamma) = discretize(&a, &b, h);
        let expected_phi = DMatrix::from_row_slice(2, 2, &[1.0, h, 0.0, 1.0]);
        let expected_gamma = DMatrix::from_column_slice(2, 1, &[h * h / 2.0, h]);
        assert!((phi - expected_phi).norm() < 1e-15);
        assert!((gamma - expected_gamma).norm() < 1e-15);
    }

    #[test]
    fn without_delay_the_radius_is_that_of_phi_minus_gamma_k() {
        let p = crate::Params::default();
        for strategy in super::super::lqr::Strategy::ALL {
            let d: Design =
                super::super::lqr::design(&p, 0.0, strategy, Default::default()).unwrap();
            let lin = &d.linearization;
            let (phi, gamma) = discretize(
                &DMatrix::from_column_slice(8, 8, lin.a.as_slice()),
                &DMatrix::from_column_slice(8, 2, lin.b.as_slice()),
                1e-3,
            );
            let gain = DMatrix::from_column_slice(2, 8, d.gain.as_slice());
            let direct = eigenvalues(&(&phi - &gamma * &gain))
                .iter()
                .map(|z| z.norm())
                .fold(0.0, f64::max);
            let lifted = delayed_spectral_radius(&phi, &gamma, &gain, 0.0);
            assert!(lifted < 1.0, "{strategy:?}: {lifted}");
            assert!((lifted - direct).abs() < 1e-14, "{strategy:?}");
        }
    }

    #[test]
    fn a_whole_delay_has_the_characteristic_polynomial_of_its_recurrence() {
        // z_{n+1} = z_n − g z_{n−2} (Φ = 1, Γ = 1, K = g, k = 2): λ³ − λ² + g = 0. For g = 0.2
        // the roots are −0.373… and 0.686… ± 0.227…i; the lift has three eigenvalues.
        let g = 0.2;
        let lifted = delayed_closed_loop(&scalar(1.0), &scalar(1.0), &scalar(g), 2.0);
        assert_eq!(lifted.shape(), (3, 3));
        for z in eigenvalues(&lifted) {
            let residual = z * z * z - z * z + g;
            assert!(residual.norm() < 1e-14, "λ = {z}: residual {residual}");
        }
    }

    #[test]
    fn the_fractional_delay_interpolates_between_samples() {
        // k = 0, f: z_{n+1} = z_n − g ((1 − f) z_n + f z_{n−1}), so
        // λ² − (1 − g (1 − f)) λ + g f = 0.
        let (g, f) = (0.7, 0.3);
        let lifted = delayed_closed_loop(&scalar(1.0), &scalar(1.0), &scalar(g), f);
        assert_eq!(lifted.shape(), (2, 2));
        for z in eigenvalues(&lifted) {
            let residual = z * z - z * (1.0 - g * (1.0 - f)) + g * f;
            assert!(residual.norm() < 1e-14, "λ = {z}: residual {residual}");
        }
        // Its ends are the whole delays.
        let radius =
            |samples| delayed_spectral_radius(&scalar(1.0), &scalar(1.0), &scalar(g), samples);
        assert!((radius(1e-12) - radius(0.0)).abs() < 1e-9);
        assert!((radius(1.0 - 1e-12) - radius(1.0)).abs() < 1e-6);
    }

    #[test]
    fn an_integrator_loop_keeps_its_continuous_delay_margin_as_h_shrinks() {
        // ż = v, v = −κ z(t − d): stable iff κ d < π/2 (Hayes 1950). The sampled loop with the
        // hold loses about h/2 of margin to the hold, so the error shrinks as h.
        let kappa = 2.0;
        let margin = FRAC_PI_2 / kappa;
        let mut errors = Vec::new();
        for h in [0.02, 0.01, 0.005] {
            let (phi, gamma) = discretize(&scalar(0.0), &scalar(1.0), h);
            let d = largest_stable_delay_sampled(&phi, &gamma, &scalar(kappa), h, 2.0).unwrap();
            assert!(d < margin, "h = {h}: {d} ≥ {margin}");
            errors.push(margin - d);
        }
        assert!(errors[2] < 0.03 * margin, "{errors:?}");
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!((1.8..2.2).contains(&ratio), "{errors:?}");
        }
    }

    #[test]
    fn an_unstable_loop_has_no_margin_and_a_stable_bound_is_returned_whole() {
        let (phi, gamma) = discretize(&scalar(1.0), &scalar(1.0), 0.01);
        assert_eq!(
            largest_stable_delay_sampled(&phi, &gamma, &scalar(0.5), 0.01, 1.0),
            None
        );
        let (phi, gamma) = discretize(&scalar(0.0), &scalar(1.0), 0.01);
        assert_eq!(
            largest_stable_delay_sampled(&phi, &gamma, &scalar(2.0), 0.01, 0.123),
            Some(0.123)
        );
    }
}
