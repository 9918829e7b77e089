//! Plain-text tables for the terminal: a title, aligned columns, numbers right-aligned.

use std::fmt::Write as _;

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

    /// Prints the table to standard output, followed by a blank line.
    pub fn print(&self) {
        println!("{}", self.render());
    }
}

fn looks_numeric(s: &str) -> bool {
    let s = s.trim_start_matches(['+', '-']);
    s.chars().next().is_some_and(|c| c.is_ascii_digit())
}

/// Formats `v` with `sig` significant digits (no exponent for ordinary magnitudes).
pub fn sig(v: f64, sig: usize) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    if v == 0.0 {
        return "0".into();
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-4..=9).contains(&mag) {
        return format!("{:.*e}", sig.saturating_sub(1), v);
    }
    let decimals = (sig as i32 - 1 - mag).max(0) as usize;
    format!("{v:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(sig(2695.123, 4), "2695");
        assert_eq!(sig(0.0071402, 3), "0.00714");
        assert_eq!(sig(1.5e-7, 2), "1.5e-7");
        assert_eq!(sig(-1.23456, 3), "-1.23");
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
