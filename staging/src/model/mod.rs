//! The time-domain staged-propulsion model the FMU exports (ARCHITECTURE.md `model`, issue 8).
//!
//! Sequence: the active stage fires -> it ends (end of life, fuel exhausted, an `ejectCommand`
//! rising edge, or a policy decision) -> the ultracapacitor charges from bus power -> it
//! discharges into the stage's fuse wires until they melt (`staging.fuseTime`, thermal-fuse) ->
//! the stage is released (its dry mass **and** unburnt fuel leave) -> the next stage fires, until
//! no stage is left ([`StagingState::Exhausted`]).
//!
//! Between events every rate is constant (inputs are held over a step), so mass, fuel, firing
//! time and Delta-V advance in closed form from the last event (`m(t) = m0 - mdot t`,
//! `dV = c ln(m0 / m)`, paper eq 4's rocket equation) and every event time is exact; the optional
//! orbit runs on its own natural step sequence ([`orbit`]). Neither depends on the communication
//! step, and `step` allocates nothing.
//!
//! API (what the `fmu` crate uses): [`Parameters`] (`baseline()`, `validate()`), [`Inputs`]
//! (`validate()`), [`Model::new`] (validates, solves the staging circuit with thermal-fuse: the
//! calculated parameter `staging.fuseTime` is [`Model::fuse_time`]), [`Model::set_inputs`]
//! (zero-order hold from the current time; an unchanged input set is a no-op),
//! [`Model::step`]`(t, dt)` (`t` must be [`Model::time`]), [`Model::outputs`] and `Clone`.
//! Conventions: `thrustFactor` describes the active stage (the importer restores it to 1 when
//! `activeStage` changes, otherwise the next stage is taken as degraded too); the capacitor is
//! launched discharged, so the first charge is the longest; lifetimes are operating time, consumed
//! at the duty cycle while `thrustEnable` and `throttle > 0`.

pub mod circuit;
pub mod error;
pub mod io;
pub mod limits;
pub mod mass;
pub mod orbit;
pub mod params;
pub mod policy;
pub mod predictions;

pub use circuit::Circuit;
pub use error::ModelError;
pub use io::{Inputs, Outputs, StagingState, StepReport};
pub use params::{
    MAX_LIFETIME_SIGMA_FRACTION, MAX_STAGES, MAX_SUCCESS_SIGMAS, MAX_WIRES_PER_STAGE, Parameters,
    Pointing, Policy,
};
/// The fuse-wire material (`staging.wireMaterial`): thermal-fuse's materials table, whose
/// [`Material::ALL`] order is the FMU enumeration's.
pub use thermal_fuse::Material;
/// How a stage's fuse wires are connected (`staging.wireTopology`); [`Topology::ALL`] order is
/// the FMU enumeration's.
pub use thermal_fuse::Topology;

use orbit::Orbit;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::cell::RefCell;

/// Version of the [`Model::save_state`] word layout; bump on any change to it.
pub const STATE_VERSION: u32 = 2;

/// Most internal events one `step` may resolve (each stage gives at most four).
const MAX_EVENTS_PER_STEP: u32 = 8 * MAX_STAGES + 16;

/// Closed-form state at the last event (or input change): everything advances linearly in time
/// from here, except the Delta-V which follows the rocket equation.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    /// Start time, s.
    t: f64,
    /// Spacecraft mass, kg.
    mass: f64,
    /// Fuel left in the active stage, kg.
    fuel: f64,
    /// Operating time of the active stage, s.
    fire: f64,
    /// Operating time of all stages, s.
    total_fire: f64,
    /// Delta-V so far, m/s.
    delta_v: f64,
    /// Thrust, N.
    thrust: f64,
    /// Mass flow, kg/s.
    flow: f64,
    /// Lifetime consumed per second of time (the duty cycle, or 0).
    life_rate: f64,
    /// Capacitor voltage at the start of the segment (of the charge, while charging), V.
    voltage: f64,
    /// Fraction of the charge's energy delivered at the start of the segment, 0..=1.
    charge: f64,
    /// Bus power drawn, W (`power.demand`).
    power: f64,
    /// Bus energy drawn since t = 0, J (`power.energyDrawn`).
    energy: f64,
}

impl Segment {
    /// Number of words of [`Segment::words`].
    const WORDS: usize = 13;

    /// The fields in saved-state order.
    fn words(&self) -> [f64; Self::WORDS] {
        [
            self.t,
            self.mass,
            self.fuel,
            self.fire,
            self.total_fire,
            self.delta_v,
            self.thrust,
            self.flow,
            self.life_rate,
            self.voltage,
            self.charge,
            self.power,
            self.energy,
        ]
    }

