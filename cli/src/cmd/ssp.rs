//! `stagesim ssp`: the reviewed design packaged for a system simulator, as an SSP 1.0 archive
//! (`DIR/StagedPropulsion.ssp`): the FMU with the design's parameters as its start values
//! (modelDescription.xml and `resources/start-values.txt`, so importers that ignore Enumeration
//! variables still run the design's policy, material, topology and pointing law), a
//! `SystemStructure.ssd` with the FMU as component `propulsion`, and a `.ssv` parameter set with
//! every parameter, the mechanism's ejection results (separation energy, angular impulse)
//! included. ARCHITECTURE.md "FMU variables" and the FMU's documentation say what each is.

use crate::Context;
use anyhow::{Context as _, Result, bail};
use serde_json::json;
use std::io::{Read as _, Write as _};
use std::path::{Path, PathBuf};

/// Package the design as an SSP archive for a system simulator (libcosim, OMSimulator, ...).
///
/// Needs the packaged FMU (`cargo xtask fmu` writes target/fmu/StagedPropulsion.fmu) and
/// `--out DIR`. Runs the nominal ejection and the separation study of the design (about 2 s)
/// for the FMU's ejection parameters.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The packaged FMU to build on. Default: $STAGESIM_FMU, else target/fmu/StagedPropulsion.fmu
    /// beside this binary's target folder.
    #[arg(long, value_name = "FILE")]
    fmu: Option<PathBuf>,
}

/// Name of the archive in the output folder.
const ARCHIVE: &str = "StagedPropulsion.ssp";

/// Entries of the packaged FMU that the design's FMU writes anew.
const REWRITTEN: [&str; 3] =
    ["modelDescription.xml", "documentation/index.html", "resources/start-values.txt"];

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let Some(dir) = ctx.out_dir()? else {
        bail!("ssp writes {ARCHIVE} into a folder: give it with --out DIR");
    };
    let source = match &args.fmu {
        Some(p) => p.clone(),
        None => default_fmu()?,
    };
    let packaged = read_zip(&source)?;
    check_packaged(&source, &packaged)?;
    let d = ctx.design()?;
    let bar = crate::progress::bar(
        review::analysis::study::StudyOptions::default().runs as u64,
        "separation study (FMU ejection parameters)",
        "runs",
        ctx.json,
    );
    let (p, ejection) = review::analysis::eject::fmu_design(d, &|n| bar.set_position(n as u64))
        .context("mechanism analysis for the FMU's ejection parameters")?;
    bar.finish_and_clear();
    let name = ctx.scenario_name();
    let (md, experiment) = fmu::model_description_xml_for(&p, &format!("the design of {name}"))
        .map_err(anyhow::Error::msg)?;
    let mut fmu_entries: Vec<(String, Vec<u8>)> =
        packaged.into_iter().filter(|(n, _)| !REWRITTEN.contains(&n.as_str())).collect();
    fmu_entries.push(("modelDescription.xml".into(), md.into_bytes()));
    fmu_entries
        .push(("documentation/index.html".into(), fmu::doc::documentation_html_for(&p).into()));
    fmu_entries.push((format!("resources/{}", fmu::start::FILE), fmu::start::write(&p).into()));
    let fmu_bytes = zip_bytes(&fmu_entries)?;
    let ssd = fmu::ssp::system_structure("StagedPropulsion", experiment)?;
    let ssv = fmu::ssp::parameter_values(&name, &p)?;
    let archive = zip_bytes(&[
        ("SystemStructure.ssd".into(), ssd.into_bytes()),
        (fmu::ssp::FMU_PATH.into(), fmu_bytes),
        (fmu::ssp::SSV_PATH.into(), ssv.into_bytes()),
    ])?;
    let out = dir.join(ARCHIVE);
    std::fs::write(&out, &archive).with_context(|| format!("writing {}", out.display()))?;
    let guid = fmu::xml::guid_for(&p);
    if ctx.json {
        ctx.print_json(&json!({
            "archive": out.display().to_string(),
            "fmu_source": source.display().to_string(),
            "guid": guid,
            "default_experiment": {"start_s": experiment.start, "stop_s": experiment.stop,
                                   "step_s": experiment.step},
            "ejection": ejection,
            "fmu_parameters": start_values(&p),
        }))?;
    } else {
        println!("wrote {} ({} bytes) for {name}", out.display(), archive.len());
        println!("  SystemStructure.ssd            component `{}`", fmu::ssp::COMPONENT);
        println!("  {}  start values = the design (GUID {guid})", fmu::ssp::FMU_PATH);
        println!("  {}  every parameter but the enumerations", fmu::ssp::SSV_PATH);
        println!(
            "  ejection: separation energy {:.4} mJ (relative speed {:.4} m/s), angular impulse \
             {:.4e} N m s (rest of the stack at its p99 rate {:.3} deg/s)",
            ejection.separation_energy_j * 1e3,
            ejection.relative_speed_m_s,
            ejection.angular_impulse_n_m_s,
            ejection.bus_tip_off_p99_deg_s
        );
        println!(
            "  default experiment: 0 to {} s ({:.1} d) at {} s steps",
            experiment.stop,
            experiment.stop / review::units::DAY,
            experiment.step
        );
    }
    Ok(())
}

