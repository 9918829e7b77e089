//! The extended Kalman filter of thesis 4.2.2 (eqs 4.27-4.36) on seeded Monte Carlo runs: it is
//! consistent (its average normalised estimation error squared lies inside the chi-square 95 %
//! bounds), and the LQR guidance flown on its estimate still follows the MEO->GEO reference.

use rayon::prelude::*;
use staging::trajectory::dynamics::{MU_EARTH, R_GEO, THETA, circular_state};
use staging::trajectory::guidance::lqr::{GuidanceProblem, LqrWeights, transfer_controller};
use staging::trajectory::navigation::{NavigationNoise, NavigationProblem, fly_navigation};

/// Upper `p` quantile of the chi-square law with `k` degrees of freedom, by the Wilson-Hilferty
/// cube-root normal approximation (relative error below 1e-3 for k >= 100, far inside the
/// test's margins).
fn chi2_quantile(k: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

/// 1.96: the standard normal's 97.5 % point.
const Z975: f64 = 1.959_963_985;

/// A 4 kg spacecraft on a circular 20 000 km orbit, thrusting 1 mN along the track.
fn problem(duration_s: f64) -> NavigationProblem {
    NavigationProblem {
        mu: MU_EARTH,
        exhaust_velocity: 2.0e4,
        truth0: circular_state(MU_EARTH, 2.0e7, 4.0),
        sigma0: [10e3, 0.1f64.to_radians(), 2.0, 2.0, 0.02],
        noise: NavigationNoise::default(),
        sample_s: 60.0,
        duration_s,
    }
}

#[test]
fn the_filter_is_consistent_on_a_100_run_monte_carlo() {
    let runs = 100;
    let p = problem(12.0 * 3600.0);
    let all: Vec<Vec<f64>> = (0..runs as u64)
        .into_par_iter()
        .map(|seed| {
            fly_navigation(&p, seed, &mut |_t, _x| Ok([0.0, 1e-3]))
                .unwrap()
                .samples
                .iter()
                .map(|s| s.nees)
                .collect::<Vec<_>>()
        })
        .collect();
    let steps = all[0].len();
    let n = 5.0 * runs as f64;
    // Bar-Shalom's test: runs x average NEES at each time is chi-square with 5 runs degrees of
    // freedom when the filter's covariance is the error's.
    let (lo, hi) = (chi2_quantile(n, -Z975) / runs as f64, chi2_quantile(n, Z975) / runs as f64);
    let mean_at: Vec<f64> =
        (0..steps).map(|k| all.iter().map(|r| r[k]).sum::<f64>() / runs as f64).collect();
    let inside = mean_at.iter().filter(|m| (lo..=hi).contains(*m)).count() as f64 / steps as f64;
    let overall = mean_at.iter().sum::<f64>() / steps as f64;
    println!(
        "NEES: {runs} runs x {steps} samples; per-sample mean inside [{lo:.3}, {hi:.3}] at {:.1} % \
         of the samples; overall mean {overall:.3} (5 if consistent)",
        100.0 * inside
    );
    // 95 % of the samples inside their 95 % interval if consistent. The samples of a run are
    // correlated (a run's initial error, and the mass error it keeps, weigh on all of them), so
    // the fraction scatters from one set of seeds to another: at least 80 %.
    assert!(inside >= 0.80, "only {:.1} % inside", 100.0 * inside);
    // The time average, for the same reason, scatters about as much as one sample's mean: it
    // lies inside one sample's interval.
    assert!((lo..=hi).contains(&overall), "overall NEES {overall}");
}

#[test]
fn the_filter_converges_from_its_initial_error() {
    let p = problem(24.0 * 3600.0);
    let run = fly_navigation(&p, 7, &mut |_t, _x| Ok([0.0, 1e-3])).unwrap().samples;
    let first = run[0].sigma;
    let last = run.last().unwrap();
    // The measured states and the velocities tighten well below their start.
    assert!(last.sigma[0] < 0.2 * p.sigma0[0], "sigma r {} m", last.sigma[0]);
    assert!(last.sigma[THETA] < 0.2 * p.sigma0[THETA]);
    assert!(last.sigma[2] < 0.5 * p.sigma0[2] && last.sigma[3] < 0.5 * p.sigma0[3]);
    assert!(first[0] < p.sigma0[0]);
    // The error is within 3 sigma of the final covariance on r and theta.
    let e_r = (last.truth[0] - last.estimate[0]).abs();
    assert!(e_r < 3.0 * last.sigma[0], "{e_r} m vs sigma {} m", last.sigma[0]);
}

/// The thesis' MEO->GEO transfer (4 kg, 10x the minimum thrust, reference at 75 %, three orbits
/// of GEO after arrival) with the scheduled LQR flown on the EKF's estimate, sampled each 60 s.
#[test]
fn lqr_on_the_estimate_still_follows_the_meo_to_geo_reference() {
    // The 3U minimum-performance stack's average thrust and exhaust velocity (the default
    // scenario), times 10.
    let g = GuidanceProblem {
        mu: MU_EARTH,
        r0: 2.0e7,
        m0: 4.0,
        f_max: 10.0 * 0.1e-3,
        exhaust_velocity: 9.806_65 * 1500.0,
        weights: LqrWeights::default(),
        schedule_points: 400,
    };
    let (controller, t_end) = transfer_controller(&g, R_GEO, 0.75, 3.0).unwrap();
    let p = NavigationProblem {
        exhaust_velocity: g.exhaust_velocity,
        duration_s: t_end,
        ..problem(t_end)
    };
    let nav = fly_navigation(&p, 11, &mut |t, x| Ok(controller.command(t, x))).unwrap();
    assert!(!nav.crashed);
    let run = nav.samples;
    let last = run.last().unwrap();
    let x_ref = controller.reference.state(last.t_s);
    let angle_deg = (last.truth[THETA] - x_ref[1]).to_degrees();
    let radius_km = (last.truth[0] - x_ref[0]) / 1e3;
    println!(
        "MEO->GEO on the EKF estimate: {:.1} days, final angle {angle_deg:.3} deg, radius {radius_km:.1} km from the reference",
        t_end / 86_400.0
    );
    // Followed: within a few degrees and a few hundred km of GEO's reference (the LQR on the
    // true state ends 1.7 deg off in the thesis, Fig 4-6).
    assert!(angle_deg.abs() < 5.0, "{angle_deg} deg");
    assert!(radius_km.abs() < 500.0, "{radius_km} km");
    // Never more than full thrust.
    for s in &run {
        assert!(s.thrust_n[0].hypot(s.thrust_n[1]) <= g.f_max * (1.0 + 1e-12));
    }
}
