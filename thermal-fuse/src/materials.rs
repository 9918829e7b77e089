//! Fuse-wire materials: mechanical, thermal and electrical properties with their sources.
//!
//! Each material's constant lists, field by field, where its value comes from. Short names of
//! the references used:
//! - **Incropera**: Incropera, DeWitt, Bergman, Lavine, *Fundamentals of Heat and Mass
//!   Transfer*, 6th ed., Table A.1 (thermophysical properties of metallic solids) and Table A.11
//!   (total emissivity).
//! - **ASM**: *ASM Handbook* Vol. 1 (irons, steels) and Vol. 2 (non-ferrous alloys, pure metals),
//!   typical room-temperature properties of wrought products.
//! - **Mills**: K. C. Mills, *Recommended Values of Thermophysical Properties for Selected
//!   Commercial Alloys*, Woodhead, 2002 (stainless steels, Ti-6Al-4V, aluminium alloys:
//!   resistivity and heat capacity up to and through melting, enthalpy of fusion).
//! - **CRC**: *CRC Handbook of Chemistry and Physics* (pure elements: density, melting point,
//!   enthalpy of fusion, heat capacity, resistivity).
//! - **Matula**: R. A. Matula, "Electrical resistivity of copper, gold, palladium, and silver",
//!   J. Phys. Chem. Ref. Data 8, 1147 (1979).
//! - **Materion**: Materion Brush Alloy 25 (C17200) data sheet.
//! - **Kanthal**: Kanthal *Nikrothal 80* (NiCr 80/20) data sheet (resistivity factor C_t).
//! - **thesis**: the values the thesis uses for SS304 in section 2.1.1 (rho 8000 kg/m^3,
//!   c 500 J/(kg K), Tm 1400 C, UTS 505 MPa), which reproduce its fusing metric ~11.
//!
//! Values are rounded, representative handbook numbers; where a temperature table had to be
//! extended beyond the published range (to the melting point) or a value estimated from the
//! parent element, the comment says "extrapolated" or "estimate". Temperatures are in K.
//!
//! The "melting point" is the **solidus**: the fusing metric (thesis eq. 2.1) and the release
//! criterion both need the temperature at which the wire stops carrying load, and the enthalpy
//! model melts isothermally there, absorbing the whole latent heat.

use std::fmt;
use std::str::FromStr;

use crate::error::FuseError;
use crate::table::Table;

/// A fuse-wire material of the survey (thesis Fig 2-3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Material {
    /// AISI 304 stainless steel, annealed — the thesis's fuse wire.
    Ss304,
    /// AISI 316 stainless steel, annealed.
    Ss316,
    /// Nichrome 80/20 (Ni 80 %, Cr 20 %) resistance wire, annealed.
    Nichrome8020,
    /// Pure (white) tin.
    PureTin,
    /// Beryllium copper C17200, age hardened.
    BeCuC17200,
    /// Aluminium 6061-T6.
    Al6061T6,
    /// Aluminium 7075-T6.
    Al7075T6,
    /// Copper C11000 (electrolytic tough pitch), annealed.
    Copper,
    /// Ti-6Al-4V (grade 5), annealed.
    Ti6Al4V,
}

/// Properties of one material. SI units; tables are against temperature in K.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MaterialProps {
    /// Display name, e.g. `SS304`.
    pub name: &'static str,
    /// Density, kg/m^3 (room temperature; thermal expansion is neglected).
    pub density_kg_m3: f64,
    /// Ultimate tensile strength at room temperature, Pa.
    pub uts_pa: f64,
    /// Young's modulus at room temperature, Pa.
    pub youngs_modulus_pa: f64,
    /// Melting point (solidus), K.
    pub melting_point_k: f64,
    /// Latent heat (enthalpy) of fusion, J/kg.
    pub latent_heat_j_kg: f64,
    /// Total hemispherical emissivity of the wire surface (used for radiation in vacuum and air).
    pub emissivity: f64,
    /// Room-temperature specific heat used in the fusing metric (thesis eq. 2.1), J/(kg K).
    pub specific_heat_nominal_j_kg_k: f64,
    /// Specific heat of the solid vs temperature, J/(kg K); the last point is at the melting
    /// point, and the liquid keeps that value.
    pub specific_heat: Table,
    /// Electrical resistivity of the solid vs temperature, Ohm m.
    pub resistivity: Table,
    /// Electrical resistivity of the liquid at the melting point, Ohm m (a melting cell is
    /// interpolated between solid and liquid by its liquid fraction).
    pub liquid_resistivity_ohm_m: f64,
    /// Thermal conductivity of the solid vs temperature, W/(m K) (conduction to the terminals).
    pub thermal_conductivity: Table,
}

