//! # vibration — does the fuse-wire stack survive launch?
//!
//! Thesis section 2.1.2: the stage stack as a chain of masses joined by the fuse wires acting as
//! axial springs, `k = N_mech A E / L` (thesis eq 2.3), its natural frequencies and mode shapes for
//! several boundary conditions (thesis Fig 2-5), and the random-vibration wire load (Miles'
//! equation on a launch PSD) against the wires' holding strength.
//!
//! Everything takes and returns plain values in SI units; there is no I/O here.
//!
//! Modules:
//! - [`interface`]: fuse-wire springs and the stage interface (thesis eq 2.3), optional ceramic
//!   casing in compression;
//! - [`chain`]: the lumped spring-mass chain and its boundary conditions (fixed base, free-free,
//!   bus at the end);
//! - [`modes`]: the generalised eigenproblem, mass-normalised modes, effective modal masses;
//! - [`closed_form`]: uniform-chain closed forms (the test oracle);
//! - [`sweep`]: first mode vs stage count for 2 and 4 mechanisms and every boundary condition
//!   (thesis Fig 2-5) with the >= 100 Hz PASS/FAIL check;
//! - [`psd`]: launch PSDs (GEVS qualification, 14.1 Grms; user tables) and their exact integrals;
//! - [`miles`]: Miles' equation;
//! - [`response`]: all-mode base-excitation random response (modal superposition);
//! - [`margin`]: 3-sigma interface wire load vs holding strength, margin of safety.
//!
//! Material data (Young's modulus, wire strength) are inputs: the materials table lives in the
//! `thermal-fuse` crate, and this crate depends on none of ours (ARCHITECTURE.md).

pub mod chain;
pub mod closed_form;
pub mod error;
pub mod interface;
pub mod margin;
pub mod miles;
pub mod modes;
pub mod psd;
pub mod response;
pub mod sweep;

pub use chain::{Boundary, Chain};
pub use error::VibrationError;
pub use interface::{Interface, StiffnessBound, WireSpring};
pub use margin::{RandomCheck, RandomSettings, random_vibration_check};
pub use modes::Modes;
pub use psd::Psd;
pub use response::BaseExcitation;
pub use sweep::{Sweep, SweepConfig, Verdict, first_mode_sweep};
