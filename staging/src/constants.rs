//! Physical constants and unit factors: the workspace's one definition (the `units` crate),
//! re-exported here for the modules that have always offered them (`analytic::{G0, HOUR}`,
//! `trajectory::dynamics::*`) and for staging's users.

pub use units::{
    DAY, G0, HOUR, J_PER_WH, JULIAN_YEAR, MOON_ORBIT_RADIUS, MU_EARTH, R_EARTH, R_GEO,
};
