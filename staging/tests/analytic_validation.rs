//! VALIDATION.md, analytical framework: the closed forms of `staging::analytic` against the exact
//! references of `staging::exact` and the papers' published numbers, at the stated tolerances.
//! Baseline = paper Table 1 on a 4 kg 3U CubeSat (`StageStack::baseline`): m_s 0.1 kg, 0.64 mN,
//! Isp 1000 s, L 500 h, each stage carrying the fuel it burns (`F L / c`).

use staging::analytic::{self, HOUR, MassAverage, StageStack};
use staging::exact::{self, FuelModel};

fn pct(approx: f64, exact: f64) -> f64 {
    100.0 * (approx - exact) / exact
}

/// Paper Fig 4 / section II: eq 6 under-estimates the rocket equation per stage by < 5 % for
/// N = 1..10 at Isp 1000 s; VALIDATION: worst at N = 10, -4.6 % (tolerance 0.05 pp). Exact =
/// each stage carries and burns `F L / c`, dry mass dropped after firing.
#[test]
fn eq6_error_vs_exact_is_a_small_underestimate() {
    let mut errors = Vec::new();
    for n in 1..=10 {
        let s = StageStack::baseline().with_stages(n);
        let e = pct(
            analytic::delta_v_with_fuel(&s).unwrap(),
            exact::delta_v(&s, FuelModel::Burned).unwrap(),
        );
        assert!(e < 0.0 && e > -5.0, "N = {n}: eq 6 error {e} %");
        errors.push(e);
    }
    // The error grows with the number of stages.
    assert!(errors.windows(2).all(|w| w[1] < w[0]), "{errors:?}");
    let e10 = errors[9];
    assert!((e10 - -4.6).abs() <= 0.05, "N = 10: {e10} %");
}

/// Paper section II: "as fuel mass becomes negligible, the error for a 10 stage system will
/// approach ~0.7 %"; VALIDATION: eq 3 vs eq 1 at N = 10 gives -0.66 % (tolerance 0.02 pp).
#[test]
fn eq3_error_vs_eq1_at_ten_stages() {
    let s = StageStack::baseline().with_stages(10);
    let e = pct(analytic::delta_v_no_fuel(&s).unwrap(), analytic::delta_v_sum_no_fuel(&s).unwrap());
    assert!((e - -0.66).abs() <= 0.02, "{e} %");
    // eq 1 is the no-fuel exact reference.
    let ex = exact::delta_v(&s, FuelModel::Neglected).unwrap();
    assert!((ex - analytic::delta_v_sum_no_fuel(&s).unwrap()).abs() < 1e-9 * ex);
}

/// Paper section III: with fuel negligible the 8 -> 9 stage transition of eq 7 is "9 m/s (0.3 %)"
/// from the numerical one. VALIDATION: thesis eq 3.36 puts it at 2524.9 m/s, the exact sum
/// (eq 1) of 8 stages at 2535.0 m/s: 10.0 m/s apart (tolerance 0.5 m/s).
#[test]
fn eight_to_nine_transition_without_fuel() {
    let s = StageStack::baseline();
    // eq 3.36 = 8 solved for dV.
    let (m0, ms, fl) = (s.initial_mass, s.stage_dry_mass, s.stage_impulse());
    let analytic_transition = fl / ((m0 + 0.5 * ms) / 8.0 - 0.5 * ms);
    let raw = analytic::stages_required_no_fuel(&s, analytic_transition).unwrap().raw;
    assert!((raw - 8.0).abs() < 1e-12);
    let exact_transition = exact::delta_v(&s.with_stages(8), FuelModel::Neglected).unwrap();
    assert!((analytic_transition - 2524.9).abs() < 0.05, "{analytic_transition}");
    assert!((exact_transition - 2535.0).abs() < 0.05, "{exact_transition}");
    let gap = exact_transition - analytic_transition;
    assert!((gap - 10.0).abs() <= 0.5, "{gap} m/s");
    // The numerical count switches 8 -> 9 exactly there.
    assert_eq!(exact::stages_required(&s, exact_transition, FuelModel::Neglected).unwrap(), 8);
    assert_eq!(
        exact::stages_required(&s, exact_transition + 1e-6, FuelModel::Neglected).unwrap(),
        9
    );
}

