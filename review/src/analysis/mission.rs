//! Mission analysis of the design's own stack: what the scenario's stages deliver against the
//! mission target, and beside it what the target needs (paper eqs 6-11, 14-16; thesis eqs
//! 3.36, 3.39-3.47, 3.77-3.89; margins tables 5 and 11).

use super::success::{self, Success};
use crate::design::{Design, Rule};
use crate::error::DesignError;
#[cfg(feature = "clap")]
use clap::builder::TypedValueParser as _;
use serde::{Deserialize, Serialize};
use staging::analytic::{self, MassAverage};
use staging::exact::{self, FuelModel};
use staging::margins::{self, Coverage, FixedHardware, MarginPolicy, Outage};
use staging::sizing;
use staging::timing::{self, TimingProblem};

/// What the scenario's stack achieves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Achieves {
    /// Stages in the design.
    pub stages: u32,
    /// Exact Delta-V of the stack, each stage burning its loaded fuel to end of life or empty
    /// tank (rocket equation per stage), m/s.
    pub delta_v_capability_m_s: f64,
    /// The same from paper eq 6 (fuel accounted), m/s.
    pub delta_v_capability_eq6_m_s: f64,
    /// Whether the exact capability reaches the mission Delta-V with stages the capacitor can
    /// release (a stack whose wires do not melt delivers its first stage only).
    pub reaches_target: bool,
    /// Whether the capacitor releases a stage (every wire melts; thesis 2.1.1).
    pub releases_stages: bool,
    /// Why it does not, in words.
    pub release_why_not: Option<String>,
    /// What the stack delivers when no stage can be released: stage 1 alone (exact rocket
    /// equation), m/s; `None` when the stages are released.
    pub delta_v_without_release_m_s: Option<f64>,
    /// Firing time of all stages on the mission clock, `N L / d`, s; a tank that runs dry first
    /// ends its stage sooner (`fuel c / F_avg`).
    pub firing_time_all_stages_s: f64,
}

/// What the mission target needs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Needs {
    /// Paper eq 7 (fuel accounted), raw.
    pub stages_eq7_raw: f64,
    /// Paper eq 7 rounded up: the paper's design rule.
    pub stages_eq7: u32,
    /// Numerical count, exact rocket equation with the loaded fuel; `None` when unreachable.
    pub stages_exact: Option<u32>,
    /// Thesis eq 3.36 (fuel neglected), raw.
    pub stages_no_fuel_eq3_36_raw: f64,
    /// Thesis eq 3.36 rounded up.
    pub stages_no_fuel_eq3_36: u32,
    /// Whether `stages_eq7` stages of this stage design fit the spacecraft (mass and volume,
    /// thesis eqs 3.39-3.47 with the design's stage height).
    pub fits_eq7: StackFit,
    /// Whether `stages_exact` stages fit; `None` when no count reaches the target. Paper eq 7
    /// rounds up a count that can exceed the exact one (a LEO escape: 16 vs 14), so the paper's
    /// rule can say "does not fit" where the exact count fits.
    pub fits_exact: Option<StackFit>,
    /// The exact count when it fits the spacecraft and paper eq 7's larger rounded-up count
    /// does not: the design the paper's rule would miss.
    pub exact_fits_where_eq7_does_not: Option<u32>,
}

/// A stage count of this stage design on this spacecraft: what it leaves for the payload.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StackFit {
    /// Stages.
    pub stages: u32,
    /// Payload mass left, kg (negative: does not fit; `None` when the stack is heavier than the
    /// spacecraft, so no sizing exists).
    pub payload_mass_kg: Option<f64>,
    /// Payload volume left, U (negative: does not fit).
    pub payload_volume_u: Option<f64>,
    /// Payload mass and volume both non-negative.
    pub fits: bool,
    /// Why not, in words (`None` when it fits).
    pub why_not: Option<String>,
}

/// Sizes `n` stages of `d`'s stage design (thesis eqs 3.39-3.47, the design's stage height).
pub fn stack_fit(d: &Design, n: u32) -> StackFit {
    let hw = d.hardware();
    match sizing::size_stack_with_height(
        &d.stage_stack_with(n),
        &hw,
        &d.envelope(),
        d.stack.stage_height_m,
    ) {
        Ok(sz) => {
            let (m, v) = (sz.payload_mass_kg, sz.payload_volume_u());
            let mut why = Vec::new();
            if m < 0.0 {
                why.push(format!("the stack is {:.3} kg over the spacecraft mass", -m));
            }
            if v < 0.0 {
                why.push(format!("the stack is {:.3} U over the spacecraft volume", -v));
            }
            StackFit {
                stages: n,
                payload_mass_kg: Some(m),
                payload_volume_u: Some(v),
                fits: sz.fits(),
                why_not: (!why.is_empty()).then(|| why.join(", ")),
            }
        }
        Err(e) => StackFit {
            stages: n,
            payload_mass_kg: None,
            payload_volume_u: None,
            fits: false,
            why_not: Some(e.to_string()),
        },
    }
}

