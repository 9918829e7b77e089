//! Spring ejection of one stage in MuJoCo: each fuse wire released at its own time (its `connect`
//! equality deactivated), compression springs push, the stage separates from the remaining stack.
//!
//! Solver: Euler (semi-implicit) at the model's timestep (1e-4 s by default, see
//! [`crate::mjcf::EJECTION_TIMESTEP_S`]), Newton constraint solver, tolerance 1e-12; zero gravity.
//! Internal forces only, so the total linear momentum stays at its initial zero; the spring energy
//! released becomes kinetic energy (the books are reported).
//!
//! Each step after the first release is `mj_step1` (position and velocity stages: kinematics,
//! tendon lengths, contacts, energy) at time t, the read-out of that state (parry3d clearance,
//! contacts, switch gap, momentum, energy), then `mj_step2` (forces, constraints, Euler update):
//! the same arithmetic as `mj_step`, with no second `mj_forward` for the read-out. MuJoCo's own
//! geom distance is evaluated on the samples described at
//! [`EjectionResult::min_clearance_mujoco_m`].
//!
//! Before anything is released the welded stack is brought to rest in its static equilibrium
//! (springs against wires; see `settle`), as the hardware sits after launch.
//!
//! [`Span::Separation`] simulates only what needs contact physics: it starts at the first release
//! (before it nothing moves) and hands the two bodies to their torque-free flight ([`tail`]) once
//! the springs are free and nothing touches.

mod retune;
mod tail;

use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::MjtObjBase;
use nalgebra::{DMatrix, DVector};
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::shape::Cuboid;

use crate::design::StackDesign;
use crate::error::{MechanismError, check_positive, check_range};
use crate::mjcf::{EJECTION_TIMESTEP_S, EjectionLayout, ejection_mjcf, read_ejection_layout};

/// Clearance distances timed by [`EjectionResult::time_to_clear_s`], m.
pub const CLEAR_DISTANCES_M: [f64; 2] = [0.1, 1.0];

/// Both clearances are capped here when compared (MuJoCo's `mj_geomDistance` search radius), m.
pub const MUJOCO_DISTANCE_CAP_M: f64 = 2.0;

/// MuJoCo's geom distance is sampled at every step while the parry3d clearance is below this, m
/// (the stand-off and any re-contact approach lie inside it), and at every new parry3d minimum.
pub const MUJOCO_DISTANCE_NEAR_M: f64 = 0.01;

/// Farther apart, MuJoCo's geom distance is sampled every this many steps (and at the last one).
pub const MUJOCO_DISTANCE_EVERY: usize = 10;

/// How much of the span MuJoCo steps through.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Span {
    /// All of it, from t = 0 (the welded stack before the first release included).
    #[default]
    Full,
    /// From the first release (the welded stack is at rest before it) until every spring is free
    /// and nothing touches,
    /// then the torque-free flight of the two bodies to the end ([`crate::flight`]), whenever it
    /// is provably contact-free (else MuJoCo goes on). A model that is not two free bodies in
    /// empty space (gravity, actuators, damping, other joints) runs to the end in MuJoCo.
    Separation,
}

/// What to simulate.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EjectionSettings {
    /// Release time of each wire, s, in the order of [`EjectionLayout::wires`] (`wire_k_a`, ...).
    pub release_times_s: Vec<f64>,
    /// Simulated span, s (from t = 0).
    pub duration_s: f64,
    /// Keep a trajectory sample every this many steps (0: none).
    pub sample_every: usize,
    /// How much of it MuJoCo steps through.
    pub span: Span,
}

/// One sample of the trajectory (bus frame at t = 0; z is the stack axis).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TrajectorySample {
    /// Time, s.
    pub t_s: f64,
    /// Stage centre-of-mass position, m.
    pub stage_com_m: [f64; 3],
    /// Bus (remaining stack) centre-of-mass position, m.
    pub bus_com_m: [f64; 3],
    /// Stage tilt: angle between its z axis and the world z axis, rad.
    pub stage_tilt_rad: f64,
    /// parry3d distance between stage and lower-body boxes, m.
    pub clearance_m: f64,
}

