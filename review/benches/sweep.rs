//! Speed of a trade study (`review::sweep`): a 10 000-point mission-sizing sweep, the points in
//! parallel on rayon (issue 24). The same table on a Dask cluster is timed by
//! `python/benches/dask_bench.py`.

#[path = "../../benches/common/mod.rs"]
mod common;

use review::Scenario;
use review::sweep::{self, SweepSpec};

fn main() {
    let base = Scenario::default_scenario();
    // 20 stage counts x 25 throttles x 20 lifetimes = 10 000 points; the mission analysis with a
    // small Monte Carlo (sizing, not the Fig 8 distribution).
    let spec = SweepSpec::from_toml(
        r#"
analyses = ["mission"]
collect = ["mission.achieves.delta_v_capability_m_s", "mission.sizing.system_mass_kg",
           "mission.sizing.fits", "mission.success.probability"]
[vary]
"stages.count" = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
"thruster.throttle" = [0.40, 0.425, 0.45, 0.475, 0.50, 0.525, 0.55, 0.575, 0.60, 0.625, 0.65, 0.675,
                       0.70, 0.725, 0.75, 0.775, 0.80, 0.825, 0.85, 0.875, 0.90, 0.925, 0.95, 0.975, 1.0]
"stages.lifetime_h" = [300.0, 320.0, 340.0, 360.0, 380.0, 400.0, 420.0, 440.0, 460.0, 480.0,
                       500.0, 520.0, 540.0, 560.0, 580.0, 600.0, 620.0, 640.0, 660.0, 680.0]
[options.mission]
mc_samples = 1000
"#,
    )
    .expect("the bench's spec parses");
    let points = spec.points(&base).expect("the bench's spec is valid").len();
    assert_eq!(points, 10_000);
    let threads = rayon::current_num_threads();
    // About a minute a run: the median of three (common::bench's five would take five minutes).
    let mut times: Vec<f64> = (0..3)
        .map(|_| {
            let t = std::time::Instant::now();
            std::hint::black_box(sweep::run(&base, &spec, &|_| ()).expect("the sweep runs"));
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let t = times[1];
    common::report(
        "sweep: 10 000-point mission-sizing sweep (mission, 1000-sample MC)",
        t,
        "s",
        threads,
        "points in parallel [3 samples]",
    );
    common::report("  sweep throughput", points as f64 / t, "points/s", threads, "");
}
