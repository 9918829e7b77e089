//! What would fix it: for every FAIL or WARN row of a review, the lightest single scenario change
//! that turns the row to PASS, found by running the models, not by a rule of thumb.
//!
//! Each check has the scenario keys a designer would turn for it ([`knobs`], a table of this
//! module: what moves the row, and in which direction, from the physics of its analysis), each
//! with its steps from the smallest change up. Every step is a partial review (only the analyses
//! the row reads, and the mission's for the mass) of the scenario with that one `--set`. Of the
//! keys whose smallest passing step exists, the one giving the lightest propulsion system wins;
//! a full review with it gives the row's predicted value and the other rows whose verdict it
//! moves. With the same seed, `stagesim report --set KEY=VALUE` reproduces that value.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::checks::{Check, Verdict};
use crate::design::Design;
use crate::report::{Observer, Review, ReviewOptions, review, review_sections};
use crate::scenario::{Override, Scenario};

/// The fix of one row.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Fix {
    /// One change that turns the row to PASS.
    Change {
        /// The scenario key and its new value, as `--set section.key=value` takes them.
        set: BTreeMap<String, toml::Value>,
        /// The row's value after the change (in the row's unit; `None` for a pass/fail property).
        predicted_value: Option<f64>,
        /// Other rows whose verdict the change moves, as `id -> VERDICT`.
        moves: Vec<String>,
        /// The fix as a reader sees it.
        text: String,
    },
    /// No single change among the candidates turns the row to PASS.
    None {
        /// Why, with the closest candidate.
        none: String,
    },
}

/// One step of a key from its current value.
#[derive(Debug, Clone, Copy)]
enum Step {
    /// Add to an integer.
    Add(i64),
    /// Multiply a number (rounded to 3 significant digits).
    Scale(f64),
    /// Set a number.
    Set(f64),
}

/// A scenario key and its steps, smallest change first.
struct Knob {
    key: &'static str,
    steps: &'static [Step],
}

const MORE_STAGES: Knob =
    Knob { key: "stages.count", steps: &[Step::Add(1), Step::Add(2), Step::Add(3), Step::Add(4)] };
const FEWER_STAGES: Knob = Knob { key: "stages.count", steps: &[Step::Add(-1), Step::Add(-2)] };
const MORE_MECHANISMS: Knob = Knob {
    key: "staging.mechanisms_per_stage",
    steps: &[Step::Add(1), Step::Add(2), Step::Add(4), Step::Add(6)],
};
const THICKER_WIRE: Knob = Knob {
    key: "staging.wire_diameter_mm",
    steps: &[Step::Scale(1.1), Step::Scale(1.2), Step::Scale(1.35), Step::Scale(1.5)],
};
const SHORTER_WIRE: Knob = Knob {
    key: "staging.wire_length_mm",
    steps: &[Step::Scale(0.8), Step::Scale(0.65), Step::Scale(0.5)],
};
const LESS_PRELOAD: Knob = Knob {
    key: "springs.preload_compression_mm",
    steps: &[Step::Scale(0.8), Step::Scale(0.6), Step::Scale(0.4)],
};
const MORE_CAPACITANCE: Knob = Knob {
    key: "staging.capacitance_f",
    steps: &[Step::Scale(1.25), Step::Scale(1.5), Step::Scale(2.0), Step::Scale(3.0)],
};
const MORE_ESR: Knob = Knob {
    key: "staging.esr_ohm",
    steps: &[Step::Scale(1.25), Step::Scale(1.5), Step::Scale(2.0)],
};
const SERIES_RESISTANCE: Knob = Knob {
    key: "staging.harness_resistance_ohm",
    steps: &[Step::Set(0.05), Step::Set(0.1), Step::Set(0.2)],
};
const LOWER_CHARGE: Knob =
    Knob { key: "staging.charge_voltage_v", steps: &[Step::Scale(0.95), Step::Scale(0.9)] };
const HIGHER_CHARGE: Knob =
    Knob { key: "staging.charge_voltage_v", steps: &[Step::Scale(1.05), Step::Scale(1.1)] };
const MORE_CHARGE_POWER: Knob = Knob {
    key: "staging.charge_power_w",
    steps: &[Step::Scale(1.5), Step::Scale(2.0), Step::Scale(4.0)],
};
const STIFFER_SPRINGS: Knob =
    Knob { key: "springs.stiffness_n_per_m", steps: &[Step::Scale(1.5), Step::Scale(2.0)] };
