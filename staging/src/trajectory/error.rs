//! Typed errors of the trajectory module.

/// What can go wrong setting up or propagating a trajectory.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrajectoryError {
    /// A parameter is outside its accepted range.
    #[error("{name} = {value} is out of range: expected {range}")]
    InvalidParameter {
        /// Field or parameter name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The accepted range, in words.
        range: &'static str,
    },
    /// The right-hand side became non-finite (e.g. the orbit reached r = 0).
    #[error("the equations of motion are not finite at t = {t} s")]
    NonFinite {
        /// Time (s).
        t: f64,
    },
    /// The step size underflowed.
    #[error("step size {h} s too small at t = {t} s")]
    StepSizeTooSmall {
        /// Time (s).
        t: f64,
        /// The step size (s).
        h: f64,
    },
    /// More steps than allowed.
    #[error("more than {steps} steps before t = {t} s")]
    TooManySteps {
        /// Time reached (s).
        t: f64,
        /// The step limit.
        steps: u64,
    },
    /// The Riccati solver did not converge or its residual is too large.
    #[error("Riccati equation not solved: {reason}")]
    Riccati {
        /// What failed.
        reason: &'static str,
    },
}

impl From<crate::check::OutOfRange> for TrajectoryError {
    fn from(e: crate::check::OutOfRange) -> Self {
        Self::InvalidParameter { name: e.name, value: e.value, range: e.expected }
    }
}

impl TrajectoryError {
    /// Shorthand for [`TrajectoryError::InvalidParameter`].
    pub(crate) fn invalid(name: &'static str, value: f64, range: &'static str) -> Self {
        Self::InvalidParameter { name, value, range }
    }
}
