//! Closed-loop LQR guidance along the analytical reference (thesis 4.2.3-4.2.4): the escape on
//! the reduced reference (C from eq 4.51, physical mass flow) and the MEO->GEO and LEO->GEO
//! transfers at 10x the design's thrust, each flown with the exact-Jacobian scheduled gain and
//! with the thesis' fixed eq 4.7 gain.

use crate::{Design, DesignError};
use serde::Serialize;
use staging::trajectory::TrajectoryError;
use staging::trajectory::dynamics::{self, PolarState, THETA, VR, VTHETA};
use staging::trajectory::guidance::lqr::{
    GuidanceProblem, GuidanceResult, GuidedReference, LqrController, LqrModel, LqrWeights,
    escape_controller, fly_escape_with, fly_transfer_with, transfer_controller,
};
use staging::trajectory::navigation::{
    NavigationLaw, NavigationNoise, NavigationProblem, NavigationSample, fly_navigation,
};
use staging::trajectory::reference::{ReductionMassFlow, ReductionProblem, ReferenceTrajectory};

/// Initial radius of the thesis' MEO->GEO transfer, m.
pub const MEO_RADIUS_M: f64 = 20_000e3;
/// Initial radius of the thesis' LEO->GEO transfer, m.
pub const LEO_RADIUS_M: f64 = 7_000e3;
/// Thrust multiple of the transfers (thesis 4.2.4: 10x the minimum thrust).
pub const TRANSFER_THRUST_MULTIPLE: f64 = 10.0;
/// Fraction of the transfers' thrust the reference flies (thesis 4.2.4).
pub const TRANSFER_REFERENCE_FRACTION: f64 = 0.75;
/// GEO orbits of circular reference after arrival.
pub const TRANSFER_HOLD_ORBITS: f64 = 3.0;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Outcome {
    /// It stayed on the reference (radius within 1 % at the end).
    Followed,
    /// It fell inward to the Earth.
    Crashed,
    /// It left the reference: radius off by more than 1 % at the end, m (negative: inward).
    Diverged {
        /// Final radius minus the reference's, m.
        radius_error_m: f64,
    },
}

impl Outcome {
    /// The judgement of a run that ended `radius_error_m` off a reference at
    /// `reference_radius_m`: crashed, off by more than 1 %, or followed.
    fn of(crashed: bool, radius_error_m: f64, reference_radius_m: f64) -> Self {
        if crashed {
            Outcome::Crashed
        } else if radius_error_m.abs() > 0.01 * reference_radius_m {
            Outcome::Diverged { radius_error_m }
        } else {
            Outcome::Followed
        }
    }
}

/// The polar state in named SI fields.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct State {
    /// Radius, m.
    pub r_m: f64,
    /// Angle, rad.
    pub theta_rad: f64,
    /// Radial velocity, m/s.
    pub v_r_m_s: f64,
    /// Angular velocity times r, m/s.
    pub v_theta_m_s: f64,
    /// Mass, kg.
    pub mass_kg: f64,
}

impl From<&PolarState> for State {
    fn from(y: &PolarState) -> Self {
        Self {
            r_m: y[0],
            theta_rad: y[THETA],
            v_r_m_s: y[VR],
            v_theta_m_s: y[VTHETA],
            mass_kg: y[4],
        }
    }
}

/// One closed-loop run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Run {
    /// When it ended, h.
    pub end_time_h: f64,
    /// Angle to the reference at the end, deg.
    pub final_angle_error_deg: f64,
    /// Radius minus the reference's at the end, m.
    pub final_radius_error_m: f64,
    /// Whether it fell inward to the Earth.
    pub crashed: bool,
    /// Smallest radius of the run, m.
    pub min_radius_m: f64,
    /// The state at the end.
    pub final_state: State,
    /// Largest residual of the Riccati solves (the gain's accuracy; none for MPC).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_riccati_residual: Option<f64>,
    /// How it ended.
    pub outcome: Outcome,
    /// Largest thrust magnitude over the maximum thrust, `max |F| / F_max`.
    pub peak_thrust_fraction: f64,
    /// Time-averaged `|F| / F_max`.
    pub mean_thrust_fraction: f64,
    /// The run's samples: time (s), state, thrust (radial, tangential) in N (not in the JSON:
    /// the figures' data).
    #[serde(skip)]
    pub samples: Vec<(f64, PolarState, [f64; 2])>,
}

