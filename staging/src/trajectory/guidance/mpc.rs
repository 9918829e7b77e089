//! Model predictive control with direct transcription (thesis section 4.2.1, eqs 4.11-4.22):
//! at every control step the thrust deviation from the feed-forward that minimises the
//! quadratic cost of eq 4.14 over a finite horizon, subject to the linearised error dynamics
//! (eqs 4.17-4.21) and the thrust limit `|u + u0| <= F_max` (eq 4.16) on every node; the first
//! deviation is applied (eq 4.22), held for one step, and the horizon recedes.
//!
//! - **Linear model.** The exact Jacobian of eq 4.34 at the reference state and the feed-forward
//!   thrust ([`crate::trajectory::navigation::dynamics_jacobian`]; eq 4.19 as printed is this
//!   Jacobian, eq 4.20's `B` has a repeated row). The mass is a parameter (the current mass), not a
//!   tracked state, as in the LQR ([`super::lqr`]): the reference defines no mass, and the
//!   estimate or measurement gives it at every step.
//! - **Discretisation** (eq 4.21): zero-order hold, `A_d = e^{A dt}`, `B_d = int_0^dt e^{A s} ds B`,
//!   from the exponential of the augmented matrix.
//! - **Cost** (eq 4.14): `sum_{n=1}^{N} x_n^T Q x_n + sum_{n=0}^{N-1} u_n^T R u_n` with the
//!   Bryson weights of the LQR (`Q = diag(1 / scale^2)`, `R = I / F_max^2`); the thesis publishes
//!   none. The controls are summed from `n = 0`, the node they act at (the printed sum starts
//!   both at `n = 1`, which would leave `u_0`, the one applied, unweighted).
//! - **Thrust limit** (eq 4.16): a second-order cone. The print's squared form
//!   `(u + u0)^T (u + u0) <= F_max` needs `F_max^2` on the right; the cone here is
//!   `|u + u0| <= F_max`.
//! - **Solver.** Clarabel, an interior-point method for conic programs, takes the cone as it is
//!   (an SQP on the squared constraint, as the thesis' fmincon, would not be convex-exact). Interior
//!   point iterates cannot be warm-started; between steps the solver keeps its allocations,
//!   equilibration and KKT factorisation pattern and only its data are overwritten.
//! - **Horizon.** A number of periods of the circular orbit at the current radius, split into
//!   `nodes` equal steps; the control step is one of them (thesis: half a period during the
//!   MEO->GEO transfer, a fifth once at GEO; four periods for LEO->GEO).

use super::super::dynamics::{
    MASS, MassFlow, PlanarDynamics, PolarState, R, R_EARTH, THETA, ThrustLaw, VR, VTHETA,
    circular_state,
};
use super::super::error::TrajectoryError;
use super::super::integrator::{Crossing, Dop853, Event, Stop, Tolerances};
use super::lqr::{
    GuidanceProblem, GuidanceResult, GuidedReference, LqrWeights, escape_reference,
    guidance_result, transfer_reference,
};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{SMatrix, SVector};

/// A 4 x 4 matrix on the orbital states `r, theta, v_r, v_theta`.
pub type Matrix4 = SMatrix<f64, 4, 4>;
/// A 4 x 2 input matrix (columns `F_r`, `F_theta`).
pub type Matrix4x2 = SMatrix<f64, 4, 2>;

/// How the MPC is set up.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MpcSettings {
    /// Nodes (control steps) per horizon, `N` of eq 4.14.
    pub nodes: usize,
    /// Horizon before the transfer reference arrives (and for the escape), in periods of the
    /// circular orbit at the current radius.
    pub horizon_orbits: f64,
    /// Horizon once the transfer reference has arrived, in the same periods.
    pub arrived_horizon_orbits: f64,
    /// Bryson scales of `Q` (as the LQR's).
    pub weights: LqrWeights,
    /// Factor on `Q` (1 for the Bryson weights; the weights study varies it).
    pub state_weight_factor: f64,
}

