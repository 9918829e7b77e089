//! `stagesim report`: one design review of a staged-propulsion stack.
//!
//! Runs every analysis in-process on the one resolved design (`review::report`), judges the typed
//! results (`review::checks`), draws each section's figures with the same plot functions the
//! subcommands use, and writes a self-contained `DIR/index.html` (figures as PNG files beside it),
//! `DIR/report.json` (every typed result and check) and `DIR/scenario.toml` (the scenario as
//! reviewed, overrides applied). The report owns exactly the files it wrote, no folder: it lists
//! them in `DIR/.stagesim-report-manifest` and the next report into `DIR` deletes those files and
//! nothing else (a user's `DIR/eject/notes.txt` survives), so a page never shows an earlier
//! design's figures and never costs the user a file.

use crate::Context;
use crate::cmd;
use crate::report::{self, files_in};
use anyhow::{Context as _, Result, bail};
use review::checks::Verdict;
use review::report::{Observer, Plan, Review, ReviewOptions, SECTIONS};
use serde_json::{Value, json};
use std::collections::{BTreeSet, HashMap};
use std::path::{Component, Path, PathBuf};
use std::time::{Instant, SystemTime};

/// Which verdicts make `stagesim report` exit non-zero (for CI gates).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FailOn {
    /// Any FAIL.
    Fail,
    /// Any FAIL or WARN.
    Warn,
}

/// Run every analysis and write an HTML + JSON design review.
#[derive(Debug, clap::Args)]
#[command(after_help = OUT_HELP)]
pub struct Args {
    /// Small Monte Carlo sizes (for tests and quick looks); the page and every statistical row
    /// say so, and a check the small sample cannot resolve is WARN "not resolved".
    #[arg(long)]
    quick: bool,

    /// Seed of every Monte Carlo in the report (stored in report.json).
    #[arg(long, default_value_t = 1)]
    seed: u64,

    /// Exit with status 1 after writing the report when a check is FAIL (`fail`) or FAIL or
    /// WARN (`warn`); without it the exit status only reflects whether the report was written.
    #[arg(long, value_enum, value_name = "VERDICT")]
    fail_on: Option<FailOn>,

    /// Also find, for every FAIL and WARN row, the lightest single scenario change that turns it
    /// PASS (a `--set section.key=value`, the row's value after it and the other rows it moves),
    /// by re-running the row's analyses on candidates; in the page, the summary and report.json
    /// (`fix`). Adds a review per candidate tried: seconds with --quick, about a minute without.
    #[arg(long)]
    fix: bool,

    /// Print nothing on stdout (a report written for another command).
    #[arg(skip)]
    quiet: bool,
}

impl Args {
    /// A report with `quick` and `seed`, printing nothing (for `stagesim design`).
    pub fn plain(quick: bool, seed: u64) -> Self {
        Self { quick, seed, fail_on: None, fix: false, quiet: true }
    }
}

/// One section of the page, as rendered.
#[derive(Debug)]
pub struct Section {
    /// Section key: the sub-folder of the figures and the key in report.json.
    pub key: &'static str,
    /// Section title.
    pub title: &'static str,
    /// The equations and papers it rests on.
    pub sources: &'static str,
    /// The command line that reproduces it.
    pub command: String,
    /// Wall time, s.
    pub seconds: f64,
    /// Its typed result as JSON, or why it did not run.
    pub result: Result<Value, String>,
    /// PNG files it wrote, relative to the report folder.
    pub figures: Vec<PathBuf>,
    /// CSV files it wrote (the data of a figure of the same name), relative to the report
    /// folder.
    pub data: Vec<PathBuf>,
}

/// Progress on standard error.
struct Progress {
    seconds: std::sync::Mutex<Vec<f64>>,
}

