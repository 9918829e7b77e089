//! modelDescription.xml, written with quick-xml from [`crate::vars::VARIABLES`] (FMI 2.0 section
//! 2.2): Co-Simulation capabilities, unit definitions with display units, enumeration types, log
//! categories, the default experiment, every variable and the model structure. The GUID is a
//! name-based UUID of the table, so it changes whenever the interface does.

use crate::log::Category;
use crate::vars::{
    self, Access, Causality, ENUM_TYPES, Kind, UNITS, VARIABLES, Variable, default_parameters,
};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use staging::model::{Inputs, Parameters};
use std::fmt::Write as _;
use std::io;

/// `modelName` and `modelIdentifier` (the shared library is `<modelIdentifier>.so`).
pub const MODEL_IDENTIFIER: &str = "StagedPropulsion";

/// Communication step size of the default experiment, s. The model resolves every event inside a
/// step, so results do not depend on it; one hour keeps an importer's recorded output small.
pub const DEFAULT_STEP_SIZE: f64 = staging::constants::HOUR;

/// The start value of a row as the XML writes it (`None` for outputs and calculated values).
pub fn start_value(var: &Variable) -> Option<f64> {
    start_value_in(var, &default_parameters())
}

/// The start value of a row for an FMU whose parameters start at `p` (see [`crate::start`]).
pub fn start_value_in(var: &Variable, p: &Parameters) -> Option<f64> {
    match var.access {
        Access::Param { get, .. } => Some(get(p)),
        Access::Input { get, .. } => Some(get(&Inputs::default())),
        Access::FuseTime | Access::Output(_) => None,
    }
}

/// The table in a canonical text form, with the start values of `p`: everything an importer
/// can see of the interface.
fn canonical_table(p: &Parameters) -> String {
    let mut s = String::new();
    for v in VARIABLES {
        let _ = write!(
            s,
            "{}|{}|{}|{}|{}|{:?}|{:?}|{:?}|{:?}|{:?};",
            v.name,
            v.vr,
            v.kind.name(),
            v.causality.name(),
            v.variability.name(),
            v.unit,
            v.min,
            v.max,
            start_value_in(v, p),
            match v.kind {
                Kind::Enumeration(e) => Some((e.name, e.items().map(|i| i.0).collect::<Vec<_>>())),
                _ => None,
            }
        );
    }
    s
}

/// The FMU's GUID: the name-based (SHA-1, version 5) UUID of the canonical variable table.
/// Computed once per process (fmi2Instantiate compares against it, and formatting and hashing
/// the table took most of an instantiation).
pub fn guid() -> String {
    static GUID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    GUID.get_or_init(|| guid_for(&default_parameters())).clone()
}

/// The GUID of an FMU whose parameters start at `p` ([`crate::start`]): start values are part
/// of what an importer reads, so an FMU packaged for another design has another GUID, and
/// `fmi2Instantiate` recomputes it from the start values it loads.
pub fn guid_for(p: &Parameters) -> String {
    let name = format!("{MODEL_IDENTIFIER}:{}", canonical_table(p));
    format!("{{{}}}", uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, name.as_bytes()))
}

/// What modelDescription.xml says about where it comes from, besides the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Provenance {
    /// `generationDateAndTime`: when the file was written, UTC, `YYYY-MM-DDThh:mm:ssZ`.
    pub generated: String,
    /// What the FMU holds, for its `description` (the baseline, or the reviewed design).
    pub design: String,
}

/// Now, or `SOURCE_DATE_EPOCH` when set (reproducible packages), as `generationDateAndTime`
/// writes it: `YYYY-MM-DDThh:mm:ssZ`.
pub fn generation_time() -> String {
    use time::OffsetDateTime;
    let t = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .and_then(|s| OffsetDateTime::from_unix_timestamp(s).ok())
        .unwrap_or_else(OffsetDateTime::now_utc);
    let t = t.replace_nanosecond(0).unwrap_or(t);
    t.format(&time::format_description::well_known::Rfc3339)
        .unwrap_or_else(|_| "1970-01-01T00:00:00Z".into())
}

/// `version`: the crate's version with the first eight hex digits of the GUID as build
/// metadata (`0.2.0+1a2b3c4d`), so it changes whenever the interface or the start values do.
pub fn version_for(guid: &str) -> String {
    let hex: String = guid.chars().filter(char::is_ascii_hexdigit).take(8).collect();
    format!("{}+{hex}", env!("CARGO_PKG_VERSION"))
}

