//! Analytical reference trajectory of a constant-acceleration spiral (thesis eqs A.12-A.15), its
//! dynamically consistent feed-forward thrust (thesis eqs 4.39-4.44), and the thrust reduction
//! factor `C` that keeps that thrust within the propulsion system's maximum (thesis eqs 4.46-4.51).
//!
//! With `x(t) = 1 - a_p t / v0`:
//! `r = r0 / x^2` (A.12), `theta = theta0 + v0^2/(4 r0 a_p) (1 - x^4)` (A.13),
//! `v_r = 2 r0 a_p / (v0 x^3)` (A.14), `v_theta = v0 x` (A.15).

use super::dynamics::{
    MassFlow, PlanarDynamics, PolarState, R, THETA, ThrustLaw, VR, VTHETA, circular_state, gravity,
};
use super::error::TrajectoryError;
use super::integrator::{Crossing, Dop853, Event, OdeSystem, Stop, Tolerances};
use super::pointing::{PointedThrust, PointingLaw};

/// The analytical spiral of thesis appendix A.1 for propulsive acceleration `a_p`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ReferenceTrajectory {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Initial circular radius (m).
    pub r0: f64,
    /// Initial angular position (rad).
    pub theta0: f64,
    /// Propulsive acceleration along theta-hat (m/s^2).
    pub a_p: f64,
}

impl ReferenceTrajectory {
    /// A reference from radius `r0` (m) with acceleration `a_p` (m/s^2), starting at `theta = 0`.
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] unless `mu`, `r0`, `a_p` are positive and finite.
    pub fn new(mu: f64, r0: f64, a_p: f64) -> Result<Self, TrajectoryError> {
        for (name, v) in [("mu", mu), ("r0", r0), ("a_p", a_p)] {
            crate::check::positive(name, v)?;
        }
        Ok(Self { mu, r0, theta0: 0.0, a_p })
    }

    /// Initial circular velocity `v0 = sqrt(mu / r0)` (m/s).
    pub fn v0(&self) -> f64 {
        (self.mu / self.r0).sqrt()
    }

    /// Acceleration ratio `gamma = a_p r0^2 / mu` at the start.
    pub fn gamma(&self) -> f64 {
        self.a_p / gravity(self.mu, self.r0)
    }

    fn x(&self, t: f64) -> f64 {
        1.0 - self.a_p * t / self.v0()
    }

    /// Reference `[r, theta, v_r, v_theta]` at time `t` (s), thesis eqs A.12-A.15.
    pub fn state(&self, t: f64) -> [f64; 4] {
        let v0 = self.v0();
        let x = self.x(t);
        [
            self.r0 / (x * x),
            self.theta0 + v0 * v0 / (4.0 * self.r0 * self.a_p) * (1.0 - x.powi(4)),
            2.0 * self.r0 * self.a_p / (v0 * x.powi(3)),
            v0 * x,
        ]
    }

    /// Time (s) at which the reference reaches radius `r` (m): inverse of eq A.12.
    pub fn time_at_radius(&self, r: f64) -> f64 {
        self.v0() / self.a_p * (1.0 - (self.r0 / r).sqrt())
    }

    /// Escape time of the reference, `v0 / a_p [1 - (2 gamma)^(1/4)]` (thesis eq 4.47 = eq 3.73,
    /// the instant `v_r = v_theta`).
    pub fn escape_time(&self) -> f64 {
        self.v0() / self.a_p * (1.0 - (2.0 * self.gamma()).powf(0.25))
    }

    /// Feed-forward acceleration `[a_r, a_theta]` (m/s^2) that makes the dynamics follow the
    /// reference exactly (thesis eqs 4.43-4.44: `a_r = 6 r0 a_p^2 / (v0^2 x^4)`, `a_theta = a_p`).
    pub fn feedforward_acceleration(&self, t: f64) -> [f64; 2] {
        let v0 = self.v0();
        let x = self.x(t);
        [6.0 * self.r0 * self.a_p * self.a_p / (v0 * v0 * x.powi(4)), self.a_p]
    }

    /// The same acceleration from thesis eqs 4.41-4.42 evaluated on the reference state and its
    /// derivatives (eqs 4.39-4.40): `a_r = v_r' + mu/r^2 - v_theta^2/r`, `a_theta = v_theta' +
    /// v_r v_theta / r`. Equal to [`Self::feedforward_acceleration`]; kept as its check.
    pub fn required_acceleration(&self, t: f64) -> [f64; 2] {
        let [r, _, vr, vt] = self.state(t);
        let v0 = self.v0();
        let x = self.x(t);
        let vr_dot = 6.0 * self.r0 * self.a_p * self.a_p / (v0 * v0 * x.powi(4));
        let vt_dot = -self.a_p;
        [vr_dot + self.mu / (r * r) - vt * vt / r, vt_dot + vr * vt / r]
    }
}

