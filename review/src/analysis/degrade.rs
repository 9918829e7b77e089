//! A stage lost thrust: eject it now or hold it for `t_n^+` (paper section V.A, eqs 17-22,
//! thesis eqs 3.63-3.69), with a Monte Carlo of both choices (paper Fig 9). The hold the Monte
//! Carlo flies is the one the policy can deliver: eq 22's `t_n^+`, cut to the stage's remaining
//! life and the longest hold allowed, never negative. Times are on the mission clock, as in
//! [`Design::stage_stack`] (with a duty cycle d < 1 a stage lives L / d).

use crate::design::Design;
use crate::error::DesignError;
use serde::{Deserialize, Serialize};
use staging::analytic::{self, Degradation, HoldDecision, MassAverage, StageStack};
use staging::constants::HOUR;
use staging::exact::FuelModel;
use staging::montecarlo::{self, HoldComparison, HoldShard, MonteCarloConfig, Progress};

/// The degradation and how to judge it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DegradeOptions {
    /// The degraded stage, 1-based.
    pub stage: u32,
    /// Operating time at nominal thrust before the drop, `t_n^-`, s.
    pub time_before_drop_s: f64,
    /// Thrust after the drop as a fraction of nominal, `zeta`.
    pub thrust_factor: f64,
    /// Firing times of the stages before, s (`None`: each its mean lifetime).
    pub previous_firing_times_s: Option<Vec<f64>>,
    /// Longest hold allowed, s (`None`: the stage's remaining mean life).
    pub max_hold_s: Option<f64>,
    /// Mass average of the remaining stages in eq 19.
    pub mass_average: MassAverage,
    /// Fuel model of the Monte Carlo.
    pub fuel_model: FuelModel,
    /// Monte Carlo samples per choice, seed, bins.
    pub monte_carlo: MonteCarloConfig,
}

impl DegradeOptions {
    /// The paper's Fig 9 case on stage 1: 75 % thrust after 100 h, thesis eq 3.66's mass average
    /// (reproduces the published 342 h), no fuel depletion in the Monte Carlo.
    pub fn paper_fig9(samples: u64, seed: u64) -> Self {
        Self {
            stage: 1,
            time_before_drop_s: 100.0 * HOUR,
            thrust_factor: 0.75,
            previous_firing_times_s: None,
            max_hold_s: None,
            mass_average: MassAverage::NoFuel,
            fuel_model: FuelModel::Neglected,
            monte_carlo: MonteCarloConfig { samples, seed, bins: 200, range: None },
        }
    }
}

/// The decision and its Monte Carlo check.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Degrade {
    /// The options.
    pub options: DegradeOptions,
    /// The stack judged (the design's, on the mission clock).
    pub stack: StageStack,
    /// The degradation as the closed forms take it.
    pub degradation: Degradation,
    /// Mission Delta-V, m/s.
    pub delta_v_target_m_s: f64,
    /// Sigmas covered (the design's `success_sigmas`).
    pub sigmas: f64,
    /// `Phi(sigmas)`.
    pub success_level: f64,
    /// Longest hold the stage can fly: min(max hold, remaining mean life), s.
    pub max_hold_s: f64,
    /// Paper eqs 17-22.
    pub decision: HoldDecision,
    /// The hold the policy delivers and the Monte Carlo flies, s.
    pub hold_flown_s: f64,
    /// Whether eq 22's hold had to be cut to `max_hold_s`.
    pub hold_limited: bool,
    /// Probability that the stage lasts the hold it is asked to fly, `P(L >= t_n^- + hold)`
    /// (thesis 3.2.6), with the normal lifetime model.
    pub probability_stage_lasts_hold: f64,
    /// Monte Carlo of both choices (common random numbers).
    pub monte_carlo: HoldComparison,
}

