//! The limits a design must keep to be simulated at all, in one place: the time-domain model (and
//! so the FMU at initialization) and the scenario resolution in `review` refuse exactly the same
//! values, with these constants (ARCHITECTURE.md "One scenario, one design").

/// Largest stage count accepted by the scenario, the model and the FMU: far beyond any CubeSat
/// stack (the default has 8), and it bounds the per-stage work of every analysis.
pub const MAX_STAGES: u32 = 100;

/// Earth's equatorial radius, m (WGS 84): the crate's one value ([`crate::constants::R_EARTH`]).
pub const EARTH_RADIUS_M: f64 = crate::constants::R_EARTH;

/// Lowest initial orbit accepted around Earth: 100 km above the equatorial radius (the Karman
/// line; below it the planar two-body model without drag means nothing).
pub const EARTH_MIN_ORBIT_RADIUS_M: f64 = EARTH_RADIUS_M + 100e3;

/// Shortest period of the initial circular orbit accepted, s (one hour). The lowest orbit around
/// a body of mean density rho has the period `sqrt(3 pi / (G rho))`: 1.4 h for the Earth, the
/// densest planet, so a shorter period lies inside any planet; and each simulated day of such
/// an orbit costs the integrators millions of steps.
pub const MIN_ORBIT_PERIOD_S: f64 = crate::constants::HOUR;

/// Whether `mu` (m^3/s^2) is the Earth's (to 0.1 %), where [`EARTH_MIN_ORBIT_RADIUS_M`] applies.
pub fn is_earth(mu: f64) -> bool {
    (mu / crate::constants::MU_EARTH - 1.0).abs() < 1e-3
}

/// Period of the circular orbit of radius `r` (m) about `mu` (m^3/s^2), s.
pub fn circular_period(mu: f64, r: f64) -> f64 {
    std::f64::consts::TAU * (r.powi(3) / mu).sqrt()
}

/// Which orbit limit an initial circular orbit breaks, if any.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OrbitLimit {
    /// Around Earth, below [`EARTH_MIN_ORBIT_RADIUS_M`].
    BelowEarthMinimum,
    /// A period below [`MIN_ORBIT_PERIOD_S`] (inside any planet).
    PeriodTooShort,
}

impl OrbitLimit {
    /// What is accepted, in words (with the FMU's SI units).
    pub fn accepted(self) -> &'static str {
        match self {
            OrbitLimit::BelowEarthMinimum => {
                "at least 6478137 m around Earth (equatorial radius 6378137 m + 100 km): below that the orbit is inside the Earth or its atmosphere (checked with the orbit off too, as scenarios check it)"
            }
            OrbitLimit::PeriodTooShort => {
                "a radius whose circular orbit about orbit.mu takes at least 3600 s: a shorter period lies inside any planet (checked with the orbit off too, as scenarios check it)"
            }
        }
    }
}

/// The limit the initial circular orbit of radius `r` (m) about `mu` (m^3/s^2) breaks, if any
/// (the Earth limit first: it is the one a user of an Earth orbit should read).
pub fn orbit_limit(mu: f64, r: f64) -> Option<OrbitLimit> {
    if is_earth(mu) && r < EARTH_MIN_ORBIT_RADIUS_M {
        Some(OrbitLimit::BelowEarthMinimum)
    } else if circular_period(mu, r) < MIN_ORBIT_PERIOD_S {
        Some(OrbitLimit::PeriodTooShort)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::{MU_EARTH, R_GEO};

    #[test]
    fn earth_minimum_and_period_limits() {
        assert_eq!(orbit_limit(MU_EARTH, R_GEO), None);
        assert_eq!(orbit_limit(MU_EARTH, EARTH_MIN_ORBIT_RADIUS_M), None);
        assert_eq!(
            orbit_limit(MU_EARTH, EARTH_MIN_ORBIT_RADIUS_M - 1.0),
            Some(OrbitLimit::BelowEarthMinimum)
        );
        // The Moon's mu: a 1000 km orbit has a period of about 40 min.
        assert_eq!(orbit_limit(4.9048695e12, 1.0e6), Some(OrbitLimit::PeriodTooShort));
        assert_eq!(orbit_limit(4.9048695e12, 2.0e6), None);
    }

    #[test]
    fn the_messages_quote_the_constants() {
        let earth = OrbitLimit::BelowEarthMinimum.accepted();
        assert!(earth.contains(&format!("at least {EARTH_MIN_ORBIT_RADIUS_M} m")), "{earth}");
        assert!(earth.contains(&format!("radius {EARTH_RADIUS_M} m")), "{earth}");
        let period = OrbitLimit::PeriodTooShort.accepted();
        assert!(period.contains(&format!("at least {MIN_ORBIT_PERIOD_S} s")), "{period}");
    }
}
