//! The tables behind the sources' figures, computed on the design's stage: paper Figs 3 to 8 and
//! 10, their fuel-neglected twins in the thesis (Figs 3-8, 3-11, 3-13, 3-17, 3-19), thesis
//! Figs 3-9, 3-16, 3-22 and 3-23, and the analytical reference trajectory of thesis Figs 4-1, 4-2
//! and 4-4.
//!
//! A figure is one [`FigureTable`]: its first column is the x axis, every other column one curve.
//! The terminal table, the CSV, the JSON and the PNG are renderings of that table, so a curve has
//! one value and one name in all of them. Which figures exist, and under which names, is the
//! [`CATALOG`].

mod delta_v;
mod reference;
mod sizing;
mod spread;
mod timing;
mod trade;

use crate::design::Design;
use crate::error::DesignError;
use serde::Serialize;
use staging::analytic::MassAverage;
use staging::exact::FuelModel;

/// What a figure shows (one per figure of the papers; a fuel-neglected twin in the thesis is the
/// same figure with [`Fuel::Neglected`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Figure {
    /// Delta-V against propulsion wet mass (paper Fig 3).
    DeltaVVsWetMass,
    /// Error of the mass-averaged Delta-V against the exact sum, per stage count (paper Fig 4,
    /// thesis Figs 3-8, 3-10).
    ApproximationError,
    /// Error of the no-fuel approximation against the dry-mass ratio (thesis Fig 3-9).
    MassRatioError,
    /// Stages required against Delta-V: where the count steps (paper Fig 5, thesis Figs 3-11,
    /// 3-12).
    StagesRequired,
    /// Thrust-lifetime boundaries of each stage count at 2.5 km/s (paper Fig 6, thesis Figs
    /// 3-13, 3-14).
    ThrustLifetime,
    /// Firing-time ratio staged / un-staged (paper Fig 7, thesis Figs 3-17, 3-18).
    FiringTimeRatio,
    /// Delta-V density of the paper's five stages and of the design's count, eqs 14-15 against a
    /// Monte Carlo (paper Fig 8, thesis Figs 3-19, 3-20).
    DeltaVDensity,
    /// Success probability against the lifetime spread (paper Fig 10).
    SuccessVsSigma,
    /// Stack mass and volume per stage count (thesis Fig 3-16).
    MassVolume,
    /// Optimal firing time of each stage (thesis Fig 3-22).
    OptimalFiringTimes,
    /// Firing-time saving of the optimal distribution against Delta-V (thesis Fig 3-23).
    TimingSavings,
    /// The analytical reference trajectory against a propagation, MEO to GEO (thesis Fig 4-1).
    ReferenceTransfer,
    /// The reference's error in the four in-plane states, MEO to GEO (thesis Fig 4-2).
    ReferenceTransferError,
    /// The same to escape, with the thrust-to-gravity ratio (thesis Fig 4-4).
    ReferenceEscapeError,
}

/// Whether fuel mass depletion is accounted for (paper eqs 4-11, 14-15 with eq 5) or neglected
/// (the sources' fuel-neglected model: paper eqs 1-3, thesis eqs 3.36, 3.48-3.51 and eqs 14-15
/// with eq 2; the `c -> infinity` limit).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Fuel {
    /// Fuel mass depletion accounted for.
    Accounted,
    /// Fuel mass neglected.
    Neglected,
}

impl Fuel {
    /// The closed forms' mass average.
    pub fn mass_average(self) -> MassAverage {
        match self {
            Fuel::Accounted => MassAverage::WithFuel,
            Fuel::Neglected => MassAverage::NoFuel,
        }
    }

    /// The exact reference of the figures: each stage carries what its life burns (`F L / c`,
    /// the papers' model), or no fuel mass at all.
    pub fn exact_model(self) -> FuelModel {
        match self {
            Fuel::Accounted => FuelModel::Burned,
            Fuel::Neglected => FuelModel::Neglected,
        }
    }
}

