//! Typed errors of the vibration crate: each names the parameter, the offending value and the
//! accepted range, so bad input is reported, never a panic.

use thiserror::Error;

/// Everything that can go wrong building or solving a stack model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum VibrationError {
    /// A parameter or a count outside its accepted range (or not finite).
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
    /// Two lists that must match in length do not.
    #[error("{name} has {len} entries, expected {expected} (one per stage)")]
    LengthMismatch {
        /// Name of the list.
        name: &'static str,
        /// Its length.
        len: usize,
        /// The required length.
        expected: usize,
    },
    /// A PSD table is not usable (row index and reason).
    #[error("PSD table row {row}: {reason}")]
    PsdTable {
        /// Zero-based row index of the offending breakpoint.
        row: usize,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The requested analysis needs a boundary condition the chain does not have.
    #[error("{analysis} needs a fixed base (stack on a rigid spacecraft); the chain is {boundary}")]
    NeedsFixedBase {
        /// The analysis that was asked for.
        analysis: &'static str,
        /// The chain's boundary condition, in words.
        boundary: &'static str,
    },
    /// The mass matrix is not positive definite (cannot happen for validated positive masses;
    /// kept so the solver never panics).
    #[error("mass matrix is not positive definite")]
    MassNotPositiveDefinite,
}
