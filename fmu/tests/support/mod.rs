//! Importer-side helpers shared by the import test and the FMU benchmark: the packaged FMU loaded
//! with the `fmi` crate, value references looked up by name in *its* modelDescription.xml (as a
//! simulator would), and an instance started with parameters.

#![allow(dead_code)] // each user (test, bench) takes what it needs

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::{FmiImport, FmiInstance};
use std::path::PathBuf;

/// The packaged FMU: `$STAGESIM_FMU` (set by `cargo xtask test`) or target/fmu/StagedPropulsion.fmu.
pub fn packaged_fmu() -> PathBuf {
    let path = std::env::var_os("STAGESIM_FMU").map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/StagedPropulsion.fmu")
    });
    assert!(
        path.is_file(),
        "packaged FMU {} is missing: run `cargo xtask fmu` (or `cargo xtask test`)",
        path.display()
    );
    path
}

/// The packaged FMU imported (unpacked into a temporary folder), checked to be the current build
/// of this crate: its GUID must be the variable table's.
pub fn import() -> Fmi2Import {
    let path = packaged_fmu();
    let import: Fmi2Import = fmi::import::from_path(&path)
        .unwrap_or_else(|e| panic!("importing {}: {e}", path.display()));
    assert_eq!(
        import.model_description().guid,
        fmu::xml::guid(),
        "{} is stale (its GUID is not this crate's variable table): run `cargo xtask fmu`",
        path.display()
    );
    import
}

/// Value reference and type of the variable `name` in the imported modelDescription.xml.
pub fn var(import: &Fmi2Import, name: &str) -> (u32, &'static str) {
    let v = import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("the FMU declares no variable {name}"));
    let kind = match v.elem {
        ScalarVariableElement::Real(_) => "Real",
        ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => "Integer",
        ScalarVariableElement::Boolean(_) => "Boolean",
        ScalarVariableElement::String => "String",
    };
    (v.value_reference, kind)
}

/// The value references of `names` (all Real outputs or inputs).
pub fn vrs(import: &Fmi2Import, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| var(import, n).0).collect()
}

/// Sets `name` to `value` through the setter of its type (Boolean: non-zero is true).
pub fn set(inst: &mut InstanceCS, import: &Fmi2Import, name: &str, value: f64) {
    let (vr, kind) = var(import, name);
    let res = match kind {
        "Real" => inst.set_real(&[vr], &[value]),
        "Integer" => inst.set_integer(&[vr], &[value as i32]),
        "Boolean" => inst.set_boolean(&[vr], &[i32::from(value != 0.0)]),
        other => panic!("{name} is a {other}; not settable here"),
    };
    res.unwrap_or_else(|e| panic!("setting {name} = {value}: {e:?}"));
}

/// A Co-Simulation instance in step mode at t = 0, with `params` set during initialization.
pub fn start(import: &Fmi2Import, name: &str, params: &[(&str, f64)]) -> InstanceCS {
    let mut inst = import.instantiate_cs(name, false, false).expect("fmi2Instantiate");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None)
        .expect("setup experiment, enter initialization");
    for (n, v) in params {
        set(&mut inst, import, n, *v);
    }
    FmiInstance::exit_initialization_mode(&mut inst).expect("exit initialization mode");
    inst
}

/// Reads Real variables.
pub fn reals(inst: &mut InstanceCS, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![0.0; vrs.len()];
    inst.get_real(vrs, &mut out).expect("fmi2GetReal");
    out
}

/// Reads one Integer (or enumeration) variable.
pub fn integer(inst: &mut InstanceCS, vr: u32) -> i32 {
    let mut out = [0];
    inst.get_integer(&[vr], &mut out).expect("fmi2GetInteger");
    out[0]
}
