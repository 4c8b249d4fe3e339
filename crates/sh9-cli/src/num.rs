//! Numbers printed for people (README, "Numbers"): values a script may read
//! back are printed as the shortest decimal that round-trips (Rust's `{}`
//! for f64); tables use a fixed number of decimals stated in their header or
//! in the README; approximate figures in messages use [`sig`]. No exponent
//! forms such as `5.57657625870843798e0`.

/// `x` rounded to `digits` significant digits (1..=15), written as the
/// shortest decimal of the rounded value: `sig(0.000123456, 3)` is
/// `0.000123`, `sig(123456.0, 3)` is `123000`. Zero and non-finite values
/// are written as `{}` writes them.
pub fn sig(x: f64, digits: i32) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = digits.clamp(1, 15);
    // Position of the leading digit: x = m * 10^e with 1 <= |m| < 10.
    let e = x.abs().log10().floor() as i32;
    let k = digits - 1 - e;
    // Scale by an exact power of ten (multiply or divide, never by an
    // inexact 10^-n) so the rounded integer maps back to the nearest f64.
    let r = if k >= 0 {
        let p = 10f64.powi(k);
        (x * p).round() / p
    } else {
        let p = 10f64.powi(-k);
        (x / p).round() * p
    };
    format!("{r}")
}

/// [`sig`] with an explicit sign (`+0.0012`, `-0.5`), for changes.
pub fn signed_sig(x: f64, digits: i32) -> String {
    let s = sig(x, digits);
    if x >= 0.0 {
        format!("+{s}")
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits_are_plain_decimals() {
        // Expected strings written by hand from the definition.
        assert_eq!(sig(0.000123456, 3), "0.000123");
        assert_eq!(sig(123456.0, 3), "123000");
        assert_eq!(sig(-2.5, 3), "-2.5");
        assert_eq!(sig(9.9996, 4), "10");
        assert_eq!(sig(1.0 / 3.0, 6), "0.333333");
        assert_eq!(sig(5.576576258708438, 6), "5.57658");
        assert_eq!(sig(0.0, 3), "0");
        assert_eq!(signed_sig(0.00125, 2), "+0.0013");
        assert_eq!(signed_sig(-0.5, 2), "-0.5");
        assert_eq!(sig(f64::NAN, 3), "NaN");
    }
}
