//! The TOML scenario: one staged-propulsion design, in the units an engineer writes down.
//!
//! Keys carry their unit (`lifetime_h`, `thrust_mn`); [`crate::design::Design::resolve`] turns a
//! scenario into SI values once, and that resolved design is all the analyses ever see.
//!
//! A scenario file may give only what differs from the embedded default
//! ([`DEFAULT_TOML`], `scenarios/3u-minimum.toml`: paper Table 1 baseline): its tables are laid
//! over the default's key by key ([`overlay`]). Unknown keys are errors, with a hint when the key
//! looks like a known one in another unit (`thrust_n` -> `thrust_mn`, mN); `--set section.key=value`
//! overrides ([`Override`]) go through the same checks. Parsing rejects wrong types (serde);
//! [`Scenario::problems`] then checks physical sense and names the key, the value and the accepted
//! range of every problem found, all in one run.

mod keys;
mod sized;
mod space;

pub use keys::{Override, overlay};
pub use sized::OrAuto;
pub use space::{Bound, DesignSpace, Kind, Objective, VARIABLES, Variable};

use serde::{Deserialize, Serialize};
use serde_with::{As, DisplayFromStr};
use staging::model::{MAX_SUCCESS_SIGMAS, MAX_WIRES_PER_STAGE};
use std::fmt;

/// The default scenario's commented TOML text (paper Table 1 baseline on a 3U CubeSat).
pub const DEFAULT_TOML: &str = include_str!("../../../scenarios/3u-minimum.toml");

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
    /// Manufacturing and assembly tolerances (one sigma) the separation study samples.
    pub tolerances: Tolerances,
    /// What `stagesim design` may change (bounds of the design variables) and minimises.
    pub design: DesignSpace,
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
    /// Number of stages, or `"auto"`: the fewest whose exact Delta-V reaches the mission target
    /// (rocket equation per stage, [`staging::exact::stages_required`]).
    pub count: OrAuto<u32>,
    /// Dry mass of one stage, kg.
    pub dry_mass_kg: f64,
    /// Propellant of one stage, kg; `None` means F L / c (one lifetime's worth).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fuel_mass_kg: Option<f64>,
    /// Mean firing lifetime of one stage, h.
    pub lifetime_h: f64,
    /// Standard deviation of the lifetime, h; at most a third of `lifetime_h` (the normal
    /// lifetime model, checked in the design resolution).
    pub lifetime_sigma_h: f64,
    /// Side of the square stage footprint, mm.
    pub base_side_mm: f64,
    /// Height of one stage, mm, or `"auto"`: thesis eq 3.41 from the iEPS component heights and
    /// the stage's fuel.
    pub height_mm: OrAuto<f64>,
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
    /// Jet power `F c / 2` over the thrusters' electrical input power, (0, 1]; what the power
    /// the FMU's `power.available` must cover follows from it. Not in the source papers: the
    /// default 0.5 is an assumption for ionic-liquid electrospray emitters.
    #[serde(default = "default_thruster_efficiency")]
    pub efficiency: f64,
    /// The thrusters' input power over what the PPU draws from the bus, (0, 1]. Default 0.92:
    /// the margins paper's typical high-voltage down-converter efficiency (a peak value, taken
    /// for the whole PPU: an assumption).
    #[serde(default = "default_ppu_efficiency")]
    pub ppu_efficiency: f64,
}

fn default_thruster_efficiency() -> f64 {
    staging::model::Parameters::baseline().thruster_efficiency
}

