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
    let cs = md.co_simulation.expect("CoSimulation element");
    assert_eq!(cs.model_identifier, fmu::xml::MODEL_IDENTIFIER);
    let ex = md.default_experiment.expect("DefaultExperiment");
    // The stop time is the baseline's escape time rounded up to a day: 100..200 days (paper section
    // VI: about 157 days of firing for 7.55 stages).
    let stop = ex.stop_time.expect("stopTime");
    assert!((100.0 * 86_400.0..200.0 * 86_400.0).contains(&stop), "stopTime {stop} s");
}

#[test]
fn guid_is_stable_and_value_references_unique() {
    assert_eq!(fmu::xml::guid(), fmu::xml::guid());
    let mut vrs: Vec<u32> = VARIABLES.iter().map(|v| v.vr).collect();
    vrs.sort_unstable();
    vrs.dedup();
    assert_eq!(vrs.len(), VARIABLES.len());
}
