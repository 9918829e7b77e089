//! The exact probability that a stack of loaded stages reaches a Delta-V: the reference the
//! paper's normal approximation (eqs 14-16) is judged against, and the number the review, the
//! mission analysis and the FMU's `successProbability` report.
//!
//! A stage loaded with its design fuel fires until its lifetime `T ~ N(L, sigma_L^2)` ends or its
//! tank runs dry, whichever is first, and is then ejected with what it did not burn: its Delta-V
//! is `c ln(m_i / (m_i - mdot min(T, t_cap)))` (paper eq 4 per stage) at an ignition mass `m_i`
//! that no earlier lifetime changes (each ejection drops dry mass plus the unburnt fuel, so the
//! spacecraft always loses one loaded stage). The stages' Delta-Vs are therefore independent,
//! each a monotone function of a censored normal lifetime, and the stack's Delta-V is their sum.
//!
//! Method: each stage's law is put on a lattice of step `h` anchored at its largest Delta-V (the
//! censoring atom, where a loaded tank puts half the probability, sits exactly on a point), every
//! point taking the probability of the half-cell either side of it, from the exact normal CDF
//! (rounding to the nearest point); the lattices are convolved exactly; `P(Delta-V >= x)` is the
//! cubic through the lattice's survival at the four nearest cell edges. Rounding adds an
//! independent error of variance `h^2 / 12` per stage, an error of second order in `h` that is
//! smooth in `h`, so the probability is extrapolated from the steps `h` and `h / 2` (Richardson,
//! [`Law`]); [`success`] states the change when both steps are halved again as its error
//! estimate (about 1e-6 on the default design). The step is a tenth of the narrowest stage's
//! Delta-V spread. Lifetimes are truncated at zero, as the Monte Carlo draws them; lifetime tails
//! beyond 8 sigma (probability below `1.3e-15` each) are dropped and counted in
//! [`Lattice::dropped`]. Within two steps of the largest Delta-V of the whole stack (every
//! lifetime censored) the interpolation crosses that atom and is not accurate.

use crate::analytic::normal_cdf;

/// Lifetime tail beyond which probability is dropped, in standard deviations (`Q(8) = 6.2e-16`).
const TAIL_SIGMAS: f64 = 8.0;

/// Lattice points per standard deviation of the narrowest stage's Delta-V, at most.
const POINTS_PER_SIGMA: f64 = 10.0;

/// Most lattice points the stack's law may span: bounds the convolution work (the step grows
/// past this, for stacks of hundreds of stages, and the error estimate shows what it costs).
const MAX_POINTS: f64 = 8000.0;

/// One stage's burn, from where it stands now to its end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageBurn {
    /// Spacecraft mass at the start of the (remaining) burn, kg.
    pub mass_kg: f64,
    /// Mass flow while firing, kg/s (`F / c`, or `zeta F / c` for a degraded stage).
    pub mass_flow_kg_s: f64,
    /// Exhaust velocity, m/s.
    pub exhaust_velocity_m_s: f64,
    /// Mean lifetime in firing time, s.
    pub lifetime_s: f64,
    /// Lifetime standard deviation, s.
    pub lifetime_sigma_s: f64,
    /// Firing time already used, s: the law is conditional on a lifetime beyond it (0 for an
    /// unfired stage, which truncates the normal lifetime at zero).
    pub fired_s: f64,
    /// Firing time at which the burn ends whatever the lifetime (tank empty, or the planned end),
    /// s; infinite for none.
    pub cap_s: f64,
}

impl StageBurn {
    /// Delta-V when the burn ends at firing time `t` (s), paper eq 4.
    fn delta_v(&self, t: f64) -> f64 {
        let b = self.mass_flow_kg_s * (t - self.fired_s).max(0.0);
        if b <= 0.0 {
            return 0.0;
        }
        let c = self.exhaust_velocity_m_s;
        c * (self.mass_kg / (self.mass_kg - b)).ln()
    }

    /// Firing time at which the burn has given Delta-V `x` (m/s): the inverse of `delta_v`.
    fn time_at(&self, x: f64) -> f64 {
        let c = self.exhaust_velocity_m_s;
        self.fired_s + self.mass_kg * (-(-x / c).exp_m1()) / self.mass_flow_kg_s
    }

    /// Whether the stage gives any Delta-V at all.
    fn fires(&self) -> bool {
        self.mass_flow_kg_s > 0.0 && self.mass_kg > 0.0 && self.cap_s > self.fired_s
    }

