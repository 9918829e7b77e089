//! MJCF of the stack, written with quick-xml, and read back by name.
//!
//! Two models:
//! - the **ejection model** of interface `k`: `stage_k` on a free joint, the bus with
//!   `stage_{k+1}..stage_N` rigidly attached (the remaining stack mass), the springs of interface `k`
//!   as compression-only spatial tendons, the fuse wires as `connect` equalities (deactivated at
//!   release), contact geometry between `stage_k` and the body beneath it for re-contact;
//! - the **modal model**: the bus fixed, every stage on an axial slide joint, every wire a linear
//!   spatial-tendon spring of `k = A E / L` (thesis eq. 2.3), for the ring-down cross-check.
//!
//! Compression-only springs in MJCF alone: a spatial tendon between a site in the spring pocket of
//! the lower body and a site on the upper body's bottom face with `springlength="L0 1000"`. MuJoCo's
//! two-value spring length is a dead band: force `k (L0 - L)` (pushing apart) while `L < L0`,
//! zero for `L0 <= L <= 1000 m`: the spring loses contact at its free length, in MuJoCo's viewer
//! and Python bindings exactly as here.

use std::collections::BTreeSet;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};

use crate::design::{BoxBody, StackDesign, suffix};
use crate::error::{MechanismError, check_positive, check_range};

/// Upper end of the springs' dead band, m: beyond any separation simulated.
pub const DEAD_BAND_END_M: f64 = 1000.0;

/// Default ejection timestep, s. The stiffest element is the fuse-wire `connect` equality:
/// `solref` time constant 5e-4 s, critically damped, i.e. `omega = 1 / timeconst` = 2000 rad/s, a
/// 3.1 ms period = 31 steps (time constant / step = 5; MuJoCo needs >= 2 and would otherwise
/// soften the wire). The spring mode of the default stack (`sqrt(sum k / mu)` = 98.6 rad/s,
/// 63.7 ms period) gets 637 steps per period; contacts (default `solref` 0.02 s) 200 steps per
/// time constant. 2.5e-4 s would still be stable, but wires are released on step boundaries, so
/// the step is also the resolution of the release skew that drives tip-off (0.1 ms against the
/// 0.5 ms skew of the tip-off test and the ~1 ms median thermal-fuse skew of the study), and
/// the push (~16 ms) is resolved with 160 steps: the symmetric-release velocity is within 1e-5 of
/// `sqrt(2 E / mu)`.
pub const EJECTION_TIMESTEP_S: f64 = 1e-4;

/// Time constant of the wire `connect` equalities (`solref`), s.
pub const WIRE_SOLREF_TIMECONST_S: f64 = 5e-4;

/// The MJCF wire stiffness of the modal model by default: SS304, 0.203 mm x 6.35 mm,
/// `A E / L` = 9.84e5 N/m (VALIDATION.md vibration row, thesis eq. 2.3).
pub const DEFAULT_WIRE_STIFFNESS_N_PER_M: f64 = 9.84e5;

/// Default modal-model timestep, s: RK4 at 1e-5 s is < 3 % of the highest axial mode's period.
pub const MODAL_TIMESTEP_S: f64 = 1e-5;

struct Xml {
    w: Writer<Vec<u8>>,
}

fn n(v: f64) -> String {
    // Shortest round-trip representation: deterministic, exact on read-back.
    let v = if v == 0.0 { 0.0 } else { v };
    format!("{v}")
}

fn v3(v: [f64; 3]) -> String {
    format!("{} {} {}", n(v[0]), n(v[1]), n(v[2]))
}

