//! VALIDATION.md rows checked by Monte Carlo (paper Figs 8 and 9), and the engine's contract:
//! seeded, thread-count independent, progress reported, exact at zero spread.

use staging::analytic::{self, Degradation, HOUR, MassAverage, StageStack};
use staging::exact::{self, FuelModel};
use staging::montecarlo::{self, MonteCarloConfig};

fn five_stages() -> StageStack {
    StageStack::baseline().with_stages(5)
}

/// Paper Fig 8: eqs 14-15 vs Monte Carlo for 5 stages, sigma_L 50 h: "slight negative shift of
/// the mean of 0.8 % and a slight reduction in the standard deviation of 9 %". Reproduced with
/// the Monte Carlo burning fuel by each stage's actual firing time (FuelModel::Burned) and the
/// eq 5 mass average (fuel term). Tolerance: mean 0.1 pp, std 1 pp. 2e5 samples: the standard
/// error of the mean is sigma/sqrt(n) ~ 0.011 % of the mean and that of the standard deviation
/// ~ 1/sqrt(2n) ~ 0.16 %, both far inside the tolerances (the 1e6-sample run is
/// `fig8_distribution_1e6`, ignored by default).
fn fig8(samples: u64) {
    let s = five_stages();
    let mc = montecarlo::delta_v_distribution(
        &s,
        FuelModel::Burned,
        0.0,
        &MonteCarloConfig::new(samples, 8),
        None,
    )
    .unwrap();
    let a = analytic::delta_v_distribution(&s, MassAverage::WithFuel).unwrap();
    let mean_err = 100.0 * (a.mean - mc.summary.mean) / mc.summary.mean;
    let std_err = 100.0 * (a.std_dev - mc.summary.std_dev) / mc.summary.std_dev;
    assert!((mean_err - -0.8).abs() <= 0.1, "mean error {mean_err} %");
    assert!((std_err - -9.0).abs() <= 1.0, "std error {std_err} %");
    assert_eq!(mc.summary.samples, samples);
    // The histogram holds every sample and its density integrates to one.
    let h = &mc.histogram;
    assert_eq!(h.counts.iter().sum::<u64>() + h.below + h.above, samples);
    let integral: f64 = h.density().iter().sum::<f64>() * h.bin_width();
    assert!((integral - 1.0).abs() < 1e-3, "{integral}");
}

#[test]
fn fig8_distribution_2e5() {
    fig8(200_000);
}

#[test]
#[ignore = "1e6 samples as in the paper; run with --ignored"]
fn fig8_distribution_1e6() {
    fig8(1_000_000);
}

/// Paper section V.A / Fig 9: 5 stages, 1250 m/s, stage 1 degraded to 0.75 after 100 h:
/// immediate eject succeeds with 72.8 %, hold-and-eject (342 h) with 99.9 %. VALIDATION: Monte
/// Carlo without fuel depletion, stages 2..5 at N(500 h, 50 h): 72.9 % / 99.87 % (tolerance
/// 0.3 pp). With 1e6 samples the binomial standard error is 0.044 pp and 0.004 pp.
#[test]
fn fig9_success_probabilities() {
    let s = five_stages();
    let d = Degradation {
        stage: 1,
        previous_firing_times: vec![],
        time_before_drop: 100.0 * HOUR,
        thrust_factor: 0.75,
    };
    let h =
        analytic::hold_and_eject(&s, &d, 1250.0, 3.0, 400.0 * HOUR, MassAverage::NoFuel).unwrap();
    let cmp = montecarlo::hold_and_eject_comparison(
        &s,
        &d,
        h.hold_time,
        FuelModel::Neglected,
        1250.0,
        &MonteCarloConfig::new(1_000_000, 9),
        None,
    )
    .unwrap();
    let p_now = 100.0 * cmp.immediate.success_probability;
    let p_hold = 100.0 * cmp.hold.success_probability;
    assert!((p_now - 72.9).abs() <= 0.3, "immediate {p_now} %");
    assert!((p_hold - 99.87).abs() <= 0.3, "hold {p_hold} %");
    // Shared bins, and the hold shifts the whole distribution by zeta F t+ / m0.
    assert_eq!(cmp.immediate.histogram.lower, cmp.hold.histogram.lower);
    let shift = cmp.hold.summary.mean - cmp.immediate.summary.mean;
    let expected = 0.75 * s.thrust * h.hold_time / s.initial_mass;
    assert!((shift - expected).abs() < 1e-9 * expected, "{shift} vs {expected}");
}

