//! The FMU's ejection parameters from the mechanism analysis (issue 23): the documented baseline
//! values are the default scenario's, and the FMU's momentum-conservation kick reproduces
//! MuJoCo's bus velocity change for the first ejection and, from the first ejection's energy,
//! for the last one (a lighter stack, the same springs) and for the spent stage the model really
//! releases (its tank empty under fire-to-lifetime, where the mechanism analysis ejects it full).

use review::Design;
use review::analysis::eject::{EjectOptions, eject, fmu_ejection};
use review::analysis::study::{StudyOptions, study};
use staging::model::mass::{MassProperties, ejection_kick};
use staging::model::{Parameters, params};

fn nominal(d: &Design, stages: Vec<usize>) -> review::analysis::eject::Eject {
    let o = EjectOptions {
        stages,
        cross_check: false,
        span: mechanism::Span::Separation,
        ..EjectOptions::default()
    };
    eject(d, &o).unwrap()
}

fn norm(v: [f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

#[test]
fn baseline_ejection_parameters_are_the_default_scenarios() {
    let d = Design::default_design();
    let s = study(&d, &StudyOptions::default(), &|_| {}).unwrap();
    let e = fmu_ejection(&d, &nominal(&d, vec![1]), &s.result).unwrap();
    eprintln!("{e:?}");
    let b = Parameters::baseline();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * b.abs();
    assert!(
        close(b.separation_energy, e.separation_energy_j),
        "BASELINE_SEPARATION_ENERGY_J = {} but the default scenario's ejection gives {} J",
        params::BASELINE_SEPARATION_ENERGY_J,
        e.separation_energy_j
    );
    assert!(
        close(b.angular_impulse, e.angular_impulse_n_m_s),
        "BASELINE_ANGULAR_IMPULSE_N_M_S = {} but the default scenario's study gives {} N m s",
        params::BASELINE_ANGULAR_IMPULSE_N_M_S,
        e.angular_impulse_n_m_s
    );
    // The model's geometry is the default design's.
    let p = d.model_parameters();
    assert_eq!(
        [p.base_side, p.bus_height, p.stage_height],
        [b.base_side, b.bus_height, b.stage_height]
    );
}

#[test]
fn the_fmu_kick_matches_mujoco_for_the_first_and_the_last_ejection() {
    let d = Design::default_design();
    let n = d.stack().count as usize;
    let run = nominal(&d, vec![1, n]);
    let s = study(&d, &StudyOptions { runs: 16, ..StudyOptions::default() }, &|_| {}).unwrap();
    let e = fmu_ejection(&d, &run, &s.result).unwrap();
    let p = Parameters { separation_energy: e.separation_energy_j, ..d.model_parameters() };
    let wet = d.stack().stage_wet_mass_kg;
    for ej in &run.ejections {
        // The mechanism ejects wet stages from the rest of the stack (bus + inner stages).
        let inner = (n - ej.stage) as u32;
        let rest = d.spacecraft().initial_mass_kg - (ej.stage as f64) * wet;
        let lateral = MassProperties::of(&p, inner, p.stage_fuel_mass).inertia[0];
        let (dv, _) = ejection_kick(&p, wet, rest, lateral);
        let mujoco = norm(ej.result.bus_delta_v_m_s);
        // Momentum is conserved exactly; the springs give the relative motion their energy
        // whatever the masses, to what the contact phase leaves in them (5e-6 measured for the
        // last stage): 1e-4 between stacks.
        let tol = if ej.stage == 1 { 1e-6 } else { 1e-4 };
        eprintln!("stage {}: FMU kick {dv} m/s, MuJoCo {mujoco} m/s", ej.stage);
        assert!(
            (dv - mujoco).abs() <= tol * mujoco,
            "stage {}: FMU kick {dv} m/s, MuJoCo {mujoco} m/s",
            ej.stage
        );
    }
    assert!(e.separation_energy_j > 0.0 && e.rest_lateral_inertia_kg_m2 > 0.0);
}

#[test]
fn the_models_first_release_kicks_the_bus_as_mujoco_ejects_a_spent_stage() {
    let d = Design::default_design();
    let s = study(&d, &StudyOptions { runs: 16, ..StudyOptions::default() }, &|_| {}).unwrap();
    let e = fmu_ejection(&d, &nominal(&d, vec![1]), &s.result).unwrap();
    let p = Parameters {
        separation_energy: e.separation_energy_j,
        angular_impulse: e.angular_impulse_n_m_s,
        ..d.model_parameters()
    };
    // The time-domain model to its first release (fire to lifetime: the tank is empty then).
    let mut m = staging::model::Model::new(&p).unwrap();
    let release = loop {
        let t = m.time();
        let r = m.step(t, 86_400.0).unwrap();
        if r.stages_released > 0 {
            break m.outputs();
        }
    };
    // MuJoCo ejecting that stage: its dry box from the same stack.
    let mut stack = d.stack_design().unwrap();
    stack.stages[0] = mechanism::BoxBody::uniform(p.stage_dry_mass, stack.stages[0].size_m);
    let times = review::analysis::eject::release_times(&d).unwrap().times_s;
    let settings = mechanism::EjectionSettings {
        release_times_s: times,
        duration_s: EjectOptions::default().duration_s,
        sample_every: 0,
        span: mechanism::Span::Separation,
    };
    let r = mechanism::EjectionModel::from_design(&stack, 1, EjectOptions::default().timestep_s)
        .unwrap()
        .run(&settings)
        .unwrap();
    let mujoco = norm(r.bus_delta_v_m_s);
    let fmu = release.ejection_bus_delta_v;
    eprintln!("spent stage 1: FMU kick {fmu} m/s, MuJoCo {mujoco} m/s");
    // 1e-5 measured.
    assert!((fmu - mujoco).abs() <= 1e-4 * mujoco, "FMU {fmu} m/s, MuJoCo {mujoco} m/s");
    assert!(fmu < e.relative_speed_m_s, "the bus moves slower than the stage");
}
