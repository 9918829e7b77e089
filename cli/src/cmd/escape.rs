//! `stagesim escape`: the low-thrust escape spiral from the scenario's circular orbit (thesis
//! section 3.1, paper section VI), unstaged and staged, against the closed forms of paper eqs
//! 25-29; `--s-table` reproduces paper Table 2; the analytical reference and its thrust reduction
//! factor (thesis A.12-A.15, 4.46-4.51) are reported alongside.

use crate::Context;
use crate::plot::{Chart, Kind};
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::escape::{
    self, Escape, EscapeOptions, EscapeOutput, EscapeRequest, Guided, STable, Spiral,
};
use review::analysis::guidance::{self, LqrGuidance};
use review::analysis::mpc::MpcGuidance;
use review::staging::trajectory::dynamics::MOON_ORBIT_RADIUS;
use review::staging::trajectory::escape::EscapeResult;
use review::staging::trajectory::guidance::lqr::LqrModel;
use review::staging::trajectory::guidance::mpc::SolveStats;
use review::units::HOUR;
use std::fmt::Write as _;
use std::path::Path;

/// The Earth drawn to scale in the spiral plots, km (its equatorial radius, the crate's one value).
const EARTH_RADIUS_KM: f64 = review::units::R_EARTH / 1e3;

/// Escape spiral from the scenario's orbit: time, mass, Delta-V, revolutions, staging.
///
/// Angular and velocity pointing are modelled; free (optimal) pointing (thesis Fig 3-1) and the
/// coast-arc Pareto front (thesis Figs 3-4..3-7) are not yet modelled.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: EscapeRequest,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let d = ctx.design()?;
    let req = &args.request;
    // The guidance runs take minutes (the MPC's thousands of solves): a bar in percent of their
    // simulated time.
    let bar = match req.observed_runs() {
        0 => indicatif::ProgressBar::hidden(),
        n => crate::progress::bar(100, &format!("{n} guidance runs"), "%", ctx.json),
    };
    let out = req
        .run_observed(d, &|done, total| bar.set_position((100 * done / total.max(1)) as u64))
        .context("escape analysis");
    bar.finish_and_clear();
    let out = out?;
    let e = match out {
        EscapeOutput::STable(t) => return print_s_table(&t, ctx),
        EscapeOutput::Guidance(g) => return print_guidance(&g, d, ctx),
        EscapeOutput::Spiral(e) => e,
    };
    if let Some(dir) = ctx.out_dir()? {
        write_design_outputs(dir, d, &req.options())?;
    }
    if ctx.json {
        return ctx.print_json(&e);
    }
    print_tables(&e, d);
    if let Some(dir) = &ctx.out {
        println!("plots and trajectory.csv written to {}", dir.display());
    }
    Ok(())
}