    /// Standard deviation of its Delta-V from the lifetime spread alone, m/s (paper eq 15's
    /// `mdot c sigma_L / m` term): the scale the lattice step is chosen on.
    pub fn delta_v_sigma(&self) -> f64 {
        if self.fires() {
            self.mass_flow_kg_s * self.exhaust_velocity_m_s * self.lifetime_sigma_s / self.mass_kg
        } else {
            0.0
        }
    }
}

/// `P(T > t)` for `T ~ N(mean, sigma^2)`, accurate in the far upper tail.
fn upper_tail(t: f64, mean: f64, sigma: f64) -> f64 {
    normal_cdf((mean - t) / sigma)
}

/// A probability law on the points `top - k step`, `k = 0, 1, ...`.
#[derive(Debug, Clone, PartialEq)]
pub struct Lattice {
    /// Largest point, m/s.
    pub top_m_s: f64,
    /// Spacing, m/s.
    pub step_m_s: f64,
    /// Probability at each point, from the top down.
    pub mass: Vec<f64>,
    /// Probability dropped with the lifetime tails (not on any point).
    pub dropped: f64,
    /// Survival at the cell edges: entry `j` is the mass of points `0..j` (`mass.len() + 1`
    /// entries), kept so that evaluating the law costs no summation.
    survival: Vec<f64>,
}

impl Lattice {
    /// A law with `mass` on the points `top_m_s - k step_m_s`.
    pub fn new(top_m_s: f64, step_m_s: f64, mass: Vec<f64>, dropped: f64) -> Self {
        let mut survival = Vec::with_capacity(mass.len() + 1);
        let mut acc = 0.0;
        survival.push(0.0);
        for m in &mass {
            acc += m;
            survival.push(acc);
        }
        Lattice { top_m_s, step_m_s, mass, dropped, survival }
    }

    /// All probability at `x` (m/s).
    pub fn point(x: f64, step_m_s: f64) -> Self {
        Self::new(x, step_m_s, vec![1.0], 0.0)
    }

    /// The law of one stage's Delta-V on a lattice of `step_m_s` (module docs).
    pub fn stage(s: &StageBurn, step_m_s: f64) -> Self {
        if !s.fires() {
            return Self::point(0.0, step_m_s);
        }
        let (mean, sigma) = (s.lifetime_s, s.lifetime_sigma_s);
        let t0 = s.fired_s.max(0.0);
        // A lifetime known exactly, or a stage so far past its mean that it is certain to end
        // now: one point.
        let survive0 = if sigma > 0.0 { upper_tail(t0, mean, sigma) } else { 0.0 };
        if sigma <= 0.0 || survive0 <= 0.0 {
            let end = if sigma <= 0.0 { mean.max(t0) } else { t0 };
            return Self::point(s.delta_v(end.min(s.cap_s)), step_m_s);
        }
        let hi = s.cap_s.min(mean.max(t0) + TAIL_SIGMAS * sigma);
        let lo = t0.max(mean - TAIL_SIGMAS * sigma).min(hi);
        // Dropped: lifetimes below `lo`, and beyond `hi` when no cap ends them there.
        let beyond = if s.cap_s > hi { upper_tail(hi, mean, sigma) } else { 0.0 };
        let dropped = (survive0 - upper_tail(lo, mean, sigma) + beyond) / survive0;
        // P(burn end > t | T > t0) for lo <= t < hi, the dropped upper tail left out.
        let above = |t: f64| (upper_tail(t, mean, sigma) - beyond) / survive0;
        let top = s.delta_v(hi);
        let bottom = s.delta_v(lo);
        if bottom >= top {
            return Self::new(top, step_m_s, vec![1.0 - dropped], dropped);
        }
        let points = ((top - bottom) / step_m_s).ceil() as usize + 1;
        let mut mass = Vec::with_capacity(points);
        // Point k takes (top - (k + 1/2) h, top - (k - 1/2) h]; point 0 also the atom at the top.
        let mut upper = 0.0;
        for k in 0..points {
            let edge = top - (k as f64 + 0.5) * step_m_s;
            let p_above = if edge <= bottom { 1.0 - dropped } else { above(s.time_at(edge)) };
            mass.push((p_above - upper).max(0.0));
            upper = p_above;
        }
        Self::new(top, step_m_s, mass, dropped)
    }

