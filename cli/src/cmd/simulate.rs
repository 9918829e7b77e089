//! `stagesim simulate`: the time-domain staged-propulsion model — the one the FMU exports — run on
//! the scenario at a fixed communication step, as a system simulator would drive it.

use crate::Context;
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::simulate::{self, SimulateRequest, Simulation, Snapshot};
use review::units::{DAY, HOUR};
use std::fmt::Write as _;

/// Run the time-domain model (the FMU's behaviour) on the design.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: SimulateRequest,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let sim = args.request.run(ctx.design()?).context("time-domain model")?;
    if let Some(dir) = ctx.out_dir()? {
        write_outputs(dir, &sim)?;
    }
    if ctx.json {
        return ctx.print_json(&sim);
    }
    print_table(&sim);
    Ok(())
}

/// The readable rendering of a [`Simulation`].
pub fn print_table(sim: &Simulation) {
    let mut t = Table::new(
        format!(
            "Time-domain model (the FMU's), {} h communication steps: ended by {}",
            sig(sim.options.step_s / HOUR, 3),
            sim.ending.text()
        ),
        &["quantity", "value", "unit"],
    );
    let days = |s: Option<f64>, what: &str| {
        s.map(|v| sig(v / DAY, 5)).unwrap_or_else(|| format!("not reached ({what})"))
    };
    let limit = format!("limit {} days", sig(sim.options.max_time_s / DAY, 4));
    t.row(["fuse time per release", &sig(sim.fuse_time_s * 1e3, 4), "ms"])
        .row(["escape time", &days(sim.escape_time_s, &limit), "days"])
        .row(["all stages spent at", &days(sim.exhausted_time_s, &limit), "days"])
        .row([
            if sim.ending == simulate::Ending::TimeLimit {
                "run ended at (last communication point)"
            } else {
                "run ended at (the event that ended it)"
            },
            &days(Some(sim.last.time_s), ""),
            "days",
        ])
        .row(["stages ejected by then", &sim.last.stages_ejected.to_string(), ""])
        .row(["Delta-V delivered by then", &sig(sim.last.delta_v_m_s, 5), "m/s"])
        .row(["Delta-V target", &sig(sim.delta_v_target_m_s, 5), "m/s"])
        .row([
            "success probability at t = 0",
            &sig(100.0 * sim.initial.success_probability, 5),
            "%",
        ])
        .row(["mass at the end of the run", &sig(sim.last.mass_kg, 5), "kg"])
        .row(["bus power to propulsion at t = 0", &sig(sim.initial.power_demand_w, 4), "W"])
        .row(["bus energy drawn by the end", &sig(sim.last.power_energy_drawn_j / 3.6e6, 5), "kWh"])
        .row([
            "thruster-on time by then, all stages",
            &sig(sim.last.total_firing_time_s / HOUR, 5),
            "h",
        ]);
    for c in &sim.options.inputs {
        t.row(["input change", &c.to_string(), ""]);
    }
    t.print();
}

/// `simulate_timeseries.csv` and the PNG plots (Delta-V, mass, radius) of a run under `--out`.
pub fn write_outputs(dir: &std::path::Path, sim: &Simulation) -> Result<()> {
    let (samples, target) = (&sim.samples, sim.delta_v_target_m_s);
    let mut csv = String::from(
        "time_h,mass_kg,fuel_kg,delta_v_m_s,delta_v_capacity_m_s,active_stage,stages_ejected,\
         staging_state,orbit_r_km,specific_energy_j_per_kg,power_demand_w,energy_drawn_j\n",
    );
    for s in samples {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            s.time_s / HOUR,
            s.mass_kg,
            s.fuel_mass_kg,
            s.delta_v_m_s,
            s.delta_v_capacity_m_s,
            s.active_stage,
            s.stages_ejected,
            s.staging_state,
            s.orbit_r_m / 1e3,
            s.orbit_specific_energy_j_per_kg,
            s.power_demand_w,
            s.power_energy_drawn_j
        );
    }
    let path = dir.join("simulate_timeseries.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    let days = |f: fn(&Snapshot) -> f64| -> Vec<(f64, f64)> {
        samples.iter().map(|s| (s.time_s / DAY, f(s))).collect()
    };
    Chart::new(
        "Delta-V delivered and still available (time-domain model)",
        "time (days)",
        "Delta-V (m/s)",
    )
    .line("delivered", &days(|s| s.delta_v_m_s))
    .dashed("delivered + capacity of the rest", &days(|s| s.delta_v_m_s + s.delta_v_capacity_m_s))
    .hline(target, "mission target")
    .save(&dir.join("simulate_delta_v.png"))?;
    Chart::new("Spacecraft mass (stages drop with their unburnt fuel)", "time (days)", "mass (kg)")
        .line("mass", &days(|s| s.mass_kg))
        .save(&dir.join("simulate_mass.png"))?;
    if samples.iter().any(|s| s.orbit_r_m > 0.0) {
        Chart::new("Orbit radius (embedded planar orbit)", "time (days)", "radius (km)")
            .line("r", &days(|s| s.orbit_r_m / 1e3))
            .save(&dir.join("simulate_radius.png"))?;
    }
    Ok(())
}
