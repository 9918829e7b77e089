//! The `stagesim` command line as a library: each subcommand's argument struct and `run`, the
//! tables, plots and the report page they render from `review`'s typed results. The binary
//! (`src/main.rs`) parses the command line and calls these; the Python package calls
//! [`cmd::report::run`] for `stagesim.report`.

pub mod cmd;
pub mod context;
mod figures;
mod finite;
mod plot;
mod progress;
mod report;
pub mod table;

pub use context::Context;
