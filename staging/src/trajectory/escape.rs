//! Low-thrust escape spirals with and without staging (thesis section 3.1, paper section VI).
//!
//! The spacecraft starts on a circular orbit and thrusts continuously along a pointing law until
//! the specific energy reaches zero (thesis eq 3.9), located to the integrator's event tolerance.
//! With staging, stage `i` fires for its lifetime `L` (or until its fuel is gone); at its end its
//! dry mass and any unburnt fuel are dropped and the next stage fires (paper section II). Stage
//! release is taken as instantaneous (the fuse and spring times are seconds against 500 h).

use super::dynamics::{
    MASS, MassFlow, PlanarDynamics, PolarState, THETA, circular_state, gravity, specific_energy,
};
use super::error::TrajectoryError;
use super::integrator::{Crossing, Dop853, Event, Stats, Stop, Tolerances};
use super::pointing::{PointedThrust, PointingLaw};

/// How thrust and mass interact.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum PropulsionModel {
    /// Constant propulsive acceleration `F / m0`, no mass change (the model behind paper Table 2).
    ConstantAcceleration,
    /// Constant thrust `F` with mass flow `F / c` (thesis eq 3.7).
    MassLoss,
}

/// A stack of identical stages fired one after another.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Staging {
    /// Number of stages.
    pub stages: u32,
    /// Dry mass of one stage (kg), dropped at its end of life.
    pub dry_mass: f64,
    /// Fuel loaded in one stage (kg); unburnt fuel is dropped with the stage.
    pub fuel_mass: f64,
    /// Firing lifetime of one stage (s).
    pub lifetime: f64,
}

/// An escape problem: start on a circular orbit, thrust until escape.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EscapeProblem {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Initial circular orbit radius (m).
    pub r0: f64,
    /// Initial (wet) mass (kg).
    pub m0: f64,
    /// Thrust (N).
    pub thrust: f64,
    /// Exhaust velocity `c = g0 Isp` (m/s).
    pub exhaust_velocity: f64,
    /// Pointing law.
    pub pointing: PointingLaw,
    /// Thrust/mass model.
    pub model: PropulsionModel,
    /// Staging; `None` = one unstaged system firing until escape.
    pub staging: Option<Staging>,
    /// Integrator settings.
    pub tolerances: Tolerances,
    /// Give up (not escaped) after this time (s).
    pub max_time: f64,
}

impl EscapeProblem {
    /// The paper's Table 1 baseline from GEO: m0 4 kg, F 0.64 mN, Isp 1000 s, angular pointing,
    /// constant thrust with mass loss, unstaged, rtol = atol = 1e-10 on the SI state.
    pub fn geo_baseline() -> Self {
        Self {
            mu: super::dynamics::MU_EARTH,
            r0: super::dynamics::R_GEO,
            m0: 4.0,
            thrust: 0.64e-3,
            exhaust_velocity: 1000.0 * super::dynamics::G0,
            pointing: PointingLaw::Angular,
            model: PropulsionModel::MassLoss,
            staging: None,
            tolerances: Tolerances {
                rtol: 1e-10,
                atol: 1e-10,
                max_step: f64::INFINITY,
                event_time_tol: 1e-6,
                max_steps: 10_000_000,
            },
            max_time: 20.0 * crate::constants::JULIAN_YEAR,
        }
    }

    /// The baseline stack of ARCHITECTURE.md: `stages` stages of 0.1 kg dry mass, lifetime 500 h, fuel
    /// `F L / c` per stage.
    pub fn baseline_staging(&self, stages: u32) -> Staging {
        let lifetime = 500.0 * crate::constants::HOUR;
        Staging {
            stages,
            dry_mass: 0.1,
            fuel_mass: self.thrust * lifetime / self.exhaust_velocity,
            lifetime,
        }
    }

    /// Initial propulsive acceleration `F / m0` (m/s^2).
    pub fn initial_acceleration(&self) -> f64 {
        self.thrust / self.m0
    }

    /// Ratio of propulsive to gravitational acceleration at the start, `gamma` (paper eq 23).
    pub fn gamma(&self) -> f64 {
        self.initial_acceleration() / gravity(self.mu, self.r0)
    }