    /// The law of the sum of two independent Delta-Vs on the same step (exact convolution).
    pub fn convolve(&self, other: &Lattice) -> Lattice {
        debug_assert_eq!(self.step_m_s.to_bits(), other.step_m_s.to_bits());
        let mut mass = vec![0.0; self.mass.len() + other.mass.len() - 1];
        for (i, a) in self.mass.iter().enumerate() {
            if *a == 0.0 {
                continue;
            }
            for (m, b) in mass[i..].iter_mut().zip(&other.mass) {
                *m += a * b;
            }
        }
        Self::new(
            self.top_m_s + other.top_m_s,
            self.step_m_s,
            mass,
            self.dropped + other.dropped - self.dropped * other.dropped,
        )
    }

    /// `P(Delta-V >= x)`: the lattice's survival at its cell edges (the half-points between
    /// lattice points, where it is exact for the lattice), interpolated by the cubic through the
    /// four nearest edges, so that the evaluation adds an error of fourth order in the step.
    pub fn at_least(&self, x: f64) -> f64 {
        let h = self.step_m_s;
        // Edge j lies at top - (j - 1/2) h; the survival there is the mass of points 0..j.
        let v = (self.top_m_s + 0.5 * h - x) / h;
        let n = self.mass.len() as i64;
        let total = self.survival[self.mass.len()];
        if n == 1 {
            // One point (a spent stack, a lifetime known exactly): a step, exactly.
            return if x <= self.top_m_s { total } else { 0.0 };
        }
        if v <= -1.0 {
            return 0.0;
        }
        if v >= (n + 1) as f64 {
            return total;
        }
        let j0 = v.floor() as i64;
        let edge = |j: i64| -> f64 {
            if j <= 0 {
                0.0
            } else if j >= n {
                total
            } else {
                self.survival[j as usize]
            }
        };
        let t = v - j0 as f64;
        let (a, b, c, d) = (edge(j0 - 1), edge(j0), edge(j0 + 1), edge(j0 + 2));
        // Lagrange cubic through t = -1, 0, 1, 2.
        let p = -a * t * (t - 1.0) * (t - 2.0) / 6.0 + b * (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0
            - c * (t + 1.0) * t * (t - 2.0) / 2.0
            + d * (t + 1.0) * t * (t - 1.0) / 6.0;
        p.clamp(0.0, total)
    }

    /// Mean and standard deviation of the law, m/s.
    pub fn moments(&self) -> (f64, f64) {
        let total: f64 = self.mass.iter().sum();
        if total <= 0.0 {
            return (f64::NAN, f64::NAN);
        }
        let h = self.step_m_s;
        let mean_k = self.mass.iter().enumerate().map(|(k, m)| k as f64 * m).sum::<f64>() / total;
        let var_k =
            self.mass.iter().enumerate().map(|(k, m)| (k as f64 - mean_k).powi(2) * m).sum::<f64>()
                / total;
        (self.top_m_s - mean_k * h, var_k.sqrt() * h)
    }
}

/// The lattice step for a stack of `stages` (m/s): a tenth of the narrowest stage's Delta-V
/// spread, widened until the stack's law spans at most [`MAX_POINTS`] points; 1 m/s when no
/// stage has a spread (every lifetime exact: the law is then one point however it is stepped).
pub fn lattice_step(stages: &[StageBurn]) -> f64 {
    let sigmas: Vec<f64> =
        stages.iter().map(StageBurn::delta_v_sigma).filter(|s| *s > 0.0).collect();
    let Some(narrowest) = sigmas.iter().copied().reduce(f64::min) else {
        return 1.0;
    };
    let span: f64 = sigmas.iter().map(|s| 2.0 * TAIL_SIGMAS * s).sum();
    (narrowest / POINTS_PER_SIGMA).max(span / MAX_POINTS)
}

/// The law of the sum of `stages`' Delta-Vs on a lattice of `step_m_s`.
pub fn stack_law(stages: &[StageBurn], step_m_s: f64) -> Lattice {
    stages
        .iter()
        .map(|s| Lattice::stage(s, step_m_s))
        .reduce(|a, b| a.convolve(&b))
        .unwrap_or_else(|| Lattice::point(0.0, step_m_s))
}

/// `P(achieved + active + rest >= target)` for independent `active` and `rest` laws on the
/// same step: the convolution evaluated at one point, which is how the model updates the
/// probability while a stage fires without convolving again.
pub fn probability_with(target: f64, achieved: f64, active: &Lattice, rest: &Lattice) -> f64 {
    let need = target - achieved;
    if rest.mass.len() == 1 {
        // Nothing after the active stage: read the active law itself, interpolated (the sum
        // over its points against a step would be of first order in the step).
        return rest.mass[0] * active.at_least(need - rest.top_m_s);
    }
    let h = active.step_m_s;
    active
        .mass
        .iter()
        .enumerate()
        .filter(|(_, w)| **w > 0.0)
        .map(|(k, w)| w * rest.at_least(need - (active.top_m_s - k as f64 * h)))
        .sum::<f64>()
}

/// A law on two lattices, of step `h` and `h / 2`: probabilities from it are Richardson
/// extrapolations `(4 P(h / 2) - P(h)) / 3`, which cancel the lattice's second-order error.
#[derive(Debug, Clone, PartialEq)]
pub struct Law {
    /// On the step `h`.
    pub coarse: Lattice,
    /// On the step `h / 2`.
    pub fine: Lattice,
}

impl Law {
    /// One stage's law ([`Lattice::stage`]) at `step_m_s` and half of it.
    pub fn stage(s: &StageBurn, step_m_s: f64) -> Self {
        Law { coarse: Lattice::stage(s, step_m_s), fine: Lattice::stage(s, 0.5 * step_m_s) }
    }

