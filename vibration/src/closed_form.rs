//! Closed-form modes of uniform chains (n equal masses `m`, equal springs `k`): the test oracle
//! for the numerical eigen-solve.
//!
//! The chain's equation `k (x_{i-1} - 2 x_i + x_{i+1}) = -w^2 m x_i` has solutions
//! `x_i ~ sin/cos(i theta)` with `w = 2 sqrt(k/m) sin(theta/2)`; the end conditions fix `theta`:
//! - fixed-free (stack on a rigid base, free tip): `theta_j = (2j - 1) pi / (2n + 1)`, j = 1..n;
//! - free-free: `theta_j = j pi / n`, j = 0..n-1 (j = 0 the rigid-body mode).

use std::f64::consts::PI;

/// Angular frequencies `w_j`, rad/s, of a uniform fixed-free chain, ascending.
pub fn fixed_free_rad_per_s(n: usize, mass_kg: f64, stiffness_n_per_m: f64) -> Vec<f64> {
    let w0 = (stiffness_n_per_m / mass_kg).sqrt();
    (1..=n)
        .map(|j| 2.0 * w0 * ((2 * j - 1) as f64 * PI / (2.0 * (2 * n + 1) as f64)).sin())
        .collect()
}

/// Mode shape `j` (1-based) of the uniform fixed-free chain, unnormalised:
/// `x_i = sin(i theta_j)`, i = 1..n counted from the base.
pub fn fixed_free_shape(n: usize, j: usize) -> Vec<f64> {
    let theta = (2 * j - 1) as f64 * PI / (2 * n + 1) as f64;
    (1..=n).map(|i| (i as f64 * theta).sin()).collect()
}

/// Angular frequencies `w_j`, rad/s, of a uniform free-free chain, ascending (first is 0).
pub fn free_free_rad_per_s(n: usize, mass_kg: f64, stiffness_n_per_m: f64) -> Vec<f64> {
    let w0 = (stiffness_n_per_m / mass_kg).sqrt();
    (0..n).map(|j| 2.0 * w0 * (j as f64 * PI / (2.0 * n as f64)).sin()).collect()
}

/// Mode shape `j` (0-based) of the uniform free-free chain, unnormalised:
/// `x_i = cos((i - 1/2) theta_j)`, i = 1..n.
pub fn free_free_shape(n: usize, j: usize) -> Vec<f64> {
    let theta = j as f64 * PI / n as f64;
    (1..=n).map(|i| ((i as f64 - 0.5) * theta).cos()).collect()
}