/// Result of one ejection.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EjectionResult {
    /// Timestep used, s.
    pub timestep_s: f64,
    /// First and last wire release, s.
    pub release_window_s: [f64; 2],
    /// Stage centre-of-mass velocity change, m/s (world axes).
    pub stage_delta_v_m_s: [f64; 3],
    /// Bus (remaining stack) centre-of-mass velocity change, m/s.
    pub bus_delta_v_m_s: [f64; 3],
    /// Relative separation velocity along the stack axis (stage minus bus, z), m/s.
    pub separation_velocity_m_s: f64,
    /// Magnitude of the relative centre-of-mass velocity, m/s.
    pub relative_speed_m_s: f64,
    /// Stage angular velocity at the end, deg/s, per stage body axis.
    pub stage_tip_off_deg_s: [f64; 3],
    /// Bus angular velocity at the end, deg/s, per bus body axis.
    pub bus_tip_off_deg_s: [f64; 3],
    /// Time at which the clearance first exceeds each of [`CLEAR_DISTANCES_M`], s (None: not in span).
    pub time_to_clear_s: [Option<f64>; 2],
    /// Minimum parry3d clearance from the first release to the end, m.
    pub min_clearance_m: f64,
    /// Minimum MuJoCo `mj_geomDistance` clearance over its samples, m: every step while the
    /// parry3d clearance is below [`MUJOCO_DISTANCE_NEAR_M`] or at a new parry3d minimum, else
    /// every [`MUJOCO_DISTANCE_EVERY`] steps and the last step.
    pub min_clearance_mujoco_m: f64,
    /// Largest |parry3d - MuJoCo| distance over MuJoCo's samples (both capped at
    /// [`MUJOCO_DISTANCE_CAP_M`]), m.
    pub clearance_disagreement_m: f64,
    /// Whether stage and lower body touched after the first release.
    pub recontact: bool,
    /// From this time the bodies flew torque-free, not in MuJoCo, s ([`Span::Separation`]; `None`:
    /// MuJoCo ran to the end).
    pub free_flight_from_s: Option<f64>,
    /// Time at which the switch gap grew by more than the plunger travel, s.
    pub switch_close_time_s: Option<f64>,
    /// Time at which the last spring reached its free length, s.
    pub springs_free_time_s: Option<f64>,
    /// Spring energy stored at the first release, J (`sum k (L0 - L)^2 / 2` at the actual lengths).
    pub spring_energy_j: f64,
    /// Kinetic energy at the end, J (MuJoCo `mj_energyVel`).
    pub kinetic_energy_j: f64,
    /// Total energy drift after the last release, relative to the spring energy.
    pub energy_error_rel: f64,
    /// Largest |total linear momentum| over the run relative to the stage's final momentum.
    pub momentum_error_rel: f64,
    /// Stage mass, kg.
    pub stage_mass_kg: f64,
    /// Remaining stack mass (bus subtree), kg.
    pub bus_mass_kg: f64,
    /// Samples (empty unless requested).
    pub trajectory: Vec<TrajectorySample>,
}

/// A loaded ejection model, ready to run.
pub struct EjectionModel {
    model: MjModel,
    layout: EjectionLayout,
    file: String,
    /// The design it was generated from (`None` for an MJCF text).
    design: Option<StackDesign>,
}

impl std::fmt::Debug for EjectionModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EjectionModel")
            .field("file", &self.file)
            .field("layout", &self.layout)
            .finish()
    }
}

fn load(xml: &str, file: &str) -> Result<MjModel, MechanismError> {
    MjModel::from_xml_string(xml)
        .map_err(|e| MechanismError::MujocoLoad { file: file.to_string(), message: e.to_string() })
}

/// Load `xml` in MuJoCo only to see that it compiles; MuJoCo's message names `file`.
pub fn check_loads(xml: &str, file: &str) -> Result<(), MechanismError> {
    load(xml, file).map(|_| ())
}

impl EjectionModel {
    /// Generate the ejection model of `stage` (1-based) from `design` at `timestep_s` and load it.
    pub fn from_design(
        design: &StackDesign,
        stage: usize,
        timestep_s: f64,
    ) -> Result<Self, MechanismError> {
        let xml = ejection_mjcf(design, stage, timestep_s)?;
        let mut m = Self::from_mjcf(&xml, "<generated>")?;
        m.design = Some(design.clone());
        Ok(m)
    }

