//! `cargo xtask bench`: every benchmark of the project in one table.
//!
//! Benchmarks live in the crates they measure, `<crate>/benches/*.rs` (harness = false, sharing
//! `benches/common/mod.rs`), and in
//! `python/benches/dask_bench.py` (the Python package on a Dask LocalCluster). Each prints result
//! lines of the form `BENCH<TAB>name<TAB>median<TAB>unit<TAB>threads<TAB>note`; this task packages
//! the FMU (the FMU benchmark imports the packaged archive), runs the Rust ones in release mode,
//! builds and installs the release wheel for the Python one, and collects those lines into a table.

use crate::provision;
use anyhow::{Context, Result, bail};
use std::path::Path;
use std::process::Stdio;

/// The crates with benchmarks (`<crate>/benches/`).
const BENCHED: [&str; 6] = ["staging", "thermal-fuse", "vibration", "mechanism", "review", "fmu"];

/// Runs all benchmarks and prints the table.
pub fn run(root: &Path) -> Result<()> {
    let env = provision::setup(root)?;
    crate::fmu::package(root, &env)?;
    let mut args = vec!["bench"];
    for p in BENCHED {
        args.extend(["-p", p]);
    }
    eprintln!("xtask: cargo {} (release)", args.join(" "));
    let out = env
        .cargo(root)
        .args(&args)
        .stderr(Stdio::inherit())
        .output()
        .context("starting cargo bench")?;
    let mut stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    if !out.status.success() {
        print!("{stdout}");
        bail!("cargo bench failed ({})", out.status);
    }
    let wheel = crate::wheel::build(root, &env, crate::wheel::Profile::Release)?;
    crate::wheel::install(&env, &wheel)?;
    eprintln!("xtask: python python/benches/dask_bench.py (release wheel)");
    let py = std::process::Command::new(&env.python)
        .current_dir(root)
        .arg("python/benches/dask_bench.py")
        .stderr(Stdio::inherit())
        .output()
        .context("starting python/benches/dask_bench.py")?;
    let py_out = String::from_utf8_lossy(&py.stdout);
    if !py.status.success() {
        print!("{stdout}{py_out}");
        bail!("python/benches/dask_bench.py failed ({})", py.status);
    }
    stdout.push_str(&py_out);
    let rows: Vec<Vec<&str>> = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("BENCH\t"))
        .map(|l| l.split('\t').collect())
        .filter(|r: &Vec<&str>| r.len() >= 4)
        .collect();
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    println!("\nbenchmarks ({cores} cores available; medians over repeated runs)\n");
    if rows.is_empty() {
        println!("(no benchmarks yet)");
        return Ok(());
    }
    let width = rows.iter().map(|r| r[0].len()).max().unwrap_or(4).max(9);
    println!("{:<width$}  {:>14}  {:<10}  {:>7}  note", "benchmark", "median", "unit", "threads");
    for r in &rows {
        let threads = r.get(3).copied().unwrap_or("");
        let note = r.get(4).copied().unwrap_or("");
        println!("{:<width$}  {:>14}  {:<10}  {:>7}  {note}", r[0], r[1], r[2], threads);
    }
    Ok(())
}
