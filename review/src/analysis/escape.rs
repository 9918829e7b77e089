//! The low-thrust escape spiral from the design's circular orbit (thesis section 3.1, paper
//! section VI), unstaged and with the design's stack, against the closed forms of paper eqs
//! 25-29; the analytical reference and its thrust reduction factor C (thesis A.12-A.15,
//! 4.46-4.51). Thrust is the design's average thrust, a stage lives `L / d` (one thrust rule).

use crate::design::Design;
use crate::error::DesignError;
use serde::{Deserialize, Serialize};
use staging::analytic::escape::{escape_delta_v, escape_firing_time_ratio, escape_time};
use staging::trajectory::PointingLaw;
use staging::trajectory::dynamics::{self, PolarState, THETA};
use staging::trajectory::escape::{
    EscapeProblem, EscapeResult, PropulsionModel, Staging, propagate_escape,
    propagate_escape_observed,
};
use staging::trajectory::guidance::lqr::LqrModel;
use staging::trajectory::integrator::Tolerances;
use staging::trajectory::reference::{
    ReductionMassFlow, ReductionProblem, ReductionStaging, ReferenceTrajectory, ThrustReduction,
};
use staging::trajectory::s_factor::{PAPER_TABLE_2, s_factor};

/// Longest escape the propagation tries, s (30 years): a bounded run.
pub const MAX_ESCAPE_TIME_S: f64 = 30.0 * staging::constants::JULIAN_YEAR;

/// How to fly.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EscapeOptions {
    /// Pointing law (`None`: the design's).
    pub law: Option<PointingLaw>,
    /// Constant propulsive acceleration `F / m0` without mass loss (paper Table 2's model).
    pub constant_acceleration: bool,
    /// Also fly the design's stack, stage by stage.
    pub staged: bool,
    /// Integrator tolerance, relative and absolute on the SI state.
    pub rtol: f64,
    /// Thrust reduction factors C at which to give the reference escape time (thesis eq 4.47),
    /// beside the thesis' own (1, 0.8, 0.6978, 0.4323).
    pub thrust_reductions: Vec<f64>,
}

impl Default for EscapeOptions {
    fn default() -> Self {
        Self {
            law: None,
            constant_acceleration: false,
            staged: true,
            rtol: 1e-10,
            thrust_reductions: Vec::new(),
        }
    }
}

/// One propagated spiral.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spiral {
    /// Whether specific energy reached zero before the stack (or the time limit) ran out.
    pub escaped: bool,
    /// Escape time, s: only when it escaped.
    pub escape_time_s: Option<f64>,
    /// The propagation as it ended (at escape, or where it stopped).
    pub run: EscapeResult,
}

impl Spiral {
    fn of(run: EscapeResult) -> Self {
        Spiral { escaped: run.escaped, escape_time_s: run.escaped.then_some(run.time), run }
    }
}

/// The reference escape time at one thrust reduction factor C (thesis eq 4.47 with `C a_p`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReferenceAtC {
    /// The factor C.
    pub c: f64,
    /// Reference escape time at `C a_p`, s (open loop).
    pub escape_time_s: f64,
    /// What the thesis prints for this C on its baseline (0.64 mN, 4 kg, GEO), h; only for the
    /// baseline's initial acceleration.
    pub published_h: Option<f64>,
    /// Why ours differs from the published value, when it does.
    pub note: Option<&'static str>,
}

/// The thesis' reference escape times (section 4.2): C, published hours, why ours differs.
const PUBLISHED_C: [(f64, f64, Option<&str>); 4] = [
    (1.0, 4300.0, None),
    (
        0.8,
        5537.0,
        Some(
            "5537 h (thesis 4.2.4) is the LQR-guided escape at C = 0.8, which leaves the reference just before escape; eq 4.47 is the reference alone",
        ),
    ),
    (0.6978, 6291.0, None),
    (
        0.4323,
        10_040.0,
        Some("eq 4.47 at C = 0.4323 gives 10 401.7 h; the printed 10 040 h looks like a typo"),
    ),
];

