//! The one definition of the mission's success probability, shared by `mission`, the report,
//! `simulate` and the FMU's `successProbability` output at t = 0.
//!
//! Definition: the further Delta-V of the stack is normal with mean = the exact rocket equation
//! per stage (each stage fires its mean lifetime or until its loaded fuel is gone, dry mass and
//! unburnt fuel dropped) and standard deviation from paper eq 15 with each stage at its own mass
//! (`sigma_i = F sigma_L / m_i`); the success probability is `P(Delta-V >= target)` (paper eq 16's
//! success level). It is computed by the time-domain model's own prediction functions
//! ([`staging::model::predictions`]) on [`Design::model_parameters`], so the FMU reports the
//! same number at t = 0 by construction. Paper eqs 14-15 with the eq 5 mass average (a closed-form
//! approximation of the same distribution) are reported beside it, labelled as such.

use crate::design::Design;
use crate::error::DesignError;
use serde::Serialize;
use staging::analytic::{self, MassAverage};
use staging::model::predictions;

/// The success probability and the distribution behind it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Success {
    /// Which model the probability comes from (module docs).
    pub definition: &'static str,
    /// Mean Delta-V of the stack, m/s (exact rocket equation per stage).
    pub delta_v_mean_m_s: f64,
    /// Standard deviation of the Delta-V, m/s (paper eq 15, per-stage masses).
    pub delta_v_sigma_m_s: f64,
    /// Mission Delta-V, m/s.
    pub delta_v_target_m_s: f64,
    /// `P(Delta-V >= target)`.
    pub probability: f64,
    /// Lifetime-spread sigmas the design must cover (paper eq 16).
    pub sigmas: f64,
    /// Delta-V reached with probability `Phi(sigmas)`: mean - sigmas x sigma, m/s; `None` when
    /// that is below zero (the normal model then puts more than `1 - Phi(sigmas)` of the
    /// outcomes at a negative Delta-V, which no stack delivers: there is no such cutoff). The
    /// design resolution keeps sigma_L at most a third of the mean lifetime, but fuel-limited
    /// stages or many sigmas can still get there.
    pub cutoff_delta_v_m_s: Option<f64>,
    /// `Phi(sigmas)`.
    pub cutoff_probability: f64,
    /// Paper eqs 14-15 (eq 5 mass average with fuel): mean, m/s.
    pub eq14_mean_m_s: f64,
    /// Paper eq 15 with the eq 5 mass average: standard deviation, m/s.
    pub eq15_sigma_m_s: f64,
    /// Paper eq 16 with eqs 14-15: probability.
    pub eq16_probability: f64,
}

/// The text of the definition, stored with every result.
pub const DEFINITION: &str = "normal Delta-V: mean = exact rocket equation per stage (mean lifetimes, loaded fuel), sigma = paper eq 15 with each stage's own mass; P(Delta-V >= target); the time-domain model's (and FMU's) prediction at t = 0";

/// The success probability of the design (module docs).
///
/// # Errors
/// When paper eqs 14-15 reject the stack.
pub fn success(d: &Design) -> Result<Success, DesignError> {
    let p = d.model_parameters();
    let m0 = p.initial_mass;
    let active = predictions::active_delta_v(&p, m0, Some(p.stage_fuel_mass), p.lifetime, 1.0);
    let dropped = m0 - (p.stage_fuel_mass + p.stage_dry_mass);
    let unfired = predictions::unfired_stages(&p, dropped, p.stage_count - 1);
    let active_sigma = predictions::active_sigma(&p, m0, true, 1.0);
    let pred = predictions::combine(active, active_sigma, &unfired);
    let target = d.mission.delta_v_target_m_s;
    let sigmas = d.mission.success_sigmas;
    // Paper eqs 14-16 take each stage as it burns (the design's stack unless its tank differs
    // from F L / c).
    let stack = d.stage_stack().as_burned();
    let eq = analytic::delta_v_distribution(&stack, MassAverage::WithFuel)?;
    Ok(Success {
        definition: DEFINITION,
        delta_v_mean_m_s: pred.delta_v_capacity,
        delta_v_sigma_m_s: pred.delta_v_sigma,
        delta_v_target_m_s: target,
        probability: predictions::success_probability(target, 0.0, &pred),
        sigmas,
        cutoff_delta_v_m_s: Some(pred.delta_v_capacity - sigmas * pred.delta_v_sigma)
            .filter(|c| *c >= 0.0),
        cutoff_probability: analytic::normal_cdf(sigmas),
        eq14_mean_m_s: eq.mean,
        eq15_sigma_m_s: eq.std_dev,
        eq16_probability: analytic::success_probability(&stack, MassAverage::WithFuel, target)?,
    })
}
