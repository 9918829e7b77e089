//! Torque-free flight of a separated rigid body: once the springs are free and the bodies apart,
//! nothing acts on either (zero gravity, no damping), so each centre of mass moves at constant
//! velocity and each body turns under Euler's equations `I w' = -w x (I w)` (body axes), which
//! keep its angular momentum (world axes) and rotational energy. The ejection hands the bodies
//! over to this at the end of the contact phase instead of stepping MuJoCo through empty space.
//!
//! Euler's equations and the attitude `q' = q (0, w) / 2` are integrated by classical RK4 at
//! [`FLIGHT_STEP_S`]: at the tip-off rates of an ejection (`|w| h` below 1e-2) its error is below
//! 1e-12 relative, far under the contact phase's Euler step.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Step of the attitude integration, s (also the clearance sampling interval of the ejection's
/// free-flight phase).
pub const FLIGHT_STEP_S: f64 = 1e-3;

/// A rigid body's state at the start of its free flight and what it carries along.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeBody {
    /// Start time, s.
    pub t0_s: f64,
    /// Centre of mass at `t0_s`, m (world).
    pub com_m: Vector3<f64>,
    /// Centre-of-mass velocity, m/s (world; constant).
    pub com_velocity_m_s: Vector3<f64>,
    /// Attitude at `t0_s` (body to world).
    pub attitude: UnitQuaternion<f64>,
    /// Angular velocity at `t0_s`, rad/s (body axes).
    pub omega_body_rad_s: Vector3<f64>,
    /// Inertia about the centre of mass, kg m^2 (body axes; symmetric positive definite).
    pub inertia_body_kg_m2: Matrix3<f64>,
}

/// Pose of a body at one instant: where a point fixed in it is, and its attitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightPose {
    /// Centre of mass, m (world).
    pub com_m: Vector3<f64>,
    /// Attitude (body to world).
    pub attitude: UnitQuaternion<f64>,
    /// Angular velocity, rad/s (body axes).
    pub omega_body_rad_s: Vector3<f64>,
}

impl FlightPose {
    /// World position of a point at `r_body` from the centre of mass (body axes), m.
    pub fn point(&self, r_body: &Vector3<f64>) -> Vector3<f64> {
        self.com_m + self.attitude * r_body
    }
}

/// The flight of one body sampled every [`FLIGHT_STEP_S`] from `t0_s` to an end time; any
/// instant in between is one RK4 step from the sample before it.
#[derive(Debug, Clone)]
pub struct Flight {
    body: FreeBody,
    inverse_inertia: Matrix3<f64>,
    /// Attitude and body rates at `t0_s + i FLIGHT_STEP_S`.
    samples: Vec<(UnitQuaternion<f64>, Vector3<f64>)>,
}

impl Flight {
    /// Integrate the flight of `body` to `t_end_s` (`None` if its inertia is singular).
    pub fn new(body: FreeBody, t_end_s: f64) -> Option<Self> {
        let inverse_inertia = body.inertia_body_kg_m2.try_inverse()?;
        let n = ((t_end_s - body.t0_s) / FLIGHT_STEP_S).ceil().max(0.0) as usize;
        let mut samples = Vec::with_capacity(n + 1);
        let mut s = (body.attitude, body.omega_body_rad_s);
        samples.push(s);
        for _ in 0..n {
            s = rk4(&body.inertia_body_kg_m2, &inverse_inertia, s, FLIGHT_STEP_S);
            samples.push(s);
        }
        Some(Self { body, inverse_inertia, samples })
    }

    /// The body at time `t_s` (clamped to the integrated span).
    pub fn at(&self, t_s: f64) -> FlightPose {
        let tau = (t_s - self.body.t0_s).max(0.0);
        let i = ((tau / FLIGHT_STEP_S).floor() as usize).min(self.samples.len() - 1);
        let h = (tau - i as f64 * FLIGHT_STEP_S).max(0.0);
        let s = if h > 0.0 {
            rk4(&self.body.inertia_body_kg_m2, &self.inverse_inertia, self.samples[i], h)
        } else {
            self.samples[i]
        };
        FlightPose {
            com_m: self.body.com_m + self.body.com_velocity_m_s * tau,
            attitude: s.0,
            omega_body_rad_s: s.1,
        }
    }

    /// The body's state at the start.
    pub fn body(&self) -> &FreeBody {
        &self.body
    }

    /// Upper bound of `|w|` over the whole flight, rad/s: the rotational energy
    /// `w . I w / 2` is constant, so `|w|^2 <= 2 T / I_min`.
    pub fn max_rate_rad_s(&self) -> f64 {
        let i = &self.body.inertia_body_kg_m2;
        let w = &self.body.omega_body_rad_s;
        let two_t = w.dot(&(i * w));
        let i_min = i.symmetric_eigenvalues().min();
        if i_min > 0.0 { (two_t / i_min).sqrt() } else { f64::INFINITY }
    }
}