/// Reference escape times from the analytical reference (thesis eq 4.47).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reference {
    /// Escape time of the reference at C = 1, s.
    pub escape_time_c1_s: f64,
    /// C for the unstaged spacecraft, physical mass flow `|F| / c`.
    pub thrust_reduction_physical: Option<ThrustReduction>,
    /// C for the unstaged spacecraft, the component sum `(F_r + F_theta) / c` (thesis eq 4.48
    /// without the root it is printed with, a typo): the reading that gives the thesis' 0.4323.
    pub thrust_reduction_printed_eq_4_48: Option<ThrustReduction>,
    /// C for the design's fuel-limited stages, physical mass flow.
    pub thrust_reduction_staged_physical: Option<ThrustReduction>,
    /// The same stages with the component sum (its `fuel_shortfall_kg` says what they lack).
    pub thrust_reduction_staged_printed_eq_4_48: Option<ThrustReduction>,
    /// The same stages drawing the full-thrust mass flow `F / c` throughout: near the thesis'
    /// 0.6978 only by burning propellant the stages do not carry (`fuel_shortfall_kg`).
    pub thrust_reduction_staged_full_thrust_flow: Option<ThrustReduction>,
    /// The reference escape time at the thesis' C values and any asked for.
    pub at_thrust_reduction: Vec<ReferenceAtC>,
}

/// The escape analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Escape {
    /// The options it ran with.
    pub options: EscapeOptions,
    /// The pointing law flown.
    pub law: PointingLaw,
    /// Average thrust flown, N.
    pub average_thrust_n: f64,
    /// `gamma = a_p / g(r0)` (paper eq 23).
    pub gamma: f64,
    /// Paper eq 25 escape time with the law's converged S, s.
    pub eq25_escape_time_s: Option<f64>,
    /// Paper eq 26 escape Delta-V, m/s.
    pub eq26_delta_v_m_s: Option<f64>,
    /// Paper eq 29 firing-time ratio staged / unstaged.
    pub eq29_firing_time_ratio: Option<f64>,
    /// One tank of unlimited life.
    pub unstaged: Spiral,
    /// The design's stack (with `staged`).
    pub staged: Option<Spiral>,
    /// Firing-time ratio staged / unstaged to escape, by the orbit propagation (both escaped);
    /// `mission`'s tau is to the mission Delta-V by the rocket equation.
    pub firing_time_ratio_to_escape: Option<f64>,
    /// The analytical reference.
    pub reference: Reference,
}

/// The escape problem of the design with `o` (shared by the analysis and the plots).
pub fn problem(d: &Design, o: &EscapeOptions) -> Result<EscapeProblem, DesignError> {
    let stack = d.stage_stack();
    Ok(EscapeProblem {
        mu: d.orbit.mu_m3_s2,
        r0: d.orbit.initial_radius_m,
        m0: d.spacecraft.initial_mass_kg,
        thrust: stack.thrust,
        exhaust_velocity: d.propulsion.exhaust_velocity_m_s,
        pointing: o.law.unwrap_or_else(|| d.pointing()),
        model: if o.constant_acceleration {
            PropulsionModel::ConstantAcceleration
        } else {
            PropulsionModel::MassLoss
        },
        staging: None,
        tolerances: Tolerances::new(o.rtol, o.rtol)?,
        max_time: MAX_ESCAPE_TIME_S,
    })
}

/// The design's stack as the trajectory module stages it.
pub fn staging(d: &Design) -> Staging {
    let s = d.stage_stack();
    Staging {
        stages: s.stages,
        dry_mass: s.stage_dry_mass,
        fuel_mass: s.fuel_per_stage,
        lifetime: s.lifetime,
    }
}

