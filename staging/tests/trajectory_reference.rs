//! Analytical reference trajectory (thesis A.12-A.15) against propagation, the feed-forward
//! correction (thesis 4.39-4.44), reference escape times (4.47) and thrust reduction factor C
//! (4.46-4.51) against VALIDATION.md.

use staging::trajectory::dynamics::{G0, MU_EARTH, MassFlow, PlanarDynamics, R_GEO};
use staging::trajectory::integrator::{Dop853, Tolerances};
use staging::trajectory::reference::{
    FeedForward, ReductionMassFlow, ReductionProblem, ReductionStaging, ReferenceTrajectory,
    compare_with_propagation,
};

use staging::constants::HOUR;
const F: f64 = 0.64e-3;
const M0: f64 = 4.0;

#[test]
fn feedforward_closed_form_equals_required_acceleration() {
    let r = ReferenceTrajectory::new(MU_EARTH, R_GEO, F / M0).unwrap();
    for frac in [0.0, 0.3, 0.7, 0.99] {
        let t = frac * r.escape_time();
        let a = r.feedforward_acceleration(t);
        let b = r.required_acceleration(t);
        assert!((a[0] / b[0] - 1.0).abs() < 1e-9, "{a:?} {b:?}");
        assert!((a[1] / b[1] - 1.0).abs() < 1e-9, "{a:?} {b:?}");
    }
}

/// With the radial feed-forward term (thesis 4.43-4.44) the dynamics follow the reference exactly,
/// started on it: the reference is a solution of the equations of motion under that thrust.
#[test]
fn feedforward_thrust_makes_the_dynamics_follow_the_reference_to_escape() {
    let r = ReferenceTrajectory::new(MU_EARTH, R_GEO, F / M0).unwrap();
    let sys = PlanarDynamics {
        mu: MU_EARTH,
        exhaust_velocity: 1000.0 * G0,
        mass_flow: MassFlow::Constant,
        law: FeedForward { reference: r, radial: true },
    };
    let s0 = r.state(0.0);
    let tol = Tolerances::new(1e-12, 1e-9).unwrap();
    let mut integ = Dop853::new(&sys, 0.0, [s0[0], s0[1], s0[2], s0[3], M0], tol).unwrap();
    let t_esc = r.escape_time();
    integ.advance(&sys, t_esc, &[]).unwrap();
    let y = integ.y();
    let s = r.state(t_esc);
    for k in 0..4 {
        assert!((y[k] / s[k] - 1.0).abs() < 1e-7, "component {k}: {} vs {}", y[k], s[k]);
    }
    // Without the radial term the spacecraft falls behind the reference near escape.
    let sys0 = PlanarDynamics { law: FeedForward { reference: r, radial: false }, ..sys };
    let mut integ0 = Dop853::new(&sys0, 0.0, [s0[0], s0[1], s0[2], s0[3], M0], tol).unwrap();
    integ0.advance(&sys0, t_esc, &[]).unwrap();
    assert!((integ0.y()[0] / s[0] - 1.0).abs() > 1e-3);
}

/// Thesis Figs 4-1/4-2: MEO (20 000 km) to GEO, errors in r, theta, v_theta below 0.5 %.
/// Assumption: constant angular acceleration, no mass loss, numerical start on the circular orbit;
/// shown for the baseline F/m0 and for 10x that thrust (the thesis' guidance case).
#[test]
fn meo_to_geo_reference_error_below_half_percent() {
    for a_p in [F / M0, 10.0 * F / M0] {
        let r = ReferenceTrajectory::new(MU_EARTH, 20_000e3, a_p).unwrap();
        let t_geo = r.time_at_radius(R_GEO);
        let errs = compare_with_propagation(&r, t_geo, 400, 1e-11).unwrap();
        assert_eq!(errs.len(), 400);
        let max = |f: fn(&staging::trajectory::reference::ReferenceError) -> f64| {
            errs.iter().map(f).fold(0.0, f64::max)
        };
        let (er, et, ev) = (max(|e| e.r), max(|e| e.theta), max(|e| e.v_theta));
        println!("a_p {a_p:e}: max error r {er:.2e}, theta {et:.2e}, v_theta {ev:.2e}");
        assert!(er < 5e-3 && et < 5e-3 && ev < 5e-3, "{er} {et} {ev}");
        assert!(er > 0.0, "the reference is an approximation, not the numerical solution");
    }
}

/// Thesis Fig 4-4: from MEO (20 000 km) to escape the reference error stays small while the
/// orbit is gravity-dominated and grows fast once the propulsive acceleration is a sizeable fraction
/// of local gravity (thesis: knee near 10 %). Measured here (baseline F/m0, constant acceleration):
/// r error 0.07 % at 1 %, 1.6 % at 5 %, 5.3 % at 10 %, ~100 % at escape.
#[test]
fn escape_reference_diverges_as_thrust_rivals_gravity() {
    let r = ReferenceTrajectory::new(MU_EARTH, 20_000e3, F / M0).unwrap();
    let errs = compare_with_propagation(&r, r.escape_time() * 1.2, 4000, 1e-11).unwrap();
    let at = |q: f64| errs.iter().find(|e| e.accel_ratio >= q).map(|e| e.r).unwrap();
    let below: f64 = errs.iter().filter(|e| e.accel_ratio < 0.01).map(|e| e.r).fold(0.0, f64::max);
    let end = errs.last().unwrap().r;
    println!(
        "r error: max below 1 % gravity {below:.2e}, at 10 % {:.2e}, at escape {end:.2e}",
        at(0.1)
    );
    assert!(below < 1e-3, "{below}");
    assert!((0.01..0.2).contains(&at(0.1)), "{}", at(0.1));
    assert!(end > 0.5, "{end}");
}

