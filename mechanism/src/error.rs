//! Typed errors of the mechanism crate: each names the parameter, its value and the accepted range.

use thiserror::Error;

/// Everything that can go wrong building, reading or simulating a stack model.
#[derive(Debug, Error)]
pub enum MechanismError {
    /// A design or settings parameter is outside its accepted range.
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
    /// The MJCF text is not well-formed XML.
    #[error("MJCF `{file}`: malformed XML: {reason}")]
    Xml {
        /// File name (or `<string>`).
        file: String,
        /// The parser's message.
        reason: String,
    },
    /// A named element the simulator needs is absent from the MJCF.
    #[error("MJCF `{file}`: missing {kind} named `{name}` ({why})")]
    MissingElement {
        /// File name (or `<string>`).
        file: String,
        /// Element kind: body, site, geom, tendon, equality.
        kind: &'static str,
        /// The name looked for.
        name: String,
        /// What it is needed for.
        why: &'static str,
    },
    /// MuJoCo refused to load the model; its own message is passed through.
    #[error("MuJoCo could not load `{file}`: {message}")]
    MujocoLoad {
        /// File name (or `<string>`).
        file: String,
        /// MuJoCo's load error.
        message: String,
    },
    /// The simulation diverged (non-finite state).
    #[error("simulation diverged at t = {time_s} s (non-finite state in {engine})")]
    Diverged {
        /// Simulated time at detection, s.
        time_s: f64,
        /// Which engine: "MuJoCo" or "rapier".
        engine: &'static str,
    },
}

/// Check `lo <= value <= hi` (finite), else a [`MechanismError::OutOfRange`].
pub(crate) fn check_range(name: &str, value: f64, lo: f64, hi: f64) -> Result<(), MechanismError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(MechanismError::OutOfRange(units::OutOfRange::new(
            name.to_string(),
            value,
            format!("finite, in [{lo}, {hi}]"),
        )))
    }
}

/// Check `value > 0` (finite), else a [`MechanismError::OutOfRange`].
pub(crate) fn check_positive(name: &str, value: f64) -> Result<(), MechanismError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(MechanismError::OutOfRange(units::OutOfRange::new(
            name.to_string(),
            value,
            "finite and > 0".to_string(),
        )))
    }
}
