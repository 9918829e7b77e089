//! Infinite-horizon LQR tracking of the analytical reference (thesis section 4.2.1, eqs 4.2-4.10):
//! `u = u0 - K x_err` with `K = R^-1 B^T P` from the Riccati equation, the thrust magnitude
//! saturated at the propulsion system's maximum.
//!
//! Linearisation: the thesis' eq 4.7 as printed does not follow from its own dynamics (eq 4.34;
//! e.g. `theta'` lacks the `-v0/r0^2 dr` term and `v_theta'` depends on `theta`, which is cyclic),
//! so `A`, `B` here are the exact Jacobian of eq 4.34 at the circular orbit of the reference's
//! current radius with angular thrust `F`; the mass enters as a parameter, not a tracked state
//! (the reference defines none, and at zero thrust its mode is uncontrollable). Gains are
//! scheduled along the reference (solved on a time grid, interpolated linearly). The weights are
//! not given in the thesis; Bryson's rule with the documented [`LqrWeights::default`] is used.
//!
//! The thesis-literal design (eq 4.7 as printed, one gain at the initial orbit) is in
//! [`super::thesis`]; [`fly_transfer_with`] / [`fly_escape_with`] fly either ([`LqrModel`]).

use super::super::dynamics::{
    MASS, MassFlow, PlanarDynamics, PolarState, R, R_EARTH, THETA, ThrustLaw, VR, VTHETA,
    circular_state, specific_energy,
};
use super::super::error::TrajectoryError;
use super::super::integrator::{Crossing, Dop853, Event, Stop, Tolerances};
use super::super::reference::ReferenceTrajectory;
use super::care::solve_care;
use nalgebra::DMatrix;

/// Bryson's-rule scales: the error in each state that costs as much as full thrust.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct LqrWeights {
    /// Radius error scale (m).
    #[cfg_attr(feature = "serde", serde(rename = "r_m"))]
    pub r: f64,
    /// Angular position error scale (rad).
    #[cfg_attr(feature = "serde", serde(rename = "theta_rad"))]
    pub theta: f64,
    /// Radial velocity error scale (m/s).
    #[cfg_attr(feature = "serde", serde(rename = "v_r_m_s"))]
    pub v_r: f64,
    /// Angular velocity error scale (m/s).
    #[cfg_attr(feature = "serde", serde(rename = "v_theta_m_s"))]
    pub v_theta: f64,
}

impl Default for LqrWeights {
    /// 100 km, 1 degree, 10 m/s, 10 m/s.
    fn default() -> Self {
        Self { r: 100e3, theta: 1f64.to_radians(), v_r: 10.0, v_theta: 10.0 }
    }
}

/// Linearised dynamics `(A, B)` of thesis eq 4.34 about the circular orbit of radius `r` (m) with
/// mass `m` (kg), angular thrust `f_theta` (N) and exhaust velocity `c` (m/s).
pub fn linearise(mu: f64, r: f64, m: f64, f_theta: f64, c: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let v = (mu / r).sqrt();
    let mut a = DMatrix::zeros(5, 5);
    a[(R, VR)] = 1.0;
    a[(THETA, R)] = -v / (r * r);
    a[(THETA, VTHETA)] = 1.0 / r;
    a[(VR, R)] = v * v / (r * r);
    a[(VR, VTHETA)] = 2.0 * v / r;
    a[(VTHETA, VR)] = -v / r;
    a[(VTHETA, MASS)] = -f_theta / (m * m);
    let mut b = DMatrix::zeros(5, 2);
    b[(VR, 0)] = 1.0 / m;
    b[(VTHETA, 1)] = 1.0 / m;
    b[(MASS, 1)] = -1.0 / c;
    (a, b)
}

/// An LQR gain in SI units (`u [N] = -K x_err`, mass column zero) and the Riccati residual.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gain {
    /// `K` (2 x 5), rows `F_r`, `F_theta`.
    pub k: [[f64; 5]; 2],
    /// Relative Riccati residual (below 1e-9 by construction).
    pub residual: f64,
}

