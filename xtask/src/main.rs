//! Project tasks for stagesim, run as `cargo xtask <task>` (alias in `.cargo/config.toml`).
//!
//! `setup` provisions everything a fresh machine lacks, from PyPI only: a Python virtual environment
//! with the co-simulation test tools, and MuJoCo's shared library taken out of the `mujoco` wheel whose
//! version matches the pinned `mujoco-rs`. The other tasks (`test`, `demo`, `bench`, `fmu`) call
//! `setup` first, so the README's two commands work on a fresh clone.
//!
//! xtask depends on none of the project's crates: it drives cargo, python and pip as processes.

mod bench;
mod cmd;
mod fmu;
mod provision;
mod wheel;

use anyhow::{Result, bail};
use std::path::{Path, PathBuf};

const USAGE: &str = "\
usage: cargo xtask <task>

tasks:
  setup   provision the Python venv (target/venv) and MuJoCo's library (target/mujoco) from PyPI,
          then build the stagesim Python package (dev profile) and install it into the venv
  test    setup, then rustfmt check, clippy (warnings fail), cargo test and the Python
          co-simulation tests (pytest + fmpy); this is what CI runs
  demo    setup, release build, then the main job on the embedded default scenario; outputs under out/
  fmu     setup, release build, package target/fmu/StagedPropulsion.fmu (FMI 2.0 Co-Simulation)
  wheel   setup, then build the stagesim Python package as an abi3 wheel in target/wheels/
          (release; `--dev` for the quicker dev profile)
  bench   run every benchmark in release mode and print one table (name, median, unit, threads)
";

fn main() {
    if let Err(err) = run() {
        eprintln!("xtask: error: {err:#}");
        std::process::exit(1);
    }
}

fn run() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root()?;
    match args.first().map(String::as_str) {
        Some("setup") => {
            let env = provision::setup(&root)?;
            wheel::install(&env, &wheel::build(&root, &env, wheel::Profile::Dev)?)
        }
        Some("wheel") => {
            let profile = match args.get(1).map(String::as_str) {
                None => wheel::Profile::Release,
                Some("--dev") => wheel::Profile::Dev,
                Some(other) => bail!("`cargo xtask wheel` takes only `--dev`, not `{other}`"),
            };
            let env = provision::setup(&root)?;
            let path = wheel::build(&root, &env, profile)?;
            println!("{}", path.display());
            Ok(())
        }
        Some("test") => cmd::test(&root),
        Some("demo") => cmd::demo(&root),
        Some("bench") => bench::run(&root),
        Some("fmu") => fmu::package(&root, &provision::setup(&root)?).map(|_| ()),
        Some("-h" | "--help" | "help") | None => {
            print!("{USAGE}");
            Ok(())
        }
        Some(other) => bail!("unknown task `{other}`\n\n{USAGE}"),
    }
}

/// The workspace root: the parent of this crate's manifest directory.
fn workspace_root() -> Result<PathBuf> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    match manifest.parent() {
        Some(root) => Ok(root.to_path_buf()),
        None => bail!("cannot find the workspace root above {}", manifest.display()),
    }
}
