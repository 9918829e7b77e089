//! Trade studies: the same analyses at many design points, one row of figures of merit each.
//!
//! A sweep spec (TOML for `stagesim sweep`, a dict in Python) names the analyses to run
//! (`analyses = ["mission"]`), their options (`[options.mission] mc_samples = 20000`), the
//! points (a grid, `[vary] "stages.count" = [4, 6, 8]`, a Latin-hypercube sample,
//! `[sample] points = 100` with `[sample.ranges] "thruster.throttle" = [0.3, 1.0]`, or the
//! product of both) and the figures of merit to collect (`collect = ["mission.sizing.system_mass_kg"]`,
//! dotted paths into the analyses' results; [`default_collect`] otherwise).
//!
//! Every point is the base scenario with its values as `--set` overrides, resolved again, and
//! its analyses run with the spec's options, seeds included: the same Monte Carlo streams at
//! every point (common random numbers, so a trade curve is not noise) and the same row wherever
//! and in whichever order a point is evaluated. That is what lets a cluster shard the points
//! ([`evaluate`] one at a time) and still give the local run's table bit for bit. A point whose
//! scenario is refused or whose analysis fails keeps its row, with the error and no values.

use crate::Design;
use crate::api::{self, Files};
use crate::scenario::{Override, Scenario};
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;

/// Most points a sweep takes (a grid's product included).
pub const MAX_POINTS: usize = 1_000_000;

/// The Latin-hypercube part of a spec.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sample {
    /// Points of the sample.
    pub points: usize,
    /// Seed of the sample's permutations and positions.
    #[serde(default = "one")]
    pub seed: u64,
    /// `[min, max]` of each scenario key; a key that takes only whole numbers (a count) is
    /// sampled as integers (rounded).
    pub ranges: BTreeMap<String, [f64; 2]>,
}

fn one() -> u64 {
    1
}

/// A sweep: what to run, where, and what to keep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Analyses run at every point, by their `stagesim` subcommand names
    /// ([`api::ANALYSES`]).
    pub analyses: Vec<String>,
    /// Options of each analysis, with the subcommand's flag names.
    #[serde(default)]
    pub options: BTreeMap<String, Value>,
    /// Grid: every combination of these values of these scenario keys (`section.key`).
    #[serde(default)]
    pub vary: BTreeMap<String, Vec<toml::Value>>,
    /// Latin-hypercube sample (combined with every grid point when both are given).
    #[serde(default)]
    pub sample: Option<Sample>,
    /// Figures of merit: `analysis.path.to.number` (a number or a boolean; a list index is a
    /// number segment); default [`default_collect`] of each analysis.
    #[serde(default)]
    pub collect: Option<Vec<String>>,
}

/// Why a sweep spec was refused.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The spec does not parse or names something unknown.
    #[error("sweep spec: {0}")]
    Spec(String),
    /// A point's collected path is not in the result, or not a number.
    #[error("sweep spec: collect `{path}`: {why}")]
    Collect {
        /// The path.
        path: String,
        /// What is wrong, and what is there.
        why: String,
    },
}

/// The figures of merit collected by default from `analysis`.
pub fn default_collect(analysis: &str) -> &'static [&'static str] {
    match analysis {
        "mission" => &[
            "achieves.stages",
            "achieves.delta_v_capability_m_s",
            "achieves.reaches_target",
            "delta_v_target_m_s",
            "success.probability",
            "sizing.system_mass_kg",
            "sizing.system_volume_u",
            "sizing.payload_mass_kg",
            "sizing.fits",
            "firing_time.staged_exact_s",
        ],
        "fuse" => &[
            "check.outcome.energy.drawn_j",
            "check.available_energy_j",
            "check.required_energy_j",
            "charge.time_s",
        ],
        "modes" => &["first_mode_check.0.first_mode_hz", "random_vibration.min_margin_of_safety"],
        "eject" => {
            &["ejections.0.result.separation_velocity_m_s", "ejections.0.result.min_clearance_m"]
        }
        "study" => &[
            "result.separation_velocity_m_s.p01",
            "result.tip_off_deg_s.p99",
            "result.min_clearance_m.p01",
            "result.recontact_probability",
        ],
        "simulate" => &["escape_time_s", "last.delta_v_m_s", "last.mass_kg"],
        "degrade" => &["decision.hold_time_s"],
        "escape" => {
            &["unstaged.escape_time_s", "unstaged.run.delta_v_m_s", "unstaged.run.final_mass_kg"]
        }
        "mjcf" => &["bytes"],
        "nea" => &[
            "rows.0.minimum.stages",
            "rows.0.minimum.payload_mass_kg",
            "rows.0.target.stages",
            "rows.0.target.payload_mass_kg",
        ],
        _ => &[],
    }
}

