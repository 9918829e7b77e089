//! `stagesim study`: Monte Carlo separation study (mechanism crate): spring stiffness and
//! free-length tolerances, release-time skew (a given scatter, or `--release fuse`: the scenario's
//! thermal-fuse circuit per run with sampled wire diameter and contact resistance), CG offset; percentiles (1, 50, 99) of separation
//! velocity, tip-off rate and minimum clearance, re-contact probability. Seeded and parallel;
//! progress bar. `--out DIR` writes `study_runs.csv`, `study_summary.json`, and the PNGs
//! `study_separation_hist.png`, `study_tip_off_hist.png`, `study_tip_off_vs_skew.png`,
//! `study_side_view.png` (one run).

use crate::Context;
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::study::{self, ReleaseScatter, Study, StudyRequest};
use review::mechanism::study::Percentiles;
use std::fmt::Write as _;

/// Monte Carlo separation study.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: StudyRequest,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let d = ctx.design()?;
    let req = &args.request;
    let bar = crate::progress::bar(req.runs as u64, "separation study", "runs", ctx.json);
    let st = req.run(d, &|n| bar.set_position(n as u64)).context("separation study")?;
    bar.finish_and_clear();
    if ctx.json {
        ctx.print_json(&st)?;
    } else {
        print_table(&st);
    }
    if let Some(dir) = ctx.out_dir()? {
        write_outputs(dir, d, &st)?;
    }
    Ok(())
}

/// The readable rendering of a [`Study`].
pub fn print_table(st: &Study) {
    let r = &st.result;
    let mut t = Table::new(
        format!(
            "Separation study: {} runs, seed {}, release {}",
            st.options.runs,
            st.options.seed,
            match st.options.release {
                ReleaseScatter::Sigma { .. } => "nominal + normal scatter",
                ReleaseScatter::Fuse => "thermal-fuse transient per run",
            }
        ),
        &["quantity", "p1", "p50", "p99"],
    );
    let row = |t: &mut Table, name: &str, p: &Percentiles, f: f64| {
        t.row([name.to_string(), sig(p.p01 * f, 4), sig(p.p50 * f, 4), sig(p.p99 * f, 4)]);
    };
    row(&mut t, "separation velocity (m/s)", &r.separation_velocity_m_s, 1.0);
    row(&mut t, "tip-off rate (deg/s)", &r.tip_off_deg_s, 1.0);
    row(&mut t, "rest of the stack's rate (deg/s)", &r.bus_tip_off_deg_s, 1.0);
    row(&mut t, "min clearance (mm)", &r.min_clearance_m, 1e3);
    row(&mut t, "release skew (ms)", &r.skew_s, 1e3);
    row(&mut t, "stage release time (ms)", &r.release_time_s, 1e3);
    t.print();
    let drivers = &st.tip_off_drivers;
    if !drivers.is_empty() {
        let mut d = Table::new(
            "What drives tip-off: Spearman rank correlation of each sampled input with the \
             tip-off rate (|rho| near 1: that input orders the runs; near 0: it does not)",
            &["sampled input", "rho", "|rho| rank"],
        );
        for (i, x) in drivers.iter().enumerate() {
            d.row([x.input.clone(), format!("{:+.3}", x.spearman_rho), (i + 1).to_string()]);
        }
        d.print();
    }
    let c = &st.confidence;
    println!(
        "re-contact probability: {} ({} of {}; 95 % upper bound {})",
        sig(r.recontact_probability, 3),
        r.runs.iter().filter(|x| x.recontact).count(),
        r.runs.len(),
        sig(c.recontact_probability_upper, 3)
    );
    let interval = |x: Option<[f64; 2]>, f: f64, unit: &str| {
        x.map_or(format!("needs {} runs", c.runs_for_percentile_intervals), |[a, b]| {
            format!("{} to {} {unit}", sig(a * f, 4), sig(b * f, 4))
        })
    };
    println!(
        "95 % intervals from order statistics: tip-off p99 {}, min clearance p1 {}",
        interval(c.tip_off_p99_interval_deg_s, 1.0, "deg/s"),
        interval(c.min_clearance_p01_interval_m, 1e3, "mm")
    );
}

