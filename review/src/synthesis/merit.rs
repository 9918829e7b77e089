//! How far a reviewed design is from passing, and how good it is when it passes: one number a
//! search can minimise.
//!
//! A FAIL row with a value and a limit is short by `gap = |value - limit| / |limit|` (by the
//! absolute difference when the limit is 0, as for a margin of safety); it weighs
//! `ln(1 + gap) + 1/2`, so that a row far off does not drown the others and turning a row PASS
//! always pays. A FAIL row with no value (an analysis could not run on the design: its stack
//! does not fit, its MJCF cannot be built) weighs [`BROKEN_ROW`], more than all the rows of a
//! design that runs, so that a search never settles where the models do not apply. The score is
//! `J / J_ref + 10 x violation`: among the designs that pass (violation 0), the lightest (or
//! smallest) wins; one FAIL row costs at least as much as five times the input's objective.
//!
//! The screening's 64-run separation study estimates the tails the report judges on 1000 runs;
//! measured on default searches, the 1000-run 99th-percentile tip-off came out up to 17 % above
//! the 64-run one. The screening therefore asks the study's percentile rows for a
//! [`TAIL_MARGIN`] margin (a tip-off at most 80 % of its limit, a clearance at least 120 %).

use serde::Serialize;

use crate::checks::{Check, Verdict};
use crate::report::Review;
use crate::scenario::Objective;

/// Weight of the violation against the normalised objective.
pub const VIOLATION_WEIGHT: f64 = 10.0;

/// What a FAIL row with no value weighs.
pub const BROKEN_ROW: f64 = 50.0;

/// What a row not yet screened weighs (the costly analyses of a design that fails the cheap
/// ones): as a row ten times off its limit.
pub fn unscreened_row() -> f64 {
    11f64.ln() + 0.5
}

/// The screening's margin on the study's percentile rows (module docs).
pub const TAIL_MARGIN: f64 = 0.2;

/// A FAIL row's weight for a value `v` against a limit `l`.
fn gap_weight(v: f64, l: f64) -> f64 {
    let scale = if l == 0.0 { 1.0 } else { l.abs() };
    ((v - l).abs() / scale).ln_1p() + 0.5
}

/// One row's share of the violation (0 unless it FAILs).
pub fn row_violation(c: &Check) -> f64 {
    if c.verdict != Verdict::Fail {
        return 0.0;
    }
    match (c.value, c.limit) {
        (Some(v), Some(l)) if v.is_finite() && l.is_finite() => gap_weight(v, l),
        _ => BROKEN_ROW,
    }
}

/// As [`row_violation`], with the screening's margin on the study's percentile rows.
pub fn screened_row_violation(c: &Check) -> f64 {
    let tightened = match (c.id.as_str(), c.value, c.limit) {
        ("tip-off-p99", Some(v), Some(l)) => {
            Some((v, l * (1.0 - TAIL_MARGIN), v > l * (1.0 - TAIL_MARGIN)))
        }
        ("clearance-p01", Some(v), Some(l)) => {
            Some((v, l * (1.0 + TAIL_MARGIN), v < l * (1.0 + TAIL_MARGIN)))
        }
        _ => None,
    };
    match tightened {
        Some((v, l, true)) => gap_weight(v, l),
        Some((_, _, false)) => 0.0,
        None => row_violation(c),
    }
}

/// A reviewed design's standing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Merit {
    /// The objective row's value (kg or U), infinite when the row has no value.
    pub objective: f64,
    /// Sum of the FAIL rows' shares.
    pub violation: f64,
    /// FAIL rows.
    pub fails: usize,
    /// Whether every screened analysis ran. A design heavier than the lightest screened pass
    /// so far skips the costly analyses (it cannot win): its violation is then a lower bound.
    pub complete: bool,
}

impl Merit {
    /// The standing of `r` (a full review) under `objective`.
    pub fn of(r: &Review, objective: Objective) -> Self {
        Self::with(r, objective, row_violation)
    }

