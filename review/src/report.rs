//! The design review: every analysis run in-process on one design, and the checks that judge
//! their typed results ([`crate::checks`]). The `stagesim report` command renders this as HTML,
//! JSON and figures.

use crate::analysis::degrade::{self, Degrade, DegradeOptions};
use crate::analysis::eject::{self, Eject, EjectOptions};
use crate::analysis::escape::{self, Escape, EscapeOptions};
use crate::analysis::fuse::{self, Fuse, FuseOptions, SkewOptions};
use crate::analysis::mission::{self, Mission, MissionOptions};
use crate::analysis::modes::{self, ModesAnalysis, ModesOptions};
use crate::analysis::simulate::{self, SimulateOptions, Simulation};
use crate::analysis::study::{self, Study, StudyOptions};
use crate::checks::{self, Check};
use crate::design::Design;
use crate::error::DesignError;
use mechanism::Span;
use serde::Serialize;

/// How big the Monte Carlo runs are.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReviewOptions {
    /// Small Monte Carlo sizes (for tests and quick looks). The page and every statistical check
    /// say so; a check the small sample cannot resolve is WARN "not resolved".
    pub quick: bool,
    /// Seed of every Monte Carlo.
    pub seed: u64,
    /// A design search's screening review ([`crate::synthesis`]): the quick sizes, a 2000-sample
    /// mission Monte Carlo, no fuse release-skew Monte Carlo, a 64-run separation study (enough
    /// to rank designs by their tip-off and clearance tails), the nominal ejection through its
    /// contact phase only and no cross-checks (rapier, MuJoCo ring-down). Never shown as a
    /// report.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub screen: bool,
}

impl ReviewOptions {
    /// The options of a report: full sizes, or the quick ones.
    pub fn new(quick: bool, seed: u64) -> Self {
        Self { quick, seed, screen: false }
    }
    /// Separation-study runs.
    pub fn study_runs(&self) -> usize {
        match (self.screen, self.quick) {
            (true, _) => 64,
            (false, true) => 16,
            (false, false) => 1000,
        }
    }
    /// Samples of the mission's Delta-V Monte Carlo (a cross-check of the exact success
    /// probability, which the check judges).
    pub fn mission_samples(&self) -> u64 {
        if self.screen { 2_000 } else { MissionOptions::default().mc_samples }
    }
    /// Degraded-stage Monte Carlo samples per choice.
    pub fn degrade_samples(&self) -> u64 {
        if self.quick || self.screen { 20_000 } else { 200_000 }
    }
    /// Fuse release-skew samples (a screening review runs none).
    pub fn skew_samples(&self) -> usize {
        if self.quick { 100 } else { 2_000 }
    }
}

/// One analysis as it ran: its typed result, or why it could not run on this design.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Outcome<T> {
    /// The analysis ran.
    Ran(T),
    /// It could not run on this design (a finding, shown as FAIL rows).
    Failed {
        /// Why.
        error: String,
    },
    /// Not run: a partial review ([`review_sections`]) left it out; its rows are N/A.
    Skipped,
}

impl<T> Outcome<T> {
    fn of(r: Result<T, DesignError>) -> Self {
        match r {
            Ok(v) => Outcome::Ran(v),
            Err(e) => Outcome::Failed { error: e.to_string() },
        }
    }

    /// The result, if it ran.
    pub fn ok(&self) -> Option<&T> {
        match self {
            Outcome::Ran(v) => Some(v),
            Outcome::Failed { .. } | Outcome::Skipped => None,
        }
    }

    /// Why it did not run, if it did not.
    pub fn error(&self) -> Option<&str> {
        match self {
            Outcome::Ran(_) | Outcome::Skipped => None,
            Outcome::Failed { error } => Some(error),
        }
    }
}

