//! Adaptive Dormand-Prince 8(5,3) integrator (Hairer, Nørsett & Wanner, *Solving ODEs I*, II.10)
//! with 7th-order dense output, exact stop times and event location.
//!
//! Why written here rather than taken from a crate: the orbit integrator is reused inside the FMU's
//! time-domain model, which needs a state that is `Clone` (FMI state save/restore), that can be
//! stepped to an exact communication time, stopped at a located event (specific energy crossing
//! zero) and restarted after a discontinuity (a stage dropped) — all without allocating per step.
//! The Rust ODE crates we considered (`ode_solvers`: owns the system, stores a trajectory, no event
//! location; larger solver suites: heap-allocated state and far more than we need) do not fit that
//! shape, so the integrator is a small fixed-size (`[f64; N]`) implementation.

// Component loops index several stage arrays at once; iterator chains would obscure the tableau.
#![allow(clippy::needless_range_loop)]

use super::error::TrajectoryError;
use super::tableau::{A, A_DENSE, B, BHH, C, C_DENSE, D, E5};

/// A first-order system `dy/dt = f(t, y)` of fixed dimension `N`.
pub trait OdeSystem<const N: usize> {
    /// Writes `dy/dt` at time `t` (s) and state `y` into `dydt`.
    fn rhs(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]);
}

/// Step-size control settings.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Tolerances {
    /// Relative tolerance on every component.
    pub rtol: f64,
    /// Absolute tolerance on every component (in the state's own units).
    pub atol: f64,
    /// Largest step allowed (s); `f64::INFINITY` for none.
    pub max_step: f64,
    /// Width (s) to which event times are located.
    pub event_time_tol: f64,
    /// Most accepted plus rejected steps one `advance` call may take before giving up.
    pub max_steps: u64,
}

impl Tolerances {
    /// Tolerances `rtol`, `atol` with no step limit, events located to 1e-6 s, at most 10^7 steps.
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] unless `1e-15 <= rtol < 1` and `atol > 0` (finite).
    pub fn new(rtol: f64, atol: f64) -> Result<Self, TrajectoryError> {
        if !(rtol.is_finite() && (1e-15..1.0).contains(&rtol)) {
            return Err(TrajectoryError::invalid("rtol", rtol, "[1e-15, 1)"));
        }
        if !(atol.is_finite() && atol > 0.0) {
            return Err(TrajectoryError::invalid("atol", atol, "(0, inf)"));
        }
        Ok(Self {
            rtol,
            atol,
            max_step: f64::INFINITY,
            event_time_tol: 1e-6,
            max_steps: 10_000_000,
        })
    }

    /// The same tolerances with a largest step `max_step` (s).
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] unless `max_step > 0`.
    pub fn with_max_step(mut self, max_step: f64) -> Result<Self, TrajectoryError> {
        if max_step.is_nan() || max_step <= 0.0 {
            return Err(TrajectoryError::invalid("max_step", max_step, "(0, inf]"));
        }
        self.max_step = max_step;
        Ok(self)
    }

    /// The same tolerances with event times located to `tol` seconds.
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] unless `tol > 0` and finite.
    pub fn with_event_time_tol(mut self, tol: f64) -> Result<Self, TrajectoryError> {
        if !(tol.is_finite() && tol > 0.0) {
            return Err(TrajectoryError::invalid("event_time_tol", tol, "(0, inf)"));
        }
        self.event_time_tol = tol;
        Ok(self)
    }
}

/// Work counters of an integrator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Stats {
    /// Right-hand-side evaluations, including dense output, event restarts and the initial step
    /// estimate.
    pub rhs_evaluations: u64,
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
}

/// Which sign change of an event function counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Crossing {
    /// From negative to non-negative.
    Rising,
    /// From positive to non-positive.
    Falling,
    /// Either.
    Any,
}