    fn validate(&self) -> Result<(), TrajectoryError> {
        let pos = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(TrajectoryError::invalid(name, v, "(0, inf)"))
            }
        };
        pos("mu", self.mu)?;
        pos("r0", self.r0)?;
        pos("m0", self.m0)?;
        pos("thrust", self.thrust)?;
        pos("exhaust_velocity", self.exhaust_velocity)?;
        pos("max_time", self.max_time)?;
        if let Some(s) = self.staging {
            if s.stages == 0 {
                return Err(TrajectoryError::invalid("staging.stages", 0.0, "1.."));
            }
            pos("staging.lifetime", s.lifetime)?;
            if !(s.dry_mass.is_finite() && s.dry_mass >= 0.0) {
                return Err(TrajectoryError::invalid("staging.dry_mass", s.dry_mass, "[0, inf)"));
            }
            if !(s.fuel_mass.is_finite() && s.fuel_mass >= 0.0) {
                return Err(TrajectoryError::invalid("staging.fuel_mass", s.fuel_mass, "[0, inf)"));
            }
            let stack = f64::from(s.stages) * (s.dry_mass + s.fuel_mass);
            if stack >= self.m0 {
                return Err(TrajectoryError::invalid(
                    "staging (stages x (dry + fuel) mass, kg)",
                    stack,
                    "below m0",
                ));
            }
        }
        Ok(())
    }
}

/// Why a stage stopped firing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum StageEnd {
    /// It reached its lifetime and was dropped.
    Lifetime,
    /// Its fuel ran out before its lifetime; it was dropped.
    FuelExhausted,
    /// Escape was reached while it fired (it stays attached).
    Escape,
    /// The time limit was reached while it fired.
    TimeLimit,
}

/// One stage's firing.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StageRecord {
    /// Stage number, 1-based.
    pub index: u32,
    /// Firing start (s).
    #[cfg_attr(feature = "serde", serde(rename = "start_s"))]
    pub start: f64,
    /// Firing end (s).
    #[cfg_attr(feature = "serde", serde(rename = "end_s"))]
    pub end: f64,
    /// Spacecraft mass at the end of firing, before the drop (kg).
    #[cfg_attr(feature = "serde", serde(rename = "mass_at_end_kg"))]
    pub mass_at_end: f64,
    /// Unburnt fuel dropped with the stage (kg).
    #[cfg_attr(feature = "serde", serde(rename = "unburnt_fuel_kg"))]
    pub unburnt_fuel: f64,
    /// Why it stopped.
    pub reason: StageEnd,
}

/// Outcome of an escape propagation.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EscapeResult {
    /// Whether specific energy reached zero.
    pub escaped: bool,
    /// Escape time, or the time propagation stopped (s).
    #[cfg_attr(feature = "serde", serde(rename = "end_time_s"))]
    pub time: f64,
    /// Total firing time (s); equals `time` for continuous thrust.
    #[cfg_attr(feature = "serde", serde(rename = "firing_time_s"))]
    pub firing_time: f64,
    /// State at that time.
    #[cfg_attr(
        feature = "serde",
        serde(rename = "final_state_r_m_theta_rad_vr_m_s_vtheta_m_s_mass_kg")
    )]
    pub final_state: PolarState,
    /// Final mass (kg).
    #[cfg_attr(feature = "serde", serde(rename = "final_mass_kg"))]
    pub final_mass: f64,
    /// Delta-V delivered (m/s): `sum c ln(m_start / m_end)` over the firings with mass loss (the
    /// rocket equation holds for any thrust direction), `a_p t` at constant acceleration.
    #[cfg_attr(feature = "serde", serde(rename = "delta_v_m_s"))]
    pub delta_v: f64,
    /// Revolutions about the central body, `theta / 2 pi`.
    pub revolutions: f64,
    /// Initial acceleration ratio gamma.
    pub gamma: f64,
    /// Stage firings (one record for an unstaged system).
    pub stages: Vec<StageRecord>,
    /// Integrator work.
    pub stats: Stats,
}

/// Propagates an escape spiral.
///
/// # Errors
/// [`TrajectoryError::OutOfRange`] for a bad problem, or an integrator error.
pub fn propagate_escape(problem: &EscapeProblem) -> Result<EscapeResult, TrajectoryError> {
    propagate_escape_observed(problem, &mut |_, _, _| {})
}

