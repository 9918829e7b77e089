//! Autonomous navigation during a low-thrust spiral (thesis section 4.2.2): an extended Kalman
//! filter on the polar two-body dynamics of eq 4.34 with the thesis' optical measurements,
//! the Earth's angular diameter and the angular position (eq 4.36).
//!
//! The thesis writes the filter in continuous time (eqs 4.29-4.31, a continuous measurement).
//! Sensors sample, so this is its continuous-discrete form: between samples the estimate and
//! its covariance follow eqs 4.29-4.30 without the measurement terms (`x' = f(x, u)`,
//! `P' = F P + P F^T + Q`, with `F` of eq 4.32), and at each sample the discrete update with
//! `H` of eq 4.33 and the gain `K = P H^T (H P H^T + R)^-1`, the limit of eq 4.31 for a
//! sampled measurement; the covariance update is Joseph's form (it stays symmetric and positive).
//! The initial estimate and covariance are eqs 4.27-4.28.
//!
//! The noise levels are not published. [`NavigationNoise::default`] states the assumed ones:
//! an Earth-horizon sensor and a star tracker of CubeSat class, and a thrust-execution error as
//! white acceleration noise.

use super::dynamics::{MASS, PolarState, R, R_EARTH, THETA, VR, VTHETA};
use super::error::TrajectoryError;
use nalgebra::{SMatrix, SVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// A 5 x 5 matrix over the polar state `[r, theta, v_r, v_theta, m]`.
pub type Matrix5 = SMatrix<f64, 5, 5>;
/// The measurement Jacobian (2 x 5).
pub type Matrix2x5 = SMatrix<f64, 2, 5>;

/// Noise of the sensors and of the dynamics (1-sigma values; the published work gives none).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NavigationNoise {
    /// Earth angular-diameter measurement, rad (1 sigma).
    pub horizon_sigma_rad: f64,
    /// Angular-position measurement (star-tracker heading with the Earth-pointing law), rad.
    pub angle_sigma_rad: f64,
    /// White acceleration noise on each velocity component, spectral density, m^2/s^3 (the
    /// thrust-execution error: a sigma of `a` held for `tau` seconds is `a^2 tau`).
    pub acceleration_psd_m2_s3: f64,
    /// White noise on the mass rate, spectral density, kg^2/s (propellant-flow uncertainty).
    pub mass_psd_kg2_s: f64,
}

impl Default for NavigationNoise {
    /// Assumptions, stated: an Earth-horizon sensor of 0.05 deg (1 sigma) on the angular
    /// diameter; the angular position to 0.01 deg (a star tracker's ~10 arcsec heading, with
    /// the Earth-pointing law's error); a thrust-execution error of 1e-6 m/s^2 (about 1 % of a
    /// 10x-minimum-thrust 3U stack's acceleration) correlated over 60 s; a propellant-flow
    /// uncertainty of 1e-9 kg/s over 60 s.
    fn default() -> Self {
        Self {
            horizon_sigma_rad: 0.05f64.to_radians(),
            angle_sigma_rad: 0.01f64.to_radians(),
            acceleration_psd_m2_s3: 1e-12 * 60.0,
            mass_psd_kg2_s: 1e-18 * 60.0,
        }
    }
}

impl NavigationNoise {
    fn validate(&self) -> Result<(), TrajectoryError> {
        for (name, v) in [
            ("horizon_sigma_rad", self.horizon_sigma_rad),
            ("angle_sigma_rad", self.angle_sigma_rad),
        ] {
            crate::check::positive(name, v)?;
        }
        crate::check::non_negative("acceleration_psd_m2_s3", self.acceleration_psd_m2_s3)?;
        crate::check::non_negative("mass_psd_kg2_s", self.mass_psd_kg2_s)?;
        Ok(())
    }

    /// The continuous process-noise density `Q` of eq 4.25 (velocity and mass components).
    pub fn process(&self) -> Matrix5 {
        let mut q = Matrix5::zeros();
        q[(VR, VR)] = self.acceleration_psd_m2_s3;
        q[(VTHETA, VTHETA)] = self.acceleration_psd_m2_s3;
        q[(MASS, MASS)] = self.mass_psd_kg2_s;
        q
    }

    /// The measurement covariance `R` of eq 4.26.
    pub fn measurement(&self) -> SMatrix<f64, 2, 2> {
        SMatrix::<f64, 2, 2>::from_diagonal(&SVector::<f64, 2>::new(
            self.horizon_sigma_rad.powi(2),
            self.angle_sigma_rad.powi(2),
        ))
    }
}

