//! Stack mass and volume (thesis eqs 3.39-3.47): the VALIDATION.md rows for thesis Table 3.2,
//! Table 4.2 and the nine-stage example of thesis Fig. 3-16.

use staging::analytic::{Pointing, StageStack};
use staging::sizing::{
    Envelope, NEA_TARGETS, StageHardware, escape_design, firing_time_days, nea_table, size_stack,
};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// VALIDATION.md "thesis Table 3.2, minimum performance": 8 stages; 1.900 kg, 1.898U (stage
/// height 19.98 mm), 157.4 d = N_raw x L; 0.5 %.
///
/// Assumptions: paper Table 1 stack (4 kg, 0.1 kg dry, 0.64 mN, 1000 s, 500 h), fuel per stage
/// F L / c, the thesis' iEPS component heights (1.6 mm board, 2 x 2.5 mm caps, 2.5 mm head,
/// 8 tanks of 9 cm^2, 1.5 g/cc, PPU 160 g / 3 cm), escape Delta-V from paper eq. 26 with the
/// angular-pointing S = 0.7555 at GEO, stages from paper eq. 7, "escape time" = N_raw L.
#[test]
fn thesis_table_3_2_minimum_performance() {
    let d = escape_design(
        &StageStack::baseline(),
        &StageHardware::ieps(),
        &Envelope::cubesat_3u(),
        Pointing::Angular,
    )
    .unwrap();
    assert!(rel(d.delta_v_m_s, 2695.0) < 0.002, "dV {}", d.delta_v_m_s);
    assert!(rel(d.stages.raw, 7.55) < 0.005, "N raw {}", d.stages.raw);
    assert_eq!(d.stages.rounded, 8);
    assert!(rel(d.sizing.stage_height_m, 19.98e-3) < 0.005);
    assert!(rel(d.sizing.system_mass_kg, 1.900) < 0.005, "{}", d.sizing.system_mass_kg);
    assert!(rel(d.sizing.system_volume_u(), 1.898) < 0.005);
    assert!(rel(firing_time_days(&d), 157.4) < 0.005, "{} d", firing_time_days(&d));
    // Published, rounded: 1.9 kg, 1.9U, 157 days; payload 2.1 kg and 1.1U.
    assert!(rel(d.sizing.payload_mass_kg, 2.1) < 0.005);
    assert!(rel(d.sizing.payload_volume_u(), 1.1) < 0.01);
    // The exact count agrees with the rounded closed form here.
    assert_eq!(d.stages_exact, Some(8));
}

/// VALIDATION.md "thesis Table 3.2, target performance": 2538 m/s, 1.047 stages, 1.178U,
/// 43.6 d; 0.5 %. And "target mass": the thesis prints 1.3 kg, but eqs 3.39-3.40 with the
/// stated 0.1 kg dry mass give 1.11 kg (1.31 kg needs a 0.2 kg stage dry mass); we report the
/// equations' value and pin both here.
///
/// Assumptions: 2.56 mN, 2500 s, 1000 h, 0.1 kg dry stages, same hardware and escape Delta-V
/// method as the minimum case.
#[test]
fn thesis_table_3_2_target_performance() {
    let stack = StageStack::target_performance();
    let hw = StageHardware::ieps();
    let env = Envelope::cubesat_3u();
    let d = escape_design(&stack, &hw, &env, Pointing::Angular).unwrap();
    assert!(rel(d.delta_v_m_s, 2538.0) < 0.005, "dV {}", d.delta_v_m_s);
    assert!(rel(d.stages.raw, 1.047) < 0.005, "N raw {}", d.stages.raw);
    assert_eq!(d.stages.rounded, 2);
    assert!(rel(d.sizing.system_volume_u(), 1.178) < 0.005);
    assert!(rel(firing_time_days(&d), 43.6) < 0.005);
    // Our mass: 1.11 kg, not the printed 1.3 kg.
    assert!(rel(d.sizing.system_mass_kg, 1.112) < 0.005, "{}", d.sizing.system_mass_kg);
    assert!(rel(d.sizing.system_mass_kg, 1.3) > 0.1);
    // The printed value follows with a 0.2 kg dry mass (same count, same volume).
    let mut heavy = stack;
    heavy.stage_dry_mass = 0.2;
    let h = escape_design(&heavy, &hw, &env, Pointing::Angular).unwrap();
    assert_eq!(h.stages.rounded, 2);
    assert!(rel(h.sizing.system_mass_kg, 1.31) < 0.005, "{}", h.sizing.system_mass_kg);
}

