//! Design synthesis, first version: greedy repair from the scenario with the review's own fix
//! search ([`crate::fix`]). Each round reviews the design, finds every FAIL and WARN row's
//! lightest single fix, and takes the one that leaves the fewest FAIL rows (then the fewest WARN
//! rows), provided it leaves fewer than now; it stops when no FAIL is left, when no single change
//! improves the count, or after a number of changes. The result is the changes (a partial
//! scenario: only what differs from the input), the review of the final design, and, when FAIL
//! rows are left, those binding rows with their values, limits and the closest candidate each.
//!
//! It is a local search: a design that needs several changes at once before any row improves is
//! out of its reach (the bounds of each key are the steps of [`crate::fix`]'s table).

use serde::Serialize;

use crate::checks::{Check, Verdict};
use crate::design::Design;
use crate::error::DesignError;
use crate::fix::{Fix, fixes};
use crate::report::{Observer, Review, ReviewOptions, review};
use crate::scenario::{Override, Scenario, ScenarioError};

/// One accepted change.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Change {
    /// The change, `section.key=value`.
    pub set: String,
    /// The row it was found for.
    pub for_row: String,
    /// FAIL and WARN rows after it.
    pub fails: usize,
    /// WARN rows after it.
    pub warns: usize,
}

/// A row still FAIL at the end.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Binding {
    /// Check id.
    pub id: String,
    /// Value found, as the row shows it.
    pub value_text: String,
    /// Its limit.
    pub limit_text: String,
    /// Why no single change fixes it, or what the change that would breaks.
    pub fix: Option<Fix>,
}

/// The outcome of a synthesis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Synthesis {
    /// Whether no FAIL row is left (`stagesim report --fail-on fail` exits 0 on the design).
    pub passes: bool,
    /// The accepted changes, in order.
    pub changes: Vec<Change>,
    /// The changes as a partial scenario over the input (only what differs).
    pub partial_toml: String,
    /// FAIL rows left, with the closest each could get.
    pub binding: Vec<Binding>,
    /// The review of the final design (its rows carry their fixes when some are open).
    pub review: Review,
}

/// Why a synthesis could not start.
#[derive(Debug, thiserror::Error)]
pub enum SynthesisError {
    /// The input does not resolve to a design.
    #[error("the input design: {0}")]
    Design(#[from] DesignError),
    /// A change no longer parses (a bug of the fix table).
    #[error("a change: {0}")]
    Scenario(#[from] ScenarioError),
}

struct Quiet;
impl Observer for Quiet {}

fn count(checks: &[Check], v: Verdict) -> usize {
    checks.iter().filter(|c| c.verdict == v).count()
}

/// FAIL and WARN rows after a fix of the rows in `base`.
fn after(base: &Review, row: &str, moves: &[String]) -> (usize, usize) {
    let mut fails = 0;
    let mut warns = 0;
    for c in &base.checks {
        let moved = moves.iter().find_map(|m| {
            let (id, v) = m.split_once(" -> ")?;
            (id == c.id).then_some(v)
        });
        let v = if c.id == row { "PASS" } else { moved.unwrap_or(c.verdict.text()) };
        fails += usize::from(v == "FAIL");
        warns += usize::from(v == "WARN");
    }
    (fails, warns)
}

/// Repair `scenario` (module docs) with at most `max_changes` changes; `progress(text)` at the
/// start of each round and for each accepted change.
pub fn synthesize(
    scenario: &Scenario,
    o: &ReviewOptions,
    max_changes: usize,
    progress: &dyn Fn(&str),
) -> Result<Synthesis, SynthesisError> {
    let input = scenario.to_toml();
    let mut overrides: Vec<Override> = Vec::new();
    let mut changes = Vec::new();
    let mut s = scenario.clone();
    let mut current = review(&Design::resolve(&s)?, o, &Quiet);
    let found = loop {
        let now = (count(&current.checks, Verdict::Fail), count(&current.checks, Verdict::Warn));
        progress(&format!(
            "round {}: {} FAIL, {} WARN; searching each open row's fix",
            changes.len() + 1,
            now.0,
            now.1
        ));
        let found = fixes(&s, &current, o, &|_, _| {});
        if now.0 == 0 || changes.len() >= max_changes {
            break found;
        }
        let best = found
            .iter()
            .filter_map(|(row, f)| match f {
                Fix::Change { set, moves, .. } => Some((after(&current, row, moves), row, set)),
                Fix::None { .. } => None,
            })
            .min_by_key(|(score, _, _)| *score);
        let Some((score, row, set)) = best.filter(|(score, _, _)| *score < now) else {
            break found;
        };
        let (score, row, set) = (score, row.clone(), set.clone());
        for (k, v) in &set {
            let (section, key) = k.split_once('.').unwrap_or((k.as_str(), ""));
            overrides.push(Override { section: section.into(), key: key.into(), value: v.clone() });
        }
        s = Scenario::parse(&input, &overrides)?;
        current = review(&Design::resolve(&s)?, o, &Quiet);
        let set_text = set.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(" ");
        progress(&format!("accepted {set_text} (for {row}): {} FAIL, {} WARN", score.0, score.1));
        changes.push(Change { set: set_text, for_row: row, fails: score.0, warns: score.1 });
    };
    for (id, f) in &found {
        if let Some(c) = current.checks.iter_mut().find(|c| &c.id == id) {
            c.fix = Some(f.clone());
        }
    }
    let binding = current
        .checks
        .iter()
        .filter(|c| c.verdict == Verdict::Fail)
        .map(|c| Binding {
            id: c.id.clone(),
            value_text: c.value_text.clone(),
            limit_text: c.limit_text.clone(),
            fix: c.fix.clone(),
        })
        .collect::<Vec<_>>();
    Ok(Synthesis {
        passes: binding.is_empty(),
        changes,
        partial_toml: partial(&overrides),
        binding,
        review: current,
    })
}

/// The overrides as TOML tables (the last value of a key wins, as with `--set`).
fn partial(overrides: &[Override]) -> String {
    let mut t = toml::Table::new();
    for o in overrides {
        o.apply(&mut t);
    }
    toml::to_string(&t).unwrap_or_default()
}
