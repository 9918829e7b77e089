//! The margins paper's tables as used by `staging::margins`, and what the margins cost a stack.

use staging::analytic::{self, StageStack};
use staging::exact::{self, FuelModel};
use staging::margins::{
    Combination, Coverage, DUTY_CYCLE_ITEMS, FixedHardware, LifetimeBasis, MarginPolicy,
    MarginValue, Outage, POWER_ITEMS, PropellantBudget, RECOMMENDED_MARGINS,
    compare_duty_cycle_models, margin_impact, missed_thrust_margins, missed_thrust_margins_for,
    pointing_loss, recurring_pass_loss, reduced_continuous_thrust, residual_fraction,
    root_sum_square, sum_items,
};
use staging::sizing::{Envelope, StageHardware};

use staging::constants::HOUR;
const DAY: f64 = 24.0 * HOUR;

/// Margins table 5 values as used (fractions), and the conservative lookup.
#[test]
fn table_5_values_and_lookup() {
    let m = missed_thrust_margins(Outage::Days14, Coverage::Partial85);
    assert_eq!(m.power_or_duty_cycle, MarginValue::Exactly(0.10));
    assert_eq!((m.propellant, m.flight_time), (0.04, 0.04));
    let m = missed_thrust_margins(Outage::Days28, Coverage::Full100);
    assert_eq!(m.power_or_duty_cycle, MarginValue::AtLeast(0.50));
    assert_eq!((m.propellant, m.flight_time), (0.30, 0.09));
    let m = missed_thrust_margins(Outage::Days7, Coverage::Full100);
    assert_eq!(m.power_or_duty_cycle.value(), 0.13);
    // Margins section III.C.2: a fault found within a week (weekly DSN pass) and fixed within
    // another is the 14-day / 85 % case: 10 % power/duty, 4 % propellant.
    let (o, c, m) = missed_thrust_margins_for(7.0 + 7.0, 0.85).unwrap();
    assert_eq!((o, c), (Outage::Days14, Coverage::Partial85));
    assert_eq!(m.power_or_duty_cycle.value(), 0.10);
    // Rounds up to the next tabulated case.
    let (o, c, _) = missed_thrust_margins_for(10.0, 0.9).unwrap();
    assert_eq!((o, c), (Outage::Days14, Coverage::Full100));
    // Margins grow with outage length in every row of the table.
    for cov in [Coverage::Partial85, Coverage::Full100] {
        let v: Vec<_> = [Outage::Days7, Outage::Days14, Outage::Days28]
            .iter()
            .map(|o| missed_thrust_margins(*o, cov))
            .collect();
        for w in v.windows(2) {
            assert!(w[1].power_or_duty_cycle.value() > w[0].power_or_duty_cycle.value());
            assert!(w[1].propellant >= w[0].propellant);
            assert!(w[1].flight_time > w[0].flight_time);
        }
    }
    assert!(missed_thrust_margins_for(30.0, 0.85).is_err());
    assert!(missed_thrust_margins_for(7.0, 0.0).is_err());
}

/// Margins table 11 is the sum of its sub-budgets: table 6 duty-cycle items give 10-14 %,
/// table 8 power items give 10 %.
#[test]
fn table_11_is_the_sum_of_tables_6_and_8() {
    let duty = sum_items(&DUTY_CYCLE_ITEMS);
    assert!((duty.low - RECOMMENDED_MARGINS.duty_cycle_margin.low).abs() < 1e-12);
    assert!((duty.high - RECOMMENDED_MARGINS.duty_cycle_margin.high).abs() < 1e-12);
    let power = sum_items(&POWER_ITEMS);
    assert!((power.low - RECOMMENDED_MARGINS.ep_power).abs() < 1e-12);
    assert_eq!(power.low, power.high);
    assert_eq!(RECOMMENDED_MARGINS.thrust, 0.0);
}

