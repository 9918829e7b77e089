//! Escape spirals: paper Table 2 scalar factors, paper eqs 25-26 and the GEO baseline escape,
//! unstaged and staged, with event-location independence of the step size.

use staging::trajectory::PointingLaw;
use staging::trajectory::dynamics::{G0, MU_EARTH, R_GEO, specific_energy};
use staging::trajectory::escape::{EscapeProblem, PropulsionModel, StageEnd, propagate_escape};
use staging::trajectory::s_factor::{PAPER_TABLE_2, s_factor};

use staging::constants::HOUR;

/// Paper Table 2, both pointing laws. Assumption reproducing it (VALIDATION.md): constant
/// propulsive acceleration, no mass loss, start circular, stop when specific energy = 0.
#[test]
fn paper_table_2_scalar_factors() {
    for (gamma, s_ang, s_vel) in PAPER_TABLE_2 {
        let a = s_factor(gamma, PointingLaw::Angular, 1e-11).unwrap();
        let v = s_factor(gamma, PointingLaw::Velocity, 1e-11).unwrap();
        println!(
            "gamma {gamma:e}: angular S {:.5} (paper {s_ang}), velocity S {:.5} (paper {s_vel}), revs {:.1}, steps {}",
            a.s, v.s, a.revolutions, a.stats.accepted_steps
        );
        assert!((a.s - s_ang).abs() < 2e-4, "angular S {} vs {s_ang} at gamma {gamma}", a.s);
        assert!((v.s - s_vel).abs() < 2e-4, "velocity S {} vs {s_vel} at gamma {gamma}", v.s);
    }
}

#[test]
fn geo_baseline_gamma_and_eq26_delta_v() {
    // VALIDATION.md: gamma 7.14e-4, 2695 m/s (eq 26 with S = 0.7555), tolerance 0.2 %.
    let p = EscapeProblem::geo_baseline();
    let gamma = p.gamma();
    assert!((gamma / 7.14e-4 - 1.0).abs() < 2e-3, "gamma {gamma}");
    let dv = staging::analytic::escape_delta_v(MU_EARTH, R_GEO, p.initial_acceleration(), 0.7555)
        .unwrap();
    assert!((dv / 2695.0 - 1.0).abs() < 2e-3, "eq 26 Delta-V {dv}");
    let t =
        staging::analytic::escape_time(MU_EARTH, R_GEO, p.initial_acceleration(), 0.7555).unwrap();
    assert!((t - dv / p.initial_acceleration()).abs() < 1e-6);
}

#[test]
fn constant_acceleration_geo_escape_matches_eq25_with_table_s() {
    // With constant acceleration the numerical escape time and eq 25 with the propagated S are the
    // same relation; check against the paper's S = 0.7555 (angular) to the Table 2 tolerance.
    let mut p = EscapeProblem::geo_baseline();
    p.model = PropulsionModel::ConstantAcceleration;
    let res = propagate_escape(&p).unwrap();
    assert!(res.escaped);
    let a = p.initial_acceleration();
    let v0 = (MU_EARTH / R_GEO).sqrt();
    let s = (1.0 - a * res.time / v0) / p.gamma().powf(0.25);
    assert!((s - 0.7555).abs() < 2e-4, "S from the GEO run {s}");
    assert_eq!(res.final_mass, p.m0);
    assert!(specific_energy(MU_EARTH, &res.final_state).abs() < 1e-6);
}