impl Observer for Progress {
    fn start(&self, i: usize, key: &str) {
        eprintln!("stagesim report [{}/{}] {key} …", i + 1, SECTIONS.len());
    }
    fn done(&self, i: usize, key: &str, seconds: f64, error: Option<&str>) {
        if let Ok(mut s) = self.seconds.lock() {
            s.push(seconds);
        }
        match error {
            None => eprintln!(
                "stagesim report [{}/{}] {key} done in {seconds:.1} s",
                i + 1,
                SECTIONS.len()
            ),
            Some(e) => {
                eprintln!("stagesim report [{}/{}] {key} could not run: {e}", i + 1, SECTIONS.len())
            }
        }
    }
}

/// The command line that reproduces section `key`: `stagesim`, the scenario's arguments and
/// the flags of the request the review ran ([`Plan::command_line`]).
fn command(ctx: &Context, plan: &Plan, key: &str) -> String {
    format!("stagesim{} {}", ctx.scenario_args(), plan.command_line(key).unwrap_or_default())
}

/// What `--help` says about the folder the report writes into.
const OUT_HELP: &str = "Output: --out DIR (required) receives index.html, report.json, \
scenario.toml, design_checks.csv and one sub-folder per section with its figures (PNG) and their \
data (CSV). Every file the report writes is listed in DIR/.stagesim-report-manifest; the next \
report into DIR deletes exactly the files listed there (then the folders they leave empty) and \
never any other file, so your own files in DIR or its sub-folders are kept (they are not shown \
on the page either).";

/// The list, in the report folder, of the files the last report wrote there: one path relative
/// to the folder per line, `/`-separated. Written after every other file.
pub const MANIFEST: &str = ".stagesim-report-manifest";

/// Whether `rel` (a manifest line) names a file the report could have written: a relative path of
/// plain components, either directly in the report folder or inside a section's sub-folder. A
/// line that is anything else (an edited or foreign manifest, `../x`, `/etc/x`) is never deleted.
fn owned_path(rel: &Path) -> bool {
    let parts: Vec<_> = rel.components().collect();
    if parts.is_empty() || !parts.iter().all(|c| matches!(c, Component::Normal(_))) {
        return false;
    }
    (parts.len() == 1 && rel != Path::new(MANIFEST))
        || SECTIONS.iter().any(|s| parts[0].as_os_str() == s.key)
}

/// Deletes the files the previous report listed in `dir`'s manifest, then the folders that
/// deletion leaves empty (up to, not including, `dir`), then the manifest itself; returns how
/// many files were deleted. No manifest: nothing is deleted (a folder a report never wrote, or
/// one written before reports kept a manifest, keeps every file it holds).
fn clear_owned(dir: &Path) -> Result<usize> {
    let manifest = dir.join(MANIFEST);
    let text = match std::fs::read_to_string(&manifest) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(0),
        Err(e) => {
            return Err(e).with_context(|| format!("reading {}", manifest.display()));
        }
    };
    let mut deleted = 0;
    let mut parents = BTreeSet::new();
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let rel = Path::new(line);
        if !owned_path(rel) {
            eprintln!(
                "stagesim report: note: {} lists '{line}', which a report does not write; left alone",
                manifest.display()
            );
            continue;
        }
        let path = dir.join(rel);
        // A file (or a link, removed as such) that is still there; a folder of that name or a
        // file the user already deleted is left as it is.
        let Ok(meta) = std::fs::symlink_metadata(&path) else { continue };
        if meta.is_dir() {
            continue;
        }
        std::fs::remove_file(&path).with_context(|| {
            format!("removing {} (written by the previous report)", path.display())
        })?;
        deleted += 1;
        parents.extend(rel.ancestors().skip(1).filter(|a| !a.as_os_str().is_empty()));
    }
    // Deepest first, so a folder emptied by removing its empty sub-folder goes too; a folder
    // that still holds anything (a user's file) is kept: `remove_dir` only removes empty ones.
    let mut parents: Vec<&Path> = parents.into_iter().collect();
    parents.sort_by_key(|p| std::cmp::Reverse(p.components().count()));
    for p in parents {
        let _ = std::fs::remove_dir(dir.join(p));
    }
    std::fs::remove_file(&manifest).with_context(|| format!("removing {}", manifest.display()))?;
    Ok(deleted)
}

