//! The FMU's variable table (ARCHITECTURE.md "FMU variables"): one row per variable with its value
//! reference, type, causality, variability, unit, range, description and how the code reads and
//! writes it. The C functions and modelDescription.xml both come from [`VARIABLES`], so the
//! interface the importer reads is the interface the code implements.

use staging::model::{
    Inputs, Material, Outputs, Parameters, Pointing, Policy, StagingState, Topology,
};

/// FMI type of a variable; enumerations name their [`EnumType`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// `<Real>`.
    Real,
    /// `<Integer>`.
    Integer,
    /// `<Boolean>`.
    Boolean,
    /// `<Enumeration declaredType=...>` (read and written through `fmi2Get/SetInteger`).
    Enumeration(&'static EnumType),
}

impl Kind {
    /// The type's name in error messages and modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::Enumeration(_) => "Enumeration",
        }
    }
}

/// FMI 2.0 causality of the variables used here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Computed from the parameters during initialization.
    CalculatedParameter,
    /// Set by the master between steps.
    Input,
    /// Read by the master.
    Output,
}

impl Causality {
    /// The attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI 2.0 variability of the variables used here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Constant after initialization.
    Fixed,
    /// Changes only at communication points or events.
    Discrete,
    /// Changes continuously in time.
    Continuous,
}

impl Variability {
    /// The attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// An enumeration type: its name in `<TypeDefinitions>` and its items (value = 1-based index),
/// generated from the library enum's `ALL` (so the FMU's items are the library's, in its order).
#[derive(Debug)]
pub struct EnumType {
    /// `<SimpleType name=...>`.
    pub name: &'static str,
    /// What the type selects.
    pub description: &'static str,
    /// Number of items (`ALL.len()` of the library enum).
    pub len: usize,
    /// `(item name, description)` of the item at 0-based position `i < len`: the library's id.
    pub item: fn(usize) -> (&'static str, &'static str),
}

impl EnumType {
    /// `(name, description)` of every item, in value order (value = position + 1).
    pub fn items(&self) -> impl Iterator<Item = (&'static str, &'static str)> + '_ {
        (0..self.len).map(|i| (self.item)(i))
    }
}

impl PartialEq for EnumType {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

fn policy_description(p: Policy) -> &'static str {
    match p {
        Policy::FireToLifetime => {
            "Every stage fires until its lifetime ends or its fuel runs out (paper section II)"
        }
        Policy::ImmediateEject => {
            "A stage whose thrustFactor drops below 1 is ejected at once (paper section V.A)"
        }
        Policy::HoldAndEject => {
            "A degraded stage fires on for t_n^+ (paper eqs 17-22), then is ejected"
        }
        Policy::BackloadedOptimum => {
            "Optimal firing-time schedule, first stage shortened (thesis eqs 3.77-3.86)"
        }
    }
}

/// `staging.policy`: when the active stage is ejected.
pub static POLICY: EnumType = EnumType {
    name: "StagingPolicy",
    description: "When the active stage is ejected",
    len: Policy::ALL.len(),
    item: |i| (Policy::ALL[i].id(), policy_description(Policy::ALL[i])),
};

/// `staging.wireMaterial`: fuse-wire material, thermal-fuse's materials table.
pub static WIRE_MATERIAL: EnumType = EnumType {
    name: "WireMaterial",
    description: "Fuse-wire material (thermal-fuse materials table)",
    len: Material::ALL.len(),
    item: |i| (Material::ALL[i].id(), Material::ALL[i].name()),
};

/// `staging.wireTopology`: how a stage's fuse wires are connected.
pub static WIRE_TOPOLOGY: EnumType = EnumType {
    name: "WireTopology",
    description: "How a stage's fuse wires are connected to the capacitor",
    len: Topology::ALL.len(),
    item: |i| {
        let t = Topology::ALL[i];
        let d = match t {
            Topology::Parallel => "One branch per wire: each wire melts on its own",
            Topology::Series => {
                "One string: the first wire to melt opens the circuit (more than one wire is refused)"
            }
        };
        (t.id(), d)
    },
};

/// `orbit.pointing`: thrust direction of the embedded orbit.
pub static POINTING: EnumType = EnumType {
    name: "Pointing",
    description: "Thrust direction of the embedded orbit (thesis section 3.1.1)",
    len: Pointing::ALL.len(),
    item: |i| {
        let p = Pointing::ALL[i];
        let d = match p {
            Pointing::Angular => "Thrust along theta-hat (a face kept towards Earth)",
            Pointing::Velocity => "Thrust along the velocity vector",
        };
        (p.id(), d)
    },
};

