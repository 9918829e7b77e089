//! The packaged FMU (target/fmu/StagedPropulsion.fmu) imported with the `fmi` crate, as a Rust
//! simulation master would: it unpacks the archive, loads `binaries/linux64/StagedPropulsion.so`,
//! finds every variable by name in the archive's modelDescription.xml and drives the
//! Co-Simulation interface. Built by `cargo xtask fmu` (which `cargo xtask test` runs first).

mod support;

use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiInstance, FmiStatus};
use staging::exact::{FuelModel, delta_v};
use staging::model::Parameters;
use std::sync::Mutex;
use support::{import, integer, reals, start, vrs};

use staging::constants::DAY;
/// `stagingState` enumeration value of "exhausted" (no stage left).
const EXHAUSTED: i32 = 4;

/// The FMU's messages, which fmi's logger callback forwards to the `log` facade:
/// (instance name, level, message).
static MESSAGES: Mutex<Vec<(String, log::Level, String)>> = Mutex::new(Vec::new());

struct Capture;
impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        if r.module_path() == Some("logger") {
            let mut m = MESSAGES.lock().unwrap_or_else(|e| e.into_inner());
            m.push((r.target().to_string(), r.level(), r.args().to_string()));
        }
    }
    fn flush(&self) {}
}
static CAPTURE: Capture = Capture;

fn messages_of(instance: &str) -> Vec<String> {
    let m = MESSAGES.lock().unwrap_or_else(|e| e.into_inner());
    m.iter().filter(|(i, ..)| i == instance).map(|(_, _, s)| s.clone()).collect()
}

/// Orbit off, one-day steps until no stage is left: the FMU's Delta-V is the exact staged Delta-V
/// (rocket equation per stage with dry mass and fuel dropped, `staging::exact`), every stage fired
/// for its lifetime, the mass left is the bus.
#[test]
fn fires_every_stage_to_the_exact_staged_delta_v() {
    let fmu = import();
    let mut inst = start(&fmu, "exhaust", &[("orbit.enabled", 0.0)]);
    let out = vrs(&fmu, &["deltaV", "mass", "totalFiringTime", "fuelMass"]);
    let state = support::var(&fmu, "stagingState").0;
    let ejected = support::var(&fmu, "stagesEjected").0;
    let mut t = 0.0;
    while integer(&mut inst, state) != EXHAUSTED {
        assert!(t < 400.0 * DAY, "still firing after 400 days");
        inst.do_step(t, DAY, true).expect("fmi2DoStep");
        t += DAY;
    }
    let p = Parameters::baseline();
    let exact = delta_v(&p.stack(), FuelModel::Loaded).expect("exact Delta-V");
    let v = reals(&mut inst, &out);
    assert!((v[0] - exact).abs() <= 1e-9 * exact, "deltaV {} vs exact {exact} m/s", v[0]);
    let n = f64::from(p.stage_count);
    let bus = p.initial_mass - n * (p.stage_dry_mass + p.stage_fuel_mass);
    assert!((v[1] - bus).abs() <= 1e-12 * p.initial_mass, "mass {} vs bus {bus} kg", v[1]);
    assert!((v[2] - n * p.lifetime).abs() <= 1e-9 * n * p.lifetime, "firing time {} s", v[2]);
    assert_eq!(v[3], 0.0, "no fuel left on board");
    assert_eq!(integer(&mut inst, ejected), p.stage_count as i32);
    FmiInstance::terminate(&mut inst).expect("fmi2Terminate");
}

