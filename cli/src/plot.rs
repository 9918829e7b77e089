//! PNG charts for `--out DIR`: labelled axes with units, a legend, optional log axes.
//!
//! A thin layer over plotters' bitmap backend with an embedded DejaVu Sans font, so plots render
//! the same on a machine without system fonts. What it decides so every figure reads the same:
//!
//! - one palette of distinct colours (Okabe-Ito first, colour-blind safe); every legend entry, data
//!   or reference line, gets its own colour, and marker series each get their own marker shape;
//! - the legend goes into the plot corner the data leaves empty, or, when none is, under the plot
//!   in as many columns as the image width holds (the image grows taller, never wider, so every
//!   figure prints its text at the same size); each entry is drawn as its series is (dashed,
//!   thin, marker, bar);
//! - ticks are computed here ("nice" 1-2-5 steps, exact 0, thousands separators from 10 000;
//!   1-2-5 per decade on short log axes, integers only on integer axes);
//! - a series identical to an earlier one is named in that one's legend entry ("wire 1 = wire 2
//!   (identical)") instead of hiding unseen underneath it.
//!
//! ```ignore
//! Chart::new("Delta-V vs stages", "stages N", "Delta-V (m/s)")
//!     .line("exact", &points)
//!     .points("eq 6", &approx)
//!     .hline(2695.0, "GEO escape")
//!     .integer_x()
//!     .save(&dir.join("fig3.png"))?;
//! ```

use anyhow::{Context as _, Result, anyhow};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::prelude::*;
use std::ops::Range;
use std::path::Path;
use std::sync::Once;

/// Drawing style of one series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Connected line.
    Line,
    /// Dashed line (references, approximations).
    Dashed,
    /// Markers only (samples, Monte Carlo).
    Points,
    /// Bars from (left edge, value) pairs of equal width (histograms).
    Bars,
    /// A filled polygon (a body drawn to scale, e.g. the Earth).
    Filled,
}

/// One data series.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (x, y) pairs; for `Bars`, (left bin edge, height).
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub kind: Kind,
    /// Drawn in the previous series' colour, without a legend entry of its own (the same case
    /// by another method, e.g. exact markers on an approximation's line).
    pub companion: bool,
}

/// A chart being assembled; [`Chart::save`] renders it.
#[derive(Debug, Clone)]
pub struct Chart {
    title: String,
    x_label: String,
    y_label: String,
    series: Vec<Series>,
    hlines: Vec<(f64, String)>,
    vlines: Vec<(f64, String)>,
    notes: Vec<String>,
    log_x: bool,
    log_y: bool,
    int_x: bool,
    int_y: bool,
    equal_aspect: bool,
    x_range: Option<(f64, f64)>,
    y_range: Option<(f64, f64)>,
    size: (u32, u32),
}

/// Distinct colours: Okabe-Ito (without its yellow, too pale on white), then four more.
const PALETTE: [RGBColor; 11] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(188, 189, 34),
    RGBColor(127, 127, 127),
];

/// Marker shapes of point series, in turn.
#[derive(Debug, Clone, Copy)]
enum Marker {
    Circle,
    Square,
    TriangleUp,
    Diamond,
    TriangleDown,
    Hexagon,
}

const MARKERS: [Marker; 6] = [
    Marker::Circle,
    Marker::Square,
    Marker::TriangleUp,
    Marker::Diamond,
    Marker::TriangleDown,
    Marker::Hexagon,
];

impl Marker {
    /// Vertices around (0, 0), pixels, for a marker of radius `r`.
    fn polygon(self, r: f64) -> Vec<(i32, i32)> {
        let ring = |n: usize, phase: f64, rr: f64| -> Vec<(i32, i32)> {
            (0..n)
                .map(|k| {
                    let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                    ((rr * a.cos()).round() as i32, (-rr * a.sin()).round() as i32)
                })
                .collect()
        };
        use std::f64::consts::FRAC_PI_2;
        match self {
            Marker::Circle => ring(16, 0.0, r),
            Marker::Square => ring(4, FRAC_PI_2 / 2.0, r * 1.2),
            Marker::TriangleUp => ring(3, FRAC_PI_2, r * 1.3),
            Marker::Diamond => ring(4, 0.0, r * 1.3),
            Marker::TriangleDown => ring(3, -FRAC_PI_2, r * 1.3),
            Marker::Hexagon => ring(6, 0.0, r * 1.15),
        }
    }
}

/// How an entry is drawn in the legend.
#[derive(Debug, Clone, Copy)]
enum Swatch {
    Line,
    Dashed,
    /// Thin dashed reference line.
    Reference,
    Marker(Marker),
    Box,
    /// Text only.
    None,
}

