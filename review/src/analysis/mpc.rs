//! Closed-loop model predictive control along the analytical reference (thesis 4.2.1, eqs
//! 4.11-4.22) on the LQR's three runs ([`super::guidance`]): the escape on the reduced
//! reference and the MEO->GEO and LEO->GEO transfers at 10x the design's thrust, with the thesis'
//! horizons, the solver's statistics, and how the MEO->GEO result moves with the weights and the
//! horizon at GEO (the thesis publishes neither weights nor step counts).

use super::guidance::{
    LEO_RADIUS_M, MEO_RADIUS_M, Navigated, NavigatedRun, NavigationAssumptions, Outcome, Progress,
    Run, TRANSFER_HOLD_ORBITS, TRANSFER_REFERENCE_FRACTION, TRANSFER_THRUST_MULTIPLE, base_problem,
    navigated_run, reduced_reference,
};
use crate::{Design, DesignError};
use rayon::prelude::*;
use serde::Serialize;
use staging::trajectory::dynamics;
use staging::trajectory::guidance::lqr::GuidanceProblem;
use staging::trajectory::guidance::mpc::{
    MpcController, MpcResult, MpcSettings, SolveStats, escape_mpc, fly_escape_mpc_observed,
    fly_transfer_mpc_observed, transfer_mpc,
};

/// One MPC run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MpcRun {
    /// The trajectory's outcome, as the LQR runs'.
    #[serde(flatten)]
    pub run: Run,
    /// The setup it flew.
    pub settings: MpcSettings,
    /// Its solves (one per control step).
    pub solves: SolveStats,
}

/// The escape along the reduced reference under MPC.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReducedMpcEscape {
    /// The thrust reduction factor C (thesis eq 4.51, physical mass flow).
    pub c: f64,
    /// The run.
    pub run: MpcRun,
}

/// One MEO->GEO run of the weights study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WeightsRow {
    /// Factor on the Bryson `Q` (`R` fixed at `I / F_max^2`).
    pub state_weight_factor: f64,
    /// Horizon once at GEO, periods (the thesis: 0.2).
    pub arrived_horizon_orbits: f64,
    /// Angle to the reference at the end, deg.
    pub final_angle_error_deg: f64,
    /// Radius minus the reference's at the end, m.
    pub final_radius_error_m: f64,
    /// How it ended.
    pub outcome: Outcome,
    /// Time-averaged `|F| / F_max`.
    pub mean_thrust_fraction: f64,
}

/// What the MPC assumes, in words.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MpcAssumptions {
    /// The linear model.
    pub linearisation: &'static str,
    /// The cost.
    pub cost: &'static str,
    /// The thrust limit.
    pub thrust_limit: &'static str,
    /// The solver.
    pub solver: &'static str,
    /// The horizons.
    pub horizons: &'static str,
    /// The transfers' setup.
    pub transfers: String,
}

/// What the thesis reports for its MPC (4.2.3).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MpcPublished {
    /// MEO->GEO final angle to the reference, deg.
    pub meo_to_geo_angle_deg: f64,
    /// LEO->GEO final angle to the reference, deg.
    pub leo_to_geo_angle_deg: f64,
}

/// The MPC runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MpcGuidance {
    /// What they assume.
    pub assumptions: MpcAssumptions,
    /// Escape along the reduced reference (half-period horizon).
    pub escape_reduced_reference: ReducedMpcEscape,
    /// MEO (20 000 km) -> GEO at 10x thrust (Figs 4-8, 4-9).
    pub meo_to_geo: MpcRun,
    /// LEO (7000 km) -> GEO at 10x thrust, four-period horizon (Figs 4-14, 4-15).
    pub leo_to_geo: MpcRun,
    /// MEO->GEO again with other weights and GEO horizons.
    pub weights_study: Vec<WeightsRow>,
    /// The design's average thrust, N (the escape's `F_max`; the transfers fly 10x it).
    pub thrust_n: f64,
    /// What the thesis reports.
    pub thesis: MpcPublished,
    /// The same runs flown on the navigation filter's estimate, when asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub navigation: Option<Navigated>,
}

/// Factors on `Q` the weights study flies.
pub const WEIGHT_FACTORS: [f64; 3] = [0.1, 1.0, 10.0];
/// GEO horizons (periods) the weights study flies: the thesis' fifth and one period.
pub const ARRIVED_HORIZONS: [f64; 2] = [0.2, 1.0];

