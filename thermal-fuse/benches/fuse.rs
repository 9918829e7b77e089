//! Fuse-wire release benchmarks (issue 5 targets): the 1-D finite-volume model with 50 cells to
//! release (<= 20 ms), the lumped model (<= 1 ms), and a 10 000-case Monte Carlo of the release
//! skew under diameter and contact-resistance tolerances (<= 10 s on 2 cores).

#[path = "../../benches/common/mod.rs"]
mod common;

use thermal_fuse::{
    Capacitor, Design, Environment, SolverOptions, Tolerances, Topology, Wire, release,
    skew_monte_carlo,
};

fn main() {
    // Thesis vacuum test with 47 mOhm of leads and contacts (~100 ms to release).
    let vacuum = Design::thesis_vacuum_test(0.047);
    let fv = SolverOptions::finite_volume(50);
    common::bench("fuse_1d_50_cells_release", 1, "target <= 20 ms", || {
        release(&vacuum, &fv).map(|o| o.stage_release_time_s())
    });
    let lumped = SolverOptions::default();
    common::bench("fuse_lumped_release", 1, "target <= 1 ms", || {
        release(&vacuum, &lumped).map(|o| o.stage_release_time_s())
    });

    // Two parallel mechanisms per stage, lumped model, 10 000 perturbed stages.
    let stage = Design::uniform(
        Capacitor::thesis(),
        0.02,
        Wire::thesis(),
        2,
        Topology::Parallel,
        Environment::Vacuum,
    );
    let tol = Tolerances { diameter_sigma_m: 2.5e-6, contact_resistance_sigma_ohm: 5e-3 };
    let threads = skew_monte_carlo(&stage, &tol, 1, 1, &lumped).map_or(1, |s| s.threads);
    common::bench("fuse_skew_monte_carlo_10000", threads, "target <= 10 s on 2 cores", || {
        skew_monte_carlo(&stage, &tol, 10_000, 1, &lumped).map(|s| s.skew_s)
    });
}