/// Eq 4.34: the polar two-body dynamics with thrust `u = [F_r, F_theta]` (N), `mu` (m^3/s^2)
/// and exhaust velocity `c` (m/s).
pub fn dynamics(x: &PolarState, u: [f64; 2], mu: f64, c: f64) -> PolarState {
    let [r, _, vr, vt, m] = *x;
    [
        vr,
        vt / r,
        vt * vt / r - mu / (r * r) + u[0] / m,
        -vr * vt / r + u[1] / m,
        -u[0].hypot(u[1]) / c,
    ]
}

/// Eq 4.32: the Jacobian of [`dynamics`] in the state, at `x` and `u`.
pub fn dynamics_jacobian(x: &PolarState, u: [f64; 2], mu: f64) -> Matrix5 {
    let [r, _, vr, vt, m] = *x;
    let mut f = Matrix5::zeros();
    f[(R, VR)] = 1.0;
    f[(THETA, R)] = -vt / (r * r);
    f[(THETA, VTHETA)] = 1.0 / r;
    f[(VR, R)] = -vt * vt / (r * r) + 2.0 * mu / (r * r * r);
    f[(VR, VTHETA)] = 2.0 * vt / r;
    f[(VR, MASS)] = -u[0] / (m * m);
    f[(VTHETA, R)] = vr * vt / (r * r);
    f[(VTHETA, VR)] = -vt / r;
    f[(VTHETA, VTHETA)] = -vr / r;
    f[(VTHETA, MASS)] = -u[1] / (m * m);
    f
}

/// Eq 4.36 with eq 4.35: the Earth's angular diameter `2 atan(R_Earth / r)` (rad) and the
/// angular position (rad).
pub fn measurement(x: &PolarState) -> [f64; 2] {
    [2.0 * (R_EARTH / x[R]).atan(), x[THETA]]
}

/// Eq 4.33: the Jacobian of [`measurement`].
pub fn measurement_jacobian(x: &PolarState) -> Matrix2x5 {
    let r = x[R];
    let mut h = Matrix2x5::zeros();
    h[(0, R)] = -2.0 * R_EARTH / (r * r + R_EARTH * R_EARTH);
    h[(1, THETA)] = 1.0;
    h
}

/// An angle difference wrapped to (-pi, pi].
fn wrap(a: f64) -> f64 {
    let w = a.rem_euclid(std::f64::consts::TAU);
    if w > std::f64::consts::PI { w - std::f64::consts::TAU } else { w }
}

/// The continuous-discrete extended Kalman filter (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Ekf {
    /// The estimate `x^` (eq 4.27 at the start).
    pub x: PolarState,
    /// Its covariance `P` (eq 4.28 at the start).
    pub p: Matrix5,
    /// Gravitational parameter, m^3/s^2.
    pub mu: f64,
    /// Exhaust velocity, m/s.
    pub exhaust_velocity: f64,
    /// The noise the filter assumes.
    pub noise: NavigationNoise,
}

/// Largest integration substep of the prediction, s (fourth-order Runge-Kutta on `x` and `P`;
/// an orbit at 20 000 km takes 7.8 h, so the truncation error is far below the noise).
pub const MAX_SUBSTEP_S: f64 = 10.0;