/// LQR gain at radius `r` (m), solved in units scaled by `r`, `v`, `m` and `f_max` so that the
/// Riccati equation is well conditioned.
///
/// # Errors
/// [`TrajectoryError::Riccati`] when the solve fails its residual check.
pub fn lqr_gain(
    mu: f64,
    r: f64,
    m: f64,
    f_theta: f64,
    c: f64,
    f_max: f64,
    w: &LqrWeights,
) -> Result<Gain, TrajectoryError> {
    let v = (mu / r).sqrt();
    let time = r / v;
    let sx = [r, 1.0, v, v];
    let (a, b) = linearise(mu, r, m, f_theta, c);
    // The mass is not tracked: the reference defines no mass, and with F_theta = 0 (a circular
    // hold) the mass mode sits on the imaginary axis. The Riccati equation is solved on the four
    // orbital states with the mass as a parameter of B. Scaled: x = Sx x~, u = f_max u~, t = T tau.
    let mut at = DMatrix::zeros(4, 4);
    let mut bt = DMatrix::zeros(4, 2);
    for i in 0..4 {
        for j in 0..4 {
            at[(i, j)] = time * a[(i, j)] * sx[j] / sx[i];
        }
        for j in 0..2 {
            bt[(i, j)] = time * b[(i, j)] * f_max / sx[i];
        }
    }
    let scales = [w.r, w.theta, w.v_r, w.v_theta];
    let q = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        4,
        (0..4).map(|i| (sx[i] / scales[i]).powi(2)),
    ));
    let rr = DMatrix::identity(2, 2);
    let sol = solve_care(&at, &bt, &q, &rr)?;
    let mut k = [[0.0; 5]; 2];
    for (i, row) in k.iter_mut().enumerate() {
        for (j, kij) in row.iter_mut().take(4).enumerate() {
            *kij = f_max * sol.k[(i, j)] / sx[j];
        }
    }
    Ok(Gain { k, residual: sol.residual })
}

/// What the spacecraft tracks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GuidedReference {
    /// Circle-to-circle transfer (thesis 4.2.3): A.12-A.15 until the reference reaches
    /// `r_final`, then a circular reference there; feed-forward `u0 = [0, F]` (eq 4.10) during the
    /// transfer, zero after.
    Transfer {
        /// The spiral.
        reference: ReferenceTrajectory,
        /// Target radius (m).
        r_final: f64,
        /// Reference angular thrust `F` (N).
        thrust: f64,
    },
    /// Escape (thesis 4.2.4): A.12-A.15 with the feed-forward thrust `m a_ff(t)` of eqs 4.43-4.44.
    Escape {
        /// The (reduced) spiral.
        reference: ReferenceTrajectory,
    },
}

impl GuidedReference {
    /// Time (s) the transfer reference arrives (`inf` for escape).
    pub fn arrival_time(&self) -> f64 {
        match self {
            Self::Transfer { reference, r_final, .. } => reference.time_at_radius(*r_final),
            Self::Escape { .. } => f64::INFINITY,
        }
    }

    /// Reference `[r, theta, v_r, v_theta]` at `t` (s).
    pub fn state(&self, t: f64) -> [f64; 4] {
        match self {
            Self::Transfer { reference, r_final, .. } => {
                let t_arr = self.arrival_time();
                if t <= t_arr {
                    reference.state(t)
                } else {
                    let v = (reference.mu / r_final).sqrt();
                    let th = reference.state(t_arr)[1] + v / r_final * (t - t_arr);
                    [*r_final, th, 0.0, v]
                }
            }
            Self::Escape { reference } => reference.state(t),
        }
    }

    /// Last time (s) the reference is defined: its escape time for the escape (A.12 has a pole
    /// there), `inf` for a transfer (the circular hold goes on).
    pub fn end_time(&self) -> f64 {
        match self {
            Self::Transfer { .. } => f64::INFINITY,
            Self::Escape { reference } => reference.escape_time(),
        }
    }

    /// Feed-forward thrust `u0` (N) at `t` (s) for mass `m` (kg).
    pub fn feedforward(&self, t: f64, m: f64) -> [f64; 2] {
        match self {
            Self::Transfer { thrust, .. } => {
                if t <= self.arrival_time() {
                    [0.0, *thrust]
                } else {
                    [0.0, 0.0]
                }
            }
            Self::Escape { reference } => {
                let a = reference.feedforward_acceleration(t);
                [m * a[0], m * a[1]]
            }
        }
    }
}

/// The closed-loop thrust law: `sat(u0 - K(t) x_err)`.
#[derive(Clone, Debug)]
pub struct LqrController {
    /// What is tracked.
    pub reference: GuidedReference,
    /// Gain schedule `(t, gain)`, ascending in `t`.
    pub schedule: Vec<(f64, Gain)>,
    /// Maximum thrust magnitude (N).
    pub f_max: f64,
}