    /// All probability at `x` (m/s).
    pub fn point(x: f64, step_m_s: f64) -> Self {
        Law { coarse: Lattice::point(x, step_m_s), fine: Lattice::point(x, 0.5 * step_m_s) }
    }

    /// The law of the sum of `stages`' Delta-Vs ([`stack_law`]) at `step_m_s` and half of it.
    pub fn stack(stages: &[StageBurn], step_m_s: f64) -> Self {
        Law { coarse: stack_law(stages, step_m_s), fine: stack_law(stages, 0.5 * step_m_s) }
    }

    /// The law of the sum of two independent Delta-Vs on the same steps.
    pub fn convolve(&self, other: &Law) -> Law {
        Law { coarse: self.coarse.convolve(&other.coarse), fine: self.fine.convolve(&other.fine) }
    }

    /// `P(Delta-V >= x)`, extrapolated.
    pub fn at_least(&self, x: f64) -> f64 {
        richardson(self.coarse.at_least(x), self.fine.at_least(x))
    }
}

/// `(4 P(h / 2) - P(h)) / 3`, kept a probability.
fn richardson(coarse: f64, fine: f64) -> f64 {
    ((4.0 * fine - coarse) / 3.0).clamp(0.0, 1.0)
}

/// `P(achieved + active + rest >= target)` for independent laws on the same steps, extrapolated
/// ([`probability_with`] on both lattices).
pub fn probability(target: f64, achieved: f64, active: &Law, rest: &Law) -> f64 {
    richardson(
        probability_with(target, achieved, &active.coarse, &rest.coarse),
        probability_with(target, achieved, &active.fine, &rest.fine),
    )
}

/// One lattice of a [`BurnInFlight`]: cumulative mass and mass x value from the top point down.
#[derive(Debug, Clone, PartialEq)]
struct InFlightSums {
    /// Largest point, the burn's remaining Delta-V from its start, m/s.
    top_m_s: f64,
    /// Spacing, m/s.
    step_m_s: f64,
    /// `P(T > burn start)` times the lattice's mass of points `0..j`, entry `j`.
    mass_above: Vec<f64>,
    /// The same weighted by the rest's success probability at each point, entry `j`.
    value_above: Vec<f64>,
    /// The rest's success probability at each point.
    value: Vec<f64>,
}

impl InFlightSums {
    fn new(
        burn: &StageBurn,
        step: f64,
        achieved: f64,
        target: f64,
        rest: &Lattice,
        s0: f64,
    ) -> Self {
        let lat = Lattice::stage(burn, step);
        let value: Vec<f64> = (0..lat.mass.len())
            .map(|k| rest.at_least(target - achieved - (lat.top_m_s - k as f64 * step)))
            .collect();
        let (mut mass_above, mut value_above) = (vec![0.0], vec![0.0]);
        for (m, v) in lat.mass.iter().zip(&value) {
            mass_above.push(mass_above.last().copied().unwrap_or(0.0) + m * s0);
            value_above.push(value_above.last().copied().unwrap_or(0.0) + m * s0 * v);
        }
        InFlightSums { top_m_s: lat.top_m_s, step_m_s: step, mass_above, value_above, value }
    }

