//! The ejection's free-flight tail ([`super::Span::Separation`]): once every wire is released,
//! every spring is past its free length and nothing touches, the stage and the remaining stack
//! are two free rigid bodies in empty space, and their flight to the end of the span is
//! [`crate::flight`]'s torque-free motion, not thousands of MuJoCo steps.
//!
//! The hand-over is checked, not assumed: every distance that could bring a force back (the
//! stage-to-stack box distance, every other pair of their geoms by bounding spheres or boxes,
//! every spring's length over its free length) is evaluated on the flight every
//! [`FLIGHT_STEP_S`], and no point of either body moves faster than `v_max = |v_rel| +
//! w_max,stage r_stage + w_max,stack r_stack` (`w_max` from the constant rotational energy, `r`
//! the body's reach from its centre of mass), so a distance larger than `v_max h / 2` at every
//! sample stays positive in between (and a pair `D` apart is not looked at again for
//! `(D - v_max h / 2) / v_max`). When one is not, the flight is refused and MuJoCo goes on.

use mujoco_rs::prelude::*;
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use parry3d_f64::shape::Cuboid;

use super::{TrajectorySample, quat_z_axis};
use crate::flight::{FLIGHT_STEP_S, Flight, FlightPose, FreeBody};

/// Golden-section and bisection iterations of the minimum and crossing times (interval
/// `FLIGHT_STEP_S * 0.618^60`, far below a microsecond).
const REFINE_ITERATIONS: usize = 60;

/// One free rigid tree of the model: a root body with a free joint and the bodies welded to it.
#[derive(Debug, Clone)]
pub(super) struct Tree {
    /// Root body.
    pub root: usize,
    /// First qpos address of its free joint.
    pub qpos: usize,
    /// First dof address of its free joint.
    pub dof: usize,
    /// Its geoms.
    pub geoms: Vec<usize>,
    /// Its farthest reach from its centre of mass (geoms' bounding spheres, the sites), m.
    pub reach_m: f64,
}

/// Whether the model is what the tail assumes: exactly two free joints, on the roots of the
/// stage's and the stack's trees, nothing else that moves or acts (no actuators, gravity, medium,
/// damping, friction loss or armature), only released wire equalities and two-site spring tendons.
pub(super) fn trees(m: &MjModel, stage: usize, stack: usize, n_wires: usize) -> Option<[Tree; 2]> {
    let o = m.opt();
    let still = o.gravity.iter().chain([&o.density, &o.viscosity]).all(|v| *v == 0.0);
    let inert = m.dof_damping().iter().chain(m.dof_armature()).chain(m.dof_frictionloss());
    let passive = m.tendon_damping().iter().chain(m.tendon_frictionloss());
    let two_site = (0..m.ntendon() as usize).all(|t| {
        let (a, n) = (m.tendon_adr()[t] as usize, m.tendon_num()[t]);
        n == 2 && (a..a + 2).all(|w| m.wrap_type()[w] == MjtWrap::mjWRAP_SITE)
    });
    if !still
        || m.nu() != 0
        || m.njnt() != 2
        || m.neq() as usize != n_wires
        || !two_site
        || inert.chain(passive).any(|v| *v != 0.0)
    {
        return None;
    }
    let tree = |root: usize| -> Option<Tree> {
        let j = (0..2).find(|&j| m.jnt_bodyid()[j] as usize == root)?;
        if m.jnt_type()[j] != MjtJoint::mjJNT_FREE || m.body_rootid()[root] as usize != root {
            return None;
        }
        let of_tree = |b: i32| m.body_rootid()[b as usize] as usize == root;
        Some(Tree {
            root,
            qpos: m.jnt_qposadr()[j] as usize,
            dof: m.jnt_dofadr()[j] as usize,
            geoms: (0..m.ngeom() as usize).filter(|&g| of_tree(m.geom_bodyid()[g])).collect(),
            reach_m: 0.0,
        })
    };
    let t = [tree(stage)?, tree(stack)?];
    // Nothing fixed in the world (a geom there could be hit in flight unseen).
    (t[0].geoms.len() + t[1].geoms.len() == m.ngeom() as usize).then_some(t)
}

/// Set each tree's reach from the state in `d` (after a forward pass): the largest distance from
/// the tree's centre of mass to a point of its geoms' bounding spheres or to one of `sites`.
pub(super) fn set_reach(d: &MjData<&MjModel>, trees: &mut [Tree; 2], sites: &[usize]) {
    let m = d.model();
    for tr in trees.iter_mut() {
        let c = v3(d.subtree_com()[tr.root]);
        let geoms =
            tr.geoms.iter().map(|&g| (v3(d.geom_xpos()[g]) - c).norm() + m.geom_rbound()[g]);
        let own = sites
            .iter()
            .filter(|&&s| m.body_rootid()[m.site_bodyid()[s] as usize] as usize == tr.root)
            .map(|&s| (v3(d.site_xpos()[s]) - c).norm());
        tr.reach_m = geoms.chain(own).fold(0.0, f64::max);
    }
}