impl Ekf {
    /// A filter from the initial estimate and the 1-sigma of each state (eqs 4.27-4.28,
    /// uncorrelated).
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] for a non-physical estimate, sigma or noise level.
    pub fn new(
        x0: PolarState,
        sigma0: [f64; 5],
        mu: f64,
        exhaust_velocity: f64,
        noise: NavigationNoise,
    ) -> Result<Self, TrajectoryError> {
        crate::check::positive("initial radius estimate (m)", x0[R])?;
        crate::check::positive("initial mass estimate (kg)", x0[MASS])?;
        crate::check::positive("mu (m^3/s^2)", mu)?;
        crate::check::positive("exhaust velocity (m/s)", exhaust_velocity)?;
        for (i, s) in sigma0.iter().enumerate() {
            crate::check::positive(
                [
                    "sigma r (m)",
                    "sigma theta (rad)",
                    "sigma v_r (m/s)",
                    "sigma v_theta (m/s)",
                    "sigma m (kg)",
                ][i],
                *s,
            )?;
        }
        noise.validate()?;
        let p = Matrix5::from_diagonal(&SVector::<f64, 5>::from_iterator(sigma0.map(|s| s * s)));
        Ok(Self { x: x0, p, mu, exhaust_velocity, noise })
    }

    /// Propagates the estimate and its covariance over `dt` (s) under the thrust `u` (N):
    /// eqs 4.29-4.30 between measurements.
    pub fn predict(&mut self, u: [f64; 2], dt: f64) {
        let n = (dt / MAX_SUBSTEP_S).ceil().max(1.0) as usize;
        let h = dt / n as f64;
        let q = self.noise.process();
        let (mu, c) = (self.mu, self.exhaust_velocity);
        let rhs = |x: &PolarState, p: &Matrix5| {
            let f = dynamics_jacobian(x, u, mu);
            (dynamics(x, u, mu, c), f * p + p * f.transpose() + q)
        };
        for _ in 0..n {
            let (x, p) = (self.x, self.p);
            let add = |x: &PolarState, k: &PolarState, s: f64| -> PolarState {
                std::array::from_fn(|i| x[i] + s * k[i])
            };
            let (k1, l1) = rhs(&x, &p);
            let (k2, l2) = rhs(&add(&x, &k1, h / 2.0), &(p + l1 * (h / 2.0)));
            let (k3, l3) = rhs(&add(&x, &k2, h / 2.0), &(p + l2 * (h / 2.0)));
            let (k4, l4) = rhs(&add(&x, &k3, h), &(p + l3 * h));
            self.x = std::array::from_fn(|i| {
                x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            let pn = p + (l1 + l2 * 2.0 + l3 * 2.0 + l4) * (h / 6.0);
            self.p = (pn + pn.transpose()) * 0.5;
        }
    }

    /// The discrete update with measurement `z = [phi_Earth, theta]` (rad): returns the
    /// innovation (the angle wrapped).
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] when the innovation covariance is not positive definite
    /// (a diverged filter).
    pub fn update(&mut self, z: [f64; 2]) -> Result<[f64; 2], TrajectoryError> {
        let h = measurement_jacobian(&self.x);
        let zp = measurement(&self.x);
        let y = SVector::<f64, 2>::new(z[0] - zp[0], wrap(z[1] - zp[1]));
        let r = self.noise.measurement();
        let s = h * self.p * h.transpose() + r;
        let Some(s_inv) = s.try_inverse() else {
            return Err(TrajectoryError::OutOfRange(units::OutOfRange::new(
                "innovation covariance",
                s.determinant(),
                "positive definite (the filter diverged)",
            )));
        };
        let k = self.p * h.transpose() * s_inv;
        let dx = k * y;
        for i in 0..5 {
            self.x[i] += dx[i];
        }
        let ikh = Matrix5::identity() - k * h;
        let p = ikh * self.p * ikh.transpose() + k * r * k.transpose();
        self.p = (p + p.transpose()) * 0.5;
        Ok([y[0], y[1]])
    }

    /// 1-sigma of each state, from the diagonal of `P`.
    pub fn sigma(&self) -> [f64; 5] {
        std::array::from_fn(|i| self.p[(i, i)].max(0.0).sqrt())
    }

    /// The normalised estimation error squared of `truth`: `e^T P^-1 e` with `e = x - x^`
    /// (the angle wrapped); `None` when `P` is not positive definite.
    pub fn nees(&self, truth: &PolarState) -> Option<f64> {
        let s = self.sigma();
        if s.iter().any(|v| *v <= 0.0) {
            return None;
        }
        // In units of each state's sigma, so that the Cholesky factor is well conditioned.
        let e = SVector::<f64, 5>::from_fn(|i, _| {
            let d = if i == THETA { wrap(truth[i] - self.x[i]) } else { truth[i] - self.x[i] };
            d / s[i]
        });
        let scaled = Matrix5::from_fn(|i, j| self.p[(i, j)] / (s[i] * s[j]));
        let chol = scaled.cholesky()?;
        Some(e.dot(&chol.solve(&e)))
    }
}

/// One navigation run: the truth with process noise, sampled measurements with their noise,
/// the filter, and a thrust law that flies on the estimate (zero-order hold between samples).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavigationProblem {
    /// Gravitational parameter, m^3/s^2.
    pub mu: f64,
    /// Exhaust velocity, m/s.
    pub exhaust_velocity: f64,
    /// The true initial state.
    pub truth0: PolarState,
    /// 1-sigma of the initial estimate's error, per state; the estimate starts at the truth
    /// plus a draw of it (eqs 4.27-4.28).
    pub sigma0: [f64; 5],
    /// The noise of the truth and the sensors (the filter assumes the same).
    pub noise: NavigationNoise,
    /// Measurement interval, s.
    pub sample_s: f64,
    /// Duration, s.
    pub duration_s: f64,
}

