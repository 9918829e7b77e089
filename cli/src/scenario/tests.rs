//! Scenario parsing and validation: the shipped files are valid, and each kind of mistake gets a
//! message naming the key, the value and what is accepted.

use super::*;

fn edited(from: &str, to: &str) -> String {
    assert!(DEFAULT_TOML.contains(from), "test edit `{from}` not found in the default scenario");
    DEFAULT_TOML.replacen(from, to, 1)
}

fn problems_of(text: &str) -> Vec<String> {
    match Scenario::from_toml(text) {
        Err(ScenarioError::Invalid(p)) => p.iter().map(ToString::to_string).collect(),
        Err(ScenarioError::Parse(msg)) => {
            panic!("expected a validation error, got parse error {msg}")
        }
        Ok(_) => panic!("expected the scenario to be rejected"),
    }
}

fn parse_error_of(text: &str) -> String {
    match Scenario::from_toml(text) {
        Err(ScenarioError::Parse(msg)) => msg,
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn default_is_paper_table_1_baseline() {
    let s = Scenario::default_scenario();
    assert_eq!(s.stages.count, 8);
    assert_eq!(s.thrust_n(), 0.64e-3);
    assert_eq!(s.exhaust_velocity_m_s(), 1000.0 * G0);
    assert_eq!(s.lifetime_s(), 500.0 * 3600.0);
    // DESIGN.md: fuel per stage F L / c = 0.1175 kg.
    assert!((s.fuel_mass_kg() - 0.1175).abs() < 5e-5, "{}", s.fuel_mass_kg());
    assert_eq!(s.initial_radius_m(), 42_164e3);
}

#[test]
fn shipped_scenarios_are_valid() {
    for text in [
        include_str!("../../../scenarios/3u-minimum.toml"),
        include_str!("../../../scenarios/3u-target.toml"),
    ] {
        let s = Scenario::from_toml(text).expect("shipped scenario parses and validates");
        assert!(s.stack_mass_kg() < s.spacecraft.initial_mass_kg);
    }
    let target = Scenario::from_toml(include_str!("../../../scenarios/3u-target.toml")).unwrap();
    assert_eq!(target.thrust_n(), 2.56e-3);
    assert_eq!(target.thruster.specific_impulse_s, 2500.0);
}

#[test]
fn non_positive_mass() {
    let p = problems_of(&edited("initial_mass_kg = 4.0", "initial_mass_kg = -4.0"));
    assert_eq!(p, ["`spacecraft.initial_mass_kg` = -4: must be a finite number > 0 kg"]);
    let p = problems_of(&edited("dry_mass_kg = 0.1", "dry_mass_kg = 0.0"));
    assert_eq!(p, ["`stages.dry_mass_kg` = 0: must be a finite number > 0 kg"]);
}

#[test]
fn zero_stages() {
    let p = problems_of(&edited("count = 8", "count = 0"));
    assert_eq!(p, ["`stages.count` = 0: must be a whole number from 1 to 100"]);
}

#[test]
fn stack_heavier_than_spacecraft() {
    let p = problems_of(&edited("count = 8", "count = 20"));
    assert_eq!(p.len(), 1);
    assert!(
        p[0].starts_with(
            "`spacecraft.initial_mass_kg` = 4: must exceed the wet stack mass 4.3494 kg"
        ),
        "{}",
        p[0]
    );
}

#[test]
fn esr_and_wire_diameter_must_be_positive() {
    let p = problems_of(&edited("esr_ohm = 0.2", "esr_ohm = 0"));
    assert_eq!(p, ["`staging.esr_ohm` = 0: must be a finite number > 0 Ohm"]);
    let p = problems_of(&edited("wire_diameter_mm = 0.203", "wire_diameter_mm = -0.203"));
    assert_eq!(p, ["`staging.wire_diameter_mm` = -0.203: must be a finite number > 0 mm"]);
}

#[test]
fn negative_lifetime_sigma() {
    let p = problems_of(&edited("lifetime_sigma_h = 50.0", "lifetime_sigma_h = -5.0"));
    assert_eq!(p, ["`stages.lifetime_sigma_h` = -5: must be a finite number >= 0 h"]);
}

#[test]
fn throttle_and_duty_cycle_are_fractions() {
    let p = problems_of(&edited("throttle = 1.0", "throttle = 1.2"));
    assert_eq!(p, ["`thruster.throttle` = 1.2: must be a fraction, 0 <= value <= 1"]);
    let p = problems_of(&edited("duty_cycle = 1.0", "duty_cycle = 0.0"));
    assert_eq!(p, ["`thruster.duty_cycle` = 0: must be a fraction, 0 < value <= 1"]);
}

#[test]
fn non_finite_values() {
    let p = problems_of(&edited("thrust_mn = 0.64", "thrust_mn = nan"));
    assert_eq!(p, ["`thruster.thrust_mn` = NaN: must be a finite number > 0 mN"]);
    let p = problems_of(&edited("charge_voltage_v = 4.4", "charge_voltage_v = inf"));
    assert_eq!(p, ["`staging.charge_voltage_v` = inf: must be a finite number > 0 V"]);
}

#[test]
fn spring_preload_beyond_free_length() {
    let p = problems_of(&edited("preload_compression_mm = 6.0", "preload_compression_mm = 12.0"));
    assert_eq!(
        p,
        ["`springs.preload_compression_mm` = 12: must be below springs.free_length_mm = 10 mm"]
    );
}

#[test]
fn several_problems_are_all_reported() {
    let text = edited("count = 8", "count = 0").replacen("esr_ohm = 0.2", "esr_ohm = -1", 1);
    assert_eq!(problems_of(&text).len(), 2);
}

#[test]
fn unknown_key_is_named() {
    let msg = parse_error_of(&edited("volume_u = 3.0", "volume_u = 3.0\nvolume_litres = 3.0"));
    assert!(msg.contains("unknown field `volume_litres`"), "{msg}");
    assert!(msg.contains("expected `initial_mass_kg` or `volume_u`"), "{msg}");
}

#[test]
fn wrong_type_is_named() {
    let msg = parse_error_of(&edited("count = 8", "count = \"eight\""));
    assert!(msg.contains("invalid type: string \"eight\", expected u32"), "{msg}");
    assert!(msg.contains("line 15"), "{msg}");
}

#[test]
fn unknown_enumeration_value_lists_the_accepted_ones() {
    let msg =
        parse_error_of(&edited("wire_material = \"ss304\"", "wire_material = \"unobtainium\""));
    assert!(
        msg.contains("unknown variant `unobtainium`, expected one of `ss304`, `ss316`"),
        "{msg}"
    );
}

#[test]
fn missing_key_is_named() {
    let msg = parse_error_of(&edited("esr_ohm = 0.2 ", "# esr removed "));
    assert!(msg.contains("missing field `esr_ohm`"), "{msg}");
}

#[test]
fn every_wire_material_name_is_the_thermal_fuse_one() {
    use WireMaterial::*;
    for m in [Ss304, Ss316, Nichrome, Tin, Becu, Al6061, Al7075, Copper, Ti64] {
        let name = serde_json::to_value(m).unwrap();
        let parsed: thermal_fuse::Material =
            name.as_str().unwrap().parse().expect("thermal-fuse knows the name");
        assert_eq!(m.material(), parsed, "scenario `{name}`");
    }
}
