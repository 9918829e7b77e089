//! Optimal stage firing times (thesis section 3.3.1, eqs 3.77-3.89).
//!
//! Fuel mass flow is neglected, as in the thesis: stage `i` fires at the constant mass
//! `m_0 - (i-1) m_S`, so the Delta-V of a schedule `t_1..t_N` is linear in the firing times
//! (thesis eq. 3.78) and minimising the total firing time (eq. 3.77) under the lifetime bounds
//! (eq. 3.79) is a linear program. Its optimum (eqs 3.80-3.86) fires every stage but the first to
//! its lifetime and shortens the first stage; the sensitivity of the total time to the last
//! stage's firing time is `lambda_N` (eqs 3.87-3.89).
//!
//! This module holds the closed form, a general backloaded optimum (valid also when the stack has
//! more stages than the mission needs), an exhaustive enumeration of the LP's corner points that
//! the closed form is checked against, the conventional "fire each stage to end of life" schedule,
//! and the savings the optimum gives (thesis Figs 3-22 and 3-23).

use crate::check::{non_negative, positive};
use thiserror::Error;

/// Largest stack the exhaustive corner enumeration accepts (it visits `N 2^(N-1)` corners).
pub const MAX_ENUMERATED_STAGES: usize = 20;

/// Errors of the stage-timing problem.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TimingError {
    /// A parameter or a count outside its accepted range (or not finite).
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
    /// The stack cannot give the requested Delta-V even with every stage fired to its lifetime.
    #[error(
        "delta_v = {delta_v_m_s} m/s is above the {capability_m_s} m/s the {stages}-stage stack gives with every stage fired to its lifetime"
    )]
    Infeasible {
        /// Requested Delta-V, m/s.
        delta_v_m_s: f64,
        /// Capability of the stack (thesis eq. 3.78 with every `t_i = L`), m/s.
        capability_m_s: f64,
        /// Number of stages.
        stages: usize,
    },
    /// The thesis closed form (first stage shortened, the others at their lifetime) does not apply:
    /// stages 2..N alone already give more than the requested Delta-V, so `t_1` would be negative.
    #[error(
        "closed form needs t_1 >= 0 but gives t_1 = {first_stage_time_s} s: stages 2..N alone exceed the requested Delta-V (the stack has more stages than the mission needs)"
    )]
    ClosedFormInapplicable {
        /// The (negative) first-stage firing time the closed form gives, s.
        first_stage_time_s: f64,
    },
    /// The corner enumeration would be too large.
    #[error("stages = {stages} is out of range: expected 1..={max} for corner enumeration")]
    TooManyStages {
        /// Requested number of stages.
        stages: usize,
        /// Largest accepted.
        max: usize,
    },
}

/// The stage-timing linear program (thesis eqs 3.77-3.79), SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TimingProblem {
    /// Initial spacecraft wet mass `m_0`, kg.
    pub initial_mass_kg: f64,
    /// Dry mass of one stage `m_S`, dropped at each ejection, kg.
    pub stage_dry_mass_kg: f64,
    /// Thrust of a stage `F`, N (identical stages).
    pub thrust_n: f64,
    /// Lifetime of a stage `L` (upper bound on its firing time), s.
    pub lifetime_s: f64,
    /// Number of stages `N` in the stack.
    pub stages: usize,
    /// Mission Delta-V, m/s.
    pub delta_v_m_s: f64,
}

/// A firing-time schedule with its totals.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Schedule {
    /// Firing time of each stage, s (index 0 = stage 1).
    pub firing_times_s: Vec<f64>,
    /// Sum of the firing times (thesis eq. 3.77 objective), s.
    pub total_s: f64,
    /// Delta-V the schedule gives (thesis eq. 3.78), m/s.
    pub delta_v_m_s: f64,
}

impl Schedule {
    fn from_times(problem: &TimingProblem, firing_times_s: Vec<f64>) -> Self {
        let total_s = firing_times_s.iter().sum();
        let delta_v_m_s = problem.delta_v_of(&firing_times_s);
        Self { firing_times_s, total_s, delta_v_m_s }
    }
}