/// VALIDATION.md "thesis Table 4.2": all stage counts exact; 9 stages leave 1.883 kg / 0.902U,
/// 10 stages 1.665 kg / 0.702U; 0.5 %.
///
/// Assumptions: the table's Delta-V column taken as data; stage counts from paper eq. 7 rounded
/// up with the minimum (Table 1) and target (2.56 mN, 2500 s, 1000 h) stacks, 0.1 kg dry mass;
/// sizing as in Table 3.2 on a 4 kg, 3U CubeSat.
#[test]
fn thesis_table_4_2() {
    let hw = StageHardware::ieps();
    let env = Envelope::cubesat_3u();
    let rows =
        nea_table(&StageStack::baseline(), &StageStack::target_performance(), &hw, &env).unwrap();
    assert_eq!(rows.len(), 12);
    for r in &rows {
        let (min_n, tgt_n) = r.target.published_stages;
        assert_eq!(r.minimum.stages.rounded, min_n, "{}", r.target.name);
        assert_eq!(r.target_performance.stages.rounded, tgt_n, "{}", r.target.name);
        // Minimum-performance payload mass and volume match the published columns to their
        // printed precision (0.01 kg, 0.01U).
        let (pm, _) = r.target.published_payload_mass_kg;
        let (pv, tv) = r.target.published_payload_volume_u;
        assert!((r.minimum.sizing.payload_mass_kg - pm).abs() < 0.006, "{}", r.target.name);
        assert!((r.minimum.sizing.payload_volume_u() - pv).abs() < 0.006);
        assert!((r.target_performance.sizing.payload_volume_u() - tv).abs() < 0.006);
        // Target payload mass: 2.888 kg from the equations with 0.1 kg dry stages; the
        // printed 2.69 kg is the 0.2 kg dry-mass value (same discrepancy as Table 3.2).
        assert!(rel(r.target_performance.sizing.payload_mass_kg, 2.888) < 0.005);
    }
    let ten = &rows[0].minimum.sizing;
    assert_eq!(ten.stages, 10);
    assert!(rel(ten.payload_mass_kg, 1.665) < 0.005);
    assert!(rel(ten.payload_volume_u(), 0.702) < 0.005);
    assert_eq!(NEA_TARGETS[0].name, "2009 BD");
}

/// Thesis Fig. 3-16 text: "a nine stage system ... allows for a 1.9 kg payload with a volume of
/// 0.9U": 1.883 kg / 0.902U (VALIDATION.md Table 4.2 row).
#[test]
fn nine_stage_payload() {
    let s = size_stack(
        &StageStack::baseline().with_stages(9),
        &StageHardware::ieps(),
        &Envelope::cubesat_3u(),
    )
    .unwrap();
    assert!(rel(s.payload_mass_kg, 1.883) < 0.005, "{}", s.payload_mass_kg);
    assert!(rel(s.payload_volume_u(), 0.902) < 0.005, "{}", s.payload_volume_u());
    assert!(s.fits());
}

/// Mass and height are affine in the stage count with slopes m_wet and h_S (eqs 3.40, 3.46),
/// and mass + payload is conserved (= m_0).
#[test]
fn sizing_is_affine_and_conserves_mass() {
    let hw = StageHardware::ieps();
    let env = Envelope::cubesat_3u();
    let base = StageStack::baseline();
    let s1 = size_stack(&base.with_stages(1), &hw, &env).unwrap();
    for n in 1..=14 {
        let s = size_stack(&base.with_stages(n), &hw, &env).unwrap();
        let k = f64::from(n - 1);
        assert!((s.system_mass_kg - (s1.system_mass_kg + k * s1.stage_wet_mass_kg)).abs() < 1e-12);
        assert!((s.system_height_m - (s1.system_height_m + k * s1.stage_height_m)).abs() < 1e-12);
        assert!((s.system_mass_kg + s.payload_mass_kg - base.initial_mass).abs() < 1e-12);
        assert!((s.system_volume_m3 + s.payload_volume_m3 - env.volume_m3).abs() < 1e-15);
        // 14 stages no longer fit in 3U.
        assert_eq!(s.fits(), n <= 13, "n = {n}");
    }
}

#[test]
fn bad_hardware_is_an_error() {
    let mut hw = StageHardware::ieps();
    hw.propellant_density_kg_m3 = 0.0;
    let e = size_stack(&StageStack::baseline(), &hw, &Envelope::cubesat_3u()).unwrap_err();
    assert!(e.to_string().contains("propellant_density"), "{e}");
}
