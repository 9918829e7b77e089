//! `stagesim mission`: preliminary design of the stack for a Delta-V or for escape.
//!
//! Stages required (paper eq 7 raw and rounded, the exact count), Delta-V capability (eq 6 and
//! the exact rocket equation), stack mass and volume (thesis eqs 3.39-3.47), payload left, firing
//! time staged / un-staged (eqs 9-11 and time propagation), success probability (eqs 14-16), the
//! backloaded stage-timing saving (thesis 3.77-3.89) and what the recommended margins (margins
//! table 11) cost. `--out DIR` writes paper Figs 3-8 and 10 and thesis Figs 3-16, 3-22, 3-23.

use crate::Context;
use crate::plot::{Chart, Kind};
use crate::scenario::{Pointing as ScenarioPointing, Scenario, Target};
use crate::table::{Table, sig};
use anyhow::{Context as _, Result, bail};
use serde_json::json;
use staging::analytic::{self, AnalyticError, MassAverage, Pointing, StageStack};
use staging::exact::{self, FuelModel};
use staging::margins::{self, Coverage, MarginPolicy, Outage};
use staging::sizing::{self, Envelope, StageHardware};
use staging::timing::{self, TimingProblem};
use std::path::Path;

const HOUR: f64 = 3600.0;
const DAY: f64 = 24.0 * HOUR;

/// Design the stage stack for a mission Delta-V (or escape from the scenario's orbit).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Mission Delta-V, m/s (overrides the scenario's mission target).
    #[arg(long, value_name = "M/S", conflicts_with = "escape")]
    delta_v: Option<f64>,

    /// Escape from the scenario's initial circular orbit (paper eq 26 with the pointing law's S).
    #[arg(long)]
    escape: bool,

    /// Monte Carlo samples for paper Fig 8 under `--out`.
    #[arg(long, default_value_t = 200_000, value_name = "N")]
    mc_samples: u64,

    /// Seed of the Monte Carlo for paper Fig 8.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// The scenario's stack as the `staging` crate sees it (SI units). Thrust includes the throttle.
pub fn stack_from_scenario(s: &Scenario) -> StageStack {
    StageStack {
        initial_mass: s.spacecraft.initial_mass_kg,
        stages: s.stages.count,
        stage_dry_mass: s.stages.dry_mass_kg,
        fuel_per_stage: s.fuel_mass_kg(),
        thrust: s.thrust_n() * s.thruster.throttle,
        specific_impulse: s.thruster.specific_impulse_s,
        lifetime: s.lifetime_s(),
        lifetime_sigma: s.lifetime_sigma_s(),
    }
}

/// The scenario's envelope: square stage footprint, CubeSat volume.
pub fn envelope_from_scenario(s: &Scenario) -> Envelope {
    let side = s.stages.base_side_mm * 1e-3;
    Envelope {
        base_area_m2: side * side,
        volume_m3: s.spacecraft.volume_u * sizing::CUBESAT_UNIT_M3,
    }
}

fn pointing(s: &Scenario) -> Pointing {
    match s.orbit.pointing {
        ScenarioPointing::Angular => Pointing::Angular,
        ScenarioPointing::Velocity => Pointing::Velocity,
    }
}