/// VALIDATION.md: reference escape times (thesis eq 4.47) at C = 1 / 0.6978 / 0.4323 are
/// 4300.4 / 6290.8 / 10 401.7 h (the thesis' 10 040 h looks like a typo), tolerance 0.2 %.
#[test]
fn reference_escape_times() {
    for (c, hours) in [(1.0, 4300.4), (0.6978, 6290.8), (0.4323, 10_401.7)] {
        let r = ReferenceTrajectory::new(MU_EARTH, R_GEO, c * F / M0).unwrap();
        let t = r.escape_time() / HOUR;
        assert!((t / hours - 1.0).abs() < 2e-3, "C {c}: {t} h vs {hours} h");
        // At that time v_r = v_theta (thesis eq 3.72).
        let s = r.state(r.escape_time());
        assert!((s[2] / s[3] - 1.0).abs() < 1e-9);
    }
}

fn baseline(mass_flow: ReductionMassFlow) -> ReductionProblem {
    ReductionProblem {
        mu: MU_EARTH,
        r0: R_GEO,
        m0: M0,
        thrust: F,
        exhaust_velocity: 1000.0 * G0,
        mass_flow,
        staging: None,
    }
}

/// VALIDATION.md: unstaged C = 0.4326 when the mass flow integrates (F_r + F_theta)/c as thesis
/// eq 4.48 is printed, 0.4205 with the physical magnitude; tolerance 0.1 %.
#[test]
fn unstaged_thrust_reduction_factor_both_mass_flow_variants() {
    let printed = baseline(ReductionMassFlow::PrintedSum).solve().unwrap();
    let physical = baseline(ReductionMassFlow::Magnitude).solve().unwrap();
    println!("C printed {:.5}, physical {:.5}", printed.c, physical.c);
    assert!((printed.c / 0.4326 - 1.0).abs() < 1e-3, "{}", printed.c);
    assert!((physical.c / 0.4205 - 1.0).abs() < 1e-3, "{}", physical.c);
    for r in [printed, physical] {
        let f = r.final_thrust[0].hypot(r.final_thrust[1]);
        assert!((f / F - 1.0).abs() < 1e-6, "eq 4.51 active at the optimum: {f}");
        // At escape F_r,f = 3 m_f a_p (eq 4.49 with x^4 = 2 gamma).
        assert!((r.final_thrust[0] / (3.0 * r.final_mass * r.a_p) - 1.0).abs() < 1e-6);
    }
}

/// Staged C with the physical and the component-sum mass flow (the thesis' 0.6978: next test;
/// VALIDATION.md): with 8
/// fuel-limited stages (F L / c each, dry mass 0.1 kg dropped when empty) the factor is larger than
/// unstaged; the value is reported, not pinned to the thesis.
#[test]
fn staged_thrust_reduction_factor() {
    let fuel = F * 500.0 * HOUR / (1000.0 * G0);
    for flow in [ReductionMassFlow::Magnitude, ReductionMassFlow::PrintedSum] {
        let mut p = baseline(flow);
        p.staging = Some(ReductionStaging { stages: 8, dry_mass: 0.1, fuel_mass: fuel });
        let staged = p.solve().unwrap();
        let unstaged = baseline(flow).solve().unwrap();
        println!(
            "{flow:?}: staged C {:.4} ({} stages dropped, shortfall {:.4} kg, escape {:.1} h), unstaged {:.4}",
            staged.c,
            staged.stages_dropped,
            staged.fuel_shortfall,
            staged.escape_time / HOUR,
            unstaged.c
        );
        assert!(staged.c > unstaged.c);
        assert!(staged.stages_dropped >= 1 && staged.stages_dropped < 8);
    }
}

/// VALIDATION.md: the thesis' staged C = 0.6978 is not reproduced by a feasible reading. The
/// full-thrust flow F / c lands near it (0.6959) only because its eight stages are empty at
/// 8 L = 4000 h while the reference escapes near 6300 h: the last stage fires on some 0.54 kg of
/// propellant the stack does not carry. The physical flow needs none (0.5255).
#[test]
fn staged_thrust_reduction_factor_near_0_6978_needs_propellant_the_stack_lacks() {
    let fuel = F * 500.0 * HOUR / (1000.0 * G0);
    let staged = |flow| {
        let mut p = baseline(flow);
        p.staging = Some(ReductionStaging { stages: 8, dry_mass: 0.1, fuel_mass: fuel });
        p.solve().unwrap()
    };
    let full = staged(ReductionMassFlow::FullThrust);
    assert!((full.c / 0.6959 - 1.0).abs() < 1e-3, "{}", full.c);
    // Empty at 8 L, yet burning F / c to escape: the shortfall is F (t_esc - 8 L) / c.
    let expected = F * (full.escape_time - 8.0 * 500.0 * HOUR) / (1000.0 * G0);
    assert!((full.fuel_shortfall / expected - 1.0).abs() < 1e-3, "{full:?}");
    assert!(full.fuel_shortfall > 0.5, "{full:?}");
    let physical = staged(ReductionMassFlow::Magnitude);
    assert!(
        (physical.c / 0.5255 - 1.0).abs() < 1e-3 && physical.fuel_shortfall == 0.0,
        "{physical:?}"
    );
}
