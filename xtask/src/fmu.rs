//! `cargo xtask fmu`: builds the `fmu` crate in release mode and packages
//! `target/fmu/StagedPropulsion.fmu` (FMI 2.0 section 2.3): `modelDescription.xml` and
//! `documentation/index.html` written by the crate's `model-description` binary from its variable
//! table, and `binaries/linux64/StagedPropulsion.so` (the cdylib, renamed to the modelIdentifier).
//!
//! The shipped library is what integration engineers load into their simulators, on machines
//! older than the build machine, so it is built apart from the workspace's own builds:
//! - with `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17` (the `cargo-zigbuild` and
//!   `ziglang` wheels in the venv): zig links against glibc 2.17 symbol versions, so the library
//!   loads on glibc 2.17+ (manylinux2014) instead of needing the build machine's glibc;
//! - with `CARGO_ENCODED_RUSTFLAGS` replacing the config's rustflags: no `-rpath` into
//!   target/mujoco/lib (the generated cargo config adds it for every crate; the FMU links no
//!   MuJoCo), `-C strip=symbols`, and the workspace and cargo-home paths remapped, so no build
//!   path of this machine ends up in the library;
//! - into its own target folder (`target/x86_64-unknown-linux-gnu/`), so it does not rebuild or
//!   disturb the host builds.

use crate::cmd::run_checked;
use crate::provision::Provisioned;
use anyhow::{Context, Result, bail};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// `modelIdentifier` of the FMU (the crate's `xml::MODEL_IDENTIFIER`; checked below against the
/// generated modelDescription.xml).
const MODEL_IDENTIFIER: &str = "StagedPropulsion";

/// The target triple of the shipped library: x86_64 Linux, glibc symbol versions <= 2.17.
pub const TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// Builds and packages the FMU; returns the archive's path.
pub fn package(root: &Path, env: &Provisioned) -> Result<PathBuf> {
    eprintln!("xtask: cargo build --release -p fmu --bin model-description");
    run_checked(
        env.cargo(root).args(["build", "--release", "-p", "fmu", "--bin", "model-description"]),
        "release build of the fmu crate's model-description binary failed",
    )?;
    let release = env.target_dir(root).join("release");
    let lib = build_shipped_library(root, env)?;
    let stage = root.join("target/fmu/staging");
    if stage.exists() {
        std::fs::remove_dir_all(&stage).with_context(|| format!("clearing {}", stage.display()))?;
    }
    std::fs::create_dir_all(&stage).with_context(|| format!("creating {}", stage.display()))?;
    run_checked(
        Command::new(release.join("model-description")).arg(&stage),
        "writing modelDescription.xml and documentation failed",
    )?;
    let xml = std::fs::read_to_string(stage.join("modelDescription.xml"))
        .context("reading modelDescription.xml")?;
    if !xml.contains(&format!("modelIdentifier=\"{MODEL_IDENTIFIER}\"")) {
        bail!("modelDescription.xml does not declare modelIdentifier {MODEL_IDENTIFIER}");
    }
    let so = std::fs::read(&lib).with_context(|| format!("reading {}", lib.display()))?;
    let html =
        std::fs::read(stage.join("documentation/index.html")).context("reading documentation")?;
    let out = root.join("target/fmu").join(format!("{MODEL_IDENTIFIER}.fmu"));
    let file =
        std::fs::File::create(&out).with_context(|| format!("creating {}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), &so),
        ("documentation/index.html".into(), &html),
    ];
    for (name, data) in entries {
        zip.start_file(name.as_str(), opts).with_context(|| format!("adding {name}"))?;
        zip.write_all(data).with_context(|| format!("writing {name}"))?;
    }
    zip.finish().context("finishing the .fmu archive")?;
    eprintln!("xtask: {} ({} bytes, stripped, glibc >= 2.17)", lib.display(), so.len());
    std::fs::remove_dir_all(&stage).ok();
    eprintln!("xtask: packaged {}", out.display());
    Ok(out)
}

/// `cargo zigbuild` of the fmu cdylib for [`TARGET`] with the shipped library's flags (see the
/// module doc); returns the built `libfmu.so`.
fn build_shipped_library(root: &Path, env: &Provisioned) -> Result<PathBuf> {
    let venv_bin = env.python.parent().context("the venv's bin folder")?.to_path_buf();
    let zigbuild = venv_bin.join("cargo-zigbuild");
    if !zigbuild.is_file() {
        bail!(
            "{} is missing: cargo-zigbuild is pinned in cosim-tests/requirements.txt; run `cargo xtask setup`",
            zigbuild.display()
        );
    }
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
        .context("neither CARGO_HOME nor HOME is set")?;
    // Replaces (not extends) every rustflags of the cargo config, the rpath among them.
    let flags = [
        "-Cstrip=symbols".to_string(),
        format!("--remap-path-prefix={}=stagesim", root.display()),
        format!("--remap-path-prefix={}=cargo", cargo_home.display()),
    ]
    .join("\u{1f}");
    eprintln!("xtask: cargo zigbuild --release -p fmu --lib --target {TARGET}");
    let status = Command::new(&zigbuild)
        .args(["zigbuild", "--release", "-p", "fmu", "--lib", "--target", TARGET])
        .current_dir(root)
        .env("CARGO_ENCODED_RUSTFLAGS", flags)
        // zig comes from the venv's ziglang wheel (`python3 -m ziglang`), found through PATH.
        .env("PATH", crate::provision::prepend_path("PATH", &venv_bin))
        .status()
        .context("starting cargo-zigbuild")?;
    if !status.success() {
        bail!("cargo zigbuild of the fmu library failed ({status})");
    }
    // cargo-zigbuild strips the glibc suffix from the triple for the target folder.
    let lib = env.target_dir(root).join("x86_64-unknown-linux-gnu/release/libfmu.so");
    if !lib.is_file() {
        bail!("{} was not built", lib.display());
    }
    Ok(lib)
}
