//! MuJoCo against rapier3d-f64 on the spring ejection (issue 7 "rapier3d cross-check"): the two
//! engines agree within 1 % on separation velocity and 5 % on tip-off rate, and each alone meets
//! the closed form `v_rel = sqrt(2 E / mu)` (0.5 %) and conserves momentum (1e-9 relative).

use mechanism::rapier::{CrossCheck, RapierEjection, RapierResult, compare};
use mechanism::{EjectionModel, EjectionResult, EjectionSettings, Span, StackDesign};

fn reduced_mass(d: &StackDesign, k: usize) -> f64 {
    let m = d.stages[k - 1].mass_kg;
    let mb = d.remaining_mass_kg(k);
    m * mb / (m + mb)
}

fn both(
    d: &StackDesign,
    k: usize,
    times: &[f64],
    duration_s: f64,
) -> (EjectionResult, RapierResult, CrossCheck) {
    let s = EjectionSettings {
        release_times_s: times.to_vec(),
        duration_s,
        sample_every: 0,
        span: Span::Full,
    };
    let mj = EjectionModel::from_design_default(d, k).unwrap().run(&s).unwrap();
    let ra = RapierEjection::from_design_default(d, k).unwrap().run(&s).unwrap();
    let c = compare(&mj, &ra);
    eprintln!(
        "stage_{k} release {times:?}: v_sep MuJoCo {} rapier {} m/s ({:+.2e}); |w| {:?} deg/s \
         ({:?}); bus w_y {} / {} deg/s; dp {:?}; KE {:?} J of {:?} J; wire drift {:.1e} m",
        c.separation_velocity_m_s[0],
        c.separation_velocity_m_s[1],
        c.separation_velocity_rel_diff,
        c.tip_off_deg_s,
        c.tip_off_rel_diff,
        mj.bus_tip_off_deg_s[1],
        ra.bus_tip_off_deg_s[1],
        c.momentum_error_rel,
        c.kinetic_energy_j,
        c.spring_energy_j,
        ra.wire_drift_m,
    );
    (mj, ra, c)
}

/// Each engine alone on a symmetric release: `sqrt(2 E / mu)` within 0.5 %, momentum to 1e-9,
/// the spring energy ends up as kinetic energy (0.5 %), the masses are the design's.
fn check_engine_symmetric(
    name: &str,
    d: &StackDesign,
    v: f64,
    e: f64,
    ke: f64,
    dp: f64,
    m: [f64; 2],
) {
    let mu = reduced_mass(d, 1);
    let v_closed = (2.0 * e / mu).sqrt();
    assert!((v / v_closed - 1.0).abs() < 5e-3, "{name}: v_rel {v} vs sqrt(2E/mu) {v_closed}");
    let v_nominal = (2.0 * d.preload_energy_j() / mu).sqrt();
    assert!((v / v_nominal - 1.0).abs() < 5e-3, "{name}: v_rel {v} vs nominal {v_nominal}");
    assert!(dp < 1e-9, "{name}: momentum {dp:e}");
    assert!((ke / e - 1.0).abs() < 5e-3, "{name}: KE {ke} J vs spring energy {e} J");
    assert!((m[0] / d.stages[0].mass_kg - 1.0).abs() < 1e-12, "{name}: stage mass {}", m[0]);
    assert!((m[1] / d.remaining_mass_kg(1) - 1.0).abs() < 1e-12, "{name}: bus mass {}", m[1]);
}