/// Paper Fig 5: ceil(eq 7) is a tight, conservative bound: never below the numerical count over
/// 50..4000 m/s (every 1 m/s), with fuel and (thesis eq 3.36) without; and it differs by at most
/// one stage.
#[test]
fn ceil_eq7_never_below_numerical_count() {
    let s = StageStack::baseline();
    let mut disagreements = 0;
    for dv in 50..=4000 {
        let dv = f64::from(dv);
        let a = analytic::stages_required_with_fuel(&s, dv).unwrap().rounded;
        let e = exact::stages_required(&s, dv, FuelModel::Burned).unwrap();
        assert!(a >= e && a <= e + 1, "{dv} m/s: eq 7 {a}, numerical {e}");
        disagreements += u32::from(a != e);
        let a = analytic::stages_required_no_fuel(&s, dv).unwrap().rounded;
        let e = exact::stages_required(&s, dv, FuelModel::Neglected).unwrap();
        assert!(a >= e && a <= e + 1, "{dv} m/s no fuel: {a} vs {e}");
    }
    // Tight: the bound is off by one stage only near the transitions.
    assert!(disagreements < 400, "{disagreements} of 3951");
}

/// Thesis Fig 3-17: tau without fuel (thesis eq 3.51) is ~0.5 % off the numerical ratio at
/// 3 km/s; VALIDATION: +0.53 % (tolerance 0.05 pp). Numerical = time-propagated staged firing
/// without fuel depletion over exact un-staged `dV m0 / F`.
#[test]
fn tau_without_fuel_at_3_km_s() {
    let s = StageStack::baseline();
    let dv = 3000.0;
    let staged = exact::firing_time_to_delta_v(&s, dv, FuelModel::Neglected).unwrap();
    let unstaged = exact::unstaged_firing_time(&s, dv, FuelModel::Neglected).unwrap();
    let tau_num = staged.total_time / unstaged;
    let tau = analytic::firing_time_ratio_no_fuel(&s, dv).unwrap();
    let e = pct(tau, tau_num);
    assert!((e - 0.53).abs() <= 0.05, "tau {tau} vs {tau_num}: {e} %");
}

/// Paper Fig 7: eq 11 vs the time-propagated ratio (fuel depletion and staging events) at 3 km/s.
/// The paper says ~1 %; VALIDATION: eq 11 gives 0.916 against 0.897, +2.1 % (tolerance 0.1 pp).
/// The paper's ~1 % is reached near 1970 m/s or with Isp 2500 s; both are asserted too.
#[test]
fn tau_with_fuel_at_3_km_s() {
    let s = StageStack::baseline();
    let ratio = |s: &StageStack, dv: f64| {
        let staged = exact::firing_time_to_delta_v(s, dv, FuelModel::Burned).unwrap();
        let unstaged = exact::unstaged_firing_time(s, dv, FuelModel::Burned).unwrap();
        (analytic::firing_time_ratio_with_fuel(s, dv).unwrap(), staged.total_time / unstaged)
    };
    let (tau, tau_num) = ratio(&s, 3000.0);
    assert!((tau - 0.916).abs() < 5e-4, "{tau}");
    assert!((tau_num - 0.897).abs() < 5e-4, "{tau_num}");
    let e = pct(tau, tau_num);
    assert!((e - 2.1).abs() <= 0.1, "{e} %");
    let (a, n) = ratio(&s, 1970.0);
    assert!((pct(a, n) - 1.0).abs() < 0.3, "{} % at 1970 m/s", pct(a, n));
    let mut s2500 = StageStack::baseline();
    s2500.specific_impulse = 2500.0;
    s2500.fuel_per_stage = s2500.fuel_burned_per_stage();
    let (a, n) = ratio(&s2500, 3000.0);
    assert!(pct(a, n) > 0.5 && pct(a, n) < 1.5, "{} % at Isp 2500 s", pct(a, n));
}

/// Paper section IV: staging shortens the firing time to deep space by "about 10 %".
/// VALIDATION: 9.3 % at 2.7 km/s, 10.3 % at 3 km/s (time-propagated vs eq 9; tolerance 0.2 pp).
#[test]
fn staged_firing_time_saving_for_escape() {
    let s = StageStack::baseline();
    for (dv, expected) in [(2700.0, 9.3), (3000.0, 10.3)] {
        let staged = exact::firing_time_to_delta_v(&s, dv, FuelModel::Burned).unwrap();
        let unstaged = analytic::unstaged_time_with_fuel(&s, dv).unwrap();
        let saving = 100.0 * (1.0 - staged.total_time / unstaged);
        assert!((saving - expected).abs() <= 0.2, "{dv} m/s: {saving} %");
    }
}

