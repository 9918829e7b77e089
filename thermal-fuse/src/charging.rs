//! Charging the ultracapacitor from the spacecraft bus (thesis section 2.4.1, Fig 2-13: 4.4 V
//! after just over 19 min at ~0.05 W average bus power).
//!
//! The charger delivers `efficiency x P_bus` at the capacitor terminals, limited to a maximum
//! current; the terminal current `I` satisfies `ESR I^2 + V_c I = P` and the ideal capacitance
//! obeys `C dV_c/dt = I - V_c / R_leak`. The charge time is the quadrature
//! `t = integral C dV_c / (I(V_c) - V_c / R_leak)` (composite Simpson over the voltage).
//!
//! Note: an ideal 4 F capacitor charged from 0 to 4.4 V stores 38.7 J, which at 0.05 W takes
//! 12.9 min; the thesis's 19 min at 0.05 W imply about 57 J from the bus (an end-to-end charger
//! efficiency near 0.68, or a partial pre-charge and a lower average power). The `efficiency`
//! field is where that is stated.

use crate::design::Capacitor;
use crate::error::{FuseError, non_negative, positive};

/// The bus-side charger.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ChargeSource {
    /// Power drawn from the bus while charging, W.
    pub bus_power_w: f64,
    /// Largest charging current, A (`None` = power limited only).
    pub current_limit_a: Option<f64>,
    /// Fraction of the bus power delivered to the capacitor terminals, (0, 1].
    pub efficiency: f64,
}

/// Result of [`charge`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ChargeResult {
    /// Time to charge, s.
    pub time_s: f64,
    /// Energy drawn from the bus, J.
    pub bus_energy_j: f64,
    /// Energy added to the capacitor, `C (V1^2 - V0^2) / 2`, J.
    pub stored_energy_j: f64,
    /// Dissipated in the ESR, J.
    pub esr_loss_j: f64,
    /// Dissipated in the leakage resistance, J.
    pub leakage_loss_j: f64,
    /// Lost in the charger, `(1 - efficiency) x bus energy`, J.
    pub charger_loss_j: f64,
    /// `bus energy / time`, W.
    pub average_bus_power_w: f64,
}

/// Intervals of the Simpson quadrature over the voltage (even).
const INTERVALS: usize = 4000;