impl Material {
    /// Every material, in survey order.
    pub const ALL: [Material; 9] = [
        Material::Ss304,
        Material::Ss316,
        Material::Nichrome8020,
        Material::PureTin,
        Material::BeCuC17200,
        Material::Al6061T6,
        Material::Al7075T6,
        Material::Copper,
        Material::Ti6Al4V,
    ];

    /// The property set of this material.
    pub fn props(self) -> &'static MaterialProps {
        match self {
            Material::Ss304 => &SS304,
            Material::Ss316 => &SS316,
            Material::Nichrome8020 => &NICHROME_80_20,
            Material::PureTin => &PURE_TIN,
            Material::BeCuC17200 => &BECU_C17200,
            Material::Al6061T6 => &AL_6061_T6,
            Material::Al7075T6 => &AL_7075_T6,
            Material::Copper => &COPPER,
            Material::Ti6Al4V => &TI_6AL_4V,
        }
    }

    /// Stable lower-case identifier for command lines, scenario files and FMU enumerations
    /// (`ss304`, `ss316`, `nichrome`, `tin`, `becu`, `al6061`, `al7075`, `copper`, `ti64`).
    pub fn id(self) -> &'static str {
        match self {
            Material::Ss304 => "ss304",
            Material::Ss316 => "ss316",
            Material::Nichrome8020 => "nichrome",
            Material::PureTin => "tin",
            Material::BeCuC17200 => "becu",
            Material::Al6061T6 => "al6061",
            Material::Al7075T6 => "al7075",
            Material::Copper => "copper",
            Material::Ti6Al4V => "ti64",
        }
    }

    /// Human-readable name, e.g. `SS304`.
    pub fn name(self) -> &'static str {
        self.props().name
    }

    /// Position in [`Material::ALL`] (0-based), for enumeration-typed interfaces (FMU).
    pub fn index(self) -> usize {
        Material::ALL.iter().position(|&m| m == self).unwrap_or_default()
    }

    /// The material at position `index` of [`Material::ALL`], if any.
    pub fn from_index(index: usize) -> Option<Material> {
        Material::ALL.get(index).copied()
    }
}

impl fmt::Display for Material {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Material {
    /// By its [`Material::id`], the name scenario files and the command line use.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.id())
    }
}

impl FromStr for Material {
    type Err = FuseError;

    /// Accepts the [`Material::id`], the display name, and a few common spellings
    /// (`304`, `nichrome8020`, `c17200`, `6061`, `ti-6al-4v`, ...), case-insensitive, ignoring
    /// `-`, `_`, `/` and spaces.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let key: String = s
            .chars()
            .filter(|c| !matches!(c, '-' | '_' | '/' | ' '))
            .flat_map(char::to_lowercase)
            .collect();
        let m = match key.as_str() {
            "ss304" | "304" | "aisi304" | "stainless304" => Material::Ss304,
            "ss316" | "316" | "aisi316" | "stainless316" => Material::Ss316,
            "nichrome" | "nichrome8020" | "nicr8020" | "nicr" => Material::Nichrome8020,
            "tin" | "puretin" | "sn" => Material::PureTin,
            "becu" | "becuc17200" | "c17200" | "berylliumcopper" => Material::BeCuC17200,
            "al6061" | "6061" | "al6061t6" | "6061t6" => Material::Al6061T6,
            "al7075" | "7075" | "al7075t6" | "7075t6" => Material::Al7075T6,
            "copper" | "cu" | "c11000" => Material::Copper,
            "ti64" | "ti6al4v" | "grade5" => Material::Ti6Al4V,
            _ => {
                return Err(FuseError::UnknownMaterial {
                    name: s.to_string(),
                    expected: Material::ALL.iter().map(|m| m.id()).collect::<Vec<_>>().join(", "),
                });
            }
        };
        Ok(m)
    }
}

