//! Monte Carlo check of the hold-and-eject decision (paper section V.A, Fig 9): the Delta-V
//! distribution when a degraded stage is ejected at once versus held at reduced thrust.

use super::engine::{Partial, RandomStages};
use super::{MonteCarloConfig, MonteCarloResult, Progress};
use crate::analytic::error::{finite, non_negative};
use crate::analytic::{AnalyticError, Degradation, StageStack};
use crate::exact::FuelModel;

/// Delta-V distributions of both choices for the same degradation.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct HoldComparison {
    /// Extra firing of the degraded stage in the hold choice, s.
    #[cfg_attr(feature = "serde", serde(rename = "hold_time_s"))]
    pub hold_time: f64,
    /// The degraded stage ejected at the drop.
    pub immediate: MonteCarloResult,
    /// The degraded stage fired `hold_time` more at `zeta F`, then ejected.
    pub hold: MonteCarloResult,
}

/// Builds the random tail after the degraded stage: stages `1..n-1` fired their given times,
/// stage `n` fired `t_n^-` at `F` and `hold_time` at `zeta F`, then was ejected.
fn tail(
    stack: &StageStack,
    d: &Degradation,
    hold_time: f64,
    model: FuelModel,
) -> Result<RandomStages, AnalyticError> {
    stack.validate_with_stages()?;
    non_negative("hold_time (s)", hold_time)?;
    non_negative("time_before_drop (s)", d.time_before_drop)?;
    if !(d.thrust_factor > 0.0 && d.thrust_factor <= 1.0) {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "thrust_factor",
            d.thrust_factor,
            "0 < zeta <= 1",
        )));
    }
    if d.stage == 0 || d.stage > stack.stages {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "degraded stage",
            u64::from(d.stage) as f64,
            format!("1..={}", stack.stages),
        )));
    }
    if d.previous_firing_times.len() != (d.stage - 1) as usize {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "previous_firing_times (entries)",
            d.previous_firing_times.len() as u64 as f64,
            format!("{} (one per stage before stage {})", d.stage - 1, d.stage),
        )));
    }
    let f = stack.thrust;
    let c = stack.exhaust_velocity();
    // Thrust-time products of the deterministic stages: F t for stages 1..n-1, then
    // F t_n^- + zeta F t_hold for stage n.
    let mut impulses: Vec<f64> = Vec::with_capacity(d.stage as usize);
    for &t in &d.previous_firing_times {
        non_negative("previous firing time (s)", t)?;
        impulses.push(f * t);
    }
    impulses.push(f * d.time_before_drop + d.thrust_factor * f * hold_time);
    let mut m = stack.initial_mass;
    let mut dv = 0.0;
    for i in impulses {
        let (gain, m_end, drop) = match model {
            FuelModel::Neglected => (i / m, m, stack.stage_dry_mass),
            FuelModel::Burned => {
                let b = i / c;
                (c * (m / (m - b)).ln(), m - b, stack.stage_dry_mass)
            }
            FuelModel::Loaded => {
                let b = (i / c).min(stack.fuel_per_stage);
                (c * (m / (m - b)).ln(), m - b, stack.stage_dry_mass + stack.fuel_per_stage - b)
            }
        };
        if !(m_end > 0.0 && gain.is_finite()) {
            return Err(AnalyticError::MassExhausted {
                what: "spacecraft mass while the first stages fire",
                mass_kg: m_end,
                stages: f64::from(stack.stages),
            });
        }
        dv += gain;
        m = m_end - drop;
    }
    Ok(RandomStages {
        offset_delta_v: dv,
        start_mass: m,
        stages: stack.stages - d.stage,
        thrust: f,
        exhaust_velocity: c,
        dry_mass: stack.stage_dry_mass,
        fuel_per_stage: stack.fuel_per_stage,
        lifetime: stack.lifetime,
        lifetime_sigma: stack.lifetime_sigma,
        model,
    })
}

