//! The renderings of the design review (`review::report`): the HTML page, the figures of each
//! section (the same plot functions the subcommands use) and the terminal summary.

mod captions;
mod html;
mod numbers;

pub use html::{Header, html};

use crate::table::Table;
use review::checks::Check;
use std::path::{Path, PathBuf};

/// Files with extension `ext` (`png`, `csv`) below `dir`, as paths relative to its parent (the
/// report folder), sorted.
pub fn files_in(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let Some(parent) = dir.parent() else { return vec![] };
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else { continue };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == ext)
                && let Ok(rel) = p.strip_prefix(parent)
            {
                found.push(rel.to_path_buf());
            }
        }
    }
    found.sort();
    found
}

/// The summary as a terminal table.
pub fn summary_table(checks: &[Check]) -> Table {
    let mut t = Table::new("Design checks", &["verdict", "check", "value", "limit", "source"]);
    for c in checks {
        t.row([c.verdict.text(), &c.name, &c.value_text, &c.limit_text, c.source]);
    }
    t
}

/// A row's fix as the page and the summary show it.
pub fn fix_text(f: &review::fix::Fix) -> String {
    match f {
        review::fix::Fix::Change { text, .. } => text.clone(),
        review::fix::Fix::None { none } => format!("no single change: {none}"),
    }
}
