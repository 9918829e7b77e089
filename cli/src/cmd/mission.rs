//! `stagesim mission`: preliminary design of the stack for a Delta-V or for escape.
//!
//! Stages required (paper eq 7 raw and rounded, the exact count), Delta-V capability (eq 6 and
//! the exact rocket equation), stack mass and volume (thesis eqs 3.39-3.47), payload left, firing
//! time staged / un-staged (eqs 9-11 and time propagation), success probability (eqs 14-16), the
//! backloaded stage-timing saving (thesis 3.77-3.89) and what the recommended margins (margins
//! table 11) cost. `--out DIR` writes paper Figs 3-8 and 10 and thesis Figs 3-16, 3-22, 3-23.

use crate::Context;
use crate::plot::{Chart, Kind};
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use clap::builder::TypedValueParser as _;
use review::Design;
use review::analysis::mission::{self, Mission};
use review::scenario::Target;
use staging::analytic::{self, MassAverage, StageStack};
use staging::exact::{self, FuelModel};
use staging::sizing::{self, StageHardware};
use staging::timing::{self, TimingProblem};
use std::path::Path;

const HOUR: f64 = 3600.0;
const DAY: f64 = 24.0 * HOUR;

/// What the scenario's stack delivers against the mission target, and what the target needs.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Judge against this mission Delta-V, m/s, instead of the scenario's target (the same as
    /// `--set mission.target=delta-v --set mission.delta_v_m_s=M/S`).
    #[arg(long, value_name = "M/S", conflicts_with = "escape")]
    delta_v: Option<f64>,

    /// Judge against escape from the scenario's initial circular orbit (paper eq 26 with the
    /// pointing law's S; the same as `--set mission.target=escape`).
    #[arg(long)]
    escape: bool,

    /// Monte Carlo samples of the Delta-V distribution (the paper Fig 8 numbers in the table and
    /// the figure under `--out`).
    #[arg(long, default_value_t = 200_000, value_name = "N")]
    mc_samples: u64,

    /// Margins table 5 column: the longest missed-thrust outage covered, days (7, 14 or 28).
    #[arg(long, default_value_t = 14, value_name = "DAYS", value_parser = clap::builder::PossibleValuesParser::new(["7", "14", "28"]).map(|s| s.parse::<u32>().unwrap_or(14)))]
    outage_days: u32,

    /// Margins table 5 column: where in the timeline the outage may fall, % (85 or 100).
    #[arg(long, default_value_t = 85, value_name = "PCT", value_parser = clap::builder::PossibleValuesParser::new(["85", "100"]).map(|s| s.parse::<u32>().unwrap_or(85)))]
    coverage_pct: u32,

    /// End of margins table 11's duty-cycle range (10-14 %): low | high.
    #[arg(long, value_enum, default_value_t = EndArg::Low)]
    margins: EndArg,

    /// Seed of the Monte Carlo for paper Fig 8.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// End of a margins table 11 range on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum EndArg {
    /// Low end (duty-cycle margin 10 %).
    Low,
    /// High end (duty-cycle margin 14 %).
    High,
}

/// The design under review, with `--delta-v`/`--escape` applied as scenario overrides.
fn design_for(args: &Args, ctx: &Context) -> Result<Design> {
    if args.delta_v.is_none() && !args.escape {
        return Ok(ctx.design()?.clone());
    }
    let mut s = ctx.scenario.clone();
    if let Some(dv) = args.delta_v {
        s.mission.target = Target::DeltaV;
        s.mission.delta_v_m_s = dv;
    } else {
        s.mission.target = Target::Escape;
    }
    if let Some(p) = s.problems().first() {
        anyhow::bail!("{}", p.to_string().replace("`mission.delta_v_m_s`", "--delta-v"));
    }
    Design::resolve(&s).with_context(|| ctx.scenario_name())
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let d = design_for(args, ctx)?;
    use staging::margins::{Coverage, Outage};
    let o = mission::MissionOptions {
        mc_samples: args.mc_samples,
        seed: args.seed,
        margins: mission::MarginOptions {
            outage: match args.outage_days {
                7 => Outage::Days7,
                28 => Outage::Days28,
                _ => Outage::Days14,
            },
            coverage: if args.coverage_pct == 100 {
                Coverage::Full100
            } else {
                Coverage::Partial85
            },
            end: match args.margins {
                EndArg::Low => mission::TableEnd::Low,
                EndArg::High => mission::TableEnd::High,
            },
        },
    };
    let m = mission::mission(&d, &o).context("mission analysis")?;
    let mut notes = Vec::new();
    if let Some(dir) = ctx.out_dir()? {
        notes = write_plots(dir, &d, args.mc_samples, args.seed)?;
    }
    if ctx.json {
        return ctx.print_json(&serde_json::json!({ "mission": m, "figures_skipped": notes }));
    }
    print_tables(&d, &m);
    for n in &notes {
        eprintln!("stagesim: note: {n}");
    }
    Ok(())
}