/// The readable rendering of an [`Escape`] analysis.
pub fn print_tables(e: &Escape, d: &review::Design) {
    let unstaged = &e.unstaged.run;
    let staged = e.staged.as_ref().map(|s| &s.run);
    let (t_eq25, dv_eq26, tau_eq29, tau_num) = (
        e.eq25_escape_time_s,
        e.eq26_delta_v_m_s,
        e.eq29_firing_time_ratio,
        e.firing_time_ratio_to_escape,
    );
    let r0 = d.orbit().initial_radius_m;
    let title = format!(
        "Escape from r0 = {} km, {} pointing, {}",
        sig(r0 / 1e3, 6),
        e.law.name(),
        if e.options.constant_acceleration {
            "constant acceleration"
        } else {
            "constant thrust with mass loss"
        }
    );
    let mut t = Table::new(title, &["quantity", "unstaged", "staged", "closed form", "unit"]);
    let st = |f: &dyn Fn(&EscapeResult) -> String| staged.map(f).unwrap_or_default();
    let opt = |v: Option<f64>, d: usize| v.map(|v| sig(v, d)).unwrap_or_else(|| "-".into());
    let esc_time = |sp: &Spiral| {
        sp.escape_time_s.map_or_else(
            || format!("no escape (stopped at {})", sig(sp.run.time / HOUR, 5)),
            |t| sig(t / HOUR, 5),
        )
    };
    t.row(["gamma (a_p / g at r0)", &sig(e.gamma, 4), "", "", ""])
        .row(["escaped", &unstaged.escaped.to_string(), &st(&|r| r.escaped.to_string()), "", ""])
        .row([
            "escape time",
            &esc_time(&e.unstaged),
            &e.staged.as_ref().map(esc_time).unwrap_or_default(),
            &format!("{} (eq 25)", opt(t_eq25.map(|t| t / HOUR), 5)),
            "h",
        ])
        .row([
            "Delta-V",
            &sig(unstaged.delta_v, 5),
            &st(&|r| sig(r.delta_v, 5)),
            &format!("{} (eq 26)", opt(dv_eq26, 5)),
            "m/s",
        ])
        .row(["final mass", &sig(unstaged.final_mass, 5), &st(&|r| sig(r.final_mass, 5)), "", "kg"])
        .row([
            "revolutions",
            &sig(unstaged.revolutions, 4),
            &st(&|r| sig(r.revolutions, 4)),
            "",
            "",
        ])
        .row(["stages fired", "1", &st(&|r| r.stages.len().to_string()), "", ""])
        .row([
            "firing-time ratio staged/unstaged to escape",
            "",
            &opt(tau_num, 4),
            &format!("{} (eq 29)", opt(tau_eq29, 4)),
            "",
        ])
        .row([
            "RHS evaluations",
            &unstaged.stats.rhs_evaluations.to_string(),
            &st(&|r| r.stats.rhs_evaluations.to_string()),
            "",
            "",
        ]);
    t.print();

    let mut r = Table::new(
        "Analytical reference (thesis A.12-A.15) with feed-forward thrust (4.43-4.44)",
        &["quantity", "value", "unit"],
    );
    let rf = &e.reference;
    r.row(["reference escape time, C = 1 (eq 4.47)", &sig(rf.escape_time_c1_s / HOUR, 5), "h"]);
    let sum_reading = "(F_r+F_theta)/c, eq 4.48 without its root";
    for (name, c) in [
        ("C unstaged, physical mass flow |F|/c".to_string(), &rf.thrust_reduction_physical),
        (format!("C unstaged, {sum_reading}"), &rf.thrust_reduction_printed_eq_4_48),
        (
            "C staged (fuel-limited stages), physical".to_string(),
            &rf.thrust_reduction_staged_physical,
        ),
        (format!("C staged, {sum_reading}"), &rf.thrust_reduction_staged_printed_eq_4_48),
        (
            "C staged, full-thrust mass flow F/c".to_string(),
            &rf.thrust_reduction_staged_full_thrust_flow,
        ),
    ] {
        if let Some(c) = c {
            r.row([name.as_str(), &sig(c.c, 4), ""]);
            r.row(["  reference escape time at that C", &sig(c.escape_time / HOUR, 5), "h"]);
            if c.fuel_shortfall > 0.0 {
                // The last stage fires on to escape past its empty tank (the reduction's model).
                r.row(["  propellant the stages lack by escape", &sig(c.fuel_shortfall, 4), "kg"]);
            }
        }
    }
    r.print();
    // The thesis' numbers are for its baseline (the rows that carry a published value).
    let thesis_baseline = rf.at_thrust_reduction.iter().any(|a| a.published_h.is_some());
    if let (Some(printed), Some(physical), true) =
        (&rf.thrust_reduction_printed_eq_4_48, &rf.thrust_reduction_physical, thesis_baseline)
    {
        const THESIS_UNSTAGED_C: f64 = 0.4323;
        println!(
            "unstaged C: the thesis' {THESIS_UNSTAGED_C} (eq 4.51) is the component sum {} ({:+.2} %; \
             the thesis prints eq 4.48 as -sqrt(F_r + F_theta)/c, dimensionally a typo); the \
             physical mass flow |F|/c gives {}: |F| <= F_r + F_theta, so the sum burns propellant \
             faster and leaves a lighter spacecraft at escape, which needs less of the full thrust \
             there, so a larger C still meets eq 4.51",
            sig(printed.c, 4),
            100.0 * (printed.c / THESIS_UNSTAGED_C - 1.0),
            sig(physical.c, 4)
        );
    }
    if let (Some(ours), true) = (&rf.thrust_reduction_staged_physical, thesis_baseline) {
        const THESIS_STAGED_C: f64 = 0.6978;
        let described = |x: &Option<review::staging::trajectory::reference::ThrustReduction>| {
            x.as_ref().map_or("no C".to_string(), |r| {
                if r.fuel_shortfall > 0.0 {
                    format!(
                        "{}, with {} kg of propellant lacking",
                        sig(r.c, 4),
                        sig(r.fuel_shortfall, 3)
                    )
                } else {
                    sig(r.c, 4)
                }
            })
        };
        let full = rf.thrust_reduction_staged_full_thrust_flow.as_ref();
        println!(
            "staged C: ours ({}) uses the physical mass flow |F|/c and drops a stage when its \
             loaded fuel is gone; the thesis prints {THESIS_STAGED_C} for its staged baseline. \
             The component sum gives {}.{}",
            sig(ours.c, 4),
            described(&rf.thrust_reduction_staged_printed_eq_4_48),
            full.map_or(String::new(), |f| format!(
                " The full-thrust flow F/c gives {} ({:+.2} %), but only by burning {} kg of \
                 propellant the stages do not carry (their tanks are empty before the reference \
                 escapes at {} h): no feasible reading reproduces {THESIS_STAGED_C}.",
                sig(f.c, 4),
                100.0 * (f.c / THESIS_STAGED_C - 1.0),
                sig(f.fuel_shortfall, 3),
                sig(f.escape_time / HOUR, 5)
            ))
        );
    }
    let mut t = Table::new(
        "Reference escape time vs thrust reduction factor C (thesis eq 4.47, open loop)",
        &["C", "escape time h", "thesis h", "why they differ"],
    );
    for a in &rf.at_thrust_reduction {
        t.row([
            sig(a.c, 4),
            sig(a.escape_time_s / HOUR, 5),
            a.published_h.map_or("-".into(), |h| sig(h, 5)),
            a.note.unwrap_or("").to_string(),
        ]);
    }
    t.print();
}

