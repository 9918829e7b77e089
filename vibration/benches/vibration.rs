//! Speed of the vibration crate: all modes of a 100-stage chain (target <= 5 ms), the full thesis
//! Fig 2-5 sweep of 1..20 stages x 2 mechanism counts x 3 boundary conditions (target <= 20 ms),
//! and the random-vibration check of the 8-stage baseline on the GEVS profile.

#[path = "../../benches/common/mod.rs"]
mod common;

use std::hint::black_box;

use vibration::margin::{RandomSettings, random_vibration_check};
use vibration::sweep::{SweepConfig, first_mode_sweep};
use vibration::{Boundary, Chain, Interface, Psd, WireSpring};

fn main() {
    // SS304 0.203 mm x 6.35 mm, E 193 GPa, UTS 505 MPa (VALIDATION.md); wet stage 0.2175 kg.
    let wire = WireSpring {
        youngs_modulus_pa: 193e9,
        diameter_m: 0.203e-3,
        length_m: 6.35e-3,
        holding_strength_n: 16.3,
    };
    let k = 2.0 * wire.stiffness_n_per_m();
    let stage_mass = 0.2175;
    let chain = Chain::uniform(100, stage_mass, k, Boundary::FixedBase).expect("valid chain");
    common::bench("vibration: all modes, 100-stage chain", 1, "target <= 5 ms", || {
        black_box(&chain).modes().expect("solves")
    });
    let cfg = SweepConfig {
        stage_mass_kg: stage_mass,
        wire,
        casing_stiffness_per_mechanism_n_per_m: None,
        bus_mass_kg: 2.26,
        max_stages: 20,
        mechanisms: vec![2, 4],
        requirement_hz: 100.0,
    };
    common::bench(
        "vibration: Fig 2-5 sweep, 1..20 stages x 2 mech x 3 boundaries",
        1,
        "target <= 20 ms",
        || first_mode_sweep(black_box(&cfg)).expect("sweeps"),
    );
    let interface = Interface {
        wire,
        mechanisms: 2,
        casing_stiffness_per_mechanism_n_per_m: None,
        preload_n: 12.0,
    };
    let psd = Psd::gevs_qualification();
    let masses = vec![stage_mass; 8];
    common::bench(
        "vibration: random check, 8 stages, GEVS, all-mode superposition",
        1,
        "no target",
        || {
            random_vibration_check(black_box(&masses), &interface, &psd, RandomSettings::default())
                .expect("checks")
        },
    );
}
