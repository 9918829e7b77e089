//! `stagesim degrade`: what to do with a stage whose thrust dropped (paper section V.A, thesis
//! eqs 3.63-3.69): eject it now, hold it for `t_n^+` at reduced thrust, or report that the
//! target is unlikely; then a Monte Carlo check of both choices (paper Fig 9).

use crate::Context;
use crate::cmd::mission::stack_from_scenario;
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use staging::analytic::{self, Degradation, HoldRegime, MassAverage};
use staging::exact::FuelModel;
use staging::montecarlo::{self, MonteCarloConfig, MonteCarloResult};

const HOUR: f64 = 3600.0;

/// Mass average for the remaining stages in paper eq 19.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MassAverageArg {
    /// Thesis eq 3.66 (dry-mass drop only); reproduces the published 342 h.
    NoFuel,
    /// Paper eq 20 / thesis eq 3.67 (with the fuel term).
    WithFuel,
}

/// Fuel depletion in the Monte Carlo.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FuelModelArg {
    /// No fuel depletion (the paper's Fig 9 Monte Carlo).
    Neglected,
    /// Each stage burns F t / c over its actual firing time.
    Burned,
    /// Each stage carries the scenario's fuel per stage and stops when it is empty.
    Loaded,
}

/// Decide whether to eject a degraded stage now or hold it (paper eqs 17-22), and check both
/// choices by Monte Carlo (paper Fig 9).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The degraded stage, 1-based (1 = first stage fired).
    #[arg(long, default_value_t = 1, value_name = "N")]
    stage: u32,

    /// Hours the degraded stage fired at nominal thrust before the drop (t_n^-).
    #[arg(long, value_name = "T")]
    after_h: f64,

    /// Thrust after the drop as a fraction of nominal (zeta, 0 < zeta <= 1).
    #[arg(long, value_name = "Z")]
    thrust_factor: f64,

    /// Mission Delta-V, m/s (default: the scenario's mission Delta-V).
    #[arg(long, value_name = "M/S")]
    target: Option<f64>,

    /// Number of stages in the stack (default: the scenario's).
    #[arg(long, value_name = "N")]
    stages: Option<u32>,

    /// Firing hours of the stages before the degraded one, comma-separated (default: each its
    /// mean lifetime).
    #[arg(long, value_name = "H,H,..", value_delimiter = ',')]
    previous_h: Vec<f64>,

    /// Standard deviations of the remaining stages' lifetimes to cover (paper eq 19; default:
    /// the scenario's mission.success_sigmas).
    #[arg(long, value_name = "K")]
    sigmas: Option<f64>,

    /// t*: the longest the degraded stage can be expected to keep firing, hours (default: its
    /// remaining mean lifetime L - t_n^-).
    #[arg(long, value_name = "H")]
    max_hold_h: Option<f64>,

    /// Mass average of the remaining stages.
    #[arg(long, value_enum, default_value_t = MassAverageArg::NoFuel)]
    mass_average: MassAverageArg,

    /// Fuel model of the Monte Carlo check.
    #[arg(long, value_enum, default_value_t = FuelModelArg::Neglected)]
    fuel_model: FuelModelArg,

    /// Monte Carlo samples per choice.
    #[arg(long, default_value_t = 1_000_000, value_name = "N")]
    samples: u64,

    /// Monte Carlo seed.
    #[arg(long, default_value_t = 2020)]
    seed: u64,

    /// Histogram bins of the Monte Carlo (Fig 9).
    #[arg(long, default_value_t = 200)]
    bins: usize,
}

fn regime_text(r: HoldRegime) -> &'static str {
    match r {
        HoldRegime::EjectNow => "eject now",
        HoldRegime::Hold => "hold, then eject",
        HoldRegime::Unlikely => "unlikely to reach the target",
    }
}

fn regime_key(r: HoldRegime) -> &'static str {
    match r {
        HoldRegime::EjectNow => "eject_now",
        HoldRegime::Hold => "hold",
        HoldRegime::Unlikely => "unlikely",
    }
}

