//! `stagesim report`: one design review of a staged-propulsion stack.
//!
//! Runs every analysis of stagesim on the scenario — each as this same binary's own subcommand
//! with `--json --out`, so the report shows exactly what a user gets from `stagesim mission`,
//! `stagesim fuse`, … — then judges the numbers against the scenario's requirements and writes a
//! self-contained `DIR/index.html` (figures as PNG files beside it) and `DIR/report.json`.

use crate::Context;
use crate::report::{self, Section, Verdict};
use crate::scenario::DEFAULT_TOML;
use anyhow::{Context as _, Result, bail};
use serde_json::{Value, json};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

/// Run every analysis and write an HTML + JSON design review.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Small Monte Carlo sizes (for tests and quick looks); the verdicts use the same checks.
    #[arg(long)]
    quick: bool,

    /// Seed of every Monte Carlo in the report (stored in report.json).
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let Some(dir) = ctx.out_dir()? else {
        bail!("`stagesim report` needs --out DIR, the folder the report is written to");
    };
    let started = Instant::now();
    let scenario_text = match &ctx.scenario_path {
        Some(p) => {
            std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?
        }
        None => DEFAULT_TOML.to_string(),
    };
    let scenario_file = dir.join("scenario.toml");
    std::fs::write(&scenario_file, &scenario_text)
        .with_context(|| format!("writing {}", scenario_file.display()))?;

    let plan = report::plan(args.quick, args.seed);
    let exe = std::env::current_exe().context("finding the stagesim executable")?;
    let mut sections = Vec::new();
    for (i, step) in plan.iter().enumerate() {
        eprintln!("stagesim report [{}/{}] {} …", i + 1, plan.len(), step.title);
        let t0 = Instant::now();
        let outcome = run_analysis(&exe, &scenario_file, dir, step.key, &step.args);
        let seconds = t0.elapsed().as_secs_f64();
        match &outcome {
            Ok(_) => eprintln!(
                "stagesim report [{}/{}] {} done in {seconds:.1} s",
                i + 1,
                plan.len(),
                step.title
            ),
            Err(e) => {
                eprintln!("stagesim report [{}/{}] {} FAILED: {e:#}", i + 1, plan.len(), step.title)
            }
        }
        sections.push(Section {
            key: step.key,
            title: step.title,
            sources: step.sources,
            command: format!("stagesim {}", step.args.join(" ")),
            seconds,
            result: outcome.map_err(|e| format!("{e:#}")),
            figures: report::figures_in(&dir.join(step.key)),
        });
    }

    let checks = report::checks(&ctx.scenario, &sections);
    let runtime = started.elapsed().as_secs_f64();
    let doc = json!({
        "stagesim_version": env!("CARGO_PKG_VERSION"),
        "scenario_file": ctx.scenario_path.as_ref().map(|p| p.display().to_string()),
        "scenario": ctx.scenario,
        "seed": args.seed,
        "quick": args.quick,
        "runtime_s": runtime,
        "checks": checks,
        "sections": sections.iter().map(|s| (s.key.to_string(), s.to_json())).collect::<serde_json::Map<_, _>>(),
    });
    let json_path = dir.join("report.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&doc)?)
        .with_context(|| format!("writing {}", json_path.display()))?;
    let html_path = dir.join("index.html");
    let html = report::html(&ctx.scenario, &scenario_text, &sections, &checks, args.seed, runtime);
    std::fs::write(&html_path, html).with_context(|| format!("writing {}", html_path.display()))?;

    if ctx.json {
        ctx.print_json(
            &json!({ "checks": checks, "index_html": html_path, "report_json": json_path }),
        )?;
    } else {
        report::summary_table(&checks).print();
    }
    let failed: Vec<&str> =
        sections.iter().filter(|s| s.result.is_err()).map(|s| s.title).collect();
    eprintln!(
        "stagesim report: {} checks ({} FAIL, {} WARN) in {runtime:.1} s; report written to {}",
        checks.len(),
        checks.iter().filter(|c| c.verdict == Verdict::Fail).count(),
        checks.iter().filter(|c| c.verdict == Verdict::Warn).count(),
        html_path.display()
    );
    if !failed.is_empty() {
        // A design can make an analysis impossible (wires that never fuse cannot be ejected):
        // that is a finding, reported as FAIL rows, not a failure of the report.
        eprintln!(
            "stagesim report: analyses that could not run on this design: {} (FAIL rows in the report)",
            failed.join(", ")
        );
    }
    Ok(())
}

/// Runs `stagesim --scenario FILE --json --out DIR/key <args>` and parses its JSON.
fn run_analysis(
    exe: &Path,
    scenario: &Path,
    dir: &Path,
    key: &str,
    args: &[String],
) -> Result<Value> {
    let out = dir.join(key);
    let child = Command::new(exe)
        .arg("--scenario")
        .arg(scenario)
        .arg("--json")
        .arg("--out")
        .arg(&out)
        .args(args)
        .stdin(Stdio::null())
        .stderr(Stdio::inherit())
        .output()
        .with_context(|| format!("starting {}", exe.display()))?;
    if !child.status.success() {
        bail!("`stagesim {}` exited with {}", args.join(" "), child.status);
    }
    serde_json::from_slice(&child.stdout)
        .with_context(|| format!("reading the JSON of `stagesim {}`", args.join(" ")))
}
