//! The trade figures: thrust against lifetime per stage count (paper Fig 6, thesis Fig 3-13;
//! paper eq 8) and the firing-time ratio (paper Fig 7, thesis Fig 3-17; paper eqs 9-11, thesis
//! eqs 3.48-3.51).

use super::{Column, Entry, FigureTable, Fuel};
use crate::design::Design;
use crate::error::DesignError;
use staging::analytic::{self, StageStack};
use staging::exact::{self, FuelModel};

/// A percentage with the bisection's last bits (below 1e-6 %) shown as 0.
fn tidy(pct: f64) -> f64 {
    if pct.abs() < 1e-6 { 0.0 } else { pct }
}

/// The Delta-V of paper Fig 6, m/s.
const FIG6_DELTA_V_M_S: f64 = 2500.0;

/// Thrusts past this multiple of the design's are off the paper's Fig 6 (it spans 1-4x); stage
/// counts that need more everywhere are left out.
const FIG6_MAX_THRUST_RATIO: f64 = 4.5;

/// Smallest thrust (N) with which `n` exact stages of lifetime `lifetime` (s), each carrying the
/// fuel its life burns, reach `delta_v` (m/s): bisection on the exact Delta-V, the numerical
/// boundary of paper Fig 6. The upper bracket starts at 20 times the design's thrust and shrinks
/// until the stack is lighter than the spacecraft (a heavier stack is no design, and the exact
/// Delta-V refuses it).
fn min_thrust(
    stack: &StageStack,
    delta_v: f64,
    n: u32,
    lifetime: f64,
    model: FuelModel,
) -> Option<f64> {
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
        exact::delta_v(&st, model)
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

/// Paper Fig 6 / thesis Fig 3-13: the thrust (as a multiple of the design's, F / F0) each stage
/// count needs to reach 2.5 km/s against the lifetime (L / L0): paper eq 8 (or its no-fuel limit)
/// and the exact boundary. Below a line that count is not enough.
pub(super) fn thrust_lifetime(
    d: &Design,
    e: &Entry,
    fuel: Fuel,
) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let (f0, l0, dv) = (stack.thrust, stack.lifetime, FIG6_DELTA_V_M_S);
    let closed = match fuel {
        Fuel::Accounted => "eq 8",
        Fuel::Neglected => "thesis eq 3.37 with c -> infinity",
    };
    let xs: Vec<f64> = (0..=10).map(|k| 1.0 + 0.1 * f64::from(k)).collect();
    let mut columns = vec![Column::new("lifetime L / L0", "-")];
    let mut curves: Vec<Vec<Option<f64>>> = Vec::new();
    for n in 1..=10u32 {
        let Ok(fl) =
            analytic::stage_impulse_required_for(&stack, dv, f64::from(n), fuel.mass_average())
        else {
            continue;
        };
        let ana: Vec<Option<f64>> = xs.iter().map(|x| Some(fl / (f0 * l0 * x))).collect();
        // The curve is lowest at the longest lifetime: past the figure's range there, it is
        // past it everywhere.
        if ana.last().copied().flatten().is_none_or(|f| f > FIG6_MAX_THRUST_RATIO) {
            continue;
        }
        let num: Vec<Option<f64>> = xs
            .iter()
            .map(|x| min_thrust(&stack, dv, n, l0 * x, fuel.exact_model()).map(|f| f / f0))
            .collect();
        columns.push(Column::new(format!("N = {n}, {closed}"), "-"));
        columns.push(Column::new(format!("N = {n}, exact"), "-"));
        curves.push(ana);
        curves.push(num);
    }
    let title = match fuel {
        Fuel::Accounted => "Paper Fig 6: thrust-lifetime trade-off at 2.5 km/s (F / F0)",
        Fuel::Neglected => {
            "Thesis Fig 3-13: thrust-lifetime trade-off at 2.5 km/s, fuel neglected (F / F0)"
        }
    };
    let mut t = FigureTable::new(e, title.into(), columns);
    for (i, x) in xs.iter().enumerate() {
        let mut row = vec![Some(*x)];
        row.extend(curves.iter().map(|c| c[i]));
        t.rows.push(row);
    }
    t.notes.push(format!(
        "F0 = {:.4} mN (average thrust), L0 = {:.1} h (mission clock); {}",
        1e3 * f0,
        l0 / staging::constants::HOUR,
        match fuel {
            Fuel::Accounted => "each stage carries the fuel its life burns",
            Fuel::Neglected => "no fuel mass",
        }
    ));
    // How far the closed form sits above the exact boundary (it under-estimates the Delta-V, so
    // it asks for more thrust): the paper's "no visible difference", as a number.
    let excess: Vec<f64> = t
        .rows
        .iter()
        .flat_map(|r| {
            r[1..]
                .chunks(2)
                .filter_map(|p| Some(100.0 * (p[0]? / p.get(1).copied().flatten()? - 1.0)))
        })
        .collect();
    if !excess.is_empty() {
        t.notes.push(format!(
            "{closed} asks {:.2} to {:.2} % more thrust than the exact boundary (paper: no visible difference)",
            // Without fuel, N = 1 is exact in both forms: a bisection's last bits, not a sign.
            tidy(excess.iter().copied().fold(f64::INFINITY, f64::min)),
            tidy(excess.iter().copied().fold(f64::NEG_INFINITY, f64::max))
        ));
    }
    t.notes.push(format!(
        "only counts that need at most {FIG6_MAX_THRUST_RATIO} F0 somewhere are listed (the paper spans 1-4 F0)"
    ));
    Ok(t)
}