impl Run {
    /// The run `r` flown with maximum thrust `f_max_n` (N).
    pub fn of(r: GuidanceResult, f_max_n: f64) -> Self {
        let outcome = Outcome::of(r.crashed, r.radius_error, r.final_reference[0]);
        let fraction = |u: &[f64; 2]| u[0].hypot(u[1]) / f_max_n;
        // Each sample's thrust holds until the next one (the integrator's accepted steps).
        let (mut impulse, mut span) = (0.0, 0.0);
        for w in r.samples.windows(2) {
            impulse += fraction(&w[0].2) * (w[1].0 - w[0].0);
            span += w[1].0 - w[0].0;
        }
        Self {
            end_time_h: r.t_end / staging::constants::HOUR,
            final_angle_error_deg: r.angle_error_deg,
            final_radius_error_m: r.radius_error,
            crashed: r.crashed,
            min_radius_m: r.samples.iter().map(|s| s.1[0]).fold(f64::INFINITY, f64::min),
            final_state: (&r.final_state).into(),
            max_riccati_residual: r.max_riccati_residual,
            outcome,
            peak_thrust_fraction: r.samples.iter().map(|s| fraction(&s.2)).fold(0.0, f64::max),
            mean_thrust_fraction: if span > 0.0 { impulse / span } else { 0.0 },
            samples: r.samples,
        }
    }
}

/// The escape along the reduced reference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReducedEscape {
    /// The thrust reduction factor C of the reference (thesis eq 4.51, physical mass flow).
    pub c: f64,
    /// The run.
    pub run: Run,
}

/// The three runs of one LQR model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Runs {
    /// What the model assumes.
    pub assumptions: Assumptions,
    /// Escape along the reduced reference.
    pub escape_reduced_reference: ReducedEscape,
    /// MEO (20 000 km) -> GEO at 10x thrust.
    pub meo_to_geo: Run,
    /// LEO (7000 km) -> GEO at 10x thrust.
    pub leo_to_geo: Run,
}

/// The assumptions of one model, in words.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assumptions {
    /// The linear model.
    pub linearisation: &'static str,
    /// How the gain is scheduled.
    pub gain: &'static str,
    /// The weights.
    pub weights: &'static str,
    /// The thrust limit.
    pub saturation: &'static str,
    /// The transfers' setup.
    pub transfers: String,
}

/// What the thesis reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Published {
    /// MEO->GEO final angle to the reference, deg (thesis 4.2.4).
    pub meo_to_geo_angle_deg: f64,
    /// LEO->GEO (thesis 4.2.4).
    pub leo_to_geo: &'static str,
}

/// Both models' runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LqrGuidance {
    /// Exact Jacobian of thesis eq 4.34 at the reference radius, gains scheduled.
    pub exact: Runs,
    /// Thesis eqs 4.7-4.8 as printed, one fixed gain at the initial orbit.
    pub thesis_model: Runs,
    /// Gain schedule points of the exact model.
    pub gain_schedule_points: usize,
    /// The design's average thrust, N (the escape's `F_max`; the transfers fly 10x it).
    pub thrust_n: f64,
    /// What the thesis reports.
    pub thesis: Published,
    /// The model whose runs the figures show.
    pub plotted_model: LqrModel,
    /// The exact-model runs flown on the navigation filter's estimate, when asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub navigation: Option<Navigated>,
}

/// What the navigation runs assume (the thesis publishes no noise levels).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NavigationAssumptions {
    /// The filter.
    pub filter: &'static str,
    /// Sensor and process noise (1 sigma, spectral densities), the truth's and the filter's.
    pub noise: NavigationNoise,
    /// Measurement interval, s.
    pub sample_s: f64,
    /// 1-sigma of the initial estimate's error: r (m), theta (rad), v_r, v_theta (m/s), m (kg).
    pub initial_sigma: [f64; 5],
    /// The seed of every draw.
    pub seed: u64,
}

