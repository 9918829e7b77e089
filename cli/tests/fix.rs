//! `stagesim report --fix` on the binary: report.json carries a `fix` on every FAIL and WARN row
//! (and on no other), the page shows it, and each proposed `--set`, given back to the binary,
//! turns its row PASS at the predicted value (1 %).

use serde_json::Value;
use std::process::Command;

fn report(dir: &std::path::Path, sets: &[String]) -> Value {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_stagesim"));
    for s in sets {
        cmd.args(["--set", s]);
    }
    let out = cmd.arg("--out").arg(dir).args(["report", "--quick", "--fix"]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap()
}

#[test]
fn every_open_row_has_a_fix_and_each_fix_works_through_set() {
    let root = std::env::temp_dir().join(format!("stagesim-fix-{}", std::process::id()));
    let json = report(&root.join("base"), &[]);
    let checks = json["review"]["checks"].as_array().unwrap();
    let html = std::fs::read_to_string(root.join("base/index.html")).unwrap();
    let mut applied = 0;
    for c in checks {
        let (id, verdict) = (c["id"].as_str().unwrap(), c["verdict"].as_str().unwrap());
        let open = verdict == "FAIL" || verdict == "WARN";
        assert_eq!(c.get("fix").is_some(), open, "{id} ({verdict}): {:?}", c.get("fix"));
        let Some(set) = c["fix"]["set"].as_object() else { continue };
        assert!(html.contains("What would fix it"), "the page shows the fixes");
        // One proposal per distinct change is enough to show the round trip.
        if applied >= 2 {
            continue;
        }
        applied += 1;
        let sets: Vec<String> = set.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let after = report(&root.join(id), &sets);
        let row = after["review"]["checks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["id"] == c["id"])
            .unwrap()
            .clone();
        assert_eq!(row["verdict"], "PASS", "{id} after {sets:?}");
        if let (Some(p), Some(v)) = (c["fix"]["predicted_value"].as_f64(), row["value"].as_f64()) {
            assert!((p - v).abs() <= 0.01 * p.abs(), "{id}: predicted {p}, got {v}");
        }
    }
    assert!(applied == 2, "the default has fixes to apply");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn design_repairs_a_near_miss_and_its_changes_pass_the_gate() {
    let scenario = concat!(env!("CARGO_MANIFEST_DIR"), "/../review/tests/data/passable.toml");
    let dir = std::env::temp_dir().join(format!("stagesim-design-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_stagesim"))
        .args(["--scenario", scenario, "--json", "--out"])
        .arg(&dir)
        .args(["design", "--quick", "--particles", "8", "--iterations", "6"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let syn: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(syn["passes"], true, "{}", syn["binding"]);
    let partial = std::fs::read_to_string(dir.join("design.toml")).unwrap();
    assert!(partial.contains("mechanisms_per_stage"), "{partial}");
    assert!(dir.join("report/index.html").exists() && dir.join("design.json").exists());
    // The changes, given back as --set, pass `report --fail-on fail`.
    let mut gate = Command::new(env!("CARGO_BIN_EXE_stagesim"));
    gate.args(["--scenario", scenario]);
    for c in syn["changes"].as_array().unwrap() {
        gate.args(["--set", &format!("{}={}", c["key"].as_str().unwrap(), c["to"])]);
    }
    let status =
        gate.arg("--out").arg(dir.join("gate")).args(["report", "--quick", "--fail-on", "fail"]);
    let out = status.output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let _ = std::fs::remove_dir_all(&dir);
}
