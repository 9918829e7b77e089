//! The circuit being fused: ultracapacitor with ESR (thesis section 2.1.1), harness resistance,
//! and the fuse wires of one stage in series or in parallel, in vacuum or in air.

use std::fmt;
use std::str::FromStr;

use crate::error::{FuseError, non_negative, positive};
use crate::materials::Material;

/// Ultracapacitor: ideal capacitance behind its equivalent series resistance, with optional
/// self-discharge (a leakage resistance across the ideal capacitance).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Capacitor {
    /// Capacitance, F (thesis: Tecate PBL-4.0/5.4, 4 F).
    pub capacitance_f: f64,
    /// Equivalent series resistance, Ohm (thesis: <= 200 mOhm).
    pub esr_ohm: f64,
    /// Voltage of the ideal capacitance when fusing starts, V (thesis: 4.4 V).
    pub initial_voltage_v: f64,
    /// Leakage (self-discharge) resistance across the ideal capacitance, Ohm; `None` = none.
    pub leakage_resistance_ohm: Option<f64>,
}

impl Capacitor {
    /// The thesis's capacitor: 4 F, 200 mOhm ESR, charged to 4.4 V, no leakage.
    pub fn thesis() -> Capacitor {
        Capacitor {
            capacitance_f: 4.0,
            esr_ohm: 0.2,
            initial_voltage_v: 4.4,
            leakage_resistance_ohm: None,
        }
    }

    /// Stored energy at `voltage_v`, J: `C V^2 / 2`.
    pub fn energy_at(&self, voltage_v: f64) -> f64 {
        0.5 * self.capacitance_f * voltage_v * voltage_v
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), FuseError> {
        positive("capacitor.capacitance_f", self.capacitance_f)?;
        non_negative("capacitor.esr_ohm", self.esr_ohm)?;
        non_negative("capacitor.initial_voltage_v", self.initial_voltage_v)?;
        if let Some(r) = self.leakage_resistance_ohm {
            positive("capacitor.leakage_resistance_ohm", r)?;
        }
        Ok(())
    }
}

/// One fuse wire, held between two screw terminals.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Wire {
    /// Wire material.
    pub material: Material,
    /// Diameter, m (thesis: 0.203 mm).
    pub diameter_m: f64,
    /// Free length between the terminals, m (thesis: 6.35 mm).
    pub length_m: f64,
    /// Contact resistance of this wire's two terminals together, Ohm (in its own branch).
    pub contact_resistance_ohm: f64,
}

impl Wire {
    /// The thesis's wire: SS304, 0.203 mm diameter, 6.35 mm long, no contact resistance.
    pub fn thesis() -> Wire {
        Wire {
            material: Material::Ss304,
            diameter_m: 0.203e-3,
            length_m: 6.35e-3,
            contact_resistance_ohm: 0.0,
        }
    }

    /// Cross-section area, m^2.
    pub fn area_m2(&self) -> f64 {
        std::f64::consts::PI * self.diameter_m * self.diameter_m / 4.0
    }

    /// Mass, kg.
    pub fn mass_kg(&self) -> f64 {
        self.material.props().density_kg_m3 * self.area_m2() * self.length_m
    }

    /// Electrical resistance of the wire alone at uniform temperature `t_k`, Ohm.
    pub fn resistance_at(&self, t_k: f64) -> f64 {
        self.material.props().resistivity.eval(t_k) * self.length_m / self.area_m2()
    }

    /// Largest axial load the wire holds before breaking: UTS x area, N.
    pub fn holding_load_n(&self) -> f64 {
        self.material.props().uts_pa * self.area_m2()
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), FuseError> {
        positive("wire.diameter_m", self.diameter_m)?;
        positive("wire.length_m", self.length_m)?;
        non_negative("wire.contact_resistance_ohm", self.contact_resistance_ohm)?;
        Ok(())
    }
}

/// How the wires of one stage are connected to the capacitor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Topology {
    /// All wires in one string: the first wire to melt opens the circuit for all of them.
    Series,
    /// One branch per wire: a melted wire opens only its branch, the others carry on.
    Parallel,
}