/// Runs the escape analysis.
///
/// # Errors
/// When the propagation or a closed form rejects the design or the tolerance.
pub fn escape(d: &Design, o: &EscapeOptions) -> Result<Escape, DesignError> {
    let problem = problem(d, o)?;
    let staging = staging(d);
    let unstaged = propagate_escape(&problem)?;
    let staged = if o.staged {
        Some(propagate_escape(&EscapeProblem { staging: Some(staging), ..problem })?)
    } else {
        None
    };
    let a_p = problem.initial_acceleration();
    let s = problem.pointing.scale_factor();
    let reference = ReferenceTrajectory::new(problem.mu, problem.r0, a_p)?;
    let reduction = |flow, staged: bool| {
        ReductionProblem {
            mu: problem.mu,
            r0: problem.r0,
            m0: problem.m0,
            thrust: problem.thrust,
            exhaust_velocity: problem.exhaust_velocity,
            mass_flow: flow,
            staging: staged.then_some(ReductionStaging {
                stages: staging.stages,
                dry_mass: staging.dry_mass,
                fuel_mass: staging.fuel_mass,
            }),
        }
        .solve()
        .ok()
    };
    // The thesis' baseline: 0.64 mN on 4 kg from GEO (its reference times hold for that a_p).
    let baseline = (a_p / (0.64e-3 / 4.0) - 1.0).abs() < 1e-9
        && (problem.r0 / staging::constants::R_GEO - 1.0).abs() < 1e-9;
    let mut cs: Vec<f64> = PUBLISHED_C.iter().map(|p| p.0).collect();
    for &c in &o.thrust_reductions {
        if !cs.contains(&c) {
            cs.push(c);
        }
    }
    let mut at_thrust_reduction = Vec::new();
    for c in cs {
        if !(c.is_finite() && c > 0.0 && c <= 1.0) {
            return Err(DesignError::Option {
                name: "thrust reduction factor C",
                value: c.to_string(),
                accepted: "0 < C <= 1".into(),
            });
        }
        let published = PUBLISHED_C.iter().find(|p| p.0 == c).filter(|_| baseline);
        at_thrust_reduction.push(ReferenceAtC {
            c,
            escape_time_s: ReferenceTrajectory::new(problem.mu, problem.r0, c * a_p)?.escape_time(),
            published_h: published.map(|p| p.1),
            note: published.and_then(|p| p.2),
        });
    }
    let ratio = match &staged {
        Some(st) if st.escaped && unstaged.escaped => Some(st.firing_time / unstaged.firing_time),
        _ => None,
    };
    Ok(Escape {
        options: o.clone(),
        law: problem.pointing,
        average_thrust_n: problem.thrust,
        gamma: problem.gamma(),
        eq25_escape_time_s: escape_time(problem.mu, problem.r0, a_p, s).ok(),
        eq26_delta_v_m_s: escape_delta_v(problem.mu, problem.r0, a_p, s).ok(),
        eq29_firing_time_ratio: escape_firing_time_ratio(
            &d.stage_stack(),
            problem.mu,
            problem.r0,
            s,
        )
        .ok(),
        unstaged: Spiral::of(unstaged),
        staged: staged.map(Spiral::of),
        firing_time_ratio_to_escape: ratio,
        reference: Reference {
            escape_time_c1_s: reference.escape_time(),
            thrust_reduction_physical: reduction(ReductionMassFlow::Magnitude, false),
            thrust_reduction_printed_eq_4_48: reduction(ReductionMassFlow::PrintedSum, false),
            thrust_reduction_staged_physical: reduction(ReductionMassFlow::Magnitude, true),
            thrust_reduction_staged_printed_eq_4_48: reduction(ReductionMassFlow::PrintedSum, true),
            thrust_reduction_staged_full_thrust_flow: reduction(
                ReductionMassFlow::FullThrust,
                true,
            ),
            at_thrust_reduction,
        },
    })
}

/// Thrust pointing, closed-loop guidance and the run the figures show (`stagesim escape`'s
/// choices).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Guidance {
    /// Infinite-horizon LQR with thrust saturation (thesis 4.2.1).
    Lqr,
    /// Model predictive control with direct transcription under the thrust cone (thesis 4.2.1,
    /// eqs 4.11-4.22).
    Mpc,
}

/// The guidance list as a request file writes it: a list, one bare name (`"lqr"` as `["lqr"]`,
/// as the flag takes it), or `null` (none, as the field's earlier optional form wrote it).
fn guidance_list<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<Guidance>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum OneOrMany {
        One(Guidance),
        Many(Vec<Guidance>),
    }
    let v = Option::<OneOrMany>::deserialize(d).map_err(|_| {
        serde::de::Error::custom(r#"guidance: expected "lqr", "mpc" or a list of them"#)
    })?;
    Ok(match v {
        None => Vec::new(),
        Some(OneOrMany::One(g)) => vec![g],
        Some(OneOrMany::Many(v)) => v,
    })
}

/// Navigation the guidance flies on (`stagesim escape --navigation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Navigation {
    /// The extended Kalman filter of thesis 4.2.2 on the optical measurements of eq 4.36.
    Ekf,
}

