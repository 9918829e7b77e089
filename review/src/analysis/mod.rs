//! The analyses of a design, each `fn(&Design, &Options) -> Result<TypedResult, DesignError>`
//! with a `Serialize` result: the table, the JSON, the plots and the report's checks are
//! renderings of these structs, so a quantity has one value and one name everywhere.

pub mod degrade;
pub mod eject;
pub mod escape;
pub mod figures;
pub mod fuse;
pub mod guidance;
pub mod mission;
pub mod mjcf;
pub mod modes;
pub mod mpc;
pub mod nea;
pub mod request;
pub mod simulate;
pub mod study;
pub mod success;
