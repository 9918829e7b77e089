//! What every subcommand gets: the loaded scenario and the global output options.

use crate::scenario::Scenario;
use anyhow::{Context as _, Result};
use std::path::{Path, PathBuf};

/// The scenario and the global flags, prepared once in `main`.
#[derive(Debug)]
pub struct Context {
    /// The scenario in force (validated).
    pub scenario: Scenario,
    /// Where it came from (`None`: the embedded default).
    pub scenario_path: Option<PathBuf>,
    /// `--json`: machine-readable output.
    pub json: bool,
    /// `--out DIR`: where plots and data files go.
    pub out: Option<PathBuf>,
}

impl Context {
    /// Loads the scenario (`None`: the embedded default) and keeps the flags.
    pub fn new(path: Option<&Path>, json: bool, out: Option<PathBuf>) -> Result<Self> {
        let scenario = match path {
            None => Scenario::default_scenario(),
            Some(p) => load_scenario(p)?,
        };
        Ok(Self { scenario, scenario_path: path.map(Path::to_path_buf), json, out })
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

    /// Prints `value` as pretty JSON (for `--json`).
    pub fn print_json(&self, value: &impl serde::Serialize) -> Result<()> {
        println!("{}", serde_json::to_string_pretty(value).context("serialising the JSON output")?);
        Ok(())
    }
}

/// Reads and validates a scenario file, naming the file in every error.
pub fn load_scenario(path: &Path) -> Result<Scenario> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading the scenario file {}", path.display()))?;
    Scenario::from_toml(&text).with_context(|| format!("scenario file {}", path.display()))
}
