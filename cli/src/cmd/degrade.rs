//! `stagesim degrade`: what to do with a stage whose thrust dropped (paper section V.A, thesis
//! eqs 3.63-3.69): eject it now, hold it for `t_n^+` at reduced thrust, or report that the
//! target is unlikely; then a Monte Carlo check of both choices (paper Fig 9).

use crate::Context;
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::degrade::{Degrade, DegradeRequest};
use review::staging::analytic::{HoldRegime, MassAverage};
use review::staging::montecarlo::MonteCarloResult;
use review::units::HOUR;

/// Decide whether to eject a degraded stage now or hold it (paper eqs 17-22), and check both
/// choices by Monte Carlo (paper Fig 9).
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: DegradeRequest,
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
    let req = &args.request;
    let bar = crate::progress::bar(req.work(), "Monte Carlo", "samples", ctx.json);
    let progress = |n: u64| bar.inc(n);
    let r = req
        .run(ctx.design()?, Some(&progress))
        .with_context(|| ctx.scenario_name())
        .context("degraded-stage decision")?;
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
