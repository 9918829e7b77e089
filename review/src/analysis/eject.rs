//! Spring ejection of a stage (thesis ch. 2 staging mechanism) in MuJoCo, each wire released at
//! its own time, cross-checked by rapier3d-f64 on the same design: separation velocity, tip-off,
//! clearance (parry3d and MuJoCo), re-contact, routing-switch closing, energy and momentum books.
//! The release times come from the thermal-fuse transient of the design's release circuit (the
//! same circuit as `fuse` and the FMU's `staging.fuseTime`) unless given.

use crate::design::Design;
use crate::error::DesignError;
use mechanism::mjcf::EJECTION_TIMESTEP_S;
use mechanism::rapier::{self, CrossCheck, RapierEjection, RapierResult, RapierSolver};
use mechanism::{EjectionModel, EjectionResult, EjectionSettings, Span};
use serde::{Deserialize, Serialize};
use thermal_fuse::{FuseStatus, SolverOptions};

/// Where the wires' release times come from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReleaseTimes {
    /// Release time of each wire, s (`wire_k_a`, `wire_k_b`, ...).
    pub times_s: Vec<f64>,
    /// `given` or the thermal-fuse transient.
    pub source: &'static str,
}

/// Each wire's release time from the design's release circuit.
///
/// # Errors
/// [`DesignError::Invalid`] (`staging.wire_topology` or the circuit) when not every wire of the
/// stage releases: a stage that is not released cannot be ejected.
pub fn release_times(d: &Design) -> Result<ReleaseTimes, DesignError> {
    let circuit = d.fuse_design();
    let wires = circuit.wires.len();
    if let Some(why) = super::fuse::series_string(&circuit) {
        return Err(DesignError::Invalid(vec![crate::scenario::Problem {
            key: "staging.wire_topology".into(),
            value: "\"series\"".into(),
            accepted: format!("\"parallel\": {why}"),
        }]));
    }
    let out = thermal_fuse::release(&circuit, &SolverOptions::default())?;
    let t: Vec<f64> = out.wires.iter().filter_map(|w| w.release_time_s).collect();
    if out.status != FuseStatus::AllReleased || t.len() != wires {
        return Err(DesignError::Invalid(vec![crate::scenario::Problem {
            key: "staging".into(),
            value: format!("{} of {wires} wires melt", t.len()),
            accepted: format!(
                "every wire must melt within the fuse time limit to release the stage (peak \
                 temperature {:.0} K); a larger capacitor, a lower ESR or a thinner wire",
                out.peak_temperature_k()
            ),
        }]));
    }
    Ok(ReleaseTimes {
        times_s: t,
        source: "thermal-fuse transient of the design's release circuit",
    })
}

/// What to eject and how.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EjectOptions {
    /// Stages to eject, 1 = outermost (each from the stack that remains).
    pub stages: Vec<usize>,
    /// Release time of each wire, s (`None`: from the fuse transient).
    pub release_times_s: Option<Vec<f64>>,
    /// Extra delay of wire b, s (a skewed release).
    pub skew_s: f64,
    /// Simulated span, s.
    pub duration_s: f64,
    /// Timestep, s.
    pub timestep_s: f64,
    /// Stage CG offset along x, m.
    pub cg_offset_x_m: f64,
    /// Run the rapier3d cross-check.
    pub cross_check: bool,
    /// How much of the run MuJoCo steps through: the whole span (the report's figures), or
    /// from the first release until the bodies fly free, the rest torque-free (the same
    /// separation velocity and tip-off within 1e-9, `mechanism/tests/span.rs`; what a design
    /// search screens with).
    pub span: Span,
}

impl Default for EjectOptions {
    fn default() -> Self {
        Self {
            stages: vec![1],
            release_times_s: None,
            skew_s: 0.0,
            duration_s: 4.0,
            timestep_s: EJECTION_TIMESTEP_S,
            cg_offset_x_m: 0.0,
            cross_check: true,
            span: Span::Full,
        }
    }
}