/// What `stagesim escape` asks, in its flags' names and units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct EscapeRequest {
    /// Pointing law (default: the scenario's `orbit.pointing`).
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub law: Option<PointingLaw>,

    /// Also fly the scenario's stack: each stage fires for its lifetime, then its dry mass and any
    /// unburnt fuel are dropped and the next one fires.
    #[cfg_attr(feature = "clap", arg(long))]
    pub staged: bool,

    /// Constant propulsive acceleration F/m0 without mass loss (the paper Table 2 model) instead
    /// of constant thrust with mass flow F/c.
    #[cfg_attr(feature = "clap", arg(long))]
    pub constant_acceleration: bool,

    /// Print paper Table 2 (escape scalar factor S, both laws) next to the propagated values.
    #[cfg_attr(feature = "clap", arg(long))]
    pub s_table: bool,

    /// Also fly closed-loop guidance (thesis 4.2.3-4.2.4): escape along the reduced reference (C
    /// from eq 4.51, physical mass flow), and the MEO->GEO and LEO->GEO transfers at 10x thrust.
    /// `lqr` (both LQR models), `mpc` (model predictive control, with a weights study), or both
    /// (`--guidance lqr,mpc`, compared in one table).
    #[cfg_attr(feature = "clap", arg(long, value_enum, value_delimiter = ','))]
    #[serde(deserialize_with = "guidance_list")]
    pub guidance: Vec<Guidance>,

    /// With `--guidance lqr`: the model whose runs are plotted under `--out` (the table and JSON
    /// always show both): `exact` (exact Jacobian, scheduled gains) or `thesis` (eqs 4.7-4.8 as
    /// printed, fixed gain at the initial orbit).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = LqrModel::ExactJacobian, value_name = "MODEL"))]
    pub lqr_model: LqrModel,

    /// With `--guidance`: also fly the runs (the LQR's exact model, the MPC) on a navigation
    /// filter's estimate instead of the true state (`ekf`: thesis 4.2.2, the Earth's angular
    /// diameter and the angular position sampled each minute; noise levels are stated
    /// assumptions).
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub navigation: Option<Navigation>,

    /// Seed of the navigation runs' sensor, process and initial-error noise.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EscapeRequest::default().seed))]
    pub seed: u64,

    /// Also give the reference escape time (thesis eq 4.47) at this thrust reduction factor C
    /// (repeatable; the thesis' 1, 0.8, 0.6978 and 0.4323 are always shown).
    #[cfg_attr(feature = "clap", arg(long, value_name = "C"))]
    pub thrust_reduction: Vec<f64>,

    /// Integrator tolerance, relative and absolute on the SI state.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EscapeRequest::default().rtol, value_name = "TOL"))]
    pub rtol: f64,
}

impl Default for EscapeRequest {
    fn default() -> Self {
        Self {
            law: None,
            staged: false,
            constant_acceleration: false,
            s_table: false,
            guidance: Vec::new(),
            lqr_model: LqrModel::ExactJacobian,
            navigation: None,
            seed: 1,
            thrust_reduction: Vec::new(),
            rtol: 1e-10,
        }
    }
}

/// What an escape request gives: the spiral, paper Table 2, or the guidance runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum EscapeOutput {
    /// The spiral (no `s_table`, no `guidance`).
    Spiral(Box<Escape>),
    /// `s_table`.
    STable(STable),
    /// `guidance`.
    Guidance(Box<Guided>),
}

/// The guidance runs asked for.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Guided {
    /// `--guidance lqr`: both LQR models.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lqr: Option<super::guidance::LqrGuidance>,
    /// `--guidance mpc`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mpc: Option<super::mpc::MpcGuidance>,
}

impl EscapeRequest {
    /// The spiral's options.
    pub fn options(&self) -> EscapeOptions {
        EscapeOptions {
            law: self.law,
            constant_acceleration: self.constant_acceleration,
            staged: self.staged,
            rtol: self.rtol,
            thrust_reductions: self.thrust_reduction.clone(),
        }
    }

    /// Paper Table 2 with `s_table`, the guidance runs with `guidance`, else the spiral.
    ///
    /// # Errors
    /// As [`s_table`], [`super::guidance::lqr`], [`super::mpc::mpc`] and [`escape`].
    pub fn run(&self, d: &Design) -> Result<EscapeOutput, DesignError> {
        self.run_observed(d, &|_, _| {})
    }