/// One exact-model run flown on the estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NavigatedRun {
    /// When it ended, h.
    pub end_time_h: f64,
    /// The true angle to the reference at the end, deg.
    pub final_angle_error_deg: f64,
    /// The true radius minus the reference's at the end, m.
    pub final_radius_error_m: f64,
    /// The true orbit fell to the Earth.
    pub crashed: bool,
    /// How it ended (as the runs on the true state).
    pub outcome: Outcome,
    /// Estimation error of the position at the end, m (`sqrt(e_r^2 + (r e_theta)^2)`).
    pub final_position_error_m: f64,
    /// Its 3-sigma bound from the filter's covariance, m (`3 sqrt(P_rr + r^2 P_thth)`).
    pub final_position_3sigma_m: f64,
    /// Mean normalised estimation error squared over the run (5 for a consistent filter).
    pub mean_nees: f64,
    /// Samples (not in the JSON).
    #[serde(skip)]
    pub samples: Vec<NavigationSample>,
}

/// The three runs on the estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Navigated {
    /// What they assume.
    pub assumptions: NavigationAssumptions,
    /// Escape along the reduced reference.
    pub escape_reduced_reference: NavigatedRun,
    /// MEO (20 000 km) -> GEO at 10x thrust.
    pub meo_to_geo: NavigatedRun,
    /// LEO (7000 km) -> GEO at 10x thrust.
    pub leo_to_geo: NavigatedRun,
}

impl NavigationAssumptions {
    /// The defaults with `seed`, the filter text left to the guidance that flies on it.
    pub(crate) fn new(seed: u64) -> Self {
        Self {
            filter: "",
            noise: NavigationNoise::default(),
            sample_s: NAVIGATION_SAMPLE_S,
            initial_sigma: NAVIGATION_INITIAL_SIGMA,
            seed,
        }
    }
}

/// Progress of the long guidance runs (the MPC's, those on the estimate), each as the fraction
/// of its planned simulated time, reported as `(done, total)` in thousandths of a run.
pub struct Progress<'a> {
    slots: Vec<std::sync::atomic::AtomicUsize>,
    next: std::sync::atomic::AtomicUsize,
    report: &'a (dyn Fn(usize, usize) + Sync),
}

impl<'a> Progress<'a> {
    /// Thousandths of a run.
    const PER_RUN: usize = 1000;

    /// For `runs` runs, calling `report(done, total)`.
    pub fn new(runs: usize, report: &'a (dyn Fn(usize, usize) + Sync)) -> Self {
        Self {
            slots: (0..runs).map(|_| std::sync::atomic::AtomicUsize::new(0)).collect(),
            next: std::sync::atomic::AtomicUsize::new(0),
            report,
        }
    }

    /// A run's reporter: `fraction` of it done (a run past the count reports nothing).
    pub(crate) fn run(&self) -> impl Fn(f64) + '_ {
        use std::sync::atomic::Ordering::Relaxed;
        let slot = self.next.fetch_add(1, Relaxed);
        move |fraction: f64| {
            let Some(s) = self.slots.get(slot) else { return };
            let now = (fraction.clamp(0.0, 1.0) * Self::PER_RUN as f64) as usize;
            if s.swap(now, Relaxed) != now {
                let done = self.slots.iter().map(|s| s.load(Relaxed)).sum();
                (self.report)(done, self.slots.len() * Self::PER_RUN);
            }
        }
    }
}

/// Measurement interval of the navigation runs, s.
pub const NAVIGATION_SAMPLE_S: f64 = 60.0;
/// Initial estimate error, 1 sigma: 1 km, 0.01 deg, 0.1 m/s, 0.1 m/s, 10 g (a ground-determined
/// orbit at hand-over).
pub const NAVIGATION_INITIAL_SIGMA: [f64; 5] = [1e3, 1.745_329_251_994_33e-4, 0.1, 0.1, 0.01];

