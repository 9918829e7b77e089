//! Exact references the closed forms of [`crate::analytic`] are judged against: the rocket
//! equation per stage with the mass dropped at each ejection, the numerical stage count, and the
//! time-propagated firing time to a target Delta-V with its staging events (paper sections II-IV:
//! "true Delta-V as defined by the rocket equation", "numerical solution", "propagating the
//! acceleration ... accounting for fuel mass depletion and staging events").

use crate::analytic::error::{non_negative, positive};
use crate::analytic::{AnalyticError, StageStack};

/// How fuel depletion is modelled in the exact references and the Monte Carlo.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum FuelModel {
    /// No fuel depletion: the mass drops only by `m_s` at each ejection, `dV_i = F t_i / m_i`
    /// (paper eq 1, eq 12 and the hold-and-eject Monte Carlo of paper Fig 9).
    Neglected,
    /// Each stage carries exactly the fuel it burns, `F t_i / c` for its actual firing time
    /// `t_i`, so its tank never limits it; `dV_i = c ln(m_i / (m_i - F t_i / c))`, then the dry
    /// mass `m_s` is dropped (paper Fig 4 and the Monte Carlo of paper Fig 8).
    Burned,
    /// Each stage carries its loaded fuel (the scenario's `stages.fuel_mass_kg`, or what one
    /// lifetime burns); it fires until its lifetime ends or its fuel
    /// is exhausted, whichever comes first, and drops its dry mass and any unburnt fuel.
    Loaded,
}

/// One stage's firing: mass at ignition, burn, Delta-V, mass left after ejection.
#[derive(Debug, Clone, Copy, PartialEq)]
struct StageBurn {
    delta_v: f64,
    mass_after_ejection: f64,
}

/// Rocket equation for one stage of the stack starting at mass `m` (kg), asked to fire for `t`
/// seconds at thrust `thrust_factor * F`.
fn burn(
    stack: &StageStack,
    m: f64,
    t: f64,
    thrust_factor: f64,
    model: FuelModel,
) -> Result<StageBurn, AnalyticError> {
    let f = stack.thrust * thrust_factor;
    let c = stack.exhaust_velocity();
    let (delta_v, m_end, dropped) = match model {
        FuelModel::Neglected => (f * t / m, m, stack.stage_dry_mass),
        FuelModel::Burned => {
            let b = f * t / c;
            (c * (m / (m - b)).ln(), m - b, stack.stage_dry_mass)
        }
        FuelModel::Loaded => {
            let b = (f * t / c).min(stack.fuel_per_stage);
            (c * (m / (m - b)).ln(), m - b, stack.stage_dry_mass + stack.fuel_per_stage - b)
        }
    };
    if !(m_end > 0.0 && delta_v.is_finite()) {
        return Err(AnalyticError::MassExhausted {
            what: "spacecraft mass at the end of a burn",
            mass_kg: m_end,
            stages: f64::from(stack.stages),
        });
    }
    Ok(StageBurn { delta_v, mass_after_ejection: m_end - dropped })
}

/// Exact Delta-V of the stack with every stage fired for its mean lifetime `L`, m/s: the rocket
/// equation per stage, dry mass (and, for [`FuelModel::Loaded`], unburnt fuel) dropped at each
/// ejection. With [`FuelModel::Neglected`] this is paper eq 1.
pub fn delta_v(stack: &StageStack, model: FuelModel) -> Result<f64, AnalyticError> {
    stack.validate_with_stages()?;
    let mut m = stack.initial_mass;
    let mut dv = 0.0;
    for _ in 0..stack.stages {
        let b = burn(stack, m, stack.lifetime, 1.0, model)?;
        dv += b.delta_v;
        m = b.mass_after_ejection;
    }
    Ok(dv)
}

/// Exact Delta-V when stage `i` fires for `firing_times[i]` seconds (one entry per stage, any
/// number of stages; `stack.stages` is not used), m/s. The mass model is `model`; paper eq 12 is
/// the mass-averaged approximation of this sum.
pub fn delta_v_for_firing_times(
    stack: &StageStack,
    firing_times: &[f64],
    model: FuelModel,
) -> Result<f64, AnalyticError> {
    stack.validate()?;
    let mut m = stack.initial_mass;
    let mut dv = 0.0;
    for &t in firing_times {
        non_negative("firing time (s)", t)?;
        let b = burn(stack, m, t, 1.0, model)?;
        dv += b.delta_v;
        m = b.mass_after_ejection;
    }
    Ok(dv)
}

/// Mass each stage takes out of `m0`, kg: dry mass plus the fuel it carries under `model`.
fn stage_wet_mass(stack: &StageStack, model: FuelModel) -> f64 {
    stack.stage_dry_mass
        + match model {
            FuelModel::Neglected => 0.0,
            FuelModel::Burned => stack.fuel_burned_per_stage(),
            FuelModel::Loaded => stack.fuel_per_stage,
        }
}

/// Upper bound on the stages the numerical searches try (massless stages never run out).
pub const MAX_STAGES: u32 = 1_000_000;