/// Paper section V.A example: 5 stages, 1250 m/s, sigma_L 50 h, stage 1 fires 100 h then drops
/// to zeta = 0.75: hold 342 h (total 442 h). VALIDATION: reproduced with the no-fuel mass average
/// (thesis eq 3.66); the fuel-term variant (paper eq 20) gives ~181 h. Tolerance 1 h.
#[test]
fn hold_and_eject_342_hours() {
    let s = StageStack::baseline().with_stages(5);
    let d = analytic::Degradation {
        stage: 1,
        previous_firing_times: vec![],
        time_before_drop: 100.0 * HOUR,
        thrust_factor: 0.75,
    };
    let t_star = s.lifetime - d.time_before_drop;
    let h = analytic::hold_and_eject(&s, &d, 1250.0, 3.0, t_star, MassAverage::NoFuel).unwrap();
    assert!((h.hold_time / HOUR - 342.0).abs() <= 1.0, "{} h", h.hold_time / HOUR);
    assert!(((h.hold_time + d.time_before_drop) / HOUR - 442.0).abs() <= 1.0);
    assert_eq!(h.regime, analytic::HoldRegime::Hold);
    let hf = analytic::hold_and_eject(&s, &d, 1250.0, 3.0, t_star, MassAverage::WithFuel).unwrap();
    assert!((hf.hold_time / HOUR - 181.0).abs() <= 2.0, "{} h", hf.hold_time / HOUR);
    // Regimes: a low target needs no hold; a tiny t* makes the hold unlikely.
    let low = analytic::hold_and_eject(&s, &d, 900.0, 3.0, t_star, MassAverage::NoFuel).unwrap();
    assert_eq!(low.regime, analytic::HoldRegime::EjectNow);
    let short = analytic::hold_and_eject(&s, &d, 1250.0, 3.0, HOUR, MassAverage::NoFuel).unwrap();
    assert_eq!(short.regime, analytic::HoldRegime::Unlikely);
}

/// Paper section VI / thesis section 3.2.7: baseline in GEO has gamma ~7e-4, needs ~2.7 km/s and
/// 7.5 -> 8 stages. VALIDATION: gamma 7.14e-4, 2695 m/s (eq 26, S = 0.7555 angular), 7.55 stages
/// (eq 27); tolerance 0.2 %.
#[test]
fn geo_escape_baseline() {
    use analytic::Pointing;
    use staging::constants::{MU_EARTH, R_GEO};
    let s = StageStack::baseline();
    let sf = Pointing::Angular.scale_factor();
    let gamma = analytic::acceleration_ratio(MU_EARTH, R_GEO, s.initial_acceleration()).unwrap();
    assert!((gamma / 7.14e-4 - 1.0).abs() <= 2e-3, "{gamma}");
    let dv = analytic::stack_escape_delta_v(&s, MU_EARTH, R_GEO, sf).unwrap();
    assert!((dv / 2695.0 - 1.0).abs() <= 2e-3, "{dv}");
    let n = analytic::escape_stages_required(&s, MU_EARTH, R_GEO, sf).unwrap();
    assert!((n.raw / 7.55 - 1.0).abs() <= 2e-3, "{}", n.raw);
    assert_eq!(n.rounded, 8);
    // eq 28 at the raw count gives back the stack's own impulse; eq 29 equals eq 11 at dV_esc.
    let fl = analytic::escape_stage_impulse(&s, n.raw, MU_EARTH, R_GEO, sf).unwrap();
    assert!((fl / s.stage_impulse() - 1.0).abs() < 1e-12);
    let tau = analytic::escape_firing_time_ratio(&s, MU_EARTH, R_GEO, sf).unwrap();
    assert!((tau - analytic::firing_time_ratio_with_fuel(&s, dv).unwrap()).abs() < 1e-15);
    // eq 25 and eq 24 are inverses.
    let a = s.initial_acceleration();
    let t = analytic::escape_time(MU_EARTH, R_GEO, a, sf).unwrap();
    let back = analytic::scale_factor_from_escape_time(MU_EARTH, R_GEO, a, t).unwrap();
    assert!((back - sf).abs() < 1e-12);
}

#[test]
fn no_fuel_stage_impulse_inverts_eq3_and_is_eq8s_unlimited_isp_limit() {
    // Thesis eq 3.36 solved for F L: N stages of that impulse give exactly the target by eq 3
    // (the mass-averaged no-fuel Delta-V), and eq 8 tends to it as c grows.
    let base = StageStack::baseline();
    for n in [1u32, 4, 8] {
        let fl = analytic::stage_impulse_required_no_fuel(&base, 2500.0, f64::from(n)).unwrap();
        let mut st = base.with_stages(n);
        st.thrust = fl / st.lifetime;
        let dv = analytic::delta_v_no_fuel(&st).unwrap();
        assert!((dv / 2500.0 - 1.0).abs() < 1e-12, "N = {n}: {dv}");
        let mut fast = base;
        fast.specific_impulse = 1e12;
        let eq8 = analytic::stage_impulse_required(&fast, 2500.0, f64::from(n)).unwrap();
        assert!((eq8 / fl - 1.0).abs() < 1e-9);
        let pick =
            analytic::stage_impulse_required_for(&base, 2500.0, f64::from(n), MassAverage::NoFuel);
        assert_eq!(pick.unwrap(), fl);
    }
}
