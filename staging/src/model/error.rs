//! The model's error type.

use thiserror::Error;

/// Why the model could not be built, take an input or advance.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// A parameter (FMU name) is outside its accepted range, or a combination is impossible.
    #[error("parameter {0}")]
    Parameter(units::OutOfRange),
    /// An input (FMU name) is NaN, infinite or outside its range.
    #[error("input {0}")]
    Input(units::OutOfRange),
    /// `step(t, dt)` was called with a time that is not the model's time, or a bad `dt`.
    #[error("step {0}")]
    Step(units::OutOfRange),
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
    /// More than one fuse wire per stage in series: the first wire to melt opens the string, so
    /// the others never melt and the stage stays attached. (thermal-fuse's ideal transient melts
    /// identical wires in the same instant; real wires differ, and any difference leaves all but
    /// one intact. Uneven wires it reports as [`ModelError::PartialRelease`].)
    #[error(
        "the staging circuit releases no stage: {wires} fuse wires in series (staging.wireTopology = series): the first wire to melt opens the circuit, so the others never melt; use parallel wiring or one wire per stage"
    )]
    SeriesString {
        /// Wires per stage (> 1).
        wires: u32,
    },
    /// thermal-fuse reports that some wires of a stage melt and others do not, so the stage
    /// stays attached.
    #[error(
        "the staging circuit releases no stage: only {released} of {wires} fuse wires melt ({topology} wiring): the discharge opens the circuit or is spent before the others melt"
    )]
    PartialRelease {
        /// `staging.wireTopology`.
        topology: thermal_fuse::Topology,
        /// Wires that melted.
        released: u32,
        /// Wires per stage.
        wires: u32,
    },
    /// Saved state words ([`crate::model::Model::save_state`]) that are not a state of a model
    /// with these parameters.
    #[error("saved model state rejected: {0}")]
    State(String),
    /// thermal-fuse rejected the circuit or the charge.
    #[error("staging circuit: {0}")]
    Fuse(#[from] thermal_fuse::FuseError),
    /// The embedded orbit integrator failed.
    #[error("embedded orbit: {0}")]
    Orbit(#[from] crate::trajectory::TrajectoryError),
}
