//! `stagesim mjcf`: write the scenario's stack as MJCF (ejection model of a stage, or the modal
//! model), or check a file against the generator and load it in MuJoCo.

use crate::Context;
use anyhow::{Context as _, Result, bail};
use review::analysis::mjcf::MjcfRequest;
use serde_json::json;
use std::path::PathBuf;

/// Write or check an MJCF model of the stack.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Write the model to FILE (default: print it).
    #[arg(long, value_name = "FILE")]
    write: Option<PathBuf>,
    /// Check FILE: byte-compare with the generator (ejection model of --stage, or --modal) and
    /// load it in MuJoCo, reporting the elements found.
    #[arg(long, value_name = "FILE")]
    check: Option<PathBuf>,
    #[command(flatten)]
    request: MjcfRequest,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let d = ctx.design()?;
    let r = &args.request;
    if let Some(path) = &args.check {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let name = path.display().to_string();
        let c = r.check(d, &text, &name)?;
        if ctx.json {
            ctx.print_json(&c)?;
        } else {
            println!(
                "{name}: loads in MuJoCo; {}",
                if c.identical_to_generator {
                    "byte-identical to the generator"
                } else {
                    "DIFFERS from the generator (edited or another scenario)"
                }
            );
            println!("elements: {}", serde_json::to_string(&c.model)?);
        }
        if !c.identical_to_generator {
            bail!(
                "{name} differs from the model the generator writes for {} (write it anew with \
                 `stagesim mjcf --write {name}`)",
                ctx.scenario_name()
            );
        }
        return Ok(());
    }
    let m = r.run(d)?;
    match &args.write {
        Some(p) => {
            std::fs::write(p, &m.mjcf).with_context(|| format!("writing {}", p.display()))?;
            if !ctx.json {
                println!("wrote {} ({} bytes)", p.display(), m.bytes);
            } else {
                ctx.print_json(&json!({"file": p.display().to_string(), "bytes": m.bytes}))?;
            }
        }
        // The model as a JSON string, with what it is a model of.
        None if ctx.json => ctx.print_json(&m)?,
        None => print!("{}", m.mjcf),
    }
    Ok(())
}
