//! Speed of the MPC guidance (`staging::trajectory::guidance::mpc`, thesis 4.2.1): one horizon
//! solve (MEO->GEO: 20 nodes, 120 variables, 20 thrust cones; LEO->GEO: 40 nodes), with the
//! solver kept between steps (data overwritten) and set up anew, the per-step solve times of a
//! whole run (median, p99 by the solver's clock) and the whole MEO->GEO run (~1300 steps).

#[path = "../../benches/common/mod.rs"]
mod common;

use std::hint::black_box;

use staging::constants::HOUR;
use staging::trajectory::dynamics::R_GEO;
use staging::trajectory::guidance::lqr::GuidanceProblem;
use staging::trajectory::guidance::mpc::{
    HorizonSolver, MpcSettings, SolveStats, fly_transfer_mpc, transfer_mpc,
};

fn main() {
    let p = GuidanceProblem::thesis_transfer();
    for (name, r0, settings) in [
        ("MEO->GEO, 20 nodes", 20_000e3, MpcSettings::half_orbit()),
        ("LEO->GEO, 40 nodes", 7000e3, MpcSettings::four_orbits()),
    ] {
        let g = GuidanceProblem { r0, ..p };
        let (ctl, _) = transfer_mpc(&g, R_GEO, 0.75, 3.0, settings).expect("controller");
        let t = 30.0 * HOUR;
        let x = ctl.reference.state(t);
        let y = [x[0] + 50e3, x[1] + 1e-3, x[2], x[3] - 2.0, 3.9];
        let h = ctl.problem(t, &y);
        let mut kept = HorizonSolver::default();
        common::bench(&format!("mpc: one horizon solve, {name}, solver kept"), 1, "", || {
            kept.solve(black_box(&h), t).map(|s| s.u[0])
        });
        common::bench(
            &format!("mpc: one horizon solve, {name}, solver set up anew"),
            1,
            "",
            || HorizonSolver::default().solve(black_box(&h), t).map(|s| s.u[0]),
        );
    }
    let once = fly_transfer_mpc(&p, R_GEO, 0.75, 3.0, MpcSettings::half_orbit()).expect("run");
    if let Some(s) = SolveStats::of(&once.solves) {
        let (m, mu) = common::scaled(s.median_s);
        common::report("mpc: MEO->GEO per-step solve, median", m, mu, 1, "solver's clock");
        let (q, qu) = common::scaled(s.p99_s);
        common::report(
            "mpc: MEO->GEO per-step solve, p99",
            q,
            qu,
            1,
            &format!("{} steps, {:.1} iterations on average", s.solves, s.mean_iterations),
        );
    }
    common::bench("mpc: whole MEO->GEO run (393 h, thesis horizons)", 1, "", || {
        fly_transfer_mpc(black_box(&p), R_GEO, 0.75, 3.0, MpcSettings::half_orbit())
            .map(|r| r.run.angle_error_deg)
    });
}
