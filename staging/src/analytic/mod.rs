//! The analytical framework of the paper (eqs 1-29) and thesis ch. 3 (eqs 3.24-3.76): closed
//! forms for Delta-V, stages required, stage impulse, firing times, the Delta-V distribution,
//! success probability, hold-and-eject of a degraded stage and the escape specialisation.
//!
//! Every function names its equation. The exact references these approximations are judged
//! against are in [`crate::exact`].

pub mod delta_v;
pub mod distribution;
pub mod error;
pub mod escape;
pub mod firing_time;
pub mod hold_eject;
pub mod stack;
pub mod stages;

pub use delta_v::{
    delta_v, delta_v_no_fuel, delta_v_sum_no_fuel, delta_v_with_fuel, mass_average, total_fuel,
};
pub use distribution::{
    DeltaVDistribution, cutoff_delta_v, delta_v_distribution, normal_cdf, success_probability,
};
pub use error::AnalyticError;
pub use escape::{
    Pointing, WIESEL_SCALE_FACTOR, acceleration_ratio, circular_velocity, escape_delta_v,
    escape_firing_time_ratio, escape_stage_impulse, escape_stages_required, escape_time,
    scale_factor_from_escape_time, stack_escape_delta_v,
};
pub use firing_time::{
    firing_time_ratio, firing_time_ratio_no_fuel, firing_time_ratio_with_fuel, staged_time_no_fuel,
    staged_time_with_fuel, unstaged_time_no_fuel, unstaged_time_with_fuel,
};
pub use hold_eject::{Degradation, HoldDecision, HoldRegime, hold_and_eject};
pub use stack::{G0, HOUR, MassAverage, StageStack};
pub use stages::{
    StagesRequired, lifetime_required, stage_impulse_required, stage_impulse_required_for,
    stage_impulse_required_no_fuel, stages_required, stages_required_no_fuel,
    stages_required_with_fuel, thrust_required,
};