/// One run of `law` on the estimate from `base`'s circular orbit up to `t_end` (s), measured
/// against `reference`.
pub(crate) fn navigated_run(
    base: &GuidanceProblem,
    reference: &GuidedReference,
    t_end: f64,
    seed: u64,
    law: &mut NavigationLaw<'_>,
    progress: &dyn Fn(f64),
) -> Result<NavigatedRun, DesignError> {
    let p = NavigationProblem {
        mu: base.mu,
        exhaust_velocity: base.exhaust_velocity,
        truth0: dynamics::circular_state(base.mu, base.r0, base.m0),
        sigma0: NAVIGATION_INITIAL_SIGMA,
        noise: NavigationNoise::default(),
        sample_s: NAVIGATION_SAMPLE_S,
        duration_s: t_end,
    };
    let run = fly_navigation(&p, seed, &mut |t, x| {
        progress(t / t_end);
        law(t, x)
    })?;
    let Some(last) = run.samples.last() else {
        return Err(DesignError::Trajectory(TrajectoryError::OutOfRange(units::OutOfRange::new(
            "navigation run length (s)",
            t_end,
            "at least one sample",
        ))));
    };
    let x_ref = reference.state(last.t_s);
    let radius_error = last.truth[0] - x_ref[0];
    let outcome = Outcome::of(run.crashed, radius_error, x_ref[0]);
    let r = last.estimate[0];
    let (e_r, e_t) = (last.truth[0] - last.estimate[0], last.truth[THETA] - last.estimate[THETA]);
    Ok(NavigatedRun {
        end_time_h: last.t_s / staging::constants::HOUR,
        final_angle_error_deg: (last.truth[THETA] - x_ref[1]).to_degrees(),
        final_radius_error_m: radius_error,
        crashed: run.crashed,
        outcome,
        final_position_error_m: e_r.hypot(r * e_t),
        final_position_3sigma_m: 3.0 * last.sigma[0].hypot(r * last.sigma[THETA]),
        mean_nees: run.samples.iter().map(|s| s.nees).sum::<f64>() / run.samples.len() as f64,
        samples: run.samples,
    })
}

/// `run` on an LQR controller's commands.
fn navigated_lqr(
    base: &GuidanceProblem,
    controller: &LqrController,
    t_end: f64,
    seed: u64,
    progress: &Progress<'_>,
) -> Result<NavigatedRun, DesignError> {
    let law = &mut |t, x: &PolarState| Ok(controller.command(t, x));
    navigated_run(base, &controller.reference, t_end, seed, law, &progress.run())
}

/// Runs [`navigated`] flies.
pub const NAVIGATED_RUNS: usize = 3;

/// The exact-model runs of [`lqr`] flown on the EKF's estimate (thesis 4.2.2), with `seed`,
/// each reporting to `progress`.
///
/// # Errors
/// [`DesignError::Trajectory`] when a Riccati solve fails or the filter diverges.
pub fn navigated(d: &Design, seed: u64, progress: &Progress<'_>) -> Result<Navigated, DesignError> {
    let base = base_problem(d);
    let (c, _) = reduced_reference(d)?;
    let ten = GuidanceProblem { f_max: TRANSFER_THRUST_MULTIPLE * base.f_max, ..base };
    let transfer = |r0: f64, seed: u64| -> Result<NavigatedRun, DesignError> {
        let g = GuidanceProblem { r0, ..ten };
        let (ctl, t_end) = transfer_controller(
            &g,
            dynamics::R_GEO,
            TRANSFER_REFERENCE_FRACTION,
            TRANSFER_HOLD_ORBITS,
        )?;
        navigated_lqr(&g, &ctl, t_end, seed, progress)
    };
    let (esc, t_esc) = escape_controller(&base, c)?;
    Ok(Navigated {
        assumptions: NavigationAssumptions {
            filter: "continuous-discrete EKF on thesis eq 4.34 (eqs 4.27-4.33), measurements eq 4.36 sampled each 60 s; the LQR of the exact model commands on the estimate, held until the next sample",
            ..NavigationAssumptions::new(seed)
        },
        escape_reduced_reference: navigated_lqr(&base, &esc, t_esc, seed, progress)?,
        meo_to_geo: transfer(MEO_RADIUS_M, seed.wrapping_add(1))?,
        leo_to_geo: transfer(LEO_RADIUS_M, seed.wrapping_add(2))?,
    })
}

/// The problem every run starts from: the design's orbit, mass, average thrust and exhaust
/// velocity, Bryson weights, 400 schedule points.
pub fn base_problem(d: &Design) -> GuidanceProblem {
    GuidanceProblem {
        mu: d.orbit.mu_m3_s2,
        r0: d.orbit.initial_radius_m,
        m0: d.spacecraft.initial_mass_kg,
        f_max: d.propulsion.average_thrust_n,
        exhaust_velocity: d.propulsion.exhaust_velocity_m_s,
        weights: LqrWeights::default(),
        schedule_points: 400,
    }
}

