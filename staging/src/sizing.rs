//! Mass and volume of a stage stack and what it leaves for the payload (thesis section 3.2.4,
//! eqs 3.39-3.47), the escape design of thesis Table 3.2 and the near-Earth-asteroid table
//! (thesis Table 4.2).
//!
//! Stage count: the closed form of paper eq. 7 / thesis eq. 3.35 rounded up (from
//! [`crate::analytic`]); the exact count from [`crate::exact`] is reported beside it.

use crate::check::{non_negative, positive};
use thiserror::Error;

use crate::analytic::{self, AnalyticError, HOUR, Pointing, StageStack, StagesRequired};
use crate::constants::{MU_EARTH, R_GEO};
use crate::exact::{self, FuelModel};

/// Volume of one CubeSat unit (10 cm x 10 cm x 10 cm), m^3.
pub const CUBESAT_UNIT_M3: f64 = 1e-3;

/// Errors of the sizing functions.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SizingError {
    /// A parameter or a count outside its accepted range (or not finite).
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
    /// A closed form or exact reference of the analytical framework failed.
    #[error(transparent)]
    Analytic(#[from] AnalyticError),
}

/// Component heights and constants of an iEPS-type stage (thesis section 3.2.4, Fig. 3-15).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StageHardware {
    /// Stage circuit board height, m (thesis: a typical PCB, 1.6 mm).
    pub stage_board_height_m: f64,
    /// Height of one PEEK tank cap, m; each tank has two (thesis: 2.5 mm).
    pub tank_cap_height_m: f64,
    /// Thruster head (emitter chip and extractor grid) height, m (thesis: 2.5 mm).
    pub thruster_head_height_m: f64,
    /// Fuel tanks per stage `M` (thesis: 8 for a 3U stage).
    pub tanks_per_stage: u32,
    /// Cross-section of one tank given to fuel `A_fuel`, m^2 (thesis: ~9 cm^2).
    pub fuel_area_per_tank_m2: f64,
    /// Ionic-liquid propellant density `rho`, kg/m^3 (thesis: ~1.5 g/cc).
    pub propellant_density_kg_m3: f64,
    /// Power processing unit mass `m_PPU`, kg (thesis: ~160 g).
    pub ppu_mass_kg: f64,
    /// Power processing unit height `h_PPU`, m (thesis: 3 cm).
    pub ppu_height_m: f64,
    /// Mass of the release electronics beside the PPU (the ultracapacitor that fuses every
    /// stage's wires), kg; the thesis' eqs 3.39-3.47 do not count it (0 in [`Self::ieps`]).
    pub release_electronics_mass_kg: f64,
    /// Volume of the release electronics, m^3; not in the thesis' eqs (0 in [`Self::ieps`]).
    pub release_electronics_volume_m3: f64,
}

impl StageHardware {
    /// The published iEPS component values of thesis section 3.2.4.
    pub fn ieps() -> Self {
        Self {
            stage_board_height_m: 1.6e-3,
            tank_cap_height_m: 2.5e-3,
            thruster_head_height_m: 2.5e-3,
            tanks_per_stage: 8,
            fuel_area_per_tank_m2: 9e-4,
            propellant_density_kg_m3: 1500.0,
            ppu_mass_kg: 0.160,
            ppu_height_m: 0.030,
            release_electronics_mass_kg: 0.0,
            release_electronics_volume_m3: 0.0,
        }
    }

    /// These components with the release electronics `mass_kg`, `volume_m3` counted beside the
    /// PPU.
    pub fn with_release_electronics(self, mass_kg: f64, volume_m3: f64) -> Self {
        Self {
            release_electronics_mass_kg: mass_kg,
            release_electronics_volume_m3: volume_m3,
            ..self
        }
    }

    fn validate(&self) -> Result<(), SizingError> {
        non_negative("stage_board_height (m)", self.stage_board_height_m)?;
        non_negative("tank_cap_height (m)", self.tank_cap_height_m)?;
        non_negative("thruster_head_height (m)", self.thruster_head_height_m)?;
        if self.tanks_per_stage == 0 {
            return Err(SizingError::OutOfRange(units::OutOfRange::new(
                "tanks_per_stage",
                0.0,
                ">= 1",
            )));
        }
        positive("fuel_area_per_tank (m^2)", self.fuel_area_per_tank_m2)?;
        positive("propellant_density (kg/m^3)", self.propellant_density_kg_m3)?;
        non_negative("ppu_mass (kg)", self.ppu_mass_kg)?;
        non_negative("ppu_height (m)", self.ppu_height_m)?;
        non_negative("release_electronics_mass (kg)", self.release_electronics_mass_kg)?;
        non_negative("release_electronics_volume (m^3)", self.release_electronics_volume_m3)?;
        Ok(())
    }