impl Xml {
    fn new() -> Self {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
            .expect("writing to a Vec cannot fail");
        Self { w }
    }
    fn ev(&mut self, e: Event<'_>) {
        self.w.write_event(e).expect("writing to a Vec cannot fail");
    }
    fn comment(&mut self, text: &str) {
        self.ev(Event::Comment(BytesText::from_escaped(format!(" {text} "))));
    }
    fn open(&mut self, name: &str, attrs: &[(&str, String)]) {
        let e = BytesStart::new(name).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())));
        self.ev(Event::Start(e));
    }
    fn close(&mut self, name: &str) {
        self.ev(Event::End(BytesEnd::new(name)));
    }
    fn empty(&mut self, name: &str, attrs: &[(&str, String)]) {
        let e = BytesStart::new(name).with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())));
        self.ev(Event::Empty(e));
    }
    fn finish(self) -> String {
        let mut s = String::from_utf8(self.w.into_inner()).expect("the writer only emits UTF-8");
        s.push('\n');
        s
    }
}

fn s(v: &str) -> String {
    v.to_string()
}

/// `<inertial>` of `b` in a body frame whose origin sits at `frame` from the box centre.
fn inertial(x: &mut Xml, b: &BoxBody, frame: [f64; 3]) {
    x.empty(
        "inertial",
        &[
            ("pos", v3(sub(b.cg_offset_m, frame))),
            ("mass", n(b.mass_kg)),
            ("diaginertia", v3(b.inertia_kg_m2)),
        ],
    );
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Box geom of `b`, its centre at `-frame` in the body frame.
fn body_geom(x: &mut Xml, name: &str, b: &BoxBody, frame: [f64; 3]) {
    x.empty(
        "geom",
        &[
            ("name", format!("{name}_geom")),
            ("class", s("structure")),
            ("pos", v3(sub([0.0; 3], frame))),
            ("size", v3(b.size_m.map(|c| c / 2.0))),
        ],
    );
}

fn header(x: &mut Xml, model: &str, what: &str) {
    x.open("mujoco", &[("model", s(model))]);
    x.comment(&format!(
        "Generated by stagesim (mechanism::mjcf) - {what}. Units: SI throughout (m, kg, s, N, \
         N/m, kg m^2, rad). Axis +z is the stack axis; body frames sit at the box centres."
    ));
}

fn option(x: &mut Xml, timestep_s: f64, integrator: &str, contact: bool) {
    x.comment(&format!(
        "timestep {} s, {integrator} integrator, zero gravity (orbit), Newton solver",
        n(timestep_s)
    ));
    x.open(
        "option",
        &[
            ("timestep", n(timestep_s)),
            ("gravity", s("0 0 0")),
            ("integrator", s(integrator)),
            ("solver", s("Newton")),
            ("tolerance", s("1e-12")),
            ("iterations", s("100")),
        ],
    );
    let mut flags = vec![("energy", s("enable"))];
    if !contact {
        flags.push(("contact", s("disable")));
    }
    x.empty("flag", &flags);
    x.close("option");
}

/// Name of the body beneath `stage_k` (1-based) in a stack of `n` stages.
pub fn lower_body_name(k: usize, n: usize) -> String {
    if k >= n { s("bus") } else { format!("stage_{}", k + 1) }
}

/// The ejection model of interface `k` (1-based; `k = 1` ejects the outermost stage, the model of
/// `models/mjcf/stack_3u.xml`), with timestep `timestep_s`.
pub fn ejection_mjcf(
    design: &StackDesign,
    k: usize,
    timestep_s: f64,
) -> Result<String, MechanismError> {
    design.validate()?;
    let n_st = design.stage_count();
    check_range("ejected_stage", k as f64, 1.0, n_st as f64)?;
    check_range("timestep_s", timestep_s, 1e-7, WIRE_SOLREF_TIMECONST_S / 2.0)?;
    let it = &design.interface;
    let lower = lower_body_name(k, n_st);
    let mut x = Xml::new();
    header(
        &mut x,
        &format!("stagesim stack, ejection of stage_{k} of {n_st}"),
        &format!(
            "ejection of stage_{k} (interface {k}) from the bus carrying stages {}..{n_st}",
            k + 1
        ),
    );
    x.empty("compiler", &[("angle", s("radian")), ("autolimits", s("true"))]);
    option(&mut x, timestep_s, "Euler", true);
    x.open("custom", &[]);
    x.comment("which stage this model ejects (read back by the simulator)");
    x.empty("numeric", &[("name", s("ejected_stage")), ("data", format!("{k}"))]);
    x.comment("routing-switch plunger travel, m: control passes on when the gap grows by more");
    x.empty("numeric", &[("name", s("plunger_travel_m")), ("data", n(it.plunger_travel_m))]);
    x.close("custom");

    x.open("default", &[]);
    x.open("default", &[("class", s("structure"))]);
    x.comment("stage and bus boxes: rigid contact geometry for re-contact detection");
    x.empty(
        "geom",
        &[
            ("type", s("box")),
            ("contype", s("1")),
            ("conaffinity", s("1")),
            ("condim", s("3")),
            ("friction", s("0.3 0.005 0.0001")),
            ("margin", s("0")),
            ("rgba", s("0.7 0.7 0.75 0.6")),
        ],
    );
    x.close("default");
    x.open("default", &[("class", s("wire"))]);
    x.comment(&format!(
        "fuse wires: connect equalities, time constant {} s, critically damped",
        n(WIRE_SOLREF_TIMECONST_S)
    ));
    x.empty(
        "equality",
        &[
            ("solref", format!("{} 1", n(WIRE_SOLREF_TIMECONST_S))),
            ("solimp", s("0.99 0.999 0.0001 0.5 2")),
        ],
    );
    x.empty("site", &[("type", s("sphere")), ("size", s("0.002")), ("rgba", s("0.9 0.5 0.1 1"))]);
    x.close("default");
    x.open("default", &[("class", s("spring"))]);
    x.comment("compression springs: undamped spatial tendons, dead band [free length, 1000 m]");
    x.empty("tendon", &[("width", s("0.002")), ("damping", s("0")), ("rgba", s("0.2 0.6 0.9 1"))]);
    x.empty("site", &[("type", s("sphere")), ("size", s("0.0015")), ("rgba", s("0.2 0.6 0.9 1"))]);
    x.close("default");
    x.open("default", &[("class", s("switch"))]);
    x.comment("routing-switch plunger tip (upper) and housing (lower)");
    x.empty(
        "site",
        &[("type", s("box")), ("size", s("0.002 0.002 0.0005")), ("rgba", s("0.1 0.8 0.2 1"))],
    );
    x.close("default");
    x.close("default");

    x.open("worldbody", &[]);
    let bus_top = design.bus.size_m[2] / 2.0;
    x.comment(&format!(
        "bus: {} kg, {} m box; stages {}..{n_st} ride on it rigidly (remaining stack {} kg)",
        n(design.bus.mass_kg),
        v3(design.bus.size_m),
        k + 1,
        n(design.remaining_mass_kg(k))
    ));
    // Free bodies have their frame at their centre of mass, so the free joint's linear velocity is
    // the centre-of-mass velocity and linear momentum is integrated exactly.
    let m_rem = design.remaining_mass_kg(k);
    let mut o = design.bus.cg_offset_m.map(|c| c * design.bus.mass_kg);
    for i in k + 1..=n_st {
        let st = &design.stages[i - 1];
        let c =
            [st.cg_offset_m[0], st.cg_offset_m[1], st.cg_offset_m[2] + design.stage_center_z_m(i)];
        for a in 0..3 {
            o[a] += st.mass_kg * c[a];
        }
    }
    let o = o.map(|c| c / m_rem);
    x.comment(&format!("bus frame at the remaining stack's centre of mass {} m", v3(o)));
    x.open("body", &[("name", s("bus")), ("pos", v3(o))]);
    x.empty("freejoint", &[("name", s("bus_free"))]);
    inertial(&mut x, &design.bus, o);
    body_geom(&mut x, "bus", &design.bus, o);
    let (lower_top_local, lower_frame) =
        if k >= n_st { (bus_top, o) } else { (design.stages[k].size_m[2] / 2.0, [0.0; 3]) };
    let lower_sites = |x: &mut Xml| {
        for (j, p) in it.wire_positions_m.iter().enumerate() {
            x.empty(
                "site",
                &[
                    ("name", format!("wire_{k}_{}_lower", suffix(j))),
                    ("class", s("wire")),
                    ("pos", v3(sub([p[0], p[1], lower_top_local], lower_frame))),
                ],
            );
        }
        for (j, sp) in it.springs.iter().enumerate() {
            let seat = sp.free_length_m - sp.preload_compression_m - it.standoff_m;
            x.empty(
                "site",
                &[
                    ("name", format!("spring_{k}_{}_lower", suffix(j))),
                    ("class", s("spring")),
                    (
                        "pos",
                        v3(sub(
                            [sp.position_m[0], sp.position_m[1], lower_top_local - seat],
                            lower_frame,
                        )),
                    ),
                ],
            );
        }
        let p = it.switch_position_m;
        x.empty(
            "site",
            &[
                ("name", format!("switch_{k}_lower")),
                ("class", s("switch")),
                ("pos", v3(sub([p[0], p[1], lower_top_local], lower_frame))),
            ],
        );
    };
    if k >= n_st {
        lower_sites(&mut x);
    }
    for i in (k + 1..=n_st).rev() {
        let st = &design.stages[i - 1];
        x.comment(&format!("stage_{i}: {} kg, held (no joint)", n(st.mass_kg)));
        x.open(
            "body",
            &[
                ("name", format!("stage_{i}")),
                ("pos", v3(sub([0.0, 0.0, design.stage_center_z_m(i)], o))),
            ],
        );
        inertial(&mut x, st, [0.0; 3]);
        body_geom(&mut x, &format!("stage_{i}"), st, [0.0; 3]);
        if i == k + 1 {
            lower_sites(&mut x);
        }
        x.close("body");
    }
    x.close("body");

    let st = &design.stages[k - 1];
    let hz = st.size_m[2] / 2.0;
    x.comment(&format!(
        "stage_{k}: {} kg, {} m box, held by {} fuse wires across a {} m stand-off",
        n(st.mass_kg),
        v3(st.size_m),
        it.wire_positions_m.len(),
        n(it.standoff_m)
    ));
    let cg = st.cg_offset_m;
    x.open(
        "body",
        &[
            ("name", format!("stage_{k}")),
            ("pos", v3([cg[0], cg[1], cg[2] + design.stage_center_z_m(k)])),
        ],
    );
    x.empty("freejoint", &[("name", format!("stage_{k}_free"))]);
    inertial(&mut x, st, cg);
    body_geom(&mut x, &format!("stage_{k}"), st, cg);
    for (j, p) in it.wire_positions_m.iter().enumerate() {
        x.empty(
            "site",
            &[
                ("name", format!("wire_{k}_{}_upper", suffix(j))),
                ("class", s("wire")),
                ("pos", v3(sub([p[0], p[1], -hz], cg))),
            ],
        );
    }
    for (j, sp) in it.springs.iter().enumerate() {
        x.empty(
            "site",
            &[
                ("name", format!("spring_{k}_{}_upper", suffix(j))),
                ("class", s("spring")),
                ("pos", v3(sub([sp.position_m[0], sp.position_m[1], -hz], cg))),
            ],
        );
    }
    let p = it.switch_position_m;
    x.empty(
        "site",
        &[
            ("name", format!("switch_{k}_upper")),
            ("class", s("switch")),
            ("pos", v3(sub([p[0], p[1], -hz], cg))),
        ],
    );
    x.close("body");
    x.close("worldbody");

    x.open("tendon", &[]);
    for (j, sp) in it.springs.iter().enumerate() {
        x.comment(&format!(
            "spring_{k}_{}: {} N/m, free length {} m, held at {} m (preload {} N)",
            suffix(j),
            n(sp.stiffness_n_per_m),
            n(sp.free_length_m),
            n(sp.free_length_m - sp.preload_compression_m),
            n(sp.preload_n())
        ));
        x.open(
            "spatial",
            &[
                ("name", format!("spring_{k}_{}", suffix(j))),
                ("class", s("spring")),
                ("stiffness", n(sp.stiffness_n_per_m)),
                ("springlength", format!("{} {}", n(sp.free_length_m), n(DEAD_BAND_END_M))),
            ],
        );
        x.empty("site", &[("site", format!("spring_{k}_{}_lower", suffix(j)))]);
        x.empty("site", &[("site", format!("spring_{k}_{}_upper", suffix(j)))]);
        x.close("spatial");
    }
    x.close("tendon");

    x.open("equality", &[]);
    x.comment(
        "release a wire by deactivating its equality (viewer: Equality panel; API: eq_active = 0)",
    );
    for (j, p) in it.wire_positions_m.iter().enumerate() {
        x.empty(
            "connect",
            &[
                ("name", format!("wire_{k}_{}", suffix(j))),
                ("class", s("wire")),
                ("body1", format!("stage_{k}")),
                ("body2", lower.clone()),
                ("anchor", v3(sub([p[0], p[1], -hz], cg))),
            ],
        );
    }
    x.close("equality");
    x.close("mujoco");
    Ok(x.finish())
}

/// The modal model: bus fixed to the world, each stage on an axial slide joint, each wire a linear
/// spatial-tendon spring of `wire_stiffness_n_per_m` (`A E / L`, thesis eq. 2.3), RK4 at
/// `timestep_s`. Springs are left out: 500 N/m beside ~1e6 N/m wires (documented).
pub fn modal_mjcf(
    design: &StackDesign,
    wire_stiffness_n_per_m: f64,
    timestep_s: f64,
) -> Result<String, MechanismError> {
    design.validate()?;
    check_positive("wire_stiffness_n_per_m", wire_stiffness_n_per_m)?;
    check_range("timestep_s", timestep_s, 1e-8, 1e-3)?;
    let it = &design.interface;
    let n_st = design.stage_count();
    let mut x = Xml::new();
    header(
        &mut x,
        &format!("stagesim stack, modal model of {n_st} stages"),
        "small-amplitude axial model: bus fixed, stages on slide joints, wires as linear springs",
    );
    x.empty("compiler", &[("angle", s("radian")), ("autolimits", s("true"))]);
    option(&mut x, timestep_s, "RK4", false);
    x.open("default", &[]);
    x.open("default", &[("class", s("structure"))]);
    x.empty(
        "geom",
        &[
            ("type", s("box")),
            ("contype", s("0")),
            ("conaffinity", s("0")),
            ("rgba", s("0.7 0.7 0.75 0.6")),
        ],
    );
    x.close("default");
    x.open("default", &[("class", s("wire"))]);
    x.comment(&format!(
        "fuse wires: linear springs A E / L = {} N/m each, undamped",
        n(wire_stiffness_n_per_m)
    ));
    x.empty("tendon", &[("width", s("0.001")), ("damping", s("0")), ("rgba", s("0.9 0.5 0.1 1"))]);
    x.empty("site", &[("type", s("sphere")), ("size", s("0.002")), ("rgba", s("0.9 0.5 0.1 1"))]);
    x.close("default");
    x.open("default", &[("class", s("axial"))]);
    x.comment("axial degree of freedom of a stage, undamped");
    x.empty(
        "joint",
        &[("type", s("slide")), ("axis", s("0 0 1")), ("damping", s("0")), ("armature", s("0"))],
    );
    x.close("default");
    x.close("default");

    x.open("worldbody", &[]);
    x.comment(&format!("bus: fixed base (thesis eq. 2.3 boundary), {} kg", n(design.bus.mass_kg)));
    x.open("body", &[("name", s("bus")), ("pos", s("0 0 0"))]);
    inertial(&mut x, &design.bus, [0.0; 3]);
    body_geom(&mut x, "bus", &design.bus, [0.0; 3]);
    let top = design.bus.size_m[2] / 2.0;
    for (j, p) in it.wire_positions_m.iter().enumerate() {
        x.empty(
            "site",
            &[
                ("name", format!("wire_{n_st}_{}_lower", suffix(j))),
                ("class", s("wire")),
                ("pos", v3([p[0], p[1], top])),
            ],
        );
    }
    x.close("body");
    for i in (1..=n_st).rev() {
        let st = &design.stages[i - 1];
        let hz = st.size_m[2] / 2.0;
        x.comment(&format!("stage_{i}: {} kg", n(st.mass_kg)));
        x.open(
            "body",
            &[("name", format!("stage_{i}")), ("pos", v3([0.0, 0.0, design.stage_center_z_m(i)]))],
        );
        x.empty("joint", &[("name", format!("stage_{i}_axial")), ("class", s("axial"))]);
        inertial(&mut x, st, [0.0; 3]);
        body_geom(&mut x, &format!("stage_{i}"), st, [0.0; 3]);
        for (j, p) in it.wire_positions_m.iter().enumerate() {
            x.empty(
                "site",
                &[
                    ("name", format!("wire_{i}_{}_upper", suffix(j))),
                    ("class", s("wire")),
                    ("pos", v3([p[0], p[1], -hz])),
                ],
            );
            if i > 1 {
                x.empty(
                    "site",
                    &[
                        ("name", format!("wire_{}_{}_lower", i - 1, suffix(j))),
                        ("class", s("wire")),
                        ("pos", v3([p[0], p[1], hz])),
                    ],
                );
            }
        }
        x.close("body");
    }
    x.close("worldbody");
    x.open("tendon", &[]);
    for i in 1..=n_st {
        for j in 0..it.wire_positions_m.len() {
            x.open(
                "spatial",
                &[
                    ("name", format!("wire_{i}_{}", suffix(j))),
                    ("class", s("wire")),
                    ("stiffness", n(wire_stiffness_n_per_m)),
                    ("springlength", n(it.standoff_m)),
                ],
            );
            x.empty("site", &[("site", format!("wire_{i}_{}_lower", suffix(j)))]);
            x.empty("site", &[("site", format!("wire_{i}_{}_upper", suffix(j)))]);
            x.close("spatial");
        }
    }
    x.close("tendon");
    x.close("mujoco");
    Ok(x.finish())
}

/// Names found in an MJCF, by element kind (what the simulator looks elements up by).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MjcfNames {
    /// `<body name=...>`.
    pub bodies: BTreeSet<String>,
    /// `<geom name=...>` (outside `<default>`).
    pub geoms: BTreeSet<String>,
    /// `<site name=...>` (outside `<default>`).
    pub sites: BTreeSet<String>,
    /// `<spatial>`/`<fixed>` tendon names.
    pub tendons: BTreeSet<String>,
    /// `<connect>`/`<weld>` equality names.
    pub equalities: BTreeSet<String>,
    /// `<numeric name=... data=...>` custom values.
    pub numerics: Vec<(String, String)>,
}

