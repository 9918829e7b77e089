//! Thesis Fig 2-5 and VALIDATION.md's vibration row: first mode vs stage count, 2 and 4 SS304
//! mechanisms per stage, for each boundary condition, tolerance 0.5 %.
//!
//! Assumptions reproducing the row: SS304 wire 0.203 mm x 6.35 mm, E = 193 GPa (k = 9.84e5 N/m
//! per wire); wet stage = dry 0.1 kg + fuel F L / c = 0.64 mN x 500 h / (1000 s x g0) = 0.1175 kg
//! (ARCHITECTURE.md default scenario); dry stage 0.1 kg; lumped chain, wires carry tension and
//! compression (thesis eq 2.3, no casing).

use vibration::sweep::{SweepConfig, Verdict, first_mode_sweep};
use vibration::{Boundary, Chain, Interface, StiffnessBound, WireSpring};

use units::G0;

fn ss304() -> WireSpring {
    WireSpring {
        youngs_modulus_pa: 193e9,
        diameter_m: 0.203e-3,
        length_m: 6.35e-3,
        holding_strength_n: 16.3,
    }
}

fn wet_stage_kg() -> f64 {
    0.1 + 0.64e-3 * 500.0 * 3600.0 / (1000.0 * G0)
}

fn config(stage_mass_kg: f64) -> SweepConfig {
    SweepConfig {
        stage_mass_kg,
        wire: ss304(),
        casing_stiffness_per_mechanism_n_per_m: None,
        bus_mass_kg: 2.26,
        max_stages: 10,
        mechanisms: vec![2, 4],
        requirement_hz: 100.0,
    }
}

fn close(value: f64, published: f64, tol: f64) -> bool {
    ((value - published) / published).abs() <= tol
}

#[test]
fn wet_stages_on_fixed_base_with_two_mechanisms_fail_from_eight_stages() {
    let sweep = first_mode_sweep(&config(wet_stage_kg())).unwrap();
    let f1 = sweep.case(1, 2, "fixed").unwrap().first_mode_hz.unwrap();
    let f10 = sweep.case(10, 2, "fixed").unwrap().first_mode_hz.unwrap();
    assert!(close(f1, 479.0, 5e-3), "1 stage: {f1} Hz");
    assert!(close(f10, 71.5, 5e-3), "10 stages: {f10} Hz");
    let series = sweep
        .series()
        .into_iter()
        .find(|s| s.mechanisms == 2 && s.boundary == Boundary::FixedBase)
        .unwrap();
    assert!(!series.all_pass);
    assert_eq!(series.first_failing_stages, Some(8));
    assert_eq!(sweep.case(7, 2, "fixed").unwrap().verdict, Verdict::Pass);
    assert_eq!(sweep.case(8, 2, "fixed").unwrap().verdict, Verdict::Fail);
}

#[test]
fn free_free_stack_always_above_100_hz_min_150_and_212() {
    let sweep = first_mode_sweep(&config(wet_stage_kg())).unwrap();
    for (mech, published) in [(2, 150.0), (4, 212.0)] {
        let s = sweep
            .series()
            .into_iter()
            .find(|s| s.mechanisms == mech && s.boundary == Boundary::FreeFree)
            .unwrap();
        assert!(s.all_pass, "{mech} mechanisms");
        let min = s.min_first_mode_hz.unwrap();
        assert!(close(min, published, 5e-3), "{mech} mech: min {min} Hz");
        assert_eq!(s.stages_at_min, Some(10));
    }
    // One free stage has no elastic mode at all.
    assert_eq!(sweep.case(1, 2, "free").unwrap().verdict, Verdict::NoElasticMode);
}

#[test]
fn dry_stages_on_fixed_base_always_above_100_hz_min_105() {
    let sweep = first_mode_sweep(&config(0.1)).unwrap();
    let s = sweep
        .series()
        .into_iter()
        .find(|s| s.mechanisms == 2 && s.boundary == Boundary::FixedBase)
        .unwrap();
    assert!(s.all_pass);
    let min = s.min_first_mode_hz.unwrap();
    assert!(close(min, 105.0, 5e-3), "min {min} Hz");
}

#[test]
fn four_mechanisms_raise_every_mode_by_sqrt_two_and_bus_lies_between() {
    let sweep = first_mode_sweep(&config(wet_stage_kg())).unwrap();
    for n in 1..=10 {
        for b in ["fixed", "free", "bus"] {
            let (f2, f4) = (
                sweep.case(n, 2, b).unwrap().first_mode_hz,
                sweep.case(n, 4, b).unwrap().first_mode_hz,
            );
            if let (Some(f2), Some(f4)) = (f2, f4) {
                assert!((f4 / f2 - 2f64.sqrt()).abs() < 1e-10, "{b} n={n}");
            }
        }
        // A finite bus is between a rigid base (infinite bus) and no bus at all.
        let fixed = sweep.case(n, 2, "fixed").unwrap().first_mode_hz.unwrap();
        let bus = sweep.case(n, 2, "bus").unwrap().first_mode_hz.unwrap();
        assert!(bus > fixed, "n={n}: bus {bus} vs fixed {fixed}");
        if let Some(free) = sweep.case(n, 2, "free").unwrap().first_mode_hz {
            assert!(free > bus, "n={n}");
        }
    }
}

#[test]
fn casing_bound_scales_uniform_chain_by_stiffness_ratio() {
    // Upper bound: wires + casing in parallel; a uniform chain's modes scale with sqrt(k).
    let kc = 5e6;
    let mut cfg = config(wet_stage_kg());
    cfg.casing_stiffness_per_mechanism_n_per_m = Some(kc);
    let sweep = first_mode_sweep(&cfg).unwrap();
    let kw = ss304().stiffness_n_per_m();
    let ratio = ((kw + kc) / kw).sqrt();
    for c in &sweep.cases {
        if let (Some(lo), Some(hi)) = (c.first_mode_hz, c.first_mode_with_casing_hz) {
            assert!((hi / lo - ratio).abs() < 1e-10);
        }
    }
    // With that casing, the failing fixed-base case passes: the thesis' "real modes are higher".
    let c = sweep.case(10, 2, "fixed").unwrap();
    assert_eq!(c.verdict, Verdict::Fail);
    assert_eq!(c.verdict_with_casing, Some(Verdict::Pass));
}

#[test]
fn interface_builder_agrees_with_explicit_stiffness() {
    let i = Interface {
        wire: ss304(),
        mechanisms: 2,
        casing_stiffness_per_mechanism_n_per_m: None,
        preload_n: 0.0,
    };
    let a =
        Chain::with_interface(vec![0.2; 3], &i, StiffnessBound::TensionOnly, Boundary::FixedBase)
            .unwrap();
    let b = Chain::uniform(3, 0.2, 2.0 * ss304().stiffness_n_per_m(), Boundary::FixedBase).unwrap();
    assert_eq!(a, b);
}

#[test]
fn bad_sweep_inputs_are_errors() {
    let mut cfg = config(0.2);
    cfg.max_stages = 0;
    assert!(first_mode_sweep(&cfg).is_err());
    let mut cfg = config(0.2);
    cfg.requirement_hz = f64::NAN;
    assert!(first_mode_sweep(&cfg).is_err());
    let mut cfg = config(0.2);
    cfg.mechanisms = vec![2, 0];
    assert!(first_mode_sweep(&cfg).is_err());
}
