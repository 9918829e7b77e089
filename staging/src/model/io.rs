//! Inputs, outputs and the staging state of the model (ARCHITECTURE.md "FMU variables").

use super::error::ModelError;

/// Phase of the staging sequence (ARCHITECTURE.md: firing -> charging -> fusing -> release -> firing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StagingState {
    /// The active stage is (or may be, subject to `thrustEnable`) firing.
    Firing,
    /// The active stage is done; the ultracapacitor charges from bus power.
    Charging,
    /// The capacitor discharges into the stage's fuse wires until they melt.
    Fusing,
    /// No stage is left.
    Exhausted,
}

impl StagingState {
    /// All states, in FMU enumeration order.
    pub const ALL: [StagingState; 4] = [
        StagingState::Firing,
        StagingState::Charging,
        StagingState::Fusing,
        StagingState::Exhausted,
    ];

    /// Identifier (`firing`, `charging`, `fusing`, `exhausted`).
    pub fn id(self) -> &'static str {
        match self {
            StagingState::Firing => "firing",
            StagingState::Charging => "charging",
            StagingState::Fusing => "fusing",
            StagingState::Exhausted => "exhausted",
        }
    }
}

/// The model's inputs, held constant over a step (zero-order hold).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// `throttle`, 0..=1: fraction of full thrust commanded (mass flow scales with it, Isp fixed).
    pub throttle: f64,
    /// `thrustFactor`, 0..=1: degradation of the active stage, thrust `zeta F` (paper section V.A).
    pub thrust_factor: f64,
    /// `thrustEnable`: `false` = a missed-thrust period: no thrust, no lifetime consumed.
    pub thrust_enable: bool,
    /// `ejectCommand`: a rising edge ejects the active stage (it starts charging at once).
    pub eject_command: bool,
    /// `power.available`: bus power propulsion may draw now, W (thrusters, PPU losses and the
    /// capacitor's charger). Below the demand the thrust falls in proportion (the thrusters run
    /// at their operating point for the fraction of time the power covers, so lifetime and fuel
    /// go with the thrust), and the charger draws at most this. [`UNLIMITED_POWER_W`] by default.
    pub power_available: f64,
}

/// The default `power.available`, W: a gigawatt, far above what any CubeSat propulsion draws (the
/// baseline's thrusters need 6.8 W), so it limits nothing a scenario can ask and every result is
/// then the unlimited model's, bit for bit.
pub const UNLIMITED_POWER_W: f64 = 1.0e9;

impl Default for Inputs {
    /// Full throttle, no degradation, thrust enabled, no eject command.
    fn default() -> Self {
        Inputs {
            throttle: 1.0,
            thrust_factor: 1.0,
            thrust_enable: true,
            eject_command: false,
            power_available: UNLIMITED_POWER_W,
        }
    }
}

impl Inputs {
    /// Checks `throttle` and `thrustFactor` are finite and in 0..=1, `power.available` finite
    /// and >= 0.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (name, v) in [("throttle", self.throttle), ("thrustFactor", self.thrust_factor)] {
            if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
                return Err(ModelError::Input(units::OutOfRange::new(name, v, "[0, 1]")));
            }
        }
        let v = self.power_available;
        if !(v.is_finite() && v >= 0.0) {
            return Err(ModelError::Input(units::OutOfRange::new(
                "power.available",
                v,
                "[0, inf) W, finite",
            )));
        }
        Ok(())
    }
}