/// `stagingState`: phase of the staging sequence.
pub static STAGING_STATE: EnumType = EnumType {
    name: "StagingState",
    description: "Phase of the staging sequence",
    len: StagingState::ALL.len(),
    item: |i| {
        let s = StagingState::ALL[i];
        let d = match s {
            StagingState::Firing => "The active stage fires (subject to thrustEnable)",
            StagingState::Charging => "The ultracapacitor charges from bus power",
            StagingState::Fusing => "The capacitor discharges into the fuse wires until they melt",
            StagingState::Exhausted => "No stage is left",
        };
        (s.id(), d)
    },
};

/// Every enumeration type, in `<TypeDefinitions>` order.
pub static ENUM_TYPES: [&EnumType; 5] =
    [&POLICY, &WIRE_MATERIAL, &WIRE_TOPOLOGY, &POINTING, &STAGING_STATE];

/// How the code reads and writes a variable; every value travels as `f64` (integers, booleans
/// as 0/1 and enumerations as their 1-based item value), converted at the C boundary.
#[derive(Clone, Copy)]
pub enum Access {
    /// A parameter field.
    Param {
        /// Reads the field.
        get: fn(&Parameters) -> f64,
        /// Writes the field (the value is already checked against the row's range).
        set: fn(&mut Parameters, f64),
    },
    /// The calculated fuse time, from the built model.
    FuseTime,
    /// An input field.
    Input {
        /// Reads the field.
        get: fn(&Inputs) -> f64,
        /// Writes the field.
        set: fn(&mut Inputs, f64),
    },
    /// An output field.
    Output(fn(&Outputs) -> f64),
}

/// One row of the variable table, built with [`real`], [`integer`], [`boolean`] or
/// [`enumeration`] and the builder methods below.
#[derive(Clone, Copy)]
pub struct Variable {
    /// Structured name (`stage.lifetime`).
    pub name: &'static str,
    /// Value reference, unique over all types.
    pub vr: u32,
    /// FMI type.
    pub kind: Kind,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Unit name from [`UNITS`] (Real only).
    pub unit: Option<&'static str>,
    /// Display unit of that unit (e.g. `h` for a lifetime in s).
    pub display_unit: Option<&'static str>,
    /// Smallest accepted value (inclusive): declared in modelDescription.xml and checked on every
    /// set, the one rule for both. A quantity that must be > 0 declares the smallest positive
    /// normal double ([`Variable::positive`]), as FMI has no exclusive bounds.
    pub min: Option<f64>,
    /// Largest accepted value (inclusive); declared and checked likewise.
    pub max: Option<f64>,
    /// Typical magnitude (Real only).
    pub nominal: Option<f64>,
    /// What the variable is.
    pub description: &'static str,
    /// Read/write path.
    pub access: Access,
}

/// A row of `kind` with no unit, range, description or access yet (an output reading 0 until
/// [`Variable::output`] and friends set the access).
const fn row(vr: u32, name: &'static str, kind: Kind) -> Variable {
    Variable {
        name,
        vr,
        kind,
        causality: Causality::Output,
        variability: Variability::Continuous,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        description: "",
        access: Access::Output(|_| 0.0),
    }
}

/// A Real row.
pub const fn real(vr: u32, name: &'static str) -> Variable {
    row(vr, name, Kind::Real)
}

/// An Integer row.
pub const fn integer(vr: u32, name: &'static str) -> Variable {
    row(vr, name, Kind::Integer)
}

/// A Boolean row.
pub const fn boolean(vr: u32, name: &'static str) -> Variable {
    row(vr, name, Kind::Boolean)
}

/// An Enumeration row of type `ty`, its range 1..=`ty.len`.
pub const fn enumeration(vr: u32, name: &'static str, ty: &'static EnumType) -> Variable {
    row(vr, name, Kind::Enumeration(ty)).min(1.0).max(ty.len as f64)
}

