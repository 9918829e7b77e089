//! `stagesim report` end to end: the default and target scenarios produce a complete review, and a
//! deliberately bad design (12 stages on 2 mechanisms, a 2 Ohm ESR) fails the checks it should.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

mod support;

fn report(scenario: Option<&Path>, name: &str) -> (Value, PathBuf) {
    let dir = support::quick_report(scenario, name);
    let json: Value = serde_json::from_slice(
        &std::fs::read(dir.join("report.json")).expect("report.json written"),
    )
    .expect("report.json is JSON");
    (json, dir)
}

fn verdict_of<'a>(json: &'a Value, id: &str) -> Vec<&'a str> {
    json["review"]["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["id"].as_str().unwrap() == id)
        .map(|c| c["verdict"].as_str().unwrap())
        .collect()
}

fn assert_complete(json: &Value, dir: &Path) {
    let checks = json["review"]["checks"].as_array().expect("checks");
    assert!(checks.len() >= 10, "only {} checks", checks.len());
    for c in checks {
        let v = c["verdict"].as_str().unwrap();
        assert!(["PASS", "WARN", "FAIL", "N/A"].contains(&v), "verdict {v}");
        assert!(
            !c["value_text"].as_str().unwrap().starts_with("not evaluated"),
            "check {} was not evaluated: {}",
            c["name"],
            c["value_text"]
        );
        assert!(!c["source"].as_str().unwrap().is_empty(), "check {} names no source", c["name"]);
    }
    for (key, s) in json["sections"].as_object().unwrap() {
        assert!(s["error"].is_null(), "section {key} failed: {}", s["error"]);
    }
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index.html");
    assert!(
        html.contains("Design checks") && html.contains("<img src="),
        "index.html lacks checks or figures"
    );
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "index.html must not need the network"
    );
    for fig in json["sections"]
        .as_object()
        .unwrap()
        .values()
        .flat_map(|s| s["figures"].as_array().unwrap())
    {
        assert!(dir.join(fig.as_str().unwrap()).is_file(), "figure {fig} missing");
    }
}

