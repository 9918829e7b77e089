//! One module per subcommand: its clap `Args` and its `run`.

pub mod scenario;
pub mod mission;
pub mod nea;
pub mod fuse;
pub mod degrade;
pub mod modes;
pub mod escape;
