//! Staging decisions computed on board: the hold-and-eject hold time (paper eqs 19-22 with the
//! Delta-V actually achieved in place of eqs 17-18) and the backloaded firing plan (thesis eqs
//! 3.77-3.86).

use super::error::ModelError;
use super::params::{Parameters, Policy};

/// Further firing time `t_n^+` (s, lifetime units) the degraded stage `n` (1-based) must give at
/// `zeta F` for the `k`-sigma worst case of the remaining stages to reach the target, given the
/// Delta-V achieved so far (paper eqs 19-22). The remaining stages' mass average is the dry-drop
/// one `m0 - (N + n - 1) m_s / 2` (thesis eq 3.66, which reproduces the paper's 342 h), and `m_n`
/// in eq 22 is the dry-drop mass `m0 - (n - 1) m_s`, as printed. May be negative (eject now).
pub fn hold_time(p: &Parameters, stage: u32, achieved_delta_v: f64, zeta: f64) -> f64 {
    let big_n = f64::from(p.stage_count);
    let n = f64::from(stage);
    let remaining = big_n - n;
    let dv_rest = if remaining > 0.0 {
        let m_bar = p.initial_mass - 0.5 * (big_n + n - 1.0) * p.stage_dry_mass;
        p.thrust / m_bar
            * (remaining * p.lifetime - p.success_sigmas * remaining.sqrt() * p.lifetime_sigma)
    } else {
        0.0
    };
    let dv_required = p.delta_v_target - achieved_delta_v - dv_rest;
    let m_n = p.initial_mass - (n - 1.0) * p.stage_dry_mass;
    m_n / (zeta * p.thrust) * dv_required
}

/// Planned firing time of every stage (s, lifetime units; infinite = until end of life or fuel).
/// Only [`Policy::BackloadedOptimum`] plans ahead. It has the structure of the thesis's LP optimum
/// (eqs 3.80-3.86, Delta-V bought from the lightest, last stages first): stages `j+1..N` fire
/// their mean lifetime, stage `j` fires just long enough, stages `1..j-1` are ejected unfired.
/// Unlike [`crate::timing::optimal_schedule`] (fuel neglected) it uses the model's own mass
/// bookkeeping: an ejected stage takes its dry mass and all its unburnt fuel, so the mass after
/// stage `i` is `m_i - m_s - fuel` whatever it burnt, and the plan reaches the target exactly.
///
/// # Errors
/// [`ModelError::Parameter`] naming `mission.deltaVTarget` when even every stage fired to its
/// lifetime does not reach it.
pub fn plan(p: &Parameters, out: &mut [f64]) -> Result<(), ModelError> {
    out.fill(f64::INFINITY);
    if p.policy != Policy::BackloadedOptimum {
        return Ok(());
    }
    let n = out.len();
    let c = p.exhaust_velocity();
    let wet = p.stage_dry_mass + p.stage_fuel_mass;
    let full_burn = (p.thrust * p.lifetime / c).min(p.stage_fuel_mass);
    // Delta-V of stage i (0-based) fired in full when stages 0..i were all on board before it.
    let full_dv = |i: usize| {
        let m = p.initial_mass - i as f64 * wet;
        c * (m / (m - full_burn)).ln()
    };
    let mut later = 0.0;
    for j in (0..n).rev() {
        let dv_j = full_dv(j);
        if later + dv_j >= p.delta_v_target {
            let m = p.initial_mass - j as f64 * wet;
            let need = p.delta_v_target - later;
            let burn = -m * (-need / c).exp_m1();
            out[..j].fill(0.0);
            out[j] = (burn * c / p.thrust).min(p.lifetime);
            for t in &mut out[j + 1..] {
                *t = p.lifetime;
            }
            return Ok(());
        }
        later += dv_j;
    }
    Err(ModelError::Parameter(units::OutOfRange::new(
        "mission.deltaVTarget",
        p.delta_v_target,
        "at most the Delta-V of every stage fired to its lifetime (backloaded policy)",
    )))
}