const SOFTER_SPRINGS: Knob = Knob {
    key: "springs.stiffness_n_per_m",
    steps: &[Step::Scale(0.5), Step::Scale(0.25), Step::Scale(0.125)],
};
const TIGHTER_CG: Knob =
    Knob { key: "tolerances.cg_offset_sigma_mm", steps: &[Step::Scale(0.5), Step::Scale(0.2)] };
const MATCHED_SPRINGS: Knob =
    Knob { key: "tolerances.spring_rate_sigma_pct", steps: &[Step::Scale(0.5), Step::Scale(0.2)] };

/// The analyses a check reads and the keys that move it (module docs).
fn knobs(id: &str) -> Option<(&'static [&'static str], &'static [Knob])> {
    Some(match id {
        "success-probability" | "margins-stages" | "delta-v-capability" => {
            (&["mission"], &[MORE_STAGES])
        }
        "stack-mass" | "stack-volume" => (&["mission"], &[FEWER_STAGES]),
        "degraded-stage" => (&["degrade"], &[MORE_STAGES]),
        "wire-load" => (&["fuse"], &[MORE_MECHANISMS, THICKER_WIRE, LESS_PRELOAD]),
        "capacitor-current" => (&["fuse"], &[MORE_CAPACITANCE, SERIES_RESISTANCE, MORE_ESR]),
        "capacitor-voltage" => (&["fuse"], &[LOWER_CHARGE]),
        "capacitor-recharge" => (&["fuse"], &[MORE_CHARGE_POWER]),
        "fuse-release" | "fuse-energy" => (&["fuse"], &[MORE_CAPACITANCE, HIGHER_CHARGE]),
        "separation-velocity" => (&["eject"], &[STIFFER_SPRINGS]),
        // A softer push tips the stage less (the impulse mismatch scales with the force);
        // matched springs and a balanced stage remove the mismatch itself.
        "tip-off-p99" => (
            &["study"],
            &[SOFTER_SPRINGS, LESS_PRELOAD, MATCHED_SPRINGS, TIGHTER_CG, MORE_MECHANISMS],
        ),
        "clearance-p01" | "recontact" => {
            (&["study"], &[MORE_MECHANISMS, STIFFER_SPRINGS, LESS_PRELOAD, MATCHED_SPRINGS])
        }
        "first-mode-fixed" | "first-mode-free" | "first-mode-bus" | "random-vibration" => {
            (&["modes"], &[MORE_MECHANISMS, SHORTER_WIRE, THICKER_WIRE])
        }
        _ => return None,
    })
}

/// The value `step` gives a key now at `current` (`None` when the step does not apply to it).
fn stepped(current: &toml::Value, step: Step) -> Option<toml::Value> {
    match (current, step) {
        (toml::Value::Integer(i), Step::Add(n)) => {
            (i + n >= 1).then(|| toml::Value::Integer(i + n))
        }
        (toml::Value::Float(x), Step::Scale(f)) => {
            let v = x * f;
            let digits = 2 - v.abs().log10().floor() as i32;
            let p = 10f64.powi(digits);
            Some(toml::Value::Float((v * p).round() / p))
        }
        (toml::Value::Float(x), Step::Set(v)) => (*x != v).then_some(toml::Value::Float(v)),
        _ => None,
    }
}

struct Quiet;
impl Observer for Quiet {}

/// The current value of `section.key` in `scenario`.
fn current(scenario: &Scenario, key: &str) -> Option<toml::Value> {
    let table: toml::Table = toml::from_str(&scenario.to_toml()).ok()?;
    let (section, k) = key.split_once('.')?;
    table.get(section)?.get(k).cloned()
}

/// The reviews of candidates already run, by change and analyses (rows of one analysis share
/// their candidates, and a row's fix is often another's).
struct Candidates<'a> {
    base: String,
    options: &'a ReviewOptions,
    done: std::cell::RefCell<std::collections::HashMap<String, Option<std::rc::Rc<Review>>>>,
}

impl Candidates<'_> {
    /// The review of `sections` (all when `None`) with `ov` set (`None`: not a valid design).
    fn review(&self, ov: &Override, sections: Option<&[&str]>) -> Option<std::rc::Rc<Review>> {
        let key = format!("{ov} {sections:?}");
        if let Some(r) = self.done.borrow().get(&key) {
            return r.clone();
        }
        let r = Scenario::parse(&self.base, std::slice::from_ref(ov))
            .ok()
            .and_then(|s| Design::resolve(&s).ok())
            .map(|d| {
                std::rc::Rc::new(match sections {
                    Some(only) => review_sections(&d, self.options, &Quiet, only),
                    None => review(&d, self.options, &Quiet),
                })
            });
        self.done.borrow_mut().insert(key, r.clone());
        r
    }
}