impl Variable {
    /// Unit (a name from [`UNITS`]).
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    /// Display unit.
    pub const fn display(mut self, unit: &'static str) -> Self {
        self.display_unit = Some(unit);
        self
    }
    /// Smallest accepted value (inclusive).
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    /// Largest accepted value (inclusive).
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// Strictly positive: min = the smallest positive normal double (FMI bounds are inclusive).
    pub const fn positive(self) -> Self {
        self.min(f64::MIN_POSITIVE)
    }
    /// Nominal value.
    pub const fn nominal(mut self, nominal: f64) -> Self {
        self.nominal = Some(nominal);
        self
    }
    /// Description.
    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }
    /// A fixed parameter read and written through `get` / `set` on [`Parameters`].
    pub const fn param(
        mut self,
        get: fn(&Parameters) -> f64,
        set: fn(&mut Parameters, f64),
    ) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.access = Access::Param { get, set };
        self
    }
    /// The calculated parameter `staging.fuseTime`.
    pub const fn fuse_time(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self.access = Access::FuseTime;
        self
    }
    /// An input of `variability` read and written through `get` / `set` on [`Inputs`].
    pub const fn input(
        mut self,
        variability: Variability,
        get: fn(&Inputs) -> f64,
        set: fn(&mut Inputs, f64),
    ) -> Self {
        self.causality = Causality::Input;
        self.variability = variability;
        self.access = Access::Input { get, set };
        self
    }
    /// An output of `variability` read from [`Outputs`].
    pub const fn output(mut self, variability: Variability, get: fn(&Outputs) -> f64) -> Self {
        self.causality = Causality::Output;
        self.variability = variability;
        self.access = Access::Output(get);
        self
    }
}

/// A unit definition: name, SI base-unit exponents `(kg, m, s, A)`, display units
/// `(name, factor)` where `display = factor * value`.
pub struct Unit {
    /// Unit name as used in `unit=`.
    pub name: &'static str,
    /// Exponents of kg, m, s, A.
    pub base: [i32; 4],
    /// Display units: `(name, factor)`.
    pub display: &'static [(&'static str, f64)],
}

/// The unit definitions, in `<UnitDefinitions>` order.
pub static UNITS: [Unit; 18] = [
    Unit { name: "kg", base: [1, 0, 0, 0], display: &[("g", 1e3)] },
    Unit { name: "s", base: [0, 0, 1, 0], display: &[("h", 1.0 / 3600.0), ("d", 1.0 / 86_400.0)] },
    Unit { name: "m", base: [0, 1, 0, 0], display: &[("km", 1e-3), ("mm", 1e3)] },
    Unit { name: "N", base: [1, 1, -2, 0], display: &[("mN", 1e3)] },
    Unit { name: "m/s", base: [0, 1, -1, 0], display: &[("km/s", 1e-3)] },
    Unit { name: "m/s2", base: [0, 1, -2, 0], display: &[] },
    Unit { name: "kg/s", base: [1, 0, -1, 0], display: &[] },
    Unit { name: "F", base: [-1, -2, 4, 2], display: &[] },
    Unit { name: "Ohm", base: [1, 2, -3, -2], display: &[("mOhm", 1e3)] },
    Unit { name: "V", base: [1, 2, -3, -1], display: &[] },
    Unit { name: "W", base: [1, 2, -3, 0], display: &[] },
    Unit { name: "m3/s2", base: [0, 3, -2, 0], display: &[] },
    Unit { name: "rad", base: [0, 0, 0, 0], display: &[("deg", 180.0 / std::f64::consts::PI)] },
    Unit { name: "J/kg", base: [0, 2, -2, 0], display: &[] },
    Unit { name: "J", base: [1, 2, -2, 0], display: &[("mJ", 1e3)] },
    Unit { name: "N.m.s", base: [1, 2, -1, 0], display: &[] },
    Unit { name: "kg.m2", base: [1, 2, 0, 0], display: &[] },
    Unit {
        name: "rad/s",
        base: [0, 0, -1, 0],
        display: &[("deg/s", 180.0 / std::f64::consts::PI)],
    },
];

fn b(v: bool) -> f64 {
    if v { 1.0 } else { 0.0 }
}

/// 1-based item value of `item` in `all`.
fn index_of<T: PartialEq>(all: &[T], item: T) -> f64 {
    all.iter().position(|x| *x == item).map_or(0.0, |i| (i + 1) as f64)
}

/// The item with 1-based value `v` (the caller has checked `1 <= v <= all.len()`).
fn item<T: Copy>(all: &[T], v: f64) -> T {
    let i = (v as usize).clamp(1, all.len()) - 1;
    all[i]
}

const C: Variability = Variability::Continuous;
const D: Variability = Variability::Discrete;

