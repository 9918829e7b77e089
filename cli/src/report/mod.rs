//! The design review behind `stagesim report`: which analyses run, the checks that judge their
//! numbers, and the HTML page.
//!
//! Every check names its value, its limit and where the limit comes from, so a reader can argue
//! with the verdict.

mod checks;
mod html;

pub use checks::checks;
pub use html::html;

use crate::table::Table;
use serde::Serialize;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// One analysis of the report: a stagesim subcommand and what it rests on.
#[derive(Debug, Clone)]
pub struct Step {
    /// Section key: the sub-folder of the figures and the key in report.json.
    pub key: &'static str,
    /// Section title.
    pub title: &'static str,
    /// The equations and papers the section rests on.
    pub sources: &'static str,
    /// Arguments after the global flags.
    pub args: Vec<String>,
}

/// One analysis as it ran.
#[derive(Debug)]
pub struct Section {
    /// Section key.
    pub key: &'static str,
    /// Section title.
    pub title: &'static str,
    /// The equations and papers it rests on.
    pub sources: &'static str,
    /// The command line that reproduces it.
    pub command: String,
    /// Wall time, s.
    pub seconds: f64,
    /// Its JSON, or why it did not run.
    pub result: Result<Value, String>,
    /// PNG files it wrote, relative to the report folder.
    pub figures: Vec<PathBuf>,
}

impl Section {
    /// The section as stored in report.json.
    pub fn to_json(&self) -> Value {
        json!({
            "title": self.title,
            "sources": self.sources,
            "command": self.command,
            "seconds": self.seconds,
            "figures": self.figures,
            "result": self.result.as_ref().ok(),
            "error": self.result.as_ref().err(),
        })
    }

    /// The number at a JSON pointer of this section's result.
    pub fn num(&self, pointer: &str) -> Option<f64> {
        self.result.as_ref().ok()?.pointer(pointer)?.as_f64()
    }

    /// The value at a JSON pointer of this section's result.
    pub fn get(&self, pointer: &str) -> Option<&Value> {
        self.result.as_ref().ok()?.pointer(pointer)
    }
}

/// Verdict of one design check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum Verdict {
    /// Meets the limit.
    Pass,
    /// Meets the hard limit but not a recommended one, or needs attention.
    Warn,
    /// Does not meet the limit, or could not be evaluated.
    Fail,
}

impl Verdict {
    /// Upper-case text.
    pub fn text(self) -> &'static str {
        match self {
            Self::Pass => "PASS",
            Self::Warn => "WARN",
            Self::Fail => "FAIL",
        }
    }
}

/// One row of the design-check summary.
#[derive(Debug, Clone, Serialize)]
pub struct Check {
    /// What is checked.
    pub name: String,
    /// The verdict.
    pub verdict: Verdict,
    /// The value found, with its unit.
    pub value: String,
    /// The limit it is judged against, with its unit.
    pub limit: String,
    /// Where the limit (and the method) comes from.
    pub source: String,
}

/// The analyses of the report, in order. `quick` shrinks the Monte Carlo sizes.
pub fn plan(quick: bool, seed: u64) -> Vec<Step> {
    let seed = seed.to_string();
    let n = |full: u64, small: u64| (if quick { small } else { full }).to_string();
    let step = |key, title, sources, args: &[&str]| Step {
        key,
        title,
        sources,
        args: args.iter().map(|s| s.to_string()).collect(),
    };
    vec![
        step(
            "mission",
            "Mission sizing",
            "paper eqs 1-16 (Delta-V, stages required, firing times, success probability); thesis \
             eqs 3.39-3.47 (mass and volume); thesis 3.77-3.89 (stage timing); margins tables 5-11",
            &["mission", "--seed", &seed],
        ),
        step(
            "escape",
            "Escape trajectory",
            "paper section VI, eqs 23-29 and Table 2; thesis 3.3-3.7 (dynamics), A.12-A.15 \
             (reference trajectory), 4.46-4.51 (thrust reduction factor)",
            &["escape", "--staged"],
        ),
        step(
            "degrade",
            "Degraded-stage policy",
            "paper eqs 17-22 (hold-and-eject), thesis eqs 3.63-3.69; paper Fig 9 Monte Carlo \
             (stage 1 drops to 75 % thrust after 100 h)",
            &[
                "degrade",
                "--stage",
                "1",
                "--after-h",
                "100",
                "--thrust-factor",
                "0.75",
                "--samples",
                &n(200_000, 20_000),
                "--seed",
                &seed,
            ],
        ),
        step(
            "fuse",
            "Fuse-wire release transient",
            "thesis 2.1 (fusing metric eqs 2.1-2.2, Figs 2-3/2-4), 2.1.1 (ultracapacitor ESR), \
             2.4.1 (vacuum fusing test, Figs 2-13/2-14)",
            &["fuse", "--skew-samples", &n(2_000, 100), "--seed", &seed],
        ),
        step(
            "simulate",
            "Time-domain model (the FMU's behaviour)",
            "staging::model as exported by the FMU: firing, capacitor charging, fusing (thermal-fuse), \
             release with unburnt fuel, next stage; planar orbit with escape detection (thesis 3.3-3.7)",
            &["simulate", "--step-h", "6"],
        ),
        step(
            "eject",
            "Stage ejection (nominal release)",
            "thesis ch. 2 staging mechanism: wires released at their thermal-fuse times, \
             compression springs; MuJoCo rigid-body model (models/mjcf), parry3d clearance",
            &["eject"],
        ),
        step(
            "study",
            "Separation study (Monte Carlo)",
            "spring rate and free-length tolerances, each wire's release time from the \
             thermal-fuse transient of its sampled diameter and contact resistance, CG offset; \
             MuJoCo ejection per run",
            &["study", "--runs", &n(1000, 16), "--seed", &seed, "--release", "fuse"],
        ),
        step(
            "modes",
            "Launch vibration",
            "thesis 2.1.2 (eq 2.3, Fig 2-5); Miles' equation on the GEVS qualification PSD",
            &["modes"],
        ),
    ]
}

/// PNG files below `dir`, as paths relative to its parent (the report folder), sorted.
pub fn figures_in(dir: &Path) -> Vec<PathBuf> {
    let Some(parent) = dir.parent() else { return vec![] };
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else { continue };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "png")
                && let Ok(rel) = p.strip_prefix(parent)
            {
                found.push(rel.to_path_buf());
            }
        }
    }
    found.sort();
    found
}

/// The summary as a terminal table.
pub fn summary_table(checks: &[Check]) -> Table {
    let mut t = Table::new("Design checks", &["verdict", "check", "value", "limit", "source"]);
    for c in checks {
        t.row([c.verdict.text(), &c.name, &c.value, &c.limit, &c.source]);
    }
    t
}