impl TimingProblem {
    /// Checks every parameter; the mass of the last stage's spacecraft must stay positive.
    pub fn validate(&self) -> Result<(), TimingError> {
        positive("initial_mass_kg", self.initial_mass_kg)?;
        non_negative("stage_dry_mass_kg", self.stage_dry_mass_kg)?;
        positive("thrust_n", self.thrust_n)?;
        positive("lifetime_s", self.lifetime_s)?;
        if self.stages == 0 {
            return Err(TimingError::OutOfRange(units::OutOfRange::new("stages", 0.0, ">= 1")));
        }
        non_negative("delta_v_m_s", self.delta_v_m_s)?;
        let last = self.stage_mass_kg(self.stages);
        if last <= 0.0 {
            return Err(TimingError::OutOfRange(units::OutOfRange::new(
                "stage_dry_mass_kg",
                self.stage_dry_mass_kg,
                "< initial_mass_kg / (stages - 1) (spacecraft mass must stay positive)",
            )));
        }
        Ok(())
    }

    /// Spacecraft mass while stage `i` (1-based) fires, `m_0 - (i-1) m_S`, kg.
    pub fn stage_mass_kg(&self, i: usize) -> f64 {
        self.initial_mass_kg - (i as f64 - 1.0) * self.stage_dry_mass_kg
    }

    /// Delta-V per second of firing of stage `i` (1-based), `F / (m_0 - (i-1) m_S)`, m/s^2
    /// (the coefficients of thesis eq. 3.78).
    pub fn acceleration_m_s2(&self, i: usize) -> f64 {
        self.thrust_n / self.stage_mass_kg(i)
    }

    /// Delta-V of a schedule (thesis eq. 3.78), m/s.
    pub fn delta_v_of(&self, firing_times_s: &[f64]) -> f64 {
        firing_times_s.iter().enumerate().map(|(k, t)| t * self.acceleration_m_s2(k + 1)).sum()
    }

    /// Delta-V with every stage fired to its lifetime (thesis eq. 3.78 with `t_i = L`;
    /// paper eq. 1), m/s.
    pub fn capability_m_s(&self) -> f64 {
        (1..=self.stages).map(|i| self.lifetime_s * self.acceleration_m_s2(i)).sum()
    }

    fn check_feasible(&self) -> Result<(), TimingError> {
        self.validate()?;
        let capability = self.capability_m_s();
        // Relative slack for rounding in the sums.
        if self.delta_v_m_s > capability * (1.0 + 1e-12) {
            return Err(TimingError::Infeasible {
                delta_v_m_s: self.delta_v_m_s,
                capability_m_s: capability,
                stages: self.stages,
            });
        }
        Ok(())
    }
}

/// Fills the Delta-V in the given stage order, each stage to its lifetime, the last one used
/// partially; stages after it are not fired.
fn greedy_fill(problem: &TimingProblem, order: impl Iterator<Item = usize>) -> Vec<f64> {
    let mut times = vec![0.0; problem.stages];
    let mut remaining = problem.delta_v_m_s;
    for i in order {
        if remaining <= 0.0 {
            break;
        }
        let a = problem.acceleration_m_s2(i);
        let t = (remaining / a).min(problem.lifetime_s);
        times[i - 1] = t;
        remaining -= t * a;
    }
    times
}

/// The conventional schedule (thesis section 3.3.1, "standard implementation"): each stage fires
/// to its lifetime before it is ejected; the last stage needed fires only as long as the
/// remaining Delta-V requires.
pub fn standard_schedule(problem: &TimingProblem) -> Result<Schedule, TimingError> {
    problem.check_feasible()?;
    let times = greedy_fill(problem, 1..=problem.stages);
    Ok(Schedule::from_times(problem, times))
}

/// The thesis closed form (eqs 3.82-3.86, n = 1): stages 2..N fire to their lifetime and stage 1
/// fires `t_1 = (m_0 / F) (Delta-V - F L sum_{i=2}^{N} 1/(m_0 - (i-1) m_S))`.
///
/// Valid when the stack has no stage to spare (`t_1 >= 0`); otherwise
/// [`TimingError::ClosedFormInapplicable`] (use [`optimal_schedule`]).
pub fn closed_form_schedule(problem: &TimingProblem) -> Result<Schedule, TimingError> {
    problem.check_feasible()?;
    let others: f64 =
        (2..=problem.stages).map(|i| problem.lifetime_s * problem.acceleration_m_s2(i)).sum();
    let t1 = (problem.delta_v_m_s - others) / problem.acceleration_m_s2(1);
    if t1 < -1e-9 * problem.lifetime_s {
        return Err(TimingError::ClosedFormInapplicable { first_stage_time_s: t1 });
    }
    let mut times = vec![problem.lifetime_s; problem.stages];
    times[0] = t1.max(0.0);
    Ok(Schedule::from_times(problem, times))
}

