//! `stagesim figure`: the table behind a figure of the sources, computed on the scenario's
//! design, printed, and with `--out DIR` written as `DIR/<figure>.csv` and `DIR/<figure>.png`.
//!
//! The tables come from `review::analysis::figures`; the paper's figures are drawn with fuel
//! depletion accounted for, and `--no-fuel` gives their fuel-neglected twins in the thesis.

use crate::Context;
use crate::table::Table;
use anyhow::{Result, bail};
use review::analysis::figures::{self, CATALOG, Entry, FigureOptions, Fuel};

/// The tables behind the papers' figures, for the scenario's design.
#[derive(Debug, clap::Args)]
#[command(after_long_help = catalog_help())]
pub struct Args {
    /// Figures to print, by name (`paper-fig4`, `thesis-fig3-16`, ...; the list is below), or
    /// `all`. Without a name, the list of figures.
    #[arg(value_name = "FIGURE")]
    names: Vec<String>,

    /// The sources' fuel-neglected model (fuel mass depletion ignored: paper eqs 1-3, thesis eqs
    /// 3.26, 3.36, 3.48-3.51, eqs 14-15 with eq 2): a paper figure becomes its thesis twin
    /// (paper-fig4 -> thesis-fig3-8, fig5 -> 3-11, fig6 -> 3-13, fig7 -> 3-17, fig8 -> 3-19);
    /// with `all`, every fuel-neglected figure.
    #[arg(long)]
    no_fuel: bool,

    /// Monte Carlo samples of paper Figs 8 and 10 and thesis Fig 3-19.
    #[arg(long, default_value_t = 200_000, value_name = "N")]
    mc_samples: u64,

    /// Seed of that Monte Carlo.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// The figure list of `--help`.
fn catalog_help() -> String {
    let mut s = String::from("Figures (name [= other name]: what it holds):\n");
    for e in &CATALOG {
        let alias = e.aliases.iter().map(|a| format!(" = {a}")).collect::<String>();
        s.push_str(&format!("  {}{alias}: {}\n", e.name, e.shows));
    }
    s.push_str("\nNot modelled yet: free (optimal) pointing (thesis Fig 3-1) and the coast-arc Pareto front (thesis Figs 3-4..3-7).");
    s
}

/// Every accepted name, for an error message.
fn accepted() -> String {
    let mut names: Vec<&str> = vec!["all"];
    for e in &CATALOG {
        names.push(e.name);
        names.extend(e.aliases.iter());
    }
    names.join(", ")
}

/// The entries the names select.
fn select(args: &Args) -> Result<Vec<&'static Entry>> {
    let mut out = Vec::new();
    for name in &args.names {
        if name.eq_ignore_ascii_case("all") {
            let fuel = if args.no_fuel { Fuel::Neglected } else { Fuel::Accounted };
            out.extend(CATALOG.iter().filter(|e| !args.no_fuel || e.fuel == fuel));
            continue;
        }
        let Some(e) = figures::lookup(name) else {
            bail!("unknown figure '{name}'; accepted: {}", accepted());
        };
        if !args.no_fuel || e.fuel == Fuel::Neglected {
            out.push(e);
            continue;
        }
        // --no-fuel on a paper figure: its thesis twin; a thesis name already fixes the model.
        match figures::variant(e.figure, Fuel::Neglected) {
            Some(twin) if name.to_ascii_lowercase().starts_with("paper-") => out.push(twin),
            Some(twin) => bail!(
                "{name} is drawn with fuel accounted for; its fuel-neglected twin is {} (without --no-fuel)",
                twin.name
            ),
            None => {
                let with: Vec<&str> = CATALOG
                    .iter()
                    .filter(|x| x.fuel == Fuel::Accounted)
                    .filter(|x| figures::variant(x.figure, Fuel::Neglected).is_some())
                    .map(|x| x.name)
                    .collect();
                bail!(
                    "{name} has no fuel-neglected form in the sources; --no-fuel applies to {}",
                    with.join(", ")
                )
            }
        }
    }
    // Each figure once, in the order first asked for.
    let mut seen = std::collections::HashSet::new();
    out.retain(|e| seen.insert(e.name));
    Ok(out)
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    if args.names.is_empty() {
        if ctx.json {
            return ctx.print_json(&serde_json::json!({ "figures": CATALOG }));
        }
        let mut t = Table::new(
            "Figures (stagesim figure NAME)",
            &["name", "also", "fuel", "what it holds"],
        );
        for e in &CATALOG {
            let fuel = match e.fuel {
                Fuel::Accounted => "accounted",
                Fuel::Neglected => "neglected",
            };
            t.row([e.name.to_string(), e.aliases.join(", "), fuel.into(), e.shows.into()]);
        }
        println!("{}", t.render());
        return Ok(());
    }
    let entries = select(args)?;
    let d = ctx.design()?;
    let o = FigureOptions { mc_samples: args.mc_samples, seed: args.seed };
    let mut tables = Vec::new();
    // `all` is every figure the design has; a named figure it cannot give is an error.
    let all = args.names.iter().any(|n| n.eq_ignore_ascii_case("all"));
    for e in entries {
        let t = match figures::table(d, e, &o) {
            Ok(t) => t,
            Err(err) if all => {
                eprintln!("stagesim: note: {} ({}) skipped: {err}", e.label(), e.name);
                continue;
            }
            Err(err) => bail!("{} ({}): {err}", e.label(), e.name),
        };
        if let Some(dir) = ctx.out_dir()? {
            crate::figures::write(dir, &t, d)?;
            let stem = dir.join(e.file_stem);
            eprintln!("stagesim: wrote {0}.csv and {0}.png", stem.display());
        }
        tables.push(t);
    }
    if ctx.json {
        return ctx.print_json(&serde_json::json!({ "figures": tables }));
    }
    for t in &tables {
        println!("{}", crate::figures::text_table(t).render().trim_end());
        for n in &t.notes {
            println!("  note: {n}");
        }
        println!();
    }
    Ok(())
}
