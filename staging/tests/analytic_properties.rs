//! Property tests of the closed forms against the exact references (issue 3): approximations
//! never above exact, ceil(eq 7) never below the numerical count, eq 7 inverts eq 6,
//! time-propagated vs closed-form firing times, Monte Carlo mean -> exact mean.

use proptest::prelude::*;
use staging::analytic::{self, HOUR, StageStack};
use staging::exact::{self, FuelModel};
use staging::montecarlo::{self, MonteCarloConfig};

/// CubeSat-class stacks around the paper's design space: 2-12 kg, dry stage 1-5 % of m0,
/// 0.2-5 mN, Isp 500-5000 s, 100-2000 h, 1-10 stages, each stage carrying `F L / c`; kept to
/// stacks taking at most 80 % of the spacecraft mass.
fn stacks() -> impl Strategy<Value = StageStack> {
    (2.0..12.0f64, 0.01..0.05f64, 0.2e-3..5e-3f64, 500.0..5000.0f64, 100.0..2000.0f64, 1u32..=10)
        .prop_map(|(m0, ms_frac, f, isp, l_h, n)| {
            StageStack::sized(m0, n, ms_frac * m0, f, isp, l_h * HOUR, 0.1 * l_h * HOUR)
        })
        .prop_filter("stack at most 80 % of m0", |s| {
            f64::from(s.stages) * (s.stage_dry_mass + s.fuel_per_stage) <= 0.8 * s.initial_mass
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Paper section II: eq 3 and eq 6 under-estimate the exact Delta-V ("in all cases, the
    /// approximation underestimates").
    #[test]
    fn approximations_never_above_exact(s in stacks()) {
        let eq3 = analytic::delta_v_no_fuel(&s).unwrap();
        let eq1 = exact::delta_v(&s, FuelModel::Neglected).unwrap();
        prop_assert!(eq3 <= eq1 * (1.0 + 1e-14), "eq 3 {} > eq 1 {}", eq3, eq1);
        let eq6 = analytic::delta_v_with_fuel(&s).unwrap();
        let ex = exact::delta_v(&s, FuelModel::Burned).unwrap();
        prop_assert!(eq6 <= ex * (1.0 + 1e-14), "eq 6 {} > exact {}", eq6, ex);
    }

    /// Paper Fig 5: ceil(eq 7) is never below the numerical stage count (baseline and Isp
    /// 1000-5000 s, 50..4000 m/s); thesis eq 3.36 likewise without fuel.
    #[test]
    fn ceil_eq7_never_below_numerical(dv in 50.0..4000.0f64, isp in 1000.0..5000.0f64) {
        let mut s = StageStack::baseline();
        s.specific_impulse = isp;
        s.fuel_per_stage = s.fuel_burned_per_stage();
        let a = analytic::stages_required_with_fuel(&s, dv).unwrap().rounded;
        let e = exact::stages_required(&s, dv, FuelModel::Burned).unwrap();
        prop_assert!(a >= e, "{} m/s: eq 7 {} < numerical {}", dv, a, e);
        let a = analytic::stages_required_no_fuel(&s, dv).unwrap().rounded;
        let e = exact::stages_required(&s, dv, FuelModel::Neglected).unwrap();
        prop_assert!(a >= e, "{} m/s no fuel: {} < {}", dv, a, e);
    }

    /// Eq 7 is eq 6 solved for N (and thesis eq 3.36 is eq 3 solved for N); eq 8 is eq 7 solved
    /// for the stage impulse.
    #[test]
    fn eq7_inverts_eq6(s in stacks()) {
        let n = f64::from(s.stages);
        let dv = analytic::delta_v_with_fuel(&s).unwrap();
        let raw = analytic::stages_required_with_fuel(&s, dv).unwrap().raw;
        prop_assert!((raw - n).abs() < 1e-9 * n, "{} vs {}", raw, n);
        let dv = analytic::delta_v_no_fuel(&s).unwrap();
        let raw = analytic::stages_required_no_fuel(&s, dv).unwrap().raw;
        prop_assert!((raw - n).abs() < 1e-9 * n);
        let dv = analytic::delta_v_with_fuel(&s).unwrap();
        let fl = analytic::stage_impulse_required(&s, dv, n).unwrap();
        prop_assert!((fl / s.stage_impulse() - 1.0).abs() < 1e-9);
    }

    /// Time-propagated firing times agree with the closed forms to 1e-7 where the model is the
    /// same: without dry mass the staged system is un-staged (paper eq 9, thesis eq 3.48), and a
    /// target equal to the exact Delta-V of k full stages takes exactly k L.
    #[test]
    fn time_propagated_matches_closed_forms(s in stacks(), frac in 0.05..1.0f64) {
        let mut u = s;
        u.stage_dry_mass = 0.0;
        let dv = frac * exact::delta_v(&u, FuelModel::Burned).unwrap();
        let t = exact::firing_time_to_delta_v(&u, dv, FuelModel::Burned).unwrap().total_time;
        let eq9 = analytic::unstaged_time_with_fuel(&u, dv).unwrap();
        prop_assert!((t / eq9 - 1.0).abs() < 1e-7, "{} vs eq 9 {}", t, eq9);
        let dv = frac * exact::delta_v(&u, FuelModel::Neglected).unwrap();
        let t = exact::firing_time_to_delta_v(&u, dv, FuelModel::Neglected).unwrap().total_time;
        let t348 = analytic::unstaged_time_no_fuel(&u, dv).unwrap();
        prop_assert!((t / t348 - 1.0).abs() < 1e-7, "{} vs 3.48 {}", t, t348);
        // Staged: k full stages.
        let dv = exact::delta_v(&s, FuelModel::Burned).unwrap();
        let f = exact::firing_time_to_delta_v(&s, dv, FuelModel::Burned).unwrap();
        let kl = f64::from(s.stages) * s.lifetime;
        prop_assert!((f.total_time / kl - 1.0).abs() < 1e-7, "{} vs {}", f.total_time, kl);
        prop_assert_eq!(f.stages_used(), s.stages);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// With the stage lifetimes concentrated at their means (sigma_L = L / 1000) the Monte Carlo
    /// mean converges to the exact Delta-V at mean lifetimes: within 5 standard errors plus the
    /// second-order (convexity) bias, bounded by 1e-6 of the mean.
    #[test]
    fn monte_carlo_mean_converges_to_exact(s in stacks(), seed in any::<u64>()) {
        let mut s = s;
        s.lifetime_sigma = s.lifetime * 1e-3;
        let mc = montecarlo::delta_v_distribution(
            &s, FuelModel::Burned, 0.0, &MonteCarloConfig::new(4096, seed), None,
        ).unwrap();
        let ex = exact::delta_v(&s, FuelModel::Burned).unwrap();
        let tol = 5.0 * mc.summary.standard_error() + 1e-6 * ex;
        prop_assert!((mc.summary.mean - ex).abs() < tol, "{} vs {} (tol {})", mc.summary.mean, ex, tol);
    }
}
