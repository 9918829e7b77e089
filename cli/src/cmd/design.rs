//! `stagesim design`: from a design that FAILs to one that passes, by the review's own models
//! (`review::synthesis`: greedy repair with the "what would fix it" search). Prints each accepted
//! change, the design as a partial scenario and what still binds; with `--out DIR` writes
//! `DIR/design.toml` (only what differs from the input), `DIR/design.json` and the design's full
//! report in `DIR/report/`.

use anyhow::{Context as _, Result};

use crate::context::Context;
use review::report::ReviewOptions;
use review::synthesis::synthesize;

/// Design synthesis.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Small Monte Carlo sizes: a quick look (the separation-study rows cannot PASS on 16 runs).
    #[arg(long)]
    quick: bool,
    /// Seed of every Monte Carlo.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// At most this many changes to the input.
    #[arg(long, default_value_t = 6, value_name = "N")]
    max_changes: usize,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    ctx.design()?;
    let o = ReviewOptions { quick: args.quick, seed: args.seed };
    let json = ctx.json;
    eprintln!("stagesim design: reviewing the input ...");
    let syn = synthesize(&ctx.scenario, &o, args.max_changes, &|t| {
        if !json {
            eprintln!("stagesim design: {t}");
        }
    })
    .context("design synthesis")?;
    if json {
        ctx.print_json(&syn)?;
    } else {
        if syn.changes.is_empty() {
            println!("No change accepted.");
        } else {
            println!("Changes (in order; each left fewer FAIL rows):");
            for c in &syn.changes {
                println!(
                    "  --set {}   (for {}; then {} FAIL, {} WARN)",
                    c.set, c.for_row, c.fails, c.warns
                );
            }
            println!("\nThe design as a partial scenario over the input:\n{}", syn.partial_toml);
        }
        if syn.passes {
            println!(
                "PASS: no check FAILs on this design (`stagesim report --fail-on fail` exits 0)."
            );
        } else {
            println!("Still FAIL ({} rows bind):", syn.binding.len());
            for b in &syn.binding {
                let why = b.fix.as_ref().map_or(String::new(), crate::report::fix_text);
                println!("  {}: {} vs {}\n    {why}", b.id, b.value_text, b.limit_text);
            }
        }
    }
    if let Some(dir) = ctx.out_dir()? {
        let header = format!(
            "# stagesim design: the changes to {} that the search accepted ({}).\n",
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
        let mut overrides = ctx.overrides.clone();
        for c in &syn.changes {
            overrides.push(c.set.parse().context("a synthesis change")?);
        }
        let report_ctx = Context::new(
            ctx.scenario_path.as_deref(),
            &overrides,
            ctx.json,
            Some(dir.join("report")),
        )?;
        crate::cmd::report::run(
            &crate::cmd::report::Args::plain(args.quick, args.seed),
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