    /// Height of the fuel column in each tank for `fuel_kg` per stage,
    /// `h_fuel = m_fuel / (rho M A_fuel)`, m (thesis eqs 3.43-3.45).
    pub fn fuel_height_m(&self, fuel_kg: f64) -> f64 {
        fuel_kg
            / (self.propellant_density_kg_m3
                * f64::from(self.tanks_per_stage)
                * self.fuel_area_per_tank_m2)
    }

    /// Height of one stage, `h_S = h_board + 2 h_cap + h_head + h_fuel`, m (thesis eq. 3.41).
    pub fn stage_height_m(&self, fuel_kg: f64) -> f64 {
        self.stage_board_height_m
            + 2.0 * self.tank_cap_height_m
            + self.thruster_head_height_m
            + self.fuel_height_m(fuel_kg)
    }
}

/// The host spacecraft: the mass the stack is part of, its base area and volume.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Envelope {
    /// Base area of the propulsion stack `A_system`, m^2 (3U: one 10 cm x 10 cm face).
    pub base_area_m2: f64,
    /// Total spacecraft volume, m^3 (3U: 3e-3 m^3).
    pub volume_m3: f64,
}

impl Envelope {
    /// A 3U CubeSat: 100 cm^2 base, 3U volume (thesis section 3.2.4).
    pub fn cubesat_3u() -> Self {
        Self { base_area_m2: 0.01, volume_m3: 3.0 * CUBESAT_UNIT_M3 }
    }
}

/// Mass and volume of a stack and the payload left (thesis eqs 3.39-3.47).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StackSizing {
    /// Number of stages sized.
    pub stages: u32,
    /// Fuel loaded per stage, kg (thesis eq. 3.42, `F L / c` for a stack sized by the thesis).
    pub fuel_per_stage_kg: f64,
    /// Wet mass of one stage, `m_fuel + m_S`, kg (thesis eq. 3.39).
    pub stage_wet_mass_kg: f64,
    /// Propulsion system mass, `N m_wet + m_PPU` (thesis eq. 3.40) plus the release
    /// electronics, kg.
    pub system_mass_kg: f64,
    /// Fuel column height per tank, m (thesis eq. 3.45).
    pub fuel_height_m: f64,
    /// Height of one stage, m (thesis eq. 3.41).
    pub stage_height_m: f64,
    /// Propulsion system height, `N h_S + h_PPU`, m (thesis eq. 3.46).
    pub system_height_m: f64,
    /// Propulsion system volume, `h_system A_system` (thesis eq. 3.47) plus the release
    /// electronics, m^3.
    pub system_volume_m3: f64,
    /// Spacecraft mass left for the payload, `m_0 - m_system`, kg (negative: does not fit).
    pub payload_mass_kg: f64,
    /// Spacecraft volume left for the payload, m^3 (negative: does not fit).
    pub payload_volume_m3: f64,
}

impl StackSizing {
    /// Propulsion system volume in CubeSat units.
    pub fn system_volume_u(&self) -> f64 {
        self.system_volume_m3 / CUBESAT_UNIT_M3
    }

    /// Payload volume in CubeSat units.
    pub fn payload_volume_u(&self) -> f64 {
        self.payload_volume_m3 / CUBESAT_UNIT_M3
    }

    /// Whether the stack leaves a non-negative payload mass and volume.
    pub fn fits(&self) -> bool {
        self.payload_mass_kg >= 0.0 && self.payload_volume_m3 >= 0.0
    }
}

/// Sizes `stack.stages` stages of `stack` with `hardware` in `envelope` (thesis eqs 3.39-3.47).
/// `stack.initial_mass` is the spacecraft mass `m_0` the payload mass is taken from; each stage
/// holds `stack.fuel_per_stage`.
pub fn size_stack(
    stack: &StageStack,
    hardware: &StageHardware,
    envelope: &Envelope,
) -> Result<StackSizing, SizingError> {
    size_stack_with_height(stack, hardware, envelope, hardware.stage_height_m(stack.fuel_per_stage))
}

