//! Monte Carlo separation study: deterministic per seed, degenerates to the single ejection with
//! zero tolerances, and skew produces tip-off.

use mechanism::study::{FuseRelease, StudyConfig, StudyTolerances, percentiles, run_study};
use mechanism::{EjectionModel, EjectionSettings, Span, StackDesign};

fn config(runs: usize, tol: StudyTolerances) -> StudyConfig {
    StudyConfig {
        runs,
        seed: 7,
        nominal_release_s: 0.01,
        duration_s: 0.12,
        stage: 1,
        tolerances: tol,
        fuse: None,
        span: Span::Separation,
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
            span: Span::Separation,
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
    // Each spring's sampled rate and free length is recorded; their mean is the mean recorded.
    let springs = d.interface.springs.len();
    for r in &a.runs {
        assert_eq!(r.spring_stiffnesses_n_per_m.len(), springs);
        assert_eq!(r.spring_free_lengths_m.len(), springs);
        let mean = r.spring_stiffnesses_n_per_m.iter().sum::<f64>() / springs as f64;
        assert!((mean / r.mean_stiffness_n_per_m - 1.0).abs() < 1e-12);
        assert!(
            r.spring_stiffnesses_n_per_m.windows(2).any(|w| w[0] != w[1]),
            "sampled per spring"
        );
    }
}

#[test]
fn percentiles_interpolate_order_statistics() {
    let v: Vec<f64> = (0..=100).map(f64::from).collect();
    let p = percentiles(&v);
    assert_eq!((p.p01, p.p50, p.p99), (1.0, 50.0, 99.0));
}

/// The default scenario's fusing circuit: 4 F / 0.2 Ohm ultracapacitor at 4.4 V, two SS304 wires
/// 0.203 mm x 6.35 mm in parallel, vacuum (thesis 2.1, 2.4.1).
fn circuit() -> thermal_fuse::Design {
    thermal_fuse::Design::uniform(
        thermal_fuse::Capacitor::thesis(),
        0.0,
        thermal_fuse::Wire::thesis(),
        2,
        thermal_fuse::Topology::Parallel,
        thermal_fuse::Environment::Vacuum,
    )
}

fn fuse_config(runs: usize, d_sigma_m: f64, r_sigma_ohm: f64) -> (StudyConfig, f64) {
    let opts = thermal_fuse::SolverOptions::default();
    let t_nom = thermal_fuse::release(&circuit(), &opts).unwrap().stage_release_time_s().unwrap();
    let mut cfg = config(
        runs,
        StudyTolerances {
            stiffness_rel_sigma: 0.0,
            free_length_sigma_m: 0.0,
            release_sigma_s: 0.0,
            cg_offset_sigma_m: 0.0,
        },
    );
    cfg.duration_s = t_nom + 0.06;
    cfg.fuse = Some(FuseRelease {
        circuit: circuit(),
        options: opts,
        tolerances: thermal_fuse::Tolerances {
            diameter_sigma_m: d_sigma_m,
            contact_resistance_sigma_ohm: r_sigma_ohm,
        },
    });
    (cfg, t_nom)
}

/// Zero wire tolerances: every run releases both (identical, parallel) wires at the nominal
/// thermal-fuse time, so there is no skew and no tip-off (mirror symmetry).
#[test]
fn fuse_release_without_tolerances_is_the_nominal_transient() {
    let d = StackDesign::default_3u();
    let (cfg, t_nom) = fuse_config(3, 0.0, 0.0);
    let s = run_study(&d, &cfg, &|_| {}).unwrap();
    eprintln!("fuse nominal: release {t_nom} s, v_sep {}", s.runs[0].separation_velocity_m_s);
    for r in &s.runs {
        assert_eq!(r.release_times_s, vec![t_nom, t_nom]);
        assert_eq!(r.skew_s, 0.0);
        assert!(r.tip_off_deg_s < 1e-6, "tip-off {}", r.tip_off_deg_s);
    }
    assert_eq!(s.release_time_s.p50, t_nom);
}

/// Sampled wires: each run's release times are exactly the thermal-fuse transient of its sampled
/// wires; with only contact resistance scattered, the wire with the larger contact resistance
/// carries less current in the parallel string (same terminal voltage, higher branch
/// resistance), so it heats more slowly and releases later; the skew gives tip-off.
#[test]
fn fuse_release_follows_the_sampled_wires() {
    let d = StackDesign::default_3u();
    let opts = thermal_fuse::SolverOptions::default();
    let (cfg, _) = fuse_config(8, 2.5e-6, 5e-3);
    let s = run_study(&d, &cfg, &|_| {}).unwrap();
    assert_eq!(s, run_study(&d, &cfg, &|_| {}).unwrap(), "seeded");
    for r in &s.runs {
        let mut c = circuit();
        for (j, w) in c.wires.iter_mut().enumerate() {
            w.diameter_m = r.wire_diameters_m[j];
            w.contact_resistance_ohm = r.contact_resistances_ohm[j];
        }
        let o = thermal_fuse::release(&c, &opts).unwrap();
        let t: Vec<f64> = o.wires.iter().map(|w| w.release_time_s.unwrap()).collect();
        assert_eq!(r.release_times_s, t);
    }
    eprintln!(
        "fuse sampled: skew p50 {} ms p99 {} ms, tip-off p50 {} p99 {} deg/s",
        s.skew_s.p50 * 1e3,
        s.skew_s.p99 * 1e3,
        s.tip_off_deg_s.p50,
        s.tip_off_deg_s.p99
    );
    assert!(s.skew_s.p99 > 0.0 && s.tip_off_deg_s.p99 > 0.0);

    let (cfg, _) = fuse_config(8, 0.0, 5e-3);
    let s = run_study(&d, &cfg, &|_| {}).unwrap();
    let mut compared = 0;
    for r in &s.runs {
        let (ra, rb) = (r.contact_resistances_ohm[0], r.contact_resistances_ohm[1]);
        if (ra - rb).abs() > 1e-4 {
            let (ta, tb) = (r.release_times_s[0], r.release_times_s[1]);
            assert_eq!(ra > rb, ta > tb, "run {}: R {ra} {rb} Ohm, t {ta} {tb} s", r.index);
            compared += 1;
        }
    }
    assert!(compared >= 4, "only {compared} runs with distinct contact resistances");
}

#[test]
fn fuse_release_needs_one_circuit_wire_per_mechanism() {
    let d = StackDesign::default_3u();
    let (mut cfg, _) = fuse_config(2, 0.0, 0.0);
    if let Some(f) = &mut cfg.fuse {
        f.circuit.wires.pop();
    }
    let e = run_study(&d, &cfg, &|_| {}).unwrap_err().to_string();
    assert!(e.contains("fuse.circuit.wires"), "{e}");
}
