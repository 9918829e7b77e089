//! Power, thrust vector, mass properties and ejection events of the time-domain model (issue
//! 23): what a spacecraft simulation couples to.

use staging::analytic::HOUR;
use staging::model::mass::{MassProperties, ejection_kick};
use staging::model::{Inputs, Model, ModelError, Parameters, Pointing, StagingState};

/// Bus power the baseline's thrusters draw at full thrust, W: `F c / (2 eta_t eta_ppu)`.
fn full_demand(p: &Parameters) -> f64 {
    p.thrust * p.duty_cycle * p.exhaust_velocity()
        / (2.0 * p.thruster_efficiency * p.ppu_efficiency)
}

fn at_power(w: f64) -> Inputs {
    Inputs { power_available: w, ..Inputs::default() }
}

/// Runs to the end of the stack in steps of `dt`, returning (time of exhaustion, outputs).
fn run_out(m: &mut Model, dt: f64) -> (f64, staging::model::Outputs) {
    for _ in 0..1_000_000 {
        let t = m.time();
        let r = m.step(t, dt).unwrap();
        if let Some(te) = r.exhausted_time {
            return (te, m.outputs());
        }
    }
    panic!("the stack did not run out");
}

#[test]
fn the_demand_is_jet_power_over_the_efficiencies_and_power_that_covers_it_changes_nothing() {
    let p = Parameters::baseline();
    let demand = full_demand(&p);
    // 0.64 mN x 9806.65 m/s / 2 = 3.14 W of jet power; / (0.5 x 0.92) = 6.82 W at the bus.
    assert!((demand - 6.8220).abs() < 1e-3, "{demand}");
    let mut free = Model::new(&p).unwrap();
    let mut exact = Model::new(&p).unwrap();
    exact.set_inputs(&at_power(demand)).unwrap();
    assert_eq!(exact.outputs().power_demand, demand);
    assert_eq!(free.outputs().power_demand, demand);
    let (tf, of) = run_out(&mut free, 50.0 * HOUR);
    let (te, oe) = run_out(&mut exact, 50.0 * HOUR);
    assert_eq!((tf, of.delta_v, of.mass), (te, oe.delta_v, oe.mass));
}

#[test]
fn half_the_power_halves_the_thrust_and_keeps_each_stages_impulse() {
    let p = Parameters { stage_count: 2, initial_mass: 1.0, ..Parameters::baseline() };
    let demand = full_demand(&p);
    let mut full = Model::new(&p).unwrap();
    let mut half = Model::new(&p).unwrap();
    half.set_inputs(&at_power(demand / 2.0)).unwrap();
    let o = half.outputs();
    assert!((o.thrust - p.thrust / 2.0).abs() < 1e-18);
    assert_eq!(o.power_demand, demand / 2.0);
    // The thrusters run half the time: stage 1 ends after twice its lifetime.
    let r = half.step(0.0, 2.0 * p.lifetime + 1.0).unwrap();
    assert!(r.events >= 1);
    assert!((half.stage_firing_times()[0] - p.lifetime).abs() < 1e-6);
    assert_ne!(half.outputs().staging_state, StagingState::Firing);
    let (_, of) = run_out(&mut full, 50.0 * HOUR);
    let (_, oh) = run_out(&mut half, 50.0 * HOUR);
    assert!(
        (of.delta_v - oh.delta_v).abs() <= 1e-9 * of.delta_v,
        "{} vs {}",
        of.delta_v,
        oh.delta_v
    );
    assert!((of.mass - oh.mass).abs() <= 1e-12);
}