/// Mass and volume of the design's stack (thesis eqs 3.39-3.47) with its resolved stage height.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sizing {
    /// Stages sized (the design's).
    pub stages: u32,
    /// Fuel per stage, kg.
    pub fuel_per_stage_kg: f64,
    /// Wet mass of one stage, kg.
    pub stage_wet_mass_kg: f64,
    /// Stage height, m (the design's: given or thesis eq 3.41).
    pub stage_height_m: f64,
    /// Propulsion system mass `N m_wet + m_PPU` (thesis eq 3.40) plus the release capacitor,
    /// kg: what the spacecraft's mass budget carries.
    pub system_mass_kg: f64,
    /// Thesis eq 3.40 as published, `N m_wet + m_PPU` (stages and PPU only), kg.
    pub system_mass_eq3_40_kg: f64,
    /// The release capacitor counted in the system mass, kg.
    pub release_capacitor_mass_kg: f64,
    /// The release capacitor counted in the system volume, U.
    pub release_capacitor_volume_u: f64,
    /// Propulsion system height `N h_S + h_PPU`, m (thesis eq 3.46).
    pub system_height_m: f64,
    /// Propulsion system volume, m^3 (thesis eq 3.47 plus the release capacitor).
    pub system_volume_m3: f64,
    /// Propulsion system volume, U (thesis eq 3.47 plus the release capacitor).
    pub system_volume_u: f64,
    /// Thesis eq 3.47 as published (stages and PPU only), U.
    pub system_volume_eq3_47_u: f64,
    /// Spacecraft mass left for the payload, kg (negative: does not fit).
    pub payload_mass_kg: f64,
    /// Spacecraft volume left for the payload, U (negative: does not fit).
    pub payload_volume_u: f64,
    /// Whether payload mass and volume are both non-negative.
    pub fits: bool,
    /// What one stage burns over its lifetime, `F L / c` (paper eq 4 per stage), kg.
    pub fuel_burned_per_lifetime_kg: f64,
    /// The tank runs dry before the lifetime ends (fuel per stage below `F L / c`): the paper's
    /// closed forms, which take a stage's impulse as `F L`, then overstate the stack.
    pub tank_limits_stage: bool,
}

/// Firing time to the mission Delta-V.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FiringTime {
    /// Staged, `N_raw L` (paper eq 10), s.
    pub staged_eq10_s: f64,
    /// Staged, exact: the design's stages fired in turn (rocket equation per stage, each until its
    /// lifetime or its tank ends) until the target is reached, s; `None` when the design's stage
    /// cannot reach it.
    pub staged_exact_s: Option<f64>,
    /// Firing time of each stage in that sequence, s.
    pub stage_times_exact_s: Vec<f64>,
    /// Un-staged, one tank of unlimited life (paper eq 9), s.
    pub unstaged_eq9_s: f64,
    /// Ratio staged / un-staged, paper eq 11.
    pub tau_eq11: f64,
    /// Ratio staged / un-staged, exact.
    pub tau_exact: Option<f64>,
}

/// The backloaded stage-timing optimum (thesis 3.77-3.89, fuel neglected).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StageTiming {
    /// Stages of the smallest feasible no-fuel stack.
    pub stages: u32,
    /// `lambda_N` (thesis eq 3.87).
    pub lambda_n: f64,
    /// Every stage to end of life, s.
    pub standard_total_s: f64,
    /// Optimal (backloaded), s.
    pub optimal_total_s: f64,
    /// Optimal firing time of each stage, s.
    pub optimal_firing_times_s: Vec<f64>,
    /// Upper bound of the saving `lambda_N L`, s.
    pub max_saving_s: f64,
    /// Saving available at this Delta-V, s.
    pub available_saving_s: f64,
}

/// Which end of a margins table 11 range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum TableEnd {
    /// The low end (duty-cycle margin 10 %).
    Low,
    /// The high end (duty-cycle margin 14 %).
    High,
}

/// Which margins to apply: a margins table 5 column (missed-thrust outage and coverage) and an
/// end of table 11's duty-cycle range (table 6's items at that end).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MarginOptions {
    /// Longest missed-thrust outage covered (table 5 columns: 7, 14, 28 days).
    pub outage: Outage,
    /// Where in the timeline it may fall (table 5: 85 % or all of it).
    pub coverage: Coverage,
    /// End of table 11's duty-cycle margin range (10-14 %).
    pub end: TableEnd,
}

impl Default for MarginOptions {
    /// The margins paper's recommended minimum: 14 days at 85 % coverage, table 11's low end.
    fn default() -> Self {
        Self { outage: Outage::Days14, coverage: Coverage::Partial85, end: TableEnd::Low }
    }
}

/// One sub-element of a margin budget, a fraction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MarginItem {
    /// What it is for, and its table.
    pub name: String,
    /// Its allocation.
    pub fraction: f64,
}

