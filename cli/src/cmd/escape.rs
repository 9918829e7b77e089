//! `stagesim escape`: the low-thrust escape spiral from the scenario's circular orbit (thesis
//! section 3.1, paper section VI), unstaged and staged, against the closed forms of paper eqs
//! 25-29; `--s-table` reproduces paper Table 2; the analytical reference and its thrust reduction
//! factor (thesis A.12-A.15, 4.46-4.51) are reported alongside.

use crate::Context;
use crate::plot::{Chart, Kind};
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::escape::{self, Escape, EscapeOptions, Spiral};
use serde_json::{Value, json};
use staging::constants::HOUR;
use staging::trajectory::dynamics::{MOON_ORBIT_RADIUS, PolarState, THETA, VR, VTHETA};
use staging::trajectory::escape::{
    EscapeProblem, EscapeResult, Staging, propagate_escape, propagate_escape_observed,
};
use staging::trajectory::reference::{ReductionMassFlow, ReductionProblem, ReferenceTrajectory};
use staging::trajectory::s_factor::{PAPER_TABLE_2, s_factor};
use staging::trajectory::{PointingLaw, dynamics};
use std::fmt::Write as _;
use std::path::Path;

/// The Earth drawn to scale in the spiral plots, km (its equatorial radius, the crate's one value).
const EARTH_RADIUS_KM: f64 = staging::constants::R_EARTH / 1e3;

/// Thrust pointing law on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Law {
    /// Thrust along theta-hat (a face kept towards Earth).
    Angular,
    /// Thrust along the velocity.
    Velocity,
}

/// Closed-loop guidance along the analytical reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Guidance {
    /// Infinite-horizon LQR with thrust saturation (thesis 4.2.1).
    Lqr,
}

/// Linear model the LQR gain is designed on (`--lqr-model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum LqrModelArg {
    /// Exact Jacobian of thesis eq 4.34 at the reference's current radius, gains scheduled
    /// along the reference.
    #[default]
    Exact,
    /// Thesis-literal: eqs 4.7-4.8 as printed at the initial orbit, one fixed gain (reproduces
    /// the thesis' LEO->GEO failure).
    Thesis,
}