/// The LP optimum for any feasible stack (thesis eq. 3.86 generalised): Delta-V is bought where
/// it is cheapest in firing time, i.e. from the last (lightest) stage backwards; every stage fires
/// to its lifetime except one partially used stage, and the earliest stages may be ejected unused.
/// Equals [`closed_form_schedule`] whenever that applies.
pub fn optimal_schedule(problem: &TimingProblem) -> Result<Schedule, TimingError> {
    problem.check_feasible()?;
    let times = greedy_fill(problem, (1..=problem.stages).rev());
    Ok(Schedule::from_times(problem, times))
}

/// Exhaustive corner enumeration of the LP (thesis eqs 3.77-3.79 with `t_i >= 0`): every vertex
/// of `{0 <= t_i <= L, sum a_i t_i = Delta-V}` has at most one stage strictly between its bounds,
/// so all `N 2^(N-1)` choices of the free stage and of the others at 0 or `L` are tried and the
/// feasible one with the least total firing time is returned. The independent check of the
/// closed form.
pub fn corner_enumeration_schedule(problem: &TimingProblem) -> Result<Schedule, TimingError> {
    if problem.stages == 0 || problem.stages > MAX_ENUMERATED_STAGES {
        return Err(TimingError::TooManyStages {
            stages: problem.stages,
            max: MAX_ENUMERATED_STAGES,
        });
    }
    problem.check_feasible()?;
    let n = problem.stages;
    let l = problem.lifetime_s;
    let accel: Vec<f64> = (1..=n).map(|i| problem.acceleration_m_s2(i)).collect();
    let tol = 1e-9 * l;
    let mut best: Option<(f64, usize, u32)> = None;
    for free in 0..n {
        for mask in 0u32..(1u32 << (n - 1)) {
            // Bit k of mask says whether the k-th non-free stage is at its lifetime.
            let mut dv = 0.0;
            let mut total = 0.0;
            let mut bit = 0;
            for (j, a) in accel.iter().enumerate() {
                if j == free {
                    continue;
                }
                if mask & (1 << bit) != 0 {
                    dv += a * l;
                    total += l;
                }
                bit += 1;
            }
            let t_free = (problem.delta_v_m_s - dv) / accel[free];
            if t_free < -tol || t_free > l + tol {
                continue;
            }
            let total = total + t_free.clamp(0.0, l);
            if best.is_none_or(|(b, _, _)| total < b) {
                best = Some((total, free, mask));
            }
        }
    }
    // Feasibility was checked, so a vertex exists.
    let (_, free, mask) = best.ok_or(TimingError::Infeasible {
        delta_v_m_s: problem.delta_v_m_s,
        capability_m_s: problem.capability_m_s(),
        stages: n,
    })?;
    let mut times = vec![0.0; n];
    let mut dv = 0.0;
    let mut bit = 0;
    for (j, t) in times.iter_mut().enumerate() {
        if j == free {
            continue;
        }
        if mask & (1 << bit) != 0 {
            *t = l;
            dv += accel[j] * l;
        }
        bit += 1;
    }
    times[free] = ((problem.delta_v_m_s - dv) / accel[free]).clamp(0.0, l);
    Ok(Schedule::from_times(problem, times))
}

/// KKT multipliers of the lifetime constraints when stage `free` (1-based) is the inactive one
/// (thesis eq. 3.85): `lambda_j = (m_0 - (n-1) m_S) / (m_0 - (j-1) m_S) - 1`, zero for `j = n`.
/// Dual feasibility (eq. 3.86, all `lambda_j >= 0`) holds only for `free = 1`.
pub fn kkt_multipliers(problem: &TimingProblem, free: usize) -> Result<Vec<f64>, TimingError> {
    problem.validate()?;
    if free == 0 || free > problem.stages {
        return Err(TimingError::OutOfRange(units::OutOfRange::new(
            "free",
            free as f64,
            "1..=stages",
        )));
    }
    let m_free = problem.stage_mass_kg(free);
    Ok((1..=problem.stages)
        .map(|j| if j == free { 0.0 } else { m_free / problem.stage_mass_kg(j) - 1.0 })
        .collect())
}

/// `lambda_N = m_0 / (m_0 - (N-1) m_S) - 1` (thesis eq. 3.87): hours of total firing time saved
/// per hour moved from the first to the last stage (eqs 3.88-3.89).
pub fn lambda_n(problem: &TimingProblem) -> Result<f64, TimingError> {
    problem.validate()?;
    Ok(problem.initial_mass_kg / problem.stage_mass_kg(problem.stages) - 1.0)
}

