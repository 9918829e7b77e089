//! Speed of the design review on the embedded default scenario: the separation study of the
//! report (1000 runs, thermal-fuse release per run, 0.3 s each) in both spans, and the whole
//! default report (every analysis and check, no files written), and the design synthesis on the
//! default. Targets from the design-synthesis issue: study <= 1 s, report <= 3 s and design <= 60 s
//! on 2 cores.

#[path = "../../benches/common/mod.rs"]
mod common;

use std::time::Instant;

use mechanism::Span;
use review::analysis::study::{self, StudyOptions};
use review::design::Design;
use review::report::{Observer, ReviewOptions, review};

struct Quiet;
impl Observer for Quiet {}

/// Median of `n` timed calls of `f`, s.
fn median(n: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..n)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[n / 2]
}

fn main() {
    let d = Design::default_design();
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    for (span, name, n, note) in [
        (Span::Separation, "review: default study, 1000 runs, separation span", 5, "target <= 1 s"),
        (Span::Full, "review: default study, 1000 runs, full span (before)", 1, "reference"),
    ] {
        let o = StudyOptions { span, ..StudyOptions::default() };
        let s = median(n, || {
            std::hint::black_box(study::study(&d, &o, &|_| {}).expect("study"));
        });
        common::report(name, s, "s", threads, &format!("{note} [{n} samples]"));
    }
    let o = ReviewOptions::new(false, 1);
    let s = median(3, || {
        std::hint::black_box(review(&d, &o, &Quiet));
    });
    common::report(
        "review: whole default report (no files)",
        s,
        "s",
        threads,
        "target <= 3 s [3 samples]",
    );
    let scenario = review::Scenario::default_scenario();
    let s = median(1, || {
        std::hint::black_box(
            review::synthesis::synthesize(
                &scenario,
                &review::synthesis::SearchOptions::new(o),
                &|_| {},
            )
            .expect("runs"),
        );
    });
    common::report(
        "review: design synthesis on the default (stagesim design)",
        s,
        "s",
        threads,
        "target <= 60 s [1 sample]",
    );
}
