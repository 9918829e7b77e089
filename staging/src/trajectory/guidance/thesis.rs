//! Thesis-literal LQR tracking (thesis section 4.2.1, eqs 4.2-4.10), next to the exact-Jacobian,
//! gain-scheduled variant of [`super::lqr`].
//!
//! What is taken literally from the thesis:
//! - `A`, `B` are eqs 4.7-4.8 **as printed**, state `[r, theta, v_r, v_theta, m]`, SI units:
//!   `r' = v_r`, `theta' = v_theta / r0`, `v_r' = 2 v0/r0 v_theta + F_r/m0`,
//!   `v_theta' = 3 v0/r0 theta - 2 v0/r0 v_r - F/m0^2 m + F_theta/m0`, `m' = -F_theta / c`.
//!   (The Hill-Clohessy-Wiltshire form the thesis cites has `3 n^2 r` in the `v_r'` row instead;
//!   as printed, the `3 v0/r0` entry multiplies `theta` and is not dimensionally consistent —
//!   in SI it contributes `3 n` m/s^2 per radian, negligible. Both `theta'` lacking
//!   `-v0/r0^2 dr` and `v_theta'` using `-2 n v_r` instead of `-n v_r` make the model's phasing
//!   wrong: see below.)
//! - Linearisation point: "r0 is the initial orbital radius, v0 the initial orbital velocity, m0
//!   the initial mass, F the angular pointing thrust for the reference": the gain is solved
//!   **once** at the initial orbit and held for the whole run (no scheduling).
//! - `u = u0 - K x_err` (eq 4.9) with `u0 = [0, F]` during the transfer (eq 4.10), the magnitude
//!   saturated at the propulsion system's maximum.
//!
//! What the thesis leaves open, and is assumed here (documented, not tuned):
//! - `Q`, `R` are not given. The same Bryson weights as the exact variant are used
//!   ([`super::lqr::LqrWeights`]: 100 km, 1 deg, 10 m/s, 10 m/s; `R = I / F_max^2`) so the two
//!   variants differ only in model and scheduling; the mass state gets zero weight (the
//!   reference defines no mass target).
//! - The mass reference of `x_err`: during a transfer, the mass the feed-forward thrust burns,
//!   `m0 - F t / c` (eq 4.34's last row with `u0 = [0, F]`), constant after arrival. For escape
//!   the feed-forward is the acceleration of eqs 4.43-4.44 times the current mass (as in the
//!   exact variant), so the mass error is not fed back there.
//!
//! Why it behaves differently from the exact Jacobian: in the true dynamics a spacecraft ahead
//! of the reference must thrust **forward** (raise its orbit, which slows its angular rate); the
//! printed model lacks `-v0/r0^2 dr` in `theta'`, so its optimal gain brakes when ahead
//! (`K[F_theta][theta] > 0`), which lowers the orbit and moves the spacecraft further ahead —
//! the unstable cycle the thesis describes for LEO (Fig 4-13). [`closed_loop_abscissa`] gives
//! the growth rate of that loop on the true linearisation.

use super::super::dynamics::{MASS, PolarState, R, THETA, ThrustLaw, VR, VTHETA};
use super::super::error::TrajectoryError;
use super::care::solve_care;
use super::lqr::{
    GuidanceProblem, GuidanceResult, GuidedReference, LqrWeights, escape_reference, linearise,
    propagate, saturated_feedback, transfer_reference,
};
use nalgebra::{DMatrix, DVector};

/// Thesis eqs 4.7 (`A`, 5 x 5) and 4.8 (`B`, 5 x 2) as printed, at the circular orbit of radius
/// `r0` (m) with `v0 = sqrt(mu / r0)`, mass `m0` (kg), reference angular thrust `f` (N) and
/// exhaust velocity `c` (m/s). State `[r, theta, v_r, v_theta, m]`, input `[F_r, F_theta]`.
pub fn thesis_matrices(mu: f64, r0: f64, m0: f64, f: f64, c: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let v0 = (mu / r0).sqrt();
    let mut a = DMatrix::zeros(5, 5);
    a[(R, VR)] = 1.0;
    a[(THETA, VTHETA)] = 1.0 / r0;
    a[(VR, VTHETA)] = 2.0 * v0 / r0;
    a[(VTHETA, THETA)] = 3.0 * v0 / r0;
    a[(VTHETA, VR)] = -2.0 * v0 / r0;
    a[(VTHETA, MASS)] = -f / (m0 * m0);
    let mut b = DMatrix::zeros(5, 2);
    b[(VR, 0)] = 1.0 / m0;
    b[(VTHETA, 1)] = 1.0 / m0;
    b[(MASS, 1)] = -1.0 / c;
    (a, b)
}

