//! Natural frequencies, mass-normalised mode shapes and effective modal masses of a chain: the
//! generalised symmetric eigenproblem `K phi = w^2 M phi` (thesis Fig 2-5 plots its first root).
//!
//! Solved by Cholesky reduction `M = L L^T`, `A = L^-1 K L^-T`, a symmetric eigen-decomposition
//! `A y = w^2 y`, and back-substitution `phi = L^-T y`, so `phi^T M phi = I` and
//! `phi^T K phi = diag(w^2)`. For the chain's lumped (diagonal) mass matrix `L = diag(sqrt m)`, so
//! the reduction is a scaling; [`solve_generalized`] handles a general `M`.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use crate::chain::{Boundary, Chain};
use crate::error::VibrationError;

/// Eigenvalues `w^2`, rad^2/s^2 (ascending), and the matching `M`-orthonormal eigenvectors (columns).
#[derive(Debug, Clone, PartialEq)]
pub struct GeneralizedEigen {
    /// `w^2`, rad^2/s^2, ascending.
    pub eigenvalues: Vec<f64>,
    /// Columns `phi_j`, kg^-1/2, with `phi^T M phi = I`; each column's largest component positive.
    pub vectors: DMatrix<f64>,
}

/// Solve `K phi = lambda M phi` for symmetric `K` and symmetric positive-definite `M`.
pub fn solve_generalized(
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
) -> Result<GeneralizedEigen, VibrationError> {
    let l = m.clone().cholesky().ok_or(VibrationError::MassNotPositiveDefinite)?.unpack();
    let b = l.solve_lower_triangular(k).ok_or(VibrationError::MassNotPositiveDefinite)?;
    let a =
        l.solve_lower_triangular(&b.transpose()).ok_or(VibrationError::MassNotPositiveDefinite)?;
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let n = order.len();
    let mut y = DMatrix::zeros(n, n);
    let mut eigenvalues = Vec::with_capacity(n);
    for (col, &i) in order.iter().enumerate() {
        y.set_column(col, &eig.eigenvectors.column(i));
        eigenvalues.push(eig.eigenvalues[i]);
    }
    let mut vectors =
        l.transpose().solve_upper_triangular(&y).ok_or(VibrationError::MassNotPositiveDefinite)?;
    for mut c in vectors.column_iter_mut() {
        let imax = c.iamax();
        if c[imax] < 0.0 {
            c.neg_mut();
        }
    }
    Ok(GeneralizedEigen { eigenvalues, vectors })
}

/// [`solve_generalized`] for a lumped (diagonal) mass matrix `M = diag(m)`: the Cholesky factor
/// is `diag(sqrt m)`, so the reduction and back-substitution are row/column scalings.
fn solve_lumped(k: &DMatrix<f64>, masses_kg: &[f64]) -> GeneralizedEigen {
    let inv_sqrt: Vec<f64> = masses_kg.iter().map(|m| 1.0 / m.sqrt()).collect();
    let n = masses_kg.len();
    let a = DMatrix::from_fn(n, n, |i, j| k[(i, j)] * inv_sqrt[i] * inv_sqrt[j]);
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let mut vectors = DMatrix::zeros(n, n);
    let mut eigenvalues = Vec::with_capacity(n);
    for (col, &src) in order.iter().enumerate() {
        for r in 0..n {
            vectors[(r, col)] = eig.eigenvectors[(r, src)] * inv_sqrt[r];
        }
        eigenvalues.push(eig.eigenvalues[src]);
    }
    for mut c in vectors.column_iter_mut() {
        let imax = c.iamax();
        if c[imax] < 0.0 {
            c.neg_mut();
        }
    }
    GeneralizedEigen { eigenvalues, vectors }
}

