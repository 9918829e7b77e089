//! The one error type of the analytical framework, the exact references and the Monte Carlo.

use thiserror::Error;

/// Why a closed form, an exact reference or a Monte Carlo run could not give a number.
///
/// Each variant names the parameter, the offending value and what would have been accepted, so a
/// caller can show it to a user unchanged.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AnalyticError {
    /// A parameter is outside its physical range (or not finite).
    #[error("{name} = {value} is out of range: expected {expected}")]
    OutOfRange {
        /// Parameter name, with its unit.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The accepted range, in words.
        expected: &'static str,
    },
    /// A count (stages, samples, a stage index) is outside its range.
    #[error("{name} = {value} is out of range: expected {expected}")]
    CountOutOfRange {
        /// Parameter name.
        name: &'static str,
        /// The value given.
        value: u64,
        /// The accepted range, in words.
        expected: String,
    },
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

impl From<crate::check::OutOfRange> for AnalyticError {
    fn from(e: crate::check::OutOfRange) -> Self {
        AnalyticError::OutOfRange { name: e.name, value: e.value, expected: e.expected }
    }
}
