//! Shared by the report tests: `stagesim report --quick` into a fresh folder.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs `stagesim [--scenario FILE] --out DIR report --quick` into a fresh temporary folder named
/// after `name` and returns the folder; panics with stderr when the report is not written.
pub fn quick_report(scenario: Option<&Path>, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("stagesim-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_stagesim"));
    if let Some(s) = scenario {
        cmd.arg("--scenario").arg(s);
    }
    let out =
        cmd.arg("--out").arg(&dir).args(["report", "--quick"]).output().expect("stagesim runs");
    assert!(
        out.status.success(),
        "stagesim report failed: {}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    dir
}
