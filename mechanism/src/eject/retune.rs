//! One compiled ejection model for a whole study: a run's sampled spring rates, free lengths and
//! CG offset are set on the compiled model instead of compiling a new one (MuJoCo's compile is
//! about 0.6 ms of a 2 ms run). The new values come from the generator's own MJCF of the sampled
//! design, so its conventions (frames at centres of mass, spring seats) stay in one place; what
//! compile derives from them (a free body's initial pose, each wire's anchor on the body below, a
//! geom or site no longer at its body's origin) is derived here the same way. The result equals a fresh compile to round-off
//! (`mechanism/tests/span.rs`).

use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::MjtObjBase;
use quick_xml::events::Event;

use super::EjectionModel;
use crate::design::StackDesign;
use crate::error::MechanismError;
use crate::mjcf::ejection_mjcf;

/// The numbers a sample can change, per named element of the generated MJCF.
enum Value {
    /// `pos` of a body, geom or site.
    Pos(MjtObjBase, [f64; 3]),
    /// `stiffness` and `springlength` of a spatial tendon.
    Spring(f64, [f64; 2]),
    /// `anchor` of a connect equality.
    Anchor([f64; 3]),
}

fn numbers<const N: usize>(v: &str) -> Option<[f64; N]> {
    let mut out = [0.0; N];
    let mut it = v.split_whitespace();
    for o in &mut out {
        *o = it.next()?.parse().ok()?;
    }
    it.next().is_none().then_some(out)
}

