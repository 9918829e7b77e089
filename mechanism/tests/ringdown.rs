//! Ring-down of models/mjcf/stack_3u_modal.xml in MuJoCo vs the vibration crate's fixed-base first
//! mode (VALIDATION.md: "the stack's MuJoCo ring-down frequency matches the vibration crate within
//! 1 %"). Same chain: 8 wet stages, 2 wires of A E / L = 9.84e5 N/m per interface, bus fixed.

use mechanism::StackDesign;
use mechanism::mjcf::{DEFAULT_WIRE_STIFFNESS_N_PER_M, MODAL_TIMESTEP_S, modal_mjcf};
use mechanism::ringdown::ring_down;
use vibration::{Boundary, Chain, modes::Modes};

#[test]
fn ring_down_matches_vibration_first_mode() {
    let d = StackDesign::default_3u();
    let xml = modal_mjcf(&d, DEFAULT_WIRE_STIFFNESS_N_PER_M, MODAL_TIMESTEP_S).unwrap();
    let k_if = DEFAULT_WIRE_STIFFNESS_N_PER_M * d.interface.wire_positions_m.len() as f64;
    let masses: Vec<f64> = d.stages.iter().map(|s| s.mass_kg).collect();
    let chain = Chain::new(masses, vec![k_if; d.stage_count()], Boundary::FixedBase).unwrap();
    let f_vib = Modes::of(&chain).unwrap().first_elastic_hz().unwrap();
    let r = ring_down(&xml, "stack_3u_modal.xml", k_if, 1e-6, 0.1).unwrap();
    let rel = (r.first_frequency_hz / f_vib - 1.0).abs();
    assert!(rel < 0.01, "MuJoCo {} Hz vs vibration {} Hz ({rel:e})", r.first_frequency_hz, f_vib);
    eprintln!("ring-down {} Hz, vibration {} Hz, rel {rel:e}", r.first_frequency_hz, f_vib);
}
