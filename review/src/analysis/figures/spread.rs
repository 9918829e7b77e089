//! The lifetime-spread figures: the Delta-V density of five stages (paper Fig 8, thesis Fig
//! 3-19; paper eqs 13-15) and the success probability against the spread (paper Fig 10, eq 16).

use super::{Column, Entry, FigureOptions, FigureTable, Fuel};
use crate::analysis::mission::{self, MissionOptions};
use crate::analysis::success;
use crate::design::Design;
use crate::error::DesignError;
use staging::analytic;

/// Histogram bins of paper Fig 8: 70 over the Monte Carlo's +- 7 sigma, a fifth of sigma each.
const FIG8_BINS: usize = 70;

/// Paper Fig 8 / thesis Fig 3-19: the Delta-V density of five stages of the design's stage,
/// a Monte Carlo of normal lifetimes (exact Delta-V per sample, each stage burning what its own
/// life burns, or no fuel mass) against the normal density of paper eqs 14-15 (eq 5 or eq 2 mass
/// average). The statistics are `mission`'s `paper_fig8_five_stages` (same samples and seed).
pub(super) fn density(
    d: &Design,
    e: &Entry,
    fuel: Fuel,
    o: &FigureOptions,
) -> Result<FigureTable, DesignError> {
    let five = d.stage_stack_with(5);
    let mo = MissionOptions { mc_samples: o.mc_samples, seed: o.seed, ..Default::default() };
    let (dist, hist) = mission::distribution(
        &five,
        d.mission.delta_v_target_m_s,
        fuel.mass_average(),
        fuel.exact_model(),
        &mo,
        FIG8_BINS,
    )?;
    let (mean, sd) = (dist.eq14_mean_m_s, dist.eq15_sigma_m_s);
    let title = match fuel {
        Fuel::Accounted => "Paper Fig 8: Delta-V density of five stages",
        Fuel::Neglected => "Thesis Fig 3-19: Delta-V density of five stages, fuel neglected",
    };
    let mut t = FigureTable::new(
        e,
        format!("{title} (sigma_L {:.1} h)", d.stack.lifetime_sigma_s / staging::analytic::HOUR),
        vec![
            Column::new("Delta-V", "m/s"),
            Column::new(
                format!("Monte Carlo, {} samples, seed {}", o.mc_samples, o.seed),
                "1/(m/s)",
            ),
            Column::new("normal density, eqs 14-15", "1/(m/s)"),
        ],
    );
    for (x, p) in hist.bin_centers().into_iter().zip(hist.density()) {
        let z = (x - mean) / sd;
        let pdf = (-0.5 * z * z).exp() / (sd * (2.0 * std::f64::consts::PI).sqrt());
        t.rows.push(vec![Some(x), Some(p), Some(pdf)]);
    }
    t.notes.push(format!(
        "eq 14 mean {:.1} m/s, Monte Carlo {:.1} m/s ({:+.2} %)",
        mean,
        dist.monte_carlo_mean_m_s,
        100.0 * dist.eq14_mean_error_fraction
    ));
    t.notes.push(format!(
        "eq 15 sigma {:.2} m/s, Monte Carlo {:.2} m/s ({:+.1} %)",
        sd,
        dist.monte_carlo_sigma_m_s,
        100.0 * dist.eq15_sigma_error_fraction
    ));
    match fuel {
        Fuel::Accounted => t.notes.push(
            "paper: mean -0.8 %, sigma -9 %; eqs 14-15 hold the mass average of eq 5 fixed while the Monte Carlo's stages burn the fuel of their own random lifetimes".into(),
        ),
        Fuel::Neglected => t.notes.push(
            "thesis: without fuel the normal density is a good fit; what is left is eq 2's averaged mass against eq 1's per-stage masses".into(),
        ),
    }
    Ok(t)
}

/// Paper Fig 10: the probability of reaching the design's target against the stage-lifetime
/// standard deviation (operating hours): paper eqs 14-16, a Monte Carlo of normal lifetimes
/// (exact Delta-V, each stage burning what its own life burns: the model the paper's figure
/// matches) and the one success definition ([`success`]: exact mean, eq 15 sigma at each stage's
/// mass).
pub(super) fn success_vs_sigma(
    d: &Design,
    e: &Entry,
    o: &FigureOptions,
) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let target = d.mission.delta_v_target_m_s;
    let mut t = FigureTable::new(
        e,
        format!("Paper Fig 10: probability of success, {} stages, {:.0} m/s", stack.stages, target),
        vec![
            Column::new("stage lifetime standard deviation", "h"),
            Column::new("eqs 14-16", "%"),
            Column::new(format!("Monte Carlo, fuel burned, {} samples", o.mc_samples), "%"),
            Column::new("the review's definition (exact mean, eq 15 sigma)", "%"),
        ],
    );
    let mo = MissionOptions { mc_samples: o.mc_samples, seed: o.seed, ..Default::default() };
    for k in 0..=20 {
        let sigma_h = 5.0 * f64::from(k);
        let mut dk = d.clone();
        dk.stack.lifetime_sigma_s = sigma_h * staging::analytic::HOUR;
        let st = dk.stage_stack();
        let eq16 = analytic::success_probability(&st, analytic::MassAverage::WithFuel, target).ok();
        let mc = mission::distribution(
            &st,
            target,
            analytic::MassAverage::WithFuel,
            staging::exact::FuelModel::Burned,
            &mo,
            1,
        )
        .ok()
        .map(|x| x.0.monte_carlo_probability);
        let one = success::success(&dk).ok().map(|s| s.probability);
        t.rows.push(vec![
            Some(sigma_h),
            eq16.map(|p| 100.0 * p),
            mc.map(|p| 100.0 * p),
            one.map(|p| 100.0 * p),
        ]);
    }
    let pct = |k: usize| t.at(40.0, k).map_or("-".to_string(), |p| format!("{p:.2} %"));
    let verdict = |k: usize| match t.at(40.0, k) {
        Some(p) if p > 99.7 => "above",
        Some(_) => "below",
        None => "-",
    };
    t.notes.push(format!(
        "paper (8 stages, GEO escape): above 99.7 % below 40 h; here at 40 h: eqs 14-16 {} ({} 99.7 %), Monte Carlo with burned fuel {} ({}), the review's definition {} ({})",
        pct(1),
        verdict(1),
        pct(2),
        verdict(2),
        pct(3),
        verdict(3)
    ));
    t.notes.push(format!(
        "the design's sigma_L is {:.1} h",
        d.stack.lifetime_sigma_s / staging::analytic::HOUR
    ));
    Ok(t)
}
