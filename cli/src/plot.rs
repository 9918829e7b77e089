//! PNG charts for `--out DIR`: labelled axes with units, a legend, optional log axes.
//!
//! A thin layer over plotters' bitmap backend with an embedded DejaVu Sans font, so plots render
//! the same on a machine without system fonts.
//!
//! ```ignore
//! Chart::new("Delta-V vs stages", "stages N", "Delta-V (m/s)")
//!     .line("exact", &points)
//!     .points("eq 6", &approx)
//!     .hline(2695.0, "GEO escape")
//!     .save(&dir.join("fig3.png"))?;
//! ```

use anyhow::{Context as _, Result, anyhow};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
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
    log_x: bool,
    log_y: bool,
    x_range: Option<(f64, f64)>,
    y_range: Option<(f64, f64)>,
    size: (u32, u32),
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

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
            log_x: false,
            log_y: false,
            x_range: None,
            y_range: None,
            size: (1000, 650),
        }
    }

    /// Adds a series of the given kind.
    pub fn series(mut self, label: impl Into<String>, points: &[(f64, f64)], kind: Kind) -> Self {
        self.series.push(Series { label: label.into(), points: points.to_vec(), kind });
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

    /// Adds a histogram of `values` with `bins` equal bins over their range.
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
        self.series(label, &pts, Kind::Bars)
    }

    /// A horizontal reference line (a requirement, a published value).
    pub fn hline(mut self, y: f64, label: impl Into<String>) -> Self {
        self.hlines.push((y, label.into()));
        self
    }

    /// A vertical reference line.
    pub fn vline(mut self, x: f64, label: impl Into<String>) -> Self {
        self.vlines.push((x, label.into()));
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

    /// Renders the chart to a PNG file.
    pub fn save(&self, path: &Path) -> Result<()> {
        register_font();
        let (x, y) = self.ranges();
        let result = match (self.log_x, self.log_y) {
            (false, false) => self.draw(path, x.0..x.1, y.0..y.1),
            (true, false) => self.draw(path, (x.0..x.1).log_scale(), y.0..y.1),
            (false, true) => self.draw(path, x.0..x.1, (y.0..y.1).log_scale()),
            (true, true) => self.draw(path, (x.0..x.1).log_scale(), (y.0..y.1).log_scale()),
        };
        result.with_context(|| format!("drawing the plot {}", path.display()))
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

    fn draw<X, Y>(&self, path: &Path, x: X, y: Y) -> Result<()>
    where
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let root = BitMapBackend::new(path, self.size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&self.title, ("sans-serif", 24))
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(x, y)
            .map_err(|e| anyhow!("{e}"))?;
        let tick = |v: &f64| tick_label(*v);
        chart
            .configure_mesh()
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 18))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| anyhow!("{e}"))?;

        let ((x0, x1), (y0, y1)) = self.ranges();
        for (i, (yv, label)) in self.hlines.iter().enumerate() {
            let c = RGBColor(90, 90, 90);
            let style = ShapeStyle::from(&c).stroke_width(1);
            chart
                .draw_series(DashedLineSeries::new([(x0, *yv), (x1, *yv)], 8, 5, style))
                .map_err(|e| anyhow!("{e}"))?
                .label(label.clone())
                .legend(move |(lx, ly)| PathElement::new([(lx, ly), (lx + 20, ly)], c));
            let _ = i;
        }
        for (xv, label) in &self.vlines {
            let c = RGBColor(120, 120, 120);
            let style = ShapeStyle::from(&c).stroke_width(1);
            chart
                .draw_series(DashedLineSeries::new([(*xv, y0), (*xv, y1)], 8, 5, style))
                .map_err(|e| anyhow!("{e}"))?
                .label(label.clone())
                .legend(move |(lx, ly)| PathElement::new([(lx, ly), (lx + 20, ly)], c));
        }
        for (i, s) in self.series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let pts = s.points.iter().copied().filter(|(a, b)| a.is_finite() && b.is_finite());
            let anno = match s.kind {
                Kind::Line => chart.draw_series(LineSeries::new(pts, color.stroke_width(2))),
                Kind::Dashed => {
                    chart.draw_series(DashedLineSeries::new(pts, 10, 6, color.stroke_width(2)))
                }
                Kind::Points => chart.draw_series(pts.map(|p| Circle::new(p, 3, color.filled()))),
                Kind::Bars => {
                    let w = if s.points.len() > 1 { s.points[1].0 - s.points[0].0 } else { 1.0 };
                    let base = if self.log_y { y0 } else { 0.0 };
                    chart.draw_series(pts.map(|(bx, h)| {
                        Rectangle::new([(bx, base), (bx + w, h)], color.mix(0.6).filled())
                    }))
                }
            }
            .map_err(|e| anyhow!("{e}"))?;
            anno.label(s.label.clone()).legend(move |(lx, ly)| {
                PathElement::new([(lx, ly), (lx + 20, ly)], color.stroke_width(3))
            });
        }
        if !(self.series.is_empty() && self.hlines.is_empty() && self.vlines.is_empty()) {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(("sans-serif", 15))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(|e| anyhow!("{e}"))?;
        }
        root.present().map_err(|e| anyhow!("{e}"))?;
        Ok(())
    }
}

/// An axis tick: four significant digits without trailing zeros ("2", "0.05", "1.5e-7").
fn tick_label(v: f64) -> String {
    let s = crate::table::sig(v, 4);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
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
