//! `review`: one resolved design of a staged-propulsion stack and the typed analyses of it.
//!
//! ```text
//! scenario text --parse--> Scenario --resolve (once)--> Design --> analyses (typed results) --> checks
//! ```
//!
//! - [`scenario`]: the TOML scenario format (partial files over the embedded default, `--set`
//!   overrides, every problem named with key, value and accepted range).
//! - [`design`]: [`Design::resolve`] applies each design rule once (effective thrust, fuel,
//!   stage count, stage height, mission Delta-V) and hands the same values to every consumer:
//!   the analytical framework, the time-domain model (the FMU's parameters), thermal-fuse,
//!   vibration and mechanism.
//! - [`analysis`]: every analysis as `fn(&Design, &Options) -> Result<TypedResult>`, each result
//!   `Serialize`; tables, JSON, plots and the report are renderings of these structs.
//! - [`fix`]: what would fix each FAIL or WARN row: the lightest single scenario change that the
//!   models show turns it PASS, with the row's value after it and the other rows it moves.
//! - [`synthesis`]: `stagesim design`, the lightest design within the scenario's `[design]`
//!   bounds that passes every check (particle swarm and pattern search on a screening review,
//!   full review of the candidates), or the binding rows and the bounds to relax.
//!
//! - [`api`]: every analysis by its command's name, options and result as JSON values (the
//!   Python package's one call), the same requests the `stagesim` commands run.
//!
//! - [`sweep`]: trade studies, the same analyses at the points of a grid or a Latin-hypercube
//!   sample, one row of figures of merit each, the same rows wherever a point is evaluated.
//!
//! No files, no terminal, no command-line parsing: the `stagesim` binary, and later the Python
//! package, call this crate.

pub mod analysis;
pub mod api;
pub mod checks;
pub mod design;
pub mod error;
pub mod findings;
pub mod fix;
pub mod format;
pub mod report;
pub mod scenario;
pub mod sweep;
pub mod synthesis;

/// The model crates whose types the typed results hold, and `units` (the shared constants),
/// re-exported so that callers (the `stagesim` renderers, the Python package) reach every type
/// through this one API.
pub use {mechanism, staging, thermal_fuse, units, vibration};

pub use design::Design;
pub use error::DesignError;
pub use scenario::{Override, Scenario, ScenarioError};
