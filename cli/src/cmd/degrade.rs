//! `stagesim degrade`: what to do with a stage whose thrust dropped (paper section V.A, thesis
//! eqs 3.63-3.69): eject it now, hold it for `t_n^+` at reduced thrust, or report that the
//! target is unlikely; then a Monte Carlo check of both choices (paper Fig 9).

use crate::Context;
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result, bail};
use review::analysis::degrade::{self, Degrade, DegradeOptions};
use staging::analytic::{HoldRegime, MassAverage};
use staging::constants::HOUR;
use staging::exact::FuelModel;
use staging::montecarlo::{MonteCarloConfig, MonteCarloResult};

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

    /// Hours on the mission clock the degraded stage had fired at nominal thrust before the drop
    /// (t_n^-); with a duty cycle d below 1, the thruster-on hours are d times this.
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

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let mut d = ctx.design()?.clone();
    if let Some(n) = args.stages {
        d.stack.count = n;
    }
    if let Some(t) = args.target {
        if !(t.is_finite() && t > 0.0) {
            bail!("--target = {t} m/s is outside the accepted range: a finite value > 0");
        }
        d.mission.delta_v_target_m_s = t;
    }
    if let Some(k) = args.sigmas {
        d.mission.success_sigmas = k;
    }
    let opts = DegradeOptions {
        stage: args.stage,
        time_before_drop_s: args.after_h * HOUR,
        thrust_factor: args.thrust_factor,
        previous_firing_times_s: (!args.previous_h.is_empty())
            .then(|| args.previous_h.iter().map(|h| h * HOUR).collect()),
        max_hold_s: args.max_hold_h.map(|h| h * HOUR),
        mass_average: match args.mass_average {
            MassAverageArg::NoFuel => MassAverage::NoFuel,
            MassAverageArg::WithFuel => MassAverage::WithFuel,
        },
        fuel_model: match args.fuel_model {
            FuelModelArg::Neglected => FuelModel::Neglected,
            FuelModelArg::Burned => FuelModel::Burned,
            FuelModelArg::Loaded => FuelModel::Loaded,
        },
        monte_carlo: MonteCarloConfig {
            samples: args.samples,
            seed: args.seed,
            bins: args.bins,
            range: None,
        },
    };
    let bar = crate::progress::bar(2 * args.samples, "Monte Carlo", "samples", ctx.json);
    let progress = |n: u64| bar.inc(n);
    let r = degrade::degrade(&d, &opts, Some(&progress)).context("degraded-stage decision")?;
    bar.finish_and_clear();
    if let Some(dir) = ctx.out_dir()? {
        write_plot(dir, &r)?;
    }
    if ctx.json {
        return ctx.print_json(&r);
    }
    print_tables(&r);
    Ok(())
}

/// The readable rendering of a [`Degrade`] result.
pub fn print_tables(r: &Degrade) {
    let (decision, g) = (&r.decision, &r.degradation);
    let mut t = Table::new(
        format!(
            "Degraded stage {} of {}: thrust x {} after {} h, target {} m/s ({}-sigma, {:.2} %)",
            g.stage,
            r.stack.stages,
            g.thrust_factor,
            sig(g.time_before_drop / HOUR, 4),
            sig(r.delta_v_target_m_s, 5),
            r.sigmas,
            100.0 * r.success_level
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
            match r.options.mass_average {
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
        .row([
            "hold time t_n^+ asked",
            &sig(decision.hold_time.max(0.0) / HOUR, 4),
            "h",
            "paper eq 22",
        ])
        .row([
            "t* (longest hold the stage can fly)",
            &sig(r.max_hold_s / HOUR, 4),
            "h",
            "remaining life or --max-hold-h",
        ])
        .row([
            "hold flown (Monte Carlo)",
            &sig(r.hold_flown_s / HOUR, 4),
            "h",
            if r.hold_limited { "eq 22 cut to t*" } else { "eq 22" },
        ])
        .row([
            "P(stage lasts the hold)",
            &sig(100.0 * r.probability_stage_lasts_hold, 4),
            "%",
            "thesis 3.2.6, normal lifetime",
        ])
        .row(["decision", regime_text(decision.regime), "", "paper section V.A"]);
    t.print();
    println!(
        "P(stage lasts the hold) = P(L >= t_n^- + hold) with L ~ N(mean, sigma): for the thesis' \
         100 h + 342 h case (section 3.2.6) that is 87.5 %; the thesis' 84 % is P(L >= 450 h)."
    );

    let mc = &r.monte_carlo;
    let mut m = Table::new(
        format!(
            "Monte Carlo check: {} samples per choice, seed {}, {} threads, fuel model {:?}",
            r.options.monte_carlo.samples,
            r.options.monte_carlo.seed,
            mc.hold.threads,
            r.options.fuel_model
        ),
        &["choice", "mean Delta-V (m/s)", "std (m/s)", "P(Delta-V >= target) (%)"],
    );
    for (name, x) in [("immediate eject", &mc.immediate), ("hold and eject", &mc.hold)] {
        m.row([
            name.to_string(),
            sig(x.summary.mean, 5),
            sig(x.summary.std_dev, 4),
            format!("{:.2}", 100.0 * x.success_probability),
        ]);
    }
    m.print();
}

/// Paper Fig 9 for this degradation.
pub fn write_plot(dir: &std::path::Path, r: &Degrade) -> Result<()> {
    let curve = |x: &MonteCarloResult| -> Vec<(f64, f64)> {
        x.histogram.bin_centers().into_iter().zip(x.histogram.density()).collect()
    };
    let mc = &r.monte_carlo;
    Chart::new(
        format!(
            "Paper Fig 9: degraded stage {} (zeta {}), target {} m/s",
            r.degradation.stage,
            r.degradation.thrust_factor,
            sig(r.delta_v_target_m_s, 5)
        ),
        "total Delta-V (m/s)",
        "probability density (1/(m/s))",
    )
    .line(
        format!("immediate eject ({:.1} % success)", 100.0 * mc.immediate.success_probability),
        &curve(&mc.immediate),
    )
    .line(
        format!(
            "hold {:.0} h, then eject ({:.2} % success)",
            r.hold_flown_s / HOUR,
            100.0 * mc.hold.success_probability
        ),
        &curve(&mc.hold),
    )
    .vline(r.delta_v_target_m_s, "target Delta-V")
    .save(&dir.join("degrade_fig9.png"))?;
    Ok(())
}
