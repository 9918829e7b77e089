//! Random-vibration wire-load check: peak interface load from Miles' equation on the first mode
//! and from the all-mode superposition, against the wires' holding strength, as a margin of
//! safety `MS = strength / (FS x peak load) - 1` per interface.
//!
//! The model is the thesis' worst case (section 2.1.2): the stack on a rigid spacecraft (fixed
//! base) shaken by the launch PSD, the wires alone carrying the load (tension-only stiffness,
//! thesis eq 2.3). Peak wire tension = static preload of the ejection springs + `sigma` times the
//! RMS dynamic load (3 sigma by default).

use crate::chain::{Boundary, Chain};
use crate::error::VibrationError;
use crate::interface::{Interface, StiffnessBound};
use crate::miles::{miles_grms, validate_quality_factor};
use crate::psd::{G0, Psd};
use crate::response::{BaseExcitation, RmsResponse};

/// Settings of the check.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RandomSettings {
    /// Modal quality factor `Q = 1/(2 zeta)` (default 10).
    pub quality_factor: f64,
    /// Peak-to-RMS multiple (default 3: the 3-sigma load).
    pub sigma_multiple: f64,
    /// Factor of safety applied to the peak load in the margin (1 = none).
    pub factor_of_safety: f64,
}

impl Default for RandomSettings {
    /// Q = 10, 3 sigma, factor of safety 1 (a bare margin).
    fn default() -> Self {
        Self { quality_factor: 10.0, sigma_multiple: 3.0, factor_of_safety: 1.0 }
    }
}

/// Loads and margin of one interface (interface i holds stage i and everything outboard of it).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct InterfaceMargin {
    /// Stage on the outer side of the interface (0 = on the bus).
    pub stage: usize,
    /// Mass the interface carries (stage i and all outboard stages), kg.
    pub supported_mass_kg: f64,
    /// `sigma` x Miles acceleration of the first mode x supported mass x g0, N.
    pub miles_load_n: f64,
    /// `sigma` x RMS wire force from the all-mode superposition, N.
    pub modal_load_n: f64,
    /// Static wire tension from the ejection springs, N.
    pub preload_n: f64,
    /// Preload + the larger dynamic load, whole interface, N.
    pub peak_tension_n: f64,
    /// Peak tension per wire, N.
    pub peak_tension_per_wire_n: f64,
    /// Holding strength of the whole interface, N.
    pub holding_strength_n: f64,
    /// Margin with the Miles load.
    pub margin_of_safety_miles: f64,
    /// Margin with the modal-superposition load.
    pub margin_of_safety_modal: f64,
    /// The smaller of the two (governing) margins.
    pub margin_of_safety: f64,
}

/// Result of the random-vibration check.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RandomCheck {
    /// The settings used.
    pub settings: RandomSettings,
    /// Overall input level of the PSD, g RMS.
    pub input_grms: f64,
    /// Natural frequencies of the fixed-base stack (tension-only), Hz.
    pub frequencies_hz: Vec<f64>,
    /// First natural frequency, Hz.
    pub first_mode_hz: f64,
    /// Input PSD at the first mode, g^2/Hz.
    pub psd_at_first_mode_g2_per_hz: f64,
    /// Miles' RMS response of the first mode, g.
    pub miles_grms: f64,
    /// `sigma` x Miles' RMS response, g.
    pub miles_peak_g: f64,
    /// All-mode RMS stage accelerations and interface forces.
    pub modal: RmsResponse,
    /// One entry per interface, from the bus outwards.
    pub interfaces: Vec<InterfaceMargin>,
    /// Smallest margin of safety over all interfaces.
    pub min_margin_of_safety: f64,
    /// Stage index of the interface with the smallest margin.
    pub governing_stage: usize,
}

/// Run the check for stages of `stage_masses_kg` (kg, from the bus outwards) joined by
/// `interface`, on a rigid spacecraft shaken by `psd`.
pub fn random_vibration_check(
    stage_masses_kg: &[f64],
    interface: &Interface,
    psd: &Psd,
    settings: RandomSettings,
) -> Result<RandomCheck, VibrationError> {
    validate_quality_factor(settings.quality_factor)?;
    if !(settings.sigma_multiple.is_finite()
        && settings.sigma_multiple > 0.0
        && settings.sigma_multiple <= 10.0)
    {
        return Err(VibrationError::OutOfRange(units::OutOfRange::new(
            "peak-to-RMS multiple (sigma)",
            settings.sigma_multiple,
            "0 < sigma <= 10",
        )));
    }
    if !(settings.factor_of_safety.is_finite() && (1.0..=10.0).contains(&settings.factor_of_safety))
    {
        return Err(VibrationError::OutOfRange(units::OutOfRange::new(
            "factor of safety",
            settings.factor_of_safety,
            "1..=10",
        )));
    }
    let chain = Chain::with_interface(
        stage_masses_kg.to_vec(),
        interface,
        StiffnessBound::TensionOnly,
        Boundary::FixedBase,
    )?;
    let modes = chain.modes()?;
    let f1 = modes.frequencies_hz[0];
    let psd_f1 = psd.at(f1);
    let miles = miles_grms(f1, settings.quality_factor, psd_f1);
    let miles_peak_g = settings.sigma_multiple * miles;
    let modal = BaseExcitation::new(&chain, &modes, settings.quality_factor)?.rms(psd);
    let strength = interface.holding_strength_n();
    let fos = settings.factor_of_safety;
    let ms = |load: f64| strength / (fos * (interface.preload_n + load)) - 1.0;
    let interfaces: Vec<InterfaceMargin> = (0..chain.stages())
        .map(|i| {
            let supported: f64 = stage_masses_kg[i..].iter().sum();
            let miles_load = miles_peak_g * G0 * supported;
            let modal_load = settings.sigma_multiple * modal.interface_force_rms_n[i];
            let peak = interface.preload_n + miles_load.max(modal_load);
            let (ms_miles, ms_modal) = (ms(miles_load), ms(modal_load));
            InterfaceMargin {
                stage: i,
                supported_mass_kg: supported,
                miles_load_n: miles_load,
                modal_load_n: modal_load,
                preload_n: interface.preload_n,
                peak_tension_n: peak,
                peak_tension_per_wire_n: peak / f64::from(interface.mechanisms),
                holding_strength_n: strength,
                margin_of_safety_miles: ms_miles,
                margin_of_safety_modal: ms_modal,
                margin_of_safety: ms_miles.min(ms_modal),
            }
        })
        .collect();
    let (governing_stage, min_ms) = interfaces
        .iter()
        .map(|m| (m.stage, m.margin_of_safety))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0, f64::INFINITY));
    Ok(RandomCheck {
        settings,
        input_grms: psd.grms(),
        frequencies_hz: modes.frequencies_hz.clone(),
        first_mode_hz: f1,
        psd_at_first_mode_g2_per_hz: psd_f1,
        miles_grms: miles,
        miles_peak_g,
        modal,
        interfaces,
        min_margin_of_safety: min_ms,
        governing_stage,
    })
}
