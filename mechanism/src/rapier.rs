//! The spring ejection of [`crate::eject`] rebuilt in a second rigid-body engine, rapier3d-f64, as
//! an independent cross-check of the MuJoCo numbers (issue 7, "rapier3d cross-check").
//!
//! The model is built from the same [`StackDesign`] (not from the MJCF), with the geometry of
//! [`crate::mjcf::ejection_mjcf`]:
//! - two free rigid bodies: `stage_k` (frame at its centre of mass, box collider offset by the CG
//!   offset) and the remaining stack (bus + `stage_{k+1}..stage_N` as one body, frame at their
//!   common centre of mass, composite mass and inertia by the parallel-axis theorem,
//!   `I = sum (I_i + m_i (|r_i|^2 E - r_i r_i^T))`, assembled by parry's `MassProperties` sum);
//! - each fuse wire a spherical impulse joint at the wire anchor (the point of the stage's bottom
//!   face above the mechanism), removed from the world at the wire's release time: the analogue
//!   of MuJoCo's `connect` equality (three translational constraints at a point);
//! - each compression spring a force computed outside rapier at every step from the current poses:
//!   `F = k (L0 - L)` along the spring axis while `L < L0`, zero beyond the free length (the
//!   spring loses contact), applied with `add_force_at_point` equal and opposite at the spring's
//!   seat on the lower body and its contact point on the stage's bottom face (forces reset first);
//! - zero gravity, contact between the stage box and the box beneath it (re-contact detection).
//!
//! Integration: rapier's symplectic (semi-implicit) Euler, `v' = v + h F(x) / m`, `x' = x + h v'`,
//! with the spring force evaluated once per step from the poses at its start, exactly MuJoCo's
//! Euler at the same timestep: [`RAPIER_TIMESTEP_S`] = 1e-4 s (the spring mode
//! `sqrt(sum k / mu)` ~ 100 rad/s has ~600 steps per period). Solver settings ([`RapierSolver`]):
//! one substep per step (`num_solver_iterations = 1`) and 8 Gauss-Seidel iterations for the joints
//! (`num_internal_pgs_iterations`), joint warm-starting on, bodies never sleep, CCD off (relative
//! speeds < 1 m/s against a 1 mm stand-off and 20 mm boxes), rapier's default joint softness
//! (1e6 Hz, damping ratio 1: the wires are practically rigid, where MuJoCo's `connect` equalities
//! are soft with a 5e-4 s time constant).
//!
//! Why one substep: rapier's substeps re-apply the user force (held over the step) in every
//! substep and move the bodies in between, so with `n` substeps a step is
//! `x' = x + h v + h^2 a (n + 1) / (2 n)` instead of `x + h v'` (`h^2 a`). For a spring
//! (`a = -w^2 x`) that map's determinant is `1 + h^2 w^2 (n - 1) / (2 n)`: not symplectic, the
//! energy grows each step. Measured with `n = 4`: +0.58 % kinetic energy after the push and
//! +0.29 % separation velocity against MuJoCo and against `sqrt(2 E / mu)` (tests/rapier.rs);
//! with `n = 1` the two engines agree to 1e-5. The joints' accuracy comes from the Gauss-Seidel
//! iterations instead: with 1 the wire anchors drift 2e-7 m while held and a symmetric release
//! tips the stage at 0.015 deg/s (Gauss-Seidel solves wire a before wire b); with 8 the drift is
//! 2e-12 m (6.5e-10 m for the wire still holding during a 2 ms skew) and the tip-off 1e-6 deg/s.

use parry3d_f64::shape::Cuboid;
use rapier3d_f64::prelude::*;

use crate::design::StackDesign;
use crate::eject::{CLEAR_DISTANCES_M, EjectionResult, EjectionSettings};
use crate::error::{MechanismError, check_positive, check_range};