/// The reference a transfer from `r0` follows: A.12 at 75 % of the 10x thrust, then the GEO
/// circle (thesis 4.2.4).
///
/// # Errors
/// [`DesignError::Trajectory`] when the reference cannot be built.
pub fn transfer_reference(d: &Design, r0: f64) -> Result<GuidedReference, DesignError> {
    let base = base_problem(d);
    let thrust = TRANSFER_REFERENCE_FRACTION * TRANSFER_THRUST_MULTIPLE * base.f_max;
    Ok(GuidedReference::Transfer {
        reference: ReferenceTrajectory::new(base.mu, r0, thrust / base.m0)?,
        r_final: dynamics::R_GEO,
        thrust,
    })
}

/// The reduced reference of the escape: thrust reduction factor C (eq 4.51) and the reference
/// at acceleration `C F / m0`.
///
/// # Errors
/// [`DesignError::Trajectory`] when the reduction or the reference fails.
pub fn reduced_reference(d: &Design) -> Result<(f64, ReferenceTrajectory), DesignError> {
    let base = base_problem(d);
    let c = ReductionProblem {
        mu: base.mu,
        r0: base.r0,
        m0: base.m0,
        thrust: base.f_max,
        exhaust_velocity: base.exhaust_velocity,
        mass_flow: ReductionMassFlow::Magnitude,
        staging: None,
    }
    .solve()?;
    Ok((c.c, ReferenceTrajectory::new(base.mu, base.r0, c.a_p)?))
}

/// Flies the three runs with both models.
///
/// # Errors
/// [`DesignError::Trajectory`] when a Riccati solve or the integrator fails.
pub fn lqr(d: &Design) -> Result<LqrGuidance, DesignError> {
    let base = base_problem(d);
    let (c, _) = reduced_reference(d)?;
    let ten = GuidanceProblem { f_max: TRANSFER_THRUST_MULTIPLE * base.f_max, ..base };
    let transfers = format!(
        "{} kg, {TRANSFER_THRUST_MULTIPLE}x the design's thrust, reference at {} %, {TRANSFER_HOLD_ORBITS} GEO orbits of hold",
        base.m0,
        100.0 * TRANSFER_REFERENCE_FRACTION
    );
    let fly = |model: LqrModel, assumptions: Assumptions| -> Result<Runs, DesignError> {
        let transfer = |r0: f64| {
            fly_transfer_with(
                model,
                &GuidanceProblem { r0, ..ten },
                dynamics::R_GEO,
                TRANSFER_REFERENCE_FRACTION,
                TRANSFER_HOLD_ORBITS,
            )
        };
        Ok(Runs {
            assumptions,
            escape_reduced_reference: ReducedEscape {
                c,
                run: Run::of(fly_escape_with(model, &base, c)?, base.f_max),
            },
            meo_to_geo: Run::of(transfer(MEO_RADIUS_M)?, ten.f_max),
            leo_to_geo: Run::of(transfer(LEO_RADIUS_M)?, ten.f_max),
        })
    };
    let weights = "Bryson: 100 km, 1 deg, 10 m/s, 10 m/s; R = I / F_max^2";
    Ok(LqrGuidance {
        exact: fly(
            LqrModel::ExactJacobian,
            Assumptions {
                linearisation: "exact Jacobian of thesis eq 4.34 at the reference radius (eq 4.7 as printed is not used)",
                gain: "scheduled along the reference",
                weights,
                saturation: "|F| <= F_max",
                transfers: transfers.clone(),
            },
        )?,
        thesis_model: fly(
            LqrModel::Thesis,
            Assumptions {
                linearisation: "thesis eqs 4.7-4.8 as printed (SI), at the initial orbit r0, v0, m0 and the reference thrust F",
                gain: "fixed (one Riccati solve per run); mass reference m0 - F t / c during a transfer, constant after; not fed back for escape",
                weights: "the same Bryson weights on r, theta, v_r, v_theta; zero on the mass; R = I / F_max^2",
                saturation: "|F| <= F_max",
                transfers,
            },
        )?,
        gain_schedule_points: base.schedule_points,
        thrust_n: base.f_max,
        thesis: Published {
            meo_to_geo_angle_deg: 1.7,
            leo_to_geo: "LQR fails, spacecraft falls inward",
        },
        plotted_model: LqrModel::ExactJacobian,
        navigation: None,
    })
}
