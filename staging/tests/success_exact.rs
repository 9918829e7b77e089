//! The exact success probability of loaded stages (`staging::success`) against an independent
//! seeded Monte Carlo of the same stages (`staging::montecarlo`, loaded fuel): they agree within
//! the Monte Carlo's standard error, on the paper Table 1 baseline and on stacks whose tanks
//! censor the lifetimes differently.

use staging::analytic::StageStack;
use staging::exact::FuelModel;
use staging::model::{Parameters, predictions};
use staging::montecarlo::{MonteCarloConfig, delta_v_distribution};
use staging::success;

/// Exact probability and the Monte Carlo's (p, standard error) for `stack` at `target`.
fn both(stack: &StageStack, target: f64, samples: u64) -> (success::SuccessEstimate, f64, f64) {
    let mut p = Parameters::baseline();
    p.initial_mass = stack.initial_mass;
    p.stage_count = stack.stages;
    p.stage_dry_mass = stack.stage_dry_mass;
    p.stage_fuel_mass = stack.fuel_per_stage;
    p.thrust = stack.thrust;
    p.lifetime = stack.lifetime;
    p.lifetime_sigma = stack.lifetime_sigma;
    let burns = predictions::unfired_burns(&p, stack.initial_mass, stack.stages);
    let exact = success::success(&burns, target);
    let mc = delta_v_distribution(
        stack,
        FuelModel::Loaded,
        target,
        &MonteCarloConfig::new(samples, 7),
        None,
    )
    .unwrap();
    let q = mc.success_probability;
    (exact, q, (q * (1.0 - q) / samples as f64).sqrt())
}

#[test]
fn the_baseline_escape_probability_is_the_monte_carlos() {
    // Paper Table 1, 8 stages, GEO escape 2695 m/s: tanks of F L / c censor every lifetime at L.
    let stack = StageStack::baseline().with_stages(8);
    let (e, q, se) = both(&stack, 2695.0, 400_000);
    assert!(e.error_estimate < 1e-5, "{e:?}");
    assert!(
        (e.probability - q).abs() < 4.0 * se + e.error_estimate,
        "exact {e:?} vs MC {q} +- {se}"
    );
    // The paper's normal approximation (eq 16) is well above: the censored upside is missing.
    assert!(e.probability < 0.99, "{e:?}");
}

#[test]
fn stacks_with_other_tanks_and_targets_agree_too() {
    let base = StageStack::baseline();
    let burn = base.thrust * base.lifetime / (base.specific_impulse * staging::analytic::G0);
    for (stages, fuel, target) in [
        (5, burn, 1600.0),       // near the median of five stages
        (8, 1.3 * burn, 2950.0), // a tank larger than a lifetime: no censoring to speak of
        (6, 0.9 * burn, 1850.0), // a tank that runs dry before most lifetimes end
        (3, burn, 900.0),
    ] {
        let stack = StageStack { fuel_per_stage: fuel, ..base.with_stages(stages) };
        let (e, q, se) = both(&stack, target, 200_000);
        assert!(
            (e.probability - q).abs() < 4.0 * se.max(1e-6) + e.error_estimate,
            "{stages} stages, {fuel} kg, {target} m/s: exact {e:?} vs MC {q} +- {se}"
        );
    }
}