/// A state taken mid-mission, serialized to bytes and deserialized into a second instance, runs
/// on bit for bit like the original (orbit on, hourly steps across a staging event).
#[test]
fn serialized_state_resumes_bit_for_bit_in_another_instance() {
    let fmu = import();
    let out = vrs(
        &fmu,
        &[
            "deltaV",
            "mass",
            "orbit.r",
            "orbit.theta",
            "orbit.vr",
            "orbit.vtheta",
            "capacitorVoltage",
        ],
    );
    let mut a = start(&fmu, "original", &[]);
    let hour = 3600.0;
    let mut t = 0.0;
    // 20 days plus a bit: the first stage (500 h) is still firing.
    while t < 500.0 * hour - 7.0 * hour {
        a.do_step(t, hour, true).expect("step");
        t += hour;
    }
    let saved = a.get_fmu_state().expect("fmi2GetFMUstate");
    let bytes = a.serialize_fmu_state(&saved).expect("fmi2SerializeFMUstate");
    let t_saved = t;
    let run_on = |inst: &mut fmi::fmi2::instance::InstanceCS, t0: f64| {
        let mut t = t0;
        let mut trace = Vec::new();
        for _ in 0..48 {
            inst.do_step(t, hour, true).expect("step");
            t += hour;
            trace.push(reals(inst, &out));
        }
        trace
    };
    let first = run_on(&mut a, t_saved);
    let mut b = start(&fmu, "restored", &[("thruster.thrust", 1e-3)]);
    let state = b.deserialize_fmu_state(&bytes).expect("fmi2DeSerializeFMUstate");
    b.set_fmu_state(&state).ok().expect("fmi2SetFMUstate");
    let second = run_on(&mut b, t_saved);
    assert_eq!(first, second, "the restored instance must continue exactly as the original");
    // The window crosses the first staging: the capacitor was charged and discharged.
    assert!(first.iter().any(|row| row[6] > 0.0), "no staging inside the window");
    // Garbage is rejected, not read.
    let mut junk = bytes.clone();
    junk[0] ^= 0xff;
    assert!(b.deserialize_fmu_state(&junk).is_err(), "corrupted state bytes accepted");
}

/// Misuse through the importer returns errors, and the message names the variable, the value and
/// the accepted range. An error moves the instance to the standard's error state (further steps are
/// refused); `fmi2Reset` brings it back and it runs normally.
#[test]
fn bad_inputs_are_errors_with_messages() {
    log::set_logger(&CAPTURE).ok();
    log::set_max_level(log::LevelFilter::Trace);
    let fmu = import();
    let mut inst = fmu.instantiate_cs("misuse", false, true).expect("fmi2Instantiate");
    let recover = |inst: &mut fmi::fmi2::instance::InstanceCS| {
        assert!(inst.do_step(0.0, 60.0, true).is_err(), "a step in the error state accepted");
        Common::reset(inst).expect("fmi2Reset");
        FmiInstance::enter_initialization_mode(inst, None, 0.0, None).expect("initialization");
        FmiInstance::exit_initialization_mode(inst).expect("exit initialization");
    };
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).expect("initialization");
    let (mass_vr, _) = support::var(&fmu, "spacecraft.initialMass");
    assert!(inst.set_real(&[mass_vr], &[-4.0]).is_err(), "negative mass accepted");
    assert!(FmiInstance::exit_initialization_mode(&mut inst).is_err(), "error state left");
    Common::reset(&mut inst).expect("fmi2Reset");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).expect("initialization");
    FmiInstance::exit_initialization_mode(&mut inst).expect("exit initialization");
    let (tf, _) = support::var(&fmu, "thrustFactor");
    assert!(inst.set_real(&[tf], &[f64::NAN]).is_err(), "NaN thrustFactor accepted");
    recover(&mut inst);
    assert!(inst.set_real(&[tf], &[1.5]).is_err(), "thrustFactor 1.5 accepted");
    recover(&mut inst);
    assert!(inst.do_step(0.0, -1.0, true).is_err(), "negative step accepted");
    recover(&mut inst);
    assert!(inst.do_step(5.0, 1.0, true).is_err(), "step from the wrong time accepted");
    recover(&mut inst);
    inst.do_step(0.0, 60.0, true).expect("a good step after reset");
    let dv = reals(&mut inst, &vrs(&fmu, &["deltaV"]))[0];
    assert!(dv > 0.0, "no thrust after reset: deltaV {dv}");
    let msgs = messages_of("misuse");
    let has = |needles: &[&str]| msgs.iter().any(|m| needles.iter().all(|n| m.contains(n)));
    assert!(has(&["spacecraft.initialMass", "-4"]), "no message about the mass: {msgs:#?}");
    assert!(has(&["thrustFactor", "NaN", "not finite"]), "no message about NaN: {msgs:#?}");
    assert!(has(&["thrustFactor", "1.5", "[0, 1]"]), "no message about the range: {msgs:#?}");
}