impl Topology {
    /// Both topologies, in the order of interfaces that enumerate them (the FMU's
    /// `staging.wireTopology`: parallel, the baseline, first).
    pub const ALL: [Topology; 2] = [Topology::Parallel, Topology::Series];

    /// Lower-case identifier (`series`, `parallel`).
    pub fn id(self) -> &'static str {
        match self {
            Topology::Series => "series",
            Topology::Parallel => "parallel",
        }
    }
}

impl fmt::Display for Topology {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Topology {
    /// By its [`Topology::id`].
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

impl FromStr for Topology {
    type Err = FuseError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "series" => Ok(Topology::Series),
            "parallel" => Ok(Topology::Parallel),
            _ => Err(FuseError::UnknownOption {
                field: "topology",
                name: s.to_string(),
                expected: "series, parallel",
            }),
        }
    }
}

/// What surrounds the wire.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Environment {
    /// Vacuum: the surface loses heat by radiation only (thesis section 2.4.1 test).
    Vacuum,
    /// Still air at 1 atm: radiation plus natural convection from a horizontal cylinder.
    Air,
}

impl Environment {
    /// Lower-case identifier (`vacuum`, `air`).
    pub fn id(self) -> &'static str {
        match self {
            Environment::Vacuum => "vacuum",
            Environment::Air => "air",
        }
    }
}

impl fmt::Display for Environment {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Environment {
    /// By its [`Environment::id`].
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

impl FromStr for Environment {
    type Err = FuseError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "vacuum" => Ok(Environment::Vacuum),
            "air" => Ok(Environment::Air),
            _ => Err(FuseError::UnknownOption {
                field: "environment",
                name: s.to_string(),
                expected: "vacuum, air",
            }),
        }
    }
}

/// A complete fusing circuit: capacitor, common harness resistance, the wires and how they are
/// connected, and the thermal surroundings.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Design {
    /// The ultracapacitor.
    pub capacitor: Capacitor,
    /// Resistance common to all wires (leads, relay, connectors), Ohm.
    pub harness_resistance_ohm: f64,
    /// The fuse wires of the stage (one per mechanism); may differ (tolerances).
    pub wires: Vec<Wire>,
    /// How the wires are connected.
    pub topology: Topology,
    /// Vacuum or air.
    pub environment: Environment,
    /// Temperature of the wire at the start, of its screw terminals (heat sinks) and of the
    /// surroundings it radiates to, K.
    pub ambient_temperature_k: f64,
}

impl Design {
    /// `count` identical wires.
    pub fn uniform(
        capacitor: Capacitor,
        harness_resistance_ohm: f64,
        wire: Wire,
        count: usize,
        topology: Topology,
        environment: Environment,
    ) -> Design {
        Design {
            capacitor,
            harness_resistance_ohm,
            wires: vec![wire; count],
            topology,
            environment,
            ambient_temperature_k: 293.15,
        }
    }

    /// The thesis vacuum test (section 2.4.1): 4 F / 0.2 Ohm capacitor at 4.4 V, one SS304 wire
    /// 0.203 mm x 6.35 mm, in vacuum, with `harness_resistance_ohm` of leads and contacts.
    pub fn thesis_vacuum_test(harness_resistance_ohm: f64) -> Design {
        Design::uniform(
            Capacitor::thesis(),
            harness_resistance_ohm,
            Wire::thesis(),
            1,
            Topology::Series,
            Environment::Vacuum,
        )
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), FuseError> {
        self.capacitor.validate()?;
        non_negative("harness_resistance_ohm", self.harness_resistance_ohm)?;
        if self.wires.is_empty() || self.wires.len() > 64 {
            return Err(FuseError::OutOfRange(units::OutOfRange::new(
                "wires",
                self.wires.len() as f64,
                "1..=64",
            )));
        }
        for w in &self.wires {
            w.validate()?;
        }
        let t = self.ambient_temperature_k;
        let t_min_melt = self
            .wires
            .iter()
            .map(|w| w.material.props().melting_point_k)
            .fold(f64::INFINITY, f64::min);
        if !(t.is_finite() && t > 0.0 && t < t_min_melt) {
            return Err(FuseError::OutOfRange(units::OutOfRange::new(
                "ambient_temperature_k",
                t,
                "> 0 K and below the wires' melting point",
            )));
        }
        Ok(())
    }
}
