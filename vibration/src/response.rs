//! Random-vibration response of a stack on a rigid, shaking spacecraft by modal superposition
//! (all modes, modal damping, full complex sum so closely spaced modes combine correctly).
//!
//! Relative displacement `z = x - 1 u_b` obeys `M z'' + C z' + K z = -M 1 a_b`. In modal
//! coordinates `z = Phi q`, `q_j = -Gamma_j H_j(w) a_b` with
//! `H_j = 1 / (w_j^2 - w^2 + 2 i zeta w_j w)` and `Gamma_j = phi_j^T M 1`. Outputs per unit base
//! acceleration:
//! - absolute acceleration of stage n: `T_n = 1 + w^2 sum_j phi_nj Gamma_j H_j`;
//! - wire (spring) force of interface i: `F_i = -g0 k_i sum_j (phi_upper,j - phi_lower,j) Gamma_j H_j`
//!   (N per g).
//!
//! Response PSDs are `|T|^2 S_in`; RMS values integrate them over the input band with 4-point
//! Gauss-Legendre on log-spaced panels no wider than a quarter of a modal half-power bandwidth.

use nalgebra::Complex;

use crate::chain::{Boundary, Chain};
use crate::error::VibrationError;
use crate::miles::validate_quality_factor;
use crate::modes::Modes;
use crate::psd::{G0, Psd};

/// Transfer functions of a fixed-base chain from base acceleration to stage accelerations and
/// interface forces.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct BaseExcitation {
    omega: Vec<f64>,
    damping_ratio: f64,
    /// `phi_nj Gamma_j`, per stage n (rows) and mode j (columns), dimensionless.
    accel_coef: Vec<Vec<f64>>,
    /// `-g0 k_i (phi_upper,j - phi_lower,j) Gamma_j`, per interface i and mode j, N s^2 per g.
    force_coef: Vec<Vec<f64>>,
}

/// RMS responses to a PSD.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RmsResponse {
    /// Input RMS over the integration band, g (the PSD's Grms).
    pub input_grms: f64,
    /// Absolute acceleration RMS of each stage (from the base outwards), g.
    pub stage_acceleration_grms: Vec<f64>,
    /// Wire-force RMS of each interface (interface i below stage i), N.
    pub interface_force_rms_n: Vec<f64>,
}

const GL4_NODES: [f64; 4] = [
    -0.861_136_311_594_052_6,
    -0.339_981_043_584_856_3,
    0.339_981_043_584_856_3,
    0.861_136_311_594_052_6,
];
const GL4_WEIGHTS: [f64; 4] = [
    0.347_854_845_137_453_8,
    0.652_145_154_862_546_1,
    0.652_145_154_862_546_1,
    0.347_854_845_137_453_8,
];

impl BaseExcitation {
    /// Build the transfer functions of a fixed-base chain with modal quality factor `q`
    /// (`zeta = 1/(2Q)`, the same in every mode).
    pub fn new(chain: &Chain, modes: &Modes, q: f64) -> Result<Self, VibrationError> {
        if chain.boundary() != Boundary::FixedBase {
            return Err(VibrationError::NeedsFixedBase {
                analysis: "base-excitation random response",
                boundary: chain.boundary().label(),
            });
        }
        validate_quality_factor(q)?;
        let n = chain.dof_count();
        let omega: Vec<f64> =
            modes.eigenvalues_rad2_per_s2.iter().map(|l| l.max(0.0).sqrt()).collect();
        let gamma = &modes.participation_kg_sqrt;
        let phi = &modes.shapes;
        let accel_coef = (0..n).map(|r| (0..n).map(|j| phi[(r, j)] * gamma[j]).collect()).collect();
        let force_coef = chain
            .springs()
            .iter()
            .map(|s| {
                (0..n)
                    .map(|j| {
                        let lower = s.lower_dof.map_or(0.0, |l| phi[(l, j)]);
                        -G0 * s.stiffness_n_per_m * (phi[(s.upper_dof, j)] - lower) * gamma[j]
                    })
                    .collect()
            })
            .collect();
        Ok(Self { omega, damping_ratio: 0.5 / q, accel_coef, force_coef })
    }