fn default_ppu_efficiency() -> f64 {
    staging::model::Parameters::baseline().ppu_efficiency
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
    /// When a stage is released (`fire-to-lifetime`, `immediate-eject`, `hold-and-eject`,
    /// `backloaded-optimum`; `staging::model::Policy`).
    #[serde(with = "As::<DisplayFromStr>")]
    pub policy: staging::model::Policy,
    /// Ultracapacitor capacitance, F.
    pub capacitance_f: f64,
    /// Ultracapacitor equivalent series resistance, Ohm.
    pub esr_ohm: f64,
    /// Voltage the capacitor is charged to, V.
    pub charge_voltage_v: f64,
    /// Average bus power available for charging, W.
    pub charge_power_w: f64,
    /// Rated voltage of the capacitor, V (thesis 2.4.1: the Tecate PBL-4.0/5.4 is rated 5.4 V).
    pub capacitor_rated_voltage_v: f64,
    /// Rated pulse current of the capacitor, A, or `"auto"`: the datasheet convention at the
    /// fusing pulse's duration (`thermal_fuse::capacitor`).
    pub capacitor_pulse_current_a: OrAuto<f64>,
    /// Mass of the capacitor, kg, or `"auto"`: the documented ultracapacitor family's mass for
    /// its capacitance and rated voltage (`thermal_fuse::capacitor`).
    pub capacitor_mass_kg: OrAuto<f64>,
    /// Volume of the capacitor, cm^3, or `"auto"`: the family's volume.
    pub capacitor_volume_cm3: OrAuto<f64>,
    /// Lead and contact resistance in series with the wires, Ohm.
    pub harness_resistance_ohm: f64,
    /// Fuse-wire material, by its thermal-fuse name (`ss304`, `nichrome`, ...).
    #[serde(with = "As::<DisplayFromStr>")]
    pub wire_material: thermal_fuse::Material,
    /// Wire diameter, mm.
    pub wire_diameter_mm: f64,
    /// Free wire length between the terminals, mm.
    pub wire_length_mm: f64,
    /// Fuse-wire mechanisms per stage interface, 1 to 16. Every analysis takes any count: the
    /// fuse circuit has that many wires, the vibration chain `N A E / L` per interface, the
    /// ejection model places them evenly on a 40 mm radius circle
    /// ([`mechanism::InterfaceSpec::default_with`]). The thesis builds 2 or 4 (Fig 2-5), and the
    /// Fig 2-5 sweep of `modes` always shows those two.
    pub mechanisms_per_stage: u32,
    /// How one stage's wires are connected to the capacitor (`parallel`, `series`).
    #[serde(with = "As::<DisplayFromStr>")]
    pub wire_topology: thermal_fuse::Topology,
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
    /// Thrust pointing law (`angular`, `velocity`; `staging::trajectory::PointingLaw`).
    #[serde(with = "As::<DisplayFromStr>")]
    pub pointing: staging::trajectory::PointingLaw,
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
    /// Largest charge voltage as a fraction of the capacitor's rated voltage, (0, 1].
    pub capacitor_voltage_derating: f64,
    /// Quasi-static acceleration along the stack axis while the spacecraft is handled on the
    /// ground (the stages hanging from their wires), in g.
    pub handling_load_g: f64,
}

