//! Delta-V of a stack from the mass-averaging approximation (paper eqs 1-6, thesis 3.24-3.33).

use super::error::AnalyticError;
use super::stack::{MassAverage, StageStack};

/// Time-averaged spacecraft mass over `n` stages, kg.
///
/// [`MassAverage::NoFuel`]: `m0 - (n-1) m_s / 2` (paper eq 2, thesis eq 3.25).
/// [`MassAverage::WithFuel`]: `m0 - (n-1) m_s / 2 - n F L / (2c)` (paper eq 5, thesis eq 3.32).
/// `n` may be fractional (eq 7 gives non-integer stage counts). Errors when the average is not
/// positive, i.e. the mass-averaging approximation has no meaning for this stack.
pub fn mass_average(stack: &StageStack, n: f64, model: MassAverage) -> Result<f64, AnalyticError> {
    stack.validate()?;
    let mut m = stack.initial_mass - 0.5 * (n - 1.0) * stack.stage_dry_mass;
    if model == MassAverage::WithFuel {
        m -= 0.5 * n * stack.fuel_burned_per_stage();
    }
    if m > 0.0 && m.is_finite() {
        Ok(m)
    } else {
        Err(AnalyticError::MassExhausted { what: "time-averaged mass", mass_kg: m, stages: n })
    }
}

/// Delta-V without fuel depletion as the exact sum `sum_i F L / (m0 - (i-1) m_s)`, m/s
/// (paper eq 1, thesis eq 3.24). Errors if some stage would fire on a non-positive mass.
pub fn delta_v_sum_no_fuel(stack: &StageStack) -> Result<f64, AnalyticError> {
    stack.validate_with_stages()?;
    let impulse = stack.stage_impulse();
    let mut dv = 0.0;
    for i in 0..stack.stages {
        let m = stack.initial_mass - f64::from(i) * stack.stage_dry_mass;
        if m <= 0.0 {
            return Err(AnalyticError::MassExhausted {
                what: "mass of the firing stage",
                mass_kg: m,
                stages: f64::from(stack.stages),
            });
        }
        dv += impulse / m;
    }
    Ok(dv)
}

/// Delta-V without fuel depletion, mass-averaged: `N F L / (m0 - (N-1) m_s / 2)`, m/s
/// (paper eq 3, thesis eq 3.26). Under-estimates eq 1 (about -0.7 % at N = 10 on the baseline).
pub fn delta_v_no_fuel(stack: &StageStack) -> Result<f64, AnalyticError> {
    stack.validate_with_stages()?;
    let n = f64::from(stack.stages);
    Ok(n * stack.stage_impulse() / mass_average(stack, n, MassAverage::NoFuel)?)
}

/// Delta-V with fuel depletion, mass-averaged:
/// `N F L / (m0 - (N-1) m_s / 2 - N F L / (2c))`, m/s (paper eq 6, thesis eq 3.33).
/// Under-estimates the per-stage rocket equation (`exact::delta_v`), by < 5 % for N <= 10 at
/// Isp 1000 s.
pub fn delta_v_with_fuel(stack: &StageStack) -> Result<f64, AnalyticError> {
    stack.validate_with_stages()?;
    let n = f64::from(stack.stages);
    Ok(n * stack.stage_impulse() / mass_average(stack, n, MassAverage::WithFuel)?)
}

/// Delta-V of the mass-averaged approximation for either mass average (eq 3 or eq 6), m/s.
pub fn delta_v(stack: &StageStack, model: MassAverage) -> Result<f64, AnalyticError> {
    match model {
        MassAverage::NoFuel => delta_v_no_fuel(stack),
        MassAverage::WithFuel => delta_v_with_fuel(stack),
    }
}

/// Total fuel the stack burns over its mean lifetimes, `m_f = N F L / c`, kg (paper eq 4,
/// thesis eq 3.31).
pub fn total_fuel(stack: &StageStack) -> f64 {
    f64::from(stack.stages) * stack.fuel_burned_per_stage()
}