/// Size and modification time of a file: a file whose pair changed across the run was written
/// by it.
type Stamp = (u64, Option<SystemTime>);

/// The files a report may write in `dir` (those directly in it and those anywhere inside a
/// section's sub-folder, the manifest excepted), by path relative to `dir`, with their stamps.
fn snapshot(dir: &Path) -> HashMap<PathBuf, Stamp> {
    let mut out = HashMap::new();
    let stamp = |m: &std::fs::Metadata| (m.len(), m.modified().ok());
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            if let Ok(m) = e.metadata()
                && m.is_file()
                && e.file_name() != MANIFEST
            {
                out.insert(PathBuf::from(e.file_name()), stamp(&m));
            }
        }
    }
    let mut stack: Vec<PathBuf> = SECTIONS.iter().map(|s| PathBuf::from(s.key)).collect();
    while let Some(rel) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(dir.join(&rel)) else { continue };
        for e in entries.flatten() {
            let Ok(m) = e.metadata() else { continue };
            let r = rel.join(e.file_name());
            if m.is_dir() {
                stack.push(r);
            } else if m.is_file() {
                out.insert(r, stamp(&m));
            }
        }
    }
    out
}

/// The files of `dir` that are new or changed since `before`: what this report wrote.
fn written_since(dir: &Path, before: &HashMap<PathBuf, Stamp>) -> BTreeSet<PathBuf> {
    snapshot(dir).into_iter().filter(|(p, s)| before.get(p) != Some(s)).map(|(p, _)| p).collect()
}

/// The manifest's text: one `/`-separated relative path per line, sorted.
fn manifest_text(files: &BTreeSet<PathBuf>) -> String {
    let mut s = String::new();
    for f in files {
        let parts: Vec<String> =
            f.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
        s.push_str(&parts.join("/"));
        s.push('\n');
    }
    s
}

/// Writes the manifest of what this report wrote into `dir` (everything new or changed since
/// `before`), and notes the files in the section folders it did not write (left in place, not on
/// the page).
fn write_manifest(dir: &Path, before: &HashMap<PathBuf, Stamp>) -> Result<()> {
    let written = written_since(dir, before);
    let path = dir.join(MANIFEST);
    std::fs::write(&path, manifest_text(&written))
        .with_context(|| format!("writing {}", path.display()))?;
    let foreign: Vec<String> = before
        .keys()
        .filter(|p| p.components().count() > 1 && !written.contains(*p))
        .map(|p| p.display().to_string())
        .collect();
    if !foreign.is_empty() {
        let mut shown: Vec<&str> = foreign.iter().map(String::as_str).collect();
        shown.sort_unstable();
        let more = shown.len().saturating_sub(3);
        shown.truncate(3);
        eprintln!(
            "stagesim report: note: kept {} file(s) in the section folders that this report did not \
             write (not on the page): {}{}",
            foreign.len(),
            shown.join(", "),
            if more > 0 { format!(" and {more} more") } else { String::new() }
        );
    }
    Ok(())
}

