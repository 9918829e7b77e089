//! MJCF generation: golden files, reading names back, errors passed through.

use mechanism::mjcf::{
    DEFAULT_WIRE_STIFFNESS_N_PER_M, EJECTION_TIMESTEP_S, MODAL_TIMESTEP_S, ejection_mjcf,
    modal_mjcf, read_ejection_layout,
};
use mechanism::{EjectionModel, MechanismError, StackDesign};

fn golden(name: &str, text: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/mjcf").join(name);
    if std::env::var_os("STAGESIM_BLESS").is_some() {
        std::fs::write(&path, text).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == text,
        "{} differs from the generator; regenerate with `stagesim mjcf --write` or STAGESIM_BLESS=1",
        path.display()
    );
}

#[test]
fn checked_in_models_are_byte_identical_to_the_generator() {
    let d = StackDesign::default_3u();
    golden("stack_3u.xml", &ejection_mjcf(&d, 1, EJECTION_TIMESTEP_S).unwrap());
    golden(
        "stack_3u_modal.xml",
        &modal_mjcf(&d, DEFAULT_WIRE_STIFFNESS_N_PER_M, MODAL_TIMESTEP_S).unwrap(),
    );
}

#[test]
fn names_are_read_back_and_missing_ones_reported() {
    let d = StackDesign::default_3u();
    let xml = ejection_mjcf(&d, 1, EJECTION_TIMESTEP_S).unwrap();
    let l = read_ejection_layout(&xml, "stack_3u.xml").unwrap();
    assert_eq!(l.stage, 1);
    assert_eq!(l.lower, "stage_2");
    assert_eq!(l.wires, ["wire_1_a", "wire_1_b"]);
    assert_eq!(l.springs.len(), 4);
    assert_eq!(l.plunger_travel_m, 2e-3);
    let edited = xml.replace("name=\"switch_1_upper\"", "name=\"plunger\"");
    match read_ejection_layout(&edited, "edited.xml") {
        Err(MechanismError::MissingElement { file, kind, name, .. }) => {
            assert_eq!(
                (file.as_str(), kind, name.as_str()),
                ("edited.xml", "site", "switch_1_upper")
            );
        }
        other => panic!("expected a missing-site error, got {other:?}"),
    }
    let last = ejection_mjcf(&d, 8, EJECTION_TIMESTEP_S).unwrap();
    assert_eq!(read_ejection_layout(&last, "s8").unwrap().lower, "bus");
}

#[test]
fn mujoco_load_errors_name_the_file() {
    let d = StackDesign::default_3u();
    let xml = ejection_mjcf(&d, 1, EJECTION_TIMESTEP_S)
        .unwrap()
        .replace("body2=\"stage_2\"", "body2=\"nowhere\"");
    let err = EjectionModel::from_mjcf(&xml, "broken.xml").unwrap_err();
    match &err {
        MechanismError::MujocoLoad { file, message } => {
            assert_eq!(file, "broken.xml");
            assert!(message.contains("nowhere"), "{message}");
        }
        other => panic!("expected a MuJoCo load error, got {other:?}"),
    }
}

#[test]
fn bad_design_is_a_typed_error() {
    let mut d = StackDesign::default_3u();
    d.interface.springs[0].preload_compression_m = 0.02;
    let e = ejection_mjcf(&d, 1, EJECTION_TIMESTEP_S).unwrap_err();
    assert!(e.to_string().contains("spring_a.preload_compression_m"), "{e}");
}
