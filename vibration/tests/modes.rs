//! Eigen-solve against the closed-form uniform chains, M-orthonormality, effective modal masses.

use proptest::prelude::*;
use vibration::closed_form;
use vibration::{Boundary, Chain, Modes};

/// Largest |(Phi^T M Phi - I)_ij| and largest |(Phi^T K Phi)_ij - w_j^2 delta_ij| / max w^2.
fn orthonormality_errors(chain: &Chain, modes: &Modes) -> (f64, f64) {
    let m = chain.mass_matrix();
    let k = chain.stiffness_matrix();
    let phi = &modes.shapes;
    let gm = phi.transpose() * &m * phi;
    let gk = phi.transpose() * &k * phi;
    let n = phi.ncols();
    let lmax = modes.eigenvalues_rad2_per_s2[n - 1];
    let (mut em, mut ek) = (0.0_f64, 0.0_f64);
    for i in 0..n {
        for j in 0..n {
            let id = if i == j { 1.0 } else { 0.0 };
            em = em.max((gm[(i, j)] - id).abs());
            let lam = if i == j { modes.eigenvalues_rad2_per_s2[i] } else { 0.0 };
            ek = ek.max((gk[(i, j)] - lam).abs() / lmax);
        }
    }
    (em, ek)
}

/// |cosine| between two vectors (1 = parallel).
fn abs_cosine(a: &[f64], b: &[f64]) -> f64 {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let na: f64 = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    let nb: f64 = b.iter().map(|x| x * x).sum::<f64>().sqrt();
    (dot / (na * nb)).abs()
}

#[test]
fn uniform_fixed_base_matches_closed_form_to_1e_10() {
    // Baseline wet stage 0.2175 kg, 2 SS304 wires (1.967e6 N/m); also a 100-stage chain.
    for &(n, m, k) in &[(1, 0.2175, 1.967e6), (10, 0.2175, 1.967e6), (100, 0.1, 3.9e6)] {
        let chain = Chain::uniform(n, m, k, Boundary::FixedBase).unwrap();
        let modes = chain.modes().unwrap();
        let exact = closed_form::fixed_free_rad_per_s(n, m, k);
        for (j, w) in exact.iter().enumerate() {
            let f = w / (2.0 * std::f64::consts::PI);
            let rel = (modes.frequencies_hz[j] - f).abs() / f;
            assert!(rel < 1e-10, "n={n} mode {j}: {} vs {f}, rel {rel:e}", modes.frequencies_hz[j]);
            let cos = abs_cosine(&modes.shape(j), &closed_form::fixed_free_shape(n, j + 1));
            assert!((1.0 - cos).abs() < 1e-10, "n={n} mode {j} shape cos {cos}");
        }
    }
}

#[test]
fn uniform_free_free_matches_closed_form_to_1e_10() {
    for &(n, m, k) in &[(2, 0.2175, 1.967e6), (10, 0.2175, 1.967e6), (60, 0.3, 5e5)] {
        let chain = Chain::uniform(n, m, k, Boundary::FreeFree).unwrap();
        let modes = chain.modes().unwrap();
        let exact = closed_form::free_free_rad_per_s(n, m, k);
        let lmax = modes.eigenvalues_rad2_per_s2[n - 1];
        // The rigid-body mode: w^2 zero to round-off of the largest eigenvalue.
        assert!(modes.eigenvalues_rad2_per_s2[0].abs() < 1e-10 * lmax);
        assert_eq!(modes.frequencies_hz[0], 0.0);
        for (j, w) in exact.iter().enumerate().skip(1) {
            let f = w / (2.0 * std::f64::consts::PI);
            let rel = (modes.frequencies_hz[j] - f).abs() / f;
            assert!(rel < 1e-10, "n={n} mode {j}: rel {rel:e}");
            let cos = abs_cosine(&modes.shape(j), &closed_form::free_free_shape(n, j));
            assert!((1.0 - cos).abs() < 1e-10, "n={n} mode {j} shape cos {cos}");
        }
    }
}