/// Small items of the margins paper's text reproduced from their physics.
#[test]
fn budget_items_from_the_text() {
    // One 8-hour DSN pass per week ~ 5 % (4.76 %).
    let dsn = recurring_pass_loss(8.0 * HOUR, 7.0 * DAY).unwrap();
    assert!((dsn - 0.0476).abs() < 1e-4 && (dsn - 0.05).abs() < 0.005);
    // 1.5 deg pointing error: 0.034 % cosine loss.
    let p = pointing_loss(1.5f64.to_radians());
    assert!((p - 0.000343).abs() < 1e-6, "{p}");
    // Xenon residuals 0.8 % .. 5.2 % of the maximum load.
    let lo = residual_fraction(16.6, 2155.0).unwrap();
    let hi = residual_fraction(39.1, 748.0).unwrap();
    assert!((lo - 0.008).abs() < 0.0005 && (hi - 0.052).abs() < 0.0005, "{lo} {hi}");
    // Isp uncertainty ~4 %: RSS of ion (2 % throttling, 3 % flow) and Hall (4 % acceleration).
    assert!((root_sum_square(&[0.02, 0.03, 0.0]) - 0.0361).abs() < 1e-4);
    assert!((root_sum_square(&[0.0, 0.0, 0.04]) - 0.04).abs() < 1e-12);
    // The electrospray propellant budget, directly summed, sits inside table 11's 9-13 %.
    let b = PropellantBudget::electrospray_default();
    let frac = b.reserve_kg(1.0).unwrap();
    assert!((frac - 0.095).abs() < 1e-12);
    let rec = RECOMMENDED_MARGINS.propellant;
    assert!((rec.low..=rec.high).contains(&frac));
    let rss = PropellantBudget { combination: Combination::RootSumSquare, ..b };
    assert!(rss.reserve_kg(1.0).unwrap() < frac);
}

/// Duty cycle flown on/off (one week period, 95 % as Dawn's cruise) vs the margins paper's
/// continuous `d F` model: same final Delta-V (and equal to the exact staged Delta-V), the
/// schedule's lead bounded by `d (1-d) P F / m_end`, elapsed times within one period.
#[test]
fn on_off_schedule_vs_reduced_continuous_thrust() {
    let stack = StageStack::baseline().with_stages(5);
    let exact_dv = exact::delta_v(&stack, FuelModel::Burned).unwrap();
    for (d, period) in [(0.95, 7.0 * DAY), (0.9, 7.0 * DAY), (0.5, 1.0 * DAY), (1.0, DAY)] {
        let c = compare_duty_cycle_models(&stack, d, period).unwrap();
        assert!((c.delta_v_on_off_m_s - exact_dv).abs() < 1e-9 * exact_dv);
        assert!((c.delta_v_continuous_m_s - exact_dv).abs() < 1e-9 * exact_dv);
        assert!(c.max_delta_v_lead_m_s <= c.lead_bound_m_s * (1.0 + 1e-12));
        assert!((c.elapsed_on_off_s - c.elapsed_continuous_s).abs() < period);
        if d < 1.0 {
            assert!(c.max_delta_v_lead_m_s > 0.5 * c.lead_bound_m_s, "{d}: {c:?}");
        } else {
            assert!(c.max_delta_v_lead_m_s.abs() < 1e-9);
        }
    }
}

/// Reduced continuous thrust: with firing-hour lifetimes the stack's Delta-V is unchanged (only
/// time stretches); with thrust-arc lifetimes it loses impulse and needs more stages.
#[test]
fn duty_cycle_lifetime_bases() {
    let stack = StageStack::baseline();
    let d = 0.9;
    let fire = reduced_continuous_thrust(&stack, d, LifetimeBasis::FiringTime).unwrap();
    let arc = reduced_continuous_thrust(&stack, d, LifetimeBasis::ThrustArcTime).unwrap();
    let dv0 = exact::delta_v(&stack, FuelModel::Burned).unwrap();
    let dv_fire = exact::delta_v(&fire, FuelModel::Burned).unwrap();
    let dv_arc = exact::delta_v(&arc, FuelModel::Burned).unwrap();
    assert!((dv_fire - dv0).abs() < 1e-9 * dv0);
    assert!(dv_arc < dv0);
    assert!((fire.lifetime - stack.lifetime / d).abs() < 1e-6);
    let n0 = analytic::stages_required_with_fuel(&stack, 2695.0).unwrap();
    let n_arc = analytic::stages_required_with_fuel(&arc, 2695.0).unwrap();
    assert!(n_arc.raw > n0.raw);
    assert!(reduced_continuous_thrust(&stack, 0.0, LifetimeBasis::FiringTime).is_err());
}