impl LqrController {
    fn gain_at(&self, t: f64) -> [[f64; 5]; 2] {
        let s = &self.schedule;
        let i = s.partition_point(|(ti, _)| *ti <= t);
        if i == 0 {
            return s[0].1.k;
        }
        if i >= s.len() {
            return s[s.len() - 1].1.k;
        }
        let (t0, g0) = &s[i - 1];
        let (t1, g1) = &s[i];
        let w = (t - t0) / (t1 - t0);
        let mut k = [[0.0; 5]; 2];
        for (row, (r0, r1)) in k.iter_mut().zip(g0.k.iter().zip(g1.k.iter())) {
            for (kij, (a, b)) in row.iter_mut().zip(r0.iter().zip(r1.iter())) {
                *kij = a + w * (b - a);
            }
        }
        k
    }

    /// Unsaturated and saturated command (N) at `t`, state `y`.
    pub fn command(&self, t: f64, y: &PolarState) -> [f64; 2] {
        let x_ref = self.reference.state(t);
        let err =
            [y[R] - x_ref[0], y[THETA] - x_ref[1], y[VR] - x_ref[2], y[VTHETA] - x_ref[3], 0.0];
        let k = self.gain_at(t);
        let u0 = self.reference.feedforward(t, y[MASS]);
        saturated_feedback(u0, &k, &err, self.f_max)
    }
}

/// Thesis eqs 4.9-4.10: `u = u0 - K x_err` (N, polar components), its magnitude saturated at
/// `f_max` (N) with the direction kept.
pub(super) fn saturated_feedback(
    u0: [f64; 2],
    k: &[[f64; 5]; 2],
    err: &[f64; 5],
    f_max: f64,
) -> [f64; 2] {
    let mut u = [0.0; 2];
    for i in 0..2 {
        u[i] = u0[i] - (0..5).map(|j| k[i][j] * err[j]).sum::<f64>();
    }
    let mag = u[0].hypot(u[1]);
    if mag > f_max {
        let s = f_max / mag;
        [u[0] * s, u[1] * s]
    } else {
        u
    }
}

impl ThrustLaw for LqrController {
    fn thrust(&self, t: f64, y: &PolarState) -> [f64; 2] {
        self.command(t, y)
    }
}

/// A closed-loop guidance run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuidanceProblem {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Initial circular radius (m); the spacecraft starts there on a circular orbit.
    pub r0: f64,
    /// Initial mass (kg).
    pub m0: f64,
    /// Maximum thrust (N).
    pub f_max: f64,
    /// Exhaust velocity (m/s).
    pub exhaust_velocity: f64,
    /// LQR weights.
    pub weights: LqrWeights,
    /// Gain-schedule points.
    pub schedule_points: usize,
}

/// Outcome of a closed-loop run.
#[derive(Clone, Debug, PartialEq)]
pub struct GuidanceResult {
    /// End time (s): the planned end, the crash or escape.
    pub t_end: f64,
    /// Final state.
    pub final_state: PolarState,
    /// Reference `[r, theta, v_r, v_theta]` at the end.
    pub final_reference: [f64; 4],
    /// Final angular difference actual - reference (deg).
    pub angle_error_deg: f64,
    /// Final radius difference actual - reference (m).
    pub radius_error: f64,
    /// The orbit reached the Earth's surface.
    pub crashed: bool,
    /// Specific energy reached zero.
    pub escaped: bool,
    /// Largest Riccati residual of the gain schedule (`None` for MPC, which solves none).
    pub max_riccati_residual: Option<f64>,
    /// `(t, state, command)` after every accepted step.
    pub samples: Vec<(f64, PolarState, [f64; 2])>,
}

impl GuidanceProblem {
    /// Thesis 4.2.3's transfer spacecraft: 4 kg, 10x the 0.64 mN minimum thrust of a 3U iEPS
    /// system, Isp 1000 s, from the 20 000 km MEO orbit; Bryson weights, 400 schedule points.
    pub fn thesis_transfer() -> Self {
        Self {
            mu: super::super::dynamics::MU_EARTH,
            r0: 20_000e3,
            m0: 4.0,
            f_max: 6.4e-3,
            exhaust_velocity: 1000.0 * crate::constants::G0,
            weights: LqrWeights::default(),
            schedule_points: 400,
        }
    }
}

