//! Monte Carlo separation study of the design's ejection: spring rate and free-length
//! tolerances, each wire's release time (a given scatter about the fuse transient's nominal, or
//! the thermal-fuse transient per run with sampled wire diameter and contact resistance), stage
//! CG offset; percentiles of separation velocity, tip-off and minimum clearance, re-contact
//! probability. Seeded, parallel, the same result for any thread count.

use super::eject::{ReleaseTimes, release_times};
use crate::design::Design;
use crate::error::DesignError;
use mechanism::Span;
/// One run of the study (its inputs and outputs): what a shard gives.
pub use mechanism::study::StudyRun;
use mechanism::study::{FuseRelease, StudyConfig, StudyResult, StudyTolerances, run_study};
use serde::{Deserialize, Serialize};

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

/// Where each run's per-wire release times come from (`stagesim study --release`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum ReleaseSource {
    /// The scenario circuit's thermal-fuse release time plus a normal scatter per wire
    /// (--release-sigma-ms).
    Sigma,
    /// A thermal-fuse transient of the scenario's circuit per run (lumped model), every wire's
    /// diameter and contact resistance sampled with the scenario's `[tolerances]` (what
    /// `stagesim report` runs).
    Fuse,
}

/// What `stagesim study` asks, in its flags' names and units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct StudyRequest {
    /// Number of runs.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = StudyRequest::default().runs))]
    pub runs: usize,
    /// Seed of the random streams.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = StudyRequest::default().seed))]
    pub seed: u64,
    /// Stage ejected, 1 = outermost.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = StudyRequest::default().stage, value_name = "K"))]
    pub stage: usize,
    /// Source of the per-wire release times. The spring, CG and wire tolerances are the
    /// scenario's `[tolerances]` (e.g. `--set tolerances.cg_offset_sigma_mm=0.2`).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = ReleaseSource::Fuse))]
    pub release: ReleaseSource,
    /// With --release sigma: release-time scatter per wire about the scenario circuit's fuse
    /// time, ms (1 sigma).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = StudyRequest::default().release_sigma_ms, value_name = "MS"))]
    pub release_sigma_ms: f64,
    /// Simulated span of each run, s.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = StudyRequest::default().duration_s, value_name = "S"))]
    pub duration_s: f64,
    /// Step every run through its whole span in MuJoCo (the welded stack before the release and
    /// the free flight after separation included) instead of the contact phase only; for checking
    /// the fast runs, several times slower.
    #[cfg_attr(feature = "clap", arg(long))]
    pub full_span: bool,
}

impl Default for StudyRequest {
    fn default() -> Self {
        let o = StudyOptions::default();
        Self {
            runs: o.runs,
            seed: o.seed,
            stage: o.stage,
            release: ReleaseSource::Fuse,
            release_sigma_ms: 2.0,
            duration_s: o.duration_s,
            full_span: false,
        }
    }
}

impl StudyRequest {
    /// The study options, in SI.
    ///
    /// # Errors
    /// [`DesignError::Option`] for a release scatter that is not a finite value >= 0.
    pub fn options(&self) -> Result<StudyOptions, DesignError> {
        let v = self.release_sigma_ms;
        if !(v.is_finite() && v >= 0.0) {
            return Err(DesignError::Option {
                name: "--release-sigma-ms",
                value: v.to_string(),
                accepted: "a finite standard deviation >= 0".into(),
            });
        }
        Ok(StudyOptions {
            runs: self.runs,
            seed: self.seed,
            stage: self.stage,
            release: match self.release {
                ReleaseSource::Sigma => ReleaseScatter::Sigma { sigma_s: v * 1e-3 },
                ReleaseSource::Fuse => ReleaseScatter::Fuse,
            },
            duration_s: self.duration_s,
            span: if self.full_span { Span::Full } else { Span::Separation },
        })
    }

    /// [`study`] with [`Self::options`]; `progress` gets the runs done.
    ///
    /// # Errors
    /// As [`Self::options`] and [`study`].
    pub fn run(&self, d: &Design, progress: &(dyn Fn(usize) + Sync)) -> Result<Study, DesignError> {
        study(d, &self.options()?, progress)
    }

    /// [`study_runs`] of `runs`: a shard of this study.
    ///
    /// # Errors
    /// As [`study_runs`].
    pub fn shard(
        &self,
        d: &Design,
        runs: std::ops::Range<usize>,
    ) -> Result<Vec<StudyRun>, DesignError> {
        study_runs(d, &self.options()?, runs, &|_| ())
    }

