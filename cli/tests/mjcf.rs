//! `stagesim mjcf --check` on the default scenario: the checked-in models/mjcf files are the
//! generator's output for the default scenario (embedded and from scenarios/3u-minimum.toml), byte
//! for byte, and an edited copy is reported as differing (non-zero exit) while it still loads.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn check(scenario: Option<&Path>, file: &Path, extra: &[&str]) -> Value {
    let (ok, j) = check_status(scenario, file, extra);
    assert!(ok, "stagesim mjcf --check failed: {j}");
    j
}

/// Runs `mjcf --check`: whether it exited 0, and its JSON.
fn check_status(scenario: Option<&Path>, file: &Path, extra: &[&str]) -> (bool, Value) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_stagesim"));
    if let Some(s) = scenario {
        cmd.arg("--scenario").arg(s);
    }
    let out = cmd
        .args(["--json", "mjcf", "--check"])
        .arg(file)
        .args(extra)
        .output()
        .expect("stagesim runs");
    let j = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!("--json prints JSON ({e}); stderr: {}", String::from_utf8_lossy(&out.stderr))
    });
    (out.status.success(), j)
}

#[test]
fn checked_in_models_match_the_default_scenario() {
    let toml = repo().join("scenarios/3u-minimum.toml");
    let ejection = repo().join("models/mjcf/stack_3u.xml");
    let modal = repo().join("models/mjcf/stack_3u_modal.xml");
    for scenario in [None, Some(toml.as_path())] {
        let j = check(scenario, &ejection, &[]);
        assert_eq!(j["identical_to_generator"], true, "stack_3u.xml vs {scenario:?}: {j}");
        assert_eq!(j["model"]["loaded"], true);
        assert_eq!(j["model"]["wires"].as_array().map(Vec::len), Some(2), "{j}");
        let j = check(scenario, &modal, &["--modal"]);
        assert_eq!(j["identical_to_generator"], true, "stack_3u_modal.xml vs {scenario:?}: {j}");
    }
}

#[test]
fn an_edited_model_is_reported_as_differing() {
    let text = std::fs::read_to_string(repo().join("models/mjcf/stack_3u.xml")).unwrap();
    let edited = text.replace("stiffness=\"500\"", "stiffness=\"520\"");
    assert_ne!(edited, text);
    let path =
        std::env::temp_dir().join(format!("stagesim-mjcf-edited-{}.xml", std::process::id()));
    std::fs::write(&path, edited).unwrap();
    let (ok, j) = check_status(None, &path, &[]);
    let _ = std::fs::remove_file(&path);
    // A differing file is a failed check: non-zero exit, the JSON still says what was found.
    assert!(!ok, "mjcf --check must exit non-zero when the file differs");
    assert_eq!(j["identical_to_generator"], false, "{j}");
    assert_eq!(j["model"]["loaded"], true, "{j}");
}
