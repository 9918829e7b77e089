//! The TOML scenario: one staged-propulsion design, in the units an engineer writes down.
//!
//! Keys carry their unit (`lifetime_h`, `thrust_mn`); the accessor methods return SI values, which is
//! all the library crates ever see. Parsing rejects unknown keys and wrong types (serde's
//! `deny_unknown_fields`); [`Scenario::validate`] then checks physical sense and names the key, the
//! value and the accepted range for every problem found. The embedded default is
//! `scenarios/3u-minimum.toml` (paper Table 1 baseline, DESIGN.md), shipped as text so that
//! `stagesim scenario --print-default` prints it with its comments.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Standard gravity used to turn specific impulse into exhaust velocity, m/s^2.
pub const G0: f64 = 9.80665;

/// The default scenario's commented TOML text.
pub const DEFAULT_TOML: &str = include_str!("../../scenarios/3u-minimum.toml");

/// A complete scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The spacecraft carrying the stack.
    pub spacecraft: Spacecraft,
    /// The stack of thruster stages.
    pub stages: Stages,
    /// The thrusters of one stage.
    pub thruster: Thruster,
    /// What the stack must deliver.
    pub mission: Mission,
    /// The fuse-wire release mechanism and the staging policy.
    pub staging: Staging,
    /// The ejection springs between stages.
    pub springs: Springs,
    /// The passive routing switch.
    pub routing_switch: RoutingSwitch,
    /// The embedded planar orbit.
    pub orbit: Orbit,
    /// Limits the design is checked against.
    pub requirements: Requirements,
}

/// Spacecraft-level quantities.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spacecraft {
    /// Initial wet mass of the spacecraft including the whole stack, kg.
    pub initial_mass_kg: f64,
    /// CubeSat volume available, U (1U = 1 litre).
    pub volume_u: f64,
}

/// The stage stack.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stages {
    /// Number of stages.
    pub count: u32,
    /// Dry mass of one stage, kg.
    pub dry_mass_kg: f64,
    /// Propellant of one stage, kg; `None` means F L / c (one lifetime's worth).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fuel_mass_kg: Option<f64>,
    /// Mean firing lifetime of one stage, h.
    pub lifetime_h: f64,
    /// Standard deviation of the lifetime, h.
    pub lifetime_sigma_h: f64,
    /// Side of the square stage footprint, mm.
    pub base_side_mm: f64,
    /// Height of one stage, mm.
    pub height_mm: f64,
}

/// The thrusters of the active stage.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Thruster {
    /// Thrust at full throttle, mN.
    pub thrust_mn: f64,
    /// Specific impulse, s.
    pub specific_impulse_s: f64,
    /// Fraction of time thrusting, 0..1.
    pub duty_cycle: f64,
    /// Commanded throttle, 0..1.
    pub throttle: f64,
}

/// The mission target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mission {
    /// Escape from the initial orbit, or a given Delta-V.
    pub target: Target,
    /// Target Delta-V when `target = "delta-v"`, m/s.
    pub delta_v_m_s: f64,
    /// Number of lifetime-spread standard deviations the design must cover (paper eq 16).
    pub success_sigmas: f64,
}

/// What the mission asks of the stack.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Target {
    /// Reach zero specific energy from the initial circular orbit.
    Escape,
    /// Deliver `mission.delta_v_m_s`.
    DeltaV,
}

/// The staging (release) mechanism and policy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Staging {
    /// When a stage is released.
    pub policy: Policy,
    /// Ultracapacitor capacitance, F.
    pub capacitance_f: f64,
    /// Ultracapacitor equivalent series resistance, Ohm.
    pub esr_ohm: f64,
    /// Voltage the capacitor is charged to, V.
    pub charge_voltage_v: f64,
    /// Average bus power available for charging, W.
    pub charge_power_w: f64,
    /// Lead and contact resistance in series with the wires, Ohm.
    pub harness_resistance_ohm: f64,
    /// Fuse-wire material.
    pub wire_material: WireMaterial,
    /// Wire diameter, mm.
    pub wire_diameter_mm: f64,
    /// Free wire length between the terminals, mm.
    pub wire_length_mm: f64,
    /// Fuse-wire mechanisms per stage interface.
    pub mechanisms_per_stage: u32,
    /// How one stage's wires are connected to the capacitor.
    pub wire_topology: Topology,
}

