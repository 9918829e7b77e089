//! Model predictive control (thesis 4.2.1, eqs 4.11-4.22): one horizon's answer against an
//! independent solution (the finite-horizon Riccati recursion when the thrust cone is inactive,
//! the KKT conditions when it is active), and the closed-loop MEO->GEO, LEO->GEO and escape runs
//! of thesis 4.2.3-4.2.4 (Figs 4-8, 4-9, 4-14, 4-15).

use nalgebra::{SMatrix, SVector};
use staging::constants::HOUR;
use staging::trajectory::dynamics::R_GEO;
use staging::trajectory::guidance::lqr::GuidanceProblem;
use staging::trajectory::guidance::mpc::{
    HorizonProblem, HorizonSolver, MpcResult, MpcSettings, SolveStats, fly_escape_mpc,
    fly_transfer_mpc, transfer_mpc,
};

fn ten_x_minimum() -> GuidanceProblem {
    GuidanceProblem::thesis_transfer()
}

/// A MEO->GEO horizon problem 30 h into the transfer, the spacecraft 50 km high, 0.05 deg
/// ahead and 2 m/s slow of the reference.
fn horizon_problem() -> HorizonProblem {
    let p = ten_x_minimum();
    let (ctl, _) = transfer_mpc(&p, R_GEO, 0.75, 3.0, MpcSettings::half_orbit()).unwrap();
    let t = 30.0 * HOUR;
    let x = ctl.reference.state(t);
    let y = [x[0] + 50e3, x[1] + 0.05f64.to_radians(), x[2], x[3] - 2.0, 3.9];
    ctl.problem(t, &y)
}

type M4 = SMatrix<f64, 4, 4>;
type M2 = SMatrix<f64, 2, 2>;
type M42 = SMatrix<f64, 4, 2>;

/// The finite-horizon LQR of the same cost (eq 4.14 with no cone): `P_N = Q`,
/// `P_n = Q + A^T P_{n+1} (A - B K_n)`, `K_n = (R + B^T P_{n+1} B)^-1 B^T P_{n+1} A`, and the
/// controls `u_n = -K_n x_n` along the rollout.
fn riccati_controls(h: &HorizonProblem) -> Vec<[f64; 2]> {
    let q = M4::from_diagonal(&SVector::from(h.q));
    let r = M2::identity() * h.r;
    let (a, b): (M4, M42) = (h.ad, h.bd);
    let n = h.nodes();
    let mut p = q;
    let mut k = vec![SMatrix::<f64, 2, 4>::zeros(); n];
    for i in (0..n).rev() {
        let s = r + b.transpose() * p * b;
        k[i] = s.try_inverse().unwrap() * b.transpose() * p * a;
        p = q + a.transpose() * p * (a - b * k[i]);
    }
    let mut x = SVector::<f64, 4>::from(h.x0);
    k.iter()
        .map(|k| {
            let u = -k * x;
            x = a * x + b * u;
            [u[0], u[1]]
        })
        .collect()
}

#[test]
fn an_unconstrained_horizon_is_the_finite_horizon_riccati_solution() {
    let mut h = horizon_problem();
    // A thrust limit far above what the error asks for: the cone is inactive on every node.
    h.f_max *= 1e3;
    let sol = HorizonSolver::default().solve(&h, 0.0).unwrap();
    let dp = riccati_controls(&h);
    let scale = dp.iter().map(|u| u[0].hypot(u[1])).fold(0.0, f64::max);
    assert!(scale > 1e-5, "the error asks for thrust: {scale} N");
    for (k, (u, v)) in sol.u.iter().zip(&dp).enumerate() {
        for j in 0..2 {
            assert!(
                (u[j] - v[j]).abs() < 1e-6 * scale,
                "node {k} component {j}: conic {} vs Riccati {}",
                u[j],
                v[j]
            );
        }
    }
    // The solver's states are the rollout of its controls (the dynamics constraints hold).
    let x = h.rollout(&sol.u);
    for (a, b) in sol.x.iter().zip(&x) {
        for i in 0..4 {
            assert!((a[i] - b[i]).abs() <= 1e-6 * b[i].abs().max(1.0 / h.q[i].sqrt()));
        }
    }
}

