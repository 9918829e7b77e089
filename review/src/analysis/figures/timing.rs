//! The stage-timing figures: the optimal firing time of each stage (thesis Fig 3-22) and the
//! saving against Delta-V (thesis Fig 3-23), thesis eqs 3.77-3.89, fuel neglected.

use super::{Column, Entry, FigureTable};
use crate::analysis::mission;
use crate::design::Design;
use crate::error::DesignError;

/// The Delta-V of thesis section 3.3.1's example, m/s.
const EXAMPLE_DELTA_V_M_S: f64 = 2000.0;

/// Thesis Fig 3-22: the optimal (backloaded) firing time of each stage as a fraction of its
/// lifetime, at 2 km/s and at the design's target, on the smallest feasible no-fuel stack (the
/// stage timing of `mission`).
pub(super) fn optimal_firing_times(d: &Design, e: &Entry) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let cases: Vec<(f64, Option<mission::StageTiming>)> =
        [EXAMPLE_DELTA_V_M_S, d.mission.delta_v_target_m_s]
            .into_iter()
            .map(|dv| (dv, mission::stage_timing(&stack, dv)))
            .collect();
    let mut columns = vec![Column::new("stage", "-")];
    for (dv, st) in &cases {
        let n = st.as_ref().map_or("no stack reaches it".to_string(), |s| {
            format!("{} stages, fuel neglected", s.stages)
        });
        columns.push(Column::new(format!("{dv:.0} m/s ({n}), firing time / lifetime"), "-"));
    }
    let mut t =
        FigureTable::new(e, "Thesis Fig 3-22: optimal firing time of each stage".into(), columns);
    let rows = cases
        .iter()
        .filter_map(|c| c.1.as_ref().map(|s| s.optimal_firing_times_s.len()))
        .max()
        .unwrap_or(0);
    for i in 0..rows {
        let mut row = vec![Some((i + 1) as f64)];
        row.extend(cases.iter().map(|(_, st)| {
            st.as_ref().and_then(|s| s.optimal_firing_times_s.get(i)).map(|t| t / stack.lifetime)
        }));
        t.rows.push(row);
    }
    t.notes.push("the optimum fires the early, heavy stages for less than their life and the last ones fully (thesis 3.3)".into());
    Ok(t)
}

/// Thesis Fig 3-23: the firing time the optimal distribution saves over firing every stage to
/// end of life, and its bound `lambda_N L`, against the Delta-V.
pub(super) fn timing_savings(d: &Design, e: &Entry) -> Result<FigureTable, DesignError> {
    let stack = d.stage_stack();
    let mut t = FigureTable::new(
        e,
        "Thesis Fig 3-23: firing-time saving of the optimal distribution".into(),
        vec![
            Column::new("mission Delta-V", "m/s"),
            Column::new("stages (smallest feasible, fuel neglected)", "-"),
            Column::new("saving available", "h"),
            Column::new("bound lambda_N L", "h"),
        ],
    );
    const H: f64 = staging::analytic::HOUR;
    // Every 20 m/s: the saving drops at each new stage count, and the table should show the drop
    // as a step, not a slope.
    for k in 1..=200 {
        let dv = 20.0 * f64::from(k);
        let st = mission::stage_timing(&stack, dv);
        t.rows.push(vec![
            Some(dv),
            st.as_ref().map(|s| f64::from(s.stages)),
            st.as_ref().map(|s| s.available_saving_s / H),
            st.as_ref().map(|s| s.max_saving_s / H),
        ]);
    }
    t.notes.push("thesis 3.3.1: at 2 km/s lambda_N is 0.18 and the bound ~90 h".into());
    t.notes.push("stages: the fewest whose fuel-neglected Delta-V (paper eq 1) reaches the target, as mission's stage timing takes them; the thesis rounds up eq 3.36, one more just below each step, as wide as eq 1 and eq 3 part there (thesis-fig3-11's last column)".into());
    Ok(t)
}