/// One named figure of the sources.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Entry {
    /// Its name on the command line, e.g. `paper-fig4`, `thesis-fig3-11`.
    pub name: &'static str,
    /// Other names of the same table (a thesis figure that is the paper's).
    pub aliases: &'static [&'static str],
    /// What it shows.
    pub figure: Figure,
    /// Its fuel model.
    pub fuel: Fuel,
    /// File name of its CSV and PNG, without the extension.
    pub file_stem: &'static str,
    /// One line on what it holds.
    pub shows: &'static str,
}

impl Entry {
    /// The figure as the sources cite it: `paper Fig 8`, `thesis Fig 3-19`.
    pub fn label(&self) -> String {
        self.name.replacen("paper-fig", "paper Fig ", 1).replacen("thesis-fig", "thesis Fig ", 1)
    }
}

/// Every figure the tables reproduce, in the sources' order.
pub const CATALOG: [Entry; 19] = [
    entry(
        "paper-fig3",
        &[],
        Figure::DeltaVVsWetMass,
        Fuel::Accounted,
        "paper_fig3_delta_v_vs_wet_mass",
        "Delta-V against the stages' wet mass: 1..9 stages and one stage of unlimited life",
    ),
    entry(
        "paper-fig4",
        &["thesis-fig3-10"],
        Figure::ApproximationError,
        Fuel::Accounted,
        "paper_fig4_delta_v_error",
        "error of eq 6 against the exact Delta-V, N = 1..10, at the design's Isp, 2500 s and without fuel",
    ),
    entry(
        "thesis-fig3-8",
        &[],
        Figure::ApproximationError,
        Fuel::Neglected,
        "thesis_fig3_8_delta_v_error_no_fuel",
        "error of paper eq 3 (thesis eq 3.26) against the exact sum of eq 1, N = 1..10",
    ),
    entry(
        "thesis-fig3-9",
        &[],
        Figure::MassRatioError,
        Fuel::Neglected,
        "thesis_fig3_9_mass_ratio_error",
        "error of paper eq 3 against eq 1 over the dry-mass ratio m_s / m0, N = 2, 4, 6, 8, 10",
    ),
    entry(
        "paper-fig5",
        &["thesis-fig3-12"],
        Figure::StagesRequired,
        Fuel::Accounted,
        "paper_fig5_stages_required",
        "where the stage count steps: the largest Delta-V of N stages by eq 6 (ceil(eq 7)) and exactly",
    ),
    entry(
        "thesis-fig3-11",
        &[],
        Figure::StagesRequired,
        Fuel::Neglected,
        "thesis_fig3_11_stages_required_no_fuel",
        "where the stage count steps without fuel: eq 3 (thesis eq 3.36) and eq 1",
    ),
    entry(
        "paper-fig6",
        &["thesis-fig3-14"],
        Figure::ThrustLifetime,
        Fuel::Accounted,
        "paper_fig6_thrust_lifetime_tradeoff",
        "thrust each stage count needs at 2.5 km/s against lifetime: eq 8 and exact",
    ),
    entry(
        "thesis-fig3-13",
        &[],
        Figure::ThrustLifetime,
        Fuel::Neglected,
        "thesis_fig3_13_thrust_lifetime_tradeoff_no_fuel",
        "the same without fuel: eq 3.36 solved for F L, and eq 1",
    ),
    entry(
        "paper-fig7",
        &["thesis-fig3-18"],
        Figure::FiringTimeRatio,
        Fuel::Accounted,
        "paper_fig7_firing_time_ratio",
        "firing-time ratio staged / un-staged: eq 11 and exact (stages fired in turn)",
    ),
    entry(
        "thesis-fig3-17",
        &[],
        Figure::FiringTimeRatio,
        Fuel::Neglected,
        "thesis_fig3_17_firing_time_ratio_no_fuel",
        "the same without fuel: thesis eq 3.51 and exact (stages fired in turn)",
    ),
    entry(
        "paper-fig8",
        &["thesis-fig3-20"],
        Figure::DeltaVDensity,
        Fuel::Accounted,
        "paper_fig8_delta_v_density",
        "Delta-V density of the paper's 5 stages and the design's N: eqs 14-15 (eq 5 mass average) against a Monte Carlo",
    ),
    entry(
        "thesis-fig3-19",
        &[],
        Figure::DeltaVDensity,
        Fuel::Neglected,
        "thesis_fig3_19_delta_v_density_no_fuel",
        "the same without fuel: eqs 14-15 with eq 2 against a Monte Carlo of eq 1",
    ),
    entry(
        "paper-fig10",
        &[],
        Figure::SuccessVsSigma,
        Fuel::Accounted,
        "paper_fig10_success_probability",
        "probability of reaching the design's target against the lifetime spread",
    ),
    entry(
        "thesis-fig3-16",
        &[],
        Figure::MassVolume,
        Fuel::Accounted,
        "thesis_fig3_16_mass_volume",
        "stack mass and volume, and what is left for the payload, per stage count",
    ),
    entry(
        "thesis-fig3-22",
        &[],
        Figure::OptimalFiringTimes,
        Fuel::Neglected,
        "thesis_fig3_22_optimal_firing_times",
        "optimal firing time of each stage at 2 km/s and at the design's target",
    ),
    entry(
        "thesis-fig3-23",
        &[],
        Figure::TimingSavings,
        Fuel::Neglected,
        "thesis_fig3_23_timing_savings",
        "firing-time saving of the optimal distribution against Delta-V",
    ),
    entry(
        "thesis-fig4-1",
        &[],
        Figure::ReferenceTransfer,
        Fuel::Neglected,
        "thesis_fig4_1_reference_transfer",
        "radius of the analytical reference (thesis A.12) and of a propagation, 20 000 km to GEO",
    ),
    entry(
        "thesis-fig4-2",
        &[],
        Figure::ReferenceTransferError,
        Fuel::Neglected,
        "thesis_fig4_2_reference_error",
        "error of the reference in r, theta, v_r and v_theta, 20 000 km to GEO",
    ),
    entry(
        "thesis-fig4-4",
        &[],
        Figure::ReferenceEscapeError,
        Fuel::Neglected,
        "thesis_fig4_4_reference_error_to_escape",
        "the same to escape, beside the thrust-to-gravity ratio that sets the divergence",
    ),
];

