//! Parameters of the time-domain model: the FMU's parameter table (ARCHITECTURE.md "FMU variables"),
//! in SI units, with their accepted ranges.

use thermal_fuse::{Material, Topology};

use super::error::ModelError;
use crate::analytic::{G0, StageStack};

pub use super::limits::MAX_STAGES;

/// When the active stage is ejected (paper sections II and V.A, thesis section 3.3.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Policy {
    /// Every stage fires until its lifetime ends or its fuel runs out (paper section II).
    FireToLifetime,
    /// A stage whose `thrustFactor` drops below 1 is ejected at once (paper section V.A,
    /// "immediate eject").
    ImmediateEject,
    /// A degraded stage keeps firing for `t_n^+` (paper eqs 17-22, computed on board from the
    /// Delta-V actually achieved), then is ejected.
    HoldAndEject,
    /// The optimal firing-time schedule (thesis eqs 3.77-3.86, backloaded): the last stages fire to
    /// their lifetime, one stage is shortened, unneeded first stages are ejected unfired.
    BackloadedOptimum,
}

impl Policy {
    /// All policies, in FMU enumeration order (1-based index there).
    pub const ALL: [Policy; 4] = [
        Policy::FireToLifetime,
        Policy::ImmediateEject,
        Policy::HoldAndEject,
        Policy::BackloadedOptimum,
    ];

    /// Identifier (`fireToLifetime`, `immediateEject`, `holdAndEject`, `backloadedOptimum`).
    pub fn id(self) -> &'static str {
        match self {
            Policy::FireToLifetime => "fireToLifetime",
            Policy::ImmediateEject => "immediateEject",
            Policy::HoldAndEject => "holdAndEject",
            Policy::BackloadedOptimum => "backloadedOptimum",
        }
    }

    /// The name scenario files and the command line use (`fire-to-lifetime`, `immediate-eject`,
    /// `hold-and-eject`, `backloaded-optimum`).
    pub fn name(self) -> &'static str {
        match self {
            Policy::FireToLifetime => "fire-to-lifetime",
            Policy::ImmediateEject => "immediate-eject",
            Policy::HoldAndEject => "hold-and-eject",
            Policy::BackloadedOptimum => "backloaded-optimum",
        }
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Policy {
    /// By [`Policy::name`], as scenario files write it.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl std::fmt::Display for Policy {
    /// [`Policy::name`].
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown policy or pointing-law name, with the accepted ones.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} `{given}`; accepted: {accepted}")]
pub struct UnknownName {
    /// What was being named.
    pub what: &'static str,
    /// The name given.
    pub given: String,
    /// The accepted names.
    pub accepted: &'static str,
}

impl std::str::FromStr for Policy {
    type Err = UnknownName;
    /// Accepts [`Policy::name`] and the FMU item [`Policy::id`].
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Policy::ALL.into_iter().find(|p| p.name() == s || p.id() == s).ok_or_else(|| UnknownName {
            what: "staging policy",
            given: s.to_string(),
            accepted: "fire-to-lifetime, immediate-eject, hold-and-eject, backloaded-optimum",
        })
    }
}

impl std::str::FromStr for Pointing {
    type Err = UnknownName;
    /// Accepts [`Pointing::id`] (`angular`, `velocity`).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Pointing::ALL.into_iter().find(|p| p.id() == s).ok_or_else(|| UnknownName {
            what: "pointing law",
            given: s.to_string(),
            accepted: "angular, velocity",
        })
    }
}

impl std::fmt::Display for Pointing {
    /// [`Pointing::id`].
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.id())
    }
}

/// Thrust direction of the embedded orbit (thesis section 3.1.1): the crate's one pointing enum,
/// [`crate::trajectory::PointingLaw`] (`orbit.pointing`, enumeration order [`Pointing::ALL`]).
pub use crate::trajectory::PointingLaw as Pointing;

