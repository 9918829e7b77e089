//! Speed of the mechanism crate: one MuJoCo ejection of 0.5 s simulated time (target <= 50 ms,
//! model compile from MJCF included) and a 1000-run separation study (target <= 30 s on 2 cores).

#[path = "../../benches/common/mod.rs"]
mod common;

use std::hint::black_box;
use std::time::Instant;

use mechanism::study::{StudyConfig, StudyTolerances, run_study};
use mechanism::{EjectionModel, EjectionSettings, Span, StackDesign};

fn main() {
    let d = StackDesign::default_3u();
    let settings = EjectionSettings {
        release_times_s: vec![0.01, 0.012],
        duration_s: 0.5,
        sample_every: 0,
        span: Span::Full,
    };
    common::bench(
        "mechanism: MuJoCo ejection, 0.5 s simulated (compile + run)",
        1,
        "target <= 50 ms",
        || {
            let m = EjectionModel::from_design_default(black_box(&d), 1).expect("model");
            m.run(&settings).expect("runs")
        },
    );
    // The two halves of the figure above, to see where the time goes.
    common::bench(
        "mechanism: MJCF generation + MuJoCo compile only",
        1,
        "part of the above",
        || EjectionModel::from_design_default(black_box(&d), 1).expect("model"),
    );
    let m = EjectionModel::from_design_default(&d, 1).expect("model");
    common::bench(
        "mechanism: MuJoCo ejection run only, 0.5 s simulated",
        1,
        "part of the above",
        || m.run(black_box(&settings)).expect("runs"),
    );
    let cfg = StudyConfig {
        runs: 1000,
        seed: 1,
        nominal_release_s: 0.01,
        duration_s: 0.5,
        stage: 1,
        tolerances: StudyTolerances {
            stiffness_rel_sigma: 0.05,
            free_length_sigma_m: 1e-4,
            release_sigma_s: 2e-3,
            cg_offset_sigma_m: 5e-4,
        },
        fuse: None,
        span: Span::Separation,
    };
    let t = Instant::now();
    let r = run_study(&d, &cfg, &|_| {}).expect("study");
    let s = t.elapsed().as_secs_f64();
    black_box(r);
    common::report(
        "mechanism: 1000-run study, 0.5 s each",
        s,
        "s",
        std::thread::available_parallelism().map_or(1, usize::from),
        "target <= 30 s on 2 cores [1 sample]",
    );
}
