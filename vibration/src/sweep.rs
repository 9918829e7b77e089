//! First mode versus number of stages for several mechanism counts and every boundary condition,
//! with the first-mode requirement check (thesis Fig 2-5 and its claim "in all cases, the first
//! resonant mode is greater than 100 Hz", thesis section 2.1.2).
//!
//! The thesis does not state the boundary condition or the stage mass behind Fig 2-5; its claim
//! holds for some and not others (VALIDATION.md, vibration), so every combination is reported.

use crate::chain::{Boundary, Chain};
use crate::error::VibrationError;
use crate::interface::{Interface, StiffnessBound, WireSpring, positive};

/// What to sweep.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SweepConfig {
    /// Mass of every stage, kg (wet at launch, or dry).
    pub stage_mass_kg: f64,
    /// The fuse wire of every mechanism.
    pub wire: WireSpring,
    /// Casing compression stiffness per mechanism, N/m; `None` reports the tension-only bound only.
    pub casing_stiffness_per_mechanism_n_per_m: Option<f64>,
    /// Bus mass for [`Boundary::BusAtEnd`], kg.
    pub bus_mass_kg: f64,
    /// Stage counts 1..=`max_stages` are swept.
    pub max_stages: usize,
    /// Mechanisms per stage to sweep (thesis Fig 2-5: 2 and 4).
    pub mechanisms: Vec<u32>,
    /// Required first elastic mode, Hz (default 100 Hz, thesis section 2.1.2).
    pub requirement_hz: f64,
}

/// Outcome of the first-mode check of one case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Verdict {
    /// First elastic mode at or above the requirement.
    Pass,
    /// First elastic mode below the requirement.
    Fail,
    /// No elastic mode at all (a single free stage): nothing can couple, counted as passing.
    NoElasticMode,
}

impl Verdict {
    /// From an optional first elastic mode (Hz) and the requirement (Hz).
    pub fn judge(first_mode_hz: Option<f64>, requirement_hz: f64) -> Self {
        match first_mode_hz {
            None => Verdict::NoElasticMode,
            Some(f) if f >= requirement_hz => Verdict::Pass,
            Some(_) => Verdict::Fail,
        }
    }

    /// `true` unless [`Verdict::Fail`].
    pub fn passes(self) -> bool {
        self != Verdict::Fail
    }

    /// `PASS`, `FAIL` or `n/a` (no elastic mode).
    pub fn label(self) -> &'static str {
        match self {
            Verdict::Pass => "PASS",
            Verdict::Fail => "FAIL",
            Verdict::NoElasticMode => "n/a",
        }
    }
}

/// One point of the sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SweepCase {
    /// Number of stages.
    pub stages: usize,
    /// Mechanisms per stage.
    pub mechanisms: u32,
    /// Boundary condition.
    pub boundary: Boundary,
    /// First elastic mode with wires only (thesis eq 2.3, the lower bound), Hz.
    pub first_mode_hz: Option<f64>,
    /// First elastic mode with the casing in parallel (the upper bound), Hz, if a casing
    /// stiffness was given.
    pub first_mode_with_casing_hz: Option<f64>,
    /// Requirement check on the tension-only (conservative) first mode.
    pub verdict: Verdict,
    /// Requirement check on the tension+casing first mode, if a casing stiffness was given.
    pub verdict_with_casing: Option<Verdict>,
}

/// Summary of one curve (mechanism count x boundary condition) of the sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SweepSeries {
    /// Mechanisms per stage.
    pub mechanisms: u32,
    /// Boundary condition.
    pub boundary: Boundary,
    /// Lowest tension-only first elastic mode over the swept stage counts, Hz.
    pub min_first_mode_hz: Option<f64>,
    /// Stage count at which that minimum occurs.
    pub stages_at_min: Option<usize>,
    /// Smallest stage count that fails the requirement (tension-only), if any.
    pub first_failing_stages: Option<usize>,
    /// `true` if every stage count passes (tension-only).
    pub all_pass: bool,
}

/// The full sweep.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Sweep {
    /// Required first mode, Hz.
    pub requirement_hz: f64,
    /// Every case, ordered by mechanisms, boundary (fixed, free, bus), stages.
    pub cases: Vec<SweepCase>,
}

