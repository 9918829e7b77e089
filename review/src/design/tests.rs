//! The resolution rules: one value per quantity, as the module docs state them.

use super::*;

fn design(sets: &[&str]) -> Design {
    let o: Vec<sc::Override> = sets.iter().map(|s| s.parse().unwrap()).collect();
    Design::resolve(&Scenario::parse("", &o).unwrap()).unwrap()
}

#[test]
fn default_is_the_paper_baseline() {
    let d = Design::default_design();
    assert_eq!(d.stack.count, 8);
    assert_eq!(d.stack.count_rule, Rule::Given);
    // ARCHITECTURE.md: fuel per stage F L / c = 0.1175 kg.
    assert!((d.stack.fuel_mass_kg - 0.1175).abs() < 5e-5, "{}", d.stack.fuel_mass_kg);
    assert_eq!(d.propulsion.average_thrust_n, 0.64e-3);
    // Paper eq 27 / VALIDATION.md: GEO escape of the baseline needs 2695 m/s (0.2 %).
    let dv = d.mission.delta_v_target_m_s;
    assert!((dv - 2695.0).abs() < 0.002 * 2695.0, "{dv}");
    assert_eq!(d.stack.stage_height_m, 19.98e-3);
    assert_eq!(d.orbit.initial_radius_m, 42_164e3);
}

#[test]
fn duty_cycle_keeps_the_stage_impulse_and_stretches_its_life() {
    let full = design(&[]).stage_stack();
    let half = design(&["thruster.duty_cycle=0.5"]).stage_stack();
    assert_eq!(half.thrust, 0.5 * full.thrust);
    assert_eq!(half.lifetime, 2.0 * full.lifetime);
    assert_eq!(half.stage_impulse(), full.stage_impulse());
    assert_eq!(half.fuel_per_stage, full.fuel_per_stage);
}

#[test]
fn throttle_lowers_thrust_and_the_fuel_one_lifetime_burns() {
    let d = design(&["thruster.throttle=0.5"]);
    assert_eq!(d.propulsion.operating_thrust_n, 0.32e-3);
    let s = d.stage_stack();
    assert!((s.fuel_per_stage - s.fuel_burned_per_stage()).abs() < 1e-15);
    // The FMU's model is given the operating thrust, so it needs no throttle input to agree.
    assert_eq!(d.model_parameters().thrust, 0.32e-3);
}

#[test]
fn given_fuel_is_the_fuel_everywhere() {
    let d = design(&["stages.fuel_mass_kg=0.05"]);
    assert_eq!(d.stack.fuel_mass_kg, 0.05);
    assert_eq!(d.stage_stack().fuel_per_stage, 0.05);
    assert_eq!(d.model_parameters().stage_fuel_mass, 0.05);
    assert_eq!(d.stack_design().unwrap().stages[0].mass_kg, d.stack.dry_mass_kg + 0.05);
}

#[test]
fn auto_count_is_the_fewest_stages_that_reach_the_success_requirement() {
    // Paper Table 1 baseline to GEO escape: 8 stages reach the target at mean lifetimes but only
    // with probability 0.984 (tanks of one lifetime censor every longer one); the 0.99
    // requirement needs 9.
    let d = design(&["stages.count=\"auto\""]);
    let p = |n: u32| {
        let mut q = d.model_parameters();
        q.stage_count = n;
        crate::analysis::success::probability_at_start(&q)
    };
    assert_eq!(d.stack.count, 9);
    assert!(p(9) >= 0.99 && p(8) < 0.99, "{} {}", p(8), p(9));
    assert!(matches!(d.stack.count_rule, Rule::Computed(_)));
}

