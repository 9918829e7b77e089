//! Renderings of a figure table ([`review::analysis::figures`]): the terminal table, the CSV
//! and the PNG. All three read the same cells and name each curve by its column, so a curve has
//! one value and one name in each.

use crate::plot::{Chart, Kind};
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::Design;
use review::analysis::figures::{Figure, FigureTable, Fuel};
use std::path::Path;

/// A column header with its unit, as the table and the CSV write it: `name (unit)`.
fn header(t: &FigureTable, k: usize) -> String {
    let c = &t.columns[k];
    if c.unit == "-" { c.name.clone() } else { format!("{} ({})", c.name, c.unit) }
}

/// A cell as the table prints it: five significant digits, or a whole number as such when its
/// whole column is (a stage count, a Delta-V step); empty where the curve has no value.
fn cell(v: Option<f64>, whole: bool) -> String {
    v.map_or(String::new(), |x| if whole { format!("{x:.0}") } else { sig(x, 5) })
}

/// Whether every value of column `k` is a whole number (printed without decimals).
fn whole_column(t: &FigureTable, k: usize) -> bool {
    t.rows.iter().filter_map(|r| r[k]).all(|x| x.fract() == 0.0 && x.abs() < 1e9)
}

/// The terminal table. A table with more curves than rows (paper Fig 6) is printed with the
/// curves as rows, so it stays readable in 100 columns; the CSV keeps the column layout.
pub fn text_table(t: &FigureTable) -> Table {
    let ncol = t.columns.len();
    if ncol > 8 && ncol > t.rows.len() {
        let whole_x = whole_column(t, 0);
        let x: Vec<String> = t.rows.iter().map(|r| cell(r[0], whole_x)).collect();
        let mut head = vec![header(t, 0)];
        head.extend(x);
        let refs: Vec<&str> = head.iter().map(String::as_str).collect();
        let mut out = Table::new(t.title.clone(), &refs);
        for k in 1..ncol {
            let mut row = vec![header(t, k)];
            let whole = whole_column(t, k);
            row.extend(t.rows.iter().map(|r| cell(r[k], whole)));
            out.row(row);
        }
        return out;
    }
    let head: Vec<String> = (0..ncol).map(|k| header(t, k)).collect();
    let refs: Vec<&str> = head.iter().map(String::as_str).collect();
    // A long table (a propagation sampled every few hours) is shown every k-th row on the
    // terminal, the last row always; the CSV and the JSON hold every row.
    let n = t.rows.len();
    let stride = n.div_ceil(MAX_PRINTED_ROWS).max(1);
    let title = if stride > 1 {
        format!("{} (1 row in {stride} of {n}; --out DIR writes all)", t.title)
    } else {
        t.title.clone()
    };
    let mut out = Table::new(title, &refs);
    let whole: Vec<bool> = (0..ncol).map(|k| whole_column(t, k)).collect();
    for (i, r) in t.rows.iter().enumerate() {
        if i % stride == 0 || i + 1 == n {
            out.row(r.iter().zip(&whole).map(|(v, w)| cell(*v, *w)));
        }
    }
    out
}

/// Rows a figure table shows on the terminal before it thins them.
const MAX_PRINTED_ROWS: usize = 60;

/// The CSV: one header row `name (unit)`, then every row at full precision.
pub fn csv(t: &FigureTable) -> String {
    let head: Vec<String> = (0..t.columns.len()).map(|k| header(t, k)).collect();
    let mut out = Table::new("", &head.iter().map(String::as_str).collect::<Vec<_>>());
    for r in &t.rows {
        // A non-finite number is no value, as in the JSON (null).
        out.row(
            r.iter().map(|v| v.filter(|x| x.is_finite()).map_or(String::new(), |x| format!("{x}"))),
        );
    }
    out.to_csv()
}

/// Writes `DIR/<stem>.csv` and `DIR/<stem>.png`.
pub fn write(dir: &Path, t: &FigureTable, d: &Design) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let stem = t.entry.file_stem;
    let path = dir.join(format!("{stem}.csv"));
    std::fs::write(&path, csv(t)).with_context(|| format!("writing {}", path.display()))?;
    chart(t, d).save(&dir.join(format!("{stem}.png")))
}

/// The y axis label of columns 1.. when they share a unit.
fn y_label(t: &FigureTable, what: &str) -> String {
    let unit = t.columns.get(1).map_or("-", |c| c.unit);
    if unit == "-" { what.to_string() } else { format!("{what} ({unit})") }
}

/// A staircase of the stage count against Delta-V from "largest Delta-V of N stages" cells:
/// N stages are needed from the (N-1)-stage value up to the N-stage one.
fn staircase(t: &FigureTable, k: usize) -> Vec<(f64, f64)> {
    let mut pts = vec![(0.0, 1.0)];
    for (n, dv) in t.points(k) {
        pts.push((dv, n));
        pts.push((dv, n + 1.0));
    }
    pts.pop();
    pts
}

