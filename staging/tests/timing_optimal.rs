//! Optimal stage timing (thesis section 3.3.1): the VALIDATION.md row at 2 km/s and the
//! properties of the closed form against the exhaustive corner enumeration of the LP.

use proptest::prelude::*;
use staging::analytic::{self, StageStack};
use staging::timing::{
    TimingProblem, closed_form_schedule, corner_enumeration_schedule, lambda_n,
    minimum_stages_no_fuel, optimal_schedule, savings, standard_schedule,
};

use staging::constants::HOUR;

/// Minimum-performance iEPS on a 3U CubeSat (paper Table 1): 4 kg, 0.1 kg dry stages, 0.64 mN,
/// 500 h.
fn minimum_performance(stages: usize, delta_v: f64) -> TimingProblem {
    TimingProblem {
        initial_mass_kg: 4.0,
        stage_dry_mass_kg: 0.1,
        thrust_n: 0.64e-3,
        lifetime_s: 500.0 * HOUR,
        stages,
        delta_v_m_s: delta_v,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// VALIDATION.md "optimal stage timing, 2 km/s (thesis 3.3.1)": 7 stages, t1/L = 0.355,
/// lambda_N 0.1765, max saving 88.2 h of a 3225.7 h total, available saving 48.4 h; 0.5 %.
///
/// Assumptions that reproduce it: fuel mass flow neglected (thesis eq. 3.78); the stage count is
/// the thesis' eq. 3.36 rounded up (6.47 -> 7), which here equals the exact no-fuel minimum; the
/// "maximum saving" is eq. 3.89 with a whole lifetime moved (lambda_N L); the "total" is the
/// conventional schedule (every stage to end of life, stage 7 partial); the saving actually
/// available at exactly 2 km/s is that total minus the LP optimum.
#[test]
fn thesis_two_km_s_row() {
    let dv = 2000.0;
    let n = minimum_stages_no_fuel(4.0, 0.1, 0.64e-3, 500.0 * HOUR, dv, 50).unwrap();
    assert_eq!(n, 7);
    let eq_3_36 = analytic::stages_required_no_fuel(&StageStack::baseline(), dv).unwrap();
    assert!((eq_3_36.raw - 6.47).abs() < 0.005, "eq 3.36 raw {}", eq_3_36.raw);
    assert_eq!(eq_3_36.rounded as usize, n);
    let p = minimum_performance(n, dv);

    let closed = closed_form_schedule(&p).unwrap();
    let t1_over_l = closed.firing_times_s[0] / p.lifetime_s;
    assert!(rel(t1_over_l, 0.355) < 0.005, "t1/L = {t1_over_l}");
    // Fig. 3-22: all stages but the first at their lifetime.
    for t in &closed.firing_times_s[1..] {
        assert_eq!(*t, p.lifetime_s);
    }

    let lam = lambda_n(&p).unwrap();
    assert!(rel(lam, 0.1765) < 0.005, "lambda_N = {lam}");

    let s = savings(&p).unwrap();
    let max_h = s.max_saving_s / HOUR;
    let total_h = s.standard.total_s / HOUR;
    let avail_h = s.available_saving_s / HOUR;
    assert!(rel(max_h, 88.2) < 0.005, "max saving {max_h} h");
    assert!(rel(total_h, 3225.7) < 0.005, "total {total_h} h");
    assert!(rel(avail_h, 48.4) < 0.005, "available saving {avail_h} h");
    // The thesis' rounded "90 h of ~3200 h" is within 3 % / 1 %.
    assert!(rel(max_h, 90.0) < 0.03 && rel(total_h, 3200.0) < 0.01);
    // Both schedules give exactly the mission Delta-V.
    assert!(rel(s.standard.delta_v_m_s, dv) < 1e-12);
    assert!(rel(s.optimal.delta_v_m_s, dv) < 1e-12);
}

/// Eq. 3.88-3.89: the optimum's total falls by lambda_N per unit of extra lifetime on the last
/// stage (linear problem: finite changes are exact while the same constraints stay active).
#[test]
fn lambda_n_is_the_sensitivity_to_the_last_stage_lifetime() {
    let p = minimum_performance(7, 2000.0);
    let base = closed_form_schedule(&p).unwrap();
    let lam = lambda_n(&p).unwrap();
    for dt in [1.0, 60.0, 3600.0, 10.0 * HOUR] {
        // Give the last stage dt more firing time; the first stage absorbs the change.
        let mut times = base.firing_times_s.clone();
        times[6] += dt;
        let a1 = p.acceleration_m_s2(1);
        let a7 = p.acceleration_m_s2(7);
        times[0] -= dt * a7 / a1;
        assert!(rel(p.delta_v_of(&times), 2000.0) < 1e-12);
        let df: f64 = times.iter().sum::<f64>() - base.total_s;
        assert!((df / dt + lam).abs() < 1e-9, "df/dt = {} vs {}", df / dt, -lam);
    }
}

proptest! {
    /// The thesis closed form equals the LP optimum found by exhaustive corner enumeration, and
    /// so does the general backloaded optimum, whenever the stack has no spare stage.
    #[test]
    fn closed_form_equals_corner_optimum(
        m0 in 2.0f64..20.0,
        ms_frac in 0.001f64..0.08,
        thrust in 1e-4f64..5e-3,
        life_h in 100.0f64..2000.0,
        dv in 50.0f64..6000.0,
    ) {
        let ms = ms_frac * m0;
        let life = life_h * HOUR;
        let Some(n) = minimum_stages_no_fuel(m0, ms, thrust, life, dv, 14) else {
            return Ok(());
        };
        let p = TimingProblem {
            initial_mass_kg: m0, stage_dry_mass_kg: ms, thrust_n: thrust,
            lifetime_s: life, stages: n, delta_v_m_s: dv,
        };
        let corner = corner_enumeration_schedule(&p).unwrap();
        let general = optimal_schedule(&p).unwrap();
        prop_assert!((general.total_s - corner.total_s).abs() <= 1e-9 * corner.total_s);
        // Stages 2..N are lighter than 1..N-1, so even the minimum stack can have stages 2..N
        // alone exceed the target: then the thesis closed form (t_1 > 0, the rest at L) does not
        // hold, and the optimum fires stage 1 not at all and stage 2 partially.
        let others: f64 = (2..=n).map(|i| life * p.acceleration_m_s2(i)).sum();
        match closed_form_schedule(&p) {
            Ok(closed) => {
                prop_assert!(others <= dv * (1.0 + 1e-12));
                prop_assert!((closed.total_s - corner.total_s).abs() <= 1e-9 * corner.total_s);
                for (a, b) in closed.firing_times_s.iter().zip(&corner.firing_times_s) {
                    prop_assert!((a - b).abs() <= 1e-7 * life);
                }
            }
            Err(_) => {
                prop_assert!(others > dv);
                prop_assert!(corner.firing_times_s[0] <= 1e-9 * life);
            }
        }
        // Never worse than firing each stage to end of life.
        let standard = standard_schedule(&p).unwrap();
        prop_assert!(standard.total_s >= corner.total_s * (1.0 - 1e-12));
    }

    /// With spare stages the closed form does not apply, but the backloaded optimum still
    /// equals the corner optimum.
    #[test]
    fn backloaded_optimum_equals_corner_optimum_with_spare_stages(
        spare in 1usize..4,
        dv in 100.0f64..3000.0,
    ) {
        let n0 = minimum_stages_no_fuel(4.0, 0.1, 0.64e-3, 500.0 * HOUR, dv, 30).unwrap();
        let p = minimum_performance(n0 + spare, dv);
        let corner = corner_enumeration_schedule(&p).unwrap();
        let general = optimal_schedule(&p).unwrap();
        prop_assert!((general.total_s - corner.total_s).abs() <= 1e-9 * corner.total_s);
    }

    /// No feasible schedule (random, rescaled onto the Delta-V constraint) beats the optimum.
    #[test]
    fn random_feasible_schedules_never_beat_the_optimum(
        fractions in proptest::collection::vec(0.9f64..1.0, 7),
    ) {
        let p = minimum_performance(7, 2000.0);
        let opt = optimal_schedule(&p).unwrap();
        let mut times: Vec<f64> = fractions.iter().map(|f| f * p.lifetime_s).collect();
        let dv = p.delta_v_of(&times);
        // Scale down onto the constraint (stays within the lifetime bounds).
        prop_assume!(dv >= 2000.0);
        let scale = 2000.0 / dv;
        for t in &mut times { *t *= scale; }
        let total: f64 = times.iter().sum();
        prop_assert!(total >= opt.total_s * (1.0 - 1e-12));
    }
}
