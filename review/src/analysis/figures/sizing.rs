//! Thesis Fig 3-16: the stack's mass and volume per stage count (thesis eqs 3.39-3.47).

use super::{Column, Entry, FigureTable};
use crate::design::Design;
use crate::error::DesignError;
use staging::sizing::{self, StageHardware};

/// Thesis Fig 3-16: propulsion mass and volume of N stages of the design's stage (its stage
/// height), and the mass and volume left for the payload, N = 1..max(10, the design's N).
pub(super) fn mass_volume(d: &Design, e: &Entry) -> Result<FigureTable, DesignError> {
    let hw = StageHardware::ieps();
    let env = d.envelope();
    let mut t = FigureTable::new(
        e,
        format!(
            "Thesis Fig 3-16: stack mass and volume ({} kg, {} U spacecraft)",
            d.spacecraft.initial_mass_kg, d.spacecraft.volume_u
        ),
        vec![
            Column::new("stages", "-"),
            Column::new("propulsion system mass, stages + PPU", "kg"),
            Column::new("propulsion system volume, stages + PPU", "U"),
            Column::new("payload mass left", "kg"),
            Column::new("payload volume left", "U"),
        ],
    );
    for n in 1..=d.stack.count.max(10) {
        let Ok(sz) = sizing::size_stack_with_height(
            &d.stage_stack_with(n),
            &hw,
            &env,
            d.stack.stage_height_m,
        ) else {
            break;
        };
        t.rows.push(vec![
            Some(f64::from(n)),
            Some(sz.system_mass_kg),
            Some(sz.system_volume_u()),
            Some(sz.payload_mass_kg),
            Some(sz.payload_volume_u()),
        ]);
    }
    t.notes.push(format!(
        "stage height {:.2} mm, iEPS heights (thesis 3.2.4); negative payload: the stack does not fit",
        1e3 * d.stack.stage_height_m
    ));
    t.notes.push("thesis: nine stages leave a 1.9 kg payload of 0.9 U".into());
    Ok(t)
}
