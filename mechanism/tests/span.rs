//! The separation span (MuJoCo from the first release through the contact phase, then the
//! torque-free flight) gives what the full span gives within the integrator's error: the same
//! runs of a seeded study both ways, and the full span at half the timestep for scale (what is
//! left between them is round-off: the welded stack sits at rest in its equilibrium until the
//! first release, and nothing acts in the free flight).

use mechanism::study::{StudyConfig, StudyTolerances, run_study};
use mechanism::{EjectionModel, EjectionSettings, Span, StackDesign};

fn study(span: Span) -> mechanism::study::StudyResult {
    let cfg = StudyConfig {
        runs: 24,
        seed: 11,
        nominal_release_s: 0.196,
        duration_s: 0.3,
        stage: 1,
        tolerances: StudyTolerances {
            stiffness_rel_sigma: 0.05,
            free_length_sigma_m: 1e-4,
            release_sigma_s: 6e-3,
            cg_offset_sigma_m: 1e-3,
        },
        fuse: None,
        span,
    };
    run_study(&StackDesign::default_3u(), &cfg, &|_| {}).unwrap()
}

#[test]
fn separation_span_equals_full_span_run_by_run() {
    let (full, fast) = (study(Span::Full), study(Span::Separation));
    let mut recontacts = 0;
    for (a, b) in full.runs.iter().zip(&fast.runs) {
        let i = a.index;
        assert_eq!(a.release_times_s, b.release_times_s, "run {i}: same samples");
        let dv = (a.separation_velocity_m_s - b.separation_velocity_m_s).abs();
        assert!(dv < 1e-9 * a.separation_velocity_m_s, "run {i}: velocity {dv:e} m/s");
        let dw = (a.tip_off_deg_s - b.tip_off_deg_s).abs();
        assert!(dw < 1e-5, "run {i}: tip-off {dw:e} deg/s");
        let dc = (a.min_clearance_m - b.min_clearance_m).abs();
        assert!(dc < 1e-9, "run {i}: clearance {dc:e} m");
        assert_eq!(a.recontact, b.recontact, "run {i}: re-contact");
        recontacts += usize::from(a.recontact);
        let (ta, tb) = (a.switch_close_time_s.unwrap(), b.switch_close_time_s.unwrap());
        assert!((ta - tb).abs() < 1e-9, "run {i}: switch {ta} vs {tb}");
    }
    // The sample covers tipping runs, with and without re-contact.
    assert!(full.tip_off_deg_s.p99 > 20.0, "{:?}", full.tip_off_deg_s);
    assert!(recontacts > 0 && recontacts < full.runs.len(), "{recontacts} re-contacts");
}

#[test]
fn the_spans_differ_far_less_than_halving_the_timestep_moves_them() {
    let mut d = StackDesign::default_3u();
    d.stages[0].cg_offset_m[0] += 1e-3;
    d.interface.springs[0].stiffness_n_per_m *= 1.1;
    let run = |dt: f64, span: Span| {
        EjectionModel::from_design(&d, 1, dt)
            .unwrap()
            .run(&EjectionSettings {
                release_times_s: vec![0.1963, 0.2031],
                duration_s: 0.3,
                sample_every: 0,
                span,
            })
            .unwrap()
    };
    let (full, fast, half) =
        (run(1e-4, Span::Full), run(1e-4, Span::Separation), run(5e-5, Span::Full));
    assert!(fast.free_flight_from_s.is_some() && full.free_flight_from_s.is_none());
    let rate = |r: &mechanism::EjectionResult| {
        r.stage_tip_off_deg_s.iter().map(|w| w * w).sum::<f64>().sqrt()
    };
    let span_dw = (rate(&full) - rate(&fast)).abs();
    let step_dw = (rate(&full) - rate(&half)).abs();
    assert!(span_dw < 1e-3 * step_dw, "tip-off: spans {span_dw:e}, timestep {step_dw:e} deg/s");
    let span_dv = (full.separation_velocity_m_s - fast.separation_velocity_m_s).abs();
    let step_dv = (full.separation_velocity_m_s - half.separation_velocity_m_s).abs();
    assert!(span_dv < 1e-3 * step_dv, "velocity: spans {span_dv:e}, timestep {step_dv:e} m/s");
    // The free flight keeps energy and momentum as MuJoCo's steps did.
    assert!((fast.kinetic_energy_j - full.kinetic_energy_j).abs() < 1e-6 * full.kinetic_energy_j);
    assert!(fast.momentum_error_rel < 1e-12);
}

#[test]
fn a_retuned_model_is_the_compiled_one() {
    let d0 = StackDesign::default_3u();
    let mut model = EjectionModel::from_design_default(&d0, 1).unwrap();
    let settings = EjectionSettings {
        release_times_s: vec![0.1961, 0.2013],
        duration_s: 0.3,
        sample_every: 0,
        span: Span::Separation,
    };
    for (i, (k, l, cg)) in
        [(1.07, 2e-4, [8e-4, -3e-4]), (0.93, -1e-4, [-5e-4, 6e-4]), (1.0, 0.0, [0.0; 2])]
            .into_iter()
            .enumerate()
    {
        let mut d = d0.clone();
        d.interface.springs[i].stiffness_n_per_m *= k;
        d.interface.springs[(i + 1) % 4].free_length_m += l;
        d.stages[0].cg_offset_m[0] = cg[0];
        d.stages[0].cg_offset_m[1] = cg[1];
        model.retune(&d).unwrap();
        let a = model.run(&settings).unwrap();
        let b = EjectionModel::from_design_default(&d, 1).unwrap().run(&settings).unwrap();
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * (1.0 + x.abs());
        assert!(
            close(a.separation_velocity_m_s, b.separation_velocity_m_s),
            "case {i}: {} vs {} tip {:?} vs {:?} E {} vs {}",
            a.separation_velocity_m_s,
            b.separation_velocity_m_s,
            a.stage_tip_off_deg_s,
            b.stage_tip_off_deg_s,
            a.spring_energy_j,
            b.spring_energy_j
        );
        for ax in 0..3 {
            assert!(
                close(a.stage_tip_off_deg_s[ax], b.stage_tip_off_deg_s[ax]),
                "case {i}: {:?} vs {:?}",
                a.stage_tip_off_deg_s,
                b.stage_tip_off_deg_s
            );
        }
        assert!(
            close(a.min_clearance_m, b.min_clearance_m),
            "case {i}: {} vs {}",
            a.min_clearance_m,
            b.min_clearance_m
        );
        assert!(close(a.spring_energy_j, b.spring_energy_j), "case {i}");
    }
    // Anything a study does not sample needs a new compile.
    let mut heavier = d0.clone();
    heavier.stages[0].mass_kg *= 1.1;
    let e = model.retune(&heavier).unwrap_err().to_string();
    assert!(e.contains("compile a new model"), "{e}");
}