/// Savings of the optimal over the conventional schedule (thesis eq. 3.89, Fig. 3-23).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TimingSavings {
    /// Conventional schedule (each stage to end of life).
    pub standard: Schedule,
    /// LP optimum (backloaded).
    pub optimal: Schedule,
    /// `lambda_N` (thesis eq. 3.87).
    pub lambda_n: f64,
    /// Upper bound of the saving, `lambda_N L` (thesis eq. 3.89 with a whole lifetime moved from
    /// the first to the last stage), s.
    pub max_saving_s: f64,
    /// Saving actually available at this Delta-V, standard total minus optimal total, s.
    pub available_saving_s: f64,
}

/// Conventional and optimal schedules with `lambda_N` and the maximum and available savings.
pub fn savings(problem: &TimingProblem) -> Result<TimingSavings, TimingError> {
    let standard = standard_schedule(problem)?;
    let optimal = optimal_schedule(problem)?;
    let lambda_n = lambda_n(problem)?;
    Ok(TimingSavings {
        available_saving_s: standard.total_s - optimal.total_s,
        max_saving_s: lambda_n * problem.lifetime_s,
        lambda_n,
        standard,
        optimal,
    })
}

/// Smallest number of stages whose full-lifetime Delta-V (paper eq. 1, no fuel) reaches
/// `delta_v_m_s`: the exact no-fuel stage count, the minimum for which [`standard_schedule`] and
/// [`optimal_schedule`] are feasible. `None` if no number of stages up to `max_stages` (and
/// keeping the spacecraft mass positive) reaches it.
pub fn minimum_stages_no_fuel(
    initial_mass_kg: f64,
    stage_dry_mass_kg: f64,
    thrust_n: f64,
    lifetime_s: f64,
    delta_v_m_s: f64,
    max_stages: usize,
) -> Option<usize> {
    let mut dv = 0.0;
    for i in 1..=max_stages {
        let m = initial_mass_kg - (i as f64 - 1.0) * stage_dry_mass_kg;
        if m <= 0.0 {
            return None;
        }
        dv += thrust_n * lifetime_s / m;
        if dv >= delta_v_m_s {
            return Some(i);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn baseline(stages: usize, dv: f64) -> TimingProblem {
        TimingProblem {
            initial_mass_kg: 4.0,
            stage_dry_mass_kg: 0.1,
            thrust_n: 0.64e-3,
            lifetime_s: 500.0 * crate::constants::HOUR,
            stages,
            delta_v_m_s: dv,
        }
    }

    #[test]
    fn kkt_dual_feasible_only_for_first_stage_free() {
        let p = baseline(7, 2000.0);
        for free in 1..=7 {
            let l = kkt_multipliers(&p, free).unwrap();
            let feasible = l.iter().enumerate().all(|(j, v)| j + 1 == free || *v > 0.0);
            assert_eq!(feasible, free == 1, "free = {free}: {l:?}");
        }
        // lambda_N is the last multiplier with n = 1 (eq. 3.87 vs 3.85).
        let l = kkt_multipliers(&p, 1).unwrap();
        assert!((l[6] - lambda_n(&p).unwrap()).abs() < 1e-15);
    }

    #[test]
    fn closed_form_refuses_a_spare_stage() {
        // 8 stages for 2 km/s: stages 2..8 alone give more than 2 km/s.
        let p = baseline(8, 2000.0);
        assert!(matches!(
            closed_form_schedule(&p),
            Err(TimingError::ClosedFormInapplicable { .. })
        ));
        let opt = optimal_schedule(&p).unwrap();
        let corner = corner_enumeration_schedule(&p).unwrap();
        assert!((opt.total_s - corner.total_s).abs() < 1e-6);
        assert_eq!(opt.firing_times_s[0], 0.0);
    }

    #[test]
    fn infeasible_target_is_an_error() {
        let p = baseline(2, 2000.0);
        assert!(matches!(standard_schedule(&p), Err(TimingError::Infeasible { stages: 2, .. })));
        let mut zero = baseline(7, 2000.0);
        zero.thrust_n = 0.0;
        assert!(matches!(
            optimal_schedule(&zero),
            Err(TimingError::OutOfRange(r)) if r.name == "thrust_n"
        ));
    }
}