/// The MuJoCo-rapier comparison of one ejection.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossed {
    /// The rapier run.
    pub rapier: RapierResult,
    /// Both side by side (`[MuJoCo, rapier]`) with relative differences.
    pub comparison: CrossCheck,
    /// Separation velocities agree within [`rapier::SEPARATION_TOLERANCE_REL`].
    pub separation_agrees: bool,
    /// Tip-off rates agree within [`rapier::TIP_OFF_TOLERANCE_REL`], or within
    /// `tip_off_tolerance_abs_deg_s` on every axis.
    pub tip_off_agrees: bool,
    /// The absolute tip-off tolerance: 1 % of the design's tip-off limit, deg/s.
    pub tip_off_tolerance_abs_deg_s: f64,
}

/// One ejection.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ejection {
    /// The stage ejected.
    pub stage: usize,
    /// The MuJoCo run.
    pub result: EjectionResult,
    /// The rapier cross-check, if run.
    pub cross_check: Option<Crossed>,
}

/// The ejection analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Eject {
    /// The options.
    pub options: EjectOptions,
    /// The wires' release times used (skew applied).
    pub release: ReleaseTimes,
    /// Every ejection, in order.
    pub ejections: Vec<Ejection>,
    /// The assumptions behind the numbers.
    pub assumptions: &'static str,
}

const ASSUMPTIONS: &str = "stages and bus as rigid boxes (wet stage mass, bus = the rest); wires as welds released at their times; compression-only springs (scenario [springs]: documented defaults, not from the sources); no gravity; MuJoCo timestep as given, rapier 1 substep, 8 PGS iterations";

/// Runs the ejection analysis.
///
/// # Errors
/// When the stack does not fit its envelope, a stage number is out of range, the circuit does
/// not release the stage, or MuJoCo/rapier reject the model.
pub fn eject(d: &Design, o: &EjectOptions) -> Result<Eject, DesignError> {
    let mut design = d.stack_design()?;
    let wires = design.interface.wire_positions_m.len();
    let mut release = match &o.release_times_s {
        Some(t) if t.len() == wires => ReleaseTimes { times_s: t.clone(), source: "given" },
        Some(t) => {
            return Err(DesignError::Option {
                name: "release times",
                value: format!("{} values", t.len()),
                accepted: format!("one per wire of the interface ({wires})"),
            });
        }
        None => release_times(d)?,
    };
    if wires > 1 {
        release.times_s[1] += o.skew_s;
    }
    let mut ejections = Vec::new();
    for &k in &o.stages {
        if k == 0 || k > design.stage_count() {
            return Err(DesignError::Option {
                name: "stage",
                value: k.to_string(),
                accepted: format!("1..={}", design.stage_count()),
            });
        }
        design.stages[k - 1].cg_offset_m[0] = o.cg_offset_x_m;
        let settings = EjectionSettings {
            release_times_s: release.times_s.clone(),
            duration_s: o.duration_s,
            sample_every: 20,
            span: o.span,
        };
        let result = EjectionModel::from_design(&design, k, o.timestep_s)?.run(&settings)?;
        let cross_check = if o.cross_check {
            let ra = RapierEjection::new(&design, k, o.timestep_s, RapierSolver::default())?
                .run(&settings)?;
            let c = rapier::compare(&result, &ra);
            Some(Crossed {
                separation_agrees: c.separation_agrees(),
                tip_off_agrees: c.tip_off_agrees(d.requirements.tip_off_deg_s),
                tip_off_tolerance_abs_deg_s: rapier::tip_off_tolerance_abs_deg_s(
                    d.requirements.tip_off_deg_s,
                ),
                rapier: ra,
                comparison: c,
            })
        } else {
            None
        };
        ejections.push(Ejection { stage: k, result, cross_check });
    }
    Ok(Eject { options: o.clone(), release, ejections, assumptions: ASSUMPTIONS })
}

/// What `stagesim eject` asks, in its flags' names and units (an edited MJCF, a file on the
/// command line, is given to [`EjectRequest::run`] as text).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct EjectRequest {
    /// Stage to eject, 1 = outermost (fired first).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 1, value_name = "K"))]
    pub stage: usize,
    /// Eject every stage in turn (each from the stack that remains).
    #[cfg_attr(feature = "clap", arg(long))]
    pub all_stages: bool,
    /// Release time of each wire, ms, comma separated (default: thermal-fuse transient of the
    /// scenario's circuit).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ',', value_name = "MS"))]
    pub release_ms: Option<Vec<f64>>,
    /// Extra delay of wire b, ms (a skewed release on top of the release times).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0.0, value_name = "MS"))]
    pub skew_ms: f64,
    /// Simulated span, s.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EjectRequest::default().duration_s, value_name = "S"))]
    pub duration_s: f64,
    /// Timestep, s.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EJECTION_TIMESTEP_S, value_name = "S"))]
    pub timestep_s: f64,
    /// Stage CG offset along x, mm (CG study).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0.0, value_name = "MM"))]
    pub cg_offset_x_mm: f64,
    /// Skip the rapier3d-f64 cross-check of the MuJoCo ejection.
    #[cfg_attr(feature = "clap", arg(long))]
    pub no_cross_check: bool,
}