/// A geom, site or body origin fixed in a tree: offset from the tree's centre of mass and attitude
/// relative to the root's, root body axes.
#[derive(Debug, Clone, Copy)]
struct Fixed {
    offset: Vector3<f64>,
    attitude: UnitQuaternion<f64>,
}

impl Fixed {
    fn world(&self, p: &FlightPose) -> (Vector3<f64>, UnitQuaternion<f64>) {
        (p.point(&self.offset), p.attitude * self.attitude)
    }
}

/// A [`Fixed`] object and the tree (0 stage, 1 stack) it is fixed in.
type Placed = (usize, Fixed);

/// What the ejection needs of the two bodies.
pub(super) struct Parts<'a> {
    /// The two trees (stage, stack).
    pub trees: &'a [Tree; 2],
    /// Stage box geom and the stack geom beneath it (their distance is the clearance).
    pub boxes: [usize; 2],
    /// Half sizes of those boxes.
    pub cuboids: [&'a Cuboid; 2],
    /// Spring end sites (stack end, stage end) and free lengths, m.
    pub springs: Vec<([usize; 2], f64)>,
    /// Switch sites (stage end, stack end), the gap at t = 0 and the plunger travel, m.
    pub switch: ([usize; 2], f64, f64),
    /// Read-out times of [`super::CLEAR_DISTANCES_M`] and the switch already found.
    pub found: ([Option<f64>; 2], Option<f64>),
    /// Trajectory sampling: first step index after the hand-over, the step, every how many steps
    /// (0: none), the last step index.
    pub sampling: (usize, f64, usize, usize),
}

/// What the flight gives the ejection's result.
pub(super) struct Outcome {
    /// Minimum clearance over the flight, m.
    pub min_clearance_m: f64,
    /// First crossings of [`super::CLEAR_DISTANCES_M`], s.
    pub time_to_clear_s: [Option<f64>; 2],
    /// Switch closing time, s.
    pub switch_close_time_s: Option<f64>,
    /// Trajectory samples in the flight.
    pub trajectory: Vec<TrajectorySample>,
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

fn rotation(xmat: [f64; 9]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        Matrix3::from_row_slice(&xmat),
    ))
}

/// The state of `d` (after `mj_step1` and `mj_subtreeVel`) as the start of two free flights.
struct Start {
    flights: [Flight; 2],
    origins: [Fixed; 2],
}

fn start(d: &MjData<&MjModel>, trees: &[Tree; 2], t_end_s: f64) -> Option<Start> {
    let t0 = d.time();
    let mut flights = Vec::with_capacity(2);
    let mut origins = Vec::with_capacity(2);
    for tr in trees {
        let b = tr.root;
        let c = v3(d.subtree_com()[b]);
        let q = d.xquat()[b];
        let attitude = UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]));
        // Composite inertia of the tree about its centre of mass, world axes (MuJoCo's crb of the
        // root: Ixx Iyy Izz Ixy Ixz Iyz, then m c (zero at the root's reference) and m).
        let k = d.crb()[b];
        let i_world = Matrix3::new(k[0], k[3], k[4], k[3], k[1], k[5], k[4], k[5], k[2]);
        let r = attitude.to_rotation_matrix();
        let i_body = r.matrix().transpose() * i_world * r.matrix();
        let q = d.qvel();
        let w = Vector3::new(q[tr.dof + 3], q[tr.dof + 4], q[tr.dof + 5]);
        let body = FreeBody {
            t0_s: t0,
            com_m: c,
            com_velocity_m_s: v3(d.subtree_linvel()[b]),
            attitude,
            omega_body_rad_s: w,
            inertia_body_kg_m2: i_body,
        };
        origins.push(Fixed {
            offset: attitude.inverse() * (v3(d.xpos()[b]) - c),
            attitude: UnitQuaternion::identity(),
        });
        flights.push(Flight::new(body, t_end_s)?);
    }
    let [a, b]: [Flight; 2] = flights.try_into().ok()?;
    Some(Start { flights: [a, b], origins: [origins[0], origins[1]] })
}

/// An object at world position `p` with orientation `xmat` (MuJoCo, row-major) at the start of
/// flight `f`, as fixed in that body.
fn fixed(f: &Flight, p: [f64; 3], xmat: [f64; 9]) -> Fixed {
    let b = f.body();
    let inv = b.attitude.inverse();
    Fixed { offset: inv * (v3(p) - b.com_m), attitude: inv * rotation(xmat) }
}

