//! Material survey and wire sizing (thesis section 2.1.1): the fusing metric Gamma (thesis
//! eqs 2.1-2.2, Fig 2-3), the wire cross-section that holds a load, its resistance, and the energy
//! a capacitor behind its ESR can put into that resistance (Fig 2-4).

use crate::error::{FuseError, non_negative, positive};
use crate::materials::Material;

/// 0 C in K: the thesis's reference initial temperature for the survey.
pub const ZERO_CELSIUS_K: f64 = 273.15;

/// Fusing metric `Gamma(T0) = rho c (Tm - T0) / sigma` (thesis eq. 2.1), dimensionless, with the
/// nominal (room-temperature) specific heat: the ratio of the sensible heat to reach the melting
/// point to the load the wire holds times its length (eq. 2.2). Lower is better.
pub fn fusing_metric(material: Material, t0_k: f64) -> f64 {
    let p = material.props();
    p.density_kg_m3 * p.specific_heat_nominal_j_kg_k * (p.melting_point_k - t0_k) / p.uts_pa
}

/// Sensible heat per unit volume to bring the material from `t0_k` to its melting point with
/// the nominal specific heat, J/m^3: the abscissa of thesis Fig 2-3 (`rho c (Tm - T0)`).
pub fn fusing_energy_density(material: Material, t0_k: f64) -> f64 {
    let p = material.props();
    p.density_kg_m3 * p.specific_heat_nominal_j_kg_k * (p.melting_point_k - t0_k)
}

/// Energy to fuse a wire holding `load_n` over `length_m`, J: `E_f = Gamma F l` (thesis
/// eq. 2.2) — sensible heat to the melting point, nominal specific heat, no latent heat, no
/// losses.
pub fn sensible_fuse_energy(material: Material, load_n: f64, length_m: f64, t0_k: f64) -> f64 {
    fusing_metric(material, t0_k) * load_n * length_m
}

/// Energy to melt a wire of `area_m2` x `length_m` completely from `t0_k`, J: the tabulated
/// (temperature-dependent) specific heat up to the solidus plus the latent heat of fusion.
pub fn full_melt_energy(material: Material, area_m2: f64, length_m: f64, t0_k: f64) -> f64 {
    let p = material.props();
    p.density_kg_m3 * area_m2 * length_m * p.enthalpy_to_liquid(t0_k)
}

/// Load a wire of diameter `diameter_m` holds before breaking, N: UTS x area.
pub fn holding_load(material: Material, diameter_m: f64) -> f64 {
    material.props().uts_pa * std::f64::consts::PI * diameter_m * diameter_m / 4.0
}

/// Wire diameter that holds `load_n` with safety factor `safety_factor` (UTS x area =
/// safety factor x load), m.
pub fn diameter_for_load(
    material: Material,
    load_n: f64,
    safety_factor: f64,
) -> Result<f64, FuseError> {
    positive("load_n", load_n)?;
    positive("safety_factor", safety_factor)?;
    let area = safety_factor * load_n / material.props().uts_pa;
    Ok((4.0 * area / std::f64::consts::PI).sqrt())
}

/// Room-temperature resistance of a wire sized to hold `load_n` with `safety_factor` over
/// `length_m`, Ohm (`rho_e l / A`, `A = SF F / UTS`; the resistances of thesis Fig 2-4).
pub fn load_sized_resistance(
    material: Material,
    load_n: f64,
    length_m: f64,
    safety_factor: f64,
    t0_k: f64,
) -> Result<f64, FuseError> {
    positive("length_m", length_m)?;
    let d = diameter_for_load(material, load_n, safety_factor)?;
    let area = std::f64::consts::PI * d * d / 4.0;
    Ok(material.props().resistivity.eval(t0_k) * length_m / area)
}

/// Energy a capacitor storing `capacitor_energy_j` delivers into a wire of resistance
/// `wire_resistance_ohm` behind its internal resistance `esr_ohm` when fully discharged, J:
/// the resistive divider `E R_w / (R_w + R_ESR)` (the curves of thesis Fig 2-4).
pub fn available_wire_energy(
    capacitor_energy_j: f64,
    esr_ohm: f64,
    wire_resistance_ohm: f64,
) -> Result<f64, FuseError> {
    non_negative("capacitor_energy_j", capacitor_energy_j)?;
    non_negative("esr_ohm", esr_ohm)?;
    positive("wire_resistance_ohm", wire_resistance_ohm)?;
    Ok(capacitor_energy_j * wire_resistance_ohm / (wire_resistance_ohm + esr_ohm))
}

