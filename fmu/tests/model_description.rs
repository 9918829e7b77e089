//! modelDescription.xml parsed back with fmi-schema: it is well-formed FMI 2.0 and says what the
//! variable table says (value references, causalities, counts, model structure, GUID).

use fmu::vars::{Causality, VARIABLES};
use std::str::FromStr;

#[test]
fn model_description_parses_back_and_matches_the_table() {
    let xml = fmu::model_description_xml().expect("model description");
    let md = fmi_schema::fmi2::Fmi2ModelDescription::from_str(&xml).expect("fmi-schema parses it");
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, fmu::xml::guid());
    assert_eq!(md.model_variables.variables.len(), VARIABLES.len());
    for (sv, row) in md.model_variables.variables.iter().zip(VARIABLES.iter()) {
        assert_eq!(sv.name, row.name);
        assert_eq!(sv.value_reference, row.vr);
        assert_eq!(
            format!("{:?}", sv.causality).to_lowercase(),
            row.causality.name().to_lowercase()
        );
    }
    let outputs = VARIABLES.iter().filter(|v| v.causality == Causality::Output).count();
    assert_eq!(md.model_structure.outputs.unknowns.len(), outputs);
    assert_eq!(md.model_structure.initial_unknowns.unknowns.len(), outputs + 1);
    // Issue 15 item 5: dependencies declared. Outputs: none on inputs (no direct feedthrough),
    // written as dependencies="" (fmi-schema reads "" and a missing attribute alike, so the text
    // is checked too: a missing attribute would mean "depends on all inputs").
    for u in &md.model_structure.outputs.unknowns {
        assert!(u.dependencies.is_empty(), "output {} depends on {:?}", u.index, u.dependencies);
        let element = format!("<Unknown index=\"{}\" dependencies=\"\"/>", u.index);
        assert!(xml.contains(&element), "no {element} in modelDescription.xml");
    }
    // Initial unknowns: only knowns of initialization mode (inputs, initial="exact" parameters).
    let row = |i: u32| &VARIABLES[i as usize - 1];
    for u in &md.model_structure.initial_unknowns.unknowns {
        assert!(!u.dependencies.is_empty(), "initial unknown {} has no dependencies", u.index);
        assert!(u.dependencies.windows(2).all(|w| w[0] < w[1]), "not ascending: {u:?}");
        for d in &u.dependencies {
            assert!(
                matches!(row(*d).causality, Causality::Parameter | Causality::Input),
                "{} depends on {}, not a known",
                row(u.index).name,
                row(*d).name
            );
        }
    }
    let fuse = md
        .model_structure
        .initial_unknowns
        .unknowns
        .iter()
        .find(|u| row(u.index).name == "staging.fuseTime")
        .expect("staging.fuseTime is an initial unknown");
    let names: Vec<&str> = fuse.dependencies.iter().map(|d| row(*d).name).collect();
    assert!(names.contains(&"staging.wireTopology") && names.contains(&"staging.esr"), "{names:?}");
    assert!(!names.contains(&"staging.chargePower"), "{names:?}");
    let cs = md.co_simulation.expect("CoSimulation element");
    assert_eq!(cs.model_identifier, fmu::xml::MODEL_IDENTIFIER);
    let ex = md.default_experiment.expect("DefaultExperiment");
    // The stop time is the baseline's escape time rounded up to a day: 100..200 days (paper section
    // VI: about 157 days of firing for 7.55 stages).
    let stop = ex.stop_time.expect("stopTime");
    assert!((100.0 * 86_400.0..200.0 * 86_400.0).contains(&stop), "stopTime {stop} s");
}

/// `staging.fuseTime`'s declared dependencies are exactly the parameters that move it: each one
/// listed changes the fuse time when changed, every other parameter leaves it alone.
#[test]
fn fuse_time_depends_on_exactly_the_declared_parameters() {
    use fmu::vars::{Access, FUSE_TIME_DEPENDS_ON, Kind};
    let base = fmu::vars::default_parameters();
    let fuse =
        |p: &staging::model::Parameters| staging::model::Circuit::solve(p).map(|c| c.fuse_time);
    let t0 = fuse(&base).expect("baseline fuses");
    for v in VARIABLES {
        let Access::Param { get, set } = v.access else { continue };
        // A nearby valid value: another item, another count, or 10 % more.
        let x = get(&base);
        let changed = match v.kind {
            Kind::Enumeration(_) | Kind::Integer => {
                if v.max.is_some_and(|m| x + 1.0 <= m) {
                    x + 1.0
                } else {
                    x - 1.0
                }
            }
            Kind::Boolean => 1.0 - x,
            Kind::Real => {
                if x == 0.0 {
                    0.01
                } else {
                    x * 1.1
                }
            }
        };
        let mut p = base;
        set(&mut p, changed);
        let moved = fuse(&p) != Ok(t0);
        assert_eq!(
            moved,
            FUSE_TIME_DEPENDS_ON.contains(&v.name),
            "{}: {x} -> {changed} {} the fuse time",
            v.name,
            if moved { "moves" } else { "does not move" }
        );
    }
}

