//! One FMU instance: the FMI 2.0 Co-Simulation state machine (FMI 2.0 section 4.2.4) around a
//! [`Sim`], with every rejected call logged and answered with fmi2Error.
//!
//! States: instantiated -> (fmi2EnterInitializationMode) initialization mode ->
//! (fmi2ExitInitializationMode) step complete -> (fmi2Terminate) terminated; any fmi2Error moves
//! the instance to the error state, from which fmi2Reset, fmi2SetFMUstate or fmi2FreeInstance
//! lead on. Everything an instance owns is inside it: there is no global mutable state.

use crate::ffi::fmi2Status;
use crate::log::{Category, Logger};
use crate::sim::{Sim, SimError, kind_matches};
use crate::vars::{self, Causality, Kind};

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
        [
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
            State::Terminated,
            State::Error,
        ]
        .into_iter()
        .find(|s| s.tag() == tag)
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
    /// A new instance in the instantiated state with default parameters and inputs.
    pub fn new(log: Logger) -> Instance {
        Instance { log, state: State::Instantiated, sim: Sim::new(), snapshots: Vec::new() }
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

    /// Err unless the instance is in one of `allowed`.
    pub fn require(&self, allowed: &[State]) -> Op<()> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            let names: Vec<&str> = allowed.iter().map(|s| s.name()).collect();
            Err(format!(
                "illegal call in state '{}': allowed only in {}",
                self.state.name(),
                names.join(", ")
            ))
        }
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Op<()> {
        self.log.set_debug(on, categories).map_err(|name| {
            let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
            format!("unknown log category '{name}': expected one of {}", known.join(", "))
        })
    }

    /// `fmi2SetupExperiment` (tolerance and stop time are accepted and not needed: the model
    /// resolves events exactly and can run past any stop time).
    pub fn setup_experiment(&mut self, start: f64) -> Op<()> {
        self.require(&[State::Instantiated])?;
        self.sim.set_start_time(start).map_err(String::from)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> Op<()> {
        self.require(&[State::Instantiated])?;
        self.state = State::InitializationMode;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: validates the parameters and their combination (the model's
    /// `Parameters::validate`) and builds the model.
    pub fn exit_initialization(&mut self) -> Op<()> {
        self.require(&[State::InitializationMode])?;
        self.sim.ensure_model()?;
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
        self.require(&[State::StepComplete])?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize = {h} s: expected a finite value > 0 s"));
        }
        let now = self.sim.time();
        if !(t.is_finite() && (t - now).abs() <= 1e-9 * now.abs().max(1.0)) {
            return Err(format!(
                "currentCommunicationPoint = {t} s: expected the FMU time {now} s (the end of the last step)"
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
        self.require(&[State::StepComplete])?;
        self.state = State::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state right after instantiation (default parameters and inputs).
    pub fn reset(&mut self) {
        self.sim = Sim::new();
        self.state = State::Instantiated;
    }

    /// Reads `vrs` into `out` (lengths equal, checked by the caller).
    pub fn get(&mut self, ty: ValueType, vrs: &[u32], out: &mut [f64]) -> Op<()> {
        self.require(&[
            State::InitializationMode,
            State::StepComplete,
            State::Terminated,
            State::Error,
        ])?;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let var = lookup(*vr, ty)?;
            *slot = self.sim.get(var)?;
        }
        Ok(())
    }

    /// Writes `values` to `vrs`: parameters and inputs before initialization ends, inputs after.
    pub fn set(&mut self, ty: ValueType, vrs: &[u32], values: &[f64]) -> Op<()> {
        self.require(&[State::Instantiated, State::InitializationMode, State::StepComplete])?;
        for (vr, value) in vrs.iter().zip(values) {
            let var = lookup(*vr, ty)?;
            if self.state == State::StepComplete && var.causality != Causality::Input {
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
        self.require_state_ops()?;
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
        self.require_state_ops()?;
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
        self.require_state_ops()?;
        self.check_snapshot(snap)?;
        // SAFETY: live snapshot of this instance.
        let s = unsafe { &mut *snap };
        let tag = s.state.tag();
        Ok(s.sim.to_bytes(tag)?)
    }

    /// `fmi2DeSerializeFMUstate`: a new snapshot from bytes (rejected unless they are ours).
    pub fn deserialize(&mut self, bytes: &[u8]) -> Op<*mut Snapshot> {
        self.require_state_ops()?;
        let (sim, tag) = Sim::from_bytes(bytes)?;
        let state = State::from_tag(tag)
            .ok_or_else(|| format!("serialized FMU state rejected: unknown state tag {tag}"))?;
        let p = Box::into_raw(Box::new(Snapshot { state, sim }));
        self.snapshots.push(p);
        Ok(p)
    }

    fn require_state_ops(&self) -> Op<()> {
        self.require(&[
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
            State::Terminated,
            State::Error,
        ])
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
