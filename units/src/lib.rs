//! The physical constants and unit factors of stagesim, defined once for every crate (SI inside;
//! these convert the sources' hours, days, Wh and g to it), and the one shape of "this value is
//! outside its accepted range" ([`OutOfRange`]) that every crate's error type carries.
//! `staging::constants` re-exports the constants beside the modules that have always offered
//! them.

use std::borrow::Cow;
use std::fmt;

/// Standard gravity, m/s^2 (CGPM 1901): converts specific impulse (s) to exhaust velocity,
/// `c = Isp g0` (paper eq 4), launch accelerations in g to m/s^2, and drives natural
/// convection's buoyancy in air.
pub const G0: f64 = 9.806_65;

/// Seconds in one hour (the sources quote lifetimes in hours).
pub const HOUR: f64 = 3600.0;

/// Seconds in one day.
pub const DAY: f64 = 24.0 * HOUR;

/// Seconds in a Julian year (365.25 days): the unit of the longest horizons.
pub const JULIAN_YEAR: f64 = 365.25 * DAY;

/// Joules in one watt-hour (capacitor energy densities are quoted in Wh/kg and Wh/L).
pub const J_PER_WH: f64 = HOUR;

/// Earth's gravitational parameter, m^3/s^2 (EGM96/WGS-84 value).
pub const MU_EARTH: f64 = 3.986_004_418e14;

/// Radius of the geostationary orbit, m (42 164 km: the paper's starting orbit, section VI).
pub const R_GEO: f64 = 42_164.0e3;

/// Equatorial radius of the Earth, m (WGS-84), the one Earth radius of every crate (orbit
/// altitudes, the eclipse cylinder, plots).
pub const R_EARTH: f64 = 6_378.137e3;

/// Mean Earth-Moon distance, m (the scale circle of the spiral plot, thesis Fig 3-2).
pub const MOON_ORBIT_RADIUS: f64 = 384_400.0e3;

/// A quantity outside its accepted range: its name (with the unit, or the dotted scenario or
/// FMU name), the value given and what is accepted, in words. Every crate's error type carries
/// it as its out-of-range variant, so the message reads the same wherever a value is refused:
/// `capacitor.esr_ohm = -1 is out of range: expected a finite value >= 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfRange {
    /// The quantity's name, with its unit where a number could be misread.
    pub name: Cow<'static, str>,
    /// The value given (counts and indices as numbers).
    pub value: f64,
    /// What is accepted, in words.
    pub expected: Cow<'static, str>,
}

impl OutOfRange {
    /// `name = value` refused, `expected` accepted.
    pub fn new(
        name: impl Into<Cow<'static, str>>,
        value: f64,
        expected: impl Into<Cow<'static, str>>,
    ) -> Self {
        Self { name: name.into(), value, expected: expected.into() }
    }
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is out of range: expected {}", self.name, self.value, self.expected)
    }
}

impl std::error::Error for OutOfRange {}

/// `value` if it is finite and strictly positive.
///
/// # Errors
/// [`OutOfRange`] naming `name` otherwise.
pub fn positive(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(OutOfRange::new(name, value, "a finite value > 0"))
    }
}

/// `value` if it is finite and not negative.
///
/// # Errors
/// [`OutOfRange`] naming `name` otherwise.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(OutOfRange::new(name, value, "a finite value >= 0"))
    }
}

/// `value` if it is finite (any sign).
///
/// # Errors
/// [`OutOfRange`] naming `name` otherwise.
pub fn finite(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    if value.is_finite() { Ok(value) } else { Err(OutOfRange::new(name, value, "a finite value")) }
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
        let count = OutOfRange::new(format!("stage {}", 3), 0.0, "1..=16".to_string());
        assert_eq!(count.to_string(), "stage 3 = 0 is out of range: expected 1..=16");
    }
}