/// The variable table, in modelDescription.xml order (its 1-based position is the index that
/// `<ModelStructure>` refers to). Value references: parameters 1.., inputs 100.., outputs 200..;
/// new rows take new value references (the two staging rows added for issue 13 are 27 and 28;
/// issue 23's power, geometry and ejection rows are 29-35, 104 and 221-232).
pub static VARIABLES: &[Variable] = &[
    // --- parameters -------------------------------------------------------------------------
    real(1, "spacecraft.initialMass")
        .unit("kg")
        .positive()
        .nominal(4.0)
        .describe("Wet mass at t = 0 including the whole stack (must exceed stage.count x (dryMass + fuelMass))")
        .param(|p| p.initial_mass, |p, v| p.initial_mass = v),
    integer(2, "stage.count")
        .min(1.0)
        .max(staging::model::MAX_STAGES as f64)
        .describe("Number of stages in the stack")
        .param(|p| f64::from(p.stage_count), |p, v| p.stage_count = v as u32),
    real(3, "stage.dryMass")
        .unit("kg")
        .positive()
        .nominal(0.1)
        .describe("Dry mass of one stage, dropped at its ejection")
        .param(|p| p.stage_dry_mass, |p, v| p.stage_dry_mass = v),
    real(4, "stage.fuelMass")
        .unit("kg")
        .min(0.0)
        .nominal(0.1)
        .describe("Fuel loaded in one stage; unburnt fuel leaves with the stage")
        .param(|p| p.stage_fuel_mass, |p, v| p.stage_fuel_mass = v),
    real(5, "stage.lifetime")
        .unit("s")
        .display("h")
        .positive()
        .nominal(1.8e6)
        .describe("Mean stage lifetime (operating time)")
        .param(|p| p.lifetime, |p, v| p.lifetime = v),
    real(6, "stage.lifetimeSigma")
        .unit("s")
        .display("h")
        .min(0.0)
        .nominal(1.8e5)
        .describe("Standard deviation of the stage lifetime (paper eq 13), at most stage.lifetime / 3")
        .param(|p| p.lifetime_sigma, |p, v| p.lifetime_sigma = v),
    integer(7, "stage.lifetimeSeed")
        .min(0.0)
        .max(i32::MAX as f64)
        .describe("0 = every stage lives the mean lifetime; otherwise seed of normal lifetime draws (Monte Carlo through the FMU)")
        .param(|p| p.lifetime_seed as f64, |p, v| p.lifetime_seed = v as u64),
    real(8, "thruster.thrust")
        .unit("N")
        .display("mN")
        .positive()
        .nominal(6.4e-4)
        .describe("Operating thrust of the active stage at throttle input 1 (a design throttle is already in it)")
        .param(|p| p.thrust, |p, v| p.thrust = v),
    real(9, "thruster.specificImpulse")
        .unit("s")
        .positive()
        .nominal(1000.0)
        .describe("Specific impulse; exhaust velocity c = Isp g0 (paper eq 4)")
        .param(|p| p.specific_impulse, |p, v| p.specific_impulse = v),
    real(10, "thruster.dutyCycle")
        .positive()
        .max(1.0)
        .describe("Fraction of time the thruster fires, modelled as reduced continuous thrust (margins paper); > 0")
        .param(|p| p.duty_cycle, |p, v| p.duty_cycle = v),
    real(11, "mission.deltaVTarget")
        .unit("m/s")
        .display("km/s")
        .positive()
        .nominal(2695.0)
        .describe("Mission Delta-V the success probability refers to")
        .param(|p| p.delta_v_target, |p, v| p.delta_v_target = v),
    real(12, "mission.successSigmas")
        .min(0.0)
        .max(staging::model::MAX_SUCCESS_SIGMAS)
        .describe("k of the k-sigma worst case (paper eqs 16, 19)")
        .param(|p| p.success_sigmas, |p, v| p.success_sigmas = v),
    enumeration(13, "staging.policy", &POLICY)
        .describe("When the active stage is ejected")
        .param(|p| index_of(&Policy::ALL, p.policy), |p, v| p.policy = item(&Policy::ALL, v)),
    real(14, "staging.capacitance")
        .unit("F")
        .positive()
        .nominal(4.0)
        .describe("Ultracapacitor capacitance")
        .param(|p| p.capacitance, |p, v| p.capacitance = v),
    real(15, "staging.esr")
        .unit("Ohm")
        .display("mOhm")
        .min(0.0)
        .nominal(0.2)
        .describe("Equivalent series resistance of the ultracapacitor")
        .param(|p| p.esr, |p, v| p.esr = v),
    real(16, "staging.chargeVoltage")
        .unit("V")
        .positive()
        .nominal(4.4)
        .describe("Voltage the capacitor is charged to before fusing")
        .param(|p| p.charge_voltage, |p, v| p.charge_voltage = v),
    real(17, "staging.chargePower")
        .unit("W")
        .positive()
        .nominal(0.05)
        .describe("Bus power drawn while charging")
        .param(|p| p.charge_power, |p, v| p.charge_power = v),
    enumeration(18, "staging.wireMaterial", &WIRE_MATERIAL)
        .describe("Fuse-wire material")
        .param(
            |p| index_of(&Material::ALL, p.wire_material),
            |p, v| p.wire_material = item(&Material::ALL, v),
        ),
    real(19, "staging.wireDiameter")
        .unit("m")
        .display("mm")
        .positive()
        .nominal(2.03e-4)
        .describe("Fuse-wire diameter")
        .param(|p| p.wire_diameter, |p, v| p.wire_diameter = v),
    real(20, "staging.wireLength")
        .unit("m")
        .display("mm")
        .positive()
        .nominal(6.35e-3)
        .describe("Fuse-wire free length between the terminals")
        .param(|p| p.wire_length, |p, v| p.wire_length = v),
    integer(21, "staging.wiresPerStage")
        .min(1.0)
        .max(staging::model::MAX_WIRES_PER_STAGE as f64)
        .describe("Fuse wires per stage (one per mechanism), connected as staging.wireTopology")
        .param(|p| f64::from(p.wires_per_stage), |p, v| p.wires_per_stage = v as u32),
    enumeration(27, "staging.wireTopology", &WIRE_TOPOLOGY)
        .describe("How a stage's fuse wires are connected: parallel (each melts on its own) or series (the first melt opens the circuit)")
        .param(
            |p| index_of(&Topology::ALL, p.wire_topology),
            |p, v| p.wire_topology = item(&Topology::ALL, v),
        ),
    real(28, "staging.harnessResistance")
        .unit("Ohm")
        .display("mOhm")
        .min(0.0)
        .nominal(0.01)
        .describe("Lead and contact resistance in series with the fuse wires")
        .param(|p| p.harness_resistance, |p, v| p.harness_resistance = v),
    boolean(22, "orbit.enabled")
        .describe("Integrate the embedded planar orbit (escape detection)")
        .param(|p| b(p.orbit_enabled), |p, v| p.orbit_enabled = v != 0.0),
    real(23, "orbit.mu")
        .unit("m3/s2")
        .positive()
        .nominal(3.986e14)
        .describe("Gravitational parameter of the central body")
        .param(|p| p.orbit_mu, |p, v| p.orbit_mu = v),
    real(24, "orbit.initialRadius")
        .unit("m")
        .display("km")
        .positive()
        .nominal(4.2164e7)
        .describe("Radius of the initial circular orbit")
        .param(|p| p.orbit_initial_radius, |p, v| p.orbit_initial_radius = v),
    enumeration(25, "orbit.pointing", &POINTING)
        .describe("Thrust direction of the embedded orbit")
        .param(
            |p| index_of(&Pointing::ALL, p.orbit_pointing),
            |p, v| p.orbit_pointing = item(&Pointing::ALL, v),
        ),
    real(29, "thruster.efficiency")
        .positive()
        .max(1.0)
        .nominal(0.5)
        .describe("Jet power F c / 2 over the thrusters' electrical input power (default 0.5: an assumption for electrospray emitters, not in the source papers)")
        .param(|p| p.thruster_efficiency, |p, v| p.thruster_efficiency = v),
    real(30, "thruster.ppuEfficiency")
        .positive()
        .max(1.0)
        .nominal(0.92)
        .describe("Thrusters' input power over the PPU's bus draw (default 0.92: the margins paper's typical down-converter)")
        .param(|p| p.ppu_efficiency, |p, v| p.ppu_efficiency = v),
    real(31, "stack.baseSide")
        .unit("m")
        .display("mm")
        .positive()
        .nominal(0.1)
        .describe("Side of the square footprint of the bus and the stages (the mechanism model's boxes)")
        .param(|p| p.base_side, |p, v| p.base_side = v),
    real(32, "bus.height")
        .unit("m")
        .display("mm")
        .min(0.0)
        .nominal(0.14)
        .describe("Height of the bus box along the stack axis z (the bus's outer face is z = 0)")
        .param(|p| p.bus_height, |p, v| p.bus_height = v),
    real(33, "stage.height")
        .unit("m")
        .display("mm")
        .positive()
        .nominal(0.02)
        .describe("Height of one stage box along z; the stages stack outwards from the bus, stage 1 outermost")
        .param(|p| p.stage_height, |p, v| p.stage_height = v),
    real(34, "ejection.separationEnergy")
        .unit("J")
        .display("mJ")
        .min(0.0)
        .nominal(0.01)
        .describe("Kinetic energy of the relative motion an ejection gives (reduced mass x v_rel^2 / 2), from stagesim's mechanism analysis of the design; 0 = not given")
        .param(|p| p.separation_energy, |p, v| p.separation_energy = v),
    real(35, "ejection.angularImpulse")
        .unit("N.m.s")
        .min(0.0)
        .nominal(1e-5)
        .describe("Angular momentum an ejection gives the rest of the spacecraft about a lateral axis, from stagesim's mechanism analysis; 0 = not given")
        .param(|p| p.angular_impulse, |p, v| p.angular_impulse = v),
    // --- calculated parameter -------------------------------------------------------------------
    real(26, "staging.fuseTime")
        .unit("s")
        .min(0.0)
        .nominal(0.1)
        .describe("Time the capacitor discharge takes to melt a stage's fuse wires (thermal-fuse)")
        .fuse_time(),
    // --- inputs ---------------------------------------------------------------------------------
    real(100, "throttle")
        .min(0.0)
        .max(1.0)
        .describe("Command on thruster.thrust, the operating thrust (thrust and mass flow scale with it, Isp fixed; while it is above 0 the stage uses its lifetime at the duty cycle)")
        .input(C, |i| i.throttle, |i, v| i.throttle = v),
    real(101, "thrustFactor")
        .min(0.0)
        .max(1.0)
        .describe("Degradation of the stage now firing: thrust zeta F (paper section V.A). It applies to whichever stage fires: restore it to 1 when activeStage changes (stagesEjected and ejection.time tell), or the next stage fires degraded too; under immediateEject a value held below 1 ejects every later stage at once")
        .input(C, |i| i.thrust_factor, |i, v| i.thrust_factor = v),
    boolean(102, "thrustEnable")
        .describe("false = missed-thrust period: no thrust, no lifetime consumed")
        .input(D, |i| b(i.thrust_enable), |i, v| i.thrust_enable = v != 0.0),
    boolean(103, "ejectCommand")
        .describe("A rising edge ejects the active stage (charging starts at once)")
        .input(D, |i| b(i.eject_command), |i, v| i.eject_command = v != 0.0),
    real(104, "power.available")
        .unit("W")
        .min(0.0)
        .nominal(10.0)
        .describe("Bus power propulsion may draw now. Below what the thrusters need (thrust x c / (2 thruster.efficiency thruster.ppuEfficiency)), thrust, mass flow and lifetime use fall in proportion; the charger draws at most this. The start value, 1e9 W, limits only a demand above a gigawatt")
        .input(C, |i| i.power_available, |i, v| i.power_available = v),
    // --- outputs --------------------------------------------------------------------------------
    real(200, "mass").unit("kg").min(0.0).nominal(4.0).describe("Spacecraft mass").output(C, |o| o.mass),
    real(201, "fuelMass")
        .unit("kg")
        .min(0.0)
        .nominal(1.0)
        .describe("Fuel left on board (active and unfired stages)")
        .output(C, |o| o.fuel_mass),
    real(202, "thrust")
        .unit("N")
        .display("mN")
        .min(0.0)
        .nominal(6.4e-4)
        .describe("Current thrust averaged over the duty cycle: thruster.thrust x throttle x thrustFactor x thruster.dutyCycle")
        .output(C, |o| o.thrust),
    real(203, "massFlow")
        .unit("kg/s")
        .min(0.0)
        .nominal(6.5e-8)
        .describe("Current fuel mass flow averaged over the duty cycle (positive = consumed)")
        .output(C, |o| o.mass_flow),
    real(204, "acceleration")
        .unit("m/s2")
        .min(0.0)
        .nominal(1.6e-4)
        .describe("Thrust / mass")
        .output(C, |o| o.acceleration),
    real(205, "deltaV")
        .unit("m/s")
        .display("km/s")
        .min(0.0)
        .nominal(2695.0)
        .describe("Delta-V achieved so far (rocket equation per arc)")
        .output(C, |o| o.delta_v),
    integer(206, "activeStage")
        .min(0.0)
        .describe("1-based index of the stage being fired or staged; 0 when exhausted")
        .output(D, |o| f64::from(o.active_stage)),
    integer(207, "stagesEjected")
        .min(0.0)
        .describe("Stages released so far")
        .output(D, |o| f64::from(o.stages_ejected)),
    real(208, "stageFiringTime")
        .unit("s")
        .display("h")
        .min(0.0)
        .nominal(1.8e6)
        .describe("Operating time of the active stage so far (lifetime consumed)")
        .output(C, |o| o.stage_firing_time),
    real(209, "totalFiringTime")
        .unit("s")
        .display("h")
        .min(0.0)
        .nominal(1.4e7)
        .describe("Operating time of all stages so far")
        .output(C, |o| o.total_firing_time),
    enumeration(210, "stagingState", &STAGING_STATE)
        .describe("Phase of the staging sequence")
        .output(D, |o| index_of(&StagingState::ALL, o.staging_state)),
    real(211, "capacitorVoltage")
        .unit("V")
        .min(0.0)
        .nominal(4.4)
        .describe("Ultracapacitor voltage")
        .output(C, |o| o.capacitor_voltage),
    real(212, "deltaVCapacity")
        .unit("m/s")
        .display("km/s")
        .min(0.0)
        .nominal(2695.0)
        .describe("Predicted further Delta-V of the remaining stages at throttle 1 and the current thrustFactor (rocket equation with mass drops)")
        .output(C, |o| o.delta_v_capacity),
    real(213, "successProbability")
        .min(0.0)
        .max(1.0)
        .describe("Probability that mission.deltaVTarget is reached: exact law of the loaded stages left (each fires to its normal lifetime, the active one given the life it has used, or to its empty tank), at throttle 1 and the current thrustFactor")
        .output(C, |o| o.success_probability),
    real(214, "holdTimeRequired")
        .unit("s")
        .display("h")
        .min(0.0)
        .nominal(1.8e6)
        .describe("While the active stage fires degraded (0 < thrustFactor < 1): under holdAndEject the firing time left before it is ejected (paper eq 22); under the other policies the hold eq 22 would ask from now (advice only, no hold is applied). 0 otherwise")
        .output(C, |o| o.hold_time_required),
    real(215, "orbit.r")
        .unit("m")
        .display("km")
        .nominal(4.2164e7)
        .describe("Orbit radius (0 with the orbit off)")
        .output(C, |o| o.orbit_r),
    real(216, "orbit.theta")
        .unit("rad")
        .display("deg")
        .describe("Polar angle")
        .output(C, |o| o.orbit_theta),
    real(217, "orbit.vr")
        .unit("m/s")
        .display("km/s")
        .nominal(3.0e3)
        .describe("Radial velocity")
        .output(C, |o| o.orbit_vr),
    real(218, "orbit.vtheta")
        .unit("m/s")
        .display("km/s")
        .nominal(3.0e3)
        .describe("Transverse velocity")
        .output(C, |o| o.orbit_vtheta),
    real(219, "orbit.specificEnergy")
        .unit("J/kg")
        .nominal(4.7e6)
        .describe("Specific orbital energy v^2/2 - mu/r (thesis eq 3.70)")
        .output(C, |o| o.orbit_specific_energy),
    boolean(220, "orbit.escaped")
        .describe("The specific energy has reached zero")
        .output(D, |o| b(o.orbit_escaped)),
    real(221, "power.demand")
        .unit("W")
        .min(0.0)
        .nominal(7.0)
        .describe("Bus power propulsion draws now: thrust x c / (2 thruster.efficiency thruster.ppuEfficiency) while firing, the charger while charging; never above power.available")
        .output(C, |o| o.power_demand),
    real(232, "power.energyDrawn")
        .unit("J")
        .min(0.0)
        .nominal(1.0e8)
        .describe("Bus energy propulsion has drawn since the start: the integral of power.demand, for a power model's energy books")
        .output(C, |o| o.power_energy),
    real(222, "thrust.radial")
        .unit("N")
        .display("mN")
        .nominal(6.4e-4)
        .describe("Thrust along r-hat of the orbit frame, from orbit.pointing (0 with the orbit off)")
        .output(C, |o| o.thrust_radial),
    real(223, "thrust.tangential")
        .unit("N")
        .display("mN")
        .nominal(6.4e-4)
        .describe("Thrust along theta-hat of the orbit frame, from orbit.pointing (all of it with the orbit off)")
        .output(C, |o| o.thrust_tangential),
    real(224, "thrust.bodyZ")
        .unit("N")
        .display("mN")
        .max(0.0)
        .nominal(6.4e-4)
        .describe("Thrust along the body's stack axis z: -thrust, as the outermost stage's thrusters exhaust outwards (+z) and push towards the bus (no x, y components)")
        .output(C, |o| o.thrust_body_z),
    real(225, "centerOfMass.z")
        .unit("m")
        .display("mm")
        .min(0.0)
        .nominal(0.1)
        .describe("Centre of mass on the stack axis z from the bus's outer face (bus and attached stages as uniform boxes)")
        .output(C, |o| o.center_of_mass_z),
    real(226, "inertia.xx")
        .unit("kg.m2")
        .min(0.0)
        .nominal(0.03)
        .describe("Moment of inertia about the body x axis through the centre of mass")
        .output(C, |o| o.inertia[0]),
    real(227, "inertia.yy")
        .unit("kg.m2")
        .min(0.0)
        .nominal(0.03)
        .describe("Moment of inertia about the body y axis through the centre of mass")
        .output(C, |o| o.inertia[1]),
    real(228, "inertia.zz")
        .unit("kg.m2")
        .min(0.0)
        .nominal(0.007)
        .describe("Moment of inertia about the stack axis z through the centre of mass")
        .output(C, |o| o.inertia[2]),
    real(229, "ejection.time")
        .unit("s")
        .display("d")
        .min(0.0)
        .nominal(1.8e6)
        .describe("Release time of the last ejection (0 before the first)")
        .output(D, |o| o.ejection_time),
    real(230, "ejection.busDeltaV")
        .unit("m/s")
        .min(0.0)
        .nominal(0.01)
        .describe("Velocity change the last ejection gave the rest of the spacecraft, along -z: sqrt(2 E mu) / M with E = ejection.separationEnergy (momentum conservation)")
        .output(D, |o| o.ejection_bus_delta_v),
    real(231, "ejection.busTipOffRate")
        .unit("rad/s")
        .display("deg/s")
        .min(0.0)
        .nominal(1e-3)
        .describe("Angular rate the last ejection gave the rest of the spacecraft: ejection.angularImpulse / inertia.xx after the release")
        .output(D, |o| o.ejection_bus_tip_off_rate),
];