/// The readable rendering of [`Mission`].
pub fn print_tables(d: &Design, m: &Mission) {
    let a = &m.achieves;
    let target = match d.mission.target {
        Target::Escape => format!("escape ({})", d.mission.delta_v_rule.text()),
        Target::DeltaV => "Delta-V given in the scenario".to_string(),
    };
    let needs_exact = m.needs.stages_exact.map_or("unreachable".to_string(), |n| n.to_string());
    let mut t = Table::new(
        format!(
            "stagesim mission: the design has {} stage{}, the target needs {} (exact) / {} (paper eq 7)",
            a.stages,
            if a.stages == 1 { "" } else { "s" },
            needs_exact,
            m.needs.stages_eq7
        ),
        &["quantity", "value", "unit"],
    );
    t.row(["mission Delta-V", &sig(m.delta_v_target_m_s, 5), "m/s"])
        .row(["average thrust F x throttle x duty", &sig(m.average_thrust_n * 1e3, 4), "mN"])
        .row([
            format!("Delta-V capability of the design's {} stage(s), exact", a.stages),
            sig(a.delta_v_capability_m_s, 5),
            "m/s".into(),
        ])
        .row(["Delta-V capability, paper eq 6", &sig(a.delta_v_capability_eq6_m_s, 5), "m/s"])
        .row(["reaches the target", if a.reaches_target { "yes" } else { "NO" }, ""])
        .row(["stages needed, exact (numerical)", &needs_exact, ""])
        .row([
            "stages needed, paper eq 7 raw / rounded up",
            &format!("{} / {}", sig(m.needs.stages_eq7_raw, 4), m.needs.stages_eq7),
            "",
        ])
        .row([
            "stages needed, thesis eq 3.36 (no fuel) raw",
            &sig(m.needs.stages_no_fuel_eq3_36_raw, 4),
            "",
        ])
        .row([
            format!("{} stages (paper eq 7) fit", m.needs.fits_eq7.stages),
            fit_text(&m.needs.fits_eq7),
            String::new(),
        ]);
    if let Some(f) = &m.needs.fits_exact {
        t.row([format!("{} stages (exact) fit", f.stages), fit_text(f), String::new()]);
    }
    t.row(["fuel per stage", &sig(m.sizing.fuel_per_stage_kg, 4), "kg"])
        .row([
            format!("stage height ({})", d.stack.height_rule.text()),
            sig(m.sizing.stage_height_m * 1e3, 4),
            "mm".into(),
        ])
        .row(["stack mass (thesis eq 3.40)", &sig(m.sizing.system_mass_kg, 4), "kg"])
        .row(["stack volume (thesis eq 3.47)", &sig(m.sizing.system_volume_u, 4), "U"])
        .row(["payload mass left", &sig(m.sizing.payload_mass_kg, 4), "kg"])
        .row(["payload volume left", &sig(m.sizing.payload_volume_u, 4), "U"])
        .row([
            "firing time staged, N_raw L (eq 10)",
            &sig(m.firing_time.staged_eq10_s / DAY, 4),
            "days",
        ])
        .row([
            "firing time staged, exact rocket equation per stage",
            &m.firing_time.staged_exact_s.map_or("unreachable".into(), |t| sig(t / DAY, 4)),
            "days",
        ])
        .row(["firing time un-staged (eq 9)", &sig(m.firing_time.unstaged_eq9_s / DAY, 4), "days"])
        .row([
            "ratio tau, eq 11 / exact",
            &format!(
                "{} / {}",
                sig(m.firing_time.tau_eq11, 4),
                m.firing_time.tau_exact.map_or("-".into(), |t| sig(t, 4))
            ),
            "",
        ])
        .row([
            format!("success probability, sigma_L = {} h", sig(d.stack.lifetime_sigma_s / HOUR, 3)),
            sig(100.0 * m.success.probability, 5),
            "%".into(),
        ])
        .row([
            "  paper eqs 14-16 (eq 5 mass average)",
            &sig(100.0 * m.success.eq16_probability, 5),
            "%",
        ])
        .row([
            format!(
                "Delta-V reached at {} sigma ({} %)",
                m.success.sigmas,
                sig(100.0 * m.success.cutoff_probability, 4)
            ),
            m.success.cutoff_delta_v_m_s.map_or_else(
                || "none: the normal model reaches below 0 m/s".to_string(),
                |c| sig(c, 5),
            ),
            "m/s".into(),
        ]);
    let dist = |t: &mut Table, label: String, x: &mission::Distribution| {
        t.row([
            format!("{label}: mean, eqs 14-15 / Monte Carlo"),
            format!(
                "{} / {} ({:+.2} %)",
                sig(x.eq14_mean_m_s, 5),
                sig(x.monte_carlo_mean_m_s, 5),
                100.0 * x.eq14_mean_error_fraction
            ),
            "m/s".into(),
        ])
        .row([
            format!("{label}: sigma, eq 15 / Monte Carlo"),
            format!(
                "{} / {} ({:+.1} %)",
                sig(x.eq15_sigma_m_s, 4),
                sig(x.monte_carlo_sigma_m_s, 4),
                100.0 * x.eq15_sigma_error_fraction
            ),
            "m/s".into(),
        ]);
    };
    dist(&mut t, format!("Delta-V of the {} stages", m.distribution.stages), &m.distribution);
    t.row([
        "  Monte Carlo P(Delta-V >= target), loaded fuel".to_string(),
        sig(100.0 * m.distribution.monte_carlo_probability, 5),
        "%".into(),
    ]);
    if let Some(f8) = &m.paper_fig8_five_stages {
        dist(&mut t, "paper Fig 8, 5 stages, burned fuel".to_string(), f8);
    }
    if let Some(ts) = &m.stage_timing {
        t.row(["backloaded timing: lambda_N (thesis eq 3.87)", &sig(ts.lambda_n, 4), ""]).row([
            "backloaded timing: saving available / max",
            &format!(
                "{} / {}",
                sig(ts.available_saving_s / HOUR, 4),
                sig(ts.max_saving_s / HOUR, 4)
            ),
            "h",
        ]);
    }
    t.print();
    println!("mission Delta-V: {target}");
    if let Some(tau) = m.firing_time.tau_exact {
        println!(
            "tau: eq 11 is {:+.1} % off the exact ratio here; the paper's ~1 % (section IV) holds near \
             1970 m/s with Isp 1000 s, or with Isp 2500 s (at 3 km/s, Isp 1000 s it is +2.1 %)",
            100.0 * (m.firing_time.tau_eq11 / tau - 1.0)
        );
    }
    if let Some(x) = &m.transition_no_fuel {
        println!(
            "{} -> {} stages (fuel neglected) at {} m/s by paper eq 3, {} m/s exact (eq 1): {} m/s \
             apart; the paper quotes 9 m/s for 8 -> 9, its equations give 10.0 m/s",
            x.stages,
            x.stages + 1,
            sig(x.eq3_m_s, 5),
            sig(x.eq1_m_s, 5),
            sig(x.eq1_m_s - x.eq3_m_s, 3)
        );
    }
    let p = &d.propulsion;
    let target_perf = (p.full_thrust_n - 2.56e-3).abs() < 1e-12
        && p.specific_impulse_s == 2500.0
        && (d.stack.lifetime_s - 1000.0 * HOUR).abs() < 1e-6;
    if target_perf {
        println!(
            "thesis Table 3.2 prints 1.3 kg for the target-performance stack; thesis eqs 3.39-3.42 \
             give {} kg with this {} kg stage dry mass (1.31 kg needs 0.2 kg)",
            sig(m.sizing.system_mass_kg, 3),
            d.stack.dry_mass_kg
        );
    }
    if let Some(line) = eq7_versus_exact(m) {
        println!("{line}");
    }

    if let Some(i) = &m.margins {
        let mo = &i.options;
        let mut t = Table::new(
            format!(
                "margins (table 11 {} end; table 5: {} d outage, {} % coverage)",
                match mo.end {
                    mission::TableEnd::Low => "low",
                    mission::TableEnd::High => "high",
                },
                mo.outage.days(),
                match mo.coverage {
                    staging::margins::Coverage::Partial85 => 85,
                    staging::margins::Coverage::Full100 => 100,
                }
            ),
            &["quantity", "nominal", "with margins", "unit"],
        );
        t.row(["stages, eq 7 raw", &sig(i.stages_raw[0], 4), &sig(i.stages_raw[1], 4), ""])
            .row(["stages to build", &i.stages[0].to_string(), &i.stages[1].to_string(), ""])
            .row([
                format!("Delta-V of {} stages, exact", i.stages[0]),
                sig(i.delta_v_capability_m_s[0], 5),
                sig(i.delta_v_capability_m_s[1], 5),
                "m/s".into(),
            ])
            .row([
                "fuel per stage",
                &sig(i.fuel_per_stage_kg[0], 4),
                &sig(i.fuel_per_stage_kg[1], 4),
                "kg",
            ])
            .row([
                "payload mass left",
                &sig(i.payload_mass_kg[0], 4),
                &sig(i.payload_mass_kg[1], 4),
                "kg",
            ])
            .row([
                "payload volume left",
                &sig(i.payload_volume_u[0], 4),
                &sig(i.payload_volume_u[1], 4),
                "U",
            ])
            .row([
                "elapsed firing time",
                &sig(i.elapsed_time_s[0] / DAY, 4),
                &sig(i.elapsed_time_s[1] / DAY, 4),
                "days",
            ]);
        t.print();
        println!(
            "margins cost {} extra stage(s); table 5 ({} d): power/duty {} %, propellant {} %, flight time {} %",
            i.extra_stages,
            mo.outage.days(),
            sig(100.0 * i.missed_thrust_power_or_duty_fraction, 2),
            sig(100.0 * i.missed_thrust_propellant_fraction, 2),
            sig(100.0 * i.missed_thrust_flight_time_fraction, 2)
        );
        let mut t = Table::new("margin sub-elements", &["budget", "item", "%"]);
        let total = |v: &[mission::MarginItem]| v.iter().map(|x| x.fraction).sum::<f64>();
        for (budget, list) in [
            ("duty cycle", &i.duty_cycle_items),
            ("EP power", &i.power_items),
            ("propellant", &i.propellant_items),
        ] {
            for x in list.iter() {
                t.row([budget.to_string(), x.name.clone(), sig(100.0 * x.fraction, 3)]);
            }
            t.row([budget.to_string(), "total".to_string(), sig(100.0 * total(list), 3)]);
        }
        t.print();
        let p = total(&i.propellant_items);
        let [lo, hi] = i.table_11_propellant_range_fraction;
        println!(
            "propellant margin {} % against table 11's recommended {}-{} %: {}",
            sig(100.0 * p, 3),
            sig(100.0 * lo, 2),
            sig(100.0 * hi, 2),
            if p < lo {
                "below the range"
            } else if p > hi {
                "above the range"
            } else {
                "inside the range"
            }
        );
    } else {
        println!("margins: the margined stack cannot reach the target Delta-V");
    }
}

