//! Embedded orbit and predictions of the time-domain model.

use staging::analytic::StageStack;
use staging::exact::{self, FuelModel};
use staging::model::{Model, Parameters};
use staging::trajectory::{EscapeProblem, propagate_escape};

use staging::constants::DAY;

#[test]
fn geo_escape_matches_the_trajectory_module() {
    // Same stack and pointing as trajectory::propagate_escape (baseline, 8 stages, angular); the
    // model adds the staging delays (charge from empty ~13 min, then recharge + ~80 ms fuse per
    // stage), during which it coasts, so the escape comes later by about that much.
    let p = Parameters { orbit_enabled: true, ..Parameters::baseline() };
    let mut m = Model::new(&p).unwrap();
    let mut escape = None;
    for _ in 0..400 {
        let t = m.time();
        let r = m.step(t, DAY).unwrap();
        if let Some(te) = r.escape_time {
            escape = Some(te);
            break;
        }
    }
    let te = escape.expect("escaped");
    assert!(m.outputs().orbit_escaped);
    let mut problem = EscapeProblem::geo_baseline();
    problem.staging = Some(problem.baseline_staging(8));
    let reference = propagate_escape(&problem).unwrap();
    assert!(reference.escaped);
    let c = m.circuit();
    let released = f64::from(m.outputs().stages_ejected);
    let delays = if released > 0.0 {
        c.charge_time_from_empty + (released - 1.0) * c.recharge_time + released * c.fuse_time
    } else {
        0.0
    };
    let lag = te - reference.time;
    assert!(lag >= -60.0 && lag <= delays + 3600.0, "lag {lag} s, delays {delays} s");
    println!(
        "escape {:.3} d (reference {:.3} d), delays {delays:.1} s",
        te / DAY,
        reference.time / DAY
    );
}

#[test]
fn achieved_plus_predicted_capacity_is_the_exact_total() {
    // Fire to lifetime at nominal thrust: deltaV + deltaVCapacity stays the exact staged total
    // (rocket equation per stage, loaded fuel) at every time, before and after releases.
    let p = Parameters::baseline();
    let total = exact::delta_v(&StageStack::baseline(), FuelModel::Loaded).unwrap();
    let mut m = Model::new(&p).unwrap();
    for _ in 0..200 {
        let o = m.outputs();
        assert!(
            (o.delta_v + o.delta_v_capacity - total).abs() < 1e-6,
            "t = {} s: {} + {} vs {total}",
            m.time(),
            o.delta_v,
            o.delta_v_capacity
        );
        let t = m.time();
        m.step(t, 0.9 * DAY).unwrap();
    }
}

#[test]
fn success_probability_follows_the_margin() {
    // 3 sigma below the capacity the mission is all but certain; far above it, hopeless.
    let easy = Parameters { delta_v_target: 1000.0, ..Parameters::baseline() };
    let hard = Parameters { delta_v_target: 3500.0, ..Parameters::baseline() };
    assert!(Model::new(&easy).unwrap().outputs().success_probability > 0.999);
    assert!(Model::new(&hard).unwrap().outputs().success_probability < 1e-3);
}

#[test]
fn seeded_lifetimes_are_reproducible_and_fire_to_the_draw() {
    let p = Parameters { lifetime_seed: 42, stage_fuel_mass: 0.2, ..Parameters::baseline() };
    let a = Model::new(&p).unwrap();
    let b = Model::new(&p).unwrap();
    assert_eq!(a.lifetimes(), b.lifetimes());
    let other = Model::new(&Parameters { lifetime_seed: 43, ..p }).unwrap();
    assert_ne!(a.lifetimes(), other.lifetimes());
    assert!(a.lifetimes().iter().any(|&l| l != p.lifetime));
    let mut m = a.clone();
    m.step(0.0, 400.0 * DAY).unwrap();
    for (fired, life) in m.stage_firing_times().iter().zip(a.lifetimes()) {
        assert!((fired - life).abs() < 1e-6, "{fired} vs {life}");
    }
}
