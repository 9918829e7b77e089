//! The physical constants and unit factors of stagesim, defined once for every crate (SI inside;
//! these convert the sources' hours, days, Wh and g to it). `staging::constants` re-exports
//! them beside the modules that have always offered them.

#![no_std]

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