/// What the recommended margins cost the GEO-escape stack (2695 m/s, paper Table 1): with 10 %
/// thrust (power) margin and a 9.5 % propellant reserve, paper eq. 7 goes from 7.55 to 8.23
/// stages: one extra stage, ~0.22 kg less payload. No published number; the check is the
/// direction and the hand value of eq. 7 with the reserve counted as dropped mass.
#[test]
fn recommended_margins_cost_the_escape_stack_a_stage() {
    let stack = StageStack::baseline();
    let hw = StageHardware::ieps();
    let env = Envelope::cubesat_3u();
    let i = margin_impact(
        &stack,
        &MarginPolicy::recommended(),
        &hw,
        &env,
        2695.0,
        FixedHardware::default(),
    )
    .unwrap();
    assert_eq!(i.stages_nominal.rounded, 8);
    assert_eq!(i.stages_with_margins.rounded, 9);
    assert_eq!(i.extra_stages, 1);
    // Hand value of eq. 7: F' = 0.576 mN, reserve 0.095 F'L/c as dropped mass.
    let c = 1000.0 * 9.80665;
    let fl = 0.576e-3 * 500.0 * HOUR;
    let ms = 0.1 + 0.095 * fl / c;
    let n = (4.0 + 0.5 * ms) / (0.5 * ms + fl / 2695.0 + 0.5 * fl / c);
    assert!((i.stages_with_margins.raw - n).abs() < 1e-9, "{} vs {n}", i.stages_with_margins.raw);
    assert!(i.delta_v_capability_m_s.1 < i.delta_v_capability_m_s.0);
    assert!(i.payload_mass_kg.1 < i.payload_mass_kg.0);
    assert!(i.elapsed_time_s.1 > i.elapsed_time_s.0);
    // Exact counts never exceed the rounded closed form.
    assert!(i.stages_exact.0.unwrap() <= 8 && i.stages_exact.1.unwrap() <= 9);

    // No margins: no cost.
    let none = MarginPolicy {
        duty_cycle: 1.0,
        power_margin: 0.0,
        lifetime_basis: LifetimeBasis::FiringTime,
        propellant: PropellantBudget::none(),
    };
    let z = margin_impact(&stack, &none, &hw, &env, 2695.0, FixedHardware::default()).unwrap();
    assert_eq!(z.extra_stages, 0);
    assert!((z.delta_v_capability_m_s.0 - z.delta_v_capability_m_s.1).abs() < 1e-9);
    assert!((z.payload_mass_kg.0 - z.payload_mass_kg.1).abs() < 1e-12);
}

/// More margin never costs fewer stages or gives more Delta-V.
#[test]
fn margin_cost_is_monotonic() {
    let stack = StageStack::baseline();
    let hw = StageHardware::ieps();
    let env = Envelope::cubesat_3u();
    let mut last_n = 0.0;
    let mut last_cap = f64::INFINITY;
    for k in 0..=10 {
        let m = 0.03 * f64::from(k);
        let p = MarginPolicy {
            duty_cycle: 1.0 - m,
            power_margin: m,
            lifetime_basis: LifetimeBasis::ThrustArcTime,
            propellant: PropellantBudget { missed_thrust: m, ..PropellantBudget::none() },
        };
        let i = margin_impact(&stack, &p, &hw, &env, 2000.0, FixedHardware::default()).unwrap();
        assert!(i.stages_with_margins.raw >= last_n);
        assert!(i.delta_v_capability_m_s.1 <= last_cap);
        last_n = i.stages_with_margins.raw;
        last_cap = i.delta_v_capability_m_s.1;
    }
}

