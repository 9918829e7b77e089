//! Plain-text tables for the terminal: a title, aligned columns, numbers right-aligned; with
//! `--out DIR`, every printed table is also written as `DIR/<title>.csv` (see [`csv_into`]).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

/// The folder printed tables are also written to as CSV (`--out DIR`), set once by `main`.
static CSV_DIR: OnceLock<PathBuf> = OnceLock::new();
/// CSV file names written so far by this process (a second table of the same title gets `_2`).
static CSV_NAMES: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// From now on, [`Table::print`] also writes each table as CSV into `dir`: a CSV beside every
/// table a command prints, named after the table's title up to its first ':', '(', ',' or '=' (the part
/// that names it, not the run's numbers), e.g. `separation_study.csv`.
pub fn csv_into(dir: &Path) {
    let _ = CSV_DIR.set(dir.to_path_buf());
}

/// The file stem of a table titled `title`: its naming part, lowercase words joined by `_`.
fn csv_stem(title: &str) -> String {
    let naming = title.split([':', '(', ',', '=']).next().unwrap_or(title);
    let words: Vec<String> = naming
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .take(8)
        .map(str::to_ascii_lowercase)
        .collect();
    if words.is_empty() { "table".into() } else { words.join("_") }
}

/// One CSV field, quoted when it holds a comma, a quote or a line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A table being built row by row.
#[derive(Debug, Clone, Default)]
pub struct Table {
    title: String,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with a title and column headers.
    pub fn new(title: impl Into<String>, header: &[&str]) -> Self {
        Self {
            title: title.into(),
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: vec![],
        }
    }

    /// Appends a row (cells beyond the header are kept; missing cells print empty).
    pub fn row<S: ToString>(&mut self, cells: impl IntoIterator<Item = S>) -> &mut Self {
        self.rows.push(cells.into_iter().map(|c| c.to_string()).collect());
        self
    }

    /// The rendered table.
    pub fn render(&self) -> String {
        let ncol = self.rows.iter().map(Vec::len).chain([self.header.len()]).max().unwrap_or(0);
        let mut width = vec![0; ncol];
        for r in self.rows.iter().chain([&self.header]) {
            for (w, c) in width.iter_mut().zip(r) {
                *w = (*w).max(c.chars().count());
            }
        }
        let mut out = String::new();
        if !self.title.is_empty() {
            let _ = writeln!(out, "{}", self.title);
        }
        let line = |out: &mut String, cells: &[String]| {
            let mut s = String::new();
            for (i, w) in width.iter().enumerate() {
                let c = cells.get(i).map(String::as_str).unwrap_or("");
                let pad = w - c.chars().count();
                if i > 0 {
                    s.push_str("  ");
                }
                if i > 0 && looks_numeric(c) {
                    s.push_str(&" ".repeat(pad));
                    s.push_str(c);
                } else {
                    s.push_str(c);
                    s.push_str(&" ".repeat(pad));
                }
            }
            let _ = writeln!(out, "  {}", s.trim_end());
        };
        if !self.header.is_empty() {
            line(&mut out, &self.header);
            let rule: Vec<String> = width.iter().map(|w| "-".repeat(*w)).collect();
            line(&mut out, &rule);
        }
        for r in &self.rows {
            line(&mut out, r);
        }
        out
    }

    /// The table as CSV: the header row, then the rows; the title is the file's name, not a row.
    pub fn to_csv(&self) -> String {
        let mut out = String::new();
        for r in [&self.header].into_iter().chain(&self.rows) {
            let cells: Vec<String> = r.iter().map(|c| csv_field(c)).collect();
            let _ = writeln!(out, "{}", cells.join(","));
        }
        out
    }

    /// Prints the table to standard output, followed by a blank line; with [`csv_into`] set,
    /// also writes it as CSV (a file that cannot be written is a note on stderr, not an error:
    /// the table on the terminal is the command's answer).
    pub fn print(&self) {
        println!("{}", self.render());
        if let Some(dir) = CSV_DIR.get() {
            let stem = csv_stem(&self.title);
            let name = match CSV_NAMES.lock() {
                Ok(mut used) => {
                    let n = used.iter().filter(|u| **u == stem).count();
                    used.push(stem.clone());
                    if n == 0 { format!("{stem}.csv") } else { format!("{stem}_{}.csv", n + 1) }
                }
                Err(_) => format!("{stem}.csv"),
            };
            let path = dir.join(name);
            if let Err(e) =
                std::fs::create_dir_all(dir).and_then(|()| std::fs::write(&path, self.to_csv()))
            {
                eprintln!("stagesim: note: table not written to {}: {e}", path.display());
            }
        }
    }
}

fn looks_numeric(s: &str) -> bool {
    let s = s.trim_start_matches(['+', '-']);
    s.chars().next().is_some_and(|c| c.is_ascii_digit())
}

/// Significant digits for table cells: the tool's one rule (`review::format`).
pub use review::format::sig;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_names_and_fields() {
        assert_eq!(csv_stem("Separation study: 1000 runs, seed 1"), "separation_study");
        assert_eq!(
            csv_stem("Spring ejection in MuJoCo (timestep 0.0001 s)"),
            "spring_ejection_in_mujoco"
        );
        let mut t = Table::new("t", &["a", "b"]);
        t.row(["1, 2", "say \"hi\""]);
        assert_eq!(t.to_csv(), "a,b\n\"1, 2\",\"say \"\"hi\"\"\"\n");
    }

    #[test]
    fn columns_align() {
        let mut t = Table::new("T", &["name", "value"]);
        t.row(["a", "1.5"]).row(["longer", "12.25"]);
        let text = t.render();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[3], "  a         1.5");
        assert_eq!(lines[4], "  longer  12.25");
    }
}