/// Largest number of stages that fits on the spacecraft: `k (m_s + fuel) < m0` (a positive
/// mass is left once all are spent), at most [`MAX_STAGES`].
fn max_stages(stack: &StageStack, model: FuelModel) -> u32 {
    let wet = stage_wet_mass(stack, model);
    if wet <= 0.0 {
        return MAX_STAGES;
    }
    let k = (stack.initial_mass / wet).ceil() - 1.0;
    k.clamp(0.0, f64::from(MAX_STAGES)) as u32
}

/// Numerical stage count: the smallest number of stages, each fired for its mean lifetime, whose
/// exact Delta-V reaches `target_delta_v` (paper Fig 5: "incrementally increasing the number of
/// stages until the Delta-V of the system is above the desired Delta-V"). `stack.stages` is not
/// used. Errors with the largest achievable Delta-V when the stages that fit on the spacecraft
/// cannot reach the target.
pub fn stages_required(
    stack: &StageStack,
    target_delta_v: f64,
    model: FuelModel,
) -> Result<u32, AnalyticError> {
    stack.validate()?;
    positive("target_delta_v (m/s)", target_delta_v)?;
    let limit = max_stages(stack, model);
    let mut m = stack.initial_mass;
    let mut dv = 0.0;
    for k in 1..=limit {
        let b = burn(stack, m, stack.lifetime, 1.0, model)?;
        dv += b.delta_v;
        m = b.mass_after_ejection;
        if dv >= target_delta_v {
            return Ok(k);
        }
    }
    Err(AnalyticError::Unreachable { target_m_s: target_delta_v, max_m_s: dv, stages: limit })
}

/// Result of propagating the staged system in time until it reaches a target Delta-V.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StagedFiring {
    /// Total firing time, s (paper eq 10 approximates it).
    pub total_time: f64,
    /// Firing time of each stage used, s; all but the last equal the stage's burn duration.
    pub stage_times: Vec<f64>,
    /// Spacecraft mass when the target is reached, kg.
    pub final_mass: f64,
}

impl StagedFiring {
    /// Number of stages fired (the last one possibly partially).
    pub fn stages_used(&self) -> u32 {
        self.stage_times.len() as u32
    }
}

/// Time-propagated firing time to `target_delta_v` (m/s): stages fire one after another at
/// thrust `F`, each until its lifetime ends (or, for [`FuelModel::Loaded`], its fuel runs out),
/// then its dry mass (and unburnt fuel) is dropped at the staging event; the propagation stops
/// at the instant the Delta-V reaches the target. Between events the mass falls linearly at
/// `F / c`, so each arc is integrated in closed form (rocket equation) and every event time is
/// exact. As many stages are used as needed (`stack.stages` is not used); errors if the stages
/// that fit on the spacecraft are not enough.
pub fn firing_time_to_delta_v(
    stack: &StageStack,
    target_delta_v: f64,
    model: FuelModel,
) -> Result<StagedFiring, AnalyticError> {
    stack.validate()?;
    positive("target_delta_v (m/s)", target_delta_v)?;
    let c = stack.exhaust_velocity();
    let f = stack.thrust;
    let limit = max_stages(stack, model);
    let burn_duration = match model {
        FuelModel::Loaded => stack.lifetime.min(stack.fuel_per_stage * c / f),
        _ => stack.lifetime,
    };
    let mut m = stack.initial_mass;
    let mut dv = 0.0;
    let mut times = Vec::new();
    for _ in 0..limit {
        let b = burn(stack, m, burn_duration, 1.0, model)?;
        if dv + b.delta_v >= target_delta_v {
            let need = target_delta_v - dv;
            let t = match model {
                FuelModel::Neglected => need * m / f,
                _ => m * c / f * -(-need / c).exp_m1(),
            };
            let final_mass = match model {
                FuelModel::Neglected => m,
                _ => m - f * t / c,
            };
            times.push(t);
            return Ok(StagedFiring {
                total_time: times.iter().sum(),
                stage_times: times,
                final_mass,
            });
        }
        dv += b.delta_v;
        m = b.mass_after_ejection;
        times.push(burn_duration);
    }
    Err(AnalyticError::Unreachable { target_m_s: target_delta_v, max_m_s: dv, stages: limit })
}

/// Exact un-staged firing time to `target_delta_v`: one thruster of unlimited life on mass `m0`,
/// `T_u = m0 c / F (1 - exp(-dV/c))` with fuel (paper eq 9) or `dV m0 / F` without (thesis eq
/// 3.48) — both are exact for an un-staged system.
pub fn unstaged_firing_time(
    stack: &StageStack,
    target_delta_v: f64,
    model: FuelModel,
) -> Result<f64, AnalyticError> {
    match model {
        FuelModel::Neglected => crate::analytic::unstaged_time_no_fuel(stack, target_delta_v),
        _ => crate::analytic::unstaged_time_with_fuel(stack, target_delta_v),
    }
}
