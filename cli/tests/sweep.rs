//! `stagesim sweep` on bad input: each case fails with a message naming the spec and what is
//! wrong. (The table's numbers against `stagesim.sweep` and a Dask cluster: python/tests.)

use std::process::Command;

fn sweep(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_stagesim")).args(args).output().unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn bad_specs_say_what_is_wrong_and_a_good_one_writes_its_table() {
    let dir = std::env::temp_dir().join(format!("stagesim-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    let spec = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let good = spec(
        "good.toml",
        "analyses = [\"nea\"]\n[vary]\n\"spacecraft.initial_mass_kg\" = [4.0, 6.0, -1.0]\n",
    );
    let (ok, _, err) = sweep(&["sweep", &good]);
    assert!(!ok && err.contains("needs --out DIR"), "{err}");
    let (ok, _, err) = sweep(&["--out", out, "sweep", "missing.toml"]);
    assert!(!ok && err.contains("reading the sweep spec missing.toml"), "{err}");
    for (text, says) in [
        (
            "analyses = [\"nea\"]\n[vary]\n\"stages.cnt\" = [1]\n",
            "`stages.cnt` is not a scenario key",
        ),
        ("analyses = [\"nea\"\n", "sweep spec: TOML parse error"),
        (
            "analyses = [\"nea\"]\n[options.nea]\ndry_mass = 0.2\n",
            "[options.nea]: nea options: unknown field `dry_mass`",
        ),
    ] {
        let p = spec("bad.toml", text);
        let (ok, _, err) = sweep(&["--out", out, "sweep", &p]);
        assert!(!ok && err.contains(says) && err.contains("bad.toml"), "{text}: {err}");
    }
    // Three points, one of them infeasible: it keeps its row, with the error.
    let (ok, stdout, err) = sweep(&["--out", out, "sweep", &good]);
    assert!(ok, "{err}");
    assert!(stdout.contains("3 points") && stdout.contains("1 points failed"), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("out/sweep.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 4, "{csv}");
    assert!(
        lines[0].starts_with("point,spacecraft.initial_mass_kg,nea.rows.0.minimum.stages"),
        "{}",
        lines[0]
    );
    assert!(
        lines[3].starts_with("2,-1.0,,") && lines[3].contains("spacecraft.initial_mass_kg"),
        "{}",
        lines[3]
    );
    assert!(std::fs::metadata(dir.join("out/sweep.parquet")).unwrap().len() > 100);
    // A path the results lack: every row says so, and the command shows it.
    let p = spec("path.toml", "analyses = [\"nea\"]\ncollect = [\"nea.rows.0.x\"]\n");
    let (ok, stdout, err) = sweep(&["--out", out, "sweep", &p]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("1 points failed")
            && stdout.contains("collect `nea.rows.0.x`: no `x` after `rows.0`"),
        "{stdout}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