/// One design point: its index and the scenario values that make it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Row number, 0-based, in the spec's order (grid, then sample).
    pub index: usize,
    /// `section.key` and its value, in the columns' order.
    pub values: Vec<(String, toml::Value)>,
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The point.
    pub point: Point,
    /// Each figure of merit (`None` where the point failed, or a value is missing); booleans
    /// as 0 and 1.
    pub values: Vec<Option<f64>>,
    /// Why the point gave no values, if it did not.
    pub error: Option<String>,
}

/// The sweep's table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table {
    /// The varied keys, in the columns' order.
    pub keys: Vec<String>,
    /// The figures of merit, in the columns' order.
    pub collect: Vec<String>,
    /// Every point's row, in point order.
    pub rows: Vec<Row>,
}

impl SweepSpec {
    /// A spec from TOML text.
    ///
    /// # Errors
    /// [`SweepError::Spec`] naming what does not parse.
    pub fn from_toml(text: &str) -> Result<Self, SweepError> {
        toml::from_str(text).map_err(|e| SweepError::Spec(e.to_string()))
    }

    /// The figures of merit, each `analysis.path`.
    pub fn collect(&self) -> Vec<String> {
        match &self.collect {
            Some(c) => c.clone(),
            None => self
                .analyses
                .iter()
                .flat_map(|a| default_collect(a).iter().map(move |p| format!("{a}.{p}")))
                .collect(),
        }
    }

    /// The varied keys, the columns' order: the grid's, then the sample's, each in alphabetical
    /// order.
    pub fn keys(&self) -> Vec<String> {
        let mut k: Vec<String> = self.vary.keys().cloned().collect();
        if let Some(s) = &self.sample {
            k.extend(s.ranges.keys().filter(|x| !self.vary.contains_key(*x)).cloned());
        }
        k
    }

    /// Checks the spec against the base scenario: known analyses, options each analysis'
    /// request takes, keys the scenario takes (as `--set` does, optional and `"auto"` keys
    /// included), a key in the grid or the sample but not both, ranges on numeric keys,
    /// collected paths that start with an analysis of the spec.
    ///
    /// # Errors
    /// [`SweepError::Spec`] naming the first problem and what is accepted.
    pub fn validate(&self, base: &Scenario) -> Result<(), SweepError> {
        self.kinds(base).map(|_| ())
    }

