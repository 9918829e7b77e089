//! Speed of the rapier3d-f64 cross-check of the spring ejection: one ejection of 0.5 s simulated
//! time (model build included), for comparison with the MuJoCo figure of `benches/mechanism.rs`
//! (MuJoCo target <= 50 ms).

#[path = "../../benches/common/mod.rs"]
mod common;

use std::hint::black_box;

use mechanism::rapier::RapierEjection;
use mechanism::{EjectionSettings, Span, StackDesign};

fn main() {
    let d = StackDesign::default_3u();
    let settings = EjectionSettings {
        release_times_s: vec![0.01, 0.012],
        duration_s: 0.5,
        sample_every: 0,
        span: Span::Full,
    };
    common::bench(
        "rapier: ejection 0.5 s simulated",
        1,
        "MuJoCo target <= 50 ms; for comparison",
        || {
            let m = RapierEjection::from_design_default(black_box(&d), 1).expect("model");
            m.run(&settings).expect("runs")
        },
    );
}