    /// The segment [`Segment::words`] wrote.
    fn from_words(w: [f64; Self::WORDS]) -> Segment {
        let [
            t,
            mass,
            fuel,
            fire,
            total_fire,
            delta_v,
            thrust,
            flow,
            life_rate,
            voltage,
            charge,
            power,
            energy,
        ] = w;
        Segment {
            t,
            mass,
            fuel,
            fire,
            total_fire,
            delta_v,
            thrust,
            flow,
            life_rate,
            voltage,
            charge,
            power,
            energy,
        }
    }
}

/// What the inputs give in the current state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rates {
    /// Thrust, N.
    thrust: f64,
    /// Lifetime consumed per second of time.
    life_rate: f64,
    /// Bus power drawn, W.
    power: f64,
    /// Charger power over `staging.chargePower` while charging (0..=1), else 0.
    charge_speed: f64,
}

/// The staged-propulsion model: parameters, state, and the embedded orbit. `Clone` is a full,
/// independent copy (FMU state save/restore).
#[derive(Debug, Clone)]
pub struct Model {
    p: Parameters,
    c: f64,
    circuit: Circuit,
    /// Lifetime of each stage, s.
    lifetimes: Vec<f64>,
    /// Planned firing time of each stage, s (infinite = to end of life).
    planned: Vec<f64>,
    /// Firing time each stage actually got, s (filled when it stops firing).
    fired: Vec<f64>,
    inputs: Inputs,
    t: f64,
    state: StagingState,
    /// Active stage, 0-based (= stage count when exhausted).
    stage: u32,
    ejected: u32,
    seg: Segment,
    /// End of the current charging phase at the current charger power, or of the fusing, s.
    phase_end: f64,
    /// Duration of the current charge at the full `staging.chargePower`, s.
    charge_span: f64,
    /// The last ejection: release time (s), the bus velocity change (m/s) and tip-off rate
    /// (rad/s) it gave; zeros before the first.
    last_ejection: [f64; 3],
    /// Thrust factor at which the hold-and-eject decision for the active stage was made.
    hold_zeta: Option<f64>,
    orbit: Option<Orbit>,
    /// Orbit state at the model time (read from the dense output after every step).
    orbit_now: [f64; 5],
    escape_reported: bool,
    /// Lattice step of the success law (m/s), fixed by the parameters
    /// ([`predictions::lattice_step`]).
    success_step: f64,
    /// The unfired stages' capacity (m/s) and success law, keyed by (mass once the active stage
    /// is dropped, as bits; number of unfired stages): constant between staging events, so
    /// computed once per stage rather than at every output read.
    unfired_cache: RefCell<Option<UnfiredCache>>,
    /// The active stage's burn prepared at its segment's start ([`crate::success::BurnInFlight`]),
    /// keyed by (stage, segment start time, thrust factor, unfired cache key), so that reading
    /// `successProbability` while a stage fires costs two normal tails.
    active_cache: RefCell<Option<(ActiveKey, crate::success::BurnInFlight)>>,
}

/// What the active stage's prepared burn depends on.
type ActiveKey = (u32, u64, u64, u64, u32);

/// The unfired stages' prediction as the model keeps it between staging events.
#[derive(Debug, Clone)]
struct UnfiredCache {
    mass_bits: u64,
    unfired: u32,
    capacity: f64,
    law: crate::success::Law,
}

impl Model {
    /// Validates `p`, solves the staging circuit (fuse and charge times), draws the lifetimes,
    /// plans the policy, and starts firing stage 1 at t = 0 with default [`Inputs`].
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for a parameter out of range (named, with value and range);
    /// [`ModelError::DoesNotFuse`] when the capacitor cannot release a stage;
    /// [`ModelError::Parameter`] (`mission.deltaVTarget`) when the backloaded plan cannot reach it.
    pub fn new(p: &Parameters) -> Result<Model, ModelError> {
        p.validate()?;
        let circuit = Circuit::solve(p)?;
        let n = p.stage_count as usize;
        let mut lifetimes = vec![p.lifetime; n];
        if p.lifetime_seed != 0 {
            let mut rng = ChaCha8Rng::seed_from_u64(p.lifetime_seed);
            for l in &mut lifetimes {
                let z: f64 = StandardNormal.sample(&mut rng);
                *l = (p.lifetime + p.lifetime_sigma * z).max(0.0);
            }
        }
        let mut planned = vec![f64::INFINITY; n];
        policy::plan(p, &mut planned)?;
        let c = p.exhaust_velocity();
        let orbit = if p.orbit_enabled {
            Some(Orbit::new(
                p.orbit_mu,
                p.orbit_initial_radius,
                p.initial_mass,
                c,
                p.orbit_pointing,
                0.0,
            )?)
        } else {
            None
        };
        let mut m = Model {
            p: *p,
            c,
            circuit,
            lifetimes,
            planned,
            fired: vec![0.0; n],
            inputs: Inputs::default(),
            t: 0.0,
            state: StagingState::Firing,
            stage: 0,
            ejected: 0,
            seg: Segment {
                t: 0.0,
                mass: p.initial_mass,
                fuel: p.stage_fuel_mass,
                fire: 0.0,
                total_fire: 0.0,
                delta_v: 0.0,
                thrust: 0.0,
                flow: 0.0,
                life_rate: 0.0,
                voltage: 0.0,
                charge: 0.0,
                power: 0.0,
                energy: 0.0,
            },
            phase_end: f64::INFINITY,
            charge_span: 0.0,
            last_ejection: [0.0; 3],
            hold_zeta: None,
            orbit_now: [0.0; 5],
            orbit,
            escape_reported: false,
            success_step: predictions::lattice_step(p),
            unfired_cache: RefCell::new(None),
            active_cache: RefCell::new(None),
        };
        m.rebase()?;
        m.decide(false)?;
        Ok(m)
    }

