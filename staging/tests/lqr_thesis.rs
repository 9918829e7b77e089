//! Thesis-literal LQR (thesis 4.2.1: eqs 4.7-4.8 as printed, fixed gain at the initial orbit)
//! against the exact-Jacobian, gain-scheduled LQR, on the thesis 4.2.3-4.2.4 scenarios: 4 kg,
//! 10x the minimum iEPS thrust (6.4 mN), Isp 1000 s, reference at 75 % of the maximum thrust,
//! three GEO orbits of hold.

use nalgebra::DMatrix;
use staging::trajectory::dynamics::{G0, MU_EARTH, R_EARTH, R_GEO};
use staging::trajectory::guidance::lqr::{
    GuidanceProblem, GuidanceResult, LqrModel, LqrWeights, fly_escape_with, fly_transfer_with,
    lqr_gain,
};
use staging::trajectory::guidance::thesis::{
    closed_loop_abscissa, thesis_gain, thesis_matrices, thesis_weights,
};

use staging::constants::HOUR;
const C: f64 = 1000.0 * G0;
const F_MAX: f64 = 6.4e-3;
const F_REF: f64 = 0.75 * F_MAX;

fn problem(r0: f64) -> GuidanceProblem {
    GuidanceProblem {
        mu: MU_EARTH,
        r0,
        m0: 4.0,
        f_max: F_MAX,
        exhaust_velocity: C,
        weights: LqrWeights::default(),
        schedule_points: 400,
    }
}

fn min_radius(res: &GuidanceResult) -> f64 {
    res.samples.iter().map(|s| s.1[0]).fold(f64::INFINITY, f64::min)
}

fn summary(name: &str, res: &GuidanceResult) {
    println!(
        "{name}: end {:.1} h, crashed {}, angle error {:.3} deg, radius error {:.1} km, \
         min r {:.0} km, final r {:.0} km, residual {:.1e}",
        res.t_end / HOUR,
        res.crashed,
        res.angle_error_deg,
        res.radius_error / 1e3,
        min_radius(res) / 1e3,
        res.final_state[0] / 1e3,
        res.max_riccati_residual.unwrap_or(f64::NAN)
    );
}

#[test]
fn matrices_are_eq_4_7_and_4_8_as_printed() {
    let r0 = 20_000e3;
    let (a, b) = thesis_matrices(MU_EARTH, r0, 4.0, F_REF, C);
    let n = (MU_EARTH / r0).sqrt() / r0;
    let mut a_expect = DMatrix::<f64>::zeros(5, 5);
    a_expect[(0, 2)] = 1.0;
    a_expect[(1, 3)] = 1.0 / r0;
    a_expect[(2, 3)] = 2.0 * n;
    a_expect[(3, 1)] = 3.0 * n;
    a_expect[(3, 2)] = -2.0 * n;
    a_expect[(3, 4)] = -F_REF / 16.0;
    assert_eq!(a, a_expect);
    let b_expect =
        DMatrix::from_row_slice(5, 2, &[0., 0., 0., 0., 0.25, 0., 0., 0.25, 0., -1.0 / C]);
    assert_eq!(b, b_expect);
}

/// Eq 4.6 for the thesis matrices at the MEO and LEO initial orbits and at GEO (escape):
/// the solver's relative residual < 1e-9, and the SI solution satisfies the unscaled equation
/// entry by entry to 1e-9 of the size of its terms.
#[test]
fn riccati_residual_for_thesis_matrices() {
    for (r0, f) in [(20_000e3, F_REF), (7000e3, F_REF), (R_GEO, 0.4205 * 0.64e-3)] {
        let w = LqrWeights::default();
        let g = thesis_gain(MU_EARTH, r0, 4.0, f, C, F_MAX, &w).unwrap();
        let (a, b) = thesis_matrices(MU_EARTH, r0, 4.0, f, C);
        let (q, r) = thesis_weights(&w, F_MAX);
        let p = &g.p;
        let r_inv = r.clone().try_inverse().unwrap();
        let terms = [a.transpose() * p, p * &a, -(p * &b * &r_inv * b.transpose() * p), q.clone()];
        let res = terms.iter().fold(DMatrix::<f64>::zeros(5, 5), |acc, t| acc + t);
        let mut worst: f64 = 0.0;
        for i in 0..5 {
            for j in 0..5 {
                let size: f64 = terms.iter().map(|t| t[(i, j)].abs()).sum();
                if size > 0.0 {
                    worst = worst.max(res[(i, j)].abs() / size);
                }
            }
        }
        // K = R^-1 B^T P in SI.
        let k = &r_inv * b.transpose() * p;
        let k_err = (0..2)
            .flat_map(|i| (0..5).map(move |j| (i, j)))
            .map(|(i, j)| (k[(i, j)] - g.k[i][j]).abs() / k[(i, j)].abs().max(1e-300))
            .filter(|e| e.is_finite())
            .fold(0.0, f64::max);
        println!(
            "r0 {:.0} km: solver residual {:.1e}, SI entry-wise residual {worst:.1e}, K mismatch {k_err:.1e}",
            r0 / 1e3,
            g.residual
        );
        assert!(g.residual < 1e-9);
        assert!(worst < 1e-9, "SI residual {worst}");
        assert!(k_err < 1e-9, "K {k_err}");
    }
}