/// Default rapier timestep, s (the MuJoCo model's [`crate::mjcf::EJECTION_TIMESTEP_S`]).
pub const RAPIER_TIMESTEP_S: f64 = 1e-4;

/// rapier solver settings (see the module documentation for the choice).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RapierSolver {
    /// Substeps per step (rapier's `num_solver_iterations`); 1 keeps the step symplectic.
    pub substeps: usize,
    /// Gauss-Seidel iterations per substep (rapier's `num_internal_pgs_iterations`).
    pub pgs_iterations: usize,
}

impl Default for RapierSolver {
    fn default() -> Self {
        Self { substeps: 1, pgs_iterations: 8 }
    }
}

/// Result of one rapier ejection (the MuJoCo result's fields that both engines can produce).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RapierResult {
    /// Timestep used, s.
    pub timestep_s: f64,
    /// Solver settings used.
    pub solver: RapierSolver,
    /// First and last wire release, s.
    pub release_window_s: [f64; 2],
    /// Stage centre-of-mass velocity change, m/s (world axes).
    pub stage_delta_v_m_s: [f64; 3],
    /// Remaining-stack centre-of-mass velocity change, m/s.
    pub bus_delta_v_m_s: [f64; 3],
    /// Relative separation velocity along the stack axis (stage minus bus, z), m/s.
    pub separation_velocity_m_s: f64,
    /// Magnitude of the relative centre-of-mass velocity, m/s.
    pub relative_speed_m_s: f64,
    /// Stage angular velocity at the end, deg/s, per stage body axis.
    pub stage_tip_off_deg_s: [f64; 3],
    /// Remaining-stack angular velocity at the end, deg/s, per bus body axis.
    pub bus_tip_off_deg_s: [f64; 3],
    /// Time at which the parry3d clearance first exceeds each of [`CLEAR_DISTANCES_M`], s.
    pub time_to_clear_s: [Option<f64>; 2],
    /// Minimum parry3d clearance between the boxes from the first release to the end, m.
    pub min_clearance_m: f64,
    /// Whether rapier reported a touching contact (distance <= 0) after the first release.
    pub recontact: bool,
    /// Time at which the switch gap grew by more than the plunger travel, s.
    pub switch_close_time_s: Option<f64>,
    /// Time at which the last spring reached its free length, s.
    pub springs_free_time_s: Option<f64>,
    /// Largest wire-anchor separation while held (joint compliance and solver drift), m.
    pub wire_drift_m: f64,
    /// Spring energy stored at the first release, J (`sum k (L0 - L)^2 / 2`, actual lengths).
    pub spring_energy_j: f64,
    /// Kinetic energy at the end, J.
    pub kinetic_energy_j: f64,
    /// Total energy drift after the last release, relative to the spring energy.
    pub energy_error_rel: f64,
    /// Largest |total linear momentum| over the run relative to the stage's final momentum.
    pub momentum_error_rel: f64,
    /// Stage mass, kg.
    pub stage_mass_kg: f64,
    /// Remaining stack mass, kg.
    pub bus_mass_kg: f64,
}

/// The rapier ejection model of one interface.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RapierEjection {
    design: StackDesign,
    stage: usize,
    timestep_s: f64,
    solver: RapierSolver,
}

/// A point fixed in a body: local coordinates (body frame).
#[derive(Debug, Clone, Copy)]
struct Attach {
    stage_local: Vector,
    bus_local: Vector,
}

impl RapierEjection {
    /// The model of `stage` (1-based) of `design`, at `timestep_s` with `solver` settings.
    pub fn new(
        design: &StackDesign,
        stage: usize,
        timestep_s: f64,
        solver: RapierSolver,
    ) -> Result<Self, MechanismError> {
        design.validate()?;
        check_range("ejected_stage", stage as f64, 1.0, design.stage_count() as f64)?;
        check_range("timestep_s", timestep_s, 1e-7, 1e-3)?;
        check_range("solver.substeps", solver.substeps as f64, 1.0, 64.0)?;
        check_range("solver.pgs_iterations", solver.pgs_iterations as f64, 1.0, 1000.0)?;
        Ok(Self { design: design.clone(), stage, timestep_s, solver })
    }

