//! Planar two-body equations of motion in polar coordinates with thrust and mass flow
//! (thesis eqs 3.3-3.7 for angular thrust, thesis eq 4.34 with radial and angular thrust).
//!
//! State `[r (m), theta (rad), v_r (m/s), v_theta (m/s), m (kg)]`:
//! `r' = v_r`, `theta' = v_theta / r`, `v_r' = v_theta^2/r - mu/r^2 + F_r/m`,
//! `v_theta' = -v_r v_theta / r + F_theta/m`, `m' = -|F|/c`.

use super::integrator::OdeSystem;

pub use crate::constants::{G0, MOON_ORBIT_RADIUS, MU_EARTH, R_EARTH, R_GEO};

/// Index of the radius `r` (m) in [`PolarState`].
pub const R: usize = 0;
/// Index of the angular position `theta` (rad).
pub const THETA: usize = 1;
/// Index of the radial velocity `v_r` (m/s).
pub const VR: usize = 2;
/// Index of the angular velocity component `v_theta` (m/s).
pub const VTHETA: usize = 3;
/// Index of the mass `m` (kg).
pub const MASS: usize = 4;

/// Planar state `[r (m), theta (rad), v_r (m/s), v_theta (m/s), m (kg)]`.
pub type PolarState = [f64; 5];

/// Specific orbital energy `v^2/2 - mu/r` (J/kg), thesis eq 3.70.
pub fn specific_energy(mu: f64, y: &PolarState) -> f64 {
    0.5 * (y[VR] * y[VR] + y[VTHETA] * y[VTHETA]) - mu / y[R]
}

/// Specific angular momentum `r v_theta` (m^2/s).
pub fn angular_momentum(y: &PolarState) -> f64 {
    y[R] * y[VTHETA]
}

/// Circular orbit of radius `r` (m) at `theta = 0` with mass `m` (kg).
pub fn circular_state(mu: f64, r: f64, m: f64) -> PolarState {
    [r, 0.0, 0.0, (mu / r).sqrt(), m]
}

/// Local gravitational acceleration `mu / r^2` (m/s^2).
pub fn gravity(mu: f64, r: f64) -> f64 {
    mu / (r * r)
}

/// A thrust program: the force `[F_r, F_theta]` (N) at time `t` (s) and state `y`.
pub trait ThrustLaw {
    /// Radial and angular thrust components (N).
    fn thrust(&self, t: f64, y: &PolarState) -> [f64; 2];
}

/// How the mass changes with thrust.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum MassFlow {
    /// `m' = -sqrt(F_r^2 + F_theta^2) / c`, the physical magnitude (thesis eq 4.34).
    Magnitude,
    /// `m' = -(F_r + F_theta) / c`, thesis eq 4.48 as printed (`sqrt(F_r + F_theta)` read as the
    /// plain sum); kept only to reproduce the published thrust reduction factor 0.4323.
    PrintedSum,
    /// Constant mass: the constant-propulsive-acceleration model of paper Table 2.
    Constant,
}

/// Planar two-body dynamics with a thrust program.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PlanarDynamics<L> {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// Exhaust velocity `c = g0 Isp` (m/s).
    pub exhaust_velocity: f64,
    /// Mass-flow model.
    pub mass_flow: MassFlow,
    /// The thrust program.
    pub law: L,
}

impl<L: ThrustLaw> PlanarDynamics<L> {
    /// Mass flow rate `m'` (kg/s, negative) for thrust `f = [F_r, F_theta]` (N).
    pub fn mass_rate(&self, f: [f64; 2]) -> f64 {
        match self.mass_flow {
            MassFlow::Magnitude => -f[0].hypot(f[1]) / self.exhaust_velocity,
            MassFlow::PrintedSum => -(f[0] + f[1]) / self.exhaust_velocity,
            MassFlow::Constant => 0.0,
        }
    }
}

impl<L: ThrustLaw> OdeSystem<5> for PlanarDynamics<L> {
    fn rhs(&self, t: f64, y: &PolarState, dydt: &mut PolarState) {
        let [r, _, vr, vt, m] = *y;
        let f = self.law.thrust(t, y);
        let inv_r = 1.0 / r;
        dydt[R] = vr;
        dydt[THETA] = vt * inv_r;
        dydt[VR] = vt * vt * inv_r - self.mu * inv_r * inv_r + f[0] / m;
        dydt[VTHETA] = -vr * vt * inv_r + f[1] / m;
        dydt[MASS] = self.mass_rate(f);
    }
}