#[test]
fn the_charger_takes_what_power_there_is_and_waits_without_it() {
    let p = Parameters::baseline();
    let reference = Model::new(&p).unwrap();
    let from_empty = reference.circuit().charge_time_from_empty;
    let mut m = Model::new(&p).unwrap();
    m.set_inputs(&Inputs { eject_command: true, ..Inputs::default() }).unwrap();
    assert_eq!(m.outputs().staging_state, StagingState::Charging);
    assert_eq!(m.outputs().power_demand, p.charge_power);
    // No power: the charge waits, the voltage stays.
    m.set_inputs(&Inputs { eject_command: true, power_available: 0.0, ..Inputs::default() })
        .unwrap();
    m.step(0.0, 10.0 * HOUR).unwrap();
    let o = m.outputs();
    assert_eq!(
        (o.staging_state, o.capacitor_voltage, o.power_demand),
        (StagingState::Charging, 0.0, 0.0)
    );
    // A quarter of the charger's power for half the charge at full power: an eighth is in.
    let quarter =
        Inputs { eject_command: true, power_available: p.charge_power / 4.0, ..Inputs::default() };
    m.set_inputs(&quarter).unwrap();
    let t = m.time();
    m.step(t, from_empty / 2.0).unwrap();
    let v = m.outputs().capacitor_voltage;
    let expected = p.charge_voltage * (1.0f64 / 8.0).sqrt();
    assert!((v - expected).abs() < 1e-9 * expected, "{v} vs {expected}");
    // The rest at full power: 7/8 of the full-power charge time.
    m.set_inputs(&Inputs { eject_command: true, ..Inputs::default() }).unwrap();
    let t = m.time();
    m.step(t, 0.875 * from_empty * (1.0 - 1e-9)).unwrap();
    assert_eq!(m.outputs().staging_state, StagingState::Charging);
    let t = m.time();
    m.step(t, 1e-6 * from_empty).unwrap();
    assert_eq!(m.outputs().staging_state, StagingState::Fusing);
    assert_eq!(m.outputs().capacitor_voltage, p.charge_voltage);
}

#[test]
fn a_saved_state_with_limited_power_mid_charge_resumes_bit_for_bit() {
    let p = Parameters { orbit_enabled: true, ..Parameters::baseline() };
    let mut a = Model::new(&p).unwrap();
    a.step(0.0, 100.0 * HOUR).unwrap();
    a.set_inputs(&Inputs { eject_command: true, power_available: 0.02, ..Inputs::default() })
        .unwrap();
    a.step(a.time(), 600.0).unwrap();
    let words = a.save_state();
    let mut b = Model::from_state(&p, &words).unwrap();
    assert_eq!(b.outputs().staging_state, StagingState::Charging);
    // The power changes after the restore: the charge goes on from what both delivered.
    for (k, w) in [0.005, 0.0, 1.0].into_iter().cycle().take(60).enumerate() {
        let inputs = Inputs { eject_command: true, power_available: w, ..Inputs::default() };
        a.set_inputs(&inputs).unwrap();
        b.set_inputs(&inputs).unwrap();
        let t = a.time();
        let dt = 600.0 + 60.0 * k as f64;
        a.step(t, dt).unwrap();
        b.step(t, dt).unwrap();
        assert_eq!(
            a.outputs().capacitor_voltage.to_bits(),
            b.outputs().capacitor_voltage.to_bits()
        );
    }
    assert_eq!(format!("{:?}", a.outputs()), format!("{:?}", b.outputs()));
    assert_eq!(a.outputs().staging_state, StagingState::Firing);
}

#[test]
fn power_drawn_never_exceeds_power_available_and_the_energy_books_close() {
    // A square-wave supply: 4 W (below the thrusters' 6.8 W) for 10 h, nothing for 2 h.
    let p = Parameters { orbit_enabled: true, ..Parameters::baseline() };
    let mut m = Model::new(&p).unwrap();
    let (mut drawn, mut given) = (0.0, 0.0);
    let dt = 1800.0;
    for k in 0..(200 * 24 * 2) {
        let w = if k % 24 < 20 { 4.0 } else { 0.0 };
        m.set_inputs(&at_power(w)).unwrap();
        let o = m.outputs();
        assert!(o.power_demand <= w, "drew {} W of {w} W", o.power_demand);
        // The step-start power times the step: off by what changes at the events inside a step.
        drawn += o.power_demand * dt;
        given += w * dt;
        let t = m.time();
        m.step(t, dt).unwrap();
    }
    assert!(drawn <= given && drawn > 0.5 * given, "drew {drawn} J of {given} J");
    // The model's own integral is exact between events; the step sum differs by the events'
    // share (a stage's end, a charge's start and end inside a step), which is small.
    let e = m.outputs().power_energy;
    assert!(e <= given, "drew {e} J of {given} J");
    assert!((e - drawn).abs() <= 1e-3 * drawn, "energyDrawn {e} J, summed {drawn} J");
}

