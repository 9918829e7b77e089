//! `stagesim scenario`: print the default scenario or check a scenario file.

use crate::Context;
use crate::context::load_scenario;
use crate::scenario::DEFAULT_TOML;
use crate::table::{Table, sig};
use anyhow::{Result, bail};
use std::path::PathBuf;

/// Print the default scenario, or check a scenario file.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print the embedded default scenario (commented TOML with units) to standard output.
    #[arg(long, conflicts_with = "check")]
    print_default: bool,

    /// Check a scenario file: report every problem with its key, value and accepted range.
    #[arg(long, value_name = "FILE")]
    check: Option<PathBuf>,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    if args.print_default {
        print!("{DEFAULT_TOML}");
        return Ok(());
    }
    let Some(path) = &args.check else {
        bail!(
            "nothing to do: give --print-default or --check FILE (see `stagesim scenario --help`)"
        );
    };
    let s = load_scenario(path)?;
    if ctx.json {
        return ctx.print_json(&serde_json::json!({
            "file": path,
            "valid": true,
            "scenario": s,
            "derived_si": {
                "fuel_mass_per_stage_kg": s.fuel_mass_kg(),
                "stack_wet_mass_kg": s.stack_mass_kg(),
                "exhaust_velocity_m_s": s.exhaust_velocity_m_s(),
                "thrust_n": s.thrust_n(),
                "lifetime_s": s.lifetime_s(),
            },
        }));
    }
    let mut t =
        Table::new(format!("{}: valid scenario", path.display()), &["quantity", "value", "unit"]);
    t.row(["stages", &s.stages.count.to_string(), ""])
        .row(["fuel per stage (F L / c unless given)", &sig(s.fuel_mass_kg(), 4), "kg"])
        .row(["wet stack mass", &sig(s.stack_mass_kg(), 4), "kg"])
        .row(["spacecraft initial mass", &sig(s.spacecraft.initial_mass_kg, 4), "kg"])
        .row(["exhaust velocity", &sig(s.exhaust_velocity_m_s(), 5), "m/s"]);
    t.print();
    Ok(())
}
