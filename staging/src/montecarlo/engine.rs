//! The sampling engine: fixed-size chunks, each with its own ChaCha stream derived from
//! (seed, chunk index), run in parallel with rayon and merged in chunk order, so a given seed
//! gives bit-identical results on any number of threads.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;

use super::stats::{Accumulator, Histogram};
use super::{CHUNK_SAMPLES, MonteCarloConfig, MonteCarloResult, Progress};
use crate::analytic::AnalyticError;
use crate::exact::FuelModel;

/// Stages fired to random lifetimes after a deterministic start (`offset_delta_v` already
/// gained, spacecraft at `start_mass`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct RandomStages {
    pub offset_delta_v: f64,
    pub start_mass: f64,
    pub stages: u32,
    pub thrust: f64,
    pub exhaust_velocity: f64,
    pub dry_mass: f64,
    pub fuel_per_stage: f64,
    pub lifetime: f64,
    pub lifetime_sigma: f64,
    pub model: FuelModel,
}

impl RandomStages {
    /// Delta-V for the given stage firing times (exact, per stage); `None` if the mass runs out.
    #[inline]
    fn delta_v(&self, times: &[f64]) -> Option<f64> {
        let f = self.thrust;
        let c = self.exhaust_velocity;
        let mut m = self.start_mass;
        match self.model {
            FuelModel::Neglected => {
                let mut dv = 0.0;
                for &t in times {
                    if m <= 0.0 {
                        return None;
                    }
                    dv += f * t / m;
                    m -= self.dry_mass;
                }
                Some(self.offset_delta_v + dv)
            }
            FuelModel::Burned | FuelModel::Loaded => {
                // sum_i c ln(m_i / m_i') = c ln(prod_i m_i / m_i'): one logarithm per sample.
                let loaded = self.model == FuelModel::Loaded;
                let mut ratio = 1.0;
                for &t in times {
                    let mut b = f * t / c;
                    let mut drop = self.dry_mass;
                    if loaded {
                        b = b.min(self.fuel_per_stage);
                        drop += self.fuel_per_stage - b;
                    }
                    let m_end = m - b;
                    if m_end <= 0.0 {
                        return None;
                    }
                    ratio *= m / m_end;
                    m = m_end - drop;
                }
                Some(self.offset_delta_v + c * ratio.ln())
            }
        }
    }

    /// Delta-V with every stage at its mean lifetime (the histogram centre and moment shift).
    pub(crate) fn delta_v_at_mean(&self) -> Result<f64, AnalyticError> {
        let times = vec![self.lifetime; self.stages as usize];
        self.delta_v(&times).ok_or(self.exhausted())
    }

    /// Approximate standard deviation of the Delta-V, `F sigma_L sqrt(sum 1/m_i^2)` (paper eq 15
    /// with per-stage masses), used only to place the default histogram range.
    fn spread(&self) -> f64 {
        let mut s = 0.0;
        let mut m = self.start_mass;
        let fuel = match self.model {
            FuelModel::Neglected => 0.0,
            _ => self.thrust * self.lifetime / self.exhaust_velocity,
        };
        for _ in 0..self.stages {
            let m_end = m - fuel;
            if m_end <= 0.0 {
                break;
            }
            s += 1.0 / (m_end * m_end);
            m = m_end - self.dry_mass;
        }
        self.thrust * self.lifetime_sigma * s.sqrt()
    }

    fn exhausted(&self) -> AnalyticError {
        // What each stage takes off the spacecraft under this fuel model, at mean lifetimes.
        let (what, fuel) = match self.model {
            FuelModel::Neglected => ("the spacecraft mass left under the stages' dry mass", 0.0),
            FuelModel::Burned => (
                "the spacecraft mass left under the stages' dry mass and the fuel their mean lifetimes burn (a sample of longer lifetimes burns more)",
                self.thrust * self.lifetime / self.exhaust_velocity,
            ),
            FuelModel::Loaded => (
                "the spacecraft mass left under the stages' dry mass and loaded fuel",
                self.fuel_per_stage,
            ),
        };
        AnalyticError::MassExhausted {
            what,
            mass_kg: self.start_mass - f64::from(self.stages) * (self.dry_mass + fuel),
            stages: f64::from(self.stages),
        }
    }

    /// Default histogram range: centre +- 7 spreads (at least a tiny width).
    pub(crate) fn default_range(&self) -> Result<(f64, f64), AnalyticError> {
        let centre = self.delta_v_at_mean()?;
        let half = (7.0 * self.spread()).max(1e-9 * centre.abs().max(1.0));
        Ok((centre - half, centre + half))
    }
}

/// Draws a lifetime from `N(L, sigma^2)` truncated at zero (rejection of negative draws).
#[inline]
fn lifetime(rng: &mut ChaCha8Rng, mean: f64, sigma: f64) -> f64 {
    if sigma == 0.0 {
        return mean;
    }
    loop {
        let z: f64 = StandardNormal.sample(rng);
        let t = mean + sigma * z;
        if t >= 0.0 {
            return t;
        }
    }
}