/// The parameters `staging.fuseTime` is computed from (the circuit `staging::model::Circuit`
/// solves with thermal-fuse): its `<InitialUnknowns>` dependencies. A unit test checks that each
/// of them moves the fuse time and that the other parameters do not.
pub static FUSE_TIME_DEPENDS_ON: &[&str] = &[
    "staging.capacitance",
    "staging.esr",
    "staging.chargeVoltage",
    "staging.wireMaterial",
    "staging.wireDiameter",
    "staging.wireLength",
    "staging.wiresPerStage",
    "staging.wireTopology",
    "staging.harnessResistance",
];

/// The parameters an FMU instance starts with: the baseline of [`Parameters::baseline`] with the
/// embedded orbit on, so the default experiment is the baseline's GEO escape (paper section VI).
pub fn default_parameters() -> Parameters {
    Parameters { orbit_enabled: true, ..Parameters::baseline() }
}

/// The row with value reference `vr`.
pub fn find(vr: u32) -> Option<&'static Variable> {
    // Value references are grouped (1.., 100.., 200..); a linear scan over some 50 rows is a few
    // ns and needs no lookup structure.
    VARIABLES.iter().find(|v| v.vr == vr)
}

/// The 1-based index of a row in [`VARIABLES`] (what `<ModelStructure>` refers to).
pub fn index(var: &Variable) -> usize {
    VARIABLES.iter().position(|v| v.vr == var.vr).map_or(0, |i| i + 1)
}

