//! The design review: every analysis run in-process on one design, and the checks that judge
//! their typed results ([`crate::checks`]). The `stagesim report` command renders this as HTML,
//! JSON and figures.

use crate::analysis::degrade::{Degrade, DegradeRequest};
use crate::analysis::eject::{self, Eject, EjectOptions, EjectRequest};
use crate::analysis::escape::{self, Escape, EscapeRequest};
use crate::analysis::fuse::{self, Fuse, FuseOptions, FuseRequest};
use crate::analysis::mission::{Mission, MissionOptions, MissionRequest};
use crate::analysis::modes::{ModesAnalysis, ModesRequest};
use crate::analysis::request::command_line;
use crate::analysis::simulate::{SimulateRequest, Simulation};
use crate::analysis::study::{Study, StudyRequest};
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
    /// Each analysis' request, as its command's flags.
    pub plan: Plan,
    /// The analyses.
    pub sections: Sections,
    /// The verdicts.
    pub checks: Vec<Check>,
}

/// One section of the review: the registry every rendering looks up by key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Section {
    /// Key: the analysis' `stagesim` subcommand, its field of [`Sections`] and [`Plan`], the
    /// figures' sub-folder and the key in report.json; its checks carry it
    /// ([`Check::section`]).
    pub key: &'static str,
    /// Title on the page.
    pub title: &'static str,
    /// The equations and papers it rests on.
    pub sources: &'static str,
    /// The catalogued figures it draws ([`crate::analysis::figures::lookup`]), with the
    /// options of its request; its other figures are renderings of its result.
    pub figures: &'static [&'static str],
}

/// The analyses of the review, in the order they run and appear.
pub const SECTIONS: [Section; 8] = [
    Section {
        key: "mission",
        title: "Mission sizing",
        sources: "paper eqs 1-16 (Delta-V, stages required, firing times, success probability); \
                  thesis eqs 3.39-3.47 (mass and volume); thesis 3.77-3.89 (stage timing); \
                  margins tables 5-11",
        figures: &crate::analysis::figures::MISSION_FIGURES,
    },
    Section {
        key: "escape",
        title: "Escape trajectory",
        sources: "paper section VI, eqs 23-29 and Table 2; thesis 3.3-3.7 (dynamics), A.12-A.15 \
                  (reference trajectory), 4.46-4.51 (thrust reduction factor)",
        figures: &[],
    },
    Section {
        key: "degrade",
        title: "Degraded-stage policy",
        sources: "paper eqs 17-22 (hold-and-eject), thesis eqs 3.63-3.69; paper Fig 9 Monte \
                  Carlo (stage 1 drops to 75 % thrust after 100 h)",
        figures: &[],
    },
    Section {
        key: "fuse",
        title: "Fuse-wire release transient",
        sources: "thesis 2.1 (fusing metric eqs 2.1-2.2, Figs 2-3/2-4), 2.1.1 (ultracapacitor \
                  ESR), 2.4.1 (vacuum fusing test, Figs 2-13/2-14)",
        figures: &[],
    },
    Section {
        key: "simulate",
        title: "Time-domain model (the FMU's behaviour)",
        sources: "staging::model as exported by the FMU: firing, capacitor charging, fusing \
                  (thermal-fuse), release with unburnt fuel, next stage; planar orbit with escape \
                  detection (thesis 3.3-3.7)",
        figures: &[],
    },
    Section {
        key: "eject",
        title: "Stage ejection (nominal release)",
        sources: "thesis ch. 2 staging mechanism: wires released at their thermal-fuse times, \
                  compression springs; MuJoCo rigid-body model (models/mjcf), parry3d clearance, \
                  rapier3d cross-check",
        figures: &[],
    },
    Section {
        key: "study",
        title: "Separation study (Monte Carlo)",
        sources: "spring rate and free-length tolerances, each wire's release time from the \
                  thermal-fuse transient of its sampled diameter and contact resistance, CG \
                  offset; MuJoCo ejection per run",
        figures: &[],
    },
    Section {
        key: "modes",
        title: "Launch vibration",
        sources: "thesis 2.1.2 (eq 2.3, Fig 2-5); Miles' equation on the GEVS qualification PSD; \
                  MuJoCo ring-down of the modal model as a cross-check",
        figures: &[],
    },
];

/// The section of key `key`.
pub fn section(key: &str) -> Option<&'static Section> {
    SECTIONS.iter().find(|s| s.key == key)
}

