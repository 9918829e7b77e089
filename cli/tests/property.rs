//! Property: on any valid scenario every command ends, in bounded time, with a result or a clear
//! error. Random scenarios are drawn across the validated ranges of the keys that shape the work
//! (thrust, Isp, throttle, duty cycle, lifetime and its spread, stage count, dry mass, fuel,
//! capacitor, ESR, wire diameter, mechanisms, springs, orbit radius, target); each runs
//! every command: `mission`, `figure`, `simulate`, `escape` (spiral, Table 2, LQR guidance),
//! `fuse` (and its survey), `modes`, `degrade`, `eject`, `study`, `nea`, `mjcf`, `scenario
//! --check` and `report --quick`, and every eighth case a small `design` search, `ssp` and a
//! `sweep`. Each command must exit 0 with JSON free of NaN and infinities
//! (`STAGESIM_STRICT_JSON` makes the binary refuse them by path), or exit non-zero with a
//! `stagesim: error:` line; never panic, never take more than 60 s.
//!
//! The cases are deterministic (a fixed seed), 24 by default (`STAGESIM_PROPERTY_CASES`
//! overrides). The case count, how many designs resolved and the slowest command are printed
//! (`cargo test -p stagesim --test property -- --nocapture`).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Longest a command may take.
const LIMIT: Duration = Duration::from_secs(60);

