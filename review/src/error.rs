//! Typed errors of the design resolution and the analyses.

use crate::scenario::Problem;

/// Why a scenario could not be resolved into a design, or an analysis could not run on it.
#[derive(Debug, thiserror::Error)]
pub enum DesignError {
    /// Values that do not make a design together; each problem names the key, the value and
    /// what is accepted.
    #[error("{}", problems_text(.0))]
    Invalid(Vec<Problem>),
    /// A closed form or exact reference of the analytical framework rejected the values.
    #[error(transparent)]
    Analytic(#[from] staging::analytic::AnalyticError),
    /// The stack sizing rejected the values.
    #[error(transparent)]
    Sizing(#[from] staging::sizing::SizingError),
    /// The stage-timing optimum rejected the values.
    #[error(transparent)]
    Timing(#[from] staging::timing::TimingError),
    /// The margins budget rejected the values.
    #[error(transparent)]
    Margins(#[from] staging::margins::MarginsError),
    /// The time-domain model (the FMU's) rejected the values or stopped.
    #[error(transparent)]
    Model(#[from] staging::model::ModelError),
    /// The trajectory propagation failed.
    #[error(transparent)]
    Trajectory(#[from] staging::trajectory::TrajectoryError),
    /// The fuse-wire model rejected the values.
    #[error(transparent)]
    Fuse(#[from] thermal_fuse::FuseError),
    /// The vibration model rejected the values.
    #[error(transparent)]
    Vibration(#[from] vibration::VibrationError),
    /// The mechanism model (MJCF, MuJoCo, rapier) rejected the values.
    #[error(transparent)]
    Mechanism(#[from] mechanism::MechanismError),
    /// An analysis option is outside its accepted range (named, with the value and the range).
    #[error("{name} = {value}: {accepted}")]
    Option {
        /// The option, as the user writes it (`--step-h`).
        name: &'static str,
        /// The value given.
        value: String,
        /// What is accepted.
        accepted: String,
    },
}

fn problems_text(problems: &[Problem]) -> String {
    let mut s = format!("{} problem(s):", problems.len());
    for p in problems {
        s.push_str(&format!("\n  - {p}"));
    }
    s
}