/// `--s-table`: paper Table 2 against propagation.
fn print_s_table(st: &STable, ctx: &Context) -> Result<()> {
    if ctx.json {
        return ctx.print_json(st);
    }
    let mut t = Table::new(
        "Paper Table 2: escape-time scalar factor S (constant acceleration, eq 24)",
        &["gamma", "angular", "paper", "diff", "velocity", "paper", "diff", "revolutions"],
    );
    for r in &st.rows {
        let (a, v) = (&r.angular, &r.velocity);
        t.row([
            format!("{:e}", r.gamma),
            format!("{:.5}", a.s),
            format!("{:.4}", a.paper),
            format!("{:+.5}", a.s - a.paper),
            format!("{:.5}", v.s),
            format!("{:.4}", v.paper),
            format!("{:+.5}", v.s - v.paper),
            sig(a.revolutions, 4),
        ]);
    }
    t.print();
    Ok(())
}

/// `trajectory.csv` and the PNG plots of the design's escape with `o`: spiral with the Moon's
/// orbit (thesis Fig 3-2), r(t) against the analytical reference (A.12), thrust components.
pub fn write_design_outputs(dir: &Path, d: &review::Design, o: &EscapeOptions) -> Result<()> {
    let samples = escape::trajectory(d, o)?;
    let mut csv = String::from(
        "t_s,stage,r_m,theta_rad,v_r_m_s,v_theta_m_s,mass_kg,x_m,y_m,specific_energy_j_per_kg,f_r_n,f_theta_n,r_reference_m\n",
    );
    let n = samples.len();
    let (mut xy, mut rt, mut rref, mut fr, mut ft) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    for p in &samples {
        let y = &p.state;
        let [x, yy] = p.xy_m;
        let [f_r, f_t] = p.thrust_n;
        let r_ref = p.r_reference_m.unwrap_or(f64::NAN);
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{x},{yy},{},{f_r},{f_t},{r_ref}",
            p.t_s,
            p.stage,
            y.r_m,
            y.theta_rad,
            y.v_r_m_s,
            y.v_theta_m_s,
            y.mass_kg,
            p.specific_energy_j_per_kg,
        );
        let h = p.t_s / HOUR;
        xy.push((x / 1e3, yy / 1e3));
        rt.push((h, y.r_m / 1e3));
        if let Some(r) = p.r_reference_m {
            rref.push((h, r / 1e3));
        }
        fr.push((h, f_r * 1e3));
        ft.push((h, f_t * 1e3));
    }
    std::fs::write(dir.join("trajectory.csv"), csv).context("writing trajectory.csv")?;
    let moon: Vec<(f64, f64)> = (0..=360)
        .map(|i| {
            let a = f64::from(i).to_radians();
            (MOON_ORBIT_RADIUS / 1e3 * a.cos(), MOON_ORBIT_RADIUS / 1e3 * a.sin())
        })
        .collect();
    let reach = xy.iter().map(|(x, y)| x.abs().max(y.abs())).fold(0.0, f64::max);
    let extent = (MOON_ORBIT_RADIUS / 1e3).max(reach) * 1.05;
    // Earth to scale (a filled disc, a few pixels across at the Moon's distance), equal axis
    // scales so both orbits are drawn round.
    let earth: Vec<(f64, f64)> = (0..=72)
        .map(|i| {
            let a = f64::from(i * 5).to_radians();
            (EARTH_RADIUS_KM * a.cos(), EARTH_RADIUS_KM * a.sin())
        })
        .collect();
    Chart::new("Escape spiral (thesis Fig 3-2)", "x (km)", "y (km)")
        .line("spacecraft", &xy)
        .dashed("Moon's orbit", &moon)
        .series("Earth (disc to scale, marker at the centre)", &earth, Kind::Filled)
        .companion_points(&[(0.0, 0.0)])
        .x_range(-extent, extent)
        .y_range(-extent, extent)
        .equal_aspect()
        .save(&dir.join("escape_spiral.png"))?;
    Chart::new("Orbit radius", "time (h)", "r (km)")
        .line("propagated", &rt)
        .dashed("analytical reference A.12 (a_p = F/m0)", &rref)
        .save(&dir.join("escape_radius.png"))?;
    Chart::new("Thrust components", "time (h)", "thrust (mN)")
        .line("F_theta", &ft)
        .line("F_r", &fr)
        .save(&dir.join("escape_thrust.png"))?;
    Ok(())
}

