//! Numbers as a reader sees them: one significant-digits rule for every text the tool writes
//! (tables, check texts, report numbers, plot ticks and legends), so a value prints the same way
//! wherever it appears.

/// `v` to `digits` significant digits, trailing zeros kept (`"0.640"`, `"2695"`), with an
/// exponent below 1e-4 and from 1e10 on (`"1.5e-7"`); non-finite values as Rust writes them.
pub fn sig(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    if v == 0.0 {
        return "0".into();
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-4..=9).contains(&mag) {
        return format!("{:.*e}", digits.saturating_sub(1), v);
    }
    let decimals = (digits as i32 - 1 - mag).max(0) as usize;
    format!("{v:.decimals$}")
}

/// [`sig`] without trailing zeros (`"0.64"`, `"1.9"`, `"2695"`, never `"2695.0"`): for running
/// text, legends and axis ticks.
pub fn sig_trim(v: f64, digits: usize) -> String {
    let s = sig(v, digits);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(sig(2695.123, 4), "2695");
        assert_eq!(sig(0.0071402, 3), "0.00714");
        assert_eq!(sig(0.64, 3), "0.640");
        assert_eq!(sig(1.5e-7, 2), "1.5e-7");
        assert_eq!(sig(-1.23456, 3), "-1.23");
        assert_eq!(sig(f64::NAN, 3), "NaN");
        assert_eq!(sig_trim(0.64, 3), "0.64");
        assert_eq!(sig_trim(2695.0, 5), "2695");
        assert_eq!(sig_trim(1.5e-7, 3), "1.50e-7");
        assert_eq!(sig_trim(0.0, 3), "0");
    }
}
