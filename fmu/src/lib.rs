//! # fmu — FMI 2.0 Co-Simulation export of the staged-propulsion model
//!
//! Wraps `staging::model` behind the FMI 2.0 C ABI (`fmi2Instantiate` … `fmi2FreeInstance`, state
//! save/restore and serialization), with the modelDescription.xml generated from the same variable
//! table the code uses.
//!
//! - [`ffi`]: the standard's C types; [`vars`]: the variable table (value references, types,
//!   causality, units, ranges, descriptions, enumerations) and how each variable is read and written;
//! - [`sim`]: parameters, inputs and the model, with the versioned byte form of a state;
//! - [`instance`]: the Co-Simulation state machine; [`log`]: messages to the importer's logger;
//! - [`xml`]: modelDescription.xml and the GUID, both from the table;
//! - [`start`]: start values carried in `resources/` (an FMU packaged for a design);
//!   [`ssp`]: the SSP 1.0 system structure and parameter set that package it.
//!
//! The exported symbols are exactly the FMI 2.0 common and Co-Simulation functions (`fmi2*`);
//! the unsupported optional ones (directional derivatives, input/output derivatives, asynchronous
//! steps) are present and return fmi2Error with the reason in the log. Every export runs inside
//! `catch_unwind`, checks its pointers, and returns fmi2Error with a logged message on misuse.

pub mod doc;
pub mod ffi;
pub mod instance;
pub mod log;
pub mod sim;
pub mod ssp;
pub mod start;
pub mod vars;
pub mod xml;

use ffi::*;
use instance::{Function, Instance, Op, Snapshot, ValueType};
use std::collections::BTreeSet;
use std::ffi::{CStr, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// modelDescription.xml of the packaged FMU: the table, and as default experiment the baseline's
/// GEO escape (stop time = the model's escape time rounded up to a whole day).
///
/// # Errors
/// When the baseline does not escape (a model defect) or the XML cannot be written.
pub fn model_description_xml() -> Result<String, String> {
    let escape = sim::baseline_escape_time()
        .map_err(|e| format!("running the baseline escape: {e}"))?
        .ok_or("the baseline does not escape within ten years")?;
    xml::model_description(default_experiment(escape), &xml::generation_time())
        .map_err(|e| format!("writing modelDescription.xml: {e}"))
}

/// The default experiment ending at `end` s rounded up to a whole day, at the default step.
pub fn default_experiment(end: f64) -> xml::DefaultExperiment {
    let day = staging::constants::DAY;
    xml::DefaultExperiment {
        start: 0.0,
        stop: ((end / day).ceil() * day).max(day),
        step: xml::DEFAULT_STEP_SIZE,
    }
}

/// modelDescription.xml of the FMU packaged for parameters `p` (`stagesim ssp`), with its
/// default experiment: `p` as start values ([`start`]), the design's run to its escape or,
/// without one, to its last release (rounded up to a whole day). `design` says what it holds.
///
/// # Errors
/// When the model refuses `p`, the run ends neither way within ten years, or the XML cannot be
/// written.
pub fn model_description_xml_for(
    p: &staging::model::Parameters,
    design: &str,
) -> Result<(String, xml::DefaultExperiment), String> {
    let (end, _) = sim::run_end(p)
        .map_err(|e| format!("running the design: {e}"))?
        .ok_or("the design neither escapes nor spends its stack within ten years")?;
    let experiment = default_experiment(end);
    let provenance = xml::Provenance { generated: xml::generation_time(), design: design.into() };
    let text = xml::model_description_for(p, experiment, &provenance)
        .map_err(|e| format!("writing modelDescription.xml: {e}"))?;
    Ok((text, experiment))
}

/// Addresses of the live instances: inserted by [`fmi2Instantiate`], removed by
/// [`fmi2FreeInstance`]. Every call looks its handle up here before dereferencing it, so a stale
/// handle (after fmi2FreeInstance, or freed twice) or a foreign pointer (an FMU state passed as
/// the component) is refused without touching memory that may have been freed. A `BTreeSet` has a
/// `const` constructor (no lazy initialisation) and a lookup among a few instances costs
/// nanoseconds; the lock is held for the lookup only, not during the call.
static LIVE: Mutex<BTreeSet<usize>> = Mutex::new(BTreeSet::new());

/// The handle most recently found live, or 0: set under [`LIVE`]'s lock when a lookup finds a
/// handle, cleared under it when that handle is freed. While it equals a handle, that handle is
/// live, so the check a master pays on every call to the instance it steps is one atomic load
/// instead of a lock and a set lookup (which added a tenth to a short fmi2DoStep).
static LAST_LIVE: AtomicUsize = AtomicUsize::new(0);

/// The live-instance registry, also after a panic elsewhere poisoned its lock (the set itself is
/// never left half-updated: insert and remove are single operations).
fn live() -> std::sync::MutexGuard<'static, BTreeSet<usize>> {
    LIVE.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Whether `c` is a live instance handle (see [`LIVE`] and [`LAST_LIVE`]). Never reads `*c`.
fn is_live(c: fmi2Component) -> bool {
    let c = c as usize;
    if c != 0 && LAST_LIVE.load(Ordering::Acquire) == c {
        return true;
    }
    let set = live();
    let ok = set.contains(&c);
    if ok {
        LAST_LIVE.store(c, Ordering::Release);
    }
    ok
}

/// Runs `f` on the instance behind `c` once the state table allows `function` in the instance's
/// state ([`Instance::enter`]), with panics caught and turned into a logged fmi2Error. A handle
/// that is not a live instance gets fmi2Error without being read (there is no logger to tell).
///
/// # Safety
/// `c` must be NULL or a pointer returned by [`fmi2Instantiate`]; a freed one is refused.
unsafe fn with(
    c: fmi2Component,
    function: Function,
    f: impl FnOnce(&mut Instance) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() || !is_live(c) {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: `c` is in the registry, so it is a Box<Instance> from fmi2Instantiate not yet
    // freed; the standard forbids concurrent calls on one instance, so nothing frees it meanwhile.
    let inst = unsafe { &mut *(c as *mut Instance) };
    let name = function.name();
    inst.trace(name);
    match catch_unwind(AssertUnwindSafe(|| match inst.enter(function) {
        Ok(()) => f(&mut *inst),
        Err(m) => inst.fail(name, &m),
    })) {
        Ok(status) => status,
        Err(_) => {
            catch_unwind(AssertUnwindSafe(|| inst.fail(name, "internal error (panic caught)")))
                .unwrap_or(fmi2Status::fmi2Error)
        }
    }
}

/// `&[T]` of `n` elements at `p`; NULL is accepted only for `n == 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid elements.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Op<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with {n} element(s)"));
    }
    // SAFETY: non-NULL and, by the FMI contract, `n` elements long.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `&mut [T]` version of [`slice`].
///
/// # Safety
/// A non-NULL `p` must point to `n` writable elements.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Op<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with {n} element(s)"));
    }
    // SAFETY: as above, writable by the FMI contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string argument as Rust text (lossy), or an error naming it when NULL.