/// "payload X kg, Y U left" of a stack fit.
fn left_text(f: &mission::StackFit) -> String {
    match (f.payload_mass_kg, f.payload_volume_u) {
        (Some(m), Some(v)) => format!("payload {} kg, {} U left", sig(m, 4), sig(v, 4)),
        _ => "no sizing".to_string(),
    }
}

/// "yes (payload ...)" or "NO: why (payload ...)".
fn fit_text(f: &mission::StackFit) -> String {
    if f.fits {
        format!("yes ({})", left_text(f))
    } else {
        format!("NO: {} ({})", f.why_not.as_deref().unwrap_or("does not fit"), left_text(f))
    }
}

/// The line that offers the fitting design when paper eq 7's rounded-up count does not fit the
/// spacecraft but the exact count does.
pub fn eq7_versus_exact(m: &Mission) -> Option<String> {
    let (e7, ex) = (&m.needs.fits_eq7, m.needs.fits_exact.as_ref()?);
    if e7.fits || !ex.fits || e7.stages == ex.stages {
        return None;
    }
    Some(format!(
        "paper eq 7 asks {} stages, which do not fit ({}; {}); the exact count {} fits ({}): \
         --set stages.count={} (or \"auto\")",
        e7.stages,
        e7.why_not.as_deref().unwrap_or("does not fit"),
        left_text(e7),
        ex.stages,
        left_text(ex),
        ex.stages
    ))
}

