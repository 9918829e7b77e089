//! Range checks of the crate's inputs: one wording of "this value is outside its range" for every
//! module. Each module's error type converts [`OutOfRange`] into its own variant, so a check reads
//! `positive("thrust (N)", f)?` wherever it stands.

/// A parameter outside its accepted range: its name (with the unit), the value and the range.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{name} = {value} is out of range: expected {expected}")]
pub struct OutOfRange {
    /// Parameter name, with its unit.
    pub name: &'static str,
    /// The value given.
    pub value: f64,
    /// The accepted range, in words.
    pub expected: &'static str,
}

/// `value` if it is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(OutOfRange { name, value, expected: "a finite value > 0" })
    }
}

/// `value` if it is finite and not negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(OutOfRange { name, value, expected: "a finite value >= 0" })
    }
}

/// `value` if it is finite (any sign).
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(OutOfRange { name, value, expected: "a finite value" })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_check_names_the_value_and_the_range() {
        assert_eq!(positive("thrust (N)", 1e-3), Ok(1e-3));
        let e = positive("thrust (N)", 0.0).unwrap_err();
        assert_eq!(e.to_string(), "thrust (N) = 0 is out of range: expected a finite value > 0");
        assert!(non_negative("m", -1.0).is_err() && non_negative("m", 0.0).is_ok());
        assert!(finite("x", f64::NAN).is_err() && finite("x", -3.0).is_ok());
        assert!(positive("x", f64::INFINITY).is_err());
    }
}
