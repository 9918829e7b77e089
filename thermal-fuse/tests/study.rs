//! Design check and the release-time skew Monte Carlo.

use thermal_fuse::{
    Capacitor, Design, Environment, Requirements, SolverOptions, Tolerances, Topology, Wire, check,
    skew_monte_carlo,
};

fn two_parallel() -> Design {
    Design::uniform(
        Capacitor::thesis(),
        0.02,
        Wire::thesis(),
        2,
        Topology::Parallel,
        Environment::Vacuum,
    )
}

#[test]
fn design_check_of_the_thesis_stage() {
    // Two SS304 wires (16.3 N each) holding a 20 N stage with safety factor 1.5: 10 N per wire,
    // 16.3 / 15 - 1 = +9 % margin. The capacitor's room-temperature divider delivers far more
    // than the 2 x 1.8 J full-melt enthalpy.
    let req = Requirements { stage_load_n: 20.0, load_safety_factor: 1.5 };
    let c = check(&two_parallel(), &req, &SolverOptions::default()).unwrap();
    assert!((c.load_per_wire_n - 10.0).abs() < 1e-12);
    assert!(c.holds && (c.load_margin - (c.weakest_wire_holding_n / 15.0 - 1.0)).abs() < 1e-12);
    assert!(c.fuses && c.energy_margin > 2.0);
    assert_eq!(c.release_skew_s, Some(0.0));
    let e_end = 0.5 * 4.0 * c.outcome.final_capacitor_voltage_v.powi(2);
    assert!((c.remaining_energy_j - e_end).abs() < 1e-12);
    // Too much load: does not hold.
    let heavy = Requirements { stage_load_n: 40.0, ..req };
    assert!(!check(&two_parallel(), &heavy, &SolverOptions::default()).unwrap().holds);
}

#[test]
fn skew_monte_carlo_is_seeded_and_thread_count_independent() {
    let tol = Tolerances { diameter_sigma_m: 2e-6, contact_resistance_sigma_ohm: 0.005 };
    let d = two_parallel();
    let opt = SolverOptions::default();
    let run = |threads: usize, seed: u64| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| skew_monte_carlo(&d, &tol, 200, seed, &opt).unwrap())
    };
    let a = run(1, 7);
    let b = run(2, 7);
    assert_eq!((a.threads, b.threads), (1, 2));
    assert_eq!(a.samples, b.samples);
    assert_eq!((a.release_time_s, a.skew_s), (b.release_time_s, b.skew_s));
    let c = run(2, 8);
    assert_ne!(a.samples, c.samples);
    assert_eq!(a.fused_fraction, 1.0);
    let skew = a.skew_s.unwrap();
    assert!(skew.p50 > 0.0 && skew.p50 <= skew.p95 && skew.p95 <= skew.max);
    // Skew is a small fraction of the release time.
    assert!(skew.p95 < 0.3 * a.release_time_s.unwrap().p50);
}

#[test]
fn zero_tolerances_give_zero_skew() {
    let tol = Tolerances { diameter_sigma_m: 0.0, contact_resistance_sigma_ohm: 0.0 };
    let s = skew_monte_carlo(&two_parallel(), &tol, 16, 1, &SolverOptions::default()).unwrap();
    let p = s.skew_s.unwrap();
    assert_eq!(p.max, 0.0);
    let t = s.release_time_s.unwrap();
    assert_eq!(t.p50, t.max);
}
