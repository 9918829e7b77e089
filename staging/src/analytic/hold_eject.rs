//! When to eject a stage whose thrust dropped: the hold time `t_n^+` that keeps the success
//! probability at the `k`-sigma level (paper eqs 17-22, thesis eqs 3.63-3.69).

use super::error::{AnalyticError, finite, non_negative, positive};
use super::stack::{MassAverage, StageStack};

/// A stage whose thrust dropped from `F` to `zeta F` partway through its firing.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Degradation {
    /// The degraded stage `n`, 1-based (1 = the first stage fired).
    pub stage: u32,
    /// Firing times of stages `1..n-1`, s (paper eq 17); length must be `n - 1`.
    #[cfg_attr(feature = "serde", serde(rename = "previous_firing_times_s"))]
    pub previous_firing_times: Vec<f64>,
    /// Time stage `n` fired at nominal thrust before the drop, `t_n^-`, s (paper eq 18).
    #[cfg_attr(feature = "serde", serde(rename = "time_before_drop_s"))]
    pub time_before_drop: f64,
    /// Thrust reduction factor `zeta` in (0, 1]: degraded thrust is `zeta F` (paper section V.A).
    pub thrust_factor: f64,
}

/// The autonomous decision of paper section V.A.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum HoldRegime {
    /// `t_n^+ <= 0`: the remaining stages already cover the target; eject now.
    EjectNow,
    /// `0 < t_n^+ <= t*`: keep firing the degraded stage for `t_n^+`, then eject.
    Hold,
    /// `t_n^+ > t*`: the degraded stage is unlikely to last that long; the success probability
    /// will be below the `k`-sigma level.
    Unlikely,
}

/// The hold-and-eject terms of paper eqs 17-22, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct HoldDecision {
    /// Delta-V of stages `1..n-1`, m/s (paper eq 17).
    #[cfg_attr(feature = "serde", serde(rename = "delta_v_previous_m_s"))]
    pub delta_v_previous: f64,
    /// Delta-V of stage `n` before the drop, m/s (paper eq 18).
    #[cfg_attr(feature = "serde", serde(rename = "delta_v_before_drop_m_s"))]
    pub delta_v_before_drop: f64,
    /// Worst-case (`k`-sigma) Delta-V of stages `n+1..N`, m/s (paper eq 19).
    #[cfg_attr(feature = "serde", serde(rename = "delta_v_remaining_m_s"))]
    pub delta_v_remaining: f64,
    /// Time-averaged mass over stages `n+1..N`, kg (paper eq 20 / thesis eq 3.66).
    #[cfg_attr(feature = "serde", serde(rename = "remaining_mass_average_kg"))]
    pub remaining_mass_average: f64,
    /// Delta-V the degraded stage must still give, `dV_n^+`, m/s (paper eq 21).
    #[cfg_attr(feature = "serde", serde(rename = "delta_v_required_m_s"))]
    pub delta_v_required: f64,
    /// Required further firing at reduced thrust, `t_n^+`, s (paper eq 22); <= 0 means none.
    #[cfg_attr(feature = "serde", serde(rename = "hold_time_s"))]
    pub hold_time: f64,
    /// Decision for the given `t*`.
    pub regime: HoldRegime,
}

/// Hold time `t_n^+` and decision for a degraded stage (paper eqs 17-22, thesis eqs 3.63-3.69).
///
/// `target_delta_v` is `dV_d` (m/s); `sigmas` is `k` in eq 19 (3 for the paper's "99.9 %");
/// `max_hold_time` is `t*` (s), the longest the degraded stage can reasonably be expected to
/// fire. `mass_average` picks paper eq 20 (`WithFuel`) or thesis eq 3.66 (`NoFuel`); the paper's
/// published 342 h follows from `NoFuel`. Masses in eqs 17, 18 and 22 are the dry-drop masses
/// `m0 - (i-1) m_s`, as printed.
pub fn hold_and_eject(
    stack: &StageStack,
    degradation: &Degradation,
    target_delta_v: f64,
    sigmas: f64,
    max_hold_time: f64,
    mass_average: MassAverage,
) -> Result<HoldDecision, AnalyticError> {
    stack.validate_with_stages()?;
    positive("target_delta_v (m/s)", target_delta_v)?;
    finite("sigmas", sigmas)?;
    non_negative("max_hold_time (s)", max_hold_time)?;
    non_negative("time_before_drop (s)", degradation.time_before_drop)?;
    let zeta = degradation.thrust_factor;
    if !(zeta > 0.0 && zeta <= 1.0) {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "thrust_factor",
            zeta,
            "0 < zeta <= 1",
        )));
    }
    let big_n = stack.stages;
    let n = degradation.stage;
    if n == 0 || n > big_n {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "degraded stage",
            u64::from(n) as f64,
            format!("1..={big_n}"),
        )));
    }
    if degradation.previous_firing_times.len() != (n - 1) as usize {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "previous_firing_times (entries)",
            degradation.previous_firing_times.len() as u64 as f64,
            format!("{} (one per stage before stage {n})", n - 1),
        )));
    }
    let f = stack.thrust;
    let m0 = stack.initial_mass;
    let ms = stack.stage_dry_mass;
    let mut dv_prev = 0.0;
    for (i, &t) in degradation.previous_firing_times.iter().enumerate() {
        non_negative("previous firing time (s)", t)?;
        dv_prev += f * t / stage_mass(m0, ms, i as u32 + 1, big_n)?;
    }
    let m_n = stage_mass(m0, ms, n, big_n)?;
    let dv_before = f * degradation.time_before_drop / m_n;

    let remaining = f64::from(big_n - n);
    let mut m_bar = m0 - 0.5 * f64::from(big_n + n - 1) * ms;
    if mass_average == MassAverage::WithFuel {
        m_bar -= 0.5 * remaining * stack.fuel_burned_per_stage();
    }
    let dv_rest = if big_n == n {
        0.0
    } else {
        if m_bar <= 0.0 {
            return Err(AnalyticError::MassExhausted {
                what: "mass average of the remaining stages",
                mass_kg: m_bar,
                stages: remaining,
            });
        }
        f / m_bar * (remaining * stack.lifetime - sigmas * remaining.sqrt() * stack.lifetime_sigma)
    };
    let dv_required = target_delta_v - dv_prev - dv_before - dv_rest;
    let hold_time = m_n / (zeta * f) * dv_required;
    let regime = if hold_time <= 0.0 {
        HoldRegime::EjectNow
    } else if hold_time <= max_hold_time {
        HoldRegime::Hold
    } else {
        HoldRegime::Unlikely
    };
    Ok(HoldDecision {
        delta_v_previous: dv_prev,
        delta_v_before_drop: dv_before,
        delta_v_remaining: dv_rest,
        remaining_mass_average: m_bar,
        delta_v_required: dv_required,
        hold_time,
        regime,
    })
}

/// Dry-drop mass while stage `i` (1-based) fires, `m0 - (i-1) m_s`, kg.
fn stage_mass(m0: f64, ms: f64, i: u32, stages: u32) -> Result<f64, AnalyticError> {
    let m = m0 - f64::from(i - 1) * ms;
    if m > 0.0 {
        Ok(m)
    } else {
        Err(AnalyticError::MassExhausted {
            what: "mass of the firing stage",
            mass_kg: m,
            stages: f64::from(stages),
        })
    }
}