impl MaterialProps {
    /// Electrical resistivity (Ohm m) of material at temperature `t_k` with liquid fraction
    /// `liquid_fraction` (0 solid, 1 liquid): the solid table below the melting point, a linear
    /// blend of solid (at Tm) and liquid resistivity while melting.
    pub fn resistivity_at(&self, t_k: f64, liquid_fraction: f64) -> f64 {
        if liquid_fraction <= 0.0 {
            self.resistivity.eval(t_k)
        } else {
            let solid = self.resistivity.eval(self.melting_point_k);
            let f = liquid_fraction.min(1.0);
            solid + f * (self.liquid_resistivity_ohm_m - solid)
        }
    }

    /// Specific enthalpy (J/kg) of the solid at `t_k` (<= Tm) relative to `t_ref_k`:
    /// `integral c(T) dT` over the specific-heat table.
    pub fn sensible_enthalpy(&self, t_ref_k: f64, t_k: f64) -> f64 {
        self.specific_heat.integral(t_ref_k, t_k)
    }

    /// Specific enthalpy (J/kg) from `t_ref_k` to the start of melting (solid at Tm).
    pub fn enthalpy_to_solidus(&self, t_ref_k: f64) -> f64 {
        self.sensible_enthalpy(t_ref_k, self.melting_point_k)
    }

    /// Specific enthalpy (J/kg) from `t_ref_k` to fully molten at Tm (sensible + latent).
    pub fn enthalpy_to_liquid(&self, t_ref_k: f64) -> f64 {
        self.enthalpy_to_solidus(t_ref_k) + self.latent_heat_j_kg
    }

    /// Temperature (K) and liquid fraction of material holding specific enthalpy `h_j_kg`
    /// relative to `t_ref_k` — the enthalpy method's inverse: below the solidus enthalpy the
    /// solid table, then an isothermal plateau at Tm over the latent heat, then liquid with the
    /// specific heat at Tm.
    pub fn state_from_enthalpy(&self, t_ref_k: f64, h_j_kg: f64) -> (f64, f64) {
        let h_s = self.enthalpy_to_solidus(t_ref_k);
        if h_j_kg <= h_s {
            (self.specific_heat.inverse_integral(t_ref_k, h_j_kg), 0.0)
        } else if h_j_kg <= h_s + self.latent_heat_j_kg {
            (self.melting_point_k, (h_j_kg - h_s) / self.latent_heat_j_kg)
        } else {
            let c_l = self.specific_heat.eval(self.melting_point_k);
            (self.melting_point_k + (h_j_kg - h_s - self.latent_heat_j_kg) / c_l, 1.0)
        }
    }
}

/// AISI 304 stainless steel, annealed.
///
/// - density 8000 kg/m^3, UTS 505 MPa, specific heat (nominal) 500 J/(kg K), melting point
///   1400 C: **thesis** section 2.1.1 (also ASM Vol. 1 typical values); E 193 GPa: ASM.
/// - latent heat 260 kJ/kg: Mills.
/// - emissivity 0.30: Incropera Table A.11 (stainless, cleaned/lightly oxidised, 0.2-0.4 at
///   1000-1600 K; the vacuum-fused wire of thesis Fig 2-15 is unoxidised).
/// - specific heat table: Incropera Table A.1 (AISI 304, 300-1500 K), extrapolated to Tm.
/// - resistivity table: Mills / ASM (0.72 uOhm m at 20 C rising to ~1.28 at the solidus);
///   liquid 1.35 uOhm m: Mills.
/// - thermal conductivity: Incropera Table A.1 (AISI 304), extrapolated to Tm.
pub const SS304: MaterialProps = MaterialProps {
    name: "SS304",
    density_kg_m3: 8000.0,
    uts_pa: 505e6,
    youngs_modulus_pa: 193e9,
    melting_point_k: 1673.15,
    latent_heat_j_kg: 2.60e5,
    emissivity: 0.30,
    specific_heat_nominal_j_kg_k: 500.0,
    specific_heat: Table {
        points: &[
            (293.15, 477.0),
            (400.0, 515.0),
            (600.0, 557.0),
            (800.0, 582.0),
            (1000.0, 611.0),
            (1200.0, 640.0),
            (1500.0, 682.0),
            (1673.15, 706.0),
        ],
    },
    resistivity: Table {
        points: &[
            (293.15, 0.72e-6),
            (373.15, 0.78e-6),
            (473.15, 0.86e-6),
            (673.15, 0.99e-6),
            (873.15, 1.08e-6),
            (1073.15, 1.16e-6),
            (1273.15, 1.21e-6),
            (1473.15, 1.25e-6),
            (1673.15, 1.28e-6),
        ],
    },
    liquid_resistivity_ohm_m: 1.35e-6,
    thermal_conductivity: Table {
        points: &[
            (300.0, 14.9),
            (400.0, 16.6),
            (600.0, 19.8),
            (800.0, 22.6),
            (1000.0, 25.4),
            (1200.0, 28.0),
            (1500.0, 31.7),
            (1673.15, 33.8),
        ],
    },
};

