//! The stage-to-stage interface: fuse wires acting as axial springs (thesis eq 2.3), with an
//! optional ceramic-casing compression spring in parallel (thesis section 2.1.2, last paragraph).
//!
//! Material data (Young's modulus, holding strength) are plain inputs here: they belong to the
//! thermal-fuse crate's materials table, and this crate depends on none of ours (ARCHITECTURE.md).

use crate::error::VibrationError;

/// One fuse wire: a straight round wire clamped between two screw terminals.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct WireSpring {
    /// Young's modulus of the wire material, Pa (SS304: 193 GPa).
    pub youngs_modulus_pa: f64,
    /// Wire diameter, m (baseline 0.203 mm).
    pub diameter_m: f64,
    /// Relaxed (free) wire length between the terminals, m (baseline 6.35 mm).
    pub length_m: f64,
    /// Tensile load one wire holds before it breaks, N (UTS x area; SS304 0.203 mm: ~16.3 N).
    pub holding_strength_n: f64,
}

impl WireSpring {
    /// Check every field is finite and positive.
    pub fn validate(&self) -> Result<(), VibrationError> {
        positive("wire Young's modulus (Pa)", self.youngs_modulus_pa)?;
        positive("wire diameter (m)", self.diameter_m)?;
        positive("wire length (m)", self.length_m)?;
        positive("wire holding strength (N)", self.holding_strength_n)?;
        Ok(())
    }

    /// Cross-sectional area `A = pi d^2 / 4`, m^2.
    pub fn area_m2(&self) -> f64 {
        std::f64::consts::PI * self.diameter_m * self.diameter_m / 4.0
    }

    /// Axial stiffness of one wire `A E / L`, N/m (thesis eq 2.3 with N = 1).
    pub fn stiffness_n_per_m(&self) -> f64 {
        self.area_m2() * self.youngs_modulus_pa / self.length_m
    }
}

/// Which stiffness the linear modal model gives an interface.
///
/// The real interface is bilinear: wires in tension, the stiffer ceramic casing in compression
/// (thesis section 2.1.2). A linear modal model cannot represent that, so both linear bounds are
/// offered: wires only (the thesis' model, lower bound) and wires plus casing (upper bound).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum StiffnessBound {
    /// Wires only, in tension and compression alike (thesis eq 2.3): the lower bound.
    TensionOnly,
    /// Wires plus the casing compression stiffness in parallel: the upper bound.
    WithCasing,
}

impl StiffnessBound {
    /// Short lowercase label for tables and JSON.
    pub fn label(self) -> &'static str {
        match self {
            StiffnessBound::TensionOnly => "tension-only",
            StiffnessBound::WithCasing => "tension+casing",
        }
    }
}

/// The joint between one stage and whatever is below it: `mechanisms` fuse wires in parallel.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Interface {
    /// The fuse wire used in every mechanism.
    pub wire: WireSpring,
    /// Staging mechanisms (one wire each) per stage interface; the thesis uses 2 or 4.
    pub mechanisms: u32,
    /// Compression stiffness of one mechanism's ceramic casing pair, N/m, if known. Not in the
    /// sources: `None` unless the user supplies it.
    pub casing_stiffness_per_mechanism_n_per_m: Option<f64>,
    /// Static wire tension of the whole interface from the compressed ejection springs, N.
    pub preload_n: f64,
}

impl Interface {
    /// Check the wire, the mechanism count (1..=64), the casing stiffness (> 0) and the preload
    /// (>= 0).
    pub fn validate(&self) -> Result<(), VibrationError> {
        self.wire.validate()?;
        if !(1..=64).contains(&self.mechanisms) {
            return Err(VibrationError::OutOfRange(units::OutOfRange::new(
                "mechanisms per stage",
                self.mechanisms as usize as f64,
                "1..=64",
            )));
        }
        if let Some(k) = self.casing_stiffness_per_mechanism_n_per_m {
            positive("casing compression stiffness (N/m)", k)?;
        }
        if !(self.preload_n.is_finite() && self.preload_n >= 0.0) {
            return Err(VibrationError::OutOfRange(units::OutOfRange::new(
                "interface preload (N)",
                self.preload_n,
                "finite and >= 0",
            )));
        }
        Ok(())
    }

    /// Wire stiffness of the interface `k = N A E / L`, N/m (thesis eq 2.3).
    pub fn tension_stiffness_n_per_m(&self) -> f64 {
        f64::from(self.mechanisms) * self.wire.stiffness_n_per_m()
    }

    /// Interface stiffness for the chosen linear bound, N/m: `N k_wire` or `N (k_wire + k_casing)`;
    /// `WithCasing` without a casing stiffness is the wires alone.
    pub fn stiffness_n_per_m(&self, bound: StiffnessBound) -> f64 {
        match (bound, self.casing_stiffness_per_mechanism_n_per_m) {
            (StiffnessBound::WithCasing, Some(kc)) => {
                self.tension_stiffness_n_per_m() + f64::from(self.mechanisms) * kc
            }
            _ => self.tension_stiffness_n_per_m(),
        }
    }

    /// Tensile load the whole interface holds, N: mechanisms x per-wire holding strength.
    pub fn holding_strength_n(&self) -> f64 {
        f64::from(self.mechanisms) * self.wire.holding_strength_n
    }
}

/// `Ok` if `value` is finite and > 0, else an [`VibrationError::OutOfRange`] naming it.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), VibrationError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(VibrationError::OutOfRange(units::OutOfRange::new(name, value, "finite and > 0")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SS304 0.203 mm x 6.35 mm, E = 193 GPa (VALIDATION.md vibration header).
    fn ss304() -> WireSpring {
        WireSpring {
            youngs_modulus_pa: 193e9,
            diameter_m: 0.203e-3,
            length_m: 6.35e-3,
            holding_strength_n: 16.3,
        }
    }

    #[test]
    fn baseline_wire_stiffness_matches_validation_header() {
        // VALIDATION.md: k = 9.84e5 N/m per wire (3 significant figures).
        let k = ss304().stiffness_n_per_m();
        assert!((k - 9.84e5).abs() / 9.84e5 < 5e-3, "k = {k}");
    }

    #[test]
    fn interface_stiffness_scales_with_mechanisms_and_casing_adds() {
        let mut i = Interface {
            wire: ss304(),
            mechanisms: 4,
            casing_stiffness_per_mechanism_n_per_m: None,
            preload_n: 0.0,
        };
        let k1 = ss304().stiffness_n_per_m();
        assert!((i.tension_stiffness_n_per_m() - 4.0 * k1).abs() < 1e-6 * k1);
        assert_eq!(i.stiffness_n_per_m(StiffnessBound::WithCasing), i.tension_stiffness_n_per_m());
        i.casing_stiffness_per_mechanism_n_per_m = Some(1e7);
        let kc = i.stiffness_n_per_m(StiffnessBound::WithCasing);
        assert!((kc - 4.0 * (k1 + 1e7)).abs() < 1e-6 * kc);
        assert!((i.holding_strength_n() - 4.0 * 16.3).abs() < 1e-12);
    }

    #[test]
    fn bad_inputs_are_named_errors() {
        let mut w = ss304();
        w.diameter_m = -1.0;
        assert!(matches!(
            w.validate(),
            Err(VibrationError::OutOfRange(r)) if r.name == "wire diameter (m)"
        ));
        let i = Interface {
            wire: ss304(),
            mechanisms: 0,
            casing_stiffness_per_mechanism_n_per_m: None,
            preload_n: 0.0,
        };
        assert!(matches!(i.validate(), Err(VibrationError::OutOfRange(r)) if r.value == 0.0));
    }
}