const fn entry(
    name: &'static str,
    aliases: &'static [&'static str],
    figure: Figure,
    fuel: Fuel,
    file_stem: &'static str,
    shows: &'static str,
) -> Entry {
    Entry { name, aliases, figure, fuel, file_stem, shows }
}

/// The figures of the mission analysis (`stagesim mission --out`, the report's mission section):
/// paper Figs 3 to 8 and 10, thesis Figs 3-16, 3-22 and 3-23.
pub const MISSION_FIGURES: [&str; 10] = [
    "paper-fig3",
    "paper-fig4",
    "paper-fig5",
    "paper-fig6",
    "paper-fig7",
    "paper-fig8",
    "paper-fig10",
    "thesis-fig3-16",
    "thesis-fig3-22",
    "thesis-fig3-23",
];

/// The fuel-neglected twins `mission --no-fuel` adds: thesis Figs 3-8, 3-11, 3-13, 3-17 and 3-19.
pub const NO_FUEL_FIGURES: [&str; 5] =
    ["thesis-fig3-8", "thesis-fig3-11", "thesis-fig3-13", "thesis-fig3-17", "thesis-fig3-19"];

/// The entry named `name` (or one of its aliases), case-insensitive.
pub fn lookup(name: &str) -> Option<&'static Entry> {
    let n = name.trim().to_ascii_lowercase();
    CATALOG.iter().find(|e| e.name == n || e.aliases.contains(&n.as_str()))
}

