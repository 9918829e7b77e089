//! `stagesim eject`: spring ejection of a stage in MuJoCo (mechanism crate): per-wire release
//! times from the scenario's fusing circuit (thermal-fuse) or given, separation velocity, tip-off,
//! clearance (parry3d and MuJoCo), re-contact, routing-switch closing time, energy and momentum
//! books. `--out DIR` writes `eject_side_view.png` and `eject_clearance.png`.
//!
//! Every ejection of a scenario-generated model is also run in rapier3d-f64
//! (`review::mechanism::rapier`, same design, timestep and release times) and reported beside MuJoCo's:
//! a second table and a `cross_check` object per ejection in the JSON (`--no-cross-check` skips
//! it; an `--mjcf` file is MuJoCo only, the rapier model is built from the scenario).

use crate::Context;
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::eject::{Crossed, Eject, EjectRequest, MjcfText};
use review::mechanism::EjectionResult;

/// Spring ejection of one stage (or every stage in turn) in MuJoCo.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// What to eject and how.
    #[command(flatten)]
    pub request: EjectRequest,
    /// Simulate this (edited) MJCF instead of generating one from the scenario (no rapier
    /// cross-check: that model is built from the scenario).
    #[arg(long, value_name = "FILE")]
    pub mjcf: Option<std::path::PathBuf>,
}

/// One ejection as the tables read it: stage, MuJoCo result, and the cross-check.
type Row<'a> = (usize, &'a EjectionResult, Option<&'a Crossed>);

fn rows(e: &Eject) -> Vec<Row<'_>> {
    e.ejections.iter().map(|j| (j.stage, &j.result, j.cross_check.as_ref())).collect()
}