#[test]
fn default_scenario_review() {
    let (json, dir) = report(None, "default");
    assert_complete(&json, &dir);
    // Paper Table 1 baseline: 8 stages reach GEO escape (paper section VI, eq 27: 7.55 stages).
    assert_eq!(verdict_of(&json, "delta-v-capability"), ["PASS"]);
    // thesis Table 3.2: the 8-stage stack is 1.9U of a 3U spacecraft.
    assert_eq!(verdict_of(&json, "stack-volume"), ["PASS"]);
    // The vacuum-test capacitor fuses SS304 wires (thesis 2.4.1).
    assert_eq!(verdict_of(&json, "release"), ["PASS"]);
    // VALIDATION.md: wet stages on a fixed base with 2 mechanisms fall below 100 Hz from 8 stages.
    assert_eq!(verdict_of(&json, "first-mode-fixed"), ["FAIL"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn target_scenario_review() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/3u-target.toml");
    let (json, dir) = report(Some(&path), "target");
    assert_complete(&json, &dir);
    assert_eq!(verdict_of(&json, "delta-v-capability"), ["PASS"]);
    // Two stages are a short, stiff stack.
    assert_eq!(verdict_of(&json, "first-mode-fixed"), ["PASS"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_design_fails_where_it_should() {
    let text = include_str!("../../scenarios/3u-minimum.toml")
        .replacen("count = 8 ", "count = 12 ", 1)
        .replacen("esr_ohm = 0.2 ", "esr_ohm = 2.0 ", 1);
    assert!(text.contains("count = 12 ") && text.contains("esr_ohm = 2.0 "));
    let path = std::env::temp_dir().join(format!("stagesim-bad-{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let (json, dir) = report(Some(&path), "bad");
    // VALIDATION.md: a 2 Ohm ESR does not fuse the wires.
    assert_eq!(verdict_of(&json, "release"), ["FAIL"]);
    // 12 wet stages on 2 mechanisms, fixed base: well below 100 Hz.
    assert_eq!(verdict_of(&json, "first-mode-fixed"), ["FAIL"]);
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn fail_on_gates_the_exit_status() {
    // The baseline fails checks (fixed-base first mode, random vibration): `--fail-on fail`
    // exits 1 after writing the report; without it the exit status is 0.
    let dir = std::env::temp_dir().join(format!("stagesim-report-failon-{}", std::process::id()));
    let run = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_stagesim"))
            .arg("--out")
            .arg(&dir)
            .args(["report", "--quick"])
            .args(extra)
            .output()
            .expect("stagesim runs")
    };
    assert!(run(&[]).status.success());
    let gated = run(&["--fail-on", "fail"]);
    assert_eq!(gated.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&gated.stderr).contains("check(s) FAIL (--fail-on fail)"));
    assert!(dir.join("index.html").is_file(), "the report is written before the gate");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Unit suffixes of the naming convention (ARCHITECTURE.md, "Conventions").
const UNITS: &[&str] = &[
    "_s",
    "_h",
    "_m",
    "_mm",
    "_km",
    "_m_s",
    "_m_s2",
    "_kg",
    "_n",
    "_hz",
    "_deg_s",
    "_j",
    "_v",
    "_a",
    "_ohm",
    "_f",
    "_w",
    "_u",
    "_m3",
    "_m2",
    "_k",
    "_pa",
    "_n_per_m",
    "_kg_m2",
    "_rad",
    "_m3_s2",
    "_j_per_kg",
    "_kg_sqrt",
    "_rad2_per_s2",
    "_kg_minus_half",
    "_g2_per_hz",
    "_kg_s",
    "_percent",
];

/// Names of dimensionless quantities (counts, ratios, probabilities, indices, settings).
const DIMENSIONLESS: &[&str] = &[
    "count",
    "stages",
    "stage",
    "index",
    "seed",
    "samples",
    "threads",
    "runs",
    "steps",
    "bins",
    "crossings",
    "throttle",
    "duty_cycle",
    "probability",
    "fraction",
    "sigmas",
    "sigma",
    "margin",
    "ratio",
    "gamma",
    "tau",
    "lambda",
    "c",
    "rel",
    "diff",
    "factor",
    "mechanisms",
    "wires",
    "cells",
    "events",
    "evaluations",
    "level",
    "share",
    "revolutions",
    "q",
    "quality",
    "multiple",
    "safety",
    "above",
    "below",
    "counts",
    "modes",
    "iterations",
    "substeps",
    "sum",
    "error",
    "stats",
    "rtol",
    // Rank correlation coefficients (`spearman_rho`, -1..1).
    "rho",
    // FMI variable names (`stage.dryMass`, ...): their units are declared in modelDescription.xml.
    "fmu_parameters",
];

fn has_unit(key: &str) -> bool {
    UNITS.iter().any(|u| key.ends_with(u))
        || DIMENSIONLESS.iter().any(|d| key == *d || key.split('_').any(|w| w == *d))
}

/// Numeric leaves whose key and every ancestor key lack a unit suffix or a dimensionless name.
fn unnamed(v: &Value, path: &str, named: bool, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                unnamed(x, &format!("{path}/{k}"), named || has_unit(k), out);
            }
        }
        Value::Array(a) => {
            for x in a.iter().take(2) {
                unnamed(x, &format!("{path}/[]"), named, out);
            }
        }
        Value::Number(_) if !named => out.push(path.to_string()),
        _ => {}
    }
}

#[test]
fn every_number_of_the_analyses_names_its_unit() {
    let (json, dir) = report(None, "units");
    let mut out = Vec::new();
    unnamed(&json["review"]["sections"], "", false, &mut out);
    out.sort();
    out.dedup();
    assert!(
        out.is_empty(),
        "{} numbers without a unit in their name:\n{}",
        out.len(),
        out.join("\n")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