#[test]
fn two_body_bus_chain_matches_reduced_mass_formula() {
    // One stage on a free bus: w^2 = k (1/m_s + 1/m_b), the two-body oscillator.
    let (ms, mb, k) = (0.2175, 2.26, 1.967e6);
    let chain = Chain::uniform(1, ms, k, Boundary::BusAtEnd { bus_mass_kg: mb }).unwrap();
    let modes = chain.modes().unwrap();
    let f = (k * (1.0 / ms + 1.0 / mb)).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((modes.first_elastic_hz().unwrap() - f).abs() / f < 1e-12);
    // A single free stage has no elastic mode.
    let single = Chain::uniform(1, ms, k, Boundary::FreeFree).unwrap().modes().unwrap();
    assert_eq!(single.first_elastic_hz(), None);
}

#[test]
fn fixed_base_effective_masses_sum_to_total_and_free_rigid_mode_takes_all() {
    let chain =
        Chain::new(vec![0.2, 0.25, 0.1, 0.3], vec![2e6, 1e6, 4e6, 3e6], Boundary::FixedBase)
            .unwrap();
    let modes = chain.modes().unwrap();
    assert!((modes.effective_mass_fraction_sum() - 1.0).abs() < 1e-12);
    let total: f64 = modes.effective_mass_kg.iter().sum();
    assert!((total - 0.85).abs() < 1e-12);
    // The first mode of a stack on a rigid base carries most of the mass.
    assert!(modes.effective_mass_fraction[0] > 0.5);

    let free = Chain::uniform(5, 0.2, 1e6, Boundary::BusAtEnd { bus_mass_kg: 2.0 })
        .unwrap()
        .modes()
        .unwrap();
    assert!((free.effective_mass_fraction[0] - 1.0).abs() < 1e-12);
    for f in &free.effective_mass_fraction[1..] {
        assert!(f.abs() < 1e-12);
    }
}

fn boundary_strategy() -> impl Strategy<Value = Boundary> {
    prop_oneof![
        Just(Boundary::FixedBase),
        Just(Boundary::FreeFree),
        (0.5..5.0f64).prop_map(|m| Boundary::BusAtEnd { bus_mass_kg: m }),
    ]
}

proptest! {
    #[test]
    fn modes_are_m_orthonormal_and_k_diagonal_for_random_stacks(
        masses in prop::collection::vec(0.05..0.5f64, 1..30),
        k_scale in prop::collection::vec(0.5..4.0f64, 30),
        boundary in boundary_strategy(),
    ) {
        let k: Vec<f64> = k_scale[..masses.len()].iter().map(|s| s * 1e6).collect();
        let chain = Chain::new(masses, k, boundary).unwrap();
        let modes = chain.modes().unwrap();
        let (em, ek) = orthonormality_errors(&chain, &modes);
        prop_assert!(em < 1e-10, "Phi^T M Phi - I: {em:e}");
        prop_assert!(ek < 1e-10, "Phi^T K Phi - W: {ek:e}");
        prop_assert!((modes.effective_mass_fraction_sum() - 1.0).abs() < 1e-10);
        for w in modes.frequencies_hz.windows(2) {
            prop_assert!(w[0] <= w[1]);
        }
    }
}

#[test]
fn general_cholesky_solver_agrees_with_the_lumped_path() {
    let chain = Chain::new(
        vec![0.2, 0.25, 0.1, 0.3, 0.15],
        vec![2e6, 1e6, 4e6, 3e6, 1.5e6],
        Boundary::BusAtEnd { bus_mass_kg: 2.0 },
    )
    .unwrap();
    let modes = chain.modes().unwrap();
    let general =
        vibration::modes::solve_generalized(&chain.stiffness_matrix(), &chain.mass_matrix())
            .unwrap();
    let lmax = modes.eigenvalues_rad2_per_s2[5];
    for j in 0..6 {
        let d = general.eigenvalues[j] - modes.eigenvalues_rad2_per_s2[j];
        assert!(d.abs() < 1e-10 * lmax, "mode {j}");
        for r in 0..6 {
            assert!((general.vectors[(r, j)] - modes.shapes[(r, j)]).abs() < 1e-8, "mode {j}");
        }
    }
}