fn mc_json(r: &MonteCarloResult) -> serde_json::Value {
    json!({
        "samples": r.summary.samples,
        "mean_m_s": r.summary.mean,
        "std_dev_m_s": r.summary.std_dev,
        "min_m_s": r.summary.min,
        "max_m_s": r.summary.max,
        "success_probability": r.success_probability,
        "histogram": {
            "lower_m_s": r.histogram.lower,
            "upper_m_s": r.histogram.upper,
            "counts": r.histogram.counts,
            "below": r.histogram.below,
            "above": r.histogram.above,
        },
    })
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let s = &ctx.scenario;
    let mut stack = stack_from_scenario(s);
    if let Some(n) = args.stages {
        stack.stages = n;
    }
    stack.validate_with_stages().context("scenario stage design")?;
    let target = args.target.unwrap_or(s.mission.delta_v_m_s);
    if !(target.is_finite() && target > 0.0) {
        bail!("--target = {target} m/s is outside the accepted range: a finite value > 0");
    }
    if !(args.after_h.is_finite() && args.after_h >= 0.0) {
        bail!("--after-h = {} h is outside the accepted range: a finite value >= 0", args.after_h);
    }
    if args.stage == 0 || args.stage > stack.stages {
        bail!(
            "--stage = {} is outside the accepted range: 1..={} (the stack's stages)",
            args.stage,
            stack.stages
        );
    }
    let previous_h = if args.previous_h.is_empty() {
        vec![stack.lifetime / HOUR; (args.stage - 1) as usize]
    } else {
        args.previous_h.clone()
    };
    if previous_h.len() != (args.stage - 1) as usize {
        bail!(
            "--previous-h has {} entries: give one firing time (h) per stage before stage {} ({} entries)",
            previous_h.len(),
            args.stage,
            args.stage - 1
        );
    }
    let degradation = Degradation {
        stage: args.stage,
        previous_firing_times: previous_h.iter().map(|h| h * HOUR).collect(),
        time_before_drop: args.after_h * HOUR,
        thrust_factor: args.thrust_factor,
    };
    let sigmas = args.sigmas.unwrap_or(s.mission.success_sigmas);
    let max_hold = match args.max_hold_h {
        Some(h) => h * HOUR,
        None => (stack.lifetime - degradation.time_before_drop).max(0.0),
    };
    let mass_average = match args.mass_average {
        MassAverageArg::NoFuel => MassAverage::NoFuel,
        MassAverageArg::WithFuel => MassAverage::WithFuel,
    };
    let fuel_model = match args.fuel_model {
        FuelModelArg::Neglected => FuelModel::Neglected,
        FuelModelArg::Burned => FuelModel::Burned,
        FuelModelArg::Loaded => FuelModel::Loaded,
    };
    let decision =
        analytic::hold_and_eject(&stack, &degradation, target, sigmas, max_hold, mass_average)
            .context("hold-and-eject decision (paper eqs 17-22)")?;
    let hold_time = decision.hold_time.max(0.0);
    let level = analytic::normal_cdf(sigmas);

    // Monte Carlo of both choices, with a progress bar on the terminal.
    let config =
        MonteCarloConfig { samples: args.samples, seed: args.seed, bins: args.bins, range: None };
    let bar = if ctx.json {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(2 * args.samples).with_style(
            ProgressStyle::with_template("  Monte Carlo {bar:40} {pos}/{len} samples ({eta})")
                .context("progress bar template")?,
        )
    };
    let progress = |n: u64| bar.inc(n);
    let cmp = montecarlo::hold_and_eject_comparison(
        &stack,
        &degradation,
        hold_time,
        fuel_model,
        target,
        &config,
        Some(&progress),
    )
    .context("Monte Carlo of both choices (paper Fig 9)")?;
    bar.finish_and_clear();

    let assumptions = json!({
        "mass_average": match mass_average {
            MassAverage::NoFuel => "thesis eq 3.66 (no fuel term)",
            MassAverage::WithFuel => "paper eq 20 (fuel term)",
        },
        "monte_carlo_fuel_model": format!("{fuel_model:?}"),
        "monte_carlo_lifetimes": "stages n+1..N: N(L, sigma_L^2) truncated at zero; stages 1..n-1 and the hold are deterministic",
        "eq_17_18_22_masses": "m0 - (i-1) m_s (dry-drop masses, as printed in the paper)",
        "max_hold_time_default": "remaining mean lifetime L - t_n^- unless --max-hold-h",
        "common_random_numbers": "both choices use the same seed",
    });
    if ctx.json {
        return ctx.print_json(&json!({
            "stack": {
                "initial_mass_kg": stack.initial_mass,
                "stages": stack.stages,
                "stage_dry_mass_kg": stack.stage_dry_mass,
                "fuel_per_stage_kg": stack.fuel_per_stage,
                "thrust_n": stack.thrust,
                "specific_impulse_s": stack.specific_impulse,
                "lifetime_s": stack.lifetime,
                "lifetime_sigma_s": stack.lifetime_sigma,
            },
            "degradation": {
                "stage": degradation.stage,
                "previous_firing_times_s": degradation.previous_firing_times,
                "time_before_drop_s": degradation.time_before_drop,
                "thrust_factor": degradation.thrust_factor,
            },
            "target_delta_v_m_s": target,
            "sigmas": sigmas,
            "success_level": level,
            "max_hold_time_s": max_hold,
            "decision": {
                "regime": regime_key(decision.regime),
                "delta_v_previous_m_s": decision.delta_v_previous,
                "delta_v_before_drop_m_s": decision.delta_v_before_drop,
                "delta_v_remaining_worst_case_m_s": decision.delta_v_remaining,
                "remaining_mass_average_kg": decision.remaining_mass_average,
                "delta_v_required_m_s": decision.delta_v_required,
                "hold_time_s": decision.hold_time,
                "total_stage_firing_time_s": degradation.time_before_drop + hold_time,
            },
            "monte_carlo": {
                "seed": args.seed,
                "threads": cmp.hold.threads,
                "immediate_eject": mc_json(&cmp.immediate),
                "hold_and_eject": mc_json(&cmp.hold),
            },
            "assumptions": assumptions,
        }));
    }

    let mut t = Table::new(
        format!(
            "Degraded stage {} of {}: thrust x {} after {} h, target {} m/s ({}-sigma, {:.2} %)",
            degradation.stage,
            stack.stages,
            degradation.thrust_factor,
            args.after_h,
            target,
            sigmas,
            100.0 * level
        ),
        &["quantity", "value", "unit", "source"],
    );
    t.row(["Delta-V of stages 1..n-1", &sig(decision.delta_v_previous, 5), "m/s", "paper eq 17"])
        .row([
            "Delta-V of stage n before the drop",
            &sig(decision.delta_v_before_drop, 5),
            "m/s",
            "paper eq 18",
        ])
        .row([
            "worst-case Delta-V of stages n+1..N",
            &sig(decision.delta_v_remaining, 5),
            "m/s",
            "paper eq 19",
        ])
        .row([
            "mass average of stages n+1..N",
            &sig(decision.remaining_mass_average, 5),
            "kg",
            match mass_average {
                MassAverage::NoFuel => "thesis eq 3.66",
                MassAverage::WithFuel => "paper eq 20",
            },
        ])
        .row([
            "Delta-V still needed from stage n",
            &sig(decision.delta_v_required, 5),
            "m/s",
            "paper eq 21",
        ])
        .row(["hold time t_n^+", &sig(decision.hold_time / HOUR, 4), "h", "paper eq 22"])
        .row(["t* (longest expected hold)", &sig(max_hold / HOUR, 4), "h", "input"])
        .row(["decision", regime_text(decision.regime), "", "paper section V.A"]);
    t.print();

    let mut m = Table::new(
        format!(
            "Monte Carlo check: {} samples per choice, seed {}, {} threads, fuel model {:?}",
            args.samples, args.seed, cmp.hold.threads, fuel_model
        ),
        &["choice", "mean Delta-V (m/s)", "std (m/s)", "P(Delta-V >= target) (%)"],
    );
    for (name, r) in [("immediate eject", &cmp.immediate), ("hold and eject", &cmp.hold)] {
        m.row([
            name.to_string(),
            sig(r.summary.mean, 5),
            sig(r.summary.std_dev, 4),
            format!("{:.2}", 100.0 * r.success_probability),
        ]);
    }
    m.print();

    if let Some(dir) = ctx.out_dir()? {
        let curve = |r: &MonteCarloResult| -> Vec<(f64, f64)> {
            r.histogram.bin_centers().into_iter().zip(r.histogram.density()).collect()
        };
        let path = dir.join("degrade_fig9.png");
        Chart::new(
            format!(
                "Paper Fig 9: degraded stage {} (zeta {}), target {} m/s",
                degradation.stage, degradation.thrust_factor, target
            ),
            "total Delta-V (m/s)",
            "probability density (1/(m/s))",
        )
        .line(
            format!("immediate eject ({:.1} % success)", 100.0 * cmp.immediate.success_probability),
            &curve(&cmp.immediate),
        )
        .line(
            format!(
                "hold {:.0} h, then eject ({:.2} % success)",
                hold_time / HOUR,
                100.0 * cmp.hold.success_probability
            ),
            &curve(&cmp.hold),
        )
        .vline(target, "target Delta-V")
        .save(&path)?;
        println!("  wrote {}", path.display());
    }
    Ok(())
}
