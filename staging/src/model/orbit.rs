//! The optional embedded planar orbit: the trajectory module's DOP853 integrator on the planar
//! two-body dynamics with thrust and mass flow (thesis eqs 3.3-3.7), stepped with its own natural
//! step sequence so that the communication step never changes the solution. Communication points
//! inside a step are read from the 7th-order dense output; the integrator lands exactly on every
//! discontinuity (an input change or a staging event), where the state is restarted. Escape
//! (specific energy reaching zero, thesis eq 3.70) is located on the dense output.

use crate::trajectory::dynamics::{
    MassFlow, PlanarDynamics, PolarState, circular_state, specific_energy,
};
use crate::trajectory::{Dop853, PointedThrust, PointingLaw, Tolerances, TrajectoryError};

/// Relative tolerance of the embedded orbit.
pub const ORBIT_RTOL: f64 = 1e-11;
/// Absolute tolerance of the embedded orbit (m, rad, m/s, kg alike).
pub const ORBIT_ATOL: f64 = 1e-8;
/// Escape times are located to this width, s.
pub const ESCAPE_TIME_TOL: f64 = 1e-6;
/// Most integrator steps one [`Orbit::cover`] may take (one communication step of the model):
/// past it the step is an error naming the limit ([`TrajectoryError::TooManySteps`]), never a
/// hang. A circular orbit of period P costs about 100 steps per revolution at these tolerances.
pub const MAX_COVER_STEPS: u64 = 10_000_000;

/// Embedded orbit state.
#[derive(Clone, Debug)]
pub struct Orbit {
    system: PlanarDynamics<PointedThrust>,
    integ: Dop853<5>,
    /// Located escape time, s.
    escape_time: Option<f64>,
}

impl Orbit {
    /// Circular orbit of radius `r0` (m) at t = 0 with mass `m0` (kg).
    pub fn new(
        mu: f64,
        r0: f64,
        m0: f64,
        exhaust_velocity: f64,
        pointing: PointingLaw,
        thrust: f64,
    ) -> Result<Orbit, TrajectoryError> {
        let system = PlanarDynamics {
            mu,
            exhaust_velocity,
            mass_flow: MassFlow::Magnitude,
            law: PointedThrust { thrust, throttle: 1.0, pointing },
        };
        let tol = Tolerances::new(ORBIT_RTOL, ORBIT_ATOL)?;
        let integ = Dop853::new(&system, 0.0, circular_state(mu, r0, m0), tol)?;
        Ok(Orbit { system, integ, escape_time: None })
    }

    /// State at time `t` (s), which must lie in the last step taken (or be its end).
    pub fn state_at(&mut self, t: f64) -> PolarState {
        if t == self.integ.t() {
            return *self.integ.y();
        }
        self.integ.dense(&self.system, t).unwrap_or(*self.integ.y())
    }

    /// Steps until the integrator has covered `t` (s), never passing `limit` (the next known
    /// discontinuity, s; may be infinite). Locates escape in every step.
    ///
    /// # Errors
    /// [`TrajectoryError::TooManySteps`] after [`MAX_COVER_STEPS`] steps; the integrator's own.
    pub fn cover(&mut self, t: f64, limit: f64) -> Result<(), TrajectoryError> {
        let mut steps = 0u64;
        while self.integ.t() < t {
            steps += 1;
            if steps > MAX_COVER_STEPS {
                return Err(TrajectoryError::TooManySteps {
                    t: self.integ.t(),
                    steps: MAX_COVER_STEPS,
                });
            }
            let g0 = specific_energy(self.system.mu, self.integ.y());
            let lim = if limit.is_finite() { limit } else { f64::MAX };
            self.integ.step(&self.system, lim)?;
            let g1 = specific_energy(self.system.mu, self.integ.y());
            if self.escape_time.is_none() && g0 < 0.0 && g1 >= 0.0 {
                self.escape_time = Some(self.locate_escape(g0, g1));
            }
        }
        Ok(())
    }

    /// Escape time inside the last step, s: where the specific energy reaches zero on the dense
    /// output (the integrator's regula falsi, to [`ESCAPE_TIME_TOL`]).
    fn locate_escape(&mut self, g_start: f64, g_end: f64) -> f64 {
        let mu = self.system.mu;
        let energy = move |_: f64, y: &PolarState| specific_energy(mu, y);
        self.integ.locate_zero(&self.system, &energy, g_start, g_end, ESCAPE_TIME_TOL)
    }

    /// Restarts at time `t` (s, inside the last step) with mass `mass` (kg) and thrust `thrust`
    /// (N): a discontinuity (input change, thrust off, stage dropped).
    pub fn restart(&mut self, t: f64, mass: f64, thrust: f64) -> Result<(), TrajectoryError> {
        let mut y = self.state_at(t);
        y[4] = mass;
        self.system.law.thrust = thrust;
        self.integ.reset(&self.system, t, y)?;
        Ok(())
    }

    /// Current thrust magnitude of the orbit's thrust law, N.
    pub fn thrust(&self) -> f64 {
        self.system.law.thrust
    }

    /// Located escape time, s.
    pub fn escape_time(&self) -> Option<f64> {
        self.escape_time
    }

    /// Gravitational parameter, m^3/s^2.
    pub fn mu(&self) -> f64 {
        self.system.mu
    }

    /// What changes as the orbit runs (thrust, escape time, the integrator) as words; the rest
    /// comes from the parameters it was built with.
    pub fn save_words(&self, out: &mut Vec<u64>) {
        out.push(self.system.law.thrust.to_bits());
        out.push(u64::from(self.escape_time.is_some()));
        out.push(self.escape_time.unwrap_or(0.0).to_bits());
        self.integ.save_words(out);
    }

    /// Restores what [`Orbit::save_words`] wrote into an orbit built from the same parameters;
    /// `None` if the words are not such a state.
    pub fn restore_words(&mut self, words: &mut std::slice::Iter<'_, u64>) -> Option<()> {
        self.system.law.thrust = f64::from_bits(*words.next()?);
        let escaped = *words.next()?;
        let t = f64::from_bits(*words.next()?);
        self.escape_time = match escaped {
            0 => None,
            1 => Some(t),
            _ => return None,
        };
        self.integ.restore_words(words)
    }
}
