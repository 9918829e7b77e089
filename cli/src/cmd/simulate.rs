//! `stagesim simulate`: the time-domain staged-propulsion model — the one the FMU exports — run on
//! the scenario at a fixed communication step, as a system simulator would drive it.

use crate::Context;
use crate::cmd::mission::stack_from_scenario;
use crate::plot::Chart;
use crate::scenario::{self as sc, Scenario, Target};
use crate::table::{Table, sig};
use anyhow::{Context as _, Result, bail};
use serde_json::json;
use staging::analytic;
use staging::model::{Model, Parameters, Pointing, Policy};
use std::fmt::Write as _;

/// Run the time-domain model (the FMU's behaviour) on the scenario.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Communication step, h.
    #[arg(long, default_value_t = 6.0, value_name = "H")]
    step_h: f64,

    /// Simulated time limit, days (the run also ends at escape or when no stage is left).
    #[arg(long, default_value_t = 400.0, value_name = "DAYS")]
    max_days: f64,

    /// Seed of the stage lifetimes (0: every stage has the mean lifetime).
    #[arg(long, default_value_t = 0)]
    lifetime_seed: u64,
}

/// The model parameters of a scenario (SI). The mission Delta-V of an escape target is paper
/// eq 26 applied to the stack.
pub fn model_parameters(s: &Scenario) -> Result<Parameters> {
    let delta_v_target = match s.mission.target {
        Target::DeltaV => s.mission.delta_v_m_s,
        Target::Escape => {
            let scale = match s.orbit.pointing {
                sc::Pointing::Angular => analytic::Pointing::Angular,
                sc::Pointing::Velocity => analytic::Pointing::Velocity,
            }
            .scale_factor();
            analytic::stack_escape_delta_v(
                &stack_from_scenario(s),
                s.orbit.mu_m3_s2,
                s.initial_radius_m(),
                scale,
            )
            .context("escape Delta-V of the scenario (paper eq 26)")?
        }
    };
    Ok(Parameters {
        initial_mass: s.spacecraft.initial_mass_kg,
        stage_count: s.stages.count,
        stage_dry_mass: s.stages.dry_mass_kg,
        stage_fuel_mass: s.fuel_mass_kg(),
        lifetime: s.lifetime_s(),
        lifetime_sigma: s.lifetime_sigma_s(),
        lifetime_seed: 0,
        thrust: s.thrust_n(),
        specific_impulse: s.thruster.specific_impulse_s,
        duty_cycle: s.thruster.duty_cycle,
        delta_v_target,
        success_sigmas: s.mission.success_sigmas,
        policy: match s.staging.policy {
            sc::Policy::FireToLifetime => Policy::FireToLifetime,
            sc::Policy::ImmediateEject => Policy::ImmediateEject,
            sc::Policy::HoldAndEject => Policy::HoldAndEject,
            sc::Policy::BackloadedOptimum => Policy::BackloadedOptimum,
        },
        capacitance: s.staging.capacitance_f,
        esr: s.staging.esr_ohm,
        charge_voltage: s.staging.charge_voltage_v,
        charge_power: s.staging.charge_power_w,
        wire_material: s.staging.wire_material.material(),
        wire_diameter: s.staging.wire_diameter_mm * 1e-3,
        wire_length: s.staging.wire_length_mm * 1e-3,
        wires_per_stage: s.staging.mechanisms_per_stage,
        orbit_enabled: s.orbit.enabled,
        orbit_mu: s.orbit.mu_m3_s2,
        orbit_initial_radius: s.initial_radius_m(),
        orbit_pointing: match s.orbit.pointing {
            sc::Pointing::Angular => Pointing::Angular,
            sc::Pointing::Velocity => Pointing::Velocity,
        },
    })
}

/// One communication point of the run.
struct Sample {
    t: f64,
    mass: f64,
    fuel: f64,
    delta_v: f64,
    capacity: f64,
    active: u32,
    ejected: u32,
    state: &'static str,
    r: f64,
    energy: f64,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    if !(args.step_h.is_finite() && args.step_h > 0.0) {
        bail!("--step-h = {}: must be a communication step > 0 h", args.step_h);
    }
    if !(args.max_days.is_finite() && args.max_days > 0.0) {
        bail!("--max-days = {}: must be > 0 days", args.max_days);
    }
    let mut params = model_parameters(&ctx.scenario)?;
    params.lifetime_seed = args.lifetime_seed;
    let mut model = Model::new(&params).context("setting up the time-domain model")?;
    let dt = args.step_h * 3600.0;
    let t_end = args.max_days * 86_400.0;
    let mut samples = vec![sample(&model)];
    let (mut escape, mut exhausted, mut releases) = (None, None, Vec::new());
    while model.time() < t_end && escape.is_none() && exhausted.is_none() {
        let t = model.time();
        let report = model.step(t, dt.min(t_end - t)).context("stepping the model")?;
        escape = escape.or(report.escape_time);
        exhausted = exhausted.or(report.exhausted_time);
        if report.stages_released > 0 {
            releases.push(report.last_release_time.unwrap_or(model.time()));
        }
        samples.push(sample(&model));
    }
    let last = model.outputs();

