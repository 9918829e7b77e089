//! The escape-time scalar factor `S` of paper eq 24 / Table 2 (thesis eq 3.74, Table 3.1).
//!
//! `S = (1 - a_p t_esc / v0) / gamma^(1/4)`, where `t_esc` comes from propagating the escape spiral
//! with a **constant propulsive acceleration** `a_p` (no mass loss) from a circular orbit, and
//! `gamma = a_p / (mu / r0^2)`. In units `mu = r0 = 1` the problem depends on `gamma` alone.

use super::error::TrajectoryError;
use super::escape::{EscapeProblem, PropulsionModel, propagate_escape};
use super::integrator::{Stats, Tolerances};
use super::pointing::PointingLaw;

/// Paper Table 2: `(gamma, S angular pointing, S velocity pointing)`.
pub const PAPER_TABLE_2: [(f64, f64, f64); 4] = [
    (1e-2, 0.7551, 0.8053),
    (1e-3, 0.7554, 0.8081),
    (1e-4, 0.7555, 0.8082),
    (1e-5, 0.7555, 0.8082),
];

/// One numerically determined scalar factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SFactor {
    /// Acceleration ratio gamma.
    pub gamma: f64,
    /// Pointing law.
    pub pointing: PointingLaw,
    /// Scalar factor S (paper eq 24).
    pub s: f64,
    /// Escape time in units of `sqrt(r0^3 / mu)` (one radian of the initial orbit).
    pub escape_time: f64,
    /// Revolutions to escape.
    pub revolutions: f64,
    /// Integrator work.
    pub stats: Stats,
}

/// Propagates the constant-acceleration escape for `gamma` and returns `S` (paper eq 24).
///
/// # Errors
/// [`TrajectoryError::OutOfRange`] unless `1e-7 <= gamma <= 0.1` (the circular-orbit spiral
/// exists and fits the step budget), or `rtol` is invalid.
pub fn s_factor(gamma: f64, pointing: PointingLaw, rtol: f64) -> Result<SFactor, TrajectoryError> {
    if !(1e-7..=0.1).contains(&gamma) {
        return Err(TrajectoryError::invalid("gamma", gamma, "[1e-7, 0.1]"));
    }
    // Dimensionless units: mu = r0 = 1, v0 = 1, a_p = gamma.
    let tolerances = Tolerances::new(rtol, rtol)?.with_event_time_tol(1e-9)?;
    let problem = EscapeProblem {
        mu: 1.0,
        r0: 1.0,
        m0: 1.0,
        thrust: gamma,
        exhaust_velocity: 1.0,
        pointing,
        model: PropulsionModel::ConstantAcceleration,
        staging: None,
        tolerances,
        max_time: 100.0 / gamma,
    };
    let res = propagate_escape(&problem)?;
    if !res.escaped {
        return Err(TrajectoryError::invalid("gamma (no escape reached)", gamma, "[1e-7, 0.1]"));
    }
    let s = (1.0 - gamma * res.time) / gamma.powf(0.25);
    Ok(SFactor {
        gamma,
        pointing,
        s,
        escape_time: res.time,
        revolutions: res.revolutions,
        stats: res.stats,
    })
}