    /// [`Self::validate`], giving each varied key's kind.
    fn kinds(&self, base: &Scenario) -> Result<BTreeMap<String, Kind>, SweepError> {
        let bad = |m: String| Err(SweepError::Spec(m));
        if self.analyses.is_empty() {
            return bad(format!(
                "`analyses` is empty: name one or more of {}",
                api::ANALYSES.join(", ")
            ));
        }
        for a in &self.analyses {
            if !api::ANALYSES.contains(&a.as_str()) || a == "design" {
                return bad(format!(
                    "analysis `{a}`: expected one of {} (`design` is a search, not a point)",
                    api::ANALYSES
                        .iter()
                        .filter(|x| **x != "design")
                        .copied()
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
            }
        }
        for (a, options) in &self.options {
            if !self.analyses.contains(a) {
                return bad(format!("[options.{a}]: `{a}` is not in `analyses`"));
            }
            api::check_options(a, options)
                .map_err(|e| SweepError::Spec(format!("[options.{a}]: {e}")))?;
        }
        let mut kinds = BTreeMap::new();
        for key in self.keys() {
            let kind = Kind::of(base, &key)?;
            if let Some(values) = self.vary.get(&key) {
                if values.is_empty() {
                    return bad(format!("[vary] `{key}` has no values"));
                }
                if self.sample.as_ref().is_some_and(|s| s.ranges.contains_key(&key)) {
                    return bad(format!(
                        "`{key}` is in both [vary] and [sample.ranges]: a key is either a grid's or a sample's"
                    ));
                }
            }
            if let Some(r) = self.sample.as_ref().and_then(|s| s.ranges.get(&key)) {
                if kind == Kind::Other {
                    return bad(format!(
                        "[sample.ranges] `{key}`: a range needs a numeric key (the scenario takes no number there)"
                    ));
                }
                if !(r[0].is_finite() && r[1].is_finite() && r[0] <= r[1]) {
                    return bad(format!(
                        "[sample.ranges] `{key}` = {r:?}: expected [min, max] with min <= max"
                    ));
                }
            }
            kinds.insert(key, kind);
        }
        if let Some(s) = &self.sample
            && s.points == 0
        {
            return bad("[sample] points = 0: expected at least 1".into());
        }
        let n = self.point_count();
        if n == 0 || n > MAX_POINTS {
            return bad(format!("{n} points: expected 1 to {MAX_POINTS}"));
        }
        for path in self.collect() {
            let head = path.split('.').next().unwrap_or("");
            if !self.analyses.iter().any(|a| a == head) {
                return bad(format!(
                    "collect `{path}`: it must start with an analysis of `analyses`"
                ));
            }
        }
        Ok(kinds)
    }

    fn point_count(&self) -> usize {
        let grid: usize = self
            .vary
            .values()
            .map(Vec::len)
            .try_fold(1usize, |a, n| a.checked_mul(n))
            .unwrap_or(usize::MAX);
        let sample = self.sample.as_ref().map_or(1, |s| s.points);
        grid.saturating_mul(sample)
    }

    /// Every point, in order: the grid's combinations (the last key varying fastest), each
    /// with every sample point.
    ///
    /// # Errors
    /// As [`Self::validate`].
    pub fn points(&self, base: &Scenario) -> Result<Vec<Point>, SweepError> {
        let kinds = self.kinds(base)?;
        let mut grid: Vec<Vec<(String, toml::Value)>> = vec![vec![]];
        for (key, values) in &self.vary {
            // An integer key takes whole numbers written as floats (`np.linspace` gives 4.0).
            let values: Vec<toml::Value> = values
                .iter()
                .map(|v| match (kinds.get(key), v.as_float()) {
                    (Some(Kind::Integer), Some(x)) if x.fract() == 0.0 && x.abs() < 9e15 => {
                        toml::Value::Integer(x as i64)
                    }
                    _ => v.clone(),
                })
                .collect();
            grid = grid
                .into_iter()
                .flat_map(|p| {
                    values.iter().map(move |v| {
                        let mut q = p.clone();
                        q.push((key.clone(), v.clone()));
                        q
                    })
                })
                .collect();
        }
        let sample = match &self.sample {
            None => vec![vec![]],
            Some(s) => latin_hypercube(s, &kinds),
        };
        let mut points = Vec::with_capacity(grid.len() * sample.len());
        for g in &grid {
            for s in &sample {
                let mut values = g.clone();
                values.extend(s.iter().cloned());
                points.push(Point { index: points.len(), values });
            }
        }
        Ok(points)
    }
}

/// What a scenario key takes, found by asking the scenario format (as `--set` would).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Whole numbers only (a count).
    Integer,
    /// Any number.
    Float,
    /// Something else: a name, a boolean.
    Other,
}

impl Kind {
    fn of(base: &Scenario, key: &str) -> Result<Kind, SweepError> {
        let Some((section, k)) = key.split_once('.') else {
            return Err(SweepError::Spec(format!(
                "`{key}` is not a scenario key (`section.key`, as `--set` takes)"
            )));
        };
        let text = base.to_toml();
        // A type the key refuses is a parse error; a value of the right type out of range, or
        // fine, is not.
        let takes = |value: toml::Value| match Scenario::parse(
            &text,
            &[Override { section: section.into(), key: k.into(), value }],
        ) {
            Err(crate::ScenarioError::Invalid(problems)) => {
                match problems.iter().find(|p| p.key == key && p.accepted.starts_with("unknown")) {
                    Some(p) => Err(p.accepted.clone()),
                    None => Ok(true),
                }
            }
            Ok(_) => Ok(true),
            Err(crate::ScenarioError::Parse(msg)) if msg.contains("unknown") => Err(msg),
            Err(crate::ScenarioError::Parse(_)) => Ok(false),
        };
        let unknown = |msg: String| {
            SweepError::Spec(format!(
                "`{key}` is not a scenario key (`section.key`, as `--set` takes): {msg}"
            ))
        };
        if takes(toml::Value::Float(0.5)).map_err(unknown)? {
            Ok(Kind::Float)
        } else if takes(toml::Value::Integer(1)).map_err(unknown)? {
            Ok(Kind::Integer)
        } else {
            Ok(Kind::Other)
        }
    }
}

/// A Latin-hypercube sample of `s.points` points: each key's range cut into `points` equal
/// strata, one point per stratum at a uniform position inside it, the strata of each key in
/// their own random order (McKay, Beckman & Conover 1979). Seeded: the same spec gives the same
/// points.
fn latin_hypercube(s: &Sample, kinds: &BTreeMap<String, Kind>) -> Vec<Vec<(String, toml::Value)>> {
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let n = s.points;
    let mut columns: Vec<(String, Vec<toml::Value>)> = Vec::new();
    for (key, [lo, hi]) in &s.ranges {
        let mut strata: Vec<usize> = (0..n).collect();
        strata.shuffle(&mut rng);
        let integer = kinds.get(key) == Some(&Kind::Integer);
        let values = strata
            .iter()
            .map(|&k| {
                let u: f64 = rng.random();
                let x = lo + (hi - lo) * (k as f64 + u) / n as f64;
                if integer { toml::Value::Integer(x.round() as i64) } else { toml::Value::Float(x) }
            })
            .collect();
        columns.push((key.clone(), values));
    }
    (0..n).map(|i| columns.iter().map(|(k, v)| (k.clone(), v[i].clone())).collect()).collect()
}

/// The value at a dotted path of `v` (object keys, list indices).
fn at<'a>(v: &'a Value, path: &[&str]) -> Result<&'a Value, String> {
    let mut cur = v;
    for (i, seg) in path.iter().enumerate() {
        let next = match cur {
            Value::Object(m) => m.get(*seg),
            Value::Array(a) => seg.parse::<usize>().ok().and_then(|k| a.get(k)),
            _ => None,
        };
        cur = next.ok_or_else(|| {
            let there = match cur {
                Value::Object(m) => {
                    format!("keys there: {}", m.keys().cloned().collect::<Vec<_>>().join(", "))
                }
                Value::Array(a) => format!("a list of {} there", a.len()),
                other => format!("{other} there"),
            };
            format!("no `{}` after `{}` ({there})", seg, path[..i].join("."))
        })?;
    }
    Ok(cur)
}

