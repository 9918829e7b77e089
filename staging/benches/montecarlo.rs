//! Speed of the Monte Carlo (`staging::montecarlo`) and of the closed forms it is checked
//! against (`staging::analytic`, `staging::exact`). Targets (issue 3, 2 cores): 1e6-sample
//! 5-stage exact Delta-V with burned fuel <= 0.06 s; hold-and-eject, both choices, 1e6 samples
//! each <= 0.1 s; every closed form well under 1 us.

#[path = "../../benches/common/mod.rs"]
mod common;

use std::hint::black_box;

use staging::analytic::{self, Degradation, HOUR, MassAverage, StageStack};
use staging::constants::{MU_EARTH, R_GEO};
use staging::exact::{self, FuelModel};
use staging::montecarlo::{self, MonteCarloConfig};

fn main() {
    let five = StageStack::baseline().with_stages(5);
    let cfg = MonteCarloConfig::new(1_000_000, 2020);
    // Threads rayon uses (the results do not depend on it).
    let threads = montecarlo::delta_v_distribution(
        &five,
        FuelModel::Burned,
        0.0,
        &MonteCarloConfig::new(1, 0),
        None,
    )
    .unwrap()
    .threads;

    let t = common::bench(
        "montecarlo::delta_v_distribution, 5 stages, burned fuel, 1e6 samples",
        threads,
        "target <= 0.06 s on 2 cores",
        || montecarlo::delta_v_distribution(&five, FuelModel::Burned, 1250.0, &cfg, None).unwrap(),
    );
    common::report("  Delta-V MC throughput", 1e6 / t / 1e6, "Msamples/s", threads, "");

    let d = Degradation {
        stage: 1,
        previous_firing_times: vec![],
        time_before_drop: 100.0 * HOUR,
        thrust_factor: 0.75,
    };
    let h = analytic::hold_and_eject(&five, &d, 1250.0, 3.0, 400.0 * HOUR, MassAverage::NoFuel)
        .unwrap();
    let t = common::bench(
        "montecarlo::hold_and_eject_comparison, both choices, 1e6 samples each",
        threads,
        "target <= 0.1 s on 2 cores",
        || {
            montecarlo::hold_and_eject_comparison(
                &five,
                &d,
                h.hold_time,
                FuelModel::Neglected,
                1250.0,
                &cfg,
                None,
            )
            .unwrap()
        },
    );
    common::report("  hold-and-eject MC throughput", 2e6 / t / 1e6, "Msamples/s", threads, "");

    let s = StageStack::baseline();
    let note = "target << 1 us";
    common::bench("analytic::delta_v_with_fuel (paper eq 6)", 1, note, || {
        analytic::delta_v_with_fuel(black_box(&s))
    });
    common::bench("analytic::stages_required_with_fuel (paper eq 7)", 1, note, || {
        analytic::stages_required_with_fuel(black_box(&s), black_box(2695.0))
    });
    common::bench("analytic::stage_impulse_required (paper eq 8)", 1, note, || {
        analytic::stage_impulse_required(black_box(&s), black_box(2695.0), 8.0)
    });
    common::bench("analytic::firing_time_ratio_with_fuel (paper eq 11)", 1, note, || {
        analytic::firing_time_ratio_with_fuel(black_box(&s), black_box(3000.0))
    });
    common::bench("analytic::success_probability (paper eqs 14-16)", 1, note, || {
        analytic::success_probability(black_box(&five), MassAverage::WithFuel, black_box(1250.0))
    });
    common::bench("analytic::hold_and_eject (paper eqs 17-22)", 1, note, || {
        analytic::hold_and_eject(
            black_box(&five),
            black_box(&d),
            1250.0,
            3.0,
            400.0 * HOUR,
            MassAverage::NoFuel,
        )
    });
    common::bench("analytic::escape_stages_required (paper eqs 26-27)", 1, note, || {
        analytic::escape_stages_required(black_box(&s), MU_EARTH, R_GEO, 0.7555)
    });
    common::bench("exact::delta_v, 8 stages (reference)", 1, "reference", || {
        exact::delta_v(black_box(&s), FuelModel::Burned)
    });
    common::bench("exact::firing_time_to_delta_v, 3 km/s (reference)", 1, "reference", || {
        exact::firing_time_to_delta_v(black_box(&s), black_box(3000.0), FuelModel::Burned)
    });
}
