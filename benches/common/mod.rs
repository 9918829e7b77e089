//! Timing helper shared by every crate's benchmarks (`<crate>/benches/*.rs` include it by path;
//! `cargo xtask bench` runs them).
//!
//! A benchmark calls [`bench`] with a closure; the closure is run repeatedly (batched when it is
//! very quick) and the median wall time per call is printed as a `BENCH` line that xtask collects
//! into its table. [`report`] prints any other figure (throughput, memory) in the same format.

#![allow(dead_code)] // each bench target uses a subset

use std::hint::black_box;
use std::time::{Duration, Instant};

/// Total time spent measuring one benchmark, and the bounds on repetitions.
const BUDGET: Duration = Duration::from_millis(1500);
const MIN_SAMPLES: usize = 5;
const MAX_SAMPLES: usize = 201;

/// Times `f`, prints the median seconds per call as a `BENCH` line and returns it.
///
/// `threads` is what the work uses (1 for serial code, `rayon::current_num_threads()` for
/// parallel code); `note` is free text such as the target the figure is judged against.
pub fn bench<T>(name: &str, threads: usize, note: &str, mut f: impl FnMut() -> T) -> f64 {
    // Warm up and choose a batch size giving at least ~1 ms per sample.
    let start = Instant::now();
    black_box(f());
    let once = start.elapsed().max(Duration::from_nanos(1));
    let batch = (Duration::from_millis(1).as_secs_f64() / once.as_secs_f64()).ceil().max(1.0);
    let batch = batch.min(1e6) as usize;

    let mut samples = Vec::new();
    let begun = Instant::now();
    while samples.len() < MIN_SAMPLES || (begun.elapsed() < BUDGET && samples.len() < MAX_SAMPLES) {
        let t = Instant::now();
        for _ in 0..batch {
            black_box(f());
        }
        samples.push(t.elapsed().as_secs_f64() / batch as f64);
    }
    samples.sort_by(f64::total_cmp);
    let median = samples[samples.len() / 2];
    let (value, unit) = scaled(median);
    report(name, value, unit, threads, &format!("{note} [{} samples]", samples.len()));
    median
}

/// Prints one `BENCH` line: `name`, a figure, its unit, the thread count and a note.
pub fn report(name: &str, value: f64, unit: &str, threads: usize, note: &str) {
    println!("BENCH\t{name}\t{value:.4}\t{unit}\t{threads}\t{note}");
}

/// Seconds in the unit that keeps the figure readable.
pub fn scaled(seconds: f64) -> (f64, &'static str) {
    if seconds < 1e-6 {
        (seconds * 1e9, "ns")
    } else if seconds < 1e-3 {
        (seconds * 1e6, "us")
    } else if seconds < 1.0 {
        (seconds * 1e3, "ms")
    } else {
        (seconds, "s")
    }
}
