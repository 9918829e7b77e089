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
    assert_eq!(s.stages.count, OrAuto::Value(8));
    assert_eq!(s.thruster.thrust_mn, 0.64);
    assert_eq!(s.thruster.specific_impulse_s, 1000.0);
    assert_eq!(s.stages.lifetime_h, 500.0);
    assert_eq!(s.stages.fuel_mass_kg, None);
    assert_eq!(s.orbit.initial_radius_km, 42_164.0);
    assert_eq!(s.staging.wire_material, thermal_fuse::Material::Ss304);
}

#[test]
fn shipped_scenarios_are_valid() {
    for text in [
        include_str!("../../../scenarios/3u-minimum.toml"),
        include_str!("../../../scenarios/3u-target.toml"),
    ] {
        Scenario::from_toml(text).expect("shipped scenario parses and validates");
    }
    let target = Scenario::from_toml(include_str!("../../../scenarios/3u-target.toml")).unwrap();
    assert_eq!(target.thruster.thrust_mn, 2.56);
    assert_eq!(target.thruster.specific_impulse_s, 2500.0);
    assert_eq!(target.stages.height_mm, OrAuto::Auto);
}

#[test]
fn a_partial_file_keeps_the_default_for_the_rest() {
    let s = Scenario::from_toml("[thruster]\nthrottle = 0.5\n").unwrap();
    let mut expected = Scenario::default_scenario();
    expected.thruster.throttle = 0.5;
    assert_eq!(s, expected);
    assert_eq!(Scenario::from_toml("").unwrap(), Scenario::default_scenario());
}

#[test]
fn overrides_apply_after_the_file_and_are_checked_like_it() {
    let sets: Vec<Override> =
        ["stages.count=auto", "staging.wire_topology=series", "thruster.duty_cycle=0.5"]
            .iter()
            .map(|s| s.parse().unwrap())
            .collect();
    let s = Scenario::parse(DEFAULT_TOML, &sets).unwrap();
    assert_eq!(s.stages.count, OrAuto::Auto);
    assert_eq!(s.staging.wire_topology, thermal_fuse::Topology::Series);
    assert_eq!(s.thruster.duty_cycle, 0.5);
    let bad = ["thruster.duty_cycle=2".parse().unwrap()];
    match Scenario::parse(DEFAULT_TOML, &bad) {
        Err(ScenarioError::Invalid(p)) => {
            assert_eq!(
                p[0].to_string(),
                "`thruster.duty_cycle` = 2: must be a fraction, 0 < value <= 1"
            )
        }
        other => panic!("expected a range problem, got {other:?}"),
    }
}

#[test]
fn a_key_in_another_unit_gets_a_hint() {
    let p = problems_of("[thruster]\nthrust_n = 0.00064\n");
    assert_eq!(p.len(), 1);
    assert!(p[0].contains("`thruster.thrust_n`"), "{}", p[0]);
    assert!(p[0].contains("did you mean thrust_mn (mN)?"), "{}", p[0]);
    let o = ["stages.lifetime_s=1800000".parse().unwrap()];
    let e = Scenario::parse(DEFAULT_TOML, &o).unwrap_err().to_string();
    assert!(e.contains("did you mean lifetime_h (h)"), "{e}");
}

#[test]
fn every_unknown_key_is_reported_at_once() {
    let p = problems_of(
        "[thruster]\nthrust_n = 1\nisp = 3\n[stages]\nheight_cm = 2\n[orbits]\nx = 1\n",
    );
    assert_eq!(p.len(), 4, "{p:?}");
    assert!(p.iter().any(|x| x.starts_with("`orbits`") && x.contains("unknown section")), "{p:?}");
}

#[test]
fn auto_is_the_only_word_a_number_key_takes() {
    let msg = parse_error_of("[stages]\ncount = \"many\"\n");
    assert!(msg.contains("a whole number or \"auto\""), "{msg}");
    assert!(Scenario::from_toml("[stages]\ncount = \"auto\"\nheight_mm = \"auto\"\n").is_ok());
}

#[test]
fn non_positive_mass() {
    let p = problems_of(&edited("initial_mass_kg = 4.0", "initial_mass_kg = -4.0"));
    assert_eq!(p, ["`spacecraft.initial_mass_kg` = -4: must be a finite number > 0 kg"]);
    let p = problems_of(&edited("dry_mass_kg = 0.1", "dry_mass_kg = 0.0"));
    assert_eq!(p, ["`stages.dry_mass_kg` = 0: must be a finite number > 0 kg"]);
    // A stage without propellant cannot fire: refused, not analysed as a stack of zero impulse.
    let p = problems_of(&edited("dry_mass_kg = 0.1", "dry_mass_kg = 0.1\nfuel_mass_kg = 0.0"));
    assert_eq!(p, ["`stages.fuel_mass_kg` = 0: must be a finite number > 0 kg"]);
}

