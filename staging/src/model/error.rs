//! The model's error type.

use thiserror::Error;

/// Why the model could not be built, take an input or advance.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// A parameter (FMU name) is outside its accepted range, or a combination is impossible.
    #[error("parameter {name} = {value} is out of range: expected {range}")]
    Parameter {
        /// FMU variable name, e.g. `stage.count`.
        name: &'static str,
        /// The value given (SI units; counts and enumerations as numbers).
        value: f64,
        /// The accepted range, in words.
        range: &'static str,
    },
    /// An input (FMU name) is NaN, infinite or outside its range.
    #[error("input {name} = {value} is out of range: expected {range}")]
    Input {
        /// FMU variable name, e.g. `throttle`.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The accepted range, in words.
        range: &'static str,
    },
    /// `step(t, dt)` was called with a time that is not the model's time, or a bad `dt`.
    #[error("step {name} = {value} is invalid: expected {range}")]
    Step {
        /// `t` or `dt`.
        name: &'static str,
        /// The value given, s.
        value: f64,
        /// What was expected.
        range: String,
    },
    /// The capacitor cannot fuse the wires of a stage (thermal-fuse says "not fused").
    #[error(
        "the staging circuit does not fuse: {wires} x {material} wire(s) on {capacitance_f} F / {esr_ohm} Ohm at {voltage_v} V release no stage within the 5 s limit"
    )]
    DoesNotFuse {
        /// Material id.
        material: &'static str,
        /// Wires per stage.
        wires: u32,
        /// Capacitance, F.
        capacitance_f: f64,
        /// ESR, Ohm.
        esr_ohm: f64,
        /// Charge voltage, V.
        voltage_v: f64,
    },
    /// thermal-fuse rejected the circuit or the charge.
    #[error("staging circuit: {0}")]
    Fuse(#[from] thermal_fuse::FuseError),
    /// The embedded orbit integrator failed.
    #[error("embedded orbit: {0}")]
    Orbit(#[from] crate::trajectory::TrajectoryError),
}
