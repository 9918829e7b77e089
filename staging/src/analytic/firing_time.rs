//! Firing time of staged and un-staged systems for a mission and their ratio `tau`
//! (paper eqs 9-11, thesis eqs 3.48-3.54).

use super::error::{AnalyticError, positive};
use super::stack::{MassAverage, StageStack};
use super::stages::{stages_required_no_fuel, stages_required_with_fuel};

/// Un-staged firing time without fuel depletion, `T_u = dV m0 / F`, s (thesis eq 3.48).
pub fn unstaged_time_no_fuel(stack: &StageStack, delta_v: f64) -> Result<f64, AnalyticError> {
    stack.validate()?;
    positive("delta_v (m/s)", delta_v)?;
    Ok(delta_v * stack.initial_mass / stack.thrust)
}

/// Un-staged firing time with fuel depletion, `T_u = m0 c / F (1 - exp(-dV/c))`, s
/// (paper eq 9, thesis eq 3.52).
pub fn unstaged_time_with_fuel(stack: &StageStack, delta_v: f64) -> Result<f64, AnalyticError> {
    stack.validate()?;
    positive("delta_v (m/s)", delta_v)?;
    let c = stack.exhaust_velocity();
    Ok(stack.initial_mass * c / stack.thrust * -(-delta_v / c).exp_m1())
}

/// Staged firing time `T_s = N L` with the raw stage count of thesis eq 3.36 (no fuel), s
/// (thesis eq 3.50).
pub fn staged_time_no_fuel(stack: &StageStack, delta_v: f64) -> Result<f64, AnalyticError> {
    Ok(stages_required_no_fuel(stack, delta_v)?.raw * stack.lifetime)
}

/// Staged firing time `T_s = N L` with the raw stage count of paper eq 7, s (paper eq 10,
/// thesis eq 3.53).
pub fn staged_time_with_fuel(stack: &StageStack, delta_v: f64) -> Result<f64, AnalyticError> {
    Ok(stages_required_with_fuel(stack, delta_v)?.raw * stack.lifetime)
}

/// Firing-time ratio without fuel depletion,
/// `tau = (1 + m_s/(2 m0)) / (1 + dV m_s / (2 F L))` (thesis eq 3.51).
pub fn firing_time_ratio_no_fuel(stack: &StageStack, delta_v: f64) -> Result<f64, AnalyticError> {
    stack.validate()?;
    positive("delta_v (m/s)", delta_v)?;
    let ms = stack.stage_dry_mass;
    Ok((1.0 + 0.5 * ms / stack.initial_mass) / (1.0 + 0.5 * delta_v * ms / stack.stage_impulse()))
}

/// Firing-time ratio with fuel depletion,
/// `tau = 1/(1 - exp(-dV/c)) (1 + m_s/(2 m0)) / (1/2 + m_s c / (2 F L) + c / dV)`
/// (paper eq 11, thesis eq 3.54).
pub fn firing_time_ratio_with_fuel(stack: &StageStack, delta_v: f64) -> Result<f64, AnalyticError> {
    stack.validate()?;
    positive("delta_v (m/s)", delta_v)?;
    let ms = stack.stage_dry_mass;
    let c = stack.exhaust_velocity();
    Ok(1.0 / -(-delta_v / c).exp_m1() * (1.0 + 0.5 * ms / stack.initial_mass)
        / (0.5 + 0.5 * ms * c / stack.stage_impulse() + c / delta_v))
}

/// Firing-time ratio for either mass average (thesis eq 3.51 or paper eq 11).
pub fn firing_time_ratio(
    stack: &StageStack,
    delta_v: f64,
    model: MassAverage,
) -> Result<f64, AnalyticError> {
    match model {
        MassAverage::NoFuel => firing_time_ratio_no_fuel(stack, delta_v),
        MassAverage::WithFuel => firing_time_ratio_with_fuel(stack, delta_v),
    }
}
