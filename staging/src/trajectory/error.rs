//! Typed errors of the trajectory module.

/// What can go wrong setting up or propagating a trajectory.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrajectoryError {
    /// A parameter or a count outside its accepted range (or not finite).
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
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
    /// A model-predictive-control horizon problem has no solution.
    #[error("MPC horizon problem at t = {t} s not solved: {reason}")]
    Mpc {
        /// Time (s).
        t: f64,
        /// What failed.
        reason: &'static str,
    },
}

impl TrajectoryError {
    /// Shorthand for [`TrajectoryError::OutOfRange`].
    pub(crate) fn invalid(name: &'static str, value: f64, range: &'static str) -> Self {
        Self::OutOfRange(units::OutOfRange::new(name, value, range))
    }
}