/// A design that fixes its tank or its stage height keeps them with margins: a tank of exactly
/// the sized load (burn + reserve) gives the sized result, a larger tank holds the reserve at no
/// extra stage, a smaller one burns only what it holds beside the reserve; a fixed height sets
/// both columns' volume (thesis eq 3.47 with that height).
#[test]
fn margins_keep_the_hardware_a_design_fixes() {
    let stack = StageStack::baseline();
    let hw = StageHardware::ieps();
    let env = Envelope::cubesat_3u();
    let p = MarginPolicy::recommended();
    let sized = margin_impact(&stack, &p, &hw, &env, 2695.0, FixedHardware::default()).unwrap();
    let tank = sized.fuel_per_stage_kg.1;
    let fixed = FixedHardware { tank_kg: Some(tank), stage_height_m: None };
    let same_tank = margin_impact(&stack, &p, &hw, &env, 2695.0, fixed).unwrap();
    assert!((same_tank.stages_with_margins.raw - sized.stages_with_margins.raw).abs() < 1e-9);
    assert!((same_tank.delta_v_capability_m_s.1 - sized.delta_v_capability_m_s.1).abs() < 1e-6);
    assert_eq!(same_tank.fuel_per_stage_kg, (tank, tank));

    // usable + reserve(usable) = tank.
    let u = p.propellant.usable_kg(tank).unwrap();
    assert!((u + p.propellant.reserve_kg(u).unwrap() - tank).abs() < 1e-15);
    assert!((u - stack.fuel_burned_per_stage() * 0.9).abs() < 1e-9, "burn F'L/c = 0.9 F L / c");

    // A tank twice the burn already carries the reserve, which then costs nothing: the margins
    // cost exactly what the same policy without a propellant reserve costs (the power margin).
    let big = stack.fuel_burned_per_stage() * 2.0;
    let fixed = FixedHardware { tank_kg: Some(big), stage_height_m: None };
    let roomy = margin_impact(&stack, &p, &hw, &env, 2695.0, fixed).unwrap();
    assert_eq!(roomy.fuel_per_stage_kg, (big, big));
    let no_reserve = MarginPolicy { propellant: PropellantBudget::none(), ..p };
    let bare = margin_impact(&stack, &no_reserve, &hw, &env, 2695.0, fixed).unwrap();
    assert_eq!(roomy.stages_with_margins.raw, bare.stages_with_margins.raw);
    assert_eq!(roomy.delta_v_capability_m_s, bare.delta_v_capability_m_s);
    assert!(roomy.stages_with_margins.raw > roomy.stages_nominal.raw);
    // A tank that holds only the margined burn F' L / c must keep the reserve out of it: the
    // stage burns u = F' L / c / (1 + 9.5 %), 9 % less impulse: more stages, closed form and
    // exact.
    let lean = 0.9 * stack.fuel_burned_per_stage();
    let fixed = FixedHardware { tank_kg: Some(lean), stage_height_m: None };
    let tight = margin_impact(&stack, &p, &hw, &env, 2695.0, fixed).unwrap();
    assert!(tight.stages_with_margins.raw > sized.stages_with_margins.raw);
    assert!(tight.stages_exact.1.unwrap() >= sized.stages_exact.1.unwrap());

    let h = 0.025;
    let fixed = FixedHardware { tank_kg: None, stage_height_m: Some(h) };
    let tall = margin_impact(&stack, &p, &hw, &env, 2695.0, fixed).unwrap();
    for (n, v) in [
        (sized.stages_nominal.rounded, tall.payload_volume_m3.0),
        (sized.stages_with_margins.rounded, tall.payload_volume_m3.1),
    ] {
        let hand = env.volume_m3 - (f64::from(n) * h + hw.ppu_height_m) * env.base_area_m2;
        assert!((v - hand).abs() < 1e-15, "{v} vs {hand}");
    }
}