/// AISI 316 stainless steel, annealed.
///
/// - density 8000 kg/m^3, UTS 580 MPa, E 193 GPa, nominal specific heat 500 J/(kg K): ASM.
/// - melting point (solidus) 1375 C: ASM; latent heat 260 kJ/kg: Mills.
/// - emissivity 0.30: Incropera Table A.11 (as SS304).
/// - specific heat and conductivity tables: Incropera Table A.1 (AISI 316, 300-1000 K),
///   extrapolated to Tm.
/// - resistivity: ASM (0.74 uOhm m at 20 C), temperature dependence as Mills gives for
///   austenitic steels; liquid 1.35 uOhm m: Mills.
pub const SS316: MaterialProps = MaterialProps {
    name: "SS316",
    density_kg_m3: 8000.0,
    uts_pa: 580e6,
    youngs_modulus_pa: 193e9,
    melting_point_k: 1648.15,
    latent_heat_j_kg: 2.60e5,
    emissivity: 0.30,
    specific_heat_nominal_j_kg_k: 500.0,
    specific_heat: Table {
        points: &[
            (293.15, 466.0),
            (400.0, 504.0),
            (600.0, 550.0),
            (800.0, 576.0),
            (1000.0, 602.0),
            (1648.15, 690.0),
        ],
    },
    resistivity: Table {
        points: &[
            (293.15, 0.74e-6),
            (473.15, 0.87e-6),
            (673.15, 0.99e-6),
            (873.15, 1.07e-6),
            (1073.15, 1.13e-6),
            (1273.15, 1.18e-6),
            (1648.15, 1.26e-6),
        ],
    },
    liquid_resistivity_ohm_m: 1.35e-6,
    thermal_conductivity: Table {
        points: &[
            (300.0, 13.4),
            (400.0, 15.2),
            (600.0, 18.3),
            (800.0, 21.3),
            (1000.0, 24.2),
            (1648.15, 31.0),
        ],
    },
};

/// Nichrome 80/20, annealed resistance wire.
///
/// - density 8300 kg/m^3 (Kanthal), UTS 700 MPa (ASM, annealed wire), E 214 GPa (Kanthal).
/// - melting point 1400 C (Kanthal); latent heat 290 kJ/kg: estimate from nickel's 298 kJ/kg
///   (CRC).
/// - emissivity 0.70: Kanthal (oxidised), Incropera Table A.11 (nichrome, oxidised).
/// - nominal specific heat 460 J/(kg K) and the table: Kanthal (0.46 kJ/(kg K) at 20 C),
///   higher temperatures from Incropera (Nichrome), above 1000 K extrapolated.
/// - resistivity 1.09 uOhm m at 20 C times Kanthal's C_t factor; liquid 1.20: estimate.
/// - thermal conductivity: Incropera (Nichrome, 12 W/(m K) at 300 K), extrapolated.
pub const NICHROME_80_20: MaterialProps = MaterialProps {
    name: "NiCr 80/20",
    density_kg_m3: 8300.0,
    uts_pa: 700e6,
    youngs_modulus_pa: 214e9,
    melting_point_k: 1673.15,
    latent_heat_j_kg: 2.90e5,
    emissivity: 0.70,
    specific_heat_nominal_j_kg_k: 460.0,
    specific_heat: Table {
        points: &[
            (293.15, 460.0),
            (400.0, 480.0),
            (600.0, 525.0),
            (1000.0, 580.0),
            (1673.15, 660.0),
        ],
    },
    resistivity: Table {
        points: &[
            (293.15, 1.09e-6),
            (573.15, 1.12e-6),
            (773.15, 1.145e-6),
            (973.15, 1.135e-6),
            (1173.15, 1.155e-6),
            (1373.15, 1.18e-6),
            (1673.15, 1.20e-6),
        ],
    },
    liquid_resistivity_ohm_m: 1.25e-6,
    thermal_conductivity: Table {
        points: &[(300.0, 12.0), (400.0, 14.0), (600.0, 16.0), (1000.0, 21.0), (1673.15, 28.0)],
    },
};