///
/// # Safety
/// A non-NULL `p` must be NUL-terminated.
unsafe fn text(p: fmi2String, what: &str) -> Op<String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-NULL and NUL-terminated by the FMI contract.
    Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

// ------------------------------------------------------------------------------------------------
// Common functions
// ------------------------------------------------------------------------------------------------

/// `fmi2GetTypesPlatform`: `"default"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> fmi2String {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`: switches categories on or off; with none named, on means errors,
/// warnings and `logEvents` (`logCalls`, a message per call, only when named).
///
/// # Safety
/// FMI contract: `c` from fmi2Instantiate; `categories` holds `n` C strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = Function::SetDebugLogging;
    // SAFETY: FMI contract on every pointer.
    unsafe {
        with(c, f, |inst| {
            let r = (|| {
                let list = slice(categories, n, "categories")?;
                let names =
                    list.iter().map(|p| text(*p, "category")).collect::<Op<Vec<String>>>()?;
                inst.set_debug_logging(logging_on != FMI2_FALSE, &names)
            })();
            inst.finish(f.name(), r)
        })
    }
}

/// `fmi2Instantiate`: a Co-Simulation instance with the FMU's start values (the defaults, or
/// `resources/start-values.txt` when the FMU carries it: [`start`]), or NULL (with a logged
/// reason) for a wrong type or GUID, a NULL or empty name, or NULL callbacks.
///
/// # Safety
/// FMI contract: strings NUL-terminated or NULL, `functions` NULL or valid for the instance's life.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL and valid by the FMI contract; copied (it is a plain struct).
        let cb = unsafe { *functions };
        // SAFETY: FMI contract on the string arguments.
        let name = unsafe { text(instance_name, "instanceName") }.unwrap_or_default();
        let logger = log::Logger::new(cb.logger, cb.componentEnvironment, &name);
        let fail = |m: String| {
            logger.error(&format!("fmi2Instantiate: {m}"));
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        if fmu_type != fmi2Type::fmi2CoSimulation as c_int {
            return fail(format!(
                "fmuType = {fmu_type}: this FMU supports only Co-Simulation (fmi2CoSimulation = 1)"
            ));
        }
        // SAFETY: FMI contract.
        let guid = match unsafe { text(fmu_guid, "fmuGUID") } {
            Ok(g) => g,
            Err(m) => return fail(m),
        };
        // An FMU packaged for a design carries its start values in resources/ (`start`).
        // SAFETY: FMI contract (NULL is accepted: no resources).
        let location = unsafe { text(fmu_resource_location, "fmuResourceLocation") }.ok();
        let starts = match start::load(location.as_deref()) {
            Ok(s) => s,
            Err(m) => return fail(m),
        };
        let ours = starts.as_ref().map_or_else(xml::guid, xml::guid_for);
        if guid != ours {
            // Say where the start values came from: a packaged design's FMU whose resources
            // were not found falls back to the defaults and their GUID.
            let source = match (&starts, location.as_deref()) {
                (Some(_), Some(l)) => format!("the start values in {l}/{}", start::FILE),
                (None, Some(l)) => format!(
                    "the built-in defaults (no resources/{} at fmuResourceLocation {l})",
                    start::FILE
                ),
                (None, None) => "the built-in defaults (fmuResourceLocation is NULL)".into(),
                (Some(_), None) => "the loaded start values".into(),
            };
            return fail(format!(
                "fmuGUID = {guid} does not match this FMU's GUID {ours}, computed from {source}"
            ));
        }
        let mut inst = Instance::new(logger, starts.unwrap_or_else(vars::default_parameters));
        if logging_on != FMI2_FALSE {
            let _ = inst.set_debug_logging(true, &[]);
        }
        let c = Box::into_raw(Box::new(inst));
        live().insert(c as usize);
        c as fmi2Component
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it handed out. NULL, and a handle
/// that is not a live instance (already freed, or foreign), are no-ops: the handle is looked up in
/// the registry, never read.
///
/// # Safety
/// `c` NULL or from fmi2Instantiate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    {
        let mut set = live();
        if c.is_null() || !set.remove(&(c as usize)) {
            return;
        }
        // Under the lock, so no lookup can re-cache the handle between removal and clearing.
        let _ = LAST_LIVE.compare_exchange(c as usize, 0, Ordering::AcqRel, Ordering::Relaxed);
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` was in the registry (a live Box<Instance> from fmi2Instantiate) and has
        // just been removed from it under the lock, so this is its one and only free.
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    }));
}

/// `fmi2SetupExperiment`: the start time, and the stop time when `stop_time_defined` (steps past
/// it are then refused). The tolerance is not needed: every event is resolved exactly.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let f = Function::SetupExperiment;
    let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = i.setup_experiment(start_time, stop);
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    let f = Function::EnterInitializationMode;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = i.enter_initialization();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2ExitInitializationMode`: validates the parameters (ranges and combination) and builds the
/// model.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    let f = Function::ExitInitializationMode;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = i.exit_initialization();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    let f = Function::Terminate;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = i.terminate();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2Reset`: back to the instantiated state with the start values and default inputs.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with(c, Function::Reset, |i| {
            i.reset();
            fmi2Status::fmi2OK
        })
    }
}