    /// How many long runs (the MPC's, those on the estimate) [`EscapeRequest::run_observed`]
    /// reports on.
    pub fn observed_runs(&self) -> usize {
        let lqr = self.guidance.contains(&Guidance::Lqr);
        let mpc = self.guidance.contains(&Guidance::Mpc);
        let navigated = if self.navigation.is_some() { super::guidance::NAVIGATED_RUNS } else { 0 };
        usize::from(mpc) * super::mpc::MPC_RUNS + (usize::from(lqr) + usize::from(mpc)) * navigated
    }

    /// [`EscapeRequest::run`], with `progress(done, total)` as the long guidance runs go (in
    /// thousandths of a run; [`EscapeRequest::observed_runs`] of them).
    ///
    /// # Errors
    /// As [`EscapeRequest::run`].
    pub fn run_observed(
        &self,
        d: &Design,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<EscapeOutput, DesignError> {
        if self.s_table {
            return Ok(EscapeOutput::STable(s_table(self.rtol)?));
        }
        if self.navigation.is_some() && self.guidance.is_empty() {
            return Err(DesignError::Option {
                name: "--navigation",
                value: "ekf".into(),
                accepted: "with --guidance lqr or mpc (the navigation feeds the guidance)".into(),
            });
        }
        if !self.guidance.is_empty() {
            let ekf = self.navigation == Some(Navigation::Ekf);
            let progress = super::guidance::Progress::new(self.observed_runs(), progress);
            let progress = &progress;
            let lqr = || -> Result<_, DesignError> {
                if !self.guidance.contains(&Guidance::Lqr) {
                    return Ok(None);
                }
                let mut g = super::guidance::lqr(d)?;
                g.plotted_model = self.lqr_model;
                if ekf {
                    g.navigation = Some(super::guidance::navigated(d, self.seed, progress)?);
                }
                Ok(Some(g))
            };
            let mpc = || -> Result<_, DesignError> {
                if !self.guidance.contains(&Guidance::Mpc) {
                    return Ok(None);
                }
                let mut g = super::mpc::mpc(d, progress)?;
                if ekf {
                    g.navigation = Some(super::mpc::navigated(d, self.seed, progress)?);
                }
                Ok(Some(g))
            };
            let (lqr, mpc) = rayon::join(lqr, mpc);
            return Ok(EscapeOutput::Guidance(Box::new(Guided { lqr: lqr?, mpc: mpc? })));
        }
        Ok(EscapeOutput::Spiral(Box::new(escape(d, &self.options())?)))
    }
}

/// One law's S at one gamma.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SEntry {
    /// Propagated S (paper eq 24).
    pub s: f64,
    /// The paper's Table 2 value.
    pub paper: f64,
    /// Revolutions to escape.
    pub revolutions: f64,
    /// Right-hand-side evaluations of the propagation.
    pub rhs_evaluations: u64,
}

/// One row of paper Table 2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SRow {
    /// Acceleration ratio `a_p / g` at r0.
    pub gamma: f64,
    /// Angular pointing.
    pub angular: SEntry,
    /// Velocity pointing.
    pub velocity: SEntry,
}

/// What paper Table 2's propagation assumes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct STableAssumptions {
    /// The model.
    pub model: &'static str,
    /// The units.
    pub units: &'static str,
    /// Integrator tolerance.
    pub rtol: f64,
    /// What S is.
    pub equation: &'static str,
}

/// Paper Table 2 against propagation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct STable {
    /// The assumptions.
    pub assumptions: STableAssumptions,
    /// The rows, in the paper's order.
    pub rows: Vec<SRow>,
}

/// Paper Table 2: the escape-time scalar factor S (eq 24) of both laws propagated at each
/// gamma (constant acceleration, dimensionless units), at `rtol` or 1e-11, whichever is finer.
///
/// # Errors
/// [`DesignError::Trajectory`] when a propagation fails.
pub fn s_table(rtol: f64) -> Result<STable, DesignError> {
    let tol = rtol.min(1e-11);
    let entry = |s: &staging::trajectory::s_factor::SFactor, paper: f64| SEntry {
        s: s.s,
        paper,
        revolutions: s.revolutions,
        rhs_evaluations: s.stats.rhs_evaluations,
    };
    let mut rows = Vec::new();
    for (gamma, s_ang, s_vel) in PAPER_TABLE_2 {
        let a = s_factor(gamma, PointingLaw::Angular, tol)?;
        let v = s_factor(gamma, PointingLaw::Velocity, tol)?;
        rows.push(SRow { gamma, angular: entry(&a, s_ang), velocity: entry(&v, s_vel) });
    }
    Ok(STable {
        assumptions: STableAssumptions {
            model: "constant propulsive acceleration, no mass loss, circular start, stop at specific energy = 0",
            units: "mu = r0 = 1",
            rtol: tol,
            equation: "S = (1 - a_p t_esc / v0) / gamma^(1/4) (paper eq 24)",
        },
        rows,
    })
}