impl MpcSettings {
    /// The thesis' MEO->GEO setup (and this crate's for the escape): half a period during the
    /// transfer, a fifth at GEO, 20 nodes (not published: a step of 1/40 period in transfer).
    pub fn half_orbit() -> Self {
        Self {
            nodes: 20,
            horizon_orbits: 0.5,
            arrived_horizon_orbits: 0.2,
            weights: LqrWeights::default(),
            state_weight_factor: 1.0,
        }
    }

    /// The thesis' LEO->GEO setup: four periods during the transfer, 40 nodes (not published:
    /// a step of 1/10 period); at GEO a fifth of a period, as MEO->GEO (the thesis does not say).
    pub fn four_orbits() -> Self {
        Self { nodes: 40, horizon_orbits: 4.0, ..Self::half_orbit() }
    }

    fn check(&self) -> Result<(), TrajectoryError> {
        if !(2..=2000).contains(&self.nodes) {
            return Err(TrajectoryError::invalid("MPC nodes", self.nodes as f64, "2..=2000"));
        }
        crate::check::positive("MPC horizon (orbits)", self.horizon_orbits)?;
        crate::check::positive("MPC horizon at arrival (orbits)", self.arrived_horizon_orbits)?;
        crate::check::positive("MPC state weight factor", self.state_weight_factor)?;
        for (name, v) in [
            ("weight scale r (m)", self.weights.r),
            ("weight scale theta (rad)", self.weights.theta),
            ("weight scale v_r (m/s)", self.weights.v_r),
            ("weight scale v_theta (m/s)", self.weights.v_theta),
        ] {
            crate::check::positive(name, v)?;
        }
        Ok(())
    }

    /// The diagonal of `Q` in SI (`factor / scale^2`).
    pub fn q_diagonal(&self) -> [f64; 4] {
        let w = &self.weights;
        [w.r, w.theta, w.v_r, w.v_theta].map(|s| self.state_weight_factor / (s * s))
    }
}

/// One horizon problem (eqs 4.14-4.16, 4.21), in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct HorizonProblem {
    /// Discrete error dynamics `x_{n+1} = A_d x_n + B_d u_n` (eq 4.21).
    pub ad: Matrix4,
    /// Discrete input matrix (per N).
    pub bd: Matrix4x2,
    /// The error now, `x - x_ref` (eq 4.15).
    pub x0: [f64; 4],
    /// The feed-forward thrust at each node `n = 0..N-1` (N).
    pub u0: Vec<[f64; 2]>,
    /// The diagonal of `Q`.
    pub q: [f64; 4],
    /// `R = r I` (1/N^2).
    pub r: f64,
    /// Maximum thrust magnitude (N).
    pub f_max: f64,
    /// The step (s).
    pub dt: f64,
}

impl HorizonProblem {
    /// Nodes `N`.
    pub fn nodes(&self) -> usize {
        self.u0.len()
    }

    /// The cost of eq 4.14 of a control sequence `u` (deviations, N) and its error trajectory
    /// `x` (`x_1..x_N`).
    pub fn cost(&self, x: &[[f64; 4]], u: &[[f64; 2]]) -> f64 {
        let xq: f64 = x.iter().map(|x| (0..4).map(|i| self.q[i] * x[i] * x[i]).sum::<f64>()).sum();
        let ur: f64 = u.iter().map(|u| self.r * (u[0] * u[0] + u[1] * u[1])).sum();
        xq + ur
    }

    /// The errors `x_1..x_N` the dynamics give from `x0` under `u`.
    pub fn rollout(&self, u: &[[f64; 2]]) -> Vec<[f64; 4]> {
        let mut x = SVector::<f64, 4>::from(self.x0);
        u.iter()
            .map(|u| {
                x = self.ad * x + self.bd * SVector::<f64, 2>::from(*u);
                x.into()
            })
            .collect()
    }
}