#[test]
fn guid_is_stable_and_value_references_unique() {
    assert_eq!(fmu::xml::guid(), fmu::xml::guid());
    let mut vrs: Vec<u32> = VARIABLES.iter().map(|v| v.vr).collect();
    vrs.sort_unstable();
    vrs.dedup();
    assert_eq!(vrs.len(), VARIABLES.len());
}

/// Every number in modelDescription.xml reads back to the table's bound, and none is written as
/// hundreds of digits (a `positive()` bound is 2.2250738585072014e-308, once 330 characters); the
/// range error for such a variable says "(0, inf)".
#[test]
fn bounds_are_short_and_exact() {
    let xml = fmu::model_description_xml().expect("model description");
    for attr in xml.split(" min=\"").skip(1).chain(xml.split(" max=\"").skip(1)) {
        let value = &attr[..attr.find('"').unwrap()];
        assert!(value.len() <= 24, "bound written as {} characters: {value}", value.len());
        assert!(value.parse::<f64>().is_ok(), "{value}");
    }
    assert!(xml.contains("min=\"2.2250738585072014e-308\""));
    let thrust = VARIABLES.iter().find(|v| v.name == "thruster.thrust").unwrap();
    let e = fmu::vars::check(thrust, -1e-3).unwrap_err();
    assert!(e.contains("expected (0, inf) N"), "{e}");
    let e = fmu::vars::check(thrust, -1e-300).unwrap_err();
    assert!(e.contains("= -1e-300 N"), "{e}");
}

/// Issue 23: the provenance attributes, and an FMU packaged for another design (`stagesim ssp`)
/// declares that design's start values under its own GUID, which the start-values file it carries
/// reproduces.
#[test]
fn metadata_and_a_design_specific_description() {
    let xml = fmu::model_description_xml().expect("model description");
    let md = fmi_schema::fmi2::Fmi2ModelDescription::from_str(&xml).expect("fmi-schema parses it");
    assert_eq!(md.author.as_deref(), Some(env!("CARGO_PKG_AUTHORS")));
    assert_eq!(md.license.as_deref(), Some(env!("CARGO_PKG_LICENSE")));
    let guid = fmu::xml::guid();
    assert_eq!(md.version.as_deref(), Some(fmu::xml::version_for(&guid).as_str()));
    assert!(md.version.as_deref().unwrap().starts_with(env!("CARGO_PKG_VERSION")));
    let when = md.generation_date_and_time.expect("generationDateAndTime");
    // YYYY-MM-DDThh:mm:ssZ
    assert_eq!(when.len(), 20, "{when}");
    assert!(when.ends_with('Z') && &when[4..5] == "-" && &when[10..11] == "T", "{when}");

    let p = staging::model::Parameters {
        policy: staging::model::Policy::HoldAndEject,
        stage_count: 6,
        ..fmu::vars::default_parameters()
    };
    let (text, experiment) = fmu::model_description_xml_for(&p, "a test design").unwrap();
    let other = fmi_schema::fmi2::Fmi2ModelDescription::from_str(&text).unwrap();
    assert_ne!(other.guid, guid);
    assert_eq!(other.guid, fmu::xml::guid_for(&p));
    assert_eq!(fmu::xml::guid_for(&fmu::start::parse(&fmu::start::write(&p)).unwrap()), other.guid);
    assert!(text.contains("a test design"));
    let start = |name: &str| {
        let at = text.find(&format!("name=\"{name}\"")).unwrap();
        let tail = &text[at..];
        let s = tail.find("start=\"").unwrap() + 7;
        tail[s..s + tail[s..].find('"').unwrap()].to_string()
    };
    assert_eq!(start("staging.policy"), "3");
    assert_eq!(start("stage.count"), "6");
    // Six stages escape sooner or not at all; either way the experiment ends within the run.
    assert!(experiment.stop > 0.0 && experiment.stop <= 3650.0 * 86_400.0);
}
