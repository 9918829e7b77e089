//! `stagesim study`: Monte Carlo separation study (mechanism crate): spring stiffness and
//! free-length tolerances, release-time skew (a given scatter, or `--release fuse`: the scenario's
//! thermal-fuse circuit per run with sampled wire diameter and contact resistance), CG offset; percentiles (1, 50, 99) of separation
//! velocity, tip-off rate and minimum clearance, re-contact probability. Seeded and parallel;
//! progress bar. `--out DIR` writes `study_runs.csv`, `study_summary.json`, and the PNGs
//! `study_separation_hist.png`, `study_tip_off_hist.png`, `study_tip_off_vs_skew.png`,
//! `study_side_view.png` (one run).

use crate::Context;
use crate::cmd::eject::{fuse_design, release_times, stack_design};
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use mechanism::study::{FuseRelease, Percentiles, StudyConfig, StudyTolerances, run_study};
use mechanism::{EjectionModel, EjectionSettings};
use serde_json::{Value, json};
use std::fmt::Write as _;

/// Where each run's per-wire release times come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ReleaseArg {
    /// The scenario circuit's thermal-fuse release time plus a normal scatter per wire
    /// (--release-sigma-ms).
    Sigma,
    /// A thermal-fuse transient of the scenario's circuit per run (lumped model), every wire's
    /// diameter and contact resistance sampled (--wire-diameter-sigma-um, --contact-sigma-mohm).
    Fuse,
}