/// (a) The default stack, both wires released together (what the default fusing circuit of
/// identical parallel wires does). The tip-off is zero by mirror symmetry: MuJoCo gives exactly 0;
/// rapier's Gauss-Seidel joint solver handles wire a before wire b, which leaves ~1e-6 deg/s
/// (1e-5 deg/s bound, 5e-7 of the 2 ms skew's rate below), so the 5 % tip-off agreement is judged
/// on the absolute difference here.
#[test]
fn symmetric_release_engines_agree_and_meet_closed_form() {
    let d = StackDesign::default_3u();
    let (mj, ra, c) = both(&d, 1, &[0.01, 0.01], 0.2);
    check_engine_symmetric(
        "MuJoCo",
        &d,
        mj.separation_velocity_m_s,
        mj.spring_energy_j,
        mj.kinetic_energy_j,
        mj.momentum_error_rel,
        [mj.stage_mass_kg, mj.bus_mass_kg],
    );
    check_engine_symmetric(
        "rapier",
        &d,
        ra.separation_velocity_m_s,
        ra.spring_energy_j,
        ra.kinetic_energy_j,
        ra.momentum_error_rel,
        [ra.stage_mass_kg, ra.bus_mass_kg],
    );
    assert!(c.separation_velocity_rel_diff.abs() < 1e-2, "{c:?}");
    assert!(c.tip_off_rel_diff.is_none(), "MuJoCo symmetric tip-off {}", c.tip_off_deg_s[0]);
    assert!(c.tip_off_abs_diff_deg_s < 1e-5, "tip-off difference {}", c.tip_off_abs_diff_deg_s);
    assert!(c.separation_agrees() && c.tip_off_agrees(5.0));
    for w in ra.stage_tip_off_deg_s.iter().chain(&ra.bus_tip_off_deg_s) {
        assert!(w.abs() < 1e-5, "rapier symmetric tip-off {w} deg/s");
    }
    // The same spring energy at release (MuJoCo's soft wires shorten the springs by micrometres).
    assert!((c.spring_energy_j[1] / c.spring_energy_j[0] - 1.0).abs() < 5e-3, "{c:?}");
    // Momentum split: Delta-v in the inverse mass ratio in both.
    let ratio = -ra.stage_delta_v_m_s[2] / ra.bus_delta_v_m_s[2];
    assert!((ratio / (ra.bus_mass_kg / ra.stage_mass_kg) - 1.0).abs() < 1e-6, "ratio {ratio}");
    assert!(!ra.recontact && !mj.recontact);
    // Routing switch and springs free at nearly the same time (one step is 0.1 ms).
    let (ts, tr) = (mj.switch_close_time_s.unwrap(), ra.switch_close_time_s.unwrap());
    assert!((ts - tr).abs() <= 2e-4 + 1e-12, "switch MuJoCo {ts} s rapier {tr} s");
    let (fs, fr) = (mj.springs_free_time_s.unwrap(), ra.springs_free_time_s.unwrap());
    assert!((fs - fr).abs() <= 2e-4 + 1e-12, "springs free MuJoCo {fs} s rapier {fr} s");
    assert!(ra.wire_drift_m < 1e-8, "rapier wire drift {} m", ra.wire_drift_m);
}

/// (b) Skewed release, wire b 2 ms after wire a: the stage tips about y. Separation velocity
/// within 1 %, tip-off rate within 5 % (magnitude and the y component), the bus's reaction too.
#[test]
fn skewed_release_engines_agree() {
    let d = StackDesign::default_3u();
    let (mj, ra, c) = both(&d, 1, &[0.01, 0.012], 0.2);
    assert!(c.separation_velocity_rel_diff.abs() < 1e-2, "{c:?}");
    let rel = c.tip_off_rel_diff.expect("skewed release tips the stage");
    assert!(
        rel.abs() < 5e-2,
        "tip-off MuJoCo {} rapier {} deg/s",
        c.tip_off_deg_s[0],
        c.tip_off_deg_s[1]
    );
    assert!(c.tip_off_deg_s[0] > 1.0, "a 2 ms skew tips the stage by degrees per second");
    assert!(c.separation_agrees() && c.tip_off_agrees(5.0));
    let (wm, wr) = (mj.stage_tip_off_deg_s[1], ra.stage_tip_off_deg_s[1]);
    assert!((wr / wm - 1.0).abs() < 5e-2, "stage w_y MuJoCo {wm} rapier {wr}");
    let (bm, br) = (mj.bus_tip_off_deg_s[1], ra.bus_tip_off_deg_s[1]);
    assert!((br / bm - 1.0).abs() < 5e-2, "bus w_y MuJoCo {bm} rapier {br}");
    assert!(mj.momentum_error_rel < 1e-9 && ra.momentum_error_rel < 1e-9, "{c:?}");
    assert!((c.kinetic_energy_j[1] / c.kinetic_energy_j[0] - 1.0).abs() < 1e-2, "{c:?}");
}

