//! Inclination change during a low-thrust spiral (thesis appendix A.2): the approximation
//! `i(t) = (a_N / 2 a_p) ln(v0 / (v0 - a_p t))` (thesis eq A.31), from out-of-plane thrust
//! `N = a_N cos(theta)` (eq A.25, theta measured from the ascending node) on a near-circular orbit
//! whose radius follows eq A.12, checked against a 3-D two-body propagation.

use super::error::TrajectoryError;
use super::integrator::{Dop853, OdeSystem, Tolerances};

/// Inclination (rad) after `t` (s) from thesis eq A.31, starting equatorial.
pub fn inclination_a31(v0: f64, a_p: f64, a_n: f64, t: f64) -> f64 {
    0.5 * a_n / a_p * (v0 / (v0 - a_p * t)).ln()
}

/// 3-D two-body motion `[x, y, z, vx, vy, vz]` (m, m/s) with constant accelerations: `a_p` in the
/// orbital plane perpendicular to the radius (angular pointing) and `a_n cos(u)` along the orbit
/// normal, `u` the argument of latitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutOfPlaneThrust {
    /// Gravitational parameter (m^3/s^2).
    pub mu: f64,
    /// In-plane (tangential) acceleration (m/s^2).
    pub a_p: f64,
    /// Amplitude of the normal acceleration (m/s^2).
    pub a_n: f64,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Inclination (rad) of a Cartesian state: `cos i = h_z / h` (thesis eq A.16).
pub fn inclination_of(y: &[f64; 6]) -> f64 {
    let h = cross([y[0], y[1], y[2]], [y[3], y[4], y[5]]);
    (h[2] / norm(h)).clamp(-1.0, 1.0).acos()
}

impl OdeSystem<6> for OutOfPlaneThrust {
    fn rhs(&self, _t: f64, y: &[f64; 6], d: &mut [f64; 6]) {
        let r = [y[0], y[1], y[2]];
        let v = [y[3], y[4], y[5]];
        let rn = norm(r);
        let h = cross(r, v);
        let hn = norm(h);
        let h_hat = [h[0] / hn, h[1] / hn, h[2] / hn];
        let r_hat = [r[0] / rn, r[1] / rn, r[2] / rn];
        let t_hat = cross(h_hat, r_hat);
        // Node line z x h; on an equatorial orbit take the x axis.
        let node = cross([0.0, 0.0, 1.0], h_hat);
        let nn = norm(node);
        let n_hat =
            if nn > 1e-14 { [node[0] / nn, node[1] / nn, node[2] / nn] } else { [1.0, 0.0, 0.0] };
        let m_hat = cross(h_hat, n_hat);
        let cos_u = dot(r_hat, n_hat) / dot(r_hat, n_hat).hypot(dot(r_hat, m_hat));
        let g = -self.mu / (rn * rn * rn);
        let an = self.a_n * cos_u;
        for i in 0..3 {
            d[i] = v[i];
            d[3 + i] = g * r[i] + self.a_p * t_hat[i] + an * h_hat[i];
        }
    }
}

/// One sample of the inclination comparison.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InclinationSample {
    /// Time (s).
    pub t: f64,
    /// Propagated inclination (rad).
    pub propagated: f64,
    /// Thesis eq A.31 (rad).
    pub a31: f64,
    /// Orbit radius (m).
    pub r: f64,
}

/// Propagates from the circular equatorial orbit `r0` (m) and samples the inclination at
/// `samples` evenly spaced times up to `t_end` (s).
///
/// # Errors
/// Invalid inputs (non-positive values, `t_end` beyond the spiral's validity `v0 / a_p`), or an
/// integrator error.
pub fn compare_inclination(
    thrust: &OutOfPlaneThrust,
    r0: f64,
    t_end: f64,
    samples: usize,
) -> Result<Vec<InclinationSample>, TrajectoryError> {
    for (name, v) in [("mu", thrust.mu), ("a_p", thrust.a_p), ("r0", r0), ("t_end", t_end)] {
        crate::check::positive(name, v)?;
    }
    if !thrust.a_n.is_finite() {
        return Err(TrajectoryError::invalid("a_n", thrust.a_n, "finite"));
    }
    let v0 = (thrust.mu / r0).sqrt();
    if t_end >= v0 / thrust.a_p {
        return Err(TrajectoryError::invalid("t_end", t_end, "below v0 / a_p"));
    }
    if samples < 2 {
        return Err(TrajectoryError::invalid("samples", samples as f64, "2.."));
    }
    let tol = Tolerances::new(1e-11, 1e-6)?;
    let y0 = [r0, 0.0, 0.0, 0.0, v0, 0.0];
    let mut integ = Dop853::new(thrust, 0.0, y0, tol)?;
    let mut out = Vec::with_capacity(samples);
    for k in 0..samples {
        let t = t_end * k as f64 / (samples - 1) as f64;
        if t > integ.t() {
            integ.advance(thrust, t, &[])?;
        }
        let y = integ.y();
        out.push(InclinationSample {
            t,
            propagated: inclination_of(y),
            a31: inclination_a31(v0, thrust.a_p, thrust.a_n, t),
            r: norm([y[0], y[1], y[2]]),
        });
    }
    Ok(out)
}