/// Shared body of the three numeric getters.
///
/// # Safety
/// FMI contract on `vr` (`nvr` elements).
unsafe fn get_values<T: Copy>(
    c: fmi2Component,
    f: Function,
    ty: ValueType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: impl Fn(f64) -> T,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = (|| {
                let vrs = slice(vr, nvr, "vr")?;
                let out = slice_mut(value, nvr, "value")?;
                let mut buf = [0.0f64; 64];
                for (chunk_vr, chunk_out) in vrs.chunks(64).zip(out.chunks_mut(64)) {
                    let b = &mut buf[..chunk_vr.len()];
                    i.get(ty, chunk_vr, b)?;
                    for (o, x) in chunk_out.iter_mut().zip(b.iter()) {
                        *o = convert(*x);
                    }
                }
                Ok(())
            })();
            i.finish(f.name(), r)
        })
    }
}

/// Shared body of the three numeric setters.
///
/// # Safety
/// FMI contract on `vr` and `value` (`nvr` elements).
unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    f: Function,
    ty: ValueType,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> f64,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = (|| {
                let vrs = slice(vr, nvr, "vr")?;
                let vals = slice(value, nvr, "value")?;
                let mut buf = [0.0f64; 64];
                for (chunk_vr, chunk_val) in vrs.chunks(64).zip(vals.chunks(64)) {
                    let b = &mut buf[..chunk_vr.len()];
                    for (o, x) in b.iter_mut().zip(chunk_val) {
                        *o = convert(*x);
                    }
                    i.set(ty, chunk_vr, b)?;
                }
                Ok(())
            })();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { get_values(c, Function::GetReal, ValueType::Real, vr, nvr, value, |x| x) }
}