/// The FMU's start values as a JSON object by variable name: numbers, booleans, and
/// enumerations by item name.
fn start_values(
    p: &review::staging::model::Parameters,
) -> serde_json::Map<String, serde_json::Value> {
    use fmu::vars::Kind;
    fmu::start::values(p)
        .map(|(v, x)| {
            let value = match v.kind {
                Kind::Real | Kind::Integer => json!(x),
                Kind::Boolean => json!(x != 0.0),
                Kind::Enumeration(_) => json!(fmu::start::text(v, x)),
            };
            (v.name.to_string(), value)
        })
        .collect()
}

/// `$STAGESIM_FMU`, else `target/fmu/StagedPropulsion.fmu` of the target folder this binary
/// was built in (`target/release/stagesim` -> `target/fmu/`).
fn default_fmu() -> Result<PathBuf> {
    if let Some(p) = std::env::var_os("STAGESIM_FMU") {
        return Ok(PathBuf::from(p));
    }
    let exe = std::env::current_exe().context("locating the stagesim binary")?;
    let target = exe.parent().and_then(Path::parent).context("the binary's target folder")?;
    Ok(target.join("fmu/StagedPropulsion.fmu"))
}

/// Every file entry of the zip archive at `path`, in archive order.
fn read_zip(path: &Path) -> Result<Vec<(String, Vec<u8>)>> {
    let file = std::fs::File::open(path).with_context(|| {
        format!(
            "opening the packaged FMU {}: build it with `cargo xtask fmu`, or give --fmu FILE",
            path.display()
        )
    })?;
    let mut zip = zip::ZipArchive::new(file)
        .with_context(|| format!("{} is not an FMU (zip) archive", path.display()))?;
    let mut entries = Vec::new();
    for i in 0..zip.len() {
        let mut f = zip.by_index(i).with_context(|| format!("reading {}", path.display()))?;
        if f.is_dir() {
            continue;
        }
        let name = f
            .name()
            .with_context(|| format!("entry {i} of {} has no readable name", path.display()))?
            .into_owned();
        let mut data = Vec::new();
        f.read_to_end(&mut data)
            .with_context(|| format!("reading {name} in {}", path.display()))?;
        entries.push((name, data));
    }
    Ok(entries)
}

/// The packaged FMU must be this build's: its modelDescription.xml declares the GUID of this
/// binary's variable table, and it has the shared library.
fn check_packaged(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<()> {
    let md = entries
        .iter()
        .find(|(n, _)| n == "modelDescription.xml")
        .with_context(|| format!("{} has no modelDescription.xml: not an FMU", path.display()))?;
    let ours = fmu::xml::guid();
    if !String::from_utf8_lossy(&md.1).contains(&format!("guid=\"{ours}\"")) {
        bail!(
            "{} is not the FMU of this stagesim build (its GUID is not {ours}): package it anew \
             with `cargo xtask fmu`, or give the matching one with --fmu FILE",
            path.display()
        );
    }
    let lib = format!("binaries/linux64/{}.so", fmu::xml::MODEL_IDENTIFIER);
    if !entries.iter().any(|(n, _)| *n == lib) {
        bail!("{} has no {lib}", path.display());
    }
    Ok(())
}

/// A deflated zip archive of `entries`.
fn zip_bytes(entries: &[(String, Vec<u8>)]) -> Result<Vec<u8>> {
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, data) in entries {
        zip.start_file(name.as_str(), opts).with_context(|| format!("adding {name}"))?;
        zip.write_all(data).with_context(|| format!("writing {name}"))?;
    }
    Ok(zip.finish().context("finishing the archive")?.into_inner())
}
