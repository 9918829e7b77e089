//! Miles' equation: RMS response of a lightly damped single-degree-of-freedom oscillator on a
//! base with a PSD that is flat around its natural frequency,
//! `Grms = sqrt(pi/2 f_n Q PSD(f_n))` (Miles 1954).
//!
//! It is the exact RMS of the pseudo-acceleration `w_n^2 z` (z = relative displacement, so the
//! spring force over the mass) for a white input; the absolute acceleration's RMS is larger by
//! `sqrt(1 + 1/Q^2)`.

use std::f64::consts::PI;

use crate::error::VibrationError;
use crate::interface::positive;
use crate::psd::Psd;

/// Accepted quality factors `Q = 1/(2 zeta)`.
pub const Q_RANGE: (f64, f64) = (1.0, 1000.0);

/// Check a quality factor is finite and within [`Q_RANGE`].
pub fn validate_quality_factor(q: f64) -> Result<(), VibrationError> {
    if q.is_finite() && (Q_RANGE.0..=Q_RANGE.1).contains(&q) {
        Ok(())
    } else {
        Err(VibrationError::OutOfRange(units::OutOfRange::new(
            "quality factor Q",
            q,
            "1..=1000 (Q = 1/(2 damping ratio))",
        )))
    }
}

/// Quality factor from a viscous damping ratio, `Q = 1/(2 zeta)`.
pub fn quality_factor_from_damping(damping_ratio: f64) -> f64 {
    0.5 / damping_ratio
}

/// Miles' RMS response, g, for natural frequency `f_n_hz`, quality factor `q` and input PSD
/// `psd_g2_per_hz` at `f_n`.
pub fn miles_grms(f_n_hz: f64, q: f64, psd_g2_per_hz: f64) -> f64 {
    (0.5 * PI * f_n_hz * q * psd_g2_per_hz).sqrt()
}

/// Miles' RMS response, g, of a mode at `f_n_hz` on `psd` (PSD read at `f_n`).
pub fn miles_grms_on(psd: &Psd, f_n_hz: f64, q: f64) -> Result<f64, VibrationError> {
    positive("natural frequency (Hz)", f_n_hz)?;
    validate_quality_factor(q)?;
    Ok(miles_grms(f_n_hz, q, psd.at(f_n_hz)))
}