/// With the cone active the answer satisfies the KKT conditions of eqs 4.14-4.16, worked out
/// from the primal solution alone: costates `lambda_N = 2 Q x_N`, `lambda_n = 2 Q x_n + A^T
/// lambda_{n+1}`; at each node `g_n = 2 R u_n + B^T lambda_{n+1}` is zero where `|u0 + u| < F_max`
/// and `-mu_n (u0 + u) / |u0 + u|` with `mu_n >= 0` where the limit is reached.
#[test]
fn a_constrained_horizon_satisfies_the_kkt_conditions() {
    let mut h = horizon_problem();
    // A large error: the first nodes saturate.
    h.x0 = [60e3, 0.05f64.to_radians(), 1.0, -3.0];
    let sol = HorizonSolver::default().solve(&h, 0.0).unwrap();
    let x = h.rollout(&sol.u);
    let q = M4::from_diagonal(&SVector::from(h.q));
    let n = h.nodes();
    let mut lambda = vec![SVector::<f64, 4>::zeros(); n + 1];
    lambda[n] = 2.0 * q * SVector::from(x[n - 1]);
    for k in (1..n).rev() {
        lambda[k] = 2.0 * q * SVector::from(x[k - 1]) + h.ad.transpose() * lambda[k + 1];
    }
    // The gradients of the cost in u; their largest is the scale of the conditions.
    let nodes: Vec<_> = (0..n)
        .map(|k| {
            let u = SVector::<f64, 2>::from(sol.u[k]);
            let w = SVector::<f64, 2>::from(h.u0[k]) + u;
            (w, 2.0 * h.r * u + h.bd.transpose() * lambda[k + 1])
        })
        .collect();
    let g_scale = nodes.iter().map(|(_, g)| g.norm()).fold(0.0, f64::max);
    let (mut active, mut free) = (0, 0);
    for (k, (w, g)) in nodes.iter().enumerate() {
        let margin = 1.0 - w.norm() / h.f_max;
        assert!(margin > -1e-7, "node {k}: |u| = {} F_max", w.norm() / h.f_max);
        if margin < 1e-6 {
            active += 1;
            let dir = w / w.norm();
            let mu = -g.dot(&dir);
            let perp = g + mu * dir;
            assert!(mu >= -1e-6 * g_scale, "node {k}: multiplier {mu}");
            // The direction on the limit circle is the least accurate part of an interior-point
            // answer (measured: 7e-5 of the gradient at the default tolerances).
            assert!(perp.norm() < 1e-3 * g.norm(), "node {k}: tangential gradient {}", perp.norm());
        } else {
            free += 1;
            assert!(g.norm() < 1e-5 * g_scale, "node {k}: gradient {} off the limit", g.norm());
        }
    }
    assert!(active >= 1 && free >= 1, "{active} nodes at the limit, {free} inside it");
    // And no feasible perturbation of the answer costs less.
    let base = h.cost(&x, &sol.u);
    for k in 0..n {
        for (j, d) in [(0, 1e-7), (0, -1e-7), (1, 1e-7), (1, -1e-7)] {
            let mut u = sol.u.clone();
            u[k][j] += d;
            let w = [h.u0[k][0] + u[k][0], h.u0[k][1] + u[k][1]];
            if w[0].hypot(w[1]) > h.f_max {
                continue;
            }
            let c = h.cost(&h.rollout(&u), &u);
            assert!(c >= base * (1.0 - 1e-9), "node {k}: {c} < {base}");
        }
    }
}

fn report(name: &str, res: &MpcResult) -> SolveStats {
    let s = SolveStats::of(&res.solves).unwrap();
    println!(
        "{name}: end {:.1} h, angle error {:.4} deg, radius error {:.2} km, crashed {}; {} solves, median {:.2} ms, p99 {:.2} ms, {:.1} iterations, max |u| {:.9} F_max, mean {:.3}",
        res.run.t_end / HOUR,
        res.run.angle_error_deg,
        res.run.radius_error / 1e3,
        res.run.crashed,
        s.solves,
        1e3 * s.median_s,
        1e3 * s.p99_s,
        s.mean_iterations,
        s.max_thrust_fraction,
        s.mean_thrust_fraction
    );
    // Eq 4.16 on every step, as the solver returned it (no clipping).
    for r in &res.solves {
        assert!(
            r.thrust_fraction <= 1.0 + 1e-6,
            "|u| = {} F_max at {} s",
            r.thrust_fraction,
            r.t_s
        );
    }
    s
}