/// Every parameter of ARCHITECTURE.md's FMU table except the calculated `staging.fuseTime` (which
/// [`crate::model::Model::new`] computes with thermal-fuse and reports as
/// [`crate::model::Model::fuse_time`]). SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// `spacecraft.initialMass`: wet mass at t = 0 including the whole stack, kg.
    pub initial_mass: f64,
    /// `stage.count`: number of stages, 1..=[`MAX_STAGES`].
    pub stage_count: u32,
    /// `stage.dryMass`: dry mass of one stage, dropped at its ejection, kg.
    pub stage_dry_mass: f64,
    /// `stage.fuelMass`: fuel loaded in one stage, kg (unburnt fuel leaves with the stage).
    pub stage_fuel_mass: f64,
    /// `stage.lifetime`: mean stage lifetime (operating time), s.
    pub lifetime: f64,
    /// `stage.lifetimeSigma`: standard deviation of the lifetime, s (paper eq 13).
    pub lifetime_sigma: f64,
    /// `stage.lifetimeSeed`: 0 = every stage lives the mean lifetime; otherwise lifetimes are
    /// seeded normal draws `N(L, sigma^2)` truncated at 0 (ChaCha8).
    pub lifetime_seed: u64,
    /// `thruster.thrust`: operating thrust of the active stage at throttle input 1, N (a design
    /// throttle is already in it: `F throttle`).
    pub thrust: f64,
    /// `thruster.specificImpulse`: s (`c = Isp g0`, paper eq 4).
    pub specific_impulse: f64,
    /// `thruster.dutyCycle`: fraction of time the thruster fires, (0, 1]; modelled as reduced
    /// continuous thrust (margins paper), consuming lifetime at the same fraction.
    pub duty_cycle: f64,
    /// `mission.deltaVTarget`: mission Delta-V, m/s.
    pub delta_v_target: f64,
    /// `mission.successSigmas`: `k` of the k-sigma worst case (paper eqs 16, 19).
    pub success_sigmas: f64,
    /// `staging.policy`.
    pub policy: Policy,
    /// `staging.capacitance`: ultracapacitor capacitance, F.
    pub capacitance: f64,
    /// `staging.esr`: equivalent series resistance, Ohm.
    pub esr: f64,
    /// `staging.chargeVoltage`: voltage the capacitor is charged to before fusing, V.
    pub charge_voltage: f64,
    /// `staging.chargePower`: bus power drawn while charging, W.
    pub charge_power: f64,
    /// `staging.wireMaterial`.
    pub wire_material: Material,
    /// `staging.wireDiameter`: m.
    pub wire_diameter: f64,
    /// `staging.wireLength`: free length between the terminals, m.
    pub wire_length: f64,
    /// `staging.wiresPerStage`: one wire per mechanism, 1..=64.
    pub wires_per_stage: u32,
    /// `staging.wireTopology`: how a stage's wires are connected to the capacitor. Parallel (the
    /// baseline): each wire has its own branch and melts on its own. Series: one string, so the
    /// first wire to melt opens the circuit and the others never melt; with more than one wire
    /// per stage the model then refuses the design ([`ModelError::SeriesString`]).
    pub wire_topology: Topology,
    /// `staging.harnessResistance`: lead and contact resistance in series with the wires
    /// (between the capacitor and the wire network), Ohm; 0 in the baseline.
    pub harness_resistance: f64,
    /// `orbit.enabled`: integrate the embedded planar orbit.
    pub orbit_enabled: bool,
    /// `orbit.mu`: gravitational parameter, m^3/s^2.
    pub orbit_mu: f64,
    /// `orbit.initialRadius`: radius of the initial circular orbit, m.
    pub orbit_initial_radius: f64,
    /// `orbit.pointing`.
    pub orbit_pointing: Pointing,
    /// `thruster.efficiency`: jet power `F c / 2` over the thrusters' electrical input power,
    /// (0, 1]. Not in the source papers: 0.5 is an assumption for ionic-liquid electrospray
    /// emitters.
    pub thruster_efficiency: f64,
    /// `thruster.ppuEfficiency`: thrusters' input power over what the power-processing unit draws
    /// from the bus, (0, 1]; 0.92, the margins paper's typical high-voltage down-converter
    /// efficiency (a peak value: an assumption for the PPU as a whole).
    pub ppu_efficiency: f64,
    /// `stack.baseSide`: side of the square footprint of the bus and the stages, m (the boxes of
    /// the mechanism model; the mass properties are theirs).
    pub base_side: f64,
    /// `bus.height`: height of the bus box along the stack axis, m (0 when the stages fill the
    /// envelope: a design that does not fit, whose mass properties then take the bus as flat).
    pub bus_height: f64,
    /// `stage.height`: height of one stage box along the stack axis, m.
    pub stage_height: f64,
    /// `ejection.separationEnergy`: kinetic energy of the relative motion one ejection gives,
    /// `mu v_rel^2 / 2` with the reduced mass `mu` of stage and rest, J: from the mechanism
    /// analysis (`stagesim eject`) of the design; 0 = not given (the bus velocity change then
    /// reads 0).
    pub separation_energy: f64,
    /// `ejection.angularImpulse`: angular momentum one ejection gives the remaining spacecraft
    /// about a lateral axis through its centre of mass, N m s: from the mechanism analysis
    /// (tip-off rate times lateral inertia); 0 = not given.
    pub angular_impulse: f64,
}

