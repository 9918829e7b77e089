//! Typed errors: every variant names the parameter, the value given and the accepted range.

use thiserror::Error;

/// Why a fuse computation could not be carried out.
///
/// "The wire does not fuse within the time limit" is **not** an error: it is a normal
/// [`crate::FuseOutcome`] with the peak temperature reached.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FuseError {
    /// A parameter or a count outside its accepted range (or not finite).
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
    /// A material name that is not in the table.
    #[error("unknown material `{name}`: expected one of {expected}")]
    UnknownMaterial {
        /// The name supplied.
        name: String,
        /// The accepted names, comma separated.
        expected: String,
    },
    /// A name for an enumerated option (topology, environment, model) that is not known.
    #[error("{field}: unknown value `{name}`: expected one of {expected}")]
    UnknownOption {
        /// Which option was being parsed.
        field: &'static str,
        /// The name supplied.
        name: String,
        /// The accepted names.
        expected: &'static str,
    },
    /// The transient needed more work than [`crate::transient::MAX_CELL_STEPS`] allows before
    /// its time limit (a fine 1-D model over a long limit): refused instead of running for hours.
    #[error(
        "the fuse transient stopped after {steps} steps at t = {time_s} s of its {time_limit_s} s \
         limit: more than the work limit of {cell_updates} cell updates; shorten the time limit \
         or use fewer cells"
    )]
    WorkLimit {
        /// Steps taken.
        steps: usize,
        /// The work limit, cell updates.
        cell_updates: u64,
        /// Simulated time reached, s.
        time_s: f64,
        /// The time limit asked, s.
        time_limit_s: f64,
    },
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, FuseError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FuseError::OutOfRange(units::OutOfRange::new(field, value, "finite and > 0")))
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64, FuseError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(FuseError::OutOfRange(units::OutOfRange::new(field, value, "finite and >= 0")))
    }
}