/// Thesis 4.2.3 MEO->GEO (Figs 4-8, 4-9) with the thesis' horizons (half a period in transfer,
/// a fifth at GEO) and the LQR's Bryson weights: it follows, ending -0.45 deg from the reference
/// (thesis: 0.048 deg; our scheduled LQR: 0.02 deg). The fifth-of-a-period hold horizon is what
/// leaves the angle: it sees 4.8 h ahead, too short to pay for the orbit change that closes an
/// along-track error (eq 4.14 has no terminal cost). With one GEO period it ends -0.035 deg.
#[test]
fn meo_to_geo_mpc_follows() {
    let p = ten_x_minimum();
    let res = fly_transfer_mpc(&p, R_GEO, 0.75, 3.0, MpcSettings::half_orbit()).unwrap();
    report("MEO->GEO", &res);
    assert!(!res.run.crashed);
    assert!(res.run.radius_error.abs() < 10e3, "{}", res.run.radius_error);
    assert!((-0.6..-0.3).contains(&res.run.angle_error_deg), "{}", res.run.angle_error_deg);
    let one_orbit = MpcSettings { arrived_horizon_orbits: 1.0, ..MpcSettings::half_orbit() };
    let res = fly_transfer_mpc(&p, R_GEO, 0.75, 3.0, one_orbit).unwrap();
    report("MEO->GEO, one-period hold horizon", &res);
    assert!(res.run.angle_error_deg.abs() < 0.048, "{}", res.run.angle_error_deg);
}

/// Thesis 4.2.3 LEO->GEO (Figs 4-14, 4-15): with a four-period horizon the MPC follows (thesis:
/// 0.20 deg at the end; ours -0.41 deg) and keeps a positive angular thrust through the transfer,
/// where the thesis' LQR brakes and falls inward.
#[test]
fn leo_to_geo_mpc_follows() {
    let p = GuidanceProblem { r0: 7000e3, ..ten_x_minimum() };
    let res = fly_transfer_mpc(&p, R_GEO, 0.75, 3.0, MpcSettings::four_orbits()).unwrap();
    report("LEO->GEO", &res);
    assert!(!res.run.crashed);
    assert!(res.run.radius_error.abs() < 10e3, "{}", res.run.radius_error);
    assert!(res.run.angle_error_deg.abs() < 1.0, "{}", res.run.angle_error_deg);
    let arrival = res.run.samples.iter().find(|s| s.1[0] >= R_GEO).map_or(f64::INFINITY, |s| s.0);
    let min_f_theta = res
        .run
        .samples
        .iter()
        .filter(|s| s.0 < arrival)
        .map(|s| s.2[1])
        .fold(f64::INFINITY, f64::min);
    assert!(min_f_theta > 0.0, "smallest angular thrust in transfer {min_f_theta} N");
}

/// Thesis 4.2.4's escape along the reduced reference (C = 0.4205 for the baseline), under MPC
/// with a half-period horizon: it stays on the reference (radius within 0.2 %) to the reference's
/// escape time (the LQR: 1e-6; the half-period horizon without terminal cost is looser).
#[test]
fn escape_mpc_follows_the_reduced_reference() {
    let p = GuidanceProblem { r0: R_GEO, f_max: 0.64e-3, ..ten_x_minimum() };
    let res = fly_escape_mpc(&p, 0.4205, MpcSettings::half_orbit()).unwrap();
    report("escape", &res);
    assert!(!res.run.crashed);
    // It runs to the reference's escape time (eq 4.47), where the LQR run ends too.
    assert!(res.run.escaped || res.run.t_end > 10_000.0 * HOUR, "{} h", res.run.t_end / HOUR);
    let rel = res.run.radius_error / res.run.final_reference[0];
    assert!(rel.abs() < 2e-3, "radius off by {rel}");
}
