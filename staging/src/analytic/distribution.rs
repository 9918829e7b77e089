//! Delta-V distribution from normally distributed stage lifetimes, cutoff Delta-V and mission
//! success probability (paper eqs 12-16, thesis eqs 3.56-3.62).

use super::delta_v::mass_average;
use super::error::{AnalyticError, finite, positive};
use super::stack::{MassAverage, StageStack};

/// A normal distribution of Delta-V, m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DeltaVDistribution {
    /// Mean, m/s (paper eq 14).
    pub mean: f64,
    /// Standard deviation, m/s (paper eq 15).
    pub std_dev: f64,
}

/// Standard normal cumulative distribution function `Phi(x)`.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

/// Delta-V distribution with lifetimes `N(L, sigma_L^2)` (paper eq 13):
/// `mu = F N L / m_bar`, `sigma = F sqrt(N) sigma_L / m_bar` (paper eqs 14-15, thesis
/// eqs 3.60-3.61), with `m_bar` from paper eq 2 or eq 5 over `stack.stages`.
pub fn delta_v_distribution(
    stack: &StageStack,
    model: MassAverage,
) -> Result<DeltaVDistribution, AnalyticError> {
    stack.validate_with_stages()?;
    let n = f64::from(stack.stages);
    let k = stack.thrust / mass_average(stack, n, model)?;
    Ok(DeltaVDistribution {
        mean: k * n * stack.lifetime,
        std_dev: k * n.sqrt() * stack.lifetime_sigma,
    })
}

/// Cutoff Delta-V `k` standard deviations below the mean,
/// `dV* = F / m_bar (N L - k sqrt(N) sigma_L)`, m/s (paper eq 16 with k = 3, thesis eq 3.62).
/// A mission needing at most `dV*` succeeds with probability [`normal_cdf`]`(k)`.
pub fn cutoff_delta_v(
    stack: &StageStack,
    model: MassAverage,
    sigmas: f64,
) -> Result<f64, AnalyticError> {
    finite("sigmas", sigmas)?;
    let d = delta_v_distribution(stack, model)?;
    Ok(d.mean - sigmas * d.std_dev)
}

/// Probability that the stack gives at least `delta_v` m/s under the normal distribution of
/// paper eqs 14-15: `1 - Phi((dV - mu) / sigma)` (the success probability behind paper eq 16).
/// With `sigma_L = 0` it is 1 or 0.
pub fn success_probability(
    stack: &StageStack,
    model: MassAverage,
    delta_v: f64,
) -> Result<f64, AnalyticError> {
    positive("delta_v (m/s)", delta_v)?;
    let d = delta_v_distribution(stack, model)?;
    if d.std_dev == 0.0 {
        return Ok(if d.mean >= delta_v { 1.0 } else { 0.0 });
    }
    Ok(normal_cdf((d.mean - delta_v) / d.std_dev))
}
