//! `cargo xtask wheel`: the stagesim Python package (`python/`) as an abi3 wheel in
//! `target/wheels/`, built by maturin from the project venv; and its installation into that venv
//! (what `cargo xtask setup` and `cargo xtask test` do, so `target/venv/bin/python -c "import
//! stagesim"` works).
//!
//! The wheel is a plain `linux_x86_64` one, not manylinux: its native module links libmujoco,
//! which it finds at run time in the `mujoco` wheel it depends on (an rpath of
//! `$ORIGIN/../mujoco`, `python/build.rs`), and the glibc of the machine that built it.

use crate::cmd::run_checked;
use crate::provision::Provisioned;
use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Which cargo profile the native module is built with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    /// `--release`: for a wheel to hand out.
    Release,
    /// The dev profile: shares what `cargo test` compiled (tests, setup).
    Dev,
}

/// Builds the wheel into `target/wheels/` and returns its path.
pub fn build(root: &Path, env: &Provisioned, profile: Profile) -> Result<PathBuf> {
    let out = env.target_dir(root).join("wheels");
    // Only this build's wheel in the folder, so the path returned is unambiguous.
    if out.is_dir() {
        for e in std::fs::read_dir(&out).context("listing target/wheels")? {
            let p = e?.path();
            if p.extension().is_some_and(|x| x == "whl") {
                std::fs::remove_file(&p).with_context(|| format!("removing {}", p.display()))?;
            }
        }
    }
    let maturin = env.python.with_file_name("maturin");
    let mut cmd = Command::new(&maturin);
    cmd.current_dir(root)
        .args(["build", "--manifest-path", "python/Cargo.toml", "--out"])
        .arg(&out)
        .arg("--interpreter")
        .arg(&env.python)
        // Not manylinux: libmujoco comes from the `mujoco` wheel, not from inside this one.
        .args(["--compatibility", "linux", "--auditwheel", "skip"])
        .env("MUJOCO_DYNAMIC_LINK_DIR", &env.mujoco_lib);
    match profile {
        Profile::Release => cmd.arg("--release"),
        Profile::Dev => cmd.args(["--profile", "dev"]),
    };
    eprintln!("xtask: maturin build ({profile:?}) -> {}", out.display());
    run_checked(&mut cmd, "maturin could not build the stagesim wheel")?;
    let wheels: Vec<PathBuf> = std::fs::read_dir(&out)
        .context("listing target/wheels")?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "whl"))
        .collect();
    match wheels.as_slice() {
        [one] => Ok(one.clone()),
        other => bail!("expected one wheel in {}, found {}", out.display(), other.len()),
    }
}

/// Installs `wheel` (and its dependencies from PyPI) into the project venv, replacing any
/// earlier build.
pub fn install(env: &Provisioned, wheel: &Path) -> Result<()> {
    eprintln!("xtask: installing {} into the venv", wheel.display());
    run_checked(
        Command::new(&env.python)
            .args(["-m", "pip", "--disable-pip-version-check", "install", "--quiet"])
            .args(["--force-reinstall", "--no-deps"])
            .arg(wheel),
        "pip could not install the stagesim wheel into target/venv",
    )
}
