//! The time-domain model the FMU exports ([`staging::model`]), run on the design at a fixed
//! communication step as a system simulator would drive it, with an optional schedule of input
//! changes (throttle, thrustFactor, thrustEnable, ejectCommand, power.available) so that the
//! staging policies and a power budget can be tried without an FMI importer.

use crate::design::Design;
use crate::error::DesignError;
use serde::{Deserialize, Serialize};
use staging::constants::{DAY, HOUR, JULIAN_YEAR};
use staging::model::{Inputs, Model, Outputs};
use std::fmt;
use std::str::FromStr;

/// One of the model's inputs (the FMU's input variables).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "camelCase")]
pub enum InputName {
    /// `throttle`, 0..=1, relative to the design's operating thrust.
    Throttle,
    /// `thrustFactor`, 0..=1: degradation of the active stage.
    ThrustFactor,
    /// `thrustEnable`: 0 = a missed-thrust period.
    ThrustEnable,
    /// `ejectCommand`: a rising edge ejects the active stage.
    EjectCommand,
    /// `power.available`, W: bus power for propulsion.
    PowerAvailable,
}

impl InputName {
    /// The FMU variable name.
    pub fn id(self) -> &'static str {
        match self {
            InputName::Throttle => "throttle",
            InputName::ThrustFactor => "thrustFactor",
            InputName::ThrustEnable => "thrustEnable",
            InputName::EjectCommand => "ejectCommand",
            InputName::PowerAvailable => "power.available",
        }
    }
}

/// An input change at a time: `--input 100h:thrustFactor=0.75`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InputChange {
    /// When it takes effect (mission clock), s.
    pub time_s: f64,
    /// Which input.
    pub input: InputName,
    /// The new value (booleans as 0 or 1).
    pub value: f64,
}

/// Why an `--input` argument was not understood.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "--input {given:?}: {why}; expected TIME:NAME=VALUE with TIME in s, h or d (e.g. 100h), NAME \
     one of throttle, thrustFactor, thrustEnable, ejectCommand (0 to 1) and power.available (W, \
     >= 0), e.g. 100h:thrustFactor=0.75 or 0:power.available=3"
)]
pub struct InputChangeError {
    /// The argument as given.
    pub given: String,
    /// What is wrong.
    pub why: String,
}

impl FromStr for InputChange {
    type Err = InputChangeError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = |why: &str| InputChangeError { given: s.into(), why: why.into() };
        let (time, rest) = s.split_once(':').ok_or_else(|| err("no `:` after the time"))?;
        let (name, value) = rest.split_once('=').ok_or_else(|| err("no `=` before the value"))?;
        let time = time.trim();
        let (num, scale) = if let Some(t) = time.strip_suffix('d') {
            (t, DAY)
        } else if let Some(t) = time.strip_suffix('h') {
            (t, HOUR)
        } else {
            (time.strip_suffix('s').unwrap_or(time), 1.0)
        };
        let t: f64 = num.trim().parse().map_err(|_| err("the time is not a number"))?;
        if !(t.is_finite() && t >= 0.0) {
            return Err(err("the time must be >= 0"));
        }
        let input = match name.trim() {
            "throttle" => InputName::Throttle,
            "thrustFactor" | "thrust_factor" => InputName::ThrustFactor,
            "thrustEnable" | "thrust_enable" => InputName::ThrustEnable,
            "ejectCommand" | "eject_command" => InputName::EjectCommand,
            "power.available" | "power_available" => InputName::PowerAvailable,
            _ => return Err(err("unknown input name")),
        };
        let value: f64 = match value.trim() {
            "true" => 1.0,
            "false" => 0.0,
            v => v.parse().map_err(|_| err("the value is not a number"))?,
        };
        if input == InputName::PowerAvailable {
            if !(value.is_finite() && value >= 0.0) {
                return Err(err("power.available must be a finite power >= 0 W"));
            }
            return Ok(InputChange { time_s: t * scale, input, value });
        }
        let bounded = matches!(input, InputName::Throttle | InputName::ThrustFactor);
        if !(value.is_finite() && (0.0..=1.0).contains(&value))
            || (!bounded && value != 0.0 && value != 1.0)
        {
            return Err(err(if bounded {
                "the value must be from 0 to 1"
            } else {
                "a boolean input takes 0, 1, true or false"
            }));
        }
        Ok(InputChange { time_s: t * scale, input, value })
    }
}