/// Most samples of a [`Trajectory`].
pub const MAX_TRAJECTORY_ROWS: usize = 100_000;

/// One sample of the escape for the figures and `trajectory.csv`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// Stage firing (1 unstaged).
    pub stage: u32,
    /// The polar state.
    pub state: super::guidance::State,
    /// Position in the orbit plane, m.
    pub xy_m: [f64; 2],
    /// Specific orbital energy, J/kg.
    pub specific_energy_j_per_kg: f64,
    /// Thrust, radial and tangential, N.
    pub thrust_n: [f64; 2],
    /// The analytical reference's radius (A.12, `a_p = F / m0`), m; `None` past its escape.
    pub r_reference_m: Option<f64>,
}

/// The escape re-flown for the figures: a step limit of 1/90 of the initial period, so the
/// spiral is smooth, but no finer than the run's span / [`MAX_TRAJECTORY_ROWS`] (a slow spiral
/// from LEO makes hundreds of thousands of revolutions); every `stride`-th step kept, the stride
/// doubling whenever the samples would pass the limit, and the last step always.
///
/// # Errors
/// As [`problem`]; [`DesignError::Trajectory`] when the propagation fails.
pub fn trajectory(d: &Design, o: &EscapeOptions) -> Result<Vec<Sample>, DesignError> {
    let mut p = problem(d, o)?;
    let reference = ReferenceTrajectory::new(p.mu, p.r0, p.initial_acceleration())?;
    p.staging = o.staged.then(|| staging(d));
    let period = std::f64::consts::TAU * (p.r0.powi(3) / p.mu).sqrt();
    let span = propagate_escape(&p)?.time;
    p.tolerances =
        p.tolerances.with_max_step((period / 90.0).max(span / MAX_TRAJECTORY_ROWS as f64))?;
    let mut kept: Vec<(f64, PolarState, u32)> = Vec::new();
    let (mut stride, mut seen, mut last) = (1usize, 0usize, None);
    let mut push = |t: f64, y: &PolarState, stage: u32| {
        if seen.is_multiple_of(stride) {
            kept.push((t, *y, stage));
            if kept.len() > MAX_TRAJECTORY_ROWS {
                let mut k = 0;
                kept.retain(|_| {
                    k += 1;
                    k % 2 == 1
                });
                stride *= 2;
            }
            last = None;
        } else {
            last = Some((t, *y, stage));
        }
        seen += 1;
    };
    push(0.0, &dynamics::circular_state(p.mu, p.r0, p.m0), 1);
    propagate_escape_observed(&p, &mut push)?;
    kept.extend(last);
    let t_ref_end = reference.escape_time();
    Ok(kept
        .iter()
        .map(|(t, y, stage)| {
            let dir = p.pointing.direction(y);
            Sample {
                t_s: *t,
                stage: *stage,
                state: y.into(),
                xy_m: [y[0] * y[THETA].cos(), y[0] * y[THETA].sin()],
                specific_energy_j_per_kg: dynamics::specific_energy(p.mu, y),
                thrust_n: [p.thrust * dir[0], p.thrust * dir[1]],
                r_reference_m: (*t <= t_ref_end).then(|| reference.state(*t)[0]),
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guidance_takes_one_name_a_list_or_none() {
        let r = |text: &str| serde_json::from_str::<EscapeRequest>(text).map(|r| r.guidance);
        assert_eq!(r(r#"{"guidance": "mpc"}"#).unwrap(), vec![Guidance::Mpc]);
        assert_eq!(
            r(r#"{"guidance": ["lqr", "mpc"]}"#).unwrap(),
            vec![Guidance::Lqr, Guidance::Mpc]
        );
        assert_eq!(r(r#"{"guidance": null}"#).unwrap(), vec![]);
        assert_eq!(r("{}").unwrap(), vec![]);
        let e = r(r#"{"guidance": "pid"}"#).unwrap_err().to_string();
        assert!(e.contains(r#"expected "lqr", "mpc" or a list"#), "{e}");
    }
}
