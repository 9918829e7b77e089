//! `cargo xtask test` and `cargo xtask demo`, and the process helpers the tasks share.

use crate::provision::{self, Provisioned};
use anyhow::{Context, Result, bail};
use std::path::Path;
use std::process::Command;

/// Runs `cmd`, failing with `what` and the exit status when it does not succeed.
pub fn run_checked(cmd: &mut Command, what: &str) -> Result<()> {
    let status = cmd.status().with_context(|| format!("starting {cmd:?}"))?;
    if !status.success() {
        bail!("{what} ({status})");
    }
    Ok(())
}

/// Runs `cmd` and returns its standard output, failing with `what` and its stderr otherwise.
pub fn run_output(cmd: &mut Command, what: &str) -> Result<String> {
    let out = cmd.output().with_context(|| format!("starting {cmd:?} ({what})"))?;
    if !out.status.success() {
        bail!("{what} failed ({}): {}", out.status, String::from_utf8_lossy(&out.stderr).trim());
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Runs a cargo subcommand with the MuJoCo environment, naming the step in the error.
fn cargo(root: &Path, env: &Provisioned, args: &[&str], step: &str) -> Result<()> {
    eprintln!("xtask: cargo {}", args.join(" "));
    run_checked(env.cargo(root).args(args), &format!("{step} failed"))
}

/// All tests: formatting, lints, the Rust test suite, the packaged FMU and the Python co-simulation.
pub fn test(root: &Path) -> Result<()> {
    let env = provision::setup(root)?;
    cargo(
        root,
        &env,
        &["fmt", "--all", "--", "--check"],
        "`cargo fmt --check` (run `cargo fmt --all`)",
    )?;
    cargo(
        root,
        &env,
        &["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"],
        "clippy (warnings are errors)",
    )?;
    // The packaged FMU (target/fmu/StagedPropulsion.fmu) is what pytest imports through fmpy.
    let fmu = crate::fmu::package(root, &env)?;
    // The workspace's tests without fmu's first: fmu's dev-dependencies (the `fmi` importer and
    // its bindgen) switch on features of shared crates (syn, typenum, ...), and without them the
    // Python package below builds on what this step compiled instead of compiling most of the
    // workspace again (4.5 min on 2 cores). fmu's tests run after it.
    rust_tests(root, &env)?;
    // The Python package, built on what `cargo test` compiled, is what python/tests imports
    // (and installs into a fresh venv).
    let wheel = crate::wheel::build(root, &env, crate::wheel::Profile::Dev)?;
    crate::wheel::install(&env, &wheel)?;
    // fmu's tests compile much of the workspace again (its importer's feature set, above), while
    // pytest runs mostly on one core: side by side they take the longer of the two, not the sum.
    // The fmu run's output is kept in a log and printed once pytest is done.
    let log_path = env.target_dir(root).join("xtask-fmu-tests.log");
    let log = std::fs::File::create(&log_path)
        .with_context(|| format!("creating {}", log_path.display()))?;
    eprintln!("xtask: cargo test -p fmu (beside pytest; output in {})", log_path.display());
    let mut fmu_tests = env
        .cargo(root)
        .args(["test", "-p", "fmu"])
        .stdout(log.try_clone().context("the fmu test log")?)
        .stderr(log)
        .spawn()
        .context("starting cargo test -p fmu")?;
    let python = pytest(root, &env, &fmu, &wheel);
    let status = fmu_tests.wait().context("waiting for cargo test -p fmu")?;
    let text = std::fs::read_to_string(&log_path).unwrap_or_default();
    eprintln!("xtask: cargo test -p fmu output:\n{text}");
    if !status.success() {
        bail!(
            "cargo test -p fmu failed ({status}); its output is above and in {}",
            log_path.display()
        );
    }
    python
}

/// The workspace's Rust tests but fmu's. With cargo-nextest (on every machine this project
/// targets) the test binaries run side by side, each test in its own process, so the slow
/// single-threaded ones (the property test, the fix search) overlap instead of queueing;
/// nextest runs no doc-tests, so `cargo test --doc` follows. Without it, `cargo test`.
fn rust_tests(root: &Path, env: &Provisioned) -> Result<()> {
    let nextest =
        env.cargo(root).args(["nextest", "--version"]).output().is_ok_and(|o| o.status.success());
    if !nextest {
        eprintln!("xtask: cargo-nextest not found; the tests run one binary at a time");
        return cargo(root, env, &["test", "--workspace", "--exclude", "fmu"], "cargo test");
    }
    cargo(
        root,
        env,
        &["nextest", "run", "--workspace", "--exclude", "fmu", "--no-fail-fast"],
        "cargo nextest run",
    )?;
    cargo(root, env, &["test", "--workspace", "--exclude", "fmu", "--doc"], "cargo test --doc")
}

/// The Python co-simulation tests; "no tests collected" (exit 5) is not a failure while the
/// folder holds none.
fn pytest(root: &Path, env: &Provisioned, fmu: &Path, wheel: &Path) -> Result<()> {
    eprintln!("xtask: pytest cosim-tests/");
    let status = Command::new(&env.python)
        .current_dir(root)
        .args(["-m", "pytest", "-q", "cosim-tests", "python/tests"])
        // The debug binary, which `cargo test --workspace` has just built (the CLI's tests run it).
        .env("STAGESIM_BIN", env.target_dir(root).join("debug/stagesim"))
        .env("STAGESIM_FMU", fmu)
        .env("STAGESIM_WHEEL", wheel)
        .status()
        .context("starting pytest")?;
    match status.code() {
        Some(0) => Ok(()),
        Some(5) => {
            eprintln!("xtask: pytest collected no tests in cosim-tests/ (none written yet)");
            Ok(())
        }
        _ => bail!("pytest cosim-tests/ failed ({status})"),
    }
}

/// The main job: the design review of the embedded default scenario, into `out/report/`.
pub fn demo(root: &Path) -> Result<()> {
    let env = provision::setup(root)?;
    cargo(root, &env, &["build", "--release", "-p", "stagesim"], "release build")?;
    let bin = root.join("target/release/stagesim");
    let report = root.join("out/report");
    eprintln!("xtask: stagesim report --out {}", report.display());
    run_checked(
        Command::new(&bin).arg("--out").arg(&report).arg("report"),
        "stagesim report on the embedded default scenario",
    )?;
    println!("\nReport:  {}", report.join("index.html").display());
    println!("Numbers: {}", report.join("report.json").display());
    let fmu = crate::fmu::package(root, &env)?;
    println!("FMU:     {}", fmu.display());
    Ok(())
}
