//! On-board predictions from the current state: Delta-V capacity of the remaining stages and the
//! probability of reaching the mission Delta-V (paper eqs 13-16).

use super::params::Parameters;
use crate::analytic::normal_cdf;

/// What the remaining stages can still give.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    /// Expected further Delta-V, m/s.
    pub delta_v_capacity: f64,
    /// Standard deviation of the further Delta-V from the lifetimes of the active stage and the
    /// unfired ones, m/s (paper eq 15 with each stage at its own mass).
    pub delta_v_sigma: f64,
}

/// Further Delta-V of the active stage (m/s) from mass `mass` (kg): it fires its remaining mean
/// life `active_life` (s) at `zeta F` or until its fuel `active_fuel` (kg) is gone (rocket
/// equation, paper eq 4). Zero without an active stage (`None`: charging, fusing, exhausted).
/// The capacity of the remaining stages is this plus [`unfired_stages`] from the mass once the
/// active stage (dry mass and unburnt fuel) is dropped ([`combine`]).
pub fn active_delta_v(
    p: &Parameters,
    mass: f64,
    active_fuel: Option<f64>,
    active_life: f64,
    zeta: f64,
) -> f64 {
    let Some(fuel) = active_fuel else {
        return 0.0;
    };
    let c = p.exhaust_velocity();
    let b = (zeta * p.thrust * active_life.max(0.0) / c).min(fuel);
    if b > 0.0 { c * (mass / (mass - b)).ln() } else { 0.0 }
}

/// What `unfired` stages give from mass `mass` (kg), each firing its mean life (paper eq 4 per
/// stage) and contributing its lifetime scatter (paper eq 15). It changes only at staging events,
/// so the model keeps it between them.
pub fn unfired_stages(p: &Parameters, mass: f64, unfired: u32) -> Prediction {
    let c = p.exhaust_velocity();
    let mut m = mass;
    let mut dv = 0.0;
    let mut var = 0.0;
    let burn = (p.thrust * p.lifetime / c).min(p.stage_fuel_mass);
    for _ in 0..unfired {
        if burn > 0.0 {
            dv += c * (m / (m - burn)).ln();
        }
        let s = p.thrust * p.lifetime_sigma / m;
        var += s * s;
        m -= p.stage_fuel_mass + p.stage_dry_mass;
    }
    Prediction { delta_v_capacity: dv, delta_v_sigma: var.sqrt() }
}

/// The active stage's lifetime scatter in Delta-V, m/s: paper eq 15's term `zeta F sigma_L / m`
/// at its ignition mass `ignition_mass` (kg) while it fires (its end is uncertain until it is
/// ejected, so the term holds until then and changes only at staging events); zero otherwise.
pub fn active_sigma(p: &Parameters, ignition_mass: f64, firing: bool, zeta: f64) -> f64 {
    if firing && ignition_mass > 0.0 {
        zeta * p.thrust * p.lifetime_sigma / ignition_mass
    } else {
        0.0
    }
}

/// The active arc's Delta-V and scatter (m/s) added to the unfired stages' prediction: means
/// add, independent lifetimes add their variances (paper eq 15).
pub fn combine(active_delta_v: f64, active_sigma: f64, unfired: &Prediction) -> Prediction {
    Prediction {
        delta_v_capacity: active_delta_v + unfired.delta_v_capacity,
        delta_v_sigma: active_sigma.hypot(unfired.delta_v_sigma),
    }
}

/// Probability that `achieved + N(capacity, sigma^2) >= target` (paper eq 16's success level).
pub fn success_probability(target: f64, achieved: f64, pred: &Prediction) -> f64 {
    let margin = achieved + pred.delta_v_capacity - target;
    if pred.delta_v_sigma > 0.0 {
        normal_cdf(margin / pred.delta_v_sigma)
    } else if margin >= 0.0 {
        1.0
    } else {
        0.0
    }
}
