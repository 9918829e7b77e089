//! Staging sequence, policies and robustness of the time-domain model.

use staging::analytic::{Degradation, HOUR, MassAverage, StageStack, hold_and_eject};
use staging::model::{Inputs, Model, ModelError, Parameters, Policy, StagingState};

/// Steps in `dt` until `pred` holds (at most `max` steps).
fn step_until(m: &mut Model, dt: f64, max: usize, pred: impl Fn(&staging::model::Outputs) -> bool) {
    for _ in 0..max {
        if pred(&m.outputs()) {
            return;
        }
        let t = m.time();
        m.step(t, dt).unwrap();
    }
    panic!("condition not reached after {max} steps at t = {} s", m.time());
}

#[test]
fn ejected_stage_takes_its_unburnt_fuel() {
    let p = Parameters::baseline();
    let mut m = Model::new(&p).unwrap();
    m.step(0.0, 200.0 * HOUR).unwrap();
    let burnt = p.thrust * 200.0 * HOUR / p.exhaust_velocity();
    let before = m.outputs();
    assert!((before.mass - (p.initial_mass - burnt)).abs() < 1e-12);
    m.set_inputs(&Inputs { eject_command: true, ..Inputs::default() }).unwrap();
    let o = m.outputs();
    assert_eq!(o.staging_state, StagingState::Charging);
    assert_eq!(o.thrust, 0.0);
    // Charge and fuse: the mass stays until the release, then drops by dry + unburnt fuel.
    step_until(&mut m, 1.0, 10_000, |o| o.staging_state == StagingState::Fusing);
    let fusing = m.outputs();
    assert_eq!(fusing.mass, before.mass);
    step_until(&mut m, 0.01, 10_000, |o| o.stages_ejected == 1);
    let after = m.outputs();
    // Stage 2 may already have fired for part of the last step: add back what it burnt.
    let drop = fusing.mass - (after.mass + after.stage_firing_time * after.mass_flow);
    let expected = p.stage_dry_mass + (p.stage_fuel_mass - burnt);
    assert!((drop - expected).abs() < 1e-12, "drop {drop} vs {expected}");
    assert_eq!(after.active_stage, 2);
    assert_eq!(after.staging_state, StagingState::Firing);
    assert!((m.stage_firing_times()[0] - 200.0 * HOUR).abs() < 1e-6);
    // Holding the command high does not eject stage 2; a new rising edge does.
    m.set_inputs(&Inputs { eject_command: true, ..Inputs::default() }).unwrap();
    assert_eq!(m.outputs().staging_state, StagingState::Firing);
    m.set_inputs(&Inputs::default()).unwrap();
    m.set_inputs(&Inputs { eject_command: true, ..Inputs::default() }).unwrap();
    assert_eq!(m.outputs().staging_state, StagingState::Charging);
}

#[test]
fn hold_and_eject_holds_for_the_analytic_t_plus() {
    // VALIDATION.md: 5 stages, 1250 m/s, thrust drops to 0.75 F after 100 h on stage 1:
    // t_n^+ = 342 h (total 442 h) with the no-fuel mass average (thesis eq 3.66), k = 3.
    let p = Parameters {
        stage_count: 5,
        delta_v_target: 1250.0,
        policy: Policy::HoldAndEject,
        ..Parameters::baseline()
    };
    let mut m = Model::new(&p).unwrap();
    m.step(0.0, 100.0 * HOUR).unwrap();
    let degraded = Inputs { thrust_factor: 0.75, ..Inputs::default() };
    m.set_inputs(&degraded).unwrap();
    let o = m.outputs();
    let analytic = hold_and_eject(
        &StageStack::baseline().with_stages(5),
        &Degradation {
            stage: 1,
            previous_firing_times: vec![],
            time_before_drop: 100.0 * HOUR,
            thrust_factor: 0.75,
        },
        1250.0,
        3.0,
        1e12,
        MassAverage::NoFuel,
    )
    .unwrap();
    // On board the achieved Delta-V includes the 100 h of fuel burnt (rocket equation), a
    // fraction of a per cent above F t / m0: the hold differs from the analytic one by < 1 h.
    let hold_h = o.hold_time_required / HOUR;
    assert!((hold_h - analytic.hold_time / HOUR).abs() < 1.0, "{hold_h} h vs analytic");
    assert!((hold_h - 342.0).abs() < 1.0, "published 342 h, got {hold_h} h");
    step_until(&mut m, 3600.0, 10_000, |o| o.staging_state != StagingState::Firing);
    let fired = m.stage_firing_times()[0] / HOUR;
    assert!((fired - 100.0 - hold_h).abs() < 1e-6, "stage 1 fired {fired} h");
    assert!((fired - 442.0).abs() < 1.0, "published total 442 h, got {fired} h");
}