    /// The parameters the model was built with.
    pub fn parameters(&self) -> &Parameters {
        &self.p
    }

    /// The staging circuit: `fuse_time` is the calculated parameter `staging.fuseTime`, s.
    pub fn circuit(&self) -> &Circuit {
        &self.circuit
    }

    /// `staging.fuseTime`, s.
    pub fn fuse_time(&self) -> f64 {
        self.circuit.fuse_time
    }

    /// Lifetime of each stage (the mean, or the seeded draws), s.
    pub fn lifetimes(&self) -> &[f64] {
        &self.lifetimes
    }

    /// Firing time each stage got so far (the active one: up to its last stop), s.
    pub fn stage_firing_times(&self) -> &[f64] {
        &self.fired
    }

    /// Current model time, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The inputs in force.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// Current staging state.
    pub fn staging_state(&self) -> StagingState {
        self.state
    }

    /// Sets the inputs at the current time (zero-order hold until the next call). A rising edge
    /// of `ejectCommand` ends the active stage's firing now; under [`Policy::ImmediateEject`] a
    /// `thrustFactor` below 1 does too; under [`Policy::HoldAndEject`] it sets the hold time
    /// (paper eq 22) from the Delta-V achieved.
    ///
    /// # Errors
    /// [`ModelError::Input`] for a NaN, infinite or out-of-range input (the model is unchanged).
    pub fn set_inputs(&mut self, inputs: &Inputs) -> Result<(), ModelError> {
        inputs.validate()?;
        let rising = inputs.eject_command && !self.inputs.eject_command;
        self.inputs = *inputs;
        if self.decide(rising)? {
            return Ok(());
        }
        self.rebase_if_changed(false)
    }

