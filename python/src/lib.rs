//! `stagesim._stagesim`: the native half of the Python package. Every call takes and gives JSON
//! text; `python/stagesim/__init__.py` turns it into dicts and NumPy arrays. The analyses are
//! `review::api::analyse`, the same requests the `stagesim` commands run, so a result equals the
//! command's `--json` number for number. This is an edge like the binary: it reads the files an
//! option names (`psd`, `mjcf`) and writes the report; the library reads none.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use review::analysis::degrade::DegradeRequest;
use review::analysis::study::{StudyRequest, StudyRun};
use review::api::{self, Files};
use review::{Design, Scenario};
use serde_json::Value;
use std::path::PathBuf;

create_exception!(
    stagesim._stagesim,
    StagesimError,
    PyException,
    "What stagesim refused, with the message the command line prints: the scenario key, option or \
     value that is not accepted and what is."
);

fn err(e: impl std::fmt::Display) -> PyErr {
    StagesimError::new_err(e.to_string())
}

/// The scenario dict (JSON text) as the scenario format reads it: laid over the embedded default,
/// so a dict may give only what differs; `null` values are left out (a key not given).
fn scenario_from_json(json: &str) -> Result<Scenario, String> {
    let mut v: Value = serde_json::from_str(json).map_err(|e| format!("the scenario: {e}"))?;
    strip_nulls(&mut v);
    let Value::Object(_) = v else {
        return Err(
            "the scenario: expected a dict of sections, e.g. {\"stages\": {\"count\": 6}}".into()
        );
    };
    let table: toml::Table = toml::Table::try_from(v).map_err(|e| format!("the scenario: {e}"))?;
    let text = toml::to_string(&table).map_err(|e| format!("the scenario: {e}"))?;
    Scenario::from_toml(&text).map_err(|e| format!("the scenario: {e}"))
}

fn strip_nulls(v: &mut Value) {
    match v {
        Value::Object(m) => {
            m.retain(|_, x| !x.is_null());
            m.values_mut().for_each(strip_nulls);
        }
        Value::Array(a) => a.iter_mut().for_each(strip_nulls),
        _ => {}
    }
}

fn to_json(s: &Scenario) -> Result<String, String> {
    serde_json::to_string(s).map_err(|e| format!("the scenario as JSON: {e}"))
}

fn from_json<T: serde::de::DeserializeOwned>(json: &str, what: &str) -> PyResult<T> {
    serde_json::from_str(json).map_err(|e| err(format!("{what}: {e}")))
}

fn shards_from_json<T: serde::de::DeserializeOwned>(
    shards: &[String],
    what: &str,
) -> PyResult<Vec<T>> {
    shards.iter().map(|t| from_json(t, what)).collect()
}

/// `f` on the design the scenario (JSON) resolves to, with the GIL released; its result as JSON.
fn on_design<T: serde::Serialize>(
    py: Python<'_>,
    scenario: &str,
    f: impl FnOnce(&Design) -> Result<T, String> + Send,
) -> PyResult<String> {
    let s = scenario_from_json(scenario).map_err(err)?;
    py.detach(move || {
        let d = Design::resolve(&s).map_err(|e| e.to_string())?;
        serde_json::to_string(&f(&d)?).map_err(|e| e.to_string())
    })
    .map_err(err)
}

fn sweep_spec(json: &str) -> PyResult<review::sweep::SweepSpec> {
    serde_json::from_str(json).map_err(|e| err(format!("sweep spec: {e}")))
}

fn read(path: &str, what: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("reading the {what} file {path}: {e}"))
}

#[pymodule]
mod _stagesim {
    use super::*;

    #[pymodule_export]
    use super::StagesimError;

    /// The analyses `analyse` runs, by the `stagesim` subcommand that prints them.
    #[pymodule_export]
    const ANALYSES: [&str; 11] = api::ANALYSES;

    /// The embedded default scenario (paper Table 1 baseline), as JSON.
    #[pyfunction]
    fn default_scenario() -> PyResult<String> {
        to_json(&Scenario::default_scenario()).map_err(err)
    }

    /// A scenario from TOML text (partial: laid over the default), validated, as JSON.
    #[pyfunction]
    fn load_scenario_toml(text: &str) -> PyResult<String> {
        let s = Scenario::from_toml(text).map_err(err)?;
        to_json(&s).map_err(err)
    }