/// One legend entry.
#[derive(Debug, Clone)]
struct Entry {
    label: String,
    color: RGBColor,
    swatch: Swatch,
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Place {
    /// Inside the plot: (column, row), 0 = left / bottom, 1 = centre, 2 = right / top.
    Inside(u8, u8),
    /// Under the plot, within the image width (the image grows taller by the legend).
    Below,
}

/// How the legend's entries are laid out: the entries drawn with a swatch in columns of `rows`,
/// filled down first (so an entry stays beside the one it was added after), each column as wide
/// as its widest entry, then the text-only notes (last in [`Chart::entries`]), one a line across
/// the whole box.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Layout {
    rows: usize,
    /// Entries with a swatch (the first ones).
    swatched: usize,
    /// Text-only notes (the rest).
    notes: usize,
    /// Width of each column, pixels.
    column_px: Vec<i32>,
    /// Width of the widest note, pixels.
    note_px: i32,
}

impl Layout {
    /// One column: the legend inside the plot.
    fn single(entries: &[Entry]) -> Self {
        Self::with_columns(entries, 1)
    }

    /// The most columns whose box fits in `width_px` (at least one), with as few rows as that
    /// allows: the legend under the plot.
    fn fitting(entries: &[Entry], width_px: i32) -> Self {
        let n = Self::single(entries).swatched;
        (2..=n)
            .rev()
            .map(|c| Self::with_columns(entries, c))
            .find(|l| l.size().0 <= width_px)
            .unwrap_or_else(|| Self::single(entries))
    }

    /// `columns` columns at most, as many rows as they need, and no empty column.
    fn with_columns(entries: &[Entry], columns: usize) -> Self {
        // DejaVu Sans at 15 px averages about 7.2 px per character; 52 px hold the swatch and
        // the padding.
        let width = |e: &Entry| 52 + (e.label.chars().count() as f64 * 7.2) as i32;
        let (notes, swatched): (Vec<&Entry>, Vec<&Entry>) =
            entries.iter().partition(|e| matches!(e.swatch, Swatch::None));
        let rows = swatched.len().div_ceil(columns.max(1));
        let column_px = swatched
            .chunks(rows.max(1))
            .map(|c| c.iter().map(|e| width(e)).max().unwrap_or(0))
            .collect();
        Self {
            rows,
            swatched: swatched.len(),
            notes: notes.len(),
            column_px,
            note_px: notes.iter().map(|e| width(e)).max().unwrap_or(0),
        }
    }

    /// The box, pixels.
    fn size(&self) -> (i32, i32) {
        let w = self.column_px.iter().sum::<i32>().max(self.note_px);
        (w, 10 + LEGEND_ROW * (self.rows + self.notes) as i32)
    }

    /// Offset of entry `k`'s line from the box's top-left corner, pixels.
    fn cell(&self, k: usize) -> (i32, i32) {
        if k < self.swatched {
            let rows = self.rows.max(1);
            let x = self.column_px.iter().take(k / rows).sum::<i32>();
            (x, LEGEND_ROW * (k % rows) as i32)
        } else {
            (0, LEGEND_ROW * (self.rows + k - self.swatched) as i32)
        }
    }
}

const MARGIN: u32 = 15;
const X_AREA: u32 = 55;
const Y_AREA: u32 = 90;
const TITLE_PX: u32 = 40;
const LEGEND_FONT: u32 = 15;
const LEGEND_ROW: i32 = 21;

/// One axis: its range, linear or logarithmic, and the ticks it labels.
#[derive(Debug, Clone)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    ticks: Vec<f64>,
    minor: Vec<f64>,
    /// Decimals of a linear tick label (from the step); `None` on log axes.
    decimals: Option<usize>,
}

impl Axis {
    fn new(lo: f64, hi: f64, log: bool, integer: bool) -> Self {
        let (lo, hi) = if hi > lo { (lo, hi) } else { (lo - 0.5, hi + 0.5) };
        if log {
            let (ticks, minor) = log_ticks(lo, hi);
            if ticks.len() >= 2 {
                return Self { lo, hi, log, ticks, minor, decimals: None };
            }
        }
        let (ticks, step) = linear_ticks(lo, hi, integer);
        let decimals = (-step.log10().floor()).max(0.0) as usize;
        let ticks = if log { ticks.into_iter().filter(|t| *t > 0.0).collect() } else { ticks };
        Self { lo, hi, log, ticks, minor: vec![], decimals: Some(decimals) }
    }

    /// The text of a tick: "0" for zero, the step's decimals on linear axes (with thousands
    /// separators), four significant digits on log axes and for extreme magnitudes.
    fn label(&self, v: f64) -> String {
        if v == 0.0 {
            return "0".into();
        }
        match self.decimals {
            Some(d) if v.abs() < 1e7 && v.abs() >= 1e-4 => group_thousands(&format!("{v:.d$}")),
            _ => tick_label(v),
        }
    }
}

impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let f = if self.log {
            (value.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())
        } else {
            (value - self.lo) / (self.hi - self.lo)
        };
        let px = f64::from(limit.0) + f * f64::from(limit.1 - limit.0);
        px.clamp(-1e6, 1e6).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() { self.minor.clone() } else { self.ticks.clone() }
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