/// The zero-order-hold discretisation (eq 4.21) of `x' = A x + B u` over `dt` (s), computed in
/// the state scales `s` (the exponential of the augmented matrix is then well conditioned).
pub fn discretise(a: &Matrix4, b: &Matrix4x2, dt: f64, s: &[f64; 4]) -> (Matrix4, Matrix4x2) {
    let mut m = SMatrix::<f64, 6, 6>::zeros();
    for i in 0..4 {
        for j in 0..4 {
            m[(i, j)] = a[(i, j)] * s[j] / s[i] * dt;
        }
        for j in 0..2 {
            m[(i, 4 + j)] = b[(i, j)] / s[i] * dt;
        }
    }
    let e = m.exp();
    let mut ad = Matrix4::zeros();
    let mut bd = Matrix4x2::zeros();
    for i in 0..4 {
        for j in 0..4 {
            ad[(i, j)] = e[(i, j)] * s[i] / s[j];
        }
        for j in 0..2 {
            bd[(i, j)] = e[(i, 4 + j)] * s[i];
        }
    }
    (ad, bd)
}

/// One horizon's solution.
#[derive(Clone, Debug, PartialEq)]
pub struct HorizonSolution {
    /// Thrust deviations `u_0..u_{N-1}` (N).
    pub u: Vec<[f64; 2]>,
    /// Errors `x_1..x_N` (SI).
    pub x: Vec<[f64; 4]>,
    /// Interior-point iterations.
    pub iterations: u32,
    /// The solver's own solve time, s.
    pub solve_time_s: f64,
    /// Whether the solver reached its full accuracy (`false`: its reduced accuracy).
    pub full_accuracy: bool,
}

/// The conic program of a [`HorizonProblem`], kept between steps: the first solve sets up
/// Clarabel, the later ones overwrite its data (same sparsity pattern for the same `N`).
#[derive(Default)]
pub struct HorizonSolver {
    solver: Option<(usize, DefaultSolver<f64>)>,
}

impl std::fmt::Debug for HorizonSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HorizonSolver").field("nodes", &self.solver.as_ref().map(|s| s.0)).finish()
    }
}

/// The conic data in Clarabel's form `min 1/2 z^T P z` s.t. `b - A z in K`, with
/// `z = [x~_1..x~_N, u~_0..u~_{N-1}]` in scaled units (`x~ = sqrt(q) x`, `u~ = u / F_max`).
struct Conic {
    p: CscMatrix<f64>,
    a: CscMatrix<f64>,
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
}

fn conic(h: &HorizonProblem) -> Conic {
    let n = h.nodes();
    let nx = 4 * n;
    let s: [f64; 4] = h.q.map(|q| 1.0 / q.sqrt());
    let f = h.f_max;
    // Scaled dynamics: x~_{n+1} = S^-1 A_d S x~_n + S^-1 B_d F u~_n.
    let ad = Matrix4::from_fn(|i, j| h.ad[(i, j)] * s[j] / s[i]);
    let bd = Matrix4x2::from_fn(|i, j| h.bd[(i, j)] * f / s[i]);
    let ru = h.r * f * f;
    let p_diag: Vec<f64> = (0..6 * n).map(|k| if k < nx { 2.0 } else { 2.0 * ru }).collect();
    let p = CscMatrix::new(6 * n, 6 * n, (0..=6 * n).collect(), (0..6 * n).collect(), p_diag);
    let (mut rows, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    let mut push = |r: usize, c: usize, v: f64| {
        rows.push(r);
        cols.push(c);
        vals.push(v);
    };
    // Dynamics rows 4k..4k+4: x_{k+1} - A_d x_k - B_d u_k = (A_d x_0 for k = 0, else 0).
    for k in 0..n {
        for i in 0..4 {
            push(4 * k + i, 4 * k + i, 1.0);
            for j in 0..4 {
                if k > 0 {
                    push(4 * k + i, 4 * (k - 1) + j, -ad[(i, j)]);
                }
            }
            for j in 0..2 {
                push(4 * k + i, nx + 2 * k + j, -bd[(i, j)]);
            }
        }
    }
    // Cone rows: s = [1, u0/F + u~] in the second-order cone (eq 4.16).
    let m_dyn = 4 * n;
    for k in 0..n {
        for j in 0..2 {
            push(m_dyn + 3 * k + 1 + j, nx + 2 * k + j, -1.0);
        }
    }
    let a = CscMatrix::new_from_triplets(m_dyn + 3 * n, 6 * n, rows, cols, vals);
    let x0 = SVector::<f64, 4>::from_fn(|i, _| h.x0[i] / s[i]);
    let ax0 = ad * x0;
    let mut b = vec![0.0; m_dyn + 3 * n];
    b[..4].copy_from_slice(ax0.as_slice());
    for (k, u0) in h.u0.iter().enumerate() {
        b[m_dyn + 3 * k] = 1.0;
        b[m_dyn + 3 * k + 1] = u0[0] / f;
        b[m_dyn + 3 * k + 2] = u0[1] / f;
    }
    let mut cones = vec![SupportedConeT::ZeroConeT(m_dyn)];
    cones.extend((0..n).map(|_| SupportedConeT::SecondOrderConeT(3)));
    Conic { p, a, b, cones }
}

fn settings() -> Result<DefaultSettings<f64>, TrajectoryError> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        // Data updates need the problem as given: no presolve, no dropped zeros.
        .presolve_enable(false)
        .input_sparse_dropzeros(false)
        .build()
        .map_err(|_| TrajectoryError::Mpc { t: f64::NAN, reason: "solver settings rejected" })
}