/// Time derivative of (attitude, body rates) under Euler's equations.
fn derivative(
    i: &Matrix3<f64>,
    i_inv: &Matrix3<f64>,
    q: &Quaternion<f64>,
    w: &Vector3<f64>,
) -> (Quaternion<f64>, Vector3<f64>) {
    let dq = q * Quaternion::new(0.0, w.x, w.y, w.z) * 0.5;
    let dw = i_inv * (-w.cross(&(i * w)));
    (dq, dw)
}

/// One classical RK4 step of length `h` (the quaternion renormalised after the step).
fn rk4(
    i: &Matrix3<f64>,
    i_inv: &Matrix3<f64>,
    (q0, w0): (UnitQuaternion<f64>, Vector3<f64>),
    h: f64,
) -> (UnitQuaternion<f64>, Vector3<f64>) {
    let q0 = q0.into_inner();
    let (k1q, k1w) = derivative(i, i_inv, &q0, &w0);
    let (k2q, k2w) = derivative(i, i_inv, &(q0 + k1q * (h / 2.0)), &(w0 + k1w * (h / 2.0)));
    let (k3q, k3w) = derivative(i, i_inv, &(q0 + k2q * (h / 2.0)), &(w0 + k2w * (h / 2.0)));
    let (k4q, k4w) = derivative(i, i_inv, &(q0 + k3q * h), &(w0 + k3w * h));
    let q = q0 + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
    let w = w0 + (k1w + k2w * 2.0 + k3w * 2.0 + k4w) * (h / 6.0);
    (UnitQuaternion::new_normalize(q), w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body(w: [f64; 3], i: [f64; 3]) -> FreeBody {
        FreeBody {
            t0_s: 0.2,
            com_m: Vector3::new(0.0, 0.0, 0.1),
            com_velocity_m_s: Vector3::new(0.01, 0.0, 0.5),
            attitude: UnitQuaternion::identity(),
            omega_body_rad_s: Vector3::from(w),
            inertia_body_kg_m2: Matrix3::from_diagonal(&Vector3::from(i)),
        }
    }

    #[test]
    fn constant_rate_about_a_principal_axis_is_a_rotation_at_that_rate() {
        let f = Flight::new(body([0.0, 2.0, 0.0], [1e-3, 2e-3, 3e-3]), 1.2).unwrap();
        let p = f.at(1.2);
        // 2 rad/s for 1 s about y.
        let exact = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 2.0);
        assert!(p.attitude.angle_to(&exact) < 1e-12, "{}", p.attitude.angle_to(&exact));
        assert!((p.com_m - Vector3::new(0.01, 0.0, 0.6)).norm() < 1e-15);
    }

    #[test]
    fn axisymmetric_body_precesses_at_the_closed_form_body_rate() {
        // I1 = I2: w_z constant, the transverse rate turns in body axes at (I3 - I1)/I1 w_z.
        let (i1, i3, wz) = (2e-3, 3e-3, 1.5);
        let f = Flight::new(body([0.8, 0.0, wz], [i1, i1, i3]), 1.2).unwrap();
        let p = f.at(0.2 + 0.7345);
        let lambda = (i3 - i1) / i1 * wz;
        let angle = lambda * 0.7345;
        let exact = Vector3::new(0.8 * angle.cos(), 0.8 * angle.sin(), wz);
        assert!((p.omega_body_rad_s - exact).norm() < 1e-12, "{}", p.omega_body_rad_s - exact);
    }

    #[test]
    fn angular_momentum_and_energy_are_kept_in_tumbling_flight() {
        let i = [1e-3, 2e-3, 3.5e-3];
        let f = Flight::new(body([1.0, 0.1, 1.2], i), 3.2).unwrap();
        let b = f.body();
        let l = |p: &FlightPose| p.attitude * (b.inertia_body_kg_m2 * p.omega_body_rad_s);
        let e =
            |p: &FlightPose| p.omega_body_rad_s.dot(&(b.inertia_body_kg_m2 * p.omega_body_rad_s));
        let (p0, p1) = (f.at(0.2), f.at(3.2 - 0.00037));
        assert!((l(&p1) - l(&p0)).norm() / l(&p0).norm() < 1e-10);
        assert!((e(&p1) - e(&p0)).abs() / e(&p0) < 1e-10);
        assert!(p1.omega_body_rad_s.norm() <= f.max_rate_rad_s() * (1.0 + 1e-12));
    }
}
