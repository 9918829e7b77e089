//! The FMU's variable table (DESIGN.md "FMU variables"): one row per variable with its value
//! reference, type, causality, variability, unit, range, description and how the code reads and
//! writes it. The C functions and modelDescription.xml both come from [`VARIABLES`], so the
//! interface the importer reads is the interface the code implements.

use staging::model::{Inputs, Material, Outputs, Parameters, Pointing, Policy, StagingState};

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

/// An enumeration type: its name in `<TypeDefinitions>` and its items (value = 1-based index).
#[derive(Debug, PartialEq)]
pub struct EnumType {
    /// `<SimpleType name=...>`.
    pub name: &'static str,
    /// What the type selects.
    pub description: &'static str,
    /// `(item name, description)`; the item's value is its 1-based position.
    pub items: &'static [(&'static str, &'static str)],
}

/// `staging.policy`: when the active stage is ejected.
pub static POLICY: EnumType = EnumType {
    name: "StagingPolicy",
    description: "When the active stage is ejected",
    items: &[
        (
            "fireToLifetime",
            "Every stage fires until its lifetime ends or its fuel runs out (paper section II)",
        ),
        (
            "immediateEject",
            "A stage whose thrustFactor drops below 1 is ejected at once (paper section V.A)",
        ),
        ("holdAndEject", "A degraded stage fires on for t_n^+ (paper eqs 17-22), then is ejected"),
        (
            "backloadedOptimum",
            "Optimal firing-time schedule, first stage shortened (thesis eqs 3.77-3.86)",
        ),
    ],
};

/// `staging.wireMaterial`: fuse-wire material.
pub static WIRE_MATERIAL: EnumType = EnumType {
    name: "WireMaterial",
    description: "Fuse-wire material (thermal-fuse materials table)",
    items: &[
        ("ss304", "AISI 304 stainless steel (the thesis's wire)"),
        ("ss316", "AISI 316 stainless steel"),
        ("nichrome8020", "Nichrome 80/20"),
        ("pureTin", "Pure tin"),
        ("beCuC17200", "Beryllium copper C17200"),
        ("al6061T6", "Aluminium 6061-T6"),
        ("al7075T6", "Aluminium 7075-T6"),
        ("copper", "Copper C11000"),
        ("ti6Al4V", "Ti-6Al-4V"),
    ],
};

/// `orbit.pointing`: thrust direction of the embedded orbit.
pub static POINTING: EnumType = EnumType {
    name: "Pointing",
    description: "Thrust direction of the embedded orbit (thesis section 3.1.1)",
    items: &[
        ("angular", "Thrust along theta-hat (a face kept towards Earth)"),
        ("velocity", "Thrust along the velocity vector"),
    ],
};

/// `stagingState`: phase of the staging sequence.
pub static STAGING_STATE: EnumType = EnumType {
    name: "StagingState",
    description: "Phase of the staging sequence",
    items: &[
        ("firing", "The active stage fires (subject to thrustEnable)"),
        ("charging", "The ultracapacitor charges from bus power"),
        ("fusing", "The capacitor discharges into the fuse wires until they melt"),
        ("exhausted", "No stage is left"),
    ],
};

/// Every enumeration type, in `<TypeDefinitions>` order.
pub static ENUM_TYPES: [&EnumType; 4] = [&POLICY, &WIRE_MATERIAL, &POINTING, &STAGING_STATE];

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