/// An event `g(t, y) = 0` to stop at.
pub struct Event<'a, const N: usize> {
    /// The event function; its zero is the event.
    pub g: &'a dyn Fn(f64, &[f64; N]) -> f64,
    /// Which sign change counts.
    pub crossing: Crossing,
}

/// Why [`Dop853::advance`] returned.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Stop {
    /// The requested end time was reached exactly.
    EndTime,
    /// Event `index` (position in the slice passed) occurred at time `t` (s); the integrator's state
    /// is the state at that time.
    Event {
        /// Index of the event in the slice passed to `advance`.
        index: usize,
        /// Located event time (s).
        t: f64,
    },
}

/// Everything the last accepted step needs for dense output.
#[derive(Clone, Debug)]
struct LastStep<const N: usize> {
    t0: f64,
    h: f64,
    y0: [f64; N],
    /// Stages 1..=16 (13 = derivative at the new point; 14-16 filled when dense output is built).
    k: [[f64; N]; 16],
    /// Interpolation coefficients, valid when `dense_ready`.
    cont: [[f64; N]; 8],
    dense_ready: bool,
}

/// Dormand-Prince 8(5,3) integrator state: current time, state and derivative, next step size,
/// and the last step kept for dense output. `Clone` copies everything (no heap data).
#[derive(Clone, Debug)]
pub struct Dop853<const N: usize> {
    t: f64,
    y: [f64; N],
    f: [f64; N],
    h: f64,
    tol: Tolerances,
    stats: Stats,
    last_rejected: bool,
    last: Option<LastStep<N>>,
}

const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.333;
const FAC_MAX: f64 = 6.0;