fn check_problem(p: &GuidanceProblem) -> Result<(), TrajectoryError> {
    for (name, v) in [
        ("mu", p.mu),
        ("r0", p.r0),
        ("m0", p.m0),
        ("f_max", p.f_max),
        ("exhaust_velocity", p.exhaust_velocity),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(TrajectoryError::invalid(name, v, "(0, inf)"));
        }
    }
    Ok(())
}

/// The reference of a circle-to-circle transfer (thesis 4.2.3) and its planned end time (s).
pub(super) fn transfer_reference(
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
) -> Result<(GuidedReference, f64), TrajectoryError> {
    check_problem(p)?;
    if !(reference_fraction > 0.0 && reference_fraction <= 1.0) {
        return Err(TrajectoryError::invalid("reference_fraction", reference_fraction, "(0, 1]"));
    }
    if !(r_final.is_finite() && r_final > p.r0) {
        return Err(TrajectoryError::invalid("r_final", r_final, "above r0"));
    }
    let thrust = reference_fraction * p.f_max;
    let reference = ReferenceTrajectory::new(p.mu, p.r0, thrust / p.m0)?;
    let guided = GuidedReference::Transfer { reference, r_final, thrust };
    let period = std::f64::consts::TAU * (r_final.powi(3) / p.mu).sqrt();
    let t_end = guided.arrival_time() + hold_orbits.max(0.0) * period;
    Ok((guided, t_end))
}

/// The reduced escape reference (thesis 4.2.4) and the reference escape time (s).
pub(super) fn escape_reference(
    p: &GuidanceProblem,
    c_factor: f64,
) -> Result<(GuidedReference, f64), TrajectoryError> {
    check_problem(p)?;
    if !(c_factor > 0.0 && c_factor <= 1.0) {
        return Err(TrajectoryError::invalid("c_factor", c_factor, "(0, 1]"));
    }
    let reference = ReferenceTrajectory::new(p.mu, p.r0, c_factor * p.f_max / p.m0)?;
    let t_end = reference.escape_time();
    Ok((GuidedReference::Escape { reference }, t_end))
}

/// Propagates eq 4.34 (mass flow `|F| / c`) from the circular orbit at `p.r0` under `law` up to
/// `t_end`, stopping at the Earth's surface.
pub(super) fn propagate<L: ThrustLaw>(
    p: &GuidanceProblem,
    law: L,
    reference: &GuidedReference,
    t_end: f64,
    max_riccati_residual: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    let dynamics = PlanarDynamics {
        mu: p.mu,
        exhaust_velocity: p.exhaust_velocity,
        mass_flow: MassFlow::Magnitude,
        law,
    };
    let tol = Tolerances::new(1e-10, 1e-8)?;
    let mut integ = Dop853::new(&dynamics, 0.0, circular_state(p.mu, p.r0, p.m0), tol)?;
    let crash = |_t: f64, y: &PolarState| y[R] - R_EARTH;
    let events = [Event { g: &crash, crossing: Crossing::Falling }];
    let mut samples = Vec::new();
    let law = &dynamics.law;
    let stop = integ.advance_observed(&dynamics, t_end, &events, &mut |t, y| {
        samples.push((t, *y, law.thrust(t, y)));
    })?;
    let crashed = matches!(stop, Stop::Event { index: 0, .. });
    Ok(guidance_result(
        p,
        reference,
        integ.t(),
        *integ.y(),
        crashed,
        Some(max_riccati_residual),
        samples,
    ))
}

/// The result of a run that ended at `t` (s) in state `y`, measured against `reference`.
pub(super) fn guidance_result(
    p: &GuidanceProblem,
    reference: &GuidedReference,
    t: f64,
    y: PolarState,
    crashed: bool,
    max_riccati_residual: Option<f64>,
    samples: Vec<(f64, PolarState, [f64; 2])>,
) -> GuidanceResult {
    let x_ref = reference.state(t);
    GuidanceResult {
        t_end: t,
        final_state: y,
        final_reference: x_ref,
        angle_error_deg: (y[THETA] - x_ref[1]).to_degrees(),
        radius_error: y[R] - x_ref[0],
        crashed,
        escaped: specific_energy(p.mu, &y) >= 0.0,
        max_riccati_residual,
        samples,
    }
}