/// Every analysis of the review.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sections {
    /// Mission sizing.
    pub mission: Outcome<Mission>,
    /// Escape trajectory.
    pub escape: Outcome<Escape>,
    /// Degraded-stage policy.
    pub degrade: Outcome<Degrade>,
    /// Fuse-wire release.
    pub fuse: Outcome<Fuse>,
    /// The FMU's time-domain model.
    pub simulate: Outcome<Simulation>,
    /// Nominal ejection with the rapier cross-check.
    pub eject: Outcome<Eject>,
    /// Separation Monte Carlo.
    pub study: Outcome<Study>,
    /// Launch vibration.
    pub modes: Outcome<ModesAnalysis>,
}

/// The whole review.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Review {
    /// The design reviewed.
    pub design: Design,
    /// The options.
    pub options: ReviewOptions,
    /// The analyses.
    pub sections: Sections,
    /// The verdicts.
    pub checks: Vec<Check>,
}

/// The analyses of the review, in order: key, title, what they rest on.
pub const SECTIONS: [(&str, &str, &str); 8] = [
    (
        "mission",
        "Mission sizing",
        "paper eqs 1-16 (Delta-V, stages required, firing times, success probability); thesis \
         eqs 3.39-3.47 (mass and volume); thesis 3.77-3.89 (stage timing); margins tables 5-11",
    ),
    (
        "escape",
        "Escape trajectory",
        "paper section VI, eqs 23-29 and Table 2; thesis 3.3-3.7 (dynamics), A.12-A.15 \
         (reference trajectory), 4.46-4.51 (thrust reduction factor)",
    ),
    (
        "degrade",
        "Degraded-stage policy",
        "paper eqs 17-22 (hold-and-eject), thesis eqs 3.63-3.69; paper Fig 9 Monte Carlo \
         (stage 1 drops to 75 % thrust after 100 h)",
    ),
    (
        "fuse",
        "Fuse-wire release transient",
        "thesis 2.1 (fusing metric eqs 2.1-2.2, Figs 2-3/2-4), 2.1.1 (ultracapacitor ESR), \
         2.4.1 (vacuum fusing test, Figs 2-13/2-14)",
    ),
    (
        "simulate",
        "Time-domain model (the FMU's behaviour)",
        "staging::model as exported by the FMU: firing, capacitor charging, fusing (thermal-fuse), \
         release with unburnt fuel, next stage; planar orbit with escape detection (thesis 3.3-3.7)",
    ),
    (
        "eject",
        "Stage ejection (nominal release)",
        "thesis ch. 2 staging mechanism: wires released at their thermal-fuse times, \
         compression springs; MuJoCo rigid-body model (models/mjcf), parry3d clearance, rapier3d \
         cross-check",
    ),
    (
        "study",
        "Separation study (Monte Carlo)",
        "spring rate and free-length tolerances, each wire's release time from the thermal-fuse \
         transient of its sampled diameter and contact resistance, CG offset; MuJoCo ejection per \
         run",
    ),
    (
        "modes",
        "Launch vibration",
        "thesis 2.1.2 (eq 2.3, Fig 2-5); Miles' equation on the GEVS qualification PSD; MuJoCo \
         ring-down of the modal model as a cross-check",
    ),
];

/// Options of each analysis as the review runs it (also what the "reproduce" lines show).
pub struct Plan {
    /// Mission, with its Delta-V Monte Carlo.
    pub mission: MissionOptions,
    /// Degraded stage 1, paper Fig 9 case.
    pub degrade: DegradeOptions,
    /// Fuse with the skew Monte Carlo.
    pub fuse: FuseOptions,
    /// Time-domain model, 6 h steps, to the design's horizon ([`simulate::horizon_s`]).
    pub simulate: SimulateOptions,
    /// Stage 1, with the cross-check.
    pub eject: EjectOptions,
    /// The separation study.
    pub study: StudyOptions,
    /// Escape, staged.
    pub escape: EscapeOptions,
    /// Modes, defaults.
    pub modes: ModesOptions,
}

