//! `stagesim report --out DIR` owns the files it wrote, never the folder: a user's file in the
//! report folder or a section folder survives any number of reports, a file the previous report
//! wrote and this one does not is deleted, and the manifest lists exactly what was written.

use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The manifest's file name (`cli/src/cmd/report.rs`, `MANIFEST`).
const MANIFEST: &str = ".stagesim-report-manifest";

/// Runs `stagesim --out DIR report --quick [extra]`; panics with stderr when it fails.
fn report_into(dir: &Path, extra: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_stagesim"))
        .arg("--out")
        .arg(dir)
        .args(extra)
        .args(["report", "--quick"])
        .output()
        .expect("stagesim runs");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "stagesim report failed: {}\n{stderr}", out.status);
    stderr
}

/// The manifest's lines.
fn manifest(dir: &Path) -> BTreeSet<String> {
    std::fs::read_to_string(dir.join(MANIFEST))
        .expect("the report writes its manifest")
        .lines()
        .map(str::to_string)
        .collect()
}

/// Every file under `dir` (relative, `/`-separated), the manifest excepted.
fn files_under(dir: &Path) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        for e in std::fs::read_dir(dir.join(&rel)).unwrap().flatten() {
            let r = rel.join(e.file_name());
            if e.file_type().unwrap().is_dir() {
                stack.push(r);
            } else if r != Path::new(MANIFEST) {
                out.insert(r.to_string_lossy().replace('\\', "/"));
            }
        }
    }
    out
}

/// Every figure and data file report.json says the page shows.
fn page_files(dir: &Path) -> BTreeSet<String> {
    let json: Value =
        serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap();
    json["sections"]
        .as_object()
        .unwrap()
        .values()
        .flat_map(|s| s["figures"].as_array().unwrap().iter().chain(s["data"].as_array().unwrap()))
        .map(|f| f.as_str().unwrap().to_string())
        .collect()
}

#[test]
fn report_keeps_the_users_files_and_removes_only_its_own() {
    let tmp = std::env::temp_dir().join(format!("stagesim-report-out-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let dir = tmp.join("report");
    let mine = dir.join("eject").join("mine.txt");
    let mine_png = dir.join("mission").join("mine.png");
    let mine_top = dir.join("notes.md");
    std::fs::create_dir_all(mine.parent().unwrap()).unwrap();
    std::fs::create_dir_all(mine_png.parent().unwrap()).unwrap();
    std::fs::write(&mine, "my notes").unwrap();
    std::fs::write(&mine_png, "not a figure of the report").unwrap();
    std::fs::write(&mine_top, "my summary").unwrap();

    // First run: the manifest lists exactly what the report wrote, and every listed file exists.
    report_into(&dir, &[]);
    let first = manifest(&dir);
    let users: BTreeSet<String> =
        ["eject/mine.txt", "mission/mine.png", "notes.md"].into_iter().map(String::from).collect();
    let on_disk = files_under(&dir);
    assert_eq!(
        on_disk.difference(&users).cloned().collect::<BTreeSet<_>>(),
        first,
        "the manifest must list every file the report wrote and nothing else"
    );
    for f in ["index.html", "report.json", "scenario.toml", "design_checks.csv"] {
        assert!(first.contains(f), "{f} not in the manifest: {first:?}");
    }
    assert!(first.iter().any(|f| f.starts_with("eject/") && f.ends_with(".png")), "{first:?}");
    assert!(first.iter().any(|f| f.starts_with("mission/") && f.ends_with(".png")), "{first:?}");
    // The page shows the report's figures only, not a PNG the user put beside them.
    let page = page_files(&dir);
    assert!(!page.is_empty() && page.is_subset(&first), "{page:?}");
    assert!(!page.contains("mission/mine.png"), "{page:?}");

    // A file the first report wrote and the second does not write again (as when a section
    // that drew figures cannot run on the next design), and a manifest line outside what a
    // report writes, which must be left alone.
    let stale = dir.join("study").join("stale_from_last_run.png");
    std::fs::write(&stale, "drawn by the previous report").unwrap();
    let stale_only = dir.join("degrade").join("only_stale").join("old.csv");
    std::fs::create_dir_all(stale_only.parent().unwrap()).unwrap();
    std::fs::write(&stale_only, "1,2").unwrap();
    let outside = tmp.join("outside.txt");
    std::fs::write(&outside, "not the report's").unwrap();
    let user_folder = dir.join("mydata").join("keep.csv");
    std::fs::create_dir_all(user_folder.parent().unwrap()).unwrap();
    std::fs::write(&user_folder, "3,4").unwrap();
    let mut text = std::fs::read_to_string(dir.join(MANIFEST)).unwrap();
    text.push_str(
        "study/stale_from_last_run.png\ndegrade/only_stale/old.csv\n../outside.txt\nmydata/keep.csv\n",
    );
    std::fs::write(dir.join(MANIFEST), text).unwrap();

    // Second run into the same folder.
    let stderr = report_into(&dir, &[]);
    assert_eq!(std::fs::read_to_string(&mine).unwrap(), "my notes", "the user's file is lost");
    assert_eq!(std::fs::read_to_string(&mine_png).unwrap(), "not a figure of the report");
    assert_eq!(std::fs::read_to_string(&mine_top).unwrap(), "my summary");
    assert!(!stale.exists(), "a file of the previous report that this one did not write stays");
    assert!(!stale_only.exists() && !stale_only.parent().unwrap().exists(), "empty folder stays");
    assert!(outside.is_file(), "a manifest line outside the report folder was deleted");
    assert!(user_folder.is_file(), "a manifest line outside the section folders was deleted");
    assert!(stderr.contains("../outside.txt"), "the refused line is not named: {stderr}");
    let second = manifest(&dir);
    assert_eq!(second, first, "the same design writes the same files");
    for f in &second {
        assert!(dir.join(f).is_file(), "{f} is listed but missing");
    }
    assert!(!second.contains("study/stale_from_last_run.png"));

    // Third run on a design whose wires do not fuse (a 2 Ohm ESR): ejection and the separation
    // study cannot run, so their figures of the earlier runs go, the user's file stays and
    // keeps its folder, and the study folder the report alone filled is removed.
    report_into(&dir, &["--set", "staging.esr_ohm=2.0"]);
    let third = manifest(&dir);
    let gone: Vec<&String> = second.difference(&third).collect();
    assert!(gone.iter().any(|f| f.starts_with("eject/")), "{gone:?}");
    for f in &gone {
        assert!(!dir.join(f).exists(), "{f}: written by the last report, not by this one, kept");
    }
    assert_eq!(std::fs::read_to_string(&mine).unwrap(), "my notes");
    assert!(!dir.join("study").exists(), "an emptied section folder is kept");
    let mut users = users;
    users.insert("mydata/keep.csv".into());
    assert_eq!(files_under(&dir).difference(&users).cloned().collect::<BTreeSet<_>>(), third);
    std::fs::remove_dir_all(&tmp).unwrap();
}
