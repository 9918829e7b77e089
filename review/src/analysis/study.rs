//! Monte Carlo separation study of the design's ejection: spring rate and free-length
//! tolerances, each wire's release time (a given scatter about the fuse transient's nominal, or
//! the thermal-fuse transient per run with sampled wire diameter and contact resistance), stage
//! CG offset; percentiles of separation velocity, tip-off and minimum clearance, re-contact
//! probability. Seeded, parallel, the same result for any thread count.

use super::eject::{ReleaseTimes, release_times};
use crate::design::Design;
use crate::error::DesignError;
use mechanism::Span;
use mechanism::study::{FuseRelease, StudyConfig, StudyResult, StudyTolerances, run_study};
use serde::Serialize;

/// How the wires' release times scatter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReleaseScatter {
    /// The nominal fuse time plus a normal scatter per wire, s (one sigma).
    Sigma {
        /// One-sigma scatter, s.
        sigma_s: f64,
    },
    /// The thermal-fuse transient per run, every wire's diameter and contact resistance sampled
    /// with the design's tolerances (scenario `[tolerances]`).
    Fuse,
}

/// The study's size and tolerances.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StudyOptions {
    /// Runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// Stage ejected, 1 = outermost.
    pub stage: usize,
    /// Release-time scatter (the spring, CG and wire tolerances are the design's).
    pub release: ReleaseScatter,
    /// Simulated span of each run, s (at least 50 ms past the nominal release).
    pub duration_s: f64,
    /// How much of each run MuJoCo steps through (the contact phase by default).
    pub span: Span,
}

impl Default for StudyOptions {
    /// 1000 runs, seed 1, stage 1, the fuse transient per run, 0.3 s per run, MuJoCo through
    /// the contact phase only.
    fn default() -> Self {
        Self {
            runs: 1000,
            seed: 1,
            stage: 1,
            release: ReleaseScatter::Fuse,
            duration_s: 0.3,
            span: Span::Separation,
        }
    }
}

/// The separation study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Study {
    /// The options.
    pub options: StudyOptions,
    /// The nominal release times (fuse transient of the design's circuit).
    pub nominal_release: ReleaseTimes,
    /// Every run and the percentiles.
    pub result: StudyResult,
    /// What the sample can sign: the percentiles' intervals and the re-contact bound.
    pub confidence: Confidence,
}

/// Confidence level of [`Confidence`]'s intervals and bound.
pub const CONFIDENCE_LEVEL: f64 = 0.95;

/// What a study's sample supports at [`CONFIDENCE_LEVEL`], from the runs alone (no distribution
/// assumed): the number of runs below a quantile is binomial, so two order statistics bracket
/// it; the re-contact probability's upper bound is Clopper-Pearson's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Confidence {
    /// The two-sided level of the intervals, and the one-sided level of the bound.
    pub level: f64,
    /// The 99th percentile of the tip-off rate lies in this interval, deg/s (`None`: too few
    /// runs for one).
    pub tip_off_p99_interval_deg_s: Option<[f64; 2]>,
    /// The 1st percentile of the minimum clearance lies in this interval, m.
    pub min_clearance_p01_interval_m: Option<[f64; 2]>,
    /// Upper bound of the re-contact probability.
    pub recontact_probability_upper: f64,
    /// Runs that give the 1st and 99th percentiles an interval at this level at all.
    pub runs_for_percentile_intervals: usize,
}

impl Confidence {
    /// The confidence of `r`'s runs (type docs).
    pub fn of(r: &StudyResult) -> Self {
        let sorted = |f: fn(&mechanism::study::StudyRun) -> f64| {
            let mut v: Vec<f64> = r.runs.iter().map(f).collect();
            v.sort_by(f64::total_cmp);
            v
        };
        let hits = r.runs.iter().filter(|x| x.recontact).count();
        Confidence {
            level: CONFIDENCE_LEVEL,
            tip_off_p99_interval_deg_s: quantile_interval(&sorted(|x| x.tip_off_deg_s), 0.99),
            min_clearance_p01_interval_m: quantile_interval(&sorted(|x| x.min_clearance_m), 0.01),
            recontact_probability_upper: binomial_upper(hits, r.runs.len()),
            runs_for_percentile_intervals: (1..)
                .find(|&n| 0.99_f64.powi(n) <= 0.5 * (1.0 - CONFIDENCE_LEVEL))
                .unwrap_or(0) as usize,
        }
    }
}

/// The binomial probabilities `P(B = i)`, `i = 0..=k`, for `B ~ Binomial(n, p)`, in log space
/// (any `n`), one pass.
fn binomial_pmf(k: usize, n: usize, p: f64) -> impl Iterator<Item = f64> {
    let (lp, lq) = (p.ln(), (-p).ln_1p());
    let mut ln_choose = 0.0;
    (0..=k.min(n)).map(move |i| {
        if i > 0 {
            ln_choose += ((n - i + 1) as f64).ln() - (i as f64).ln();
        }
        (ln_choose + i as f64 * lp + (n - i) as f64 * lq).exp()
    })
}

/// `P(B <= k)` for `B ~ Binomial(n, p)`.
fn binomial_cdf(k: usize, n: usize, p: f64) -> f64 {
    if p <= 0.0 {
        return 1.0;
    }
    if p >= 1.0 {
        return if k >= n { 1.0 } else { 0.0 };
    }
    binomial_pmf(k, n, p).sum::<f64>().min(1.0)
}

