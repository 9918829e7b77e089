//! What every subcommand gets: the scenario, its one resolved design and the global output
//! options.

use anyhow::{Context as _, Result};
use review::scenario::DEFAULT_TOML;
use review::{Design, Override, Scenario};
use std::path::{Path, PathBuf};

/// The scenario, the design resolved from it, and the global flags, prepared once in `main`.
#[derive(Debug)]
pub struct Context {
    /// The scenario in force (validated, overrides applied).
    pub scenario: Scenario,
    /// Where it came from (`None`: the embedded default).
    pub scenario_path: Option<PathBuf>,
    /// The `--set` overrides, in order.
    pub overrides: Vec<Override>,
    /// `--json`: machine-readable output.
    pub json: bool,
    /// `--out DIR`: where plots and data files go.
    pub out: Option<PathBuf>,
    /// The design resolved once from the scenario, or why it could not be (kept for the
    /// `scenario` subcommand, which reports it; every other command needs the design).
    resolved: std::result::Result<Design, String>,
}

impl Context {
    /// Loads the scenario (`None`: the embedded default) with the overrides, resolves it and
    /// keeps the flags.
    pub fn new(
        path: Option<&Path>,
        overrides: &[Override],
        json: bool,
        out: Option<PathBuf>,
    ) -> Result<Self> {
        let scenario = load_scenario(path, overrides)?;
        let resolved = Design::resolve(&scenario).map_err(|e| format!("{e}"));
        Ok(Self {
            scenario,
            scenario_path: path.map(Path::to_path_buf),
            overrides: overrides.to_vec(),
            json,
            out,
            resolved,
        })
    }

    /// A context for a scenario already in hand (the Python package's), named `name` in
    /// messages, with no overrides and no `--json` (a resolution error is kept for
    /// [`Context::design`]).
    pub fn for_scenario(scenario: Scenario, name: &str, out: Option<PathBuf>) -> Self {
        let resolved = Design::resolve(&scenario).map_err(|e| format!("{name}: {e}"));
        Self { scenario, scenario_path: None, overrides: Vec::new(), json: false, out, resolved }
    }

    /// The resolved design.
    pub fn design(&self) -> Result<&Design> {
        match &self.resolved {
            Ok(d) => Ok(d),
            Err(e) => Err(anyhow::anyhow!("{e}")).with_context(|| self.scenario_name()),
        }
    }

    /// "scenario file X" or "the embedded default scenario", with the overrides.
    pub fn scenario_name(&self) -> String {
        let base = match &self.scenario_path {
            Some(p) => format!("scenario file {}", p.display()),
            None => "the embedded default scenario".to_string(),
        };
        if self.overrides.is_empty() {
            base
        } else {
            let sets: Vec<String> = self.overrides.iter().map(|o| format!("--set {o}")).collect();
            format!("{base} with {}", sets.join(" "))
        }
    }

    /// The command-line arguments that select this scenario (`--scenario FILE --set ...`), for
    /// the "reproduce" lines of the report.
    pub fn scenario_args(&self) -> String {
        let mut a = String::new();
        if let Some(p) = &self.scenario_path {
            a.push_str(&format!(" --scenario {}", p.display()));
        }
        for o in &self.overrides {
            a.push_str(&format!(" --set {o}"));
        }
        a
    }

    /// The output folder, created on first use; `None` without `--out`.
    pub fn out_dir(&self) -> Result<Option<&Path>> {
        match &self.out {
            None => Ok(None),
            Some(dir) => {
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("creating the output folder {}", dir.display()))?;
                Ok(Some(dir))
            }
        }
    }

    /// Prints `value` as pretty JSON (for `--json`). JSON has no NaN or infinity (serde_json
    /// writes them as `null`); with the environment variable `STAGESIM_STRICT_JSON` set, a
    /// non-finite number is an error naming its path instead (the property test sets it).
    pub fn print_json(&self, value: &impl serde::Serialize) -> Result<()> {
        if std::env::var_os(STRICT_JSON).is_some()
            && let Some(n) = crate::finite::first_non_finite(value)
        {
            anyhow::bail!(
                "non-finite number in the JSON output: {} = {} ({STRICT_JSON} is set)",
                n.path,
                n.value
            );
        }
        println!("{}", serde_json::to_string_pretty(value).context("serialising the JSON output")?);
        Ok(())
    }
}

/// Environment variable that makes `--json` refuse non-finite numbers ([`Context::print_json`]).
pub const STRICT_JSON: &str = "STAGESIM_STRICT_JSON";

/// Reads and validates a scenario file (`None`: the default text) with the overrides, naming the
/// file in every error.
pub fn load_scenario(path: Option<&Path>, overrides: &[Override]) -> Result<Scenario> {
    match path {
        None => Scenario::parse(DEFAULT_TOML, overrides).context("the embedded default scenario"),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("reading the scenario file {}", p.display()))?;
            Scenario::parse(&text, overrides)
                .with_context(|| format!("scenario file {}", p.display()))
        }
    }
}