/// One point's row: the base scenario with the point's values, resolved, its analyses run.
/// A point whose scenario or analysis fails, or whose result lacks a collected path, keeps its
/// row with the reason in `error` (and no value where there is none).
pub fn evaluate(base: &Scenario, spec: &SweepSpec, point: &Point) -> Row {
    let collect = spec.collect();
    // One line, for a table cell: "1 problem(s): - `key` = value: accepted".
    let failed = |error: String| Row {
        point: point.clone(),
        values: vec![None; collect.len()],
        error: Some(error.lines().map(str::trim).collect::<Vec<_>>().join(" ")),
    };
    let overrides: Vec<Override> = point
        .values
        .iter()
        .filter_map(|(k, v)| {
            k.split_once('.').map(|(s, key)| Override {
                section: s.into(),
                key: key.into(),
                value: v.clone(),
            })
        })
        .collect();
    let design = match Scenario::parse(&base.to_toml(), &overrides)
        .map_err(|e| e.to_string())
        .and_then(|s| Design::resolve(&s).map_err(|e| e.to_string()))
    {
        Ok(d) => d,
        Err(e) => return failed(e),
    };
    let mut results = BTreeMap::new();
    for a in &spec.analyses {
        let options = spec.options.get(a).cloned().unwrap_or(Value::Null);
        match api::analyse(a, &design, &options, Files::default()) {
            Ok(v) => {
                results.insert(a.as_str(), v);
            }
            Err(e) => return failed(format!("{a}: {e}")),
        }
    }
    // A path missing here (a list shorter at this point) leaves that value out and says why in
    // the row; the other values stay.
    let mut values = Vec::with_capacity(collect.len());
    let mut missing = Vec::new();
    for path in &collect {
        let segs: Vec<&str> = path.split('.').collect();
        let found = results
            .get(segs[0])
            .ok_or_else(|| "no such analysis in `analyses`".to_string())
            .and_then(|r| at(r, &segs[1..]))
            .and_then(|v| match v {
                Value::Number(n) => Ok(n.as_f64()),
                Value::Bool(b) => Ok(Some(if *b { 1.0 } else { 0.0 })),
                Value::Null => Ok(None),
                other => Err(format!("{other} is not a number or a boolean")),
            });
        match found {
            Ok(v) => values.push(v),
            Err(why) => {
                values.push(None);
                missing.push(SweepError::Collect { path: path.clone(), why }.to_string());
            }
        }
    }
    let error = (!missing.is_empty()).then(|| missing.join("; "));
    Row { point: point.clone(), values, error }
}

