//! The one definition of the mission's success probability, shared by `mission`, the report,
//! `simulate` and the FMU's `successProbability` output at t = 0.
//!
//! Definition: the exact probability that the design's loaded stages reach the mission Delta-V
//! ([`staging::success`]): each stage fires until its normal lifetime ends or its tank runs dry
//! and is ejected with what it did not burn, so each stage's Delta-V depends on its own lifetime
//! only; the stages' laws are convolved on a lattice (error of second order in its step, the
//! estimate stated beside the number). It is computed by the time-domain model's own prediction
//! functions ([`staging::model::predictions`]) on [`Design::model_parameters`], so the FMU reports
//! the same number at t = 0 by construction. Paper eqs 14-16 (a normal law with the eq 5 mass
//! average, which ignores that a tank of one lifetime censors every longer lifetime) are
//! reported beside it, labelled as the paper's approximation.

use crate::design::Design;
use crate::error::DesignError;
use serde::Serialize;
use staging::analytic::{self, MassAverage};
use staging::model::predictions;
use staging::success::Law;

/// The success probability and the distribution behind it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Success {
    /// Which model the probability comes from (module docs).
    pub definition: &'static str,
    /// Stages the probability counts: the design's, or 1 when its capacitor releases none.
    pub stages: u32,
    /// Mean Delta-V of the stack's exact law, m/s.
    pub delta_v_mean_m_s: f64,
    /// Standard deviation of the stack's exact law, m/s.
    pub delta_v_sigma_m_s: f64,
    /// Mission Delta-V, m/s.
    pub delta_v_target_m_s: f64,
    /// `P(Delta-V >= target)`, exact law of the loaded stages.
    pub probability: f64,
    /// Numerical error estimate of `probability`: the change when the lattice step is halved,
    /// plus the probability dropped with the lifetime tails beyond 8 sigma.
    pub probability_error_estimate: f64,
    /// Lattice step of the convolution, m/s.
    pub lattice_step_m_s: f64,
    /// Lifetime-spread sigmas the design must cover (paper eq 16).
    pub sigmas: f64,
    /// Delta-V the stack reaches with probability `Phi(sigmas)` (the exact law's quantile),
    /// m/s; `None` when that is zero (more than `1 - Phi(sigmas)` of the outcomes give nothing).
    pub cutoff_delta_v_m_s: Option<f64>,
    /// `Phi(sigmas)`.
    pub cutoff_probability: f64,
    /// Paper eqs 14-15 (eq 5 mass average with fuel): mean, m/s.
    pub eq14_mean_m_s: f64,
    /// Paper eq 15 with the eq 5 mass average: standard deviation, m/s.
    pub eq15_sigma_m_s: f64,
    /// Paper eq 16 with eqs 14-15: the paper's normal approximation of the probability.
    pub eq16_probability: f64,
    /// Whether the exact law is markedly narrower than eq 15 (sigma below 95 % of it): stages
    /// that outlive their tanks stop, so the normal law's upside is not there.
    pub narrower_than_eq15: bool,
}

/// The text of the definition, stored with every result.
pub const DEFINITION: &str = "exact law of the loaded stages: each fires to its normal lifetime (truncated at 0) or its empty tank and leaves with its unburnt fuel, the stages' Delta-Vs convolved on a lattice; P(Delta-V >= target); the time-domain model's (and FMU's) prediction at t = 0";

/// The success probability of the design (module docs).
///
/// # Errors
/// When paper eqs 14-15 reject the stack.
pub fn success(d: &Design) -> Result<Success, DesignError> {
    success_of(d, d.stack.count)
}

/// [`success`] with only the first `flying` stages of the stack able to fire (a capacitor that
/// releases no stage leaves stage 1 alone: `flying` = 1).
///
/// # Errors
/// When paper eqs 14-15 reject the stack.
pub fn success_of(d: &Design, flying: u32) -> Result<Success, DesignError> {
    let mut p = d.model_parameters();
    p.stage_count = flying.clamp(1, p.stage_count);
    let m0 = p.initial_mass;
    let target = d.mission.delta_v_target_m_s;
    let sigmas = d.mission.success_sigmas;
    let probability = probability_at_start(&p);
    // Stage 1 about to fire, the others unfired, as the model predicts at t = 0.
    let active = predictions::active_burn(&p, m0, 0.0, p.stage_fuel_mass, f64::INFINITY, 1.0);
    let dropped = m0 - (p.stage_fuel_mass + p.stage_dry_mass);
    let rest = p.stage_count - 1;
    let step = predictions::lattice_step(&p);
    // The same law at half the steps: the error estimate, the moments and the cutoff.
    let active_law = Law::stage(&active, 0.5 * step);
    let fine = active_law.convolve(&predictions::unfired_law(&p, dropped, rest, 0.5 * step));
    let (mean, sigma) = fine.fine.moments();
    let cutoff_probability = analytic::normal_cdf(sigmas);
    // Paper eqs 14-16 take each stage as it burns (the design's stack unless its tank differs
    // from F L / c).
    let stack = d.stage_stack_with(p.stage_count).as_burned();
    let eq = analytic::delta_v_distribution(&stack, MassAverage::WithFuel)?;
    Ok(Success {
        definition: DEFINITION,
        stages: p.stage_count,
        delta_v_mean_m_s: mean,
        delta_v_sigma_m_s: sigma,
        delta_v_target_m_s: target,
        probability,
        probability_error_estimate: (probability - fine.at_least(target)).abs() + fine.fine.dropped,
        lattice_step_m_s: step,
        sigmas,
        cutoff_delta_v_m_s: Some(quantile(&fine, cutoff_probability)).filter(|c| *c > 0.0),
        cutoff_probability,
        eq14_mean_m_s: eq.mean,
        eq15_sigma_m_s: eq.std_dev,
        eq16_probability: analytic::success_probability(&stack, MassAverage::WithFuel, target)?,
        narrower_than_eq15: sigma < 0.95 * eq.std_dev,
    })
}

/// The success probability at t = 0 of the model with parameters `p`: stage 1 about to fire,
/// the others unfired (exactly the model's `successProbability` output then).
pub fn probability_at_start(p: &staging::model::Parameters) -> f64 {
    let m0 = p.initial_mass;
    let active = predictions::active_burn(p, m0, 0.0, p.stage_fuel_mass, f64::INFINITY, 1.0);
    let dropped = m0 - (p.stage_fuel_mass + p.stage_dry_mass);
    let step = predictions::lattice_step(p);
    predictions::success_probability(
        p.delta_v_target,
        0.0,
        Some(&active),
        &predictions::unfired_law(p, dropped, p.stage_count - 1, step),
    )
}

/// The Delta-V `x` the law reaches with probability `p`: `P(Delta-V >= x) = p`, by bisection on
/// the law's continuous survival function, m/s.
fn quantile(law: &Law, p: f64) -> f64 {
    let top = &law.coarse;
    let (mut lo, mut hi) = (0.0_f64.min(top.top_m_s), top.top_m_s + top.step_m_s);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if law.at_least(mid) >= p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-9 * hi.abs().max(1.0) {
            break;
        }
    }
    lo
}