/// Elements of an ejection model, found by name.
#[derive(Debug, Clone, PartialEq)]
pub struct EjectionLayout {
    /// The ejected stage, 1-based.
    pub stage: usize,
    /// Name of the body beneath it (`stage_{k+1}` or `bus`).
    pub lower: String,
    /// Spring tendons `spring_k_*`, sorted.
    pub springs: Vec<String>,
    /// Wire equalities `wire_k_*`, sorted.
    pub wires: Vec<String>,
    /// Routing-switch plunger travel, m.
    pub plunger_travel_m: f64,
}

/// Collect the names of `xml` (file name `file` for messages).
pub fn read_names(xml: &str, file: &str) -> Result<MjcfNames, MechanismError> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = MjcfNames::default();
    let mut default_depth = 0usize;
    let xml_err = |e: &dyn std::fmt::Display| MechanismError::Xml {
        file: file.to_string(),
        reason: e.to_string(),
    };
    loop {
        let ev = reader.read_event().map_err(|e| xml_err(&e))?;
        let (e, is_start) = match &ev {
            Event::Start(e) => (e, true),
            Event::Empty(e) => (e, false),
            Event::End(e) => {
                if e.name().as_ref() == "default" {
                    default_depth = default_depth.saturating_sub(1);
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let tag = e.name().as_ref().to_string();
        if tag == "default" {
            if is_start {
                default_depth += 1;
            }
            continue;
        }
        if default_depth > 0 {
            continue;
        }
        let mut name = None;
        let mut data = None;
        for a in e.attributes() {
            let a = a.map_err(|e| xml_err(&e))?;
            let v = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|e| xml_err(&e))?
                .into_owned();
            match a.key.as_ref() {
                "name" => name = Some(v),
                "data" => data = Some(v),
                _ => {}
            }
        }
        let Some(name) = name else { continue };
        match tag.as_str() {
            "body" => {
                out.bodies.insert(name);
            }
            "geom" => {
                out.geoms.insert(name);
            }
            "site" => {
                out.sites.insert(name);
            }
            "spatial" | "fixed" => {
                out.tendons.insert(name);
            }
            "connect" | "weld" => {
                out.equalities.insert(name);
            }
            "numeric" => out.numerics.push((name, data.unwrap_or_default())),
            _ => {}
        }
    }
    Ok(out)
}

/// Find the elements of an ejection model in `xml`; a clear error names any missing one.
pub fn read_ejection_layout(xml: &str, file: &str) -> Result<EjectionLayout, MechanismError> {
    let names = read_names(xml, file)?;
    let missing = |kind, name: String, why| MechanismError::MissingElement {
        file: file.to_string(),
        kind,
        name,
        why,
    };
    let numeric = |key: &str| {
        names.numerics.iter().find(|(k, _)| k == key).map(|(_, v)| v.trim().to_string())
    };
    let stage_text = numeric("ejected_stage")
        .ok_or_else(|| missing("custom numeric", s("ejected_stage"), "which stage is ejected"))?;
    let stage: usize = stage_text.parse().map_err(|_| MechanismError::Xml {
        file: file.to_string(),
        reason: format!("custom numeric `ejected_stage` = `{stage_text}` is not a stage number"),
    })?;
    let plunger_travel_m = match numeric("plunger_travel_m") {
        Some(t) => t.parse().map_err(|_| MechanismError::Xml {
            file: file.to_string(),
            reason: format!("custom numeric `plunger_travel_m` = `{t}` is not a number"),
        })?,
        None => {
            return Err(missing(
                "custom numeric",
                s("plunger_travel_m"),
                "routing-switch closing time",
            ));
        }
    };
    let upper = format!("stage_{stage}");
    for (b, why) in [(s("bus"), "the spacecraft"), (upper.clone(), "the ejected stage")] {
        if !names.bodies.contains(&b) {
            return Err(missing("body", b, why));
        }
    }
    let lower = if names.bodies.contains(&format!("stage_{}", stage + 1)) {
        format!("stage_{}", stage + 1)
    } else {
        s("bus")
    };
    for g in [format!("{upper}_geom"), format!("{lower}_geom")] {
        if !names.geoms.contains(&g) {
            return Err(missing("geom", g, "clearance and re-contact"));
        }
    }
    for site in [format!("switch_{stage}_upper"), format!("switch_{stage}_lower")] {
        if !names.sites.contains(&site) {
            return Err(missing("site", site, "routing-switch gap"));
        }
    }
    let prefix_s = format!("spring_{stage}_");
    let springs: Vec<String> =
        names.tendons.iter().filter(|t| t.starts_with(&prefix_s)).cloned().collect();
    let prefix_w = format!("wire_{stage}_");
    let wires: Vec<String> =
        names.equalities.iter().filter(|t| t.starts_with(&prefix_w)).cloned().collect();
    if wires.is_empty() {
        return Err(missing(
            "equality",
            format!("{prefix_w}a"),
            "the fuse wires holding the stage",
        ));
    }
    if springs.is_empty() {
        return Err(missing("tendon", format!("{prefix_s}a"), "the ejection springs"));
    }
    Ok(EjectionLayout { stage, lower, springs, wires, plunger_travel_m })
}