/// Relative errors of the reference against a numerical propagation at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceError {
    /// Time (s).
    pub t: f64,
    /// `|r_ref / r_num - 1|`.
    pub r: f64,
    /// `|theta_ref / theta_num - 1|` (0 at t = 0).
    pub theta: f64,
    /// `|v_r,ref / v_r,num - 1|`.
    pub v_r: f64,
    /// `|v_theta,ref / v_theta,num - 1|`.
    pub v_theta: f64,
    /// Propulsive over local gravitational acceleration on the numerical orbit.
    pub accel_ratio: f64,
    /// The numerical state.
    pub numerical: PolarState,
}

/// Propagates constant angular-pointing acceleration `a_p` (no mass loss) from the circular
/// orbit `r0` and compares with the reference at `samples` evenly spaced times up to `t_end` (s),
/// or up to escape if earlier (thesis Figs 4-1/4-2 for a transfer, 4-3/4-4 to escape).
///
/// # Errors
/// Invalid `samples` (< 2) or `t_end`, or an integrator error.
pub fn compare_with_propagation(
    reference: &ReferenceTrajectory,
    t_end: f64,
    samples: usize,
    rtol: f64,
) -> Result<Vec<ReferenceError>, TrajectoryError> {
    if samples < 2 {
        return Err(TrajectoryError::invalid("samples", samples as f64, "2.."));
    }
    if !(t_end.is_finite() && t_end > 0.0) {
        return Err(TrajectoryError::invalid("t_end", t_end, "(0, inf)"));
    }
    let dynamics = PlanarDynamics {
        mu: reference.mu,
        exhaust_velocity: 1.0,
        mass_flow: MassFlow::Constant,
        law: PointedThrust { thrust: reference.a_p, throttle: 1.0, pointing: PointingLaw::Angular },
    };
    let mu = reference.mu;
    let escape = move |_t: f64, y: &PolarState| super::dynamics::specific_energy(mu, y);
    let events = [Event { g: &escape, crossing: Crossing::Rising }];
    let tol = Tolerances::new(rtol, rtol * reference.r0.min(1.0))?;
    let mut integ =
        Dop853::new(&dynamics, 0.0, circular_state(reference.mu, reference.r0, 1.0), tol)?;
    let mut out = Vec::with_capacity(samples);
    let rel = |a: f64, b: f64| if b == 0.0 { 0.0 } else { (a / b - 1.0).abs() };
    for i in 0..samples {
        let t = t_end * i as f64 / (samples - 1) as f64;
        if t > integ.t() && matches!(integ.advance(&dynamics, t, &events)?, Stop::Event { .. }) {
            break;
        }
        let y = *integ.y();
        let s = reference.state(t);
        out.push(ReferenceError {
            t,
            r: rel(s[0], y[R]),
            theta: rel(s[1], y[THETA]),
            v_r: rel(s[2], y[VR]),
            v_theta: rel(s[3], y[VTHETA]),
            accel_ratio: reference.a_p / gravity(reference.mu, y[R]),
            numerical: y,
        });
    }
    Ok(out)
}

