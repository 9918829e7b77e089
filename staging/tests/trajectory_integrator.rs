//! DOP853 integrator checked on problems with known solutions: Kepler orbits (conservation and the
//! exact Kepler-equation position), the harmonic oscillator (dense output against sin/cos), exact
//! stop times, event location and state cloning.

use staging::trajectory::dynamics::{
    MassFlow, PlanarDynamics, PolarState, R, THETA, VR, VTHETA, angular_momentum, specific_energy,
};
use staging::trajectory::integrator::{Crossing, Dop853, Event, OdeSystem, Stop, Tolerances};
use staging::trajectory::{PointedThrust, PointingLaw};
use std::f64::consts::{PI, TAU};

fn kepler() -> PlanarDynamics<PointedThrust> {
    PlanarDynamics {
        mu: 1.0,
        exhaust_velocity: 1.0,
        mass_flow: MassFlow::Constant,
        law: PointedThrust { thrust: 0.0, throttle: 0.0, pointing: PointingLaw::Angular },
    }
}

/// Periapsis state of an orbit with semi-major axis 1 and eccentricity `e` (mu = 1).
fn periapsis(e: f64) -> PolarState {
    let rp = 1.0 - e;
    [rp, 0.0, 0.0, ((1.0 + e) / rp).sqrt(), 1.0]
}

/// True anomaly at time `t` from periapsis for a = mu = 1 (Kepler's equation by Newton).
fn true_anomaly(e: f64, t: f64) -> f64 {
    let m = t.rem_euclid(TAU);
    let mut ea = if e < 0.8 { m } else { PI };
    for _ in 0..50 {
        ea -= (ea - e * ea.sin() - m) / (1.0 - e * ea.cos());
    }
    2.0 * (((1.0 + e) / (1.0 - e)).sqrt() * (ea / 2.0).tan()).atan()
}

#[test]
fn kepler_orbit_conserves_energy_and_momentum_over_100_revolutions() {
    let sys = kepler();
    for e in [0.0, 0.1, 0.5] {
        let y0 = periapsis(e);
        let tol = Tolerances::new(1e-12, 1e-12).unwrap();
        let mut integ = Dop853::new(&sys, 0.0, y0, tol).unwrap();
        let t_end = 100.0 * TAU;
        assert_eq!(integ.advance(&sys, t_end, &[]).unwrap(), Stop::EndTime);
        assert_eq!(integ.t(), t_end, "exact stop time");
        let y = *integ.y();
        let de = (specific_energy(1.0, &y) / specific_energy(1.0, &y0) - 1.0).abs();
        let dh = (angular_momentum(&y) / angular_momentum(&y0) - 1.0).abs();
        assert!(de < 1e-9, "e = {e}: energy drift {de:e}");
        assert!(dh < 1e-9, "e = {e}: angular momentum drift {dh:e}");
        // After exactly 100 periods the orbit is back at periapsis.
        assert!((y[R] - y0[R]).abs() < 1e-8, "e = {e}: r = {}", y[R]);
        assert!((y[THETA] - 200.0 * PI).abs() < 1e-7, "e = {e}: theta = {}", y[THETA]);
    }
}

#[test]
fn kepler_position_matches_keplers_equation_and_dense_output_is_seventh_order() {
    let sys = kepler();
    let e = 0.5;
    let tol = Tolerances::new(1e-12, 1e-12).unwrap();
    let mut integ = Dop853::new(&sys, 0.0, periapsis(e), tol).unwrap();
    integ.advance(&sys, 3.3, &[]).unwrap();
    let nu = true_anomaly(e, 3.3);
    let r_exact = (1.0 - e * e) / (1.0 + e * nu.cos());
    assert!((integ.y()[R] - r_exact).abs() < 1e-9, "r {} vs {}", integ.y()[R], r_exact);
    assert!((integ.y()[THETA] - nu.rem_euclid(TAU)).abs() < 1e-9);
    // Dense output inside the last step agrees with the exact solution.
    integ.step(&sys, 10.0).unwrap();
    let t_mid = 0.5 * (3.3 + integ.t());
    let y_mid = integ.dense(&sys, t_mid).unwrap();
    let nu_mid = true_anomaly(e, t_mid);
    let r_mid = (1.0 - e * e) / (1.0 + e * nu_mid.cos());
    assert!((y_mid[R] - r_mid).abs() < 1e-9, "dense r {} vs {}", y_mid[R], r_mid);
}

