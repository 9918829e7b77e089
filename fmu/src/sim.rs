//! The simulation an FMU instance holds: parameters, inputs and the `staging::model::Model` built
//! from them, read and written through the variable table, plus the explicit, versioned byte form
//! of all of it (`fmi2SerializeFMUstate`).
//!
//! The byte form stores the parameters, the start time, the inputs and the model's own state
//! words (`Model::save_state`: its fields, versioned); deserializing rebuilds the model from the
//! parameters and restores those words, in time independent of how long the model had run (no
//! replay). The bytes end with the time and every output value, which the restored model must
//! give bit for bit, and an FNV-1a checksum, so truncated, altered or foreign bytes are rejected.

use crate::vars::{self, Access, Causality, Kind, VARIABLES, Variable};
use staging::model::{Inputs, Model, Outputs, Parameters, StepReport};
use thiserror::Error;

/// Why a value could not be read or written, the model could not be built or stepped, or bytes
/// could not be deserialized. The text names the variable, the value and the accepted range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    /// A value or call was rejected (message for the importer's log).
    #[error("{0}")]
    Rejected(String),
    /// The model refused the parameters, inputs or step.
    #[error("{0}")]
    Model(#[from] staging::model::ModelError),
    /// Serialized bytes are not a state of this FMU.
    #[error("serialized FMU state rejected: {0}")]
    Bytes(String),
}

/// Parameters, inputs and the model built from them.
#[derive(Clone, Debug)]
pub struct Sim {
    params: Parameters,
    inputs: Inputs,
    /// Built from `params` on first need; `None` after a parameter change.
    model: Option<Model>,
    /// FMU time of model time 0 (`fmi2SetupExperiment` startTime), s.
    start_time: f64,
    /// Whether the model has been stepped (from [`Sim::initialize`] on): parameters are frozen.
    stepped: bool,
    /// The model's outputs at its current time, computed on the first read after a step or a
    /// write (a master reads several outputs per step; the predictions in them are not free).
    outputs: Option<Outputs>,
}

impl Default for Sim {
    fn default() -> Self {
        Sim::new()
    }
}

/// Magic bytes at the start of a serialized state.
const MAGIC: &[u8; 8] = b"STGSFMU\0";
/// Version of the byte layout; bump on any change. 2: the model's state words instead of the
/// step history to replay.
pub const FORMAT_VERSION: u32 = 2;

impl Sim {
    /// Default parameters ([`vars::default_parameters`]) and inputs, no model yet, start time 0.
    pub fn new() -> Sim {
        Sim::starting_at(vars::default_parameters())
    }

    /// Parameters `params` (the FMU's start values, [`crate::start`]), default inputs, no model
    /// yet, start time 0.
    pub fn starting_at(params: Parameters) -> Sim {
        Sim {
            params,
            inputs: Inputs::default(),
            model: None,
            start_time: 0.0,
            stepped: false,
            outputs: None,
        }
    }

    /// The current parameters.
    pub fn params(&self) -> &Parameters {
        &self.params
    }

    /// Sets the start time (FMU time of the model's t = 0), s.
    pub fn set_start_time(&mut self, t: f64) -> Result<(), SimError> {
        if !t.is_finite() {
            return Err(SimError::Rejected(format!("startTime = {t} s is not finite")));
        }
        self.start_time = t;
        Ok(())
    }

    /// Whether the model has been built and advanced (parameters are then frozen).
    pub fn started(&self) -> bool {
        self.stepped
    }

    /// Builds the model from the parameters if needed (validating them and their combination).
    pub fn ensure_model(&mut self) -> Result<&mut Model, SimError> {
        if self.model.is_none() {
            self.params.validate()?;
            self.model = Some(Model::new(&self.params)?);
        }
        match self.model.as_mut() {
            Some(m) => Ok(m),
            None => Err(SimError::Rejected("model not built".into())),
        }
    }

    /// Ends initialization: builds the model and applies the inputs set so far at the start time
    /// (a zero-length step); afterwards the parameters are frozen ([`Sim::started`]).
    pub fn initialize(&mut self) -> Result<(), SimError> {
        self.ensure_model()?;
        self.step(0.0)?;
        Ok(())
    }

    /// FMU time, s.
    pub fn time(&self) -> f64 {
        self.start_time + self.model.as_ref().map_or(0.0, Model::time)
    }

    /// The value of `var` (f64 form of the table). Outputs and the fuse time build the model.
    pub fn get(&mut self, var: &Variable) -> Result<f64, SimError> {
        Ok(match var.access {
            Access::Param { get, .. } => get(&self.params),
            Access::Input { get, .. } => get(&self.inputs),
            Access::FuseTime => self.ensure_model()?.fuse_time(),
            Access::Output(get) => {
                if self.outputs.is_none() {
                    self.outputs = Some(self.current_outputs()?);
                }
                self.outputs.as_ref().map_or(0.0, get)
            }
        })
    }