/// Mass-flow reading of thesis eq 4.48 (see [`MassFlow`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum ReductionMassFlow {
    /// `m' = -|F| / c` (physical; default).
    Magnitude,
    /// `m' = -(F_r + F_theta) / c`: eq 4.48 without its root (the thesis prints
    /// `-sqrt(F_r + F_theta) / c`, dimensionally a typo).
    PrintedSum,
    /// `m' = -F / c`: the thrusters draw the full-thrust mass flow however much of the thrust
    /// the reference uses (a bracketing variant for the staged C of thesis 4.2.4, not a reading
    /// of eq 4.48; its stages can run dry before escape, see [`ThrustReduction::fuel_shortfall`]).
    FullThrust,
}

/// Staging during the reduced reference: stages fuel-limited to `F L / c` each (at reduced thrust a
/// stage fires longer than its nominal lifetime), each dropping its dry mass when empty.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ReductionStaging {
    /// Number of stages.
    pub stages: u32,
    /// Dry mass per stage (kg).
    pub dry_mass: f64,
    /// Fuel per stage (kg).
    pub fuel_mass: f64,
}

/// Result of the thrust reduction factor search.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ThrustReduction {
    /// Largest `C` with `|F_f| <= F` (thesis eq 4.51).
    pub c: f64,
    /// Reduced reference acceleration `C F / m0` (m/s^2).
    #[cfg_attr(feature = "serde", serde(rename = "a_p_m_s2"))]
    pub a_p: f64,
    /// Reference escape time (s), thesis eq 4.47.
    #[cfg_attr(feature = "serde", serde(rename = "escape_time_s"))]
    pub escape_time: f64,
    /// Mass at escape (kg).
    #[cfg_attr(feature = "serde", serde(rename = "final_mass_kg"))]
    pub final_mass: f64,
    /// Feed-forward thrust at escape `[F_r,f, F_theta,f]` (N), thesis eqs 4.49-4.50.
    #[cfg_attr(feature = "serde", serde(rename = "final_thrust_r_theta_n"))]
    pub final_thrust: [f64; 2],
    /// Stages emptied and dropped before escape (0 unstaged).
    pub stages_dropped: u32,
    /// Fuel the last stage would need beyond its load to reach escape (kg; 0 = enough stages).
    #[cfg_attr(feature = "serde", serde(rename = "fuel_shortfall_kg"))]
    pub fuel_shortfall: f64,
}

/// Inputs of the thrust reduction factor (thesis eqs 4.46-4.51).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ReductionProblem {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Initial circular radius (m).
    pub r0: f64,
    /// Initial mass (kg).
    pub m0: f64,
    /// Maximum thrust (N).
    pub thrust: f64,
    /// Exhaust velocity (m/s).
    pub exhaust_velocity: f64,
    /// Reading of eq 4.48.
    pub mass_flow: ReductionMassFlow,
    /// Optional staging.
    pub staging: Option<ReductionStaging>,
}

/// Mass ODE along the reference: `m' = -m g(t) / c` with `g` the feed-forward acceleration norm.
struct ReferenceMass {
    reference: ReferenceTrajectory,
    c: f64,
    flow: ReductionMassFlow,
    /// Full thrust `F` (N), for [`ReductionMassFlow::FullThrust`].
    thrust: f64,
}

impl OdeSystem<1> for ReferenceMass {
    fn rhs(&self, t: f64, y: &[f64; 1], d: &mut [f64; 1]) {
        let a = self.reference.feedforward_acceleration(t);
        d[0] = match self.flow {
            ReductionMassFlow::Magnitude => -y[0] * a[0].hypot(a[1]) / self.c,
            ReductionMassFlow::PrintedSum => -y[0] * (a[0] + a[1]) / self.c,
            ReductionMassFlow::FullThrust => -self.thrust / self.c,
        };
    }
}