/// Each analysis' options as the review runs them, in its command's flags: the review runs
/// these requests (through their own `options`), and the "reproduce" lines are written from
/// them ([`Plan::command_line`]), so a line always names what ran.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Plan {
    /// Mission, with its Delta-V Monte Carlo.
    pub mission: MissionRequest,
    /// Escape, staged.
    pub escape: EscapeRequest,
    /// Degraded stage 1, paper Fig 9 case.
    pub degrade: DegradeRequest,
    /// Fuse with the skew Monte Carlo.
    pub fuse: FuseRequest,
    /// Time-domain model to the design's horizon ([`crate::analysis::simulate::horizon_s`]).
    pub simulate: SimulateRequest,
    /// Stage 1, with the cross-check.
    pub eject: EjectRequest,
    /// The separation study.
    pub study: StudyRequest,
    /// Modes, with the MuJoCo ring-down.
    pub modes: ModesRequest,
    /// A screening review ([`ReviewOptions::screen`]): what no flag asks (no fuse traces, the
    /// ejection's contact phase only) is set on the options after the requests'.
    #[serde(skip)]
    screen: bool,
}

impl Plan {
    /// The review's requests.
    pub fn new(o: &ReviewOptions) -> Self {
        Plan {
            mission: MissionRequest {
                seed: o.seed,
                mc_samples: o.mission_samples(),
                ..MissionRequest::default()
            },
            escape: EscapeRequest { staged: true, ..EscapeRequest::default() },
            degrade: DegradeRequest {
                samples: o.degrade_samples(),
                seed: o.seed,
                ..DegradeRequest::default()
            },
            // Screening: no skew Monte Carlo (no check reads it).
            fuse: FuseRequest {
                skew_samples: if o.screen { 0 } else { o.skew_samples() },
                seed: o.seed,
                ..FuseRequest::default()
            },
            simulate: SimulateRequest::default(),
            eject: EjectRequest { no_cross_check: o.screen, ..EjectRequest::default() },
            study: StudyRequest { runs: o.study_runs(), seed: o.seed, ..StudyRequest::default() },
            modes: ModesRequest { ring_down: !o.screen, ..ModesRequest::default() },
            screen: o.screen,
        }
    }

    /// The command line (after `stagesim` and the scenario's arguments) that reproduces
    /// section `key`; `None` for a key not in [`SECTIONS`].
    pub fn command_line(&self, key: &str) -> Option<String> {
        Some(match key {
            "mission" => command_line(&self.mission),
            "escape" => command_line(&self.escape),
            "degrade" => command_line(&self.degrade),
            "fuse" => command_line(&self.fuse),
            "simulate" => command_line(&self.simulate),
            "eject" => command_line(&self.eject),
            "study" => command_line(&self.study),
            "modes" => command_line(&self.modes),
            _ => return None,
        })
    }

    fn fuse_options(&self, d: &Design) -> Result<FuseOptions, DesignError> {
        let mut o = self.fuse.options(d)?;
        // Screening: no traces (no check reads them).
        o.solver.record_traces = !self.screen;
        Ok(o)
    }

    fn eject_options(&self, d: &Design) -> EjectOptions {
        let mut o = self.eject.options(d, false);
        // Screening: MuJoCo through the contact phase only.
        if self.screen {
            o.span = Span::Separation;
        }
        o
    }
}