/// Ticks of a linear axis at a 1-2-5 step, about 8 of them, and the step; multiples of the step,
/// so 0 is exactly 0. `integer`: the step is a whole number.
fn linear_ticks(lo: f64, hi: f64, integer: bool) -> (Vec<f64>, f64) {
    // Integer axes (stage counts, usually a dozen or fewer) label every whole number they can.
    let raw = (hi - lo) / if integer { 12.0 } else { 8.0 };
    let mag = 10f64.powf(raw.log10().floor());
    let mut step = [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(mag);
    if integer {
        step = step.max(1.0).round();
    }
    let k0 = (lo / step).ceil() as i64;
    let k1 = (hi / step).floor() as i64;
    ((k0..=k1).map(|k| k as f64 * step).collect(), step)
}

/// Ticks of a log axis: every decade; 1-2-5 within a decade when it spans at most three; minor
/// ticks at 1..9 per decade.
fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let d0 = lo.log10().floor() as i32;
    let d1 = hi.log10().ceil() as i32;
    let decades = d1 - d0;
    let every = (decades / 8).max(1);
    let mults: &[f64] = if decades <= 3 { &[1.0, 2.0, 5.0] } else { &[1.0] };
    let inside = |v: &f64| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9);
    let mut ticks = vec![];
    let mut minor = vec![];
    for d in d0..=d1 {
        let p = 10f64.powi(d);
        if (d - d0) % every == 0 {
            ticks.extend(mults.iter().map(|m| m * p).filter(inside));
        }
        minor.extend((1..10).map(|m| f64::from(m) * p).filter(inside));
    }
    (ticks, minor)
}