/// The modal model of a chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// Boundary condition the modes belong to.
    pub boundary: Boundary,
    /// `w^2` of every mode, rad^2/s^2, ascending (rigid-body modes come out as round-off, ~0).
    pub eigenvalues_rad2_per_s2: Vec<f64>,
    /// Natural frequencies, Hz, ascending; the rigid-body modes are reported as exactly 0.
    pub frequencies_hz: Vec<f64>,
    /// Mass-normalised mode shapes (columns, kg^-1/2), one row per degree of freedom.
    pub shapes: DMatrix<f64>,
    /// Participation factors for uniform axial base motion `Gamma_j = phi_j^T M 1`, kg^1/2.
    pub participation_kg_sqrt: Vec<f64>,
    /// Effective modal masses `Gamma_j^2`, kg; they sum to the total moving mass.
    pub effective_mass_kg: Vec<f64>,
    /// Effective modal masses as fractions of the total moving mass (sum = 1).
    pub effective_mass_fraction: Vec<f64>,
    /// Number of rigid-body (zero-frequency) modes at the start of the lists.
    pub rigid_body_modes: usize,
}

#[cfg(feature = "serde")]
impl serde::Serialize for Modes {
    /// Every field, the mode shapes as one list per mode (mass-normalised, kg^-1/2), and the
    /// sum of the effective mass fractions.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct as _;
        let mut m = s.serialize_struct("Modes", 9)?;
        m.serialize_field("boundary", &self.boundary)?;
        m.serialize_field("rigid_body_modes", &self.rigid_body_modes)?;
        m.serialize_field("frequencies_hz", &self.frequencies_hz)?;
        m.serialize_field("eigenvalues_rad2_per_s2", &self.eigenvalues_rad2_per_s2)?;
        m.serialize_field("effective_mass_kg", &self.effective_mass_kg)?;
        m.serialize_field("effective_mass_fraction", &self.effective_mass_fraction)?;
        m.serialize_field("effective_mass_fraction_sum", &self.effective_mass_fraction_sum())?;
        m.serialize_field("participation_kg_sqrt", &self.participation_kg_sqrt)?;
        let shapes: Vec<Vec<f64>> = (0..self.len()).map(|j| self.shape(j)).collect();
        m.serialize_field("mode_shapes_kg_minus_half", &shapes)?;
        m.end()
    }
}

impl Modes {
    /// Solve the chain's eigenproblem.
    pub fn of(chain: &Chain) -> Result<Self, VibrationError> {
        let m = chain.mass_matrix();
        let eig = solve_lumped(&chain.stiffness_matrix(), &chain.dof_masses_kg());
        let rigid = chain.boundary().rigid_body_modes();
        let frequencies_hz = eig
            .eigenvalues
            .iter()
            .enumerate()
            .map(
                |(j, &l)| {
                    if j < rigid { 0.0 } else { l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI) }
                },
            )
            .collect();
        let ones = DVector::from_element(chain.dof_count(), 1.0);
        let m_r = &m * ones;
        let participation: Vec<f64> = eig.vectors.column_iter().map(|phi| phi.dot(&m_r)).collect();
        let effective: Vec<f64> = participation.iter().map(|g| g * g).collect();
        let total = chain.total_mass_kg();
        Ok(Self {
            boundary: chain.boundary(),
            eigenvalues_rad2_per_s2: eig.eigenvalues,
            frequencies_hz,
            shapes: eig.vectors,
            participation_kg_sqrt: participation,
            effective_mass_fraction: effective.iter().map(|e| e / total).collect(),
            effective_mass_kg: effective,
            rigid_body_modes: rigid,
        })
    }

    /// Number of modes (= degrees of freedom).
    pub fn len(&self) -> usize {
        self.frequencies_hz.len()
    }

    /// `true` if there are no modes (never, for a validated chain).
    pub fn is_empty(&self) -> bool {
        self.frequencies_hz.is_empty()
    }

    /// Frequency of the first elastic (non-rigid-body) mode, Hz; `None` when the chain has no
    /// elastic mode (a single free stage).
    pub fn first_elastic_hz(&self) -> Option<f64> {
        self.frequencies_hz.get(self.rigid_body_modes).copied()
    }

    /// Mode shape `j` (mass-normalised, kg^-1/2), one entry per degree of freedom.
    pub fn shape(&self, j: usize) -> Vec<f64> {
        self.shapes.column(j).iter().copied().collect()
    }

    /// Sum of the effective modal mass fractions (1 by completeness of the modes).
    pub fn effective_mass_fraction_sum(&self) -> f64 {
        self.effective_mass_fraction.iter().sum()
    }
}

impl Chain {
    /// The chain's modal model (see [`Modes::of`]).
    pub fn modes(&self) -> Result<Modes, VibrationError> {
        Modes::of(self)
    }
}