/// What the recommended margins cost (margins tables 5, 6, 8 and 11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Margins {
    /// The table 5 column and table 11 end applied.
    pub options: MarginOptions,
    /// Table 6's duty-cycle items at that end (they sum to the duty-cycle margin); fault detection
    /// and recovery carries half of table 5's power/duty margin for the chosen column.
    pub duty_cycle_items: Vec<MarginItem>,
    /// Table 8's EP power items (they sum to the power margin); the missed-thrust uncertainty
    /// carries the other half of table 5's power/duty margin.
    pub power_items: Vec<MarginItem>,
    /// The propellant items: table 5's missed thrust, thruster performance, residuals.
    pub propellant_items: Vec<MarginItem>,
    /// Table 11's recommended propellant range, low and high, against which the items' sum is
    /// shown.
    pub table_11_propellant_range_fraction: [f64; 2],
    /// Planned duty cycle: 1 minus the duty-cycle items' sum (table 11's 10-14 % for the
    /// recommended 14 d / 85 % column).
    pub duty_cycle: f64,
    /// EP power margin, the power items' sum (table 11's 10 % for that column), held as a thrust
    /// margin.
    pub power_margin: f64,
    /// Propellant reserve as a fraction of the fuel.
    pub propellant_reserve_fraction: f64,
    /// Table 5, the chosen column: power or duty-cycle margin (a lower bound where the table
    /// gives "> 50 %").
    pub missed_thrust_power_or_duty_fraction: f64,
    /// Whether table 5 gives that margin only as a lower bound ("> 50 %").
    pub missed_thrust_power_or_duty_is_lower_bound: bool,
    /// Table 5: propellant margin.
    pub missed_thrust_propellant_fraction: f64,
    /// Table 5: flight-time margin.
    pub missed_thrust_flight_time_fraction: f64,
    /// Paper eq 7 raw without / with margins.
    pub stages_raw: [f64; 2],
    /// Stages to build without / with margins.
    pub stages: [u32; 2],
    /// Extra stages the margins cost.
    pub extra_stages: i64,
    /// Exact Delta-V of the nominal count without / with margins, m/s.
    pub delta_v_capability_m_s: [f64; 2],
    /// Fuel per stage without / with margins, kg.
    pub fuel_per_stage_kg: [f64; 2],
    /// Payload mass left without / with margins, kg.
    pub payload_mass_kg: [f64; 2],
    /// Payload volume left without / with margins, U.
    pub payload_volume_u: [f64; 2],
    /// Elapsed firing time without / with margins, s.
    pub elapsed_time_s: [f64; 2],
}

/// The Delta-V distribution of a stack from the lifetime spread: paper eqs 14-15 against a Monte
/// Carlo of normal stage lifetimes (paper Fig 8).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Distribution {
    /// Stages of the stack.
    pub stages: u32,
    /// Monte Carlo samples.
    pub samples: u64,
    /// Monte Carlo seed.
    pub seed: u64,
    /// The mass average of eqs 14-15: `with-fuel` (paper eq 5) or `no-fuel` (paper eq 2).
    pub mass_average: MassAverage,
    /// The Monte Carlo's fuel model: `loaded` (each stage carries its design fuel and stops when
    /// it is empty: the design's physics) or `burned` (each stage carries what its own random
    /// lifetime burns: the paper's Fig 8 model).
    pub fuel_model: FuelModel,
    /// Paper eq 14 mean with that mass average, m/s.
    pub eq14_mean_m_s: f64,
    /// Paper eq 15 standard deviation, m/s.
    pub eq15_sigma_m_s: f64,
    /// Monte Carlo mean, m/s.
    pub monte_carlo_mean_m_s: f64,
    /// Monte Carlo standard deviation, m/s.
    pub monte_carlo_sigma_m_s: f64,
    /// Monte Carlo `P(Delta-V >= mission target)`.
    pub monte_carlo_probability: f64,
    /// Its standard error, `sqrt(p (1 - p) / samples)`.
    pub monte_carlo_standard_error: f64,
    /// `eq14 / Monte Carlo - 1` (the paper: -0.8 % for 5 stages of its baseline).
    pub eq14_mean_error_fraction: f64,
    /// `eq15 / Monte Carlo - 1` (the paper: -9 %).
    pub eq15_sigma_error_fraction: f64,
}

/// Where the stage count steps from N to N + 1 as the target grows, fuel neglected: the Delta-V
/// N stages give by paper eq 3 (the mass-averaged closed form behind eq 7 / thesis eq 3.36) and by
/// the exact sum of paper eq 1 (paper section III: "9 m/s apart" for 8 -> 9 on its baseline).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transition {
    /// N.
    pub stages: u32,
    /// Paper eq 3, m/s.
    pub eq3_m_s: f64,
    /// Paper eq 1 (exact without fuel), m/s.
    pub eq1_m_s: f64,
}

/// Monte Carlo sizes of the mission analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MissionOptions {
    /// Samples of each Delta-V Monte Carlo.
    pub mc_samples: u64,
    /// Their seed.
    pub seed: u64,
    /// The margins to apply.
    pub margins: MarginOptions,
    /// Also analyse the stack in the sources' fuel-neglected model ([`FuelNeglected`]).
    pub fuel_neglected: bool,
}

impl Default for MissionOptions {
    fn default() -> Self {
        Self {
            mc_samples: 200_000,
            seed: 1,
            margins: MarginOptions::default(),
            fuel_neglected: false,
        }
    }
}