/// Same seed, same numbers on 1 and 2 threads; another seed differs.
#[test]
fn results_do_not_depend_on_thread_count() {
    let s = five_stages();
    let cfg = MonteCarloConfig::new(100_003, 42);
    let run = |threads: usize, cfg: &MonteCarloConfig| {
        rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(|| {
            montecarlo::delta_v_distribution(&s, FuelModel::Burned, 1250.0, cfg, None).unwrap()
        })
    };
    let one = run(1, &cfg);
    let two = run(2, &cfg);
    assert_eq!(one.summary, two.summary);
    assert_eq!(one.histogram, two.histogram);
    assert_eq!(one.success_probability, two.success_probability);
    let other = run(2, &MonteCarloConfig::new(100_003, 43));
    assert_ne!(one.summary.mean, other.summary.mean);
}

/// The progress callback is told about every sample exactly once.
#[test]
fn progress_reports_every_sample() {
    use std::sync::atomic::{AtomicU64, Ordering};
    let done = AtomicU64::new(0);
    let cb = |n: u64| {
        done.fetch_add(n, Ordering::Relaxed);
    };
    let s = five_stages();
    montecarlo::delta_v_distribution(
        &s,
        FuelModel::Neglected,
        1000.0,
        &MonteCarloConfig::new(50_001, 1),
        Some(&cb),
    )
    .unwrap();
    assert_eq!(done.load(Ordering::Relaxed), 50_001);
}

/// With no lifetime spread every sample is the exact Delta-V at mean lifetimes, for each fuel
/// model.
#[test]
fn zero_spread_gives_the_exact_delta_v() {
    let mut s = five_stages();
    s.lifetime_sigma = 0.0;
    for model in [FuelModel::Neglected, FuelModel::Burned, FuelModel::Loaded] {
        let mc =
            montecarlo::delta_v_distribution(&s, model, 0.0, &MonteCarloConfig::new(1000, 3), None)
                .unwrap();
        let ex = exact::delta_v(&s, model).unwrap();
        assert!((mc.summary.min - ex).abs() < 1e-9 * ex, "{model:?}");
        assert!((mc.summary.max - ex).abs() < 1e-9 * ex, "{model:?}");
        assert_eq!(mc.success_probability, 1.0);
    }
}

/// Without fuel depletion the Delta-V is linear in the lifetimes, so its mean is eq 1 and its
/// standard deviation `F sigma_L sqrt(sum 1/m_i^2)` (truncation at zero is a 1e-23 effect at
/// sigma_L = L/10): the Monte Carlo must agree within 4 standard errors.
#[test]
fn no_fuel_moments_match_the_linear_closed_form() {
    let s = five_stages();
    let mc = montecarlo::delta_v_distribution(
        &s,
        FuelModel::Neglected,
        0.0,
        &MonteCarloConfig::new(200_000, 5),
        None,
    )
    .unwrap();
    let mean = analytic::delta_v_sum_no_fuel(&s).unwrap();
    let inv_sq: f64 =
        (0..5).map(|i| (s.initial_mass - f64::from(i) * s.stage_dry_mass).powi(-2)).sum();
    let std = s.thrust * s.lifetime_sigma * inv_sq.sqrt();
    let se = mc.summary.standard_error();
    assert!((mc.summary.mean - mean).abs() < 4.0 * se, "{} vs {mean}", mc.summary.mean);
    let se_std = std / (2.0 * 200_000f64).sqrt();
    assert!((mc.summary.std_dev - std).abs() < 4.0 * se_std, "{} vs {std}", mc.summary.std_dev);
}

/// Bad inputs are errors naming the parameter, not panics or NaN.
#[test]
fn bad_inputs_are_typed_errors() {
    let s = five_stages();
    let e = montecarlo::delta_v_distribution(
        &s,
        FuelModel::Burned,
        1.0,
        &MonteCarloConfig::new(0, 1),
        None,
    )
    .unwrap_err();
    assert!(e.to_string().contains("samples"), "{e}");
    let d = Degradation {
        stage: 7,
        previous_firing_times: vec![],
        time_before_drop: 0.0,
        thrust_factor: 0.5,
    };
    let e = montecarlo::degraded_delta_v(
        &s,
        &d,
        0.0,
        FuelModel::Burned,
        1.0,
        &MonteCarloConfig::new(10, 1),
        None,
    )
    .unwrap_err();
    assert!(e.to_string().contains("degraded stage"), "{e}");
}