/// One-sigma tolerances of the hardware: what the separation study and the fuse's release-skew
/// Monte Carlo sample. A designer buys tighter ones (matched springs, balanced stages, sorted
/// wire), so `stagesim design` may search them within `[design]` bounds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    /// Spring rate, percent of the nominal rate, per spring.
    pub spring_rate_sigma_pct: f64,
    /// Spring free length, mm, per spring.
    pub spring_free_length_sigma_mm: f64,
    /// Stage CG offset from the stack axis, mm, in x and in y.
    pub cg_offset_sigma_mm: f64,
    /// Fuse-wire diameter, um, per wire (it sets each wire's fuse time, so the release skew).
    pub wire_diameter_sigma_um: f64,
    /// Fuse-wire contact resistance about the nominal zero, mOhm, per wire (truncated at zero).
    pub contact_resistance_sigma_mohm: f64,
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
        Self::parse(DEFAULT_TOML, &[]).expect("the embedded default scenario is valid (tested)")
    }

    /// Parses and validates a scenario text laid over the embedded default (a file may give only
    /// what differs from it).
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        Self::parse(text, &[])
    }

    /// Parses `text` (partial: laid over the default), applies the `overrides` in order, and
    /// validates. Every unknown key and every out-of-range value is reported in one error.
    pub fn parse(text: &str, overrides: &[Override]) -> Result<Self, ScenarioError> {
        let mut user: toml::Table =
            toml::from_str(text).map_err(|e| ScenarioError::Parse(e.to_string()))?;
        for o in overrides {
            o.apply(&mut user);
        }
        let merged = overlay(user)?;
        let scenario =
            Scenario::deserialize(merged).map_err(|e| ScenarioError::Parse(e.to_string()))?;
        let problems = scenario.problems();
        if problems.is_empty() { Ok(scenario) } else { Err(ScenarioError::Invalid(problems)) }
    }

    /// The scenario as TOML text (every key, no comments): what a report stores beside itself.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_else(|e| format!("# not representable as TOML: {e}\n"))
    }

    /// Every problem of a single field, each naming key, value and accepted range. Problems that
    /// need several fields together (the stack must fit the spacecraft) belong to the resolution,
    /// [`crate::design::Design::resolve`].
    pub fn problems(&self) -> Vec<Problem> {
        let mut p = Checks::default();
        let sc = &self.spacecraft;
        p.positive("spacecraft.initial_mass_kg", sc.initial_mass_kg, "kg");
        p.positive("spacecraft.volume_u", sc.volume_u, "U");

        let st = &self.stages;
        if let OrAuto::Value(n) = st.count {
            p.int_range("stages.count", n, 1, MAX_STAGES);
        }
        p.positive("stages.dry_mass_kg", st.dry_mass_kg, "kg");
        if let Some(fuel) = st.fuel_mass_kg {
            p.positive("stages.fuel_mass_kg", fuel, "kg");
        }
        p.positive("stages.lifetime_h", st.lifetime_h, "h");
        p.non_negative("stages.lifetime_sigma_h", st.lifetime_sigma_h, "h");
        p.positive("stages.base_side_mm", st.base_side_mm, "mm");
        if let OrAuto::Value(h) = st.height_mm {
            p.positive("stages.height_mm", h, "mm");
        }

        let th = &self.thruster;
        p.positive("thruster.thrust_mn", th.thrust_mn, "mN");
        p.positive("thruster.specific_impulse_s", th.specific_impulse_s, "s");
        p.fraction("thruster.duty_cycle", th.duty_cycle, false);
        p.fraction("thruster.efficiency", th.efficiency, false);
        p.fraction("thruster.ppu_efficiency", th.ppu_efficiency, false);
        p.fraction("thruster.throttle", th.throttle, false);

        let mi = &self.mission;
        if mi.target == Target::DeltaV {
            p.positive("mission.delta_v_m_s", mi.delta_v_m_s, "m/s");
        } else {
            p.non_negative("mission.delta_v_m_s", mi.delta_v_m_s, "m/s");
        }
        p.range("mission.success_sigmas", mi.success_sigmas, 0.0, MAX_SUCCESS_SIGMAS, "sigmas");

        let sg = &self.staging;
        p.positive("staging.capacitance_f", sg.capacitance_f, "F");
        p.positive("staging.esr_ohm", sg.esr_ohm, "Ohm");
        p.positive("staging.charge_voltage_v", sg.charge_voltage_v, "V");
        p.positive("staging.charge_power_w", sg.charge_power_w, "W");
        p.positive("staging.capacitor_rated_voltage_v", sg.capacitor_rated_voltage_v, "V");
        for (key, v, unit) in [
            ("staging.capacitor_pulse_current_a", sg.capacitor_pulse_current_a, "A"),
            ("staging.capacitor_mass_kg", sg.capacitor_mass_kg, "kg"),
            ("staging.capacitor_volume_cm3", sg.capacitor_volume_cm3, "cm^3"),
        ] {
            if let OrAuto::Value(x) = v {
                p.positive(key, x, unit);
            }
        }
        p.non_negative("staging.harness_resistance_ohm", sg.harness_resistance_ohm, "Ohm");
        p.positive("staging.wire_diameter_mm", sg.wire_diameter_mm, "mm");
        p.positive("staging.wire_length_mm", sg.wire_length_mm, "mm");
        p.int_range(
            "staging.mechanisms_per_stage",
            sg.mechanisms_per_stage,
            1,
            MAX_WIRES_PER_STAGE,
        );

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
        p.range(
            "requirements.q_factor",
            rq.q_factor,
            1.0,
            1000.0,
            "(Q = 1 / (2 damping ratio), as the vibration model takes it)",
        );
        p.positive("requirements.tip_off_deg_s", rq.tip_off_deg_s, "deg/s");
        p.non_negative(
            "requirements.min_separation_velocity_m_s",
            rq.min_separation_velocity_m_s,
            "m/s",
        );
        p.non_negative("requirements.min_clearance_mm", rq.min_clearance_mm, "mm");
        p.fraction("requirements.success_probability", rq.success_probability, false);
        if rq.success_probability == 1.0 {
            p.push(
                "requirements.success_probability",
                1,
                "must be below 1: normal stage lifetimes never make success certain".into(),
            );
        }
        p.fraction("requirements.capacitor_voltage_derating", rq.capacitor_voltage_derating, false);
        p.range("requirements.handling_load_g", rq.handling_load_g, 0.0, 100.0, "g");

        let tl = &self.tolerances;
        p.range("tolerances.spring_rate_sigma_pct", tl.spring_rate_sigma_pct, 0.0, 30.0, "%");
        // At most a tenth (a quarter for the wire) of the nominal it scatters, once that nominal
        // is valid (a bad nominal is its own problem above).
        for (key, v, base, share, unit, of) in [
            (
                "tolerances.spring_free_length_sigma_mm",
                tl.spring_free_length_sigma_mm,
                self.springs.free_length_mm,
                0.1,
                "mm",
                "10 % of springs.free_length_mm",
            ),
            (
                "tolerances.cg_offset_sigma_mm",
                tl.cg_offset_sigma_mm,
                self.stages.base_side_mm,
                0.1,
                "mm",
                "10 % of stages.base_side_mm",
            ),
            (
                "tolerances.wire_diameter_sigma_um",
                tl.wire_diameter_sigma_um,
                self.staging.wire_diameter_mm * 1e3,
                0.25,
                "um",
                "25 % of staging.wire_diameter_mm",
            ),
        ] {
            if base.is_finite() && base > 0.0 {
                p.range(key, v, 0.0, share * base, &format!("{unit} (at most {of})"));
            } else {
                p.non_negative(key, v, unit);
            }
        }
        p.non_negative(
            "tolerances.contact_resistance_sigma_mohm",
            tl.contact_resistance_sigma_mohm,
            "mOhm",
        );
        self.design.problems(&mut p);
        p.list
    }
}

/// Most stages a scenario may ask for: the time-domain model's and the FMU's limit, one value
/// (a CubeSat carries far fewer; the review's per-stage analyses are sized for it).
pub use staging::model::MAX_STAGES;

/// Accumulates problems; every check states the accepted range in words.
#[derive(Default)]
pub(crate) struct Checks {
    /// The problems found so far.
    pub(crate) list: Vec<Problem>,
}

impl Checks {
    /// Records one problem.
    pub(crate) fn push(&mut self, key: &str, value: impl fmt::Display, accepted: String) {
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