    /// The default model ([`RAPIER_TIMESTEP_S`], [`RapierSolver::default`]).
    pub fn from_design_default(design: &StackDesign, stage: usize) -> Result<Self, MechanismError> {
        Self::new(design, stage, RAPIER_TIMESTEP_S, RapierSolver::default())
    }

    /// Run the ejection; `settings.release_times_s` in the order of the interface's wires
    /// (`wire_k_a`, `wire_k_b`, ..., as in MuJoCo). `sample_every` is ignored (no trajectory).
    pub fn run(&self, settings: &EjectionSettings) -> Result<RapierResult, MechanismError> {
        let d = &self.design;
        let k = self.stage;
        let n_st = d.stage_count();
        let it = &d.interface;
        if settings.release_times_s.len() != it.wire_positions_m.len() {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "release_times_s (count)",
                settings.release_times_s.len() as f64,
                format!("one per wire: {}", it.wire_positions_m.len()),
            )));
        }
        check_positive("duration_s", settings.duration_s)?;
        for (j, t) in settings.release_times_s.iter().enumerate() {
            check_range(&format!("release_times_s[{j}]"), *t, 0.0, settings.duration_s)?;
        }
        let dt = self.timestep_s;

        // Geometry in the frame of the design (bus box centre at the origin, z the stack axis).
        let st = &d.stages[k - 1];
        let cg = Vector::from_array(st.cg_offset_m);
        let stage_com = cg + Vector::new(0.0, 0.0, d.stage_center_z_m(k));
        let bottom = d.stage_bottom_z_m(k);
        let lower_top = bottom - it.standoff_m;
        // Remaining stack: the bus box and the held stages, each a body part with its own CG.
        let mut parts = vec![(
            d.bus.mass_kg,
            Vector::from_array(d.bus.cg_offset_m),
            Vector::from_array(d.bus.inertia_kg_m2),
        )];
        for i in k + 1..=n_st {
            let s = &d.stages[i - 1];
            parts.push((
                s.mass_kg,
                Vector::from_array(s.cg_offset_m) + Vector::new(0.0, 0.0, d.stage_center_z_m(i)),
                Vector::from_array(s.inertia_kg_m2),
            ));
        }
        let m_bus: f64 = parts.iter().map(|p| p.0).sum();
        let bus_com = parts.iter().fold(Vector::ZERO, |a, p| a + p.1 * p.0) / m_bus;
        let bus_mprops: MassProperties =
            parts.iter().map(|(m, c, i)| MassProperties::new(*c - bus_com, *m, *i)).sum();
        let (lower_half, lower_center) = if k >= n_st {
            (d.bus.size_m.map(|c| c / 2.0), Vector::ZERO)
        } else {
            (d.stages[k].size_m.map(|c| c / 2.0), Vector::new(0.0, 0.0, d.stage_center_z_m(k + 1)))
        };
        let attach = |stage_pt: Vector, bus_pt: Vector| Attach {
            stage_local: stage_pt - stage_com,
            bus_local: bus_pt - bus_com,
        };
        let wires: Vec<Attach> = it
            .wire_positions_m
            .iter()
            .map(|p| {
                let a = Vector::new(p[0], p[1], bottom);
                attach(a, a)
            })
            .collect();
        let springs: Vec<(Attach, f64, f64)> = it
            .springs
            .iter()
            .map(|sp| {
                let seat = sp.free_length_m - sp.preload_compression_m - it.standoff_m;
                let up = Vector::new(sp.position_m[0], sp.position_m[1], bottom);
                let low = Vector::new(sp.position_m[0], sp.position_m[1], lower_top - seat);
                (attach(up, low), sp.stiffness_n_per_m, sp.free_length_m)
            })
            .collect();
        let sw = it.switch_position_m;
        let switch =
            attach(Vector::new(sw[0], sw[1], bottom), Vector::new(sw[0], sw[1], lower_top));

        // The rapier world.
        let mut w = PhysicsWorld::new();
        w.gravity = Vector::ZERO;
        let ip = &mut w.integration_parameters;
        ip.dt = dt;
        ip.num_solver_iterations = self.solver.substeps;
        ip.num_internal_pgs_iterations = self.solver.pgs_iterations;
        ip.warmstart_joints = true;

        ip.max_ccd_substeps = 0;
        let body = |pos: Vector, mprops: MassProperties| {
            RigidBodyBuilder::dynamic()
                .translation(pos)
                .additional_mass_properties(mprops)
                .can_sleep(false)
                .ccd_enabled(false)
                .linear_damping(0.0)
                .angular_damping(0.0)
                .gyroscopic_forces_enabled(true)
        };
        let box_collider = |half: [f64; 3], offset: Vector| {
            ColliderBuilder::cuboid(half[0], half[1], half[2])
                .translation(offset)
                .density(0.0)
                .friction(0.3)
                .restitution(0.0)
        };
        let stage_half = st.size_m.map(|c| c / 2.0);
        let (hs, cs) = w.insert(
            body(stage_com, MassProperties::new(Vector::ZERO, st.mass_kg, st.inertia_kg_m2.into())),
            box_collider(stage_half, -cg),
        );
        let (hb, cb) =
            w.insert(body(bus_com, bus_mprops), box_collider(lower_half, lower_center - bus_com));
        let mut joints: Vec<Option<ImpulseJointHandle>> = wires
            .iter()
            .map(|a| {
                let j = SphericalJointBuilder::new()
                    .local_anchor1(a.stage_local)
                    .local_anchor2(a.bus_local)
                    .contacts_enabled(true);
                Some(w.insert_impulse_joint(hs, hb, j))
            })
            .collect();
        for h in [hs, hb] {
            w.bodies[h].recompute_mass_properties_from_colliders(&w.colliders);
        }
        let m_stage = w.bodies[hs].mass();
        let m_bus_r = w.bodies[hb].mass();
        let cub_s = Cuboid::new(Vector::from_array(stage_half));
        let cub_l = Cuboid::new(Vector::from_array(lower_half));

        let world_pts = |w: &PhysicsWorld, a: &Attach| -> (Vector, Vector) {
            (
                w.bodies[hs].position().transform_point(a.stage_local),
                w.bodies[hb].position().transform_point(a.bus_local),
            )
        };
        let spring_energy = |w: &PhysicsWorld| -> f64 {
            springs
                .iter()
                .map(|(a, kk, l0)| {
                    let (u, l) = world_pts(w, a);
                    let c = (l0 - (u - l).length()).max(0.0);
                    0.5 * kk * c * c
                })
                .sum()
        };
        let kinetic =
            |w: &PhysicsWorld| w.bodies[hs].kinetic_energy() + w.bodies[hb].kinetic_energy();
        let switch_gap0 = {
            let (u, l) = world_pts(&w, &switch);
            (u - l).length()
        };

        let mut order: Vec<usize> = (0..wires.len()).collect();
        order.sort_by(|a, b| settings.release_times_s[*a].total_cmp(&settings.release_times_s[*b]));
        let t_first = settings.release_times_s[order[0]];
        let t_last = settings.release_times_s[*order.last().unwrap_or(&0)];
        let steps = (settings.duration_s / dt).round() as usize;
        let mut next = 0usize;
        let mut released_any = false;
        let mut e_spring = 0.0;
        let mut v0_s = Vector::ZERO;
        let mut v0_b = Vector::ZERO;
        let mut min_clear = f64::INFINITY;
        let mut clear_t: [Option<f64>; 2] = [None, None];
        let mut recontact = false;
        let mut switch_t = None;
        let mut springs_free_t = None;
        let mut e_total_after_last: Option<f64> = None;
        let mut e_drift: f64 = 0.0;
        let mut p_max: f64 = 0.0;
        let mut wire_drift: f64 = 0.0;
        for step in 0..=steps {
            let t = step as f64 * dt;
            for (j, h) in joints.iter().enumerate() {
                if h.is_some() {
                    let (u, l) = world_pts(&w, &wires[j]);
                    wire_drift = wire_drift.max((u - l).length());
                }
            }
            // Release every wire whose time has come (before this step's dynamics).
            while next < order.len() && settings.release_times_s[order[next]] <= t + 0.5 * dt {
                if !released_any {
                    e_spring = spring_energy(&w);
                    v0_s = w.bodies[hs].linvel();
                    v0_b = w.bodies[hb].linvel();
                    released_any = true;
                }
                if let Some(h) = joints[order[next]].take() {
                    w.remove_impulse_joint(h);
                }
                next += 1;
            }
            if released_any {
                let (bs, bb) = (&w.bodies[hs], &w.bodies[hb]);
                let finite = [bs.translation(), bb.translation(), bs.linvel(), bb.linvel()]
                    .iter()
                    .chain(&[bs.angvel(), bb.angvel()])
                    .all(|v| v.is_finite());
                if !finite {
                    return Err(MechanismError::Diverged { time_s: t, engine: "rapier" });
                }
                let ps = *w.colliders[cs].position();
                let pl = *w.colliders[cb].position();
                let c = parry3d_f64::query::distance(&ps, &cub_s, &pl, &cub_l)
                    .map(|r| r.distance)
                    .unwrap_or(f64::NAN);
                min_clear = min_clear.min(c);
                for (j, dist) in CLEAR_DISTANCES_M.iter().enumerate() {
                    if clear_t[j].is_none() && c >= *dist {
                        clear_t[j] = Some(t);
                    }
                }
                if let Some(pair) = w.contact_pair(cs, cb)
                    && pair.manifolds().iter().any(|m| m.points.iter().any(|p| p.dist <= 0.0))
                {
                    recontact = true;
                }
                if switch_t.is_none() {
                    let (u, l) = world_pts(&w, &switch);
                    if (u - l).length() - switch_gap0 > it.plunger_travel_m {
                        switch_t = Some(t);
                    }
                }
                let es = spring_energy(&w);
                if springs_free_t.is_none() && next == order.len() && es == 0.0 {
                    springs_free_t = Some(t);
                }
                let p = bs.linvel() * m_stage + bb.linvel() * m_bus_r;
                p_max = p_max.max(p.length());
                if next == order.len() {
                    let e = kinetic(&w) + es;
                    match e_total_after_last {
                        None => e_total_after_last = Some(e),
                        Some(e0) => e_drift = e_drift.max((e - e0).abs()),
                    }
                }
            }
            if step < steps {
                // Compression-only springs: k (L0 - L) along the axis while L < L0.
                let mut forces = Vec::with_capacity(springs.len());
                for (a, kk, l0) in &springs {
                    let (u, l) = world_pts(&w, a);
                    let axis = u - l;
                    let len = axis.length();
                    if len < *l0 && len > 0.0 {
                        forces.push((axis * (kk * (l0 - len) / len), u, l));
                    }
                }
                for h in [hs, hb] {
                    // Both: `add_force_at_point` accumulates a force and a torque.
                    w.bodies[h].reset_forces(false);
                    w.bodies[h].reset_torques(false);
                }
                for (f, u, l) in forces {
                    w.bodies[hs].add_force_at_point(f, u, true);
                    w.bodies[hb].add_force_at_point(-f, l, true);
                }
                w.step();
            }
        }
        if !released_any {
            return Err(MechanismError::OutOfRange(units::OutOfRange::new(
                "release_times_s",
                t_first,
                "at least one release within the simulated span",
            )));
        }
        let (bs, bb) = (&w.bodies[hs], &w.bodies[hb]);
        let vs = bs.linvel();
        let vb = bb.linvel();
        let rel = vs - vb;
        // Angular velocity in body axes: R^T omega.
        let ws = bs.rotation().inverse() * bs.angvel();
        let wb = bb.rotation().inverse() * bb.angvel();
        let p_stage = m_stage * vs.length();
        Ok(RapierResult {
            timestep_s: dt,
            solver: self.solver,
            release_window_s: [t_first, t_last],
            stage_delta_v_m_s: (vs - v0_s).to_array(),
            bus_delta_v_m_s: (vb - v0_b).to_array(),
            separation_velocity_m_s: rel.z,
            relative_speed_m_s: rel.length(),
            stage_tip_off_deg_s: ws.to_array().map(f64::to_degrees),
            bus_tip_off_deg_s: wb.to_array().map(f64::to_degrees),
            time_to_clear_s: clear_t,
            min_clearance_m: min_clear,
            recontact,
            switch_close_time_s: switch_t,
            springs_free_time_s: springs_free_t,
            wire_drift_m: wire_drift,
            spring_energy_j: e_spring,
            kinetic_energy_j: kinetic(&w),
            energy_error_rel: if e_spring > 0.0 { e_drift / e_spring } else { 0.0 },
            momentum_error_rel: if p_stage > 0.0 { p_max / p_stage } else { p_max },
            stage_mass_kg: m_stage,
            bus_mass_kg: m_bus_r,
        })
    }
}

