//! # thermal-fuse — releasing a stage by melting its fuse wires
//!
//! Thesis section 2.1 (fuse-wire staging mechanism, fusing metric eqs 2.1-2.2, Figs 2-3/2-4),
//! 2.1.1 (ultracapacitor and its equivalent series resistance) and 2.4.1 (vacuum fusing test,
//! Figs 2-13/2-14): an ultracapacitor with ESR discharging through harness resistance into one or
//! more stainless-steel fuse wires, the wires' electrothermal response up to melting, and the
//! material data and sizing rules behind the choice of wire.
//!
//! Everything takes and returns plain values in SI units; there is no I/O here.
//!
//! ## Modules
//! - [`materials`]: the material table with sources ([`Material`], [`MaterialProps`]).
//! - [`design`]: the circuit ([`Capacitor`], [`Wire`], [`Topology`], [`Environment`],
//!   [`Design`]).
//! - [`transient`]: the fusing transient, lumped or 1-D finite volume with enthalpy method:
//!   [`release`] answers "when does each wire release?" ([`FuseOutcome`]).
//! - [`heat_loss`]: radiation and natural convection from the wire surface.
//! - [`survey`]: fusing metric (thesis eqs 2.1-2.2, Fig 2-3), load sizing and available energy
//!   (Fig 2-4).
//! - [`check`]: the design check (holds? fuses? how fast, what margins, what skew?).
//! - [`charging`]: charging the capacitor from bus power (thesis Fig 2-13).
//! - [`skew`]: seeded parallel Monte Carlo of the release-time skew under tolerances.
//! - [`table`]: temperature tables and their enthalpy integral.
//!
//! ## Example
//! ```
//! use thermal_fuse::{Design, SolverOptions, release};
//! // Thesis vacuum test with 47 mOhm of leads and contacts (VALIDATION.md).
//! let outcome = release(&Design::thesis_vacuum_test(0.047), &SolverOptions::default()).unwrap();
//! let t = outcome.stage_release_time_s().unwrap();
//! assert!(t > 0.08 && t < 0.12);
//! ```

pub mod charging;
pub mod check;
pub mod design;
pub mod error;
pub mod heat_loss;
pub mod materials;
pub mod skew;
pub mod survey;
pub mod table;
pub mod transient;

pub use charging::{ChargeResult, ChargeSource, charge};
pub use check::{DesignCheck, Requirements, check};
pub use design::{Capacitor, Design, Environment, Topology, Wire};
pub use error::FuseError;
pub use materials::{Material, MaterialProps};
pub use skew::{Percentiles, SkewSample, SkewStudy, Tolerances, skew_monte_carlo};
pub use survey::{SurveyInputs, SurveyRow, fusing_metric, survey};
pub use transient::{
    EnergySplit, FuseOutcome, FuseStatus, SolverOptions, ThermalModel, Traces, WireOutcome, release,
};