#[test]
fn the_thrust_vector_follows_the_pointing_law() {
    for pointing in [Pointing::Angular, Pointing::Velocity] {
        let p =
            Parameters { orbit_enabled: true, orbit_pointing: pointing, ..Parameters::baseline() };
        let mut m = Model::new(&p).unwrap();
        m.step(0.0, 300.0 * HOUR).unwrap();
        let o = m.outputs();
        let f = o.thrust_radial.hypot(o.thrust_tangential);
        assert!((f - o.thrust).abs() <= 1e-12 * o.thrust);
        assert_eq!(o.thrust_body_z, -o.thrust);
        match pointing {
            Pointing::Angular => assert_eq!(o.thrust_radial, 0.0),
            Pointing::Velocity => {
                // Along v: the radial share is v_r / |v|.
                let v = o.orbit_vr.hypot(o.orbit_vtheta);
                assert!((o.thrust_radial / o.thrust - o.orbit_vr / v).abs() < 1e-12);
                assert!(o.thrust_radial != 0.0);
            }
        }
    }
}

#[test]
fn mass_properties_follow_the_mass_and_the_ejections() {
    let p = Parameters::baseline();
    let mut m = Model::new(&p).unwrap();
    let mut last = m.outputs();
    assert_eq!((last.ejection_time, last.ejection_bus_delta_v), (0.0, 0.0));
    let full = MassProperties::of(&p, p.stage_count, p.stage_fuel_mass);
    assert!((last.center_of_mass_z - full.center_of_mass_z).abs() < 1e-15);
    let mut releases = 0;
    for _ in 0..400 {
        let t = m.time();
        let r = m.step(t, 12.0 * HOUR).unwrap();
        let o = m.outputs();
        // The boxes hold the model's mass: the centre of mass moves towards the bus as fuel
        // burns and stages leave.
        let props = MassProperties::of(&p, p.stage_count - o.stages_ejected, {
            let unfired = p.stage_count.saturating_sub(o.stages_ejected + 1);
            (o.fuel_mass - f64::from(unfired) * p.stage_fuel_mass).max(0.0)
        });
        assert!((props.mass - o.mass).abs() < 1e-12, "{} vs {}", props.mass, o.mass);
        assert!(o.center_of_mass_z <= last.center_of_mass_z + 1e-15);
        if r.stages_released > 0 {
            releases += r.stages_released;
            assert_eq!(Some(o.ejection_time), r.last_release_time);
            // The kick of the last release: the stage left dry (fire to lifetime empties it)
            // from the rest as it was then (the next stage may have fired since).
            let attached = p.stage_count - o.stages_ejected;
            let at_release = MassProperties::of(&p, attached, p.stage_fuel_mass);
            let rest = o.mass + o.stage_firing_time * o.mass_flow / p.duty_cycle;
            assert!((rest - at_release.mass).abs() < 1e-12);
            let (dv, rate) = ejection_kick(&p, p.stage_dry_mass, rest, at_release.inertia[0]);
            assert!((o.ejection_bus_delta_v - dv).abs() <= 1e-12 * dv, "{o:?}");
            assert!((o.ejection_bus_tip_off_rate - rate).abs() <= 1e-12 * rate);
            assert!(
                o.ejection_bus_delta_v > last.ejection_bus_delta_v,
                "lighter stacks kick harder"
            );
        }
        if o.staging_state == StagingState::Exhausted {
            break;
        }
        last = o;
    }
    assert_eq!(releases, p.stage_count);
}

#[test]
fn the_model_refuses_what_the_scenario_refuses() {
    let low = Parameters { orbit_initial_radius: 6_400e3, ..Parameters::baseline() };
    let e = Model::new(&low).unwrap_err();
    assert!(
        matches!(&e, ModelError::Parameter(r) if r.name == "orbit.initialRadius")
            && e.to_string().contains("6478137 m"),
        "{e}"
    );
    let many = Parameters { stage_count: 101, initial_mass: 100.0, ..Parameters::baseline() };
    let e = Model::new(&many).unwrap_err();
    assert!(e.to_string().contains("stage.count") && e.to_string().contains("1..=100"), "{e}");
    let bad = at_power(f64::NAN);
    let mut m = Model::new(&Parameters::baseline()).unwrap();
    let e = m.set_inputs(&bad).unwrap_err();
    assert!(e.to_string().contains("power.available"), "{e}");
}