    /// The standing of `r`, a screening review (the study's tails with their margin).
    pub fn screened(r: &Review, objective: Objective) -> Self {
        Self::with(r, objective, screened_row_violation)
    }

    fn with(r: &Review, objective: Objective, weigh: fn(&Check) -> f64) -> Self {
        let objective = r
            .checks
            .iter()
            .find(|c| c.id == objective.row())
            .and_then(|c| c.value)
            .unwrap_or(f64::INFINITY);
        Merit {
            objective,
            violation: r.checks.iter().map(weigh).sum(),
            fails: r.checks.iter().filter(|c| weigh(c) > 0.0).count(),
            complete: true,
        }
    }

    /// A design that does not resolve: worse than any that does.
    pub fn unresolved() -> Self {
        Merit {
            objective: f64::INFINITY,
            violation: f64::INFINITY,
            fails: usize::MAX,
            complete: true,
        }
    }

    /// The score to minimise, with the objective normalised by `reference` (the input's).
    pub fn score(&self, reference: f64) -> f64 {
        if !self.violation.is_finite() {
            return 1e9;
        }
        let j = if self.objective.is_finite() { self.objective / reference } else { 1e3 };
        j + VIOLATION_WEIGHT * self.violation
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(verdict: Verdict, value: Option<f64>, limit: Option<f64>) -> Check {
        Check {
            id: "x".into(),
            section: "mission",
            name: "x".into(),
            verdict,
            value,
            limit,
            unit: "",
            value_text: String::new(),
            limit_text: String::new(),
            source: "",
            fix: None,
        }
    }

    #[test]
    fn only_fail_rows_weigh_and_the_weight_grows_with_the_gap() {
        assert_eq!(row_violation(&row(Verdict::Pass, Some(1.0), Some(2.0))), 0.0);
        assert_eq!(row_violation(&row(Verdict::Warn, Some(1.0), Some(2.0))), 0.0);
        let near = row_violation(&row(Verdict::Fail, Some(95.0), Some(100.0)));
        let far = row_violation(&row(Verdict::Fail, Some(50.0), Some(100.0)));
        assert!((near - (0.05f64.ln_1p() + 0.5)).abs() < 1e-12);
        assert!(0.5 < near && near < far);
        // A margin of safety (limit 0) by its absolute shortfall.
        let mos = row_violation(&row(Verdict::Fail, Some(-0.2), Some(0.0)));
        assert!((mos - (0.2f64.ln_1p() + 0.5)).abs() < 1e-12);
        assert_eq!(row_violation(&row(Verdict::Fail, None, None)), BROKEN_ROW);
    }

    #[test]
    fn the_screening_asks_the_study_tails_for_a_margin() {
        let mut tip = row(Verdict::Pass, Some(4.5), Some(5.0));
        tip.id = "tip-off-p99".into();
        assert_eq!(row_violation(&tip), 0.0);
        assert!((screened_row_violation(&tip) - (0.125f64.ln_1p() + 0.5)).abs() < 1e-12);
        tip.value = Some(3.9);
        assert_eq!(screened_row_violation(&tip), 0.0);
        let mut clr = row(Verdict::Pass, Some(0.11), Some(0.1));
        clr.id = "clearance-p01".into();
        assert!(screened_row_violation(&clr) > 0.5);
        clr.value = Some(0.5);
        assert_eq!(screened_row_violation(&clr), 0.0);
    }

    #[test]
    fn any_fail_costs_more_than_the_objective() {
        let pass = Merit { objective: 3.0, violation: 0.0, fails: 0, complete: true };
        let fail = Merit { objective: 1.0, violation: 0.5, fails: 1, complete: true };
        assert!(pass.score(2.0) < fail.score(2.0));
        assert!(Merit::unresolved().score(2.0) > fail.score(2.0));
    }
}
