//! The SSP 1.0 files that package this FMU for a system simulator (`stagesim ssp`, issue 23):
//! a `SystemStructure.ssd` with the FMU as its one component and a `.ssv` parameter set with
//! every parameter, written from the variable table like modelDescription.xml.
//!
//! Written for what importers accept, libcosim's being the strictest (its parser matches the
//! prefixes `ssd:`, `ssc:`, `ssv:`, `osp:` literally, and it aborts on Enumeration connectors and
//! values): the four Enumeration parameters are left out of the `.ssv` (a comment names their
//! values) because the packaged FMU carries them as its start values ([`crate::start`]), and the
//! `stagingState` output has no connector.

use crate::vars::{Access, Causality, Kind, VARIABLES, Variable, real_text};
use crate::xml::{DefaultExperiment, finish};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesText, Event};
use staging::model::Parameters;
use std::io;

/// Name of the FMU inside the archive, relative to the `.ssd`.
pub const FMU_PATH: &str = "resources/StagedPropulsion.fmu";
/// Name of the parameter set inside the archive, relative to the `.ssd`.
pub const SSV_PATH: &str = "resources/StagedPropulsion.ssv";
/// The component's name in the system.
pub const COMPONENT: &str = "propulsion";

const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP_NS: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// The SSP type element of a variable (`None` for enumerations, which are left out).
fn ssc_type(v: &Variable) -> Option<&'static str> {
    match v.kind {
        Kind::Real => Some("Real"),
        Kind::Integer => Some("Integer"),
        Kind::Boolean => Some("Boolean"),
        Kind::Enumeration(_) => None,
    }
}

/// `SystemStructure.ssd`: the system `name` with the FMU as component [`COMPONENT`] (every
/// Real, Integer and Boolean input and output as a connector), bound to the parameter set at
/// [`SSV_PATH`], and `experiment` as default experiment (with libcosim's fixed-step annotation).
pub fn system_structure(name: &str, experiment: DefaultExperiment) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("ssd:SystemStructureDescription")
        .with_attributes([
            ("version", "1.0"),
            ("name", name),
            ("xmlns:ssd", SSD_NS),
            ("xmlns:ssc", SSC_NS),
            ("xmlns:ssv", SSV_NS),
            ("xmlns:osp", OSP_NS),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:System").with_attribute(("name", name)).write_inner_content(
                |w| {
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        w.create_element("ssd:Component")
                            .with_attributes([("name", COMPONENT), ("source", FMU_PATH)])
                            .write_inner_content(|w| {
                                w.create_element("ssd:Connectors").write_inner_content(|w| {
                                    for v in VARIABLES {
                                        let kind = match v.causality {
                                            Causality::Input => "input",
                                            Causality::Output => "output",
                                            _ => continue,
                                        };
                                        let Some(ty) = ssc_type(v) else { continue };
                                        w.create_element("ssd:Connector")
                                            .with_attributes([("name", v.name), ("kind", kind)])
                                            .write_inner_content(|w| {
                                                w.create_element(format!("ssc:{ty}"))
                                                    .write_empty()?;
                                                Ok(())
                                            })?;
                                    }
                                    Ok(())
                                })?;
                                w.create_element("ssd:ParameterBindings").write_inner_content(
                                    |w| {
                                        w.create_element("ssd:ParameterBinding")
                                            .with_attribute(("source", SSV_PATH))
                                            .write_empty()?;
                                        Ok(())
                                    },
                                )?;
                                Ok(())
                            })?;
                        Ok(())
                    })?;
                    Ok(())
                },
            )?;
            let start = real_text(experiment.start);
            let stop = real_text(experiment.stop);
            w.create_element("ssd:DefaultExperiment")
                .with_attributes([("startTime", start.as_str()), ("stopTime", stop.as_str())])
                .write_inner_content(|w| {
                    w.create_element("ssd:Annotations").write_inner_content(|w| {
                        w.create_element("ssc:Annotation")
                            .with_attribute(("type", "com.opensimulationplatform"))
                            .write_inner_content(|w| {
                                w.create_element("osp:Algorithm").write_inner_content(|w| {
                                    w.create_element("osp:FixedStepAlgorithm")
                                        .with_attribute((
                                            "baseStepSize",
                                            real_text(experiment.step).as_str(),
                                        ))
                                        .write_empty()?;
                                    Ok(())
                                })?;
                                Ok(())
                            })?;
                        Ok(())
                    })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    finish(w)
}

/// The `.ssv` parameter set `name`: every Real, Integer and Boolean parameter of `p`; a comment
/// gives the Enumeration parameters' values, which the packaged FMU carries as start values.
pub fn parameter_values(name: &str, p: &Parameters) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let enums: Vec<String> = crate::start::values(p)
        .filter(|(v, _)| ssc_type(v).is_none())
        .map(|(v, x)| format!("{} = {}", v.name, crate::start::text(v, x)))
        .collect();
    w.create_element("ssv:ParameterSet")
        .with_attributes([("version", "1.0"), ("name", name), ("xmlns:ssv", SSV_NS)])
        .write_inner_content(|w| {
            let note = format!(
                " Enumerations are not set here (libcosim cannot): the packaged FMU starts with {} ",
                enums.join(", ")
            );
            w.write_event(Event::Comment(BytesText::new(&note)))?;
            w.create_element("ssv:Parameters").write_inner_content(|w| {
                for v in VARIABLES {
                    let (Access::Param { get, .. }, Some(ty)) = (v.access, ssc_type(v)) else {
                        continue;
                    };
                    let x = get(p);
                    let value = match v.kind {
                        Kind::Integer => format!("{}", x as i64),
                        Kind::Boolean => (x != 0.0).to_string(),
                        _ => real_text(x),
                    };
                    w.create_element("ssv:Parameter")
                        .with_attribute(("name", v.name))
                        .write_inner_content(|w| {
                            w.create_element(format!("ssv:{ty}"))
                                .with_attribute(("value", value.as_str()))
                                .write_empty()?;
                            Ok(())
                        })?;
                }
                Ok(())
            })?;
            Ok(())
        })?;
    finish(w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::default_parameters;

    #[test]
    fn the_parameter_set_has_every_non_enumeration_parameter() {
        let p = default_parameters();
        let ssv = parameter_values("design", &p).unwrap();
        for v in VARIABLES.iter().filter(|v| v.causality == Causality::Parameter) {
            let listed = ssv.contains(&format!("name=\"{}\"", v.name));
            assert_eq!(listed, ssc_type(v).is_some(), "{}", v.name);
        }
        assert!(ssv.contains("staging.policy = fireToLifetime"));
        assert!(ssv.contains("<ssv:Boolean value=\"true\"/>"));
    }

    #[test]
    fn the_system_has_a_connector_per_input_and_output() {
        let e = DefaultExperiment { start: 0.0, stop: 86_400.0, step: 3600.0 };
        let ssd = system_structure("S", e).unwrap();
        for v in VARIABLES {
            let io = matches!(v.causality, Causality::Input | Causality::Output);
            let listed = ssd.contains(&format!("name=\"{}\" kind=", v.name));
            assert_eq!(listed, io && ssc_type(v).is_some(), "{}", v.name);
        }
        assert!(ssd.contains("baseStepSize=\"3600\"") && ssd.contains(SSV_PATH));
    }
}