/// The mechanism behind the thesis' LQR failure: the printed model's gain brakes when the
/// spacecraft is ahead of the reference (`K[F_theta][theta] > 0`), the exact Jacobian's thrusts
/// forward; closed on the true linearisation at the initial orbit, the thesis gain's loop grows
/// (positive abscissa), the exact gain's decays.
#[test]
fn thesis_gain_brakes_when_ahead_and_destabilises_the_true_loop() {
    let w = LqrWeights::default();
    for r0 in [20_000e3f64, 7000e3] {
        let n = (MU_EARTH / r0.powi(3)).sqrt();
        let thesis = thesis_gain(MU_EARTH, r0, 4.0, F_REF, C, F_MAX, &w).unwrap();
        let exact = lqr_gain(MU_EARTH, r0, 4.0, F_REF, C, F_MAX, &w).unwrap();
        let s_thesis = closed_loop_abscissa(&thesis.k, MU_EARTH, r0, 4.0, F_REF, C);
        let s_exact = closed_loop_abscissa(&exact.k, MU_EARTH, r0, 4.0, F_REF, C);
        println!(
            "r0 {:.0} km: K[F_theta][theta] thesis {:+.4} N/rad, exact {:+.4} N/rad; \
             closed-loop abscissa / n: thesis {:+.4}, exact {:+.4}",
            r0 / 1e3,
            thesis.k[1][1],
            exact.k[1][1],
            s_thesis / n,
            s_exact / n
        );
        assert!(thesis.k[1][1] > 0.0 && exact.k[1][1] < 0.0);
        assert!(s_thesis > 0.01 * n, "thesis loop not unstable at r0 {r0}: {s_thesis}");
        assert!(s_exact < -0.01 * n, "exact loop not stable at r0 {r0}: {s_exact}");
    }
}

/// Thesis 4.2.3 LEO->GEO: "the LQR feedback control drives the spacecraft inward towards Earth
/// causing it to crash into the surface ... the angular thrust goes negative". Reproduced by the
/// thesis-literal LQR; the exact-Jacobian, scheduled LQR reaches GEO.
#[test]
fn leo_to_geo_thesis_model_falls_inward_and_crashes() {
    let p = problem(7000e3);
    let thesis = fly_transfer_with(LqrModel::Thesis, &p, R_GEO, 0.75, 3.0).unwrap();
    let exact = fly_transfer_with(LqrModel::ExactJacobian, &p, R_GEO, 0.75, 3.0).unwrap();
    summary("LEO->GEO thesis", &thesis);
    summary("LEO->GEO exact", &exact);
    let braking =
        thesis.samples.iter().filter(|s| s.2[1] < 0.0).map(|s| s.0).fold(f64::NAN, f64::min);
    println!("thesis: first negative angular thrust at {:.1} h", braking / HOUR);
    assert!(thesis.crashed);
    assert!((thesis.final_state[0] - R_EARTH).abs() < 1.0);
    assert!(thesis.final_reference[0] > p.r0, "the reference kept climbing");
    assert!(braking.is_finite() && braking < thesis.t_end);
    assert!(thesis.max_riccati_residual.is_some_and(|r| r < 1e-9));
    assert!(!exact.crashed && (exact.final_state[0] / R_GEO - 1.0).abs() < 1e-2);
}

/// Thesis 4.2.3 MEO->GEO: the thesis reports the spacecraft following the reference and a final
/// angular difference of 1.7 deg. With the same Bryson weights as the exact variant, the
/// thesis-literal LQR does **not** reproduce that: the loop is unstable at MEO too (see the
/// abscissa test) and the spacecraft falls inward from the reference. The exact variant ends at
/// ~0.02 deg. What we get is pinned here.
#[test]
fn meo_to_geo_thesis_model_with_default_weights() {
    let p = problem(20_000e3);
    let thesis = fly_transfer_with(LqrModel::Thesis, &p, R_GEO, 0.75, 3.0).unwrap();
    let exact = fly_transfer_with(LqrModel::ExactJacobian, &p, R_GEO, 0.75, 3.0).unwrap();
    summary("MEO->GEO thesis", &thesis);
    summary("MEO->GEO exact", &exact);
    assert!(thesis.max_riccati_residual.is_some_and(|r| r < 1e-9));
    assert!(thesis.radius_error < -1000e3, "did not fall inward: {}", thesis.radius_error);
    assert!(exact.angle_error_deg.abs() < 0.2 && exact.radius_error.abs() < 10e3);
}