/// The sample-dependent values of `xml` (a generated ejection model), by element name.
fn values(xml: &str) -> Result<Vec<(String, Value)>, MechanismError> {
    let err = |reason: String| MechanismError::Xml { file: "<generated>".into(), reason };
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    let mut in_default = 0usize;
    loop {
        let ev = reader.read_event().map_err(|e| err(e.to_string()))?;
        let (e, start) = match &ev {
            Event::Start(e) => (e, true),
            Event::Empty(e) => (e, false),
            Event::End(e) if e.name().as_ref() == "default" => {
                in_default -= 1;
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let tag = e.name().as_ref().to_string();
        if tag == "default" {
            in_default += usize::from(start);
            continue;
        }
        if in_default > 0 {
            continue;
        }
        let mut attrs = std::collections::HashMap::new();
        for a in e.attributes() {
            let a = a.map_err(|e| err(e.to_string()))?;
            let v = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|e| err(e.to_string()))?
                .into_owned();
            attrs.insert(a.key.as_ref().to_string(), v);
        }
        let Some(name) = attrs.get("name").cloned() else { continue };
        let get = |k: &str| attrs.get(k).map(String::as_str);
        let bad = |what: &str| err(format!("{what} of '{name}' is not a number list"));
        let kind = match tag.as_str() {
            "body" => Some(MjtObjBase::mjOBJ_BODY),
            "geom" => Some(MjtObjBase::mjOBJ_GEOM),
            "site" => Some(MjtObjBase::mjOBJ_SITE),
            _ => None,
        };
        let value = match (tag.as_str(), kind) {
            (_, Some(kind)) => {
                let p =
                    get("pos").map_or(Some([0.0; 3]), numbers::<3>).ok_or_else(|| bad("pos"))?;
                Value::Pos(kind, p)
            }
            ("spatial", None) => {
                let k = get("stiffness").map_or(Some([0.0]), numbers::<1>);
                let l = get("springlength").and_then(numbers::<2>);
                Value::Spring(
                    k.ok_or_else(|| bad("stiffness"))?[0],
                    l.ok_or_else(|| bad("springlength"))?,
                )
            }
            ("connect", None) => {
                Value::Anchor(get("anchor").and_then(numbers::<3>).ok_or_else(|| bad("anchor"))?)
            }
            _ => continue,
        };
        out.push((name, value));
    }
    Ok(out)
}

impl EjectionModel {
    /// Set `design` on this model: it must be the design the model was generated from with only
    /// what a separation study samples changed (spring rates and free lengths, the ejected stage's
    /// CG offset). Afterwards the model is the one [`EjectionModel::from_design`] compiles for
    /// `design` at this model's timestep.
    pub fn retune(&mut self, design: &StackDesign) -> Result<(), MechanismError> {
        let stage = self.layout.stage;
        let Some(original) = &self.design else {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "retune",
                f64::NAN,
                "a model generated from a design (EjectionModel::from_design)",
            )));
        };
        // Everything else must be as compiled.
        let mut same = design.clone();
        if same.interface.springs.len() == original.interface.springs.len()
            && same.stages.len() == original.stages.len()
        {
            for (s, o) in same.interface.springs.iter_mut().zip(&original.interface.springs) {
                s.stiffness_n_per_m = o.stiffness_n_per_m;
                s.free_length_m = o.free_length_m;
            }
            same.stages[stage - 1].cg_offset_m = original.stages[stage - 1].cg_offset_m;
        }
        if &same != original {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "retune: design",
                f64::NAN,
                "the compiled design with only spring rates, free lengths and the \
                           ejected stage's CG changed (compile a new model for anything else)",
            )));
        }
        let xml = ejection_mjcf(design, stage, self.model.opt().timestep)?;
        let values = values(&xml)?;
        let mut anchors = Vec::new();
        for (name, v) in &values {
            match v {
                Value::Pos(kind, p) => {
                    let what = match kind {
                        MjtObjBase::mjOBJ_BODY => "body",
                        MjtObjBase::mjOBJ_GEOM => "geom",
                        _ => "site",
                    };
                    let id = self.id(*kind, what, name)?;
                    match kind {
                        MjtObjBase::mjOBJ_BODY => {
                            self.model.body_pos_mut()[id] = *p;
                            // A free body starts at its body position (compile's qpos0).
                            let m = &self.model;
                            if let Some(j) = (0..m.njnt() as usize).find(|&j| {
                                m.jnt_bodyid()[j] as usize == id
                                    && m.jnt_type()[j] == MjtJoint::mjJNT_FREE
                            }) {
                                let a = m.jnt_qposadr()[j] as usize;
                                self.model.qpos0_mut()[a..a + 3].copy_from_slice(p);
                                self.model.qpos_spring_mut()[a..a + 3].copy_from_slice(p);
                            }
                        }
                        // Compile marks a geom or site at its body's origin as in the body's
                        // frame (kinematics then skips its offset): no longer known to hold.
                        MjtObjBase::mjOBJ_GEOM => {
                            self.model.geom_pos_mut()[id] = *p;
                            self.model.geom_sameframe_mut()[id] = MjtSameFrame::mjSAMEFRAME_NONE;
                        }
                        _ => {
                            self.model.site_pos_mut()[id] = *p;
                            self.model.site_sameframe_mut()[id] = MjtSameFrame::mjSAMEFRAME_NONE;
                        }
                    }
                }
                Value::Spring(k, l) => {
                    let id = self.id(MjtObjBase::mjOBJ_TENDON, "tendon", name)?;
                    self.model.tendon_stiffness_mut()[id] = *k;
                    self.model.tendon_lengthspring_mut()[id] = *l;
                }
                Value::Anchor(a) => {
                    anchors.push((self.id(MjtObjBase::mjOBJ_EQUALITY, "equality", name)?, *a));
                }
            }
        }
        // Each wire's anchor on the body below: the same world point at the initial pose, as
        // compile places it.
        let second: Vec<(usize, [f64; 3])> = {
            let m = &self.model;
            let mut d = MjData::new(m);
            d.forward();
            anchors
                .iter()
                .map(|&(eq, a)| {
                    let (b1, b2) = (m.eq_obj1id()[eq] as usize, m.eq_obj2id()[eq] as usize);
                    let (x1, r1) = (d.xpos()[b1], d.xmat()[b1]);
                    let (x2, r2) = (d.xpos()[b2], d.xmat()[b2]);
                    let w: [f64; 3] = std::array::from_fn(|i| {
                        x1[i] + r1[3 * i] * a[0] + r1[3 * i + 1] * a[1] + r1[3 * i + 2] * a[2]
                    });
                    let rel = [w[0] - x2[0], w[1] - x2[1], w[2] - x2[2]];
                    let local = std::array::from_fn(|i| {
                        r2[i] * rel[0] + r2[3 + i] * rel[1] + r2[6 + i] * rel[2]
                    });
                    (eq, local)
                })
                .collect()
        };
        for (&(eq, a), (_, b)) in anchors.iter().zip(&second) {
            // SAFETY: eq_data of a connect equality is plain numeric data (its two anchors); no
            // index or pointer is written.
            let data = unsafe { self.model.eq_data_mut() };
            data[eq][..3].copy_from_slice(&a);
            data[eq][3..6].copy_from_slice(b);
        }
        self.design = Some(design.clone());
        Ok(())
    }
}