/// The words of an outcome.
fn outcome(o: &guidance::Outcome) -> String {
    match *o {
        guidance::Outcome::Crashed => "crashed (fell inward)".into(),
        guidance::Outcome::Diverged { radius_error_m } => format!(
            "diverged {} (r off by {} km)",
            if radius_error_m < 0.0 { "inward" } else { "outward" },
            sig(radius_error_m / 1e3, 3)
        ),
        guidance::Outcome::Followed => "followed".into(),
    }
}

/// The three runs' names, in the tables' order.
fn run_names(c: f64) -> [String; 3] {
    [
        format!("escape, reduced reference C = {}", sig(c, 4)),
        "MEO -> GEO, 10x thrust".to_string(),
        "LEO -> GEO, 10x thrust".to_string(),
    ]
}

/// `--guidance lqr|mpc`: the thesis 4.2.3-4.2.4 closed-loop runs, every guidance asked for in one
/// table (LQR with both models, MPC with its solver statistics), the MPC weights study, and the
/// runs on the EKF's estimate.
fn print_guidance(g: &Guided, d: &review::Design, ctx: &Context) -> Result<()> {
    if let Some(dir) = ctx.out_dir()? {
        if let Some(l) = &g.lqr {
            write_guidance_plots(dir, l, d)?;
            if let Some(n) = &l.navigation {
                write_navigation_plot(dir, n, "LQR", "escape_navigation_error.png")?;
            }
        }
        if let Some(m) = &g.mpc {
            write_mpc_plots(dir, m, d)?;
            if let Some(n) = &m.navigation {
                write_navigation_plot(dir, n, "MPC", "escape_mpc_navigation_error.png")?;
            }
        }
    }
    if ctx.json {
        return ctx.print_json(g);
    }
    let c = g.lqr.as_ref().map_or_else(
        || g.mpc.as_ref().map_or(f64::NAN, |m| m.escape_reduced_reference.c),
        |l| l.exact.escape_reduced_reference.c,
    );
    let names = run_names(c);
    let mut t = Table::new(
        "Closed-loop guidance (thesis 4.2.3-4.2.4): LQR (exact Jacobian, scheduled; thesis eq 4.7, fixed gain) and MPC",
        &[
            "run",
            "guidance",
            "end (h)",
            "angle error (deg)",
            "radius error (km)",
            "outcome",
            "peak |F|/F_max",
            "mean |F|/F_max",
            "MPC solves",
            "median solve (ms)",
            "p99 solve (ms)",
            "thesis",
        ],
    );
    let thesis_lqr = ["follows the reference", "1.7 deg", "fails, falls inward"];
    let thesis_mpc = ["(no MPC escape)", "0.048 deg", "0.20 deg, follows"];
    let row = |t: &mut Table,
               i: usize,
               who: &str,
               run: &guidance::Run,
               mpc: Option<&SolveStats>,
               thesis: &str| {
        let ms = |v: f64| sig(1e3 * v, 3);
        t.row([
            names[i].clone(),
            who.into(),
            sig(run.end_time_h, 5),
            format!("{:.4}", run.final_angle_error_deg),
            format!("{:.3}", run.final_radius_error_m / 1e3),
            outcome(&run.outcome),
            format!("{:.3}", run.peak_thrust_fraction),
            format!("{:.3}", run.mean_thrust_fraction),
            mpc.map_or_else(|| "-".into(), |s| s.solves.to_string()),
            mpc.map_or_else(|| "-".into(), |s| ms(s.median_s)),
            mpc.map_or_else(|| "-".into(), |s| ms(s.p99_s)),
            thesis.into(),
        ]);
    };
    for i in 0..3 {
        if let Some(l) = &g.lqr {
            for (model, r) in [("LQR exact", &l.exact), ("LQR thesis eq 4.7", &l.thesis_model)] {
                let run = [&r.escape_reduced_reference.run, &r.meo_to_geo, &r.leo_to_geo][i];
                row(&mut t, i, model, run, None, thesis_lqr[i]);
            }
        }
        if let Some(m) = &g.mpc {
            let run = [&m.escape_reduced_reference.run, &m.meo_to_geo, &m.leo_to_geo][i];
            row(&mut t, i, "MPC", &run.run, Some(&run.solves), thesis_mpc[i]);
        }
    }
    t.print();
    if let Some(m) = &g.mpc {
        print_mpc_study(m);
    }
    let navigated: Vec<(&str, &guidance::Navigated)> = [
        g.lqr.as_ref().and_then(|l| l.navigation.as_ref()).map(|n| ("LQR exact", n)),
        g.mpc.as_ref().and_then(|m| m.navigation.as_ref()).map(|n| ("MPC", n)),
    ]
    .into_iter()
    .flatten()
    .collect();
    if let Some((_, first)) = navigated.first() {
        let mut t = Table::new(
            format!(
                "Guidance on the EKF estimate (thesis 4.2.2): measurements each {} s, seed {}",
                sig(first.assumptions.sample_s, 3),
                first.assumptions.seed
            ),
            &[
                "run",
                "guidance",
                "end (h)",
                "angle error (deg)",
                "radius error (km)",
                "outcome",
                "position estimate error (km)",
                "3-sigma (km)",
                "mean NEES (5)",
            ],
        );
        for (i, name) in names.iter().enumerate() {
            for (who, n) in &navigated {
                let run = [&n.escape_reduced_reference, &n.meo_to_geo, &n.leo_to_geo][i];
                t.row([
                    name.clone(),
                    (*who).into(),
                    sig(run.end_time_h, 5),
                    format!("{:.4}", run.final_angle_error_deg),
                    format!("{:.3}", run.final_radius_error_m / 1e3),
                    outcome(&run.outcome),
                    sig(run.final_position_error_m / 1e3, 3),
                    sig(run.final_position_3sigma_m / 1e3, 3),
                    sig(run.mean_nees, 3),
                ]);
            }
        }
        t.print();
        println!(
            "navigation noise (assumed; the thesis gives none): Earth angular diameter {} deg, \
             angular position {} deg (1 sigma), acceleration noise {} m^2/s^3",
            sig(first.assumptions.noise.horizon_sigma_rad.to_degrees(), 2),
            sig(first.assumptions.noise.angle_sigma_rad.to_degrees(), 2),
            sig(first.assumptions.noise.acceleration_psd_m2_s3, 2)
        );
    }
    Ok(())
}