/// Draws each section's figures into its sub-folder; a figure that cannot be drawn is a note.
fn figures(dir: &Path, r: &Review) -> Vec<String> {
    let d = &r.design;
    let s = &r.sections;
    let mut notes = Vec::new();
    let mut draw = |key: &str, f: &dyn Fn(&Path) -> Result<Vec<String>>| {
        let sub = dir.join(key);
        let res = std::fs::create_dir_all(&sub)
            .with_context(|| format!("creating {}", sub.display()))
            .and_then(|()| f(&sub));
        match res {
            Ok(n) => notes.extend(n),
            Err(e) => notes.push(format!("{key}: figures not drawn: {e:#}")),
        }
    };
    if s.mission.ok().is_some() {
        // The catalogued figures with the mission request's Monte Carlo: what its reproduce line
        // draws with --out.
        let names = review::report::section("mission").map_or(&[][..], |x| x.figures);
        let m = &r.plan.mission;
        draw("mission", &|p| cmd::mission::write_plots(p, d, names, m.mc_samples, m.seed));
    }
    if s.escape.ok().is_some() {
        draw("escape", &|p| {
            cmd::escape::write_design_outputs(p, d, &r.plan.escape.options()).map(|()| vec![])
        });
    }
    if let Some(x) = s.degrade.ok() {
        draw("degrade", &|p| cmd::degrade::write_plot(p, x).map(|()| vec![]));
    }
    if let Some(x) = s.fuse.ok() {
        draw("fuse", &|p| {
            cmd::fuse::write_plots(p, &x.circuit, &x.options.solver, &x.check.outcome)
                .map(|()| vec![])
        });
    }
    if let Some(x) = s.simulate.ok() {
        draw("simulate", &|p| cmd::simulate::write_outputs(p, x).map(|()| vec![]));
    }
    if let Some(x) = s.eject.ok() {
        draw("eject", &|p| {
            cmd::eject::write_plots(p, x, d.requirements().min_clearance_m).map(|()| vec![])
        });
    }
    if let Some(x) = s.study.ok() {
        draw("study", &|p| cmd::study::write_outputs(p, d, x).map(|()| vec![]));
    }
    if let Some(x) = s.modes.ok() {
        draw("modes", &|p| cmd::modes::write_plots(p, x).map(|()| vec![]));
    }
    notes
}

/// Today's date in UTC, `YYYY-MM-DD`, for the page header (days since the epoch to the civil
/// date, H. Hinnant's algorithm; no date crate needed for one line of text).
fn today_utc() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    civil_date(i64::try_from(secs / review::units::DAY as u64).unwrap_or(0))
}

/// The proleptic Gregorian date of `days` since 1970-01-01.
fn civil_date(days: i64) -> String {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02}")
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let Some(dir) = ctx.out_dir()? else {
        bail!("`stagesim report` needs --out DIR, the folder the report is written to");
    };
    let d = ctx.design()?;
    clear_owned(dir)?;
    // What is in the folder now is not the report's (the user's, or an old report's without a
    // manifest): whatever is new or changed when the report is done is what it wrote.
    let before = snapshot(dir);
    let written = write(args, ctx, d, dir, &before);
    // The manifest also after a failure half-way, so the next run still clears what this one
    // wrote; the report's own error comes first.
    let manifest = write_manifest(dir, &before);
    written?;
    manifest
}

