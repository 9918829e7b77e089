//! Monte Carlo of the stack's Delta-V with normally distributed stage lifetimes (paper eq 13,
//! truncated at zero), the exact Delta-V per sample, and of immediate-eject vs hold-and-eject
//! after a thrust drop (paper Fig 8, Fig 9, section V).
//!
//! Seeded and parallel: samples are split into chunks of [`CHUNK_SAMPLES`], chunk `k` draws from
//! the ChaCha8 stream `k` of the seed, and chunk results are merged in order, so a seed gives
//! identical numbers whatever the number of rayon threads. No I/O: an optional progress
//! callback is told how many samples each finished chunk held.
//!
//! The chunks are also the shards of a distributed run: `*_shard` computes a range of chunks
//! (their [`Partial`] sums, serialisable), `*_merge` folds every chunk's sums in chunk order,
//! which is exactly what one run does, so the merged result equals the single run bit for bit
//! (counts, moments, extremes and histogram alike) however the chunks were split.

mod engine;
pub mod hold_eject;
pub mod stats;

pub use engine::Partial;
pub use hold_eject::{
    HoldComparison, HoldShard, degraded_delta_v, hold_and_eject_comparison, hold_and_eject_merge,
    hold_and_eject_shard,
};
pub use stats::{Histogram, Summary};

use crate::analytic::{AnalyticError, StageStack};
use crate::exact::FuelModel;
use engine::RandomStages;

/// Samples per chunk: the unit of parallel work and of random-stream assignment.
pub const CHUNK_SAMPLES: u64 = 8192;

/// Progress callback: called once per finished chunk with the number of samples it held (the
/// calls sum to the sample count). Called from worker threads, in no particular order.
pub type Progress<'a> = &'a (dyn Fn(u64) + Sync);

/// Monte Carlo settings.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MonteCarloConfig {
    /// Number of samples (>= 1).
    pub samples: u64,
    /// Seed of the ChaCha8 streams.
    pub seed: u64,
    /// Histogram bins (>= 1).
    pub bins: usize,
    /// Histogram range, m/s; `None` = centred on the Delta-V at mean lifetimes, +- 7 approximate
    /// standard deviations.
    #[cfg_attr(feature = "serde", serde(rename = "range_m_s"))]
    pub range: Option<(f64, f64)>,
}

impl Default for MonteCarloConfig {
    /// 1e6 samples (the paper's count), seed 2020, 200 bins, automatic range.
    fn default() -> Self {
        Self { samples: 1_000_000, seed: 2020, bins: 200, range: None }
    }
}

impl MonteCarloConfig {
    /// A configuration with `samples` samples and `seed`, other settings default.
    pub fn new(samples: u64, seed: u64) -> Self {
        Self { samples, seed, ..Self::default() }
    }

    fn validate(&self) -> Result<(), AnalyticError> {
        if self.samples == 0 {
            return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
                "samples", 0 as f64, ">= 1",
            )));
        }
        if self.bins == 0 || self.bins > 1_000_000 {
            return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
                "histogram bins",
                self.bins as u64 as f64,
                "1..=1000000",
            )));
        }
        Ok(())
    }
}

/// Outcome of one Monte Carlo run.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MonteCarloResult {
    /// Summary statistics of the Delta-V samples.
    pub summary: Summary,
    /// Histogram of the Delta-V samples.
    pub histogram: Histogram,
    /// Delta-V counted as success (sample >= target), m/s.
    #[cfg_attr(feature = "serde", serde(rename = "target_delta_v_m_s"))]
    pub target_delta_v: f64,
    /// Fraction of samples reaching `target_delta_v`.
    pub success_probability: f64,
    /// Seed used.
    pub seed: u64,
    /// Rayon threads available during the run (results do not depend on it).
    pub threads: usize,
}

/// Monte Carlo of the Delta-V of `stack` (all `stack.stages` stages) with every stage's lifetime
/// drawn from `N(L, sigma_L^2)` truncated at zero, exact Delta-V per sample under `model`
/// (paper Fig 8 uses [`FuelModel::Burned`]). `target_delta_v` (m/s) sets the success count.
pub fn delta_v_distribution(
    stack: &StageStack,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
    progress: Option<Progress<'_>>,
) -> Result<MonteCarloResult, AnalyticError> {
    let (stages, range) = delta_v_stages(stack, model, target_delta_v, config)?;
    engine::run(&stages, target_delta_v, config, range, progress)
}

/// Chunks `chunks` (of [`chunk_count`]) of [`delta_v_distribution`]: a shard.
///
/// # Errors
/// As [`delta_v_distribution`]; a range outside `0..chunk_count(config)`.
pub fn delta_v_distribution_shard(
    stack: &StageStack,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
    chunks: std::ops::Range<u64>,
) -> Result<Vec<Partial>, AnalyticError> {
    let (stages, range) = delta_v_stages(stack, model, target_delta_v, config)?;
    engine::run_chunks(&stages, target_delta_v, config, range, chunks, None)
}

/// [`delta_v_distribution`] from the [`Partial`] sums of every chunk (its shards', any order).
///
/// # Errors
/// As [`delta_v_distribution`]; partials that are not each chunk once.
pub fn delta_v_distribution_merge(
    stack: &StageStack,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
    partials: Vec<Partial>,
) -> Result<MonteCarloResult, AnalyticError> {
    let (stages, _) = delta_v_stages(stack, model, target_delta_v, config)?;
    engine::finish(&stages, target_delta_v, config, partials)
}

/// Chunks of a run of `config`: the units a shard takes.
pub fn chunk_count(config: &MonteCarloConfig) -> u64 {
    config.samples.div_ceil(CHUNK_SAMPLES)
}

fn delta_v_stages(
    stack: &StageStack,
    model: FuelModel,
    target_delta_v: f64,
    config: &MonteCarloConfig,
) -> Result<(RandomStages, (f64, f64)), AnalyticError> {
    stack.validate_with_stages()?;
    crate::analytic::error::finite("target_delta_v (m/s)", target_delta_v)?;
    let stages = RandomStages {
        offset_delta_v: 0.0,
        start_mass: stack.initial_mass,
        stages: stack.stages,
        thrust: stack.thrust,
        exhaust_velocity: stack.exhaust_velocity(),
        dry_mass: stack.stage_dry_mass,
        fuel_per_stage: stack.fuel_per_stage,
        lifetime: stack.lifetime,
        lifetime_sigma: stack.lifetime_sigma,
        model,
    };
    let range = match config.range {
        Some(r) => r,
        None => stages.default_range()?,
    };
    Ok((stages, range))
}