/// One row of the variable table.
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
    /// Smallest accepted value (inclusive); checked on every set.
    pub min: Option<f64>,
    /// Largest accepted value (inclusive); checked on every set.
    pub max: Option<f64>,
    /// Typical magnitude (Real only).
    pub nominal: Option<f64>,
    /// What the variable is.
    pub description: &'static str,
    /// Read/write path.
    pub access: Access,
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
pub static UNITS: [Unit; 14] = [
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

macro_rules! real_param {
    ($name:literal, $vr:literal, $unit:expr, $disp:expr, $min:expr, $max:expr, $nom:expr, $field:ident, $desc:literal) => {
        Variable {
            name: $name,
            vr: $vr,
            kind: Kind::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: $unit,
            display_unit: $disp,
            min: $min,
            max: $max,
            nominal: $nom,
            description: $desc,
            access: Access::Param { get: |p| p.$field, set: |p, v| p.$field = v },
        }
    };
}

/// An enumeration parameter: values 1..=N index `$all` (the enumeration's items in order).
macro_rules! enum_param {
    ($name:literal, $vr:literal, $ty:expr, $all:expr, $field:ident, $desc:literal) => {
        Variable {
            name: $name,
            vr: $vr,
            kind: Kind::Enumeration($ty),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: None,
            display_unit: None,
            min: Some(1.0),
            max: Some($all.len() as f64),
            nominal: None,
            description: $desc,
            access: Access::Param {
                get: |p| index_of(&$all, p.$field),
                set: |p, v| p.$field = item(&$all, v),
            },
        }
    };
}

macro_rules! output {
    ($name:literal, $vr:literal, $kind:expr, $var:expr, $unit:expr, $disp:expr, $min:expr, $max:expr, $nom:expr, $get:expr, $desc:literal) => {
        Variable {
            name: $name,
            vr: $vr,
            kind: $kind,
            causality: Causality::Output,
            variability: $var,
            unit: $unit,
            display_unit: $disp,
            min: $min,
            max: $max,
            nominal: $nom,
            description: $desc,
            access: Access::Output($get),
        }
    };
}

const C: Variability = Variability::Continuous;
const D: Variability = Variability::Discrete;

/// The variable table, in modelDescription.xml order (its 1-based position is the index that
/// `<ModelStructure>` refers to).
pub static VARIABLES: [Variable; 51] = [
    // --- parameters -------------------------------------------------------------------------
    real_param!(
        "spacecraft.initialMass",
        1,
        Some("kg"),
        None,
        Some(0.0),
        None,
        Some(4.0),
        initial_mass,
        "Wet mass at t = 0 including the whole stack (must exceed stage.count x (dryMass + fuelMass))"
    ),
    Variable {
        name: "stage.count",
        vr: 2,
        kind: Kind::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        min: Some(1.0),
        max: Some(staging::model::MAX_STAGES as f64),
        nominal: None,
        description: "Number of stages in the stack",
        access: Access::Param {
            get: |p| f64::from(p.stage_count),
            set: |p, v| p.stage_count = v as u32,
        },
    },
    real_param!(
        "stage.dryMass",
        3,
        Some("kg"),
        None,
        Some(0.0),
        None,
        Some(0.1),
        stage_dry_mass,
        "Dry mass of one stage, dropped at its ejection"
    ),
    real_param!(
        "stage.fuelMass",
        4,
        Some("kg"),
        None,
        Some(0.0),
        None,
        Some(0.1),
        stage_fuel_mass,
        "Fuel loaded in one stage; unburnt fuel leaves with the stage"
    ),
    real_param!(
        "stage.lifetime",
        5,
        Some("s"),
        Some("h"),
        Some(0.0),
        None,
        Some(1.8e6),
        lifetime,
        "Mean stage lifetime (operating time)"
    ),
    real_param!(
        "stage.lifetimeSigma",
        6,
        Some("s"),
        Some("h"),
        Some(0.0),
        None,
        Some(1.8e5),
        lifetime_sigma,
        "Standard deviation of the stage lifetime (paper eq 13)"
    ),
    Variable {
        name: "stage.lifetimeSeed",
        vr: 7,
        kind: Kind::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        min: Some(0.0),
        max: Some(i32::MAX as f64),
        nominal: None,
        description: "0 = every stage lives the mean lifetime; otherwise seed of normal lifetime draws (Monte Carlo through the FMU)",
        access: Access::Param {
            get: |p| p.lifetime_seed as f64,
            set: |p, v| p.lifetime_seed = v as u64,
        },
    },
    real_param!(
        "thruster.thrust",
        8,
        Some("N"),
        Some("mN"),
        Some(0.0),
        None,
        Some(6.4e-4),
        thrust,
        "Thrust of the active stage at full throttle"
    ),
    real_param!(
        "thruster.specificImpulse",
        9,
        Some("s"),
        None,
        Some(0.0),
        None,
        Some(1000.0),
        specific_impulse,
        "Specific impulse; exhaust velocity c = Isp g0 (paper eq 4)"
    ),
    real_param!(
        "thruster.dutyCycle",
        10,
        None,
        None,
        Some(0.0),
        Some(1.0),
        None,
        duty_cycle,
        "Fraction of time the thruster fires, modelled as reduced continuous thrust (margins paper); must be > 0"
    ),
    real_param!(
        "mission.deltaVTarget",
        11,
        Some("m/s"),
        Some("km/s"),
        Some(0.0),
        None,
        Some(2695.0),
        delta_v_target,
        "Mission Delta-V the success probability refers to"
    ),
    real_param!(
        "mission.successSigmas",
        12,
        None,
        None,
        Some(0.0),
        None,
        None,
        success_sigmas,
        "k of the k-sigma worst case (paper eqs 16, 19)"
    ),
    enum_param!(
        "staging.policy",
        13,
        &POLICY,
        Policy::ALL,
        policy,
        "When the active stage is ejected"
    ),
    real_param!(
        "staging.capacitance",
        14,
        Some("F"),
        None,
        Some(0.0),
        None,
        Some(4.0),
        capacitance,
        "Ultracapacitor capacitance"
    ),
    real_param!(
        "staging.esr",
        15,
        Some("Ohm"),
        Some("mOhm"),
        Some(0.0),
        None,
        Some(0.2),
        esr,
        "Equivalent series resistance of the ultracapacitor"
    ),
    real_param!(
        "staging.chargeVoltage",
        16,
        Some("V"),
        None,
        Some(0.0),
        None,
        Some(4.4),
        charge_voltage,
        "Voltage the capacitor is charged to before fusing"
    ),
    real_param!(
        "staging.chargePower",
        17,
        Some("W"),
        None,
        Some(0.0),
        None,
        Some(0.05),
        charge_power,
        "Bus power drawn while charging"
    ),
    enum_param!(
        "staging.wireMaterial",
        18,
        &WIRE_MATERIAL,
        Material::ALL,
        wire_material,
        "Fuse-wire material"
    ),
    real_param!(
        "staging.wireDiameter",
        19,
        Some("m"),
        Some("mm"),
        Some(0.0),
        None,
        Some(2.03e-4),
        wire_diameter,
        "Fuse-wire diameter"
    ),
    real_param!(
        "staging.wireLength",
        20,
        Some("m"),
        Some("mm"),
        Some(0.0),
        None,
        Some(6.35e-3),
        wire_length,
        "Fuse-wire free length between the terminals"
    ),
    Variable {
        name: "staging.wiresPerStage",
        vr: 21,
        kind: Kind::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        min: Some(1.0),
        max: Some(64.0),
        nominal: None,
        description: "Fuse wires per stage (one per mechanism, in parallel)",
        access: Access::Param {
            get: |p| f64::from(p.wires_per_stage),
            set: |p, v| p.wires_per_stage = v as u32,
        },
    },
    Variable {
        name: "orbit.enabled",
        vr: 22,
        kind: Kind::Boolean,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        description: "Integrate the embedded planar orbit (escape detection)",
        access: Access::Param {
            get: |p| b(p.orbit_enabled),
            set: |p, v| p.orbit_enabled = v != 0.0,
        },
    },
    real_param!(
        "orbit.mu",
        23,
        Some("m3/s2"),
        None,
        Some(0.0),
        None,
        Some(3.986e14),
        orbit_mu,
        "Gravitational parameter of the central body"
    ),
    real_param!(
        "orbit.initialRadius",
        24,
        Some("m"),
        Some("km"),
        Some(0.0),
        None,
        Some(4.2164e7),
        orbit_initial_radius,
        "Radius of the initial circular orbit"
    ),
    enum_param!(
        "orbit.pointing",
        25,
        &POINTING,
        Pointing::ALL,
        orbit_pointing,
        "Thrust direction of the embedded orbit"
    ),
    // --- calculated parameter -------------------------------------------------------------------
    Variable {
        name: "staging.fuseTime",
        vr: 26,
        kind: Kind::Real,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        unit: Some("s"),
        display_unit: None,
        min: Some(0.0),
        max: None,
        nominal: Some(0.1),
        description: "Time the capacitor discharge takes to melt a stage's fuse wires (thermal-fuse)",
        access: Access::FuseTime,
    },
    // --- inputs ---------------------------------------------------------------------------------
    Variable {
        name: "throttle",
        vr: 100,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: C,
        unit: None,
        display_unit: None,
        min: Some(0.0),
        max: Some(1.0),
        nominal: None,
        description: "Fraction of full thrust commanded (mass flow scales with it, Isp fixed)",
        access: Access::Input { get: |i| i.throttle, set: |i, v| i.throttle = v },
    },
    Variable {
        name: "thrustFactor",
        vr: 101,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: C,
        unit: None,
        display_unit: None,
        min: Some(0.0),
        max: Some(1.0),
        nominal: None,
        description: "Degradation of the active stage: thrust zeta F (paper section V.A)",
        access: Access::Input { get: |i| i.thrust_factor, set: |i, v| i.thrust_factor = v },
    },
    Variable {
        name: "thrustEnable",
        vr: 102,
        kind: Kind::Boolean,
        causality: Causality::Input,
        variability: D,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        description: "false = missed-thrust period: no thrust, no lifetime consumed",
        access: Access::Input {
            get: |i| b(i.thrust_enable),
            set: |i, v| i.thrust_enable = v != 0.0,
        },
    },
    Variable {
        name: "ejectCommand",
        vr: 103,
        kind: Kind::Boolean,
        causality: Causality::Input,
        variability: D,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        description: "A rising edge ejects the active stage (charging starts at once)",
        access: Access::Input {
            get: |i| b(i.eject_command),
            set: |i, v| i.eject_command = v != 0.0,
        },
    },
    // --- outputs --------------------------------------------------------------------------------
    output!(
        "mass",
        200,
        Kind::Real,
        C,
        Some("kg"),
        None,
        Some(0.0),
        None,
        Some(4.0),
        |o| o.mass,
        "Spacecraft mass"
    ),
    output!(
        "fuelMass",
        201,
        Kind::Real,
        C,
        Some("kg"),
        None,
        Some(0.0),
        None,
        Some(1.0),
        |o| o.fuel_mass,
        "Fuel left on board (active and unfired stages)"
    ),
    output!(
        "thrust",
        202,
        Kind::Real,
        C,
        Some("N"),
        Some("mN"),
        Some(0.0),
        None,
        Some(6.4e-4),
        |o| o.thrust,
        "Current thrust magnitude"
    ),
    output!(
        "massFlow",
        203,
        Kind::Real,
        C,
        Some("kg/s"),
        None,
        Some(0.0),
        None,
        Some(6.5e-8),
        |o| o.mass_flow,
        "Current fuel mass flow (positive = consumed)"
    ),
    output!(
        "acceleration",
        204,
        Kind::Real,
        C,
        Some("m/s2"),
        None,
        Some(0.0),
        None,
        Some(1.6e-4),
        |o| o.acceleration,
        "Thrust / mass"
    ),
    output!(
        "deltaV",
        205,
        Kind::Real,
        C,
        Some("m/s"),
        Some("km/s"),
        Some(0.0),
        None,
        Some(2695.0),
        |o| o.delta_v,
        "Delta-V achieved so far (rocket equation per arc)"
    ),
    output!(
        "activeStage",
        206,
        Kind::Integer,
        D,
        None,
        None,
        Some(0.0),
        None,
        None,
        |o| f64::from(o.active_stage),
        "1-based index of the stage being fired or staged; 0 when exhausted"
    ),
    output!(
        "stagesEjected",
        207,
        Kind::Integer,
        D,
        None,
        None,
        Some(0.0),
        None,
        None,
        |o| f64::from(o.stages_ejected),
        "Stages released so far"
    ),
    output!(
        "stageFiringTime",
        208,
        Kind::Real,
        C,
        Some("s"),
        Some("h"),
        Some(0.0),
        None,
        Some(1.8e6),
        |o| o.stage_firing_time,
        "Operating time of the active stage so far (lifetime consumed)"
    ),
    output!(
        "totalFiringTime",
        209,
        Kind::Real,
        C,
        Some("s"),
        Some("h"),
        Some(0.0),
        None,
        Some(1.4e7),
        |o| o.total_firing_time,
        "Operating time of all stages so far"
    ),
    output!(
        "stagingState",
        210,
        Kind::Enumeration(&STAGING_STATE),
        D,
        None,
        None,
        Some(1.0),
        Some(StagingState::ALL.len() as f64),
        None,
        |o| index_of(&StagingState::ALL, o.staging_state),
        "Phase of the staging sequence"
    ),
    output!(
        "capacitorVoltage",
        211,
        Kind::Real,
        C,
        Some("V"),
        None,
        Some(0.0),
        None,
        Some(4.4),
        |o| o.capacitor_voltage,
        "Ultracapacitor voltage"
    ),
    output!(
        "deltaVCapacity",
        212,
        Kind::Real,
        C,
        Some("m/s"),
        Some("km/s"),
        Some(0.0),
        None,
        Some(2695.0),
        |o| o.delta_v_capacity,
        "Predicted further Delta-V of the remaining stages (rocket equation with mass drops)"
    ),
    output!(
        "successProbability",
        213,
        Kind::Real,
        C,
        None,
        None,
        Some(0.0),
        Some(1.0),
        None,
        |o| o.success_probability,
        "Probability that mission.deltaVTarget is reached (paper eqs 14-16 on the remaining stages)"
    ),
    output!(
        "holdTimeRequired",
        214,
        Kind::Real,
        C,
        Some("s"),
        Some("h"),
        Some(0.0),
        None,
        Some(1.8e6),
        |o| o.hold_time_required,
        "Hold-and-eject firing time still to go for the degraded stage (paper eq 22); 0 when no hold is active"
    ),
    output!(
        "orbit.r",
        215,
        Kind::Real,
        C,
        Some("m"),
        Some("km"),
        None,
        None,
        Some(4.2164e7),
        |o| o.orbit_r,
        "Orbit radius (0 with the orbit off)"
    ),
    output!(
        "orbit.theta",
        216,
        Kind::Real,
        C,
        Some("rad"),
        Some("deg"),
        None,
        None,
        None,
        |o| o.orbit_theta,
        "Polar angle"
    ),
    output!(
        "orbit.vr",
        217,
        Kind::Real,
        C,
        Some("m/s"),
        Some("km/s"),
        None,
        None,
        Some(3.0e3),
        |o| o.orbit_vr,
        "Radial velocity"
    ),
    output!(
        "orbit.vtheta",
        218,
        Kind::Real,
        C,
        Some("m/s"),
        Some("km/s"),
        None,
        None,
        Some(3.0e3),
        |o| o.orbit_vtheta,
        "Transverse velocity"
    ),
    output!(
        "orbit.specificEnergy",
        219,
        Kind::Real,
        C,
        Some("J/kg"),
        None,
        None,
        None,
        Some(4.7e6),
        |o| o.orbit_specific_energy,
        "Specific orbital energy v^2/2 - mu/r (thesis eq 3.70)"
    ),
    output!(
        "orbit.escaped",
        220,
        Kind::Boolean,
        D,
        None,
        None,
        None,
        None,
        None,
        |o| b(o.orbit_escaped),
        "The specific energy has reached zero"
    ),
];

/// The parameters an FMU instance starts with: the baseline of [`Parameters::baseline`] with the
/// embedded orbit on, so the default experiment is the baseline's GEO escape (paper section VI).
pub fn default_parameters() -> Parameters {
    Parameters { orbit_enabled: true, ..Parameters::baseline() }
}

/// The row with value reference `vr`.
pub fn find(vr: u32) -> Option<&'static Variable> {
    // Value references are grouped (1.., 100.., 200..); a linear scan over 51 rows is a few ns and
    // needs no lookup structure.
    VARIABLES.iter().find(|v| v.vr == vr)
}

