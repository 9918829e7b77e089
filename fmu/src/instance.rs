//! One FMU instance: the FMI 2.0 Co-Simulation state machine (FMI 2.0 section 4.2.4) around a
//! [`Sim`], with every rejected call logged and answered with fmi2Error.
//!
//! States: instantiated -> (fmi2EnterInitializationMode) initialization mode ->
//! (fmi2ExitInitializationMode) step complete -> (fmi2Terminate) terminated; any fmi2Error moves
//! the instance to the error state, from which fmi2Reset, fmi2SetFMUstate or fmi2FreeInstance
//! lead on. Which function may be called in which state is one table, [`Function::allowed`]
//! (the standard's table in section 4.2.4, as the Reference FMUs' state masks), checked in one
//! place, [`Instance::enter`], before any function body runs. Everything an instance owns is
//! inside it; the only process-wide state is the C side's registry of live handles (`lib.rs`).

use crate::ffi::fmi2Status;
use crate::log::{Category, Logger};
use crate::sim::{Sim, SimError, kind_matches};
use crate::vars::{self, Causality, Kind};
use staging::model::Parameters;

/// The state-machine states of the standard's Co-Simulation interface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Initialized; fmi2DoStep may be called.
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
    /// After any call that returned fmi2Error.
    Error,
}

impl State {
    /// Name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initialization mode",
            State::StepComplete => "step complete",
            State::Terminated => "terminated",
            State::Error => "error",
        }
    }

    fn tag(self) -> u8 {
        self as u8
    }

    fn from_tag(tag: u8) -> Option<State> {
        STATES.into_iter().find(|s| s.tag() == tag)
    }
}

impl State {
    /// The state as a bit of a [`Function::allowed`] mask.
    const fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

const INSTANTIATED: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const STEP_COMPLETE: u8 = State::StepComplete.bit();
const TERMINATED: u8 = State::Terminated.bit();
const ERROR: u8 = State::Error.bit();
/// Every state of an instance (the standard allows these functions anywhere but in "fatal").
const ANY: u8 = INSTANTIATED | INIT | STEP_COMPLETE | TERMINATED | ERROR;

/// Every state, in tag order.
pub const STATES: [State; 5] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
];

/// The FMI functions that act on an instance, for the state table; each C export names its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2FreeInstance`.
    FreeInstance,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetReal`.
    GetReal,
    /// `fmi2GetInteger`.
    GetInteger,
    /// `fmi2GetBoolean`.
    GetBoolean,
    /// `fmi2GetString`.
    GetString,
    /// `fmi2SetReal`.
    SetReal,
    /// `fmi2SetInteger`.
    SetInteger,
    /// `fmi2SetBoolean`.
    SetBoolean,
    /// `fmi2SetString`.
    SetString,
    /// `fmi2GetFMUstate`.
    GetFmuState,
    /// `fmi2SetFMUstate`.
    SetFmuState,
    /// `fmi2FreeFMUstate`.
    FreeFmuState,
    /// `fmi2SerializedFMUstateSize`.
    SerializedFmuStateSize,
    /// `fmi2SerializeFMUstate`.
    SerializeFmuState,
    /// `fmi2DeSerializeFMUstate`.
    DeSerializeFmuState,
    /// `fmi2GetDirectionalDerivative`.
    GetDirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    SetRealInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetRealOutputDerivatives,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep`.
    CancelStep,
    /// `fmi2GetStatus`.
    GetStatus,
    /// `fmi2GetRealStatus`.
    GetRealStatus,
    /// `fmi2GetIntegerStatus`.
    GetIntegerStatus,
    /// `fmi2GetBooleanStatus`.
    GetBooleanStatus,
    /// `fmi2GetStringStatus`.
    GetStringStatus,
}

