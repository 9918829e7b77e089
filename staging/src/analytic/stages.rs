//! Stages required for a mission and the per-stage impulse (thrust x lifetime) it needs
//! (paper eqs 7-8, thesis eqs 3.35-3.38).

use super::delta_v::mass_average;
use super::error::{AnalyticError, positive};
use super::stack::{MassAverage, StageStack};

/// Stages needed for a Delta-V: the raw, non-integer count of the closed form and the count to
/// build (rounded up; paper section III: the fraction is the last stage's used share of its life).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StagesRequired {
    /// Raw value of the closed form (may be fractional).
    pub raw: f64,
    /// `ceil(raw)`, at least 1: the stages to build.
    pub rounded: u32,
}

impl StagesRequired {
    fn from_raw(raw: f64) -> Result<Self, AnalyticError> {
        if !(raw.is_finite() && raw > 0.0 && raw < f64::from(u32::MAX)) {
            return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
                "stages required",
                raw,
                "a finite positive count",
            )));
        }
        Ok(Self { raw, rounded: (raw.ceil() as u32).max(1) })
    }
}

/// Stages required with fuel depletion:
/// `N = (m0 + m_s/2) / (m_s/2 + F L / dV + F L / (2c))` (paper eq 7, thesis eq 3.35).
///
/// `stack.stages` is not used. The closed form is finite for any Delta-V; whether that many
/// stages fit on the spacecraft is checked by `exact::stages_required`.
pub fn stages_required_with_fuel(
    stack: &StageStack,
    delta_v: f64,
) -> Result<StagesRequired, AnalyticError> {
    stack.validate()?;
    positive("delta_v (m/s)", delta_v)?;
    let fl = stack.stage_impulse();
    let ms = stack.stage_dry_mass;
    StagesRequired::from_raw(
        (stack.initial_mass + 0.5 * ms)
            / (0.5 * ms + fl / delta_v + 0.5 * fl / stack.exhaust_velocity()),
    )
}

/// Stages required without fuel depletion: `N = (m0 + m_s/2) / (m_s/2 + F L / dV)`
/// (thesis eq 3.36, the `c -> infinity` limit of paper eq 7). `stack.stages` is not used.
pub fn stages_required_no_fuel(
    stack: &StageStack,
    delta_v: f64,
) -> Result<StagesRequired, AnalyticError> {
    stack.validate()?;
    positive("delta_v (m/s)", delta_v)?;
    let ms = stack.stage_dry_mass;
    StagesRequired::from_raw(
        (stack.initial_mass + 0.5 * ms) / (0.5 * ms + stack.stage_impulse() / delta_v),
    )
}

/// Stages required for either mass average (thesis eq 3.36 or paper eq 7).
pub fn stages_required(
    stack: &StageStack,
    delta_v: f64,
    model: MassAverage,
) -> Result<StagesRequired, AnalyticError> {
    match model {
        MassAverage::NoFuel => stages_required_no_fuel(stack, delta_v),
        MassAverage::WithFuel => stages_required_with_fuel(stack, delta_v),
    }
}

/// Impulse each of `n` stages must give for a Delta-V:
/// `F L = dV / n * (m0 - (n-1) m_s / 2) / (1 + dV / (2c))`, N s (paper eq 8): the fuel-neglected
/// impulse, lowered by the fuel's share of the averaged mass.
///
/// Uses `stack.initial_mass`, `stack.stage_dry_mass` and `stack.specific_impulse` only.
pub fn stage_impulse_required(
    stack: &StageStack,
    delta_v: f64,
    n: f64,
) -> Result<f64, AnalyticError> {
    let no_fuel = stage_impulse_required_no_fuel(stack, delta_v, n)?;
    Ok(no_fuel / (1.0 + 0.5 * delta_v / stack.exhaust_velocity()))
}

/// Impulse each of `n` stages must give for a Delta-V with fuel neglected:
/// `F L = dV / n * (m0 - (n-1) m_s / 2)`, N s (thesis eq 3.36 solved for `F L`; the
/// `c -> infinity` limit of paper eq 8, behind thesis Fig 3-13).
///
/// Uses `stack.initial_mass` and `stack.stage_dry_mass` only.
pub fn stage_impulse_required_no_fuel(
    stack: &StageStack,
    delta_v: f64,
    n: f64,
) -> Result<f64, AnalyticError> {
    positive("delta_v (m/s)", delta_v)?;
    positive("n (stages)", n)?;
    let m = mass_average(stack, n, MassAverage::NoFuel)?;
    Ok(delta_v / n * m)
}

/// Impulse each of `n` stages must give for either mass average (the no-fuel limit or paper
/// eq 8), N s.
pub fn stage_impulse_required_for(
    stack: &StageStack,
    delta_v: f64,
    n: f64,
    model: MassAverage,
) -> Result<f64, AnalyticError> {
    match model {
        MassAverage::NoFuel => stage_impulse_required_no_fuel(stack, delta_v, n),
        MassAverage::WithFuel => stage_impulse_required(stack, delta_v, n),
    }
}

/// Thrust needed for a given stage lifetime (s): `F = eq 8 / L`, N (thesis eq 3.37; with a fixed
/// stage count `F L` is constant, thesis eq 3.38).
pub fn thrust_required(
    stack: &StageStack,
    delta_v: f64,
    n: f64,
    lifetime: f64,
) -> Result<f64, AnalyticError> {
    positive("lifetime (s)", lifetime)?;
    Ok(stage_impulse_required(stack, delta_v, n)? / lifetime)
}

/// Stage lifetime needed for a given thrust (N): `L = eq 8 / F`, s (thesis eq 3.38).
pub fn lifetime_required(
    stack: &StageStack,
    delta_v: f64,
    n: f64,
    thrust: f64,
) -> Result<f64, AnalyticError> {
    positive("thrust (N)", thrust)?;
    Ok(stage_impulse_required(stack, delta_v, n)? / thrust)
}