    /// The probability once the burn has given `done` (m/s) and the lifetime is known to exceed
    /// the present: `survive` = `P(end of burn > now)`, `tail` = `P(T > now)`.
    fn probability(&self, done: f64, survive: f64, tail: f64) -> f64 {
        let h = self.step_m_s;
        let n = self.value.len();
        let j = ((self.top_m_s + 0.5 * h - done) / h).floor().max(0.0) as usize;
        let num = if j >= n {
            self.value_above[n]
        } else {
            // The cell of the present keeps the part of its mass above it.
            self.value_above[j] + (survive - self.mass_above[j]).max(0.0) * self.value[j]
        };
        num / tail
    }
}

/// A stage's burn prepared at one point of its firing, so that the success probability at any
/// later point of the same burn (the same mass flow per second of firing) costs two normal
/// tails instead of a new lattice: the law of the burn's end given that the lifetime exceeds the
/// present is the law from the start cut at the present's Delta-V and renormalised, and the
/// cumulative sums of that law times the rest's success probability are kept. At the start it
/// equals [`probability`] on [`Law::stage`] of the burn to rounding.
#[derive(Debug, Clone, PartialEq)]
pub struct BurnInFlight {
    burn: StageBurn,
    /// `P(T > t)` is dropped above this firing time when no cap ends the burn there.
    beyond: f64,
    /// `None` when the law is one point (an exact lifetime, or a certain end): the probability
    /// is then constant while the burn lasts.
    sums: Option<(InFlightSums, InFlightSums)>,
    /// The probability at the start.
    at_start: f64,
    /// When nothing follows the burn but a known Delta-V: `(Delta-V the burn must give from its
    /// start, probability of the rest)`; the probability is then a normal tail, exactly.
    last: Option<(f64, f64)>,
}

impl BurnInFlight {
    /// Prepares `burn` (from its start) after `achieved` (m/s) delivered, towards `target` (m/s),
    /// with the independent law `rest` of the stages after it.
    pub fn new(burn: &StageBurn, achieved: f64, target: f64, rest: &Law) -> Self {
        let h = rest.coarse.step_m_s;
        let at_start = probability(target, achieved, &Law::stage(burn, h), rest);
        let (mean, sigma) = (burn.lifetime_s, burn.lifetime_sigma_s);
        let t0 = burn.fired_s.max(0.0);
        let s0 = if sigma > 0.0 { upper_tail(t0, mean, sigma) } else { 0.0 };
        if !burn.fires() || s0 <= 0.0 {
            return BurnInFlight { burn: *burn, beyond: 0.0, sums: None, at_start, last: None };
        }
        let last = (rest.coarse.mass.len() == 1)
            .then(|| (target - achieved - rest.coarse.top_m_s, rest.coarse.mass[0]));
        let hi = burn.cap_s.min(mean.max(t0) + TAIL_SIGMAS * sigma);
        let beyond = if burn.cap_s > hi { upper_tail(hi, mean, sigma) } else { 0.0 };
        let sums = (
            InFlightSums::new(burn, h, achieved, target, &rest.coarse, s0),
            InFlightSums::new(burn, 0.5 * h, achieved, target, &rest.fine, s0),
        );
        BurnInFlight { burn: *burn, beyond, sums: Some(sums), at_start, last }
    }

