//! `cargo xtask setup`: the Python venv and MuJoCo's library, both from PyPI.
//!
//! The venv (`target/venv`) is made from `cosim-tests/requirements.txt`, whose `mujoco==X.Y.Z` pin
//! must equal the MuJoCo version that `mujoco-rs` binds (the `+mj-X.Y.Z` of its version in
//! Cargo.lock; checked here). `libmujoco.so.X.Y.Z` and the headers are copied out of the
//! installed wheel into `target/mujoco/{lib,include}`, and `target/mujoco/cargo-config.toml` is
//! written, which `.cargo/config.toml` includes: it sets `MUJOCO_DYNAMIC_LINK_DIR` for the mujoco-rs
//! build script and an rpath, so plain `cargo build/test/run` and the built binaries need no
//! environment. The same file points bindgen (run by the `fmi` crate's fmi-sys, which the Rust
//! FMU import test and benchmark use) at the `libclang` wheel's library and at the C compiler's
//! builtin headers (`stddef.h`), which that wheel lacks. Everything is idempotent and quick once
//! done.

use crate::cmd::{run_checked, run_output};
use anyhow::{Context, Result, bail};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// What `setup` provides to the other tasks.
pub struct Provisioned {
    /// The venv's Python interpreter.
    pub python: PathBuf,
    /// Folder holding `libmujoco.so` (absolute).
    pub mujoco_lib: PathBuf,
}

impl Provisioned {
    /// A cargo command with the MuJoCo environment set, run from the workspace root.
    pub fn cargo(&self, root: &Path) -> Command {
        let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
        cmd.current_dir(root)
            .env("MUJOCO_DYNAMIC_LINK_DIR", &self.mujoco_lib)
            .env("LD_LIBRARY_PATH", prepend_path("LD_LIBRARY_PATH", &self.mujoco_lib));
        cmd
    }

    /// Cargo's target folder: `$CARGO_TARGET_DIR` or `<root>/target`.
    pub fn target_dir(&self, root: &Path) -> PathBuf {
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from)
    }
}

/// Provisions the venv and the MuJoCo library (idempotent).
pub fn setup(root: &Path) -> Result<Provisioned> {
    let requirements = root.join("cosim-tests/requirements.txt");
    let req_text = fs::read_to_string(&requirements)
        .with_context(|| format!("reading {}", requirements.display()))?;
    let mujoco_version = pinned_mujoco_version(root, &req_text)?;

    let python = ensure_venv(root, &requirements, &req_text)?;
    let mujoco_lib = ensure_mujoco(root, &python, &mujoco_version)?;
    let bindgen = find_libclang(&python)?;
    write_cargo_config(root, &mujoco_lib, &bindgen)?;
    Ok(Provisioned { python, mujoco_lib })
}

/// The MuJoCo version pinned in requirements.txt, checked against the mujoco-rs pin.
fn pinned_mujoco_version(root: &Path, req_text: &str) -> Result<String> {
    let wheel = req_text
        .lines()
        .filter_map(|l| l.split('#').next())
        .map(str::trim)
        .find_map(|l| l.strip_prefix("mujoco=="))
        .map(|v| v.trim().to_string());
    let Some(wheel) = wheel else {
        bail!("cosim-tests/requirements.txt must pin the MuJoCo wheel as `mujoco==X.Y.Z`");
    };
    let lock = fs::read_to_string(root.join("Cargo.lock")).context("reading Cargo.lock")?;
    let binds = lock
        .split("[[package]]")
        .find(|p| p.contains("name = \"mujoco-rs\""))
        .and_then(|p| p.split("+mj-").nth(1))
        .map(|v| v.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect::<String>());
    match binds {
        Some(b) if b == wheel => Ok(wheel),
        Some(b) => bail!(
            "version mismatch: mujoco-rs binds MuJoCo {b} but cosim-tests/requirements.txt pins \
             mujoco=={wheel}; they must be equal"
        ),
        None => bail!("cannot read the `+mj-X.Y.Z` MuJoCo version of mujoco-rs in Cargo.lock"),
    }
}

