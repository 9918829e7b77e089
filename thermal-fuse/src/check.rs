//! Design check (thesis section 2.1.1): does this capacitor fuse these wires, do the wires hold
//! the stage, with what margins, how fast, and how far apart in time do the wires release?

use crate::design::Design;
use crate::error::{FuseError, positive};
use crate::survey::available_wire_energy;
use crate::transient::{FuseOutcome, SolverOptions, release};

/// What the stage asks of its wires.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Requirements {
    /// Load on the stage that all wires together must hold (preload plus launch load), N; the
    /// wires share it equally (they are mechanically in parallel whatever the electrical
    /// topology).
    pub stage_load_n: f64,
    /// Required ratio of breaking load to applied load per wire.
    pub load_safety_factor: f64,
}

/// Result of [`check`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DesignCheck {
    /// Load on each wire, N.
    pub load_per_wire_n: f64,
    /// Breaking load of the weakest wire, N.
    pub weakest_wire_holding_n: f64,
    /// `weakest holding / (safety factor x load per wire) - 1`: >= 0 means the wires hold.
    pub load_margin: f64,
    /// The wires hold the load with the required safety factor.
    pub holds: bool,
    /// Energy to melt every wire completely (tables + latent heat), J.
    pub required_energy_j: f64,
    /// Energy the capacitor can deliver into the wires on a full discharge with room-temperature
    /// resistances (ESR, harness and contacts in series), J.
    pub available_energy_j: f64,
    /// `available / required`: how many times over the capacitor could melt the wires.
    pub energy_margin: f64,
    /// The transient: per-wire release times, energy books, peak temperatures.
    pub outcome: FuseOutcome,
    /// Every wire released within the time limit.
    pub fuses: bool,
    /// Time at which the last wire released, s.
    pub release_time_s: Option<f64>,
    /// Time between first and last release, s.
    pub release_skew_s: Option<f64>,
    /// Energy left in the capacitor at the end, J.
    pub remaining_energy_j: f64,
}

/// Checks `design` against `requirements`, running the transient with `options`.
pub fn check(
    design: &Design,
    requirements: &Requirements,
    options: &SolverOptions,
) -> Result<DesignCheck, FuseError> {
    design.validate()?;
    positive("requirements.stage_load_n", requirements.stage_load_n)?;
    positive("requirements.load_safety_factor", requirements.load_safety_factor)?;
    let n = design.wires.len() as f64;
    let t0 = design.ambient_temperature_k;
    let load_per_wire_n = requirements.stage_load_n / n;
    let weakest = design.wires.iter().map(|w| w.holding_load_n()).fold(f64::INFINITY, f64::min);
    let load_margin = weakest / (requirements.load_safety_factor * load_per_wire_n) - 1.0;
    let required_energy_j: f64 =
        design.wires.iter().map(|w| w.mass_kg() * w.material.props().enthalpy_to_liquid(t0)).sum();
    // Room-temperature network resistance of the wires (with their contacts).
    let branch: Vec<f64> =
        design.wires.iter().map(|w| w.resistance_at(t0) + w.contact_resistance_ohm).collect();
    let r_net = match design.topology {
        crate::Topology::Series => branch.iter().sum::<f64>(),
        crate::Topology::Parallel => 1.0 / branch.iter().map(|r| 1.0 / r).sum::<f64>(),
    };
    let contact_share: f64 = match design.topology {
        crate::Topology::Series => design.wires.iter().map(|w| w.contact_resistance_ohm).sum(),
        // Parallel: fraction of network power in the wires themselves, branch by branch, is
        // R_w / (R_w + R_c); use the conductance-weighted mean.
        crate::Topology::Parallel => {
            let g: f64 = branch.iter().map(|r| 1.0 / r).sum();
            let wire_fraction: f64 = design
                .wires
                .iter()
                .zip(&branch)
                .map(|(w, rb)| (1.0 / rb) / g * w.resistance_at(t0) / rb)
                .sum();
            r_net * (1.0 - wire_fraction)
        }
    };
    let e_cap = design.capacitor.energy_at(design.capacitor.initial_voltage_v);
    let available_energy_j = available_wire_energy(
        e_cap,
        design.capacitor.esr_ohm + design.harness_resistance_ohm + contact_share,
        r_net - contact_share,
    )?;
    let outcome = release(design, options)?;
    let release_time_s = outcome.stage_release_time_s();
    Ok(DesignCheck {
        load_per_wire_n,
        weakest_wire_holding_n: weakest,
        load_margin,
        holds: load_margin >= 0.0,
        required_energy_j,
        available_energy_j,
        energy_margin: available_energy_j / required_energy_j,
        fuses: release_time_s.is_some(),
        release_time_s,
        release_skew_s: outcome.release_skew_s(),
        remaining_energy_j: design.capacitor.energy_at(outcome.final_capacitor_voltage_v),
        outcome,
    })
}