    /// The success probability once the burn has reached firing time `fired_s` (s, not before
    /// its start), the lifetime being known to exceed it.
    pub fn probability(&self, fired_s: f64) -> f64 {
        let Some((coarse, fine)) = &self.sums else {
            return self.at_start;
        };
        let b = &self.burn;
        if fired_s <= b.fired_s {
            return self.at_start;
        }
        let tail = upper_tail(fired_s, b.lifetime_s, b.lifetime_sigma_s);
        if tail <= 0.0 {
            // Certain to end now: what the rest gives from here.
            let done = b.delta_v(fired_s.min(b.cap_s));
            let j = ((coarse.top_m_s + 0.5 * coarse.step_m_s - done) / coarse.step_m_s).floor();
            return coarse.value.get(j.max(0.0) as usize).copied().unwrap_or(0.0);
        }
        let done = b.delta_v(fired_s.min(b.cap_s));
        if let Some((need, weight)) = self.last {
            // P(the burn gives `need` | T > now): done already, beyond the full burn, or the
            // lifetime's tail past the time it takes.
            return weight
                * if need <= done {
                    1.0
                } else if need > b.delta_v(b.cap_s) {
                    0.0
                } else {
                    upper_tail(b.time_at(need), b.lifetime_s, b.lifetime_sigma_s) / tail
                };
        }
        let survive = tail - self.beyond;
        richardson(coarse.probability(done, survive, tail), fine.probability(done, survive, tail))
    }
}

/// The success probability of a stack with its numerical error.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SuccessEstimate {
    /// `P(Delta-V >= target)`, extrapolated from the lattice steps `h` and `h / 2`.
    pub probability: f64,
    /// Error estimate: the change when both steps are halved, plus the probability dropped with
    /// the tails.
    pub error_estimate: f64,
    /// Mean Delta-V of the exact law, m/s.
    pub mean_m_s: f64,
    /// Standard deviation of the exact law, m/s.
    pub sigma_m_s: f64,
    /// Lattice step `h`, m/s.
    pub step_m_s: f64,
}

