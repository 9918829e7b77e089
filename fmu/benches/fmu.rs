//! Speed and memory of the packaged FMU, driven through the `fmi` crate as a simulation master
//! would (`cargo xtask bench` packages the FMU first):
//! - the baseline's full GEO escape (orbit on) at 60 s communication steps, reading an output every
//!   step: target <= 0.15 s for the ~220 000 steps;
//! - one fmi2DoStep with the orbit off (60 s steps across the whole mission);
//! - 1 000 instantiate/free cycles: time per cycle and growth of resident memory (target: none).

#[path = "../../benches/common/mod.rs"]
mod common;
#[path = "../tests/support/mod.rs"]
mod support;

use fmi::fmi2::instance::{CoSimulation, Common};
use std::hint::black_box;
use support::{import, start};

const STEP_S: f64 = 60.0;

fn main() {
    let fmu = import();
    let escaped = support::var(&fmu, "orbit.escaped").0;
    let mut steps = 0usize;
    common::bench(
        "fmu: GEO escape, orbit on, 60 s steps (whole run)",
        1,
        "target <= 0.15 s",
        || {
            let mut inst = start(&fmu, "escape", &[]);
            let mut t = 0.0;
            let mut done = [0];
            steps = 0;
            while done[0] == 0 {
                inst.do_step(t, STEP_S, true).expect("fmi2DoStep");
                t += STEP_S;
                steps += 1;
                inst.get_boolean(&[escaped], &mut done).expect("fmi2GetBoolean");
                assert!(steps < 1_000_000, "no escape within 1e6 steps");
            }
            t
        },
    );
    common::report("fmu: GEO escape, communication steps", steps as f64, "steps", 1, "60 s each");

    // Orbit off: one instance steps through the mission (8 stages x 500 h of firing plus the
    // staging between them) and is restarted before its last stage runs out, so every timed step
    // does real work (firing, charging or fusing).
    let mut inst = start(&fmu, "steps", &[("orbit.enabled", 0.0)]);
    let mut t = 0.0;
    common::bench(
        "fmu: one fmi2DoStep, orbit off, 60 s step",
        1,
        "propulsion and staging only",
        || {
            inst.do_step(t, STEP_S, true).expect("fmi2DoStep");
            t += STEP_S;
            if t > 3990.0 * 3600.0 {
                inst = start(&fmu, "steps", &[("orbit.enabled", 0.0)]);
                t = 0.0;
            }
        },
    );

    // Instantiate/free: warm up (allocator pools, the dlopen'ed library), then 1 000 cycles.
    let cycle = || {
        let inst = fmu.instantiate_cs("cycle", false, false).expect("fmi2Instantiate");
        black_box(&inst);
        drop(inst); // fmi2FreeInstance
    };
    for _ in 0..100 {
        cycle();
    }
    let before = resident_kib();
    let t0 = std::time::Instant::now();
    for _ in 0..1000 {
        cycle();
    }
    let per_cycle = t0.elapsed().as_secs_f64() / 1000.0;
    let growth = resident_kib() - before;
    let (v, unit) = common::scaled(per_cycle);
    common::report("fmu: instantiate + free", v, unit, 1, "mean of 1000 cycles");
    common::report(
        "fmu: resident memory growth over 1000 instantiate/free",
        growth as f64,
        "KiB",
        1,
        "target: no growth (page granularity 4 KiB)",
    );
}

/// Resident set size of this process, KiB (`/proc/self/statm`, second field, in 4 KiB pages: the
/// page size of the x86_64 Linux machines this is benchmarked on).
fn resident_kib() -> i64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("reading /proc/self/statm");
    let pages: i64 = statm.split_whitespace().nth(1).and_then(|p| p.parse().ok()).expect("statm");
    pages * 4
}
