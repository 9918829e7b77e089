//! The release capacitor as a part: what it is rated for, what it weighs and how much room it
//! takes, when a scenario gives only its capacitance and rated voltage.
//!
//! The defaults form one documented family of electric double-layer (ultra)capacitors:
//! - **Mass** from the energy stored at the rated voltage, `m = C V_R^2 / (2 e_m)`, with the
//!   gravimetric specific energy `e_m` = 2.4 Wh/kg of a small 2.7 V EDLC cell (Maxwell
//!   BCAP0005 P270 S01 datasheet: 5 F, 2.1 g; larger cells reach 3-4 Wh/kg, so the family is
//!   conservative for big parts). A series module of such cells has the same specific energy.
//! - **Volume** from that mass at a packaged density of 1.3 g/cm^3 (an assumption for wound
//!   cylindrical cells in a can, leads and balancing board not counted).
//! - **Pulse current rating** by the datasheet convention for a peak current: the current that
//!   takes the part from `V_R` to `V_R / 2` in a pulse of duration `dt`,
//!   `I = C V_R / 2 / (dt + ESR C)`. Maxwell rates `dt` = 1 s (it reproduces their 5 F /
//!   170 mOhm cell's 3.6 A and 10 F / 75 mOhm cell's 8 A); stagesim takes `dt` as the fusing
//!   pulse, the current's actual duration. The thesis (section 2.1) fuses at ~10 A with its
//!   Tecate PBL-4.0/5.4 (4 F, 5.4 V, <= 200 mOhm), whose datasheet rating it does not give: this
//!   rating is an assumption for that part, and a scenario may give its own part's value.

pub use units::J_PER_WH;

/// Gravimetric specific energy of the family at the rated voltage, J/kg (2.4 Wh/kg).
pub const SPECIFIC_ENERGY_J_PER_KG: f64 = 2.4 * J_PER_WH;

/// Packaged density of the family's parts, kg/m^3 (1.3 g/cm^3, an assumption).
pub const PACKAGED_DENSITY_KG_M3: f64 = 1300.0;

/// Highest specific energy a given part may claim, J/kg (10 Wh/kg): above the large EDLC cells
/// of today (a few Wh/kg) and at the level of lithium-ion capacitors; an assumption that bounds
/// what a scenario, or a design search, may give as its part's mass.
pub const MAX_SPECIFIC_ENERGY_J_PER_KG: f64 = 10.0 * J_PER_WH;

/// Highest energy density a given part may claim, J/m^3 (15 Wh/L), the same kind of bound.
pub const MAX_ENERGY_DENSITY_J_PER_M3: f64 = 15.0 * J_PER_WH * 1000.0;

/// The highest current any part can deliver, its short circuit at the rated voltage,
/// `V_R / ESR`, A: no pulse rating can exceed it.
pub fn short_circuit_current_a(rated_voltage_v: f64, esr_ohm: f64) -> f64 {
    rated_voltage_v / esr_ohm
}

/// Energy stored at the rated voltage, `C V_R^2 / 2`, J.
pub fn rated_energy_j(capacitance_f: f64, rated_voltage_v: f64) -> f64 {
    0.5 * capacitance_f * rated_voltage_v * rated_voltage_v
}

/// Mass of the family's part of this capacitance and rated voltage, kg (module docs).
pub fn family_mass_kg(capacitance_f: f64, rated_voltage_v: f64) -> f64 {
    rated_energy_j(capacitance_f, rated_voltage_v) / SPECIFIC_ENERGY_J_PER_KG
}

/// Volume of the family's part of this capacitance and rated voltage, m^3 (module docs).
pub fn family_volume_m3(capacitance_f: f64, rated_voltage_v: f64) -> f64 {
    family_mass_kg(capacitance_f, rated_voltage_v) / PACKAGED_DENSITY_KG_M3
}

/// Pulse current rating of a part for a pulse of `pulse_s` seconds, A: the datasheet
/// convention `C V_R / 2 / (dt + ESR C)` (module docs).
pub fn pulse_current_rating_a(
    capacitance_f: f64,
    rated_voltage_v: f64,
    esr_ohm: f64,
    pulse_s: f64,
) -> f64 {
    0.5 * capacitance_f * rated_voltage_v / (pulse_s.max(0.0) + esr_ohm * capacitance_f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_one_second_rating_is_the_datasheets() {
        // Maxwell HC series, 2.7 V: 5 F / 170 mOhm -> 3.6 A, 10 F / 75 mOhm -> 8 A (1 s).
        assert!((pulse_current_rating_a(5.0, 2.7, 0.170, 1.0) - 3.6).abs() < 0.1);
        assert!((pulse_current_rating_a(10.0, 2.7, 0.075, 1.0) - 8.0).abs() < 0.4);
    }

    #[test]
    fn the_family_reproduces_its_reference_cell() {
        // BCAP0005 P270: 5 F, 2.7 V, 2.1 g.
        assert!((family_mass_kg(5.0, 2.7) - 2.1e-3).abs() < 0.05e-3);
        // The thesis' 4 F / 5.4 V part: 58.3 J stored at 5.4 V, 6.75 g, 5.2 cm^3.
        assert!((family_mass_kg(4.0, 5.4) - 6.75e-3).abs() < 0.01e-3);
        assert!((family_volume_m3(4.0, 5.4) - 5.19e-6).abs() < 0.01e-6);
    }
}