/// Turns "unreachable" into a message that says what the most stages could give.
fn reachability(stack: &StageStack, delta_v: f64) -> Result<u32> {
    if !(delta_v.is_finite() && delta_v > 0.0) {
        bail!("--delta-v = {delta_v} m/s is outside the accepted range: a finite value > 0");
    }
    match exact::stages_required(stack, delta_v, FuelModel::Burned) {
        Ok(n) => Ok(n),
        Err(AnalyticError::Unreachable { max_m_s, stages, .. }) => bail!(
            "target Delta-V {delta_v:.1} m/s is impossible for this stage design: even the most \
             stages that fit on the {m0} kg spacecraft ({stages}) give only {max_m_s:.1} m/s \
             (exact rocket equation); raise thrust x lifetime or lower the target",
            m0 = stack.initial_mass
        ),
        Err(e) => Err(e).context("stage design"),
    }
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let s = &ctx.scenario;
    let stack = stack_from_scenario(s);
    stack.validate().context("scenario stage design")?;
    if stack.thrust <= 0.0 {
        bail!(
            "thruster thrust x throttle = {} N: a stack with zero thrust gives no Delta-V",
            stack.thrust
        );
    }
    let hw = StageHardware::ieps();
    let env = envelope_from_scenario(s);
    let mu = s.orbit.mu_m3_s2;
    let r0 = s.initial_radius_m();
    let point = pointing(s);

    let escape = args.escape || (args.delta_v.is_none() && s.mission.target == Target::Escape);
    let (delta_v, target_text) = if escape {
        let dv = analytic::stack_escape_delta_v(&stack, mu, r0, point.scale_factor())
            .context("escape Delta-V (paper eq 26)")?;
        (
            dv,
            format!(
                "escape from r0 = {} km ({:?} pointing, S = {})",
                r0 / 1e3,
                point,
                point.scale_factor()
            ),
        )
    } else {
        let dv = args.delta_v.unwrap_or(s.mission.delta_v_m_s);
        (dv, format!("Delta-V {dv} m/s"))
    };

    let n_exact = reachability(&stack, delta_v)?;
    let n_fuel = analytic::stages_required_with_fuel(&stack, delta_v)?;
    let n_nofuel = analytic::stages_required_no_fuel(&stack, delta_v)?;
    let n_exact_nofuel = exact::stages_required(&stack, delta_v, FuelModel::Neglected).ok();
    let n = n_fuel.rounded;
    let design = stack.with_stages(n);
    let cap_eq6 = analytic::delta_v_with_fuel(&design)?;
    let cap_exact = exact::delta_v(&design, FuelModel::Loaded)?;
    let cap_scenario = exact::delta_v(&stack, FuelModel::Loaded)?;
    let sizing = sizing::size_stack(&design, &hw, &env)?;
    if !sizing.fits() {
        eprintln!(
            "stagesim: warning: {n} stages do not fit: payload mass {:.3} kg, payload volume {:.3} U",
            sizing.payload_mass_kg,
            sizing.payload_volume_u()
        );
    }
    let t_staged_eq10 = analytic::staged_time_with_fuel(&stack, delta_v)?;
    let t_unstaged = analytic::unstaged_time_with_fuel(&stack, delta_v)?;
    let tau_eq11 = analytic::firing_time_ratio_with_fuel(&stack, delta_v)?;
    let firing = exact::firing_time_to_delta_v(&stack, delta_v, FuelModel::Burned)?;
    let tau_exact = firing.total_time / t_unstaged;
    let dist = analytic::delta_v_distribution(&design, MassAverage::WithFuel)?;
    let p_success = analytic::success_probability(&design, MassAverage::WithFuel, delta_v)?;
    let sigmas = s.mission.success_sigmas;
    let cutoff = analytic::cutoff_delta_v(&design, MassAverage::WithFuel, sigmas)?;
    let p_sigmas = analytic::normal_cdf(sigmas);

    // Backloaded stage timing (no fuel, thesis 3.77-3.89) on the smallest feasible stack.
    let n_timing = n_exact_nofuel.unwrap_or(n).max(1);
    let tp = TimingProblem {
        initial_mass_kg: stack.initial_mass,
        stage_dry_mass_kg: stack.stage_dry_mass,
        thrust_n: stack.thrust,
        lifetime_s: stack.lifetime,
        stages: n_timing as usize,
        delta_v_m_s: delta_v,
    };
    let timing_savings = timing::savings(&tp).ok();

    // Margins (table 11 at its low end, table 5 for the 14 d / 85 % case).
    let policy = MarginPolicy::recommended();
    let impact = margins::margin_impact(&stack, &policy, &hw, &env, delta_v).ok();
    let mt = margins::missed_thrust_margins(Outage::Days14, Coverage::Partial85);

    let assumptions = [
        "stages: paper eq 7 (fuel accounted) rounded up; exact count = rocket equation per stage, each stage burning F L / c, dry mass dropped",
        "Delta-V capability: eq 6 and the exact rocket equation with each stage's loaded fuel",
        "sizing: thesis eqs 3.39-3.47 with the published iEPS heights (board 1.6 mm, caps 2 x 2.5 mm, head 2.5 mm, 8 tanks x 9 cm^2, 1.5 g/cc, PPU 160 g / 3 cm); stage footprint from the scenario",
        "escape Delta-V: paper eq 26 with the stack's initial acceleration F / m0 and the pointing law's converged S (paper Table 2)",
        "firing time: staged N_raw L (eq 10), un-staged eq 9, time-propagated staged (exact, burned fuel)",
        "success probability: normal Delta-V of eqs 14-15 with the eq 5 mass average over the designed stack",
        "stage timing: fuel neglected (thesis eq 3.78), smallest feasible no-fuel stack",
        "margins: table 11 low end: duty cycle 90 % (lifetime counts firing hours, so it stretches time only), EP power 10 % held as thrust margin, propellant 9.5 % (4 % missed thrust, 4 % Isp, 1.5 % residuals) carried and dropped unburnt",
        "thrust = scenario thrust x throttle",
    ];

    if let Some(dir) = ctx.out_dir()? {
        write_plots(dir, &stack, &hw, &env, mu, r0, point, delta_v, args)?;
    }

    if ctx.json {
        return ctx.print_json(&json!({
            "target": target_text,
            "delta_v_m_s": delta_v,
            "stages": {
                "eq7_raw": n_fuel.raw, "eq7_rounded": n_fuel.rounded,
                "thesis_eq3_36_no_fuel_raw": n_nofuel.raw, "thesis_eq3_36_no_fuel_rounded": n_nofuel.rounded,
                "exact_burned_fuel": n_exact, "exact_no_fuel": n_exact_nofuel,
                "scenario_count": stack.stages,
            },
            "delta_v_capability_m_s": {
                "eq6_design": cap_eq6, "exact_design": cap_exact, "exact_scenario_count": cap_scenario,
            },
            "sizing": {
                "stages": sizing.stages,
                "fuel_per_stage_kg": sizing.fuel_per_stage_kg,
                "stage_wet_mass_kg": sizing.stage_wet_mass_kg,
                "system_mass_kg": sizing.system_mass_kg,
                "stage_height_m": sizing.stage_height_m,
                "system_height_m": sizing.system_height_m,
                "system_volume_m3": sizing.system_volume_m3,
                "system_volume_u": sizing.system_volume_u(),
                "payload_mass_kg": sizing.payload_mass_kg,
                "payload_volume_m3": sizing.payload_volume_m3,
                "payload_volume_u": sizing.payload_volume_u(),
                "fits": sizing.fits(),
            },
            "firing_time_s": {
                "staged_eq10": t_staged_eq10, "staged_exact": firing.total_time,
                "unstaged_eq9": t_unstaged, "tau_eq11": tau_eq11, "tau_exact": tau_exact,
                "stage_times_exact": firing.stage_times,
            },
            "success": {
                "lifetime_sigma_s": stack.lifetime_sigma,
                "delta_v_mean_m_s": dist.mean, "delta_v_std_m_s": dist.std_dev,
                "probability": p_success,
                "sigmas": sigmas, "cutoff_delta_v_m_s": cutoff, "cutoff_probability": p_sigmas,
            },
            "stage_timing": timing_savings.as_ref().map(|t| json!({
                "stages": n_timing,
                "lambda_n": t.lambda_n,
                "standard_total_s": t.standard.total_s,
                "optimal_total_s": t.optimal.total_s,
                "optimal_firing_times_s": t.optimal.firing_times_s,
                "max_saving_s": t.max_saving_s,
                "available_saving_s": t.available_saving_s,
            })),
            "margins": impact.as_ref().map(|i| json!({
                "policy": {
                    "duty_cycle": policy.duty_cycle, "power_margin": policy.power_margin,
                    "lifetime_basis": format!("{:?}", policy.lifetime_basis),
                    "propellant_reserve_fraction": policy.propellant.reserve_kg(1.0).unwrap_or(f64::NAN),
                },
                "missed_thrust_14d_85pct": {
                    "power_or_duty": mt.power_or_duty_cycle.value(), "propellant": mt.propellant, "flight_time": mt.flight_time,
                },
                "stages_nominal_raw": i.stages_nominal.raw, "stages_nominal": i.stages_nominal.rounded,
                "stages_with_margins_raw": i.stages_with_margins.raw, "stages_with_margins": i.stages_with_margins.rounded,
                "extra_stages": i.extra_stages,
                "exact_stages": [i.stages_exact.0, i.stages_exact.1],
                "delta_v_capability_nominal_count_m_s": [i.delta_v_capability_m_s.0, i.delta_v_capability_m_s.1],
                "fuel_per_stage_kg": [i.fuel_per_stage_kg.0, i.fuel_per_stage_kg.1],
                "payload_mass_kg": [i.payload_mass_kg.0, i.payload_mass_kg.1],
                "payload_volume_m3": [i.payload_volume_m3.0, i.payload_volume_m3.1],
                "elapsed_time_s": [i.elapsed_time_s.0, i.elapsed_time_s.1],
            })),
            "assumptions": assumptions,
        }));
    }

    let mut t =
        Table::new(format!("stagesim mission: {target_text}"), &["quantity", "value", "unit"]);
    t.row(["mission Delta-V", &sig(delta_v, 5), "m/s"])
        .row(["stages, paper eq 7 raw", &sig(n_fuel.raw, 4), ""])
        .row(["stages, eq 7 rounded up", &n_fuel.rounded.to_string(), ""])
        .row(["stages, exact (numerical)", &n_exact.to_string(), ""])
        .row(["stages, thesis eq 3.36 (no fuel) raw", &sig(n_nofuel.raw, 4), ""])
        .row(["Delta-V capability, eq 6", &sig(cap_eq6, 5), "m/s"])
        .row(["Delta-V capability, exact", &sig(cap_exact, 5), "m/s"])
        .row([
            format!("Delta-V exact, scenario's {} stages", stack.stages),
            sig(cap_scenario, 5),
            "m/s".into(),
        ])
        .row(["fuel per stage", &sig(sizing.fuel_per_stage_kg, 4), "kg"])
        .row(["stage height (thesis eq 3.41)", &sig(sizing.stage_height_m * 1e3, 4), "mm"])
        .row(["stack mass (thesis eq 3.40)", &sig(sizing.system_mass_kg, 4), "kg"])
        .row(["stack volume (thesis eq 3.47)", &sig(sizing.system_volume_u(), 4), "U"])
        .row(["payload mass left", &sig(sizing.payload_mass_kg, 4), "kg"])
        .row(["payload volume left", &sig(sizing.payload_volume_u(), 4), "U"])
        .row(["firing time staged, N_raw L (eq 10)", &sig(t_staged_eq10 / DAY, 4), "days"])
        .row(["firing time staged, time-propagated", &sig(firing.total_time / DAY, 4), "days"])
        .row(["firing time un-staged (eq 9)", &sig(t_unstaged / DAY, 4), "days"])
        .row([
            "ratio tau, eq 11 / exact",
            &format!("{} / {}", sig(tau_eq11, 4), sig(tau_exact, 4)),
            "",
        ])
        .row([
            format!("success probability, sigma_L = {} h", sig(stack.lifetime_sigma / HOUR, 3)),
            sig(100.0 * p_success, 5),
            "%".into(),
        ])
        .row([
            format!("cutoff Delta-V at {sigmas} sigma ({} %)", sig(100.0 * p_sigmas, 4)),
            sig(cutoff, 5),
            "m/s".into(),
        ]);
    if let Some(ts) = &timing_savings {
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

    if let Some(i) = &impact {
        let mut m = Table::new(
            "margins (margins table 11 low end; table 5: 14 d outage, 85 % coverage)",
            &["quantity", "nominal", "with margins", "unit"],
        );
        m.row([
            "stages, eq 7 raw",
            &sig(i.stages_nominal.raw, 4),
            &sig(i.stages_with_margins.raw, 4),
            "",
        ])
        .row([
            "stages to build",
            &i.stages_nominal.rounded.to_string(),
            &i.stages_with_margins.rounded.to_string(),
            "",
        ])
        .row([
            format!("Delta-V of {} stages, exact", i.stages_nominal.rounded),
            sig(i.delta_v_capability_m_s.0, 5),
            sig(i.delta_v_capability_m_s.1, 5),
            "m/s".into(),
        ])
        .row([
            "fuel per stage",
            &sig(i.fuel_per_stage_kg.0, 4),
            &sig(i.fuel_per_stage_kg.1, 4),
            "kg",
        ])
        .row([
            "payload mass left",
            &sig(i.payload_mass_kg.0, 4),
            &sig(i.payload_mass_kg.1, 4),
            "kg",
        ])
        .row([
            "payload volume left",
            &sig(i.payload_volume_m3.0 * 1e3, 4),
            &sig(i.payload_volume_m3.1 * 1e3, 4),
            "U",
        ])
        .row([
            "elapsed firing time",
            &sig(i.elapsed_time_s.0 / DAY, 4),
            &sig(i.elapsed_time_s.1 / DAY, 4),
            "days",
        ]);
        m.print();
        println!(
            "margins cost {} extra stage(s); table 5 (14 d, 85 %): power/duty {} %, propellant {} %, flight time {} %",
            i.extra_stages,
            sig(100.0 * mt.power_or_duty_cycle.value(), 2),
            sig(100.0 * mt.propellant, 2),
            sig(100.0 * mt.flight_time, 2)
        );
    } else {
        println!("margins: the margined stack cannot reach the target Delta-V");
    }
    Ok(())
}

/// Paper Figs 3-8 and 10, thesis Figs 3-16, 3-22 and 3-23 as PNG files.
#[allow(clippy::too_many_arguments)]
fn write_plots(
    dir: &Path,
    stack: &StageStack,
    hw: &StageHardware,
    env: &Envelope,
    mu: f64,
    r0: f64,
    point: Pointing,
    delta_v: f64,
    args: &Args,
) -> Result<()> {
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
    .y_range(1.0, 4.0);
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
            fig6 = fig6.line(format!("N = {n}, eq 8"), &ana);
        }
        if !num.is_empty() {
            fig6 = fig6.series(format!("N = {n}, exact"), &num, Kind::Points);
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

    // Paper Fig 8: Delta-V density of 5 stages, eqs 14-15 vs Monte Carlo (burned fuel).
    let five = stack.with_stages(5);
    let d = analytic::delta_v_distribution(&five, MassAverage::WithFuel)?;
    let cfg = staging::montecarlo::MonteCarloConfig::new(args.mc_samples, args.seed);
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
            "Paper Fig 8: Delta-V density, 5 stages, sigma_L {} h",
            sig(stack.lifetime_sigma / HOUR, 3)
        ),
        "Delta-V (m/s)",
        "probability density (1/(m/s))",
    )
    .series(
        format!("Monte Carlo, {} samples, seed {}", args.mc_samples, args.seed),
        &bars,
        Kind::Bars,
    )
    .line("analytic (eqs 14-15)", &pdf)
    .save(&dir.join("paper_fig8_delta_v_density.png"))?;

    // Paper Fig 10: probability of escape vs lifetime sigma for the escape stack.
    let esc = analytic::stack_escape_delta_v(stack, mu, r0, point.scale_factor())?;
    let n_esc = analytic::stages_required_with_fuel(stack, esc)?.rounded;
    let p10: Vec<(f64, f64)> = (0..=40)
        .filter_map(|k| {
            let sigma_h = 2.5 * f64::from(k);
            let mut st = stack.with_stages(n_esc);
            st.lifetime_sigma = sigma_h * HOUR;
            analytic::success_probability(&st, MassAverage::WithFuel, esc)
                .ok()
                .map(|p| (sigma_h, 100.0 * p))
        })
        .collect();
    Chart::new(
        format!("Paper Fig 10: probability of escape, {n_esc} stages, {} m/s", sig(esc, 4)),
        "stage lifetime standard deviation (h)",
        "probability of success (%)",
    )
    .line("analytic (eqs 14-16)", &p10)
    .save(&dir.join("paper_fig10_success_probability.png"))?;

    // Thesis Fig 3-16: stack mass and volume vs stages.
    let mut mass = Vec::new();
    let mut vol = Vec::new();
    for n in 1..=10 {
        let Ok(sz) = sizing::size_stack(&stack.with_stages(n), hw, env) else { break };
        mass.push((f64::from(n), sz.system_mass_kg));
        vol.push((f64::from(n), sz.system_volume_u()));
    }
    Chart::new("Thesis Fig 3-16: stack mass and volume (3U)", "stages N", "mass (kg) / volume (U)")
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
    .y_range(0.0, 1.1);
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
    Ok(())
}

/// Smallest thrust (N) for which `n` exact stages of lifetime `lifetime` (s), each loaded with
/// `F L / c`, reach `delta_v` (bisection on the exact count; paper Fig 6's numerical boundary).
fn min_thrust_for_stages(stack: &StageStack, delta_v: f64, n: u32, lifetime: f64) -> Option<f64> {
    let reaches = |f: f64| {
        let st = StageStack::sized(
            stack.initial_mass,
            n,
            stack.stage_dry_mass,
            f,
            stack.specific_impulse,
            lifetime,
            stack.lifetime_sigma,
        );
        exact::delta_v(&st, FuelModel::Burned).is_ok_and(|dv| dv >= delta_v)
    };
    let (mut lo, mut hi) = (stack.thrust * 1e-3, stack.thrust * 20.0);
    if !reaches(hi) {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if reaches(mid) { hi = mid } else { lo = mid }
    }
    Some(hi)
}