    /// Modal damping ratio `zeta`.
    pub fn damping_ratio(&self) -> f64 {
        self.damping_ratio
    }

    fn modal_h(&self, f_hz: f64) -> Vec<Complex<f64>> {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        self.omega
            .iter()
            .map(|&wj| Complex::new(wj * wj - w * w, 2.0 * self.damping_ratio * wj * w).inv())
            .collect()
    }

    /// `|T_n(f)|^2`: absolute-acceleration transmissibility squared of every stage at `f_hz`
    /// (multiply by the input PSD for the stage's acceleration PSD, g^2/Hz).
    pub fn acceleration_gain2(&self, f_hz: f64) -> Vec<f64> {
        let h = self.modal_h(f_hz);
        self.accel_coef.iter().map(|c| accel_gain2(c, &h, f_hz)).collect()
    }

    /// `|F_i(f)|^2`: wire force per g of base acceleration, squared, N^2/g^2, for every
    /// interface (multiply by the input PSD for the force PSD, N^2/Hz).
    pub fn force_gain2(&self, f_hz: f64) -> Vec<f64> {
        let h = self.modal_h(f_hz);
        self.force_coef.iter().map(|c| force_gain2(c, &h)).collect()
    }

    /// RMS stage accelerations and interface forces on `psd`.
    pub fn rms(&self, psd: &Psd) -> RmsResponse {
        let n_acc = self.accel_coef.len();
        let n_f = self.force_coef.len();
        let mut acc = vec![0.0; n_acc];
        let mut force = vec![0.0; n_f];
        let mut input = 0.0;
        let ratio_max = 1.0 + self.damping_ratio / 2.0;
        let f = psd.frequencies_hz();
        for seg in f.windows(2) {
            let (f1, f2) = (seg[0], seg[1]);
            let panels = ((f2 / f1).ln() / ratio_max.ln()).ceil().max(1.0) as usize;
            let step = (f2 / f1).powf(1.0 / panels as f64);
            let mut a = f1;
            for p in 0..panels {
                let b = if p + 1 == panels { f2 } else { a * step };
                let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
                for (x, w) in GL4_NODES.iter().zip(GL4_WEIGHTS) {
                    let fq = mid + half * x;
                    let s = psd.at(fq) * w * half;
                    input += s;
                    let h = self.modal_h(fq);
                    for (o, c) in acc.iter_mut().zip(&self.accel_coef) {
                        *o += accel_gain2(c, &h, fq) * s;
                    }
                    for (o, c) in force.iter_mut().zip(&self.force_coef) {
                        *o += force_gain2(c, &h) * s;
                    }
                }
                a = b;
            }
        }
        RmsResponse {
            input_grms: input.sqrt(),
            stage_acceleration_grms: acc.into_iter().map(f64::sqrt).collect(),
            interface_force_rms_n: force.into_iter().map(f64::sqrt).collect(),
        }
    }
}

/// `|1 + w^2 sum_j c_j H_j|^2` at `f_hz`.
fn accel_gain2(coef: &[f64], h: &[Complex<f64>], f_hz: f64) -> f64 {
    let w2 = (2.0 * std::f64::consts::PI * f_hz).powi(2);
    let s: Complex<f64> = coef.iter().zip(h).map(|(a, hj)| hj * *a).sum();
    (Complex::new(1.0, 0.0) + s * w2).norm_sqr()
}

/// `|sum_j c_j H_j|^2`.
fn force_gain2(coef: &[f64], h: &[Complex<f64>]) -> f64 {
    coef.iter().zip(h).map(|(a, hj)| hj * *a).sum::<Complex<f64>>().norm_sqr()
}