/// A value drawn log-uniformly from `lo..hi`.
fn log_range(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

/// `--set` overrides of one random valid scenario (each value inside its validated range).
fn scenario() -> impl Strategy<Value = Vec<String>> {
    let thruster = (log_range(0.05, 10.0), 300.0..5000.0, 0.1..=1.0, 0.1..=1.0);
    let stages =
        (log_range(20.0, 5000.0), 0.0..=0.33, 1u32..=12, 0.02..0.4, prop::option::of(0.0..0.4));
    let staging = (log_range(1e-6, 50.0), log_range(0.01, 5.0), 0.05..0.5, 1u32..=8);
    let rest = (
        0u32..=8,
        log_range(50.0, 5000.0),
        log_range(6478.2, 400_000.0),
        prop::option::of(100.0..8000.0),
    );
    // The release capacitor's part and the handling load (issue 21): "auto" or a given value.
    let part = (
        log_range(2.0, 20.0),
        prop::option::of(log_range(0.5, 500.0)),
        prop::option::of(log_range(1e-4, 1.0)),
        prop::option::of(log_range(0.1, 1000.0)),
        0.5..=1.0,
        0.0..10.0,
        any::<bool>(),
    );
    (thruster, stages, staging, rest, part).prop_map(|(th, st, sg, r, pt)| {
        let (thrust, isp, throttle, duty) = th;
        let (life, sigma_fraction, count, dry, fuel) = st;
        let (cap, esr, wire, mech) = sg;
        let (springs, stiffness, radius, delta_v) = r;
        let mut sets = vec![
            format!("thruster.thrust_mn={thrust:e}"),
            format!("thruster.specific_impulse_s={isp:e}"),
            format!("thruster.throttle={throttle:e}"),
            format!("thruster.duty_cycle={duty:e}"),
            format!("stages.lifetime_h={life:e}"),
            format!("stages.lifetime_sigma_h={:e}", sigma_fraction * life),
            format!("stages.count={count}"),
            format!("stages.dry_mass_kg={dry:e}"),
            format!("staging.capacitance_f={cap:e}"),
            format!("staging.esr_ohm={esr:e}"),
            format!("staging.wire_diameter_mm={wire:e}"),
            format!("staging.mechanisms_per_stage={mech}"),
            format!("springs.per_interface={springs}"),
            format!("springs.stiffness_n_per_m={stiffness:e}"),
            format!("orbit.initial_radius_km={radius:e}"),
        ];
        if let Some(f) = fuel {
            sets.push(format!("stages.fuel_mass_kg={f:e}"));
        }
        let (rated, pulse, mass, volume, derating, handling, auto_count) = pt;
        sets.push(format!("staging.capacitor_rated_voltage_v={rated:e}"));
        sets.push(format!("requirements.capacitor_voltage_derating={derating:e}"));
        sets.push(format!("requirements.handling_load_g={handling:e}"));
        for (key, v) in [
            ("staging.capacitor_pulse_current_a", pulse),
            ("staging.capacitor_mass_kg", mass),
            ("staging.capacitor_volume_cm3", volume),
        ] {
            if let Some(v) = v {
                sets.push(format!("{key}={v:e}"));
            }
        }
        if auto_count {
            sets.push("stages.count=\"auto\"".into());
        }
        if let Some(dv) = delta_v {
            sets.push("mission.target=\"delta-v\"".into());
            sets.push(format!("mission.delta_v_m_s={dv:e}"));
        }
        sets
    })
}

/// What one command did.
struct Ran {
    success: bool,
    stdout: String,
    stderr: String,
    seconds: f64,
}

/// Runs `stagesim --set ... --json ARGS`, killed after [`LIMIT`].
fn stagesim(sets: &[String], args: &[&str]) -> Result<Ran, String> {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_stagesim"));
    for s in sets {
        cmd.arg("--set").arg(s);
    }
    cmd.arg("--json").args(args).env("STAGESIM_STRICT_JSON", "1");
    let dir = std::env::temp_dir().join(format!("stagesim-property-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let (out_path, err_path) = (dir.join("stdout"), dir.join("stderr"));
    let file = |p: &Path| std::fs::File::create(p).map_err(|e| e.to_string());
    let started = Instant::now();
    let mut child = cmd
        .stdout(Stdio::from(file(&out_path)?))
        .stderr(Stdio::from(file(&err_path)?))
        .spawn()
        .map_err(|e| e.to_string())?;
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if started.elapsed() > LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("took more than {} s", LIMIT.as_secs()));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let seconds = started.elapsed().as_secs_f64();
    let read = |p: &Path| std::fs::read_to_string(p).unwrap_or_default();
    Ok(Ran { success: status.success(), stdout: read(&out_path), stderr: read(&err_path), seconds })
}

/// Every [`HEAVY_EVERY`]-th case also runs the commands that take seconds each (a design
/// search, the SSP package with its 1000-run study, a sweep), so that every command is covered
/// and the test stays within its share of CI.
const HEAVY_EVERY: usize = 8;

/// The sweep spec of the heavy cases: two stage counts through the mission and the fuse.
const SWEEP_SPEC: &str = r#"analyses = ["mission", "fuse"]
[options.mission]
mc_samples = 2000
[vary]
"stages.count" = [2, 3]
"#;

/// The commands of one case (the report, the sweep and the SSP package write into `out_dir`,
/// the sweep reads its spec from `sweep_spec`); the heavy ones when `heavy`.
fn commands(out_dir: &str, sweep_spec: &str, heavy: bool) -> Vec<Vec<String>> {
    let words = |s: &str| s.split_whitespace().map(String::from).collect::<Vec<_>>();
    let out = |rest: &str| {
        let mut w = vec!["--out".to_string(), out_dir.to_string()];
        w.extend(words(rest));
        w
    };
    let report = out("report --quick");
    let mut heavy_commands = vec![
        words("design --quick --particles 4 --iterations 2 --restarts 1 --verify 1"),
        out("ssp"),
    ];
    let mut sweep = out("sweep");
    sweep.push(sweep_spec.to_string());
    heavy_commands.push(sweep);
    let mut all = vec![
        words("mission --no-fuel"),
        words("figure all --mc-samples 20000"),
        words("simulate"),
        words("escape --staged"),
        words("fuse"),
        words("modes"),
        words("degrade --after-h 10 --thrust-factor 0.8 --samples 20000"),
        words("eject --no-cross-check"),
        words("study --runs 4"),
        words("nea"),
        words("mjcf"),
        words("mjcf --modal"),
        words("scenario --check"),
        words("escape --s-table"),
        words("escape --guidance lqr"),
        words("fuse --survey"),
        report,
    ];
    if heavy {
        all.extend(heavy_commands);
    }
    all
}

/// Statistics over the whole run.
#[derive(Default)]
struct Stats {
    cases: usize,
    resolved: usize,
    commands_ok: usize,
    commands_err: usize,
    slowest: (f64, String),
    /// Clear errors by command and the start of their message, with counts.
    errors: std::collections::BTreeMap<String, usize>,
}

#[test]
fn every_command_ends_with_a_result_or_a_clear_error() {
    let cases =
        std::env::var("STAGESIM_PROPERTY_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(24);
    let config =
        Config { cases, max_shrink_iters: 4, failure_persistence: None, ..Config::default() };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let stats = Mutex::new(Stats::default());
    let report_dir =
        std::env::temp_dir().join(format!("stagesim-property-report-{}", std::process::id()));
    let report_dir_text = report_dir.display().to_string();
    std::fs::create_dir_all(&report_dir).unwrap();
    let spec = report_dir.join("sweep.toml");
    std::fs::write(&spec, SWEEP_SPEC).unwrap();
    let spec_text = spec.display().to_string();
    let result = runner.run(&scenario(), |sets| {
        let mut resolved = true;
        let heavy = stats.lock().unwrap().cases % HEAVY_EVERY == 0;
        for args in commands(&report_dir_text, &spec_text, heavy) {
            let argv: Vec<&str> = args.iter().map(String::as_str).collect();
            let what = format!(
                "stagesim --json {} (case: --set {})",
                args.join(" "),
                sets.join(" --set ")
            );
            let ran =
                stagesim(&sets, &argv).map_err(|e| TestCaseError::fail(format!("{what}: {e}")))?;
            prop_assert!(!ran.stderr.contains("panicked"), "{what} panicked:\n{}", ran.stderr);
            if ran.success {
                let json: serde_json::Value = serde_json::from_str(&ran.stdout).map_err(|e| {
                    TestCaseError::fail(format!(
                        "{what}: stdout is not JSON ({e}):\n{}",
                        ran.stdout
                    ))
                })?;
                prop_assert!(!json.is_null(), "{what}: empty JSON");
            } else {
                let clear = ran.stderr.lines().any(|l| l.starts_with("stagesim: error: "));
                prop_assert!(clear, "{what}: failed without a clear error:\n{}", ran.stderr);
                prop_assert!(
                    !ran.stderr.contains("non-finite number"),
                    "{what}: NaN or infinity in the JSON:\n{}",
                    ran.stderr
                );
                if ran.stderr.contains("problem(s):") && argv[0] == "mission" {
                    resolved = false;
                }
            }
            let mut s = stats.lock().unwrap();
            if ran.success {
                s.commands_ok += 1;
            } else {
                s.commands_err += 1;
                // The error line, and the first problem when it lists problems.
                let mut lines =
                    ran.stderr.lines().skip_while(|l| !l.starts_with("stagesim: error: "));
                let mut msg: String = lines.next().unwrap_or_default().chars().skip(17).collect();
                if msg.ends_with("problem(s):") {
                    msg.push_str(lines.next().unwrap_or_default());
                }
                let msg: String = msg.chars().take(110).collect();
                *s.errors.entry(format!("{}: {msg}", argv[0])).or_default() += 1;
            }
            if ran.seconds > s.slowest.0 {
                s.slowest = (ran.seconds, what);
            }
        }
        let mut s = stats.lock().unwrap();
        s.cases += 1;
        s.resolved += usize::from(resolved);
        Ok(())
    });
    let _ = std::fs::remove_dir_all(&report_dir);
    let s = stats.lock().unwrap();
    println!(
        "property: {} cases ({} designs resolved), {} commands exited 0, {} with a clear error; \
         slowest {:.2} s: {}",
        s.cases, s.resolved, s.commands_ok, s.commands_err, s.slowest.0, s.slowest.1
    );
    let mut kinds: Vec<(&String, &usize)> = s.errors.iter().collect();
    kinds.sort_by(|a, b| b.1.cmp(a.1));
    for (k, n) in kinds.iter().take(8) {
        println!("  {n:>4} x {k}");
    }
    if let Err(e) = result {
        panic!("{e}");
    }
}
