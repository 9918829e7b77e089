//! Spring ejection in MuJoCo against closed forms and conservation laws (VALIDATION.md
//! "cross-checks with no published number": spring ejection rows).

use mechanism::{EjectionModel, EjectionSettings, Span, StackDesign};

fn reduced_mass(d: &StackDesign, k: usize) -> f64 {
    let m = d.stages[k - 1].mass_kg;
    let mb = d.remaining_mass_kg(k);
    m * mb / (m + mb)
}

/// Symmetric release of both wires of the default stack: all spring energy goes into the relative
/// translation, `v_rel = sqrt(2 E / mu)` (energy and momentum conservation of two free bodies),
/// no tip-off (mirror symmetry), momentum conserved (internal forces only).
#[test]
fn symmetric_release_matches_energy_closed_form() {
    let d = StackDesign::default_3u();
    let model = EjectionModel::from_design_default(&d, 1).unwrap();
    let r = model
        .run(&EjectionSettings {
            release_times_s: vec![0.01, 0.01],
            duration_s: 0.2,
            sample_every: 0,
            span: Span::Full,
        })
        .unwrap();
    let mu = reduced_mass(&d, 1);
    // The soft wire constraints shorten the held springs by micrometres; the energy at release is
    // what is stored at the actual lengths, within 0.5 % of the nominal k d^2 / 2.
    let e_nominal = d.preload_energy_j();
    assert!(
        (r.spring_energy_j / e_nominal - 1.0).abs() < 5e-3,
        "E {} vs {}",
        r.spring_energy_j,
        e_nominal
    );
    let v = (2.0 * r.spring_energy_j / mu).sqrt();
    let rel = (r.separation_velocity_m_s / v - 1.0).abs();
    assert!(rel < 5e-3, "v_rel {} vs sqrt(2E/mu) {} ({rel:e})", r.separation_velocity_m_s, v);
    let v_nom = (2.0 * e_nominal / mu).sqrt();
    eprintln!(
        "symmetric: v_rel {} m/s vs {v} ({rel:e}); tip-off {:?}; dp {:e}; KE/E {}; switch {:?} s; free {:?} s",
        r.separation_velocity_m_s,
        r.stage_tip_off_deg_s,
        r.momentum_error_rel,
        r.kinetic_energy_j / r.spring_energy_j,
        r.switch_close_time_s,
        r.springs_free_time_s
    );
    assert!((r.separation_velocity_m_s / v_nom - 1.0).abs() < 5e-3, "vs nominal {v_nom}");
    for w in r.stage_tip_off_deg_s.iter().chain(&r.bus_tip_off_deg_s) {
        assert!(w.abs() < 1e-6, "tip-off {w} deg/s");
    }
    assert!(r.momentum_error_rel < 1e-9, "momentum {:e}", r.momentum_error_rel);
    // Energy books: kinetic energy at the end equals the spring energy released.
    assert!(
        (r.kinetic_energy_j / r.spring_energy_j - 1.0).abs() < 5e-3,
        "KE {}",
        r.kinetic_energy_j
    );
    assert!(!r.recontact);
    // Momentum split: stage and bus Delta-V in the inverse mass ratio.
    let ratio = -r.stage_delta_v_m_s[2] / r.bus_delta_v_m_s[2];
    assert!((ratio / (r.bus_mass_kg / r.stage_mass_kg) - 1.0).abs() < 1e-6, "ratio {ratio}");
    // The switch closes once the gap has grown by the plunger travel; springs free later.
    let ts = r.switch_close_time_s.unwrap();
    let tf = r.springs_free_time_s.unwrap();
    assert!(ts > 0.01 && ts < tf, "switch {ts} s, springs free {tf} s");
    assert!(r.time_to_clear_s[0].is_some());
    // parry3d and MuJoCo's own geom distance agree on the box-box clearance.
    assert!(
        r.clearance_disagreement_m < 1e-6,
        "clearance disagreement {}",
        r.clearance_disagreement_m
    );
    assert!(
        (r.min_clearance_m - d.interface.standoff_m).abs() < 1e-4,
        "min clearance {}",
        r.min_clearance_m
    );
}

/// Skewed release: wire a (x = +a/2) first, wire b (x = -a/2) `dt` later. While b holds, the
/// springs' force F turns the stage about b: angular impulse ~ F (a/2) dt about the pivot, so
/// omega ~ F (a/2) dt / I with I the stage's moment of inertia about the pivot (parallel axes).
/// Springs sit near the axis (+-5 mm) so their restoring torque over the push is negligible, as
/// the estimate assumes; small skew (dt = 0.5 ms against a ~16 ms push).
#[test]
fn skewed_release_tip_off_matches_first_order_estimate() {
    let mut d = StackDesign::default_3u();
    for (sp, p) in d.interface.springs.iter_mut().zip([
        [5e-3, 5e-3],
        [-5e-3, 5e-3],
        [-5e-3, -5e-3],
        [5e-3, -5e-3],
    ]) {
        sp.position_m = p;
    }
    let dt = 5e-4;
    let model = EjectionModel::from_design_default(&d, 1).unwrap();
    let r = model
        .run(&EjectionSettings {
            release_times_s: vec![0.01, 0.01 + dt],
            duration_s: 0.15,
            sample_every: 0,
            span: Span::Full,
        })
        .unwrap();
    let st = &d.stages[0];
    let half_a = d.interface.wire_positions_m[0][0].abs();
    let h = st.size_m[2];
    let i_pivot = st.inertia_kg_m2[1] + st.mass_kg * (half_a * half_a + h * h / 4.0);
    let est = (d.preload_force_n() * half_a * dt / i_pivot).to_degrees();
    let w = r.stage_tip_off_deg_s[1].abs();
    eprintln!("skewed: tip-off {w} deg/s vs estimate {est} deg/s; dp {:e}", r.momentum_error_rel);
    assert!((w / est - 1.0).abs() < 0.2, "tip-off {w} deg/s vs estimate {est} deg/s");
    assert!(r.stage_tip_off_deg_s[0].abs() < 1e-6 * w && r.stage_tip_off_deg_s[2].abs() < 1e-6 * w);
    assert!(r.momentum_error_rel < 1e-9, "momentum {:e}", r.momentum_error_rel);
}
