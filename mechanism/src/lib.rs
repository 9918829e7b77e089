//! # mechanism — rigid-body model of stage ejection
//!
//! The staging and routing mechanisms of thesis chapter 2 as a rigid-body model: the stack written
//! as MJCF, the release of each fuse wire at its own time and the compression-spring push simulated
//! in MuJoCo (through mujoco-rs), cross-checked in rapier3d, with clearance between the ejected stage
//! and the spacecraft measured by parry3d.
//!
//! ## Modules
//! - [`design`]: the stack as plain SI values ([`StackDesign`]).
//! - [`mjcf`]: MJCF writing (quick-xml) of the ejection and modal models, reading names back.
//! - [`eject`]: MuJoCo spring ejection with per-wire release times ([`EjectionModel`]).
//! - [`flight`]: torque-free flight of the separated bodies (the ejection's analytic tail).
//! - [`rapier`]: the same ejection in rapier3d-f64, compared with MuJoCo ([`rapier::compare`]).
//! - [`ringdown`]: free vibration of the modal model, first frequency (cross-check of `vibration`).
//! - [`study`]: seeded parallel Monte Carlo separation study (percentiles, re-contact probability).

pub mod design;
pub mod eject;
pub mod error;
pub mod flight;
pub mod mjcf;
pub mod rapier;
pub mod ringdown;
pub mod study;

pub use design::{BoxBody, InterfaceSpec, SpringSpec, StackDesign};
pub use eject::{EjectionModel, EjectionResult, EjectionSettings, Span, TrajectorySample};
pub use error::MechanismError;