/// Staging policy (DESIGN.md, `staging::model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Policy {
    /// Fire every stage to its end of life.
    FireToLifetime,
    /// Eject a degraded stage at once (paper section V).
    ImmediateEject,
    /// Keep firing a degraded stage for the hold time t_n^+ (paper eqs 17-22).
    HoldAndEject,
    /// Optimal stage firing times, first stage shortened (thesis 3.77-3.89).
    BackloadedOptimum,
}

/// Fuse-wire materials known to the thermal-fuse crate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WireMaterial {
    /// Stainless steel 304 (the thesis' choice).
    Ss304,
    /// Stainless steel 316.
    Ss316,
    /// Nichrome 80/20.
    Nichrome,
    /// Pure tin.
    Tin,
    /// Beryllium copper C17200.
    Becu,
    /// Aluminium 6061-T6.
    Al6061,
    /// Aluminium 7075-T6.
    Al7075,
    /// Copper.
    Copper,
    /// Titanium Ti-6Al-4V.
    Ti64,
}

impl WireMaterial {
    /// The thermal-fuse material behind this scenario name.
    pub fn material(self) -> thermal_fuse::Material {
        use thermal_fuse::Material as M;
        match self {
            Self::Ss304 => M::Ss304,
            Self::Ss316 => M::Ss316,
            Self::Nichrome => M::Nichrome8020,
            Self::Tin => M::PureTin,
            Self::Becu => M::BeCuC17200,
            Self::Al6061 => M::Al6061T6,
            Self::Al7075 => M::Al7075T6,
            Self::Copper => M::Copper,
            Self::Ti64 => M::Ti6Al4V,
        }
    }
}

/// Electrical arrangement of one stage's wires.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Topology {
    /// All wires across the capacitor side by side.
    Parallel,
    /// All wires in one loop.
    Series,
}

impl Topology {
    /// The thermal-fuse topology behind this scenario name.
    pub fn topology(self) -> thermal_fuse::Topology {
        match self {
            Self::Parallel => thermal_fuse::Topology::Parallel,
            Self::Series => thermal_fuse::Topology::Series,
        }
    }
}

/// Ejection springs between adjacent stages.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Springs {
    /// Springs per interface.
    pub per_interface: u32,
    /// Rate of one spring, N/m.
    pub stiffness_n_per_m: f64,
    /// Uncompressed length, mm.
    pub free_length_mm: f64,
    /// Compression while the stage is held, mm.
    pub preload_compression_mm: f64,
}

/// The passive routing switch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoutingSwitch {
    /// Separation at which control passes to the next stage, mm.
    pub plunger_travel_mm: f64,
}

/// The embedded planar orbit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Orbit {
    /// Whether the time-domain model propagates an orbit.
    pub enabled: bool,
    /// Gravitational parameter, m^3/s^2.
    pub mu_m3_s2: f64,
    /// Radius of the initial circular orbit, km.
    pub initial_radius_km: f64,
    /// Thrust pointing law.
    pub pointing: Pointing,
}

/// Thrust pointing law of the escape spiral (paper section VI).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Pointing {
    /// Along the local horizontal (theta-hat).
    Angular,
    /// Along the velocity.
    Velocity,
}

/// Limits the design check compares against.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Requirements {
    /// Minimum first natural frequency, Hz.
    pub first_mode_hz: f64,
    /// Resonant amplification for Miles' equation.
    pub q_factor: f64,
    /// Maximum tip-off rate of an ejected stage, deg/s.
    pub tip_off_deg_s: f64,
    /// Minimum relative separation velocity, m/s.
    pub min_separation_velocity_m_s: f64,
    /// Minimum stage-bus clearance during separation, mm.
    pub min_clearance_mm: f64,
    /// Required probability of reaching the mission Delta-V, 0..1.
    pub success_probability: f64,
}