impl Default for EjectRequest {
    fn default() -> Self {
        let o = EjectOptions::default();
        Self {
            stage: 1,
            all_stages: false,
            release_ms: None,
            skew_ms: 0.0,
            duration_s: o.duration_s,
            timestep_s: o.timestep_s,
            cg_offset_x_mm: 0.0,
            no_cross_check: false,
        }
    }
}

/// An MJCF text to eject instead of the design's generated model, and the name its errors give.
#[derive(Debug, Clone, Copy)]
pub struct MjcfText<'a> {
    /// The MJCF.
    pub xml: &'a str,
    /// Where it came from (a file name).
    pub name: &'a str,
}

impl EjectRequest {
    /// The analysis options, in SI (no cross-check for an MJCF text: rapier's model is built
    /// from the design).
    pub fn options(&self, d: &Design, mjcf: bool) -> EjectOptions {
        let stages =
            if self.all_stages { (1..=d.stack.count as usize).collect() } else { vec![self.stage] };
        EjectOptions {
            stages,
            release_times_s: self
                .release_ms
                .as_ref()
                .map(|ms| ms.iter().map(|t| t * 1e-3).collect()),
            skew_s: self.skew_ms * 1e-3,
            duration_s: self.duration_s,
            timestep_s: self.timestep_s,
            cg_offset_x_m: self.cg_offset_x_mm * 1e-3,
            cross_check: !self.no_cross_check && !mjcf,
            span: Span::Full,
        }
    }

    /// Ejections [`Self::run`] runs, for a progress bar.
    pub fn work(&self, d: &Design) -> u64 {
        if self.all_stages { u64::from(d.stack.count) } else { 1 }
    }

    /// [`eject`] of the design's stages (one at a time, `progress` getting the count done), or
    /// [`eject_mjcf`] of `mjcf`.
    ///
    /// # Errors
    /// As [`eject`] and [`eject_mjcf`].
    pub fn run(
        &self,
        d: &Design,
        mjcf: Option<MjcfText<'_>>,
        progress: &dyn Fn(u64),
    ) -> Result<Eject, DesignError> {
        let o = self.options(d, mjcf.is_some());
        if let Some(m) = mjcf {
            return eject_mjcf(d, &o, m);
        }
        // One stage at a time: the same result as one call with every stage (stage k's model
        // holds only stage k and the bus with stages k+1.., and each call sets the same
        // options), with progress between them (60 stages take tens of seconds).
        let mut all: Option<Eject> = None;
        for (i, &k) in o.stages.iter().enumerate() {
            let e = eject(d, &EjectOptions { stages: vec![k], ..o.clone() })?;
            match &mut all {
                None => all = Some(Eject { options: o.clone(), ..e }),
                Some(a) => a.ejections.extend(e.ejections),
            }
            progress(i as u64 + 1);
        }
        all.ok_or_else(|| DesignError::Option {
            name: "--stage",
            value: "none".into(),
            accepted: "at least one stage".into(),
        })
    }
}

/// An edited MJCF ejected in MuJoCo, stage `o.stages[0]` with the design's release times (or
/// `o`'s); no rapier cross-check, that model is built from the design.
///
/// # Errors
/// [`DesignError::Mechanism`] naming what the MJCF lacks or MuJoCo refuses; the release
/// circuit's errors.
pub fn eject_mjcf(d: &Design, o: &EjectOptions, mjcf: MjcfText<'_>) -> Result<Eject, DesignError> {
    let model = EjectionModel::from_mjcf(mjcf.xml, mjcf.name)?;
    let mut release = match &o.release_times_s {
        Some(t) => ReleaseTimes { times_s: t.clone(), source: "given" },
        None => release_times(d)?,
    };
    if release.times_s.len() > 1 {
        release.times_s[1] += o.skew_s;
    }
    let settings = EjectionSettings {
        release_times_s: release.times_s.clone(),
        duration_s: o.duration_s,
        sample_every: 20,
        span: Span::Full,
    };
    let result = model.run(&settings)?;
    Ok(Eject {
        options: o.clone(),
        release,
        ejections: vec![Ejection {
            stage: o.stages.first().copied().unwrap_or(1),
            result,
            cross_check: None,
        }],
        assumptions: "the MJCF file as given (MuJoCo only)",
    })
}

