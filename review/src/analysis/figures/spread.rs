//! The lifetime-spread figures: the Delta-V density of the paper's five stages beside the
//! design's own count (paper Fig 8, thesis Fig 3-19; paper eqs 13-15) and the success probability
//! against the spread (paper Fig 10, eq 16).

use super::{Column, Entry, FigureOptions, FigureTable, Fuel};
use crate::analysis::mission::{self, MissionOptions};
use crate::analysis::success;
use crate::design::Design;
use crate::error::DesignError;
use staging::analytic;
use staging::exact::FuelModel;

/// Histogram bins of paper Fig 8: 70 over the Monte Carlo's +- 7 sigma, a fifth of sigma each.
const FIG8_BINS: usize = 70;

/// The stage count of the published paper Fig 8 and thesis Fig 3-19.
const PAPER_STAGES: u32 = 5;

/// Paper Fig 8 / thesis Fig 3-19: the Delta-V density of the paper's five stages of the design's
/// stage and, beside it, of the design's own stage count, each a Monte Carlo of normal lifetimes
/// (exact Delta-V per sample) against the normal density of paper eqs 14-15 (eq 5 or eq 2 mass
/// average).
///
/// The five stages are the published figure's model: each stage burns what its own life burns
/// (or carries no fuel mass); their statistics are `mission`'s `paper_fig8_five_stages` (same
/// samples and seed). The design's count is its own physics, `mission`'s `distribution` (a stage
/// that outlives its loaded tank stops; `fuel_neglected.distribution` without fuel), so the
/// curve beside the paper's is the one the review reports. The design's pair is left out only
/// where it would repeat the paper's (five stages, fuel neglected).
///
/// Columns 1-2 are the paper's five stages, 3-4 the design's count; each curve has cells on its
/// own histogram bins only, so the rows are the union of both bin sets in increasing Delta-V.
pub(super) fn density(
    d: &Design,
    e: &Entry,
    fuel: Fuel,
    o: &FigureOptions,
) -> Result<FigureTable, DesignError> {
    let mo = MissionOptions { mc_samples: o.mc_samples, seed: o.seed, ..Default::default() };
    let of = |stages: u32, model: FuelModel| {
        mission::distribution(
            &d.stage_stack_with(stages),
            d.mission.delta_v_target_m_s,
            fuel.mass_average(),
            model,
            &mo,
            FIG8_BINS,
        )
    };
    let paper = of(PAPER_STAGES, fuel.exact_model())?;
    let n = d.stack.count;
    // The design's physics: mission's loaded tank, or no fuel mass as the figure's.
    let (own_model, own_text) = match fuel {
        Fuel::Accounted => (FuelModel::Loaded, ", loaded tank"),
        Fuel::Neglected => (FuelModel::Neglected, ""),
    };
    let paper_text = match fuel {
        Fuel::Accounted => ", fuel burned",
        Fuel::Neglected => "",
    };
    // A count that gives no distribution is a note, not the loss of the published figure.
    let repeats = n == PAPER_STAGES && own_model == fuel.exact_model();
    let (own, own_note) = match (!repeats).then(|| of(n, own_model)) {
        None => (None, format!("the design has the paper's {PAPER_STAGES} stages")),
        Some(Ok(x)) => (
            Some(x),
            format!(
                "the published figure is the paper's {PAPER_STAGES} stages; beside it the design's {n} as mission reports them (its distribution{})",
                match fuel {
                    Fuel::Accounted => ": a stage that outlives its loaded tank stops",
                    Fuel::Neglected => " without fuel",
                }
            ),
        ),
        Some(Err(err)) => (None, format!("the design's {n} stages give no density: {err}")),
    };
    let title = match fuel {
        Fuel::Accounted => "Paper Fig 8: Delta-V density",
        Fuel::Neglected => "Thesis Fig 3-19: Delta-V density without fuel",
    };
    let counts = match &own {
        Some(_) => format!("{PAPER_STAGES} stages (paper) and {n} (design)"),
        None if repeats => format!("{PAPER_STAGES} stages (paper and design)"),
        None => format!("{PAPER_STAGES} stages (paper)"),
    };
    let sigma_h = d.stack.lifetime_sigma_s / staging::analytic::HOUR;
    let paper_who = format!("{PAPER_STAGES} stages, paper");
    let own_who = format!("{n} stages, design");
    let mc_name = |who: &str, model: &str| {
        format!("{who}: Monte Carlo{model}, {} samples, seed {}", o.mc_samples, o.seed)
    };
    let pdf_name = |who: &str| format!("{who}: normal density, eqs 14-15");
    let mut columns = vec![
        Column::new("Delta-V", "m/s"),
        Column::new(mc_name(&paper_who, paper_text), "1/(m/s)"),
        Column::new(pdf_name(&paper_who), "1/(m/s)"),
    ];
    if own.is_some() {
        columns.push(Column::new(mc_name(&own_who, own_text), "1/(m/s)"));
        columns.push(Column::new(pdf_name(&own_who), "1/(m/s)"));
    }
    let mut t = FigureTable::new(e, format!("{title}, {counts}, sigma_L {sigma_h:.1} h"), columns);
    let width = t.columns.len();
    let pairs: Vec<(&String, &(mission::Distribution, staging::montecarlo::Histogram))> =
        std::iter::once((&paper_who, &paper)).chain(own.as_ref().map(|x| (&own_who, x))).collect();
    for (k, (_, (dist, hist))) in pairs.iter().enumerate() {
        let (mean, sd) = (dist.eq14_mean_m_s, dist.eq15_sigma_m_s);
        for (x, p) in hist.bin_centers().into_iter().zip(hist.density()) {
            let z = (x - mean) / sd;
            let pdf = (-0.5 * z * z).exp() / (sd * (2.0 * std::f64::consts::PI).sqrt());
            let mut row = vec![None; width];
            row[0] = Some(x);
            row[1 + 2 * k] = Some(p);
            row[2 + 2 * k] = Some(pdf);
            t.rows.push(row);
        }
    }
    t.rows.sort_by(|a, b| a[0].unwrap_or(f64::NAN).total_cmp(&b[0].unwrap_or(f64::NAN)));
    // The statistics, two notes per stage count (the paper's first): what the PNG shows.
    for (who, (dist, _)) in &pairs {
        t.notes.push(format!(
            "{who}: eq 14 mean {:.1} m/s, Monte Carlo {:.1} m/s ({:+.2} %)",
            dist.eq14_mean_m_s,
            dist.monte_carlo_mean_m_s,
            100.0 * dist.eq14_mean_error_fraction
        ));
        t.notes.push(format!(
            "{who}: eq 15 sigma {:.2} m/s, Monte Carlo {:.2} m/s ({:+.1} %)",
            dist.eq15_sigma_m_s,
            dist.monte_carlo_sigma_m_s,
            100.0 * dist.eq15_sigma_error_fraction
        ));
    }
    t.notes.push(own_note);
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
/// matches) and the one success definition ([`success`]: the exact law of the loaded stages,
/// whose tanks cut every lifetime longer than one tank).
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
            Column::new("the review's: exact, loaded tanks", "%"),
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
        "paper (8 stages, GEO escape): above 99.7 % below 40 h; here at 40 h: eqs 14-16 {} ({} 99.7 %), Monte Carlo with burned fuel {} ({}), the review's exact probability of the loaded tanks {} ({})",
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