#[test]
fn immediate_eject_on_degradation_and_missed_thrust() {
    let p = Parameters { policy: Policy::ImmediateEject, ..Parameters::baseline() };
    let mut m = Model::new(&p).unwrap();
    // A missed-thrust period: no thrust, no lifetime consumed, no Delta-V.
    m.set_inputs(&Inputs { thrust_enable: false, ..Inputs::default() }).unwrap();
    m.step(0.0, 50.0 * HOUR).unwrap();
    let o = m.outputs();
    assert_eq!((o.delta_v, o.stage_firing_time, o.thrust), (0.0, 0.0, 0.0));
    m.set_inputs(&Inputs::default()).unwrap();
    m.step(m.time(), 10.0 * HOUR).unwrap();
    assert!((m.outputs().stage_firing_time - 10.0 * HOUR).abs() < 1e-6);
    m.set_inputs(&Inputs { thrust_factor: 0.9, ..Inputs::default() }).unwrap();
    assert_eq!(m.outputs().staging_state, StagingState::Charging);
}

#[test]
fn duty_cycle_is_reduced_continuous_thrust() {
    let p = Parameters { duty_cycle: 0.5, ..Parameters::baseline() };
    let mut m = Model::new(&p).unwrap();
    m.step(0.0, 100.0 * HOUR).unwrap();
    let o = m.outputs();
    assert!((o.thrust - 0.5 * p.thrust).abs() < 1e-18);
    assert!((o.stage_firing_time - 50.0 * HOUR).abs() < 1e-6);
    let c = p.exhaust_velocity();
    let m_end = p.initial_mass - 0.5 * p.thrust * 100.0 * HOUR / c;
    assert!((o.delta_v - c * (p.initial_mass / m_end).ln()).abs() < 1e-9);
}

#[test]
fn backloaded_optimum_ejects_unneeded_first_stages() {
    // 1500 m/s needs fewer than 8 stages: the backloaded plan fires the last stages to their
    // lifetime and shortens one; stage 1 is ejected unfired (thesis eq 3.86 generalised).
    let p = Parameters {
        policy: Policy::BackloadedOptimum,
        delta_v_target: 1500.0,
        ..Parameters::baseline()
    };
    let mut m = Model::new(&p).unwrap();
    assert_eq!(m.outputs().staging_state, StagingState::Charging);
    m.step(0.0, 400.0 * 86_400.0).unwrap();
    let o = m.outputs();
    assert_eq!(o.staging_state, StagingState::Exhausted);
    let fired = m.stage_firing_times();
    assert_eq!(fired[0], 0.0);
    assert!((fired[7] - p.lifetime).abs() < 1e-6);
    // The plan uses the model's mass bookkeeping, so it reaches the target exactly.
    assert!((o.delta_v - 1500.0).abs() < 1e-6, "{}", o.delta_v);
    // Same structure as the thesis LP optimum (timing::optimal_schedule, fuel neglected): a run
    // of unfired stages, one partial stage, the rest at their lifetime.
    let partial: Vec<_> = fired.iter().filter(|&&t| t > 0.0 && t < p.lifetime - 1e-6).collect();
    assert!(partial.len() <= 1);
    let first_fired = fired.iter().position(|&t| t > 0.0).unwrap();
    assert!(fired[..first_fired].iter().all(|&t| t == 0.0));
    assert!(fired[first_fired + 1..].iter().all(|&t| (t - p.lifetime).abs() < 1e-6));
    let lp = staging::timing::optimal_schedule(&staging::timing::TimingProblem {
        initial_mass_kg: p.initial_mass,
        stage_dry_mass_kg: p.stage_dry_mass,
        thrust_n: p.thrust,
        lifetime_s: p.lifetime,
        stages: 8,
        delta_v_m_s: 1500.0,
    })
    .unwrap();
    // Dropping the unfired stages' fuel makes the rest lighter: never more stages than the LP.
    let lp_first = lp.firing_times_s.iter().position(|&t| t > 0.0).unwrap();
    assert!(first_fired >= lp_first, "{first_fired} vs LP {lp_first}");
}

#[test]
fn clone_continues_identically() {
    let p = Parameters::baseline();
    let mut a = Model::new(&p).unwrap();
    a.step(0.0, 30.0 * 86_400.0).unwrap();
    let mut b = a.clone();
    for k in 0..500 {
        let dt = 600.0 + 37.0 * f64::from(k % 11);
        let (ta, tb) = (a.time(), b.time());
        a.step(ta, dt).unwrap();
        b.step(tb, dt).unwrap();
    }
    assert_eq!(a.outputs(), b.outputs());
}