/// The filter at one measurement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavigationSample {
    /// Time, s.
    pub t_s: f64,
    /// The true state.
    pub truth: PolarState,
    /// The estimate after the update.
    pub estimate: PolarState,
    /// Its 1-sigma per state.
    pub sigma: [f64; 5],
    /// The normalised estimation error squared.
    pub nees: f64,
    /// The thrust applied until the next sample, N.
    pub thrust_n: [f64; 2],
}

/// A thrust law on the estimate: `(t, estimate) -> thrust (N)`, fallible (an MPC solve can fail).
pub type NavigationLaw<'a> = dyn FnMut(f64, &PolarState) -> Result<[f64; 2], TrajectoryError> + 'a;

/// A navigation run: the filter at every sample, and whether the truth fell to the Earth (the
/// run stops there).
#[derive(Clone, Debug, PartialEq)]
pub struct NavigationRun {
    /// Every sample, in time order.
    pub samples: Vec<NavigationSample>,
    /// The true orbit reached the Earth's surface.
    pub crashed: bool,
}

/// Flies `p` with seed `seed`; `law(t, estimate)` gives the thrust (N) held until the next
/// sample (a law may hold it longer itself, as the MPC does over its control step). The truth is propagated with fourth-order Runge-Kutta at [`MAX_SUBSTEP_S`] with a
/// piecewise-constant acceleration noise of density [`NavigationNoise::acceleration_psd_m2_s3`]
/// (each substep `h` draws `N(0, q / h)`), the process the filter's `Q` describes.
///
/// # Errors
/// [`TrajectoryError`] for invalid inputs, a diverged filter or a failing law.
pub fn fly_navigation(
    p: &NavigationProblem,
    seed: u64,
    law: &mut NavigationLaw<'_>,
) -> Result<NavigationRun, TrajectoryError> {
    crate::check::positive("sample interval (s)", p.sample_s)?;
    crate::check::positive("duration (s)", p.duration_s)?;
    crate::check::positive("true initial radius (m)", p.truth0[R])?;
    crate::check::positive("true initial mass (kg)", p.truth0[MASS])?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut normal = || -> f64 { StandardNormal.sample(&mut rng) };
    let x0: PolarState = std::array::from_fn(|i| p.truth0[i] + p.sigma0[i] * normal());
    let mut ekf = Ekf::new(x0, p.sigma0, p.mu, p.exhaust_velocity, p.noise)?;
    let mut truth = p.truth0;
    let steps = (p.duration_s / p.sample_s).ceil() as usize;
    let sub = (p.sample_s / MAX_SUBSTEP_S).ceil().max(1.0) as usize;
    let h = p.sample_s / sub as f64;
    let (qa, qm) = (p.noise.acceleration_psd_m2_s3, p.noise.mass_psd_kg2_s);
    let mut out = Vec::with_capacity(steps);
    let mut t = 0.0;
    for _ in 0..steps {
        let u = law(t, &ekf.x)?;
        for _ in 0..sub {
            let w = [
                0.0,
                0.0,
                (qa / h).sqrt() * normal(),
                (qa / h).sqrt() * normal(),
                (qm / h).sqrt() * normal(),
            ];
            let f = |x: &PolarState| -> PolarState {
                let d = dynamics(x, u, p.mu, p.exhaust_velocity);
                std::array::from_fn(|i| d[i] + w[i])
            };
            let add = |x: &PolarState, k: &PolarState, s: f64| -> PolarState {
                std::array::from_fn(|i| x[i] + s * k[i])
            };
            let k1 = f(&truth);
            let k2 = f(&add(&truth, &k1, h / 2.0));
            let k3 = f(&add(&truth, &k2, h / 2.0));
            let k4 = f(&add(&truth, &k3, h));
            truth = std::array::from_fn(|i| {
                truth[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
        }
        t += p.sample_s;
        if truth[R] <= R_EARTH {
            return Ok(NavigationRun { samples: out, crashed: true });
        }
        ekf.predict(u, p.sample_s);
        let zt = measurement(&truth);
        let z = [
            zt[0] + p.noise.horizon_sigma_rad * normal(),
            wrap(zt[1] + p.noise.angle_sigma_rad * normal()),
        ];
        ekf.update(z)?;
        let nees = ekf.nees(&truth).ok_or_else(|| {
            TrajectoryError::OutOfRange(units::OutOfRange::new(
                "estimate covariance",
                f64::NAN,
                "positive definite (the filter diverged)",
            ))
        })?;
        out.push(NavigationSample {
            t_s: t,
            truth,
            estimate: ekf.x,
            sigma: ekf.sigma(),
            nees,
            thrust_n: u,
        });
    }
    Ok(NavigationRun { samples: out, crashed: false })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trajectory::dynamics::{MU_EARTH, circular_state};

    /// Central differences of `g` at `x`, column `j` (relative step).
    fn numeric_column<const N: usize>(
        g: &dyn Fn(&PolarState) -> [f64; N],
        x: &PolarState,
        j: usize,
    ) -> [f64; N] {
        let h = 1e-6 * x[j].abs().max(1e-3);
        let (mut a, mut b) = (*x, *x);
        a[j] += h;
        b[j] -= h;
        let (ga, gb) = (g(&a), g(&b));
        std::array::from_fn(|i| (ga[i] - gb[i]) / (2.0 * h))
    }

    #[test]
    fn the_jacobians_are_those_of_eqs_4_34_and_4_36() {
        let x = [2.1e7, 0.7, 35.0, 4300.0, 3.9];
        let u = [2e-4, 4.5e-3];
        let f = dynamics_jacobian(&x, u, MU_EARTH);
        let h = measurement_jacobian(&x);
        for j in 0..5 {
            let fc = numeric_column(&|y| dynamics(y, u, MU_EARTH, 1.2e4), &x, j);
            let hc = numeric_column(&|y| measurement(y), &x, j);
            for i in 0..5 {
                // The mass rate's dependence on u is not a state derivative: zero column.
                let scale = f[(i, j)].abs().max(1e-12);
                assert!(
                    (f[(i, j)] - fc[i]).abs() <= 1e-5 * scale + 1e-14,
                    "F[{i},{j}] {} vs {}",
                    f[(i, j)],
                    fc[i]
                );
            }
            for i in 0..2 {
                assert!((h[(i, j)] - hc[i]).abs() <= 1e-6 * h[(i, j)].abs() + 1e-15, "H[{i},{j}]");
            }
        }
    }

    /// The MPC's error dynamics (thesis eq 4.19) as printed are this Jacobian at `u = (0, F)`,
    /// entry for entry. Its `B` (eq 4.20) is printed with six rows for five states: the fourth,
    /// `[1/m, 0]`, repeats the third; without it `B` is `d f / d u` of eq 4.34 at `u = (0, F)`.
    #[test]
    fn eq_4_19_as_printed_is_the_jacobian_at_the_feedforward_thrust() {
        let (r, vr, vt, m, f) = (2.3e7, 12.0, 4100.0, 3.8, 1e-3);
        let x = [r, 0.4, vr, vt, m];
        let a = dynamics_jacobian(&x, [0.0, f], MU_EARTH);
        let mut printed = Matrix5::zeros();
        printed[(0, 2)] = 1.0;
        printed[(1, 0)] = -vt / (r * r);
        printed[(1, 3)] = 1.0 / r;
        printed[(2, 0)] = -vt * vt / (r * r) + 2.0 * MU_EARTH / (r * r * r);
        printed[(2, 3)] = 2.0 * vt / r;
        printed[(3, 0)] = vr * vt / (r * r);
        printed[(3, 2)] = -vt / r;
        printed[(3, 3)] = -vr / r;
        printed[(3, 4)] = -f / (m * m);
        assert_eq!(a, printed);
    }

    #[test]
    fn a_noise_free_update_at_the_truth_changes_nothing() {
        let x = circular_state(MU_EARTH, 2e7, 4.0);
        let mut ekf =
            Ekf::new(x, [1e4, 1e-3, 1.0, 1.0, 0.01], MU_EARTH, 1.2e4, NavigationNoise::default())
                .unwrap();
        let p0 = ekf.p;
        let y = ekf.update(measurement(&x)).unwrap();
        assert_eq!(y, [0.0, 0.0]);
        assert_eq!(ekf.x, x);
        // The measured states' variances shrink, the others cannot grow.
        assert!(ekf.p[(R, R)] < p0[(R, R)] && ekf.p[(THETA, THETA)] < p0[(THETA, THETA)]);
        for i in 0..5 {
            assert!(ekf.p[(i, i)] <= p0[(i, i)] * (1.0 + 1e-12));
        }
    }

    #[test]
    fn bad_inputs_are_named_errors() {
        let x = circular_state(MU_EARTH, 2e7, 4.0);
        let e =
            Ekf::new(x, [0.0, 1e-3, 1.0, 1.0, 0.01], MU_EARTH, 1.2e4, NavigationNoise::default())
                .unwrap_err();
        assert!(e.to_string().contains("sigma r (m) = 0"), "{e}");
        let noise = NavigationNoise { horizon_sigma_rad: -1.0, ..NavigationNoise::default() };
        let e = Ekf::new(x, [1.0; 5], MU_EARTH, 1.2e4, noise).unwrap_err();
        assert!(e.to_string().contains("horizon_sigma_rad"), "{e}");
    }
}