impl Plan {
    /// The review's options for every analysis of `d`.
    pub fn new(d: &Design, o: &ReviewOptions) -> Self {
        Plan {
            mission: MissionOptions {
                seed: o.seed,
                mc_samples: o.mission_samples(),
                ..MissionOptions::default()
            },
            degrade: DegradeOptions::paper_fig9(o.degrade_samples(), o.seed),
            // Screening: no traces and no skew Monte Carlo (no check reads them).
            fuse: FuseOptions {
                skew: (!o.screen).then_some(SkewOptions {
                    samples: o.skew_samples(),
                    seed: o.seed,
                    tolerances: d.tolerances.wire,
                }),
                solver: thermal_fuse::SolverOptions {
                    record_traces: !o.screen,
                    ..FuseOptions::default().solver
                },
                ..FuseOptions::default()
            },
            simulate: SimulateOptions::for_design(d),
            // Screening: MuJoCo through the contact phase only, no rapier cross-check.
            eject: if o.screen {
                EjectOptions {
                    span: Span::Separation,
                    cross_check: false,
                    ..EjectOptions::default()
                }
            } else {
                EjectOptions::default()
            },
            study: StudyOptions { runs: o.study_runs(), seed: o.seed, ..StudyOptions::default() },
            escape: EscapeOptions::default(),
            modes: ModesOptions { ring_down: !o.screen, ..ModesOptions::default() },
        }
    }
}

/// What the review reports while it runs: section index (0-based) and key, before and after.
pub trait Observer: Sync {
    /// Section `i` starts.
    fn start(&self, _i: usize, _key: &str) {}
    /// Section `i` ended after `seconds`, with its error if it failed.
    fn done(&self, _i: usize, _key: &str, _seconds: f64, _error: Option<&str>) {}
    /// Separation-study runs done.
    fn study_progress(&self, _runs_done: usize) {}
}

/// Runs every analysis of the review on `d` and judges them.
pub fn review(d: &Design, o: &ReviewOptions, obs: &dyn Observer) -> Review {
    review_sections(d, o, obs, &SECTIONS.map(|s| s.0))
}

/// The review with only the analyses whose keys are in `only` run (the others are
/// [`Outcome::Skipped`], their rows N/A): what a search evaluates when it needs some rows.
pub fn review_sections(d: &Design, o: &ReviewOptions, obs: &dyn Observer, only: &[&str]) -> Review {
    let plan = Plan::new(d, o);
    let mut i = 0;
    let mut timed = |key: &str| {
        let k = i;
        i += 1;
        obs.start(k, key);
        (k, std::time::Instant::now())
    };
    let finish = |(k, t0): (usize, std::time::Instant), key: &str, err: Option<&str>| {
        obs.done(k, key, t0.elapsed().as_secs_f64(), err);
    };
    macro_rules! section {
        ($key:literal, $e:expr) => {{
            if only.contains(&$key) {
                let t = timed($key);
                let out = Outcome::of($e);
                finish(t, $key, out.error());
                out
            } else {
                Outcome::Skipped
            }
        }};
    }
    let mission = section!("mission", mission::mission(d, &plan.mission));
    let escape = section!("escape", escape::escape(d, &plan.escape));
    let degrade = section!("degrade", degrade::degrade(d, &plan.degrade, None));
    let fuse = section!("fuse", fuse::fuse(d, &plan.fuse));
    let simulate = section!("simulate", simulate::simulate(d, &plan.simulate));
    let eject = section!("eject", eject::eject(d, &plan.eject));
    let study = section!("study", study::study(d, &plan.study, &|n: usize| obs.study_progress(n)));
    let modes = section!("modes", modes::modes(d, &plan.modes));
    let sections = Sections { mission, escape, degrade, fuse, simulate, eject, study, modes };
    let checks = checks::checks(d, &sections, o);
    Review { design: d.clone(), options: *o, sections, checks }
}