    /// The scenario dict (JSON) validated and complete, as JSON.
    #[pyfunction]
    fn check_scenario(scenario: &str) -> PyResult<String> {
        to_json(&scenario_from_json(scenario).map_err(err)?).map_err(err)
    }

    /// The scenario (JSON) as TOML text: what a file would hold.
    #[pyfunction]
    fn scenario_toml(scenario: &str) -> PyResult<String> {
        Ok(scenario_from_json(scenario).map_err(err)?.to_toml())
    }

    /// The design resolved from the scenario (JSON), as JSON: every derived value with its rule.
    #[pyfunction]
    fn resolve(scenario: &str) -> PyResult<String> {
        let d = Design::resolve(&scenario_from_json(scenario).map_err(err)?).map_err(err)?;
        serde_json::to_string(&d).map_err(err)
    }

    /// Runs analysis `name` on the scenario (JSON) with `options` (JSON object, the command's
    /// flag names) and the files `psd` / `mjcf` name; the typed result as JSON. The GIL is
    /// released while it runs.
    #[pyfunction]
    #[pyo3(signature = (name, scenario, options, psd=None, mjcf=None))]
    fn analyse(
        py: Python<'_>,
        name: &str,
        scenario: &str,
        options: &str,
        psd: Option<PathBuf>,
        mjcf: Option<PathBuf>,
    ) -> PyResult<String> {
        let s = scenario_from_json(scenario).map_err(err)?;
        let options: Value = serde_json::from_str(options).map_err(err)?;
        let psd = psd.map(|p| p.display().to_string());
        let mjcf = mjcf.map(|p| p.display().to_string());
        py.detach(move || -> Result<String, String> {
            let d = Design::resolve(&s).map_err(|e| e.to_string())?;
            let psd_text = psd.as_deref().map(|p| read(p, "PSD")).transpose()?;
            let mjcf_text = mjcf.as_deref().map(|p| read(p, "MJCF")).transpose()?;
            let files = Files {
                psd: psd.as_deref().zip(psd_text.as_deref()).map(|(n, t)| (t, n)),
                mjcf: mjcf.as_deref().zip(mjcf_text.as_deref()).map(|(n, t)| (t, n)),
            };
            let v = api::analyse(name, &d, &options, files).map_err(|e| e.to_string())?;
            serde_json::to_string(&v).map_err(|e| e.to_string())
        })
        .map_err(err)
    }

    /// Runs the sweep `spec` (JSON) on the scenario (JSON), the points in parallel; the table as
    /// JSON.
    #[pyfunction]
    fn sweep(py: Python<'_>, scenario: &str, spec: &str) -> PyResult<String> {
        let (s, spec) = (scenario_from_json(scenario).map_err(err)?, sweep_spec(spec)?);
        py.detach(move || {
            let t = review::sweep::run(&s, &spec, &|_| ()).map_err(|e| e.to_string())?;
            serde_json::to_string(&t).map_err(|e| e.to_string())
        })
        .map_err(err)
    }

    /// The points of the sweep `spec` (JSON) on the scenario (JSON), as JSON.
    #[pyfunction]
    fn sweep_points(scenario: &str, spec: &str) -> PyResult<String> {
        let (s, spec) = (scenario_from_json(scenario).map_err(err)?, sweep_spec(spec)?);
        let p = spec.points(&s).map_err(err)?;
        serde_json::to_string(&p).map_err(err)
    }

    /// The rows of `points` (JSON list, from `sweep_points`), one after the other: a shard.
    #[pyfunction]
    fn sweep_rows(py: Python<'_>, scenario: &str, spec: &str, points: &str) -> PyResult<String> {
        let (s, spec) = (scenario_from_json(scenario).map_err(err)?, sweep_spec(spec)?);
        let points: Vec<review::sweep::Point> = serde_json::from_str(points).map_err(err)?;
        py.detach(move || {
            let rows: Vec<_> =
                points.iter().map(|p| review::sweep::evaluate(&s, &spec, p)).collect();
            serde_json::to_string(&rows).map_err(|e| e.to_string())
        })
        .map_err(err)
    }