/// `fmi2GetInteger` (Integer and Enumeration variables).
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        get_values(c, Function::GetInteger, ValueType::Integer, vr, nvr, value, |x| {
            x as fmi2Integer
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        get_values(c, Function::GetBoolean, ValueType::Boolean, vr, nvr, value, |x| {
            if x != 0.0 { FMI2_TRUE } else { FMI2_FALSE }
        })
    }
}

/// `fmi2GetString`: the FMU has no String variables, so any value reference is unknown.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { no_strings(c, Function::GetString, vr, nvr) }
}

/// `fmi2SetReal`.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { set_values(c, Function::SetReal, ValueType::Real, vr, nvr, value, |x| x) }
}

/// `fmi2SetInteger` (Integer and Enumeration variables).
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { set_values(c, Function::SetInteger, ValueType::Integer, vr, nvr, value, f64::from) }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        set_values(c, Function::SetBoolean, ValueType::Boolean, vr, nvr, value, |x| {
            if x != FMI2_FALSE { 1.0 } else { 0.0 }
        })
    }
}

/// `fmi2SetString`: the FMU has no String variables, so any value reference is unknown.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { no_strings(c, Function::SetString, vr, nvr) }
}

/// String access: OK for an empty list, otherwise the first value reference is unknown.
///
/// # Safety
/// FMI contract on `vr`.
unsafe fn no_strings(
    c: fmi2Component,
    f: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = slice(vr, nvr, "vr").and_then(|vrs| match vrs.first() {
                None => Ok(()),
                Some(v) => {
                    Err(format!("unknown value reference {v}: this FMU has no String variables"))
                }
            });
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2GetFMUstate`: a full copy of the instance (`*state` NULL: a new one; otherwise that state,
/// which must be one of this instance's, is overwritten).
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    let f = Function::GetFmuState;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = (|| {
                if state.is_null() {
                    return Err("FMUstate pointer is NULL".to_string());
                }
                let p = i.get_state(*state as *mut Snapshot)?;
                *state = p as fmi2FMUstate;
                Ok(())
            })();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2SetFMUstate`: restores a state of this instance (state machine included).
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    let f = Function::SetFmuState;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = i.set_state(state as *mut Snapshot);
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2FreeFMUstate`: frees the state and sets `*state` to NULL.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Function::FreeFmuState;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = (|| {
                if state.is_null() {
                    return Err("FMUstate pointer is NULL".to_string());
                }
                i.free_state(*state as *mut Snapshot)?;
                *state = std::ptr::null_mut();
                Ok(())
            })();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2SerializedFMUstateSize`: bytes [`fmi2SerializeFMUstate`] writes for `state`.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = Function::SerializedFmuStateSize;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = (|| {
                if size.is_null() {
                    return Err("size pointer is NULL".to_string());
                }
                *size = i.serialize(state as *mut Snapshot)?.len();
                Ok(())
            })();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2SerializeFMUstate`: the versioned bytes of `state` (`size` must be the size reported by
/// [`fmi2SerializedFMUstateSize`]).
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = Function::SerializeFmuState;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = (|| {
                let data = i.serialize(state as *mut Snapshot)?;
                if data.len() != size {
                    return Err(format!(
                        "size = {size} bytes: the state needs exactly {} bytes (fmi2SerializedFMUstateSize)",
                        data.len()
                    ));
                }
                let out = slice_mut(bytes as *mut u8, size, "serializedState")?;
                out.copy_from_slice(&data);
                Ok(())
            })();
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: a new state from bytes; anything but this FMU's bytes is rejected.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Function::DeSerializeFmuState;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = (|| {
                if state.is_null() {
                    return Err("FMUstate pointer is NULL".to_string());
                }
                let data = slice(bytes as *const u8, size, "serializedState")?;
                let p = i.deserialize(data)?;
                *state = p as fmi2FMUstate;
                Ok(())
            })();
            i.finish(f.name(), r)
        })
    }
}

/// Logs that `function` is not supported, with `why`, and returns fmi2Error.
///
/// # Safety
/// FMI contract on `c`.
unsafe fn unsupported(c: fmi2Component, function: Function, why: &str) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { with(c, function, |i| i.fail(function.name(), &format!("not supported: {why}"))) }
}

/// `fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative = false).
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _v_unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        unsupported(c, Function::GetDirectionalDerivative, "providesDirectionalDerivative is false")
    }
}