/// Runs the review and writes the report into `dir`, of which `before` is what was there; the
/// `--fail-on` verdict gate is its error after everything is written.
fn write(
    args: &Args,
    ctx: &Context,
    d: &review::Design,
    dir: &Path,
    before: &HashMap<PathBuf, Stamp>,
) -> Result<()> {
    let started = Instant::now();
    let options = ReviewOptions::new(args.quick, args.seed);
    let progress = Progress { seconds: std::sync::Mutex::new(Vec::new()) };
    let mut review = review::report::review(d, &options, &progress);
    if args.fix {
        let bar = crate::progress::bar(0, "what would fix it", "rows", ctx.json);
        review = review::fix::with_fixes(&ctx.scenario, review, &options, &|done, total| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        });
        bar.finish_and_clear();
    }
    let notes = figures(dir, &review);
    for n in &notes {
        eprintln!("stagesim report: note: {n}");
    }
    // The page shows the figures and data this run drew, never a file that was already there.
    let drawn = written_since(dir, before);
    let ours = |files: Vec<PathBuf>| -> Vec<PathBuf> {
        files.into_iter().filter(|f| drawn.contains(f)).collect()
    };
    let scenario_text = ctx.scenario.to_toml();
    let scenario_file = dir.join("scenario.toml");
    std::fs::write(&scenario_file, &scenario_text)
        .with_context(|| format!("writing {}", scenario_file.display()))?;

    let seconds = progress.seconds.lock().map(|s| s.clone()).unwrap_or_default();
    let sections: Vec<Section> = SECTIONS
        .iter()
        .enumerate()
        .map(|(i, sec)| Section {
            key: sec.key,
            title: sec.title,
            sources: sec.sources,
            command: command(ctx, &review.plan, sec.key),
            seconds: seconds.get(i).copied().unwrap_or(f64::NAN),
            result: review.sections.json(sec.key),
            figures: ours(files_in(&dir.join(sec.key), "png")),
            data: ours(files_in(&dir.join(sec.key), "csv")),
        })
        .collect();
    let runtime = started.elapsed().as_secs_f64();
    let doc = json!({
        "stagesim_version": env!("CARGO_PKG_VERSION"),
        "scenario_file": ctx.scenario_path.as_ref().map(|p| p.display().to_string()),
        "overrides": ctx.overrides.iter().map(ToString::to_string).collect::<Vec<_>>(),
        "scenario": ctx.scenario,
        "runtime_s": runtime,
        "figure_notes": notes,
        "sections": sections.iter().map(|s| (s.key.to_string(), json!({
            "title": s.title, "sources": s.sources, "command": s.command, "seconds": s.seconds,
            "figures": s.figures, "data": s.data, "error": s.result.as_ref().err(),
        }))).collect::<serde_json::Map<_, _>>(),
        "review": review,
    });
    let json_path = dir.join("report.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&doc)?)
        .with_context(|| format!("writing {}", json_path.display()))?;
    let html_path = dir.join("index.html");
    let header = report::Header {
        scenario: match &ctx.scenario_path {
            Some(p) => p.display().to_string(),
            None => "embedded default (scenarios/3u-minimum.toml)".to_string(),
        } + &if ctx.overrides.is_empty() {
            String::new()
        } else {
            format!(
                " with {}",
                ctx.overrides.iter().map(|o| format!("--set {o}")).collect::<Vec<_>>().join(" ")
            )
        },
        date: today_utc(),
    };
    let html = report::html(&review, &header, &scenario_text, &sections, runtime);
    std::fs::write(&html_path, html).with_context(|| format!("writing {}", html_path.display()))?;

    let checks = &review.checks;
    if args.quiet {
    } else if ctx.json {
        ctx.print_json(
            &json!({ "checks": checks, "index_html": html_path, "report_json": json_path }),
        )?;
    } else {
        report::summary_table(checks).print();
        let fixes: Vec<String> = checks
            .iter()
            .filter_map(|c| c.fix.as_ref().map(|f| format!("  {}: {}", c.id, report::fix_text(f))))
            .collect();
        if !fixes.is_empty() {
            println!("\nWhat would fix it (one change each, from the models)");
            println!("{}", fixes.join("\n"));
        }
    }
    let count = |v: Verdict| checks.iter().filter(|c| c.verdict == v).count();
    let (fails, warns) = (count(Verdict::Fail), count(Verdict::Warn));
    eprintln!(
        "stagesim report: {} checks ({fails} FAIL, {warns} WARN){} in {runtime:.1} s; report written to {}",
        checks.len(),
        if args.quick { ", quick run" } else { "" },
        html_path.display()
    );
    // A one-stage design has no degraded-stage decision: its row is N/A, not a failure.
    let failed: Vec<&str> = sections
        .iter()
        .filter(|s| s.result.is_err() && !(s.key == "degrade" && d.stack().count < 2))
        .map(|s| s.title)
        .collect();
    if !failed.is_empty() {
        // A design can make an analysis impossible (wires that never fuse cannot be ejected):
        // that is a finding, reported as FAIL rows, not a failure of the report.
        eprintln!(
            "stagesim report: analyses that could not run on this design: {} (FAIL rows in the report)",
            failed.join(", ")
        );
    }
    match args.fail_on {
        Some(FailOn::Fail) if fails > 0 => bail!("{fails} check(s) FAIL (--fail-on fail)"),
        Some(FailOn::Warn) if fails + warns > 0 => {
            bail!("{fails} check(s) FAIL and {warns} WARN (--fail-on warn)")
        }
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::civil_date;

    #[test]
    fn civil_dates() {
        assert_eq!(civil_date(0), "1970-01-01");
        assert_eq!(civil_date(11_016), "2000-02-29");
        assert_eq!(civil_date(19_723), "2024-01-01");
    }
}