impl fmt::Display for InputChange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}h:{}={}", self.time_s / HOUR, self.input.id(), self.value)
    }
}

/// How long and how finely to run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulateOptions {
    /// Communication step, s.
    pub step_s: f64,
    /// Time limit on the mission clock, s (the run also ends at escape or when no stage is left).
    pub max_time_s: f64,
    /// Seed of the stage lifetimes (0: every stage lives the mean lifetime).
    pub lifetime_seed: u64,
    /// Input changes, applied at their times (the communication step is split there).
    pub inputs: Vec<InputChange>,
}

impl Default for SimulateOptions {
    fn default() -> Self {
        Self { step_s: 6.0 * HOUR, max_time_s: 400.0 * DAY, lifetime_seed: 0, inputs: vec![] }
    }
}

impl SimulateOptions {
    /// The defaults with the design's own horizon ([`horizon_s`]) and a step that covers it
    /// ([`step_for`]).
    pub fn for_design(d: &Design) -> Self {
        let max_time_s = horizon_s(d, &[]);
        Self { max_time_s, step_s: step_for(max_time_s), ..Self::default() }
    }
}

/// What `stagesim simulate` asks, in its flags' names and units.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct SimulateRequest {
    /// Communication step, h (> 0) [default: 6, or longer when the horizon would take more than
    /// 200 000 steps].
    #[cfg_attr(feature = "clap", arg(long, value_name = "H", allow_negative_numbers = true))]
    pub step_h: Option<f64>,

    /// Simulated time limit, days (> 0; the run also ends at escape or when no stage is left;
    /// the output says which ended it) [default: the design's horizon, every stage fired to its
    /// lifetime + 4 sigma with its charge and fuse, plus 25 %].
    #[cfg_attr(feature = "clap", arg(long, value_name = "DAYS", allow_negative_numbers = true))]
    pub max_days: Option<f64>,

    /// Seed of the stage lifetimes (0: every stage has the mean lifetime).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0))]
    pub lifetime_seed: u64,

    /// Change an input at a time, e.g. `--input 100h:thrustFactor=0.75` or
    /// `--input 0:power.available=3` (repeatable; TIME in s, h or d; NAME throttle | thrustFactor
    /// | thrustEnable | ejectCommand | power.available (W), the FMU's inputs).
    /// The throttle is relative to the design's operating thrust (thrust_mn x throttle).
    #[cfg_attr(feature = "clap", arg(long = "input", value_name = "TIME:NAME=VALUE"))]
    #[serde(rename = "input", with = "serde_with::As::<Vec<serde_with::DisplayFromStr>>")]
    pub inputs: Vec<InputChange>,
}

impl SimulateRequest {
    /// The run's options in SI: the design's horizon and its step unless given.
    ///
    /// # Errors
    /// [`DesignError::Option`] for a step or time limit that is not a finite value > 0.
    pub fn options(&self, d: &Design) -> Result<SimulateOptions, DesignError> {
        for (name, v, unit) in
            [("--step-h", self.step_h, "h"), ("--max-days", self.max_days, "days")]
        {
            if let Some(v) = v
                && !(v.is_finite() && v > 0.0)
            {
                return Err(DesignError::Option {
                    name,
                    value: v.to_string(),
                    accepted: format!("must be a finite number > 0 {unit}"),
                });
            }
        }
        let max_time_s =
            self.max_days.map_or_else(|| horizon_s(d, &self.inputs), |days| days * DAY);
        Ok(SimulateOptions {
            step_s: self.step_h.map_or_else(|| step_for(max_time_s), |h| h * HOUR),
            max_time_s,
            lifetime_seed: self.lifetime_seed,
            inputs: self.inputs.clone(),
        })
    }