#[test]
fn zero_stages() {
    let p = problems_of(&edited("count = 8", "count = 0"));
    assert_eq!(p, ["`stages.count` = 0: must be a whole number from 1 to 100"]);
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
    assert_eq!(p, ["`thruster.throttle` = 1.2: must be a fraction, 0 < value <= 1"]);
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
    let p = problems_of(&edited("volume_u = 3.0", "volume_u = 3.0\nvolume_litres = 3.0"));
    assert_eq!(p.len(), 1);
    assert!(p[0].starts_with("`spacecraft.volume_litres` = 3.0: unknown key"), "{}", p[0]);
    assert!(p[0].contains("did you mean volume_u (U)?"), "{}", p[0]);
    // A key with no known stem lists the accepted keys.
    let p = problems_of(&edited("volume_u = 3.0", "volume_u = 3.0\nshape = \"cube\""));
    assert!(p[0].contains("accepted: initial_mass_kg, volume_u"), "{}", p[0]);
}

#[test]
fn wrong_type_is_named() {
    let msg = parse_error_of(&edited("lifetime_h = 500.0", "lifetime_h = \"long\""));
    assert!(msg.contains("invalid type: string \"long\", expected f64"), "{msg}");
    assert!(msg.contains("lifetime_h"), "{msg}");
}

#[test]
fn unknown_enumeration_value_lists_the_accepted_ones() {
    let msg =
        parse_error_of(&edited("wire_material = \"ss304\"", "wire_material = \"unobtainium\""));
    assert!(msg.contains("unobtainium"), "{msg}");
    assert!(msg.contains("ss304") && msg.contains("ti64"), "{msg}");
}

#[test]
fn a_missing_key_takes_the_default() {
    let s = Scenario::from_toml(&edited("esr_ohm = 0.2 ", "# esr removed ")).unwrap();
    assert_eq!(s.staging.esr_ohm, 0.2);
}

#[test]
fn every_wire_material_has_its_scenario_name() {
    for m in thermal_fuse::Material::ALL {
        let text = format!("[staging]\nwire_material = \"{}\"\n", m.id());
        assert_eq!(Scenario::from_toml(&text).unwrap().staging.wire_material, m);
        let back = toml::to_string(&Scenario::from_toml(&text).unwrap()).unwrap();
        assert!(back.contains(&format!("wire_material = \"{}\"", m.id())), "{back}");
    }
}

#[test]
fn design_bounds_are_checked_against_their_variable() {
    let p =
        problems_of(&edited("mechanisms_per_stage = [1, 16]", "mechanisms_per_stage = [0, 17]"));
    assert_eq!(
        p,
        [
            "`design.mechanisms_per_stage` = [0.0, 17.0]: must be [min, max] whole numbers from 1 to 16, or \"fixed\""
        ]
    );
    let p = problems_of(&edited("capacitance_f = [0.5, 100.0]", "capacitance_f = [10.0, 1.0]"));
    assert!(p[0].contains("0 < min <= max"), "{p:?}");
    let p = problems_of(&edited("wire_diameter_mm = [0.08, 1.0]", "wire_diameter_mm = \"free\""));
    assert!(p[0].contains("or \"fixed\""), "{p:?}");
    let p = problems_of(&edited("wire_material = [\"ss304\",", "wire_material = [\"steel\","));
    assert!(p[0].starts_with("`design.wire_material`") && p[0].contains("ti64"), "{p:?}");
}

#[test]
fn a_tolerance_is_at_most_a_share_of_its_nominal() {
    let p = problems_of(&edited("cg_offset_sigma_mm = 0.5", "cg_offset_sigma_mm = 20.0"));
    assert_eq!(
        p,
        [
            "`tolerances.cg_offset_sigma_mm` = 20: must be from 0 to 10 mm (at most 10 % of stages.base_side_mm)"
        ]
    );
    let p = problems_of(&edited("spring_rate_sigma_pct = 5.0", "spring_rate_sigma_pct = -1.0"));
    assert!(p[0].starts_with("`tolerances.spring_rate_sigma_pct` = -1"), "{p:?}");
}