    /// The default-timestep model of `stage`.
    pub fn from_design_default(design: &StackDesign, stage: usize) -> Result<Self, MechanismError> {
        Self::from_design(design, stage, EJECTION_TIMESTEP_S)
    }

    /// Load an (edited) MJCF text; `file` names it in errors. Elements are found by name.
    pub fn from_mjcf(xml: &str, file: &str) -> Result<Self, MechanismError> {
        let layout = read_ejection_layout(xml, file)?;
        let model = load(xml, file)?;
        Ok(Self { model, layout, file: file.to_string(), design: None })
    }

    /// The elements found.
    pub fn layout(&self) -> &EjectionLayout {
        &self.layout
    }

    fn id(
        &self,
        kind: MjtObjBase,
        what: &'static str,
        name: &str,
    ) -> Result<usize, MechanismError> {
        self.model.name_to_id(kind, name).ok_or_else(|| MechanismError::MissingElement {
            file: self.file.clone(),
            kind: what,
            name: name.to_string(),
            why: "compiled model lookup",
        })
    }

    /// Run the ejection with `settings`.
    pub fn run(&self, settings: &EjectionSettings) -> Result<EjectionResult, MechanismError> {
        let l = &self.layout;
        if settings.release_times_s.len() != l.wires.len() {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "release_times_s (count)",
                settings.release_times_s.len() as f64,
                format!("one per wire: {}", l.wires.len()),
            )));
        }
        for (w, t) in l.wires.iter().zip(&settings.release_times_s) {
            check_range(&format!("release_times_s[{w}]"), *t, 0.0, settings.duration_s)?;
        }
        check_positive("duration_s", settings.duration_s)?;
        let m = &self.model;
        let dt = m.opt().timestep;
        let stage_name = format!("stage_{}", l.stage);
        let sb = self.id(MjtObjBase::mjOBJ_BODY, "body", &stage_name)?;
        let bb = self.id(MjtObjBase::mjOBJ_BODY, "body", "bus")?;
        let sg = self.id(MjtObjBase::mjOBJ_GEOM, "geom", &format!("{stage_name}_geom"))?;
        let lg = self.id(MjtObjBase::mjOBJ_GEOM, "geom", &format!("{}_geom", l.lower))?;
        let sw_u = self.id(MjtObjBase::mjOBJ_SITE, "site", &format!("switch_{}_upper", l.stage))?;
        let sw_l = self.id(MjtObjBase::mjOBJ_SITE, "site", &format!("switch_{}_lower", l.stage))?;
        let eqs: Vec<usize> = l
            .wires
            .iter()
            .map(|w| self.id(MjtObjBase::mjOBJ_EQUALITY, "equality", w))
            .collect::<Result<_, _>>()?;
        let tens: Vec<usize> = l
            .springs
            .iter()
            .map(|w| self.id(MjtObjBase::mjOBJ_TENDON, "tendon", w))
            .collect::<Result<_, _>>()?;
        let lower_body = m.geom_bodyid()[lg] as usize;
        let m_stage = m.body_subtreemass()[sb];
        let m_bus = m.body_subtreemass()[bb];
        let half_s = m.geom_size()[sg];
        let half_l = m.geom_size()[lg];
        let cub_s = Cuboid::new(Vector::new(half_s[0], half_s[1], half_s[2]));
        let cub_l = Cuboid::new(Vector::new(half_l[0], half_l[1], half_l[2]));
        let k: Vec<f64> = tens.iter().map(|&t| m.tendon_stiffness()[t]).collect();
        let l0: Vec<f64> = tens.iter().map(|&t| m.tendon_lengthspring()[t][0]).collect();

        let mut d = MjData::new(m);
        settle(m, &mut d);
        d.forward();
        let switch_gap0 = dist3(d.site_xpos()[sw_u], d.site_xpos()[sw_l]);
        let mut order: Vec<usize> = (0..eqs.len()).collect();
        order.sort_by(|a, b| settings.release_times_s[*a].total_cmp(&settings.release_times_s[*b]));
        let t_first = settings.release_times_s[order[0]];
        let t_last = settings.release_times_s[*order.last().unwrap_or(&0)];
        let steps_full = (settings.duration_s / dt).round() as usize;
        // The free-flight tail needs two free bodies in empty space (tail::trees).
        let spring_sites: Vec<[usize; 2]> = (0..tens.len())
            .map(|i| {
                let a = m.tendon_adr()[tens[i]] as usize;
                [m.wrap_objid()[a] as usize, m.wrap_objid()[a + 1] as usize]
            })
            .collect();
        let mut trees = match settings.span {
            Span::Full => None,
            Span::Separation => tail::trees(m, sb, m.body_rootid()[bb] as usize, eqs.len()),
        };
        // Start on the step grid of the full span, at the step of the first release.
        let skip = if trees.is_some() {
            ((t_first / dt - 0.5).ceil().max(0.0) as usize).min(steps_full)
        } else {
            0
        };
        if skip > 0 {
            d.set_time(skip as f64 * dt);
        }
        let steps = steps_full - skip;
        if let Some(t) = &mut trees {
            let sites: Vec<usize> =
                spring_sites.iter().flatten().copied().chain([sw_u, sw_l]).collect();
            tail::set_reach(&d, t, &sites);
        }
        let mut retry_at = 0usize;
        let mut free_flight_from = None;

        let spring_energy = |d: &MjData<&MjModel>| -> f64 {
            tens.iter()
                .enumerate()
                .map(|(i, &t)| {
                    let c = (l0[i] - d.ten_length()[t]).max(0.0);
                    0.5 * k[i] * c * c
                })
                .sum()
        };
        // parry3d's stage-to-lower-box distance of the state in `d`, and MuJoCo's own beside it.
        let clearance = |d: &MjData<&MjModel>| -> f64 {
            let ps = pose(d.geom_xpos()[sg], d.xquat()[sb]);
            let pl = pose(d.geom_xpos()[lg], d.xquat()[lower_body]);
            parry3d_f64::query::distance(&ps, &cub_s, &pl, &cub_l).map_or(f64::NAN, |r| r.distance)
        };
        let cross_check = |d: &mut MjData<&MjModel>, c: f64, min_mj: &mut f64, apart: &mut f64| {
            let c_mj = d.geom_distance(sg, lg, MUJOCO_DISTANCE_CAP_M, None);
            *min_mj = min_mj.min(c_mj);
            *apart =
                apart.max((c.min(MUJOCO_DISTANCE_CAP_M) - c_mj.min(MUJOCO_DISTANCE_CAP_M)).abs());
        };
        // MuJoCo computes `energy` inside the step when the model enables it; otherwise on demand.
        let energy_in_step = m.opt().enableflags & MjtEnableBit::mjENBL_ENERGY as i32 != 0;
        let mut next = 0usize;
        let mut released_any = false;
        let mut e_spring = 0.0;
        let mut v0_s = [0.0; 3];
        let mut v0_b = [0.0; 3];
        let mut min_clear = f64::INFINITY;
        let mut min_clear_mj = f64::INFINITY;
        let mut disagree: f64 = 0.0;
        let mut clear_t: [Option<f64>; 2] = [None, None];
        let mut recontact = false;
        let mut switch_t = None;
        let mut springs_free_t = None;
        let mut e_total_after_last: Option<f64> = None;
        let mut e_drift: f64 = 0.0;
        let mut p_max: f64 = 0.0;
        let mut traj =
            Vec::with_capacity(steps.checked_div(settings.sample_every).map_or(0, |n| n + 1));
        for step in 0..=steps {
            let t = d.time();
            let last = step == steps;
            // Release every wire whose time has come (before this step's dynamics: the equality
            // rows are built in the position stage).
            let mut first_release = false;
            while next < order.len() && settings.release_times_s[order[next]] <= t + 0.5 * dt {
                first_release |= !released_any;
                released_any = true;
                d.eq_active_mut()[eqs[order[next]]] = false;
                next += 1;
            }
            if !released_any {
                if !last {
                    d.step();
                }
                continue;
            }
            // Position and velocity stages of this step (kinematics, tendons, contacts, energy) at
            // the state of time t: `mj_step1`, read, then `mj_step2` (dynamics and Euler update) is
            // the same arithmetic as `mj_step` without a second `mj_forward` for the read-out.
            if last {
                d.forward();
            } else {
                d.step1();
            }
            d.subtree_vel();
            if !energy_in_step {
                d.energy_vel();
            }
            if first_release {
                // Deactivating an equality changes neither positions nor velocities.
                e_spring = spring_energy(&d);
                v0_s = d.subtree_linvel()[sb];
                v0_b = d.subtree_linvel()[bb];
            }
            if !d.qpos().iter().chain(d.qvel()).all(|v| v.is_finite()) {
                return Err(MechanismError::Diverged { time_s: t, engine: "MuJoCo" });
            }
            let c = clearance(&d);
            // MuJoCo's own distance on a subset of the steps (see `MUJOCO_DISTANCE_*`): every step
            // near contact or at a new parry minimum, otherwise every MUJOCO_DISTANCE_EVERY steps.
            if c < MUJOCO_DISTANCE_NEAR_M
                || c <= min_clear
                || (skip + step) % MUJOCO_DISTANCE_EVERY == 0
                || last
                || c.is_nan()
            {
                cross_check(&mut d, c, &mut min_clear_mj, &mut disagree);
            }
            min_clear = min_clear.min(c);
            for (j, dist) in CLEAR_DISTANCES_M.iter().enumerate() {
                if clear_t[j].is_none() && c >= *dist {
                    clear_t[j] = Some(t);
                }
            }
            if !recontact
                && d.contact().iter().any(|ct| {
                    let (g1, g2) = (ct.geom[0] as usize, ct.geom[1] as usize);
                    ct.dist <= 0.0 && ((g1 == sg && g2 == lg) || (g1 == lg && g2 == sg))
                })
            {
                recontact = true;
            }
            if switch_t.is_none()
                && dist3(d.site_xpos()[sw_u], d.site_xpos()[sw_l]) - switch_gap0
                    > l.plunger_travel_m
            {
                switch_t = Some(t);
            }
            let all_released = next == order.len();
            let e_spring_now = if all_released { spring_energy(&d) } else { f64::NAN };
            if springs_free_t.is_none() && all_released && e_spring_now == 0.0 {
                springs_free_t = Some(t);
            }
            let lin = d.subtree_linvel();
            let p = [0, 1, 2].map(|a| m_stage * lin[sb][a] + m_bus * lin[bb][a]);
            p_max = p_max.max((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt());
            if all_released {
                let e = d.energy()[1] + e_spring_now;
                match e_total_after_last {
                    None => e_total_after_last = Some(e),
                    Some(e0) => e_drift = e_drift.max((e - e0).abs()),
                }
            }
            // Hand over to the free flight once nothing pushes or touches and the bodies have
            // drawn apart by the flight's sampling guard (tail module docs).
            if let Some(tr) = trees.as_ref().filter(|_| {
                all_released
                    && e_spring_now == 0.0
                    && step >= retry_at
                    && d.contact().is_empty()
                    && !last
            }) {
                let v_rel = dist3(lin[sb], lin[m.body_rootid()[bb] as usize]);
                let rate = |b: usize| {
                    let w = body_omega(&d, b);
                    (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt()
                };
                let margin =
                    (v_rel + rate(tr[0].root) * tr[0].reach_m + rate(tr[1].root) * tr[1].reach_m)
                        * crate::flight::FLIGHT_STEP_S;
                let spring_gap = tens
                    .iter()
                    .enumerate()
                    .map(|(i, &t)| d.ten_length()[t] - l0[i])
                    .fold(f64::INFINITY, f64::min);
                if c > margin && spring_gap > margin {
                    let parts = tail::Parts {
                        trees: tr,
                        boxes: [sg, lg],
                        cuboids: [&cub_s, &cub_l],
                        springs: spring_sites
                            .iter()
                            .zip(&l0)
                            .map(|(s, l)| ([s[0], s[1]], *l))
                            .collect(),
                        switch: ([sw_u, sw_l], switch_gap0, l.plunger_travel_m),
                        found: (clear_t, switch_t),
                        sampling: (skip + step + 1, dt, settings.sample_every, skip + steps),
                    };
                    let t_end = t + (steps - step) as f64 * dt;
                    let here = sample(&d, sb, bb, c);
                    if let Some(o) = tail::fly(&mut d, &parts, t_end) {
                        free_flight_from = Some(t);
                        min_clear = min_clear.min(o.min_clearance_m);
                        clear_t = o.time_to_clear_s;
                        switch_t = o.switch_close_time_s;
                        if settings.sample_every > 0 && (skip + step) % settings.sample_every == 0 {
                            traj.push(here);
                        }
                        traj.extend(o.trajectory);
                        break;
                    }
                    retry_at = step + HANDOVER_RETRY_STEPS;
                }
            }
            if settings.sample_every > 0 && (skip + step) % settings.sample_every == 0 {
                traj.push(sample(&d, sb, bb, c));
            }
            if !last {
                d.step2();
            }
        }
        if !released_any {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "release_times_s",
                t_first,
                "at least one release within the simulated span",
            )));
        }
        if free_flight_from.is_some() {
            // The flight's end state is in `d`: read it out as the last MuJoCo step would.
            d.forward();
            d.subtree_vel();
            if !energy_in_step {
                d.energy_vel();
            }
            if !d.qpos().iter().chain(d.qvel()).all(|v| v.is_finite()) {
                return Err(MechanismError::Diverged { time_s: d.time(), engine: "free flight" });
            }
            let c = clearance(&d);
            cross_check(&mut d, c, &mut min_clear_mj, &mut disagree);
            let e = d.energy()[1] + spring_energy(&d);
            if let Some(e0) = e_total_after_last {
                e_drift = e_drift.max((e - e0).abs());
            }
            let lin = d.subtree_linvel();
            let p = [0, 1, 2].map(|a| m_stage * lin[sb][a] + m_bus * lin[bb][a]);
            p_max = p_max.max((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt());
        }
        // The last pass (MuJoCo's or the flight's) left `mj_forward` + `mj_subtreeVel` (+ energy)
        // of the final state in `d`.
        let vs = d.subtree_linvel()[sb];
        let vb = d.subtree_linvel()[bb];
        let rel: Vec<f64> = (0..3).map(|a| vs[a] - vb[a]).collect();
        let w_s = body_omega(&d, sb);
        let w_b = body_omega(&d, bb);
        let p_stage = m_stage * (vs.iter().map(|v| v * v).sum::<f64>()).sqrt();
        Ok(EjectionResult {
            timestep_s: dt,
            release_window_s: [t_first, t_last],
            stage_delta_v_m_s: [vs[0] - v0_s[0], vs[1] - v0_s[1], vs[2] - v0_s[2]],
            bus_delta_v_m_s: [vb[0] - v0_b[0], vb[1] - v0_b[1], vb[2] - v0_b[2]],
            separation_velocity_m_s: rel[2],
            relative_speed_m_s: rel.iter().map(|v| v * v).sum::<f64>().sqrt(),
            stage_tip_off_deg_s: w_s.map(f64::to_degrees),
            bus_tip_off_deg_s: w_b.map(f64::to_degrees),
            time_to_clear_s: clear_t,
            min_clearance_m: min_clear,
            min_clearance_mujoco_m: min_clear_mj,
            clearance_disagreement_m: disagree,
            recontact,
            free_flight_from_s: free_flight_from,
            switch_close_time_s: switch_t,
            springs_free_time_s: springs_free_t,
            spring_energy_j: e_spring,
            kinetic_energy_j: d.energy()[1],
            energy_error_rel: if e_spring > 0.0 { e_drift / e_spring } else { 0.0 },
            momentum_error_rel: if p_stage > 0.0 { p_max / p_stage } else { p_max },
            stage_mass_kg: m_stage,
            bus_mass_kg: m_bus,
            trajectory: traj,
        })
    }
}