impl Sweep {
    /// The case for `stages`, `mechanisms` and a boundary with label `boundary` (`fixed`,
    /// `free`, `bus`).
    pub fn case(&self, stages: usize, mechanisms: u32, boundary: &str) -> Option<&SweepCase> {
        self.cases.iter().find(|c| {
            c.stages == stages && c.mechanisms == mechanisms && c.boundary.label() == boundary
        })
    }

    /// One summary per curve, in sweep order.
    pub fn series(&self) -> Vec<SweepSeries> {
        let mut out: Vec<SweepSeries> = Vec::new();
        for c in &self.cases {
            let idx = match out
                .iter()
                .position(|s| s.mechanisms == c.mechanisms && s.boundary == c.boundary)
            {
                Some(i) => i,
                None => {
                    out.push(SweepSeries {
                        mechanisms: c.mechanisms,
                        boundary: c.boundary,
                        min_first_mode_hz: None,
                        stages_at_min: None,
                        first_failing_stages: None,
                        all_pass: true,
                    });
                    out.len() - 1
                }
            };
            let s = &mut out[idx];
            if let Some(f) = c.first_mode_hz
                && s.min_first_mode_hz.is_none_or(|m| f < m)
            {
                s.min_first_mode_hz = Some(f);
                s.stages_at_min = Some(c.stages);
            }
            if !c.verdict.passes() {
                s.all_pass = false;
                if s.first_failing_stages.is_none() {
                    s.first_failing_stages = Some(c.stages);
                }
            }
        }
        out
    }
}

/// Most stages a sweep may cover.
pub const MAX_SWEEP_STAGES: usize = 200;

/// Run the sweep: every mechanism count x {fixed base, free-free, bus at the end} x 1..=N stages.
pub fn first_mode_sweep(cfg: &SweepConfig) -> Result<Sweep, VibrationError> {
    positive("stage mass (kg)", cfg.stage_mass_kg)?;
    positive("bus mass (kg)", cfg.bus_mass_kg)?;
    positive("first-mode requirement (Hz)", cfg.requirement_hz)?;
    if !(1..=MAX_SWEEP_STAGES).contains(&cfg.max_stages) {
        return Err(VibrationError::OutOfRange(units::OutOfRange::new(
            "maximum number of stages",
            cfg.max_stages as f64,
            "1..=200",
        )));
    }
    if cfg.mechanisms.is_empty() {
        return Err(VibrationError::OutOfRange(units::OutOfRange::new(
            "number of mechanism counts to sweep",
            0 as f64,
            ">= 1",
        )));
    }
    let boundaries = [
        Boundary::FixedBase,
        Boundary::FreeFree,
        Boundary::BusAtEnd { bus_mass_kg: cfg.bus_mass_kg },
    ];
    let mut cases = Vec::with_capacity(cfg.mechanisms.len() * 3 * cfg.max_stages);
    for &mechanisms in &cfg.mechanisms {
        let interface = Interface {
            wire: cfg.wire,
            mechanisms,
            casing_stiffness_per_mechanism_n_per_m: cfg.casing_stiffness_per_mechanism_n_per_m,
            preload_n: 0.0,
        };
        interface.validate()?;
        for boundary in boundaries {
            for stages in 1..=cfg.max_stages {
                let first = |bound| -> Result<Option<f64>, VibrationError> {
                    let chain = Chain::with_interface(
                        vec![cfg.stage_mass_kg; stages],
                        &interface,
                        bound,
                        boundary,
                    )?;
                    Ok(chain.modes()?.first_elastic_hz())
                };
                let first_mode_hz = first(StiffnessBound::TensionOnly)?;
                let first_mode_with_casing_hz = match cfg.casing_stiffness_per_mechanism_n_per_m {
                    Some(_) => first(StiffnessBound::WithCasing)?,
                    None => None,
                };
                cases.push(SweepCase {
                    stages,
                    mechanisms,
                    boundary,
                    first_mode_hz,
                    first_mode_with_casing_hz,
                    verdict: Verdict::judge(first_mode_hz, cfg.requirement_hz),
                    verdict_with_casing: cfg
                        .casing_stiffness_per_mechanism_n_per_m
                        .map(|_| Verdict::judge(first_mode_with_casing_hz, cfg.requirement_hz)),
                });
            }
        }
    }
    Ok(Sweep { requirement_hz: cfg.requirement_hz, cases })
}
