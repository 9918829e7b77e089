//! Design synthesis (`stagesim design`): the lightest (or, with `objective = "volume"`, the
//! smallest) design within the scenario's `[design]` bounds that passes every check of the
//! review, or, when none is found, the checks that bind, how close the best design comes and
//! which bound to relax.
//!
//! The checks are the review's own ([`crate::checks`] on [`crate::report`]'s analyses): the
//! search cannot pass a design the report fails. It works in three steps (ARCHITECTURE.md,
//! "Design synthesis", says why this method):
//! 1. **Screening.** A design is scored ([`merit`]) on a screening review
//!    ([`ReviewOptions::screen`]): mission, fuse and modes on every point; the degraded stage,
//!    the time-domain model, the nominal ejection and a 64-run separation study only on points
//!    those pass (the others count those rows as failing far).
//! 2. **Search.** argmin's particle swarm over the free variables ([`space`]: integers,
//!    logarithms of the positive numbers, the material's index), then a coordinate pattern
//!    search ([`search::polish`]) from the swarm's best; another swarm with the next seed while
//!    nothing passes the screening (up to [`SearchOptions::restarts`]), then a pattern search
//!    from the input design.
//! 3. **Verification.** The screened designs that pass, lightest first, get the full review
//!    (the report's sizes, the 1000-run study, the cross-checks) until one passes it.

pub mod merit;
pub mod search;
pub mod space;

use serde::{Deserialize, Serialize};

use crate::checks::Verdict;
use crate::design::Design;
use crate::error::DesignError;
use crate::report::{Observer, Review, ReviewOptions, review, review_sections};
use crate::scenario::{Kind, Objective, Override, Scenario, ScenarioError};
use merit::Merit;
use search::{Archive, Point, Screen};
use space::{Dim, Space, as_f64, current};

/// How hard to search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SearchOptions {
    /// The final review's options (quick or full sizes, and the seed of every Monte Carlo and
    /// of the swarm).
    pub review: ReviewOptions,
    /// Particles of the swarm.
    pub particles: usize,
    /// Iterations of each swarm.
    pub iterations: u64,
    /// Swarms, each with the next seed and polished, until one finds a design that passes the
    /// screening (a swarm can settle short of the feasible region).
    pub restarts: usize,
    /// Designs that pass the screening, lightest first, given the full review before giving up.
    pub verify: usize,
}

impl SearchOptions {
    /// 24 particles, 30 iterations, up to 8 swarms and 4 full reviews.
    pub fn new(review: ReviewOptions) -> Self {
        SearchOptions { review, particles: 24, iterations: 30, restarts: 8, verify: 4 }
    }
}

/// What `stagesim design` asks, in its flags' names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct SynthesisRequest {
    /// Small Monte Carlo sizes in the final review: a quick look (the separation-study rows
    /// cannot PASS on 16 runs, so a quick search ends WARN there at best).
    #[cfg_attr(feature = "clap", arg(long))]
    pub quick: bool,
    /// Seed of every Monte Carlo and of the swarm.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 1))]
    pub seed: u64,
    /// What to minimise (default: the scenario's `design.objective`; this flag sets that key).
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub objective: Option<Objective>,
    /// Particles of the swarm.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SynthesisRequest::default().particles, value_name = "N"))]
    pub particles: usize,
    /// Iterations of the swarm (each screens one design per particle).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SynthesisRequest::default().iterations, value_name = "N"))]
    pub iterations: u64,
    /// Swarms at most, each with the next seed, until one finds a design that passes the
    /// screening.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SynthesisRequest::default().restarts, value_name = "N"))]
    pub restarts: usize,
    /// Designs that pass the screening given the full review, lightest first, before the
    /// search gives up.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SynthesisRequest::default().verify, value_name = "N"))]
    pub verify: usize,
}

impl Default for SynthesisRequest {
    fn default() -> Self {
        let o = SearchOptions::new(ReviewOptions::new(false, 1));
        Self {
            quick: false,
            seed: 1,
            objective: None,
            particles: o.particles,
            iterations: o.iterations,
            restarts: o.restarts,
            verify: o.verify,
        }
    }
}

