//! Speed of the escape-spiral propagation (`staging::trajectory`): the GEO baseline escape (F 0.64
//! mN, m0 4 kg, Isp 1000 s, angular pointing, rtol = atol = 1e-10 on the SI state, ~4060 h, ~53
//! revolutions) should take <= 2 ms single-threaded; SciPy's DOP853 needs ~70-90 ms and ~11 300
//! right-hand-side evaluations for the same problem.

#[path = "../../benches/common/mod.rs"]
mod common;

use std::hint::black_box;

use staging::trajectory::PointingLaw;
use staging::trajectory::escape::{EscapeProblem, propagate_escape};
use staging::trajectory::s_factor::s_factor;

fn main() {
    let p = EscapeProblem::geo_baseline();
    let once = propagate_escape(&p).expect("baseline escape");
    common::report(
        "trajectory: GEO baseline escape, RHS evaluations",
        once.stats.rhs_evaluations as f64,
        "evals",
        1,
        &format!(
            "{} accepted / {} rejected steps, escape {:.1} h (SciPy DOP853: ~11 300 evals)",
            once.stats.accepted_steps,
            once.stats.rejected_steps,
            once.time / 3600.0
        ),
    );
    common::bench("trajectory: GEO baseline escape, unstaged", 1, "target <= 2 ms", || {
        propagate_escape(black_box(&p)).map(|r| r.time)
    });
    let mut staged = p;
    staged.staging = Some(p.baseline_staging(8));
    common::bench("trajectory: GEO baseline escape, 8 stages", 1, "target <= 2 ms", || {
        propagate_escape(black_box(&staged)).map(|r| r.time)
    });
    common::bench("trajectory: S factor, gamma 1e-3, angular (paper Table 2)", 1, "", || {
        s_factor(black_box(1e-3), PointingLaw::Angular, 1e-11).map(|s| s.s)
    });
}