#[test]
fn auto_count_says_why_no_count_fits() {
    // 1 kg: three stages fit the mass (0.65 kg + PPU), the fourth does not, and three give too
    // little for the 5000 m/s asked.
    let e = Design::resolve(
        &Scenario::parse(
            "",
            &[
                "stages.count=\"auto\"".parse().unwrap(),
                "spacecraft.initial_mass_kg=1".parse().unwrap(),
                "mission.target=\"delta-v\"".parse().unwrap(),
                "mission.delta_v_m_s=5000".parse().unwrap(),
            ],
        )
        .unwrap(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("stages.count") && e.contains("over the spacecraft mass"), "{e}");
}

#[test]
fn auto_height_is_thesis_eq_3_41() {
    // Target performance: F L / c = 0.3759 kg of fuel per stage -> 43.91 mm (thesis Table 3.2).
    let d = design(&[
        "thruster.thrust_mn=2.56",
        "thruster.specific_impulse_s=2500",
        "stages.lifetime_h=1000",
        "stages.count=2",
        "stages.height_mm=\"auto\"",
    ]);
    assert!((d.stack.stage_height_m * 1e3 - 43.91).abs() < 0.01, "{}", d.stack.stage_height_m);
    let mj = d.stack_design().unwrap();
    assert_eq!(mj.stages[0].size_m[2], d.stack.stage_height_m);
}

#[test]
fn a_stack_heavier_than_the_spacecraft_is_named() {
    let o = ["stages.count=20".parse().unwrap()];
    let e = Design::resolve(&Scenario::parse("", &o).unwrap()).unwrap_err().to_string();
    assert!(
        e.contains(
            "`spacecraft.initial_mass_kg` = 4: must exceed the wet mass of the stages 4.3494 kg"
        ),
        "{e}"
    );
}

#[test]
fn an_unreachable_auto_count_says_what_the_most_stages_give() {
    let o = [
        "stages.count=\"auto\"".parse().unwrap(),
        "mission.target=\"delta-v\"".parse().unwrap(),
        "mission.delta_v_m_s=20000".parse().unwrap(),
    ];
    let e = Design::resolve(&Scenario::parse("", &o).unwrap()).unwrap_err().to_string();
    assert!(e.contains("reaches the mission Delta-V 20000.0 m/s with probability >= 0.99"), "{e}");
    // The most stages that fit (13 of 19.98 mm in 3 U with the PPU) and what stops the 14th.
    assert!(e.contains("the most that fit, 13,") && e.contains("14 stages are"), "{e}");
}

#[test]
fn an_orbit_inside_the_earth_is_refused() {
    for r_km in ["0.5", "100", "6400"] {
        let o = [format!("orbit.initial_radius_km={r_km}").parse().unwrap()];
        let e = Design::resolve(&Scenario::parse("", &o).unwrap()).unwrap_err().to_string();
        assert!(
            e.contains("`orbit.initial_radius_km`") && e.contains("at least 6478.137 km"),
            "{e}"
        );
    }
    // LEO at 500 km is a design.
    let o = ["orbit.initial_radius_km=6878".parse().unwrap()];
    assert!(Design::resolve(&Scenario::parse("", &o).unwrap()).is_ok());
}

#[test]
fn a_lifetime_spread_beyond_a_third_of_the_mean_is_refused() {
    let o = ["stages.lifetime_sigma_h=5000".parse().unwrap()];
    let e = Design::resolve(&Scenario::parse("", &o).unwrap()).unwrap_err().to_string();
    assert!(
        e.contains(
            "`stages.lifetime_sigma_h` = 5000: at most a third of stages.lifetime_h = 500 h"
        ) && e.contains("negative lifetimes are negligible"),
        "{e}"
    );
    // A third is the edge, and is a design.
    let o = ["stages.lifetime_sigma_h=166".parse().unwrap()];
    assert!(Design::resolve(&Scenario::parse("", &o).unwrap()).is_ok());
}

#[test]
fn an_orbit_faster_than_an_hour_is_refused_around_any_body() {
    // Not Earth's mu, so the Earth radius rule does not apply: a 1 km orbit around a 1e14
    // m^3/s^2 body goes round in 0.6 ms (the time-domain model would need ~1e11 steps a day).
    let o = ["orbit.mu_m3_s2=1e14".parse().unwrap(), "orbit.initial_radius_km=1".parse().unwrap()];
    let e = Design::resolve(&Scenario::parse("", &o).unwrap()).unwrap_err().to_string();
    assert!(
        e.contains("`orbit.initial_radius_km` = 1: a circular orbit of period at least 3600 s"),
        "{e}"
    );
    // The Moon's low orbit (~2 h) is a design.
    let o = [
        "orbit.mu_m3_s2=4.9048695e12".parse().unwrap(),
        "orbit.initial_radius_km=1837".parse().unwrap(),
    ];
    assert!(Design::resolve(&Scenario::parse("", &o).unwrap()).is_ok());
    // Inside the Earth only the Earth rule speaks (one problem, not two).
    let o = ["orbit.initial_radius_km=0.5".parse().unwrap()];
    let e = Design::resolve(&Scenario::parse("", &o).unwrap()).unwrap_err().to_string();
    assert!(e.starts_with("1 problem(s)"), "{e}");
}

#[test]
fn a_stack_without_springs_names_the_scenario_key() {
    // Zero springs resolve (the mission and the modes need none) but no stack model exists.
    let d = design(&["springs.per_interface=0"]);
    let e = d.stack_design().unwrap_err().to_string();
    assert!(e.contains("`springs.per_interface` = 0: 1..16 for the ejection"), "{e}");
}