/// What `stagesim mission` asks, in its flags' names and units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct MissionRequest {
    /// Judge against this mission Delta-V, m/s, instead of the scenario's target (the same as
    /// `--set mission.target=delta-v --set mission.delta_v_m_s=M/S`).
    #[cfg_attr(
        feature = "clap",
        arg(long, value_name = "M/S", conflicts_with = "escape", allow_negative_numbers = true)
    )]
    pub delta_v: Option<f64>,

    /// Judge against escape from the scenario's initial circular orbit (paper eq 26 with the
    /// pointing law's S; the same as `--set mission.target=escape`).
    #[cfg_attr(feature = "clap", arg(long))]
    pub escape: bool,

    /// Monte Carlo samples of the Delta-V distribution (the paper Fig 8 numbers in the table and
    /// the figure under `--out`).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = MissionRequest::default().mc_samples, value_name = "N"))]
    pub mc_samples: u64,

    /// Margins table 5 column: the longest missed-thrust outage covered, days (7, 14 or 28).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = MissionRequest::default().outage_days, value_name = "DAYS", value_parser = clap::builder::PossibleValuesParser::new(["7", "14", "28"]).map(|s| s.parse::<u32>().unwrap_or(14))))]
    pub outage_days: u32,

    /// Margins table 5 column: where in the timeline the outage may fall, % (85 or 100).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = MissionRequest::default().coverage_pct, value_name = "PCT", value_parser = clap::builder::PossibleValuesParser::new(["85", "100"]).map(|s| s.parse::<u32>().unwrap_or(85))))]
    pub coverage_pct: u32,

    /// End of margins table 11's duty-cycle range (10-14 %): low | high.
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = TableEnd::Low))]
    pub margins: TableEnd,

    /// Seed of the Monte Carlo for paper Fig 8.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = MissionRequest::default().seed))]
    pub seed: u64,

    /// Also analyse the stack in the sources' fuel-neglected model (fuel mass depletion ignored,
    /// as if c were unlimited: paper eqs 1-3, thesis eqs 3.36, 3.48-3.51, eqs 14-16 with eq 2),
    /// printed beside the fuel-accounted numbers; with `--out`, thesis Figs 3-8, 3-11, 3-13, 3-17
    /// and 3-19 too.
    #[cfg_attr(feature = "clap", arg(long))]
    pub no_fuel: bool,
}

impl Default for MissionRequest {
    fn default() -> Self {
        let o = MissionOptions::default();
        Self {
            delta_v: None,
            escape: false,
            mc_samples: o.mc_samples,
            outage_days: 14,
            coverage_pct: 85,
            margins: o.margins.end,
            seed: o.seed,
            no_fuel: o.fuel_neglected,
        }
    }
}

impl MissionRequest {
    /// The design judged: `d` itself, or `d` resolved again with `delta_v` or `escape` as the
    /// mission target.
    ///
    /// # Errors
    /// [`DesignError::Option`] for an out-of-range `delta_v`, `outage_days` or `coverage_pct`;
    /// the resolution's errors.
    pub fn design(&self, d: &Design) -> Result<Design, DesignError> {
        let set = |key: &str, value: toml::Value| crate::Override {
            section: "mission".into(),
            key: key.into(),
            value,
        };
        match (self.delta_v, self.escape) {
            (Some(_), true) => Err(DesignError::Option {
                name: "--delta-v",
                value: "given with --escape".into(),
                accepted: "one mission target: --delta-v M/S or --escape".into(),
            }),
            (Some(dv), false) => d
                .with_overrides(&[
                    set("target", toml::Value::String("delta-v".into())),
                    set("delta_v_m_s", toml::Value::Float(dv)),
                ])
                .map_err(|e| match e {
                    DesignError::Invalid(problems) => {
                        match problems.iter().find(|p| p.key == "mission.delta_v_m_s") {
                            Some(p) => DesignError::Option {
                                name: "--delta-v",
                                value: p.value.clone(),
                                accepted: p.accepted.clone(),
                            },
                            None => DesignError::Invalid(problems),
                        }
                    }
                    e => e,
                }),
            (None, true) => {
                d.with_overrides(&[set("target", toml::Value::String("escape".into()))])
            }
            (None, false) => Ok(d.clone()),
        }
    }

    /// The analysis options.
    ///
    /// # Errors
    /// [`DesignError::Option`] for an outage or coverage not in margins table 5.
    pub fn options(&self) -> Result<MissionOptions, DesignError> {
        let outage = match self.outage_days {
            7 => Outage::Days7,
            14 => Outage::Days14,
            28 => Outage::Days28,
            v => {
                return Err(DesignError::Option {
                    name: "--outage-days",
                    value: v.to_string(),
                    accepted: "7, 14 or 28 (margins table 5's columns)".into(),
                });
            }
        };
        let coverage = match self.coverage_pct {
            85 => Coverage::Partial85,
            100 => Coverage::Full100,
            v => {
                return Err(DesignError::Option {
                    name: "--coverage-pct",
                    value: v.to_string(),
                    accepted: "85 or 100 (margins table 5's columns)".into(),
                });
            }
        };
        Ok(MissionOptions {
            mc_samples: self.mc_samples,
            seed: self.seed,
            margins: MarginOptions { outage, coverage, end: self.margins },
            fuel_neglected: self.no_fuel,
        })
    }

    /// The mission analysis of [`Self::design`] with [`Self::options`].
    ///
    /// # Errors
    /// As [`Self::design`], [`Self::options`] and [`mission`].
    pub fn run(&self, d: &Design) -> Result<Mission, DesignError> {
        mission(&self.design(d)?, &self.options()?)
    }
}