fn ensure_venv(root: &Path, requirements: &Path, req_text: &str) -> Result<PathBuf> {
    let venv = root.join("target/venv");
    let python = venv.join("bin/python");
    let stamp = venv.join(".stagesim-requirements.txt");
    if python.is_file() && fs::read_to_string(&stamp).is_ok_and(|s| s == req_text) {
        return Ok(python);
    }

    let host = find_python()?;
    if !python.is_file() {
        eprintln!("xtask: creating the Python venv in {}", venv.display());
        let status = Command::new(&host)
            .args(["-m", "venv"])
            .arg(&venv)
            .status()
            .with_context(|| format!("running `{} -m venv`", host.display()))?;
        if !status.success() {
            bail!(
                "`{} -m venv {}` failed: the Python `venv` module is missing or broken \
                 (on Debian/Ubuntu: `apt-get install python3-venv`), then run `cargo xtask setup` again",
                host.display(),
                venv.display()
            );
        }
    }
    eprintln!("xtask: installing {} into the venv (from PyPI)", requirements.display());
    let pip = |args: &[&str]| {
        let mut cmd = Command::new(&python);
        cmd.args(["-m", "pip", "--disable-pip-version-check", "install", "--quiet"]).args(args);
        cmd
    };
    run_checked(
        pip(&["-r"]).arg(requirements),
        "pip could not install the co-simulation requirements from PyPI; check the network \
         access to PyPI and the pins in cosim-tests/requirements.txt",
    )?;
    fs::write(&stamp, req_text).context("writing the venv stamp")?;
    Ok(python)
}

/// The host's Python 3, with a clear error naming what to install when it is missing.
fn find_python() -> Result<PathBuf> {
    for name in ["python3", "python"] {
        if let Ok(out) = Command::new(name).arg("--version").output()
            && out.status.success()
        {
            let version = String::from_utf8_lossy(&out.stdout).to_string()
                + &String::from_utf8_lossy(&out.stderr);
            if version.trim().starts_with("Python 3") {
                return Ok(PathBuf::from(name));
            }
        }
    }
    bail!(
        "no Python 3 found on PATH (tried python3, python): install Python >= 3.10 with pip and \
         the venv module, then run `cargo xtask setup` again"
    )
}

/// Copies `libmujoco.so.<version>` and the headers out of the installed wheel.
fn ensure_mujoco(root: &Path, python: &Path, version: &str) -> Result<PathBuf> {
    let dest = root.join("target/mujoco");
    let lib_dir = dest.join("lib");
    let versioned = lib_dir.join(format!("libmujoco.so.{version}"));
    let link = lib_dir.join("libmujoco.so");
    if versioned.is_file() && link.exists() {
        return Ok(lib_dir);
    }
    let purelib = run_output(
        Command::new(python)
            .args(["-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]),
        "asking the venv's Python for its site-packages folder",
    )?;
    let package = PathBuf::from(purelib.trim()).join("mujoco");
    let wheel_lib = package.join(format!("libmujoco.so.{version}"));
    if !wheel_lib.is_file() {
        bail!(
            "the installed mujoco wheel has no {} (is mujoco=={version} installed in target/venv? \
             delete target/venv and run `cargo xtask setup` again)",
            wheel_lib.display()
        );
    }
    fs::create_dir_all(&lib_dir).with_context(|| format!("creating {}", lib_dir.display()))?;
    fs::copy(&wheel_lib, &versioned)
        .with_context(|| format!("copying {} to {}", wheel_lib.display(), versioned.display()))?;
    let _ = fs::remove_file(&link);
    std::os::unix::fs::symlink(versioned.file_name().expect("file name"), &link)
        .with_context(|| format!("linking {}", link.display()))?;
    copy_dir(&package.join("include"), &dest.join("include"))?;
    eprintln!("xtask: MuJoCo {version} library provisioned in {}", lib_dir.display());
    Ok(lib_dir)
}

fn copy_dir(from: &Path, to: &Path) -> Result<()> {
    fs::create_dir_all(to).with_context(|| format!("creating {}", to.display()))?;
    for entry in fs::read_dir(from).with_context(|| format!("reading {}", from.display()))? {
        let entry = entry?;
        let target = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &target)?;
        } else {
            fs::copy(entry.path(), &target)
                .with_context(|| format!("copying {}", entry.path().display()))?;
        }
    }
    Ok(())
}