/// The default experiment `(start, stop, step)` in s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    /// Start time, s.
    pub start: f64,
    /// Stop time, s: the baseline's GEO escape time (computed by running the model, see
    /// [`crate::sim::baseline_escape_time`]) rounded up to a whole day.
    pub stop: f64,
    /// Communication step, s.
    pub step: f64,
}

/// Formats a real for an XML attribute (shortest representation that round-trips).
fn real(v: f64) -> String {
    crate::vars::real_text(v)
}

/// modelDescription.xml of the baseline FMU for the given default experiment.
pub fn model_description(experiment: DefaultExperiment, generated: &str) -> io::Result<String> {
    let provenance = Provenance {
        generated: generated.to_string(),
        design: "the paper's Table 1 baseline with its orbit (GEO escape)".into(),
    };
    model_description_for(&default_parameters(), experiment, &provenance)
}

/// modelDescription.xml of an FMU whose parameters start at `p` ([`crate::start`]).
pub fn model_description_for(
    p: &Parameters,
    experiment: DefaultExperiment,
    provenance: &Provenance,
) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let guid = guid_for(p);
    let version = version_for(&guid);
    let tool = format!("stagesim fmu {}", env!("CARGO_PKG_VERSION"));
    let description = format!(
        "Stage-based electrospray propulsion: staged firing, capacitor-fused stage release, \
         staging policies, Delta-V and success predictions, power-limited thrust, mass \
         properties, optional planar orbit (paper, thesis). Start values: {}",
        provenance.design
    );
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", guid.as_str()),
            ("description", description.as_str()),
            ("author", env!("CARGO_PKG_AUTHORS")),
            ("version", version.as_str()),
            ("copyright", concat!("Copyright the ", env!("CARGO_PKG_AUTHORS"))),
            ("license", env!("CARGO_PKG_LICENSE")),
            ("generationTool", tool.as_str()),
            ("generationDateAndTime", provenance.generated.as_str()),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("needsExecutionTool", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canInterpolateInputs", "false"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("canRunAsynchronuously", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("providesDirectionalDerivative", "false"),
                ])
                .write_empty()?;
            write_units(w)?;
            write_types(w)?;
            w.create_element("LogCategories").write_inner_content(|w| {
                for c in Category::ALL {
                    w.create_element("Category")
                        .with_attributes([("name", c.name()), ("description", c.description())])
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", real(experiment.start).as_str()),
                    ("stopTime", real(experiment.stop).as_str()),
                    ("stepSize", real(experiment.step).as_str()),
                ])
                .write_empty()?;
            w.create_element("ModelVariables").write_inner_content(|w| {
                for v in VARIABLES {
                    write_variable(w, v, p)?;
                }
                Ok(())
            })?;
            write_structure(w)
        })?;
    finish(w)
}

/// The written document as text, ending in a newline.
pub(crate) fn finish(w: Writer<Vec<u8>>) -> io::Result<String> {
    let mut text = String::from_utf8(w.into_inner())
        .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    text.push('\n');
    Ok(text)
}

