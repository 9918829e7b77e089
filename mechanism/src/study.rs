//! Monte Carlo separation study: spring stiffness and free-length tolerances, release-time skew and
//! CG offset sampled, one MuJoCo ejection per run; percentiles (1, 50, 99) of separation velocity,
//! tip-off rate and minimum clearance, and the re-contact probability.
//!
//! Release times per wire come either from a given normal scatter about a nominal time
//! ([`StudyTolerances::release_sigma_s`]) or, with [`StudyConfig::fuse`], from the thermal-fuse
//! transient of the stage's fusing circuit ([`thermal_fuse::release`], lumped model by default,
//! tens of microseconds per run) with every wire's diameter and contact resistance sampled from
//! [`thermal_fuse::Tolerances`] (the skew then follows from the circuit physics: a thinner wire
//! heats faster, a higher contact resistance takes current and heat away in a parallel string).
//!
//! Run `i` draws from ChaCha8 stream `i` of the seed, so results are bit-identical for a seed
//! whatever the number of threads; runs execute in parallel with rayon.

use std::sync::atomic::{AtomicUsize, Ordering};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;

use thermal_fuse::{FuseStatus, SolverOptions};

use crate::design::{StackDesign, suffix};
use crate::eject::{EjectionModel, EjectionSettings, Span};
use crate::error::{MechanismError, check_positive, check_range};
use crate::mjcf::EJECTION_TIMESTEP_S;

/// Tolerances (one standard deviation each, normal distributions).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StudyTolerances {
    /// Spring rate, relative (e.g. 0.05 = 5 %), per spring.
    pub stiffness_rel_sigma: f64,
    /// Spring free length, m, per spring.
    pub free_length_sigma_m: f64,
    /// Wire release time about the nominal, s, per wire (unused when [`StudyConfig::fuse`] is
    /// set: the thermal-fuse transient gives the times).
    pub release_sigma_s: f64,
    /// Stage CG offset in x and y, m.
    pub cg_offset_sigma_m: f64,
}

/// Release times from the thermal-fuse transient, one transient per run with sampled wires.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FuseRelease {
    /// The stage's fusing circuit with its nominal wires, one per fuse-wire mechanism in the order
    /// of the interface's wires (`wire_k_a`, `wire_k_b`, ...). The capacitor is switched onto the
    /// wires at t = 0 of the ejection run, so a wire's fuse time is its release time.
    pub circuit: thermal_fuse::Design,
    /// Solver options of the transient (the lumped default: tens of microseconds per run).
    pub options: SolverOptions,
    /// One-sigma tolerances of every wire: diameter (normal, truncated at 4 sigma and at half the
    /// nominal diameter) and contact resistance (normal about the nominal, truncated at 4 sigma
    /// and at zero), drawn independently per wire and run.
    pub tolerances: thermal_fuse::Tolerances,
}

/// Study configuration.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StudyConfig {
    /// Number of runs.
    pub runs: usize,
    /// Seed of the ChaCha8 streams.
    pub seed: u64,
    /// Nominal release time of every wire, s (e.g. thermal-fuse's stage release time).
    pub nominal_release_s: f64,
    /// Simulated span of each run, s.
    pub duration_s: f64,
    /// Stage ejected (1-based).
    pub stage: usize,
    /// Tolerances.
    pub tolerances: StudyTolerances,
    /// `Some`: release times from the thermal-fuse transient with sampled wire tolerances
    /// (`nominal_release_s` and `tolerances.release_sigma_s` are then unused); `None`: the
    /// nominal time plus the given normal scatter.
    pub fuse: Option<FuseRelease>,
    /// How much of each run MuJoCo steps through ([`Span::Separation`]: the contact phase only,
    /// the same results within the integrator's error at a fraction of the cost).
    pub span: Span,
}

