//! LQR guidance (thesis 4.2-4.10): Riccati residual, known closed-form Riccati solutions, and the
//! closed-loop MEO->GEO, LEO->GEO and escape runs of thesis 4.2.3-4.2.4.

use nalgebra::DMatrix;
use staging::trajectory::dynamics::{G0, MU_EARTH, R_EARTH, R_GEO};
use staging::trajectory::guidance::care::solve_care;
use staging::trajectory::guidance::lqr::{
    GuidanceProblem, LqrWeights, fly_escape, fly_transfer, linearise, lqr_gain,
};

use staging::constants::HOUR;

#[test]
fn care_matches_closed_forms() {
    // Scalar: A = a, B = 1, Q = q, R = r  =>  P = r (a + sqrt(a^2 + q / r)).
    let (a, q, r) = (0.3, 2.0, 0.5);
    let s = solve_care(
        &DMatrix::from_element(1, 1, a),
        &DMatrix::from_element(1, 1, 1.0),
        &DMatrix::from_element(1, 1, q),
        &DMatrix::from_element(1, 1, r),
    )
    .unwrap();
    let p = r * (a + (a * a + q / r).sqrt());
    assert!((s.p[(0, 0)] / p - 1.0).abs() < 1e-12, "{} vs {p}", s.p[(0, 0)]);
    // Double integrator, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]].
    let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let s = solve_care(&a, &b, &DMatrix::identity(2, 2), &DMatrix::identity(1, 1)).unwrap();
    let r3 = 3f64.sqrt();
    for (i, j, v) in [(0, 0, r3), (0, 1, 1.0), (1, 0, 1.0), (1, 1, r3)] {
        assert!((s.p[(i, j)] - v).abs() < 1e-12, "P[{i},{j}] = {}", s.p[(i, j)]);
    }
    assert!(s.residual < 1e-9);
}

/// The orbital LQR problem: residual < 1e-9 and a stable closed loop.
#[test]
fn orbital_lqr_residual_and_closed_loop_stability() {
    for r in [7000e3, 20_000e3, R_GEO, 4e8] {
        let g = lqr_gain(MU_EARTH, r, 4.0, 4.8e-3, 1000.0 * G0, 6.4e-3, &LqrWeights::default())
            .unwrap();
        assert!(g.residual < 1e-9, "residual {} at r {r}", g.residual);
        let (a, b) = linearise(MU_EARTH, r, 4.0, 4.8e-3, 1000.0 * G0);
        // The four tracked orbital states (the mass is a parameter).
        let k = DMatrix::from_fn(2, 4, |i, j| g.k[i][j]);
        let acl = a.view((0, 0), (4, 4)) - b.view((0, 0), (4, 2)) * k;
        let eig = acl.complex_eigenvalues();
        assert!(eig.iter().all(|e| e.re < 0.0), "unstable closed loop at r {r}: {eig}");
    }
}

fn ten_x_minimum() -> GuidanceProblem {
    GuidanceProblem::thesis_transfer()
}

/// Thesis 4.2.3 MEO->GEO: 4 kg, 10x the minimum thrust, reference at 75 % of it, three GEO orbits
/// of hold; the thesis reports a final angular difference of ~1.7 deg. Our gain-scheduled LQR on
/// the exact Jacobian (Bryson weights, see `LqrWeights::default`) ends at ~0.02 deg: the thesis
/// value is not reproduced (its Q, R are unpublished and its printed A matrix is not the
/// linearisation of its dynamics); the test pins that ours is at least as good. The thesis-literal
/// variant (printed eq 4.7, fixed gain) is in `lqr_thesis.rs`.
#[test]
fn meo_to_geo_closed_loop() {
    let res = fly_transfer(&ten_x_minimum(), R_GEO, 0.75, 3.0).unwrap();
    println!(
        "MEO->GEO: end {:.1} h, final angle error {:.3} deg, radius error {:.1} km, residual {:.1e}",
        res.t_end / HOUR,
        res.angle_error_deg,
        res.radius_error / 1e3,
        res.max_riccati_residual.unwrap_or(f64::NAN)
    );
    assert!(!res.crashed);
    assert!(res.max_riccati_residual.is_some_and(|r| r < 1e-9));
    assert!(res.radius_error.abs() < 10e3, "{}", res.radius_error);
    assert!(res.angle_error_deg.abs() < 0.2, "{}", res.angle_error_deg);
}

/// Thesis 4.2.3 LEO->GEO: the thesis' LQR fails (the spacecraft falls inward). With the exact
/// Jacobian and gains scheduled along the reference, saturated at the maximum thrust, our LQR does
/// **not** fail: it reaches GEO; the test pins our outcome. The thesis' failure is reproduced by
/// the thesis-literal variant (printed eq 4.7, fixed gain at r0) in `lqr_thesis.rs`, which shows
/// why: the printed model brakes when the spacecraft is ahead, which lowers the orbit.
#[test]
fn leo_to_geo_closed_loop() {
    let p = GuidanceProblem { r0: 7000e3, ..ten_x_minimum() };
    let res = fly_transfer(&p, R_GEO, 0.75, 3.0).unwrap();
    let min_r = res.samples.iter().map(|s| s.1[0]).fold(f64::INFINITY, f64::min);
    println!(
        "LEO->GEO: end {:.1} h, crashed {}, min r {:.0} km, final r {:.0} km vs ref {:.0} km",
        res.t_end / HOUR,
        res.crashed,
        min_r / 1e3,
        res.final_state[0] / 1e3,
        res.final_reference[0] / 1e3
    );
    assert!(!res.crashed && min_r > R_EARTH);
    assert!((res.final_state[0] / R_GEO - 1.0).abs() < 1e-2);
    assert!(res.max_riccati_residual.is_some_and(|r| r < 1e-9));
}

/// Thesis 4.2.4: escape from GEO with the reduced reference (C from 4.46-4.51): the spacecraft
/// follows the reference.
#[test]
fn escape_with_reduced_reference_follows_it() {
    let p = GuidanceProblem { r0: R_GEO, f_max: 0.64e-3, ..ten_x_minimum() };
    let res = fly_escape(&p, 0.4205).unwrap();
    println!(
        "escape: end {:.1} h, angle error {:.3} deg, radius error {:.1} km ({:.2e} rel)",
        res.t_end / HOUR,
        res.angle_error_deg,
        res.radius_error / 1e3,
        res.radius_error / res.final_reference[0]
    );
    assert!(res.escaped || res.t_end > 10_000.0 * HOUR);
    assert!((res.radius_error / res.final_reference[0]).abs() < 1e-6);
    assert!(res.angle_error_deg.abs() < 1e-3);
    // Early on the controller is stressed (the reference starts with v_r != 0) and saturates.
    let f_max = res.samples.iter().map(|s| s.2[0].hypot(s.2[1])).fold(0.0, f64::max);
    assert!(f_max <= 0.64e-3 * (1.0 + 1e-12));
}

#[test]
fn gain_solves_along_the_transfer_and_escape() {
    for (r, f) in
        [(20_000e3, 4.8e-3), (R_GEO, 0.0), (R_GEO, 4.8e-3), (1e8, 0.64e-3), (1e9, 0.64e-3)]
    {
        let g = lqr_gain(MU_EARTH, r, 4.0, f, 1000.0 * G0, 6.4e-3, &LqrWeights::default());
        match g {
            Ok(g) => assert!(g.residual < 1e-9, "r {r} f {f}: residual {}", g.residual),
            Err(e) => panic!("r {r} f {f}: {e}"),
        }
    }
}