// ------------------------------------------------------------------------------------------------
// Co-Simulation functions
// ------------------------------------------------------------------------------------------------

/// `fmi2SetRealInputDerivatives`: not supported (canInterpolateInputs = false; inputs are held).
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        unsupported(
            c,
            Function::SetRealInputDerivatives,
            "canInterpolateInputs is false: inputs are held constant over a step",
        )
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe { unsupported(c, Function::GetRealOutputDerivatives, "maxOutputDerivativeOrder is 0") }
}

/// `fmi2DoStep`: advances from `t` (must be the FMU time) by `h > 0` seconds, resolving every
/// staging event and the escape inside the step.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    let f = Function::DoStep;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = i.do_step(t, h);
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2CancelStep`: not supported (steps are synchronous; canRunAsynchronuously = false).
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        unsupported(
            c,
            Function::CancelStep,
            "canRunAsynchronuously is false: there is no step to cancel",
        )
    }
}

/// `fmi2GetStatus`: no status kind is a fmi2Status here (fmi2DoStepStatus and
/// fmi2PendingStatus exist only for asynchronous steps, and fmi2DoStep never returns fmi2Pending).
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        unsupported(
            c,
            Function::GetStatus,
            &status_message(
                kind,
                "fmi2GetStatus",
                "fmi2DoStep is synchronous and never returns fmi2Pending",
            ),
        )
    }
}

/// The message for a status kind the called `fmi2Get*Status` does not answer: the kind named as
/// passed, and where (if anywhere) it is answered.
fn status_message(kind: fmi2StatusKind, function: &str, why: &str) -> String {
    let answered_by = match kind {
        FMI2_LAST_SUCCESSFUL_TIME => Some("fmi2GetRealStatus"),
        FMI2_TERMINATED => Some("fmi2GetBooleanStatus"),
        _ => None,
    };
    let name = status_kind_name(kind);
    match answered_by {
        Some(other) if other != function => {
            format!("status kind {name}: not a {function} kind, ask {other}")
        }
        _ => format!("status kind {name}: {why}"),
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the FMU time; other kinds are errors.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = Function::GetRealStatus;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = if value.is_null() {
                Err("value pointer is NULL".to_string())
            } else if kind == FMI2_LAST_SUCCESSFUL_TIME {
                *value = i.time();
                Ok(())
            } else {
                Err(status_message(
                    kind,
                    "fmi2GetRealStatus",
                    "only fmi2LastSuccessfulTime is a Real status",
                ))
            };
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2GetIntegerStatus`: FMI 2.0 defines no Integer status kind.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: FMI contract.
    unsafe {
        unsupported(
            c,
            Function::GetIntegerStatus,
            &status_message(kind, "fmi2GetIntegerStatus", "FMI 2.0 defines no Integer status"),
        )
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is false (the FMU never ends a simulation itself);
/// other kinds are errors.
///
/// # Safety
/// FMI contract on every pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let f = Function::GetBooleanStatus;
    // SAFETY: FMI contract.
    unsafe {
        with(c, f, |i| {
            let r = if value.is_null() {
                Err("value pointer is NULL".to_string())
            } else if kind == FMI2_TERMINATED {
                *value = FMI2_FALSE;
                Ok(())
            } else {
                Err(status_message(
                    kind,
                    "fmi2GetBooleanStatus",
                    "only fmi2Terminated is a Boolean status",
                ))
            };
            i.finish(f.name(), r)
        })
    }
}

/// `fmi2GetStringStatus`: not supported (its one kind, fmi2PendingStatus, needs asynchronous
/// steps); the message names the kind actually passed.
///
/// # Safety
/// FMI contract on `c`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    let why = if kind == FMI2_PENDING_STATUS {
        "it needs asynchronous steps, which this FMU does not do"
    } else {
        "only fmi2PendingStatus is a String status, and it needs asynchronous steps"
    };
    // SAFETY: FMI contract.
    unsafe {
        unsupported(c, Function::GetStringStatus, &status_message(kind, "fmi2GetStringStatus", why))
    }
}