/// Charges `capacitor` from `from_v` to `to_v` with `source`.
///
/// Errors if an input is out of range or if leakage stops the charge below `to_v`.
pub fn charge(
    capacitor: &Capacitor,
    source: &ChargeSource,
    from_v: f64,
    to_v: f64,
) -> Result<ChargeResult, FuseError> {
    capacitor.validate()?;
    positive("source.bus_power_w", source.bus_power_w)?;
    if let Some(i) = source.current_limit_a {
        positive("source.current_limit_a", i)?;
    }
    if !(source.efficiency > 0.0 && source.efficiency <= 1.0) {
        return Err(FuseError::OutOfRange(units::OutOfRange::new(
            "source.efficiency",
            source.efficiency,
            "in (0, 1]",
        )));
    }
    non_negative("from_v", from_v)?;
    if !(to_v.is_finite() && to_v > from_v) {
        return Err(FuseError::OutOfRange(units::OutOfRange::new(
            "to_v",
            to_v,
            "finite and > from_v",
        )));
    }
    let c = capacitor.capacitance_f;
    let esr = capacitor.esr_ohm;
    let g_leak = capacitor.leakage_resistance_ohm.map_or(0.0, |r| 1.0 / r);
    let p_out = source.efficiency * source.bus_power_w;
    let current = |vc: f64| -> f64 {
        let i_p = if esr > 0.0 {
            2.0 * p_out / (vc + (vc * vc + 4.0 * esr * p_out).sqrt())
        } else {
            p_out / vc.max(1e-300)
        };
        source.current_limit_a.map_or(i_p, |lim| i_p.min(lim))
    };
    // Integrands per unit voltage: dt/dV and the energy rates times dt/dV.
    let mut sums = [0.0f64; 4]; // time, bus energy, esr loss, leakage loss
    let h = (to_v - from_v) / INTERVALS as f64;
    for k in 0..=INTERVALS {
        let vc = from_v + h * k as f64;
        let i = current(vc);
        let net = i - vc * g_leak;
        if net <= 0.0 || !net.is_finite() {
            return Err(FuseError::OutOfRange(units::OutOfRange::new(
                "to_v",
                to_v,
                "below the voltage at which leakage balances the charging current",
            )));
        }
        let dt_dv = c / net;
        let w = if k == 0 || k == INTERVALS {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        // ESR loss only where there is an ESR (an ideal source at 0 V has i -> infinity).
        let p_esr = if esr > 0.0 { i * i * esr } else { 0.0 };
        let p_term = i * vc + p_esr;
        sums[0] += w * dt_dv;
        sums[1] += w * dt_dv * p_term / source.efficiency;
        sums[2] += w * dt_dv * p_esr;
        sums[3] += w * dt_dv * vc * vc * g_leak;
    }
    let [time_s, bus_energy_j, esr_loss_j, leakage_loss_j] = sums.map(|s| s * h / 3.0);
    Ok(ChargeResult {
        time_s,
        bus_energy_j,
        stored_energy_j: 0.5 * c * (to_v * to_v - from_v * from_v),
        esr_loss_j,
        leakage_loss_j,
        charger_loss_j: (1.0 - source.efficiency) * bus_energy_j,
        average_bus_power_w: bus_energy_j / time_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cap(esr: f64, leak: Option<f64>) -> Capacitor {
        Capacitor {
            capacitance_f: 4.0,
            esr_ohm: esr,
            initial_voltage_v: 0.0,
            leakage_resistance_ohm: leak,
        }
    }

    #[test]
    fn ideal_constant_power_matches_closed_form() {
        // t = C (V1^2 - V0^2) / (2 eta P): 4 F, 0 -> 4.4 V, 0.05 W -> 774.4 s (12.9 min).
        let src = ChargeSource { bus_power_w: 0.05, current_limit_a: None, efficiency: 1.0 };
        let r = charge(&cap(0.0, None), &src, 0.5, 4.4).unwrap();
        let exact = 4.0 * (4.4f64.powi(2) - 0.25) / (2.0 * 0.05);
        assert!((r.time_s - exact).abs() / exact < 1e-6, "{}", r.time_s);
        // From empty (infinite ideal current at 0 V is integrable): 774.4 s.
        let r = charge(&cap(0.0, None), &src, 0.0, 4.4).unwrap();
        assert!((r.time_s - 774.4).abs() < 1e-3 && r.esr_loss_j == 0.0, "{r:?}");
        // With the 0.2 Ohm ESR part of the power heats the ESR: slower, and the books close.
        let r = charge(&cap(0.2, None), &src, 0.0, 4.4).unwrap();
        assert!(r.time_s > 774.4 && r.esr_loss_j > 0.0);
        let out = r.stored_energy_j + r.esr_loss_j;
        assert!((r.bus_energy_j - out).abs() < 1e-6 * r.bus_energy_j, "{r:?}");
    }

    #[test]
    fn constant_current_matches_closed_form_and_energy_balances() {
        // Current-limited throughout: t = C dV / I; bus energy = stored + ESR + leakage losses.
        let src = ChargeSource { bus_power_w: 10.0, current_limit_a: Some(0.01), efficiency: 0.8 };
        let r = charge(&cap(0.2, None), &src, 0.0, 4.4).unwrap();
        assert!((r.time_s - 4.0 * 4.4 / 0.01).abs() < 1e-6 * r.time_s);
        let r = charge(&cap(0.2, Some(5e3)), &src, 0.0, 4.4).unwrap();
        let out = r.stored_energy_j + r.esr_loss_j + r.leakage_loss_j + r.charger_loss_j;
        assert!((r.bus_energy_j - out).abs() < 1e-6 * r.bus_energy_j);
        // Leakage makes it slower than without.
        assert!(r.time_s > 4.0 * 4.4 / 0.01);
    }

    #[test]
    fn leakage_can_make_the_target_unreachable() {
        // 1 mA through a 1 kOhm leak saturates at 1 V.
        let src = ChargeSource { bus_power_w: 10.0, current_limit_a: Some(1e-3), efficiency: 1.0 };
        assert!(charge(&cap(0.0, Some(1e3)), &src, 0.0, 4.4).is_err());
    }
}