/// [`size_stack`] with a stage height the design fixes (a built stage, or a scenario's given
/// height) instead of thesis eq 3.41's: the mass is the same, the volume follows the given height.
pub fn size_stack_with_height(
    stack: &StageStack,
    hardware: &StageHardware,
    envelope: &Envelope,
    stage_height_m: f64,
) -> Result<StackSizing, SizingError> {
    stack.validate()?;
    hardware.validate()?;
    positive("base_area (m^2)", envelope.base_area_m2)?;
    positive("spacecraft volume (m^3)", envelope.volume_m3)?;
    positive("stage_height (m)", stage_height_m)?;
    let n = f64::from(stack.stages);
    let fuel = stack.fuel_per_stage;
    let stage_wet_mass_kg = fuel + stack.stage_dry_mass;
    let system_mass_kg =
        n * stage_wet_mass_kg + hardware.ppu_mass_kg + hardware.release_electronics_mass_kg;
    let system_height_m = n * stage_height_m + hardware.ppu_height_m;
    let system_volume_m3 =
        system_height_m * envelope.base_area_m2 + hardware.release_electronics_volume_m3;
    Ok(StackSizing {
        stages: stack.stages,
        fuel_per_stage_kg: fuel,
        stage_wet_mass_kg,
        system_mass_kg,
        fuel_height_m: hardware.fuel_height_m(fuel),
        stage_height_m,
        system_height_m,
        system_volume_m3,
        payload_mass_kg: stack.initial_mass - system_mass_kg,
        payload_volume_m3: envelope.volume_m3 - system_volume_m3,
    })
}

/// A stack design for one mission Delta-V: analytic and exact stage counts and the sizing of the
/// rounded-up analytic count.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MissionDesign {
    /// Mission Delta-V, m/s.
    pub delta_v_m_s: f64,
    /// Paper eq. 7 / thesis eq. 3.35 (fuel accounted), raw and rounded up.
    pub stages: StagesRequired,
    /// Exact count (rocket equation per stage, each stage burning `F L / c`); `None` when the
    /// stages that fit on the spacecraft cannot reach the Delta-V.
    pub stages_exact: Option<u32>,
    /// Staged firing time `N_raw L` (paper eq. 10 / thesis eq. 3.53), s.
    pub firing_time_s: f64,
    /// Sizing of `stages.rounded` stages.
    pub sizing: StackSizing,
}

/// Designs the stack of `stack`'s stages for `delta_v_m_s` (thesis section 3.2.7 / 4.1 method):
/// stage count from paper eq. 7 rounded up, sized with thesis eqs 3.39-3.47.
pub fn design_for_delta_v(
    stack: &StageStack,
    hardware: &StageHardware,
    envelope: &Envelope,
    delta_v_m_s: f64,
) -> Result<MissionDesign, SizingError> {
    let stages = analytic::stages_required_with_fuel(stack, delta_v_m_s)?;
    let stages_exact = exact::stages_required(stack, delta_v_m_s, FuelModel::Burned).ok();
    let firing_time_s = analytic::staged_time_with_fuel(stack, delta_v_m_s)?;
    let sizing = size_stack(&stack.with_stages(stages.rounded), hardware, envelope)?;
    Ok(MissionDesign { delta_v_m_s, stages, stages_exact, firing_time_s, sizing })
}

/// Escape design from GEO (thesis Table 3.2): Delta-V from paper eq. 26 with the stack's own
/// acceleration `F / m_0` and the pointing law's converged `S`, then [`design_for_delta_v`].
pub fn escape_design(
    stack: &StageStack,
    hardware: &StageHardware,
    envelope: &Envelope,
    pointing: Pointing,
) -> Result<MissionDesign, SizingError> {
    let dv = analytic::stack_escape_delta_v(stack, MU_EARTH, R_GEO, pointing.scale_factor())?;
    design_for_delta_v(stack, hardware, envelope, dv)
}