impl<const N: usize> Dop853<N> {
    /// Starts at time `t0` (s) and state `y0`, estimating the first step size.
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] if `t0` or any component of `y0` is not finite, or
    /// [`TrajectoryError::NonFinite`] if the right-hand side is not finite at the start.
    pub fn new<S: OdeSystem<N>>(
        system: &S,
        t0: f64,
        y0: [f64; N],
        tol: Tolerances,
    ) -> Result<Self, TrajectoryError> {
        let mut me = Self {
            t: t0,
            y: y0,
            f: [0.0; N],
            h: 0.0,
            tol,
            stats: Stats::default(),
            last_rejected: false,
            last: None,
        };
        me.reset(system, t0, y0)?;
        me.h = me.initial_step(system);
        Ok(me)
    }

    /// The integrator's whole state except the tolerances (fixed by its owner at construction) as
    /// 64-bit words: f64 bits, counts, 0/1 flags. [`Dop853::restore_words`] makes it an exact
    /// copy again, so a simulation's state can be saved without replaying its steps.
    pub fn save_words(&self, out: &mut Vec<u64>) {
        let reals = |out: &mut Vec<u64>, xs: &[f64]| out.extend(xs.iter().map(|x| x.to_bits()));
        out.push(self.t.to_bits());
        reals(out, &self.y);
        reals(out, &self.f);
        out.push(self.h.to_bits());
        out.extend([
            self.stats.rhs_evaluations,
            self.stats.accepted_steps,
            self.stats.rejected_steps,
        ]);
        out.push(u64::from(self.last_rejected));
        match &self.last {
            None => out.push(0),
            Some(l) => {
                out.push(1);
                out.extend([l.t0.to_bits(), l.h.to_bits()]);
                reals(out, &l.y0);
                for row in l.k.iter().chain(l.cont.iter()) {
                    reals(out, row);
                }
                out.push(u64::from(l.dense_ready));
            }
        }
    }

    /// Overwrites the state with what [`Dop853::save_words`] wrote, reading from `words`;
    /// `None` (state unchanged or partly overwritten: discard it) if the words run out or a flag
    /// is not 0/1.
    pub fn restore_words(&mut self, words: &mut std::slice::Iter<'_, u64>) -> Option<()> {
        fn real(w: &mut std::slice::Iter<'_, u64>) -> Option<f64> {
            w.next().map(|b| f64::from_bits(*b))
        }
        fn reals<const M: usize>(w: &mut std::slice::Iter<'_, u64>) -> Option<[f64; M]> {
            let mut a = [0.0; M];
            for x in &mut a {
                *x = real(w)?;
            }
            Some(a)
        }
        fn flag(w: &mut std::slice::Iter<'_, u64>) -> Option<bool> {
            match w.next()? {
                0 => Some(false),
                1 => Some(true),
                _ => None,
            }
        }
        self.t = real(words)?;
        self.y = reals(words)?;
        self.f = reals(words)?;
        self.h = real(words)?;
        self.stats.rhs_evaluations = *words.next()?;
        self.stats.accepted_steps = *words.next()?;
        self.stats.rejected_steps = *words.next()?;
        self.last_rejected = flag(words)?;
        self.last = if flag(words)? {
            let t0 = real(words)?;
            let h = real(words)?;
            let y0 = reals(words)?;
            let mut k = [[0.0; N]; 16];
            for row in &mut k {
                *row = reals(words)?;
            }
            let mut cont = [[0.0; N]; 8];
            for row in &mut cont {
                *row = reals(words)?;
            }
            Some(LastStep { t0, h, y0, k, cont, dense_ready: flag(words)? })
        } else {
            None
        };
        Some(())
    }

    /// Current time (s).
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Current state.
    pub fn y(&self) -> &[f64; N] {
        &self.y
    }

    /// Derivative at the current state.
    pub fn dydt(&self) -> &[f64; N] {
        &self.f
    }

    /// Step size (s) the next step will try.
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// Work counters so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Tolerances in use.
    pub fn tolerances(&self) -> Tolerances {
        self.tol
    }

    /// Replaces time and state (e.g. after a stage drop changes the mass), re-evaluating the
    /// derivative. The step-size estimate is kept; dense output of the previous step is dropped.
    ///
    /// # Errors
    /// [`TrajectoryError::OutOfRange`] for a non-finite `t` or `y`,
    /// [`TrajectoryError::NonFinite`] when the derivative is not finite.
    pub fn reset<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t: f64,
        y: [f64; N],
    ) -> Result<(), TrajectoryError> {
        if !t.is_finite() {
            return Err(TrajectoryError::invalid("t", t, "finite"));
        }
        if let Some(v) = y.iter().find(|v| !v.is_finite()) {
            return Err(TrajectoryError::invalid("y", *v, "finite"));
        }
        self.t = t;
        self.y = y;
        system.rhs(t, &y, &mut self.f);
        self.stats.rhs_evaluations += 1;
        if self.f.iter().any(|v| !v.is_finite()) {
            return Err(TrajectoryError::NonFinite { t });
        }
        self.last = None;
        self.last_rejected = false;
        Ok(())
    }

    fn scale(&self, a: f64, b: f64) -> f64 {
        self.tol.atol + self.tol.rtol * a.abs().max(b.abs())
    }

    /// Hairer's starting-step heuristic (one extra right-hand-side evaluation).
    fn initial_step<S: OdeSystem<N>>(&mut self, system: &S) -> f64 {
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..N {
            let sk = self.scale(self.y[i], self.y[i]);
            dnf += (self.f[i] / sk).powi(2);
            dny += (self.y[i] / sk).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 { 1e-6 } else { 0.01 * (dny / dnf).sqrt() };
        h = h.min(self.tol.max_step);
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = self.y[i] + h * self.f[i];
        }
        let mut f1 = [0.0; N];
        system.rhs(self.t + h, &y1, &mut f1);
        self.stats.rhs_evaluations += 1;
        let mut der2 = 0.0;
        for i in 0..N {
            let sk = self.scale(self.y[i], self.y[i]);
            der2 += ((f1[i] - self.f[i]) / sk).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 { (h * 1e-3).max(1e-6) } else { (0.01 / der12).powf(1.0 / 8.0) };
        let h = (100.0 * h).min(h1).min(self.tol.max_step);
        if h.is_finite() && h > 0.0 { h } else { 1e-6 }
    }

    /// Takes one accepted step that does not pass `t_limit` (s, > current time); a step that
    /// would pass it lands on it exactly.
    ///
    /// # Errors
    /// [`TrajectoryError::StepSizeTooSmall`] when the step underflows, or
    /// [`TrajectoryError::OutOfRange`] if `t_limit` is not after the current time.
    pub fn step<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t_limit: f64,
    ) -> Result<(), TrajectoryError> {
        if t_limit.is_nan() || t_limit <= self.t {
            return Err(TrajectoryError::invalid("t_limit", t_limit, "after the current time"));
        }
        let mut k = [[0.0; N]; 16];
        k[0] = self.f;
        let mut ytmp = [0.0; N];
        loop {
            let remaining = t_limit - self.t;
            let mut h = self.h.min(self.tol.max_step);
            let lands = h >= remaining * (1.0 - 1e-12);
            if lands {
                h = remaining;
            }
            let h_floor = 4.0 * f64::EPSILON * self.t.abs().max(1e-300);
            if lands && h <= h_floor {
                // The end is within rounding of the current time: arrive without a step.
                self.t = t_limit;
                self.last = None;
                return Ok(());
            }
            if h <= h_floor || !h.is_finite() {
                return Err(TrajectoryError::StepSizeTooSmall { t: self.t, h });
            }
            for s in 0..11 {
                for i in 0..N {
                    let mut acc = 0.0;
                    for &(j, a) in A[s] {
                        acc += a * k[j][i];
                    }
                    ytmp[i] = self.y[i] + h * acc;
                }
                let ts = if s == 10 { self.t + h } else { self.t + C[s] * h };
                system.rhs(ts, &ytmp, &mut k[s + 1]);
            }
            self.stats.rhs_evaluations += 11;
            let mut y_new = [0.0; N];
            let mut err5 = 0.0;
            let mut err3 = 0.0;
            for i in 0..N {
                let mut bsum = 0.0;
                let mut esum = 0.0;
                for s in 0..12 {
                    bsum += B[s] * k[s][i];
                    esum += E5[s] * k[s][i];
                }
                y_new[i] = self.y[i] + h * bsum;
                let sk = self.scale(self.y[i], y_new[i]);
                let e3 = bsum - BHH[0] * k[0][i] - BHH[1] * k[8][i] - BHH[2] * k[11][i];
                err3 += (e3 / sk).powi(2);
                err5 += (esum / sk).powi(2);
            }
            let mut deno = err5 + 0.01 * err3;
            if deno <= 0.0 {
                deno = 1.0;
            }
            let err = h.abs() * err5 * (1.0 / (N as f64 * deno)).sqrt();
            if !err.is_finite() {
                // A stage left the domain (e.g. r <= 0): shrink hard and retry.
                self.stats.rejected_steps += 1;
                self.h = h * 0.1;
                self.last_rejected = true;
                continue;
            }
            let fac11 = err.powf(1.0 / 8.0);
            if err <= 1.0 {
                let mut f_new = [0.0; N];
                system.rhs(self.t + h, &y_new, &mut f_new);
                self.stats.rhs_evaluations += 1;
                if f_new.iter().any(|v| !v.is_finite()) {
                    self.stats.rejected_steps += 1;
                    self.h = h * 0.1;
                    self.last_rejected = true;
                    continue;
                }
                k[12] = f_new;
                self.stats.accepted_steps += 1;
                let fac = (fac11 / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h / fac;
                if self.last_rejected {
                    h_new = h_new.min(h);
                }
                self.last_rejected = false;
                self.last = Some(LastStep {
                    t0: self.t,
                    h,
                    y0: self.y,
                    k,
                    cont: [[0.0; N]; 8],
                    dense_ready: false,
                });
                self.t = if lands { t_limit } else { self.t + h };
                self.y = y_new;
                self.f = f_new;
                // After a step shortened to land on `t_limit`, keep the longer estimate.
                self.h = if lands { h_new.max(self.h) } else { h_new };
                return Ok(());
            }
            self.stats.rejected_steps += 1;
            self.h = h / (fac11 / SAFETY).min(1.0 / FAC_MIN);
            self.last_rejected = true;
        }
    }

    /// Builds the 7th-order interpolant of the last step (three extra right-hand-side evaluations,
    /// once per step).
    fn build_dense<S: OdeSystem<N>>(&mut self, system: &S) {
        let y1 = self.y;
        let Some(last) = self.last.as_mut() else { return };
        if last.dense_ready {
            return;
        }
        let h = last.h;
        let mut ytmp = [0.0; N];
        for (s, row) in A_DENSE.iter().enumerate() {
            for i in 0..N {
                let mut acc = 0.0;
                for &(j, a) in *row {
                    acc += a * last.k[j][i];
                }
                ytmp[i] = last.y0[i] + h * acc;
            }
            let mut out = [0.0; N];
            system.rhs(last.t0 + C_DENSE[s] * h, &ytmp, &mut out);
            last.k[13 + s] = out;
        }
        self.stats.rhs_evaluations += 3;
        for i in 0..N {
            let ydiff = y1[i] - last.y0[i];
            let bspl = h * last.k[0][i] - ydiff;
            last.cont[0][i] = last.y0[i];
            last.cont[1][i] = ydiff;
            last.cont[2][i] = bspl;
            last.cont[3][i] = ydiff - h * last.k[12][i] - bspl;
            for (row, d) in D.iter().enumerate() {
                let mut acc = 0.0;
                for (s, ds) in d.iter().enumerate() {
                    acc += ds * last.k[s][i];
                }
                last.cont[4 + row][i] = h * acc;
            }
        }
        last.dense_ready = true;
    }

    /// State at time `t` inside the last accepted step, from the 7th-order dense output.
    /// Returns `None` when there is no last step or `t` lies outside it.
    pub fn dense<S: OdeSystem<N>>(&mut self, system: &S, t: f64) -> Option<[f64; N]> {
        let (t0, h) = self.last.as_ref().map(|l| (l.t0, l.h))?;
        let span = h * 1e-12;
        if t < t0 - span || t > self.t + span {
            return None;
        }
        self.build_dense(system);
        let last = self.last.as_ref()?;
        let s = ((t - t0) / h).clamp(0.0, 1.0);
        let s1 = 1.0 - s;
        let c = &last.cont;
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = c[0][i]
                + s * (c[1][i]
                    + s1 * (c[2][i]
                        + s * (c[3][i]
                            + s1 * (c[4][i] + s * (c[5][i] + s1 * (c[6][i] + s * c[7][i]))))));
        }
        Some(out)
    }

    /// Integrates to `t_end` (s) exactly, or to the first event of `events` located to
    /// `tolerances().event_time_tol`, whichever comes first. An event whose function is exactly
    /// zero at the start is not reported (it is the event just stopped at).
    ///
    /// # Errors
    /// As [`Dop853::step`]; [`TrajectoryError::TooManySteps`] past `max_steps`.
    pub fn advance<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t_end: f64,
        events: &[Event<'_, N>],
    ) -> Result<Stop, TrajectoryError> {
        self.advance_observed(system, t_end, events, &mut |_, _| {})
    }

    /// As [`Dop853::advance`], calling `observer(t, y)` after every accepted step (and at the stop).
    ///
    /// # Errors
    /// As [`Dop853::advance`].
    pub fn advance_observed<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t_end: f64,
        events: &[Event<'_, N>],
        observer: &mut dyn FnMut(f64, &[f64; N]),
    ) -> Result<Stop, TrajectoryError> {
        if t_end.is_nan() || t_end < self.t {
            return Err(TrajectoryError::invalid("t_end", t_end, "not before the current time"));
        }
        let mut g_prev: [f64; 8] = [0.0; 8];
        if events.len() > g_prev.len() {
            return Err(TrajectoryError::invalid("events.len()", events.len() as f64, "0..=8"));
        }
        for (e, g) in events.iter().zip(g_prev.iter_mut()) {
            *g = (e.g)(self.t, &self.y);
        }
        let start_steps = self.stats.accepted_steps + self.stats.rejected_steps;
        while self.t < t_end {
            if self.stats.accepted_steps + self.stats.rejected_steps - start_steps
                > self.tol.max_steps
            {
                return Err(TrajectoryError::TooManySteps { t: self.t, steps: self.tol.max_steps });
            }
            self.step(system, t_end)?;
            // Earliest event that changed sign in this step.
            let mut first: Option<(usize, f64)> = None;
            for (idx, e) in events.iter().enumerate() {
                let g_new = (e.g)(self.t, &self.y);
                if crossed(e.crossing, g_prev[idx], g_new) {
                    let t_ev = self.locate(system, e, g_prev[idx], g_new);
                    if first.is_none_or(|(_, t)| t_ev < t) {
                        first = Some((idx, t_ev));
                    }
                }
                g_prev[idx] = g_new;
            }
            if let Some((index, t_ev)) = first {
                let y_ev = self.dense(system, t_ev).unwrap_or(self.y);
                let h = self.h;
                self.reset(system, t_ev, y_ev)?;
                self.h = h;
                observer(self.t, &self.y);
                return Ok(Stop::Event { index, t: t_ev });
            }
            observer(self.t, &self.y);
        }
        Ok(Stop::EndTime)
    }

    /// Locates the zero of `event` inside the last step by the Illinois variant of regula falsi on
    /// the dense output.
    fn locate<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        event: &Event<'_, N>,
        ga: f64,
        gb: f64,
    ) -> f64 {
        let tol = self.tol.event_time_tol;
        self.locate_zero(system, event.g, ga, gb, tol)
    }

    /// Time (s) of the zero of `g(t, y)` inside the last accepted step, where `g` is `ga` at its
    /// start and `gb` (of the other sign, or zero) at its end: the Illinois variant of regula
    /// falsi on the 7th-order dense output, to a bracket of `tol` seconds. Returns the upper end of
    /// the final bracket, where the sign change has happened.
    pub fn locate_zero<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        g: &dyn Fn(f64, &[f64; N]) -> f64,
        ga: f64,
        gb: f64,
        tol: f64,
    ) -> f64 {
        let Some((t0, _)) = self.last.as_ref().map(|l| (l.t0, l.h)) else { return self.t };
        let (mut a, mut b) = (t0, self.t);
        let (mut fa, mut fb) = (ga, gb);
        if fb == 0.0 {
            // The bracket end is the zero.
            return b;
        }
        let mut side = 0i8;
        for _ in 0..200 {
            if (b - a).abs() <= tol {
                break;
            }
            let mut t = (a * fb - b * fa) / (fb - fa);
            if !t.is_finite() || t <= a || t >= b {
                t = 0.5 * (a + b);
            }
            let y = self.dense(system, t).unwrap_or(self.y);
            let ft = g(t, &y);
            if ft == 0.0 {
                return t;
            }
            if (ft > 0.0) == (fb > 0.0) {
                b = t;
                fb = ft;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            } else {
                a = t;
                fa = ft;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            }
        }
        b
    }
}

fn crossed(kind: Crossing, g0: f64, g1: f64) -> bool {
    match kind {
        Crossing::Rising => g0 < 0.0 && g1 >= 0.0,
        Crossing::Falling => g0 > 0.0 && g1 <= 0.0,
        Crossing::Any => (g0 < 0.0 && g1 >= 0.0) || (g0 > 0.0 && g1 <= 0.0),
    }
}