/// The SI weights `Q` (5 x 5) and `R` (2 x 2) of the thesis-literal design: Bryson's rule on the
/// four orbital states from `w`, zero on the mass, `R = I / f_max^2`.
pub fn thesis_weights(w: &LqrWeights, f_max: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let q = DMatrix::from_diagonal(&DVector::from_row_slice(&[
        w.r.powi(-2),
        w.theta.powi(-2),
        w.v_r.powi(-2),
        w.v_theta.powi(-2),
        0.0,
    ]));
    let r = DMatrix::identity(2, 2) / (f_max * f_max);
    (q, r)
}

/// A fixed thesis-literal gain.
#[derive(Clone, Debug, PartialEq)]
pub struct ThesisGain {
    /// `K` (2 x 5) in SI (`u [N] = -K x_err`), rows `F_r`, `F_theta`.
    pub k: [[f64; 5]; 2],
    /// Riccati solution in SI (5 x 5).
    pub p: DMatrix<f64>,
    /// Relative Riccati residual of the (scaled) solve, below 1e-9 by construction.
    pub residual: f64,
}

/// Solves the Riccati equation (eq 4.6) for eqs 4.7-4.8 at `(r0, m0, f)` with
/// [`thesis_weights`]. The solve runs in units scaled by `r0`, `v0`, `m0`, `f_max` and
/// `T = r0 / v0` (`x = S x~`, `u = f_max u~`, `t = T tau`), then `K = f_max K~ S^-1` and
/// `P = T S^-1 P~ S^-1`.
///
/// # Errors
/// [`TrajectoryError::Riccati`] when the solve fails its residual check.
pub fn thesis_gain(
    mu: f64,
    r0: f64,
    m0: f64,
    f: f64,
    c: f64,
    f_max: f64,
    w: &LqrWeights,
) -> Result<ThesisGain, TrajectoryError> {
    let (a, b) = thesis_matrices(mu, r0, m0, f, c);
    let (q, rr) = thesis_weights(w, f_max);
    let v0 = (mu / r0).sqrt();
    let time = r0 / v0;
    let sx = [r0, 1.0, v0, v0, m0];
    let at = DMatrix::from_fn(5, 5, |i, j| time * a[(i, j)] * sx[j] / sx[i]);
    let bt = DMatrix::from_fn(5, 2, |i, j| time * b[(i, j)] * f_max / sx[i]);
    let qt = DMatrix::from_fn(5, 5, |i, j| q[(i, j)] * sx[i] * sx[j]);
    let rt = &rr * (f_max * f_max);
    let sol = solve_care(&at, &bt, &qt, &rt)?;
    let mut k = [[0.0; 5]; 2];
    for (i, row) in k.iter_mut().enumerate() {
        for (j, kij) in row.iter_mut().enumerate() {
            *kij = f_max * sol.k[(i, j)] / sx[j];
        }
    }
    let p = DMatrix::from_fn(5, 5, |i, j| time * sol.p[(i, j)] / (sx[i] * sx[j]));
    Ok(ThesisGain { k, p, residual: sol.residual })
}

/// Largest real part (1/s) of the eigenvalues of the **true** linearised dynamics (exact
/// Jacobian of eq 4.34, four orbital states, at the circular orbit of radius `r`, mass `m`,
/// angular thrust `f_theta`) closed with the orbital columns of the gain `k`. Positive: the
/// tracking loop diverges there.
pub fn closed_loop_abscissa(
    k: &[[f64; 5]; 2],
    mu: f64,
    r: f64,
    m: f64,
    f_theta: f64,
    c: f64,
) -> f64 {
    let (a, b) = linearise(mu, r, m, f_theta, c);
    let k = DMatrix::from_fn(2, 4, |i, j| k[i][j]);
    let acl = a.view((0, 0), (4, 4)) - b.view((0, 0), (4, 2)) * k;
    acl.complex_eigenvalues().iter().map(|e| e.re).fold(f64::NEG_INFINITY, f64::max)
}