/// One flight: the escape or a transfer from a radius, with a setup.
#[derive(Clone, Copy)]
enum Flight {
    Escape,
    Transfer(f64),
}

fn run_of(res: MpcResult, f_max: f64, settings: MpcSettings) -> Result<MpcRun, DesignError> {
    let solves = SolveStats::of(&res.solves).ok_or(DesignError::Trajectory(
        staging::trajectory::TrajectoryError::Mpc { t: 0.0, reason: "no control step was solved" },
    ))?;
    Ok(MpcRun { run: Run::of(res.run, f_max), settings, solves })
}

/// Runs [`mpc`] flies: the three and the weights study's others.
pub const MPC_RUNS: usize = 3 + WEIGHT_FACTORS.len() * ARRIVED_HORIZONS.len() - 1;

/// Flies the three runs and the weights study, side by side on the machine's cores, each
/// reporting to `progress`.
///
/// # Errors
/// [`DesignError::Trajectory`] when a horizon problem or the integrator fails.
pub fn mpc(d: &Design, progress: &Progress<'_>) -> Result<MpcGuidance, DesignError> {
    let base = base_problem(d);
    let (c, _) = reduced_reference(d)?;
    let ten = GuidanceProblem { f_max: TRANSFER_THRUST_MULTIPLE * base.f_max, ..base };
    let thesis = MpcSettings::half_orbit();
    let fly = |flight: Flight, s: MpcSettings| -> Result<MpcRun, DesignError> {
        let report = progress.run();
        let on_step = &mut |f: f64| report(f);
        match flight {
            Flight::Escape => run_of(fly_escape_mpc_observed(&base, c, s, on_step)?, base.f_max, s),
            Flight::Transfer(r0) => {
                let p = GuidanceProblem { r0, ..ten };
                let res = fly_transfer_mpc_observed(
                    &p,
                    dynamics::R_GEO,
                    TRANSFER_REFERENCE_FRACTION,
                    TRANSFER_HOLD_ORBITS,
                    s,
                    on_step,
                )?;
                run_of(res, ten.f_max, s)
            }
        }
    };
    let study: Vec<MpcSettings> = ARRIVED_HORIZONS
        .iter()
        .flat_map(|&h| {
            WEIGHT_FACTORS.iter().map(move |&f| MpcSettings {
                state_weight_factor: f,
                arrived_horizon_orbits: h,
                ..thesis
            })
        })
        .filter(|s| *s != thesis)
        .collect();
    let ((escape, meo), (leo, others)) = rayon::join(
        || {
            rayon::join(
                || fly(Flight::Escape, thesis),
                || fly(Flight::Transfer(MEO_RADIUS_M), thesis),
            )
        },
        || {
            rayon::join(
                || fly(Flight::Transfer(LEO_RADIUS_M), MpcSettings::four_orbits()),
                || {
                    study
                        .par_iter()
                        .map(|&s| fly(Flight::Transfer(MEO_RADIUS_M), s))
                        .collect::<Result<Vec<_>, DesignError>>()
                },
            )
        },
    );
    let (escape, meo, leo, others) = (escape?, meo?, leo?, others?);
    let row = |r: &MpcRun| WeightsRow {
        state_weight_factor: r.settings.state_weight_factor,
        arrived_horizon_orbits: r.settings.arrived_horizon_orbits,
        final_angle_error_deg: r.run.final_angle_error_deg,
        final_radius_error_m: r.run.final_radius_error_m,
        outcome: r.run.outcome,
        mean_thrust_fraction: r.run.mean_thrust_fraction,
    };
    let mut weights_study: Vec<WeightsRow> =
        std::iter::once(&meo).chain(&others).map(row).collect();
    weights_study.sort_by(|a, b| {
        (a.arrived_horizon_orbits, a.state_weight_factor)
            .partial_cmp(&(b.arrived_horizon_orbits, b.state_weight_factor))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(MpcGuidance {
        assumptions: MpcAssumptions {
            linearisation: "exact Jacobian of thesis eq 4.34 at the reference state and feed-forward (eq 4.19 as printed is this Jacobian), the current mass as a parameter; zero-order hold over the step (eq 4.21)",
            cost: "eq 4.14 without terminal cost: sum over the nodes of x^T Q x (n = 1..N) + u^T R u (n = 0..N-1); Q Bryson (100 km, 1 deg, 10 m/s, 10 m/s) times the factor, R = I / F_max^2",
            thrust_limit: "second-order cone |u0 + u| <= F_max on every node (eq 4.16 with F_max^2 for its squared form)",
            solver: "Clarabel interior point, direct transcription (states and controls as variables); its data are overwritten between steps (no warm start of the iterate)",
            horizons: "escape and MEO->GEO: half the period of the circular orbit at the current radius, 20 steps, then a fifth of it at GEO; LEO->GEO: four periods, 40 steps, then a fifth at GEO; the thrust held over each step",
            transfers: format!(
                "{} kg, {TRANSFER_THRUST_MULTIPLE}x the design's thrust, reference at {} %, {TRANSFER_HOLD_ORBITS} GEO orbits of hold",
                base.m0,
                100.0 * TRANSFER_REFERENCE_FRACTION
            ),
        },
        escape_reduced_reference: ReducedMpcEscape { c, run: escape },
        meo_to_geo: meo,
        leo_to_geo: leo,
        weights_study,
        thrust_n: base.f_max,
        thesis: MpcPublished { meo_to_geo_angle_deg: 0.048, leo_to_geo_angle_deg: 0.20 },
        navigation: None,
    })
}

/// `ctl` flown on the estimate from `base`'s orbit up to `t_end` (s).
fn navigated_mpc_run(
    base: &GuidanceProblem,
    mut ctl: MpcController,
    t_end: f64,
    seed: u64,
    progress: &Progress<'_>,
) -> Result<NavigatedRun, DesignError> {
    let reference = ctl.reference;
    let law = &mut |t, x: &_| ctl.command(t, x);
    navigated_run(base, &reference, t_end, seed, law, &progress.run())
}

/// The three MPC runs of [`mpc`] flown on the EKF's estimate (thesis 4.2.2), with `seed` (the
/// same draws as the LQR's on the estimate), each reporting to `progress`.
///
/// # Errors
/// [`DesignError::Trajectory`] when a horizon problem fails or the filter diverges.
pub fn navigated(d: &Design, seed: u64, progress: &Progress<'_>) -> Result<Navigated, DesignError> {
    let base = base_problem(d);
    let (c, _) = reduced_reference(d)?;
    let ten = GuidanceProblem { f_max: TRANSFER_THRUST_MULTIPLE * base.f_max, ..base };
    let fly = |flight: Flight| -> Result<NavigatedRun, DesignError> {
        match flight {
            Flight::Escape => {
                let (ctl, t_end) = escape_mpc(&base, c, MpcSettings::half_orbit())?;
                navigated_mpc_run(&base, ctl, t_end, seed, progress)
            }
            Flight::Transfer(r0) => {
                let g = GuidanceProblem { r0, ..ten };
                let s = if r0 == LEO_RADIUS_M {
                    MpcSettings::four_orbits()
                } else {
                    MpcSettings::half_orbit()
                };
                let offset = if r0 == LEO_RADIUS_M { 2 } else { 1 };
                let (ctl, t_end) = transfer_mpc(
                    &g,
                    dynamics::R_GEO,
                    TRANSFER_REFERENCE_FRACTION,
                    TRANSFER_HOLD_ORBITS,
                    s,
                )?;
                navigated_mpc_run(&g, ctl, t_end, seed.wrapping_add(offset), progress)
            }
        }
    };
    let (escape, (meo, leo)) = rayon::join(
        || fly(Flight::Escape),
        || {
            rayon::join(
                || fly(Flight::Transfer(MEO_RADIUS_M)),
                || fly(Flight::Transfer(LEO_RADIUS_M)),
            )
        },
    );
    let (escape, meo, leo) = (escape?, meo?, leo?);
    Ok(Navigated {
        assumptions: NavigationAssumptions {
            filter: "continuous-discrete EKF on thesis eq 4.34 (eqs 4.27-4.33), measurements eq 4.36 sampled each 60 s; the MPC solves on the estimate at each of its control steps and holds the thrust between them",
            ..NavigationAssumptions::new(seed)
        },
        escape_reduced_reference: escape,
        meo_to_geo: meo,
        leo_to_geo: leo,
    })
}