/// The design's stack in the sources' fuel-neglected model: each stage keeps its mass until it is
/// dropped, as if the exhaust velocity were unlimited (paper eqs 1-3, thesis eqs 3.36 and
/// 3.48-3.51, paper eqs 14-16 with the eq 2 mass average). The papers derive every closed form
/// this way first; beside the fuel-accounted numbers it shows what fuel depletion costs. The
/// stage counts of this model are in [`Needs`] and [`Mission::transition_no_fuel`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FuelNeglected {
    /// Delta-V of the design's stages, the exact sum of paper eq 1, m/s.
    pub delta_v_capability_eq1_m_s: f64,
    /// The same by paper eq 3 (thesis eq 3.26), m/s.
    pub delta_v_capability_eq3_m_s: f64,
    /// Whether eq 1 reaches the mission Delta-V.
    pub reaches_target: bool,
    /// Stages needed, exact (eq 1 summed until the target); `None` when unreachable.
    pub stages_exact: Option<u32>,
    /// Staged firing time `N_raw L` with thesis eq 3.36 (thesis eq 3.50), s.
    pub staged_eq3_50_s: f64,
    /// Staged firing time, stages fired in turn until the target (exact), s.
    pub staged_exact_s: Option<f64>,
    /// Un-staged firing time `dV m0 / F` (thesis eq 3.48, exact), s.
    pub unstaged_eq3_48_s: f64,
    /// Ratio staged / un-staged, thesis eq 3.51.
    pub tau_eq3_51: f64,
    /// Ratio staged / un-staged, exact.
    pub tau_exact: Option<f64>,
    /// Paper eqs 14-15 with the eq 2 mass average against a Monte Carlo of eq 1 (thesis Fig
    /// 3-19 on the design's stack).
    pub distribution: Distribution,
    /// Paper eq 16 with those eqs 14-15: `P(Delta-V >= target)`.
    pub eq16_probability: f64,
}

/// The fuel-neglected analysis of `stack` against `dv`.
fn fuel_neglected(
    stack: &staging::analytic::StageStack,
    dv: f64,
    o: &MissionOptions,
) -> Result<FuelNeglected, DesignError> {
    let eq1 = analytic::delta_v_sum_no_fuel(stack)?;
    let staged = exact::firing_time_to_delta_v(stack, dv, FuelModel::Neglected).ok();
    let unstaged = analytic::unstaged_time_no_fuel(stack, dv)?;
    Ok(FuelNeglected {
        delta_v_capability_eq1_m_s: eq1,
        delta_v_capability_eq3_m_s: analytic::delta_v_no_fuel(stack)?,
        reaches_target: eq1 >= dv,
        stages_exact: exact::stages_required(stack, dv, FuelModel::Neglected).ok(),
        staged_eq3_50_s: analytic::staged_time_no_fuel(stack, dv)?,
        staged_exact_s: staged.as_ref().map(|f| f.total_time),
        unstaged_eq3_48_s: unstaged,
        tau_eq3_51: analytic::firing_time_ratio_no_fuel(stack, dv)?,
        tau_exact: staged.map(|f| f.total_time / unstaged),
        distribution: distribution(
            stack,
            dv,
            MassAverage::NoFuel,
            FuelModel::Neglected,
            o,
            MISSION_BINS,
        )?
        .0,
        eq16_probability: analytic::success_probability(stack, MassAverage::NoFuel, dv)?,
    })
}

/// Paper eqs 14-15 with `average` and the Monte Carlo with `fuel` on `stack`, and the Monte
/// Carlo's histogram in `bins` bins (paper Fig 8 draws it; the statistics do not depend on it).
pub(crate) fn distribution(
    stack: &staging::analytic::StageStack,
    target: f64,
    average: MassAverage,
    fuel: FuelModel,
    o: &MissionOptions,
    bins: usize,
) -> Result<(Distribution, staging::montecarlo::Histogram), DesignError> {
    // Paper eqs 14-15 on the stage as it burns when the Monte Carlo flies the loaded tank.
    let eq = match fuel {
        FuelModel::Loaded => analytic::delta_v_distribution(&stack.as_burned(), average)?,
        _ => analytic::delta_v_distribution(stack, average)?,
    };
    let mut cfg = staging::montecarlo::MonteCarloConfig::new(o.mc_samples, o.seed);
    cfg.bins = bins;
    let mc = staging::montecarlo::delta_v_distribution(stack, fuel, target, &cfg, None)?;
    let d = Distribution {
        stages: stack.stages,
        samples: o.mc_samples,
        seed: o.seed,
        mass_average: average,
        fuel_model: fuel,
        eq14_mean_m_s: eq.mean,
        eq15_sigma_m_s: eq.std_dev,
        monte_carlo_mean_m_s: mc.summary.mean,
        monte_carlo_sigma_m_s: mc.summary.std_dev,
        monte_carlo_probability: mc.success_probability,
        monte_carlo_standard_error: (mc.success_probability * (1.0 - mc.success_probability)
            / mc.summary.samples as f64)
            .sqrt(),
        eq14_mean_error_fraction: eq.mean / mc.summary.mean - 1.0,
        eq15_sigma_error_fraction: eq.std_dev / mc.summary.std_dev - 1.0,
    };
    Ok((d, mc.histogram))
}

