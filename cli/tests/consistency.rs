//! One scenario, one design: every command computes from the same resolved design, so each shared
//! quantity (effective thrust, stage count, Delta-V target and capability, success probability,
//! release time, first mode, stack mass and volume, escape time) has one value across `mission`,
//! `simulate`, `escape`, `fuse`, `modes`, `eject`, `degrade`, `scenario --check` and report.json,
//! on scenarios that used to disagree (issue 13). The FMU side is `cosim-tests/test_consistency.py`.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A scenario as command-line arguments (`--scenario FILE` and/or `--set` overrides).
struct Case {
    name: &'static str,
    args: Vec<String>,
}

fn sets(name: &'static str, s: &[&str]) -> Case {
    Case { name, args: s.iter().flat_map(|x| ["--set".to_string(), x.to_string()]).collect() }
}

#[test]
fn default_scenario() {
    check_case(&sets("default", &[]));
}

#[test]
fn target_scenario() {
    let target = repo().join("scenarios/3u-target.toml");
    check_case(&Case {
        name: "3u-target",
        args: vec!["--scenario".into(), target.display().to_string()],
    });
}

#[test]
fn throttle_half() {
    check_case(&sets("throttle 0.5", &["thruster.throttle=0.5", "stages.count=14"]));
}

#[test]
fn duty_cycle_half() {
    check_case(&sets("duty cycle 0.5", &["thruster.duty_cycle=0.5"]));
}

#[test]
fn series_topology() {
    check_case(&sets("series topology", &["staging.wire_topology=series"]));
}

#[test]
fn one_stage() {
    check_case(&sets("1 stage", &["stages.count=1"]));
}

#[test]
fn three_stages() {
    check_case(&sets("3 stages", &["stages.count=3"]));
}

#[test]
fn given_fuel() {
    check_case(&sets("fuel 0.05 kg", &["stages.fuel_mass_kg=0.05"]));
}

#[test]
fn twelve_kg_6u() {
    check_case(&sets(
        "12 kg 6U, Isp 3000 s",
        &[
            "spacecraft.initial_mass_kg=12",
            "spacecraft.volume_u=6",
            "thruster.specific_impulse_s=3000",
            "stages.count=auto",
        ],
    ));
}

#[test]
fn orbit_disabled() {
    check_case(&sets("orbit disabled", &["orbit.enabled=false"]));
}

/// Runs `stagesim <case> --json <args>`: `Ok(json)` or `Err(stderr)` when the command refused.
fn run(case: &Case, args: &[&str]) -> Result<Value, String> {
    let out = Command::new(env!("CARGO_BIN_EXE_stagesim"))
        .args(&case.args)
        .arg("--json")
        .args(args)
        .output()
        .expect("stagesim runs");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!stderr.contains("panicked"), "{}: `{}` panicked: {stderr}", case.name, args.join(" "));
    if !out.status.success() {
        assert!(stderr.contains("stagesim: error:"), "{}: unclear failure: {stderr}", case.name);
        return Err(stderr);
    }
    Ok(serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{}: `{}` printed no JSON: {e}", case.name, args.join(" "))))
}

fn num(v: &Value, pointer: &str) -> f64 {
    v.pointer(pointer).and_then(Value::as_f64).unwrap_or_else(|| panic!("no number at {pointer}"))
}

fn same(case: &Case, what: &str, a: f64, b: f64) {
    assert!(
        a == b || (a - b).abs() <= 1e-12 * a.abs().max(b.abs()),
        "{}: {what} differs: {a} vs {b}",
        case.name
    );
}