/// Paper Figs 3-8 and 10, thesis Figs 3-16, 3-22 and 3-23 as PNG files.
#[allow(clippy::too_many_arguments)]
pub fn write_plots(dir: &Path, d: &Design, mc_samples: u64, seed: u64) -> Result<Vec<String>> {
    let stack = &d.stage_stack();
    let hw = &StageHardware::ieps();
    let env = &d.envelope();
    let delta_v = d.mission.delta_v_target_m_s;
    let mut notes = Vec::new();
    // Paper Fig 3: Delta-V vs wet mass, 1..9 stages, and a single stage of unlimited life.
    let c = stack.exhaust_velocity();
    let mut staged = Vec::new();
    for n in 1..=9 {
        let st = stack.with_stages(n);
        let wet = f64::from(n) * (st.fuel_per_stage + st.stage_dry_mass);
        // Stacks heavier than the spacecraft are not designs; the figure stops there.
        let Ok(dv) = exact::delta_v(&st, FuelModel::Loaded) else { break };
        staged.push((wet, dv));
    }
    let single: Vec<(f64, f64)> = (0..=100)
        .map(|k| {
            let fuel = 2.5 * f64::from(k) / 100.0;
            (
                stack.stage_dry_mass + fuel,
                c * (stack.initial_mass / (stack.initial_mass - fuel)).ln(),
            )
        })
        .collect();
    Chart::new(
        "Paper Fig 3: Delta-V vs propulsion wet mass",
        "propulsion wet mass (kg)",
        "Delta-V (m/s)",
    )
    .points("stage-based, 1..9 stages (exact)", &staged)
    .dashed("single stage, unlimited lifetime", &single)
    .hline(delta_v, "mission Delta-V")
    .save(&dir.join("paper_fig3_delta_v_vs_wet_mass.png"))?;

    // Paper Fig 4: eq 6 error vs exact, N = 1..10, Isp 1000 s, 2500 s, and no fuel (eq 3 vs eq 1).
    let mut fig4 = Chart::new(
        "Paper Fig 4: error of the Delta-V approximation",
        "stages N",
        "error vs exact (%)",
    );
    for isp in [stack.specific_impulse, 2500.0] {
        let base = StageStack::sized(
            stack.initial_mass,
            1,
            stack.stage_dry_mass,
            stack.thrust,
            isp,
            stack.lifetime,
            stack.lifetime_sigma,
        );
        let pts: Vec<(f64, f64)> = (1..=10)
            .filter_map(|n| {
                let st = base.with_stages(n);
                let a = analytic::delta_v_with_fuel(&st).ok()?;
                let e = exact::delta_v(&st, FuelModel::Burned).ok()?;
                Some((f64::from(n), 100.0 * (a - e) / e))
            })
            .collect();
        fig4 = fig4.line(format!("Isp {isp} s (eq 6)"), &pts);
    }
    let nofuel: Vec<(f64, f64)> = (1..=10)
        .filter_map(|n| {
            let st = stack.with_stages(n);
            let a = analytic::delta_v_no_fuel(&st).ok()?;
            let e = analytic::delta_v_sum_no_fuel(&st).ok()?;
            Some((f64::from(n), 100.0 * (a - e) / e))
        })
        .collect();
    fig4.line("no fuel depletion (eq 3 vs eq 1)", &nofuel)
        .integer_x()
        .save(&dir.join("paper_fig4_delta_v_error.png"))?;

    // Paper Fig 5: stages required vs Delta-V, ceil(eq 7) and the numerical count.
    let mut analytic_n = Vec::new();
    let mut numeric_n = Vec::new();
    for k in 1..=400 {
        let dv = 10.0 * f64::from(k);
        if let (Ok(a), Ok(e)) = (
            analytic::stages_required_with_fuel(stack, dv),
            exact::stages_required(stack, dv, FuelModel::Burned),
        ) {
            analytic_n.push((dv, f64::from(a.rounded)));
            numeric_n.push((dv, f64::from(e)));
        }
    }
    Chart::new("Paper Fig 5: stages required", "mission Delta-V (m/s)", "stages required")
        .line("analytic, ceil(eq 7)", &analytic_n)
        .dashed("numerical (exact)", &numeric_n)
        .integer_y()
        .save(&dir.join("paper_fig5_stages_required.png"))?;

    // Paper Fig 6: thrust / lifetime trade-off at 2.5 km/s, eq 8 and exact boundaries.
    let dv6 = 2500.0;
    let f0 = stack.thrust;
    let l0 = stack.lifetime;
    let mut fig6 = Chart::new(
        "Paper Fig 6: thrust-lifetime trade-off, 2.5 km/s",
        "normalised lifetime L / L0",
        "normalised thrust F / F0",
    )
    .x_range(1.0, 2.0)
    .note("lines: eq 8; markers: exact boundary");
    // Every N the thrust range 0..4.5 F0 holds is shown (the y axis fits them, so no curve sits
    // flat on a clipped axis); one colour per N, the exact markers in their line's colour.
    for n in 1..=8u32 {
        let Ok(fl) = analytic::stage_impulse_required(stack, dv6, f64::from(n)) else { continue };
        let ana: Vec<(f64, f64)> = (0..=40)
            .map(|k| {
                let x = 1.0 + f64::from(k) / 40.0;
                (x, fl / (f0 * l0 * x))
            })
            .filter(|p| p.1 <= 4.5)
            .collect();
        let num: Vec<(f64, f64)> = (0..=10)
            .filter_map(|k| {
                let x = 1.0 + f64::from(k) / 10.0;
                min_thrust_for_stages(stack, dv6, n, l0 * x).map(|f| (x, f / f0))
            })
            .filter(|p| p.1 <= 4.5)
            .collect();
        if !ana.is_empty() {
            fig6 = fig6.line(format!("N = {n}"), &ana);
            if !num.is_empty() {
                fig6 = fig6.companion_points(&num);
            }
        }
    }
    fig6.save(&dir.join("paper_fig6_thrust_lifetime_tradeoff.png"))?;

    // Paper Fig 7: firing-time ratio staged / un-staged, eq 11 and time-propagated.
    let mut ana7 = Vec::new();
    let mut num7 = Vec::new();
    for k in 1..=60 {
        let dv = 50.0 * f64::from(k);
        if let (Ok(tau), Ok(f), Ok(tu)) = (
            analytic::firing_time_ratio_with_fuel(stack, dv),
            exact::firing_time_to_delta_v(stack, dv, FuelModel::Burned),
            analytic::unstaged_time_with_fuel(stack, dv),
        ) {
            ana7.push((dv, tau));
            num7.push((dv, f.total_time / tu));
        }
    }
    Chart::new(
        "Paper Fig 7: firing-time ratio staged / un-staged",
        "mission Delta-V (m/s)",
        "ratio tau (-)",
    )
    .line("analytic (eq 11)", &ana7)
    .dashed("numerical (time-propagated)", &num7)
    .save(&dir.join("paper_fig7_firing_time_ratio.png"))?;

    // Paper Fig 8: Delta-V density of 5 stages, eqs 14-15 vs Monte Carlo (burned fuel). The
    // paper's case: skipped with a note when 5 such stages do not fit on this spacecraft.
    match fig8(dir, stack, mc_samples, seed) {
        Ok(()) => {}
        Err(e) => notes.push(format!("paper Fig 8 (5 stages of this design) skipped: {e:#}")),
    }

    // Paper Fig 10: probability of success vs lifetime sigma for the design's stack.
    let p10: Vec<(f64, f64)> = (0..=40)
        .filter_map(|k| {
            let sigma_h = 2.5 * f64::from(k);
            let mut st = *stack;
            st.lifetime_sigma = sigma_h * HOUR / d.propulsion.duty_cycle;
            analytic::success_probability(&st, MassAverage::WithFuel, delta_v)
                .ok()
                .map(|p| (sigma_h, 100.0 * p))
        })
        .collect();
    Chart::new(
        format!(
            "Paper Fig 10: probability of success, {} stages, {} m/s",
            stack.stages,
            sig(delta_v, 4)
        ),
        "stage lifetime standard deviation (h)",
        "probability of success (%)",
    )
    .line("analytic (eqs 14-16)", &p10)
    .save(&dir.join("paper_fig10_success_probability.png"))?;

    // Thesis Fig 3-16: stack mass and volume vs stages.
    let mut mass = Vec::new();
    let mut vol = Vec::new();
    for n in 1..=stack.stages.max(10) {
        let Ok(sz) =
            sizing::size_stack_with_height(&stack.with_stages(n), hw, env, d.stack.stage_height_m)
        else {
            break;
        };
        mass.push((f64::from(n), sz.system_mass_kg));
        vol.push((f64::from(n), sz.system_volume_u()));
    }
    Chart::new(
        format!(
            "Thesis Fig 3-16: stack mass and volume ({} U spacecraft)",
            sig(d.spacecraft.volume_u, 3)
        ),
        "stages N",
        "mass (kg) / volume (U)",
    )
    .integer_x()
    .line("propulsion mass (kg)", &mass)
    .line("propulsion volume (U)", &vol)
    .hline(stack.initial_mass, "spacecraft mass (kg)")
    .hline(env.volume_m3 / sizing::CUBESAT_UNIT_M3, "spacecraft volume (U)")
    .save(&dir.join("thesis_fig3_16_mass_volume.png"))?;

    // Thesis Figs 3-22 and 3-23: optimal firing-time distribution at 2 km/s and savings vs Delta-V.
    let timing_at = |dv: f64| -> Option<timing::TimingSavings> {
        let nf = analytic::stages_required_no_fuel(stack, dv).ok()?.rounded as usize;
        let nmin = timing::minimum_stages_no_fuel(
            stack.initial_mass,
            stack.stage_dry_mass,
            stack.thrust,
            stack.lifetime,
            dv,
            200,
        )?;
        timing::savings(&TimingProblem {
            initial_mass_kg: stack.initial_mass,
            stage_dry_mass_kg: stack.stage_dry_mass,
            thrust_n: stack.thrust,
            lifetime_s: stack.lifetime,
            stages: nf.max(nmin),
            delta_v_m_s: dv,
        })
        .ok()
    };
    let mut fig22 = Chart::new(
        "Thesis Fig 3-22: optimal firing time of each stage",
        "stage",
        "firing time / lifetime (-)",
    )
    .y_range(0.0, 1.1)
    .integer_x();
    for dv in [2000.0, delta_v] {
        if let Some(ts) = timing_at(dv) {
            let pts: Vec<(f64, f64)> = ts
                .optimal
                .firing_times_s
                .iter()
                .enumerate()
                .map(|(i, t)| ((i + 1) as f64, t / stack.lifetime))
                .collect();
            fig22 = fig22.series(format!("{} m/s", sig(dv, 4)), &pts, Kind::Points);
        }
    }
    fig22.save(&dir.join("thesis_fig3_22_optimal_firing_times.png"))?;
    let sav: Vec<(f64, f64)> = (1..=400)
        .filter_map(|k| {
            let dv = 10.0 * f64::from(k);
            timing_at(dv).map(|ts| (dv, ts.available_saving_s / HOUR))
        })
        .collect();
    Chart::new(
        "Thesis Fig 3-23: firing-time saving of the optimal distribution",
        "mission Delta-V (m/s)",
        "firing-time saving (h)",
    )
    .line("standard minus optimal (N from thesis eq 3.36)", &sav)
    .save(&dir.join("thesis_fig3_23_timing_savings.png"))?;
    Ok(notes)
}