/// Histogram bins of the mission's Monte Carlo runs (their statistics do not depend on it).
const MISSION_BINS: usize = 200;

/// The mission analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mission {
    /// The mission Delta-V judged against, m/s.
    pub delta_v_target_m_s: f64,
    /// How it was decided (given, or paper eq 26 for escape).
    pub delta_v_rule: Rule,
    /// Average thrust the mission sees, `F throttle d`, N.
    pub average_thrust_n: f64,
    /// What the design's stack achieves.
    pub achieves: Achieves,
    /// What the target needs.
    pub needs: Needs,
    /// Mass and volume of the design's stack.
    pub sizing: Sizing,
    /// Firing time to the target.
    pub firing_time: FiringTime,
    /// Probability of reaching the target (the one definition, [`super::success`]).
    pub success: Success,
    /// The design's Delta-V distribution: paper eqs 14-15 against the Monte Carlo with its loaded
    /// fuel (a stage that outlives its tank stops), so `monte_carlo_probability` is the success
    /// probability of the design's physics beside the one definition of [`Mission::success`].
    pub distribution: Distribution,
    /// The N -> N + 1 stage-count transition of the design's N, fuel neglected.
    pub transition_no_fuel: Option<Transition>,
    /// The paper's Fig 8 case: five stages of this design (`None` when five do not fit).
    pub paper_fig8_five_stages: Option<Distribution>,
    /// Backloaded stage timing; `None` when no no-fuel stack reaches the target.
    pub stage_timing: Option<StageTiming>,
    /// Margins; `None` when the margined stack cannot reach the target.
    pub margins: Option<Margins>,
    /// The stack in the fuel-neglected model, when asked for (`None` otherwise).
    pub fuel_neglected: Option<FuelNeglected>,
    /// The assumptions behind the numbers.
    pub assumptions: Vec<&'static str>,
}

/// The assumptions every mission result states.
const ASSUMPTIONS: [&str; 8] = [
    "thrust: average thrust F x throttle x duty cycle; the lifetime counts operating hours, so a stage lasts L / d on the mission clock with the same impulse",
    "capability: exact rocket equation per stage with each stage's loaded fuel, dry mass and unburnt fuel dropped",
    "stages needed: paper eq 7 (fuel accounted) rounded up, and the numerical count; thesis eq 3.36 neglects fuel",
    "sizing: thesis eqs 3.39-3.47, iEPS heights (board 1.6 mm, caps 2 x 2.5 mm, head 2.5 mm, 8 tanks x 9 cm^2, 1.5 g/cc, PPU 160 g / 3 cm), the design's stage height",
    "escape Delta-V: paper eq 26 with the stack's initial acceleration F_avg / m0 and the pointing law's converged S (paper Table 2)",
    "firing time: staged N_raw L (eq 10), un-staged eq 9, exact = rocket equation per stage fired in turn until the target",
    "stage timing: fuel neglected (thesis eq 3.78), smallest feasible no-fuel stack",
    "margins: duty cycle = table 6's items at the chosen end of table 11, EP power = table 8's items as a thrust margin, table 5's power/duty margin of the chosen column split half into each (fault detection and recovery, missed-thrust uncertainty), propellant = table 5's missed thrust of the chosen column + 4 % thruster performance + 1.5 % residuals, carried and dropped unburnt; a tank or stage height the scenario gives stays in both columns (a given tank then burns what it holds beside the reserve)",
];

/// The backloaded stage timing (thesis eqs 3.77-3.89, fuel neglected) of the smallest no-fuel
/// stack of `stack`'s stage that reaches `delta_v` (the exact count of paper eq 1); `None` when
/// none does.
pub fn stage_timing(stack: &staging::analytic::StageStack, delta_v: f64) -> Option<StageTiming> {
    let n = exact::stages_required(stack, delta_v, FuelModel::Neglected).ok()?.max(1);
    let t = timing::savings(&TimingProblem {
        initial_mass_kg: stack.initial_mass,
        stage_dry_mass_kg: stack.stage_dry_mass,
        thrust_n: stack.thrust,
        lifetime_s: stack.lifetime,
        stages: n as usize,
        delta_v_m_s: delta_v,
    })
    .ok()?;
    Some(StageTiming {
        stages: n,
        lambda_n: t.lambda_n,
        standard_total_s: t.standard.total_s,
        optimal_total_s: t.optimal.total_s,
        optimal_firing_times_s: t.optimal.firing_times_s,
        max_saving_s: t.max_saving_s,
        available_saving_s: t.available_saving_s,
    })
}