/// Tip-off rates below this are "zero" for the relative comparison, deg/s.
pub const TIP_OFF_FLOOR_DEG_S: f64 = 1e-6;

/// Agreement required of the separation velocity, relative (issue 7: 1 %).
pub const SEPARATION_TOLERANCE_REL: f64 = 0.01;

/// Agreement required of the tip-off rate, relative (issue 7: 5 %).
pub const TIP_OFF_TOLERANCE_REL: f64 = 0.05;

/// Absolute tip-off agreement that also counts, as a fraction of the tip-off limit the design is
/// judged against: a symmetric release has zero tip-off in MuJoCo and 1e-6 to 3e-3 deg/s in
/// rapier (Gauss-Seidel joint order, more so with many mechanisms), where 5 % of zero means
/// nothing; two engines that differ by 1 % of the limit give the same verdict on it.
pub const TIP_OFF_TOLERANCE_OF_LIMIT: f64 = 0.01;

/// MuJoCo and rapier side by side, with relative differences (rapier / MuJoCo - 1).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CrossCheck {
    /// Separation velocity, m/s: `[MuJoCo, rapier]`.
    pub separation_velocity_m_s: [f64; 2],
    /// `v_rapier / v_mujoco - 1`.
    pub separation_velocity_rel_diff: f64,
    /// Relative speed, m/s: `[MuJoCo, rapier]`.
    pub relative_speed_m_s: [f64; 2],
    /// Stage tip-off rate magnitude `|omega|`, deg/s: `[MuJoCo, rapier]`.
    pub tip_off_deg_s: [f64; 2],
    /// Stage tip-off per body axis, deg/s: `[MuJoCo, rapier]`.
    pub stage_tip_off_axes_deg_s: [[f64; 3]; 2],
    /// `|omega_rapier| / |omega_mujoco| - 1`; None when the MuJoCo rate is below
    /// [`TIP_OFF_FLOOR_DEG_S`] (symmetric release: compare [`Self::tip_off_abs_diff_deg_s`]).
    pub tip_off_rel_diff: Option<f64>,
    /// Largest per-axis |omega_rapier - omega_mujoco|, deg/s.
    pub tip_off_abs_diff_deg_s: f64,
    /// Stage Delta-v along z, m/s: `[MuJoCo, rapier]`.
    pub stage_delta_v_z_m_s: [f64; 2],
    /// Bus Delta-v along z, m/s: `[MuJoCo, rapier]`.
    pub bus_delta_v_z_m_s: [f64; 2],
    /// Spring energy at the first release, J: `[MuJoCo, rapier]`.
    pub spring_energy_j: [f64; 2],
    /// Kinetic energy at the end, J: `[MuJoCo, rapier]`.
    pub kinetic_energy_j: [f64; 2],
    /// Momentum error, relative: `[MuJoCo, rapier]`.
    pub momentum_error_rel: [f64; 2],
    /// Energy drift after the last release, relative: `[MuJoCo, rapier]`.
    pub energy_error_rel: [f64; 2],
    /// Re-contact: `[MuJoCo, rapier]`.
    pub recontact: [bool; 2],
}