/// What `stagesim degrade` asks, in its flags' names and units (hours on the mission clock).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct DegradeRequest {
    /// The degraded stage, 1-based (1 = first stage fired).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 1, value_name = "N"))]
    pub stage: u32,

    /// Hours on the mission clock the degraded stage had fired at nominal thrust before the drop
    /// (t_n^-); with a duty cycle d below 1, the thruster-on hours are d times this.
    #[cfg_attr(feature = "clap", arg(long, value_name = "T"))]
    pub after_h: f64,

    /// Thrust after the drop as a fraction of nominal (zeta, 0 < zeta <= 1).
    #[cfg_attr(feature = "clap", arg(long, value_name = "Z"))]
    pub thrust_factor: f64,

    /// Mission Delta-V, m/s (default: the scenario's mission Delta-V; the same as
    /// `--set mission.target=delta-v --set mission.delta_v_m_s=M/S`).
    #[cfg_attr(feature = "clap", arg(long, value_name = "M/S"))]
    pub target: Option<f64>,

    /// Number of stages in the stack (default: the scenario's; the same as
    /// `--set stages.count=N`).
    #[cfg_attr(feature = "clap", arg(long, value_name = "N"))]
    pub stages: Option<u32>,

    /// Firing hours of the stages before the degraded one, comma-separated (default: each its
    /// mean lifetime).
    #[cfg_attr(feature = "clap", arg(long, value_name = "H,H,..", value_delimiter = ','))]
    pub previous_h: Vec<f64>,

    /// Standard deviations of the remaining stages' lifetimes to cover (paper eq 19; default:
    /// the scenario's mission.success_sigmas).
    #[cfg_attr(feature = "clap", arg(long, value_name = "K"))]
    pub sigmas: Option<f64>,

    /// t*: the longest the degraded stage can be expected to keep firing, hours (default: its
    /// remaining mean lifetime L - t_n^-).
    #[cfg_attr(feature = "clap", arg(long, value_name = "H"))]
    pub max_hold_h: Option<f64>,

    /// Mass average of the remaining stages in eq 19: no-fuel is thesis eq 3.66 (dry-mass drop
    /// only, reproduces the published 342 h), with-fuel paper eq 20 / thesis eq 3.67.
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = MassAverage::NoFuel))]
    pub mass_average: MassAverage,

    /// Fuel model of the Monte Carlo check: neglected (the paper's Fig 9), burned (each stage
    /// burns F t / c over its actual firing time) or loaded (the scenario's fuel per stage).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = FuelModel::Neglected))]
    pub fuel_model: FuelModel,

    /// Monte Carlo samples per choice.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = DegradeRequest::default().samples, value_name = "N"))]
    pub samples: u64,

    /// Monte Carlo seed.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = DegradeRequest::default().seed))]
    pub seed: u64,

    /// Histogram bins of the Monte Carlo (Fig 9).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = DegradeRequest::default().bins))]
    pub bins: usize,
}

impl Default for DegradeRequest {
    /// The flags' defaults; `after_h` and `thrust_factor` have none on the command line (the
    /// paper's Fig 9 case, 100 h and 0.75, here).
    fn default() -> Self {
        Self {
            stage: 1,
            after_h: 100.0,
            thrust_factor: 0.75,
            target: None,
            stages: None,
            previous_h: Vec::new(),
            sigmas: None,
            max_hold_h: None,
            mass_average: MassAverage::NoFuel,
            fuel_model: FuelModel::Neglected,
            samples: 1_000_000,
            seed: 2020,
            bins: 200,
        }
    }
}

impl DegradeRequest {
    /// The design judged: `d`, resolved again with `stages`, `target` and `sigmas` when given.
    ///
    /// # Errors
    /// [`DesignError::Option`] naming the flag whose value the scenario format refuses; the
    /// resolution's errors.
    pub fn design(&self, d: &Design) -> Result<Design, DesignError> {
        let mut sets = Vec::new();
        let set = |section: &str, key: &str, value: toml::Value| crate::Override {
            section: section.into(),
            key: key.into(),
            value,
        };
        if let Some(n) = self.stages {
            sets.push((
                "--stages",
                "stages.count",
                set("stages", "count", toml::Value::Integer(n.into())),
            ));
        }
        if let Some(t) = self.target {
            sets.push((
                "--target",
                "mission.target",
                set("mission", "target", toml::Value::String("delta-v".into())),
            ));
            sets.push((
                "--target",
                "mission.delta_v_m_s",
                set("mission", "delta_v_m_s", toml::Value::Float(t)),
            ));
        }
        if let Some(k) = self.sigmas {
            sets.push((
                "--sigmas",
                "mission.success_sigmas",
                set("mission", "success_sigmas", toml::Value::Float(k)),
            ));
        }
        let overrides: Vec<_> = sets.iter().map(|(_, _, o)| o.clone()).collect();
        d.with_overrides(&overrides).map_err(|e| match e {
            DesignError::Invalid(problems) => {
                match sets.iter().find_map(|(flag, key, _)| {
                    problems.iter().find(|p| p.key == *key).map(|p| (*flag, p))
                }) {
                    Some((flag, p)) => DesignError::Option {
                        name: flag,
                        value: p.value.clone(),
                        accepted: p.accepted.clone(),
                    },
                    None => DesignError::Invalid(problems),
                }
            }
            e => e,
        })
    }

