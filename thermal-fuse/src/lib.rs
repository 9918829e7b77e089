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
//! - [`survey`](mod@survey): fusing metric (thesis eqs 2.1-2.2, Fig 2-3), load sizing and available energy
//!   (Fig 2-4).
//! - [`check`](mod@check): the design check (holds? fuses? how fast, what margins, what skew?).
//! - [`capacitor`]: the release capacitor as a part: pulse current rating, mass and volume of a
//!   documented family of ultracapacitors.
//! - [`charging`]: charging the capacitor from bus power (thesis Fig 2-13).
//! - [`skew`]: seeded parallel Monte Carlo of the release-time skew under tolerances.
//! - [`table`]: temperature tables and their enthalpy integral.
//!
//! ## Stable entry point
//! [`release`]`(&Design, &SolverOptions) -> Result<FuseOutcome, FuseError>` is what the staging
//! timeline (`staging.fuseTime`) and the ejection model (release-time skew) call: per-wire
//! release times, or the normal [`FuseStatus::NotFused`] outcome with the peak temperature.
//! The default options (lumped model, 5 s limit) take tens of microseconds.
//!
//! ## What the models reproduce (tests/validation.rs, VALIDATION.md fuse rows)
//! - Gamma(0 C) of SS304 = 11.09 (thesis eq. 2.1), 16.3 N holding load, 1.151 J sensible fuse
//!   energy (eq. 2.2); a full melt from 20 C needs 1.80 J.
//! - Thesis vacuum test (4 F, 4.4 V, 0.2 Ohm, one 0.203 x 6.35 mm SS304 wire): lumped model
//!   79.8 ms / 3.48 J / 4.198 V without leads; with 47 mOhm of leads and contacts 99.4 ms /
//!   3.88 J / 4.174 V (the thesis: ~100 ms, ~4 J, 4.2 V); the 1-D model is within 3 %.
//! - ESR 0.1 / 0.5 Ohm: 45.8 / 247.5 ms; 2 Ohm does not fuse (peak ~1595 K lumped).
//! - Energy books close to round-off (the scheme is conservative by construction).
//!
//! ## Example
//! ```
//! use thermal_fuse::{Design, SolverOptions, release};
//! // Thesis vacuum test with 47 mOhm of leads and contacts (VALIDATION.md).
//! let outcome = release(&Design::thesis_vacuum_test(0.047), &SolverOptions::default()).unwrap();
//! let t = outcome.stage_release_time_s().unwrap();
//! assert!(t > 0.08 && t < 0.12);
//! ```

pub mod capacitor;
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
    ENERGY_STOP_FRACTION, EnergySplit, FuseEnd, FuseOutcome, FuseStatus, MAX_CELL_STEPS,
    SolverOptions, ThermalModel, Traces, WireOutcome, release,
};
