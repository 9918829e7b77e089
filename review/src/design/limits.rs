//! Cross-field limits of a resolved design: combinations of values that each pass their own
//! range but together make no design (or one no analysis can judge in bounded time). Each
//! problem names the key, the value and what is accepted.

use super::Design;
use crate::error::DesignError;
use crate::scenario::Problem;
use staging::constants::HOUR;

/// The orbit limits, shared with the time-domain model and so the FMU (one source of limits).
pub use staging::model::limits::{EARTH_MIN_ORBIT_RADIUS_M, EARTH_RADIUS_M, MIN_ORBIT_PERIOD_S};
use staging::model::limits::{OrbitLimit, circular_period, orbit_limit};

/// Largest lifetime spread accepted, as a fraction of the mean lifetime: the normal lifetime
/// model (paper section IV.B) puts `Phi(-mean / sigma)` of the stages at a negative lifetime,
/// 0.13 % at a third; beyond that the model, and every probability built on it, is meaningless.
/// The FMU checks the same limit.
pub use staging::model::MAX_LIFETIME_SIGMA_FRACTION;

/// Checks the resolved design; every problem found is reported at once.
pub(super) fn check(d: &Design) -> Result<(), DesignError> {
    let mut problems = Vec::new();
    match orbit_limit(d.orbit.mu_m3_s2, d.orbit.initial_radius_m) {
        Some(OrbitLimit::BelowEarthMinimum) => problems.push(Problem {
            key: "orbit.initial_radius_km".into(),
            value: format!("{}", d.orbit.initial_radius_m / 1e3),
            accepted: format!(
                "at least {} km around Earth (equatorial radius {} km + 100 km): below that the \
                 orbit is inside the Earth or its atmosphere",
                EARTH_MIN_ORBIT_RADIUS_M / 1e3,
                EARTH_RADIUS_M / 1e3
            ),
        }),
        Some(OrbitLimit::PeriodTooShort) => problems.push(Problem {
            key: "orbit.initial_radius_km".into(),
            value: format!("{}", d.orbit.initial_radius_m / 1e3),
            accepted: format!(
                "a circular orbit of period at least {MIN_ORBIT_PERIOD_S} s (1 h) with \
                 orbit.mu_m3_s2 = {}; this one takes {:.4} s: a period below an hour lies \
                 inside any planet (1.4 h at the surface of the Earth, the densest planet)",
                d.orbit.mu_m3_s2,
                circular_period(d.orbit.mu_m3_s2, d.orbit.initial_radius_m)
            ),
        }),
        None => {}
    }
    let (mean_h, sigma_h) = (d.stack.lifetime_s / HOUR, d.stack.lifetime_sigma_s / HOUR);
    if sigma_h > MAX_LIFETIME_SIGMA_FRACTION * mean_h {
        problems.push(Problem {
            key: "stages.lifetime_sigma_h".into(),
            value: format!("{sigma_h}"),
            accepted: format!(
                "at most a third of stages.lifetime_h = {mean_h} h ({:.4} h): the normal \
                 lifetime model needs sigma well below the mean, so that negative lifetimes are \
                 negligible (0.13 % at a third)",
                MAX_LIFETIME_SIGMA_FRACTION * mean_h
            ),
        });
    }
    if problems.is_empty() { Ok(()) } else { Err(DesignError::Invalid(problems)) }
}
