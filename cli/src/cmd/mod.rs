//! One module per subcommand: its clap `Args` and its `run`.

pub mod degrade;
pub mod design;
pub mod eject;
pub mod escape;
pub mod figure;
pub mod fuse;
pub mod mission;
pub mod mjcf;
pub mod modes;
pub mod nea;
pub mod report;
pub mod scenario;
pub mod simulate;
pub mod ssp;
pub mod study;
pub mod sweep;
