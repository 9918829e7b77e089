//! The model's `successProbability` in flight against an independent Monte Carlo of the stages
//! left: the active stage's lifetime conditioned on the life it has already used (rejection
//! sampling), censored by its tank, plus the unfired stages, plus the Delta-V delivered.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use staging::analytic::HOUR;
use staging::model::{Inputs, Model, Parameters, StagingState};

/// `P(delivered + rest >= target)` by Monte Carlo from the model's state: stage `active` (0-based)
/// has fired `fired` s from mass `mass` with `fuel` kg left at thrust factor `zeta`.
fn monte_carlo(
    p: &Parameters,
    o: &staging::model::Outputs,
    zeta: f64,
    samples: usize,
) -> (f64, f64) {
    let c = p.exhaust_velocity();
    let life = Normal::new(p.lifetime, p.lifetime_sigma).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let fired = o.stage_firing_time;
    let unfired = p.stage_count - o.active_stage;
    let active_fuel = o.fuel_mass - f64::from(unfired) * p.stage_fuel_mass;
    let mut hits = 0usize;
    for _ in 0..samples {
        let t = loop {
            let t: f64 = life.sample(&mut rng);
            if t > fired {
                break t;
            }
        };
        let burn = (zeta * p.thrust * (t - fired) / c).min(active_fuel);
        let mut dv = o.delta_v + c * (o.mass / (o.mass - burn)).ln();
        let mut m = o.mass - active_fuel - p.stage_dry_mass;
        for _ in 0..unfired {
            let t = loop {
                let t: f64 = life.sample(&mut rng);
                if t >= 0.0 {
                    break t;
                }
            };
            let b = (p.thrust * t / c).min(p.stage_fuel_mass);
            dv += c * (m / (m - b)).ln();
            m -= p.stage_fuel_mass + p.stage_dry_mass;
        }
        hits += usize::from(dv >= p.delta_v_target);
    }
    let q = hits as f64 / samples as f64;
    (q, (q * (1.0 - q) / samples as f64).sqrt())
}

#[test]
fn in_flight_probability_is_the_stages_left() {
    // Paper Table 1 baseline, 8 stages, 2695 m/s; read while stage 3 fires, at 300 h of its life
    // and, degraded to 80 % thrust, at 450 h.
    let p = Parameters::baseline();
    let mut m = Model::new(&p).unwrap();
    while !(m.outputs().active_stage == 3
        && m.outputs().staging_state == StagingState::Firing
        && m.outputs().stage_firing_time >= 300.0 * HOUR)
    {
        let t = m.time();
        m.step(t, 6.0 * HOUR).unwrap();
    }
    let o = m.outputs();
    let (q, se) = monte_carlo(&p, &o, 1.0, 400_000);
    assert!(
        (o.success_probability - q).abs() < 4.0 * se + 1e-6,
        "{} vs MC {q} +- {se}",
        o.success_probability
    );
    m.set_inputs(&Inputs { thrust_factor: 0.8, ..Inputs::default() }).unwrap();
    let t = m.time();
    m.step(t, 150.0 * HOUR).unwrap();
    let o = m.outputs();
    assert_eq!(o.active_stage, 3);
    let (q, se) = monte_carlo(&p, &o, 0.8, 400_000);
    assert!(
        (o.success_probability - q).abs() < 4.0 * se + 1e-6,
        "{} vs MC {q} +- {se}",
        o.success_probability
    );
}

#[test]
fn a_spent_stack_is_certain_either_way() {
    let p = Parameters::baseline();
    let mut m = Model::new(&p).unwrap();
    while m.outputs().staging_state != StagingState::Exhausted {
        let t = m.time();
        m.step(t, 24.0 * HOUR).unwrap();
    }
    let o = m.outputs();
    let reached = o.delta_v >= p.delta_v_target;
    assert_eq!(o.success_probability, if reached { 1.0 } else { 0.0 }, "{}", o.delta_v);
}
