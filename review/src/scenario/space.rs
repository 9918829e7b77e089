//! The `[design]` table: what `stagesim design` may change, within which bounds, and what it
//! minimises. Every design variable is one scenario key; its bound in `[design]` carries the
//! key's name without the section (`wire_diameter_mm` bounds `staging.wire_diameter_mm`), except
//! where that would be ambiguous (`stages_count`, `springs_per_interface`). A bound is
//! `[min, max]` for a number, a list of names for the wire material, or `"fixed"`: the variable
//! stays at the scenario's value.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

use super::Checks;

/// What the search minimises among the designs that pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Objective {
    /// The propulsion system's mass (stages, PPU and release capacitor: the `stack-mass` row).
    Mass,
    /// The propulsion system's volume (the `stack-volume` row).
    Volume,
}

impl Objective {
    /// The review row whose value is the objective.
    pub fn row(self) -> &'static str {
        match self {
            Objective::Mass => "stack-mass",
            Objective::Volume => "stack-volume",
        }
    }

    /// Lower-case name, as the scenario and `--objective` write it.
    pub fn id(self) -> &'static str {
        match self {
            Objective::Mass => "mass",
            Objective::Volume => "volume",
        }
    }
}

/// The bound of one design variable, as written in `[design]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Bound {
    /// `[min, max]`, in the key's unit (both ends included).
    Range([f64; 2]),
    /// The names a choice may take (the wire material).
    Choices(Vec<String>),
    /// `"fixed"`: the scenario's value stays.
    Word(String),
}

/// How a design variable is searched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A whole number; the bounds must lie within `lo..=hi` (the key's own accepted range).
    Integer {
        /// Smallest the key accepts.
        lo: u32,
        /// Largest the key accepts.
        hi: u32,
    },
    /// A positive number, searched on a log scale (a ratio matters, not a difference).
    Positive,
    /// One of the fuse-wire materials.
    Material,
}

/// One design variable: its name in `[design]`, the scenario key it sets, how it is searched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// Key in `[design]`.
    pub name: &'static str,
    /// The scenario key, `section.key`.
    pub key: &'static str,
    /// Integer, positive number or material.
    pub kind: Kind,
}

const fn var(name: &'static str, key: &'static str, kind: Kind) -> Variable {
    Variable { name, key, kind }
}

/// Every design variable a `[design]` table bounds, in the order the search lists them.
pub const VARIABLES: [Variable; 18] = [
    var("stages_count", "stages.count", Kind::Integer { lo: 1, hi: super::MAX_STAGES }),
    var(
        "mechanisms_per_stage",
        "staging.mechanisms_per_stage",
        Kind::Integer { lo: 1, hi: staging::model::MAX_WIRES_PER_STAGE },
    ),
    var("wire_material", "staging.wire_material", Kind::Material),
    var("wire_diameter_mm", "staging.wire_diameter_mm", Kind::Positive),
    var("wire_length_mm", "staging.wire_length_mm", Kind::Positive),
    var("capacitance_f", "staging.capacitance_f", Kind::Positive),
    var("esr_ohm", "staging.esr_ohm", Kind::Positive),
    var("capacitor_rated_voltage_v", "staging.capacitor_rated_voltage_v", Kind::Positive),
    var("charge_voltage_v", "staging.charge_voltage_v", Kind::Positive),
    var("springs_per_interface", "springs.per_interface", Kind::Integer { lo: 0, hi: 16 }),
    var("stiffness_n_per_m", "springs.stiffness_n_per_m", Kind::Positive),
    var("free_length_mm", "springs.free_length_mm", Kind::Positive),
    var("preload_compression_mm", "springs.preload_compression_mm", Kind::Positive),
    var("spring_rate_sigma_pct", "tolerances.spring_rate_sigma_pct", Kind::Positive),
    var("spring_free_length_sigma_mm", "tolerances.spring_free_length_sigma_mm", Kind::Positive),
    var("cg_offset_sigma_mm", "tolerances.cg_offset_sigma_mm", Kind::Positive),
    var("wire_diameter_sigma_um", "tolerances.wire_diameter_sigma_um", Kind::Positive),
    var(
        "contact_resistance_sigma_mohm",
        "tolerances.contact_resistance_sigma_mohm",
        Kind::Positive,
    ),
];

/// The `[design]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignSpace {
    /// What the search minimises.
    pub objective: Objective,
    /// The bound of every variable of [`VARIABLES`], by its `[design]` name.
    #[serde(flatten)]
    pub bounds: BTreeMap<String, Bound>,
}

impl DesignSpace {
    /// The bound of `v`.
    pub fn bound(&self, v: &Variable) -> Option<&Bound> {
        self.bounds.get(v.name)
    }

    /// Records every problem of the bounds (each against its variable's kind).
    pub(super) fn problems(&self, p: &mut Checks) {
        for (name, b) in &self.bounds {
            let key = format!("design.{name}");
            let Some(v) = VARIABLES.iter().find(|v| v.name == name) else {
                let names: Vec<&str> = VARIABLES.iter().map(|v| v.name).collect();
                p.push(
                    &key,
                    "(bound)",
                    format!("unknown design variable; accepted: {}", names.join(", ")),
                );
                continue;
            };
            let what = match v.kind {
                Kind::Integer { lo, hi } => {
                    format!("[min, max] whole numbers from {lo} to {hi}, or \"fixed\"")
                }
                Kind::Positive => "[min, max] with 0 < min <= max (finite), or \"fixed\"".into(),
                Kind::Material => format!(
                    "a list of wire materials ({}), or \"fixed\"",
                    thermal_fuse::Material::ALL.map(|m| m.id()).join(", ")
                ),
            };
            let shown = toml::Value::try_from(b).map_or_else(|_| "?".into(), |t| t.to_string());
            let ok = match (b, v.kind) {
                (Bound::Word(w), _) => w == "fixed",
                (Bound::Range([a, b]), Kind::Integer { lo, hi }) => {
                    a.fract() == 0.0
                        && b.fract() == 0.0
                        && a <= b
                        && *a >= f64::from(lo)
                        && *b <= f64::from(hi)
                }
                (Bound::Range([a, b]), Kind::Positive) => {
                    a.is_finite() && b.is_finite() && *a > 0.0 && a <= b
                }
                (Bound::Choices(c), Kind::Material) => {
                    !c.is_empty() && c.iter().all(|m| m.parse::<thermal_fuse::Material>().is_ok())
                }
                _ => false,
            };
            if !ok {
                p.push(&key, shown, format!("must be {what}"));
            }
        }
    }
}