/// Runs the Monte Carlo of `stages` with `config`, counting samples with Delta-V at least
/// `target` (m/s) as successes.
pub(crate) fn run(
    stages: &RandomStages,
    target: f64,
    config: &MonteCarloConfig,
    range: (f64, f64),
    progress: Option<Progress<'_>>,
) -> Result<MonteCarloResult, AnalyticError> {
    let chunks = config.samples.div_ceil(CHUNK_SAMPLES);
    let partials = run_chunks(stages, target, config, range, 0..chunks, progress)?;
    finish(stages, target, config, partials)
}

/// Chunks `chunks` of the run: their sums, each tagged with its chunk.
pub(crate) fn run_chunks(
    stages: &RandomStages,
    target: f64,
    config: &MonteCarloConfig,
    range: (f64, f64),
    chunks: std::ops::Range<u64>,
    progress: Option<Progress<'_>>,
) -> Result<Vec<Partial>, AnalyticError> {
    config.validate()?;
    if !(range.0.is_finite() && range.1.is_finite() && range.1 > range.0) {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "histogram range upper edge (m/s)",
            range.1,
            "finite and above the lower edge",
        )));
    }
    let all = config.samples.div_ceil(CHUNK_SAMPLES);
    if chunks.start > chunks.end || chunks.end > all {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "Monte Carlo shard (chunks)",
            chunks.end as f64,
            format!("a range within 0..{all} (chunks of {CHUNK_SAMPLES} samples)"),
        )));
    }
    let shift = stages.delta_v_at_mean()?;
    let k = stages.stages as usize;
    let partials: Vec<Option<Partial>> = chunks
        .into_par_iter()
        .map(|chunk| {
            let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
            rng.set_stream(chunk);
            let n = CHUNK_SAMPLES.min(config.samples - chunk * CHUNK_SAMPLES);
            let mut acc =
                Accumulator::new(shift, target, Histogram::empty(range.0, range.1, config.bins));
            let mut times = vec![0.0; k];
            for _ in 0..n {
                for t in times.iter_mut() {
                    *t = lifetime(&mut rng, stages.lifetime, stages.lifetime_sigma);
                }
                acc.add(stages.delta_v(&times)?);
            }
            if let Some(p) = progress {
                p(n);
            }
            Some(Partial { chunk, seed: config.seed, samples: config.samples, sums: acc })
        })
        .collect();
    partials.into_iter().map(|p| p.ok_or(stages.exhausted())).collect()
}

/// The result of every chunk's sums (from any shards, in any order), merged in chunk order: the
/// same numbers as one run.
pub(crate) fn finish(
    stages: &RandomStages,
    target: f64,
    config: &MonteCarloConfig,
    mut partials: Vec<Partial>,
) -> Result<MonteCarloResult, AnalyticError> {
    let all = config.samples.div_ceil(CHUNK_SAMPLES);
    partials.sort_by_key(|p| p.chunk);
    if partials.len() as u64 != all || partials.iter().enumerate().any(|(i, p)| p.chunk != i as u64)
    {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "Monte Carlo shards (chunks merged)",
            partials.len() as u64 as f64,
            format!("every chunk 0..{all} once"),
        )));
    }
    // Each shard must be of this run: its seed and size, the stack's shift, the target and the
    // histogram's range and bins (a shard of another run would merge silently otherwise).
    let shift = stages.delta_v_at_mean()?;
    if let Some(p) = partials.iter().find(|p| {
        let h = &p.sums.histogram;
        p.seed != config.seed
            || p.samples != config.samples
            || p.sums.shift.to_bits() != shift.to_bits()
            || p.sums.threshold.to_bits() != target.to_bits()
            || h.counts.len() != config.bins
            || config.range.is_some_and(|(a, b)| h.lower != a || h.upper != b)
    }) {
        return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
            "Monte Carlo shard (chunk of another run)",
            p.chunk as f64,
            format!(
                "chunks of this run: seed {}, {} samples, {} bins, the same stack and target",
                config.seed, config.samples, config.bins
            ),
        )));
    }
    let mut total: Option<Accumulator> = None;
    for p in partials {
        match total.as_mut() {
            None => total = Some(p.sums),
            Some(t) => t.merge(&p.sums),
        }
    }
    let (summary, histogram, successes) = total.ok_or(stages.exhausted())?.finish();
    Ok(MonteCarloResult {
        success_probability: successes as f64 / summary.samples as f64,
        summary,
        histogram,
        target_delta_v: target,
        seed: config.seed,
        threads: rayon::current_num_threads(),
    })
}

/// The sums of one chunk of a Monte Carlo: what a shard gives back (a tagged, serialisable
/// accumulator), merged in chunk order by [`finish`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Partial {
    /// The chunk (its ChaCha8 stream).
    pub chunk: u64,
    /// The run's seed.
    pub seed: u64,
    /// The run's samples.
    pub samples: u64,
    sums: Accumulator,
}
