//! `cargo xtask fmu`: builds the `fmu` crate in release mode and packages
//! `target/fmu/StagedPropulsion.fmu` (FMI 2.0 section 2.3): `modelDescription.xml` and
//! `documentation/index.html` written by the crate's `model-description` binary from its variable
//! table, and `binaries/linux64/StagedPropulsion.so` (the cdylib, renamed to the modelIdentifier).

use crate::cmd::run_checked;
use crate::provision::Provisioned;
use anyhow::{Context, Result, bail};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// `modelIdentifier` of the FMU (the crate's `xml::MODEL_IDENTIFIER`; checked below against the
/// generated modelDescription.xml).
const MODEL_IDENTIFIER: &str = "StagedPropulsion";

/// Builds and packages the FMU; returns the archive's path.
pub fn package(root: &Path, env: &Provisioned) -> Result<PathBuf> {
    eprintln!("xtask: cargo build --release -p fmu");
    run_checked(
        env.cargo(root).args(["build", "--release", "-p", "fmu"]),
        "release build of the fmu crate failed",
    )?;
    let release = env.target_dir(root).join("release");
    let lib = release.join("libfmu.so");
    if !lib.is_file() {
        bail!("{} was not built", lib.display());
    }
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
    std::fs::remove_dir_all(&stage).ok();
    eprintln!("xtask: packaged {}", out.display());
    Ok(out)
}