    /// [`study_of_runs`]: the study merged from its shards' runs.
    ///
    /// # Errors
    /// As [`study_of_runs`].
    pub fn merge(&self, d: &Design, runs: Vec<StudyRun>) -> Result<Study, DesignError> {
        study_of_runs(d, &self.options()?, runs)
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
    /// What drives tip-off in these runs, largest |rho| first ([`tip_off_drivers`]).
    pub tip_off_drivers: Vec<Driver>,
}

/// One sampled input and how strongly it orders the runs' tip-off rates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Driver {
    /// The input ("release skew", "wire 2 diameter", ...).
    pub input: String,
    /// Spearman's rank correlation with the tip-off rate, -1..1.
    pub spearman_rho: f64,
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

/// The mechanism study a design and options set up: the stack, the configuration and the
/// nominal release.
struct Prepared {
    design: mechanism::StackDesign,
    cfg: StudyConfig,
    nominal_release: ReleaseTimes,
}

fn prepare(d: &Design, o: &StudyOptions) -> Result<Prepared, DesignError> {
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
    Ok(Prepared { design, cfg, nominal_release })
}

fn assemble(o: &StudyOptions, nominal_release: ReleaseTimes, result: StudyResult) -> Study {
    Study {
        options: *o,
        nominal_release,
        confidence: Confidence::of(&result),
        tip_off_drivers: tip_off_drivers(&result),
        result,
    }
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
    let p = prepare(d, o)?;
    let result = run_study(&p.design, &p.cfg, progress)?;
    Ok(assemble(o, p.nominal_release, result))
}

/// Runs `runs` (a range of run indices within `0..o.runs`) of the study: a shard for another
/// machine. Run `i` draws from stream `i` of the seed, so the shards' runs, put back in index
/// order, are the runs [`study`] makes ([`study_of_runs`] merges them).
///
/// # Errors
/// As [`study`]; a range outside `0..o.runs`.
pub fn study_runs(
    d: &Design,
    o: &StudyOptions,
    runs: std::ops::Range<usize>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<StudyRun>, DesignError> {
    let p = prepare(d, o)?;
    Ok(mechanism::study::run_study_runs(&p.design, &p.cfg, runs, progress)?)
}

/// The study of `runs`, every run of `o` from its shards ([`study_runs`]) in any order: the
/// same [`Study`] as [`study`], percentiles, bounds and drivers included.
///
/// # Errors
/// [`DesignError::Option`] when the runs are not each of `0..o.runs` once; as [`study`].
pub fn study_of_runs(
    d: &Design,
    o: &StudyOptions,
    mut runs: Vec<StudyRun>,
) -> Result<Study, DesignError> {
    let p = prepare(d, o)?;
    runs.sort_by_key(|r| r.index);
    if runs.len() != o.runs || runs.iter().enumerate().any(|(i, r)| r.index != i) {
        return Err(DesignError::Option {
            name: "study shards",
            value: format!("{} runs", runs.len()),
            accepted: format!("every run 0..{} once", o.runs),
        });
    }
    Ok(assemble(o, p.nominal_release, StudyResult::of_runs(runs)))
}

/// Ranks of `v` (1-based, ties share their mean rank).
fn ranks(v: &[f64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    let mut r = vec![0.0; v.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && v[idx[j + 1]] == v[idx[i]] {
            j += 1;
        }
        let mean = (i + j) as f64 / 2.0 + 1.0;
        for &k in &idx[i..=j] {
            r[k] = mean;
        }
        i = j + 1;
    }
    r
}

/// Spearman's rank correlation of `a` and `b`; `None` when either is constant (an input the
/// study did not sample, e.g. contact resistances with a zero tolerance).
fn spearman(a: &[f64], b: &[f64]) -> Option<f64> {
    let (ra, rb) = (ranks(a), ranks(b));
    let n = ra.len() as f64;
    let (ma, mb) = (ra.iter().sum::<f64>() / n, rb.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in ra.iter().zip(&rb) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma).powi(2);
        sbb += (y - mb).powi(2);
    }
    (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
}

/// Every sampled input of the study's runs with its Spearman rank correlation with the tip-off
/// rate, largest |rho| first: what drives tip-off in this study. The inputs are those each run
/// records (`mechanism::study::StudyRun`): release skew, each wire's release time, diameter and
/// contact resistance, the CG offset, the mean spring rate and each spring's sampled rate and
/// free length.
/// Fewer runs give no drivers.
pub fn tip_off_drivers(result: &StudyResult) -> Vec<Driver> {
    let runs = &result.runs;
    if runs.len() < 3 {
        return vec![];
    }
    let tip: Vec<f64> = runs.iter().map(|x| x.tip_off_deg_s).collect();
    let mut inputs: Vec<(String, Vec<f64>)> = vec![
        ("release skew".into(), runs.iter().map(|x| x.skew_s).collect()),
        ("CG offset x".into(), runs.iter().map(|x| x.cg_offset_m[0]).collect()),
        ("CG offset y".into(), runs.iter().map(|x| x.cg_offset_m[1]).collect()),
        (
            "|CG offset|".into(),
            runs.iter().map(|x| x.cg_offset_m[0].hypot(x.cg_offset_m[1])).collect(),
        ),
        ("mean spring rate".into(), runs.iter().map(|x| x.mean_stiffness_n_per_m).collect()),
    ];
    // One input per wire or spring: "wire 2 release time", "spring 3 rate".
    let each = |item: &str, name: &str, f: fn(&mechanism::study::StudyRun) -> &Vec<f64>| {
        let n = runs.iter().map(|x| f(x).len()).min().unwrap_or(0);
        (0..n)
            .map(|k| (format!("{item} {} {name}", k + 1), runs.iter().map(|x| f(x)[k]).collect()))
            .collect::<Vec<(String, Vec<f64>)>>()
    };
    inputs.extend(each("wire", "release time", |x| &x.release_times_s));
    inputs.extend(each("wire", "diameter", |x| &x.wire_diameters_m));
    inputs.extend(each("wire", "contact resistance", |x| &x.contact_resistances_ohm));
    inputs.extend(each("spring", "rate", |x| &x.spring_stiffnesses_n_per_m));
    inputs.extend(each("spring", "free length", |x| &x.spring_free_lengths_m));
    let mut out: Vec<Driver> = inputs
        .into_iter()
        .filter_map(|(input, v)| {
            spearman(&v, &tip).map(|spearman_rho| Driver { input, spearman_rho })
        })
        .collect();
    out.sort_by(|a, b| b.spearman_rho.abs().total_cmp(&a.spearman_rho.abs()));
    out
}

/// One ejection of the study's stage, traced for the side-view figure: the release times of
/// study run 0 with the fuse transient per run, else the nominal times with wire b late by the
/// scatter's 1 sigma. Returns the traced ejection and what its release times are.
///
/// # Errors
/// [`DesignError`] from the mechanism model.
pub fn side_view_run(
    d: &Design,
    st: &Study,
) -> Result<(mechanism::EjectionResult, &'static str), DesignError> {
    let r = &st.result;
    let duration = st
        .options
        .duration_s
        .max(st.nominal_release.times_s.iter().copied().fold(0.0, f64::max) + 0.05);
    let (times, what) = match (st.options.release, r.runs.first()) {
        (ReleaseScatter::Fuse, Some(r0)) => {
            (r0.release_times_s.clone(), "release times of study run 0")
        }
        (release, _) => {
            let sigma_s = match release {
                ReleaseScatter::Sigma { sigma_s } => sigma_s,
                ReleaseScatter::Fuse => 0.0,
            };
            let mut t = st.nominal_release.times_s.clone();
            if t.len() > 1 {
                t[1] = (t[1] + sigma_s).min(duration);
            }
            (t, "1-sigma skew")
        }
    };
    let m =
        mechanism::EjectionModel::from_design(&d.stack_design()?, st.options.stage, r.timestep_s)?;
    let run = m.run(&mechanism::EjectionSettings {
        release_times_s: times,
        duration_s: duration,
        sample_every: 10,
        span: Span::Full,
    })?;
    Ok((run, what))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranks_average_ties() {
        assert_eq!(ranks(&[3.0, 1.0, 3.0, 2.0]), [3.5, 1.0, 3.5, 2.0]);
    }

    #[test]
    fn spearman_sees_monotone_order_and_no_order() {
        let a = [1.0, 2.0, 3.0, 4.0, 5.0];
        let cubes: Vec<f64> = a.iter().map(|x: &f64| x.powi(3)).collect();
        assert!((spearman(&a, &cubes).unwrap() - 1.0).abs() < 1e-12);
        let rev: Vec<f64> = a.iter().map(|x| -x).collect();
        assert!((spearman(&a, &rev).unwrap() + 1.0).abs() < 1e-12);
        assert!(spearman(&a, &[2.0; 5]).is_none());
        let v = [1.0, 5.0, 2.0, 4.0, 3.0];
        assert!(spearman(&a, &v).unwrap().abs() < 0.5);
    }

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
