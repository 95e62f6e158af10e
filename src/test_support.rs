//! Helpers shared by the unit tests.

/// Asserts |actual − expected| ≤ rel·|expected| (or ≤ rel where expected is 0).
#[track_caller]
pub fn assert_close(actual: f64, expected: f64, rel: f64) {
    let bound = rel * expected.abs().max(f64::MIN_POSITIVE);
    let bound = if expected == 0.0 { rel } else { bound };
    assert!(
        (actual - expected).abs() <= bound,
        "{actual} differs from {expected} by {:e} (relative {:e}, allowed {rel:e})",
        actual - expected,
        ((actual - expected) / expected).abs()
    );
}

/// Central difference of `f` at `x`, step 1e-6·max(|x|, 1).
pub fn central_difference(f: impl Fn(f64) -> f64, x: f64) -> f64 {
    let h = 1e-6 * x.abs().max(1.0);
    (f(x + h) - f(x - h)) / (2.0 * h)
}