/// One run's inputs and outputs.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct StudyRun {
    /// Run index.
    pub index: usize,
    /// Release skew (last minus first), s.
    pub skew_s: f64,
    /// Release time of every wire, s (order of the interface's wires).
    pub release_times_s: Vec<f64>,
    /// Sampled wire diameters, m (thermal-fuse release only; empty otherwise).
    pub wire_diameters_m: Vec<f64>,
    /// Sampled wire contact resistances, Ohm (thermal-fuse release only; empty otherwise).
    pub contact_resistances_ohm: Vec<f64>,
    /// Sampled CG offset (x, y), m.
    pub cg_offset_m: [f64; 2],
    /// Mean sampled spring rate, N/m.
    pub mean_stiffness_n_per_m: f64,
    /// Sampled rate of every spring of the interface, N/m (their mismatch tips the stage).
    pub spring_stiffnesses_n_per_m: Vec<f64>,
    /// Sampled free length of every spring, m.
    pub spring_free_lengths_m: Vec<f64>,
    /// Relative separation velocity along the axis, m/s.
    pub separation_velocity_m_s: f64,
    /// Magnitude of the stage's angular velocity, deg/s.
    pub tip_off_deg_s: f64,
    /// Magnitude of the angular velocity the rest of the stack (the bus side) is left with,
    /// deg/s: what the spacecraft's attitude control must absorb.
    pub bus_tip_off_deg_s: f64,
    /// Minimum clearance, m.
    pub min_clearance_m: f64,
    /// Whether the stage touched the stack again.
    pub recontact: bool,
    /// Routing-switch closing time, s.
    pub switch_close_time_s: Option<f64>,
}

/// Percentiles 1, 50, 99 (linear interpolation between order statistics).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Percentiles {
    /// 1st percentile.
    pub p01: f64,
    /// Median.
    pub p50: f64,
    /// 99th percentile.
    pub p99: f64,
}

/// Study result.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StudyResult {
    /// Every run, in index order.
    pub runs: Vec<StudyRun>,
    /// Separation velocity, m/s.
    pub separation_velocity_m_s: Percentiles,
    /// Tip-off rate magnitude, deg/s.
    pub tip_off_deg_s: Percentiles,
    /// Angular rate magnitude of the rest of the stack, deg/s.
    pub bus_tip_off_deg_s: Percentiles,
    /// Minimum clearance, m.
    pub min_clearance_m: Percentiles,
    /// Fraction of runs with re-contact.
    pub recontact_probability: f64,
    /// Release skew (last minus first wire), s.
    pub skew_s: Percentiles,
    /// Stage release time (last wire), s.
    pub release_time_s: Percentiles,
    /// Timestep of every run, s.
    pub timestep_s: f64,
}

/// Percentiles of `v` (NaN-free).
pub fn percentiles(v: &[f64]) -> Percentiles {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let q = |p: f64| -> f64 {
        if s.is_empty() {
            return f64::NAN;
        }
        let x = p * (s.len() - 1) as f64;
        let i = x.floor() as usize;
        let j = (i + 1).min(s.len() - 1);
        s[i] + (s[j] - s[i]) * (x - i as f64)
    };
    Percentiles { p01: q(0.01), p50: q(0.5), p99: q(0.99) }
}

impl StudyConfig {
    fn validate(&self, design: &StackDesign) -> Result<(), MechanismError> {
        check_range("runs", self.runs as f64, 1.0, 1e7)?;
        check_range("stage", self.stage as f64, 1.0, design.stage_count() as f64)?;
        check_positive("duration_s", self.duration_s)?;
        if let Some(f) = &self.fuse {
            let wires = design.interface.wire_positions_m.len();
            if f.circuit.wires.len() != wires {
                return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                    "fuse.circuit.wires (count)",
                    f.circuit.wires.len() as f64,
                    format!("one per fuse-wire mechanism of the interface: {wires}"),
                )));
            }
            let fuse_err = |e: thermal_fuse::FuseError| {
                MechanismError::OutOfRange(units::OutOfRange::new(
                    "fuse",
                    f64::NAN,
                    format!("a valid fusing circuit and solver options ({e})"),
                ))
            };
            f.circuit.validate().map_err(fuse_err)?;
            f.options.validate().map_err(fuse_err)?;
            let tol = &f.tolerances;
            for (j, w) in f.circuit.wires.iter().enumerate() {
                check_range(
                    &format!("fuse.tolerances.diameter_sigma_m (wire_{})", suffix(j)),
                    tol.diameter_sigma_m,
                    0.0,
                    0.25 * w.diameter_m,
                )?;
            }
            check_range(
                "fuse.tolerances.contact_resistance_sigma_ohm",
                tol.contact_resistance_sigma_ohm,
                0.0,
                10.0,
            )?;
        } else {
            check_range("nominal_release_s", self.nominal_release_s, 0.0, self.duration_s)?;
        }
        let t = &self.tolerances;
        check_range("tolerances.stiffness_rel_sigma", t.stiffness_rel_sigma, 0.0, 0.3)?;
        check_range("tolerances.free_length_sigma_m", t.free_length_sigma_m, 0.0, 1e-3)?;
        check_range("tolerances.release_sigma_s", t.release_sigma_s, 0.0, 1.0)?;
        check_range("tolerances.cg_offset_sigma_m", t.cg_offset_sigma_m, 0.0, 0.01)?;
        design.validate()
    }
}