impl SynthesisRequest {
    /// The `design.objective` override `objective` stands for, if given.
    pub fn objective_override(&self) -> Option<Override> {
        self.objective.map(|o| Override {
            section: "design".into(),
            key: "objective".into(),
            value: toml::Value::String(o.id().into()),
        })
    }

    /// The search options.
    pub fn options(&self) -> SearchOptions {
        SearchOptions {
            review: ReviewOptions::new(self.quick, self.seed),
            particles: self.particles,
            iterations: self.iterations,
            restarts: self.restarts,
            verify: self.verify,
        }
    }

    /// [`synthesize`] from `d`'s scenario with the objective set; `progress` gets a line of
    /// text per stage of the search.
    ///
    /// # Errors
    /// As [`synthesize`].
    pub fn run(
        &self,
        d: &Design,
        progress: &(dyn Fn(&str) + Sync),
    ) -> Result<Synthesis, SynthesisError> {
        let scenario = match self.objective_override() {
            Some(ov) => Scenario::parse(&d.scenario().to_toml(), &[ov])?,
            None => d.scenario().clone(),
        };
        synthesize(&scenario, &self.options(), progress)
    }
}

/// One scenario key the design changes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Change {
    /// `section.key`.
    pub key: String,
    /// The input's value.
    pub from: toml::Value,
    /// The design's value.
    pub to: toml::Value,
}

/// A row that FAILs on the best design found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Binding {
    /// Check id.
    pub id: String,
    /// Its value, as the row shows it.
    pub value_text: String,
    /// Its limit.
    pub limit_text: String,
}

/// A bound the best design sits on, and what one step past it would give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Relax {
    /// The `[design]` key, e.g. `design.wire_diameter_mm`.
    pub bound: String,
    /// Which end: `min` or `max`.
    pub end: &'static str,
    /// The bound now.
    pub now: toml::Value,
    /// The step past it that was screened.
    pub to: toml::Value,
    /// Screening violation of the best design, and with the step.
    pub violation: [f64; 2],
    /// Screening FAIL rows of the best design, and with the step.
    pub fails: [usize; 2],
}

/// The outcome of a synthesis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Synthesis {
    /// Whether no FAIL row is left on the design's full review (`stagesim report --fail-on
    /// fail` exits 0 on it).
    pub passes: bool,
    /// What was minimised.
    pub objective: Objective,
    /// The objective of the input design and of the result, in the objective row's unit.
    pub objective_values: [Option<f64>; 2],
    /// The objective row's unit (kg or U).
    pub objective_unit: &'static str,
    /// The `[design]` variables that were free.
    pub free: Vec<String>,
    /// The keys that differ from the input.
    pub changes: Vec<Change>,
    /// The changes as a partial scenario over the input.
    pub partial_toml: String,
    /// FAIL rows of the result's full review.
    pub binding: Vec<Binding>,
    /// When it does not pass: the bounds the best design sits on whose relaxation lowers the
    /// screening violation, the most helpful first.
    pub relax: Vec<Relax>,
    /// Screening reviews run.
    pub evaluations: usize,
    /// Full reviews run.
    pub full_reviews: usize,
    /// The full review of the result.
    pub review: Review,
}

