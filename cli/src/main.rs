//! `stagesim`: one command line over the stagesim crates.
//!
//! Every subcommand resolves the same TOML scenario (`--scenario FILE`, default: the embedded 3U
//! CubeSat / minimum-performance iEPS baseline of paper Table 1, `--set section.key=value`
//! overrides) once into one design (`review::Design`), prints a readable table, gives every number
//! as JSON with `--json`, and writes PNG plots under `--out DIR`.

use clap::{Parser, Subcommand};
use stagesim::{Context, cmd, table};
use std::path::PathBuf;

/// Design tool for stage-based electrospray propulsion on CubeSats.
///
/// Stages of electrospray thruster arrays fire one after another; a spent stage is released by
/// melting its fuse wires with an ultracapacitor discharge and pushed away by springs. stagesim
/// sizes the stack, checks the release, the vibration modes and the separation, and exports the
/// propulsion-and-staging behaviour as an FMI 2.0 FMU.
#[derive(Debug, Parser)]
#[command(name = "stagesim", version, about, long_about, max_term_width = 100)]
struct Cli {
    /// Scenario file (TOML). Default: the embedded 3U CubeSat baseline of paper Table 1; see
    /// `stagesim scenario --print-default`.
    #[arg(long, global = true, value_name = "FILE")]
    scenario: Option<PathBuf>,

    /// Override one scenario key, e.g. `--set thruster.throttle=0.5` or
    /// `--set stages.count=auto` (repeatable; applied after the file, checked like it).
    #[arg(long = "set", global = true, value_name = "SECTION.KEY=VALUE")]
    set: Vec<review::Override>,

    /// Print machine-readable JSON instead of tables.
    #[arg(long, global = true)]
    json: bool,

    /// Write plots (PNG) and data files into this folder (created if missing).
    #[arg(long, global = true, value_name = "DIR")]
    out: Option<PathBuf>,

    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Print the default scenario, or check a scenario and show the design it resolves to.
    Scenario(cmd::scenario::Args),
    /// Design review: run every analysis, judge it, write DIR/index.html and DIR/report.json.
    Report(cmd::report::Args),
    /// Run the time-domain model the FMU exports (staging sequence, orbit) at a communication step.
    Simulate(cmd::simulate::Args),
    /// What the design's stack delivers against the mission, and what the target needs: stages,
    /// mass, volume, time, success, margins.
    Mission(cmd::mission::Args),
    /// The table behind a figure of the papers (paper Figs 3 to 8 and 10; thesis Figs 3-8 to 4-4), as
    /// text, CSV and PNG; `--no-fuel` for the fuel-neglected twins.
    Figure(cmd::figure::Args),
    /// Thesis Table 4.2: stages and payload for missions to near-Earth asteroids from GEO.
    Nea(cmd::nea::Args),
    /// Fuse-wire release: capacitor + ESR + wire transient, design check, material survey.
    Fuse(cmd::fuse::Args),
    /// A stage lost thrust: eject now or hold it (paper eqs 17-22), with a Monte Carlo check.
    Degrade(cmd::degrade::Args),
    /// Stack modes (thesis Fig 2-5), first-mode check and random-vibration wire-load margin.
    Modes(cmd::modes::Args),
    /// Low-thrust escape spiral, paper Table 2 (--s-table), staging, analytical reference.
    Escape(cmd::escape::Args),
    /// Write or check the stack's MJCF model (ejection or modal).
    Mjcf(cmd::mjcf::Args),
    /// Spring ejection of a stage in MuJoCo: separation velocity, tip-off, clearance, switch.
    Eject(cmd::eject::Args),
    /// Monte Carlo separation study: tolerances, release skew, CG offset; percentiles.
    Study(cmd::study::Args),
    /// From FAIL to a design that passes: the lightest (or smallest) design within the
    /// scenario's `[design]` bounds that passes every check of the report (particle swarm and
    /// pattern search), written as a partial scenario with its report; or the checks that bind
    /// and the bounds to relax.
    Design(cmd::design::Args),
    /// The design packaged for a system simulator: an SSP 1.0 archive with the FMU (the design's
    /// values as its start values), a SystemStructure.ssd and a .ssv of every parameter.
    ///
    /// Writes DIR/StagedPropulsion.ssp; needs `--out DIR` and the packaged FMU (`cargo xtask fmu`
    /// builds target/fmu/StagedPropulsion.fmu). Runs the design's nominal ejection and separation
    /// study (a few seconds) for the FMU's ejection parameters. Loads in libcosim with
    /// `CosimExecution.from_ssp_file`; README "In a spacecraft simulation" shows how to connect a
    /// power model.
    Ssp(cmd::ssp::Args),
    // The help is the Args doc (with the spec example).
    Sweep(cmd::sweep::Args),
}

fn main() -> std::process::ExitCode {
    restore_default_sigpipe();
    let cli = Cli::parse();
    if let Some(dir) = &cli.out {
        // A CSV beside every table the command prints.
        table::csv_into(dir);
    }
    let result = Context::new(cli.scenario.as_deref(), &cli.set, cli.json, cli.out.clone())
        .and_then(|ctx| match &cli.command {
            Command::Scenario(args) => cmd::scenario::run(args, &ctx),
            Command::Report(args) => cmd::report::run(args, &ctx),
            Command::Simulate(args) => cmd::simulate::run(args, &ctx),
            Command::Mission(args) => cmd::mission::run(args, &ctx),
            Command::Figure(args) => cmd::figure::run(args, &ctx),
            Command::Nea(args) => cmd::nea::run(args, &ctx),
            Command::Fuse(args) => cmd::fuse::run(args, &ctx),
            Command::Degrade(args) => cmd::degrade::run(args, &ctx),
            Command::Modes(args) => cmd::modes::run(args, &ctx),
            Command::Escape(args) => cmd::escape::run(args, &ctx),
            Command::Mjcf(args) => cmd::mjcf::run(args, &ctx),
            Command::Eject(args) => cmd::eject::run(args, &ctx),
            Command::Study(args) => cmd::study::run(args, &ctx),
            Command::Design(args) => cmd::design::run(args, &ctx),
            Command::Ssp(args) => cmd::ssp::run(args, &ctx),
            Command::Sweep(args) => cmd::sweep::run(args, &ctx),
        });
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("stagesim: error: {err:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// Lets `stagesim ... | head` end quietly: Rust ignores SIGPIPE, which turns a closed pipe into a
/// panic inside `println!`; the default action ends the process as other command-line tools do.
fn restore_default_sigpipe() {
    // SAFETY: called first thing in main, before any other thread exists; SIG_DFL is a valid
    // disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
