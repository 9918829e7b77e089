//! The staging circuit of one stage, solved once with thermal-fuse when the model is built: the
//! fuse time (the calculated parameter `staging.fuseTime`), the capacitor voltage left after
//! fusing, and the bus-power charge times (thesis sections 2.1.1 and 2.4.1).

use thermal_fuse::{
    Capacitor, ChargeSource, Design, Environment, FuseStatus, SolverOptions, Topology, Wire,
    charge, release,
};

use super::error::ModelError;
use super::params::Parameters;

/// Times and voltages of the staging circuit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circuit {
    /// `staging.fuseTime`: discharge until every wire of the stage has melted (thermal-fuse lumped
    /// transient, `staging.wireTopology`, through `staging.harnessResistance`, vacuum), s.
    pub fuse_time: f64,
    /// Ideal-capacitance voltage when the last wire opens, V.
    pub voltage_after_fuse: f64,
    /// Charge time from empty (the capacitor is launched discharged) to `staging.chargeVoltage`
    /// at `staging.chargePower` through the ESR, s.
    pub charge_time_from_empty: f64,
    /// Charge time from `voltage_after_fuse` back to `staging.chargeVoltage`, s.
    pub recharge_time: f64,
}

impl Circuit {
    /// Solves the fusing transient and the two charges for `p`.
    ///
    /// # Errors
    /// [`ModelError::SeriesString`] for more than one wire in series (the first melt opens the
    /// string, the others stay whole); [`ModelError::DoesNotFuse`] when no wire melts;
    /// [`ModelError::PartialRelease`] when thermal-fuse reports that some but not all do, since a
    /// stage held by an unmelted wire is not released; thermal-fuse's range errors otherwise.
    pub fn solve(p: &Parameters) -> Result<Circuit, ModelError> {
        if p.wire_topology == Topology::Series && p.wires_per_stage > 1 {
            return Err(ModelError::SeriesString { wires: p.wires_per_stage });
        }
        let capacitor = Capacitor {
            capacitance_f: p.capacitance,
            esr_ohm: p.esr,
            initial_voltage_v: p.charge_voltage,
            leakage_resistance_ohm: None,
        };
        let wire = Wire {
            material: p.wire_material,
            diameter_m: p.wire_diameter,
            length_m: p.wire_length,
            contact_resistance_ohm: 0.0,
        };
        let design = Design::uniform(
            capacitor,
            p.harness_resistance,
            wire,
            p.wires_per_stage as usize,
            p.wire_topology,
            Environment::Vacuum,
        );
        let outcome = release(&design, &SolverOptions::default())?;
        if outcome.status == FuseStatus::PartiallyReleased {
            return Err(ModelError::PartialRelease {
                topology: p.wire_topology,
                released: outcome.wires.iter().filter(|w| w.release_time_s.is_some()).count()
                    as u32,
                wires: p.wires_per_stage,
            });
        }
        let Some(fuse_time) = outcome.stage_release_time_s() else {
            return Err(ModelError::DoesNotFuse {
                material: p.wire_material.id(),
                wires: p.wires_per_stage,
                capacitance_f: p.capacitance,
                esr_ohm: p.esr,
                voltage_v: p.charge_voltage,
            });
        };
        let voltage_after_fuse = outcome.final_capacitor_voltage_v.clamp(0.0, p.charge_voltage);
        let source =
            ChargeSource { bus_power_w: p.charge_power, current_limit_a: None, efficiency: 1.0 };
        let charge_time_from_empty = charge(&capacitor, &source, 0.0, p.charge_voltage)?.time_s;
        let recharge_time = if voltage_after_fuse < p.charge_voltage {
            charge(&capacitor, &source, voltage_after_fuse, p.charge_voltage)?.time_s
        } else {
            0.0
        };
        Ok(Circuit { fuse_time, voltage_after_fuse, charge_time_from_empty, recharge_time })
    }
}