/// Paper Fig 7 / thesis Fig 3-17: the firing-time ratio staged / un-staged `tau` against the
/// Delta-V, paper eq 11 (thesis eq 3.51 without fuel) and exact (stages fired in turn
/// against one tank of unlimited life, both exact).
pub(super) fn firing_time_ratio(
    d: &Design,
    e: &Entry,
    fuel: Fuel,
) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let closed = match fuel {
        Fuel::Accounted => "tau, eq 11",
        Fuel::Neglected => "tau, thesis eq 3.51",
    };
    let title = match fuel {
        Fuel::Accounted => "Paper Fig 7: firing-time ratio staged / un-staged",
        Fuel::Neglected => "Thesis Fig 3-17: firing-time ratio staged / un-staged, fuel neglected",
    };
    let mut t = FigureTable::new(
        e,
        title.into(),
        vec![
            Column::new("mission Delta-V", "m/s"),
            Column::new(closed, "-"),
            Column::new("tau, exact (stages fired in turn)", "-"),
            Column::new("closed form against exact", "%"),
        ],
    );
    let model = fuel.exact_model();
    for k in 1..=30 {
        let dv = 100.0 * f64::from(k);
        let ana = analytic::firing_time_ratio(&stack, dv, fuel.mass_average()).ok();
        let num = match (
            exact::firing_time_to_delta_v(&stack, dv, model),
            exact::unstaged_firing_time(&stack, dv, model),
        ) {
            (Ok(f), Ok(tu)) => Some(f.total_time / tu),
            _ => None,
        };
        let err = ana.zip(num).map(|(a, n)| 100.0 * (a - n) / n);
        t.rows.push(vec![Some(dv), ana, num, err]);
    }
    t.notes.push("tau < 1: staging shortens the firing time (the dropped dry mass raises the acceleration); the paper reads ~10 % at deep-space Delta-V".into());
    t.notes.push("below one stage's Delta-V the closed form's N_raw < 1 puts the averaged mass above m0 and tau above 1 (thesis 3.2.5); the exact tau is 1 there".into());
    if let (Some(err), Some(tau)) = (t.at(3000.0, 3), t.at(3000.0, 2)) {
        t.notes.push(format!(
            "at 3 km/s: the closed form is {err:+.2} % off the exact tau ({}), and staging fires {:.1} % shorter than one tank of unlimited life",
            match fuel {
                Fuel::Accounted => "paper section IV: ~1 %, which eq 11 as printed gives for the paper's baseline near 1970 m/s, or at Isp 2500 s",
                Fuel::Neglected => "thesis: ~0.5 %",
            },
            100.0 * (1.0 - tau)
        ));
    }
    Ok(t)
}
