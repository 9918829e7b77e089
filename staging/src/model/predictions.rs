//! On-board predictions from the current state: the Delta-V capacity of the remaining stages at
//! their mean lifetimes (paper eq 4 per stage) and the exact probability of reaching the mission
//! Delta-V with the loaded stages' lifetime spread ([`crate::success`]; paper eqs 14-16 are its
//! normal approximation).

use super::params::Parameters;
use crate::success::{self, Law, StageBurn};

/// Further Delta-V of the active stage (m/s) from mass `mass` (kg): it fires its remaining mean
/// life `active_life` (s) at `zeta F` or until its fuel `active_fuel` (kg) is gone (rocket
/// equation, paper eq 4). Zero without an active stage (`None`: charging, fusing, exhausted).
/// The capacity of the remaining stages is this plus [`unfired_capacity`] from the mass once the
/// active stage (dry mass and unburnt fuel) is dropped.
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

/// What `unfired` stages give from mass `mass` (kg), each firing its mean life or until its tank
/// is empty (paper eq 4 per stage), m/s.
pub fn unfired_capacity(p: &Parameters, mass: f64, unfired: u32) -> f64 {
    unfired_burns(p, mass, unfired)
        .iter()
        .map(|s| {
            let b = s.mass_flow_kg_s * s.lifetime_s.min(s.cap_s);
            if b > 0.0 { s.exhaust_velocity_m_s * (s.mass_kg / (s.mass_kg - b)).ln() } else { 0.0 }
        })
        .sum()
}

/// The burns of `unfired` stages from mass `mass` (kg): each at full thrust, to its lifetime or
/// its empty tank, ejected with what it did not burn (so the next ignites one loaded stage
/// lighter whatever the lifetimes were).
pub fn unfired_burns(p: &Parameters, mass: f64, unfired: u32) -> Vec<StageBurn> {
    let c = p.exhaust_velocity();
    let flow = p.thrust / c;
    let cap = if flow > 0.0 { p.stage_fuel_mass / flow } else { f64::INFINITY };
    let mut m = mass;
    (0..unfired)
        .map(|_| {
            let s = StageBurn {
                mass_kg: m,
                mass_flow_kg_s: flow,
                exhaust_velocity_m_s: c,
                lifetime_s: p.lifetime,
                lifetime_sigma_s: p.lifetime_sigma,
                fired_s: 0.0,
                cap_s: cap,
            };
            m -= p.stage_fuel_mass + p.stage_dry_mass;
            s
        })
        .collect()
}

/// The active stage's remaining burn from mass `mass` (kg) after `fired` (s) of firing, with
/// `fuel` (kg) left, at `zeta F`, until its lifetime (conditional on having lasted `fired`), its
/// empty tank or `planned_end` (s, the policy's planned end of firing), whichever is first.
pub fn active_burn(
    p: &Parameters,
    mass: f64,
    fired: f64,
    fuel: f64,
    planned_end: f64,
    zeta: f64,
) -> StageBurn {
    let c = p.exhaust_velocity();
    let flow = zeta * p.thrust / c;
    let tank = if flow > 0.0 { fired + fuel.max(0.0) / flow } else { f64::INFINITY };
    StageBurn {
        mass_kg: mass,
        mass_flow_kg_s: flow,
        exhaust_velocity_m_s: c,
        lifetime_s: p.lifetime,
        lifetime_sigma_s: p.lifetime_sigma,
        fired_s: fired,
        cap_s: tank.min(planned_end),
    }
}

/// The lattice step of the design's success law (m/s), fixed by the parameters: the stack as it
/// starts (stage 1 to fire, every stage loaded) sets it, so every prediction of a run, and the
/// review's number at t = 0, uses the same lattice.
pub fn lattice_step(p: &Parameters) -> f64 {
    success::lattice_step(&unfired_burns(p, p.initial_mass, p.stage_count))
}

/// The success law of `unfired` stages from mass `mass` (kg) on the step `step` (m/s). It
/// changes only at staging events, so the model keeps it between them.
pub fn unfired_law(p: &Parameters, mass: f64, unfired: u32, step: f64) -> Law {
    Law::stack(&unfired_burns(p, mass, unfired), step)
}

/// `P(achieved + active stage + unfired stages >= target)`: the exact success probability from
/// the current state ([`crate::success`]); `active` is `None` while no stage fires.
pub fn success_probability(
    target: f64,
    achieved: f64,
    active: Option<&StageBurn>,
    unfired: &Law,
) -> f64 {
    let step = unfired.coarse.step_m_s;
    let active = match active {
        Some(b) => Law::stage(b, step),
        None => Law::point(0.0, step),
    };
    success::probability(target, achieved, &active, unfired)
}