/// The entry showing `figure` with `fuel`, if the sources have that variant.
pub fn variant(figure: Figure, fuel: Fuel) -> Option<&'static Entry> {
    CATALOG.iter().find(|e| e.figure == figure && e.fuel == fuel)
}

/// A column of a figure table: a quantity and its unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Column {
    /// What the column holds, as the legend and the CSV header name it.
    pub name: String,
    /// Its unit (`-` for a pure number, `%` for a percentage).
    pub unit: &'static str,
}

impl Column {
    fn new(name: impl Into<String>, unit: &'static str) -> Self {
        Self { name: name.into(), unit }
    }
}

/// The numbers behind one figure: column 0 is the x axis, every other column a curve; a cell is
/// `None` where that curve has no value (a stack that does not fit, a count that is not reached).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigureTable {
    /// The catalog entry.
    pub entry: Entry,
    /// Title, with the design values it was computed at.
    pub title: String,
    /// The columns.
    pub columns: Vec<Column>,
    /// The rows, one cell per column.
    pub rows: Vec<Vec<Option<f64>>>,
    /// The assumptions, and where the published figure differs, the reason.
    pub notes: Vec<String>,
}

impl FigureTable {
    fn new(entry: &Entry, title: String, columns: Vec<Column>) -> Self {
        Self { entry: *entry, title, columns, rows: Vec::new(), notes: Vec::new() }
    }

    /// The points `(x, column k)` where the cell has a value.
    pub fn points(&self, k: usize) -> Vec<(f64, f64)> {
        self.rows
            .iter()
            .filter_map(|r| Some((r.first().copied().flatten()?, r.get(k).copied().flatten()?)))
            .collect()
    }

    /// The value of column `k` in the row whose x equals `x` (within 1e-9 relative).
    pub fn at(&self, x: f64, k: usize) -> Option<f64> {
        self.points(k).into_iter().find(|p| (p.0 - x).abs() <= 1e-9 * x.abs().max(1.0)).map(|p| p.1)
    }
}

/// Monte Carlo size of the figures that need one (paper Figs 8 and 10, thesis Fig 3-19).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FigureOptions {
    /// Samples.
    pub mc_samples: u64,
    /// Seed.
    pub seed: u64,
}

impl Default for FigureOptions {
    fn default() -> Self {
        Self { mc_samples: 200_000, seed: 1 }
    }
}

/// The table of `entry` on the design's stage.
///
/// # Errors
/// When the design's stage gives no figure at all (e.g. five stages do not fit for paper Fig 8);
/// single points that do not exist are `None` cells instead.
pub fn table(d: &Design, entry: &Entry, o: &FigureOptions) -> Result<FigureTable, DesignError> {
    let f = entry.fuel;
    match entry.figure {
        Figure::DeltaVVsWetMass => delta_v::wet_mass(d, entry),
        Figure::ApproximationError => delta_v::approximation_error(d, entry, f),
        Figure::MassRatioError => delta_v::mass_ratio_error(d, entry),
        Figure::StagesRequired => delta_v::stages_required(d, entry, f),
        Figure::ThrustLifetime => trade::thrust_lifetime(d, entry, f),
        Figure::FiringTimeRatio => trade::firing_time_ratio(d, entry, f),
        Figure::DeltaVDensity => spread::density(d, entry, f, o),
        Figure::SuccessVsSigma => spread::success_vs_sigma(d, entry, o),
        Figure::MassVolume => sizing::mass_volume(d, entry),
        Figure::OptimalFiringTimes => timing::optimal_firing_times(d, entry),
        Figure::TimingSavings => timing::timing_savings(d, entry),
        Figure::ReferenceTransfer => reference::transfer(d, entry),
        Figure::ReferenceTransferError => reference::errors(d, entry, false),
        Figure::ReferenceEscapeError => reference::errors(d, entry, true),
    }
}