fn pose(p: Vector3<f64>, q: UnitQuaternion<f64>) -> parry3d_f64::math::Pose {
    super::pose([p.x, p.y, p.z], [q.w, q.i, q.j, q.k])
}

/// Fly both bodies from the state in `d` to `t_end_s` when the flight is provably contact-free
/// (module docs); `None` leaves MuJoCo to go on. On success the end state is written into `d`
/// (time, qpos, qvel; positions and velocities still to be recomputed by the caller).
pub(super) fn fly(d: &mut MjData<&MjModel>, parts: &Parts<'_>, t_end_s: f64) -> Option<Outcome> {
    let t0 = d.time();
    let s = start(d, parts.trees, t_end_s)?;
    let [fs, fb] = &s.flights;
    let which = |g: usize| usize::from(!parts.trees[0].geoms.contains(&g));
    let geom = |g: usize| {
        let f = &s.flights[which(g)];
        (which(g), fixed(f, d.geom_xpos()[g], d.geom_xmat()[g]))
    };
    let site_of = |site: usize| {
        let m = d.model();
        let root = m.body_rootid()[m.site_bodyid()[site] as usize] as usize;
        let k = usize::from(root != parts.trees[0].root);
        (k, fixed(&s.flights[k], d.site_xpos()[site], d.site_xmat()[site]))
    };
    let boxes = parts.boxes.map(geom);
    let m = d.model();
    // Every geom as its tree, its placement, its bounding radius and its box (if it is one).
    let spheres: Vec<(usize, Fixed, f64, Option<Cuboid>)> = parts.trees[0]
        .geoms
        .iter()
        .chain(&parts.trees[1].geoms)
        .map(|&g| {
            let (k, f) = geom(g);
            let h = m.geom_size()[g];
            let cuboid = (m.geom_type()[g] == MjtGeomBase::mjGEOM_BOX)
                .then(|| Cuboid::new(parry3d_f64::math::Vector::new(h[0], h[1], h[2])));
            (k, f, m.geom_rbound()[g], cuboid)
        })
        .collect();
    let sphere_pairs: Vec<(usize, usize)> = (0..spheres.len())
        .flat_map(|a| (0..spheres.len()).map(move |b| (a, b)))
        .filter(|&(a, b)| spheres[a].0 == 0 && spheres[b].0 == 1)
        .filter(|&(a, b)| {
            let ga = parts.trees[0].geoms[a];
            let gb = parts.trees[1].geoms[b - parts.trees[0].geoms.len()];
            [ga, gb] != parts.boxes
        })
        .collect();
    let springs: Vec<(Placed, Placed, f64)> =
        parts.springs.iter().map(|&([a, b], l0)| (site_of(a), site_of(b), l0)).collect();
    let ([sw_u, sw_l], gap0, travel) = parts.switch;
    let (sw_u, sw_l) = (site_of(sw_u), site_of(sw_l));

    let poses = |t: f64| [fs.at(t), fb.at(t)];
    let place = |p: &[FlightPose; 2], (k, f): &(usize, Fixed)| f.world(&p[*k]);
    let clearance = |p: &[FlightPose; 2]| {
        let (pa, qa) = place(p, &boxes[0]);
        let (pb, qb) = place(p, &boxes[1]);
        parry3d_f64::query::distance(
            &pose(pa, qa),
            parts.cuboids[0],
            &pose(pb, qb),
            parts.cuboids[1],
        )
        .map(|r| r.distance)
        .unwrap_or(f64::NAN)
    };
    let gap = |p: &[FlightPose; 2]| (place(p, &sw_u).0 - place(p, &sw_l).0).norm() - gap0;

    let v_rel = (fs.body().com_velocity_m_s - fb.body().com_velocity_m_s).norm();
    let v_max = v_rel
        + fs.max_rate_rad_s() * parts.trees[0].reach_m
        + fb.max_rate_rad_s() * parts.trees[1].reach_m;
    let slack = 0.5 * v_max * FLIGHT_STEP_S;
    let n = ((t_end_s - t0) / FLIGHT_STEP_S).ceil().max(1.0) as usize;
    let time = |i: usize| (t0 + i as f64 * FLIGHT_STEP_S).min(t_end_s);
    let mut next_look = vec![f64::NEG_INFINITY; sphere_pairs.len()];
    let mut c = Vec::with_capacity(n + 1);
    let mut g = Vec::with_capacity(n + 1);
    for i in 0..=n {
        let p = poses(time(i));
        let ci = clearance(&p);
        let free =
            springs.iter().all(|(a, b, l0)| (place(&p, a).0 - place(&p, b).0).norm() - l0 > slack);
        // Any other pair of geoms: their bounding spheres apart, or else their boxes. A pair
        // found `D` apart cannot touch for `(D - slack) / v_max`: it is not looked at again
        // before then.
        let t = time(i);
        let mut apart = true;
        for (k, &(a, b)) in sphere_pairs.iter().enumerate() {
            if t < next_look[k] {
                continue;
            }
            let (pa, qa) = place(&p, &(spheres[a].0, spheres[a].1));
            let (pb, qb) = place(&p, &(spheres[b].0, spheres[b].1));
            let mut gap = (pa - pb).norm() - spheres[a].2 - spheres[b].2;
            if gap <= slack
                && let (Some(ca), Some(cb)) = (&spheres[a].3, &spheres[b].3)
            {
                gap = parry3d_f64::query::distance(&pose(pa, qa), ca, &pose(pb, qb), cb)
                    .map_or(f64::NAN, |r| r.distance);
            }
            // (NaN, from a failed distance query, is not apart either.)
            if gap.is_nan() || gap <= slack {
                apart = false;
                break;
            }
            next_look[k] = t + (gap - slack) / v_max;
        }
        if !(ci > slack && free && apart) {
            return None;
        }
        c.push(ci);
        g.push(gap(&p));
    }

    // Minimum clearance: the smallest sample, refined by golden section when it is interior.
    let i_min = (0..=n).min_by(|&a, &b| c[a].total_cmp(&c[b])).unwrap_or(0);
    let mut min_clearance = c[i_min];
    if i_min > 0 && i_min < n {
        let f = |t: f64| clearance(&poses(t));
        min_clearance = min_clearance.min(golden_min(f, time(i_min - 1), time(i_min + 1)));
    }
    // First crossings, by bisection between the samples that bracket them.
    let crossing = |v: &[f64], level: f64, f: &dyn Fn(f64) -> f64| -> Option<f64> {
        let i = v.iter().position(|x| *x >= level)?;
        if i == 0 {
            return Some(t0);
        }
        let (mut lo, mut hi) = (time(i - 1), time(i));
        for _ in 0..REFINE_ITERATIONS {
            let mid = 0.5 * (lo + hi);
            if f(mid) >= level { hi = mid } else { lo = mid }
        }
        Some(hi)
    };
    let (mut clear_t, switch_found) = parts.found;
    for (j, dist) in super::CLEAR_DISTANCES_M.iter().enumerate() {
        if clear_t[j].is_none() {
            clear_t[j] = crossing(&c, *dist, &|t| clearance(&poses(t)));
        }
    }
    let switch_t = switch_found.or_else(|| crossing(&g, travel, &|t| gap(&poses(t))));

    let (first, dt, every, last) = parts.sampling;
    let mut trajectory = Vec::new();
    if every > 0 {
        for step in (first..=last).filter(|s| s % every == 0) {
            let t = (t0 + (step - first + 1) as f64 * dt).min(t_end_s);
            let p = poses(t);
            let zs = quat_z_axis({
                let q = p[0].attitude;
                [q.w, q.i, q.j, q.k]
            });
            trajectory.push(TrajectorySample {
                t_s: t,
                stage_com_m: p[0].com_m.into(),
                bus_com_m: p[1].com_m.into(),
                stage_tilt_rad: zs[2].clamp(-1.0, 1.0).acos(),
                clearance_m: clearance(&p),
            });
        }
    }

    // The end state, in MuJoCo's free-joint coordinates: body-origin position and attitude,
    // body-origin linear velocity (world) and body rates.
    let end = poses(t_end_s);
    for (k, tr) in parts.trees.iter().enumerate() {
        let f = &s.flights[k];
        let (x, q) = s.origins[k].world(&end[k]);
        let w_world = end[k].attitude * end[k].omega_body_rad_s;
        let v = f.body().com_velocity_m_s + w_world.cross(&(x - end[k].com_m));
        let qpos = d.qpos_mut();
        qpos[tr.qpos..tr.qpos + 7].copy_from_slice(&[x.x, x.y, x.z, q.w, q.i, q.j, q.k]);
        let w = end[k].omega_body_rad_s;
        d.qvel_mut()[tr.dof..tr.dof + 6].copy_from_slice(&[v.x, v.y, v.z, w.x, w.y, w.z]);
    }
    d.set_time(t_end_s);
    Some(Outcome {
        min_clearance_m: min_clearance,
        time_to_clear_s: clear_t,
        switch_close_time_s: switch_t,
        trajectory,
    })
}

/// Minimum of a unimodal `f` on `[a, b]` by golden section.
fn golden_min(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..REFINE_ITERATIONS {
        if f1 < f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - r * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + r * (b - a);
            f2 = f(x2);
        }
    }
    f1.min(f2)
}