/// The 1-based index of a row in [`VARIABLES`] (what `<ModelStructure>` refers to).
pub fn index(var: &Variable) -> usize {
    VARIABLES.iter().position(|v| v.vr == var.vr).map_or(0, |i| i + 1)
}

/// Checks `value` for `var`: finite, integral for Integer/Enumeration, within `[min, max]`.
/// The error names the variable, the value and the accepted range.
pub fn check(var: &Variable, value: f64) -> Result<(), String> {
    let range = || match (var.min, var.max) {
        (Some(lo), Some(hi)) => format!("[{lo}, {hi}]"),
        (Some(lo), None) => format!("[{lo}, inf)"),
        (None, Some(hi)) => format!("(-inf, {hi}]"),
        (None, None) => "any finite value".to_string(),
    };
    let unit = var.unit.map(|u| format!(" {u}")).unwrap_or_default();
    if !value.is_finite() {
        return Err(format!(
            "{} = {value}{unit} is not finite: expected {}{unit}",
            var.name,
            range()
        ));
    }
    if matches!(var.kind, Kind::Integer | Kind::Enumeration(_)) && value.fract() != 0.0 {
        return Err(format!("{} = {value} is not an integer", var.name));
    }
    if var.min.is_some_and(|lo| value < lo) || var.max.is_some_and(|hi| value > hi) {
        return Err(format!(
            "{} = {value}{unit} is out of range: expected {}{unit}",
            var.name,
            range()
        ));
    }
    Ok(())
}
