//! Monte Carlo separation study of the design's ejection: spring rate and free-length
//! tolerances, each wire's release time (a given scatter about the fuse transient's nominal, or
//! the thermal-fuse transient per run with sampled wire diameter and contact resistance), stage
//! CG offset; percentiles of separation velocity, tip-off and minimum clearance, re-contact
//! probability. Seeded, parallel, the same result for any thread count.

use super::eject::{ReleaseTimes, release_times};
use crate::design::Design;
use crate::error::DesignError;
use mechanism::study::{FuseRelease, StudyConfig, StudyResult, StudyTolerances, run_study};
use serde::Serialize;

/// How the wires' release times scatter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReleaseScatter {
    /// The nominal fuse time plus a normal scatter per wire, s (one sigma).
    Sigma {
        /// One-sigma scatter, s.
        sigma_s: f64,
    },
    /// The thermal-fuse transient per run with sampled wires (our tolerances; the sources give
    /// none).
    Fuse {
        /// One-sigma wire diameter, m.
        diameter_sigma_m: f64,
        /// One-sigma contact resistance, Ohm.
        contact_resistance_sigma_ohm: f64,
    },
}

/// The study's size and tolerances.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StudyOptions {
    /// Runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// Stage ejected, 1 = outermost.
    pub stage: usize,
    /// Spring rate, relative one sigma.
    pub stiffness_rel_sigma: f64,
    /// Spring free length, one sigma, m.
    pub free_length_sigma_m: f64,
    /// Stage CG offset in x and y, one sigma, m.
    pub cg_offset_sigma_m: f64,
    /// Release-time scatter.
    pub release: ReleaseScatter,
    /// Simulated span of each run, s (at least 50 ms past the nominal release).
    pub duration_s: f64,
}

impl Default for StudyOptions {
    /// 1000 runs, seed 1, stage 1, 5 % rate, 0.1 mm free length, 0.5 mm CG, the fuse transient
    /// with 2.5 um diameter and 5 mOhm contact scatter, 0.3 s per run.
    fn default() -> Self {
        Self {
            runs: 1000,
            seed: 1,
            stage: 1,
            stiffness_rel_sigma: 0.05,
            free_length_sigma_m: 0.1e-3,
            cg_offset_sigma_m: 0.5e-3,
            release: ReleaseScatter::Fuse {
                diameter_sigma_m: 2.5e-6,
                contact_resistance_sigma_ohm: 5e-3,
            },
            duration_s: 0.3,
        }
    }
}

/// The separation study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Study {
    /// The options.
    pub options: StudyOptions,
    /// The nominal release times (fuse transient of the design's circuit).
    pub nominal_release: ReleaseTimes,
    /// Every run and the percentiles.
    pub result: StudyResult,
}

/// Runs the study; `progress` gets the number of runs done.
///
/// # Errors
/// [`DesignError::Option`] for a negative tolerance, no runs, or a diameter scatter above 25 %
/// of the wire; the ejection's own errors (the stage not released, the stack not fitting).
pub fn study(
    d: &Design,
    o: &StudyOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Study, DesignError> {
    let bad = |name, value: f64, accepted: &str| DesignError::Option {
        name,
        value: value.to_string(),
        accepted: accepted.into(),
    };
    for (name, v) in [
        ("spring rate sigma", o.stiffness_rel_sigma),
        ("free length sigma (m)", o.free_length_sigma_m),
        ("CG offset sigma (m)", o.cg_offset_sigma_m),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(bad(name, v, "a finite standard deviation >= 0"));
        }
    }
    if o.runs == 0 {
        return Err(bad("runs", 0.0, ">= 1"));
    }
    if !(o.duration_s.is_finite() && o.duration_s > 0.0) {
        return Err(bad("duration (s)", o.duration_s, "finite and > 0"));
    }
    let design = d.stack_design()?;
    let nominal_release = release_times(d)?;
    let nominal = nominal_release.times_s.iter().copied().fold(0.0, f64::max);
    let (release_sigma_s, fuse) = match o.release {
        ReleaseScatter::Sigma { sigma_s } => {
            if !(sigma_s.is_finite() && sigma_s >= 0.0) {
                return Err(bad("release sigma (s)", sigma_s, "a finite standard deviation >= 0"));
            }
            (sigma_s, None)
        }
        ReleaseScatter::Fuse { diameter_sigma_m, contact_resistance_sigma_ohm } => {
            let circuit = d.fuse_design();
            let d_nom = d.release.wire_diameter_m;
            if !(diameter_sigma_m.is_finite() && (0.0..=0.25 * d_nom).contains(&diameter_sigma_m)) {
                return Err(bad(
                    "wire diameter sigma (m)",
                    diameter_sigma_m,
                    &format!("from 0 to 25 % of the wire diameter ({} m)", 0.25 * d_nom),
                ));
            }
            if !(contact_resistance_sigma_ohm.is_finite() && contact_resistance_sigma_ohm >= 0.0) {
                return Err(bad(
                    "contact resistance sigma (Ohm)",
                    contact_resistance_sigma_ohm,
                    "a finite standard deviation >= 0",
                ));
            }
            (
                0.0,
                Some(FuseRelease {
                    circuit,
                    options: thermal_fuse::SolverOptions::default(),
                    tolerances: thermal_fuse::Tolerances {
                        diameter_sigma_m,
                        contact_resistance_sigma_ohm,
                    },
                }),
            )
        }
    };
    let cfg = StudyConfig {
        runs: o.runs,
        seed: o.seed,
        nominal_release_s: nominal,
        duration_s: o.duration_s.max(nominal + 0.05),
        stage: o.stage,
        tolerances: StudyTolerances {
            stiffness_rel_sigma: o.stiffness_rel_sigma,
            free_length_sigma_m: o.free_length_sigma_m,
            release_sigma_s,
            cg_offset_sigma_m: o.cg_offset_sigma_m,
        },
        fuse,
    };
    let result = run_study(&design, &cfg, progress)?;
    Ok(Study { options: *o, nominal_release, result })
}
