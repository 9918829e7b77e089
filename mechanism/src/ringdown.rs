//! Ring-down of the modal model in MuJoCo: small-amplitude free axial vibration of the stack on a
//! fixed base, first frequency measured from the response, to cross-check the `vibration` crate's
//! chain model (thesis eq. 2.3).

use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::MjtObjBase;

use crate::error::{MechanismError, check_positive};

/// Result of a ring-down.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RingDown {
    /// Measured first frequency, Hz (mean period between upward zero crossings).
    pub first_frequency_hz: f64,
    /// Upward zero crossings used.
    pub crossings: usize,
    /// Timestep, s.
    pub timestep_s: f64,
    /// Initial tip displacement (stage_1), m.
    pub initial_tip_m: f64,
}

/// Ring down `xml` (a modal model: stages `stage_1..N` on slide joints `stage_i_axial`, each
/// interface of total stiffness `interface_stiffness_n_per_m`) for `duration_s`.
///
/// The initial displacement is the static deflection under a uniform axial acceleration
/// (interface `i` carries the stages above it), scaled to `tip_amplitude_m` at the outermost
/// stage: dominated by the first mode. The measured signal is the mass-weighted mean displacement
/// (which weights the first mode further).
pub fn ring_down(
    xml: &str,
    file: &str,
    interface_stiffness_n_per_m: f64,
    tip_amplitude_m: f64,
    duration_s: f64,
) -> Result<RingDown, MechanismError> {
    check_positive("interface_stiffness_n_per_m", interface_stiffness_n_per_m)?;
    check_positive("tip_amplitude_m", tip_amplitude_m)?;
    check_positive("duration_s", duration_s)?;
    let model = MjModel::from_xml_string(xml).map_err(|e| MechanismError::MujocoLoad {
        file: file.to_string(),
        message: e.to_string(),
    })?;
    let mut joints = Vec::new();
    let mut masses = Vec::new();
    for i in 1.. {
        let Some(j) = model.name_to_id(MjtObjBase::mjOBJ_JOINT, &format!("stage_{i}_axial")) else {
            break;
        };
        let b =
            model.name_to_id(MjtObjBase::mjOBJ_BODY, &format!("stage_{i}")).ok_or_else(|| {
                MechanismError::MissingElement {
                    file: file.to_string(),
                    kind: "body",
                    name: format!("stage_{i}"),
                    why: "the stage of joint stage_i_axial",
                }
            })?;
        joints.push(model.jnt_qposadr()[j] as usize);
        masses.push(model.body_mass()[b]);
    }
    if joints.is_empty() {
        return Err(MechanismError::MissingElement {
            file: file.to_string(),
            kind: "joint",
            name: "stage_1_axial".into(),
            why: "axial degree of freedom of the modal model",
        });
    }
    let n = joints.len();
    // Static deflection: interface i (beneath stage i) carries stages 1..=i.
    let mut u = vec![0.0; n];
    let mut acc = 0.0;
    for i in (0..n).rev() {
        let load: f64 = masses[..=i].iter().sum();
        acc += load / interface_stiffness_n_per_m;
        u[i] = acc;
    }
    let scale = tip_amplitude_m / u[0];
    let mut d = MjData::new(&model);
    for i in 0..n {
        d.qpos_mut()[joints[i]] = u[i] * scale;
    }
    let m_tot: f64 = masses.iter().sum();
    let signal = |d: &MjData<&MjModel>| -> f64 {
        (0..n).map(|i| masses[i] * d.qpos()[joints[i]]).sum::<f64>() / m_tot
    };
    let dt = model.opt().timestep;
    let steps = (duration_s / dt).round() as usize;
    let mut prev = signal(&d);
    let mut crossings = Vec::new();
    for _ in 0..steps {
        let t0 = d.time();
        d.step();
        let s = signal(&d);
        if !s.is_finite() {
            return Err(MechanismError::Diverged { time_s: d.time(), engine: "MuJoCo" });
        }
        if prev < 0.0 && s >= 0.0 {
            crossings.push(t0 + dt * prev / (prev - s));
        }
        prev = s;
    }
    if crossings.len() < 3 {
        return Err(MechanismError::OutOfRange(units::OutOfRange::new(
            "duration_s",
            duration_s,
            format!("long enough for >= 3 upward zero crossings (got {})", crossings.len()),
        )));
    }
    let periods = (crossings.len() - 1) as f64;
    let f = periods / (crossings[crossings.len() - 1] - crossings[0]);
    Ok(RingDown {
        first_frequency_hz: f,
        crossings: crossings.len(),
        timestep_s: dt,
        initial_tip_m: tip_amplitude_m,
    })
}