/// `study_runs.csv`, `study_summary.json` and the PNG figures.
///
/// `study_runs.csv` has one row per run with every input the run records (each spring's sampled
/// rate and free length, each wire's release time, diameter and contact resistance, as `;` lists
/// in the interface's order) and its outputs; `study_summary.json` adds `tip_off_drivers`, the rank
/// correlations of [`Study::tip_off_drivers`].
pub fn write_outputs(dir: &std::path::Path, d: &review::Design, st: &Study) -> Result<()> {
    let r = &st.result;
    let mut csv = String::from(
        "run,skew_s,cg_x_m,cg_y_m,mean_stiffness_n_per_m,separation_velocity_m_s,tip_off_deg_s,min_clearance_m,recontact,switch_close_time_s,release_times_s,wire_diameters_m,contact_resistances_ohm,spring_stiffnesses_n_per_m,spring_free_lengths_m\n",
    );
    let list = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(";");
    for x in &r.runs {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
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
            list(&x.contact_resistances_ohm),
            list(&x.spring_stiffnesses_n_per_m),
            list(&x.spring_free_lengths_m)
        );
    }
    std::fs::write(dir.join("study_runs.csv"), csv).context("writing study_runs.csv")?;
    let summary = serde_json::json!({
        "options": st.options, "nominal_release": st.nominal_release,
        "separation_velocity_m_s": r.separation_velocity_m_s, "tip_off_deg_s": r.tip_off_deg_s,
        "min_clearance_m": r.min_clearance_m, "recontact_probability": r.recontact_probability,
        "release_skew_s": r.skew_s, "release_time_s": r.release_time_s, "timestep_s": r.timestep_s,
        "confidence": st.confidence,
        "tip_off_drivers": st.tip_off_drivers,
    });
    std::fs::write(dir.join("study_summary.json"), serde_json::to_string_pretty(&summary)?)
        .context("writing study_summary.json")?;
    let v: Vec<f64> = r.runs.iter().map(|x| x.separation_velocity_m_s).collect();
    Chart::new("Separation velocity", "separation velocity (m/s)", "runs")
        .histogram("runs", &v, 30)
        .save(&dir.join("study_separation_hist.png"))?;
    let w: Vec<f64> = r.runs.iter().map(|x| x.tip_off_deg_s).collect();
    Chart::new(format!("Tip-off rate, {} runs", r.runs.len()), "tip-off rate (deg/s)", "runs")
        .histogram("runs", &w, 30)
        .vline(r.tip_off_deg_s.p99, format!("p99 {} deg/s", sig(r.tip_off_deg_s.p99, 3)))
        .vline(
            d.requirements().tip_off_deg_s,
            format!("requirement {} deg/s", sig(d.requirements().tip_off_deg_s, 3)),
        )
        .save(&dir.join("study_tip_off_hist.png"))?;
    let sc: Vec<(f64, f64)> = r.runs.iter().map(|x| (x.skew_s * 1e3, x.tip_off_deg_s)).collect();
    Chart::new("Tip-off vs release skew", "skew (ms)", "tip-off rate (deg/s)")
        .points("runs", &sc)
        .save(&dir.join("study_tip_off_vs_skew.png"))?;
    // Side view of the nominal design (study run 0's release, or a 1-sigma skew of wire b).
    let (one, what) = study::side_view_run(d, st)?;
    let side: Vec<(f64, f64)> =
        one.trajectory.iter().map(|p| (p.stage_com_m[0] * 1e3, p.stage_com_m[2] * 1e3)).collect();
    Chart::new(format!("Side view, one run ({what})"), "x (mm)", "z (mm)")
        .line("stage CoM", &side)
        .save(&dir.join("study_side_view.png"))?;
    Ok(())
}
