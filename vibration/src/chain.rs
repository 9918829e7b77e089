//! The stage stack as a lumped spring-mass chain (thesis section 2.1.2): one mass per stage,
//! one spring per stage interface (thesis eq 2.3), and an explicit boundary condition.
//!
//! Stages are numbered from the spacecraft outwards: stage 0 sits on the bus, stage `N-1` is the
//! outermost (the first to fire and be ejected). Interface `i` joins stage `i` to what is below
//! it (the bus or stage `i-1`).

use nalgebra::DMatrix;

use crate::error::VibrationError;
use crate::interface::{Interface, StiffnessBound, positive};

/// How the stack is held.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Boundary {
    /// Stack on a rigid spacecraft: interface 0 is grounded (the thesis' worst case, where the
    /// wires absorb the whole launch load). Degrees of freedom: the stages.
    FixedBase,
    /// The stack alone, free in space: interface 0 joins nothing. Degrees of freedom: the stages;
    /// one rigid-body mode.
    FreeFree,
    /// The stack on a bus of finite mass, the whole free: interface 0 joins stage 0 to the bus.
    /// Degrees of freedom: the bus (index 0), then the stages; one rigid-body mode.
    BusAtEnd {
        /// Mass of the spacecraft bus, kg.
        bus_mass_kg: f64,
    },
}

impl Boundary {
    /// Short lowercase label for tables and JSON: `fixed`, `free`, `bus`.
    pub fn label(&self) -> &'static str {
        match self {
            Boundary::FixedBase => "fixed",
            Boundary::FreeFree => "free",
            Boundary::BusAtEnd { .. } => "bus",
        }
    }

    /// Number of zero-frequency rigid-body modes of a connected chain with this boundary.
    pub fn rigid_body_modes(&self) -> usize {
        match self {
            Boundary::FixedBase => 0,
            Boundary::FreeFree | Boundary::BusAtEnd { .. } => 1,
        }
    }
}

/// One active spring of the chain.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Spring {
    /// Stage index of the interface (the stage on its outer side).
    pub stage: usize,
    /// Degree of freedom on the inner side, `None` when grounded (fixed base).
    pub lower_dof: Option<usize>,
    /// Degree of freedom on the outer side.
    pub upper_dof: usize,
    /// Stiffness, N/m.
    pub stiffness_n_per_m: f64,
}

/// A validated spring-mass chain.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Chain {
    stage_masses_kg: Vec<f64>,
    interface_stiffness_n_per_m: Vec<f64>,
    boundary: Boundary,
}

/// Most stages a chain may have (keeps dense eigen-solves bounded).
pub const MAX_STAGES: usize = 2000;

impl Chain {
    /// Build a chain from per-stage masses (kg) and per-stage interface stiffnesses (N/m), both
    /// listed from the bus outwards. With [`Boundary::FreeFree`] interface 0 is unused but must
    /// still be given (and positive) so every stage is described the same way.
    pub fn new(
        stage_masses_kg: Vec<f64>,
        interface_stiffness_n_per_m: Vec<f64>,
        boundary: Boundary,
    ) -> Result<Self, VibrationError> {
        let n = stage_masses_kg.len();
        if !(1..=MAX_STAGES).contains(&n) {
            return Err(VibrationError::OutOfRange(units::OutOfRange::new(
                "number of stages",
                n as f64,
                "1..=2000",
            )));
        }
        if interface_stiffness_n_per_m.len() != n {
            return Err(VibrationError::LengthMismatch {
                name: "interface stiffnesses",
                len: interface_stiffness_n_per_m.len(),
                expected: n,
            });
        }
        for &m in &stage_masses_kg {
            positive("stage mass (kg)", m)?;
        }
        for &k in &interface_stiffness_n_per_m {
            positive("interface stiffness (N/m)", k)?;
        }
        if let Boundary::BusAtEnd { bus_mass_kg } = boundary {
            positive("bus mass (kg)", bus_mass_kg)?;
        }
        Ok(Self { stage_masses_kg, interface_stiffness_n_per_m, boundary })
    }

    /// `n` identical stages of mass `stage_mass_kg` joined by identical interfaces of stiffness
    /// `stiffness_n_per_m`.
    pub fn uniform(
        n: usize,
        stage_mass_kg: f64,
        stiffness_n_per_m: f64,
        boundary: Boundary,
    ) -> Result<Self, VibrationError> {
        if !(1..=MAX_STAGES).contains(&n) {
            return Err(VibrationError::OutOfRange(units::OutOfRange::new(
                "number of stages",
                n as f64,
                "1..=2000",
            )));
        }
        Self::new(vec![stage_mass_kg; n], vec![stiffness_n_per_m; n], boundary)
    }

    /// Stages of the given masses (kg, from the bus outwards), every interface built from
    /// `interface` with the chosen linear stiffness bound.
    pub fn with_interface(
        stage_masses_kg: Vec<f64>,
        interface: &Interface,
        bound: StiffnessBound,
        boundary: Boundary,
    ) -> Result<Self, VibrationError> {
        interface.validate()?;
        let k = interface.stiffness_n_per_m(bound);
        let n = stage_masses_kg.len();
        Self::new(stage_masses_kg, vec![k; n], boundary)
    }