    /// The table of `rows` (JSON list, the shards' rows in any order), checked against the
    /// spec's points, as JSON.
    #[pyfunction]
    fn sweep_table(scenario: &str, spec: &str, rows: &str) -> PyResult<String> {
        let (s, spec) = (scenario_from_json(scenario).map_err(err)?, sweep_spec(spec)?);
        let rows: Vec<review::sweep::Row> = serde_json::from_str(rows).map_err(err)?;
        let t = review::sweep::table(&s, &spec, rows).map_err(err)?;
        serde_json::to_string(&t).map_err(err)
    }

    /// Runs `start..end` of the separation study `options` (JSON, `stagesim study`'s flags)
    /// asks for: a shard, its runs as JSON.
    #[pyfunction]
    fn study_shard(
        py: Python<'_>,
        scenario: &str,
        options: &str,
        start: usize,
        end: usize,
    ) -> PyResult<String> {
        let r: StudyRequest = from_json(options, "study options")?;
        on_design(py, scenario, move |d| r.shard(d, start..end).map_err(|e| e.to_string()))
    }

    /// Runs of the separation study `options` (JSON) asks for (its `runs`, or the default).
    #[pyfunction]
    fn study_run_count(options: &str) -> PyResult<usize> {
        Ok(from_json::<StudyRequest>(options, "study options")?.runs)
    }

    /// The separation study merged from its shards' runs (a JSON list of the shards' JSON), as
    /// JSON: the same as `analyse("study", ...)`.
    #[pyfunction]
    fn study_merge(
        py: Python<'_>,
        scenario: &str,
        options: &str,
        shards: Vec<String>,
    ) -> PyResult<String> {
        let r: StudyRequest = from_json(options, "study options")?;
        let runs: Vec<Vec<StudyRun>> = shards_from_json(&shards, "a study shard")?;
        on_design(py, scenario, move |d| {
            r.merge(d, runs.into_iter().flatten().collect()).map_err(|e| e.to_string())
        })
    }

    /// Chunks of the degraded-stage Monte Carlo `options` (JSON, `stagesim degrade`'s flags)
    /// asks for: the units `degrade_shard` takes.
    #[pyfunction]
    fn degrade_chunks(options: &str) -> PyResult<u64> {
        Ok(from_json::<DegradeRequest>(options, "degrade options")?.chunks())
    }

    /// Chunks `start..end` of both choices' Monte Carlo of the degraded-stage decision: a shard,
    /// as JSON.
    #[pyfunction]
    fn degrade_shard(
        py: Python<'_>,
        scenario: &str,
        options: &str,
        start: u64,
        end: u64,
    ) -> PyResult<String> {
        let r: DegradeRequest = from_json(options, "degrade options")?;
        on_design(py, scenario, move |d| r.shard(d, start..end).map_err(|e| e.to_string()))
    }

    /// The degraded-stage decision with its Monte Carlo merged from the shards (a list of their
    /// JSON), as JSON: the same as `analyse("degrade", ...)`.
    #[pyfunction]
    fn degrade_merge(
        py: Python<'_>,
        scenario: &str,
        options: &str,
        shards: Vec<String>,
    ) -> PyResult<String> {
        let r: DegradeRequest = from_json(options, "degrade options")?;
        let shards = shards_from_json(&shards, "a degrade shard")?;
        on_design(py, scenario, move |d| r.merge(d, shards).map_err(|e| e.to_string()))
    }

    /// Writes the design review of the scenario (JSON) into `out_dir` (index.html, figures,
    /// report.json, scenario.toml), as `stagesim report --out DIR` does; the report.json text.
    #[pyfunction]
    #[pyo3(signature = (scenario, out_dir, quick=false, seed=1))]
    fn report(
        py: Python<'_>,
        scenario: &str,
        out_dir: PathBuf,
        quick: bool,
        seed: u64,
    ) -> PyResult<String> {
        let s = scenario_from_json(scenario).map_err(err)?;
        py.detach(move || -> Result<String, String> {
            let ctx =
                stagesim::Context::for_scenario(s, "a scenario from Python", Some(out_dir.clone()));
            stagesim::cmd::report::run(&stagesim::cmd::report::Args::plain(quick, seed), &ctx)
                .map_err(|e| format!("{e:#}"))?;
            read(&out_dir.join("report.json").display().to_string(), "report")
        })
        .map_err(err)
    }
}