impl Sections {
    /// Section `key`'s typed result as JSON, or why it has none (`"not run"` when skipped).
    pub fn json(&self, key: &str) -> Result<serde_json::Value, String> {
        fn value<T: Serialize>(o: &Outcome<T>) -> Result<serde_json::Value, String> {
            match o {
                Outcome::Ran(v) => serde_json::to_value(v).map_err(|e| e.to_string()),
                Outcome::Failed { error } => Err(error.clone()),
                Outcome::Skipped => Err("not run".into()),
            }
        }
        match key {
            "mission" => value(&self.mission),
            "escape" => value(&self.escape),
            "degrade" => value(&self.degrade),
            "fuse" => value(&self.fuse),
            "simulate" => value(&self.simulate),
            "eject" => value(&self.eject),
            "study" => value(&self.study),
            "modes" => value(&self.modes),
            _ => Err(format!("no section `{key}`")),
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
    review_sections(d, o, obs, &SECTIONS.map(|s| s.key))
}

/// The review with only the analyses whose keys are in `only` run (the others are
/// [`Outcome::Skipped`], their rows N/A): what a search evaluates when it needs some rows.
pub fn review_sections(d: &Design, o: &ReviewOptions, obs: &dyn Observer, only: &[&str]) -> Review {
    let plan = Plan::new(o);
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
    let mission = section!("mission", plan.mission.run(d));
    let escape = section!("escape", escape::escape(d, &plan.escape.options()));
    let degrade = section!("degrade", plan.degrade.run(d, None));
    let fuse = section!("fuse", plan.fuse_options(d).and_then(|f| fuse::fuse(d, &f)));
    let simulate = section!("simulate", plan.simulate.run(d));
    let eject = section!("eject", eject::eject(d, &plan.eject_options(d)));
    let study = section!("study", plan.study.run(d, &|n: usize| obs.study_progress(n)));
    let modes = section!("modes", plan.modes.run(d, None));
    let sections = Sections { mission, escape, degrade, fuse, simulate, eject, study, modes };
    let checks = checks::checks(d, &sections, o);
    Review { design: d.clone(), options: *o, plan, sections, checks }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn skipped() -> Sections {
        Sections {
            mission: Outcome::Skipped,
            escape: Outcome::Skipped,
            degrade: Outcome::Skipped,
            fuse: Outcome::Skipped,
            simulate: Outcome::Skipped,
            eject: Outcome::Skipped,
            study: Outcome::Skipped,
            modes: Outcome::Skipped,
        }
    }

    #[test]
    fn every_key_of_the_registry_has_a_result_a_command_and_a_folder() {
        let plan = Plan::new(&ReviewOptions::new(true, 1));
        let s = skipped();
        for sec in &SECTIONS {
            assert_eq!(section(sec.key), Some(sec));
            assert_eq!(s.json(sec.key), Err("not run".to_string()), "{}", sec.key);
            let line = plan.command_line(sec.key).unwrap();
            assert_eq!(line.split(' ').next(), Some(sec.key), "{line}");
        }
        assert!(plan.command_line("nope").is_none());
        assert!(s.json("nope").is_err());
    }

    #[test]
    fn every_check_names_a_section_of_the_registry() {
        let d = Design::resolve(&crate::Scenario::default_scenario()).unwrap();
        let rows = checks::checks(&d, &skipped(), &ReviewOptions::new(true, 1));
        assert!(rows.len() > 20, "{}", rows.len());
        for c in &rows {
            assert!(section(c.section).is_some(), "{}: section `{}`", c.id, c.section);
        }
        // Every section but the escape (which informs the mission target) is judged.
        for sec in SECTIONS.iter().filter(|s| s.key != "escape") {
            assert!(rows.iter().any(|c| c.section == sec.key), "{} has no check", sec.key);
        }
    }

    /// The reproduce lines, parsed by the commands' own flags, give back the requests the review
    /// ran: a line names exactly what ran, in full, quick and screening reviews.
    #[cfg(feature = "clap")]
    #[test]
    fn the_reproduce_lines_parse_back_to_the_requests_that_ran() {
        use crate::analysis::request::Request;
        fn parse<R: Request + clap::Args + clap::FromArgMatches>(line: &str) -> R {
            let mut words = line.split_whitespace();
            assert_eq!(words.next(), Some(R::COMMAND), "{line}");
            let m = R::augment_args(clap::Command::new(R::COMMAND))
                .try_get_matches_from(std::iter::once(R::COMMAND).chain(words))
                .unwrap_or_else(|e| panic!("{line}: {e}"));
            R::from_arg_matches(&m).unwrap()
        }
        for o in [
            ReviewOptions::new(false, 1),
            ReviewOptions::new(true, 42),
            ReviewOptions { screen: true, ..ReviewOptions::new(true, 3) },
        ] {
            let p = Plan::new(&o);
            let line = |k| p.command_line(k).unwrap();
            assert_eq!(parse::<MissionRequest>(&line("mission")), p.mission);
            assert_eq!(parse::<EscapeRequest>(&line("escape")), p.escape);
            assert_eq!(parse::<DegradeRequest>(&line("degrade")), p.degrade);
            assert_eq!(parse::<FuseRequest>(&line("fuse")), p.fuse);
            assert_eq!(parse::<SimulateRequest>(&line("simulate")), p.simulate);
            assert_eq!(parse::<EjectRequest>(&line("eject")), p.eject);
            assert_eq!(parse::<StudyRequest>(&line("study")), p.study);
            assert_eq!(parse::<ModesRequest>(&line("modes")), p.modes);
        }
    }
}