impl HorizonSolver {
    /// Solves `h` (eqs 4.14-4.16) at time `t` (s, for the error message).
    ///
    /// # Errors
    /// [`TrajectoryError::Mpc`] when the solver does not reach a solution (infeasible: the
    /// feed-forward itself exceeds `F_max`; or a numerical failure).
    pub fn solve(
        &mut self,
        h: &HorizonProblem,
        t: f64,
    ) -> Result<HorizonSolution, TrajectoryError> {
        let n = h.nodes();
        if n < 2 {
            return Err(TrajectoryError::invalid("MPC nodes", n as f64, "2.."));
        }
        for (name, v) in [("f_max", h.f_max), ("R", h.r), ("dt", h.dt)] {
            crate::check::positive(name, v)?;
        }
        for q in h.q {
            crate::check::positive("Q diagonal", q)?;
        }
        // The solver takes only finite data (a diverged state or reference would reach it here).
        let data = h.ad.iter().chain(h.bd.iter()).chain(&h.x0).chain(h.u0.iter().flatten());
        for &v in data {
            crate::check::finite("horizon problem data (A_d, B_d, x0, u0)", v)?;
        }
        let c = conic(h);
        let q = vec![0.0; 6 * n];
        let fail = |reason| TrajectoryError::Mpc { t, reason };
        let solver = match &mut self.solver {
            Some((nodes, s)) if *nodes == n => {
                s.update_P(&c.p).map_err(|_| fail("solver data update (P)"))?;
                s.update_A(&c.a).map_err(|_| fail("solver data update (A)"))?;
                s.update_b(&c.b).map_err(|_| fail("solver data update (b)"))?;
                s
            }
            slot => {
                let s = DefaultSolver::new(&c.p, &q, &c.a, &c.b, &c.cones, settings()?)
                    .map_err(|_| fail("the horizon problem's dimensions"))?;
                &mut slot.insert((n, s)).1
            }
        };
        solver.solve();
        let full_accuracy = match solver.solution.status {
            SolverStatus::Solved => true,
            SolverStatus::AlmostSolved => false,
            // Never truly infeasible (u = -u0 meets every cone): a numerical failure, as the
            // other statuses.
            status => return Err(fail(status_reason(status))),
        };
        let z = &solver.solution.x;
        let s: [f64; 4] = h.q.map(|q| 1.0 / q.sqrt());
        let nx = 4 * n;
        Ok(HorizonSolution {
            u: (0..n).map(|k| [z[nx + 2 * k] * h.f_max, z[nx + 2 * k + 1] * h.f_max]).collect(),
            x: (0..n).map(|k| std::array::from_fn(|i| z[4 * k + i] * s[i])).collect(),
            iterations: solver.solution.iterations,
            solve_time_s: solver.solution.solve_time,
            full_accuracy,
        })
    }
}

fn status_reason(status: SolverStatus) -> &'static str {
    match status {
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            "the solver reported it infeasible (it is not: u = -u0 is feasible), numerical trouble"
        }
        SolverStatus::MaxIterations => "the solver's iteration limit",
        SolverStatus::NumericalError | SolverStatus::InsufficientProgress => {
            "numerical trouble in the conic solver"
        }
        _ => "the conic solver stopped without a solution",
    }
}