    /// Advances from `t` (must be the model time) by `dt >= 0` seconds, resolving every internal
    /// event inside the step at its exact time.
    ///
    /// # Errors
    /// [`ModelError::Step`] when `t` is not the model time or `dt` is negative or not finite;
    /// [`ModelError::Orbit`] if the embedded orbit integrator fails.
    pub fn step(&mut self, t: f64, dt: f64) -> Result<StepReport, ModelError> {
        if !(t.is_finite() && (t - self.t).abs() <= 1e-9 * self.t.abs().max(1.0)) {
            return Err(ModelError::Step(units::OutOfRange::new(
                "t",
                t,
                format!("the model time {} s", self.t),
            )));
        }
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(ModelError::Step(units::OutOfRange::new("dt", dt, "finite and >= 0 s")));
        }
        let t_end = self.t + dt;
        let mut report = StepReport::default();
        let mut guard = 0u32;
        loop {
            let t_ev = self.next_event_time();
            let seg_end = t_ev.min(t_end);
            if let Some(orbit) = self.orbit.as_mut() {
                orbit.cover(seg_end, t_ev)?;
                if let Some(te) = orbit.escape_time()
                    && !self.escape_reported
                    && te <= seg_end
                {
                    self.escape_reported = true;
                    report.escape_time = Some(te);
                    report.events += 1;
                }
            }
            self.t = self.t.max(seg_end);
            if t_ev > t_end {
                break;
            }
            guard += 1;
            if guard > MAX_EVENTS_PER_STEP {
                return Err(ModelError::Step(units::OutOfRange::new(
                    "dt",
                    dt,
                    format!("a step resolving at most {MAX_EVENTS_PER_STEP} events"),
                )));
            }
            report.events += 1;
            self.t = t_ev;
            self.apply_event(&mut report)?;
        }
        self.t = t_end;
        self.refresh_orbit();
        Ok(report)
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let now = self.now();
        let firing = self.state == StagingState::Firing;
        let n = self.p.stage_count;
        let zeta = self.inputs.thrust_factor;
        let (active_fuel, unfired) = match self.state {
            StagingState::Firing => (Some(now.fuel), n - self.stage - 1),
            StagingState::Charging | StagingState::Fusing => (None, n - self.stage - 1),
            StagingState::Exhausted => (None, 0),
        };
        let life_left = if firing {
            (self.p.lifetime - now.fire).min(self.planned[self.stage as usize] - now.fire)
        } else {
            0.0
        };
        let mut mass_after = now.mass;
        if !firing && self.state != StagingState::Exhausted {
            mass_after -= now.fuel + self.p.stage_dry_mass;
        }
        let active_dv =
            predictions::active_delta_v(&self.p, mass_after, active_fuel, life_left, zeta);
        // The mass once the active stage is gone, from the segment start (fixed until the next
        // event or input change, and a function of the state alone, so a replayed state reads
        // the same bits).
        let m_dropped = self.seg.mass - (self.seg.fuel + self.p.stage_dry_mass);
        let active_burn = firing.then(|| {
            predictions::active_burn(
                &self.p,
                now.mass,
                now.fire,
                now.fuel,
                self.planned[self.stage as usize],
                zeta,
            )
        });
        let (capacity, success_probability) = self.with_unfired(m_dropped, unfired, |cap, law| {
            let p = match active_burn {
                Some(b) if self.burn_follows_prediction(zeta) => {
                    self.active_probability(m_dropped, unfired, zeta, law).unwrap_or_else(|| {
                        predictions::success_probability(
                            self.p.delta_v_target,
                            now.delta_v,
                            Some(&b),
                            law,
                        )
                    })
                }
                b => predictions::success_probability(
                    self.p.delta_v_target,
                    now.delta_v,
                    b.as_ref(),
                    law,
                ),
            };
            (active_dv + cap, p)
        });
        let hold = if firing && zeta < 1.0 && zeta > 0.0 {
            if self.p.policy == Policy::HoldAndEject {
                (self.planned[self.stage as usize] - now.fire).max(0.0)
            } else {
                policy::hold_time(&self.p, self.stage + 1, now.delta_v, zeta).max(0.0)
            }
        } else {
            0.0
        };
        let unfired_fuel = f64::from(unfired) * self.p.stage_fuel_mass;
        let fuel_on_board =
            if self.state == StagingState::Exhausted { 0.0 } else { now.fuel + unfired_fuel };
        let mut o = Outputs {
            mass: now.mass,
            fuel_mass: fuel_on_board,
            thrust: now.thrust,
            mass_flow: now.flow,
            acceleration: now.thrust / now.mass,
            delta_v: now.delta_v,
            active_stage: if self.state == StagingState::Exhausted { 0 } else { self.stage + 1 },
            stages_ejected: self.ejected,
            stage_firing_time: now.fire,
            total_firing_time: now.total_fire,
            staging_state: self.state,
            capacitor_voltage: self.voltage_now(),
            delta_v_capacity: capacity,
            success_probability,
            hold_time_required: hold,
            orbit_r: 0.0,
            orbit_theta: 0.0,
            orbit_vr: 0.0,
            orbit_vtheta: 0.0,
            orbit_specific_energy: 0.0,
            orbit_escaped: false,
            power_demand: now.power,
            power_energy: now.energy,
            thrust_radial: 0.0,
            thrust_tangential: now.thrust,
            thrust_body_z: -now.thrust,
            center_of_mass_z: 0.0,
            inertia: [0.0; 3],
            ejection_time: self.last_ejection[0],
            ejection_bus_delta_v: self.last_ejection[1],
            ejection_bus_tip_off_rate: self.last_ejection[2],
        };
        let props = self.mass_properties(now.fuel);
        o.center_of_mass_z = props.center_of_mass_z;
        o.inertia = props.inertia;
        let t = self.t;
        if let Some(orbit) = self.orbit.as_ref() {
            let y = self.orbit_now;
            o.orbit_r = y[0];
            o.orbit_theta = y[1];
            o.orbit_vr = y[2];
            o.orbit_vtheta = y[3];
            o.orbit_specific_energy = crate::trajectory::dynamics::specific_energy(orbit.mu(), &y);
            o.orbit_escaped = orbit.escape_time().is_some_and(|te| te <= t);
            let [radial, tangential] = self.p.orbit_pointing.direction(&y);
            o.thrust_radial = now.thrust * radial;
            o.thrust_tangential = now.thrust * tangential;
        }
        o
    }

    /// Mass properties of what is attached now: the bus and the stages not yet released, the
    /// active one holding `active_fuel` kg.
    fn mass_properties(&self, active_fuel: f64) -> mass::MassProperties {
        let attached = self.p.stage_count - self.stage;
        let active_fuel = if self.state == StagingState::Exhausted { 0.0 } else { active_fuel };
        mass::MassProperties::of(&self.p, attached, active_fuel.max(0.0))
    }

    /// The model's dynamic state as 64-bit words (f64 bits, counts, 0/1 flags): everything that
    /// changes as it runs, not what [`Model::new`] derives from the parameters (circuit, drawn
    /// lifetimes, exhaust velocity) nor caches. [`Model::from_state`] with the same parameters
    /// gives back a model that continues bit for bit, in time independent of how long it ran.
    /// The layout is versioned by [`STATE_VERSION`].
    pub fn save_state(&self) -> Vec<u64> {
        let mut w = Vec::with_capacity(64 + 2 * self.planned.len() + 300);
        let reals = |w: &mut Vec<u64>, xs: &[f64]| w.extend(xs.iter().map(|x| x.to_bits()));
        w.push(u64::from(STATE_VERSION));
        w.push(self.planned.len() as u64);
        reals(&mut w, &self.planned);
        reals(&mut w, &self.fired);
        let i = &self.inputs;
        reals(&mut w, &[i.throttle, i.thrust_factor, i.power_available]);
        w.extend([u64::from(i.thrust_enable), u64::from(i.eject_command)]);
        w.push(self.t.to_bits());
        w.push(StagingState::ALL.iter().position(|s| *s == self.state).unwrap_or(0) as u64);
        w.extend([u64::from(self.stage), u64::from(self.ejected)]);
        let s = &self.seg;
        reals(&mut w, &s.words());
        reals(&mut w, &[self.phase_end, self.charge_span]);
        reals(&mut w, &self.last_ejection);
        w.push(u64::from(self.hold_zeta.is_some()));
        w.push(self.hold_zeta.unwrap_or(0.0).to_bits());
        reals(&mut w, &self.orbit_now);
        w.push(u64::from(self.escape_reported));
        w.push(u64::from(self.orbit.is_some()));
        if let Some(orbit) = &self.orbit {
            orbit.save_words(&mut w);
        }
        w
    }

    /// The model with parameters `p` in the state [`Model::save_state`] wrote.
    ///
    /// # Errors
    /// What [`Model::new`] returns for `p`; [`ModelError::State`] when the words are not a state
    /// of this layout version for a model with these parameters (wrong length or version, a
    /// flag or index out of range, inputs out of range).
    pub fn from_state(p: &Parameters, words: &[u64]) -> Result<Model, ModelError> {
        let mut m = Model::new(p)?;
        m.restore(words).ok_or_else(|| {
            ModelError::State(format!(
                "{} words are not a version-{STATE_VERSION} state of a model with these parameters",
                words.len()
            ))
        })?;
        m.inputs.validate()?;
        Ok(m)
    }

    fn restore(&mut self, words: &[u64]) -> Option<()> {
        fn real(w: &mut std::slice::Iter<'_, u64>) -> Option<f64> {
            w.next().map(|b| f64::from_bits(*b))
        }
        fn flag(w: &mut std::slice::Iter<'_, u64>) -> Option<bool> {
            match w.next()? {
                0 => Some(false),
                1 => Some(true),
                _ => None,
            }
        }
        let w = &mut words.iter();
        if *w.next()? != u64::from(STATE_VERSION) || *w.next()? != self.planned.len() as u64 {
            return None;
        }
        for x in self.planned.iter_mut().chain(self.fired.iter_mut()) {
            *x = real(w)?;
        }
        let (throttle, thrust_factor, power_available) = (real(w)?, real(w)?, real(w)?);
        self.inputs = Inputs {
            throttle,
            thrust_factor,
            power_available,
            thrust_enable: flag(w)?,
            eject_command: flag(w)?,
        };
        self.t = real(w)?;
        self.state = *StagingState::ALL.get(usize::try_from(*w.next()?).ok()?)?;
        self.stage = u32::try_from(*w.next()?).ok()?;
        self.ejected = u32::try_from(*w.next()?).ok()?;
        let n = self.p.stage_count;
        let exhausted = self.state == StagingState::Exhausted;
        if self.ejected > n || (exhausted && self.stage != n) || (!exhausted && self.stage >= n) {
            return None;
        }
        let mut seg = [0.0; Segment::WORDS];
        for x in &mut seg {
            *x = real(w)?;
        }
        self.seg = Segment::from_words(seg);
        let (end, span) = (real(w)?, real(w)?);
        self.phase_end = end;
        self.charge_span = span;
        for x in &mut self.last_ejection {
            *x = real(w)?;
        }
        let held = flag(w)?;
        let zeta = real(w)?;
        self.hold_zeta = held.then_some(zeta);
        for x in &mut self.orbit_now {
            *x = real(w)?;
        }
        self.escape_reported = flag(w)?;
        match (flag(w)?, self.orbit.as_mut()) {
            (true, Some(orbit)) => orbit.restore_words(w)?,
            (false, None) => {}
            _ => return None,
        }
        self.unfired_cache.replace(None);
        self.active_cache.replace(None);
        w.next().is_none().then_some(())
    }

    /// Caches the orbit state at the model time.
    /// Whether the segment burns fuel per second of firing as the prediction does (`zeta F / c`:
    /// throttle 1), so that the burn prepared at its start predicts every later point of it.
    fn burn_follows_prediction(&self, zeta: f64) -> bool {
        let s = &self.seg;
        if s.life_rate <= 0.0 {
            return true;
        }
        let predicted = zeta * self.p.thrust / self.c;
        let per_fire = s.flow / s.life_rate;
        (per_fire - predicted).abs() <= 1e-12 * predicted.max(f64::MIN_POSITIVE)
    }

    /// The success probability now from the active burn prepared at the segment's start (kept
    /// while the segment lasts); `None` when no stage fires.
    fn active_probability(
        &self,
        m_dropped: f64,
        unfired: u32,
        zeta: f64,
        law: &crate::success::Law,
    ) -> Option<f64> {
        if self.state != StagingState::Firing {
            return None;
        }
        let key = (self.stage, self.seg.t.to_bits(), zeta.to_bits(), m_dropped.to_bits(), unfired);
        let mut cache = self.active_cache.borrow_mut();
        if !matches!(&*cache, Some((k, _)) if *k == key) {
            let s = &self.seg;
            let burn = predictions::active_burn(
                &self.p,
                s.mass,
                s.fire,
                s.fuel,
                self.planned[self.stage as usize],
                zeta,
            );
            let prepared =
                crate::success::BurnInFlight::new(&burn, s.delta_v, self.p.delta_v_target, law);
            *cache = Some((key, prepared));
        }
        cache.as_ref().map(|(_, b)| b.probability(self.now().fire))
    }

    /// Runs `f` on the unfired stages' capacity (m/s) and success law from mass `m` (kg), kept
    /// while `m` and `unfired` stay.
    fn with_unfired<R>(
        &self,
        m: f64,
        unfired: u32,
        f: impl FnOnce(f64, &crate::success::Law) -> R,
    ) -> R {
        let mut cache = self.unfired_cache.borrow_mut();
        let stale =
            !matches!(&*cache, Some(c) if c.mass_bits == m.to_bits() && c.unfired == unfired);
        if stale {
            *cache = None;
        }
        let c = cache.get_or_insert_with(|| UnfiredCache {
            mass_bits: m.to_bits(),
            unfired,
            capacity: predictions::unfired_capacity(&self.p, m, unfired),
            law: predictions::unfired_law(&self.p, m, unfired, self.success_step),
        });
        f(c.capacity, &c.law)
    }

    fn refresh_orbit(&mut self) {
        let t = self.t;
        if let Some(orbit) = self.orbit.as_mut() {
            self.orbit_now = orbit.state_at(t);
        }
    }

    /// The closed-form state at the current time.
    fn now(&self) -> Segment {
        self.at(self.t)
    }

    /// The closed-form state at time `t` inside the current segment.
    fn at(&self, t: f64) -> Segment {
        let s = &self.seg;
        let tau = t - s.t;
        let burnt = s.flow * tau;
        let mass = s.mass - burnt;
        let fire = s.life_rate * tau;
        let delta_v =
            if burnt > 0.0 { s.delta_v + self.c * (s.mass / mass).ln() } else { s.delta_v };
        Segment {
            t,
            mass,
            fuel: s.fuel - burnt,
            fire: s.fire + fire,
            total_fire: s.total_fire + fire,
            delta_v,
            energy: s.energy + s.power * tau,
            ..*s
        }
    }

    /// Capacitor voltage now: rising through the charge as the stored energy grows linearly
    /// (`V = sqrt(V0^2 + (V1^2 - V0^2) tau / T)`, ideal power-limited charge), at the charge
    /// voltage while fusing, at the post-fuse voltage otherwise.
    fn voltage_now(&self) -> f64 {
        let v0 = self.seg.voltage;
        match self.state {
            StagingState::Charging => {
                let v1 = self.p.charge_voltage;
                let f = self.charge_done(self.t);
                (v0 * v0 + (v1 * v1 - v0 * v0) * f).sqrt()
            }
            _ => v0,
        }
    }

    /// Fraction of the charge delivered at time `t` of the current segment (charging): linear
    /// from the segment's start to the charge's end at the charger power in force. The charge's
    /// full-power span is thermal-fuse's (through the ESR); at a lower charger power it is taken
    /// to stretch as 1 / P with the delivered energy growing linearly, which is exact for an
    /// ideal charger and off by what the ESR takes otherwise (the loss thermal-fuse's charge
    /// counts). It does not depend on the communication step.
    fn charge_done(&self, t: f64) -> f64 {
        let s = &self.seg;
        let span = self.phase_end - s.t;
        if span > 0.0 {
            (s.charge + (1.0 - s.charge) * ((t - s.t) / span)).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// What the inputs give in the current state, `fuel` kg left in the active stage.
    ///
    /// Firing: the thrust `F throttle zeta duty` needs the bus power `P = F c / (2 eta_t eta_ppu)`
    /// (jet power over the thrusters' and the PPU's efficiencies); with less available, the
    /// thrusters run at their operating point the fraction `P_avail / P` of the time, so thrust,
    /// mass flow and lifetime use fall by that fraction (Isp fixed, as for the duty cycle).
    /// Charging: the charger draws `min(staging.chargePower, P_avail)`.
    fn rates(&self, fuel: f64) -> Rates {
        let idle = Rates { thrust: 0.0, life_rate: 0.0, power: 0.0, charge_speed: 0.0 };
        let available = self.inputs.power_available;
        match self.state {
            StagingState::Firing => {
                if !(self.inputs.thrust_enable && self.inputs.throttle > 0.0) {
                    return idle;
                }
                let f = self.p.thrust
                    * self.inputs.throttle
                    * self.inputs.thrust_factor
                    * self.p.duty_cycle;
                let f = if fuel > 0.0 { f } else { 0.0 };
                let demand =
                    f * self.c / (2.0 * self.p.thruster_efficiency * self.p.ppu_efficiency);
                if demand > available {
                    let k = available / demand;
                    Rates {
                        thrust: f * k,
                        life_rate: self.p.duty_cycle * k,
                        power: available,
                        charge_speed: 0.0,
                    }
                } else {
                    Rates {
                        thrust: f,
                        life_rate: self.p.duty_cycle,
                        power: demand,
                        charge_speed: 0.0,
                    }
                }
            }
            StagingState::Charging if self.charge_span > 0.0 => {
                let power = self.p.charge_power.min(available);
                Rates { power, charge_speed: power / self.p.charge_power, ..idle }
            }
            _ => idle,
        }
    }

    /// Restarts the closed-form segment at the current time with rates from the inputs, unless
    /// they are unchanged (so holding the same inputs never perturbs the solution). The orbit is
    /// restarted when its thrust changes or, with `mass_jump`, when a stage was dropped.
    fn rebase_if_changed(&mut self, mass_jump: bool) -> Result<(), ModelError> {
        let r = self.rates(self.now().fuel);
        let s = &self.seg;
        if !mass_jump && r.thrust == s.thrust && r.life_rate == s.life_rate && r.power == s.power {
            return Ok(());
        }
        self.rebase_with(mass_jump)
    }

    /// Restarts the closed-form segment at the current time (see [`Model::rebase_if_changed`]).
    fn rebase(&mut self) -> Result<(), ModelError> {
        self.rebase_with(false)
    }

    fn rebase_with(&mut self, mass_jump: bool) -> Result<(), ModelError> {
        let mut s = self.now();
        s.t = self.t;
        let r = self.rates(s.fuel);
        let thrust = r.thrust;
        s.thrust = thrust;
        s.flow = thrust / self.c;
        s.life_rate = r.life_rate;
        s.power = r.power;
        if self.state == StagingState::Charging {
            // The charge goes on from what is delivered, at the charger power now in force.
            s.charge = self.charge_done(self.t);
            self.phase_end = if s.charge >= 1.0 || self.charge_span <= 0.0 {
                self.t
            } else if r.charge_speed > 0.0 {
                self.t + (1.0 - s.charge) * self.charge_span / r.charge_speed
            } else {
                f64::INFINITY
            };
        }
        self.seg = s;
        if let Some(orbit) = self.orbit.as_mut()
            && (mass_jump || orbit.thrust() != thrust)
        {
            orbit.restart(self.t, s.mass, thrust)?;
        }
        self.refresh_orbit();
        Ok(())
    }

    /// Time of the next internal event under the current rates (infinite if none).
    fn next_event_time(&self) -> f64 {
        let s = &self.seg;
        match self.state {
            StagingState::Firing => {
                let i = self.stage as usize;
                let stop = self.lifetimes[i].min(self.planned[i]);
                let mut t = f64::INFINITY;
                if s.fire >= stop || s.fuel <= 0.0 {
                    return s.t.max(self.t);
                }
                if s.life_rate > 0.0 {
                    t = t.min(s.t + (stop - s.fire) / s.life_rate);
                }
                if s.flow > 0.0 {
                    t = t.min(s.t + s.fuel / s.flow);
                }
                t
            }
            StagingState::Charging | StagingState::Fusing => self.phase_end,
            StagingState::Exhausted => f64::INFINITY,
        }
    }

    /// Applies the event at the current time.
    fn apply_event(&mut self, report: &mut StepReport) -> Result<(), ModelError> {
        match self.state {
            StagingState::Firing => {
                // Exactness: land the firing clock or the fuel on its bound.
                self.stop_firing()
            }
            StagingState::Charging => {
                self.seg = self.now();
                self.seg.voltage = self.p.charge_voltage;
                self.state = StagingState::Fusing;
                self.phase_end = self.t + self.circuit.fuse_time;
                self.rebase()
            }
            StagingState::Fusing => {
                let now = self.now();
                let dropped = self.p.stage_dry_mass + now.fuel.max(0.0);
                let rest = now.mass - dropped;
                self.seg = Segment {
                    mass: now.mass - dropped,
                    fuel: self.p.stage_fuel_mass,
                    fire: 0.0,
                    voltage: self.circuit.voltage_after_fuse,
                    ..now
                };
                self.ejected += 1;
                self.stage += 1;
                self.hold_zeta = None;
                let lateral = self.mass_properties(self.p.stage_fuel_mass).inertia[0];
                let (dv, rate) = mass::ejection_kick(&self.p, dropped, rest, lateral);
                self.last_ejection = [self.t, dv, rate];
                report.stages_released += 1;
                report.last_release_time = Some(self.t);
                self.phase_end = f64::INFINITY;
                if self.stage >= self.p.stage_count {
                    self.state = StagingState::Exhausted;
                    self.seg.fuel = 0.0;
                    report.exhausted_time = Some(self.t);
                } else {
                    self.state = StagingState::Firing;
                    self.rebase_with(true)?;
                    self.decide(false)?;
                    return Ok(());
                }
                self.rebase_with(true)
            }
            StagingState::Exhausted => Ok(()),
        }
    }

    /// The policy decisions at the current time (after an input change or at a stage start):
    /// an eject command, immediate eject on degradation, or the hold-and-eject hold time.
    /// Returns whether firing was stopped.
    fn decide(&mut self, eject: bool) -> Result<bool, ModelError> {
        if self.state != StagingState::Firing {
            return Ok(false);
        }
        let zeta = self.inputs.thrust_factor;
        let i = self.stage as usize;
        let done = self.now().fire >= self.lifetimes[i].min(self.planned[i]);
        if eject || done || (self.p.policy == Policy::ImmediateEject && zeta < 1.0) {
            self.stop_firing()?;
            return Ok(true);
        }
        if self.p.policy == Policy::HoldAndEject && zeta < 1.0 && self.hold_zeta != Some(zeta) {
            self.hold_zeta = Some(zeta);
            let now = self.now();
            // A stage with no thrust left has nothing to hold for: eject it.
            let t_plus = if zeta > 0.0 {
                policy::hold_time(&self.p, self.stage + 1, now.delta_v, zeta)
            } else {
                0.0
            };
            if t_plus <= 0.0 {
                self.stop_firing()?;
                return Ok(true);
            }
            self.planned[self.stage as usize] = now.fire + t_plus;
        }
        Ok(false)
    }

    /// Ends the active stage's firing now and starts charging the capacitor.
    fn stop_firing(&mut self) -> Result<(), ModelError> {
        let mut now = self.now();
        let i = self.stage as usize;
        // Snap the clock and the fuel onto the bound they reached (rounding of the event time).
        let stop = self.lifetimes[i].min(self.planned[i]);
        if (now.fire - stop).abs() <= 1e-9 * stop.max(1.0) {
            now.fire = stop;
        }
        if now.fuel.abs() <= 1e-12 * self.p.stage_fuel_mass.max(1e-30) {
            now.fuel = 0.0;
        }
        self.fired[i] = now.fire;
        now.charge = 0.0;
        self.seg = now;
        self.state = StagingState::Charging;
        self.charge_span = if self.seg.voltage <= 0.0 {
            self.circuit.charge_time_from_empty
        } else if self.seg.voltage < self.p.charge_voltage {
            self.circuit.recharge_time
        } else {
            0.0
        };
        // The charge's end at the full charger power; `rebase` sets it for the power in force.
        self.phase_end = self.t + self.charge_span;
        self.rebase_with(false)
    }
}