/// The MPC's assumptions and its MEO->GEO weights study.
fn print_mpc_study(m: &MpcGuidance) {
    let mut t = Table::new(
        "MPC MEO -> GEO against its weights and GEO horizon (the thesis publishes neither; it uses a fifth of a period)",
        &[
            "Q factor",
            "GEO horizon (periods)",
            "angle error (deg)",
            "radius error (km)",
            "outcome",
            "mean |F|/F_max",
        ],
    );
    for r in &m.weights_study {
        t.row([
            sig(r.state_weight_factor, 3),
            sig(r.arrived_horizon_orbits, 3),
            format!("{:.4}", r.final_angle_error_deg),
            format!("{:.3}", r.final_radius_error_m / 1e3),
            outcome(&r.outcome),
            format!("{:.3}", r.mean_thrust_fraction),
        ]);
    }
    t.print();
    let a = &m.assumptions;
    println!("MPC model: {}", a.linearisation);
    println!("MPC cost: {}", a.cost);
    println!("MPC thrust limit: {}", a.thrust_limit);
    println!("MPC solver: {}", a.solver);
    println!("MPC horizons: {}", a.horizons);
}

/// The MEO->GEO run on the estimate: the size of the position estimation error (radial and
/// along-track) against the filter's 3-sigma bounds.
fn write_navigation_plot(dir: &Path, n: &guidance::Navigated, who: &str, file: &str) -> Result<()> {
    let s = &n.meo_to_geo.samples;
    let pts = |f: &dyn Fn(&review::staging::trajectory::navigation::NavigationSample) -> f64| -> Vec<(f64, f64)> {
        s.iter().map(|x| (x.t_s / HOUR, f(x))).collect()
    };
    let e_r = pts(&|x| ((x.truth[0] - x.estimate[0]) / 1e3).abs());
    let e_t = pts(&|x| (x.estimate[0] * (x.truth[1] - x.estimate[1]) / 1e3).abs());
    let b_r = pts(&|x| 3.0 * x.sigma[0] / 1e3);
    let b_t = pts(&|x| 3.0 * x.estimate[0] * x.sigma[1] / 1e3);
    Chart::new(
        format!("EKF position estimation error, MEO -> GEO, {who} on the estimate (thesis 4.2.2)"),
        "time (h)",
        "|error| and 3-sigma bound (km)",
    )
    .line("radial |error|", &e_r)
    .dashed("radial 3 sigma", &b_r)
    .line("along-track |r dtheta|", &e_t)
    .dashed("along-track 3 sigma", &b_t)
    .save(&dir.join(file))
}