/// The interval `[X_(l), X_(u)]` of sorted `v` that holds the `p` quantile (0 < p < 1) with
/// probability at least [`CONFIDENCE_LEVEL`], each tail at most half the rest; `None` when `v`
/// is too short.
pub fn quantile_interval(v: &[f64], p: f64) -> Option<[f64; 2]> {
    let n = v.len();
    let tail = 0.5 * (1.0 - CONFIDENCE_LEVEL);
    // cdf[j] = P(B <= j), B the runs below the quantile, in one pass. Ranks are 1-based: the
    // largest l with P(B < l) <= tail, the smallest u with P(B >= u) <= tail.
    let cdf: Vec<f64> = binomial_pmf(n, n, p)
        .scan(0.0, |acc, x| {
            *acc += x;
            Some(*acc)
        })
        .collect();
    let l = (1..=n).take_while(|&l| cdf[l - 1] <= tail).last()?;
    let u = (1..=n).find(|&u| 1.0 - cdf[u - 1] <= tail)?;
    Some([v[l - 1], v[u - 1]])
}

/// One-sided upper bound at [`CONFIDENCE_LEVEL`] of a probability seen `k` times in `n`
/// (Clopper-Pearson: the `p` at which `P(B <= k) = 1 - level`), by bisection.
pub fn binomial_upper(k: usize, n: usize) -> f64 {
    if n == 0 || k >= n {
        return 1.0;
    }
    let alpha = 1.0 - CONFIDENCE_LEVEL;
    let (mut lo, mut hi) = (k as f64 / n as f64, 1.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if binomial_cdf(k, n, mid) > alpha {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// Runs the study; `progress` gets the number of runs done.
///
/// # Errors
/// [`DesignError::Option`] for a negative tolerance, no runs, or a diameter scatter above 25 %
/// of the wire; the ejection's own errors (the stage not released, the stack not fitting).
pub fn study(
    d: &Design,
    o: &StudyOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Study, DesignError> {
    let bad = |name, value: f64, accepted: &str| DesignError::Option {
        name,
        value: value.to_string(),
        accepted: accepted.into(),
    };
    let tol = d.tolerances;
    if o.runs == 0 {
        return Err(bad("runs", 0.0, ">= 1"));
    }
    if !(o.duration_s.is_finite() && o.duration_s > 0.0) {
        return Err(bad("duration (s)", o.duration_s, "finite and > 0"));
    }
    let design = d.stack_design()?;
    let nominal_release = release_times(d)?;
    let nominal = nominal_release.times_s.iter().copied().fold(0.0, f64::max);
    let (release_sigma_s, fuse) = match o.release {
        ReleaseScatter::Sigma { sigma_s } => {
            if !(sigma_s.is_finite() && sigma_s >= 0.0) {
                return Err(bad("release sigma (s)", sigma_s, "a finite standard deviation >= 0"));
            }
            (sigma_s, None)
        }
        ReleaseScatter::Fuse => {
            let circuit = d.fuse_design();
            (
                0.0,
                Some(FuseRelease {
                    circuit,
                    options: thermal_fuse::SolverOptions::default(),
                    tolerances: tol.wire,
                }),
            )
        }
    };
    let cfg = StudyConfig {
        runs: o.runs,
        seed: o.seed,
        nominal_release_s: nominal,
        // Room for the sampled wires that fuse later than the nominal one (a thinner or more
        // resistive wire of the transient per run), and 50 ms of separation after.
        duration_s: o.duration_s.max(1.5 * nominal + 0.05),
        stage: o.stage,
        tolerances: StudyTolerances {
            stiffness_rel_sigma: tol.spring_rate_rel_sigma,
            free_length_sigma_m: tol.spring_free_length_sigma_m,
            release_sigma_s,
            cg_offset_sigma_m: tol.cg_offset_sigma_m,
        },
        fuse,
        span: o.span,
    };
    let result = run_study(&design, &cfg, progress)?;
    Ok(Study { options: *o, nominal_release, confidence: Confidence::of(&result), result })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_re_contact_in_n_runs_bounds_it_by_the_rule_of_three() {
        // 0 of n: 1 - 0.05^(1/n), about 3 / n; 0 of 300 is just below 1 %.
        let b = binomial_upper(0, 300);
        assert!((b - (1.0 - 0.05_f64.powf(1.0 / 300.0))).abs() < 1e-9, "{b}");
        assert!(b < 0.01);
        // 5 of 100: Clopper-Pearson's one-sided 95 % bound is 0.1024.
        assert!((binomial_upper(5, 100) - 0.1024).abs() < 5e-4, "{}", binomial_upper(5, 100));
    }

    #[test]
    fn the_percentile_interval_covers_it_as_stated() {
        let v: Vec<f64> = (1..=1000).map(f64::from).collect();
        // The median of 1000: ranks 469 and 532 (normal approximation 500 +- 1.96 x 15.8).
        let [a, b] = quantile_interval(&v, 0.5).unwrap();
        assert!((a - 469.0).abs() <= 1.0 && (b - 532.0).abs() <= 1.0, "{a} {b}");
        let cover =
            binomial_cdf(b as usize - 1, 1000, 0.5) - binomial_cdf(a as usize - 1, 1000, 0.5);
        assert!(cover >= CONFIDENCE_LEVEL, "{cover}");
        // The 99th percentile needs 368 runs before its upper order statistic exists
        // (0.99^368 = 0.0248 <= 2.5 %), as Confidence says.
        assert!(quantile_interval(&v[..367], 0.99).is_none());
        assert!(quantile_interval(&v[..368], 0.99).is_some());
        let runs = (1..).find(|&n| 0.99_f64.powi(n) <= 0.025).unwrap();
        assert_eq!(runs, 368);
    }
}