/// Put the welded stack at rest in its static equilibrium (springs against wires) before
/// anything is released: Newton's method on the accelerations at rest, `qacc(q) = 0`, with the
/// Jacobian by finite differences along every degree of freedom and a least-squares step (the
/// six rigid-body motions of the whole stack change nothing and are left alone). Starting from
/// the generated pose instead, a stack whose springs or CG are not symmetric would rock, undamped,
/// about the line through its wires, and the state at release would be set by the phase of a
/// motion the hardware (with its structural damping) does not have. Returns the iterations.
fn settle(m: &MjModel, d: &mut MjData<&MjModel>) -> usize {
    let nv = m.nv() as usize;
    d.qvel_mut().fill(0.0);
    let mut q = d.qpos().to_vec();
    let acc = |d: &mut MjData<&MjModel>, q: &[f64]| -> DVector<f64> {
        d.qpos_mut().copy_from_slice(q);
        d.forward();
        DVector::from_column_slice(d.qacc())
    };
    let mut a = acc(d, &q);
    let start = a.norm();
    let mut iterations = 0;
    while iterations < SETTLE_MAX_ITERATIONS && a.norm() > SETTLE_TOLERANCE * start {
        let mut jac = DMatrix::zeros(nv, nv);
        let mut e = vec![0.0; nv];
        for j in 0..nv {
            let mut qj = q.clone();
            e[j] = 1.0;
            m.integrate_pos(&mut qj, &e, SETTLE_PROBE);
            e[j] = 0.0;
            jac.set_column(j, &((acc(d, &qj) - &a) / SETTLE_PROBE));
        }
        let svd = jac.svd(true, true);
        let floor = svd.singular_values.max() * 1e-9;
        let Ok(step) = svd.solve(&(-&a), floor) else { break };
        m.integrate_pos(&mut q, step.as_slice(), 1.0);
        a = acc(d, &q);
        iterations += 1;
    }
    d.qpos_mut().copy_from_slice(&q);
    d.qvel_mut().fill(0.0);
    d.set_time(0.0);
    iterations
}

