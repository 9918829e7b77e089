//! Staging decisions computed on board: the hold-and-eject hold time (paper eqs 19-22 with the
//! Delta-V actually achieved in place of eqs 17-18) and the backloaded firing plan (thesis eqs
//! 3.77-3.86).

use super::params::{Parameters, Policy};
use crate::timing::{TimingProblem, optimal_schedule};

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
/// Only [`Policy::BackloadedOptimum`] plans ahead: the LP optimum on the mean lifetimes (fuel
/// neglected, as in the thesis).
pub fn plan(p: &Parameters, out: &mut [f64]) -> Result<(), crate::timing::TimingError> {
    out.fill(f64::INFINITY);
    if p.policy == Policy::BackloadedOptimum {
        let problem = TimingProblem {
            initial_mass_kg: p.initial_mass,
            stage_dry_mass_kg: p.stage_dry_mass,
            thrust_n: p.thrust,
            lifetime_s: p.lifetime,
            stages: p.stage_count as usize,
            delta_v_m_s: p.delta_v_target,
        };
        let schedule = optimal_schedule(&problem)?;
        out.copy_from_slice(&schedule.firing_times_s);
    }
    Ok(())
}