/// Evaluates every point of `spec` on `base`, in parallel (rayon); `progress` gets the points
/// done. The rows are in point order whatever the thread count.
///
/// # Errors
/// As [`SweepSpec::points`].
pub fn run(
    base: &Scenario,
    spec: &SweepSpec,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Table, SweepError> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let points = spec.points(base)?;
    let done = AtomicUsize::new(0);
    let rows = points
        .par_iter()
        .map(|p| {
            let r = evaluate(base, spec, p);
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            r
        })
        .collect();
    Ok(Table { keys: spec.keys(), collect: spec.collect(), rows })
}

/// The table from rows evaluated elsewhere (a cluster's shards), in point order.
///
/// # Errors
/// [`SweepError::Spec`] when the rows are not exactly the spec's points.
pub fn table(base: &Scenario, spec: &SweepSpec, mut rows: Vec<Row>) -> Result<Table, SweepError> {
    let points = spec.points(base)?;
    rows.sort_by_key(|r| r.point.index);
    if rows.len() != points.len() || rows.iter().zip(&points).any(|(r, p)| r.point != *p) {
        return Err(SweepError::Spec(format!(
            "{} rows for {} points: every point once, as `points` gives them",
            rows.len(),
            points.len()
        )));
    }
    Ok(Table { keys: spec.keys(), collect: spec.collect(), rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(text: &str) -> SweepSpec {
        SweepSpec::from_toml(text).unwrap()
    }

    #[test]
    fn a_grid_is_every_combination_the_last_key_fastest() {
        let s = spec(
            "analyses = [\"mission\"]\n[vary]\n\"stages.count\" = [4, 6]\n\"thruster.throttle\" = [0.5, 0.75, 1.0]\n",
        );
        let p = s.points(&Scenario::default_scenario()).unwrap();
        assert_eq!(p.len(), 6);
        let v = |i: usize| (p[i].values[0].1.clone(), p[i].values[1].1.clone());
        assert_eq!(v(0), (toml::Value::Integer(4), toml::Value::Float(0.5)));
        assert_eq!(v(2), (toml::Value::Integer(4), toml::Value::Float(1.0)));
        assert_eq!(v(3), (toml::Value::Integer(6), toml::Value::Float(0.5)));
        assert!(p.iter().enumerate().all(|(i, x)| x.index == i));
        assert_eq!(s.keys(), ["stages.count", "thruster.throttle"]);
    }

    #[test]
    fn a_latin_hypercube_puts_one_point_in_every_stratum_of_every_key() {
        let s = spec(
            "analyses = [\"mission\"]\n[sample]\npoints = 50\nseed = 9\n[sample.ranges]\n\"thruster.throttle\" = [0.2, 1.0]\n\"stages.lifetime_h\" = [300.0, 700.0]\n",
        );
        let base = Scenario::default_scenario();
        let p = s.points(&base).unwrap();
        assert_eq!(p.len(), 50);
        for (k, (lo, hi)) in [(0, (300.0, 700.0)), (1, (0.2, 1.0))] {
            let mut strata: Vec<usize> = p
                .iter()
                .map(|x| {
                    let v = x.values[k].1.as_float().unwrap();
                    assert!((lo..=hi).contains(&v), "{v}");
                    ((v - lo) / (hi - lo) * 50.0).floor() as usize
                })
                .collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..50).collect::<Vec<_>>(), "key {k}");
        }
        // Seeded: the same points again, others with another seed.
        assert_eq!(p, s.points(&base).unwrap());
        let mut other = s.clone();
        other.sample.as_mut().unwrap().seed = 10;
        assert_ne!(p, other.points(&base).unwrap());
    }

    #[test]
    fn keys_are_what_set_takes_and_a_count_takes_whole_floats() {
        let base = Scenario::default_scenario();
        // An optional key (absent from the default) and an "auto" one take values.
        let s = spec(
            "analyses = [\"nea\"]\n[vary]\n\"stages.fuel_mass_kg\" = [0.1, 0.12]\n\"stages.count\" = [4.0, 6.0]\n[sample]\npoints = 2\n[sample.ranges]\n\"staging.capacitor_mass_kg\" = [0.005, 0.01]\n",
        );
        let p = s.points(&base).unwrap();
        assert_eq!(p[0].values[0].1, toml::Value::Integer(4));
        assert!(matches!(p[0].values[2].1, toml::Value::Float(_)));
        let t = run(&base, &s, &|_| ()).unwrap();
        assert!(t.rows.iter().all(|r| r.error.is_none()), "{:?}", t.rows[0].error);
    }

    #[test]
    fn every_analysis_default_figures_of_merit_are_in_its_result() {
        let base = Scenario::default_scenario();
        let s = spec(
            "analyses = [\"mission\", \"degrade\", \"fuse\", \"modes\", \"escape\", \"eject\", \"study\", \"simulate\", \"nea\"]\n\
             [options.mission]\nmc_samples = 2000\n[options.degrade]\nsamples = 2000\n\
             [options.study]\nruns = 8\n[options.eject]\nno_cross_check = true\nduration_s = 0.5\n",
        );
        let t = run(&base, &s, &|_| ()).unwrap();
        assert_eq!(t.collect.len(), 33);
        assert!(t.rows[0].error.is_none(), "{:?}", t.rows[0].error);
        assert!(t.rows[0].values.iter().all(Option::is_some), "{:?}", t.rows[0]);
    }

    #[test]
    fn an_integer_key_is_sampled_as_integers() {
        let s = spec(
            "analyses = [\"mission\"]\n[sample]\npoints = 20\n[sample.ranges]\n\"stages.count\" = [3, 12]\n",
        );
        let p = s.points(&Scenario::default_scenario()).unwrap();
        assert!(p.iter().all(|x| matches!(x.values[0].1, toml::Value::Integer(3..=12))));
    }

    #[test]
    fn every_mistake_in_a_spec_is_named() {
        let base = Scenario::default_scenario();
        for (text, says) in [
            ("analyses = []", "`analyses` is empty"),
            ("analyses = [\"missions\"]", "analysis `missions`: expected one of mission"),
            ("analyses = [\"design\"]", "`design` is a search"),
            (
                "analyses = [\"mission\"]\n[vary]\n\"stages.cnt\" = [1]",
                "`stages.cnt` is not a scenario key",
            ),
            ("analyses = [\"mission\"]\n[vary]\n\"stages.count\" = []", "has no values"),
            (
                "analyses = [\"mission\"]\n[options.fuse]\nwires = 2",
                "[options.fuse]: `fuse` is not in `analyses`",
            ),
            ("analyses = [\"mission\"]\ncollect = [\"fuse.x\"]", "must start with an analysis"),
            (
                "analyses = [\"mission\"]\n[sample]\npoints = 3\n[sample.ranges]\n\"staging.wire_material\" = [0, 1]",
                "a range needs a numeric key",
            ),
            (
                "analyses = [\"mission\"]\n[sample]\npoints = 3\n[sample.ranges]\n\"thruster.throttle\" = [1, 0.5]",
                "min <= max",
            ),
        ] {
            let e = SweepSpec::from_toml(text).and_then(|s| s.points(&base)).unwrap_err();
            assert!(e.to_string().contains(says), "{text}: {e}");
        }
        for (text, says) in [
            (
                "analyses = [\"mission\"]\n[vary]\n\"thruster.throttle\" = [0.5]\n[sample]\npoints = 2\n[sample.ranges]\n\"thruster.throttle\" = [0.3, 1.0]",
                "in both [vary] and [sample.ranges]",
            ),
            (
                "analyses = [\"mission\"]\n[options.mission]\nmc_sample = 10",
                "unknown field `mc_sample`",
            ),
            ("analyses = [\"mission\"]\n[vary]\nstages = [1]", "not a scenario key"),
        ] {
            let e = SweepSpec::from_toml(text).and_then(|s| s.points(&base)).unwrap_err();
            assert!(e.to_string().contains(says), "{text}: {e}");
        }
        assert!(SweepSpec::from_toml("analyses = [\"mission\"]\nvary = 3").is_err());
        assert!(
            SweepSpec::from_toml("analysis = [\"mission\"]")
                .unwrap_err()
                .to_string()
                .contains("unknown field")
        );
    }

    #[test]
    fn a_point_that_fails_keeps_its_row_and_so_does_a_missing_path() {
        let base = Scenario::default_scenario();
        let s = spec(
            "analyses = [\"nea\"]\ncollect = [\"nea.rows.0.minimum.stages\"]\n[vary]\n\"spacecraft.initial_mass_kg\" = [4.0, -1.0]\n",
        );
        let t = run(&base, &s, &|_| ()).unwrap();
        // 2009 BD with minimum-performance stages: thesis Table 4.2 prints 10.
        assert_eq!(t.rows[0].values, [Some(10.0)]);
        assert!(t.rows[0].error.is_none());
        assert_eq!(t.rows[1].values, [None]);
        assert!(
            t.rows[1].error.as_deref().unwrap().contains("spacecraft.initial_mass_kg"),
            "{:?}",
            t.rows[1]
        );
        // A path the result lacks is the row's error, the other values kept.
        let wrong = spec(
            "analyses = [\"nea\"]\ncollect = [\"nea.rows.0.minimum.stagez\", \"nea.rows.0.minimum.stages\"]\n",
        );
        let w = run(&base, &wrong, &|_| ()).unwrap();
        let e = w.rows[0].error.as_deref().unwrap();
        assert!(
            e.contains("no `stagez` after `rows.0.minimum`") && e.contains("stages_exact"),
            "{e}"
        );
        assert_eq!(w.rows[0].values, [None, Some(10.0)]);
        // The rows put back from shards in any order make the same table; a lost row is refused.
        let mut rows = t.rows.clone();
        rows.reverse();
        assert_eq!(table(&base, &s, rows).unwrap(), t);
        assert!(table(&base, &s, t.rows[..1].to_vec()).is_err());
    }
}