    /// Stage masses from the bus outwards, kg.
    pub fn stage_masses_kg(&self) -> &[f64] {
        &self.stage_masses_kg
    }

    /// Interface stiffnesses from the bus outwards, N/m.
    pub fn interface_stiffness_n_per_m(&self) -> &[f64] {
        &self.interface_stiffness_n_per_m
    }

    /// The boundary condition.
    pub fn boundary(&self) -> Boundary {
        self.boundary
    }

    /// Number of stages.
    pub fn stages(&self) -> usize {
        self.stage_masses_kg.len()
    }

    /// Number of degrees of freedom (stages, plus the bus for [`Boundary::BusAtEnd`]).
    pub fn dof_count(&self) -> usize {
        self.stages() + usize::from(matches!(self.boundary, Boundary::BusAtEnd { .. }))
    }

    /// Degree-of-freedom index of stage `stage`.
    pub fn stage_dof(&self, stage: usize) -> usize {
        stage + usize::from(matches!(self.boundary, Boundary::BusAtEnd { .. }))
    }

    /// Lumped masses per degree of freedom, kg.
    pub fn dof_masses_kg(&self) -> Vec<f64> {
        match self.boundary {
            Boundary::BusAtEnd { bus_mass_kg } => {
                std::iter::once(bus_mass_kg).chain(self.stage_masses_kg.iter().copied()).collect()
            }
            _ => self.stage_masses_kg.clone(),
        }
    }

    /// Total moving mass, kg (the sum of the effective modal masses for base excitation).
    pub fn total_mass_kg(&self) -> f64 {
        self.dof_masses_kg().iter().sum()
    }

    /// The springs that act with this boundary condition, inner interface first.
    pub fn springs(&self) -> Vec<Spring> {
        let k = &self.interface_stiffness_n_per_m;
        match self.boundary {
            Boundary::FixedBase => (0..self.stages())
                .map(|s| Spring {
                    stage: s,
                    lower_dof: s.checked_sub(1),
                    upper_dof: s,
                    stiffness_n_per_m: k[s],
                })
                .collect(),
            Boundary::FreeFree => (1..self.stages())
                .map(|s| Spring {
                    stage: s,
                    lower_dof: Some(s - 1),
                    upper_dof: s,
                    stiffness_n_per_m: k[s],
                })
                .collect(),
            Boundary::BusAtEnd { .. } => (0..self.stages())
                .map(|s| Spring {
                    stage: s,
                    lower_dof: Some(s),
                    upper_dof: s + 1,
                    stiffness_n_per_m: k[s],
                })
                .collect(),
        }
    }

    /// Lumped (diagonal) mass matrix `M`, kg.
    pub fn mass_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_diagonal(&nalgebra::DVector::from_vec(self.dof_masses_kg()))
    }

    /// Stiffness matrix `K`, N/m: each spring adds `k [[1, -1], [-1, 1]]` between its two
    /// degrees of freedom, or `k` on the diagonal when grounded.
    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        let n = self.dof_count();
        let mut kmat = DMatrix::zeros(n, n);
        for s in self.springs() {
            let (u, k) = (s.upper_dof, s.stiffness_n_per_m);
            kmat[(u, u)] += k;
            if let Some(l) = s.lower_dof {
                kmat[(l, l)] += k;
                kmat[(l, u)] -= k;
                kmat[(u, l)] -= k;
            }
        }
        kmat
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assembly_of_two_stages_fixed_base() {
        let c = Chain::new(vec![1.0, 2.0], vec![10.0, 20.0], Boundary::FixedBase).unwrap();
        let k = c.stiffness_matrix();
        assert_eq!(k[(0, 0)], 30.0);
        assert_eq!(k[(0, 1)], -20.0);
        assert_eq!(k[(1, 1)], 20.0);
        assert_eq!(c.mass_matrix()[(1, 1)], 2.0);
    }

    #[test]
    fn free_systems_have_singular_stiffness_rows_summing_to_zero() {
        for b in [Boundary::FreeFree, Boundary::BusAtEnd { bus_mass_kg: 3.0 }] {
            let c = Chain::uniform(5, 0.2, 1e6, b).unwrap();
            let k = c.stiffness_matrix();
            for r in 0..c.dof_count() {
                assert!(k.row(r).sum().abs() < 1e-9, "{b:?} row {r}");
            }
        }
        let c = Chain::uniform(5, 0.2, 1e6, Boundary::BusAtEnd { bus_mass_kg: 3.0 }).unwrap();
        assert_eq!(c.dof_count(), 6);
        assert!((c.total_mass_kg() - 4.0).abs() < 1e-12);
    }

    #[test]
    fn invalid_chains_are_rejected() {
        assert!(Chain::new(vec![], vec![], Boundary::FixedBase).is_err());
        assert!(matches!(
            Chain::new(vec![1.0, 1.0], vec![1.0], Boundary::FixedBase),
            Err(VibrationError::LengthMismatch { len: 1, expected: 2, .. })
        ));
        assert!(Chain::new(vec![f64::NAN], vec![1.0], Boundary::FixedBase).is_err());
        assert!(Chain::uniform(2, 1.0, 1.0, Boundary::BusAtEnd { bus_mass_kg: 0.0 }).is_err());
    }
}