    if let Some(dir) = ctx.out_dir()? {
        write_outputs(dir, &samples, params.delta_v_target)?;
    }
    let json = json!({
        "model": "staging::model (the FMU's model), communication step as given",
        "communication_step_s": dt,
        "steps": samples.len() - 1,
        "lifetime_seed": args.lifetime_seed,
        "fuse_time_s": model.fuse_time(),
        "delta_v_target_m_s": params.delta_v_target,
        "escape_time_s": escape,
        "exhausted_time_s": exhausted,
        "release_times_s": releases,
        "final": {
            "time_s": model.time(),
            "mass_kg": last.mass,
            "delta_v_m_s": last.delta_v,
            "delta_v_capacity_m_s": last.delta_v_capacity,
            "stages_ejected": last.stages_ejected,
            "active_stage": last.active_stage,
            "total_firing_time_s": last.total_firing_time,
            "success_probability": last.success_probability,
            "orbit_escaped": last.orbit_escaped,
            "orbit_r_m": last.orbit_r,
            "orbit_specific_energy_j_per_kg": last.orbit_specific_energy,
        },
    });
    if ctx.json {
        return ctx.print_json(&json);
    }
    let mut t = Table::new(
        format!("Time-domain model (the FMU's), {} h communication steps", sig(args.step_h, 3)),
        &["quantity", "value", "unit"],
    );
    let days = |s: Option<f64>| s.map(|v| sig(v / 86_400.0, 5)).unwrap_or_else(|| "—".into());
    t.row(["fuse time per release", &sig(model.fuse_time() * 1e3, 4), "ms"])
        .row(["escape time", &days(escape), "days"])
        .row(["all stages spent at", &days(exhausted), "days"])
        .row(["stages ejected", &last.stages_ejected.to_string(), ""])
        .row(["Delta-V delivered", &sig(last.delta_v, 5), "m/s"])
        .row(["Delta-V target", &sig(params.delta_v_target, 5), "m/s"])
        .row(["final mass", &sig(last.mass, 5), "kg"])
        .row(["total firing time", &sig(last.total_firing_time / 3600.0, 5), "h"]);
    t.print();
    Ok(())
}

fn sample(m: &Model) -> Sample {
    let o = m.outputs();
    Sample {
        t: m.time(),
        mass: o.mass,
        fuel: o.fuel_mass,
        delta_v: o.delta_v,
        capacity: o.delta_v_capacity,
        active: o.active_stage,
        ejected: o.stages_ejected,
        state: o.staging_state.id(),
        r: o.orbit_r,
        energy: o.orbit_specific_energy,
    }
}

fn write_outputs(dir: &std::path::Path, samples: &[Sample], target: f64) -> Result<()> {
    let mut csv = String::from(
        "time_h,mass_kg,fuel_kg,delta_v_m_s,delta_v_capacity_m_s,active_stage,stages_ejected,\
         staging_state,orbit_r_km,specific_energy_j_per_kg\n",
    );
    for s in samples {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{}",
            s.t / 3600.0,
            s.mass,
            s.fuel,
            s.delta_v,
            s.capacity,
            s.active,
            s.ejected,
            s.state,
            s.r / 1e3,
            s.energy
        );
    }
    let path = dir.join("simulate_timeseries.csv");
    std::fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    let days = |f: fn(&Sample) -> f64| -> Vec<(f64, f64)> {
        samples.iter().map(|s| (s.t / 86_400.0, f(s))).collect()
    };
    Chart::new(
        "Delta-V delivered and still available (time-domain model)",
        "time (days)",
        "Delta-V (m/s)",
    )
    .line("delivered", &days(|s| s.delta_v))
    .dashed("delivered + capacity of the rest", &days(|s| s.delta_v + s.capacity))
    .hline(target, "mission target")
    .save(&dir.join("simulate_delta_v.png"))?;
    Chart::new("Spacecraft mass (stages drop with their unburnt fuel)", "time (days)", "mass (kg)")
        .line("mass", &days(|s| s.mass))
        .save(&dir.join("simulate_mass.png"))?;
    if samples.iter().any(|s| s.r > 0.0) {
        Chart::new("Orbit radius (embedded planar orbit)", "time (days)", "radius (km)")
            .line("r", &days(|s| s.r / 1e3))
            .save(&dir.join("simulate_radius.png"))?;
    }
    Ok(())
}