fn one_run(
    design: &StackDesign,
    cfg: &StudyConfig,
    index: usize,
    model: &mut EjectionModel,
) -> Result<StudyRun, MechanismError> {
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    rng.set_stream(index as u64);
    let mut z = || -> f64 { StandardNormal.sample(&mut rng) };
    let t = &cfg.tolerances;
    let mut d = design.clone();
    for sp in &mut d.interface.springs {
        // Truncated at 4 sigma so a sample never leaves the validated range.
        sp.stiffness_n_per_m *= 1.0 + t.stiffness_rel_sigma * z().clamp(-4.0, 4.0);
        sp.free_length_m += t.free_length_sigma_m * z().clamp(-4.0, 4.0);
    }
    let st = &mut d.stages[cfg.stage - 1];
    st.cg_offset_m[0] += t.cg_offset_sigma_m * z().clamp(-4.0, 4.0);
    st.cg_offset_m[1] += t.cg_offset_sigma_m * z().clamp(-4.0, 4.0);
    let cg = [st.cg_offset_m[0], st.cg_offset_m[1]];
    let wires = d.interface.wire_positions_m.len();
    let (mut diam, mut contact) = (Vec::new(), Vec::new());
    let release: Vec<f64> = match &cfg.fuse {
        None => (0..wires)
            .map(|_| (cfg.nominal_release_s + t.release_sigma_s * z()).clamp(0.0, cfg.duration_s))
            .collect(),
        Some(f) => {
            let mut c = f.circuit.clone();
            for w in &mut c.wires {
                let d0 = w.diameter_m;
                w.diameter_m =
                    (d0 + f.tolerances.diameter_sigma_m * z().clamp(-4.0, 4.0)).max(0.5 * d0);
                w.contact_resistance_ohm = (w.contact_resistance_ohm
                    + f.tolerances.contact_resistance_sigma_ohm * z().clamp(-4.0, 4.0))
                .max(0.0);
                diam.push(w.diameter_m);
                contact.push(w.contact_resistance_ohm);
            }
            fuse_release_times(&c, &f.options, index, cfg.stage, cfg.duration_s)?
        }
    };
    let skew = release.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - release.iter().cloned().fold(f64::INFINITY, f64::min);
    let r_times = release.clone();
    model.retune(&d)?;
    let r = model.run(&EjectionSettings {
        release_times_s: release,
        duration_s: cfg.duration_s,
        sample_every: 0,
        span: cfg.span,
    })?;
    let w = r.stage_tip_off_deg_s;
    let b = r.bus_tip_off_deg_s;
    Ok(StudyRun {
        index,
        skew_s: skew,
        release_times_s: r_times,
        wire_diameters_m: diam,
        contact_resistances_ohm: contact,
        cg_offset_m: cg,
        mean_stiffness_n_per_m: d
            .interface
            .springs
            .iter()
            .map(|s| s.stiffness_n_per_m)
            .sum::<f64>()
            / d.interface.springs.len().max(1) as f64,
        spring_stiffnesses_n_per_m: d
            .interface
            .springs
            .iter()
            .map(|s| s.stiffness_n_per_m)
            .collect(),
        spring_free_lengths_m: d.interface.springs.iter().map(|s| s.free_length_m).collect(),
        separation_velocity_m_s: r.separation_velocity_m_s,
        tip_off_deg_s: (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt(),
        bus_tip_off_deg_s: (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt(),
        min_clearance_m: r.min_clearance_m,
        recontact: r.recontact,
        switch_close_time_s: r.switch_close_time_s,
    })
}

/// Per-wire release times of run `index` from the thermal-fuse transient of `circuit`, s; every
/// wire must fuse within the simulated span.
fn fuse_release_times(
    circuit: &thermal_fuse::Design,
    options: &SolverOptions,
    index: usize,
    stage: usize,
    duration_s: f64,
) -> Result<Vec<f64>, MechanismError> {
    let o = thermal_fuse::release(circuit, options).map_err(|e| {
        MechanismError::OutOfRange(units::OutOfRange::new(
            format!("run {index}: thermal-fuse transient"),
            f64::NAN,
            format!("a transient that solves ({e})"),
        ))
    })?;
    let mut times = Vec::with_capacity(o.wires.len());
    for (j, w) in o.wires.iter().enumerate() {
        let name = format!("run {index}: release time of wire_{stage}_{}", suffix(j));
        match w.release_time_s {
            Some(t) if o.status == FuseStatus::AllReleased => {
                if !(0.0..=duration_s).contains(&t) {
                    return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                        name,
                        t,
                        format!(
                            "within the simulated span [0, {duration_s}] s (lengthen the span)"
                        ),
                    )));
                }
                times.push(t);
            }
            _ => {
                return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                    name,
                    w.peak_temperature_k,
                    format!(
                        "every wire fuses within {} s (sampled wire: {} m, {} Ohm contact; the \
                         value is its peak temperature, K; status {:?})",
                        options.time_limit_s,
                        circuit.wires[j].diameter_m,
                        circuit.wires[j].contact_resistance_ohm,
                        o.status
                    ),
                )));
            }
        }
    }
    Ok(times)
}

