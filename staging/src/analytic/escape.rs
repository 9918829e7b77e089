//! Escape from a circular orbit with constant low thrust: escape time, Delta-V, stages, impulse
//! and firing-time ratio with the scalar factor `S` (paper eqs 23-29, thesis eqs 3.73-3.76).

use super::delta_v::mass_average;
use super::error::{AnalyticError, positive};
use super::stack::{MassAverage, StageStack};
use super::stages::{StagesRequired, stages_required_with_fuel};

/// Thrust pointing law during the escape spiral (paper section VI): the crate's one pointing
/// enum, [`crate::trajectory::PointingLaw`], with its converged scalar factor `S`.
pub use crate::trajectory::PointingLaw as Pointing;

/// Wiesel's scalar factor `2^(1/4)` (paper eq 23), the analytic value that `S` replaces.
pub const WIESEL_SCALE_FACTOR: f64 = 1.189_207_115_002_721;

/// Circular orbital velocity `v0 = sqrt(mu / r0)`, m/s.
pub fn circular_velocity(mu: f64, r0: f64) -> Result<f64, AnalyticError> {
    positive("mu (m^3/s^2)", mu)?;
    positive("r0 (m)", r0)?;
    Ok((mu / r0).sqrt())
}

/// Ratio of propulsive to local gravitational acceleration, `gamma = a_p r0^2 / mu`
/// (paper eq 23).
pub fn acceleration_ratio(mu: f64, r0: f64, accel: f64) -> Result<f64, AnalyticError> {
    positive("mu (m^3/s^2)", mu)?;
    positive("r0 (m)", r0)?;
    positive("propulsive acceleration (m/s^2)", accel)?;
    Ok(accel * r0 * r0 / mu)
}

/// Escape time `t_esc = v0 / a_p (1 - S gamma^(1/4))`, s (paper eq 25; eq 23 with
/// `S = 2^(1/4)`). Errors when `S gamma^(1/4) >= 1` (thrust too high for a spiral).
pub fn escape_time(mu: f64, r0: f64, accel: f64, s: f64) -> Result<f64, AnalyticError> {
    Ok(escape_delta_v(mu, r0, accel, s)? / accel)
}

/// Scalar factor from a (numerically found) escape time,
/// `S = (1 - a_p t_esc / v0) / gamma^(1/4)` (paper eq 24).
pub fn scale_factor_from_escape_time(
    mu: f64,
    r0: f64,
    accel: f64,
    escape_time: f64,
) -> Result<f64, AnalyticError> {
    positive("escape_time (s)", escape_time)?;
    let v0 = circular_velocity(mu, r0)?;
    let gamma = acceleration_ratio(mu, r0, accel)?;
    Ok((1.0 - accel * escape_time / v0) / gamma.powf(0.25))
}

/// Delta-V to escape, `dV_esc = a_p t_esc = v0 (1 - S gamma^(1/4))`, m/s (paper eq 26,
/// thesis eq 3.76).
pub fn escape_delta_v(mu: f64, r0: f64, accel: f64, s: f64) -> Result<f64, AnalyticError> {
    positive("S", s)?;
    let v0 = circular_velocity(mu, r0)?;
    let gamma = acceleration_ratio(mu, r0, accel)?;
    let factor = 1.0 - s * gamma.powf(0.25);
    if factor <= 0.0 {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "S gamma^(1/4)",
            1.0 - factor,
            "< 1 (low thrust); the spiral approximation does not hold",
        )));
    }
    Ok(v0 * factor)
}

/// Escape Delta-V of a stack from radius `r0` (m) around `mu`, with `a_p = F / m0`: paper eq 26
/// applied to the stack.
pub fn stack_escape_delta_v(
    stack: &StageStack,
    mu: f64,
    r0: f64,
    s: f64,
) -> Result<f64, AnalyticError> {
    stack.validate()?;
    escape_delta_v(mu, r0, stack.initial_acceleration(), s)
}

/// Stages required for escape (paper eq 27): paper eq 7 with `dV = v0 (1 - S gamma^(1/4))`.
pub fn escape_stages_required(
    stack: &StageStack,
    mu: f64,
    r0: f64,
    s: f64,
) -> Result<StagesRequired, AnalyticError> {
    stages_required_with_fuel(stack, stack_escape_delta_v(stack, mu, r0, s)?)
}

/// Impulse each of `n` stages must give for escape (paper eq 28),
/// `F L = (m0 - (n-1) m_s/2) / (n (1/dV_esc + 1/(2c)))`, N s, with `dV_esc` from the stack's
/// own initial acceleration.
pub fn escape_stage_impulse(
    stack: &StageStack,
    n: f64,
    mu: f64,
    r0: f64,
    s: f64,
) -> Result<f64, AnalyticError> {
    positive("n (stages)", n)?;
    let dv = stack_escape_delta_v(stack, mu, r0, s)?;
    let m = mass_average(stack, n, MassAverage::NoFuel)?;
    Ok(m / (n * (1.0 / dv + 0.5 / stack.exhaust_velocity())))
}

/// Firing-time ratio staged / un-staged for escape (paper eq 29): paper eq 11 with
/// `dV = v0 (1 - S gamma^(1/4))`.
pub fn escape_firing_time_ratio(
    stack: &StageStack,
    mu: f64,
    r0: f64,
    s: f64,
) -> Result<f64, AnalyticError> {
    let dv = stack_escape_delta_v(stack, mu, r0, s)?;
    super::firing_time::firing_time_ratio_with_fuel(stack, dv)
}