struct Oscillator;
impl OdeSystem<2> for Oscillator {
    fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        d[0] = y[1];
        d[1] = -y[0];
    }
}

#[test]
fn oscillator_dense_output_and_event_location() {
    let tol = Tolerances::new(1e-10, 1e-12).unwrap().with_event_time_tol(1e-12).unwrap();
    let mut integ = Dop853::new(&Oscillator, 0.0, [0.0, 1.0], tol).unwrap();
    // y = sin t: first falling zero at pi, of y' = cos t first rising... use y0 = sin.
    let g = |_t: f64, y: &[f64; 2]| y[0];
    let stop =
        integ.advance(&Oscillator, 10.0, &[Event { g: &g, crossing: Crossing::Falling }]).unwrap();
    match stop {
        Stop::Event { index: 0, t } => assert!((t - PI).abs() < 1e-9, "event at {t}"),
        other => panic!("expected the event, got {other:?}"),
    }
    assert!((integ.t() - PI).abs() < 1e-9);
    // Restarting does not report the same event again; the next falling zero is 3 pi.
    let stop =
        integ.advance(&Oscillator, 20.0, &[Event { g: &g, crossing: Crossing::Falling }]).unwrap();
    match stop {
        Stop::Event { t, .. } => assert!((t - 3.0 * PI).abs() < 1e-8, "event at {t}"),
        other => panic!("expected the second event, got {other:?}"),
    }
    // A rising event of y' = cos t (zero at 7 pi / 2 going up).
    let gv = |_t: f64, y: &[f64; 2]| y[1];
    let stop =
        integ.advance(&Oscillator, 20.0, &[Event { g: &gv, crossing: Crossing::Rising }]).unwrap();
    match stop {
        Stop::Event { t, .. } => assert!((t - 3.5 * PI).abs() < 1e-8, "event at {t}"),
        other => panic!("expected the event, got {other:?}"),
    }
}

#[test]
fn cloned_state_continues_identically_and_stepping_to_exact_times_is_consistent() {
    let tol = Tolerances::new(1e-11, 1e-13).unwrap();
    let mut a = Dop853::new(&Oscillator, 0.0, [0.0, 1.0], tol).unwrap();
    a.advance(&Oscillator, 1.234, &[]).unwrap();
    let mut b = a.clone();
    a.advance(&Oscillator, 7.0, &[]).unwrap();
    b.advance(&Oscillator, 7.0, &[]).unwrap();
    assert_eq!(a.y(), b.y(), "a clone is an exact save/restore");
    assert_eq!(a.stats(), b.stats());
    // Many small communication steps agree with one long one to the tolerance.
    let mut c = Dop853::new(&Oscillator, 0.0, [0.0, 1.0], tol).unwrap();
    for i in 1..=700 {
        c.advance(&Oscillator, f64::from(i) * 0.01, &[]).unwrap();
    }
    assert!((c.y()[0] - 7.0f64.sin()).abs() < 1e-9);
    assert!((a.y()[0] - 7.0f64.sin()).abs() < 1e-9);
}

#[test]
fn bad_tolerances_are_rejected() {
    assert!(Tolerances::new(0.0, 1e-9).is_err());
    assert!(Tolerances::new(1e-9, -1.0).is_err());
    assert!(Tolerances::new(f64::NAN, 1e-9).is_err());
    assert!(Tolerances::new(1e-9, 1e-9).unwrap().with_max_step(0.0).is_err());
    let tol = Tolerances::new(1e-9, 1e-9).unwrap();
    assert!(Dop853::new(&Oscillator, 0.0, [f64::NAN, 0.0], tol).is_err());
}

#[test]
fn velocity_pointing_thrust_is_along_velocity() {
    let y: PolarState = [1.0, 0.0, 0.3, 0.4, 1.0];
    let d = PointingLaw::Velocity.direction(&y);
    assert!((d[0] - 0.6).abs() < 1e-15 && (d[1] - 0.8).abs() < 1e-15);
    assert_eq!(PointingLaw::Angular.direction(&y), [0.0, 1.0]);
    let _ = (VR, VTHETA);
}
