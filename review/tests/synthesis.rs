//! Design synthesis (`review::synthesis`): a design one change from passing is repaired to no
//! FAIL, with the change as a partial scenario; a mass budget no design can meet ends with the
//! binding rows named, with values and limits.

use review::checks::Verdict;
use review::report::{Observer, ReviewOptions, review};
use review::synthesis::synthesize;
use review::{Design, Scenario};

struct Quiet;
impl Observer for Quiet {}

const PASSABLE: &str = include_str!("data/passable.toml");
const QUICK: ReviewOptions = ReviewOptions { quick: true, seed: 1 };

#[test]
fn a_design_one_change_from_passing_is_repaired() {
    let s = Scenario::from_toml(PASSABLE).unwrap();
    let before = review(&Design::resolve(&s).unwrap(), &QUICK, &Quiet);
    let fails: Vec<&str> = before
        .checks
        .iter()
        .filter(|c| c.verdict == Verdict::Fail)
        .map(|c| c.id.as_str())
        .collect();
    assert_eq!(fails, ["random-vibration"]);
    let syn = synthesize(&s, &QUICK, 6, &|_| {}).unwrap();
    assert!(syn.passes, "{:?}", syn.binding);
    assert_eq!(syn.changes.len(), 1, "{:?}", syn.changes);
    assert!(
        syn.partial_toml.contains("[staging]") && syn.partial_toml.contains("mechanisms_per_stage")
    );
    // The partial scenario laid over the input is the design: reviewed again, nothing FAILs.
    let text = format!("{}\n", s.to_toml());
    let mut table: toml::Table = toml::from_str(&text).unwrap();
    let partial: toml::Table = toml::from_str(&syn.partial_toml).unwrap();
    for (section, keys) in partial {
        let t = table.get_mut(&section).unwrap().as_table_mut().unwrap();
        for (k, v) in keys.as_table().unwrap() {
            t.insert(k.clone(), v.clone());
        }
    }
    let after = Scenario::from_toml(&toml::to_string(&table).unwrap()).unwrap();
    let r = review(&Design::resolve(&after).unwrap(), &QUICK, &Quiet);
    assert!(r.checks.iter().all(|c| c.verdict != Verdict::Fail));
}

#[test]
fn a_mass_budget_too_small_names_the_binding_rows() {
    let text = format!("{PASSABLE}\n[spacecraft]\ninitial_mass_kg = 0.5\n");
    let s = Scenario::from_toml(&text).unwrap();
    let syn = synthesize(&s, &QUICK, 4, &|_| {}).unwrap();
    assert!(!syn.passes);
    let mass = syn.binding.iter().find(|b| b.id == "stack-mass").expect("the mass binds");
    assert!(mass.value_text.contains("kg") && mass.limit_text.contains("kg"), "{mass:?}");
    assert!(mass.fix.is_some(), "the binding row says why no change frees it");
}