#[test]
fn geo_baseline_escape_unstaged_and_staged() {
    let p = EscapeProblem::geo_baseline();
    let unstaged = propagate_escape(&p).unwrap();
    let mut ps = p;
    ps.staging = Some(p.baseline_staging(8));
    let staged = propagate_escape(&ps).unwrap();
    println!(
        "unstaged: {:.1} h, m_f {:.4} kg, dv {:.1} m/s, revs {:.2}, rhs {}",
        unstaged.time / HOUR,
        unstaged.final_mass,
        unstaged.delta_v,
        unstaged.revolutions,
        unstaged.stats.rhs_evaluations
    );
    println!(
        "staged:   {:.1} h, m_f {:.4} kg, dv {:.1} m/s, revs {:.2}, stages fired {}",
        staged.time / HOUR,
        staged.final_mass,
        staged.delta_v,
        staged.revolutions,
        staged.stages.len()
    );
    assert!(unstaged.escaped && staged.escaped);
    // The rocket equation: Delta-V from the mass ratio equals c ln(m0 / m_f) for the unstaged run,
    // and mass loss equals F t / c.
    let c = 1000.0 * G0;
    assert!((unstaged.final_mass - (p.m0 - p.thrust * unstaged.time / c)).abs() < 1e-9);
    assert!((unstaged.delta_v - c * (p.m0 / unstaged.final_mass).ln()).abs() < 1e-6);
    // Thesis section 3.1: ~4060 h, some 50 revolutions (issue text); mass loss shortens the
    // constant-acceleration 4300 h.
    assert!((3900.0..4200.0).contains(&(unstaged.time / HOUR)), "{}", unstaged.time / HOUR);
    assert!((45.0..60.0).contains(&unstaged.revolutions));
    // Staged: every stage but the last reaches its lifetime and is dropped; the saving in firing
    // time is of the ~10 % order (paper section VI).
    let n = staged.stages.len();
    assert!(n <= 8);
    for s in &staged.stages[..n - 1] {
        assert_eq!(s.reason, StageEnd::Lifetime);
        assert!((s.end - s.start - 500.0 * HOUR).abs() < 1e-5);
        assert!(s.unburnt_fuel.abs() < 1e-9);
    }
    assert_eq!(staged.stages[n - 1].reason, StageEnd::Escape);
    let tau = staged.firing_time / unstaged.firing_time;
    println!("tau numeric {tau:.4}");
    assert!(tau < 1.0 && tau > 0.85, "tau {tau}");
    // Paper eq 29 with the eq 26 Delta-V (S = 0.7555): tau = 0.923; the propagated ratio is lower
    // (0.903) because the staged spacecraft's acceleration grows faster than eq 26 assumes.
    let dv = staging::analytic::escape_delta_v(MU_EARTH, R_GEO, p.initial_acceleration(), 0.7555)
        .unwrap();
    let (ms, m0, fl) = (0.1, p.m0, p.thrust * 500.0 * HOUR);
    let tau29 =
        1.0 / (1.0 - (-dv / c).exp()) * (1.0 + 0.5 * ms / m0) / (0.5 + 0.5 * ms * c / fl + c / dv);
    println!("tau eq 29 {tau29:.4}");
    assert!((tau29 - 0.923).abs() < 1e-3, "eq 29 {tau29}");
    assert!((tau - tau29).abs() < 0.03, "propagated {tau} vs eq 29 {tau29}");
    assert!(specific_energy(MU_EARTH, &staged.final_state).abs() < 1e-6);
}

/// Escape time located to a tolerance, not to the step: independent of the largest step.
#[test]
fn escape_time_is_independent_of_max_step() {
    let base = EscapeProblem::geo_baseline();
    let t0 = propagate_escape(&base).unwrap().time;
    for max_step in [2.0 * HOUR, 0.5 * HOUR] {
        let mut p = base;
        p.tolerances = p.tolerances.with_max_step(max_step).unwrap();
        let t = propagate_escape(&p).unwrap().time;
        assert!((t / t0 - 1.0).abs() < 1e-6, "max step {max_step}: {t} vs {t0}");
    }
}

#[test]
fn invalid_problems_are_rejected() {
    let mut p = EscapeProblem::geo_baseline();
    p.thrust = -1.0;
    assert!(propagate_escape(&p).is_err());
    let mut p = EscapeProblem::geo_baseline();
    p.staging = Some(staging::trajectory::Staging {
        stages: 40,
        dry_mass: 0.1,
        fuel_mass: 0.1,
        lifetime: 1.0,
    });
    assert!(propagate_escape(&p).is_err());
    assert!(s_factor(0.5, PointingLaw::Angular, 1e-10).is_err());
}