/// Paper Fig 8 on five stages of this design.
fn fig8(dir: &Path, stack: &StageStack, mc_samples: u64, seed: u64) -> Result<()> {
    let five = stack.with_stages(5);
    let d = analytic::delta_v_distribution(&five, MassAverage::WithFuel)?;
    let cfg = staging::montecarlo::MonteCarloConfig::new(mc_samples, seed);
    let mc =
        staging::montecarlo::delta_v_distribution(&five, FuelModel::Burned, d.mean, &cfg, None)?;
    let w = mc.histogram.bin_width();
    let bars: Vec<(f64, f64)> = mc
        .histogram
        .density()
        .iter()
        .enumerate()
        .map(|(i, &p)| (mc.histogram.lower + i as f64 * w, p))
        .collect();
    let (lo, hi) = (d.mean - 5.0 * d.std_dev, d.mean + 5.0 * d.std_dev);
    let pdf: Vec<(f64, f64)> = (0..=200)
        .map(|k| {
            let x = lo + (hi - lo) * f64::from(k) / 200.0;
            let z = (x - d.mean) / d.std_dev;
            (x, (-0.5 * z * z).exp() / (d.std_dev * (2.0 * std::f64::consts::PI).sqrt()))
        })
        .collect();
    Chart::new(
        format!(
            "Paper Fig 8: Delta-V density of 5 stages (the paper's case; this design has {}), sigma_L {} h",
            stack.stages,
            sig(stack.lifetime_sigma / HOUR, 3)
        ),
        "Delta-V (m/s)",
        "probability density (1/(m/s))",
    )
    .series(
        format!("Monte Carlo, exact rocket eq., fuel burned ({mc_samples} samples, seed {seed})"),
        &bars,
        Kind::Bars,
    )
    .line("normal approximation, eqs 14-15 (mass-averaged)", &pdf)
    .note("they differ: eqs 14-15 linearise the rocket equation")
    .note(format!(
        "about mass-averaged stages (mean {} vs MC {} m/s)",
        sig(d.mean, 5),
        sig(mc.summary.mean, 5)
    ))
    .save(&dir.join("paper_fig8_delta_v_density.png"))?;

    Ok(())
}

