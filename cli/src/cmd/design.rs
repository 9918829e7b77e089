//! `stagesim design`: the lightest (or smallest) design within the scenario's `[design]` bounds
//! that passes every check of the review (`review::synthesis`). Prints the changes, the objective
//! before and after, and, when nothing passes, the binding rows and the bounds to relax; with
//! `--out DIR` writes `DIR/design.toml` (only what differs from the input), `DIR/design.json` and
//! the design's full report in `DIR/report/`.

use anyhow::{Context as _, Result};

use crate::context::Context;
use review::synthesis::SynthesisRequest;

/// Design synthesis.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: SynthesisRequest,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let req = &args.request;
    let mut overrides = ctx.overrides.clone();
    overrides.extend(req.objective_override());
    let json = ctx.json;
    let syn = req
        .run(ctx.design()?, &|t| {
            if !json {
                eprintln!("stagesim design: {t}");
            }
        })
        .context("design synthesis")?;
    if json {
        ctx.print_json(&syn)?;
    } else {
        print_summary(&syn);
    }
    if let Some(dir) = ctx.out_dir()? {
        let header = format!(
            "# stagesim design: what differs from {} in the design found ({}).\n",
            ctx.scenario_name(),
            if syn.passes { "no check FAILs" } else { "some checks still FAIL: see design.json" }
        );
        let toml_path = dir.join("design.toml");
        std::fs::write(&toml_path, format!("{header}{}", syn.partial_toml))
            .with_context(|| format!("writing {}", toml_path.display()))?;
        let json_path = dir.join("design.json");
        std::fs::write(&json_path, serde_json::to_string_pretty(&syn)?)
            .with_context(|| format!("writing {}", json_path.display()))?;
        // The design's full report: the input with the changes as overrides.
        for c in &syn.changes {
            overrides.push(format!("{}={}", c.key, c.to).parse().context("a synthesis change")?);
        }
        let report_ctx = Context::new(
            ctx.scenario_path.as_deref(),
            &overrides,
            ctx.json,
            Some(dir.join("report")),
        )?;
        crate::cmd::report::run(
            &crate::cmd::report::Args::plain(req.quick, req.seed),
            &report_ctx,
        )?;
        if !json {
            println!(
                "Wrote {}, {} and the report in {}.",
                toml_path.display(),
                json_path.display(),
                dir.join("report").display()
            );
        }
    }
    Ok(())
}

fn print_summary(syn: &review::synthesis::Synthesis) {
    let num = |v: Option<f64>| {
        v.map_or("-".to_string(), |x| format!("{}", review::synthesis::space::round3(x)))
    };
    println!(
        "Objective: propulsion system {} {} -> {} {} ({} free variables; {} designs screened, {} full reviews)",
        syn.objective.id(),
        num(syn.objective_values[0]),
        num(syn.objective_values[1]),
        syn.objective_unit,
        syn.free.len(),
        syn.evaluations,
        syn.full_reviews
    );
    if syn.changes.is_empty() {
        println!("No change to the input.");
    } else {
        println!("Changes to the input:");
        for c in &syn.changes {
            println!("  {} = {}   (was {})", c.key, c.to, c.from);
        }
    }
    if syn.passes {
        println!("PASS: no check FAILs on this design (`stagesim report --fail-on fail` exits 0).");
        return;
    }
    println!("No design found that passes; on the closest, {} rows FAIL:", syn.binding.len());
    for b in &syn.binding {
        println!("  {}: {} (limit {})", b.id, b.value_text, b.limit_text);
    }
    if syn.relax.is_empty() {
        println!("No single bound it sits on helps when relaxed one step.");
    } else {
        println!("Bounds to relax (one step past each, screened):");
        for r in &syn.relax {
            println!(
                "  {} {} {} -> {}: violation {:.3} -> {:.3}, FAIL rows {} -> {}",
                r.bound, r.end, r.now, r.to, r.violation[0], r.violation[1], r.fails[0], r.fails[1]
            );
        }
    }
}