/// One row of thesis Table 4.2 as published: the Delta-V column is the input, the rest is what
/// the thesis printed (kept to compare against, never used to compute).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct NeaTarget {
    /// Asteroid designation.
    pub name: &'static str,
    /// Delta-V from GEO to rendezvous (2.67 km/s escape + JPL SBDT low-thrust estimate), m/s.
    pub delta_v_m_s: f64,
    /// Published stages, minimum / target performance.
    pub published_stages: (u32, u32),
    /// Published payload mass, minimum / target performance, kg.
    pub published_payload_mass_kg: (f64, f64),
    /// Published payload volume, minimum / target performance, U.
    pub published_payload_volume_u: (f64, f64),
    /// Next closest approaches listed by the thesis.
    pub next_approaches: &'static [&'static str],
}

const fn nea(
    name: &'static str,
    dv_km_s: f64,
    stages_min: u32,
    mass_min: f64,
    vol_min: f64,
    next_approaches: &'static [&'static str],
) -> NeaTarget {
    NeaTarget {
        name,
        delta_v_m_s: dv_km_s * 1000.0,
        published_stages: (stages_min, 2),
        published_payload_mass_kg: (mass_min, 2.69),
        published_payload_volume_u: (vol_min, 1.82),
        next_approaches,
    }
}

/// Thesis Table 4.2: the twelve "easily retrievable objects" with their Delta-V from GEO.
pub const NEA_TARGETS: [NeaTarget; 12] = [
    nea("2009 BD", 3.44, 10, 1.67, 0.70, &["15-Mar-2022", "01-Dec-2022", "26-Jun-2023"]),
    nea("2006 RH120", 3.64, 10, 1.67, 0.70, &["18-Aug-2028"]),
    nea("2000 SG344", 3.68, 10, 1.67, 0.70, &["26-May-2026", "16-May-2027", "07-May-2028"]),
    nea("2011 UD21", 3.84, 10, 1.67, 0.70, &["11-Oct-2039"]),
    nea("2010 UE51", 3.92, 11, 1.45, 0.50, &["03-Oct-2022", "24-Dec-2023"]),
    nea("2010 VQ98", 3.92, 11, 1.45, 0.50, &["05-Jul-2038"]),
    nea("1991 VG", 4.00, 11, 1.45, 0.50, &["16-Oct-2037"]),
    nea("2008 EA9", 4.16, 11, 1.45, 0.50, &["25-Apr-2020", "25-Mar-2021"]),
    nea("2007 UN12", 4.18, 11, 1.45, 0.50, &["04-Jul-2020", "08-Jan-2021", "11-Nov-2021"]),
    nea(
        "2008 UA202",
        4.30,
        11,
        1.45,
        0.50,
        &["05-May-2027", "18-May-2028", "20-Oct-2029", "09-Nov-2030"],
    ),
    nea("2011 MD", 4.98, 12, 1.23, 0.30, &["10-May-2023", "04-Feb-2024", "10-Aug-2024"]),
    nea("2011 BL45", 5.06, 13, 1.01, 0.10, &["15-May-2028", "02-Jul-2029", "26-Aug-2030"]),
];

/// One computed row of thesis Table 4.2.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct NeaRow {
    /// The published row (name, Delta-V input, published values).
    pub target: NeaTarget,
    /// Design with minimum-performance stages.
    pub minimum: MissionDesign,
    /// Design with target-performance stages.
    pub target_performance: MissionDesign,
}

/// Thesis Table 4.2 recomputed from its Delta-V column for two stage performances (thesis
/// section 4.1: minimum and target iEPS metrics), stage counts from paper eq. 7 rounded up.
pub fn nea_table(
    minimum: &StageStack,
    target: &StageStack,
    hardware: &StageHardware,
    envelope: &Envelope,
) -> Result<Vec<NeaRow>, SizingError> {
    NEA_TARGETS
        .iter()
        .map(|t| {
            Ok(NeaRow {
                target: *t,
                minimum: design_for_delta_v(minimum, hardware, envelope, t.delta_v_m_s)?,
                target_performance: design_for_delta_v(target, hardware, envelope, t.delta_v_m_s)?,
            })
        })
        .collect()
}

/// Escape time quoted by thesis Table 3.2: the staged firing time `N_raw L` in days.
pub fn firing_time_days(design: &MissionDesign) -> f64 {
    design.firing_time_s / (24.0 * HOUR)
}
