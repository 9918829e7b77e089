//! `stagesim mjcf`: write the scenario's stack as MJCF (ejection model of a stage, or the modal
//! model), or check a file against the generator and load it in MuJoCo.

use crate::Context;
use anyhow::{Context as _, Result, bail};
use review::mechanism::mjcf::{
    DEFAULT_WIRE_STIFFNESS_N_PER_M, EJECTION_TIMESTEP_S, MODAL_TIMESTEP_S, ejection_mjcf,
    modal_mjcf,
};
use review::mechanism::{EjectionModel, mjcf::read_ejection_layout};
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
    /// The modal model (bus fixed, wires as springs) instead of the ejection model.
    #[arg(long)]
    modal: bool,
    /// Stage the ejection model ejects, 1 = outermost.
    #[arg(long, default_value_t = 1, value_name = "K")]
    stage: usize,
    /// Wire stiffness A E / L of the modal model, N/m.
    #[arg(long, default_value_t = DEFAULT_WIRE_STIFFNESS_N_PER_M, value_name = "N/M")]
    wire_stiffness_n_per_m: f64,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let d = ctx.design()?.stack_design()?;
    let xml = if args.modal {
        modal_mjcf(&d, args.wire_stiffness_n_per_m, MODAL_TIMESTEP_S)?
    } else {
        ejection_mjcf(&d, args.stage, EJECTION_TIMESTEP_S)?
    };
    if let Some(path) = &args.check {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        let identical = text == xml;
        let name = path.display().to_string();
        let found = if args.modal {
            review::mechanism::eject::check_loads(&text, &name)?;
            json!({"loaded": true})
        } else {
            let l = read_ejection_layout(&text, &name)?;
            EjectionModel::from_mjcf(&text, &name)?;
            json!({"loaded": true, "stage": l.stage, "lower": l.lower, "wires": l.wires, "springs": l.springs,
                   "plunger_travel_m": l.plunger_travel_m})
        };
        if ctx.json {
            ctx.print_json(
                &json!({"file": name, "identical_to_generator": identical, "model": found}),
            )?;
        } else {
            println!(
                "{name}: loads in MuJoCo; {}",
                if identical {
                    "byte-identical to the generator"
                } else {
                    "DIFFERS from the generator (edited or another scenario)"
                }
            );
            println!("elements: {found}");
        }
        if !identical {
            bail!(
                "{name} differs from the model the generator writes for {} (write it anew with \
                 `stagesim mjcf --write {name}`)",
                ctx.scenario_name()
            );
        }
        return Ok(());
    }
    match &args.write {
        Some(p) => {
            std::fs::write(p, &xml).with_context(|| format!("writing {}", p.display()))?;
            if !ctx.json {
                println!("wrote {} ({} bytes)", p.display(), xml.len());
            } else {
                ctx.print_json(&json!({"file": p.display().to_string(), "bytes": xml.len()}))?;
            }
        }
        None => {
            if args.stage == 0 {
                bail!("--stage must be >= 1");
            }
            if ctx.json {
                // The model as a JSON string, with what it is a model of.
                ctx.print_json(&json!({
                    "model": if args.modal { "modal" } else { "ejection" },
                    "stage": (!args.modal).then_some(args.stage),
                    "bytes": xml.len(),
                    "mjcf": xml,
                }))?;
            } else {
                print!("{xml}");
            }
        }
    }
    Ok(())
}
