//! The design's stack as MJCF (`stagesim mjcf`): the ejection model of one stage, or the modal
//! model (bus fixed, wires as springs), and the check of a file against the generator (byte
//! comparison, then loaded in MuJoCo with its elements found by name).

use crate::design::Design;
use crate::error::DesignError;
use mechanism::mjcf::{
    DEFAULT_WIRE_STIFFNESS_N_PER_M, EJECTION_TIMESTEP_S, MODAL_TIMESTEP_S, ejection_mjcf,
    modal_mjcf, read_ejection_layout,
};
use serde::{Deserialize, Serialize};

/// What `stagesim mjcf` asks, in its flags' names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct MjcfRequest {
    /// The modal model (bus fixed, wires as springs) instead of the ejection model.
    #[cfg_attr(feature = "clap", arg(long))]
    pub modal: bool,
    /// Stage the ejection model ejects, 1 = outermost.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 1, value_name = "K"))]
    pub stage: usize,
    /// Wire stiffness A E / L of the modal model, N/m.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = DEFAULT_WIRE_STIFFNESS_N_PER_M, value_name = "N/M"))]
    pub wire_stiffness_n_per_m: f64,
}

impl Default for MjcfRequest {
    fn default() -> Self {
        Self { modal: false, stage: 1, wire_stiffness_n_per_m: DEFAULT_WIRE_STIFFNESS_N_PER_M }
    }
}

/// The model the generator writes for the design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mjcf {
    /// `ejection` or `modal`.
    pub model: &'static str,
    /// The stage ejected (the ejection model).
    pub stage: Option<usize>,
    /// Size of the text, bytes.
    pub bytes: usize,
    /// The MJCF text.
    pub mjcf: String,
}

/// What a file's check found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MjcfCheck {
    /// The file's name, as given.
    pub file: String,
    /// Byte-identical to what the generator writes for this design and request.
    pub identical_to_generator: bool,
    /// What loading it found.
    pub model: Loaded,
}

/// A file loaded in MuJoCo, with the ejection model's elements found by name.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Loaded {
    /// MuJoCo compiled it.
    pub loaded: bool,
    /// The ejected stage, 1-based.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage: Option<usize>,
    /// The body beneath it (`stage_{k+1}` or `bus`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lower: Option<String>,
    /// Wire equalities `wire_k_*`, sorted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wires: Option<Vec<String>>,
    /// Spring tendons `spring_k_*`, sorted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub springs: Option<Vec<String>>,
    /// Routing-switch plunger travel, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plunger_travel_m: Option<f64>,
}

impl MjcfRequest {
    /// The model the generator writes for `d`.
    ///
    /// # Errors
    /// [`DesignError::Option`] for stage 0; the mechanism model's errors (a stage beyond the
    /// stack, a stiffness that is not a finite value > 0).
    pub fn run(&self, d: &Design) -> Result<Mjcf, DesignError> {
        if !self.modal && self.stage == 0 {
            return Err(DesignError::Option {
                name: "--stage",
                value: "0".into(),
                accepted: "a stage from 1 (the outermost) to the stack's count".into(),
            });
        }
        let s = d.stack_design()?;
        let mjcf = if self.modal {
            modal_mjcf(&s, self.wire_stiffness_n_per_m, MODAL_TIMESTEP_S)?
        } else {
            ejection_mjcf(&s, self.stage, EJECTION_TIMESTEP_S)?
        };
        Ok(Mjcf {
            model: if self.modal { "modal" } else { "ejection" },
            stage: (!self.modal).then_some(self.stage),
            bytes: mjcf.len(),
            mjcf,
        })
    }

    /// Checks `text` (file `name`) against the model [`Self::run`] writes: byte comparison, then
    /// MuJoCo loads it (and, for the ejection model, finds its stage, wires, springs and switch).
    ///
    /// # Errors
    /// As [`Self::run`]; a file MuJoCo cannot load, or an ejection model without its elements.
    pub fn check(&self, d: &Design, text: &str, name: &str) -> Result<MjcfCheck, DesignError> {
        let generated = self.run(d)?;
        let model = if self.modal {
            mechanism::eject::check_loads(text, name)?;
            Loaded {
                loaded: true,
                stage: None,
                lower: None,
                wires: None,
                springs: None,
                plunger_travel_m: None,
            }
        } else {
            let l = read_ejection_layout(text, name)?;
            mechanism::EjectionModel::from_mjcf(text, name)?;
            Loaded {
                loaded: true,
                stage: Some(l.stage),
                lower: Some(l.lower),
                wires: Some(l.wires),
                springs: Some(l.springs),
                plunger_travel_m: Some(l.plunger_travel_m),
            }
        };
        Ok(MjcfCheck {
            file: name.to_string(),
            identical_to_generator: text == generated.mjcf,
            model,
        })
    }
}