    /// The outputs at the current time. Before initialization ends (nothing stepped yet) they
    /// are those of the inputs set so far, as [`Sim::initialize`] will apply them: computed on a
    /// copy, since parameters may still change and discard the model. Afterwards the model's
    /// own: an input set between steps acts from the next step on (no direct feedthrough).
    fn current_outputs(&mut self) -> Result<Outputs, SimError> {
        let inputs = self.inputs;
        let started = self.started();
        let model = self.ensure_model()?;
        if started || *model.inputs() == inputs {
            return Ok(model.outputs());
        }
        let mut initial = model.clone();
        initial.set_inputs(&inputs)?;
        Ok(initial.outputs())
    }

    /// Writes `var` after the table's range check; parameters only while the model has not been
    /// stepped. A parameter change discards the built model.
    pub fn set(&mut self, var: &Variable, value: f64) -> Result<(), SimError> {
        vars::check(var, value).map_err(SimError::Rejected)?;
        self.outputs = None;
        match var.access {
            Access::Param { set, .. } => {
                if self.started() {
                    return Err(SimError::Rejected(format!(
                        "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode",
                        var.name
                    )));
                }
                set(&mut self.params, value);
                self.model = None;
            }
            Access::Input { set, .. } => {
                let mut next = self.inputs;
                set(&mut next, value);
                next.validate()?;
                self.inputs = next;
            }
            Access::FuseTime | Access::Output(_) => {
                return Err(SimError::Rejected(format!(
                    "{} is a{} {}: it cannot be set",
                    var.name,
                    if var.causality == Causality::Output { "n" } else { "" },
                    var.causality.name()
                )));
            }
        }
        Ok(())
    }

    /// Advances the model by `dt` seconds with the current inputs; every internal event inside the
    /// step is resolved by the model.
    pub fn step(&mut self, dt: f64) -> Result<StepReport, SimError> {
        self.outputs = None;
        let inputs = self.inputs;
        let model = self.ensure_model()?;
        // Only a change reaches the model: `set_inputs` starts a new closed-form segment, and
        // re-basing at every communication point would tie the rounding to the step size.
        if *model.inputs() != inputs {
            model.set_inputs(&inputs)?;
        }
        let report = model.step(model.time(), dt)?;
        self.stepped = true;
        Ok(report)
    }

    /// The explicit byte form (see the module doc). `tag` is a byte the caller stores with it
    /// (the instance's state-machine state).
    pub fn to_bytes(&mut self, tag: u8) -> Result<Vec<u8>, SimError> {
        let words = self.model.as_ref().map(Model::save_state);
        let mut out = Vec::with_capacity(1024 + 8 * words.as_ref().map_or(0, Vec::len));
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        let guid = crate::xml::guid();
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid.as_bytes());
        out.push(tag);
        put(&mut out, self.start_time);
        let params: Vec<&Variable> = param_rows().collect();
        out.extend_from_slice(&(params.len() as u32).to_le_bytes());
        for v in params {
            put(&mut out, self.get(v)?);
        }
        put_inputs(&mut out, &self.inputs);
        out.push(u8::from(self.stepped));
        match &words {
            None => out.extend_from_slice(&u32::MAX.to_le_bytes()),
            Some(w) => {
                out.extend_from_slice(&(w.len() as u32).to_le_bytes());
                for x in w {
                    out.extend_from_slice(&x.to_le_bytes());
                }
            }
        }
        let check = self.fingerprint()?;
        out.extend_from_slice(&(check.len() as u32).to_le_bytes());
        for x in check {
            put(&mut out, x);
        }
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        Ok(out)
    }

    /// Rebuilds a simulation from [`Sim::to_bytes`] output, returning it and the tag.
    pub fn from_bytes(bytes: &[u8]) -> Result<(Sim, u8), SimError> {
        let bad = |why: &str| SimError::Bytes(why.to_string());
        if bytes.len() < MAGIC.len() + 4 + 8 {
            return Err(bad(&format!("{} bytes is too short for a state", bytes.len())));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut r = Reader { bytes: body, pos: 0 };
        if r.take(8)? != MAGIC {
            return Err(bad("wrong magic bytes: not a StagedPropulsion FMU state"));
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(bad(&format!(
                "format version {version}, this FMU reads version {FORMAT_VERSION}"
            )));
        }
        if u64::from_le_bytes(sum.try_into().map_err(|_| bad("checksum"))?) != fnv1a(body) {
            return Err(bad("checksum mismatch: the bytes were altered or truncated"));
        }
        let glen = r.u32()? as usize;
        let guid = r.take(glen)?;
        if guid != crate::xml::guid().as_bytes() {
            return Err(bad("GUID differs: the state belongs to another version of the FMU"));
        }
        let tag = r.take(1)?[0];
        let mut sim = Sim::new();
        sim.set_start_time(r.f64()?)?;
        let n = r.u32()? as usize;
        let params: Vec<&Variable> = param_rows().collect();
        if n != params.len() {
            return Err(bad(&format!("{n} parameters, expected {}", params.len())));
        }
        for v in params {
            let x = r.f64()?;
            sim.set(v, x).map_err(|e| bad(&e.to_string()))?;
        }
        sim.inputs = r.inputs()?;
        sim.stepped = match r.take(1)?[0] {
            0 => false,
            1 => true,
            _ => return Err(bad("bad stepped flag")),
        };
        let n = r.u32()?;
        if n != u32::MAX {
            let n = n as usize;
            // Each word takes 8 bytes; refuse counts the remaining bytes cannot hold.
            if n > (r.bytes.len() - r.pos) / 8 {
                return Err(bad("model state length exceeds the data"));
            }
            let words: Vec<u64> = (0..n)
                .map(|_| r.take(8).map(|b| u64::from_le_bytes(b.try_into().unwrap_or([0; 8]))))
                .collect::<Result<_, _>>()?;
            sim.model = Some(
                Model::from_state(&sim.params, &words)
                    .map_err(|e| bad(&format!("model state: {e}")))?,
            );
        } else if sim.stepped {
            return Err(bad("a stepped state without a model"));
        }
        let k = r.u32()? as usize;
        let mut want = Vec::with_capacity(k.min(1024));
        for _ in 0..k {
            want.push(r.f64()?);
        }
        if r.pos != r.bytes.len() {
            return Err(bad("trailing bytes"));
        }
        let got = sim.fingerprint()?;
        if got.len() != want.len() || got.iter().zip(&want).any(|(a, b)| a.to_bits() != b.to_bits())
        {
            return Err(bad("the restored model does not give the stored outputs"));
        }
        Ok((sim, tag))
    }

    /// Time and every output value (bitwise-compared after a restore); empty-model states give
    /// just the time.
    fn fingerprint(&mut self) -> Result<Vec<f64>, SimError> {
        let mut v = vec![self.time()];
        if self.model.is_some() {
            for var in VARIABLES.iter().filter(|v| matches!(v.access, Access::Output(_))) {
                v.push(self.get(var)?);
            }
        }
        Ok(v)
    }
}

