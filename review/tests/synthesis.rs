//! Design synthesis (`review::synthesis`): within the `[design]` bounds of a near miss the search
//! finds a lighter design that passes, changing only free variables and staying inside their
//! bounds; with a bound too tight it names the binding row and the bound to relax; with a mass
//! budget no design meets it names the binding rows with values and limits.

use review::checks::Verdict;
use review::report::{Observer, ReviewOptions, review};
use review::synthesis::{SearchOptions, Synthesis, synthesize};
use review::{Design, Scenario};

struct Quiet;
impl Observer for Quiet {}

const PASSABLE: &str = include_str!("data/passable.toml");

fn search(text: &str) -> (Scenario, Synthesis) {
    let s = Scenario::from_toml(text).unwrap();
    let o = SearchOptions {
        particles: 8,
        iterations: 6,
        verify: 2,
        ..SearchOptions::new(ReviewOptions::new(true, 1))
    };
    let syn = synthesize(&s, &o, &|_| {}).unwrap();
    (s, syn)
}

/// The partial scenario laid over the input.
fn laid_over(input: &Scenario, partial: &str) -> Scenario {
    let mut table: toml::Table = toml::from_str(&input.to_toml()).unwrap();
    let partial: toml::Table = toml::from_str(partial).unwrap();
    for (section, keys) in partial {
        let t = table.get_mut(&section).unwrap().as_table_mut().unwrap();
        for (k, v) in keys.as_table().unwrap() {
            t.insert(k.clone(), v.clone());
        }
    }
    Scenario::from_toml(&toml::to_string(&table).unwrap()).unwrap()
}

#[test]
fn a_near_miss_becomes_the_lightest_passing_design_within_its_bounds() {
    let (s, syn) = search(PASSABLE);
    let before = review(&Design::resolve(&s).unwrap(), &ReviewOptions::new(true, 1), &Quiet);
    let fails: Vec<&str> = before
        .checks
        .iter()
        .filter(|c| c.verdict == Verdict::Fail)
        .map(|c| c.id.as_str())
        .collect();
    assert_eq!(fails, ["random-vibration"]);
    assert!(syn.passes, "{:?}", syn.binding);
    assert_eq!(
        syn.free,
        ["design.mechanisms_per_stage", "design.wire_diameter_mm", "design.capacitance_f"]
    );
    // Only free keys change, each within its bound.
    for c in &syn.changes {
        let v = c.to.as_float().or_else(|| c.to.as_integer().map(|i| i as f64)).unwrap();
        let (lo, hi) = match c.key.as_str() {
            "staging.mechanisms_per_stage" => (1.0, 16.0),
            "staging.wire_diameter_mm" => (0.1, 0.4),
            "staging.capacitance_f" => (1.0, 40.0),
            k => panic!("{k} is fixed but changed"),
        };
        assert!((lo..=hi).contains(&v), "{} = {v}", c.key);
    }
    // Lighter than the input (its capacitor was larger than the wires need), and the partial
    // scenario over the input is the design: reviewed again, nothing FAILs, same mass.
    let [was, now] = syn.objective_values.map(Option::unwrap);
    assert!(now < was, "{now} kg vs {was} kg");
    let r = review(
        &Design::resolve(&laid_over(&s, &syn.partial_toml)).unwrap(),
        &ReviewOptions::new(true, 1),
        &Quiet,
    );
    assert!(r.checks.iter().all(|c| c.verdict != Verdict::Fail));
    let mass = r.checks.iter().find(|c| c.id == "stack-mass").unwrap().value.unwrap();
    assert!((mass - now).abs() < 1e-12, "{mass} vs {now}");
    assert!(syn.relax.is_empty());
}

#[test]
fn a_bound_too_tight_names_the_binding_row_and_the_bound_to_relax() {
    // Six mechanisms at most, the wire and the capacitor as given: the random-vibration row
    // binds; one more mechanism is what it needs.
    let text = PASSABLE
        .replace("mechanisms_per_stage = [1, 16]", "mechanisms_per_stage = [1, 6]")
        .replace("wire_diameter_mm = [0.1, 0.4]", "wire_diameter_mm = \"fixed\"")
        .replace("capacitance_f = [1.0, 40.0]", "capacitance_f = \"fixed\"");
    let (_, syn) = search(&text);
    assert!(!syn.passes);
    let rv = syn.binding.iter().find(|b| b.id == "random-vibration").expect("it binds");
    assert!(rv.value_text.contains("MoS") && rv.limit_text.contains("MoS"), "{rv:?}");
    let relax = syn.relax.first().expect("a bound to relax");
    assert_eq!((relax.bound.as_str(), relax.end), ("design.mechanisms_per_stage", "max"));
    assert_eq!((relax.now.as_integer(), relax.to.as_integer()), (Some(6), Some(7)));
    assert!(relax.violation[1] < relax.violation[0], "{relax:?}");
}

#[test]
fn a_mass_budget_too_small_names_the_binding_rows() {
    let (_, syn) = search(&format!("{PASSABLE}\n[spacecraft]\ninitial_mass_kg = 0.5\n"));
    assert!(!syn.passes);
    let mass = syn.binding.iter().find(|b| b.id == "stack-mass").expect("the mass binds");
    assert!(mass.value_text.contains("kg") && mass.limit_text.contains("kg"), "{mass:?}");
}

#[test]
fn the_same_seed_gives_the_same_design() {
    let (_, a) = search(PASSABLE);
    let (_, b) = search(PASSABLE);
    assert_eq!(a.partial_toml, b.partial_toml);
    assert_eq!(a.evaluations, b.evaluations);
}

#[test]
fn the_screened_ejection_reads_the_reports_separation_velocity() {
    // The screening steps MuJoCo through the contact phase only; the row it judges must read
    // what the report's full span reads, or the search would pass designs the report fails.
    use review::analysis::eject::{EjectOptions, eject};
    let d = Design::resolve(&Scenario::default_scenario()).unwrap();
    let full = eject(&d, &EjectOptions::default()).unwrap();
    let screened = eject(
        &d,
        &EjectOptions {
            span: mechanism::Span::Separation,
            cross_check: false,
            ..Default::default()
        },
    )
    .unwrap();
    let v = |e: &review::analysis::eject::Eject| e.ejections[0].result.separation_velocity_m_s;
    assert!((v(&full) - v(&screened)).abs() <= 1e-9 * v(&full), "{} vs {}", v(&full), v(&screened));
}