    /// The analysis options, in SI.
    pub fn options(&self) -> DegradeOptions {
        DegradeOptions {
            stage: self.stage,
            time_before_drop_s: self.after_h * HOUR,
            thrust_factor: self.thrust_factor,
            previous_firing_times_s: (!self.previous_h.is_empty())
                .then(|| self.previous_h.iter().map(|h| h * HOUR).collect()),
            max_hold_s: self.max_hold_h.map(|h| h * HOUR),
            mass_average: self.mass_average,
            fuel_model: self.fuel_model,
            monte_carlo: MonteCarloConfig {
                samples: self.samples,
                seed: self.seed,
                bins: self.bins,
                range: None,
            },
        }
    }

    /// Monte Carlo samples [`Self::run`] draws (both choices), for a progress bar.
    pub fn work(&self) -> u64 {
        2 * self.samples
    }

    /// [`degrade`] on [`Self::design`] with [`Self::options`].
    ///
    /// # Errors
    /// As [`Self::design`] and [`degrade`].
    pub fn run(&self, d: &Design, progress: Option<Progress<'_>>) -> Result<Degrade, DesignError> {
        degrade(&self.design(d)?, &self.options(), progress)
    }

    /// Chunks of the Monte Carlo: the units [`Self::shard`] takes.
    pub fn chunks(&self) -> u64 {
        montecarlo::chunk_count(&self.options().monte_carlo)
    }

    /// [`degrade_shard`] of `chunks`.
    ///
    /// # Errors
    /// As [`degrade_shard`].
    pub fn shard(
        &self,
        d: &Design,
        chunks: std::ops::Range<u64>,
    ) -> Result<HoldShard, DesignError> {
        degrade_shard(&self.design(d)?, &self.options(), chunks)
    }

    /// [`degrade_of_shards`]: the analysis with its Monte Carlo merged from `shards`.
    ///
    /// # Errors
    /// As [`degrade_of_shards`].
    pub fn merge(&self, d: &Design, shards: Vec<HoldShard>) -> Result<Degrade, DesignError> {
        degrade_of_shards(&self.design(d)?, &self.options(), shards)
    }
}

/// The decision (paper eqs 17-22) and what the Monte Carlo of both choices needs.
struct Setup {
    stack: StageStack,
    degradation: Degradation,
    target: f64,
    sigmas: f64,
    max_hold: f64,
    decision: HoldDecision,
    hold: f64,
}

fn setup(d: &Design, o: &DegradeOptions) -> Result<Setup, DesignError> {
    let stack = d.stage_stack();
    let bad = |name, value: String, accepted: String| DesignError::Option { name, value, accepted };
    if o.stage == 0 || o.stage > stack.stages {
        return Err(bad("degraded stage", o.stage.to_string(), format!("1..={}", stack.stages)));
    }
    if o.stage == stack.stages {
        return Err(bad(
            "degraded stage",
            o.stage.to_string(),
            format!(
                "a stage before the last ({}): with no stage after it there is nothing to decide \
                 (paper eq 19 needs the remaining stages)",
                stack.stages
            ),
        ));
    }
    let before = o.time_before_drop_s;
    if !(before.is_finite() && before >= 0.0 && before < stack.lifetime) {
        return Err(bad(
            "time before the drop (h)",
            format!("{}", o.time_before_drop_s / HOUR),
            format!("from 0 to below the stage's mean lifetime {} h", stack.lifetime / HOUR),
        ));
    }
    if !(o.thrust_factor.is_finite() && o.thrust_factor > 0.0 && o.thrust_factor <= 1.0) {
        return Err(bad("thrust factor", o.thrust_factor.to_string(), "0 < zeta <= 1".into()));
    }
    let previous = match &o.previous_firing_times_s {
        None => vec![stack.lifetime; (o.stage - 1) as usize],
        Some(p) if p.len() == (o.stage - 1) as usize => p.clone(),
        Some(p) => {
            return Err(bad(
                "previous firing times",
                format!("{} values", p.len()),
                format!("one per stage before stage {} ({})", o.stage, o.stage - 1),
            ));
        }
    };
    let degradation = Degradation {
        stage: o.stage,
        previous_firing_times: previous,
        time_before_drop: before,
        thrust_factor: o.thrust_factor,
    };
    let sigmas = d.mission.success_sigmas;
    let remaining = stack.lifetime - before;
    let max_hold = match o.max_hold_s {
        Some(h) if !(h.is_finite() && h >= 0.0) => {
            return Err(bad("longest hold (h)", (h / HOUR).to_string(), ">= 0".into()));
        }
        Some(h) => h.min(remaining),
        None => remaining,
    };
    let target = d.mission.delta_v_target_m_s;
    let decision =
        analytic::hold_and_eject(&stack, &degradation, target, sigmas, max_hold, o.mass_average)?;
    let hold = decision.hold_time.clamp(0.0, max_hold);
    Ok(Setup { stack, degradation, target, sigmas, max_hold, decision, hold })
}

