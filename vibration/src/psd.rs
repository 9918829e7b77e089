//! Launch acceleration power spectral densities: a breakpoint table in g^2/Hz with straight
//! lines between breakpoints on log-log axes (constant dB/octave), the GEVS qualification profile,
//! and exact band integrals (Grms).
//!
//! PSD values are in g^2/Hz (g = standard gravity), the unit launch-environment tables use;
//! frequencies in Hz.

use crate::error::VibrationError;

/// Standard gravity, m/s^2 (1 g): a PSD in g^2/Hz times G0^2 is in (m/s^2)^2/Hz.
pub use units::G0;

/// An acceleration spectral density defined on `[first breakpoint, last breakpoint]` and zero
/// outside.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Psd {
    frequencies_hz: Vec<f64>,
    values_g2_per_hz: Vec<f64>,
}

impl Psd {
    /// From `(frequency Hz, PSD g^2/Hz)` breakpoints: at least two, frequencies strictly
    /// increasing and > 0, values > 0, all finite.
    pub fn new(points: &[(f64, f64)]) -> Result<Self, VibrationError> {
        if points.len() < 2 {
            return Err(VibrationError::PsdTable {
                row: points.len(),
                reason: "a PSD needs at least two breakpoints",
            });
        }
        for (row, &(f, v)) in points.iter().enumerate() {
            if !(f.is_finite() && f > 0.0) {
                return Err(VibrationError::PsdTable {
                    row,
                    reason: "frequency must be finite and > 0 Hz",
                });
            }
            if !(v.is_finite() && v > 0.0) {
                return Err(VibrationError::PsdTable {
                    row,
                    reason: "PSD value must be finite and > 0 g^2/Hz",
                });
            }
            if row > 0 && f <= points[row - 1].0 {
                return Err(VibrationError::PsdTable {
                    row,
                    reason: "frequencies must be strictly increasing",
                });
            }
        }
        Ok(Self {
            frequencies_hz: points.iter().map(|p| p.0).collect(),
            values_g2_per_hz: points.iter().map(|p| p.1).collect(),
        })
    }

    /// GEVS (GSFC-STD-7000) generalised random-vibration qualification profile for components:
    /// 20 Hz 0.026 g^2/Hz, +6 dB/oct to 50 Hz, 0.16 g^2/Hz to 800 Hz, -6 dB/oct to 2000 Hz
    /// 0.026 g^2/Hz; 14.1 Grms overall.
    pub fn gevs_qualification() -> Self {
        Self {
            frequencies_hz: vec![20.0, 50.0, 800.0, 2000.0],
            values_g2_per_hz: vec![0.026, 0.16, 0.16, 0.026],
        }
    }

    /// A flat (white) PSD of `g2_per_hz` between `f_lo_hz` and `f_hi_hz`.
    pub fn flat(f_lo_hz: f64, f_hi_hz: f64, g2_per_hz: f64) -> Result<Self, VibrationError> {
        Self::new(&[(f_lo_hz, g2_per_hz), (f_hi_hz, g2_per_hz)])
    }