/// The thesis' Q and R are unpublished, and the thesis-literal MEO outcome depends on them
/// discontinuously (a weight sweep finds tracking islands between divergent runs). Two weight
/// sets from such a sweep — **not** derived from the thesis — land within 20 % of its 1.7 deg
/// while LEO crashes with the same weights; a neighbouring set (v scale 45 m/s) diverges. This
/// shows the thesis number is a property of its (unknown) weights, not of the model alone.
#[test]
fn meo_final_angle_depends_on_the_unpublished_weights() {
    let sets =
        [(100e3, 57.3f64, 20.0, true), (100e3, 30.0, 30.0, true), (100e3, 30.0, 45.0, false)];
    for (r_s, th_deg, v_s, tracks) in sets {
        let w = LqrWeights { r: r_s, theta: th_deg.to_radians(), v_r: v_s, v_theta: v_s };
        let meo = fly_transfer_with(
            LqrModel::Thesis,
            &GuidanceProblem { weights: w, ..problem(20_000e3) },
            R_GEO,
            0.75,
            3.0,
        )
        .unwrap();
        let leo = fly_transfer_with(
            LqrModel::Thesis,
            &GuidanceProblem { weights: w, ..problem(7000e3) },
            R_GEO,
            0.75,
            3.0,
        )
        .unwrap();
        summary(&format!("MEO thesis, scales {:.0} km {th_deg} deg {v_s} m/s", r_s / 1e3), &meo);
        assert!(leo.crashed);
        if tracks {
            assert!(meo.radius_error.abs() < 100e3);
            assert!((meo.angle_error_deg.abs() / 1.7 - 1.0).abs() < 0.2, "{}", meo.angle_error_deg);
        } else {
            assert!(meo.radius_error.abs() > 100e3);
        }
    }
}

/// Thesis 4.2.4 escape from GEO with the reduced reference (C = 0.4205, minimum thrust): the
/// thesis' LQR follows the reference. Both variants do: at GEO with the minimum thrust the thesis
/// gain still brakes when ahead, but its loop on the true linearisation is weakly stable.
#[test]
fn escape_with_reduced_reference_both_models() {
    let p = GuidanceProblem { r0: R_GEO, f_max: 0.64e-3, ..problem(R_GEO) };
    let f = 0.4205 * 0.64e-3;
    let g = thesis_gain(MU_EARTH, R_GEO, 4.0, f, C, 0.64e-3, &p.weights).unwrap();
    let n = (MU_EARTH / R_GEO.powi(3)).sqrt();
    let s = closed_loop_abscissa(&g.k, MU_EARTH, R_GEO, 4.0, f, C);
    println!(
        "escape: thesis gain at GEO, K[F_theta][theta] {:+.3e} N/rad, abscissa / n {:+.4}",
        g.k[1][1],
        s / n
    );
    // Still brakes when ahead, but the loop on the true linearisation is (weakly) stable here.
    assert!(g.k[1][1] > 0.0 && s < 0.0);
    for model in [LqrModel::Thesis, LqrModel::ExactJacobian] {
        let res = fly_escape_with(model, &p, 0.4205).unwrap();
        summary(&format!("escape {model:?}"), &res);
        println!(
            "  relative radius error {:.2e}, escaped {}",
            res.radius_error / res.final_reference[0],
            res.escaped
        );
        assert!(!res.crashed);
        assert!(res.max_riccati_residual.is_some_and(|r| r < 1e-9));
        let f_peak = res.samples.iter().map(|s| s.2[0].hypot(s.2[1])).fold(0.0, f64::max);
        assert!(f_peak <= 0.64e-3 * (1.0 + 1e-12));
    }
}

/// Weight sweep behind the sensitivity statement (run with `--ignored --nocapture`): Bryson
/// scales on a log grid, both models, MEO and LEO; prints how many weight sets track MEO, land
/// within 20 % of the thesis' 1.7 deg, and crash from LEO.
#[test]
#[ignore = "sweep, ~1 min; prints counts"]
fn weight_sweep() {
    let rs = [1e3, 3e3, 10e3, 30e3, 100e3, 300e3, 1e6, 3e6, 1e7];
    let ths = [0.1f64, 0.3, 1.0, 3.0, 10.0, 30.0, 57.3];
    let vs = [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0];
    for model in [LqrModel::Thesis, LqrModel::ExactJacobian] {
        let (mut n, mut tracks, mut near, mut crash, mut both) = (0, 0, 0, 0, 0);
        for &r in &rs {
            for &th in &ths {
                for &v in &vs {
                    let w = LqrWeights { r, theta: th.to_radians(), v_r: v, v_theta: v };
                    let fly = |r0: f64| {
                        let p = GuidanceProblem { weights: w, schedule_points: 100, ..problem(r0) };
                        fly_transfer_with(model, &p, R_GEO, 0.75, 3.0)
                    };
                    let (Ok(meo), Ok(leo)) = (fly(20_000e3), fly(7000e3)) else { continue };
                    n += 1;
                    let t = !meo.crashed && meo.radius_error.abs() < 100e3;
                    let close = t && (meo.angle_error_deg.abs() / 1.7 - 1.0).abs() < 0.2;
                    tracks += usize::from(t);
                    near += usize::from(close);
                    crash += usize::from(leo.crashed);
                    both += usize::from(close && leo.crashed);
                }
            }
        }
        println!(
            "{model:?}: {n} weight sets solved; MEO tracks {tracks}; MEO within 20 % of 1.7 deg \
             {near}; LEO crashes {crash}; both {both}"
        );
    }
}
