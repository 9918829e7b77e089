//! Step-size independence: the model's results do not depend on the communication step
//! (ARCHITECTURE.md: one 10-day step and 14 400 one-minute steps agree to the integrator tolerance).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Uniform};
use staging::model::{Inputs, Model, Outputs, Parameters};

use staging::constants::DAY;

fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
    (a - b).abs() <= abs + rel * a.abs().max(b.abs())
}

fn assert_agree(a: &Outputs, b: &Outputs, rel: f64) {
    let pairs = [
        ("mass", a.mass, b.mass),
        ("fuelMass", a.fuel_mass, b.fuel_mass),
        ("deltaV", a.delta_v, b.delta_v),
        ("stageFiringTime", a.stage_firing_time, b.stage_firing_time),
        ("totalFiringTime", a.total_firing_time, b.total_firing_time),
        ("deltaVCapacity", a.delta_v_capacity, b.delta_v_capacity),
        ("orbit.r", a.orbit_r, b.orbit_r),
        ("orbit.theta", a.orbit_theta, b.orbit_theta),
        ("orbit.vr", a.orbit_vr, b.orbit_vr),
        ("orbit.vtheta", a.orbit_vtheta, b.orbit_vtheta),
    ];
    for (name, x, y) in pairs {
        assert!(close(x, y, rel, 1e-9), "{name}: {x} vs {y}");
    }
    assert_eq!(a.active_stage, b.active_stage);
    assert_eq!(a.stages_ejected, b.stages_ejected);
    assert_eq!(a.staging_state, b.staging_state);
}

fn one_step(p: &Parameters, span: f64) -> Outputs {
    let mut m = Model::new(p).unwrap();
    m.step(0.0, span).unwrap();
    m.outputs()
}

fn fixed_steps(p: &Parameters, n: u32, dt: f64) -> Outputs {
    let mut m = Model::new(p).unwrap();
    let mut t = 0.0;
    for k in 1..=n {
        // An importer sets the (unchanged) inputs before every step: that must not perturb.
        m.set_inputs(&Inputs::default()).unwrap();
        m.step(t, dt).unwrap();
        t = f64::from(k) * dt;
    }
    m.outputs()
}

#[test]
fn ten_days_in_one_step_or_14400_minutes_orbit_off() {
    let p = Parameters::baseline();
    let a = one_step(&p, 10.0 * DAY);
    let b = fixed_steps(&p, 14_400, 60.0);
    assert_agree(&a, &b, 1e-12);
}

#[test]
fn ten_days_in_one_step_or_14400_minutes_orbit_on() {
    let p = Parameters { orbit_enabled: true, ..Parameters::baseline() };
    let a = one_step(&p, 10.0 * DAY);
    let b = fixed_steps(&p, 14_400, 60.0);
    // The orbit runs its own step sequence; communication points only read the dense output.
    assert_agree(&a, &b, 1e-9);
    assert!(a.orbit_r > p.orbit_initial_radius);
    println!("orbit.r: {} m vs {} m (diff {:e} m)", a.orbit_r, b.orbit_r, a.orbit_r - b.orbit_r);
}

#[test]
fn random_steps_across_staging_events_agree() {
    // 30 days covers the end of stage 1 (500 h), its charge, fuse and release.
    let p = Parameters { orbit_enabled: true, ..Parameters::baseline() };
    let span = 30.0 * DAY;
    let a = one_step(&p, span);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let uniform = Uniform::new(0.0f64, 7200.0).unwrap();
    let mut m = Model::new(&p).unwrap();
    while m.time() < span {
        let dt = uniform.sample(&mut rng).min(span - m.time());
        let t = m.time();
        m.step(t, dt).unwrap();
    }
    let b = m.outputs();
    assert_eq!(a.stages_ejected, 1);
    assert_agree(&a, &b, 1e-9);
}
