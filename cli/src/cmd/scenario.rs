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
            "findings": findings(&d),
            "scenario": s,
            "design": d,
        }));
    }
    let mut t = Table::new(
        format!("{name}: valid scenario, resolved design"),
        &["quantity", "value", "unit", "rule"],
    );
    t.row(["stages", &d.stack.count.to_string(), "", d.stack.count_rule.text()])
        .row(["fuel per stage", &sig(d.stack.fuel_mass_kg, 4), "kg", d.stack.fuel_rule.text()])
        .row([
            "stage height",
            &sig(d.stack.stage_height_m * 1e3, 4),
            "mm",
            d.stack.height_rule.text(),
        ])
        .row(["wet mass of the stages (without the PPU)", &sig(d.stack.wet_mass_kg, 4), "kg", ""])
        .row(["spacecraft initial mass", &sig(d.spacecraft.initial_mass_kg, 4), "kg", ""])
        .row([
            "average thrust F x throttle x duty",
            &sig(d.propulsion.average_thrust_n * 1e3, 4),
            "mN",
            "",
        ])
        .row(["exhaust velocity", &sig(d.propulsion.exhaust_velocity_m_s, 5), "m/s", ""])
        .row([
            "bus power to the thrusters",
            &sig(d.propulsion.bus_power_w, 4),
            "W",
            "F_avg c / (2 thruster.efficiency thruster.ppu_efficiency): what the FMU's \
             power.available must cover",
        ])
        .row([
            "mission Delta-V",
            &sig(d.mission.delta_v_target_m_s, 5),
            "m/s",
            d.mission.delta_v_rule.text(),
        ]);
    t.print();
    for note in findings(&d) {
        println!("note: {note}");
    }
    Ok(())
}

/// What a valid design already shows it will fail from its quick analyses (milliseconds): a
/// stack that does not fit the spacecraft (thesis eqs 3.39-3.47), a stack short of the mission
/// Delta-V at mean lifetimes or of the success requirement, a release circuit that cannot
/// release a stage, wires the static load breaks, a capacitor beyond its ratings or too slow to
/// recharge, no springs. The separation study and the launch vibration need the full review.
fn findings(d: &Design) -> Vec<String> {
    let mut out = Vec::new();
    let fit = review::analysis::mission::stack_fit(d, d.stack.count);
    if let Some(why) = fit.why_not {
        out.push(format!(
            "{why} (the review's stack checks fail; `stagesim mission` sizes the stack)"
        ));
    }
    let target = d.mission.delta_v_target_m_s;
    if let Ok(cap) = staging::exact::delta_v(&d.stage_stack(), staging::exact::FuelModel::Loaded)
        && cap < target
    {
        out.push(format!(
            "the {} stage(s) give {cap:.1} m/s at mean lifetimes (exact rocket equation) against \
             the mission's {target:.1} m/s: the Delta-V and success checks fail (`stages.count = \
             \"auto\"` sizes the stack to the success requirement)",
            d.stack.count
        ));
    }
    let need = d.requirements.success_probability;
    let p = review::analysis::success::probability_at_start(&d.model_parameters());
    if p < need {
        out.push(format!(
            "the stages reach the mission Delta-V with probability {p:.5} (exact law of the \
             loaded stages), below the required {need}: the success check fails"
        ));
    }
    if let Some(why) = review::analysis::fuse::series_string(&d.fuse_design()) {
        out.push(format!("{why}: simulate, eject and study refuse this design"));
        return out;
    }
    let quick = review::analysis::fuse::FuseOptions {
        solver: thermal_fuse::SolverOptions::default(),
        ..Default::default()
    };
    let Ok(f) = review::analysis::fuse::fuse(d, &quick) else { return out };
    if let Some(why) = &f.release.why_not {
        out.push(format!("the capacitor cannot release a stage: {why} (`stagesim fuse`)"));
    }
    let (w, e) = (&f.wire_load, &f.electronics);
    if f.check.load_margin < 0.0 {
        out.push(format!(
            "the wires hold {:.2} N each with the safety factor, the static load is {:.2} N \
             ({} governs): the wire-load check fails",
            f.check.weakest_wire_holding_n / f.options.safety_factor,
            w.load_per_wire_n,
            w.governed_by
        ));
    }
    if !e.within_voltage() {
        out.push(format!(
            "the capacitor is charged to {} V, above {:.3} V ({} x its {} V rating): the \
             capacitor-voltage check fails",
            e.charge_voltage_v,
            e.voltage_limit_v,
            d.requirements.capacitor_voltage_derating,
            e.rated_voltage_v
        ));
    }
    if !e.within_pulse_rating() {
        out.push(format!(
            "the fusing pulse peaks at {:.2} A, above the capacitor's {:.2} A pulse rating: the \
             capacitor-current check fails",
            e.peak_current_a, e.pulse_current_rating_a
        ));
    }
    let charge = e.longest_charge_s();
    if !e.recharged_in_time() {
        out.push(format!(
            "charging the capacitor takes {:.4} h, longer than a stage fires ({:.4} h): the \
             capacitor-recharge check fails",
            charge / staging::constants::HOUR,
            e.shortest_stage_firing_s / staging::constants::HOUR
        ));
    }
    for why in e.not_a_part() {
        out.push(format!("the capacitor is not a part: {why}: the capacitor-part check fails"));
    }
    if d.springs.per_interface == 0 {
        out.push(
            "no ejection springs: eject, study and the vibration model of the stack cannot run"
                .into(),
        );
    }
    out
}