fn write_units(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for u in &UNITS {
            w.create_element("Unit").with_attribute(("name", u.name)).write_inner_content(|w| {
                let mut base = w.create_element("BaseUnit");
                for (name, exp) in ["kg", "m", "s", "A"].iter().zip(u.base) {
                    if exp != 0 {
                        base = base.with_attribute((*name, exp.to_string().as_str()));
                    }
                }
                if u.name == "rad" {
                    base = base.with_attribute(("rad", "1"));
                }
                base.write_empty()?;
                for (name, factor) in u.display {
                    w.create_element("DisplayUnit")
                        .with_attributes([("name", *name), ("factor", real(*factor).as_str())])
                        .write_empty()?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_types(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for t in ENUM_TYPES {
            w.create_element("SimpleType")
                .with_attributes([("name", t.name), ("description", t.description)])
                .write_inner_content(|w| {
                    w.create_element("Enumeration").write_inner_content(|w| {
                        for (i, (name, desc)) in t.items().enumerate() {
                            w.create_element("Item")
                                .with_attributes([
                                    ("name", name),
                                    ("value", (i + 1).to_string().as_str()),
                                    ("description", desc),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_variable(w: &mut Writer<Vec<u8>>, v: &Variable, p: &Parameters) -> io::Result<()> {
    let vr = v.vr.to_string();
    let mut sv = w.create_element("ScalarVariable").with_attributes([
        ("name", v.name),
        ("valueReference", vr.as_str()),
        ("description", v.description),
        ("causality", v.causality.name()),
        ("variability", v.variability.name()),
    ]);
    match v.causality {
        Causality::Parameter => sv = sv.with_attribute(("initial", "exact")),
        Causality::CalculatedParameter | Causality::Output => {
            sv = sv.with_attribute(("initial", "calculated"))
        }
        Causality::Input => {}
    }
    let start = start_value_in(v, p);
    sv.write_inner_content(|w| {
        let mut attrs: Vec<(&str, String)> = Vec::new();
        let element = match v.kind {
            Kind::Real => {
                if let Some(u) = v.unit {
                    attrs.push(("unit", u.to_string()));
                }
                if let Some(d) = v.display_unit {
                    attrs.push(("displayUnit", d.to_string()));
                }
                for (key, val) in [("min", v.min), ("max", v.max), ("nominal", v.nominal)] {
                    if let Some(x) = val {
                        attrs.push((key, real(x)));
                    }
                }
                if let Some(s) = start {
                    attrs.push(("start", real(s)));
                }
                "Real"
            }
            Kind::Integer => {
                for (key, val) in [("min", v.min), ("max", v.max)] {
                    if let Some(x) = val {
                        attrs.push((key, format!("{}", x as i64)));
                    }
                }
                if let Some(s) = start {
                    attrs.push(("start", format!("{}", s as i64)));
                }
                "Integer"
            }
            Kind::Boolean => {
                if let Some(s) = start {
                    attrs.push(("start", (s != 0.0).to_string()));
                }
                "Boolean"
            }
            Kind::Enumeration(t) => {
                attrs.push(("declaredType", t.name.to_string()));
                if let Some(s) = start {
                    attrs.push(("start", format!("{}", s as i64)));
                }
                "Enumeration"
            }
        };
        w.create_element(element)
            .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
            .write_empty()?;
        Ok(())
    })?;
    Ok(())
}

/// One `<Unknown>`: its 1-based variable index and the indices it depends on (ascending).
pub type Dependencies = (usize, Vec<usize>);

/// The `<ModelStructure>` dependencies, from the table: `(outputs, initial unknowns)`.
///
/// `<Outputs>`: every output with `dependencies=""`. In FMI 2.0 (section 2.2.8) an output's
/// dependencies list the inputs (and continuous states, not exposed here) it depends on directly;
/// an empty list means none. This Co-Simulation FMU has no direct feedthrough: an input set
/// between steps acts from the next fmi2DoStep on, so at a communication point the outputs are a
/// function of the internal state only.
///
/// `<InitialUnknowns>`: what each is computed from in initialization mode, among the knowns there
/// (inputs and `initial="exact"` parameters): an output from every parameter and input (the
/// first sample is the model built from all parameters, with the inputs applied at t = 0);
/// `staging.fuseTime` from [`vars::FUSE_TIME_DEPENDS_ON`].
pub fn structure_dependencies() -> (Vec<Dependencies>, Vec<Dependencies>) {
    let knowns: Vec<usize> = VARIABLES
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        .map(vars::index)
        .collect();
    let index_of = |name: &str| VARIABLES.iter().find(|v| v.name == name).map(vars::index);
    let mut fuse: Vec<usize> =
        vars::FUSE_TIME_DEPENDS_ON.iter().filter_map(|n| index_of(n)).collect();
    fuse.sort_unstable();
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (vars::index(v), Vec::new()))
        .collect();
    let initial = VARIABLES
        .iter()
        .filter_map(|v| match v.causality {
            Causality::Output => Some((vars::index(v), knowns.clone())),
            Causality::CalculatedParameter => Some((vars::index(v), fuse.clone())),
            _ => None,
        })
        .collect();
    (outputs, initial)
}

fn write_structure(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let (outputs, initial) = structure_dependencies();
    let list = |deps: &[usize]| deps.iter().map(usize::to_string).collect::<Vec<_>>().join(" ");
    w.create_element("ModelStructure").write_inner_content(|w| {
        for (element, unknowns) in [("Outputs", &outputs), ("InitialUnknowns", &initial)] {
            w.create_element(element).write_inner_content(|w| {
                for (i, deps) in unknowns {
                    w.create_element("Unknown")
                        .with_attributes([
                            ("index", i.to_string().as_str()),
                            ("dependencies", list(deps).as_str()),
                        ])
                        .write_empty()?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}