/// "12345.5" -> "12,345.5" from five integer digits on (keeps "1250" short).
fn group_thousands(s: &str) -> String {
    let (sign, rest) = s.strip_prefix('-').map_or(("", s), |r| ("-", r));
    let (int, frac) = rest.split_once('.').map_or((rest, None), |(a, b)| (a, Some(b)));
    if int.len() < 5 || !int.bytes().all(|b| b.is_ascii_digit()) {
        return s.to_string();
    }
    let mut out = String::new();
    for (i, c) in int.chars().enumerate() {
        if i > 0 && (int.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    match frac {
        Some(f) => format!("{sign}{out}.{f}"),
        None => format!("{sign}{out}"),
    }
}

impl Chart {
    /// An empty chart; axis labels should carry units, e.g. `"time (h)"`.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: vec![],
            hlines: vec![],
            vlines: vec![],
            notes: vec![],
            log_x: false,
            log_y: false,
            int_x: false,
            int_y: false,
            equal_aspect: false,
            x_range: None,
            y_range: None,
            size: (1000, 650),
        }
    }

    /// Adds a series of the given kind.
    pub fn series(mut self, label: impl Into<String>, points: &[(f64, f64)], kind: Kind) -> Self {
        self.series.push(Series {
            label: label.into(),
            points: points.to_vec(),
            kind,
            companion: false,
        });
        self
    }

    /// Adds a connected line.
    pub fn line(self, label: impl Into<String>, points: &[(f64, f64)]) -> Self {
        self.series(label, points, Kind::Line)
    }

    /// Adds a dashed line.
    pub fn dashed(self, label: impl Into<String>, points: &[(f64, f64)]) -> Self {
        self.series(label, points, Kind::Dashed)
    }

    /// Adds markers.
    pub fn points(self, label: impl Into<String>, points: &[(f64, f64)]) -> Self {
        self.series(label, points, Kind::Points)
    }

    /// Adds markers in the previous series' colour, with no legend entry of their own (say what
    /// they are with [`Chart::note`]).
    pub fn companion_points(mut self, points: &[(f64, f64)]) -> Self {
        let label = self.series.last().map(|s| s.label.clone()).unwrap_or_default();
        self.series.push(Series {
            label,
            points: points.to_vec(),
            kind: Kind::Points,
            companion: true,
        });
        self
    }

    /// Adds a histogram of `values` with `bins` equal bins over their range (integer y ticks).
    pub fn histogram(self, label: impl Into<String>, values: &[f64], bins: usize) -> Self {
        let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        let (lo, hi) = finite
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        let bins = bins.max(1);
        let width = if hi > lo { (hi - lo) / bins as f64 } else { 1.0 };
        let mut counts = vec![0.0; bins];
        for v in &finite {
            let i = (((v - lo) / width) as usize).min(bins - 1);
            counts[i] += 1.0;
        }
        let pts: Vec<(f64, f64)> =
            counts.iter().enumerate().map(|(i, c)| (lo + i as f64 * width, *c)).collect();
        // Counts are whole numbers: no "2.5 runs" tick.
        let mut chart = self.series(label, &pts, Kind::Bars);
        chart.int_y = !chart.log_y;
        chart
    }

    /// A horizontal reference line (a requirement, a published value), thin and dashed.
    pub fn hline(mut self, y: f64, label: impl Into<String>) -> Self {
        self.hlines.push((y, label.into()));
        self
    }

    /// A vertical reference line, thin and dashed.
    pub fn vline(mut self, x: f64, label: impl Into<String>) -> Self {
        self.vlines.push((x, label.into()));
        self
    }

    /// A text-only legend line (how to read the figure, e.g. "lines: eq 8, markers: exact").
    pub fn note(mut self, text: impl Into<String>) -> Self {
        self.notes.push(text.into());
        self
    }

    /// Logarithmic x axis (positive data only).
    pub fn log_x(mut self) -> Self {
        self.log_x = true;
        self
    }

    /// Logarithmic y axis (positive data only).
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }

    /// Whole-number ticks on x (stage counts).
    pub fn integer_x(mut self) -> Self {
        self.int_x = true;
        self
    }

    /// Whole-number ticks on y (stage counts).
    pub fn integer_y(mut self) -> Self {
        self.int_y = true;
        self
    }

    /// The same length per pixel on both axes (orbits drawn round); the ranges are widened to fit.
    pub fn equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }

    /// Fixes the x range instead of fitting the data.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// Fixes the y range instead of fitting the data.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// The series added so far, in order (for tests of a figure's content).
    #[cfg(test)]
    pub fn series_list(&self) -> &[Series] {
        &self.series
    }

    /// Renders the chart to a PNG file.
    pub fn save(&self, path: &Path) -> Result<()> {
        register_font();
        self.draw(path).with_context(|| format!("drawing the plot {}", path.display()))
    }

    /// Data ranges with a small margin, honouring fixed ranges and log axes.
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let mut xs: Vec<f64> = vec![];
        let mut ys: Vec<f64> = vec![];
        for s in &self.series {
            for &(x, y) in &s.points {
                xs.push(x);
                ys.push(y);
            }
            if s.kind == Kind::Bars && s.points.len() > 1 {
                let w = s.points[1].0 - s.points[0].0;
                xs.push(s.points[s.points.len() - 1].0 + w);
                ys.push(0.0);
            }
        }
        xs.extend(self.vlines.iter().map(|v| v.0));
        ys.extend(self.hlines.iter().map(|h| h.0));
        let fit = |v: &[f64], log: bool| {
            let v: Vec<f64> =
                v.iter().copied().filter(|a| a.is_finite() && (!log || *a > 0.0)).collect();
            let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            if !lo.is_finite() {
                return if log { (0.1, 10.0) } else { (0.0, 1.0) };
            }
            if log {
                let (lo, hi) = if hi > lo { (lo, hi) } else { (lo / 2.0, hi * 2.0) };
                (lo / 1.2, hi * 1.2)
            } else {
                let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
                (lo - 0.04 * span, hi + 0.04 * span)
            }
        };
        (
            self.x_range.unwrap_or_else(|| fit(&xs, self.log_x)),
            self.y_range.unwrap_or_else(|| fit(&ys, self.log_y)),
        )
    }

    /// The legend entries in drawing order, each with its colour, and the series drawn (index
    /// into `self.series`, colour, marker); a series identical to an earlier one is merged into
    /// that one's entry.
    fn entries(&self) -> (Vec<Entry>, Vec<(usize, RGBColor, Marker)>) {
        let mut entries: Vec<Entry> = vec![];
        let mut drawn = vec![];
        let mut owner: Vec<Option<usize>> = vec![];
        let mut markers = 0;
        for (i, s) in self.series.iter().enumerate() {
            let twin = (0..i).find(|&j| {
                let t = &self.series[j];
                t.kind == s.kind && !s.points.is_empty() && t.points == s.points
            });
            if let Some(j) = twin
                && let Some(e) = owner[j]
            {
                entries[e].label = format!("{} = {} (identical)", entries[e].label, s.label);
                owner.push(Some(e));
                continue;
            }
            if s.companion
                && let Some(&(_, color, _)) = drawn.last()
            {
                drawn.push((i, color, MARKERS[0]));
                owner.push(None);
                continue;
            }
            let color = PALETTE[entries.len() % PALETTE.len()];
            let marker = MARKERS[markers % MARKERS.len()];
            let swatch = match s.kind {
                Kind::Line => Swatch::Line,
                Kind::Dashed => Swatch::Dashed,
                Kind::Points => {
                    markers += 1;
                    Swatch::Marker(marker)
                }
                Kind::Bars | Kind::Filled => Swatch::Box,
            };
            owner.push(Some(entries.len()));
            drawn.push((i, color, marker));
            entries.push(Entry { label: s.label.clone(), color, swatch });
        }
        for (_, label) in self.hlines.iter().chain(&self.vlines) {
            let color = PALETTE[entries.len() % PALETTE.len()];
            entries.push(Entry { label: label.clone(), color, swatch: Swatch::Reference });
        }
        for n in &self.notes {
            entries.push(Entry { label: n.clone(), color: BLACK, swatch: Swatch::None });
        }
        (entries, drawn)
    }

    /// Legend box size in pixels for these entries in one column (inside the plot).
    fn legend_size(entries: &[Entry]) -> (i32, i32) {
        Layout::single(entries).size()
    }

    /// Where a legend of `size` pixels on a plot of `plot` pixels covers no data: a corner, the
    /// middle of an edge or the centre, else under the plot.
    fn place(&self, x: &Axis, y: &Axis, plot: (i32, i32), size: (i32, i32)) -> Place {
        let fx = |v: f64| {
            if x.log {
                (v.ln() - x.lo.ln()) / (x.hi.ln() - x.lo.ln())
            } else {
                (v - x.lo) / (x.hi - x.lo)
            }
        };
        let fy = |v: f64| {
            if y.log {
                (v.ln() - y.lo.ln()) / (y.hi.ln() - y.lo.ln())
            } else {
                (v - y.lo) / (y.hi - y.lo)
            }
        };
        // Everything drawn, as points in the unit square (lines sampled along their segments).
        let mut pts: Vec<(f64, f64)> = vec![];
        let segment = |a: (f64, f64), b: (f64, f64), out: &mut Vec<(f64, f64)>| {
            for k in 0..=12 {
                let t = f64::from(k) / 12.0;
                out.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
            }
        };
        for s in &self.series {
            let p: Vec<(f64, f64)> = s
                .points
                .iter()
                .map(|&(a, b)| (fx(a), fy(b)))
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .collect();
            match s.kind {
                Kind::Points => pts.extend(&p),
                Kind::Bars => {
                    let base = if y.log { 0.0 } else { fy(0.0) };
                    for &(a, b) in &p {
                        segment((a, base), (a, b), &mut pts);
                    }
                }
                _ => {
                    pts.extend(&p);
                    for w in p.windows(2) {
                        segment(w[0], w[1], &mut pts);
                    }
                }
            }
        }
        for (v, _) in &self.hlines {
            segment((0.0, fy(*v)), (1.0, fy(*v)), &mut pts);
        }
        for (v, _) in &self.vlines {
            segment((fx(*v), 0.0), (fx(*v), 1.0), &mut pts);
        }
        let w = (f64::from(size.0) + 20.0) / f64::from(plot.0);
        let h = (f64::from(size.1) + 20.0) / f64::from(plot.1);
        if w > 0.6 || h > 0.7 {
            return Place::Below;
        }
        // Corners first, then the middles of the edges, then the centre.
        const CANDIDATES: [(u8, u8); 9] =
            [(2, 2), (0, 2), (2, 0), (0, 0), (1, 2), (1, 0), (2, 1), (0, 1), (1, 1)];
        for (col, row) in CANDIDATES {
            let x0 = f64::from(col) * (1.0 - w) / 2.0;
            let y0 = f64::from(row) * (1.0 - h) / 2.0;
            let (x1, y1) = (x0 + w, y0 + h);
            if !pts.iter().any(|(a, b)| *a >= x0 && *a <= x1 && *b >= y0 && *b <= y1) {
                return Place::Inside(col, row);
            }
        }
        Place::Below
    }

    fn draw(&self, path: &Path) -> Result<()> {
        let ((x0, x1), (mut y0, mut y1)) = self.ranges();
        let (mut x0, mut x1) = (x0, x1);
        let (entries, drawn) = self.entries();
        let lsize = Self::legend_size(&entries);
        let plot_px = |width: u32| {
            (
                (width - 2 * MARGIN - Y_AREA) as i32,
                (self.size.1 - TITLE_PX - 2 * MARGIN - X_AREA) as i32,
            )
        };
        let probe_x = Axis::new(x0, x1, self.log_x, self.int_x);
        let probe_y = Axis::new(y0, y1, self.log_y, self.int_y);
        let place = if entries.is_empty() {
            Place::Inside(2, 2)
        } else {
            self.place(&probe_x, &probe_y, plot_px(self.size.0), lsize)
        };
        // Under the plot the legend takes as many columns as the image width holds, and the
        // image grows taller by it: the width, and with it the printed text size, stays the
        // same for every figure.
        let layout = if place == Place::Below {
            Layout::fitting(&entries, (self.size.0 - 2 * MARGIN) as i32)
        } else {
            Layout::single(&entries)
        };
        let lsize = layout.size();
        let legend_h = if place == Place::Below { lsize.1.unsigned_abs() + MARGIN } else { 0 };
        let (width, height) = (self.size.0, self.size.1 + legend_h);
        let (pw, ph) = plot_px(self.size.0);
        if self.equal_aspect && !self.log_x && !self.log_y {
            let (ux, uy) = ((x1 - x0) / f64::from(pw), (y1 - y0) / f64::from(ph));
            if ux > uy {
                let (c, half) = (0.5 * (y0 + y1), 0.5 * ux * f64::from(ph));
                (y0, y1) = (c - half, c + half);
            } else {
                let (c, half) = (0.5 * (x0 + x1), 0.5 * uy * f64::from(pw));
                (x0, x1) = (c - half, c + half);
            }
        }
        let xa = Axis::new(x0, x1, self.log_x, self.int_x);
        let ya = Axis::new(y0, y1, self.log_y, self.int_y);

        let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        // A title wider than the image is set smaller (down to the axis labels' size) rather
        // than cut off at the edges. plotters' estimate runs about 10 % short of the glyphs it
        // draws with the embedded font, hence the 1.15.
        let fits = |px: &f64| {
            root.estimate_text_size(&self.title, &("sans-serif", *px).into())
                .is_ok_and(|(w, _)| f64::from(w) * 1.15 + f64::from(2 * MARGIN) <= f64::from(width))
        };
        let title_px = [24.0, 22.0, 20.0].into_iter().find(fits).unwrap_or(18.0);
        let body =
            root.titled(&self.title, ("sans-serif", title_px)).map_err(|e| anyhow!("{e}"))?;
        let body_h = body.dim_in_pixel().1;
        let (plot_area, legend_area) = body.split_vertically(body_h.saturating_sub(legend_h));
        let mut chart = ChartBuilder::on(&plot_area)
            .margin(MARGIN)
            .x_label_area_size(X_AREA)
            .y_label_area_size(Y_AREA)
            .build_cartesian_2d(xa.clone(), ya.clone())
            .map_err(|e| anyhow!("{e}"))?;
        let xl = |v: &f64| xa.label(*v);
        let yl = |v: &f64| ya.label(*v);
        chart
            .configure_mesh()
            .x_label_formatter(&xl)
            .y_label_formatter(&yl)
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 18))
            .bold_line_style(RGBColor(225, 225, 225))
            .light_line_style(RGBColor(244, 244, 244))
            .draw()
            .map_err(|e| anyhow!("{e}"))?;

        let keep = |&(a, b): &(f64, f64)| {
            a.is_finite() && b.is_finite() && (!self.log_x || a > 0.0) && (!self.log_y || b > 0.0)
        };
        for (i, color, marker) in &drawn {
            let s = &self.series[*i];
            let color = *color;
            let pts = s.points.iter().copied().filter(keep);
            match s.kind {
                Kind::Line => {
                    chart.draw_series(LineSeries::new(pts, color.stroke_width(2))).drawn()?;
                }
                Kind::Dashed => {
                    chart
                        .draw_series(DashedLineSeries::new(pts, 10, 6, color.stroke_width(2)))
                        .drawn()?;
                }
                Kind::Points => {
                    let shape = marker.polygon(4.0);
                    chart
                        .draw_series(pts.map(|p| {
                            EmptyElement::at(p) + Polygon::new(shape.clone(), color.filled())
                        }))
                        .drawn()?;
                }
                Kind::Bars => {
                    let w = if s.points.len() > 1 { s.points[1].0 - s.points[0].0 } else { 1.0 };
                    let base = if self.log_y { y0 } else { 0.0 };
                    chart
                        .draw_series(pts.map(|(bx, h)| {
                            Rectangle::new([(bx, base), (bx + w, h)], color.mix(0.6).filled())
                        }))
                        .drawn()?;
                }
                Kind::Filled => {
                    chart
                        .draw_series(std::iter::once(Polygon::new(
                            pts.collect::<Vec<_>>(),
                            color.mix(0.8).filled(),
                        )))
                        .drawn()?;
                }
            }
        }
        let refs = entries.iter().filter(|e| matches!(e.swatch, Swatch::Reference));
        let lines = self
            .hlines
            .iter()
            .map(|(v, _)| [(x0, *v), (x1, *v)])
            .chain(self.vlines.iter().map(|(v, _)| [(*v, y0), (*v, y1)]));
        for (e, ends) in refs.zip(lines) {
            let style = ShapeStyle::from(&e.color).stroke_width(1);
            chart.draw_series(DashedLineSeries::new(ends, 8, 5, style)).drawn()?;
        }

        if !entries.is_empty() {
            let (target, origin) = match place {
                Place::Below => {
                    // Centred under the plotting area, inside the image.
                    let (rx, _) = chart.plotting_area().get_pixel_range();
                    let x = (rx.start + rx.end - lsize.0) / 2;
                    let x = x.min(width as i32 - MARGIN as i32 - lsize.0).max(MARGIN as i32);
                    (&legend_area, (x, 0))
                }
                Place::Inside(col, row) => {
                    // The plotting area's pixel range is absolute; the legend is drawn on the
                    // plot area, whose origin is its own base pixel. Pixel y grows downwards.
                    let (px, py) = plot_area.get_base_pixel();
                    let (rx, ry) = chart.plotting_area().get_pixel_range();
                    let free_x = (rx.end - rx.start - lsize.0 - 20).max(0);
                    let free_y = (ry.end - ry.start - lsize.1 - 20).max(0);
                    let x = rx.start + 10 + i32::from(col) * free_x / 2;
                    let y = ry.end - lsize.1 - 10 - i32::from(row) * free_y / 2;
                    (&plot_area, (x - px, y - py))
                }
            };
            draw_legend(target, origin, &layout, &entries)?;
        }
        root.present().map_err(|e| anyhow!("{e}"))?;
        Ok(())
    }
}

