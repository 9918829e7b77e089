//! The analytical reference trajectory against a numerical propagation (thesis Figs 4-1, 4-2 and
//! 4-4; thesis appendix A, eqs A.12-A.15): constant angular-pointing acceleration, no mass loss,
//! from the thesis' medium Earth orbit.

use super::{Column, Entry, FigureTable};
use crate::design::Design;
use crate::error::DesignError;
use staging::constants::{HOUR, MU_EARTH, R_GEO};
use staging::trajectory::reference::{ReferenceTrajectory, compare_with_propagation};

use crate::analysis::guidance::MEO_RADIUS_M;

/// Samples along the propagation: 2 an hour, 16 per revolution at 20 000 km (7.8 h) and more
/// further out, so the error's once-a-revolution oscillation is drawn, not aliased.
const SAMPLES_PER_HOUR: f64 = 2.0;
/// Relative tolerance of the propagation (its own error stays far below the reference's).
const RTOL: f64 = 1e-11;

/// Samples for a propagation of `t_end` seconds.
fn samples(t_end: f64) -> usize {
    ((t_end / HOUR * SAMPLES_PER_HOUR).ceil() as usize).clamp(41, 40_001)
}

/// The reference from MEO with the design's initial acceleration `F_avg / m0`.
fn reference(d: &Design) -> Result<ReferenceTrajectory, DesignError> {
    let a_p = d.propulsion.average_thrust_n / d.spacecraft.initial_mass_kg;
    Ok(ReferenceTrajectory::new(MU_EARTH, MEO_RADIUS_M, a_p)?)
}

/// Thesis Fig 4-1: radius of the reference and of the propagation, MEO to GEO.
pub(super) fn transfer(d: &Design, e: &Entry) -> Result<FigureTable, DesignError> {
    let r = reference(d)?;
    let t_end = r.time_at_radius(R_GEO);
    let errs = compare_with_propagation(&r, t_end, samples(t_end), RTOL)?;
    let mut t = FigureTable::new(
        e,
        format!(
            "Thesis Fig 4-1: analytical reference against propagation, 20 000 km to GEO, a_p = {:.4e} m/s^2",
            r.a_p
        ),
        vec![
            Column::new("time", "h"),
            Column::new("radius, propagated", "km"),
            Column::new("radius, reference (thesis A.12)", "km"),
        ],
    );
    for x in &errs {
        t.rows.push(vec![
            Some(x.t / HOUR),
            Some(x.numerical[0] / 1e3),
            Some(r.state(x.t)[0] / 1e3),
        ]);
    }
    t.notes.push("constant angular-pointing acceleration, no mass loss (the reference's assumptions), the design's F_avg / m0; Earth, from the thesis' 20 000 km".into());
    Ok(t)
}

/// Thesis Fig 4-2 (MEO to GEO) or Fig 4-4 (MEO to escape, with the propulsive over local
/// gravitational acceleration): the relative error of the reference in all four in-plane states.
pub(super) fn errors(d: &Design, e: &Entry, to_escape: bool) -> Result<FigureTable, DesignError> {
    let r = reference(d)?;
    let t_end = if to_escape { r.escape_time() } else { r.time_at_radius(R_GEO) };
    let errs = compare_with_propagation(&r, t_end, samples(t_end), RTOL)?;
    let title = if to_escape {
        "Thesis Fig 4-4: error of the analytical reference, 20 000 km to escape"
    } else {
        "Thesis Fig 4-2: error of the analytical reference, 20 000 km to GEO"
    };
    let mut columns = vec![
        Column::new("time", "h"),
        Column::new("radius r", "%"),
        Column::new("angle theta", "%"),
        Column::new("radial velocity v_r", "%"),
        Column::new("angular velocity v_theta", "%"),
    ];
    if to_escape {
        columns.push(Column::new("propulsive / local gravitational acceleration", "%"));
    }
    let mut t = FigureTable::new(e, title.into(), columns);
    for x in &errs {
        let mut row = vec![
            Some(x.t / HOUR),
            Some(100.0 * x.r),
            // Theta starts at 0 on both: its relative error is defined from the first step on.
            (x.t > 0.0).then_some(100.0 * x.theta),
            (x.t > 0.0).then_some(100.0 * x.v_r),
            Some(100.0 * x.v_theta),
        ];
        if to_escape {
            row.push(Some(100.0 * x.accel_ratio));
        }
        t.rows.push(row);
    }
    let max = |f: fn(&staging::trajectory::reference::ReferenceError) -> f64| {
        100.0 * errs.iter().map(f).fold(0.0, f64::max)
    };
    if to_escape {
        let knee = errs.iter().find(|x| x.accel_ratio >= 0.1).map(|x| 100.0 * x.r);
        t.notes.push(format!(
            "thesis: the error grows fast once thrust is ~10 % of local gravity; here the radius error is {} there and {:.0} % at escape",
            knee.map_or("-".to_string(), |k| format!("{k:.2} %")),
            100.0 * errs.last().map_or(0.0, |x| x.r)
        ));
    } else {
        let last = errs.last().map_or(0.0, |x| 100.0 * x.v_r);
        t.notes.push(format!(
            "thesis: r, theta and v_theta below 0.5 %, v_r high at first (v_r near 0) and ~3 % at GEO; here at most {:.3} %, {:.3} %, {:.3} %, and v_r {last:.1} % at GEO: the propagation starts on the circular orbit, so v_r oscillates about the reference's slow drift; the thesis does not state its thrust",
            max(|x| x.r),
            max(|x| x.theta),
            max(|x| x.v_theta)
        ));
    }
    Ok(t)
}
