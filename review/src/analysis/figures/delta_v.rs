//! The Delta-V approximation figures: paper Figs 3-5, thesis Figs 3-8, 3-9, 3-11 (paper eqs 1-7,
//! thesis eqs 3.24-3.36).

use super::{Column, Entry, FigureTable, Fuel};
use crate::design::Design;
use crate::error::DesignError;
use staging::analytic::{self, StageStack};
use staging::exact::{self, FuelModel};

/// The closed-form Delta-V of `st` under `fuel`: paper eq 6 or eq 3, m/s.
fn closed_form(st: &StageStack, fuel: Fuel) -> Result<f64, DesignError> {
    Ok(match fuel {
        Fuel::Accounted => analytic::delta_v_with_fuel(st)?,
        Fuel::Neglected => analytic::delta_v_no_fuel(st)?,
    })
}

/// The exact Delta-V of `st` under `fuel`: the rocket equation per stage with the fuel its life
/// burns, or the sum of paper eq 1, m/s.
fn exact_sum(st: &StageStack, fuel: Fuel) -> Result<f64, DesignError> {
    Ok(match fuel {
        Fuel::Accounted => exact::delta_v(st, FuelModel::Burned)?,
        Fuel::Neglected => analytic::delta_v_sum_no_fuel(st)?,
    })
}

/// `100 (approximation - exact) / exact`, %.
fn error_pct(st: &StageStack, fuel: Fuel) -> Option<f64> {
    let a = closed_form(st, fuel).ok()?;
    let e = exact_sum(st, fuel).ok()?;
    Some(100.0 * (a - e) / e)
}

/// Paper Fig 3: the exact Delta-V of 1..9 stages of the design's stage against their wet mass,
/// and one stage of unlimited life burning the same propellant (the rocket equation).
pub(super) fn wet_mass(d: &Design, e: &Entry) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let mut t = FigureTable::new(
        e,
        format!(
            "Paper Fig 3: Delta-V against the stages' wet mass ({} kg spacecraft)",
            stack.initial_mass
        ),
        vec![
            Column::new("wet mass of the stages", "kg"),
            Column::new("stages", "-"),
            Column::new("stage-based, exact rocket equation", "m/s"),
            Column::new("one stage of unlimited lifetime", "m/s"),
        ],
    );
    let mut heaviest = 0.0_f64;
    for n in 1..=9 {
        let st = stack.with_stages(n);
        // A stack heavier than the spacecraft is no design: the figure stops there.
        let Ok(dv) = exact::delta_v(&st, FuelModel::Loaded) else { break };
        let wet = f64::from(n) * (st.fuel_per_stage + st.stage_dry_mass);
        heaviest = heaviest.max(wet);
        t.rows.push(vec![Some(wet), Some(f64::from(n)), Some(dv), None]);
    }
    let c = stack.exhaust_velocity();
    // The single stage's dry mass is one stage's; its propellant runs to the heaviest stack's wet
    // mass (or 90 % of the spacecraft, whichever is less).
    let top = (heaviest - stack.stage_dry_mass).min(0.9 * stack.initial_mass).max(0.0);
    for k in 0..=10 {
        let fuel = top * f64::from(k) / 10.0;
        let dv = c * (stack.initial_mass / (stack.initial_mass - fuel)).ln();
        t.rows.push(vec![Some(stack.stage_dry_mass + fuel), None, None, Some(dv)]);
    }
    t.rows.sort_by(|a, b| a[0].partial_cmp(&b[0]).unwrap_or(std::cmp::Ordering::Equal));
    t.notes.push(
        "the stages' wet mass is what the paper calls propulsion wet mass (no PPU); each stage carries the design's fuel; the single stage has one stage's dry mass and unlimited life (Isp the design's)".into(),
    );
    Ok(t)
}