/// Monte Carlo of the total Delta-V after a degradation when the degraded stage fires
/// `hold_time` seconds more at `zeta F` (0 = immediate eject) and the later stages fire to
/// random `N(L, sigma_L^2)` lifetimes truncated at zero. The hold is taken as completed (paper
/// section V.A). VALIDATION reproduces the paper's 72.8 % / 99.9 % with [`FuelModel::Neglected`].
pub fn degraded_delta_v(
    stack: &StageStack,
    degradation: &Degradation,
    hold_time: f64,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
    progress: Option<Progress<'_>>,
) -> Result<MonteCarloResult, AnalyticError> {
    finite("target_delta_v (m/s)", target_delta_v)?;
    let t = tail(stack, degradation, hold_time, model)?;
    let range = match config.range {
        Some(r) => r,
        None => t.default_range()?,
    };
    super::engine::run(&t, target_delta_v, config, range, progress)
}

/// Immediate eject vs hold-and-eject (paper Fig 9): both runs use the same seed (common random
/// numbers for the later stages' lifetimes) and the same histogram range, so their densities
/// plot on shared bins. `progress` sees the samples of both runs.
pub fn hold_and_eject_comparison(
    stack: &StageStack,
    degradation: &Degradation,
    hold_time: f64,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
    progress: Option<Progress<'_>>,
) -> Result<HoldComparison, AnalyticError> {
    let (now, held, hold_time, range) =
        both(stack, degradation, hold_time, model, target_delta_v, config)?;
    Ok(HoldComparison {
        hold_time,
        immediate: super::engine::run(&now, target_delta_v, config, range, progress)?,
        hold: super::engine::run(&held, target_delta_v, config, range, progress)?,
    })
}

/// A shard of [`hold_and_eject_comparison`]: the same chunks of both choices.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HoldShard {
    /// Chunks of the immediate eject.
    pub immediate: Vec<Partial>,
    /// The same chunks of the hold.
    pub hold: Vec<Partial>,
}

/// Chunks `chunks` (of [`super::chunk_count`]) of both choices of
/// [`hold_and_eject_comparison`].
///
/// # Errors
/// As [`hold_and_eject_comparison`]; a range outside the run's chunks.
pub fn hold_and_eject_shard(
    stack: &StageStack,
    degradation: &Degradation,
    hold_time: f64,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
    chunks: std::ops::Range<u64>,
) -> Result<HoldShard, AnalyticError> {
    let (now, held, _, range) = both(stack, degradation, hold_time, model, target_delta_v, config)?;
    let run = |t: &RandomStages| {
        super::engine::run_chunks(t, target_delta_v, config, range, chunks.clone(), None)
    };
    Ok(HoldShard { immediate: run(&now)?, hold: run(&held)? })
}

/// [`hold_and_eject_comparison`] from every chunk's shard (any split, any order): the same
/// numbers as one run.
///
/// # Errors
/// As [`hold_and_eject_comparison`]; shards that are not each chunk once.
pub fn hold_and_eject_merge(
    stack: &StageStack,
    degradation: &Degradation,
    hold_time: f64,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
    shards: Vec<HoldShard>,
) -> Result<HoldComparison, AnalyticError> {
    let (now, held, hold_time, _) =
        both(stack, degradation, hold_time, model, target_delta_v, config)?;
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for s in shards {
        a.extend(s.immediate);
        b.extend(s.hold);
    }
    Ok(HoldComparison {
        hold_time,
        immediate: super::engine::finish(&now, target_delta_v, config, a)?,
        hold: super::engine::finish(&held, target_delta_v, config, b)?,
    })
}

/// Both choices' random tails, the hold time checked, and their shared histogram range.
fn both(
    stack: &StageStack,
    degradation: &Degradation,
    hold_time: f64,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
) -> Result<(RandomStages, RandomStages, f64, (f64, f64)), AnalyticError> {
    finite("target_delta_v (m/s)", target_delta_v)?;
    let hold_time = non_negative("hold_time (s)", hold_time)?;
    let now = tail(stack, degradation, 0.0, model)?;
    let held = tail(stack, degradation, hold_time, model)?;
    let range = match config.range {
        Some(r) => r,
        None => {
            let (a, b) = now.default_range()?;
            let (c, d) = held.default_range()?;
            (a.min(c), b.max(d))
        }
    };
    Ok((now, held, hold_time, range))
}
