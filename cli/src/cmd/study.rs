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
use anyhow::{Context as _, Result, bail};
use mechanism::study::Percentiles;
use mechanism::{EjectionModel, EjectionSettings, Span};
use review::analysis::study::{self, ReleaseScatter, Study, StudyOptions};
use std::fmt::Write as _;

/// Where each run's per-wire release times come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ReleaseArg {
    /// The scenario circuit's thermal-fuse release time plus a normal scatter per wire
    /// (--release-sigma-ms).
    Sigma,
    /// A thermal-fuse transient of the scenario's circuit per run (lumped model), every wire's
    /// diameter and contact resistance sampled with the scenario's `[tolerances]` (what
    /// `stagesim report` runs).
    Fuse,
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
    /// Source of the per-wire release times. The spring, CG and wire tolerances are the
    /// scenario's `[tolerances]` (e.g. `--set tolerances.cg_offset_sigma_mm=0.2`).
    #[arg(long, value_enum, default_value_t = ReleaseArg::Fuse)]
    release: ReleaseArg,
    /// With --release sigma: release-time scatter per wire about the scenario circuit's fuse
    /// time, ms (1 sigma).
    #[arg(long, default_value_t = 2.0, value_name = "MS")]
    release_sigma_ms: f64,
    /// Simulated span of each run, s.
    #[arg(long, default_value_t = 0.3, value_name = "S")]
    duration_s: f64,
    /// Step every run through its whole span in MuJoCo (the welded stack before the release and
    /// the free flight after separation included) instead of the contact phase only; for checking
    /// the fast runs, several times slower.
    #[arg(long)]
    full_span: bool,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let d = ctx.design()?;
    for (flag, v) in [("--release-sigma-ms", args.release_sigma_ms)] {
        if !(v.is_finite() && v >= 0.0) {
            bail!("{flag} = {v}: must be a finite standard deviation >= 0");
        }
    }
    let o = StudyOptions {
        runs: args.runs,
        seed: args.seed,
        stage: args.stage,
        release: match args.release {
            ReleaseArg::Sigma => ReleaseScatter::Sigma { sigma_s: args.release_sigma_ms * 1e-3 },
            ReleaseArg::Fuse => ReleaseScatter::Fuse,
        },
        duration_s: args.duration_s,
        span: if args.full_span { Span::Full } else { Span::Separation },
    };
    let bar = crate::progress::bar(args.runs as u64, "separation study", "runs", ctx.json);
    let st = study::study(d, &o, &|n| bar.set_position(n as u64)).context("separation study")?;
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
    let drivers = tip_off_drivers(st);
    if !drivers.is_empty() {
        let mut d = Table::new(
            "What drives tip-off: Spearman rank correlation of each sampled input with the \
             tip-off rate (|rho| near 1: that input orders the runs; near 0: it does not)",
            &["sampled input", "rho", "|rho| rank"],
        );
        for (i, (name, rho)) in drivers.iter().enumerate() {
            d.row([name.clone(), format!("{rho:+.3}"), (i + 1).to_string()]);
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

/// Ranks of `v` (1-based, ties share their mean rank).
fn ranks(v: &[f64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    let mut r = vec![0.0; v.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && v[idx[j + 1]] == v[idx[i]] {
            j += 1;
        }
        let mean = (i + j) as f64 / 2.0 + 1.0;
        for &k in &idx[i..=j] {
            r[k] = mean;
        }
        i = j + 1;
    }
    r
}

/// Spearman's rank correlation of `a` and `b`; `None` when either is constant (an input the
/// study did not sample, e.g. contact resistances with a zero tolerance).
fn spearman(a: &[f64], b: &[f64]) -> Option<f64> {
    let (ra, rb) = (ranks(a), ranks(b));
    let n = ra.len() as f64;
    let (ma, mb) = (ra.iter().sum::<f64>() / n, rb.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in ra.iter().zip(&rb) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma).powi(2);
        sbb += (y - mb).powi(2);
    }
    (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
}

/// Every sampled input of the study's runs with its Spearman rank correlation with the tip-off
/// rate, largest |rho| first: what drives tip-off in this study. The inputs are those each run
/// records (`mechanism::study::StudyRun`): release skew, each wire's release time, diameter and
/// contact resistance, the CG offset and the mean spring rate (the mechanism crate records the
/// mean of the sampled spring rates, not each spring's rate, nor the sampled free lengths).
pub fn tip_off_drivers(st: &Study) -> Vec<(String, f64)> {
    let runs = &st.result.runs;
    if runs.len() < 3 {
        return vec![];
    }
    let tip: Vec<f64> = runs.iter().map(|x| x.tip_off_deg_s).collect();
    let mut inputs: Vec<(String, Vec<f64>)> = vec![
        ("release skew".into(), runs.iter().map(|x| x.skew_s).collect()),
        ("CG offset x".into(), runs.iter().map(|x| x.cg_offset_m[0]).collect()),
        ("CG offset y".into(), runs.iter().map(|x| x.cg_offset_m[1]).collect()),
        (
            "|CG offset|".into(),
            runs.iter().map(|x| x.cg_offset_m[0].hypot(x.cg_offset_m[1])).collect(),
        ),
        ("mean spring rate".into(), runs.iter().map(|x| x.mean_stiffness_n_per_m).collect()),
    ];
    // One input per wire or spring: "wire 2 release time", "spring 3 rate".
    let each = |item: &str, name: &str, f: fn(&mechanism::study::StudyRun) -> &Vec<f64>| {
        let n = runs.iter().map(|x| f(x).len()).min().unwrap_or(0);
        (0..n)
            .map(|k| (format!("{item} {} {name}", k + 1), runs.iter().map(|x| f(x)[k]).collect()))
            .collect::<Vec<(String, Vec<f64>)>>()
    };
    inputs.extend(each("wire", "release time", |x| &x.release_times_s));
    inputs.extend(each("wire", "diameter", |x| &x.wire_diameters_m));
    inputs.extend(each("wire", "contact resistance", |x| &x.contact_resistances_ohm));
    inputs.extend(each("spring", "rate", |x| &x.spring_stiffnesses_n_per_m));
    inputs.extend(each("spring", "free length", |x| &x.spring_free_lengths_m));
    let mut out: Vec<(String, f64)> =
        inputs.into_iter().filter_map(|(n, v)| spearman(&v, &tip).map(|r| (n, r))).collect();
    out.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    out
}

/// `study_runs.csv`, `study_summary.json` and the PNG figures.
///
/// `study_runs.csv` has one row per run with every input the run records (each spring's sampled
/// rate and free length, each wire's release time, diameter and contact resistance, as `;` lists
/// in the interface's order) and its outputs; `study_summary.json` adds `tip_off_drivers`, the rank correlations of
/// [`tip_off_drivers`].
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
        "tip_off_drivers": tip_off_drivers(st).iter()
            .map(|(n, rho)| serde_json::json!({"input": n, "spearman_rho": rho}))
            .collect::<Vec<_>>(),
        "not_recorded": "each spring's sampled rate and free length (the runs record the mean rate)",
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
            d.requirements.tip_off_deg_s,
            format!("requirement {} deg/s", sig(d.requirements.tip_off_deg_s, 3)),
        )
        .save(&dir.join("study_tip_off_hist.png"))?;
    let sc: Vec<(f64, f64)> = r.runs.iter().map(|x| (x.skew_s * 1e3, x.tip_off_deg_s)).collect();
    Chart::new("Tip-off vs release skew", "skew (ms)", "tip-off rate (deg/s)")
        .points("runs", &sc)
        .save(&dir.join("study_tip_off_vs_skew.png"))?;
    // Side view of the nominal design: the release times of study run 0 (fuse transient), or a
    // 1-sigma skew of wire b (given scatter).
    let duration = st
        .options
        .duration_s
        .max(st.nominal_release.times_s.iter().copied().fold(0.0, f64::max) + 0.05);
    let (t1, what) = match (st.options.release, r.runs.first()) {
        (ReleaseScatter::Fuse, Some(r0)) => {
            (r0.release_times_s.clone(), "release times of study run 0")
        }
        (release, _) => {
            let sigma_s = match release {
                ReleaseScatter::Sigma { sigma_s } => sigma_s,
                ReleaseScatter::Fuse => 0.0,
            };
            let mut t1 = st.nominal_release.times_s.clone();
            if t1.len() > 1 {
                t1[1] = (t1[1] + sigma_s).min(duration);
            }
            (t1, "1-sigma skew")
        }
    };
    let design = d.stack_design()?;
    let m = EjectionModel::from_design(&design, st.options.stage, r.timestep_s)?;
    let one = m.run(&EjectionSettings {
        release_times_s: t1,
        duration_s: duration,
        sample_every: 10,
        span: Span::Full,
    })?;
    let side: Vec<(f64, f64)> =
        one.trajectory.iter().map(|p| (p.stage_com_m[0] * 1e3, p.stage_com_m[2] * 1e3)).collect();
    Chart::new(format!("Side view, one run ({what})"), "x (mm)", "z (mm)")
        .line("stage CoM", &side)
        .save(&dir.join("study_side_view.png"))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranks_average_ties() {
        assert_eq!(ranks(&[3.0, 1.0, 3.0, 2.0]), [3.5, 1.0, 3.5, 2.0]);
    }

    #[test]
    fn spearman_sees_monotone_order_and_no_order() {
        let a = [1.0, 2.0, 3.0, 4.0, 5.0];
        let cubes: Vec<f64> = a.iter().map(|x: &f64| x.powi(3)).collect();
        assert!((spearman(&a, &cubes).unwrap() - 1.0).abs() < 1e-12);
        let rev: Vec<f64> = a.iter().map(|x| -x).collect();
        assert!((spearman(&a, &rev).unwrap() + 1.0).abs() < 1e-12);
        assert!(spearman(&a, &[2.0; 5]).is_none());
        let v = [1.0, 5.0, 2.0, 4.0, 3.0];
        assert!(spearman(&a, &v).unwrap().abs() < 0.5);
    }
}