/// The LQR figures of the plotted model: the escape's radius against the reduced reference,
/// its thrust (thesis Fig 4-21) and both transfers against their references (Figs 4-6, 4-12).
fn write_guidance_plots(dir: &Path, g: &LqrGuidance, d: &review::Design) -> Result<()> {
    let (runs, label) = match g.plotted_model {
        LqrModel::ExactJacobian => (&g.exact, "exact Jacobian, scheduled"),
        LqrModel::Thesis => (&g.thesis_model, "thesis eq 4.7, fixed gain"),
    };
    let escape = &runs.escape_reduced_reference.run;
    let (_, reference) = guidance::reduced_reference(d)?;
    let actual: Vec<(f64, f64)> =
        escape.samples.iter().map(|(t, y, _)| (t / HOUR, y[0] / 1e3)).collect();
    let refr: Vec<(f64, f64)> =
        escape.samples.iter().map(|(t, _, _)| (t / HOUR, reference.state(*t)[0] / 1e3)).collect();
    Chart::new(format!("LQR escape along the reduced reference ({label})"), "time (h)", "r (km)")
        .line("actual", &actual)
        .dashed("reference A.12", &refr)
        .save(&dir.join("escape_lqr_radius.png"))?;
    let thrust_mag: Vec<(f64, f64)> = escape
        .samples
        .iter()
        .map(|(t, _, u)| (t / reference.escape_time(), u[0].hypot(u[1]) / g.thrust_n))
        .collect();
    Chart::new(
        format!("LQR control thrust (thesis Fig 4-21; {label})"),
        "t / t_esc",
        "|F| / F_max",
    )
    .line("|F| / F_max", &thrust_mag)
    .save(&dir.join("escape_lqr_thrust.png"))?;
    let radius = |r: &guidance::Run| -> Vec<(f64, f64)> {
        r.samples.iter().map(|(t, y, _)| (t / HOUR, y[0] / 1e3)).collect()
    };
    let reference_radius = |r0: f64, r: &guidance::Run| -> Result<Vec<(f64, f64)>> {
        let guided = guidance::transfer_reference(d, r0)?;
        Ok(r.samples.iter().map(|(t, _, _)| (t / HOUR, guided.state(*t)[0] / 1e3)).collect())
    };
    Chart::new(
        format!("LQR transfers at 10x thrust (thesis Figs 4-6, 4-12; {label})"),
        "time (h)",
        "r (km)",
    )
    .line("MEO -> GEO", &radius(&runs.meo_to_geo))
    .dashed("MEO reference", &reference_radius(guidance::MEO_RADIUS_M, &runs.meo_to_geo)?)
    .line("LEO -> GEO", &radius(&runs.leo_to_geo))
    .dashed("LEO reference", &reference_radius(guidance::LEO_RADIUS_M, &runs.leo_to_geo)?)
    .save(&dir.join("escape_lqr_transfers.png"))?;
    Ok(())
}

