//! `stagesim study`: Monte Carlo separation study (mechanism crate): spring stiffness and
//! free-length tolerances, release-time skew, CG offset; percentiles (1, 50, 99) of separation
//! velocity, tip-off rate and minimum clearance, re-contact probability. Seeded and parallel;
//! progress bar. `--out DIR` writes `study_runs.csv`, `study_summary.json`, and the PNGs
//! `study_separation_hist.png`, `study_tip_off_hist.png`, `study_tip_off_vs_skew.png`,
//! `study_side_view.png` (one run).

use crate::Context;
use crate::cmd::eject::{release_times, stack_design};
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use indicatif::{ProgressBar, ProgressStyle};
use mechanism::study::{Percentiles, StudyConfig, StudyTolerances, run_study};
use mechanism::{EjectionModel, EjectionSettings};
use serde_json::{Value, json};
use std::fmt::Write as _;

/// Monte Carlo separation study.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Number of runs.
    #[arg(long, default_value_t = 1000)]
    runs: usize,
    /// Seed of the random streams.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Stage ejected, 1 = outermost.
    #[arg(long, default_value_t = 1, value_name = "K")]
    stage: usize,
    /// Spring-rate tolerance, percent (1 sigma).
    #[arg(long, default_value_t = 5.0, value_name = "PCT")]
    stiffness_sigma_pct: f64,
    /// Free-length tolerance, mm (1 sigma).
    #[arg(long, default_value_t = 0.1, value_name = "MM")]
    free_length_sigma_mm: f64,
    /// Release-time scatter per wire, ms (1 sigma; thermal-fuse skew studies give this).
    #[arg(long, default_value_t = 2.0, value_name = "MS")]
    release_sigma_ms: f64,
    /// CG offset in x and y, mm (1 sigma).
    #[arg(long, default_value_t = 0.5, value_name = "MM")]
    cg_sigma_mm: f64,
    /// Simulated span of each run, s.
    #[arg(long, default_value_t = 0.3, value_name = "S")]
    duration_s: f64,
}