/// `P(sum of the stages' Delta-V >= target)` with its error estimate (module docs).
pub fn success(stages: &[StageBurn], target_m_s: f64) -> SuccessEstimate {
    let h = lattice_step(stages);
    let law = Law::stack(stages, h);
    let finer = Law { coarse: law.fine.clone(), fine: stack_law(stages, 0.25 * h) };
    let p = law.at_least(target_m_s);
    let (mean, sigma) = finer.fine.moments();
    SuccessEstimate {
        probability: p,
        error_estimate: (p - finer.at_least(target_m_s)).abs() + law.coarse.dropped,
        mean_m_s: mean,
        sigma_m_s: sigma,
        step_m_s: h,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::HOUR;

    fn stage(mass: f64, cap: f64) -> StageBurn {
        StageBurn {
            mass_kg: mass,
            mass_flow_kg_s: 0.64e-3 / 9806.65,
            exhaust_velocity_m_s: 9806.65,
            lifetime_s: 500.0 * HOUR,
            lifetime_sigma_s: 50.0 * HOUR,
            fired_s: 0.0,
            cap_s: cap,
        }
    }

    #[test]
    fn an_uncensored_stage_is_the_normal_lifetime_through_the_rocket_equation() {
        // No cap: P(dV >= g(L + z sigma)) = Phi(-z), to the lattice's second-order error.
        let s = stage(4.0, f64::INFINITY);
        let law = Law::stage(&s, lattice_step(&[s]));
        for z in [-2.0, -1.0, 0.0, 0.7, 2.5] {
            let x = s.delta_v(s.lifetime_s + z * s.lifetime_sigma_s);
            let p = law.at_least(x);
            assert!((p - normal_cdf(-z)).abs() < 1e-6, "z {z}: {p} vs {}", normal_cdf(-z));
        }
        let c = &law.coarse;
        assert!((c.mass.iter().sum::<f64>() + c.dropped - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_tank_of_one_lifetime_puts_half_the_probability_on_its_full_burn() {
        let s = stage(4.0, 500.0 * HOUR);
        let h = lattice_step(&[s]);
        let law = Lattice::stage(&s, h);
        assert_eq!(law.top_m_s, s.delta_v(s.cap_s));
        // The atom of 1/2 at the full burn, plus the half cell of lifetimes just below it.
        assert!(law.mass[0] > 0.5 && law.mass[0] < 0.52, "{}", law.mass[0]);
        // Below the full burn the censored law is the lifetime's: P(min(T, L) >= L - z sigma)
        // = Phi(z).
        for z in [1.0, 2.0] {
            let p = Law::stage(&s, h).at_least(s.delta_v(s.lifetime_s - z * s.lifetime_sigma_s));
            assert!((p - normal_cdf(z)).abs() < 1e-5, "z {z}: {p}");
        }
        // E[min(T, L)] = L - sigma phi(0) = L - 0.3989 sigma (the censored normal's mean), to the
        // rocket equation's curvature over the spread (a 1e-3 relative effect here).
        let (mean, _) = Lattice::stage(&s, 0.25 * h).moments();
        let expect = s.delta_v(s.lifetime_s - 0.398_942 * s.lifetime_sigma_s);
        assert!((mean / expect - 1.0).abs() < 2e-4, "{mean} vs {expect}");
    }

    #[test]
    fn two_stages_convolve_to_their_sum() {
        // Without caps and at equal masses the sum of two nearly linear stages is nearly normal
        // with twice the variance: P(sum >= 2 g(L)) close to 1/2, and the moments add.
        let a = stage(4.0, f64::INFINITY);
        let b = stage(3.0, f64::INFINITY);
        let h = lattice_step(&[a, b]);
        let (la, lb) = (Lattice::stage(&a, h), Lattice::stage(&b, h));
        let sum = la.convolve(&lb);
        let (ma, sa) = la.moments();
        let (mb, sb) = lb.moments();
        let (m, s) = sum.moments();
        assert!((m - (ma + mb)).abs() < 1e-9 * m);
        assert!((s - sa.hypot(sb)).abs() < 1e-9 * s);
        // Evaluating the convolution at one point is the convolution.
        let direct = probability_with(ma + mb, 0.0, &la, &lb);
        assert!((direct - sum.at_least(ma + mb)).abs() < 1e-12);
    }

    #[test]
    fn a_stage_past_its_mean_is_conditioned_on_having_lived_so_far() {
        // Fired 1.5 sigma past the mean: the remaining life is the normal tail beyond it.
        let mut s = stage(4.0, f64::INFINITY);
        s.fired_s = s.lifetime_s + 1.5 * s.lifetime_sigma_s;
        let law = Law::stage(&s, lattice_step(&[s]));
        let t = s.fired_s + 0.5 * s.lifetime_sigma_s;
        let expect = normal_cdf(-2.0) / normal_cdf(-1.5);
        let p = law.at_least(s.delta_v(t));
        assert!((p - expect).abs() < 1e-5, "{p} vs {expect}");
    }

    #[test]
    fn a_prepared_burn_reads_as_a_new_lattice_would() {
        // Stage 1 of three from its start; read at several points of its firing against the law
        // built afresh from each point (the model's slow path).
        let burn = stage(4.0, 500.0 * HOUR);
        let rest: Vec<StageBurn> =
            [3.7825, 3.565].iter().map(|m| stage(*m, 500.0 * HOUR)).collect();
        let h = lattice_step(&[burn, rest[0], rest[1]]);
        let rest = Law::stack(&rest, h);
        let target = 1050.0;
        let prepared = BurnInFlight::new(&burn, 0.0, target, &rest);
        for hours in [0.0, 120.0, 430.0, 470.0, 499.0, 500.0] {
            let t = hours * HOUR;
            let done = burn.delta_v(t);
            let now =
                StageBurn { mass_kg: burn.mass_kg - burn.mass_flow_kg_s * t, fired_s: t, ..burn };
            let fresh = probability(target, done, &Law::stage(&now, h), &rest);
            let p = prepared.probability(t);
            assert!((p - fresh).abs() < 2e-6, "{hours} h: prepared {p} vs fresh {fresh}");
        }
    }

    #[test]
    fn one_stage_is_its_lifetimes_normal_tail() {
        // P(dV >= g(t)) = P(T >= t) for one stage below its full burn (a new user's case:
        // 250 m/s from 4 kg is T >= 428.54 h, 0.92352).
        let s = stage(4.0, 500.0 * HOUR);
        let e = success(&[s], 250.0);
        let t = s.time_at(250.0);
        let exact = upper_tail(t, s.lifetime_s, s.lifetime_sigma_s);
        assert!((e.probability - exact).abs() < 1e-6, "{e:?} vs {exact}");
        // In flight, read at 300 h: the lifetime's tail past t given T > 300 h, exactly.
        let rest = Law::point(0.0, e.step_m_s);
        let inflight = BurnInFlight::new(&s, 0.0, 250.0, &rest);
        let cond = exact / upper_tail(300.0 * HOUR, s.lifetime_s, s.lifetime_sigma_s);
        assert!((inflight.probability(300.0 * HOUR) - cond).abs() < 1e-12);
    }

    #[test]
    fn the_estimate_states_its_error() {
        let stages: Vec<StageBurn> =
            (0..8).map(|i| stage(4.0 - 0.2175 * f64::from(i), 500.0 * HOUR)).collect();
        let e = success(&stages, 2695.0);
        assert!(e.error_estimate < 1e-4, "{e:?}");
        assert!(e.probability > 0.9 && e.probability < 1.0, "{e:?}");
    }
}