/// The mechanism's results the FMU takes as parameters (`ejection.separationEnergy`,
/// `ejection.angularImpulse`; the FMU does not link MuJoCo), from the nominal ejection of stage 1
/// and the separation study of the design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FmuEjection {
    /// `ejection.separationEnergy`: `mu v_rel^2 / 2` of the nominal ejection, with `mu` the
    /// reduced mass of the stage and the rest of the stack and `v_rel` their relative speed, J.
    pub separation_energy_j: f64,
    /// `ejection.angularImpulse`: the study's 99th-percentile angular rate of the rest of the
    /// stack (the percentile the tip-off check reads) times its lateral inertia, N m s.
    pub angular_impulse_n_m_s: f64,
    /// The nominal relative speed, m/s.
    pub relative_speed_m_s: f64,
    /// The study's 99th-percentile angular rate of the rest of the stack, deg/s.
    pub bus_tip_off_p99_deg_s: f64,
    /// Lateral inertia of the rest of the stack about its centre of mass, kg m^2 (the FMU's
    /// `inertia.xx` after the first release).
    pub rest_lateral_inertia_kg_m2: f64,
}

/// The FMU's ejection parameters from `nominal` (an ejection of stage 1 of `d`, as [`eject`]
/// runs it) and `study` (the separation study of `d`).
///
/// # Errors
/// [`DesignError::Option`] (`stage`) when `nominal` is not stage 1's ejection.
pub fn fmu_ejection(
    d: &Design,
    nominal: &Eject,
    study: &mechanism::study::StudyResult,
) -> Result<FmuEjection, DesignError> {
    let first =
        nominal.ejections.iter().find(|e| e.stage == 1).ok_or_else(|| DesignError::Option {
            name: "stage",
            value: format!("{:?}", nominal.options.stages),
            accepted: "an ejection of stage 1 (the full stack's)".into(),
        })?;
    let p = d.model_parameters();
    let stage = d.stack.stage_wet_mass_kg;
    let rest = d.spacecraft.initial_mass_kg - stage;
    let mu = stage * rest / (stage + rest);
    let v = first.result.relative_speed_m_s;
    let lateral = staging::model::mass::MassProperties::of(
        &p,
        p.stage_count.saturating_sub(1),
        p.stage_fuel_mass,
    )
    .inertia[0];
    let rate = study.bus_tip_off_deg_s.p99;
    Ok(FmuEjection {
        separation_energy_j: 0.5 * mu * v * v,
        angular_impulse_n_m_s: rate.to_radians() * lateral,
        relative_speed_m_s: v,
        bus_tip_off_p99_deg_s: rate,
        rest_lateral_inertia_kg_m2: lateral,
    })
}

/// The FMU's parameters for `d` (`stagesim ssp`): [`Design::model_parameters`] with the
/// mechanism's ejection results filled in, from the nominal ejection of stage 1 (MuJoCo through
/// the contact phase) and the separation study as the report runs it. `progress` gets the
/// study's finished runs.
///
/// # Errors
/// What [`eject`] and the study return for `d`.
pub fn fmu_design(
    d: &Design,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<(staging::model::Parameters, FmuEjection), DesignError> {
    let o = EjectOptions { cross_check: false, span: Span::Separation, ..EjectOptions::default() };
    let nominal = eject(d, &o)?;
    let study = super::study::study(d, &super::study::StudyOptions::default(), progress)?;
    let e = fmu_ejection(d, &nominal, &study.result)?;
    let p = staging::model::Parameters {
        separation_energy: e.separation_energy_j,
        angular_impulse: e.angular_impulse_n_m_s,
        ..d.model_parameters()
    };
    Ok((p, e))
}
