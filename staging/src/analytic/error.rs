//! The one error type of the analytical framework, the exact references and the Monte Carlo.

use thiserror::Error;

/// Why a closed form, an exact reference or a Monte Carlo run could not give a number.
///
/// Each variant names the parameter, the offending value and what would have been accepted, so a
/// caller can show it to a user unchanged.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AnalyticError {
    /// A parameter or a count outside its accepted range (or not finite).
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
    /// The (time-averaged or remaining) spacecraft mass would be zero or negative: the stack as
    /// described cannot exist or the mass-averaging approximation breaks down.
    #[error(
        "{what} is {mass_kg:.4} kg with {stages} stages: the stack consumes the whole spacecraft (need a positive mass)"
    )]
    MassExhausted {
        /// Which mass went non-positive.
        what: &'static str,
        /// The mass value, kg.
        mass_kg: f64,
        /// Number of stages involved.
        stages: f64,
    },
    /// The requested Delta-V is more than the stack (or any number of such stages) can give.
    #[error(
        "target Delta-V {target_m_s} m/s is unreachable: at most {max_m_s} m/s with {stages} stages"
    )]
    Unreachable {
        /// The requested Delta-V, m/s.
        target_m_s: f64,
        /// The largest Delta-V available, m/s.
        max_m_s: f64,
        /// Stages that give the largest Delta-V.
        stages: u32,
    },
}

pub(crate) use crate::check::{finite, non_negative, positive};