/// Equilibrium when the accelerations at rest are below this fraction of those of the generated
/// pose (where the springs push on wires that have not yet taken the load). Newton reaches it
/// in two or three iterations on the default stack with tolerances (the finite differences and MuJoCo's
/// solver floor it near 1e-9). The full span, which steps the welded stack for 0.2 s before the
/// release, then agrees with the separation span to round-off (`mechanism/tests/span.rs`).
const SETTLE_TOLERANCE: f64 = 1e-8;

/// At most this many Newton iterations.
const SETTLE_MAX_ITERATIONS: usize = 6;

/// Finite-difference probe of the Jacobian, m or rad per degree of freedom.
const SETTLE_PROBE: f64 = 1e-8;

/// After a failed hand-over to the free flight, MuJoCo steps this many times before the next try.
const HANDOVER_RETRY_STEPS: usize = 50;

/// The trajectory sample of the state in `d` (stage body `sb`, stack root `bb`, clearance `c`).
fn sample(d: &MjData<&MjModel>, sb: usize, bb: usize, c: f64) -> TrajectorySample {
    let zs = quat_z_axis(d.xquat()[sb]);
    TrajectorySample {
        t_s: d.time(),
        stage_com_m: d.xipos()[sb],
        bus_com_m: d.subtree_com()[bb],
        stage_tilt_rad: zs[2].clamp(-1.0, 1.0).acos(),
        clearance_m: c,
    }
}

/// Angular velocity of a free body in its own axes, rad/s (free-joint `qvel[3..6]`).
fn body_omega(d: &MjData<&MjModel>, body: usize) -> [f64; 3] {
    let m = d.model();
    let jnt = m.body_jntadr()[body];
    if jnt < 0 {
        return [0.0; 3];
    }
    let dof = m.jnt_dofadr()[jnt as usize] as usize;
    let q = d.qvel();
    [q[dof + 3], q[dof + 4], q[dof + 5]]
}

fn dist3(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// parry pose of a box geom from its MuJoCo position and its body's quaternion `[w, x, y, z]`.
fn pose(p: [f64; 3], q: [f64; 4]) -> Pose {
    Pose::from_parts(
        Vector::new(p[0], p[1], p[2]),
        Rotation::from_xyzw(q[1], q[2], q[3], q[0]).normalize(),
    )
}

/// Third column of the rotation of quaternion `[w, x, y, z]`: the body z axis in world axes.
fn quat_z_axis(q: [f64; 4]) -> [f64; 3] {
    let [w, x, y, z] = q;
    [2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y)]
}