/// Runs the mission analysis of the design's stack.
///
/// # Errors
/// When a closed form rejects the design (e.g. a stage count past what the spacecraft carries).
pub fn mission(d: &Design, o: &MissionOptions) -> Result<Mission, DesignError> {
    let stack = d.stage_stack();
    let dv = d.mission.delta_v_target_m_s;
    let cap = exact::delta_v(&stack, FuelModel::Loaded)?;
    // The closed forms take each stage as it burns (the same stack unless the scenario gives a
    // tank other than F L / c).
    let closed = stack.as_burned();
    let cap_eq6 = analytic::delta_v_with_fuel(&closed)?;
    let n_eq7 = analytic::stages_required_with_fuel(&closed, dv)?;
    // The fuel-neglected twins neglect the tank too: the stack as the sources model it.
    let n_nofuel = analytic::stages_required_no_fuel(&stack, dv)?;
    let n_exact = exact::stages_required(&stack, dv, FuelModel::Loaded).ok();

    let release = super::fuse::releases(d)?;
    let hw = d.hardware();
    let env = d.envelope();
    let sz = sizing::size_stack_with_height(&stack, &hw, &env, d.stack.stage_height_m)?;

    let t_unstaged = analytic::unstaged_time_with_fuel(&closed, dv)?;
    let firing = exact::firing_time_to_delta_v(&stack, dv, FuelModel::Loaded).ok();
    let tau_exact = firing.as_ref().map(|f| f.total_time / t_unstaged);

    let stage_timing = stage_timing(&stack, dv);

    let mo = o.margins;
    let mt = margins::missed_thrust_margins(mo.outage, mo.coverage);
    let pick = |r: margins::FractionRange| match mo.end {
        TableEnd::Low => r.low,
        TableEnd::High => r.high,
    };
    // Table 5's power/duty margin for missed thrust is split between the two budgets (margins
    // section III.B: "the power/duty margin can be split between the power and duty cycle margin
    // budgets"): table 6's fault detection and recovery and table 8's missed-thrust uncertainty,
    // 5 % each for the recommended 14 d / 85 % column. The paper fixes the split only for that
    // column; for the others, half into each is stagesim's assumption (said in the item names).
    let missed_half = 0.5 * mt.power_or_duty_cycle.value();
    let items = |list: &[margins::BudgetItem], table: &str| -> Vec<MarginItem> {
        list.iter()
            .map(|i| {
                let missed = i.missed_thrust_share;
                MarginItem {
                    name: if missed {
                        format!(
                            "{} (table {table}; half of table 5's power/duty margin{}: the even split the paper gives for 14 d / 85 %)",
                            i.name,
                            match mt.power_or_duty_cycle {
                                margins::MarginValue::AtLeast(_) => ", of its lower bound",
                                margins::MarginValue::Exactly(_) => "",
                            }
                        )
                    } else {
                        format!("{} (table {table})", i.name)
                    },
                    fraction: if missed { missed_half } else { pick(i.allocation) },
                }
            })
            .collect()
    };
    let (duty_cycle_items, power_items) =
        (items(&margins::DUTY_CYCLE_ITEMS, "6"), items(&margins::POWER_ITEMS, "8"));
    let sum = |v: &[MarginItem]| v.iter().map(|x| x.fraction).sum::<f64>();
    let mut policy = MarginPolicy::recommended();
    policy.duty_cycle = 1.0 - sum(&duty_cycle_items);
    policy.power_margin = sum(&power_items);
    policy.propellant.missed_thrust = mt.propellant;
    let pb = &policy.propellant;
    let propellant_items = vec![
        MarginItem {
            name: format!(
                "missed thrust, {} d outage, {} coverage (table 5)",
                mo.outage.days(),
                match mo.coverage {
                    Coverage::Partial85 => "85 %",
                    Coverage::Full100 => "100 %",
                }
            ),
            fraction: pb.missed_thrust,
        },
        MarginItem {
            name: "thruster performance (section III.E.1)".into(),
            fraction: pb.thruster_performance,
        },
        MarginItem { name: "residuals (section III.E)".into(), fraction: pb.residuals },
    ];
    let range = margins::RECOMMENDED_MARGINS.propellant;
    // A given tank or stage height is built hardware: both columns keep it, as the design does.
    let given = |rule: &Rule, v: f64| matches!(rule, Rule::Given).then_some(v);
    let fixed = FixedHardware {
        tank_kg: given(&d.stack.fuel_rule, stack.fuel_per_stage),
        stage_height_m: given(&d.stack.height_rule, d.stack.stage_height_m),
    };
    let margins =
        margins::margin_impact(&stack, &policy, &hw, &env, dv, fixed).ok().map(|i| Margins {
            options: mo,
            duty_cycle_items,
            power_items,
            propellant_items,
            table_11_propellant_range_fraction: [range.low, range.high],
            duty_cycle: policy.duty_cycle,
            power_margin: policy.power_margin,
            propellant_reserve_fraction: policy.propellant.reserve_kg(1.0).unwrap_or(f64::NAN),
            missed_thrust_power_or_duty_fraction: mt.power_or_duty_cycle.value(),
            missed_thrust_power_or_duty_is_lower_bound: matches!(
                mt.power_or_duty_cycle,
                margins::MarginValue::AtLeast(_)
            ),
            missed_thrust_propellant_fraction: mt.propellant,
            missed_thrust_flight_time_fraction: mt.flight_time,
            stages_raw: [i.stages_nominal.raw, i.stages_with_margins.raw],
            stages: [i.stages_nominal.rounded, i.stages_with_margins.rounded],
            extra_stages: i.extra_stages,
            delta_v_capability_m_s: [i.delta_v_capability_m_s.0, i.delta_v_capability_m_s.1],
            fuel_per_stage_kg: [i.fuel_per_stage_kg.0, i.fuel_per_stage_kg.1],
            payload_mass_kg: [i.payload_mass_kg.0, i.payload_mass_kg.1],
            payload_volume_u: [
                i.payload_volume_m3.0 / sizing::CUBESAT_UNIT_M3,
                i.payload_volume_m3.1 / sizing::CUBESAT_UNIT_M3,
            ],
            elapsed_time_s: [i.elapsed_time_s.0, i.elapsed_time_s.1],
        });

    let fits_eq7 = stack_fit(d, n_eq7.rounded);
    let fits_exact = n_exact.map(|n| stack_fit(d, n));
    Ok(Mission {
        delta_v_target_m_s: dv,
        delta_v_rule: d.mission.delta_v_rule.clone(),
        average_thrust_n: stack.thrust,
        achieves: Achieves {
            stages: stack.stages,
            delta_v_capability_m_s: cap,
            delta_v_capability_eq6_m_s: cap_eq6,
            reaches_target: cap >= dv && (release.releases || stack.stages == 1),
            releases_stages: release.releases,
            release_why_not: release.why_not.clone(),
            delta_v_without_release_m_s: (!release.releases && stack.stages > 1)
                .then(|| exact::delta_v(&stack.with_stages(1), FuelModel::Loaded))
                .transpose()?,
            firing_time_all_stages_s: f64::from(stack.stages)
                * stack.lifetime.min(stack.fuel_per_stage / stack.mass_flow()),
        },
        needs: Needs {
            stages_eq7_raw: n_eq7.raw,
            stages_eq7: n_eq7.rounded,
            stages_exact: n_exact,
            stages_no_fuel_eq3_36_raw: n_nofuel.raw,
            stages_no_fuel_eq3_36: n_nofuel.rounded,
            fits_eq7: fits_eq7.clone(),
            exact_fits_where_eq7_does_not: fits_exact
                .as_ref()
                .filter(|ex| ex.fits && !fits_eq7.fits && ex.stages != fits_eq7.stages)
                .map(|ex| ex.stages),
            fits_exact,
        },
        sizing: Sizing {
            stages: sz.stages,
            fuel_per_stage_kg: sz.fuel_per_stage_kg,
            stage_wet_mass_kg: sz.stage_wet_mass_kg,
            stage_height_m: sz.stage_height_m,
            system_mass_kg: sz.system_mass_kg,
            system_mass_eq3_40_kg: sz.system_mass_kg - hw.release_electronics_mass_kg,
            release_capacitor_mass_kg: hw.release_electronics_mass_kg,
            release_capacitor_volume_u: hw.release_electronics_volume_m3 / sizing::CUBESAT_UNIT_M3,
            system_height_m: sz.system_height_m,
            system_volume_m3: sz.system_volume_m3,
            system_volume_u: sz.system_volume_u(),
            system_volume_eq3_47_u: (sz.system_volume_m3 - hw.release_electronics_volume_m3)
                / sizing::CUBESAT_UNIT_M3,
            payload_mass_kg: sz.payload_mass_kg,
            payload_volume_u: sz.payload_volume_u(),
            fits: sz.fits(),
            fuel_burned_per_lifetime_kg: stack.fuel_burned_per_stage(),
            tank_limits_stage: stack.fuel_per_stage < stack.fuel_burned_per_stage() * (1.0 - 1e-12),
        },
        firing_time: FiringTime {
            staged_eq10_s: analytic::staged_time_with_fuel(&closed, dv)?,
            staged_exact_s: firing.as_ref().map(|f| f.total_time),
            stage_times_exact_s: firing.map(|f| f.stage_times).unwrap_or_default(),
            unstaged_eq9_s: t_unstaged,
            tau_eq11: analytic::firing_time_ratio_with_fuel(&closed, dv)?,
            tau_exact,
        },
        // A capacitor that releases no stage leaves stage 1 to fly alone.
        success: success::success_of(d, if release.releases { d.stack.count } else { 1 })?,
        distribution: distribution(
            &stack,
            dv,
            MassAverage::WithFuel,
            FuelModel::Loaded,
            o,
            MISSION_BINS,
        )?
        .0,
        paper_fig8_five_stages: distribution(
            &stack.with_stages(5),
            dv,
            MassAverage::WithFuel,
            FuelModel::Burned,
            o,
            MISSION_BINS,
        )
        .ok()
        .map(|x| x.0),
        transition_no_fuel: match (
            analytic::delta_v_no_fuel(&stack),
            analytic::delta_v_sum_no_fuel(&stack),
        ) {
            (Ok(eq3), Ok(eq1)) => {
                Some(Transition { stages: stack.stages, eq3_m_s: eq3, eq1_m_s: eq1 })
            }
            _ => None,
        },
        stage_timing,
        margins,
        fuel_neglected: if o.fuel_neglected { Some(fuel_neglected(&stack, dv, o)?) } else { None },
        assumptions: ASSUMPTIONS.to_vec(),
    })
}

/// Paper eqs 14-15 with the eq 5 mass average: the analytic Delta-V distribution of the design's
/// stack (beside the one success definition, for paper Fig 8/10 comparisons).
pub fn analytic_distribution(d: &Design) -> Result<analytic::DeltaVDistribution, DesignError> {
    Ok(analytic::delta_v_distribution(&d.stage_stack(), MassAverage::WithFuel)?)
}
