//! `stagesim scenario`: print the default scenario or check a scenario file.

use crate::Context;
use crate::context::load_scenario;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result, bail};
use review::Design;
use review::scenario::DEFAULT_TOML;
use std::path::PathBuf;

/// Print the default scenario, or check a scenario file and show the design it resolves to.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print the embedded default scenario (commented TOML with units) to standard output.
    #[arg(long, conflicts_with = "check")]
    print_default: bool,

    /// Check a scenario file (without FILE: the `--scenario` in force, or the default), with any
    /// `--set` overrides: report every problem with its key, value and accepted range, or show
    /// the resolved design (what each "auto" became).
    #[arg(long, value_name = "FILE", num_args = 0..=1)]
    check: Option<Option<PathBuf>>,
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
    let (s, name) = match path {
        Some(p) => {
            (load_scenario(Some(p), &ctx.overrides)?, format!("scenario file {}", p.display()))
        }
        None => (ctx.scenario.clone(), ctx.scenario_name()),
    };
    let d = Design::resolve(&s).with_context(|| name.clone())?;
    if ctx.json {
        return ctx.print_json(&serde_json::json!({
            "scenario_name": name,
            "valid": true,
            "findings": review::findings::findings(&d),
            "scenario": s,
            "design": d,
        }));
    }
    let mut t = Table::new(
        format!("{name}: valid scenario, resolved design"),
        &["quantity", "value", "unit", "rule"],
    );
    t.row(["stages", &d.stack().count.to_string(), "", d.stack().count_rule.text()])
        .row(["fuel per stage", &sig(d.stack().fuel_mass_kg, 4), "kg", d.stack().fuel_rule.text()])
        .row([
            "stage height",
            &sig(d.stack().stage_height_m * 1e3, 4),
            "mm",
            d.stack().height_rule.text(),
        ])
        .row(["wet mass of the stages (without the PPU)", &sig(d.stack().wet_mass_kg, 4), "kg", ""])
        .row(["spacecraft initial mass", &sig(d.spacecraft().initial_mass_kg, 4), "kg", ""])
        .row([
            "average thrust F x throttle x duty",
            &sig(d.propulsion().average_thrust_n * 1e3, 4),
            "mN",
            "",
        ])
        .row(["exhaust velocity", &sig(d.propulsion().exhaust_velocity_m_s, 5), "m/s", ""])
        .row([
            "bus power to the thrusters",
            &sig(d.propulsion().bus_power_w, 4),
            "W",
            "F_avg c / (2 thruster.efficiency thruster.ppu_efficiency): what the FMU's \
             power.available must cover",
        ])
        .row([
            "mission Delta-V",
            &sig(d.mission().delta_v_target_m_s, 5),
            "m/s",
            d.mission().delta_v_rule.text(),
        ]);
    t.print();
    for note in review::findings::findings(&d) {
        println!("note: {note}");
    }
    Ok(())
}