    /// [`simulate`] with [`Self::options`].
    ///
    /// # Errors
    /// As [`Self::options`] and [`simulate`].
    pub fn run(&self, d: &Design) -> Result<Simulation, DesignError> {
        simulate(d, &self.options(d)?)
    }
}

/// Most communication steps a run at the default step takes over its horizon.
pub const DEFAULT_STEPS: f64 = 200_000.0;

/// The default communication step for a run to `max_time_s`: 6 h, or longer when the horizon
/// would take more than [`DEFAULT_STEPS`] steps (a very slow design), s. The model resolves its
/// events inside a step, so the step sets only how often the outputs are sampled.
pub fn step_for(max_time_s: f64) -> f64 {
    (6.0 * HOUR).max(max_time_s / DEFAULT_STEPS)
}

/// How far past the nominal end of the stack a run's horizon reaches (a fraction of it).
pub const HORIZON_MARGIN: f64 = 0.25;

/// The longest horizon a design gets, s (100 years): a stack whose staging takes longer (a
/// charger of nanowatts, a duty cycle of 1e-4) is judged by what it does in a century, which
/// keeps every run bounded in time.
pub const MAX_HORIZON_S: f64 = 100.0 * JULIAN_YEAR;

/// The time limit that lets a run of `d` end by itself (escape or the stack spent), s: every
/// stage fired to its lifetime plus 4 sigma on the mission clock (`(L + 4 sigma_L) / d`), one
/// charge from empty (thermal-fuse's, through the ESR) and one fuse per stage, plus
/// [`HORIZON_MARGIN`], after the last input change, at most [`MAX_HORIZON_S`]; stretched by the
/// thrusters' bus power over the least `power.available` an input change gives (the thrusters
/// then fire that fraction of the time). A run that reaches it is still flying stages: below the
/// cap the limit is never what decides whether a design escapes.
pub fn horizon_s(d: &Design, inputs: &[InputChange]) -> f64 {
    let st = &d.stack;
    let life = (st.lifetime_s + 4.0 * st.lifetime_sigma_s) / d.propulsion.duty_cycle;
    // The charge from empty through the ESR, as the model times it; a fuse takes seconds.
    let cap = d.fuse_design().capacitor;
    let source = thermal_fuse::ChargeSource {
        bus_power_w: d.release.charge_power_w,
        current_limit_a: None,
        efficiency: 1.0,
    };
    let charge =
        thermal_fuse::charge(&cap, &source, 0.0, cap.initial_voltage_v).map_or(0.0, |c| c.time_s);
    let least_power = inputs
        .iter()
        .filter(|c| c.input == InputName::PowerAvailable)
        .map(|c| c.value)
        .fold(f64::INFINITY, f64::min);
    let stretch = (d.propulsion.bus_power_w / least_power).max(1.0);
    let charge_stretch = (d.release.charge_power_w / least_power).max(1.0);
    let per_stage = life * stretch + charge * charge_stretch + 10.0;
    let last_input = inputs.iter().map(|c| c.time_s).fold(0.0, f64::max);
    (last_input + (1.0 + HORIZON_MARGIN) * f64::from(st.count) * per_stage).min(MAX_HORIZON_S)
}

/// Most communication steps one run may take (a bounded run: a smaller step or a longer limit
/// is refused with this number).
pub const MAX_STEPS: f64 = 5.0e6;

/// The model's outputs at one communication point (FMU output names in the docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Snapshot {
    /// Mission clock, s.
    pub time_s: f64,
    /// `mass`, kg.
    pub mass_kg: f64,
    /// `fuelMass`: fuel on board, kg.
    pub fuel_mass_kg: f64,
    /// `thrust`, N.
    pub thrust_n: f64,
    /// `deltaV` delivered, m/s.
    pub delta_v_m_s: f64,
    /// `deltaVCapacity`: predicted further Delta-V, m/s.
    pub delta_v_capacity_m_s: f64,
    /// `activeStage` (1-based, 0 when none is left).
    pub active_stage: u32,
    /// `stagesEjected`.
    pub stages_ejected: u32,
    /// `totalFiringTime`, s.
    pub total_firing_time_s: f64,
    /// `successProbability`.
    pub success_probability: f64,
    /// `stagingState` (`firing`, `charging`, `fusing`, `exhausted`).
    pub staging_state: &'static str,
    /// `orbit.r`, m (0 with the orbit off).
    pub orbit_r_m: f64,
    /// `orbit.specificEnergy`, J/kg.
    pub orbit_specific_energy_j_per_kg: f64,
    /// `orbit.escaped`.
    pub orbit_escaped: bool,
    /// `power.demand`: bus power propulsion draws, W.
    pub power_demand_w: f64,
    /// `power.energyDrawn`: bus energy drawn since the start, J.
    pub power_energy_drawn_j: f64,
}