impl Function {
    /// Every function, for tests that walk the table.
    pub const ALL: [Function; 31] = [
        Function::SetDebugLogging,
        Function::FreeInstance,
        Function::SetupExperiment,
        Function::EnterInitializationMode,
        Function::ExitInitializationMode,
        Function::Terminate,
        Function::Reset,
        Function::GetReal,
        Function::GetInteger,
        Function::GetBoolean,
        Function::GetString,
        Function::SetReal,
        Function::SetInteger,
        Function::SetBoolean,
        Function::SetString,
        Function::GetFmuState,
        Function::SetFmuState,
        Function::FreeFmuState,
        Function::SerializedFmuStateSize,
        Function::SerializeFmuState,
        Function::DeSerializeFmuState,
        Function::GetDirectionalDerivative,
        Function::SetRealInputDerivatives,
        Function::GetRealOutputDerivatives,
        Function::DoStep,
        Function::CancelStep,
        Function::GetStatus,
        Function::GetRealStatus,
        Function::GetIntegerStatus,
        Function::GetBooleanStatus,
        Function::GetStringStatus,
    ];

    /// The C name, used in every message.
    pub fn name(self) -> &'static str {
        match self {
            Function::SetDebugLogging => "fmi2SetDebugLogging",
            Function::FreeInstance => "fmi2FreeInstance",
            Function::SetupExperiment => "fmi2SetupExperiment",
            Function::EnterInitializationMode => "fmi2EnterInitializationMode",
            Function::ExitInitializationMode => "fmi2ExitInitializationMode",
            Function::Terminate => "fmi2Terminate",
            Function::Reset => "fmi2Reset",
            Function::GetReal => "fmi2GetReal",
            Function::GetInteger => "fmi2GetInteger",
            Function::GetBoolean => "fmi2GetBoolean",
            Function::GetString => "fmi2GetString",
            Function::SetReal => "fmi2SetReal",
            Function::SetInteger => "fmi2SetInteger",
            Function::SetBoolean => "fmi2SetBoolean",
            Function::SetString => "fmi2SetString",
            Function::GetFmuState => "fmi2GetFMUstate",
            Function::SetFmuState => "fmi2SetFMUstate",
            Function::FreeFmuState => "fmi2FreeFMUstate",
            Function::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Function::SerializeFmuState => "fmi2SerializeFMUstate",
            Function::DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            Function::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Function::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Function::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Function::DoStep => "fmi2DoStep",
            Function::CancelStep => "fmi2CancelStep",
            Function::GetStatus => "fmi2GetStatus",
            Function::GetRealStatus => "fmi2GetRealStatus",
            Function::GetIntegerStatus => "fmi2GetIntegerStatus",
            Function::GetBooleanStatus => "fmi2GetBooleanStatus",
            Function::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// THE state table: the states in which the function may be called, as a mask of state bits
    /// (FMI 2.0 section 4.2.4, restricted to the states this FMU has: its steps are synchronous,
    /// so "step in progress", "step failed" and "step canceled" never occur, nor does "fatal").
    pub const fn allowed(self) -> u8 {
        match self {
            Function::SetDebugLogging | Function::FreeInstance | Function::Reset => ANY,
            Function::SetupExperiment | Function::EnterInitializationMode => INSTANTIATED,
            Function::ExitInitializationMode => INIT,
            Function::Terminate | Function::DoStep => STEP_COMPLETE,
            Function::GetReal
            | Function::GetInteger
            | Function::GetBoolean
            | Function::GetString
            | Function::GetDirectionalDerivative => INIT | STEP_COMPLETE | TERMINATED | ERROR,
            // Parameters only before fmi2ExitInitializationMode: checked per variable in `set`.
            Function::SetReal
            | Function::SetInteger
            | Function::SetBoolean
            | Function::SetString
            | Function::SetRealInputDerivatives => INSTANTIATED | INIT | STEP_COMPLETE,
            Function::GetFmuState
            | Function::SetFmuState
            | Function::FreeFmuState
            | Function::SerializedFmuStateSize
            | Function::SerializeFmuState
            | Function::DeSerializeFmuState => ANY,
            Function::GetRealOutputDerivatives => STEP_COMPLETE | TERMINATED | ERROR,
            // Allowed only in "step in progress", which this FMU never enters.
            Function::CancelStep => 0,
            Function::GetStatus
            | Function::GetRealStatus
            | Function::GetIntegerStatus
            | Function::GetBooleanStatus
            | Function::GetStringStatus => STEP_COMPLETE | TERMINATED,
        }
    }

    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

/// A saved FMU state (`fmi2GetFMUstate`): the state-machine state and a full copy of the simulation.
#[derive(Clone, Debug)]
pub struct Snapshot {
    state: State,
    sim: Sim,
}

/// One instance.
#[derive(Debug)]
pub struct Instance {
    /// The importer's logger.
    pub log: Logger,
    state: State,
    sim: Sim,
    /// Addresses of the snapshots handed out and not yet freed: a pointer not in this list is
    /// rejected without being dereferenced.
    snapshots: Vec<*mut Snapshot>,
    /// `fmi2SetupExperiment`'s stopTime when stopTimeDefined: fmi2DoStep refuses to go past it.
    stop_time: Option<f64>,
    /// The parameters' start values (the defaults, or those in the FMU's resources), which
    /// `fmi2Reset` returns to.
    starts: Parameters,
}

/// Result of an FMI operation: `Err` carries the message logged with fmi2Error.
pub type Op<T> = Result<T, String>;

impl From<SimError> for String {
    fn from(e: SimError) -> String {
        e.to_string()
    }
}

/// The three value types the getters and setters work on.
#[derive(Clone, Copy, Debug)]
pub enum ValueType {
    /// fmi2Get/SetReal.
    Real,
    /// fmi2Get/SetInteger (Integer and Enumeration variables).
    Integer,
    /// fmi2Get/SetBoolean.
    Boolean,
}

impl ValueType {
    fn kind(self) -> Kind {
        match self {
            ValueType::Real => Kind::Real,
            ValueType::Integer => Kind::Integer,
            ValueType::Boolean => Kind::Boolean,
        }
    }
}

impl Instance {
    /// A new instance in the instantiated state with parameters `starts` (the FMU's start
    /// values) and default inputs.
    pub fn new(log: Logger, starts: Parameters) -> Instance {
        Instance {
            log,
            state: State::Instantiated,
            sim: Sim::starting_at(starts),
            snapshots: Vec::new(),
            stop_time: None,
            starts,
        }
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// FMU time, s.
    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Logs `message` from `function` as an error, moves to the error state, returns fmi2Error.
    pub fn fail(&mut self, function: &str, message: &str) -> fmi2Status {
        self.log.error(&format!("{function}: {message}"));
        self.state = State::Error;
        fmi2Status::fmi2Error
    }

    /// Logs under `logCalls` (only with debug logging on).
    pub fn trace(&self, message: &str) {
        if self.log.enabled(Category::Calls) {
            self.log.log(fmi2Status::fmi2OK, Category::Calls, message);
        }
    }

    /// Turns into fmi2OK, or logs the error and returns fmi2Error.
    pub fn finish(&mut self, function: &str, result: Op<()>) -> fmi2Status {
        match result {
            Ok(()) => fmi2Status::fmi2OK,
            Err(m) => self.fail(function, &m),
        }
    }

    /// The one state check: Err (naming the state and where the call is allowed) unless
    /// `function` may be called in the current state ([`Function::allowed`]). The C side calls it
    /// before every function body, so no body checks states itself.
    pub fn enter(&self, function: Function) -> Op<()> {
        if function.allowed_in(self.state) {
            return Ok(());
        }
        let names: Vec<&str> =
            STATES.iter().filter(|s| function.allowed_in(**s)).map(|s| s.name()).collect();
        let allowed = if names.is_empty() {
            "in no state of this FMU (its steps are synchronous)".to_string()
        } else {
            format!("only in {}", names.join(", "))
        };
        Err(format!("illegal call in state '{}': allowed {allowed}", self.state.name()))
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Op<()> {
        self.log.set_debug(on, categories).map_err(|name| {
            let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
            format!("unknown log category '{name}': expected one of {}", known.join(", "))
        })
    }

    /// `fmi2SetupExperiment`: the start time, and the stop time when the importer defines one
    /// (fmi2DoStep then refuses to step past it, as the standard requires). The tolerance is not
    /// needed: the model resolves every event exactly.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Op<()> {
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return Err(format!(
                "stopTime = {stop} s: expected a finite time >= startTime = {start} s"
            ));
        }
        self.sim.set_start_time(start).map_err(String::from)?;
        self.stop_time = stop;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> Op<()> {
        self.state = State::InitializationMode;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: validates the parameters and their combination (the model's
    /// `Parameters::validate`), builds the model and applies the inputs set so far, so the first
    /// outputs the importer reads are those of these inputs.
    pub fn exit_initialization(&mut self) -> Op<()> {
        self.sim.initialize()?;
        self.state = State::StepComplete;
        if self.log.enabled(Category::Events) {
            self.log.log(
                fmi2Status::fmi2OK,
                Category::Events,
                &format!("initialized at t = {} s", self.sim.time()),
            );
        }
        Ok(())
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Op<()> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize = {h} s: expected a finite value > 0 s"));
        }
        let now = self.sim.time();
        if !(t.is_finite() && (t - now).abs() <= 1e-9 * now.abs().max(1.0)) {
            return Err(format!(
                "currentCommunicationPoint = {t} s: expected the FMU time {now} s (the end of the last step)"
            ));
        }
        // A step ending at the stop time up to rounding of the importer's time arithmetic is
        // accepted (1e-9 relative, the tolerance of the communication-point check above).
        if let Some(stop) = self.stop_time
            && t + h > stop + 1e-9 * stop.abs().max(1.0)
        {
            return Err(format!(
                "step [{t}, {}] s ends after stopTime = {stop} s (fmi2SetupExperiment with stopTimeDefined): the FMU must not be simulated past it",
                t + h
            ));
        }
        let report = self.sim.step(h)?;
        if report.events > 0 && self.log.enabled(Category::Events) {
            let mut m = format!("step [{t}, {}] s: {} event(s)", t + h, report.events);
            if report.stages_released > 0 {
                m.push_str(&format!(", {} stage(s) released", report.stages_released));
            }
            if let Some(te) = report.escape_time {
                m.push_str(&format!(", escape at {te} s"));
            }
            self.log.log(fmi2Status::fmi2OK, Category::Events, &m);
        }
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Op<()> {
        self.state = State::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state right after instantiation (start parameters, default
    /// inputs).
    pub fn reset(&mut self) {
        self.sim = Sim::starting_at(self.starts);
        self.state = State::Instantiated;
        self.stop_time = None;
    }

    /// Reads `vrs` into `out` (lengths equal, checked by the caller).
    pub fn get(&mut self, ty: ValueType, vrs: &[u32], out: &mut [f64]) -> Op<()> {
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let var = lookup(*vr, ty)?;
            *slot = self.sim.get(var)?;
        }
        Ok(())
    }

    /// Writes `values` to `vrs`: parameters and inputs before initialization ends, inputs after.
    pub fn set(&mut self, ty: ValueType, vrs: &[u32], values: &[f64]) -> Op<()> {
        for (vr, value) in vrs.iter().zip(values) {
            let var = lookup(*vr, ty)?;
            // Inputs can always be set; outputs and calculated parameters never (the model says
            // so); fixed parameters only until initialization ends.
            if self.state == State::StepComplete && var.causality == Causality::Parameter {
                return Err(format!(
                    "{} (vr {vr}) is a {} with variability '{}': it can only be set before fmi2ExitInitializationMode",
                    var.name,
                    var.causality.name(),
                    var.variability.name()
                ));
            }
            self.sim.set(var, *value)?;
        }
        Ok(())
    }

    /// `fmi2GetFMUstate`: a new snapshot, or `existing` (one of ours) overwritten.
    // The pointer is dereferenced only after `check_snapshot` found it in this instance's list.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn get_state(&mut self, existing: *mut Snapshot) -> Op<*mut Snapshot> {
        let snap = Snapshot { state: self.state, sim: self.sim.clone() };
        if existing.is_null() {
            let p = Box::into_raw(Box::new(snap));
            self.snapshots.push(p);
            Ok(p)
        } else {
            self.check_snapshot(existing)?;
            // SAFETY: `existing` was created by Box::into_raw in this instance and not freed
            // (it is in `snapshots`), so it points to a live Snapshot we own.
            unsafe { *existing = snap };
            Ok(existing)
        }
    }

    /// `fmi2SetFMUstate`.
    // The pointer is dereferenced only after `check_snapshot` found it in this instance's list.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&mut self, snap: *mut Snapshot) -> Op<()> {
        self.check_snapshot(snap)?;
        // SAFETY: checked to be a live snapshot of this instance.
        let s = unsafe { &*snap };
        self.sim = s.sim.clone();
        self.state = s.state;
        Ok(())
    }

    /// `fmi2FreeFMUstate`; a NULL state is a no-op.
    // The pointer is dereferenced only after `check_snapshot` found it in this instance's list.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn free_state(&mut self, snap: *mut Snapshot) -> Op<()> {
        if snap.is_null() {
            return Ok(());
        }
        self.check_snapshot(snap)?;
        self.snapshots.retain(|p| *p != snap);
        // SAFETY: live snapshot of this instance, removed from the list, freed exactly once.
        drop(unsafe { Box::from_raw(snap) });
        Ok(())
    }

    /// `fmi2SerializeFMUstate` bytes of a snapshot.
    // The pointer is dereferenced only after `check_snapshot` found it in this instance's list.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&mut self, snap: *mut Snapshot) -> Op<Vec<u8>> {
        self.check_snapshot(snap)?;
        // SAFETY: live snapshot of this instance.
        let s = unsafe { &mut *snap };
        let tag = s.state.tag();
        Ok(s.sim.to_bytes(tag)?)
    }

    /// `fmi2DeSerializeFMUstate`: a new snapshot from bytes (rejected unless they are ours).
    pub fn deserialize(&mut self, bytes: &[u8]) -> Op<*mut Snapshot> {
        let (sim, tag) = Sim::from_bytes(bytes)?;
        let state = State::from_tag(tag)
            .ok_or_else(|| format!("serialized FMU state rejected: unknown state tag {tag}"))?;
        let p = Box::into_raw(Box::new(Snapshot { state, sim }));
        self.snapshots.push(p);
        Ok(p)
    }

    fn check_snapshot(&self, snap: *mut Snapshot) -> Op<()> {
        if snap.is_null() {
            return Err("FMUstate is NULL".into());
        }
        if !self.snapshots.contains(&snap) {
            return Err(format!(
                "FMUstate {snap:p} was not created by this instance or was already freed"
            ));
        }
        Ok(())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        for p in self.snapshots.drain(..) {
            // SAFETY: every pointer in the list is a live Box of ours, freed once here.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

/// The row for `vr`, checked to be of the type the call reads or writes.
fn lookup(vr: u32, ty: ValueType) -> Op<&'static vars::Variable> {
    let var = vars::find(vr).ok_or_else(|| {
        format!("unknown value reference {vr} (see modelDescription.xml for the valid ones)")
    })?;
    if !kind_matches(var, ty.kind()) {
        return Err(format!("{} (vr {vr}) is of type {}, not {ty:?}", var.name, var.kind.name()));
    }
    Ok(var)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instance() -> Instance {
        Instance::new(Logger::new(None, std::ptr::null_mut(), "test"), vars::default_parameters())
    }

    /// vr of the variable `name`.
    fn vr(name: &str) -> u32 {
        vars::VARIABLES.iter().find(|v| v.name == name).map(|v| v.vr).expect(name)
    }

    /// Runs `function`'s state check through the same gate the C side uses.
    fn allowed(inst: &Instance, function: Function) -> bool {
        inst.enter(function).is_ok()
    }

    /// The one table, walked in every state this FMU has, against the standard's rows
    /// (FMI 2.0 section 4.2.4) for the functions whose rows are easy to get wrong.
    #[test]
    fn state_table_matches_the_standard() {
        let mut inst = instance();
        for state in STATES {
            inst.state = state;
            for f in Function::ALL {
                assert_eq!(allowed(&inst, f), f.allowed_in(state), "{} in {state:?}", f.name());
            }
            // Status functions only after initialization (no check at all before issue 15).
            let status_ok = matches!(state, State::StepComplete | State::Terminated);
            for f in [Function::GetRealStatus, Function::GetBooleanStatus, Function::GetStatus] {
                assert_eq!(allowed(&inst, f), status_ok, "{} in {state:?}", f.name());
            }
            assert_eq!(allowed(&inst, Function::DoStep), state == State::StepComplete);
            assert_eq!(
                allowed(&inst, Function::GetReal),
                state != State::Instantiated,
                "getters need initialization mode or later"
            );
            assert!(!allowed(&inst, Function::CancelStep), "no step is ever in progress");
        }
        inst.state = State::Instantiated;
        let e = inst.enter(Function::DoStep).unwrap_err();
        assert!(e.contains("illegal call in state 'instantiated'") && e.contains("step complete"));
    }

    fn initialized(stop: Option<f64>) -> Instance {
        let mut inst = instance();
        inst.setup_experiment(0.0, stop).unwrap();
        inst.enter_initialization().unwrap();
        inst.state = State::InitializationMode;
        inst.exit_initialization().unwrap();
        inst
    }

    /// Issue 15 item 6: with stopTimeDefined, fmi2DoStep past stopTime is an error naming it;
    /// a step ending exactly there (or within rounding) is fine.
    #[test]
    fn steps_past_the_stop_time_are_refused() {
        let mut inst = initialized(Some(10.0));
        inst.do_step(0.0, 4.0).unwrap();
        inst.do_step(4.0, 6.0 + 1e-12).unwrap();
        let t = inst.time();
        let e = inst.do_step(t, 1.0).unwrap_err();
        assert!(e.contains("stopTime = 10 s"), "{e}");
        // Without a stop time the same steps run on.
        let mut free = initialized(None);
        free.do_step(0.0, 10.0).unwrap();
        free.do_step(10.0, 1.0).unwrap();
        assert!(instance().setup_experiment(5.0, Some(1.0)).is_err(), "stop before start");
    }

    /// Issue 15 item 1: inputs set during initialization are what the outputs at t = 0 show,
    /// read in initialization mode and after fmi2ExitInitializationMode, and in a state
    /// serialized right then. An input set after initialization acts from the next step on.
    #[test]
    fn outputs_at_start_reflect_the_inputs_set_in_initialization() {
        let mut inst = instance();
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization().unwrap();
        inst.set(ValueType::Boolean, &[vr("thrustEnable")], &[0.0]).unwrap();
        let thrust = [vr("thrust")];
        let mut out = [f64::NAN];
        inst.get(ValueType::Real, &thrust, &mut out).unwrap();
        assert_eq!(out[0], 0.0, "thrust in initialization mode with thrustEnable = false");
        inst.exit_initialization().unwrap();
        inst.get(ValueType::Real, &thrust, &mut out).unwrap();
        assert_eq!(out[0], 0.0, "thrust at t = 0 with thrustEnable = false");
        let snap = inst.get_state(std::ptr::null_mut()).unwrap();
        let bytes = inst.serialize(snap).unwrap();
        let restored = inst.deserialize(&bytes).unwrap();
        inst.set(ValueType::Boolean, &[vr("thrustEnable")], &[1.0]).unwrap();
        inst.get(ValueType::Real, &thrust, &mut out).unwrap();
        assert_eq!(out[0], 0.0, "no direct feedthrough: the input acts from the next step");
        inst.do_step(0.0, 60.0).unwrap();
        inst.get(ValueType::Real, &thrust, &mut out).unwrap();
        assert!(out[0] > 0.0, "thrust after a step with thrustEnable = true");
        inst.set_state(restored).unwrap();
        inst.get(ValueType::Real, &thrust, &mut out).unwrap();
        assert_eq!(out[0], 0.0, "the deserialized state lost the initial inputs");
    }
}