fn param_rows() -> impl Iterator<Item = &'static Variable> {
    VARIABLES.iter().filter(|v| matches!(v.access, Access::Param { .. }))
}

fn input_rows() -> impl Iterator<Item = &'static Variable> {
    VARIABLES.iter().filter(|v| matches!(v.access, Access::Input { .. }))
}

fn put(out: &mut Vec<u8>, x: f64) {
    out.extend_from_slice(&x.to_le_bytes());
}

fn put_inputs(out: &mut Vec<u8>, inputs: &Inputs) {
    for v in input_rows() {
        if let Access::Input { get, .. } = v.access {
            put(out, get(inputs));
        }
    }
}

/// FNV-1a, 64 bit: a checksum against accidental corruption (not a cryptographic seal).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes
        .iter()
        .fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3))
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], SimError> {
        if n > self.bytes.len() - self.pos {
            return Err(SimError::Bytes(format!("truncated at byte {}", self.pos)));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32, SimError> {
        let b = self.take(4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    fn f64(&mut self) -> Result<f64, SimError> {
        let b = self.take(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(f64::from_le_bytes(a))
    }
    fn inputs(&mut self) -> Result<Inputs, SimError> {
        let mut inputs = Inputs::default();
        for v in input_rows() {
            let x = self.f64()?;
            vars::check(v, x).map_err(SimError::Bytes)?;
            if let Access::Input { set, .. } = v.access {
                set(&mut inputs, x);
            }
        }
        Ok(inputs)
    }
}

/// The baseline's GEO escape time (the default experiment's stop time before rounding), s: the
/// default parameters run in one-day steps until `orbit.escaped`, the model resolving the escape
/// instant inside the step. `None` if it does not escape within ten years.
pub fn baseline_escape_time() -> Result<Option<f64>, SimError> {
    Ok(run_end(&vars::default_parameters())?.and_then(|(t, escaped)| escaped.then_some(t)))
}

/// How a run of `p` at the default inputs ends, within ten years: `(time, true)` at its escape,
/// `(time, false)` when the stack is spent first; `None` when neither happens.
///
/// # Errors
/// When the model refuses `p` or fails to step.
pub fn run_end(p: &Parameters) -> Result<Option<(f64, bool)>, SimError> {
    let mut sim = Sim::starting_at(*p);
    let day = staging::constants::DAY;
    for _ in 0..3650 {
        let report = sim.step(day)?;
        if let Some(t) = report.escape_time {
            return Ok(Some((t, true)));
        }
        // Once the stack is spent nothing thrusts: no escape can follow.
        if let Some(t) = report.exhausted_time {
            return Ok(Some((t, false)));
        }
    }
    Ok(None)
}

/// Whether `var` is read through `fmi2GetReal` (`Real`), `fmi2GetInteger` (`Integer` and
/// enumerations) or `fmi2GetBoolean`.
pub fn kind_matches(var: &Variable, want: Kind) -> bool {
    match (var.kind, want) {
        (Kind::Enumeration(_), Kind::Integer) => true,
        (a, b) => std::mem::discriminant(&a) == std::mem::discriminant(&b),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use staging::model::{Material, Topology};

    /// The value just outside `bound` (below a min, above a max): the next double for Reals,
    /// the next integer otherwise.
    fn outside(var: &Variable, bound: f64, below: bool) -> f64 {
        match (var.kind, below) {
            (Kind::Real, true) => bound.next_down(),
            (Kind::Real, false) => bound.next_up(),
            (_, true) => bound - 1.0,
            (_, false) => bound + 1.0,
        }
    }

    /// Issue 15 item 7: every settable variable's declared min and max (modelDescription.xml)
    /// is what the FMU and the model accept: the bound itself is taken by the table's check and
    /// by the model's own range check, the value just outside is refused. (thruster.dutyCycle
    /// declared min = 0 and the model rejected 0 at fmi2ExitInitializationMode.)
    #[test]
    fn declared_ranges_are_what_the_model_accepts() {
        let mut checked = 0;
        for var in VARIABLES
            .iter()
            .filter(|v| matches!(v.access, Access::Param { .. } | Access::Input { .. }))
        {
            for (bound, below) in [(var.min, true), (var.max, false)] {
                let Some(x) = bound else { continue };
                let mut sim = Sim::new();
                sim.set(var, x)
                    .unwrap_or_else(|e| panic!("{} = {x} (declared bound): {e}", var.name));
                if let Access::Param { .. } = var.access
                    && let Err(e) = sim.params().validate_ranges()
                {
                    panic!("{} = {x} is a declared bound but the model rejects it: {e}", var.name);
                }
                let out = outside(var, x, below);
                assert!(Sim::new().set(var, out).is_err(), "{} = {out} accepted", var.name);
                checked += 1;
            }
        }
        assert!(checked > 30, "only {checked} bounds checked");
    }

    /// Enumeration items are the libraries' `ALL` in order, with the libraries' ids, and an
    /// item value sets the matching library value.
    #[test]
    fn enumerations_are_the_libraries_all() {
        let ids: Vec<&str> = vars::WIRE_MATERIAL.items().map(|i| i.0).collect();
        let lib: Vec<&str> = Material::ALL.iter().map(|m| m.id()).collect();
        assert_eq!(ids, lib);
        let topo: Vec<&str> = vars::WIRE_TOPOLOGY.items().map(|i| i.0).collect();
        assert_eq!(topo, ["parallel", "series"]);
        let row = |name| VARIABLES.iter().find(|v| v.name == name).expect(name);
        for (i, m) in Material::ALL.iter().enumerate() {
            let mut sim = Sim::new();
            sim.set(row("staging.wireMaterial"), (i + 1) as f64).unwrap();
            assert_eq!(sim.params().wire_material, *m);
        }
        let mut sim = Sim::new();
        assert_eq!(sim.get(row("staging.wireTopology")).unwrap(), 1.0, "parallel by default");
        sim.set(row("staging.wireTopology"), 2.0).unwrap();
        assert_eq!(sim.params().wire_topology, Topology::Series);
        sim.set(row("staging.harnessResistance"), 0.02).unwrap();
        assert_eq!(sim.params().harness_resistance, 0.02);
    }

    /// The byte form is the model's state, not its history: the same size after 10 and after
    /// 4000 steps of changing size (a replayed history grew with every change), and it restores
    /// to a simulation that continues bit for bit.
    #[test]
    fn serialized_state_does_not_grow_with_the_steps_taken() {
        let run = |n: usize| {
            let mut sim = Sim::new();
            sim.initialize().unwrap();
            for k in 0..n {
                sim.step(if k % 2 == 0 { 600.0 } else { 900.0 }).unwrap();
            }
            sim
        };
        let mut short = run(10);
        let mut long = run(4000);
        let bytes = long.to_bytes(2).unwrap();
        assert_eq!(short.to_bytes(2).unwrap().len(), bytes.len());
        let (mut restored, tag) = Sim::from_bytes(&bytes).unwrap();
        assert_eq!(tag, 2);
        for _ in 0..100 {
            long.step(3600.0).unwrap();
            restored.step(3600.0).unwrap();
        }
        assert_eq!(long.fingerprint().unwrap(), restored.fingerprint().unwrap());
    }
}