fn assemble(o: &DegradeOptions, s: Setup, monte_carlo: HoldComparison) -> Degrade {
    let (stack, before, hold) = (s.stack, o.time_before_drop_s, s.hold);
    let z = if stack.lifetime_sigma > 0.0 {
        (before + hold - stack.lifetime) / stack.lifetime_sigma
    } else if before + hold <= stack.lifetime {
        f64::NEG_INFINITY
    } else {
        f64::INFINITY
    };
    Degrade {
        options: o.clone(),
        stack,
        degradation: s.degradation,
        delta_v_target_m_s: s.target,
        sigmas: s.sigmas,
        success_level: analytic::normal_cdf(s.sigmas),
        max_hold_s: s.max_hold,
        hold_limited: s.decision.hold_time > s.max_hold,
        hold_flown_s: hold,
        probability_stage_lasts_hold: 1.0 - analytic::normal_cdf(z),
        decision: s.decision,
        monte_carlo,
    }
}

/// Runs the decision and its Monte Carlo.
///
/// # Errors
/// [`DesignError::Option`] for a stage outside the stack, a drop after the stage's mean life,
/// a thrust factor outside (0, 1] or a wrong count of previous firing times.
pub fn degrade(
    d: &Design,
    o: &DegradeOptions,
    progress: Option<Progress<'_>>,
) -> Result<Degrade, DesignError> {
    let s = setup(d, o)?;
    let monte_carlo = montecarlo::hold_and_eject_comparison(
        &s.stack,
        &s.degradation,
        s.hold,
        o.fuel_model,
        s.target,
        &o.monte_carlo,
        progress,
    )?;
    Ok(assemble(o, s, monte_carlo))
}

/// Chunks `chunks` (of `staging::montecarlo::chunk_count(&o.monte_carlo)`) of both choices'
/// Monte Carlo: a shard for another machine ([`degrade_of_shards`] merges them).
///
/// # Errors
/// As [`degrade`]; a range outside the run's chunks.
pub fn degrade_shard(
    d: &Design,
    o: &DegradeOptions,
    chunks: std::ops::Range<u64>,
) -> Result<HoldShard, DesignError> {
    let s = setup(d, o)?;
    Ok(montecarlo::hold_and_eject_shard(
        &s.stack,
        &s.degradation,
        s.hold,
        o.fuel_model,
        s.target,
        &o.monte_carlo,
        chunks,
    )?)
}

/// [`degrade`] with its Monte Carlo merged from the shards of every chunk: the same result.
///
/// # Errors
/// As [`degrade`]; shards that are not each chunk once.
pub fn degrade_of_shards(
    d: &Design,
    o: &DegradeOptions,
    shards: Vec<HoldShard>,
) -> Result<Degrade, DesignError> {
    let s = setup(d, o)?;
    let monte_carlo = montecarlo::hold_and_eject_merge(
        &s.stack,
        &s.degradation,
        s.hold,
        o.fuel_model,
        s.target,
        &o.monte_carlo,
        shards,
    )?;
    Ok(assemble(o, s, monte_carlo))
}