#[test]
fn bad_parameters_and_inputs_are_rejected_with_messages() {
    let bad = [
        (Parameters { stage_count: 0, ..Parameters::baseline() }, "stage.count", "1..=100"),
        (Parameters { thrust: f64::NAN, ..Parameters::baseline() }, "thruster.thrust", "(0, inf)"),
        (Parameters { duty_cycle: 1.5, ..Parameters::baseline() }, "thruster.dutyCycle", "(0, 1]"),
        (
            Parameters { stage_count: 20, ..Parameters::baseline() },
            "spacecraft.initialMass",
            "stage.count",
        ),
    ];
    for (p, name, range) in bad {
        let e = Model::new(&p).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains(name) && msg.contains(range), "{msg}");
    }
    let mut m = Model::new(&Parameters::baseline()).unwrap();
    let e = m.set_inputs(&Inputs { throttle: f64::NAN, ..Inputs::default() }).unwrap_err();
    assert!(matches!(&e, ModelError::Input(r) if r.name == "throttle"), "{e}");
    assert!(m.step(5.0, 1.0).is_err());
    assert!(m.step(0.0, -1.0).is_err());
    assert!(m.step(0.0, f64::INFINITY).is_err());
}

/// Issue 13 (one design): the wire topology and the harness resistance reach the fuse solve.
/// Parallel wires each melt on their own; a series string opens at its first melt, so with two
/// wires one never melts and the model refuses the design instead of reporting a release
/// (thermal-fuse's ideal transient melts two identical series wires in the same instant).
#[test]
fn wire_topology_and_harness_resistance_drive_the_fuse_time() {
    use staging::model::{ModelError, Topology};
    let base = Parameters::baseline();
    assert_eq!(base.wire_topology, Topology::Parallel);
    assert_eq!(base.harness_resistance, 0.0);
    let t_parallel = Model::new(&base).unwrap().fuse_time();

    let series = Parameters { wire_topology: Topology::Series, ..base };
    match Model::new(&series) {
        Err(e @ ModelError::SeriesString { wires: 2 }) => {
            let m = e.to_string();
            assert!(
                m.contains("in series") && m.contains("the first wire to melt opens the circuit"),
                "{m}"
            );
        }
        other => panic!("a 2-wire series string must be refused, got {other:?}"),
    }
    // One wire: series and parallel are the same circuit.
    let one = |topology| Parameters { wires_per_stage: 1, wire_topology: topology, ..base };
    let t1p = Model::new(&one(Topology::Parallel)).unwrap().fuse_time();
    let t1s = Model::new(&one(Topology::Series)).unwrap().fuse_time();
    assert_eq!(t1p, t1s);

    // Harness resistance in series with the wires: less current, slower fusing; too much and
    // nothing melts.
    let slow = Parameters { harness_resistance: 0.05, ..base };
    let t_slow = Model::new(&slow).unwrap().fuse_time();
    assert!(t_slow > t_parallel, "harness 0.05 Ohm: {t_slow} s vs {t_parallel} s");
    let dead = Parameters { harness_resistance: 100.0, ..base };
    assert!(matches!(Model::new(&dead), Err(ModelError::DoesNotFuse { .. })));
    let bad = Parameters { harness_resistance: -1.0, ..base };
    assert!(bad.validate().unwrap_err().to_string().contains("staging.harnessResistance"));
}

/// A saved state restored into a new model continues bit for bit (orbit on, across a staging
/// event and a hold-and-eject decision), and foreign or truncated words are refused.
#[test]
fn saved_state_restores_bit_for_bit() {
    let p =
        Parameters { orbit_enabled: true, policy: Policy::HoldAndEject, ..Parameters::baseline() };
    let mut a = Model::new(&p).unwrap();
    let hour = 3600.0;
    for _ in 0..480 {
        let t = a.time();
        a.step(t, hour).unwrap();
    }
    a.set_inputs(&Inputs { thrust_factor: 0.9, ..Inputs::default() }).unwrap();
    let words = a.save_state();
    let mut b = Model::from_state(&p, &words).unwrap();
    assert_eq!(a.outputs(), b.outputs());
    for _ in 0..48 {
        let t = a.time();
        a.step(t, hour).unwrap();
        b.step(t, hour).unwrap();
        assert_eq!(a.outputs(), b.outputs(), "diverged at t = {t} s");
    }
    assert!(a.outputs().stages_ejected >= 1, "the window must cross a staging");
    assert!(matches!(Model::from_state(&p, &words[..words.len() - 1]), Err(ModelError::State(_))));
    let no_orbit = Parameters { orbit_enabled: false, ..p };
    assert!(Model::from_state(&no_orbit, &words).is_err(), "a state of another model accepted");
}
