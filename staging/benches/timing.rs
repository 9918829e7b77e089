//! Speed of the stage-timing, sizing and margin closed forms (`staging::{timing, sizing,
//! margins}`): each should be well under a microsecond except the exhaustive corner enumeration,
//! which visits N 2^(N-1) LP corners and is the test oracle, not the production path.

#[path = "../../benches/common/mod.rs"]
mod common;

use std::hint::black_box;

use staging::analytic::StageStack;
use staging::margins::{FixedHardware, MarginPolicy, margin_impact};
use staging::sizing::{Envelope, StageHardware, size_stack};
use staging::timing::{
    TimingProblem, closed_form_schedule, corner_enumeration_schedule, lambda_n, optimal_schedule,
    savings,
};

fn main() {
    let p = TimingProblem {
        initial_mass_kg: 4.0,
        stage_dry_mass_kg: 0.1,
        thrust_n: 0.64e-3,
        lifetime_s: 500.0 * 3600.0,
        stages: 7,
        delta_v_m_s: 2000.0,
    };
    common::bench("timing::lambda_n (thesis eq 3.87)", 1, "target < 1 us", || {
        lambda_n(black_box(&p))
    });
    common::bench("timing::closed_form_schedule, 7 stages", 1, "target < 1 us", || {
        closed_form_schedule(black_box(&p))
    });
    common::bench("timing::optimal_schedule, 7 stages", 1, "target < 1 us", || {
        optimal_schedule(black_box(&p))
    });
    common::bench("timing::savings, 7 stages", 1, "target < 1 us", || savings(black_box(&p)));
    common::bench(
        "timing::corner_enumeration_schedule, 7 stages (oracle)",
        1,
        "448 corners",
        || corner_enumeration_schedule(black_box(&p)),
    );
    let stack = StageStack::baseline();
    let hw = StageHardware::ieps();
    let env = Envelope::cubesat_3u();
    common::bench("sizing::size_stack, 8 stages", 1, "target < 1 us", || {
        size_stack(black_box(&stack), &hw, &env)
    });
    let policy = MarginPolicy::recommended();
    common::bench(
        "margins::margin_impact, escape 2695 m/s",
        1,
        "eq 7 twice + exact counts and capability",
        || margin_impact(black_box(&stack), &policy, &hw, &env, 2695.0, FixedHardware::default()),
    );
}