impl Snapshot {
    fn of(t: f64, o: &Outputs) -> Self {
        Snapshot {
            time_s: t,
            mass_kg: o.mass,
            fuel_mass_kg: o.fuel_mass,
            thrust_n: o.thrust,
            delta_v_m_s: o.delta_v,
            delta_v_capacity_m_s: o.delta_v_capacity,
            active_stage: o.active_stage,
            stages_ejected: o.stages_ejected,
            total_firing_time_s: o.total_firing_time,
            success_probability: o.success_probability,
            staging_state: o.staging_state.id(),
            orbit_r_m: o.orbit_r,
            orbit_specific_energy_j_per_kg: o.orbit_specific_energy,
            power_demand_w: o.power_demand,
            power_energy_drawn_j: o.power_energy,
            orbit_escaped: o.orbit_escaped,
        }
    }
}

/// What ended the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Ending {
    /// The embedded orbit reached zero specific energy.
    Escape,
    /// No stage is left.
    StagesSpent,
    /// The time limit, before escape or the end of the stack.
    TimeLimit,
}

impl Ending {
    /// Words for tables.
    pub fn text(self) -> &'static str {
        match self {
            Ending::Escape => "escape",
            Ending::StagesSpent => "all stages spent",
            Ending::TimeLimit => "time limit reached (no escape, stages left)",
        }
    }
}

/// A run of the time-domain model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Simulation {
    /// The options it ran with.
    pub options: SimulateOptions,
    /// Communication steps taken.
    pub steps: usize,
    /// `staging.fuseTime`: fuse time of one release, s (thermal-fuse, calculated parameter).
    pub fuse_time_s: f64,
    /// `mission.deltaVTarget`, m/s.
    pub delta_v_target_m_s: f64,
    /// What ended the run.
    pub ending: Ending,
    /// Escape on the mission clock, s (only when the orbit escaped).
    pub escape_time_s: Option<f64>,
    /// When the last stage was spent, s.
    pub exhausted_time_s: Option<f64>,
    /// When each stage was released, s.
    pub release_times_s: Vec<f64>,
    /// Outputs after initialization (t = 0, the inputs at t = 0 applied).
    pub initial: Snapshot,
    /// Outputs at the end: at the escape or the last stage's end when the run ended there (the
    /// model finds that event exactly), else at the last communication point.
    pub last: Snapshot,
    /// The FMU parameter start values that run the same design in the FMU, by FMI variable name
    /// (units as modelDescription.xml declares them: SI).
    #[serde(serialize_with = "as_map")]
    pub fmu_parameters: Vec<(&'static str, crate::design::FmuValue)>,
    /// Every communication point (for CSV and plots; not in the JSON).
    #[serde(skip)]
    pub samples: Vec<Snapshot>,
}