/// Where bindgen finds libclang and the builtin C headers.
struct Bindgen {
    /// Folder of the venv's `libclang.so` (the PyPI `libclang` wheel).
    libclang_dir: PathBuf,
    /// The C compiler's own include folder (holds `stddef.h`).
    builtin_include: PathBuf,
}

/// libclang from the venv's `libclang` wheel, and the builtin headers of the host's C compiler
/// (`cc -print-file-name=include`; a C compiler is needed anyway for the crates that build C).
fn find_libclang(python: &Path) -> Result<Bindgen> {
    let dir = run_output(
        Command::new(python).args([
            "-c",
            "import clang, os; print(os.path.join(os.path.dirname(clang.__file__), 'native'))",
        ]),
        "locating libclang in the venv (is libclang pinned in cosim-tests/requirements.txt?)",
    )?;
    let libclang_dir = PathBuf::from(dir.trim());
    if !libclang_dir.join("libclang.so").is_file() {
        bail!(
            "the venv's libclang wheel has no {}: delete target/venv and run `cargo xtask setup` again",
            libclang_dir.join("libclang.so").display()
        );
    }
    let include = run_output(
        Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
            .arg("-print-file-name=include"),
        "asking the C compiler (`cc`, or $CC) for its builtin include folder; install gcc or clang",
    )?;
    let builtin_include = PathBuf::from(include.trim());
    if !builtin_include.join("stddef.h").is_file() {
        bail!(
            "the C compiler's include folder {} has no stddef.h; install gcc (or set CC)",
            builtin_include.display()
        );
    }
    Ok(Bindgen { libclang_dir, builtin_include })
}

/// Writes the cargo config that `.cargo/config.toml` includes once MuJoCo is provisioned.
fn write_cargo_config(root: &Path, lib_dir: &Path, bindgen: &Bindgen) -> Result<()> {
    let path = root.join("target/mujoco/cargo-config.toml");
    let lib = plain_path(lib_dir)?;
    let libclang = plain_path(&bindgen.libclang_dir)?;
    let include = plain_path(&bindgen.builtin_include)?;
    let text = format!(
        "# Written by `cargo xtask setup`; included by .cargo/config.toml. Do not edit.\n\
         [env]\n\
         MUJOCO_DYNAMIC_LINK_DIR = \"{lib}\"\n\
         # bindgen (fmi-sys) loads libclang from the venv's wheel; stddef.h from the C compiler.\n\
         LIBCLANG_PATH = \"{libclang}\"\n\
         BINDGEN_EXTRA_CLANG_ARGS = \"-I{include}\"\n\n\
         [build]\n\
         # Binaries and tests find libmujoco at run time without LD_LIBRARY_PATH.\n\
         rustflags = [\"-C\", \"link-arg=-Wl,-rpath,{lib}\"]\n"
    );
    if fs::read_to_string(&path).is_ok_and(|s| s == text) {
        return Ok(());
    }
    fs::write(&path, text).with_context(|| format!("writing {}", path.display()))
}

/// `p` as text fit for a TOML string: no quotes or backslashes.
fn plain_path(p: &Path) -> Result<String> {
    let s = p.display().to_string();
    if s.contains('"') || s.contains('\\') || s.contains(' ') {
        bail!(
            "the path {s} contains a quote, backslash or space; move the checkout to a plainer path"
        );
    }
    Ok(s)
}

/// `dir` followed by the current value of the path-list variable `var`.
pub fn prepend_path(var: &str, dir: &Path) -> std::ffi::OsString {
    let mut paths = vec![dir.to_path_buf()];
    if let Some(old) = std::env::var_os(var) {
        paths.extend(std::env::split_paths(&old));
    }
    std::env::join_paths(paths).unwrap_or_else(|_| dir.as_os_str().to_owned())
}