/// Smallest thrust (N) for which `n` exact stages of lifetime `lifetime` (s), each loaded with
/// `F L / c`, reach `delta_v` (bisection on the exact count; paper Fig 6's numerical boundary).
/// The upper bracket starts at 20 F0 and shrinks until the stack is lighter than the spacecraft
/// (a heavier stack is no design, and the exact Delta-V refuses it): without that, every N whose
/// 20 F0 stack is too heavy had no exact boundary at all.
fn min_thrust_for_stages(stack: &StageStack, delta_v: f64, n: u32, lifetime: f64) -> Option<f64> {
    let delta_v_at = |f: f64| {
        let st = StageStack::sized(
            stack.initial_mass,
            n,
            stack.stage_dry_mass,
            f,
            stack.specific_impulse,
            lifetime,
            stack.lifetime_sigma,
        );
        exact::delta_v(&st, FuelModel::Burned)
    };
    let reaches = |f: f64| delta_v_at(f).is_ok_and(|dv| dv >= delta_v);
    let (mut lo, mut hi) = (stack.thrust * 1e-3, stack.thrust * 20.0);
    while delta_v_at(hi).is_err() && hi > lo {
        hi *= 0.9;
    }
    if !reaches(hi) {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if reaches(mid) { hi = mid } else { lo = mid }
    }
    Some(hi)
}