fn pj(p: &Percentiles) -> Value {
    json!({"p01": p.p01, "p50": p.p50, "p99": p.p99})
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let s = &ctx.scenario;
    let design = stack_design(s)?;
    let wires = design.interface.wire_positions_m.len();
    let (times, source) = release_times(s, None, wires)?;
    let nominal = times.iter().cloned().fold(0.0, f64::max);
    let cfg = StudyConfig {
        runs: args.runs,
        seed: args.seed,
        nominal_release_s: nominal,
        duration_s: args.duration_s.max(nominal + 0.05),
        stage: args.stage,
        tolerances: StudyTolerances {
            stiffness_rel_sigma: args.stiffness_sigma_pct / 100.0,
            free_length_sigma_m: args.free_length_sigma_mm * 1e-3,
            release_sigma_s: args.release_sigma_ms * 1e-3,
            cg_offset_sigma_m: args.cg_sigma_mm * 1e-3,
        },
    };
    let bar = ProgressBar::new(args.runs as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    if ctx.json {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let r = run_study(&design, &cfg, &|n| bar.set_position(n as u64))?;
    bar.finish_and_clear();
    let summary = json!({
        "assumptions": {
            "runs": args.runs, "seed": args.seed, "stage": args.stage,
            "nominal_release_s": nominal, "nominal_release_source": source,
            "stiffness_sigma_rel": cfg.tolerances.stiffness_rel_sigma,
            "free_length_sigma_m": cfg.tolerances.free_length_sigma_m,
            "release_sigma_s": cfg.tolerances.release_sigma_s,
            "cg_offset_sigma_m": cfg.tolerances.cg_offset_sigma_m,
            "duration_s": cfg.duration_s, "timestep_s": r.timestep_s,
            "distributions": "normal, truncated at 4 sigma (release times at 0 and the span)",
        },
        "separation_velocity_m_s": pj(&r.separation_velocity_m_s),
        "tip_off_deg_s": pj(&r.tip_off_deg_s),
        "min_clearance_m": pj(&r.min_clearance_m),
        "recontact_probability": r.recontact_probability,
    });
    if ctx.json {
        ctx.print_json(&summary)?;
    } else {
        let mut t = Table::new(
            format!("Separation study: {} runs, seed {}", args.runs, args.seed),
            &["quantity", "p1", "p50", "p99"],
        );
        let row = |t: &mut Table, name: &str, p: &Percentiles, f: f64| {
            t.row([name.to_string(), sig(p.p01 * f, 4), sig(p.p50 * f, 4), sig(p.p99 * f, 4)]);
        };
        row(&mut t, "separation velocity (m/s)", &r.separation_velocity_m_s, 1.0);
        row(&mut t, "tip-off rate (deg/s)", &r.tip_off_deg_s, 1.0);
        row(&mut t, "min clearance (mm)", &r.min_clearance_m, 1e3);
        t.print();
        println!(
            "re-contact probability: {} ({} of {})",
            sig(r.recontact_probability, 3),
            r.runs.iter().filter(|x| x.recontact).count(),
            r.runs.len()
        );
    }
    if let Some(dir) = ctx.out_dir()? {
        let mut csv = String::from(
            "run,skew_s,cg_x_m,cg_y_m,mean_stiffness_n_per_m,separation_velocity_m_s,tip_off_deg_s,min_clearance_m,recontact,switch_close_time_s\n",
        );
        for x in &r.runs {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{},{}",
                x.index,
                x.skew_s,
                x.cg_offset_m[0],
                x.cg_offset_m[1],
                x.mean_stiffness_n_per_m,
                x.separation_velocity_m_s,
                x.tip_off_deg_s,
                x.min_clearance_m,
                x.recontact,
                x.switch_close_time_s.map_or(String::new(), |v| v.to_string())
            );
        }
        std::fs::write(dir.join("study_runs.csv"), csv).context("writing study_runs.csv")?;
        std::fs::write(dir.join("study_summary.json"), serde_json::to_string_pretty(&summary)?)
            .context("writing study_summary.json")?;
        let v: Vec<f64> = r.runs.iter().map(|x| x.separation_velocity_m_s).collect();
        Chart::new("Separation velocity", "separation velocity (m/s)", "runs")
            .histogram("runs", &v, 30)
            .save(&dir.join("study_separation_hist.png"))?;
        let w: Vec<f64> = r.runs.iter().map(|x| x.tip_off_deg_s).collect();
        Chart::new("Tip-off rate", "tip-off rate (deg/s)", "runs")
            .histogram("runs", &w, 30)
            .save(&dir.join("study_tip_off_hist.png"))?;
        let sc: Vec<(f64, f64)> =
            r.runs.iter().map(|x| (x.skew_s * 1e3, x.tip_off_deg_s)).collect();
        Chart::new("Tip-off vs release skew", "skew (ms)", "tip-off rate (deg/s)")
            .points("runs", &sc)
            .save(&dir.join("study_tip_off_vs_skew.png"))?;
        // Side view of the nominal run with a 1-sigma skew of wire b.
        let mut t1 = times.clone();
        if t1.len() > 1 {
            t1[1] += cfg.tolerances.release_sigma_s;
        }
        let m = EjectionModel::from_design(&design, args.stage, r.timestep_s)?;
        let one = m.run(&EjectionSettings {
            release_times_s: t1,
            duration_s: cfg.duration_s,
            sample_every: 10,
        })?;
        let side: Vec<(f64, f64)> = one
            .trajectory
            .iter()
            .map(|p| (p.stage_com_m[0] * 1e3, p.stage_com_m[2] * 1e3))
            .collect();
        Chart::new("Side view, one run (1-sigma skew)", "x (mm)", "z (mm)")
            .line("stage CoM", &side)
            .save(&dir.join("study_side_view.png"))?;
    }
    Ok(())
}