/// The thesis-literal closed-loop thrust law `sat(u0 - K x_err)` with one fixed gain.
#[derive(Clone, Debug)]
pub struct ThesisController {
    /// What is tracked.
    pub reference: GuidedReference,
    /// Fixed gain.
    pub gain: ThesisGain,
    /// Maximum thrust magnitude (N).
    pub f_max: f64,
    /// Initial mass (kg).
    pub m0: f64,
    /// Exhaust velocity (m/s).
    pub exhaust_velocity: f64,
}

impl ThesisController {
    /// Reference mass (kg) at `t` for the current mass `m`: `m0 - F min(t, t_arrival) / c` for a
    /// transfer, `m` (no mass feedback) for escape.
    pub fn mass_reference(&self, t: f64, m: f64) -> f64 {
        match self.reference {
            GuidedReference::Transfer { thrust, .. } => {
                self.m0 - thrust * t.min(self.reference.arrival_time()) / self.exhaust_velocity
            }
            GuidedReference::Escape { .. } => m,
        }
    }

    /// Saturated command (N) at `t`, state `y`.
    pub fn command(&self, t: f64, y: &PolarState) -> [f64; 2] {
        let x_ref = self.reference.state(t);
        let err = [
            y[R] - x_ref[0],
            y[THETA] - x_ref[1],
            y[VR] - x_ref[2],
            y[VTHETA] - x_ref[3],
            y[MASS] - self.mass_reference(t, y[MASS]),
        ];
        let u0 = self.reference.feedforward(t, y[MASS]);
        saturated_feedback(u0, &self.gain.k, &err, self.f_max)
    }
}

impl ThrustLaw for ThesisController {
    fn thrust(&self, t: f64, y: &PolarState) -> [f64; 2] {
        self.command(t, y)
    }
}

fn fly_thesis(
    p: &GuidanceProblem,
    reference: GuidedReference,
    t_end: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    // The linearisation point: initial orbit, initial mass, the reference's angular thrust at
    // the start (eq 4.10's F for a transfer, m0 a_theta for escape).
    let f = reference.feedforward(0.0, p.m0)[1];
    let gain = thesis_gain(p.mu, p.r0, p.m0, f, p.exhaust_velocity, p.f_max, &p.weights)?;
    let residual = gain.residual;
    let law = ThesisController {
        reference,
        gain,
        f_max: p.f_max,
        m0: p.m0,
        exhaust_velocity: p.exhaust_velocity,
    };
    propagate(p, law, &reference, t_end, residual)
}

/// Thesis-literal circle-to-circle transfer (thesis 4.2.3): reference A.12-A.15 with thrust
/// `reference_fraction * f_max` (thesis: 0.75) from `p.r0` to `r_final`, then `hold_orbits`
/// circular periods there (thesis: 3); fixed gain from eqs 4.7-4.8 at `p.r0`.
/// `p.schedule_points` is not used.
///
/// # Errors
/// Invalid inputs, Riccati or integrator failures.
pub fn fly_transfer_thesis(
    p: &GuidanceProblem,
    r_final: f64,
    reference_fraction: f64,
    hold_orbits: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    let (reference, t_end) = transfer_reference(p, r_final, reference_fraction, hold_orbits)?;
    fly_thesis(p, reference, t_end)
}

/// Thesis-literal escape along the reduced reference `a_p = c_factor f_max / m0` (thesis 4.2.4)
/// with the feed-forward of eqs 4.43-4.44, fixed gain from eqs 4.7-4.8 at `p.r0` with
/// `F = c_factor f_max`, up to the reference escape time (eq 4.47).
///
/// # Errors
/// Invalid inputs, Riccati or integrator failures.
pub fn fly_escape_thesis(
    p: &GuidanceProblem,
    c_factor: f64,
) -> Result<GuidanceResult, TrajectoryError> {
    let (reference, t_end) = escape_reference(p, c_factor)?;
    fly_thesis(p, reference, t_end)
}