/// Why a synthesis could not start.
#[derive(Debug, thiserror::Error)]
pub enum SynthesisError {
    /// The input does not resolve to a design.
    #[error("the input design: {0}")]
    Design(#[from] DesignError),
    /// A decoded design no longer parses (a bug of the space).
    #[error("a design of the search: {0}")]
    Scenario(#[from] ScenarioError),
    /// The swarm stopped with an error.
    #[error("the particle swarm: {0}")]
    Swarm(String),
    /// Options out of range.
    #[error("{0}")]
    Options(String),
}

struct Quiet;
impl Observer for Quiet {}

/// The analyses every screened point gets.
const CHEAP: [&str; 3] = ["mission", "fuse", "modes"];
/// The analyses only points that pass the cheap ones get, and how many rows they judge.
const COSTLY: [&str; 4] = ["degrade", "simulate", "eject", "study"];
const COSTLY_ROWS: usize = 7;
/// Rows of the study, the last of the costly analyses.
const STUDY_ROWS: usize = 3;

/// The screening review of a decoded design.
struct Screener<'a> {
    input: &'a str,
    space: &'a Space,
    options: ReviewOptions,
    objective: Objective,
}

impl Screener<'_> {
    /// The screening merit of the input with `overrides`; a design no lighter than `incumbent`
    /// skips the costly analyses (`f64::INFINITY`: none skips).
    fn merit_of(&self, overrides: &[Override], incumbent: f64) -> Merit {
        let Ok(s) = Scenario::parse(self.input, overrides) else { return Merit::unresolved() };
        let Ok(d) = Design::resolve(&s) else { return Merit::unresolved() };
        if d.stack_design().is_err() {
            // No MJCF stack: the ejection, the study and the modes cannot run on it.
            return Merit::unresolved();
        }
        let cheap =
            Merit::screened(&review_sections(&d, &self.options, &Quiet, &CHEAP), self.objective);
        if cheap.fails > 0 {
            return Merit {
                violation: cheap.violation + COSTLY_ROWS as f64 * merit::unscreened_row(),
                fails: cheap.fails + COSTLY_ROWS,
                ..cheap
            };
        }
        if cheap.objective >= incumbent {
            return Merit { complete: false, ..cheap };
        }
        // The nominal ejection, the degraded stage and the time-domain model first: the study
        // (most of the cost) only when they pass.
        let first = Merit::screened(
            &review_sections(&d, &self.options, &Quiet, &COSTLY[..3]),
            self.objective,
        );
        if first.fails > 0 {
            return Merit {
                objective: cheap.objective,
                violation: first.violation + STUDY_ROWS as f64 * merit::unscreened_row(),
                fails: first.fails + STUDY_ROWS,
                complete: true,
            };
        }
        let costly = Merit::screened(
            &review_sections(&d, &self.options, &Quiet, &COSTLY[3..]),
            self.objective,
        );
        Merit { objective: cheap.objective, ..costly }
    }
}

impl Screen for Screener<'_> {
    fn merit(&self, x: &[f64], incumbent: f64) -> Merit {
        self.merit_of(&self.space.decode(x), incumbent)
    }
}

fn row_value(r: &Review, id: &str) -> Option<f64> {
    r.checks.iter().find(|c| c.id == id).and_then(|c| c.value)
}

fn fails(r: &Review) -> usize {
    r.checks.iter().filter(|c| c.verdict == Verdict::Fail).count()
}