/// Pure (white) tin.
///
/// - density 7265 kg/m^3, melting point 231.93 C, latent heat 60.4 kJ/kg (7.17 kJ/mol),
///   specific heat 228 J/(kg K) at 25 C rising to 257 at Tm, resistivity 0.115 uOhm m at
///   20 C (temperature coefficient 4.6e-3 /K), liquid 0.48 uOhm m: CRC.
/// - UTS 15 MPa, E 50 GPa: ASM Vol. 2 (pure tin, cast). With this real strength the fusing
///   metric is ~26, not the thesis's 1.3 (VALIDATION.md: reported as ours).
/// - emissivity 0.05: Incropera Table A.11 (polished tin).
/// - thermal conductivity 66.6 W/(m K) at 300 K: Incropera Table A.1.
pub const PURE_TIN: MaterialProps = MaterialProps {
    name: "pure tin",
    density_kg_m3: 7265.0,
    uts_pa: 15e6,
    youngs_modulus_pa: 50e9,
    melting_point_k: 505.08,
    latent_heat_j_kg: 6.04e4,
    emissivity: 0.05,
    specific_heat_nominal_j_kg_k: 228.0,
    specific_heat: Table { points: &[(293.15, 227.0), (400.0, 242.0), (505.08, 257.0)] },
    resistivity: Table { points: &[(293.15, 1.15e-7), (400.0, 1.716e-7), (505.08, 2.272e-7)] },
    liquid_resistivity_ohm_m: 4.8e-7,
    thermal_conductivity: Table { points: &[(300.0, 66.6), (400.0, 62.2), (505.08, 59.0)] },
};

/// Beryllium copper C17200, age hardened (TH04).
///
/// - density 8250 kg/m^3, UTS 1300 MPa, E 128 GPa, solidus 866 C, specific heat 420 J/(kg K),
///   conductivity 22 % IACS (7.8e-8 Ohm m), thermal conductivity 105 W/(m K): Materion.
/// - resistivity temperature coefficient 1.3e-3 /K, liquid 2.5e-7 Ohm m, latent heat 205 kJ/kg
///   (copper's, CRC), specific heat and conductivity above room temperature: estimates.
/// - emissivity 0.10: Incropera Table A.11 (copper alloys, lightly oxidised).
pub const BECU_C17200: MaterialProps = MaterialProps {
    name: "BeCu C17200",
    density_kg_m3: 8250.0,
    uts_pa: 1300e6,
    youngs_modulus_pa: 128e9,
    melting_point_k: 1139.15,
    latent_heat_j_kg: 2.05e5,
    emissivity: 0.10,
    specific_heat_nominal_j_kg_k: 420.0,
    specific_heat: Table { points: &[(293.15, 420.0), (600.0, 460.0), (1139.15, 530.0)] },
    resistivity: Table { points: &[(293.15, 7.8e-8), (1139.15, 1.64e-7)] },
    liquid_resistivity_ohm_m: 2.5e-7,
    thermal_conductivity: Table { points: &[(300.0, 105.0), (600.0, 120.0), (1139.15, 135.0)] },
};

/// Aluminium 6061-T6.
///
/// - density 2700 kg/m^3, UTS 310 MPa, E 68.9 GPa, solidus 582 C, specific heat 896 J/(kg K),
///   resistivity 3.99e-8 Ohm m (43 % IACS), conductivity 167 W/(m K): ASM.
/// - latent heat 390 kJ/kg: Mills (close to pure Al, 397 kJ/kg).
/// - specific heat table: Incropera Table A.1 (pure aluminium, 300-800 K) scaled to the alloy's
///   room value; resistivity coefficient 3.6e-3 /K and liquid 2.6e-7 Ohm m: Mills/estimate.
/// - emissivity 0.10: Incropera Table A.11 (aluminium, lightly oxidised).
pub const AL_6061_T6: MaterialProps = MaterialProps {
    name: "Al 6061-T6",
    density_kg_m3: 2700.0,
    uts_pa: 310e6,
    youngs_modulus_pa: 68.9e9,
    melting_point_k: 855.15,
    latent_heat_j_kg: 3.90e5,
    emissivity: 0.10,
    specific_heat_nominal_j_kg_k: 896.0,
    specific_heat: Table {
        points: &[(293.15, 896.0), (400.0, 942.0), (600.0, 1025.0), (855.15, 1130.0)],
    },
    resistivity: Table { points: &[(293.15, 3.99e-8), (855.15, 1.206e-7)] },
    liquid_resistivity_ohm_m: 2.6e-7,
    thermal_conductivity: Table { points: &[(300.0, 167.0), (600.0, 185.0), (855.15, 190.0)] },
};