/// Run the study; `progress(done)` is called after every finished run (from worker threads).
pub fn run_study(
    design: &StackDesign,
    cfg: &StudyConfig,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<StudyResult, MechanismError> {
    Ok(StudyResult::of_runs(run_study_runs(design, cfg, 0..cfg.runs, progress)?))
}

/// Runs `runs` of the study (a shard: run `i` draws from stream `i` of the seed, so the runs
/// of any split, put back in order, are the whole study's); `progress(done)` after each.
///
/// # Errors
/// An invalid configuration, a range outside `0..cfg.runs`, or a run that fails.
pub fn run_study_runs(
    design: &StackDesign,
    cfg: &StudyConfig,
    runs: std::ops::Range<usize>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<StudyRun>, MechanismError> {
    cfg.validate(design)?;
    if runs.start > runs.end || runs.end > cfg.runs {
        return Err(MechanismError::OutOfRange(units::OutOfRange::new(
            "study: shard of runs",
            runs.end as f64,
            format!("a range {}..{} within 0..{}", runs.start, runs.end, cfg.runs),
        )));
    }
    let done = AtomicUsize::new(0);
    // One compiled model per worker, retuned to each run's sample (the same model a compile of
    // the sample gives, so results do not depend on which worker ran which run).
    let compile = || EjectionModel::from_design(design, cfg.stage, EJECTION_TIMESTEP_S);
    compile()?;
    runs.into_par_iter()
        .map_init(compile, |model, i| {
            let r = match model {
                Ok(m) => one_run(design, cfg, i, m),
                Err(e) => Err(MechanismError::OutOfRange(units::OutOfRange::new(
                    "study: ejection model",
                    f64::NAN,
                    format!("a design that compiles ({e})"),
                ))),
            };
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            r
        })
        .collect::<Result<_, _>>()
}

impl StudyResult {
    /// The percentiles and the re-contact probability of `runs` (every run of a study, in
    /// index order).
    pub fn of_runs(runs: Vec<StudyRun>) -> Self {
        let col = |f: &dyn Fn(&StudyRun) -> f64| -> Vec<f64> { runs.iter().map(f).collect() };
        StudyResult {
            separation_velocity_m_s: percentiles(&col(&|r| r.separation_velocity_m_s)),
            tip_off_deg_s: percentiles(&col(&|r| r.tip_off_deg_s)),
            bus_tip_off_deg_s: percentiles(&col(&|r| r.bus_tip_off_deg_s)),
            min_clearance_m: percentiles(&col(&|r| r.min_clearance_m)),
            recontact_probability: runs.iter().filter(|r| r.recontact).count() as f64
                / runs.len() as f64,
            skew_s: percentiles(&col(&|r| r.skew_s)),
            release_time_s: percentiles(&col(&|r| {
                r.release_times_s.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            })),
            timestep_s: EJECTION_TIMESTEP_S,
            runs,
        }
    }
}