/// Searches the design (module docs); `progress(text)` as it goes.
///
/// # Errors
/// [`SynthesisError::Design`] when the input does not resolve; [`SynthesisError::Options`] for
/// no particles or iterations.
pub fn synthesize(
    scenario: &Scenario,
    o: &SearchOptions,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<Synthesis, SynthesisError> {
    if o.particles < 2 || o.iterations == 0 || o.restarts == 0 || o.verify == 0 {
        return Err(SynthesisError::Options(format!(
            "particles = {}, iterations = {}, restarts = {}, verify = {}: need at least 2 \
             particles, 1 iteration, 1 swarm and 1 full review",
            o.particles, o.iterations, o.restarts, o.verify
        )));
    }
    let input = scenario.to_toml();
    Design::resolve(scenario)?;
    let objective = scenario.design.objective;
    let space = Space::of(scenario);
    let screen_options = ReviewOptions { screen: true, ..o.review };
    let screener = Screener { input: &input, space: &space, options: screen_options, objective };
    let input_screen = screener.merit_of(&[], f64::INFINITY);
    let reference = if input_screen.objective.is_finite() && input_screen.objective > 0.0 {
        input_screen.objective
    } else {
        1.0
    };
    let unit = if objective == Objective::Mass { "kg" } else { "U" };
    // Say the best so far when it changes.
    let last = std::sync::Mutex::new(f64::NAN);
    let say = |n: usize, p: &Point| {
        let score = p.merit.score(reference);
        let mut l = last.lock().unwrap_or_else(|e| e.into_inner());
        if *l == score {
            return;
        }
        *l = score;
        progress(&format!(
            "{n} designs screened; best so far: {} {unit}, {} FAIL rows (violation {:.3})",
            sig3(p.merit.objective),
            p.merit.fails,
            p.merit.violation
        ));
    };
    let archive = Archive::new(&screener, reference, &say);
    let start = space.encode(scenario);
    if !space.free.is_empty() {
        for restart in 0..o.restarts {
            progress(&format!(
                "particle swarm {} of at most {}: {} particles x {} iterations over {} free \
                 variables",
                restart + 1,
                o.restarts,
                o.particles,
                o.iterations,
                space.free.len()
            ));
            let before = archive.evaluations();
            search::swarm(
                &space,
                &archive,
                o.particles,
                o.iterations,
                o.review.seed + restart as u64,
            )
            .map_err(|e| SynthesisError::Swarm(e.to_string()))?;
            // This swarm's best, polished.
            let points = archive.points();
            if let Some(b) = search::best_of(&points[before..], reference) {
                progress("pattern search from that swarm's best");
                let b = b.x.clone();
                search::polish(&space, &archive, &b, 16, 0.01);
            }
            if archive.has_pass() {
                break;
            }
        }
        if !archive.has_pass() {
            progress("pattern search from the input");
            search::polish(&space, &archive, &start, 16, 0.01);
        }
    }
    let points = archive.points();

    // Verification: screened passes, lightest first, distinct designs.
    let mut feasible: Vec<&Point> =
        points.iter().filter(|p| p.merit.fails == 0 && p.merit.complete).collect();
    feasible.sort_by(|a, b| a.merit.objective.total_cmp(&b.merit.objective));
    let mut seen = std::collections::HashSet::new();
    let mut full_reviews = 0;
    let mut chosen: Option<(Vec<Override>, Review)> = None;
    let mut closest: Option<(f64, Vec<Override>, Review)> = None;
    let table: toml::Table = toml::from_str(&input).unwrap_or_default();
    for p in feasible {
        if full_reviews >= o.verify {
            break;
        }
        let ov = tidy(&screener, &table, space.decode(&p.x), p.merit);
        if !seen.insert(ov.iter().map(ToString::to_string).collect::<Vec<_>>().join(" ")) {
            continue;
        }
        progress(&format!(
            "full review of a screened pass ({} {unit}), {} of at most {}",
            sig3(p.merit.objective),
            full_reviews + 1,
            o.verify
        ));
        let r = review(&Design::resolve(&Scenario::parse(&input, &ov)?)?, &o.review, &Quiet);
        full_reviews += 1;
        if fails(&r) == 0 {
            chosen = Some((ov, r));
            break;
        }
        let v = Merit::of(&r, objective).violation;
        if closest.as_ref().is_none_or(|(cv, _, _)| v < *cv) {
            closest = Some((v, ov, r));
        }
    }
    let (overrides, final_review) = match (chosen, closest) {
        (Some(c), _) => c,
        (None, Some((_, ov, r))) => (ov, r),
        (None, None) => {
            // Nothing screened passes: the best-scoring point (the input when nothing is free).
            let ov =
                search::best_of(&points, reference).map_or_else(Vec::new, |p| space.decode(&p.x));
            let d = Design::resolve(&Scenario::parse(&input, &ov)?)?;
            full_reviews += 1;
            (ov, review(&d, &o.review, &Quiet))
        }
    };
    let passes = fails(&final_review) == 0;
    let relax = if passes { Vec::new() } else { relaxations(&screener, &space, &overrides) };
    let changes: Vec<Change> = overrides
        .iter()
        .filter_map(|ov| {
            let key = format!("{}.{}", ov.section, ov.key);
            let from = current(&table, &key)?.clone();
            let same = match (as_f64(&from), as_f64(&ov.value)) {
                (Some(a), Some(b)) => (a - b).abs() <= 1e-12 * a.abs().max(b.abs()),
                _ => from == ov.value,
            };
            (!same).then(|| Change { key, from, to: ov.value.clone() })
        })
        .collect();
    let changed: Vec<Override> = overrides
        .into_iter()
        .filter(|ov| changes.iter().any(|c| c.key == format!("{}.{}", ov.section, ov.key)))
        .collect();
    Ok(Synthesis {
        passes,
        objective,
        objective_values: [
            input_screen.objective.is_finite().then_some(input_screen.objective),
            row_value(&final_review, objective.row()),
        ],
        objective_unit: unit,
        free: space.free.iter().map(|f| format!("design.{}", f.var.name)).collect(),
        changes,
        partial_toml: partial(&changed),
        binding: final_review
            .checks
            .iter()
            .filter(|c| c.verdict == Verdict::Fail)
            .map(|c| Binding {
                id: c.id.clone(),
                value_text: c.value_text.clone(),
                limit_text: c.limit_text.clone(),
            })
            .collect(),
        relax,
        evaluations: archive.evaluations(),
        full_reviews,
        review: final_review,
    })
}

/// `design` with every change that does not pay taken back: one key at a time, the input's
/// value is restored when the design still passes the screening at no more objective. A swarm
/// moves every coordinate; what reaches the user is only what the design needs.
fn tidy(
    screener: &Screener<'_>,
    input: &toml::Table,
    mut design: Vec<Override>,
    merit: Merit,
) -> Vec<Override> {
    for i in 0..design.len() {
        let key = format!("{}.{}", design[i].section, design[i].key);
        let Some(was) = current(input, &key) else { continue };
        if *was == design[i].value {
            continue;
        }
        let mut trial = design.clone();
        trial[i].value = was.clone();
        let m = screener.merit_of(&trial, f64::INFINITY);
        if m.fails == 0 && m.complete && m.objective <= merit.objective * (1.0 + 1e-9) {
            design = trial;
        }
    }
    design
}

/// The bounds `design` (the decoded best) sits on, each screened one step past: a whole number
/// by one (within the key's own range), a positive number by a factor 1.5.
fn relaxations(screener: &Screener<'_>, space: &Space, design: &[Override]) -> Vec<Relax> {
    let now = screener.merit_of(design, f64::INFINITY);
    let mut out: Vec<Relax> = space
        .free
        .iter()
        .zip(design)
        .filter_map(|(f, ov)| {
            let (end, bound, past) = match (&f.dim, f.var.kind) {
                (Dim::Integer { lo, hi }, Kind::Integer { lo: klo, hi: khi }) => {
                    let v = ov.value.as_integer()?;
                    if v == i64::from(*hi) && *hi < khi {
                        ("max", toml::Value::Integer(v), toml::Value::Integer(v + 1))
                    } else if v == i64::from(*lo) && *lo > klo {
                        ("min", toml::Value::Integer(v), toml::Value::Integer(v - 1))
                    } else {
                        return None;
                    }
                }
                (Dim::Log { lo, hi }, _) => {
                    let v = as_f64(&ov.value)?;
                    if v >= *hi {
                        (
                            "max",
                            toml::Value::Float(*hi),
                            toml::Value::Float(space::round3(hi * 1.5)),
                        )
                    } else if v <= *lo {
                        (
                            "min",
                            toml::Value::Float(*lo),
                            toml::Value::Float(space::round3(lo / 1.5)),
                        )
                    } else {
                        return None;
                    }
                }
                _ => return None,
            };
            let mut moved = design.to_vec();
            let i = moved.iter().position(|m| m.section == ov.section && m.key == ov.key)?;
            moved[i].value = past.clone();
            let m = screener.merit_of(&moved, f64::INFINITY);
            (m.violation < now.violation - 1e-9).then(|| Relax {
                bound: format!("design.{}", f.var.name),
                end,
                now: bound,
                to: past,
                violation: [now.violation, m.violation],
                fails: [now.fails, m.fails],
            })
        })
        .collect();
    out.sort_by(|a, b| a.violation[1].total_cmp(&b.violation[1]));
    out
}

fn sig3(v: f64) -> String {
    if v.is_finite() { format!("{}", space::round3(v)) } else { "-".into() }
}

/// The overrides as TOML tables.
fn partial(overrides: &[Override]) -> String {
    let mut t = toml::Table::new();
    for o in overrides {
        o.apply(&mut t);
    }
    toml::to_string(&t).unwrap_or_default()
}