/// A list of (name, value) pairs as a JSON object, in list order.
fn as_map<S: serde::Serializer>(
    pairs: &[(&'static str, crate::design::FmuValue)],
    s: S,
) -> Result<S::Ok, S::Error> {
    s.collect_map(pairs.iter().map(|(k, v)| (*k, v)))
}

fn apply(inputs: &mut Inputs, c: &InputChange) {
    match c.input {
        InputName::Throttle => inputs.throttle = c.value,
        InputName::ThrustFactor => inputs.thrust_factor = c.value,
        InputName::ThrustEnable => inputs.thrust_enable = c.value != 0.0,
        InputName::EjectCommand => inputs.eject_command = c.value != 0.0,
        InputName::PowerAvailable => inputs.power_available = c.value,
    }
}

/// Runs the design's time-domain model (the FMU's).
///
/// # Errors
/// [`DesignError::Option`] for a step or limit out of range or more than [`MAX_STEPS`] steps;
/// [`DesignError::Model`] when the model rejects the design (e.g. the capacitor cannot fuse
/// the wires) or an input.
pub fn simulate(d: &Design, o: &SimulateOptions) -> Result<Simulation, DesignError> {
    let bad = |name, value: f64, accepted: &str| DesignError::Option {
        name,
        value: value.to_string(),
        accepted: accepted.into(),
    };
    if !(o.step_s.is_finite() && o.step_s > 0.0) {
        return Err(bad("communication step (s)", o.step_s, "must be > 0"));
    }
    if o.lifetime_seed > i32::MAX as u64 {
        return Err(DesignError::Option {
            name: "lifetime seed",
            value: o.lifetime_seed.to_string(),
            accepted: format!("0 to {} (the FMU's stage.lifetimeSeed is an FMI Integer)", i32::MAX),
        });
    }
    if !(o.max_time_s.is_finite() && o.max_time_s > 0.0) {
        return Err(bad("time limit (s)", o.max_time_s, "must be > 0"));
    }
    if o.max_time_s / o.step_s > MAX_STEPS {
        return Err(bad(
            "time limit / communication step",
            o.max_time_s / o.step_s,
            &format!("at most {MAX_STEPS} steps per run: raise the step or lower the limit"),
        ));
    }
    let mut p = d.model_parameters();
    p.lifetime_seed = o.lifetime_seed;
    let mut model = Model::new(&p)?;
    let mut changes = o.inputs.clone();
    changes.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    let mut inputs = Inputs::default();
    let mut next = 0;
    while next < changes.len() && changes[next].time_s <= 0.0 {
        apply(&mut inputs, &changes[next]);
        next += 1;
    }
    model.set_inputs(&inputs)?;
    let initial = Snapshot::of(0.0, &model.outputs());
    let mut samples = vec![initial.clone()];
    let (mut escape, mut exhausted, mut releases) = (None, None, Vec::new());
    let mut steps = 0;
    let mut at_event = None;
    while model.time() < o.max_time_s && escape.is_none() && exhausted.is_none() {
        let t = model.time();
        // The step ends at the next communication point, the next input change or the limit.
        let mut t_next = ((t / o.step_s).floor() + 1.0) * o.step_s;
        if let Some(c) = changes.get(next) {
            t_next = t_next.min(c.time_s);
        }
        let t_next = t_next.min(o.max_time_s);
        let before = model.clone();
        let report = model.step(t, (t_next - t).max(0.0))?;
        steps += 1;
        escape = escape.or(report.escape_time);
        exhausted = exhausted.or(report.exhausted_time);
        // The run ends at the event, not at the end of its step: the model's state there.
        if let Some(te) = escape.or(exhausted).filter(|te| *te < model.time()) {
            let mut m = before;
            m.step(t, (te - t).max(0.0))?;
            at_event = Some(Snapshot::of(te, &m.outputs()));
        }
        if report.stages_released > 0 {
            releases.push(report.last_release_time.unwrap_or(model.time()));
        }
        let mut changed = false;
        while next < changes.len() && changes[next].time_s <= model.time() {
            apply(&mut inputs, &changes[next]);
            next += 1;
            changed = true;
        }
        if changed {
            model.set_inputs(&inputs)?;
        }
        samples
            .push(at_event.clone().unwrap_or_else(|| Snapshot::of(model.time(), &model.outputs())));
    }
    let ending = if escape.is_some() {
        Ending::Escape
    } else if exhausted.is_some() {
        Ending::StagesSpent
    } else {
        Ending::TimeLimit
    };
    let last = samples.last().cloned().unwrap_or_else(|| initial.clone());
    Ok(Simulation {
        options: o.clone(),
        steps,
        fuse_time_s: model.fuse_time(),
        delta_v_target_m_s: p.delta_v_target,
        ending,
        escape_time_s: escape,
        exhausted_time_s: exhausted,
        release_times_s: releases,
        fmu_parameters: {
            // The run's lifetime draws are part of what the FMU must be given to repeat it.
            let mut v = d.fmu_parameters();
            v.push((
                "stage.lifetimeSeed",
                crate::design::FmuValue::Integer(o.lifetime_seed as i64),
            ));
            v
        },
        initial,
        last,
        samples,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn input_changes_parse_with_units() {
        let c: InputChange = "100h:thrustFactor=0.75".parse().unwrap();
        assert_eq!((c.time_s, c.input, c.value), (360_000.0, InputName::ThrustFactor, 0.75));
        let c: InputChange = "2d:thrustEnable=false".parse().unwrap();
        assert_eq!((c.time_s, c.value), (172_800.0, 0.0));
        let c: InputChange = "30:ejectCommand=1".parse().unwrap();
        assert_eq!(c.time_s, 30.0);
        let c: InputChange = "1d:power.available=3.5".parse().unwrap();
        assert_eq!((c.time_s, c.input, c.value), (86_400.0, InputName::PowerAvailable, 3.5));
        for bad in [
            "1h:power.available=-1",
            "100h",
            "100h:throttle",
            "x:throttle=1",
            "1h:thrust=1",
            "1h:throttle=2",
            "1h:ejectCommand=0.5",
            "-1h:throttle=1",
        ] {
            let e = bad.parse::<InputChange>().unwrap_err().to_string();
            assert!(e.contains("expected TIME:NAME=VALUE"), "{bad}: {e}");
        }
    }

    #[test]
    fn half_the_thrusters_power_halves_the_thrust_and_delays_the_escape() {
        let d = Design::default_design();
        let base = SimulateOptions { max_time_s: 800.0 * 86_400.0, ..SimulateOptions::default() };
        let full = simulate(&d, &base).unwrap();
        let half_w = d.propulsion.bus_power_w / 2.0;
        let change = InputChange { time_s: 0.0, input: InputName::PowerAvailable, value: half_w };
        let half = simulate(&d, &SimulateOptions { inputs: vec![change], ..base }).unwrap();
        assert!(half.initial.power_demand_w <= half_w && half.initial.power_demand_w > 0.0);
        assert!((half.initial.thrust_n - full.initial.thrust_n / 2.0).abs() < 1e-15);
        // The escape comes later, and at the lower acceleration takes a little more Delta-V
        // (a slower spiral is closer to the circular-orbit speed), so more energy.
        assert_eq!((full.ending, half.ending), (Ending::Escape, Ending::Escape));
        assert!(half.last.time_s > 1.9 * full.last.time_s);
        assert!(half.last.delta_v_m_s >= full.last.delta_v_m_s);
        assert!(half.last.power_energy_drawn_j >= full.last.power_energy_drawn_j);
    }

    #[test]
    fn a_missed_thrust_start_value_is_in_the_first_sample() {
        let d = Design::default_design();
        let o = SimulateOptions {
            max_time_s: 86_400.0,
            inputs: vec!["0h:thrustEnable=false".parse().unwrap()],
            ..SimulateOptions::default()
        };
        let s = simulate(&d, &o).unwrap();
        assert_eq!(s.initial.thrust_n, 0.0);
        assert_eq!(s.last.delta_v_m_s, 0.0);
        assert_eq!(s.ending, Ending::TimeLimit);
    }

    #[test]
    fn an_input_change_splits_the_step_at_its_time() {
        // Thrust off from 3 h to 9 h, 6 h steps: the model fires exactly 3 h + (24 - 9) h = 18 h.
        let d = Design::default_design();
        let o = SimulateOptions {
            max_time_s: 86_400.0,
            inputs: vec![
                "3h:thrustEnable=0".parse().unwrap(),
                "9h:thrustEnable=1".parse().unwrap(),
            ],
            ..SimulateOptions::default()
        };
        let s = simulate(&d, &o).unwrap();
        assert!(
            (s.last.total_firing_time_s - 18.0 * 3600.0).abs() < 1e-6,
            "{}",
            s.last.total_firing_time_s
        );
    }
}