/// The scheduled-gain controller tracking `reference` up to `t_end` (s), and the largest
/// Riccati residual of its schedule.
fn controller(
    p: &GuidanceProblem,
    reference: GuidedReference,
    t_end: f64,
) -> Result<(LqrController, f64), TrajectoryError> {
    check_problem(p)?;
    if p.schedule_points < 2 {
        return Err(TrajectoryError::invalid("schedule_points", p.schedule_points as f64, "2.."));
    }
    let mut schedule = Vec::with_capacity(p.schedule_points);
    let mut max_res: f64 = 0.0;
    for i in 0..p.schedule_points {
        let t = t_end * i as f64 / (p.schedule_points - 1) as f64;
        let x = reference.state(t);
        let u0 = reference.feedforward(t, p.m0);
        let g = lqr_gain(p.mu, x[0], p.m0, u0[1], p.exhaust_velocity, p.f_max, &p.weights)?;
        max_res = max_res.max(g.residual);
        schedule.push((t, g));
    }
    Ok((LqrController { reference, schedule, f_max: p.f_max }, max_res))
}

fn fly(
    p: &GuidanceProblem,
    reference: GuidedReference,
    t_end: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    let (c, max_res) = controller(p, reference, t_end)?;
    propagate(p, c, &reference, t_end, max_res)
}

/// The controller [`fly_transfer`] flies and the run's planned end (s): for flying it on
/// another state, such as a navigation filter's estimate
/// ([`crate::trajectory::navigation::fly_navigation`]).
///
/// # Errors
/// Invalid inputs or Riccati failures.
pub fn transfer_controller(
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
) -> Result<(LqrController, f64), TrajectoryError> {
    let (guided, t_end) = transfer_reference(p, r_final, reference_fraction, hold_orbits)?;
    Ok((controller(p, guided, t_end)?.0, t_end))
}

/// The controller [`fly_escape`] flies and the reference escape time (s), as
/// [`transfer_controller`].
///
/// # Errors
/// Invalid inputs or Riccati failures.
pub fn escape_controller(
    p: &GuidanceProblem,
    c_factor: f64,
) -> Result<(LqrController, f64), TrajectoryError> {
    let (guided, t_end) = escape_reference(p, c_factor)?;
    Ok((controller(p, guided, t_end)?.0, t_end))
}

/// Circle-to-circle transfer from `p.r0` to `r_final` (m) with the reference thrust
/// `reference_fraction * f_max` (thesis: 0.75), followed by `hold_orbits` periods of the final
/// circular orbit (thesis: 3).
///
/// # Errors
/// Invalid inputs, Riccati or integrator failures.
pub fn fly_transfer(
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    let (guided, t_end) = transfer_reference(p, r_final, reference_fraction, hold_orbits)?;
    fly(p, guided, t_end)
}

/// Escape tracking the reduced reference `a_p = c_factor f_max / m0` (thesis 4.46) with the
/// feed-forward thrust of eqs 4.43-4.44, up to the reference escape time (eq 4.47).
///
/// # Errors
/// Invalid inputs, Riccati or integrator failures.
pub fn fly_escape(p: &GuidanceProblem, c_factor: f64) -> Result<GuidanceResult, TrajectoryError> {
    let (guided, t_end) = escape_reference(p, c_factor)?;
    fly(p, guided, t_end)
}

/// Which linear model the LQR gain is designed on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum LqrModel {
    /// Exact Jacobian of eq 4.34 at the reference's current radius, gains scheduled along the
    /// reference (`fly_transfer`, `fly_escape`).
    #[default]
    #[cfg_attr(feature = "serde", serde(rename = "exact"))]
    #[cfg_attr(feature = "clap", value(name = "exact"))]
    ExactJacobian,
    /// Thesis-literal: eqs 4.7-4.8 as printed at the initial orbit, one fixed gain
    /// (`guidance::thesis`).
    #[cfg_attr(feature = "serde", serde(rename = "thesis"))]
    Thesis,
}

/// [`fly_transfer`] with the gain designed on `model`.
///
/// # Errors
/// Invalid inputs, Riccati or integrator failures.
pub fn fly_transfer_with(
    model: LqrModel,
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    match model {
        LqrModel::ExactJacobian => fly_transfer(p, r_final, reference_fraction, hold_orbits),
        LqrModel::Thesis => {
            super::thesis::fly_transfer_thesis(p, r_final, reference_fraction, hold_orbits)
        }
    }
}

/// [`fly_escape`] with the gain designed on `model`.
///
/// # Errors
/// Invalid inputs, Riccati or integrator failures.
pub fn fly_escape_with(
    model: LqrModel,
    p: &GuidanceProblem,
    c_factor: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    match model {
        LqrModel::ExactJacobian => fly_escape(p, c_factor),
        LqrModel::Thesis => super::thesis::fly_escape_thesis(p, c_factor),
    }
}