/// Checks `value` for `var`: finite, integral for Integer/Enumeration, within `[min, max]`.
/// The error names the variable, the value and the accepted range.
pub fn check(var: &Variable, value: f64) -> Result<(), String> {
    // A `positive()` bound reads as the open interval it stands for.
    let low = |lo: f64| {
        if lo == f64::MIN_POSITIVE { "(0".to_string() } else { format!("[{}", real_text(lo)) }
    };
    let range = || match (var.min, var.max) {
        (Some(lo), Some(hi)) => format!("{}, {}]", low(lo), real_text(hi)),
        (Some(lo), None) => format!("{}, inf)", low(lo)),
        (None, Some(hi)) => format!("(-inf, {}]", real_text(hi)),
        (None, None) => "any finite value".to_string(),
    };
    let unit = var.unit.map(|u| format!(" {u}")).unwrap_or_default();
    let shown = real_text(value);
    if !value.is_finite() {
        return Err(format!(
            "{} = {shown}{unit} is not finite: expected {}{unit}",
            var.name,
            range()
        ));
    }
    if matches!(var.kind, Kind::Integer | Kind::Enumeration(_)) && value.fract() != 0.0 {
        return Err(format!("{} = {shown} is not an integer", var.name));
    }
    if var.min.is_some_and(|lo| value < lo) || var.max.is_some_and(|hi| value > hi) {
        return Err(format!(
            "{} = {shown}{unit} is out of range: expected {}{unit}",
            var.name,
            range()
        ));
    }
    Ok(())
}

/// A real as modelDescription.xml and the log write it: shortest round-trip digits, with an
/// exponent for very small or large magnitudes (`2.2250738585072014e-308`, not 330 digits).
pub fn real_text(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}