/// Escape spiral from the scenario's orbit: time, mass, Delta-V, revolutions, staging.
///
/// Angular and velocity pointing are modelled; free (optimal) pointing (thesis Fig 3-1) and the
/// coast-arc Pareto front (thesis Figs 3-4..3-7) are not yet modelled.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Pointing law (default: the scenario's `orbit.pointing`).
    #[arg(long, value_enum)]
    law: Option<Law>,

    /// Also fly the scenario's stack: each stage fires for its lifetime, then its dry mass and any
    /// unburnt fuel are dropped and the next one fires.
    #[arg(long)]
    staged: bool,

    /// Constant propulsive acceleration F/m0 without mass loss (the paper Table 2 model) instead
    /// of constant thrust with mass flow F/c.
    #[arg(long)]
    constant_acceleration: bool,

    /// Print paper Table 2 (escape scalar factor S, both laws) next to the propagated values.
    #[arg(long)]
    s_table: bool,

    /// Also fly LQR guidance (thesis 4.2.3-4.2.4): escape along the reduced reference (C from eq
    /// 4.51, physical mass flow), and the MEO->GEO and LEO->GEO transfers at 10x thrust.
    #[arg(long, value_enum)]
    guidance: Option<Guidance>,

    /// With `--guidance lqr`: the model whose runs are plotted under `--out` (the table and JSON
    /// always show both): `exact` (exact Jacobian, scheduled gains) or `thesis` (eqs 4.7-4.8 as
    /// printed, fixed gain at the initial orbit).
    #[arg(long, value_enum, default_value_t = LqrModelArg::Exact, value_name = "MODEL")]
    lqr_model: LqrModelArg,

    /// Also give the reference escape time (thesis eq 4.47) at this thrust reduction factor C
    /// (repeatable; the thesis' 1, 0.8, 0.6978 and 0.4323 are always shown).
    #[arg(long, value_name = "C")]
    thrust_reduction: Vec<f64>,

    /// Integrator tolerance, relative and absolute on the SI state.
    #[arg(long, default_value_t = 1e-10, value_name = "TOL")]
    rtol: f64,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    if args.s_table {
        return s_table(args, ctx);
    }
    if args.guidance == Some(Guidance::Lqr) {
        return guidance(ctx, args.lqr_model);
    }
    let d = ctx.design()?;
    let o = EscapeOptions {
        law: args.law.map(|l| match l {
            Law::Angular => PointingLaw::Angular,
            Law::Velocity => PointingLaw::Velocity,
        }),
        constant_acceleration: args.constant_acceleration,
        staged: args.staged,
        rtol: args.rtol,
        thrust_reductions: args.thrust_reduction.clone(),
    };
    let e = escape::escape(d, &o).context("escape analysis")?;
    if let Some(dir) = ctx.out_dir()? {
        write_design_outputs(dir, d, &o)?;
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
    let r0 = d.orbit.initial_radius_m;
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
        let described = |x: &Option<staging::trajectory::reference::ThrustReduction>| {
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

fn state_json(y: &PolarState) -> Value {
    json!({
        "r_m": y[0], "theta_rad": y[THETA], "v_r_m_s": y[VR], "v_theta_m_s": y[VTHETA], "mass_kg": y[4],
    })
}

/// `--s-table`: paper Table 2 against propagation (constant acceleration, dimensionless units).
fn s_table(args: &Args, ctx: &Context) -> Result<()> {
    let tol = args.rtol.min(1e-11);
    let mut rows = Vec::new();
    for (gamma, s_ang, s_vel) in PAPER_TABLE_2 {
        let a = s_factor(gamma, PointingLaw::Angular, tol)?;
        let v = s_factor(gamma, PointingLaw::Velocity, tol)?;
        rows.push((gamma, a, s_ang, v, s_vel));
    }
    if ctx.json {
        return ctx.print_json(&json!({
            "assumptions": {
                "model": "constant propulsive acceleration, no mass loss, circular start, stop at specific energy = 0",
                "units": "mu = r0 = 1",
                "rtol": tol,
                "equation": "S = (1 - a_p t_esc / v0) / gamma^(1/4) (paper eq 24)",
            },
            "rows": rows.iter().map(|(g, a, sa, v, sv)| json!({
                "gamma": g,
                "angular": {"s": a.s, "paper": sa, "revolutions": a.revolutions, "rhs_evaluations": a.stats.rhs_evaluations},
                "velocity": {"s": v.s, "paper": sv, "revolutions": v.revolutions, "rhs_evaluations": v.stats.rhs_evaluations},
            })).collect::<Vec<_>>(),
        }));
    }
    let mut t = Table::new(
        "Paper Table 2: escape-time scalar factor S (constant acceleration, eq 24)",
        &["gamma", "angular", "paper", "diff", "velocity", "paper", "diff", "revolutions"],
    );
    for (g, a, sa, v, sv) in &rows {
        t.row([
            format!("{g:e}"),
            format!("{:.5}", a.s),
            format!("{sa:.4}"),
            format!("{:+.5}", a.s - sa),
            format!("{:.5}", v.s),
            format!("{sv:.4}"),
            format!("{:+.5}", v.s - sv),
            sig(a.revolutions, 4),
        ]);
    }
    t.print();
    Ok(())
}

/// [`write_outputs`] for the design's escape problem with `o`.
pub fn write_design_outputs(dir: &Path, d: &review::Design, o: &EscapeOptions) -> Result<()> {
    let problem = escape::problem(d, o)?;
    let reference =
        ReferenceTrajectory::new(problem.mu, problem.r0, problem.initial_acceleration())?;
    write_outputs(dir, &problem, o.staged.then(|| escape::staging(d)), &reference)
}

/// Most rows of `trajectory.csv` (and points of each plot).
pub const MAX_TRAJECTORY_ROWS: usize = 100_000;

/// Trajectory CSV and PNG plots for `--out`: spiral with the Moon's orbit (thesis Fig 3-2), r(t)
/// against the analytical reference (A.12), thrust components.
fn write_outputs(
    dir: &Path,
    problem: &EscapeProblem,
    staging: Option<Staging>,
    reference: &ReferenceTrajectory,
) -> Result<()> {
    // Re-run with a step limit of 1/90 of the initial period so the plotted spiral is smooth,
    // but no finer than the run's span / MAX_TRAJECTORY_ROWS: a slow spiral from LEO makes
    // hundreds of thousands of revolutions (the finer limit wrote 1.8 GB of CSV in 28 s).
    let period = std::f64::consts::TAU * (problem.r0.powi(3) / problem.mu).sqrt();
    let mut p = *problem;
    p.staging = staging;
    let span = propagate_escape(&p)?.time;
    p.tolerances =
        p.tolerances.with_max_step((period / 90.0).max(span / MAX_TRAJECTORY_ROWS as f64))?;
    let mut samples: Vec<(f64, PolarState, u32)> = Vec::new();
    let mut stride = 1usize;
    let mut seen = 0usize;
    let mut last = None;
    // Every `stride`-th step; the stride doubles (and every other kept row goes) whenever the
    // rows would pass the limit, so the CSV and the plots stay bounded whatever the step count.
    let mut push = |t: f64, y: &PolarState, stage: u32| {
        if seen.is_multiple_of(stride) {
            samples.push((t, *y, stage));
            if samples.len() > MAX_TRAJECTORY_ROWS {
                let mut k = 0;
                samples.retain(|_| {
                    k += 1;
                    k % 2 == 1
                });
                stride *= 2;
            }
            last = None;
        } else {
            last = Some((t, *y, stage));
        }
        seen += 1;
    };
    let y0 = dynamics::circular_state(p.mu, p.r0, p.m0);
    push(0.0, &y0, 1);
    propagate_escape_observed(&p, &mut push)?;
    samples.extend(last);

    let mut csv = String::from(
        "t_s,stage,r_m,theta_rad,v_r_m_s,v_theta_m_s,mass_kg,x_m,y_m,specific_energy_j_per_kg,f_r_n,f_theta_n,r_reference_m\n",
    );
    let mut xy = Vec::with_capacity(samples.len());
    let mut rt = Vec::with_capacity(samples.len());
    let mut rref = Vec::with_capacity(samples.len());
    let mut fr = Vec::with_capacity(samples.len());
    let mut ft = Vec::with_capacity(samples.len());
    let t_ref_end = reference.escape_time();
    for (t, y, stage) in &samples {
        let (x, yy) = (y[0] * y[THETA].cos(), y[0] * y[THETA].sin());
        let d = p.pointing.direction(y);
        let f = [p.thrust * d[0], p.thrust * d[1]];
        let r_ref = if *t <= t_ref_end { reference.state(*t)[0] } else { f64::NAN };
        let _ = writeln!(
            csv,
            "{t},{stage},{},{},{},{},{},{x},{yy},{},{},{},{r_ref}",
            y[0],
            y[THETA],
            y[VR],
            y[VTHETA],
            y[4],
            dynamics::specific_energy(p.mu, y),
            f[0],
            f[1],
        );
        xy.push((x / 1e3, yy / 1e3));
        rt.push((t / HOUR, y[0] / 1e3));
        if r_ref.is_finite() {
            rref.push((t / HOUR, r_ref / 1e3));
        }
        fr.push((t / HOUR, f[0] * 1e3));
        ft.push((t / HOUR, f[1] * 1e3));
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

/// The three thesis 4.2.3-4.2.4 closed-loop runs of one LQR model.
struct GuidanceRuns {
    escape: staging::trajectory::guidance::lqr::GuidanceResult,
    meo: staging::trajectory::guidance::lqr::GuidanceResult,
    leo: staging::trajectory::guidance::lqr::GuidanceResult,
}

/// `--guidance lqr`: thesis 4.2.3-4.2.4 closed-loop runs with both LQR models.
fn guidance(ctx: &Context, plotted: LqrModelArg) -> Result<()> {
    use staging::trajectory::guidance::lqr::{
        GuidanceProblem, GuidanceResult, GuidedReference, LqrModel, LqrWeights, fly_escape_with,
        fly_transfer_with,
    };
    let d = ctx.design()?;
    let thrust = d.propulsion.average_thrust_n;
    let base = GuidanceProblem {
        mu: d.orbit.mu_m3_s2,
        r0: d.orbit.initial_radius_m,
        m0: d.spacecraft.initial_mass_kg,
        f_max: thrust,
        exhaust_velocity: d.propulsion.exhaust_velocity_m_s,
        weights: LqrWeights::default(),
        schedule_points: 400,
    };
    let c = ReductionProblem {
        mu: base.mu,
        r0: base.r0,
        m0: base.m0,
        thrust,
        exhaust_velocity: base.exhaust_velocity,
        mass_flow: ReductionMassFlow::Magnitude,
        staging: None,
    }
    .solve()?;
    let ten = GuidanceProblem { f_max: 10.0 * thrust, ..base };
    let r_geo = dynamics::R_GEO;
    let fly = |model: LqrModel| -> Result<GuidanceRuns> {
        let name = match model {
            LqrModel::ExactJacobian => "exact-Jacobian",
            LqrModel::Thesis => "thesis-literal",
        };
        Ok(GuidanceRuns {
            escape: fly_escape_with(model, &base, c.c)
                .with_context(|| format!("{name} LQR escape"))?,
            meo: fly_transfer_with(
                model,
                &GuidanceProblem { r0: 20_000e3, ..ten },
                r_geo,
                0.75,
                3.0,
            )
            .with_context(|| format!("{name} LQR MEO->GEO"))?,
            leo: fly_transfer_with(
                model,
                &GuidanceProblem { r0: 7_000e3, ..ten },
                r_geo,
                0.75,
                3.0,
            )
            .with_context(|| format!("{name} LQR LEO->GEO"))?,
        })
    };
    let exact = fly(LqrModel::ExactJacobian)?;
    let thesis = fly(LqrModel::Thesis)?;
    if let Some(dir) = ctx.out_dir()? {
        let (runs, label) = match plotted {
            LqrModelArg::Exact => (&exact, "exact Jacobian, scheduled"),
            LqrModelArg::Thesis => (&thesis, "thesis eq 4.7, fixed gain"),
        };
        let escape = &runs.escape;
        let actual: Vec<(f64, f64)> =
            escape.samples.iter().map(|(t, y, _)| (t / HOUR, y[0] / 1e3)).collect();
        let reference = ReferenceTrajectory::new(base.mu, base.r0, c.a_p)?;
        let refr: Vec<(f64, f64)> = escape
            .samples
            .iter()
            .map(|(t, _, _)| (t / HOUR, reference.state(*t)[0] / 1e3))
            .collect();
        Chart::new(
            format!("LQR escape along the reduced reference ({label})"),
            "time (h)",
            "r (km)",
        )
        .line("actual", &actual)
        .dashed("reference A.12", &refr)
        .save(&dir.join("escape_lqr_radius.png"))?;
        let thrust_mag: Vec<(f64, f64)> = escape
            .samples
            .iter()
            .map(|(t, _, u)| (t / reference.escape_time(), u[0].hypot(u[1]) / thrust))
            .collect();
        Chart::new(
            format!("LQR control thrust (thesis Fig 4-21; {label})"),
            "t / t_esc",
            "|F| / F_max",
        )
        .line("|F| / F_max", &thrust_mag)
        .save(&dir.join("escape_lqr_thrust.png"))?;
        let radius = |r: &GuidanceResult| -> Vec<(f64, f64)> {
            r.samples.iter().map(|(t, y, _)| (t / HOUR, y[0] / 1e3)).collect()
        };
        // The transfer reference (A.12 at 75 % of the 10x thrust, then the GEO circle).
        let reference_radius = |r0: f64, r: &GuidanceResult| -> Result<Vec<(f64, f64)>> {
            let guided = GuidedReference::Transfer {
                reference: ReferenceTrajectory::new(base.mu, r0, 0.75 * ten.f_max / base.m0)?,
                r_final: r_geo,
                thrust: 0.75 * ten.f_max,
            };
            Ok(r.samples.iter().map(|(t, _, _)| (t / HOUR, guided.state(*t)[0] / 1e3)).collect())
        };
        Chart::new(
            format!("LQR transfers at 10x thrust (thesis Figs 4-6, 4-12; {label})"),
            "time (h)",
            "r (km)",
        )
        .line("MEO -> GEO", &radius(&runs.meo))
        .dashed("MEO reference", &reference_radius(20_000e3, &runs.meo)?)
        .line("LEO -> GEO", &radius(&runs.leo))
        .dashed("LEO reference", &reference_radius(7_000e3, &runs.leo)?)
        .save(&dir.join("escape_lqr_transfers.png"))?;
    }
    let js = |r: &GuidanceResult| {
        json!({
            "end_time_h": r.t_end / HOUR,
            "final_angle_error_deg": r.angle_error_deg,
            "final_radius_error_m": r.radius_error,
            "crashed": r.crashed,
            "min_radius_m": r.samples.iter().map(|s| s.1[0]).fold(f64::INFINITY, f64::min),
            "final_state": state_json(&r.final_state),
            "max_riccati_residual": r.max_riccati_residual,
        })
    };
    if ctx.json {
        return ctx.print_json(&json!({
            "assumptions": {
                "linearisation": "exact Jacobian of thesis eq 4.34 at the reference radius (eq 4.7 as printed is not used)",
                "gain_schedule_points": base.schedule_points,
                "weights": "Bryson: 100 km, 1 deg, 10 m/s, 10 m/s; R = I / F_max^2",
                "saturation": "|F| <= F_max",
                "transfers": "4 kg, 10x scenario thrust, reference at 75 %, 3 GEO orbits of hold",
            },
            "escape_reduced_reference": { "c": c.c, "run": js(&exact.escape) },
            "meo_to_geo": js(&exact.meo),
            "leo_to_geo": js(&exact.leo),
            "thesis_model": {
                "assumptions": {
                    "linearisation": "thesis eqs 4.7-4.8 as printed (SI), at the initial orbit r0, v0, m0 and the reference thrust F",
                    "gain": "fixed (one Riccati solve per run)",
                    "weights": "same Bryson weights on r, theta, v_r, v_theta; zero on the mass; R = I / F_max^2",
                    "mass_reference": "m0 - F t / c during a transfer, constant after; not fed back for escape",
                },
                "escape_reduced_reference": { "c": c.c, "run": js(&thesis.escape) },
                "meo_to_geo": js(&thesis.meo),
                "leo_to_geo": js(&thesis.leo),
            },
            "plotted_model": match plotted { LqrModelArg::Exact => "exact", LqrModelArg::Thesis => "thesis" },
            "thesis": { "meo_to_geo_angle_deg": 1.7, "leo_to_geo": "LQR fails, spacecraft falls inward" },
        }));
    }
    let mut t = Table::new(
        "LQR guidance (thesis 4.2.3-4.2.4): exact Jacobian (scheduled) vs thesis eq 4.7 (fixed gain)",
        &["run", "model", "end (h)", "angle error (deg)", "radius error (km)", "outcome", "thesis"],
    );
    let outcome = |r: &GuidanceResult| -> String {
        if r.crashed {
            "crashed (fell inward)".into()
        } else if r.radius_error.abs() > 0.01 * r.final_reference[0] {
            let way = if r.radius_error < 0.0 { "inward" } else { "outward" };
            format!("diverged {way} (r off by {} km)", sig(r.radius_error / 1e3, 3))
        } else {
            "followed".into()
        }
    };
    let runs = [
        (format!("escape, reduced reference C = {}", sig(c.c, 4)), "follows the reference"),
        ("MEO -> GEO, 10x thrust".to_string(), "1.7 deg"),
        ("LEO -> GEO, 10x thrust".to_string(), "fails, falls inward"),
    ];
    for (i, (name, thesis_says)) in runs.iter().enumerate() {
        for (model, r) in [("exact", &exact), ("thesis", &thesis)] {
            let run = [&r.escape, &r.meo, &r.leo][i];
            t.row([
                name.clone(),
                model.into(),
                sig(run.t_end / HOUR, 5),
                format!("{:.4}", run.angle_error_deg),
                format!("{:.3}", run.radius_error / 1e3),
                outcome(run),
                (*thesis_says).into(),
            ]);
        }
    }
    t.print();
    Ok(())
}