/// The PNG of the table.
pub fn chart(t: &FigureTable, d: &Design) -> Chart {
    let x = header(t, 0);
    let name = |k: usize| t.columns[k].name.clone();
    let curves = 1..t.columns.len();
    match t.entry.figure {
        Figure::DeltaVVsWetMass => Chart::new(&t.title, x, "Delta-V (m/s)")
            .points(name(2), &t.points(2))
            .dashed(name(3), &t.points(3))
            .hline(d.mission().delta_v_target_m_s, "mission Delta-V"),
        Figure::ApproximationError | Figure::MassRatioError => {
            let mut c = Chart::new(&t.title, x, y_label(t, "error against exact"));
            for k in curves {
                c = c.line(name(k), &t.points(k));
            }
            if t.entry.figure == Figure::ApproximationError { c.integer_x() } else { c }
        }
        Figure::StagesRequired => {
            let closed = match t.entry.fuel {
                Fuel::Accounted => "closed form, ceil(eq 7)",
                Fuel::Neglected => "closed form, ceil(thesis eq 3.36)",
            };
            Chart::new(&t.title, "mission Delta-V (m/s)", "stages required")
                .line(closed, &staircase(t, 1))
                .dashed("exact count", &staircase(t, 2))
                .integer_y()
        }
        Figure::ThrustLifetime => {
            let mut c = Chart::new(&t.title, x, "thrust F / F0")
                .x_range(1.0, 2.0)
                .note("lines: closed form; markers: exact boundary");
            for k in (1..t.columns.len()).step_by(2) {
                let keep = |p: &(f64, f64)| p.1 <= 4.5;
                let ana: Vec<_> = t.points(k).into_iter().filter(keep).collect();
                let num: Vec<_> = t.points(k + 1).into_iter().filter(keep).collect();
                // A count that needs more than the axis shows almost everywhere is in the table,
                // not a stray dot on the plot.
                if ana.len() < 2 {
                    continue;
                }
                let label = name(k).split(',').next().unwrap_or_default().to_string();
                c = c.line(label, &ana);
                if !num.is_empty() {
                    c = c.companion_points(&num);
                }
            }
            c
        }
        Figure::FiringTimeRatio => Chart::new(&t.title, x, "ratio tau (-)")
            .line(name(1), &t.points(1))
            .dashed(name(2), &t.points(2)),
        Figure::DeltaVDensity => {
            // Columns in pairs (Monte Carlo, eqs 14-15): the paper's five stages, then the
            // design's count when it differs; each pair on its own histogram bins.
            let mut c = Chart::new(&t.title, x, "probability density (1/(m/s))");
            let pairs = (t.columns.len() - 1) / 2;
            for k in (1..t.columns.len() - 1).step_by(2) {
                let mc = t.points(k);
                let w = if mc.len() > 1 { mc[1].0 - mc[0].0 } else { 1.0 };
                let bars: Vec<_> = mc.iter().map(|p| (p.0 - 0.5 * w, p.1)).collect();
                c = c.series(name(k), &bars, Kind::Bars).line(name(k + 1), &t.points(k + 1));
            }
            // The statistics (two notes per stage count) read the figure; the rest is in the
            // table.
            for n in t.notes.iter().take(2 * pairs) {
                c = c.note(n.clone());
            }
            c
        }
        Figure::SuccessVsSigma => Chart::new(&t.title, x, "probability of success (%)")
            .line(name(1), &t.points(1))
            .points(name(2), &t.points(2))
            .dashed(name(3), &t.points(3))
            .vline(d.stack().lifetime_sigma_s / review::units::HOUR, "the design's sigma_L"),
        Figure::MassVolume => Chart::new(&t.title, x, "mass (kg) / volume (U)")
            .integer_x()
            .line(header(t, 1), &t.points(1))
            .line(header(t, 2), &t.points(2))
            .hline(d.spacecraft().initial_mass_kg, "spacecraft mass (kg)")
            .hline(d.spacecraft().volume_u, "spacecraft volume (U)"),
        Figure::OptimalFiringTimes => {
            let mut c =
                Chart::new(&t.title, x, "firing time / lifetime (-)").y_range(0.0, 1.1).integer_x();
            for k in curves {
                c = c.series(name(k), &t.points(k), Kind::Points);
            }
            c
        }
        Figure::TimingSavings => Chart::new(&t.title, x, "firing time (h)")
            .line(name(2), &t.points(2))
            .dashed(name(3), &t.points(3)),
        Figure::ReferenceTransfer => Chart::new(&t.title, x, "radius (km)")
            .line(name(1), &t.points(1))
            .dashed(name(2), &t.points(2)),
        Figure::ReferenceTransferError | Figure::ReferenceEscapeError => {
            // Errors span decades (v_r starts near 100 %): a log axis, positive cells only.
            let mut c = Chart::new(&t.title, x, "error or ratio (%)").log_y();
            for k in curves {
                let pts: Vec<_> = t.points(k).into_iter().filter(|p| p.1 > 0.0).collect();
                c = c.line(name(k), &pts);
            }
            c
        }
    }
}