impl Default for Parameters {
    fn default() -> Self {
        Self::baseline()
    }
}

/// Footprint side of the default scenario's stack, m (1 U).
pub const BASELINE_BASE_SIDE_M: f64 = 0.1;
/// Stage height of the default scenario, m (its resolved `stages.height_mm`).
pub const BASELINE_STAGE_HEIGHT_M: f64 = 19.98e-3;
/// Height of the default scenario's 3 U envelope, m (`volume_u * 0.1`, as the scenario rounds it).
pub const BASELINE_ENVELOPE_M: f64 = 3.0 * 0.1;
/// Separation energy of the default scenario's first ejection, J: `stagesim eject` on it (the
/// MuJoCo run, `mu v_rel^2 / 2`; the four springs store 4 x 500 N/m x (6 mm)^2 / 2 = 0.036 J);
/// review's tests (`review/tests/fmu_ejection.rs`) recompute it and hold this value to it.
pub const BASELINE_SEPARATION_ENERGY_J: f64 = 0.035_999_611_327_793_18;
/// Angular impulse of the default scenario's first ejection on the rest of the stack, N m s: the
/// separation study's 99th-percentile rate of the rest (4.13 deg/s) times its lateral inertia
/// (`review::analysis::eject::fmu_ejection`; review's tests recompute it).
pub const BASELINE_ANGULAR_IMPULSE_N_M_S: f64 = 0.001_957_796_094_703_411_7;

/// Range check helper: `lo <= v <= hi` (or strict ends), finite.
fn check(name: &'static str, value: f64, ok: bool, range: &'static str) -> Result<(), ModelError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(ModelError::Parameter(units::OutOfRange::new(name, value, range)))
    }
}

impl Parameters {
    /// The default scenario (ARCHITECTURE.md, paper Table 1): 4 kg, 8 stages of 0.1 kg dry mass with
    /// `F L / c` = 0.1175 kg of fuel, 0.64 mN, 1000 s, 500 h (sigma 50 h, mean lifetimes),
    /// fire to lifetime, target = GEO escape Delta-V (paper eq 27 with angular pointing:
    /// 2695 m/s), 3 sigma; 4 F / 0.2 Ohm capacitor charged to 4.4 V at 0.05 W (thesis Fig 2-13);
    /// SS304 wires 0.203 mm x 6.35 mm, 2 per stage in parallel, no harness resistance; orbit off,
    /// GEO radius, angular pointing; thruster efficiency 0.5 (assumption), PPU 0.92 (margins
    /// paper); the default scenario's 100 mm x 19.98 mm stages on the bus that fills the rest of
    /// the 3 U envelope, and its ejection as `stagesim eject` computes it.
    pub fn baseline() -> Self {
        let s = StageStack::baseline();
        Parameters {
            initial_mass: s.initial_mass,
            stage_count: s.stages,
            stage_dry_mass: s.stage_dry_mass,
            stage_fuel_mass: s.fuel_per_stage,
            lifetime: s.lifetime,
            lifetime_sigma: s.lifetime_sigma,
            lifetime_seed: 0,
            thrust: s.thrust,
            specific_impulse: s.specific_impulse,
            duty_cycle: 1.0,
            delta_v_target: 2695.0,
            success_sigmas: 3.0,
            policy: Policy::FireToLifetime,
            capacitance: 4.0,
            esr: 0.2,
            charge_voltage: 4.4,
            charge_power: 0.05,
            wire_material: Material::Ss304,
            wire_diameter: 0.203e-3,
            wire_length: 6.35e-3,
            wires_per_stage: 2,
            wire_topology: Topology::Parallel,
            harness_resistance: 0.0,
            orbit_enabled: false,
            orbit_mu: crate::trajectory::MU_EARTH,
            orbit_initial_radius: crate::trajectory::R_GEO,
            orbit_pointing: Pointing::Angular,
            thruster_efficiency: 0.5,
            ppu_efficiency: 0.92,
            base_side: BASELINE_BASE_SIDE_M,
            bus_height: BASELINE_ENVELOPE_M - f64::from(s.stages) * BASELINE_STAGE_HEIGHT_M,
            stage_height: BASELINE_STAGE_HEIGHT_M,
            separation_energy: BASELINE_SEPARATION_ENERGY_J,
            angular_impulse: BASELINE_ANGULAR_IMPULSE_N_M_S,
        }
    }