/// One control step's solve.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SolveRecord {
    /// When, s.
    pub t_s: f64,
    /// The step it holds for, s.
    pub dt_s: f64,
    /// The solver's solve time, s.
    pub solve_time_s: f64,
    /// Interior-point iterations.
    pub iterations: u32,
    /// `|u0 + u_0| / F_max` of the applied thrust, as solved (no clipping).
    pub thrust_fraction: f64,
    /// Whether the solver reached its full accuracy.
    pub full_accuracy: bool,
}

/// The receding-horizon controller: [`MpcController::command`] re-solves once the held step has
/// run out and returns `u0 + u_0` (eq 4.22) until then.
#[derive(Debug)]
pub struct MpcController {
    /// What is tracked.
    pub reference: GuidedReference,
    /// Gravitational parameter, m^3/s^2.
    pub mu: f64,
    /// Maximum thrust magnitude, N.
    pub f_max: f64,
    /// The setup.
    pub settings: MpcSettings,
    solver: HorizonSolver,
    held: Option<(f64, [f64; 2])>,
    /// Every solve so far.
    pub solves: Vec<SolveRecord>,
}

impl MpcController {
    /// A controller tracking `reference` with thrust limit `f_max` (N).
    ///
    /// # Errors
    /// Invalid settings or thrust.
    pub fn new(
        reference: GuidedReference,
        mu: f64,
        f_max: f64,
        settings: MpcSettings,
    ) -> Result<Self, TrajectoryError> {
        settings.check()?;
        crate::check::positive("f_max", f_max)?;
        crate::check::positive("mu", mu)?;
        Ok(Self {
            reference,
            mu,
            f_max,
            settings,
            solver: HorizonSolver::default(),
            held: None,
            solves: Vec::new(),
        })
    }

    /// The control step at `t` (s) with the spacecraft at radius `r` (m): the horizon (periods of
    /// the circular orbit at `r`) over the nodes.
    pub fn step_s(&self, t: f64, r: f64) -> f64 {
        let orbits = if t >= self.reference.arrival_time() {
            self.settings.arrived_horizon_orbits
        } else {
            self.settings.horizon_orbits
        };
        orbits * std::f64::consts::TAU * (r.powi(3) / self.mu).sqrt() / self.settings.nodes as f64
    }

    /// The horizon problem at `t` (s) from state `y`: eq 4.34's Jacobian at the reference and the
    /// feed-forward there, with the current mass.
    pub fn problem(&self, t: f64, y: &PolarState) -> HorizonProblem {
        let dt = self.step_s(t, y[R]);
        let m = y[MASS];
        let x_ref = self.reference.state(t);
        let u_ref = self.reference.feedforward(t, m);
        let at = [x_ref[0], x_ref[1], x_ref[2], x_ref[3], m];
        // The velocity equations' dependence on c does not enter the orbital block.
        let full = crate::trajectory::navigation::dynamics_jacobian(&at, u_ref, self.mu);
        let a = Matrix4::from_fn(|i, j| full[(i, j)]);
        let mut b = Matrix4x2::zeros();
        b[(VR, 0)] = 1.0 / m;
        b[(VTHETA, 1)] = 1.0 / m;
        let v = (self.mu / x_ref[0]).sqrt();
        let (ad, bd) = discretise(&a, &b, dt, &[x_ref[0], 1.0, v, v]);
        HorizonProblem {
            ad,
            bd,
            x0: [y[R] - x_ref[0], y[THETA] - x_ref[1], y[VR] - x_ref[2], y[VTHETA] - x_ref[3]],
            // Past the escape reference's end (its pole) the last feed-forward is held.
            u0: (0..self.settings.nodes)
                .map(|k| {
                    let tk = (t + k as f64 * dt).min(self.reference.end_time());
                    self.reference.feedforward(tk, m)
                })
                .collect(),
            q: self.settings.q_diagonal(),
            r: 1.0 / (self.f_max * self.f_max),
            f_max: self.f_max,
            dt,
        }
    }