/// Draws the legend box at `origin` (pixels in `area`) in `layout`, each entry in its series'
/// style.
fn draw_legend(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    origin: (i32, i32),
    layout: &Layout,
    entries: &[Entry],
) -> Result<()> {
    let (ox, oy) = origin;
    let size = layout.size();
    area.draw(&Rectangle::new([(ox, oy), (ox + size.0, oy + size.1)], WHITE.mix(0.9).filled()))
        .drawn()?;
    area.draw(&Rectangle::new([(ox, oy), (ox + size.0, oy + size.1)], BLACK.stroke_width(1)))
        .drawn()?;
    for (k, e) in entries.iter().enumerate() {
        let (dx, dy) = layout.cell(k);
        let cy = oy + 5 + dy + LEGEND_ROW / 2;
        let (a, b) = (ox + dx + 8, ox + dx + 36);
        let c = e.color;
        match e.swatch {
            Swatch::Line => {
                area.draw(&PathElement::new([(a, cy), (b, cy)], c.stroke_width(2))).drawn()?;
            }
            Swatch::Dashed => {
                for (s, t) in [(a, a + 10), (a + 16, b)] {
                    area.draw(&PathElement::new([(s, cy), (t, cy)], c.stroke_width(2))).drawn()?;
                }
            }
            Swatch::Reference => {
                for (s, t) in [(a, a + 7), (a + 11, a + 18), (a + 22, b)] {
                    area.draw(&PathElement::new([(s, cy), (t, cy)], c.stroke_width(1))).drawn()?;
                }
            }
            Swatch::Marker(m) => {
                let mark =
                    EmptyElement::at(((a + b) / 2, cy)) + Polygon::new(m.polygon(4.0), c.filled());
                area.draw(&mark).drawn()?;
            }
            Swatch::Box => {
                let bar = Rectangle::new([(a + 4, cy - 6), (b - 4, cy + 6)], c.mix(0.6).filled());
                area.draw(&bar).drawn()?;
            }
            Swatch::None => {}
        }
        let x = if matches!(e.swatch, Swatch::None) { a } else { b + 6 };
        area.draw(&Text::new(
            e.label.clone(),
            (x, cy - 8),
            ("sans-serif", LEGEND_FONT).into_font().color(&BLACK),
        ))
        .drawn()?;
    }
    Ok(())
}