impl ReleaseArg {
    fn id(self) -> &'static str {
        match self {
            ReleaseArg::Sigma => "sigma",
            ReleaseArg::Fuse => "fuse",
        }
    }
}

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
    /// Source of the per-wire release times.
    #[arg(long, value_enum, default_value_t = ReleaseArg::Sigma)]
    release: ReleaseArg,
    /// With --release sigma: release-time scatter per wire about the scenario circuit's fuse
    /// time, ms (1 sigma).
    #[arg(long, default_value_t = 2.0, value_name = "MS")]
    release_sigma_ms: f64,
    /// With --release fuse: wire diameter tolerance, um (1 sigma, per wire; the default is the
    /// `stagesim fuse` skew Monte Carlo's, an assumption, not from the sources).
    #[arg(long, default_value_t = 2.5, value_name = "UM")]
    wire_diameter_sigma_um: f64,
    /// With --release fuse: contact resistance tolerance, mOhm (1 sigma, per wire, about the
    /// nominal zero, truncated at zero; the `stagesim fuse` default, an assumption).
    #[arg(long, default_value_t = 5.0, value_name = "MOHM")]
    contact_sigma_mohm: f64,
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
    for (flag, v) in [
        ("--release-sigma-ms", args.release_sigma_ms),
        ("--wire-diameter-sigma-um", args.wire_diameter_sigma_um),
        ("--contact-sigma-mohm", args.contact_sigma_mohm),
        ("--stiffness-sigma-pct", args.stiffness_sigma_pct),
        ("--free-length-sigma-mm", args.free_length_sigma_mm),
        ("--cg-sigma-mm", args.cg_sigma_mm),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            bail!("{flag} = {v}: must be a finite standard deviation >= 0");
        }
    }
    if !(args.duration_s.is_finite() && args.duration_s > 0.0) {
        bail!("--duration-s = {}: must be finite and > 0", args.duration_s);
    }
    if args.runs == 0 {
        bail!("--runs must be >= 1");
    }
    let design = stack_design(s)?;
    let wires = design.interface.wire_positions_m.len();
    let (times, source) = release_times(s, None, wires)?;
    let nominal = times.iter().cloned().fold(0.0, f64::max);
    let fuse = match args.release {
        ReleaseArg::Sigma => None,
        ReleaseArg::Fuse => {
            let circuit = fuse_design(s)?;
            let d_nom = circuit.wires.first().map_or(f64::NAN, |w| w.diameter_m);
            if args.wire_diameter_sigma_um * 1e-6 > 0.25 * d_nom {
                bail!(
                    "--wire-diameter-sigma-um = {}: must be at most 25 % of the scenario's wire \
                     diameter ({} um)",
                    args.wire_diameter_sigma_um,
                    0.25 * d_nom * 1e6
                );
            }
            Some(FuseRelease {
                circuit,
                options: thermal_fuse::SolverOptions::default(),
                tolerances: thermal_fuse::Tolerances {
                    diameter_sigma_m: args.wire_diameter_sigma_um * 1e-6,
                    contact_resistance_sigma_ohm: args.contact_sigma_mohm * 1e-3,
                },
            })
        }
    };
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
        fuse: fuse.clone(),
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
            "release_sigma_s": if fuse.is_none() { json!(cfg.tolerances.release_sigma_s) } else { Value::Null },
            "release_model": args.release.id(),
            "release_model_note": match args.release {
                ReleaseArg::Sigma => "nominal release time of the scenario circuit plus a normal scatter per wire",
                ReleaseArg::Fuse => "thermal-fuse transient (lumped) of the scenario circuit per run, wire diameter and contact resistance sampled per wire (normal, truncated at 4 sigma, at half the diameter and at zero resistance)",
            },
            "wire_diameter_sigma_m": fuse.as_ref().map(|f| f.tolerances.diameter_sigma_m),
            "contact_resistance_sigma_ohm": fuse.as_ref().map(|f| f.tolerances.contact_resistance_sigma_ohm),
            "cg_offset_sigma_m": cfg.tolerances.cg_offset_sigma_m,
            "duration_s": cfg.duration_s, "timestep_s": r.timestep_s,
            "distributions": "normal, truncated at 4 sigma (release times at 0 and the span)",
        },
        "separation_velocity_m_s": pj(&r.separation_velocity_m_s),
        "tip_off_deg_s": pj(&r.tip_off_deg_s),
        "min_clearance_m": pj(&r.min_clearance_m),
        "recontact_probability": r.recontact_probability,
        "release_skew_s": pj(&r.skew_s),
        "release_time_s": pj(&r.release_time_s),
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
        row(&mut t, "release skew (ms)", &r.skew_s, 1e3);
        row(&mut t, "stage release time (ms)", &r.release_time_s, 1e3);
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
            "run,skew_s,cg_x_m,cg_y_m,mean_stiffness_n_per_m,separation_velocity_m_s,tip_off_deg_s,min_clearance_m,recontact,switch_close_time_s,release_times_s,wire_diameters_m,contact_resistances_ohm\n",
        );
        let list = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(";");
        for x in &r.runs {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                x.index,
                x.skew_s,
                x.cg_offset_m[0],
                x.cg_offset_m[1],
                x.mean_stiffness_n_per_m,
                x.separation_velocity_m_s,
                x.tip_off_deg_s,
                x.min_clearance_m,
                x.recontact,
                x.switch_close_time_s.map_or(String::new(), |v| v.to_string()),
                list(&x.release_times_s),
                list(&x.wire_diameters_m),
                list(&x.contact_resistances_ohm)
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
        // Side view of the nominal design with a 1-sigma skew of wire b (given scatter), or with
        // the thermal-fuse release times of study run 0.
        let (t1, what) = match (&fuse, r.runs.first()) {
            (Some(_), Some(r0)) => (r0.release_times_s.clone(), "release times of study run 0"),
            _ => {
                let mut t1 = times.clone();
                if t1.len() > 1 {
                    t1[1] = (t1[1] + cfg.tolerances.release_sigma_s).min(cfg.duration_s);
                }
                (t1, "1-sigma skew")
            }
        };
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
        Chart::new(format!("Side view, one run ({what})"), "x (mm)", "z (mm)")
            .line("stage CoM", &side)
            .save(&dir.join("study_side_view.png"))?;
    }
    Ok(())
}