/// One problem found in a scenario: the key, the value, what is accepted.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Dotted key, e.g. `stages.count`.
    pub key: String,
    /// The offending value as written (SI conversions are not shown).
    pub value: String,
    /// What is accepted.
    pub accepted: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}` = {}: {}", self.key, self.value, self.accepted)
    }
}

/// Why a scenario was rejected.
#[derive(Debug)]
pub enum ScenarioError {
    /// Not TOML, an unknown key, a missing key or a wrong type.
    Parse(String),
    /// Parsed, but physically impossible values.
    Invalid(Vec<Problem>),
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Parse(msg) => write!(f, "{msg}"),
            Self::Invalid(problems) => {
                write!(f, "{} problem(s):", problems.len())?;
                for p in problems {
                    write!(f, "\n  - {p}")?;
                }
                Ok(())
            }
        }
    }
}

impl std::error::Error for ScenarioError {}

impl Scenario {
    /// The embedded default scenario (paper Table 1 baseline).
    pub fn default_scenario() -> Self {
        Self::from_toml(DEFAULT_TOML).expect("the embedded default scenario is valid (tested)")
    }

    /// Parses and validates a scenario.
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        let scenario: Scenario =
            toml::from_str(text).map_err(|e| ScenarioError::Parse(e.to_string()))?;
        let problems = scenario.problems();
        if problems.is_empty() { Ok(scenario) } else { Err(ScenarioError::Invalid(problems)) }
    }

    /// Exhaust velocity c = Isp g0, m/s.
    pub fn exhaust_velocity_m_s(&self) -> f64 {
        self.thruster.specific_impulse_s * G0
    }

    /// Thrust at full throttle, N.
    pub fn thrust_n(&self) -> f64 {
        self.thruster.thrust_mn * 1e-3
    }

    /// Mean stage lifetime, s.
    pub fn lifetime_s(&self) -> f64 {
        self.stages.lifetime_h * 3600.0
    }

    /// Lifetime standard deviation, s.
    pub fn lifetime_sigma_s(&self) -> f64 {
        self.stages.lifetime_sigma_h * 3600.0
    }

    /// Propellant per stage, kg: as given, or F L / c (paper section II).
    pub fn fuel_mass_kg(&self) -> f64 {
        self.stages
            .fuel_mass_kg
            .unwrap_or_else(|| self.thrust_n() * self.lifetime_s() / self.exhaust_velocity_m_s())
    }

    /// Wet mass of the whole stack, kg.
    pub fn stack_mass_kg(&self) -> f64 {
        f64::from(self.stages.count) * (self.stages.dry_mass_kg + self.fuel_mass_kg())
    }

    /// Initial orbit radius, m.
    pub fn initial_radius_m(&self) -> f64 {
        self.orbit.initial_radius_km * 1e3
    }

    /// Every physical-sense problem, each naming key, value and accepted range.
    pub fn problems(&self) -> Vec<Problem> {
        let mut p = Checks::default();
        let sc = &self.spacecraft;
        p.positive("spacecraft.initial_mass_kg", sc.initial_mass_kg, "kg");
        p.positive("spacecraft.volume_u", sc.volume_u, "U");

        let st = &self.stages;
        p.int_range("stages.count", st.count, 1, 100);
        p.positive("stages.dry_mass_kg", st.dry_mass_kg, "kg");
        if let Some(fuel) = st.fuel_mass_kg {
            p.non_negative("stages.fuel_mass_kg", fuel, "kg");
        }
        p.positive("stages.lifetime_h", st.lifetime_h, "h");
        p.non_negative("stages.lifetime_sigma_h", st.lifetime_sigma_h, "h");
        p.positive("stages.base_side_mm", st.base_side_mm, "mm");
        p.positive("stages.height_mm", st.height_mm, "mm");

        let th = &self.thruster;
        p.positive("thruster.thrust_mn", th.thrust_mn, "mN");
        p.positive("thruster.specific_impulse_s", th.specific_impulse_s, "s");
        p.fraction("thruster.duty_cycle", th.duty_cycle, false);
        p.fraction("thruster.throttle", th.throttle, true);

        let mi = &self.mission;
        if mi.target == Target::DeltaV {
            p.positive("mission.delta_v_m_s", mi.delta_v_m_s, "m/s");
        } else {
            p.non_negative("mission.delta_v_m_s", mi.delta_v_m_s, "m/s");
        }
        p.range("mission.success_sigmas", mi.success_sigmas, 0.0, 6.0, "sigmas");

        let sg = &self.staging;
        p.positive("staging.capacitance_f", sg.capacitance_f, "F");
        p.positive("staging.esr_ohm", sg.esr_ohm, "Ohm");
        p.positive("staging.charge_voltage_v", sg.charge_voltage_v, "V");
        p.positive("staging.charge_power_w", sg.charge_power_w, "W");
        p.non_negative("staging.harness_resistance_ohm", sg.harness_resistance_ohm, "Ohm");
        p.positive("staging.wire_diameter_mm", sg.wire_diameter_mm, "mm");
        p.positive("staging.wire_length_mm", sg.wire_length_mm, "mm");
        p.int_range("staging.mechanisms_per_stage", sg.mechanisms_per_stage, 1, 16);

        let sp = &self.springs;
        p.int_range("springs.per_interface", sp.per_interface, 0, 16);
        p.positive("springs.stiffness_n_per_m", sp.stiffness_n_per_m, "N/m");
        p.positive("springs.free_length_mm", sp.free_length_mm, "mm");
        p.non_negative("springs.preload_compression_mm", sp.preload_compression_mm, "mm");
        if sp.preload_compression_mm >= sp.free_length_mm && sp.free_length_mm > 0.0 {
            p.push(
                "springs.preload_compression_mm",
                sp.preload_compression_mm,
                format!("must be below springs.free_length_mm = {} mm", sp.free_length_mm),
            );
        }
        p.positive("routing_switch.plunger_travel_mm", self.routing_switch.plunger_travel_mm, "mm");

        let or = &self.orbit;
        p.positive("orbit.mu_m3_s2", or.mu_m3_s2, "m^3/s^2");
        p.positive("orbit.initial_radius_km", or.initial_radius_km, "km");

        let rq = &self.requirements;
        p.positive("requirements.first_mode_hz", rq.first_mode_hz, "Hz");
        p.range("requirements.q_factor", rq.q_factor, 0.5, 1000.0, "");
        p.positive("requirements.tip_off_deg_s", rq.tip_off_deg_s, "deg/s");
        p.non_negative(
            "requirements.min_separation_velocity_m_s",
            rq.min_separation_velocity_m_s,
            "m/s",
        );
        p.non_negative("requirements.min_clearance_mm", rq.min_clearance_mm, "mm");
        p.fraction("requirements.success_probability", rq.success_probability, false);

        // Cross-field sense: the stack must fit in the spacecraft it is part of.
        let stack = self.stack_mass_kg();
        if p.list.is_empty() && stack >= sc.initial_mass_kg {
            p.push(
                "spacecraft.initial_mass_kg",
                sc.initial_mass_kg,
                format!(
                    "must exceed the wet stack mass {stack:.4} kg ({} stages x ({} kg dry + {:.4} kg \
                     fuel)); lower stages.count or the stage mass",
                    st.count,
                    st.dry_mass_kg,
                    self.fuel_mass_kg()
                ),
            );
        }
        p.list
    }
}

/// Accumulates problems; every check states the accepted range in words.
#[derive(Default)]
struct Checks {
    list: Vec<Problem>,
}

impl Checks {
    fn push(&mut self, key: &str, value: impl fmt::Display, accepted: String) {
        self.list.push(Problem { key: key.into(), value: value.to_string(), accepted });
    }

    fn positive(&mut self, key: &str, v: f64, unit: &str) {
        if !(v.is_finite() && v > 0.0) {
            self.push(key, v, format!("must be a finite number > 0 {unit}"));
        }
    }

    fn non_negative(&mut self, key: &str, v: f64, unit: &str) {
        if !(v.is_finite() && v >= 0.0) {
            self.push(key, v, format!("must be a finite number >= 0 {unit}"));
        }
    }

    fn range(&mut self, key: &str, v: f64, lo: f64, hi: f64, unit: &str) {
        if !(v.is_finite() && (lo..=hi).contains(&v)) {
            self.push(key, v, format!("must be from {lo} to {hi} {unit}"));
        }
    }

    fn fraction(&mut self, key: &str, v: f64, zero_ok: bool) {
        let ok = v.is_finite() && v <= 1.0 && if zero_ok { v >= 0.0 } else { v > 0.0 };
        if !ok {
            let lo = if zero_ok { "0 <=" } else { "0 <" };
            self.push(key, v, format!("must be a fraction, {lo} value <= 1"));
        }
    }

    fn int_range(&mut self, key: &str, v: u32, lo: u32, hi: u32) {
        if !(lo..=hi).contains(&v) {
            self.push(key, v, format!("must be a whole number from {lo} to {hi}"));
        }
    }
}

#[cfg(test)]
mod tests;
