//! The exported C functions called in-process, as an importer's C code calls them, on handles
//! that are not (or no longer) live instances: a freed instance, one freed twice, an FMU state
//! passed as the component. They must be refused with fmi2Error without the handle being read
//! (issue 15 item 9); `stale_handles_are_not_read_under_valgrind` runs the first test under
//! valgrind, which reports any read of freed memory.

use fmu::ffi::{fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status};
use fmu::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
    fmi2GetFMUstate, fmi2Instantiate, fmi2Reset, fmi2SetupExperiment,
};
use std::ffi::CString;
use std::process::Command;

const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// A Co-Simulation instance with no logger.
fn instantiate() -> fmi2Component {
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = CString::new(fmu::xml::guid()).expect("GUID");
    // SAFETY: valid NUL-terminated strings and callbacks that outlive the call (copied inside).
    let c =
        unsafe { fmi2Instantiate(c"abi".as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null(), "fmi2Instantiate");
    c
}

#[test]
fn stale_and_foreign_handles_are_refused() {
    let c = instantiate();
    // SAFETY: the point of the test: every call after the free passes a dead handle, which the
    // FMU must refuse without reading it.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 60.0, 1), OK);
        fmi2FreeInstance(c);
        fmi2FreeInstance(c); // freed twice: a no-op
        assert_eq!(fmi2DoStep(c, 60.0, 60.0, 1), ERROR, "a step on a freed instance");
        assert_eq!(fmi2Reset(c), ERROR, "fmi2Reset on a freed instance");

        // An FMU state is not an instance.
        let d = instantiate();
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(d, &mut state), OK);
        assert_eq!(fmi2Reset(state as fmi2Component), ERROR, "an FMU state as the component");
        fmi2FreeInstance(d);
    }
}

/// Set in the valgrind child run, so it runs the test above and not itself again.
const CHILD: &str = "STAGESIM_ABI_UNDER_VALGRIND";

#[test]
fn stale_handles_are_not_read_under_valgrind() {
    if std::env::var_os(CHILD).is_some() {
        return;
    }
    if Command::new("valgrind").arg("--version").output().is_err() {
        eprintln!(
            "valgrind is not installed: the memcheck run of the stale-handle test is skipped"
        );
        return;
    }
    let exe = std::env::current_exe().expect("test executable");
    let out = Command::new("valgrind")
        .args(["--quiet", "--error-exitcode=99", "--leak-check=no"])
        .arg(exe)
        .args(["--exact", "stale_and_foreign_handles_are_refused", "--test-threads=1"])
        .env(CHILD, "1")
        .output()
        .expect("running valgrind");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "valgrind memcheck found errors ({}):\n{stderr}", out.status);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("1 passed"), "the child ran no test:\n{stdout}");
}
