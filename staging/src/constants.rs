//! Physical constants and unit factors, defined once for the whole crate (and re-exported where
//! the modules have always offered them: `analytic::{G0, HOUR}`, `trajectory::dynamics::*`).

/// Standard gravity, m/s^2: converts specific impulse (s) to exhaust velocity, `c = Isp g0`
/// (paper eq 4).
pub const G0: f64 = 9.806_65;

/// Seconds in one hour (the sources quote lifetimes in hours).
pub const HOUR: f64 = 3600.0;

/// Seconds in one day.
pub const DAY: f64 = 24.0 * HOUR;

/// Seconds in a Julian year (365.25 days): the unit of the longest horizons.
pub const JULIAN_YEAR: f64 = 365.25 * DAY;

/// Joules in one watt-hour (capacitor energy densities are quoted in Wh/kg and Wh/L): the
/// capacitor model's constant, here with the other unit factors.
pub use thermal_fuse::capacitor::J_PER_WH;

/// Earth's gravitational parameter, m^3/s^2 (EGM96/WGS-84 value).
pub const MU_EARTH: f64 = 3.986_004_418e14;

/// Radius of the geostationary orbit, m (42 164 km: the paper's starting orbit, section VI).
pub const R_GEO: f64 = 42_164.0e3;

/// Mean equatorial radius of the Earth, m (WGS-84).
pub const R_EARTH: f64 = 6_378.137e3;

/// Mean Earth-Moon distance, m (the scale circle of the spiral plot, thesis Fig 3-2).
pub const MOON_ORBIT_RADIUS: f64 = 384_400.0e3;
