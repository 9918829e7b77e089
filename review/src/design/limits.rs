//! Cross-field limits of a resolved design: combinations of values that each pass their own
//! range but together make no design (or one no analysis can judge in bounded time). Each
//! problem names the key, the value and what is accepted.

use super::Design;
use crate::error::DesignError;
use crate::scenario::Problem;

/// Earth's equatorial radius, m (WGS 84).
pub const EARTH_RADIUS_M: f64 = 6_378_137.0;

/// Lowest initial orbit accepted around Earth: 100 km above the equatorial radius (the Karman
/// line; below it the planar two-body model without drag means nothing).
pub const EARTH_MIN_ORBIT_RADIUS_M: f64 = EARTH_RADIUS_M + 100e3;

/// Checks the resolved design; every problem found is reported at once.
pub(super) fn check(d: &Design) -> Result<(), DesignError> {
    let mut problems = Vec::new();
    let mu_earth = staging::trajectory::MU_EARTH;
    let earth = (d.orbit.mu_m3_s2 / mu_earth - 1.0).abs() < 1e-3;
    if earth && d.orbit.initial_radius_m < EARTH_MIN_ORBIT_RADIUS_M {
        problems.push(Problem {
            key: "orbit.initial_radius_km".into(),
            value: format!("{}", d.orbit.initial_radius_m / 1e3),
            accepted: format!(
                "at least {} km around Earth (equatorial radius {} km + 100 km): below that the \
                 orbit is inside the Earth or its atmosphere",
                EARTH_MIN_ORBIT_RADIUS_M / 1e3,
                EARTH_RADIUS_M / 1e3
            ),
        });
    }
    if problems.is_empty() { Ok(()) } else { Err(DesignError::Invalid(problems)) }
}