    /// Breakpoints `(Hz, g^2/Hz)`.
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.frequencies_hz.iter().copied().zip(self.values_g2_per_hz.iter().copied()).collect()
    }

    /// Breakpoint frequencies, Hz.
    pub fn frequencies_hz(&self) -> &[f64] {
        &self.frequencies_hz
    }

    /// Lowest and highest frequency of the table, Hz.
    pub fn band_hz(&self) -> (f64, f64) {
        (self.frequencies_hz[0], self.frequencies_hz[self.frequencies_hz.len() - 1])
    }

    /// Log-log slope `b` of segment `i` (`PSD ~ f^b`); in dB/octave it is `10 log10(2) b`.
    pub fn segment_exponent(&self, i: usize) -> f64 {
        let (f1, f2) = (self.frequencies_hz[i], self.frequencies_hz[i + 1]);
        let (p1, p2) = (self.values_g2_per_hz[i], self.values_g2_per_hz[i + 1]);
        (p2 / p1).ln() / (f2 / f1).ln()
    }

    /// Slope of segment `i` in dB/octave.
    pub fn segment_db_per_octave(&self, i: usize) -> f64 {
        10.0 * 2f64.log10() * self.segment_exponent(i)
    }

    /// PSD at `f_hz`, g^2/Hz: log-log interpolation, 0 outside the table.
    pub fn at(&self, f_hz: f64) -> f64 {
        let f = &self.frequencies_hz;
        if !(f_hz >= f[0] && f_hz <= f[f.len() - 1]) {
            return 0.0;
        }
        let i = f.partition_point(|&x| x <= f_hz).clamp(1, f.len() - 1) - 1;
        self.values_g2_per_hz[i] * (f_hz / f[i]).powf(self.segment_exponent(i))
    }

    /// Mean square acceleration `int PSD df` over the table, g^2: each power-law segment
    /// integrated exactly, `p1 f1 ((f2/f1)^(b+1) - 1) / (b+1)` (or `p1 f1 ln(f2/f1)` for b = -1).
    pub fn mean_square_g2(&self) -> f64 {
        (0..self.frequencies_hz.len() - 1)
            .map(|i| {
                let (f1, f2) = (self.frequencies_hz[i], self.frequencies_hz[i + 1]);
                let p1 = self.values_g2_per_hz[i];
                let b1 = self.segment_exponent(i) + 1.0;
                let r = f2 / f1;
                if b1.abs() < 1e-12 { p1 * f1 * r.ln() } else { p1 * f1 * (r.powf(b1) - 1.0) / b1 }
            })
            .sum()
    }

    /// Overall root-mean-square acceleration, g (Grms).
    pub fn grms(&self) -> f64 {
        self.mean_square_g2().sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gevs_profile_is_14_1_grms_with_6_db_per_octave_ramps() {
        let p = Psd::gevs_qualification();
        // GEVS quotes 14.1 Grms (3 significant figures).
        assert!((p.grms() - 14.1).abs() < 0.05, "{}", p.grms());
        assert!((p.segment_db_per_octave(0) - 6.0).abs() < 0.1);
        assert!((p.segment_db_per_octave(2) + 6.0).abs() < 0.1);
        assert_eq!(p.segment_db_per_octave(1), 0.0);
    }

    #[test]
    fn exact_integral_matches_quadrature_of_interpolant() {
        let p = Psd::gevs_qualification();
        // Trapezoid on a fine log grid of the interpolated PSD.
        let n = 200_000;
        let (lo, hi) = p.band_hz();
        let mut sum = 0.0;
        let mut prev = (lo, p.at(lo));
        for i in 1..=n {
            let f = lo * (hi / lo).powf(i as f64 / n as f64);
            let cur = (f.min(hi), p.at(f.min(hi)));
            sum += 0.5 * (prev.1 + cur.1) * (cur.0 - prev.0);
            prev = cur;
        }
        assert!((sum - p.mean_square_g2()).abs() / sum < 1e-8);
        // A flat PSD: S (f2 - f1).
        let flat = Psd::flat(10.0, 110.0, 0.04).unwrap();
        assert!((flat.mean_square_g2() - 4.0).abs() < 1e-12);
    }

    #[test]
    fn interpolation_hits_breakpoints_and_is_zero_outside() {
        let p = Psd::gevs_qualification();
        assert!((p.at(50.0) - 0.16).abs() < 1e-15);
        assert!((p.at(2000.0) - 0.026).abs() < 1e-15);
        assert_eq!(p.at(19.9), 0.0);
        assert_eq!(p.at(2000.1), 0.0);
        assert!((p.at(400.0) - 0.16).abs() < 1e-15);
    }

    #[test]
    fn bad_tables_are_errors_naming_the_row() {
        assert!(matches!(
            Psd::new(&[(20.0, 0.1), (10.0, 0.1)]),
            Err(VibrationError::PsdTable { row: 1, .. })
        ));
        assert!(Psd::new(&[(20.0, 0.1)]).is_err());
        assert!(Psd::new(&[(20.0, -0.1), (30.0, 0.1)]).is_err());
    }
}