    /// Exhaust velocity `c = Isp g0`, m/s (paper eq 4).
    pub fn exhaust_velocity(&self) -> f64 {
        self.specific_impulse * G0
    }

    /// The stack as the analytical framework sees it (mean lifetime, full thrust).
    pub fn stack(&self) -> StageStack {
        StageStack {
            initial_mass: self.initial_mass,
            stages: self.stage_count,
            stage_dry_mass: self.stage_dry_mass,
            fuel_per_stage: self.stage_fuel_mass,
            thrust: self.thrust,
            specific_impulse: self.specific_impulse,
            lifetime: self.lifetime,
            lifetime_sigma: self.lifetime_sigma,
        }
    }

    /// Checks every parameter and their combination; the error names the parameter (FMU name),
    /// the value and the accepted range.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.validate_ranges()?;
        self.validate_combination()
    }

    /// Checks each parameter on its own against its accepted range (what an interface that
    /// declares per-parameter ranges, the FMU's, must agree with).
    pub fn validate_ranges(&self) -> Result<(), ModelError> {
        let p = self;
        check("spacecraft.initialMass", p.initial_mass, p.initial_mass > 0.0, "(0, inf) kg")?;
        if !(1..=MAX_STAGES).contains(&p.stage_count) {
            return Err(ModelError::Parameter(units::OutOfRange::new(
                "stage.count",
                f64::from(p.stage_count),
                "1..=100",
            )));
        }
        check("stage.dryMass", p.stage_dry_mass, p.stage_dry_mass > 0.0, "(0, inf) kg")?;
        check("stage.fuelMass", p.stage_fuel_mass, p.stage_fuel_mass >= 0.0, "[0, inf) kg")?;
        check("stage.lifetime", p.lifetime, p.lifetime > 0.0, "(0, inf) s")?;
        check("stage.lifetimeSigma", p.lifetime_sigma, p.lifetime_sigma >= 0.0, "[0, inf) s")?;
        check("thruster.thrust", p.thrust, p.thrust > 0.0, "(0, inf) N")?;
        check(
            "thruster.specificImpulse",
            p.specific_impulse,
            p.specific_impulse > 0.0,
            "(0, inf) s",
        )?;
        check(
            "thruster.dutyCycle",
            p.duty_cycle,
            p.duty_cycle > 0.0 && p.duty_cycle <= 1.0,
            "(0, 1]",
        )?;
        check("mission.deltaVTarget", p.delta_v_target, p.delta_v_target > 0.0, "(0, inf) m/s")?;
        check(
            "mission.successSigmas",
            p.success_sigmas,
            (0.0..=MAX_SUCCESS_SIGMAS).contains(&p.success_sigmas),
            "[0, 6]",
        )?;
        check("staging.capacitance", p.capacitance, p.capacitance > 0.0, "(0, inf) F")?;
        check("staging.esr", p.esr, p.esr >= 0.0, "[0, inf) Ohm")?;
        check("staging.chargeVoltage", p.charge_voltage, p.charge_voltage > 0.0, "(0, inf) V")?;
        check("staging.chargePower", p.charge_power, p.charge_power > 0.0, "(0, inf) W")?;
        check("staging.wireDiameter", p.wire_diameter, p.wire_diameter > 0.0, "(0, inf) m")?;
        check("staging.wireLength", p.wire_length, p.wire_length > 0.0, "(0, inf) m")?;
        if !(1..=MAX_WIRES_PER_STAGE).contains(&p.wires_per_stage) {
            return Err(ModelError::Parameter(units::OutOfRange::new(
                "staging.wiresPerStage",
                f64::from(p.wires_per_stage),
                "1..=16",
            )));
        }
        check("orbit.mu", p.orbit_mu, p.orbit_mu > 0.0, "(0, inf) m^3/s^2")?;
        check(
            "orbit.initialRadius",
            p.orbit_initial_radius,
            p.orbit_initial_radius > 0.0,
            "(0, inf) m",
        )?;
        check(
            "staging.harnessResistance",
            p.harness_resistance,
            p.harness_resistance >= 0.0,
            "[0, inf) Ohm",
        )?;
        for (name, v) in [
            ("thruster.efficiency", p.thruster_efficiency),
            ("thruster.ppuEfficiency", p.ppu_efficiency),
        ] {
            check(name, v, v > 0.0 && v <= 1.0, "(0, 1]")?;
        }
        for (name, v) in [("stack.baseSide", p.base_side), ("stage.height", p.stage_height)] {
            check(name, v, v > 0.0, "(0, inf) m")?;
        }
        check("bus.height", p.bus_height, p.bus_height >= 0.0, "[0, inf) m")?;
        check(
            "ejection.separationEnergy",
            p.separation_energy,
            p.separation_energy >= 0.0,
            "[0, inf) J",
        )?;
        check(
            "ejection.angularImpulse",
            p.angular_impulse,
            p.angular_impulse >= 0.0,
            "[0, inf) N m s",
        )?;
        Ok(())
    }

    /// Checks the combinations of parameters that are each in range.
    pub fn validate_combination(&self) -> Result<(), ModelError> {
        let p = self;
        // Combination: the bus must keep a positive mass after every stage (dry + fuel) is gone.
        let stack_mass = f64::from(p.stage_count) * (p.stage_dry_mass + p.stage_fuel_mass);
        if stack_mass >= p.initial_mass {
            return Err(ModelError::Parameter(units::OutOfRange::new(
                "spacecraft.initialMass",
                p.initial_mass,
                "greater than stage.count x (stage.dryMass + stage.fuelMass)",
            )));
        }
        // The initial orbit: the scenario's limits, one source (`super::limits`).
        if let Some(limit) = super::limits::orbit_limit(p.orbit_mu, p.orbit_initial_radius) {
            return Err(ModelError::Parameter(units::OutOfRange::new(
                "orbit.initialRadius",
                p.orbit_initial_radius,
                limit.accepted(),
            )));
        }
        // The normal lifetime model needs sigma well below the mean (0.13 % of draws negative at
        // a third), the same limit a scenario has.
        if p.lifetime_sigma > MAX_LIFETIME_SIGMA_FRACTION * p.lifetime {
            return Err(ModelError::Parameter(units::OutOfRange::new(
                "stage.lifetimeSigma",
                p.lifetime_sigma,
                "at most stage.lifetime / 3",
            )));
        }
        Ok(())
    }
}

/// Largest lifetime spread as a fraction of the mean lifetime, for the FMU and scenarios alike:
/// the normal model then puts 0.13 % of lifetimes below zero.
pub const MAX_LIFETIME_SIGMA_FRACTION: f64 = 1.0 / 3.0;

/// Most sigmas a success or hold requirement can ask (paper eqs 16, 19), as scenarios allow.
pub const MAX_SUCCESS_SIGMAS: f64 = 6.0;

/// Most fuse wires (mechanisms) on one stage, as scenarios allow.
pub const MAX_WIRES_PER_STAGE: u32 = 16;
