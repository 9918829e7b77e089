//! Published results reachable from the command line (issue 17): each test runs `stagesim` and
//! checks the published number within the tolerance of VALIDATION.md, or that the printed
//! explanation is there where stagesim's value differs from the publication.

use serde_json::Value;
use std::process::Command;

fn stagesim(args: &[&str]) -> (Value, String) {
    let out =
        Command::new(env!("CARGO_BIN_EXE_stagesim")).args(args).arg("--json").output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = Command::new(env!("CARGO_BIN_EXE_stagesim")).args(args).output().unwrap();
    (
        serde_json::from_slice(&out.stdout).unwrap(),
        String::from_utf8_lossy(&text.stdout).to_string(),
    )
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn thesis_vacuum_test_is_one_wire_and_reproduces_100_ms() {
    // VALIDATION.md: ~47 mOhm of lead/contact resistance gives ~100 ms, 3.9 J, 4.17 V (10 %).
    let (j, text) = stagesim(&["fuse", "--thesis-test"]);
    assert_eq!(j["circuit"]["wires"].as_array().unwrap().len(), 1);
    let o = &j["check"]["outcome"];
    let t = j["release"]["release_time_s"].as_f64().unwrap();
    assert!(rel(t, 0.100) < 0.10, "{t}");
    assert!(rel(o["energy"]["drawn_j"].as_f64().unwrap(), 3.9) < 0.10, "{o}");
    assert!(rel(o["final_capacitor_voltage_v"].as_f64().unwrap(), 4.17) < 0.01, "{o}");
    assert!(text.contains("published") && text.contains("only 3.44 J"), "{text}");
}

#[test]
fn energy_to_fuse_the_scenario_wire_is_eq_2_2s_1_151_j() {
    // VALIDATION.md: thesis eq 2.2, SS304 0.203 mm x 6.35 mm: 1.151 J (1 %); full melt ~1.8 J.
    let (j, text) = stagesim(&["fuse"]);
    let e = &j["wire_energy"];
    assert!(rel(e["sensible_eq_2_2_j"].as_f64().unwrap(), 1.151) < 0.01, "{e}");
    assert!(rel(e["full_melt_j"].as_f64().unwrap(), 1.8) < 0.05, "{e}");
    assert!(text.contains("thesis eq 2.2"), "{text}");
    // Charge time: ideal 13.0 min against the thesis' ~19 min, with the reason printed.
    assert!(rel(j["charge"]["time_s"].as_f64().unwrap() / 60.0, 13.0) < 0.01);
    assert!(text.contains("~68 %"), "{text}");
}

#[test]
fn reference_escape_time_at_any_thrust_reduction_factor() {
    // VALIDATION.md: thesis eq 4.47 at C = 1 / 0.6978 / 0.4323: 4300.4 / 6290.8 / 10 401.7 h
    // (0.2 %); 10 040 h is printed (a typo); C = 0.8: 5445.9 h against the guided 5537 h.
    let (j, text) = stagesim(&["escape", "--thrust-reduction", "0.5"]);
    let rows = j["reference"]["at_thrust_reduction"].as_array().unwrap();
    let at = |c: f64| rows.iter().find(|r| r["c"].as_f64() == Some(c)).unwrap();
    for (c, h) in [(1.0, 4300.4), (0.6978, 6290.8), (0.4323, 10_401.7), (0.8, 5445.9)] {
        let t = at(c)["escape_time_s"].as_f64().unwrap() / 3600.0;
        assert!(rel(t, h) < 0.002, "C = {c}: {t} h");
    }
    assert_eq!(at(0.4323)["published_h"].as_f64(), Some(10_040.0));
    assert!(at(0.5)["published_h"].is_null());
    assert!(text.contains("looks like a typo") && text.contains("LQR-guided"), "{text}");
}

#[test]
fn mujoco_ring_down_matches_the_chain_within_1_percent() {
    // VALIDATION.md: the stack's MuJoCo ring-down frequency matches the vibration crate within 1 %.
    let (j, text) = stagesim(&["modes", "--ring-down"]);
    let r = &j["ring_down"];
    assert!(r["rel_diff"].as_f64().unwrap().abs() < 0.01, "{r}");
    assert_eq!(r["vibration_hz"], j["first_mode_check"][0]["first_mode_hz"]);
    assert!(text.contains("MuJoCo ring-down of the modal model"), "{text}");
}

#[test]
fn hold_and_eject_342_h_and_the_chance_the_stage_lasts_it() {
    // VALIDATION.md: 5 stages, 1250 m/s, 100 h then zeta 0.75: 342 h (1 h) with the no-fuel
    // mass average (thesis eq 3.66); P(L >= 442 h) = 87.5 % where the thesis quotes 84 %.
    let (j, text) = stagesim(&[
        "--set",
        "mission.target=delta-v",
        "--set",
        "mission.delta_v_m_s=1250",
        "--set",
        "stages.count=5",
        "degrade",
        "--after-h",
        "100",
        "--thrust-factor",
        "0.75",
        "--samples",
        "20000",
    ]);
    let hold_h = j["decision"]["hold_time_s"].as_f64().unwrap() / 3600.0;
    assert!((hold_h - 342.0).abs() < 1.0, "{hold_h}");
    assert_eq!(j["hold_limited"], false);
    let p = j["probability_stage_lasts_hold"].as_f64().unwrap();
    assert!((p - 0.875).abs() < 0.002, "{p}");
    assert!(text.contains("84 %") && text.contains("87.5 %"), "{text}");
}

#[test]
fn lower_esr_fuses_faster_and_2_ohm_does_not_fuse() {
    // VALIDATION.md: the thesis test circuit without leads: 0.1 Ohm ~46 ms, 0.5 Ohm ~250 ms,
    // 2 Ohm does not fuse (10 %).
    let t = |esr: &str| {
        let (j, _) = stagesim(&["fuse", "--thesis-test", "--harness-mohm", "0", "--esr-mohm", esr]);
        j["release"]["release_time_s"].as_f64()
    };
    assert!(rel(t("100").unwrap(), 0.046) < 0.10);
    assert!(rel(t("500").unwrap(), 0.250) < 0.10);
    assert_eq!(t("2000"), None);
}

#[test]
fn paper_fig8_distribution_numbers_are_printed() {
    // VALIDATION.md: 5 stages, sigma_L 50 h, eqs 14-15 vs a Monte Carlo with each stage burning
    // the fuel of its actual firing time (1e6 samples): mean -0.8 % (0.1 pp), std -9 % (1 pp).
    let (j, text) = stagesim(&["mission", "--mc-samples", "1000000"]);
    let f8 = &j["mission"]["paper_fig8_five_stages"];
    assert_eq!(f8["stages"], 5);
    assert_eq!(f8["fuel_model"], "burned");
    let mean = 100.0 * f8["eq14_mean_error_fraction"].as_f64().unwrap();
    let std = 100.0 * f8["eq15_sigma_error_fraction"].as_f64().unwrap();
    assert!((mean + 0.8).abs() < 0.1, "mean error {mean} %");
    assert!((std + 9.0).abs() < 1.0, "std error {std} %");
    // The design's own stack: the Monte Carlo with its loaded fuel, beside the one definition.
    assert_eq!(j["mission"]["distribution"]["fuel_model"], "loaded");
    assert!(text.contains("paper Fig 8, 5 stages, burned fuel"), "{text}");
}

#[test]
fn where_the_equations_differ_from_the_papers_the_reason_is_printed() {
    // VALIDATION.md: the 8 -> 9 transition, no fuel: eq 7 (eq 3) 2524.9 m/s, exact 2535.0 m/s,
    // 10.0 m/s apart (0.5 m/s) against the paper's 9 m/s.
    let (j, text) = stagesim(&["mission"]);
    let x = &j["mission"]["transition_no_fuel"];
    assert_eq!(x["stages"], 8);
    assert!((x["eq3_m_s"].as_f64().unwrap() - 2524.9).abs() < 0.5, "{x}");
    assert!((x["eq1_m_s"].as_f64().unwrap() - 2535.0).abs() < 0.5, "{x}");
    assert!(text.contains("the paper quotes 9 m/s for its baseline's 8 -> 9"), "{text}");
    // tau with fuel at 3 km/s: eq 11 +2.1 % (0.1 pp) off the time-propagated ratio, not ~1 %.
    let (j, text) = stagesim(&[
        "--set",
        "mission.target=delta-v",
        "--set",
        "mission.delta_v_m_s=3000",
        "mission",
    ]);
    let ft = &j["mission"]["firing_time"];
    let err = 100.0 * (ft["tau_eq11"].as_f64().unwrap() / ft["tau_exact"].as_f64().unwrap() - 1.0);
    assert!((err - 2.1).abs() < 0.1, "{err}");
    assert!(text.contains("the paper's ~1 % (section IV) holds near"), "{text}");
    // Thesis Table 3.2 target mass: 1.11 kg from the equations against the printed 1.3 kg.
    let target = concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/3u-target.toml");
    let (j, text) = stagesim(&["--scenario", target, "mission"]);
    let m = j["mission"]["sizing"]["system_mass_eq3_40_kg"].as_f64().unwrap();
    assert!(rel(m, 1.11) < 0.005, "{m}");
    assert!(text.contains("thesis Table 3.2 prints 1.3 kg"), "{text}");
    // The material survey: the tin metric and the BeCu ranking.
    let (_, text) = stagesim(&["fuse", "--survey"]);
    assert!(text.contains("gives ~26") && text.contains("BeCu's resistance is lower"), "{text}");
}

#[test]
fn any_margins_table_5_column_and_either_end_of_table_11() {
    // Margins tables 5, 6, 8, 11: the default is 14 d / 85 % and table 11's low end (duty-cycle
    // margin 10 % = table 6's 5 + 0 + 5, power 10 % = table 8's 5 + 2 + 3, propellant 4 + 4 +
    // 1.5 = 9.5 % inside the 9-13 % range). Table 5's power/duty margin of the column is split
    // between fault detection and recovery (table 6) and the missed-thrust uncertainty (table 8),
    // 5 % each for 14 d / 85 %: so the 28 d / 85 % column (24 %) gives 12 % each, and at table
    // 11's high end (uploads 4 %) a duty-cycle margin of 21 %, power 17 %, propellant 18 %.
    let sum = |v: &Value| {
        v.as_array().unwrap().iter().map(|x| x["fraction"].as_f64().unwrap()).sum::<f64>()
    };
    let (j, _) = stagesim(&["mission"]);
    let m = &j["mission"]["margins"];
    assert!((sum(&m["duty_cycle_items"]) - 0.10).abs() < 1e-12, "{m}");
    assert!((sum(&m["power_items"]) - 0.10).abs() < 1e-12, "{m}");
    assert!((sum(&m["propellant_items"]) - 0.095).abs() < 1e-12, "{m}");
    assert!((m["duty_cycle"].as_f64().unwrap() - 0.90).abs() < 1e-12);
    assert!((m["power_margin"].as_f64().unwrap() - 0.10).abs() < 1e-12);
    let (j, text) = stagesim(&["mission", "--margins", "high", "--outage-days", "28"]);
    let m = &j["mission"]["margins"];
    assert_eq!(m["options"]["end"], "high");
    assert_eq!(m["options"]["outage"], "days28");
    assert!((sum(&m["duty_cycle_items"]) - 0.21).abs() < 1e-12, "{m}");
    assert!((m["duty_cycle"].as_f64().unwrap() - 0.79).abs() < 1e-12, "{m}");
    assert!((m["power_margin"].as_f64().unwrap() - 0.17).abs() < 1e-12, "{m}");
    assert!((m["propellant_items"][0]["fraction"].as_f64().unwrap() - 0.18).abs() < 1e-12, "{m}");
    assert!(text.contains("margin sub-elements") && text.contains("above the range"), "{text}");
    // 28 d at 100 % coverage: table 5 gives "> 50 %", applied as its lower bound and said so.
    let (j, text) = stagesim(&["mission", "--outage-days", "28", "--coverage-pct", "100"]);
    let m = &j["mission"]["margins"];
    assert_eq!(m["missed_thrust_power_or_duty_is_lower_bound"], true);
    assert!((m["power_margin"].as_f64().unwrap() - 0.30).abs() < 1e-12, "{m}");
    assert!(text.contains("power/duty > 50 %"), "{text}");
}

#[test]
fn staged_thrust_reduction_variants_and_why_none_reproduces_0_6978() {
    // VALIDATION.md: the physical |F| / c gives 0.5255, the component sum 0.5414 (0.024 kg of
    // propellant lacking), the full-thrust flow F / c 0.6959 only with 0.54 kg lacking: no
    // feasible reading reproduces the thesis' 0.6978, and escape says so.
    let (j, text) = stagesim(&["escape"]);
    let r = &j["reference"];
    let c = |k: &str| r[k]["c"].as_f64().unwrap();
    let short = |k: &str| r[k]["fuel_shortfall_kg"].as_f64().unwrap();
    assert!(rel(c("thrust_reduction_staged_physical"), 0.5255) < 1e-3, "{r}");
    assert_eq!(short("thrust_reduction_staged_physical"), 0.0);
    assert!(rel(c("thrust_reduction_staged_printed_eq_4_48"), 0.5414) < 1e-3, "{r}");
    assert!(rel(c("thrust_reduction_staged_full_thrust_flow"), 0.6959) < 1e-3, "{r}");
    assert!(short("thrust_reduction_staged_full_thrust_flow") > 0.5, "{r}");
    assert!(text.contains("no feasible reading reproduces 0.6978"), "{text}");
    assert!(text.contains("propellant the stages lack by escape"), "{text}");
}