    /// When the held thrust runs out, s (`-inf` before the first solve).
    pub fn next_solve_s(&self) -> f64 {
        self.held.map_or(f64::NEG_INFINITY, |h| h.0)
    }

    /// The thrust (N) at `t` for state `y`: solved anew once the held step has run out.
    ///
    /// # Errors
    /// [`TrajectoryError::Mpc`] when a horizon problem has no solution.
    pub fn command(&mut self, t: f64, y: &PolarState) -> Result<[f64; 2], TrajectoryError> {
        if let Some((until, u)) = self.held
            && t < until
        {
            return Ok(u);
        }
        let h = self.problem(t, y);
        let sol = self.solver.solve(&h, t)?;
        let u = [h.u0[0][0] + sol.u[0][0], h.u0[0][1] + sol.u[0][1]];
        self.solves.push(SolveRecord {
            t_s: t,
            dt_s: h.dt,
            solve_time_s: sol.solve_time_s,
            iterations: sol.iterations,
            thrust_fraction: u[0].hypot(u[1]) / self.f_max,
            full_accuracy: sol.full_accuracy,
        });
        self.held = Some((t + h.dt, u));
        Ok(u)
    }
}

/// Summary of a run's solves.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SolveStats {
    /// Solves (control steps).
    pub solves: usize,
    /// Median solve time, s.
    pub median_s: f64,
    /// 99th-percentile solve time, s.
    pub p99_s: f64,
    /// Longest solve, s.
    pub max_s: f64,
    /// Mean interior-point iterations.
    pub mean_iterations: f64,
    /// Solves that ended at the solver's reduced accuracy.
    pub reduced_accuracy: usize,
    /// Largest `|u| / F_max` applied (1 to the solver's tolerance).
    pub max_thrust_fraction: f64,
    /// Mean `|u| / F_max` over time (each step weighted by its length).
    pub mean_thrust_fraction: f64,
}

impl SolveStats {
    /// The statistics of `solves` (`None` when there are none).
    pub fn of(solves: &[SolveRecord]) -> Option<Self> {
        if solves.is_empty() {
            return None;
        }
        let mut t: Vec<f64> = solves.iter().map(|s| s.solve_time_s).collect();
        t.sort_by(f64::total_cmp);
        let q = |p: f64| t[((p * (t.len() - 1) as f64).round() as usize).min(t.len() - 1)];
        let span: f64 = solves.iter().map(|s| s.dt_s).sum();
        Some(Self {
            solves: solves.len(),
            median_s: q(0.5),
            p99_s: q(0.99),
            max_s: t[t.len() - 1],
            mean_iterations: solves.iter().map(|s| f64::from(s.iterations)).sum::<f64>()
                / solves.len() as f64,
            reduced_accuracy: solves.iter().filter(|s| !s.full_accuracy).count(),
            max_thrust_fraction: solves.iter().map(|s| s.thrust_fraction).fold(0.0, f64::max),
            mean_thrust_fraction: solves.iter().map(|s| s.thrust_fraction * s.dt_s).sum::<f64>()
                / span,
        })
    }
}

/// A closed-loop MPC run: the trajectory and every solve.
#[derive(Clone, Debug, PartialEq)]
pub struct MpcResult {
    /// The run (no Riccati residual).
    pub run: GuidanceResult,
    /// Every control step's solve.
    pub solves: Vec<SolveRecord>,
}

/// A constant thrust over one control step.
struct Held([f64; 2]);

impl ThrustLaw for Held {
    fn thrust(&self, _t: f64, _y: &PolarState) -> [f64; 2] {
        self.0
    }
}