/// Paper Fig 4 (fuel accounted: eq 6 against the exact rocket equation at the design's Isp and
/// at 2500 s, and eq 3 against eq 1) or thesis Fig 3-8 (eq 3 against eq 1 alone), N = 1..10.
pub(super) fn approximation_error(
    d: &Design,
    e: &Entry,
    fuel: Fuel,
) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let isp_of = |isp: f64| {
        StageStack::sized(
            stack.initial_mass,
            1,
            stack.stage_dry_mass,
            stack.thrust,
            isp,
            stack.lifetime,
            stack.lifetime_sigma,
        )
    };
    let mut cases: Vec<(String, StageStack, Fuel)> = Vec::new();
    let no_fuel = "eq 3 against eq 1, fuel neglected".to_string();
    let title = match fuel {
        Fuel::Accounted => {
            for isp in [stack.specific_impulse, 2500.0] {
                cases.push((format!("eq 6 against exact, Isp {isp} s"), isp_of(isp), fuel));
            }
            cases.push((no_fuel, stack, Fuel::Neglected));
            "Paper Fig 4: error of the Delta-V approximation"
        }
        Fuel::Neglected => {
            cases.push((no_fuel, stack, Fuel::Neglected));
            "Thesis Fig 3-8: error of the Delta-V approximation, fuel neglected"
        }
    };
    let mut columns = vec![Column::new("stages", "-")];
    columns.extend(cases.iter().map(|c| Column::new(c.0.clone(), "%")));
    let mut t = FigureTable::new(e, title.into(), columns);
    for n in 1..=10 {
        let mut row = vec![Some(f64::from(n))];
        row.extend(cases.iter().map(|(_, st, f)| error_pct(&st.with_stages(n), *f)));
        t.rows.push(row);
    }
    t.notes.push(match fuel {
        Fuel::Accounted => format!(
            "each stage loaded with the fuel its life burns (F L / c); m0 {} kg, m_s {} kg",
            stack.initial_mass, stack.stage_dry_mass
        ),
        Fuel::Neglected => format!(
            "no fuel mass: each stage gives F L / m_i (thesis eq 3.28); m0 {} kg, m_s {} kg",
            stack.initial_mass, stack.stage_dry_mass
        ),
    });
    t.notes.push("negative: the approximation underestimates the Delta-V (paper section II), so the counts it gives are conservative".into());
    Ok(t)
}

/// Thesis Fig 3-9: the error of paper eq 3 against eq 1 over the dry-mass ratio `rho = m_s / m0`
/// (thesis eq 3.30: it depends on rho and N alone), N = 2, 4, 6, 8, 10.
pub(super) fn mass_ratio_error(d: &Design, e: &Entry) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let counts = [2u32, 4, 6, 8, 10];
    let mut columns = vec![Column::new("dry-mass ratio m_s / m0", "-")];
    columns.extend(counts.iter().map(|n| Column::new(format!("N = {n}"), "%")));
    let mut t = FigureTable::new(
        e,
        "Thesis Fig 3-9: error of the no-fuel approximation against the mass ratio".into(),
        columns,
    );
    for k in 1..=20 {
        let rho = 0.005 * f64::from(k);
        let mut st = stack;
        st.stage_dry_mass = rho * stack.initial_mass;
        let mut row = vec![Some(rho)];
        row.extend(counts.iter().map(|&n| error_pct(&st.with_stages(n), Fuel::Neglected)));
        t.rows.push(row);
    }
    t.notes.push(format!(
        "the design's ratio is {:.4}; thesis: ~0.025 and < 10 stages keep the error below 1 %",
        stack.stage_dry_mass / stack.initial_mass
    ));
    Ok(t)
}

/// Paper Fig 5 / thesis Fig 3-11: where the stage count steps as the target grows. The closed
/// form's count `ceil(eq 7)` (or eq 3.36) becomes N + 1 past the eq 6 (eq 3) Delta-V of N stages;
/// the exact count past their exact Delta-V.
pub(super) fn stages_required(
    d: &Design,
    e: &Entry,
    fuel: Fuel,
) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let (title, closed, exact_name) = match fuel {
        Fuel::Accounted => (
            "Paper Fig 5: stages required, where the count steps",
            "largest Delta-V of N stages, eq 6 (ceil(eq 7) steps past it)",
            "largest Delta-V of N stages, exact rocket equation, fuel burned",
        ),
        Fuel::Neglected => (
            "Thesis Fig 3-11: stages required, fuel neglected, where the count steps",
            "largest Delta-V of N stages, eq 3 (ceil(thesis eq 3.36) steps past it)",
            "largest Delta-V of N stages, eq 1",
        ),
    };
    let mut t = FigureTable::new(
        e,
        title.into(),
        vec![
            Column::new("stages", "-"),
            Column::new(closed, "m/s"),
            Column::new(exact_name, "m/s"),
            Column::new("exact minus closed form", "m/s"),
        ],
    );
    // The paper's range (to ~4 km/s) and the design's count; further out the stacks outweigh any
    // payload.
    for n in 1..=stack.stages.max(12) {
        let st = stack.with_stages(n);
        let (Ok(a), Ok(x)) = (closed_form(&st, fuel), exact_sum(&st, fuel)) else { break };
        t.rows.push(vec![Some(f64::from(n)), Some(a), Some(x), Some(x - a)]);
    }
    t.notes.push("a target between two rows needs the larger N; the closed form steps first, so its count is never below the exact one".into());
    if fuel == Fuel::Neglected
        && let Some(diff) = t.at(8.0, 3)
    {
        t.notes.push(format!(
            "paper section III puts the 8 -> 9 transition of its baseline 9 m/s apart; eq 3 and eq 1 as printed put it {diff:.1} m/s apart here (the N = 8 row)"
        ));
    }
    Ok(t)
}
