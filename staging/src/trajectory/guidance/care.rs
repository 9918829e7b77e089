//! Continuous algebraic Riccati equation `A^T P + P A - P B R^-1 B^T P + Q = 0` (thesis eq 4.6).
//!
//! Solved through the stable invariant subspace of the Hamiltonian `[[A, -G], [-Q, -A^T]]`
//! (`G = B R^-1 B^T`), found with the determinant-scaled Newton iteration for the matrix sign
//! function, then polished by Newton-Kleinman steps (each a Lyapunov solve); the residual is
//! verified before the solution is returned.

use super::super::error::TrajectoryError;
use nalgebra::DMatrix;

/// A solved Riccati equation.
#[derive(Clone, Debug, PartialEq)]
pub struct CareSolution {
    /// Stabilising solution `P` (symmetric, positive semi-definite).
    pub p: DMatrix<f64>,
    /// Optimal gain `K = R^-1 B^T P` (thesis eq 4.5).
    pub k: DMatrix<f64>,
    /// Relative residual `||A^T P + P A - P G P + Q||_F / max(||Q||_F, ||A^T P||_F, ||P G P||_F)`.
    pub residual: f64,
}

/// Largest relative residual accepted.
pub const MAX_RESIDUAL: f64 = 1e-9;

fn residual(a: &DMatrix<f64>, g: &DMatrix<f64>, q: &DMatrix<f64>, p: &DMatrix<f64>) -> f64 {
    let atp = a.transpose() * p;
    let pgp = p * g * p;
    let res = &atp + atp.transpose() - &pgp + q;
    let scale = q.norm().max(atp.norm()).max(pgp.norm()).max(f64::MIN_POSITIVE);
    res.norm() / scale
}

/// Solves `Acl^T X + X Acl + C = 0` by the Kronecker form (small systems only).
fn lyapunov(acl: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = acl.nrows();
    let at = acl.transpose();
    let mut big = DMatrix::<f64>::zeros(n * n, n * n);
    // vec(At X + X Acl) = (I kron At + Acl^T kron I) vec(X), column-major vec.
    for j in 0..n {
        for i in 0..n {
            let row = j * n + i;
            for k in 0..n {
                big[(row, j * n + k)] += at[(i, k)];
                big[(row, k * n + i)] += acl[(k, j)];
            }
        }
    }
    let rhs = DMatrix::from_iterator(n * n, 1, c.iter().map(|v| -v));
    let x = big.lu().solve(&rhs)?;
    let x = DMatrix::from_column_slice(n, n, x.as_slice());
    Some(0.5 * (&x + x.transpose()))
}

/// Solves the CARE for `A` (n x n), `B` (n x m), `Q` (n x n, symmetric PSD), `R` (m x m, SPD).
///
/// # Errors
/// [`TrajectoryError::OutOfRange`] for mismatched shapes, [`TrajectoryError::Riccati`] when
/// `R` is singular, the Hamiltonian has eigenvalues on the imaginary axis (not stabilisable or
/// detectable), or the residual stays above [`MAX_RESIDUAL`].
pub fn solve_care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<CareSolution, TrajectoryError> {
    let n = a.nrows();
    let m = b.ncols();
    if a.ncols() != n || b.nrows() != n || q.shape() != (n, n) || r.shape() != (m, m) || n == 0 {
        return Err(TrajectoryError::invalid(
            "CARE matrix shapes (rows of A)",
            n as f64,
            "A n x n, B n x m, Q n x n, R m x m",
        ));
    }
    let r_inv =
        r.clone().try_inverse().ok_or(TrajectoryError::Riccati { reason: "R is singular" })?;
    let g = b * &r_inv * b.transpose();
    let mut h = DMatrix::<f64>::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(-&g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    // Matrix sign function by the scaled Newton iteration.
    let mut z = h;
    let mut converged = false;
    let mut last_change = f64::INFINITY;
    for _ in 0..100 {
        let det = z.determinant();
        let z_inv = z.clone().try_inverse().ok_or(TrajectoryError::Riccati {
            reason: "Hamiltonian singular (eigenvalue on the imaginary axis)",
        })?;
        let c =
            if det.is_finite() && det != 0.0 { det.abs().powf(1.0 / (2 * n) as f64) } else { 1.0 };
        let z_new = 0.5 * (&z / c + &z_inv * c);
        let change = (&z_new - &z).norm() / z_new.norm();
        z = z_new;
        // Converged, or stalled at rounding level (the Newton polish below finishes the job).
        if change < 1e-13 || (change < 1e-8 && change >= last_change) {
            converged = true;
            break;
        }
        last_change = change;
    }
    if !converged || z.iter().any(|v| !v.is_finite()) {
        return Err(TrajectoryError::Riccati { reason: "matrix sign iteration did not converge" });
    }
    // Stable subspace: (W + I) [I; P] = 0  =>  [W12; W22 + I] P = -[W11 + I; W21].
    let mut lhs = DMatrix::<f64>::zeros(2 * n, n);
    let mut rhs = DMatrix::<f64>::zeros(2 * n, n);
    for i in 0..n {
        for j in 0..n {
            lhs[(i, j)] = z[(i, n + j)];
            lhs[(n + i, j)] = z[(n + i, n + j)] + if i == j { 1.0 } else { 0.0 };
            rhs[(i, j)] = -(z[(i, j)] + if i == j { 1.0 } else { 0.0 });
            rhs[(n + i, j)] = -z[(n + i, j)];
        }
    }
    let svd = lhs.svd(true, true);
    let mut p = svd
        .solve(&rhs, 1e-14)
        .map_err(|_| TrajectoryError::Riccati { reason: "stable subspace solve failed" })?;
    p = 0.5 * (&p + p.transpose());
    // Newton-Kleinman polish from the (stabilising) sign-function solution.
    for _ in 0..6 {
        if residual(a, &g, q, &p) < 1e-14 {
            break;
        }
        let k = &r_inv * b.transpose() * &p;
        let acl = a - b * &k;
        let c = q + k.transpose() * r * &k;
        match lyapunov(&acl, &c) {
            Some(next) if next.iter().all(|v| v.is_finite()) => {
                if residual(a, &g, q, &next) <= residual(a, &g, q, &p) {
                    p = next;
                } else {
                    break;
                }
            }
            _ => break,
        }
    }
    let res = residual(a, &g, q, &p);
    if res.is_nan() || res >= MAX_RESIDUAL {
        return Err(TrajectoryError::Riccati { reason: "residual above 1e-9" });
    }
    let k = &r_inv * b.transpose() * &p;
    Ok(CareSolution { p, k, residual: res })
}
