//! A time in seconds as the messages print it: to the nanosecond, without the binary noise
//! of sums such as 0.1 + 0.2 (0.30000000000000004 prints as 0.3).

use std::fmt;

/// Wraps a time in s for display with at most nine decimals, trailing zeros dropped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seconds(pub f64);

impl fmt::Display for Seconds {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        if !self.0.is_finite() {
            return write!(f, "{}", self.0);
        }
        let fixed = format!("{:.9}", self.0);
        let trimmed = fixed.trim_end_matches('0').trim_end_matches('.');
        // -0.000000000 trims to "-0": the sign of a time that rounds to zero says nothing.
        f.write_str(if trimmed == "-0" { "0" } else { trimmed })
    }
}

#[cfg(test)]
mod tests {
    use super::Seconds;

    #[test]
    fn sums_print_without_float_noise() {
        assert_eq!(Seconds(0.1 + 0.2).to_string(), "0.3");
        assert_eq!(Seconds(83.0 * 0.001).to_string(), "0.083");
        assert_eq!(Seconds(3.0).to_string(), "3");
        assert_eq!(Seconds(0.0834567891234).to_string(), "0.083456789");
        assert_eq!(Seconds(-1e-12).to_string(), "0");
        assert_eq!(Seconds(-0.25).to_string(), "-0.25");
        assert_eq!(Seconds(f64::NAN).to_string(), "NaN");
        assert_eq!(Seconds(f64::INFINITY).to_string(), "inf");
    }
}