impl CrossCheck {
    /// Separation velocities within [`SEPARATION_TOLERANCE_REL`].
    pub fn separation_agrees(&self) -> bool {
        self.separation_velocity_rel_diff.abs() <= SEPARATION_TOLERANCE_REL
    }

    /// Tip-off rates within [`TIP_OFF_TOLERANCE_REL`] (magnitude), or every axis within
    /// [`tip_off_tolerance_abs_deg_s`] of the tip-off limit `limit_deg_s`.
    pub fn tip_off_agrees(&self, limit_deg_s: f64) -> bool {
        self.tip_off_rel_diff.is_some_and(|r| r.abs() <= TIP_OFF_TOLERANCE_REL)
            || self.tip_off_abs_diff_deg_s <= tip_off_tolerance_abs_deg_s(limit_deg_s)
    }
}

/// The absolute tip-off tolerance for a design judged against a tip-off limit of `limit_deg_s`:
/// [`TIP_OFF_TOLERANCE_OF_LIMIT`] of it, deg/s.
pub fn tip_off_tolerance_abs_deg_s(limit_deg_s: f64) -> f64 {
    TIP_OFF_TOLERANCE_OF_LIMIT * limit_deg_s
}

fn norm3(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// Compare a MuJoCo result with a rapier result of the same scenario.
pub fn compare(mj: &EjectionResult, ra: &RapierResult) -> CrossCheck {
    let w_mj = norm3(mj.stage_tip_off_deg_s);
    let w_ra = norm3(ra.stage_tip_off_deg_s);
    let abs_diff = (0..3)
        .map(|a| (mj.stage_tip_off_deg_s[a] - ra.stage_tip_off_deg_s[a]).abs())
        .fold(0.0, f64::max);
    CrossCheck {
        separation_velocity_m_s: [mj.separation_velocity_m_s, ra.separation_velocity_m_s],
        separation_velocity_rel_diff: ra.separation_velocity_m_s / mj.separation_velocity_m_s - 1.0,
        relative_speed_m_s: [mj.relative_speed_m_s, ra.relative_speed_m_s],
        tip_off_deg_s: [w_mj, w_ra],
        stage_tip_off_axes_deg_s: [mj.stage_tip_off_deg_s, ra.stage_tip_off_deg_s],
        tip_off_rel_diff: (w_mj >= TIP_OFF_FLOOR_DEG_S).then(|| w_ra / w_mj - 1.0),
        tip_off_abs_diff_deg_s: abs_diff,
        stage_delta_v_z_m_s: [mj.stage_delta_v_m_s[2], ra.stage_delta_v_m_s[2]],
        bus_delta_v_z_m_s: [mj.bus_delta_v_m_s[2], ra.bus_delta_v_m_s[2]],
        spring_energy_j: [mj.spring_energy_j, ra.spring_energy_j],
        kinetic_energy_j: [mj.kinetic_energy_j, ra.kinetic_energy_j],
        momentum_error_rel: [mj.momentum_error_rel, ra.momentum_error_rel],
        energy_error_rel: [mj.energy_error_rel, ra.energy_error_rel],
        recontact: [mj.recontact, ra.recontact],
    }
}