impl ReductionProblem {
    /// Mass at the reference escape time for factor `c` (kg), the escape time (s), the stages
    /// dropped, and the fuel the last stage lacked (kg; it is let fire on to escape).
    fn final_mass(&self, c: f64) -> Result<(f64, f64, u32, f64), TrajectoryError> {
        let reference = ReferenceTrajectory::new(self.mu, self.r0, c * self.thrust / self.m0)?;
        let t_esc = reference.escape_time();
        let sys = ReferenceMass {
            reference,
            c: self.exhaust_velocity,
            flow: self.mass_flow,
            thrust: self.thrust,
        };
        let tol = Tolerances::new(1e-12, 1e-14)?.with_event_time_tol(1e-3)?;
        let mut integ = Dop853::new(&sys, 0.0, [self.m0], tol)?;
        let Some(st) = self.staging else {
            integ.advance(&sys, t_esc, &[])?;
            return Ok((integ.y()[0], t_esc, 0, 0.0));
        };
        let mut dropped = 0;
        loop {
            let empty = integ.y()[0] - st.fuel_mass;
            if dropped + 1 >= st.stages {
                integ.advance(&sys, t_esc, &[])?;
                let m = integ.y()[0];
                return Ok((m, t_esc, dropped, (empty - m).max(0.0)));
            }
            let g = move |_t: f64, y: &[f64; 1]| y[0] - empty;
            let stop =
                integ.advance(&sys, t_esc, &[Event { g: &g, crossing: Crossing::Falling }])?;
            match stop {
                Stop::EndTime => return Ok((integ.y()[0], t_esc, dropped, 0.0)),
                Stop::Event { t, .. } => {
                    dropped += 1;
                    let m = integ.y()[0] - st.dry_mass;
                    integ.reset(&sys, t, [m])?;
                }
            }
        }
    }

    /// Final feed-forward thrust margin `|F_f| - F` (N) for factor `c` (eq 4.51 as `<= 0`).
    fn margin(&self, c: f64) -> Result<(f64, ThrustReduction), TrajectoryError> {
        let (m_f, t_esc, dropped, shortfall) = self.final_mass(c)?;
        let reference = ReferenceTrajectory::new(self.mu, self.r0, c * self.thrust / self.m0)?;
        let a = reference.feedforward_acceleration(t_esc);
        let f = [m_f * a[0], m_f * a[1]];
        let res = ThrustReduction {
            c,
            a_p: reference.a_p,
            escape_time: t_esc,
            final_mass: m_f,
            final_thrust: f,
            stages_dropped: dropped,
            fuel_shortfall: shortfall,
        };
        Ok((f[0].hypot(f[1]) - self.thrust, res))
    }

    /// The largest `C` in (0, 1] satisfying thesis eq 4.51, by bisection to 1e-10.
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] for non-positive inputs or when no `C` in
    /// [1e-4, 1] is feasible.
    pub fn solve(&self) -> Result<ThrustReduction, TrajectoryError> {
        for (name, v) in [
            ("mu", self.mu),
            ("r0", self.r0),
            ("m0", self.m0),
            ("thrust", self.thrust),
            ("exhaust_velocity", self.exhaust_velocity),
        ] {
            crate::check::positive(name, v)?;
        }
        let (m_hi, r_hi) = self.margin(1.0)?;
        if m_hi <= 0.0 {
            return Ok(r_hi);
        }
        let (mut lo, mut hi) = (1e-4, 1.0);
        let (m_lo, mut best) = self.margin(lo)?;
        if m_lo > 0.0 {
            return Err(TrajectoryError::invalid(
                "thrust reduction C (none feasible)",
                lo,
                "[1e-4, 1]",
            ));
        }
        while hi - lo > 1e-10 {
            let mid = 0.5 * (lo + hi);
            let (m, r) = self.margin(mid)?;
            if m <= 0.0 {
                lo = mid;
                best = r;
            } else {
                hi = mid;
            }
        }
        Ok(best)
    }
}

/// Feed-forward thrust law `F = m a_ff(t)` of thesis eqs 4.43-4.44 along a reference (for
/// open-loop checks and as the `u0` of guidance).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FeedForward {
    /// The reference followed.
    pub reference: ReferenceTrajectory,
    /// Include the radial term of eq 4.43 (`false`: the original angular-only `u0` of eq 4.10).
    pub radial: bool,
}

impl ThrustLaw for FeedForward {
    fn thrust(&self, t: f64, y: &PolarState) -> [f64; 2] {
        let a = self.reference.feedforward_acceleration(t);
        let m = y[super::dynamics::MASS];
        [if self.radial { m * a[0] } else { 0.0 }, m * a[1]]
    }
}