/// Aluminium 7075-T6.
///
/// - density 2810 kg/m^3, UTS 572 MPa, E 71.7 GPa, solidus 477 C, specific heat 960 J/(kg K),
///   resistivity 5.15e-8 Ohm m (33 % IACS), conductivity 130 W/(m K): ASM.
/// - latent heat 380 kJ/kg: Mills; resistivity coefficient 3.0e-3 /K, liquid 2.7e-7 Ohm m, and
///   specific heat above room temperature: estimates following pure Al (Incropera).
/// - emissivity 0.10: Incropera Table A.11 (aluminium, lightly oxidised).
pub const AL_7075_T6: MaterialProps = MaterialProps {
    name: "Al 7075-T6",
    density_kg_m3: 2810.0,
    uts_pa: 572e6,
    youngs_modulus_pa: 71.7e9,
    melting_point_k: 750.15,
    latent_heat_j_kg: 3.80e5,
    emissivity: 0.10,
    specific_heat_nominal_j_kg_k: 960.0,
    specific_heat: Table { points: &[(293.15, 960.0), (400.0, 1005.0), (750.15, 1120.0)] },
    resistivity: Table { points: &[(293.15, 5.15e-8), (750.15, 1.221e-7)] },
    liquid_resistivity_ohm_m: 2.7e-7,
    thermal_conductivity: Table { points: &[(300.0, 130.0), (750.15, 155.0)] },
};

/// Copper C11000, annealed.
///
/// - density 8960 kg/m^3, melting point 1084.62 C, latent heat 209 kJ/kg (13.26 kJ/mol): CRC.
/// - UTS 220 MPa, E 117 GPa: ASM (annealed).
/// - resistivity table: Matula (1.678e-8 Ohm m at 20 C to 1.017e-7 at Tm; liquid 2.10e-7).
/// - specific heat and conductivity: Incropera Table A.1 (pure copper, 300-1200 K),
///   extrapolated to Tm.
/// - emissivity 0.05: Incropera Table A.11 (polished copper).
pub const COPPER: MaterialProps = MaterialProps {
    name: "copper",
    density_kg_m3: 8960.0,
    uts_pa: 220e6,
    youngs_modulus_pa: 117e9,
    melting_point_k: 1357.77,
    latent_heat_j_kg: 2.09e5,
    emissivity: 0.05,
    specific_heat_nominal_j_kg_k: 385.0,
    specific_heat: Table {
        points: &[
            (293.15, 384.0),
            (400.0, 397.0),
            (600.0, 417.0),
            (800.0, 433.0),
            (1000.0, 451.0),
            (1200.0, 480.0),
            (1357.77, 500.0),
        ],
    },
    resistivity: Table {
        points: &[
            (273.15, 1.543e-8),
            (293.15, 1.678e-8),
            (400.0, 2.402e-8),
            (500.0, 3.090e-8),
            (600.0, 3.792e-8),
            (700.0, 4.514e-8),
            (800.0, 5.262e-8),
            (900.0, 6.041e-8),
            (1000.0, 6.858e-8),
            (1100.0, 7.717e-8),
            (1200.0, 8.626e-8),
            (1300.0, 9.592e-8),
            (1357.77, 1.0171e-7),
        ],
    },
    liquid_resistivity_ohm_m: 2.10e-7,
    thermal_conductivity: Table {
        points: &[
            (300.0, 401.0),
            (400.0, 393.0),
            (600.0, 379.0),
            (800.0, 366.0),
            (1000.0, 352.0),
            (1200.0, 339.0),
            (1357.77, 330.0),
        ],
    },
};