/// One material of the survey (a point of thesis Figs 2-3 and 2-4).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SurveyRow {
    /// The material.
    pub material: Material,
    /// Fusing metric Gamma(T0), thesis eq. 2.1.
    pub fusing_metric: f64,
    /// `rho c (Tm - T0)`, J/m^3 (Fig 2-3 abscissa).
    pub energy_density_j_m3: f64,
    /// Ultimate tensile strength, Pa (Fig 2-3 ordinate).
    pub uts_pa: f64,
    /// Diameter that holds the survey load with the safety factor, m.
    pub diameter_m: f64,
    /// Room-temperature resistance of that wire, Ohm (Fig 2-4 abscissa).
    pub resistance_ohm: f64,
    /// Energy to fuse, eq. 2.2 (sensible heat only), J (Fig 2-4 ordinate).
    pub sensible_fuse_energy_j: f64,
    /// Energy to melt the wire completely (tables + latent heat), J.
    pub full_melt_energy_j: f64,
    /// Energy available to that wire from the survey capacitor at each survey ESR, J.
    pub available_energy_j: [f64; 2],
}

/// Inputs of the material survey; [`SurveyInputs::thesis`] gives thesis Fig 2-4's.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SurveyInputs {
    /// Load the wire (all mechanisms together) must hold, N.
    pub load_n: f64,
    /// Safety factor on the load.
    pub safety_factor: f64,
    /// Wire length, m.
    pub length_m: f64,
    /// Initial temperature, K.
    pub t0_k: f64,
    /// Energy stored in the capacitor, J.
    pub capacitor_energy_j: f64,
    /// The two capacitor internal resistances compared, Ohm.
    pub esr_ohm: [f64; 2],
}

impl SurveyInputs {
    /// Thesis Fig 2-4: 40 N (4 wires x 10 N), safety factor 1, 6.35 mm, T0 = 0 C, 50 J capacitor,
    /// ESR 200 and 100 mOhm.
    pub fn thesis() -> SurveyInputs {
        SurveyInputs {
            load_n: 40.0,
            safety_factor: 1.0,
            length_m: 6.35e-3,
            t0_k: ZERO_CELSIUS_K,
            capacitor_energy_j: 50.0,
            esr_ohm: [0.2, 0.1],
        }
    }
}

/// The survey table over every material (thesis Figs 2-3 and 2-4).
pub fn survey(inputs: &SurveyInputs) -> Result<Vec<SurveyRow>, FuseError> {
    positive("survey.length_m", inputs.length_m)?;
    positive("survey.t0_k", inputs.t0_k)?;
    Material::ALL
        .iter()
        .map(|&m| {
            let d = diameter_for_load(m, inputs.load_n, inputs.safety_factor)?;
            let area = std::f64::consts::PI * d * d / 4.0;
            let r = load_sized_resistance(
                m,
                inputs.load_n,
                inputs.length_m,
                inputs.safety_factor,
                inputs.t0_k,
            )?;
            Ok(SurveyRow {
                material: m,
                fusing_metric: fusing_metric(m, inputs.t0_k),
                energy_density_j_m3: fusing_energy_density(m, inputs.t0_k),
                uts_pa: m.props().uts_pa,
                diameter_m: d,
                resistance_ohm: r,
                sensible_fuse_energy_j: sensible_fuse_energy(
                    m,
                    inputs.load_n * inputs.safety_factor,
                    inputs.length_m,
                    inputs.t0_k,
                ),
                full_melt_energy_j: full_melt_energy(m, area, inputs.length_m, inputs.t0_k),
                available_energy_j: [
                    available_wire_energy(inputs.capacitor_energy_j, inputs.esr_ohm[0], r)?,
                    available_wire_energy(inputs.capacitor_energy_j, inputs.esr_ohm[1], r)?,
                ],
            })
        })
        .collect()
}

/// The available-energy curve of thesis Fig 2-4: `(R_w Ohm, E J)` at `points` log-spaced wire
/// resistances from `r_min_ohm` to `r_max_ohm`.
pub fn available_energy_curve(
    capacitor_energy_j: f64,
    esr_ohm: f64,
    r_min_ohm: f64,
    r_max_ohm: f64,
    points: usize,
) -> Result<Vec<(f64, f64)>, FuseError> {
    positive("r_min_ohm", r_min_ohm)?;
    positive("r_max_ohm", r_max_ohm)?;
    if points < 2 {
        return Err(FuseError::OutOfRange(units::OutOfRange::new("points", points as f64, ">= 2")));
    }
    let (a, b) = (r_min_ohm.ln(), r_max_ohm.ln());
    (0..points)
        .map(|i| {
            let r = (a + (b - a) * i as f64 / (points - 1) as f64).exp();
            Ok((r, available_wire_energy(capacitor_energy_j, esr_ohm, r)?))
        })
        .collect()
}