/// The MPC figures: each transfer in the orbit plane against its reference with the final
/// positions marked (thesis Figs 4-8, 4-14) and its thrust components over the maximum (Figs 4-9,
/// 4-15).
fn write_mpc_plots(dir: &Path, m: &MpcGuidance, d: &review::Design) -> Result<()> {
    let f_max = guidance::TRANSFER_THRUST_MULTIPLE * m.thrust_n;
    for (run, r0, name, figs) in [
        (&m.meo_to_geo, guidance::MEO_RADIUS_M, "meo", ("4-8", "4-9")),
        (&m.leo_to_geo, guidance::LEO_RADIUS_M, "leo", ("4-14", "4-15")),
    ] {
        let reference = guidance::transfer_reference(d, r0)?;
        let xy = |r: f64, th: f64| (r * th.cos() / 1e3, r * th.sin() / 1e3);
        let s = &run.run.samples;
        let actual: Vec<(f64, f64)> = s.iter().map(|(_, y, _)| xy(y[0], y[1])).collect();
        let refxy: Vec<(f64, f64)> = s
            .iter()
            .map(|(t, _, _)| {
                let x = reference.state(*t);
                xy(x[0], x[1])
            })
            .collect();
        let label = if name == "meo" { "MEO" } else { "LEO" };
        let extent = 1.05 * review::units::R_GEO / 1e3;
        Chart::new(
            format!(
                "MPC {label} -> GEO at 10x thrust (thesis Fig {}): final angle to the reference {:.3} deg",
                figs.0, run.run.final_angle_error_deg
            ),
            "x (km)",
            "y (km)",
        )
        .line("spacecraft", &actual)
        .companion_points(&actual[actual.len().saturating_sub(1)..])
        .dashed("reference", &refxy)
        .companion_points(&refxy[refxy.len().saturating_sub(1)..])
        .x_range(-extent, extent)
        .y_range(-extent, extent)
        .equal_aspect()
        .note("markers: final positions")
        .save(&dir.join(format!("escape_mpc_{name}_trajectory.png")))?;
        let fr: Vec<(f64, f64)> = s.iter().map(|(t, _, u)| (t / HOUR, u[0] / f_max)).collect();
        let ft: Vec<(f64, f64)> = s.iter().map(|(t, _, u)| (t / HOUR, u[1] / f_max)).collect();
        Chart::new(
            format!("MPC control thrust, {label} -> GEO (thesis Fig {})", figs.1),
            "time (h)",
            "thrust / F_max",
        )
        .line("angular F_theta / F_max", &ft)
        .line("radial F_r / F_max", &fr)
        .y_range(-1.05, 1.05)
        .save(&dir.join(format!("escape_mpc_{name}_thrust.png")))?;
    }
    Ok(())
}