/// CG offset (2 mm on x) and a skew of the other sign on the innermost stage (springs seated in
/// the bus): the mass geometry of both models agrees too.
#[test]
fn cg_offset_innermost_stage_engines_agree() {
    let mut d = StackDesign::default_3u();
    let k = d.stage_count();
    d.stages[k - 1].cg_offset_m = [2e-3, 0.0, 1e-3];
    let (mj, ra, c) = both(&d, k, &[0.0105, 0.01], 0.2);
    assert!(c.separation_velocity_rel_diff.abs() < 1e-2, "{c:?}");
    let rel = c.tip_off_rel_diff.expect("tips");
    assert!(
        rel.abs() < 5e-2,
        "tip-off MuJoCo {} rapier {} deg/s",
        c.tip_off_deg_s[0],
        c.tip_off_deg_s[1]
    );
    assert!(mj.momentum_error_rel < 1e-9 && ra.momentum_error_rel < 1e-9, "{c:?}");
    assert!((ra.bus_mass_kg / d.remaining_mass_kg(k) - 1.0).abs() < 1e-12);
}

#[test]
fn rapier_rejects_bad_input() {
    let d = StackDesign::default_3u();
    assert!(RapierEjection::from_design_default(&d, 0).is_err());
    assert!(RapierEjection::from_design_default(&d, 9).is_err());
    let m = RapierEjection::from_design_default(&d, 1).unwrap();
    let bad = |times: Vec<f64>, duration_s| {
        m.run(&EjectionSettings {
            release_times_s: times,
            duration_s,
            sample_every: 0,
            span: Span::Full,
        })
        .is_err()
    };
    assert!(bad(vec![0.01], 0.1), "one release time for two wires");
    assert!(bad(vec![0.01, 0.2], 0.1), "release after the span");
    assert!(bad(vec![0.01, 0.01], 0.0), "zero span");
    assert!(bad(vec![0.01, f64::NAN], 0.1), "NaN release");
}

/// Why the rapier model runs one substep: with `n` substeps rapier re-applies the spring force
/// (held over the step) in each substep, `x' = x + h v + h^2 a (n + 1) / (2 n)`, a map of
/// determinant `1 + h^2 w^2 (n - 1) / (2 n)` for a spring: energy is gained at every step of the
/// push. With 4 substeps the kinetic energy ends ~0.6 % above the spring energy (separation
/// velocity +0.3 %, beyond the 0.5 % closed-form budget in energy); with 1 it is symplectic Euler,
/// as MuJoCo's, and the books close to 1e-4.
#[test]
fn substeps_add_energy_one_substep_does_not() {
    use mechanism::rapier::{RAPIER_TIMESTEP_S, RapierSolver};
    let d = StackDesign::default_3u();
    let s = EjectionSettings {
        release_times_s: vec![0.01, 0.01],
        duration_s: 0.1,
        sample_every: 0,
        span: Span::Full,
    };
    let run = |substeps| {
        let solver = RapierSolver { substeps, ..RapierSolver::default() };
        let r = RapierEjection::new(&d, 1, RAPIER_TIMESTEP_S, solver).unwrap().run(&s).unwrap();
        r.kinetic_energy_j / r.spring_energy_j - 1.0
    };
    let (one, four) = (run(1), run(4));
    eprintln!("KE/E - 1: 1 substep {one:e}, 4 substeps {four:e}");
    assert!(one.abs() < 1e-4, "1 substep: {one:e}");
    assert!(four > 3e-3 && four < 1e-2, "4 substeps: {four:e}");
}