/// Every output of ARCHITECTURE.md's table at the model's current time. SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// `mass`: spacecraft mass, kg.
    pub mass: f64,
    /// `fuelMass`: fuel left on board (active and unfired stages), kg.
    pub fuel_mass: f64,
    /// `thrust`: current thrust magnitude, N.
    pub thrust: f64,
    /// `massFlow`: current fuel mass flow (positive = consumed), kg/s.
    pub mass_flow: f64,
    /// `acceleration`: thrust / mass, m/s^2.
    pub acceleration: f64,
    /// `deltaV`: Delta-V achieved so far, m/s (rocket equation, `c ln(m_start / m_end)` per arc).
    pub delta_v: f64,
    /// `activeStage`: 1-based index of the stage being fired or staged; 0 when exhausted.
    pub active_stage: u32,
    /// `stagesEjected`: stages released so far.
    pub stages_ejected: u32,
    /// `stageFiringTime`: operating time of the active stage so far (lifetime consumed), s.
    pub stage_firing_time: f64,
    /// `totalFiringTime`: operating time of all stages so far, s.
    pub total_firing_time: f64,
    /// `stagingState`.
    pub staging_state: StagingState,
    /// `capacitorVoltage`: ultracapacitor voltage, V.
    pub capacitor_voltage: f64,
    /// `deltaVCapacity`: predicted further Delta-V of the remaining stages (the active one for its
    /// remaining mean life or fuel at the current thrust factor, the unfired ones for their mean
    /// life), rocket equation with mass drops, m/s.
    pub delta_v_capacity: f64,
    /// `successProbability`: probability the mission Delta-V is reached: the exact law of the
    /// loaded stages left ([`crate::success`]): the active stage to its lifetime given the life it
    /// has used, or to its empty tank, the unfired ones to their lifetimes or tanks.
    pub success_probability: f64,
    /// `holdTimeRequired`: hold-and-eject firing time still to go for the degraded stage
    /// (paper eq 22), s; 0 when no hold is active.
    pub hold_time_required: f64,
    /// `orbit.r`: radius, m (0 with the orbit off).
    pub orbit_r: f64,
    /// `orbit.theta`: polar angle, rad.
    pub orbit_theta: f64,
    /// `orbit.vr`: radial velocity, m/s.
    pub orbit_vr: f64,
    /// `orbit.vtheta`: transverse velocity, m/s.
    pub orbit_vtheta: f64,
    /// `orbit.specificEnergy`: `v^2/2 - mu/r`, J/kg (thesis eq 3.70).
    pub orbit_specific_energy: f64,
    /// `orbit.escaped`: the specific energy has reached zero.
    pub orbit_escaped: bool,
    /// `power.demand`: bus power propulsion draws now (thrusters over their and the PPU's
    /// efficiency, or the charger), W; never above `power.available`.
    pub power_demand: f64,
    /// `power.energyDrawn`: bus energy propulsion has drawn since t = 0, J (the integral of
    /// `power.demand`, exact between communication points).
    pub power_energy: f64,
    /// `thrust.radial`: thrust along r-hat of the orbit frame, N (the pointing law's direction).
    pub thrust_radial: f64,
    /// `thrust.tangential`: thrust along theta-hat of the orbit frame, N.
    pub thrust_tangential: f64,
    /// `thrust.bodyZ`: thrust along the body's stack axis z, N: negative, as the thrusters of the
    /// outermost stage exhaust outwards (+z) and push the spacecraft towards the bus.
    pub thrust_body_z: f64,
    /// `centerOfMass.z`: centre of mass on the stack axis from the bus's outer face, m.
    pub center_of_mass_z: f64,
    /// `inertia.xx`, `inertia.yy`, `inertia.zz`: moments of inertia about the body axes through
    /// the centre of mass, kg m^2 (bus and stages as uniform boxes, the active stage's fuel spread
    /// through its box).
    pub inertia: [f64; 3],
    /// `ejection.time`: release time of the last ejection, s (0 before the first).
    pub ejection_time: f64,
    /// `ejection.busDeltaV`: velocity change the last ejection gave the remaining spacecraft,
    /// m/s, along -z (momentum conservation from `ejection.separationEnergy`).
    pub ejection_bus_delta_v: f64,
    /// `ejection.busTipOffRate`: angular rate the last ejection gave the remaining spacecraft,
    /// rad/s (`ejection.angularImpulse` over its lateral inertia).
    pub ejection_bus_tip_off_rate: f64,
}

/// What happened inside one `step` (counts and the times of the last events), no allocation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    /// Internal events resolved in the step (firing ends, charged, fused/released, escape).
    pub events: u32,
    /// Stages released in the step.
    pub stages_released: u32,
    /// Time of the last stage release in the step, s.
    pub last_release_time: Option<f64>,
    /// Time the orbit escaped, if it happened in the step, s.
    pub escape_time: Option<f64>,
    /// Time the last stage was released and the model became exhausted, if in the step, s.
    pub exhausted_time: Option<f64>,
}
