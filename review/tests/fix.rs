//! What would fix it: every FAIL and WARN row of the default review gets a fix; each proposed
//! change, applied as `--set` applies it, turns its row PASS at the predicted value (1 %).

use review::checks::Verdict;
use review::fix::{Fix, fixes};
use review::report::{Observer, ReviewOptions, review};
use review::{Design, Override, Scenario};

struct Quiet;
impl Observer for Quiet {}

#[test]
fn every_fail_and_warn_row_of_the_default_has_a_fix_that_works() {
    let s = Scenario::default_scenario();
    let o = ReviewOptions::new(true, 1);
    let base = review(&Design::resolve(&s).unwrap(), &o, &Quiet);
    let open: Vec<&str> = base
        .checks
        .iter()
        .filter(|c| matches!(c.verdict, Verdict::Fail | Verdict::Warn))
        .map(|c| c.id.as_str())
        .collect();
    let found = fixes(&s, &base, &o, &|_, _| {});
    assert_eq!(found.iter().map(|(id, _)| id.as_str()).collect::<Vec<_>>(), open);
    let mut changes = 0;
    for (id, f) in &found {
        match f {
            Fix::Change { set, predicted_value, text, .. } => {
                changes += 1;
                let ovs: Vec<Override> =
                    set.iter().map(|(k, v)| format!("{k}={v}").parse().unwrap()).collect();
                let after = Scenario::parse(&s.to_toml(), &ovs).unwrap();
                let r = review(&Design::resolve(&after).unwrap(), &o, &Quiet);
                let row = r.checks.iter().find(|c| &c.id == id).unwrap();
                assert_eq!(row.verdict, Verdict::Pass, "{id}: {text}");
                if let (Some(p), Some(v)) = (predicted_value, row.value) {
                    assert!((p - v).abs() <= 0.01 * p.abs(), "{id}: predicted {p}, got {v}");
                }
                println!("{id}: {text}");
            }
            Fix::None { none } => {
                assert!(!none.is_empty());
                println!("{id}: none: {none}");
            }
        }
    }
    assert!(changes >= 4, "{found:?}");
}