/// Ti-6Al-4V (grade 5), annealed.
///
/// - density 4430 kg/m^3, UTS 950 MPa, E 113.8 GPa, nominal specific heat 526 J/(kg K): ASM.
/// - solidus 1604 C, latent heat 286 kJ/kg, specific heat, resistivity (1.71 uOhm m at 20 C,
///   liquid 1.78) and conductivity tables: Mills (Ti-6Al-4V), rounded.
/// - emissivity 0.30: Incropera Table A.11 (titanium alloys, 0.2-0.4 at high temperature).
pub const TI_6AL_4V: MaterialProps = MaterialProps {
    name: "Ti-6Al-4V",
    density_kg_m3: 4430.0,
    uts_pa: 950e6,
    youngs_modulus_pa: 113.8e9,
    melting_point_k: 1877.15,
    latent_heat_j_kg: 2.86e5,
    emissivity: 0.30,
    specific_heat_nominal_j_kg_k: 526.0,
    specific_heat: Table {
        points: &[
            (293.15, 546.0),
            (500.0, 584.0),
            (700.0, 618.0),
            (900.0, 651.0),
            (1268.0, 700.0),
            (1600.0, 730.0),
            (1877.15, 760.0),
        ],
    },
    resistivity: Table {
        points: &[
            (293.15, 1.71e-6),
            (600.0, 1.80e-6),
            (900.0, 1.86e-6),
            (1268.0, 1.85e-6),
            (1877.15, 1.90e-6),
        ],
    },
    liquid_resistivity_ohm_m: 1.78e-6,
    thermal_conductivity: Table {
        points: &[
            (300.0, 6.7),
            (500.0, 9.0),
            (700.0, 12.0),
            (900.0, 15.0),
            (1268.0, 19.0),
            (1600.0, 23.0),
            (1877.15, 27.0),
        ],
    },
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_round_trip_and_unknown_is_an_error() {
        for m in Material::ALL {
            assert_eq!(m.id().parse::<Material>().unwrap(), m);
            assert_eq!(m.name().parse::<Material>().unwrap(), m, "{}", m.name());
            assert_eq!(Material::from_index(m.index()), Some(m));
        }
        assert_eq!("AISI-304".parse::<Material>().unwrap(), Material::Ss304);
        let err = "unobtainium".parse::<Material>().unwrap_err();
        assert!(err.to_string().contains("ss304"), "{err}");
    }

    #[test]
    fn tables_are_physical_and_end_at_the_melting_point() {
        for m in Material::ALL {
            let p = m.props();
            for t in [&p.specific_heat, &p.resistivity, &p.thermal_conductivity] {
                assert!(t.points.windows(2).all(|w| w[1].0 > w[0].0), "{}", p.name);
                assert!(t.points.iter().all(|&(_, v)| v > 0.0), "{}", p.name);
            }
            let last_c = p.specific_heat.points.last().unwrap().0;
            assert!((last_c - p.melting_point_k).abs() < 1e-9, "{}", p.name);
            assert!(p.liquid_resistivity_ohm_m > 0.0 && p.latent_heat_j_kg > 0.0);
            assert!(p.emissivity > 0.0 && p.emissivity <= 1.0);
        }
    }

    #[test]
    fn enthalpy_state_round_trips_through_melting() {
        let p = Material::Ss304.props();
        let t0 = 293.15;
        let h_s = p.enthalpy_to_solidus(t0);
        // Sensible heat of SS304 to the solidus: mean c ~ 590 J/(kg K) over 1380 K.
        assert!(h_s > 7.5e5 && h_s < 8.5e5, "{h_s}");
        for t in [293.15, 500.0, 1000.0, 1600.0] {
            let h = p.sensible_enthalpy(t0, t);
            let (back, f) = p.state_from_enthalpy(t0, h);
            assert!((back - t).abs() < 1e-8 && f == 0.0);
        }
        let (t, f) = p.state_from_enthalpy(t0, h_s + 0.25 * p.latent_heat_j_kg);
        assert_eq!(t, p.melting_point_k);
        assert!((f - 0.25).abs() < 1e-12);
        let (t, f) = p.state_from_enthalpy(t0, p.enthalpy_to_liquid(t0) + 706.0);
        assert!((t - p.melting_point_k - 1.0).abs() < 1e-9 && f == 1.0);
    }
}