/// As [`propagate_escape`], calling `observer(t, y, stage)` after every accepted step, where
/// `stage` is the 1-based firing stage.
///
/// # Errors
/// As [`propagate_escape`].
pub fn propagate_escape_observed(
    problem: &EscapeProblem,
    observer: &mut dyn FnMut(f64, &PolarState, u32),
) -> Result<EscapeResult, TrajectoryError> {
    problem.validate()?;
    let p = problem;
    let (thrust, mass_flow) = match p.model {
        // F = a_p m with m held at m0 gives the constant acceleration F / m0.
        PropulsionModel::ConstantAcceleration => (p.thrust, MassFlow::Constant),
        PropulsionModel::MassLoss => (p.thrust, MassFlow::Magnitude),
    };
    let dynamics = PlanarDynamics {
        mu: p.mu,
        exhaust_velocity: p.exhaust_velocity,
        mass_flow,
        law: PointedThrust { thrust, throttle: 1.0, pointing: p.pointing },
    };
    let y0 = circular_state(p.mu, p.r0, p.m0);
    let mut integ = Dop853::new(&dynamics, 0.0, y0, p.tolerances)?;
    let mu = p.mu;
    let escape = move |_t: f64, y: &PolarState| specific_energy(mu, y);
    let (n_stages, lifetime) = match p.staging {
        Some(s) => (s.stages, s.lifetime),
        None => (1, f64::INFINITY),
    };
    let mut stages = Vec::with_capacity(n_stages as usize);
    let mut delta_v = 0.0;
    let mut escaped = false;
    for index in 1..=n_stages {
        let start = integ.t();
        let m_start = integ.y()[MASS];
        let t_end = (start + lifetime).min(p.max_time);
        let fuel = p.staging.map(|s| s.fuel_mass);
        let empty = fuel.map(|f| m_start - f);
        let fuel_out = move |_t: f64, y: &PolarState| y[MASS] - empty.unwrap_or(f64::NEG_INFINITY);
        let mut events = vec![Event { g: &escape, crossing: Crossing::Rising }];
        if empty.is_some() && mass_flow != MassFlow::Constant {
            events.push(Event { g: &fuel_out, crossing: Crossing::Falling });
        }
        let stop = integ.advance_observed(&dynamics, t_end, &events, &mut |t, y| {
            observer(t, y, index);
        })?;
        let m_end = integ.y()[MASS];
        delta_v += match p.model {
            PropulsionModel::ConstantAcceleration => p.initial_acceleration() * (integ.t() - start),
            PropulsionModel::MassLoss => p.exhaust_velocity * (m_start / m_end).ln(),
        };
        let reason = match stop {
            Stop::Event { index: 0, .. } => StageEnd::Escape,
            // Fuel sized to F L / c runs out at the lifetime itself: that is the lifetime end.
            Stop::Event { t, .. } if t_end - t <= 2.0 * p.tolerances.event_time_tol => {
                StageEnd::Lifetime
            }
            Stop::Event { .. } => StageEnd::FuelExhausted,
            Stop::EndTime if integ.t() >= p.max_time => StageEnd::TimeLimit,
            Stop::EndTime => StageEnd::Lifetime,
        };
        let unburnt = match (fuel, reason) {
            (Some(f), StageEnd::Lifetime) => (f - (m_start - m_end)).max(0.0),
            _ => 0.0,
        };
        stages.push(StageRecord {
            index,
            start,
            end: integ.t(),
            mass_at_end: m_end,
            unburnt_fuel: unburnt,
            reason,
        });
        match reason {
            StageEnd::Escape => {
                escaped = true;
                break;
            }
            StageEnd::TimeLimit => break,
            StageEnd::Lifetime | StageEnd::FuelExhausted => {
                if let Some(s) = p.staging {
                    let mut y = *integ.y();
                    y[MASS] = m_end - s.dry_mass - unburnt;
                    let t = integ.t();
                    integ.reset(&dynamics, t, y)?;
                }
            }
        }
    }
    let y = *integ.y();
    Ok(EscapeResult {
        escaped,
        time: integ.t(),
        firing_time: stages.iter().map(|s| s.end - s.start).sum(),
        final_state: y,
        final_mass: y[MASS],
        delta_v,
        revolutions: y[THETA] / std::f64::consts::TAU,
        gamma: p.gamma(),
        stages,
        stats: integ.stats(),
    })
}