fn row<'a>(r: &'a Review, id: &str) -> Option<&'a Check> {
    r.checks.iter().find(|c| c.id == id)
}

/// Propulsion-system mass of a review's design, kg (its `stack-mass` row).
fn mass(r: &Review) -> f64 {
    row(r, "stack-mass").and_then(|c| c.value).unwrap_or(f64::INFINITY)
}

/// The fix of every FAIL and WARN row of `base` (the review of `scenario` with options `o`), in
/// row order; `progress(done, total)` after each.
pub fn fixes(
    scenario: &Scenario,
    base: &Review,
    o: &ReviewOptions,
    progress: &dyn Fn(usize, usize),
) -> Vec<(String, Fix)> {
    let cands = Candidates { base: scenario.to_toml(), options: o, done: Default::default() };
    let rows: Vec<&Check> =
        base.checks.iter().filter(|c| matches!(c.verdict, Verdict::Fail | Verdict::Warn)).collect();
    let mut out = Vec::with_capacity(rows.len());
    for (i, c) in rows.iter().enumerate() {
        out.push((c.id.clone(), fix_row(&cands, scenario, base, c)));
        progress(i + 1, rows.len());
    }
    out
}

fn fix_row(cands: &Candidates<'_>, scenario: &Scenario, base: &Review, c: &Check) -> Fix {
    let Some((sections, knobs)) = knobs(&c.id) else {
        return Fix::None { none: "no scenario key is known to move this check".into() };
    };
    let mut with_mission: Vec<&str> = sections.to_vec();
    if !with_mission.contains(&"mission") {
        with_mission.push("mission");
    }
    let mut best: Option<(f64, Override)> = None;
    let mut closest: Option<(f64, String)> = None;
    let mut tried = Vec::new();
    for k in knobs {
        let Some(now) = current(scenario, k.key) else { continue };
        tried.push(k.key);
        for &step in k.steps {
            let Some(v) = stepped(&now, step) else { continue };
            let Ok(ov) = format!("{}={v}", k.key).parse::<Override>() else { continue };
            let Some(r) = cands.review(&ov, Some(&with_mission)) else { continue };
            let Some(row) = row(&r, &c.id) else { continue };
            if row.verdict == Verdict::Pass {
                let m = mass(&r);
                if best.as_ref().is_none_or(|(bm, _)| m < *bm) {
                    best = Some((m, ov));
                }
                break;
            }
            if let (Some(v), Some(l)) = (row.value, row.limit) {
                let gap = (v - l).abs() / l.abs().max(f64::MIN_POSITIVE);
                if closest.as_ref().is_none_or(|(g, _)| gap < *g) {
                    closest =
                        Some((gap, format!("{ov}: {} vs {}", row.value_text, row.limit_text)));
                }
            }
        }
    }
    let Some((_, ov)) = best else {
        let near = closest.map_or(String::new(), |(_, t)| format!("; the closest, {t}"));
        return Fix::None {
            none: format!("no single step of {} turns it PASS{near}", tried.join(", ")),
        };
    };
    // The whole review with the change: the row's value and what else moves.
    let Some(after) = cands.review(&ov, None) else {
        return Fix::None { none: format!("{ov} no longer resolves") };
    };
    let Some(r) = row(&after, &c.id) else {
        return Fix::None { none: format!("{ov}: the row is gone") };
    };
    let moves: Vec<String> = after
        .checks
        .iter()
        .filter(|a| a.id != c.id)
        .filter_map(|a| {
            let was = row(base, &a.id).map(|b| b.verdict);
            (was != Some(a.verdict)).then(|| format!("{} -> {}", a.id, a.verdict.text()))
        })
        .collect();
    let moved = if moves.is_empty() { "moves no other row".into() } else { moves.join(", ") };
    let text = format!(
        "--set {ov}: {} ({}); {}",
        r.value_text,
        r.verdict.text(),
        if moves.is_empty() { moved } else { format!("moves: {moved}") }
    );
    Fix::Change {
        set: BTreeMap::from([(format!("{}.{}", ov.section, ov.key), ov.value.clone())]),
        predicted_value: r.value,
        moves,
        text,
    }
}

/// `review` with every FAIL and WARN row carrying its fix.
pub fn with_fixes(
    scenario: &Scenario,
    mut review: Review,
    o: &ReviewOptions,
    progress: &dyn Fn(usize, usize),
) -> Review {
    for (id, f) in fixes(scenario, &review, o, progress) {
        if let Some(c) = review.checks.iter_mut().find(|c| c.id == id) {
            c.fix = Some(f);
        }
    }
    review
}
