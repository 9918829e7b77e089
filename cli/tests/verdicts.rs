//! Issue 14, "verdicts a reviewer can sign": each item seen on the shipped binary, as a regression
//! test on the `stagesim` binary (`--set` overrides, `--json`, exit status and stderr).

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::Instant;

/// Runs `stagesim ARGS` (with `--set` overrides among them).
fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_stagesim")).args(args).output().expect("stagesim runs")
}

/// `--set` pairs for each override.
fn with_sets<'a>(sets: &[&'a str], args: &[&'a str]) -> Vec<&'a str> {
    let mut v = Vec::new();
    for s in sets {
        v.extend(["--set", s]);
    }
    v.extend_from_slice(args);
    v
}

/// Runs and parses the JSON on stdout; the command must succeed.
fn json(sets: &[&str], args: &[&str]) -> Value {
    let mut a = with_sets(sets, args);
    a.push("--json");
    let out = run(&a);
    assert!(
        out.status.success(),
        "stagesim {a:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// Runs; the command must fail with a clear error, returned.
fn error(sets: &[&str], args: &[&str]) -> String {
    let a = with_sets(sets, args);
    let out = run(&a);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        !out.status.success(),
        "stagesim {a:?} succeeded:\n{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(err.starts_with("stagesim: error:"), "unclear error: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

/// Runs; the command must succeed; its stdout (the table).
fn table(sets: &[&str], args: &[&str]) -> String {
    let a = with_sets(sets, args);
    let out = run(&a);
    assert!(
        out.status.success(),
        "stagesim {a:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).to_string()
}

/// A fresh temporary folder.
fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stagesim-verdicts-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// `report --quick --out dir` with `args` before it; the report must be written. Its report.json.
fn report(dir: &Path, args: &[&str]) -> Value {
    let mut a: Vec<&str> = args.to_vec();
    let d = dir.to_str().unwrap();
    a.extend(["--out", d, "report", "--quick"]);
    let out = run(&a);
    assert!(out.status.success(), "report failed:\n{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap()
}

/// The checks of `id` in a report.json.
fn check<'a>(r: &'a Value, id: &str) -> &'a Value {
    r["review"]["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == id)
        .unwrap_or_else(|| panic!("no check {id}"))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

const H: f64 = 3600.0;

// ---- degraded stage ----

const DEGRADE: [&str; 7] =
    ["degrade", "--after-h", "100", "--thrust-factor", "0.75", "--samples", "20000"];

#[test]
fn degrade_flies_the_hold_the_stage_can_deliver() {
    // Eq 22 asks ~1508 h; the stage has 400 h left. The Monte Carlo once flew all 1508 h
    // (P = 99.9 %); held to end of life the same model gives about 0.5 %.
    let r = json(&[], &DEGRADE);
    assert!((f(&r["decision"]["hold_time_s"]) / H - 1508.0).abs() < 5.0, "{}", r["decision"]);
    assert_eq!(f(&r["max_hold_s"]), 400.0 * H);
    assert_eq!(f(&r["hold_flown_s"]), 400.0 * H);
    assert_eq!(r["hold_limited"], true);
    let p = f(&r["monte_carlo"]["hold"]["success_probability"]);
    assert!(p > 0.001 && p < 0.02, "hold-and-eject success {p}");
    // The longest hold allowed changes what is flown, and so the result.
    let mut a = DEGRADE.to_vec();
    a.extend(["--max-hold-h", "10"]);
    let short = json(&[], &a);
    assert_eq!(f(&short["hold_flown_s"]), 10.0 * H);
    let mut a = DEGRADE.to_vec();
    a.extend(["--max-hold-h", "400"]);
    let long = json(&[], &a);
    assert_eq!(f(&long["hold_flown_s"]), 400.0 * H);
    let mean = |v: &Value| f(&v["monte_carlo"]["hold"]["summary"]["mean_m_s"]);
    assert!(mean(&long) > mean(&short) + 50.0, "{} vs {}", mean(&long), mean(&short));
}

#[test]
fn degrade_never_holds_a_negative_time() {
    // A 500 m/s target: eq 22 goes far negative (-3573 h was printed); nothing to hold.
    let mut a = DEGRADE.to_vec();
    a.extend(["--target", "500"]);
    let r = json(&[], &a);
    assert!(f(&r["hold_flown_s"]) >= 0.0, "{}", r["hold_flown_s"]);
    let t = table(&[], &a);
    for row in ["hold time t_n^+ asked", "hold flown (Monte Carlo)"] {
        let line = t.lines().find(|l| l.contains(row)).unwrap();
        assert!(!line.contains('-'), "{line}");
    }
}

#[test]
fn degrade_refuses_a_drop_past_the_stage_life_and_the_last_stage() {
    let mut a = DEGRADE.to_vec();
    a[2] = "600";
    let e = error(&[], &a);
    assert!(e.contains("time before the drop (h) = 600") && e.contains("500 h"), "{e}");
    // A 50 h lifetime degraded "after 100 h" was accepted.
    let e = error(&["stages.lifetime_h=50", "stages.lifetime_sigma_h=5"], &DEGRADE);
    assert!(e.contains("time before the drop (h) = 100") && e.contains("50 h"), "{e}");
    // One stage: nothing after it to decide for (it gave 2695 m/s with std 0).
    let mut a = DEGRADE.to_vec();
    a.extend(["--stages", "1"]);
    let e = error(&[], &a);
    assert!(e.contains("a stage before the last"), "{e}");
}

// ---- fuse ----

#[test]
fn a_series_string_does_not_release_the_stage() {
    let r = json(&["staging.wire_topology=series"], &["fuse"]);
    assert_eq!(r["release"]["releases"], false);
    let why = r["release"]["why_not"].as_str().unwrap();
    assert!(why.contains("series string of 2 wires"), "{why}");
    let dir = temp("series");
    let rep = report(&dir, &["--set", "staging.wire_topology=series"]);
    assert_eq!(check(&rep, "release")["verdict"], "FAIL");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_tiny_capacitor_says_does_not_fuse_at_once() {
    // 1 uF took 58 s to say "does not fuse".
    let started = Instant::now();
    let r = json(&["staging.capacitance_f=1e-6"], &["fuse"]);
    let s = started.elapsed().as_secs_f64();
    assert!(s < 2.0, "fuse took {s} s");
    assert_eq!(r["release"]["releases"], false);
    assert_eq!(r["check"]["outcome"]["status"], "not-fused");
    let ended = &r["check"]["outcome"]["ended"]["energy-exhausted"];
    assert!(f(&ended["remaining_j"]) < f(&ended["needed_j"]), "{ended}");
    let why = r["release"]["why_not"].as_str().unwrap();
    assert!(why.contains("cannot melt any wire"), "{why}");
}

// ---- report ----

#[test]
fn a_quick_report_says_so_and_resolves_no_statistical_check() {
    let dir = temp("quick");
    let r = report(&dir, &[]);
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("Quick run"), "the page does not say it is a quick run");
    for id in ["tip-off-p99", "clearance-p01", "recontact"] {
        let c = check(&r, id);
        let v = c["verdict"].as_str().unwrap();
        let text = c["value_text"].as_str().unwrap();
        assert!(v == "WARN" || v == "FAIL", "{id}: {v} on 16 runs");
        if v == "WARN" {
            assert!(text.contains("not resolved"), "{id}: {text}");
        }
        assert!(text.contains("quick run"), "{id}: {text}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn one_stage_has_no_free_free_mode_to_judge() {
    let dir = temp("onestage");
    let r = report(&dir, &["--set", "stages.count=1"]);
    let c = check(&r, "first-mode-free");
    assert_eq!(c["verdict"], "N/A", "{c}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_report_shows_only_this_runs_figures() {
    let dir = temp("stale");
    report(&dir, &[]);
    let planted = dir.join("mission").join("old.png");
    std::fs::write(&planted, b"an earlier design's figure").unwrap();
    let r = report(&dir, &["--set", "stages.count=2"]);
    // The report removes only what it wrote: a file of the user's stays, and the page does not
    // show it.
    assert!(planted.exists(), "the report deleted a file it did not write");
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(!html.contains("old.png"));
    for (key, s) in r["sections"].as_object().unwrap() {
        for fig in s["figures"].as_array().unwrap() {
            assert!(dir.join(fig.as_str().unwrap()).is_file(), "{key}: {fig} missing");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_reproduce_lines_name_the_scenario_file_and_the_overrides() {
    let dir = temp("reproduce");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("my.toml");
    std::fs::write(&file, "[stages]\ncount = 6\n").unwrap();
    let out = dir.join("rev");
    let r = report(&out, &["--scenario", file.to_str().unwrap(), "--set", "thruster.throttle=0.9"]);
    let want = format!("--scenario {}", file.display());
    for (key, s) in r["sections"].as_object().unwrap() {
        let cmd = s["command"].as_str().unwrap();
        assert!(cmd.contains(&want), "{key}: {cmd}");
        assert!(cmd.contains("--set thruster.throttle=0.9"), "{key}: {cmd}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

// ---- outputs that said something false ----

#[test]
fn a_staged_escape_that_does_not_escape_has_no_escape_time() {
    let r = json(&["stages.count=2"], &["escape", "--staged"]);
    assert_eq!(r["staged"]["escaped"], false);
    assert!(r["staged"]["escape_time_s"].is_null(), "{}", r["staged"]["escape_time_s"]);
    assert_eq!(r["unstaged"]["escaped"], true);
    assert!(r["unstaged"]["escape_time_s"].is_f64());
}

#[test]
fn simulate_says_the_time_limit_ended_the_run() {
    let r = json(&[], &["simulate", "--max-days", "10"]);
    assert_eq!(r["ending"], "time-limit");
    let t = table(&[], &["simulate", "--max-days", "10"]);
    assert!(t.lines().next().unwrap().contains("ended by time limit reached"), "{t}");
}

#[test]
fn mission_labels_no_rocket_equation_sum_as_time_propagated() {
    let t = table(&[], &["mission"]);
    assert!(!t.contains("time-propagated"), "{t}");
    assert!(t.contains("firing time staged, exact rocket equation per stage"));
}

#[test]
fn a_paper_figure_that_does_not_apply_is_skipped_with_a_note() {
    // Five stages of 5 mN stages weigh more than the spacecraft: paper Fig 8 cannot be drawn.
    let sets = ["thruster.thrust_mn=5", "stages.count=2"];
    let dir = temp("fig8");
    let d = dir.to_str().unwrap();
    let out = run(&with_sets(&sets, &["--out", d, "mission"]));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "mission --out failed: {err}");
    assert!(err.contains("note: paper Fig 8") && err.contains("skipped"), "{err}");
    assert!(!dir.join("paper_fig8_delta_v_density.png").exists());
    assert!(dir.join("paper_fig5_stages_required.png").is_file());
    let rep = report(&dir.join("report"), &["--set", sets[0], "--set", sets[1]]);
    let notes = rep["figure_notes"].as_array().unwrap();
    assert!(notes.iter().any(|n| n.as_str().unwrap().contains("paper Fig 8")), "{notes:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

// ---- inputs refused or bounded ----

#[test]
fn a_lifetime_spread_like_the_mean_is_refused_and_no_cutoff_goes_negative() {
    let e = error(&["stages.lifetime_sigma_h=5000"], &["mission"]);
    assert!(
        e.contains("`stages.lifetime_sigma_h` = 5000")
            && e.contains("a third of stages.lifetime_h"),
        "{e}"
    );
    // At the edge, with 6 sigmas and two stages, the normal model's mean - 6 sigma was below
    // zero; the exact law (lifetimes truncated at zero) puts its Phi(6) quantile just above it.
    let sets = ["stages.lifetime_sigma_h=166", "mission.success_sigmas=6", "stages.count=2"];
    let r = json(&sets, &["mission"]);
    let cut = &r["mission"]["success"]["cutoff_delta_v_m_s"];
    assert!(cut.is_null() || (0.0..50.0).contains(&f(cut)), "{}", r["mission"]["success"]);
    let t = table(&sets, &["mission"]);
    let row = t.lines().find(|l| l.contains("Delta-V reached at 6 sigma")).unwrap();
    assert!(!row.contains(" -"), "{row}");
    // The default keeps its cutoff.
    let r = json(&[], &["mission"]);
    assert!(f(&r["mission"]["success"]["cutoff_delta_v_m_s"]) > 0.0);
}

#[test]
fn three_mechanisms_run_through_every_analysis() {
    let sets = ["staging.mechanisms_per_stage=3"];
    let fuse = json(&sets, &["fuse"]);
    assert_eq!(fuse["circuit"]["wires"].as_array().unwrap().len(), 3);
    assert_eq!(fuse["release"]["releases"], true);
    let eject = json(&sets, &["eject", "--no-cross-check"]);
    assert_eq!(eject["release"]["times_s"].as_array().unwrap().len(), 3);
    assert!(f(&eject["ejections"][0]["result"]["separation_velocity_m_s"]) > 0.0);
    let modes = json(&sets, &["modes"]);
    assert_eq!(modes["inputs"]["interface"]["mechanisms"], 3);
    // 3 wires are stiffer than the default 2: k = N A E / L.
    let two = json(&[], &["modes"]);
    let first = |m: &Value| f(&m["first_mode_check"][0]["first_mode_hz"]);
    assert!(first(&modes) > first(&two));
    json(&sets, &["study", "--runs", "4"]);
    // The scenario says what is supported.
    let text = table(&[], &["scenario", "--print-default"]);
    let line = text.lines().find(|l| l.starts_with("mechanisms_per_stage")).unwrap();
    assert!(line.contains("1 to 16") && !line.contains("2 or 4 (thesis"), "{line}");
}

#[test]
fn mission_offers_the_exact_count_when_eq7_does_not_fit() {
    // LEO escape from 500 km on 3.2 U: ceil(eq 7) = 16 stages are 0.3 U too tall, 14 fit.
    let sets = ["orbit.initial_radius_km=6878", "spacecraft.volume_u=3.2"];
    let r = json(&sets, &["mission"]);
    let n = &r["mission"]["needs"];
    assert_eq!((n["stages_eq7"].as_u64(), n["stages_exact"].as_u64()), (Some(16), Some(14)));
    assert_eq!(n["fits_eq7"]["fits"], false);
    assert_eq!(n["fits_exact"]["fits"], true);
    assert!(f(&n["fits_eq7"]["payload_volume_u"]) < 0.0);
    let t = table(&sets, &["mission"]);
    assert!(
        t.contains("paper eq 7 asks 16 stages, which do not fit")
            && t.contains("the exact count 14 fits")
            && t.contains("--set stages.count=14"),
        "{t}"
    );
    // "auto" sizes to the success requirement: the 14 that fit reach the target with
    // probability 0.09 only (tanks of one lifetime), so it refuses, naming what binds.
    let e = error(&[sets[0], sets[1], "stages.count=\"auto\""], &["mission"]);
    assert!(e.contains("the most that fit, 14, reach it with probability 0.08"), "{e}");
    assert!(e.contains("15 stages are") && e.contains("over the spacecraft volume"), "{e}");
}

#[test]
fn work_limits_are_clear_errors_not_hangs() {
    let started = Instant::now();
    // An orbit around a dense body faster than an hour (not Earth's mu: the radius rule is
    // Earth's) would cost ~1e11 integrator steps a day.
    let e = error(&["orbit.mu_m3_s2=1e14", "orbit.initial_radius_km=1"], &["simulate"]);
    assert!(e.contains("period at least 3600 s"), "{e}");
    // A fine 1-D fuse model over a long limit on a capacitor that never drains.
    let e = error(
        &["staging.esr_ohm=2", "staging.capacitance_f=100"],
        &["fuse", "--model", "1d", "--cells", "2000", "--time-limit-s", "1000"],
    );
    assert!(e.contains("work limit of 100000000 cell updates"), "{e}");
    // Too many communication steps.
    let e = error(&[], &["simulate", "--step-h", "0.0001", "--max-days", "1000"]);
    assert!(e.contains("at most 5000000 steps per run"), "{e}");
    let s = started.elapsed().as_secs_f64();
    assert!(s < 60.0, "the refusals took {s} s");
}

#[test]
fn a_slow_spiral_writes_a_bounded_trajectory() {
    // From 500 km at a 0.2 duty cycle the spiral makes ~9000 revolutions; the plot step of 1/90
    // of the period wrote ~810 000 rows (a slower design: 1.8 GB in 28 s). Now at most 100 000.
    let dir = temp("spiral");
    let d = dir.to_str().unwrap();
    let sets = ["orbit.initial_radius_km=6878", "thruster.duty_cycle=0.2"];
    let started = Instant::now();
    table(&sets, &["--out", d, "escape"]);
    assert!(started.elapsed().as_secs_f64() < 20.0, "{:?}", started.elapsed());
    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let rows = csv.lines().count() - 1;
    assert!((10_000..=100_001).contains(&rows), "{rows} rows");
    // The last row is the end of the run (escape: specific energy >= 0).
    let last: Vec<&str> = csv.lines().last().unwrap().split(',').collect();
    assert!(last[9].parse::<f64>().unwrap() >= -1e-6, "{last:?}");
    assert!(dir.join("escape_spiral.png").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_interface_without_springs_cannot_be_ejected_and_says_why() {
    // It failed with "missing tendon named `spring_1_a`".
    let e = error(&["springs.per_interface=0"], &["eject", "--no-cross-check"]);
    assert!(e.contains("nothing pushes a released stage away"), "{e}");
    // The analyses that need no springs still run.
    json(&["springs.per_interface=0"], &["modes"]);
}

/// A negative or zero step is refused by the flag's name and unit (`--step-h -1` used to be
/// clap's "unexpected argument '-1'", `--step-h=-1` a converted "-3600 s").
#[test]
fn simulate_names_a_bad_step_or_limit_flag() {
    for (args, says) in [
        (&["simulate", "--step-h", "-1"][..], "--step-h = -1: must be a finite number > 0 h"),
        (&["simulate", "--step-h=0"][..], "--step-h = 0"),
        (&["simulate", "--max-days", "-2"][..], "--max-days = -2"),
    ] {
        let e = error(&[], args);
        assert!(e.contains(says), "{args:?}: {e}");
    }
}

// ---- issue 21: checks a design can be signed on ----

/// The ids of the FAIL rows of a report.json.
fn failing(r: &Value) -> Vec<String> {
    r["review"]["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["verdict"] == "FAIL")
        .map(|c| c["id"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn a_capacitor_that_cannot_fly_fails_its_rows() {
    // Seen: 100 F charged to 8 V with 2 mOhm passed every row (1428 A peak, a part rated 5.4 V).
    let dir = temp("bigcap");
    let sets = [
        "--set",
        "staging.capacitance_f=100",
        "--set",
        "staging.charge_voltage_v=8",
        "--set",
        "staging.esr_ohm=0.002",
    ];
    let r = report(&dir, &sets);
    let fails = failing(&r);
    assert!(fails.contains(&"capacitor-voltage".to_string()), "{fails:?}");
    assert_eq!(check(&r, "capacitor-voltage")["limit"], 0.9 * 5.4);
    // The family's part for 100 F / 5.4 V weighs C V^2 / 2 / (2.4 Wh/kg) = 0.169 kg, and the
    // propulsion system carries it.
    let sz = &r["review"]["sections"]["mission"]["ran"]["sizing"];
    assert!((f(&sz["release_capacitor_mass_kg"]) - 0.16875).abs() < 1e-4, "{sz}");
    assert!(
        (f(&sz["system_mass_kg"]) - f(&sz["system_mass_eq3_40_kg"]) - 0.16875).abs() < 1e-4,
        "{sz}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_thesis_test_capacitor_passes_the_electronics_checks() {
    // Thesis 2.4.1: the 4 F / 5.4 V part at 4.4 V into one SS304 wire through 47 mOhm of leads:
    // 11.3 A peak over ~99 ms, within the 12 A the datasheet convention gives at that pulse.
    let dir = temp("thesiscap");
    let sets = [
        "--set",
        "staging.mechanisms_per_stage=1",
        "--set",
        "staging.harness_resistance_ohm=0.047",
    ];
    let r = report(&dir, &sets);
    for id in ["release", "capacitor-voltage", "capacitor-current", "capacitor-recharge"] {
        assert_eq!(check(&r, id)["verdict"], "PASS", "{}", check(&r, id));
    }
    let i = check(&r, "capacitor-current");
    assert!((f(&i["value"]) - 11.3).abs() < 0.2 && (f(&i["limit"]) - 12.0).abs() < 0.2, "{i}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_peak_current_is_judged_against_the_pulse_rating() {
    // The baseline's two parallel wires draw 4.4 V / (0.2 + 0.071) Ohm = 16.3 A for 196 ms; the
    // 4 F / 5.4 V / 0.2 Ohm part is rated C V_R / 2 / (0.196 s + 0.8 s) = 10.8 A for that pulse.
    let e = &json(&[], &["fuse"])["electronics"];
    assert!((f(&e["peak_current_a"]) - 16.26).abs() < 0.05, "{e}");
    assert!((f(&e["pulse_current_rating_a"]) - 10.84).abs() < 0.05, "{e}");
    // A part whose datasheet gives 20 A passes it.
    let e = &json(&["staging.capacitor_pulse_current_a=20"], &["fuse"])["electronics"];
    assert_eq!(f(&e["pulse_current_rating_a"]), 20.0);
    assert_eq!(e["pulse_current_rule"], "given");
}

#[test]
fn the_springs_load_the_wires() {
    // Seen: 5000 N/m springs, 120 N of preload per interface (60 N a wire against 16.3 N) and the
    // row said PASS with a fixed 10 N a wire.
    let r = json(&["springs.stiffness_n_per_m=5000"], &["fuse"]);
    let w = &r["wire_load"];
    assert_eq!(f(&w["spring_preload_per_interface_n"]), 4.0 * 5000.0 * 0.006);
    assert_eq!(f(&w["spring_preload_per_wire_n"]), 60.0);
    assert_eq!(w["governed_by"], "spring preload");
    assert!(f(&r["check"]["load_margin"]) < -0.7, "{}", r["check"]);
    // The default: 6 N of preload and 8 stages x 0.2175 kg at 1 g on 2 wires, 8.53 N: handling
    // governs, and 14.5 N a wire is more than 16.3 N / 1.25 holds.
    let r = json(&[], &["fuse"]);
    let w = &r["wire_load"];
    assert!((f(&w["load_per_wire_n"]) - 14.53).abs() < 0.01, "{w}");
    assert_eq!(w["governed_by"], "handling");
    assert!(f(&r["check"]["load_margin"]) < 0.0);
}

#[test]
fn the_escape_horizon_follows_the_design() {
    // Seen: 30 stages on a 12 kg craft escape GEO after ~467 days, and the report's fixed 400
    // days FAILed it with "time limit reached"; plain simulate stopped there too.
    let sets = ["spacecraft.initial_mass_kg=12", "stages.count=30", "spacecraft.volume_u=8"];
    let r = json(&sets, &["simulate", "--step-h", "24"]);
    assert_eq!(r["ending"], "escape", "{}", r["ending"]);
    let t = f(&r["escape_time_s"]);
    assert!((t / 86_400.0 - 467.4).abs() < 1.0, "{t}");
    assert!(f(&r["options"]["max_time_s"]) > 1000.0 * 86_400.0);
    // The run ends at the escape event, with the model's values there.
    assert_eq!(f(&r["last"]["time_s"]), t);
    assert!(r["last"]["orbit_specific_energy_j_per_kg"].as_f64().unwrap().abs() < 1e-3);
}

#[test]
fn simulate_reports_the_escape_events_values() {
    // Seen: firing time 3246 h after an escape at 3243 h, Delta-V at the end of the 6 h step.
    let r = json(&[], &["simulate"]);
    let t = f(&r["escape_time_s"]);
    assert_eq!(f(&r["last"]["time_s"]), t);
    assert!(f(&r["last"]["total_firing_time_s"]) <= t);
    let esc = json(&[], &["escape", "--staged"]);
    let dv = f(&esc["staged"]["run"]["delta_v_m_s"]);
    assert!((f(&r["last"]["delta_v_m_s"]) / dv - 1.0).abs() < 2e-3, "{} vs {dv}", r["last"]);
}

#[test]
fn many_mechanisms_cross_check_against_the_tip_off_limit() {
    // Seen: 7 mechanisms, rapier's 4e-5..3e-3 deg/s of tip-off on a symmetric release WARNed
    // against an absolute 1e-5 deg/s.
    // (The 4 F capacitor melts none of 7 wires: the release times are given.)
    let r = json(
        &["staging.mechanisms_per_stage=7"],
        &["eject", "--release-ms", "100,100,100,100,100,100,100"],
    );
    let c = &r["ejections"][0]["cross_check"];
    assert_eq!(f(&c["tip_off_tolerance_abs_deg_s"]), 0.05);
    assert_eq!(c["tip_off_agrees"], true, "{}", c["comparison"]);
}

#[test]
fn mission_does_not_approve_a_stack_whose_capacitor_cannot_stage() {
    let r = json(&["staging.esr_ohm=1e9"], &["mission"]);
    assert_eq!(r["mission"]["achieves"]["releases_stages"], false);
    assert_eq!(r["mission"]["achieves"]["reaches_target"], false);
    let t = table(&["staging.esr_ohm=1e9"], &["mission"]);
    assert!(
        t.contains("NO: no stage can be released") && t.contains("release: the capacitor"),
        "{t}"
    );
}

#[test]
fn one_stage_has_no_degraded_stage_decision_and_check_says_it_falls_short() {
    let dir = temp("onestage");
    let r = report(&dir, &["--set", "stages.count=1"]);
    assert_eq!(check(&r, "degraded-stage")["verdict"], "N/A", "{}", check(&r, "degraded-stage"));
    let _ = std::fs::remove_dir_all(&dir);
    let c = json(&["stages.count=1"], &["scenario", "--check"]);
    let notes = c["findings"].to_string();
    assert!(notes.contains("against the mission's 2695"), "{notes}");
}

#[test]
fn auto_stages_reach_the_success_requirement() {
    // Seen: a LEO escape sized to the mean got 13 stages at 75.8 % (Monte Carlo 9 %). From 500
    // km on 4 U the mean asks 14 stages, which reach the target with probability 0.09 only.
    let sets = ["stages.count=\"auto\"", "orbit.initial_radius_km=6878", "spacecraft.volume_u=4"];
    let m = json(&sets, &["mission"]);
    let p = f(&m["mission"]["success"]["probability"]);
    assert!(p >= 0.99, "{p}");
    assert!(f(&m["mission"]["distribution"]["monte_carlo_probability"]) > 0.985);
    let n = f(&m["mission"]["achieves"]["stages"]);
    let mean_count = f(&m["mission"]["needs"]["stages_exact"]);
    assert_eq!((n, mean_count), (15.0, 14.0));
    // The review agrees: the capability and success rows pass.
    let dir = temp("leoauto");
    let r = report(&dir, &["--set", sets[0], "--set", sets[1], "--set", sets[2]]);
    for id in ["delta-v-capability", "success-probability"] {
        assert_eq!(check(&r, id)["verdict"], "PASS", "{}", check(&r, id));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn one_name_per_time_base_on_the_page() {
    // Seen: "firing time" meant the mission clock in the escape section (15932 h) and thruster-on
    // time in the time-domain section (12748 h) of the same page.
    let dir = temp("timebase");
    report(&dir, &["--set", "thruster.duty_cycle=0.8"]);
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("time under averaged thrust, mission clock (staged)"));
    assert!(html.contains("thruster-on time, all stages"));
    assert!(!html.contains(">firing time<") && !html.contains(">firing time (staged)<"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_given_part_must_be_a_part() {
    // Seen (new user): a 100 V rating on the 6.75 g part cleared the current row for nothing.
    let dir = temp("part");
    let sets = [
        "--set",
        "staging.capacitor_rated_voltage_v=100",
        "--set",
        "staging.capacitor_mass_kg=0.00675",
        "--set",
        "staging.capacitor_volume_cm3=5.2",
    ];
    let r = report(&dir, &sets);
    let c = check(&r, "capacitor-part");
    assert_eq!(c["verdict"], "FAIL", "{c}");
    assert!(c["value_text"].as_str().unwrap().contains("lighter than any part"), "{c}");
    // The cross-check row's value is its worst disagreement over its tolerance.
    let x = check(&r, "cross-check");
    assert_eq!(x["limit"], 1.0);
    assert!(f(&x["value"]) <= 1.0 && x["verdict"] == "PASS", "{x}");
    let _ = std::fs::remove_dir_all(&dir);
    // The family's own part, and a datasheet rating above the part's short circuit.
    let dir = temp("part2");
    let r = report(&dir, &["--set", "staging.capacitor_pulse_current_a=100"]);
    let c = check(&r, "capacitor-part");
    assert!(c["value_text"].as_str().unwrap().contains("exceeds its 27 A short circuit"), "{c}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn no_release_means_stage_1_alone_everywhere() {
    // Seen: success 100 % and a capability value above its limit beside "not released".
    let sets = ["staging.mechanisms_per_stage=4"];
    let m = &json(&sets, &["mission"])["mission"];
    assert_eq!(m["success"]["stages"], 1);
    assert!(f(&m["success"]["probability"]) < 1e-9, "{}", m["success"]);
    let one = f(&m["achieves"]["delta_v_without_release_m_s"]);
    assert!(one < 400.0, "{one}");
}

#[test]
fn one_stage_success_is_its_lifetimes_tail() {
    // 250 m/s from one stage of the baseline is a lifetime of 428.54 h: P = Phi(1.4292) = 0.92352.
    let sets = ["stages.count=1", "mission.target=\"delta-v\"", "mission.delta_v_m_s=250"];
    let s = &json(&sets, &["mission"])["mission"]["success"];
    assert!((f(&s["probability"]) - 0.923_52).abs() < 2e-5, "{s}");
}

#[test]
fn a_charger_of_nanowatts_is_judged_within_a_century() {
    // Seen (new user): the horizon of a 1e-9 W charger took more steps than a run may, and the
    // report said "not evaluated". Its staging takes millennia: judged by what a century gives.
    let r = json(&["staging.charge_power_w=1e-9"], &["simulate"]);
    assert_eq!(r["ending"], "time-limit");
    assert_eq!(f(&r["options"]["max_time_s"]), 100.0 * 365.25 * 86_400.0);
    assert_eq!(f(&r["last"]["stages_ejected"]), 0.0);
}

#[test]
fn a_study_says_what_its_sample_can_sign() {
    // Issue 22's statistics: the 99th percentile with its 95 % interval from order statistics,
    // and the re-contact rate with its upper bound.
    let r = json(&[], &["study", "--runs", "400"]);
    let c = &r["confidence"];
    let [a, b] = [f(&c["tip_off_p99_interval_deg_s"][0]), f(&c["tip_off_p99_interval_deg_s"][1])];
    let p99 = f(&r["result"]["tip_off_deg_s"]["p99"]);
    assert!(a <= p99 && p99 <= b, "{a} {p99} {b}");
    let hits =
        r["result"]["runs"].as_array().unwrap().iter().filter(|x| x["recontact"] == true).count();
    let upper = f(&c["recontact_probability_upper"]);
    assert!(upper > hits as f64 / 400.0 && upper < 1.0, "{upper}");
    assert_eq!(c["runs_for_percentile_intervals"], 368);
}

// ---- navigation (thesis 4.2.2) ----

#[test]
fn the_guidance_flown_on_the_ekf_estimate_follows_and_its_errors_sit_inside_3_sigma() {
    let r = json(&[], &["escape", "--guidance", "lqr,mpc", "--navigation", "ekf", "--seed", "3"]);
    for guidance in ["lqr", "mpc"] {
        let n = &r[guidance]["navigation"];
        assert_eq!(n["assumptions"]["seed"], 3);
        for run in ["escape_reduced_reference", "meo_to_geo", "leo_to_geo"] {
            let x = &n[run];
            assert_eq!(x["outcome"], "followed", "{guidance} {run}: {x}");
            let (e, b) = (
                x["final_position_error_m"].as_f64().unwrap(),
                x["final_position_3sigma_m"].as_f64().unwrap(),
            );
            assert!(e.is_finite() && b > 0.0 && e < b, "{guidance} {run}: {e} m vs 3 sigma {b} m");
            // A consistent filter's NEES averages 5 (five states); one run scatters about it.
            let nees = x["mean_nees"].as_f64().unwrap();
            assert!((2.5..10.0).contains(&nees), "{guidance} {run}: mean NEES {nees}");
        }
        // The transfers end at GEO as on the true state: within 1.5 degrees of the reference.
        for run in ["meo_to_geo", "leo_to_geo"] {
            let a = n[run]["final_angle_error_deg"].as_f64().unwrap();
            assert!(a.abs() < 1.5, "{guidance} {run}: {a} deg");
        }
    }
    // The MPC on the true state: every run follows inside the thrust cone, with its solves.
    let m = &r["mpc"];
    for run in [&m["escape_reduced_reference"]["run"], &m["meo_to_geo"], &m["leo_to_geo"]] {
        assert_eq!(run["outcome"], "followed", "{run}");
        assert!(run["peak_thrust_fraction"].as_f64().unwrap() <= 1.0 + 1e-6, "{run}");
        assert!(run["solves"]["solves"].as_u64().unwrap() > 100, "{}", run["solves"]);
        assert!(run["max_riccati_residual"].is_null());
    }
    assert_eq!(m["weights_study"].as_array().unwrap().len(), 6);
    assert_eq!(m["thesis"]["meo_to_geo_angle_deg"], 0.048);
    // Without it, no navigation block; without guidance, a clear error.
    let plain = json(&[], &["escape", "--guidance", "lqr"]);
    assert!(plain["lqr"].get("navigation").is_none() && plain.get("mpc").is_none());
    let e = error(&[], &["escape", "--navigation", "ekf"]);
    assert!(e.contains("--navigation") && e.contains("--guidance lqr or mpc"), "{e}");
}
