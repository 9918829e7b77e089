//! Monte Carlo separation study: deterministic per seed, degenerates to the single ejection with
//! zero tolerances, and skew produces tip-off.

use mechanism::study::{StudyConfig, StudyTolerances, percentiles, run_study};
use mechanism::{EjectionModel, EjectionSettings, StackDesign};

fn config(runs: usize, tol: StudyTolerances) -> StudyConfig {
    StudyConfig {
        runs,
        seed: 7,
        nominal_release_s: 0.01,
        duration_s: 0.12,
        stage: 1,
        tolerances: tol,
    }
}

#[test]
fn zero_tolerance_study_is_the_nominal_ejection() {
    let d = StackDesign::default_3u();
    let tol = StudyTolerances {
        stiffness_rel_sigma: 0.0,
        free_length_sigma_m: 0.0,
        release_sigma_s: 0.0,
        cg_offset_sigma_m: 0.0,
    };
    let s = run_study(&d, &config(4, tol), &|_| {}).unwrap();
    let nominal = EjectionModel::from_design_default(&d, 1)
        .unwrap()
        .run(&EjectionSettings {
            release_times_s: vec![0.01, 0.01],
            duration_s: 0.12,
            sample_every: 0,
        })
        .unwrap();
    for r in &s.runs {
        assert_eq!(r.separation_velocity_m_s, nominal.separation_velocity_m_s);
        assert_eq!(r.skew_s, 0.0);
    }
    assert_eq!(s.recontact_probability, 0.0);
}

#[test]
fn study_is_seeded_and_skew_gives_tip_off() {
    let d = StackDesign::default_3u();
    let tol = StudyTolerances {
        stiffness_rel_sigma: 0.05,
        free_length_sigma_m: 1e-4,
        release_sigma_s: 2e-3,
        cg_offset_sigma_m: 5e-4,
    };
    let count = std::sync::atomic::AtomicUsize::new(0);
    let a = run_study(&d, &config(16, tol.clone()), &|_| {
        count.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(count.into_inner(), 16);
    let b = run_study(&d, &config(16, tol), &|_| {}).unwrap();
    assert_eq!(a, b);
    assert!(a.tip_off_deg_s.p99 > 0.1, "tip-off p99 {}", a.tip_off_deg_s.p99);
    assert!(
        a.tip_off_deg_s.p01 <= a.tip_off_deg_s.p50 && a.tip_off_deg_s.p50 <= a.tip_off_deg_s.p99
    );
}

#[test]
fn percentiles_interpolate_order_statistics() {
    let v: Vec<f64> = (0..=100).map(f64::from).collect();
    let p = percentiles(&v);
    assert_eq!((p.p01, p.p50, p.p99), (1.0, 50.0, 99.0));
}
