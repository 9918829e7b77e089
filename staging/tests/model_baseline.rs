//! The time-domain model against the exact references for the baseline (paper Table 1, 8 stages,
//! fire to lifetime, orbit off).

use staging::analytic::{HOUR, StageStack};
use staging::exact::{self, FuelModel};
use staging::model::{Model, Parameters, StagingState};

use staging::constants::DAY;

fn run_to_exhaustion(m: &mut Model, dt: f64) {
    let mut t = m.time();
    for _ in 0..1_000_000 {
        if m.outputs().staging_state == StagingState::Exhausted {
            return;
        }
        m.step(t, dt).unwrap();
        t = m.time();
    }
    panic!("not exhausted");
}

#[test]
fn baseline_delta_v_mass_and_firing_times_match_exact() {
    let p = Parameters::baseline();
    let mut m = Model::new(&p).unwrap();
    run_to_exhaustion(&mut m, DAY);
    let o = m.outputs();
    let stack = StageStack::baseline();
    // Each baseline stage carries exactly F L / c: lifetime and fuel end together, and the
    // exact reference with loaded fuel drops the dry mass of each stage.
    let dv_exact = exact::delta_v(&stack, FuelModel::Loaded).unwrap();
    assert!((o.delta_v - dv_exact).abs() <= 1e-9 * dv_exact, "{} vs {dv_exact}", o.delta_v);
    let m_final = stack.initial_mass - 8.0 * (stack.stage_dry_mass + stack.fuel_per_stage);
    assert!((o.mass - m_final).abs() < 1e-12, "{} vs {m_final}", o.mass);
    assert_eq!(o.stages_ejected, 8);
    assert_eq!(o.active_stage, 0);
    assert!((o.total_firing_time - 8.0 * 500.0 * HOUR).abs() < 1e-6);
    for &t in m.stage_firing_times() {
        assert!((t - 500.0 * HOUR).abs() < 1e-6, "{t}");
    }
    assert_eq!(o.fuel_mass, 0.0);
}

#[test]
fn time_to_target_matches_time_propagated_reference() {
    // exact::firing_time_to_delta_v propagates firing with zero staging delay; the model's clock
    // adds (charge + fuse) per stage released before the target is reached.
    let p = Parameters::baseline();
    let stack = StageStack::baseline();
    let target = 2000.0;
    let reference = exact::firing_time_to_delta_v(&stack, target, FuelModel::Loaded).unwrap();
    let m = Model::new(&p).unwrap();
    let c = m.circuit();
    let released = reference.stages_used() - 1;
    let delays = c.charge_time_from_empty
        + f64::from(released - 1) * c.recharge_time
        + f64::from(released) * c.fuse_time;
    let t_target = reference.total_time + delays;
    let mut a = m.clone();
    a.step(0.0, t_target).unwrap();
    let o = a.outputs();
    assert!((o.delta_v - target).abs() < 1e-6, "{}", o.delta_v);
    assert!((o.mass - reference.final_mass).abs() < 1e-12);
    assert_eq!(o.active_stage, reference.stages_used());
}

/// The model refuses what a scenario refuses, with the parameter named: a lifetime spread above a
/// third of the mean, a massless stage, more sigmas or wires than scenarios allow.
#[test]
fn the_model_takes_the_scenario_limits() {
    let ok = Parameters::baseline();
    assert!(ok.validate().is_ok());
    type Edit = fn(&mut Parameters);
    let cases: [(&str, Edit); 4] = [
        ("stage.lifetimeSigma", |p| p.lifetime_sigma = p.lifetime / 2.0),
        ("stage.dryMass", |p| p.stage_dry_mass = 0.0),
        ("mission.successSigmas", |p| p.success_sigmas = 7.0),
        ("staging.wiresPerStage", |p| p.wires_per_stage = 17),
    ];
    for (name, edit) in cases {
        let mut p = ok;
        edit(&mut p);
        let e = p.validate().expect_err(name).to_string();
        assert!(e.contains(name), "{name}: {e}");
    }
    let mut p = ok;
    p.lifetime_sigma = p.lifetime / 3.0;
    assert!(p.validate().is_ok(), "a third is accepted");
}