/// An axis tick: four significant digits without trailing zeros ("2", "0.05", "1.5e-7").
fn tick_label(v: f64) -> String {
    group_thousands(&review::format::sig_trim(v, 4))
}

/// Turns plotters' drawing errors into anyhow errors by their message (they borrow the backend's
/// error type, which need not be `Send + Sync`).
trait Drawn<T> {
    fn drawn(self) -> Result<T>;
}

impl<T, E: std::fmt::Display> Drawn<T> for std::result::Result<T, E> {
    fn drawn(self) -> Result<T> {
        self.map_err(|e| anyhow!("{e}"))
    }
}

/// Registers the embedded font as plotters' "sans-serif" (once per process).
fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font shipped by the `dejavu` crate.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick_label(2.0), "2");
        assert_eq!(tick_label(0.05), "0.05");
        assert_eq!(tick_label(9.99999999e-5), "1.000e-4");
        assert_eq!(tick_label(1250.0), "1250");
        assert_eq!(tick_label(384_400.0), "384,400");
    }

    #[test]
    fn linear_ticks_hit_zero_exactly_and_group_thousands() {
        let a = Axis::new(-1.0 - 2.2e-16, 1.0, false, false);
        assert!(a.ticks.contains(&0.0), "{:?}", a.ticks);
        assert!(a.ticks.iter().all(|t| !a.label(*t).contains('e')));
        assert_eq!(a.label(0.0), "0");
        assert_eq!(a.label(-0.5), "-0.5");
        let km = Axis::new(-420_000.0, 420_000.0, false, false);
        assert_eq!(km.label(200_000.0), "200,000");
        assert_eq!(km.label(-200_000.0), "-200,000");
    }

    #[test]
    fn integer_axes_have_whole_ticks() {
        let a = Axis::new(0.8, 2.2, false, true);
        assert_eq!(a.ticks, [1.0, 2.0]);
        assert_eq!(a.label(1.0), "1");
    }

    #[test]
    fn short_log_axes_label_below_the_first_decade() {
        // The ESR sweep: 20 mOhm .. 2500 mOhm.
        let a = Axis::new(16.0, 3000.0, true, false);
        for t in [20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0] {
            assert!(a.ticks.iter().any(|x| (x - t).abs() < 1e-9), "{t} missing: {:?}", a.ticks);
        }
        assert_eq!(a.label(20.0), "20");
    }

    #[test]
    fn identical_series_share_one_legend_entry() {
        let p = [(0.0, 1.0), (1.0, 2.0)];
        let c = Chart::new("t", "x", "y")
            .line("wire 1", &p)
            .line("wire 2", &p)
            .line("wire 3", &[(0.0, 0.0), (1.0, 0.0)]);
        let (entries, drawn) = c.entries();
        assert_eq!(entries.len(), 2);
        assert_eq!(entries[0].label, "wire 1 = wire 2 (identical)");
        assert_eq!(drawn.len(), 2);
        assert_ne!(entries[0].color, entries[1].color);
    }

    #[test]
    fn legend_colours_are_distinct() {
        let mut c = Chart::new("t", "x", "y");
        for k in 0..9 {
            c = c.points(format!("s{k}"), &[(f64::from(k), 1.0)]);
        }
        let (entries, _) = c.hline(1.0, "ref").vline(2.0, "ref 2").entries();
        for (i, a) in entries.iter().enumerate() {
            for b in &entries[..i] {
                assert_ne!(a.color, b.color, "{} and {} share a colour", a.label, b.label);
            }
        }
    }

    #[test]
    fn legend_avoids_the_data() {
        // A rising line fills the lower-left to upper-right diagonal; upper-left is empty.
        let pts: Vec<(f64, f64)> = (0..=100).map(|i| (f64::from(i), f64::from(i))).collect();
        let c = Chart::new("t", "x", "y").line("diagonal", &pts);
        let (entries, _) = c.entries();
        let x = Axis::new(0.0, 100.0, false, false);
        let place = c.place(&x, &x, (900, 500), Chart::legend_size(&entries));
        // A band across the top and data in both lower corners leave the bottom centre.
        let band: Vec<(f64, f64)> = (0..=100).map(|i| (f64::from(i), 95.0)).collect();
        let h = Chart::new("t", "x", "y")
            .line("band", &band)
            .line("left", &[(0.0, 5.0), (15.0, 5.0)])
            .line("right", &[(85.0, 5.0), (100.0, 5.0)]);
        let (he, _) = h.entries();
        assert_eq!(h.place(&x, &x, (900, 500), Chart::legend_size(&he)), Place::Inside(1, 0));
        assert!(matches!(place, Place::Inside(0, 2) | Place::Inside(2, 0)), "{place:?}");
    }

    /// Width and height of a PNG, from its IHDR chunk.
    fn png_size(path: &Path) -> (u32, u32) {
        let b = std::fs::read(path).unwrap();
        let be = |i: usize| u32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]);
        (be(16), be(20))
    }

    #[test]
    fn a_legend_with_no_free_corner_goes_under_the_plot_not_beside_it() {
        // Ten curves across the whole plot (paper Fig 6): no corner is free. The legend goes
        // under the plot in several columns; the image keeps its width and grows taller.
        let mut c = Chart::new("t", "x (-)", "y (-)").note("lines: closed form; markers: exact");
        for k in 1..=10 {
            let pts: Vec<(f64, f64)> =
                (0..=20).map(|i| (f64::from(i), f64::from(k) + 0.5 * f64::from(i % 2))).collect();
            c = c.line(format!("N = {k}"), &pts);
        }
        let (entries, _) = c.entries();
        let x = Axis::new(0.0, 20.0, false, false);
        let y = Axis::new(1.0, 10.5, false, false);
        assert_eq!(c.place(&x, &y, (895, 525), Chart::legend_size(&entries)), Place::Below);
        let layout = Layout::fitting(&entries, 970);
        assert!(layout.column_px.len() >= 4, "{layout:?}");
        assert!(layout.size().0 <= 970, "{layout:?}");
        // Every entry has its own cell.
        let cells: std::collections::HashSet<_> =
            (0..entries.len()).map(|k| layout.cell(k)).collect();
        assert_eq!(cells.len(), entries.len());
        let dir = std::env::temp_dir().join(format!("stagesim-plot-below-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("below.png");
        c.save(&p).unwrap();
        let (w, h) = png_size(&p);
        assert_eq!(w, 1000, "the legend must not widen the image");
        assert!(h > 650 && h < 650 + 140, "{h}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn renders_linear_log_and_histogram_pngs() {
        let dir = std::env::temp_dir().join(format!("stagesim-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let pts: Vec<(f64, f64)> = (1..50).map(|i| (i as f64, (i as f64).powi(2))).collect();
        let a = dir.join("lin.png");
        Chart::new("squares", "x (-)", "y (-)")
            .line("x^2", &pts)
            .hline(100.0, "limit")
            .save(&a)
            .unwrap();
        let b = dir.join("log.png");
        Chart::new("squares", "x (-)", "y (-)")
            .points("x^2", &pts)
            .log_x()
            .log_y()
            .save(&b)
            .unwrap();
        let c = dir.join("hist.png");
        let v: Vec<f64> = (0..1000).map(|i| ((i * 7919) % 1000) as f64 / 10.0).collect();
        Chart::new("uniform", "value (-)", "count").histogram("samples", &v, 20).save(&c).unwrap();
        for p in [a, b, c] {
            let bytes = std::fs::read(&p).unwrap();
            assert_eq!(&bytes[1..4], b"PNG", "{} is not a PNG", p.display());
            assert!(bytes.len() > 5_000, "{} looks empty ({} bytes)", p.display(), bytes.len());
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