/// Runs every command on `case` and compares the shared quantities.
fn check_case(case: &Case) {
    {
        let design = run(case, &["scenario", "--check"]);
        let design = match design {
            Ok(d) => d["design"].clone(),
            Err(e) => panic!("{}: the scenario does not resolve: {e}", case.name),
        };
        let mission = run(case, &["mission"]).expect("mission")["mission"].clone();
        let n = num(&design, "/stack/count");
        let f_avg = num(&design, "/propulsion/average_thrust_n");
        let target = num(&design, "/mission/delta_v_target_m_s");

        // mission: the design's own stack, with the one thrust rule.
        same(case, "stage count (mission)", num(&mission, "/achieves/stages"), n);
        same(case, "average thrust (mission)", num(&mission, "/average_thrust_n"), f_avg);
        same(case, "Delta-V target (mission)", num(&mission, "/delta_v_target_m_s"), target);
        let cap = num(&mission, "/achieves/delta_v_capability_m_s");
        let p_success = num(&mission, "/success/probability");
        let wet = num(&design, "/stack/stage_wet_mass_kg");
        same(
            case,
            "stage wet mass (mission sizing)",
            num(&mission, "/sizing/stage_wet_mass_kg"),
            wet,
        );
        same(
            case,
            "stage height (mission sizing)",
            num(&mission, "/sizing/stage_height_m"),
            num(&design, "/stack/stage_height_m"),
        );

        // margins: the nominal column is the design's sizing when it builds the design's count
        // (the same stage height, given or eq 3.41).
        if let Some(m) = mission.get("margins").filter(|m| !m.is_null())
            && num(m, "/stages/0") == n
        {
            for (what, col, key) in [
                ("payload mass", "/payload_mass_kg/0", "/sizing/payload_mass_kg"),
                ("payload volume", "/payload_volume_u/0", "/sizing/payload_volume_u"),
            ] {
                same(case, &format!("{what} (margins nominal)"), num(m, col), num(&mission, key));
            }
        }

        // escape: the same average thrust, the design's stages.
        let esc = run(case, &["escape", "--staged"]).expect("escape");
        same(case, "average thrust (escape)", num(&esc, "/average_thrust_n"), f_avg);
        assert!(
            esc["staged"]["run"]["stages"].as_array().unwrap().len() as f64 <= n,
            "{}: escape flew more stages than the design has",
            case.name
        );

        // degrade: the same stack and target.
        if n >= 2.0 {
            let dg = run(
                case,
                &["degrade", "--after-h", "10", "--thrust-factor", "0.8", "--samples", "2000"],
            )
            .expect("degrade");
            same(case, "Delta-V target (degrade)", num(&dg, "/delta_v_target_m_s"), target);
            same(case, "stage count (degrade)", num(&dg, "/stack/stages"), n);
            same(case, "average thrust (degrade)", num(&dg, "/stack/thrust_n"), f_avg);
        }

        // fuse, simulate (the FMU's model) and eject: one release circuit, one release time.
        let fuse = run(case, &["fuse"]).expect("fuse");
        let releases = fuse["release"]["releases"].as_bool().unwrap();
        let sim = run(case, &["simulate", "--step-h", "0.1"]);
        let eject = run(case, &["eject", "--no-cross-check"]);
        if releases {
            let t = num(&fuse, "/release/release_time_s");
            let sim = sim.as_ref().unwrap_or_else(|e| panic!("{}: simulate: {e}", case.name));
            same(case, "release time (simulate fuseTime)", num(sim, "/fuse_time_s"), t);
            let ej = eject.as_ref().unwrap_or_else(|e| panic!("{}: eject: {e}", case.name));
            let times: Vec<f64> = ej["release"]["times_s"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            same(case, "release time (eject)", times.iter().copied().fold(0.0, f64::max), t);
            same(case, "stage wet mass (eject)", num(ej, "/ejections/0/result/stage_mass_kg"), wet);

            // The FMU's model: same thrust, count, target, success probability and capability.
            same(case, "average thrust (simulate at t = 0)", num(sim, "/initial/thrust_n"), f_avg);
            same(case, "Delta-V target (simulate)", num(sim, "/delta_v_target_m_s"), target);
            same(
                case,
                "success probability (simulate at t = 0)",
                num(sim, "/initial/success_probability"),
                p_success,
            );
            same(
                case,
                "Delta-V capability (simulate at t = 0)",
                num(sim, "/initial/delta_v_capacity_m_s"),
                cap,
            );
            let params = sim["fmu_parameters"].as_object().unwrap();
            same(case, "stage.count (FMU parameters)", params["stage.count"].as_f64().unwrap(), n);
            same(
                case,
                "mission.deltaVTarget (FMU parameters)",
                params["mission.deltaVTarget"].as_f64().unwrap(),
                target,
            );
            let duty = num(&design, "/propulsion/duty_cycle");
            same(
                case,
                "thruster.thrust x dutyCycle (FMU parameters)",
                params["thruster.thrust"].as_f64().unwrap() * duty,
                f_avg,
            );

            // A stack that is spent without an orbit delivers exactly its capability.
            if sim["ending"] == "stages-spent" {
                let dv = num(sim, "/last/delta_v_m_s");
                assert!(
                    (dv - cap).abs() <= 1e-9 * cap,
                    "{}: spent stack gave {dv} m/s, capability {cap}",
                    case.name
                );
            }
            // Escape: the trajectory propagation and the FMU's model escape together; the model
            // adds a charge-and-fuse coast at each staging event, thrust off.
            if let (Some(t_model), Some(t_escape)) =
                (sim["escape_time_s"].as_f64(), esc["staged"]["escape_time_s"].as_f64())
            {
                let coasts = num(sim, "/last/stages_ejected") * (3600.0 + num(sim, "/fuse_time_s"));
                assert!(
                    t_model >= t_escape - 360.0 && t_model <= t_escape + coasts + 360.0,
                    "{}: escape at {t_model} s in the model, {t_escape} s in the propagation",
                    case.name
                );
            }
        } else {
            // No release time anywhere: the model and the ejection refuse with the reason.
            assert!(fuse["release"]["why_not"].as_str().is_some(), "{}: no reason", case.name);
            let e = eject.expect_err("eject of a stage that is not released");
            assert!(e.contains("wire"), "{}: {e}", case.name);
            let e = sim.expect_err("the FMU's model of a stage that is not released");
            assert!(e.contains("wire") || e.contains("fuse"), "{}: {e}", case.name);
        }

        // modes: the design's stack and bus.
        let modes = run(case, &["modes", "--ring-down"]).expect("modes");
        same(case, "stage count (modes)", num(&modes, "/inputs/stages"), n);
        same(case, "stage mass (modes)", num(&modes, "/inputs/stage_mass_kg"), wet);
        same(
            case,
            "bus mass (modes)",
            num(&modes, "/inputs/bus_mass_kg"),
            num(&design, "/stack/bus_mass_kg"),
        );

        // report.json: the same typed results the commands print, and checks that quote them.
        let dir = std::env::temp_dir().join(format!(
            "stagesim-consistency-{}-{}",
            case.name.replace([' ', ','], "_"),
            std::process::id()
        ));
        run(case, &["report", "--quick", "--out", dir.to_str().unwrap()]).expect("report");
        let report: Value =
            serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap();
        let r = &report["review"];
        assert_eq!(r["design"], design, "{}: report design", case.name);
        assert_eq!(r["sections"]["mission"]["ran"], mission, "{}: report mission", case.name);
        assert_eq!(r["sections"]["modes"]["ran"], modes, "{}: report modes", case.name);
        assert_eq!(r["sections"]["escape"]["ran"], esc, "{}: report escape", case.name);
        assert_eq!(
            r["sections"]["fuse"]["ran"]["release"], fuse["release"],
            "{}: report release",
            case.name
        );
        let check = |id: &str| -> Value {
            r["checks"]
                .as_array()
                .unwrap()
                .iter()
                .find(|c| c["id"] == id)
                .cloned()
                .unwrap_or_else(|| panic!("{}: no check {id}", case.name))
        };
        same(
            case,
            "success probability (report check)",
            num(&check("success-probability"), "/value"),
            p_success,
        );
        // The row judges what flies: stage 1 alone when the capacitor releases no stage.
        let flown = mission
            .pointer("/achieves/delta_v_without_release_m_s")
            .and_then(Value::as_f64)
            .unwrap_or(cap);
        same(
            case,
            "Delta-V flown (report check)",
            num(&check("delta-v-capability"), "/value"),
            flown,
        );
        same(
            case,
            "Delta-V target (report check)",
            num(&check("delta-v-capability"), "/limit"),
            target,
        );
        same(
            case,
            "stack volume (report check)",
            num(&check("stack-volume"), "/value"),
            num(&mission, "/sizing/system_volume_u"),
        );
        let fixed = modes["first_mode_check"][0]["first_mode_hz"].as_f64();
        assert_eq!(check("first-mode-fixed")["value"].as_f64(), fixed, "{}: first mode", case.name);
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// A given tank below what a lifetime burns (0.05 kg against F L / c = 0.1175 kg) limits each
/// stage: the exact count, the exact firing sequence and the margins all fly that tank, and the
/// text says the paper's closed forms overstate the stack.
#[test]
fn a_tank_that_runs_dry_is_flown_as_loaded_everywhere() {
    let case = sets("fuel 0.05 kg", &["stages.fuel_mass_kg=0.05"]);
    let m = run(&case, &["mission"]).unwrap()["mission"].clone();
    assert_eq!(m["sizing"]["tank_limits_stage"], true);
    let burn = num(&m, "/sizing/fuel_burned_per_lifetime_kg");
    assert!((burn - 0.64e-3 * 500.0 * 3600.0 / (1000.0 * 9.80665)).abs() < 1e-12, "{burn}");
    // The exact sequence fires as many stages as the exact count, each until its tank is dry:
    // 0.05 kg at F / c.
    let times = m["firing_time"]["stage_times_exact_s"].as_array().unwrap();
    assert_eq!(times.len() as f64, num(&m, "/needs/stages_exact"));
    let dry_after = 0.05 * 1000.0 * 9.80665 / 0.64e-3;
    for t in &times[..times.len() - 1] {
        assert!((t.as_f64().unwrap() - dry_after).abs() < 1e-6 * dry_after, "{t} vs {dry_after}");
    }
    let all = num(&m, "/achieves/firing_time_all_stages_s");
    assert!((all - 8.0 * dry_after).abs() < 1e-6 * all, "all stages fire {all} s");
    assert_eq!(m["margins"]["fuel_per_stage_kg"][0], 0.05);
    assert_eq!(m["margins"]["fuel_per_stage_kg"][1], 0.05);

    let out = Command::new(env!("CARGO_BIN_EXE_stagesim"))
        .args(&case.args)
        .arg("mission")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("runs dry at 42.6 % of its lifetime"), "{text}");
    // The closed forms fly the same tank: paper eq 7 now asks about as many stages as the exact
    // count (it used to take the impulse F L and ask 8 of the 16).
    let (eq7, exact) = (num(&m, "/needs/stages_eq7"), num(&m, "/needs/stages_exact"));
    assert!((eq7 - exact).abs() <= 1.0, "eq 7 {eq7} vs exact {exact}");
    let margined = num(&m, "/margins/stages/1");
    assert!(margined >= eq7, "margins ask {margined} stages, eq 7 {eq7}");

    let d = run(&sets("default", &[]), &["mission"]).unwrap();
    assert_eq!(d["mission"]["sizing"]["tank_limits_stage"], false);
}

/// The success probability is the exact law of the loaded stages, every stage counted (a single
/// stage has a spread too); the mission's seeded Monte Carlo of the same stages, an independent
/// computation, agrees within its standard error, in probability, mean and spread. The Delta-V
/// cutoff at `Phi(sigmas)` is that law's quantile, so the Monte Carlo's share above it is
/// `Phi(sigmas)`.
#[test]
fn the_success_probability_is_the_monte_carlos_of_the_loaded_stages() {
    for (name, s) in [("1 stage", &["stages.count=1"][..]), ("default", &[][..])] {
        let case = sets(name, s);
        let m = run(&case, &["mission"]).unwrap()["mission"].clone();
        let (p, err) =
            (num(&m, "/success/probability"), num(&m, "/success/probability_error_estimate"));
        let (q, se) = (
            num(&m, "/distribution/monte_carlo_probability"),
            num(&m, "/distribution/monte_carlo_standard_error"),
        );
        assert!(
            (p - q).abs() <= 4.0 * se + err + 1e-9,
            "{name}: exact {p} vs Monte Carlo {q} +- {se}"
        );
        let (mean, sigma) =
            (num(&m, "/success/delta_v_mean_m_s"), num(&m, "/success/delta_v_sigma_m_s"));
        let (mc_mean, mc_sigma) = (
            num(&m, "/distribution/monte_carlo_mean_m_s"),
            num(&m, "/distribution/monte_carlo_sigma_m_s"),
        );
        let n = num(&m, "/distribution/samples");
        assert!(
            (mean - mc_mean).abs() <= 4.0 * sigma / n.sqrt(),
            "{name}: mean {mean} vs {mc_mean}"
        );
        assert!((sigma / mc_sigma - 1.0).abs() < 0.01, "{name}: sigma {sigma} vs {mc_sigma}");
        assert!(sigma > 0.0, "{name}: a single stage has a spread too");
    }
}

/// `scenario --check` says what a valid design already shows it will fail: a stack over the
/// spacecraft volume (14 stages at throttle 0.5 are 0.102 U over), a series string that cannot
/// release; for the baseline its success probability, its wire load and its capacitor's peak
/// current. `"auto"` sizes only to a stack that fits, so there it is
/// refused, naming what binds.
#[test]
fn scenario_check_names_what_the_design_will_fail() {
    let findings = |case: &Case| {
        run(case, &["scenario", "--check"]).unwrap()["findings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().to_string())
            .collect::<Vec<_>>()
    };
    let f = findings(&sets("throttle 0.5", &["thruster.throttle=0.5", "stages.count=14"]));
    assert!(f.iter().any(|x| x.contains("over the spacecraft volume")), "{f:?}");
    let e = run(
        &sets("throttle 0.5", &["thruster.throttle=0.5", "stages.count=auto"]),
        &["scenario", "--check"],
    )
    .unwrap_err();
    assert!(e.contains("stages.count") && e.contains("over the spacecraft volume"), "{e}");
    let f = findings(&sets("series", &["staging.wire_topology=series"]));
    assert!(f.iter().any(|x| x.contains("series string")), "{f:?}");
    // The baseline: what its quick analyses already show the review will fail.
    let f = findings(&sets("default", &[]));
    let fails = ["the success check", "the wire-load check", "the capacitor-current check"];
    assert_eq!(f.len(), fails.len(), "{f:?}");
    for (x, check) in f.iter().zip(fails) {
        assert!(x.contains(check), "{x} should name {check}");
    }
}