/// The MuJoCo-rapier table: both values and `rapier / MuJoCo - 1`.
fn cross_check_table(results: &[Row<'_>]) -> Table {
    let mut t = Table::new(
        "Cross-check: MuJoCo vs rapier3d-f64 (same design, timestep, release times)".to_string(),
        &[
            "stage",
            "v_sep MuJoCo m/s",
            "v_sep rapier m/s",
            "diff",
            "|tip-off| MuJoCo deg/s",
            "|tip-off| rapier deg/s",
            "diff",
            "KE/E rapier",
            "dp rel rapier",
            "agree",
        ],
    );
    for (k, _, cross) in results {
        let Some(x) = cross else { continue };
        let (ra, c) = (&x.rapier, &x.comparison);
        t.row([
            format!("stage_{k}"),
            sig(c.separation_velocity_m_s[0], 6),
            sig(c.separation_velocity_m_s[1], 6),
            format!("{:+.2e}", c.separation_velocity_rel_diff),
            sig(c.tip_off_deg_s[0], 4),
            sig(c.tip_off_deg_s[1], 4),
            match c.tip_off_rel_diff {
                Some(d) => format!("{d:+.2e}"),
                None => format!("{:.1e} deg/s", c.tip_off_abs_diff_deg_s),
            },
            sig(ra.kinetic_energy_j / ra.spring_energy_j, 5),
            format!("{:.1e}", ra.momentum_error_rel),
            if x.separation_agrees && x.tip_off_agrees { "yes".into() } else { "NO".into() },
        ]);
    }
    t
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".into(), |x| sig(x, 4))
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let d = ctx.design()?;
    let req = &args.request;
    let e = match &args.mjcf {
        Some(path) => {
            let xml = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            let name = path.display().to_string();
            req.run(d, Some(MjcfText { xml: &xml, name: &name }), &|_| ())
                .with_context(|| format!("ejection of {name}"))?
        }
        None => {
            let bar = crate::progress::bar(req.work(d), "ejection", "stages", ctx.json);
            let e = req.run(d, None, &|n| bar.set_position(n)).context("ejection analysis")?;
            bar.finish_and_clear();
            e
        }
    };
    if ctx.json {
        ctx.print_json(&e)?;
    } else {
        print_tables(&e, args.mjcf.is_some(), d.requirements().tip_off_deg_s);
    }
    if let Some(dir) = ctx.out_dir()? {
        write_plots(dir, &e, d.requirements().min_clearance_m)?;
    }
    Ok(())
}

/// The readable rendering of an [`Eject`] analysis.
pub fn print_tables(e: &Eject, from_file: bool, tip_limit_deg_s: f64) {
    let results = rows(e);
    let source = e.release.source;
    let cross_check = e.options.cross_check && !from_file;
    // The analysis' tolerance for a near-zero tip-off (a fraction of the design's limit).
    let tip_tol = e
        .ejections
        .iter()
        .find_map(|j| j.cross_check.as_ref())
        .map_or(0.0, |c| c.tip_off_tolerance_abs_deg_s);
    {
        let mut t = Table::new(
            format!(
                "Spring ejection in MuJoCo (timestep {} s; release: {source})",
                results[0].1.timestep_s
            ),
            &[
                "stage",
                "v_sep m/s",
                "tip-off x,y,z deg/s",
                "min clear mm",
                "t 10cm s",
                "t 1m s",
                "switch ms",
                "recontact",
                "dE rel",
                "dp rel",
            ],
        );
        for (k, r, _) in &results {
            let w = r.stage_tip_off_deg_s;
            t.row([
                format!("stage_{k}"),
                sig(r.separation_velocity_m_s, 5),
                format!("{} {} {}", sig(w[0], 3), sig(w[1], 3), sig(w[2], 3)),
                sig(r.min_clearance_m * 1e3, 4),
                opt(r.time_to_clear_s[0]),
                opt(r.time_to_clear_s[1]),
                opt(r.switch_close_time_s.map(|x| x * 1e3)),
                if r.recontact { "YES".into() } else { "no".into() },
                format!("{:.1e}", r.energy_error_rel),
                format!("{:.1e}", r.momentum_error_rel),
            ]);
        }
        t.print();
        if cross_check {
            cross_check_table(&results).print();
            for (k, _, cross) in &results {
                if let Some(c) = cross
                    && !(c.separation_agrees && c.tip_off_agrees)
                {
                    println!(
                        "stage_{k}: MuJoCo and rapier DISAGREE beyond 1 % (separation velocity) or \
                         5 % (tip-off; for a near-zero tip-off {} deg/s per axis, 1 % of the {} \
                         deg/s limit): see the table above",
                        sig(tip_tol, 2),
                        sig(tip_limit_deg_s, 3)
                    );
                }
            }
        }
        let r = &results[0].1;
        println!(
            "stage_{}: Delta-v stage {} m/s, bus {} m/s (z); spring energy {} J -> kinetic {} J; parry3d vs MuJoCo clearance differ by <= {} m",
            results[0].0,
            sig(r.stage_delta_v_m_s[2], 5),
            sig(r.bus_delta_v_m_s[2], 5),
            sig(r.spring_energy_j, 5),
            sig(r.kinetic_energy_j, 5),
            sig(r.clearance_disagreement_m, 2)
        );
    }
}

/// `eject_side_view.png` and `eject_clearance.png` of the first ejection.
///
/// The clearance is drawn on log axes (time after the first wire releases, clearance from
/// 0.01 mm): the near-contact phase, where the minimum clearance the check judges lies, takes
/// most of the figure instead of a pixel row at the bottom of a 0-2000 mm axis. The minimum
/// reached and `min_clearance_m` (the requirement) are drawn as reference lines.
pub fn write_plots(dir: &std::path::Path, e: &Eject, min_clearance_m: f64) -> Result<()> {
    let results = rows(e);
    {
        let (k, r, _) = &results[0];
        let side: Vec<(f64, f64)> =
            r.trajectory.iter().map(|p| (p.stage_com_m[0] * 1e3, p.stage_com_m[2] * 1e3)).collect();
        let bus: Vec<(f64, f64)> =
            r.trajectory.iter().map(|p| (p.bus_com_m[0] * 1e3, p.bus_com_m[2] * 1e3)).collect();
        Chart::new(format!("Side view, ejection of stage_{k}"), "x (mm)", "z (mm)")
            .line("stage CoM", &side)
            .line("bus CoM", &bus)
            .save(&dir.join("eject_side_view.png"))?;
        let clr: Vec<(f64, f64)> = r
            .trajectory
            .iter()
            .map(|p| (p.t_s - r.release_window_s[0], p.clearance_m))
            .filter(|(t, _)| *t > 0.0)
            .map(|(t, c)| (t * 1e3, (c * 1e3).max(1e-2)))
            .collect();
        Chart::new(
            format!("Clearance, stage_{k} to the stack (log axes: the near-contact phase)"),
            "time after the first wire releases (ms, log)",
            "clearance (mm, log; contact shown at 0.01 mm)",
        )
        .log_x()
        .log_y()
        .line("parry3d distance", &clr)
        .hline(
            (r.min_clearance_m * 1e3).max(1e-2),
            format!("minimum reached {} mm", sig(r.min_clearance_m * 1e3, 3)),
        )
        .hline(min_clearance_m * 1e3, format!("requirement {} mm", sig(min_clearance_m * 1e3, 3)))
        .save(&dir.join("eject_clearance.png"))?;
    }
    Ok(())
}