/// Flies `ctl` on the true state from the circular orbit at `p.r0` up to `t_end` (s): eq 4.34
/// with mass flow `|F| / c`, the thrust held over each control step, stopping at the Earth.
fn fly(
    p: &GuidanceProblem,
    mut ctl: MpcController,
    t_end: f64,
    progress: &mut dyn FnMut(f64),
) -> Result<MpcResult, TrajectoryError> {
    let dynamics = |u| PlanarDynamics {
        mu: p.mu,
        exhaust_velocity: p.exhaust_velocity,
        mass_flow: MassFlow::Magnitude,
        law: Held(u),
    };
    let tol = Tolerances::new(1e-10, 1e-8)?;
    let y0 = circular_state(p.mu, p.r0, p.m0);
    let mut u = ctl.command(0.0, &y0)?;
    let mut integ = Dop853::new(&dynamics(u), 0.0, y0, tol)?;
    let crash = |_t: f64, y: &PolarState| y[R] - R_EARTH;
    let events = [Event { g: &crash, crossing: Crossing::Falling }];
    let mut samples = vec![(0.0, y0, u)];
    let mut crashed = false;
    while integ.t() < t_end {
        let sys = dynamics(u);
        let until = ctl.next_solve_s().min(t_end);
        let stop = integ.advance_observed(&sys, until, &events, &mut |t, y| {
            samples.push((t, *y, u));
        })?;
        if matches!(stop, Stop::Event { index: 0, .. }) {
            crashed = true;
            break;
        }
        if integ.t() >= t_end {
            break;
        }
        progress(integ.t() / t_end);
        let y = *integ.y();
        u = ctl.command(integ.t(), &y)?;
        integ.reset(&dynamics(u), integ.t(), y)?;
    }
    let run = guidance_result(p, &ctl.reference, integ.t(), *integ.y(), crashed, None, samples);
    Ok(MpcResult { run, solves: ctl.solves })
}

/// The MPC that [`fly_transfer_mpc`] flies and the run's planned end (s), for flying it on
/// another state (a navigation filter's estimate).
///
/// # Errors
/// Invalid inputs.
pub fn transfer_mpc(
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
    settings: MpcSettings,
) -> Result<(MpcController, f64), TrajectoryError> {
    let (guided, t_end) = transfer_reference(p, r_final, reference_fraction, hold_orbits)?;
    Ok((MpcController::new(guided, p.mu, p.f_max, settings)?, t_end))
}

/// The MPC that [`fly_escape_mpc`] flies and the reference escape time (s).
///
/// # Errors
/// Invalid inputs.
pub fn escape_mpc(
    p: &GuidanceProblem,
    c_factor: f64,
    settings: MpcSettings,
) -> Result<(MpcController, f64), TrajectoryError> {
    let (guided, t_end) = escape_reference(p, c_factor)?;
    Ok((MpcController::new(guided, p.mu, p.f_max, settings)?, t_end))
}

/// The circle-to-circle transfer of [`super::lqr::fly_transfer`] under MPC.
///
/// # Errors
/// Invalid inputs, a horizon problem without solution, integrator failures.
pub fn fly_transfer_mpc(
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
    settings: MpcSettings,
) -> Result<MpcResult, TrajectoryError> {
    fly_transfer_mpc_observed(p, r_final, reference_fraction, hold_orbits, settings, &mut |_| {})
}

/// [`fly_transfer_mpc`], calling `progress(fraction)` with the fraction of the planned time flown
/// after every control step (for a progress bar: a run is thousands of steps).
///
/// # Errors
/// As [`fly_transfer_mpc`].
pub fn fly_transfer_mpc_observed(
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
    settings: MpcSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<MpcResult, TrajectoryError> {
    let (ctl, t_end) = transfer_mpc(p, r_final, reference_fraction, hold_orbits, settings)?;
    fly(p, ctl, t_end, progress)
}

/// The escape along the reduced reference of [`super::lqr::fly_escape`] under MPC.
///
/// # Errors
/// Invalid inputs, a horizon problem without solution, integrator failures.
pub fn fly_escape_mpc(
    p: &GuidanceProblem,
    c_factor: f64,
    settings: MpcSettings,
) -> Result<MpcResult, TrajectoryError> {
    fly_escape_mpc_observed(p, c_factor, settings, &mut |_| {})
}

/// [`fly_escape_mpc`] with `progress`, as [`fly_transfer_mpc_observed`].
///
/// # Errors
/// As [`fly_escape_mpc`].
pub fn fly_escape_mpc_observed(
    p: &GuidanceProblem,
    c_factor: f64,
    settings: MpcSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<MpcResult, TrajectoryError> {
    let (ctl, t_end) = escape_mpc(p, c_factor, settings)?;
    fly(p, ctl, t_end, progress)
}
