//! Release-time skew between the wires of one stage under manufacturing tolerances (wire
//! diameter, terminal contact resistance): a seeded, parallel Monte Carlo over [`release`].
//!
//! Each sample draws from its own ChaCha8 stream (`seed`, stream = sample index), so the result
//! is identical for any number of threads.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;

use crate::design::Design;
use crate::error::{FuseError, non_negative};
use crate::transient::{FuseStatus, SolverOptions, release};

/// One-sigma tolerances applied independently to every wire of the nominal design.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Tolerances {
    /// Standard deviation of the wire diameter, m (normal, truncated at 50 % of nominal).
    pub diameter_sigma_m: f64,
    /// Standard deviation of each wire's contact resistance, Ohm (normal around the nominal
    /// contact resistance, truncated at zero).
    pub contact_resistance_sigma_ohm: f64,
}

/// One Monte Carlo sample.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SkewSample {
    /// Stage release time (last wire), s, if every wire released.
    pub release_time_s: Option<f64>,
    /// First-to-last release interval, s, if every wire released.
    pub skew_s: Option<f64>,
}

/// Percentiles of a sampled quantity (nearest-rank).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Percentiles {
    /// Mean.
    pub mean: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile.
    pub p95: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Largest value.
    pub max: f64,
}

/// Result of [`skew_monte_carlo`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SkewStudy {
    /// Seed of the random streams.
    pub seed: u64,
    /// Worker threads rayon used (the result does not depend on it).
    pub threads: usize,
    /// Every sample, in sample order.
    pub samples: Vec<SkewSample>,
    /// Fraction of samples in which every wire released.
    pub fused_fraction: f64,
    /// Stage release time over the samples that fused, s.
    pub release_time_s: Option<Percentiles>,
    /// Release skew over the samples that fused, s.
    pub skew_s: Option<Percentiles>,
}

/// Runs `samples` perturbations of `design` (each wire's diameter and contact resistance drawn
/// from `tolerances`) through [`release`] with `options`, in parallel.
pub fn skew_monte_carlo(
    design: &Design,
    tolerances: &Tolerances,
    samples: usize,
    seed: u64,
    options: &SolverOptions,
) -> Result<SkewStudy, FuseError> {
    design.validate()?;
    options.validate()?;
    non_negative("tolerances.diameter_sigma_m", tolerances.diameter_sigma_m)?;
    non_negative(
        "tolerances.contact_resistance_sigma_ohm",
        tolerances.contact_resistance_sigma_ohm,
    )?;
    if samples == 0 {
        return Err(FuseError::OutOfRange(units::OutOfRange::new("samples", 0 as f64, ">= 1")));
    }
    let results: Result<Vec<SkewSample>, FuseError> = (0..samples)
        .into_par_iter()
        .map(|i| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(i as u64);
            let mut d = design.clone();
            for w in d.wires.iter_mut() {
                let z1: f64 = StandardNormal.sample(&mut rng);
                let z2: f64 = StandardNormal.sample(&mut rng);
                w.diameter_m =
                    (w.diameter_m + tolerances.diameter_sigma_m * z1).max(0.5 * w.diameter_m);
                w.contact_resistance_ohm = (w.contact_resistance_ohm
                    + tolerances.contact_resistance_sigma_ohm * z2)
                    .max(0.0);
            }
            let o = release(&d, options)?;
            Ok(SkewSample {
                release_time_s: o.stage_release_time_s(),
                skew_s: if o.status == FuseStatus::AllReleased { o.release_skew_s() } else { None },
            })
        })
        .collect();
    let samples_v = results?;
    let times: Vec<f64> = samples_v.iter().filter_map(|s| s.release_time_s).collect();
    let skews: Vec<f64> = samples_v.iter().filter_map(|s| s.skew_s).collect();
    Ok(SkewStudy {
        seed,
        threads: rayon::current_num_threads(),
        fused_fraction: times.len() as f64 / samples as f64,
        release_time_s: percentiles(times),
        skew_s: percentiles(skews),
        samples: samples_v,
    })
}

/// Nearest-rank percentiles; `None` for an empty set.
fn percentiles(mut v: Vec<f64>) -> Option<Percentiles> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let rank = |p: f64| v[((p * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
    Some(Percentiles {
        mean: v.iter().sum::<f64>() / v.len() as f64,
        p50: rank(0.50),
        p95: rank(0.95),
        p99: rank(0.99),
        max: v[v.len() - 1],
    })
}
