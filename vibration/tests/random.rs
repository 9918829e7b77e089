//! Random vibration: Miles' equation against direct numerical integration of a single-degree-of-
//! freedom response to a flat PSD, the all-mode superposition against per-mode Miles with
//! effective masses, and the wire-load margin of safety.

use vibration::margin::{RandomSettings, random_vibration_check};
use vibration::miles::miles_grms;
use vibration::psd::{G0, Psd};
use vibration::{BaseExcitation, Boundary, Chain, Interface, VibrationError, WireSpring};

fn ss304() -> WireSpring {
    WireSpring {
        youngs_modulus_pa: 193e9,
        diameter_m: 0.203e-3,
        length_m: 6.35e-3,
        holding_strength_n: 16.3,
    }
}

/// Independent check: trapezoid on a fine uniform grid of `|T(f)|^2 S0` for a single-degree-of-
/// freedom oscillator, `T = (1 + 2 i zeta r) / (1 - r^2 + 2 i zeta r)` (absolute acceleration).
fn brute_force_sdof_abs_accel_ms(fn_hz: f64, zeta: f64, s0: f64, f_lo: f64, f_hi: f64) -> f64 {
    let n = 4_000_000;
    let df = (f_hi - f_lo) / n as f64;
    let t2 = |f: f64| {
        let r = f / fn_hz;
        let num = 1.0 + (2.0 * zeta * r).powi(2);
        let den = (1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2);
        num / den * s0
    };
    let mut sum = 0.5 * (t2(f_lo) + t2(f_hi));
    for i in 1..n {
        sum += t2(f_lo + i as f64 * df);
    }
    sum * df
}

#[test]
fn miles_equals_numerical_sdof_integration_on_a_flat_psd() {
    // One wet stage on 2 SS304 wires, fixed base: f_n ~ 479 Hz. Flat 0.1 g^2/Hz from 1 Hz to
    // 100 kHz (wide enough that the band truncation is < 2e-4 of the integral).
    let (m, k, s0) = (0.2175, 2.0 * ss304().stiffness_n_per_m(), 0.1);
    let chain = Chain::uniform(1, m, k, Boundary::FixedBase).unwrap();
    let modes = chain.modes().unwrap();
    let f_n = modes.frequencies_hz[0];
    let psd = Psd::flat(1.0, 1e5, s0).unwrap();
    for q in [10.0, 50.0] {
        let miles = miles_grms(f_n, q, s0);
        let resp = BaseExcitation::new(&chain, &modes, q).unwrap().rms(&psd);
        // Spring force / (m g0) is the pseudo-acceleration w_n^2 z: exactly Miles for white noise.
        let pseudo = resp.interface_force_rms_n[0] / (m * G0);
        assert!((pseudo / miles - 1.0).abs() < 5e-4, "Q={q}: {pseudo} vs Miles {miles}");
        // Absolute acceleration: Miles x sqrt(1 + 1/Q^2).
        let abs = resp.stage_acceleration_grms[0];
        let exact_abs = miles * (1.0 + 1.0 / (q * q)).sqrt();
        assert!((abs / exact_abs - 1.0).abs() < 5e-4, "Q={q}: {abs} vs {exact_abs}");
        // And against an independent brute-force trapezoid over the same band.
        let bf = brute_force_sdof_abs_accel_ms(f_n, 0.5 / q, s0, 1.0, 1e5).sqrt();
        assert!((abs / bf - 1.0).abs() < 1e-5, "Q={q}: {abs} vs brute force {bf}");
        // The quadrature integrates the input itself exactly: Grms^2 = S0 (f_hi - f_lo).
        assert!((resp.input_grms / psd.grms() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn base_interface_force_is_srss_of_effective_mass_miles_for_separated_modes() {
    // Fixed base: k_0 phi_0j = w_j^2 Gamma_j, so the base wire force is
    // sum_j m_eff,j (pseudo-acceleration of mode j). With Q = 50 the modes (ratio ~3) are
    // uncorrelated to < 0.1 %, so its RMS is the root-sum-square of m_eff,j g0 Miles_j.
    let q = 50.0;
    let s0 = 0.05;
    let chain = Chain::new(
        vec![0.2175, 0.2, 0.25, 0.18, 0.2175],
        vec![1.97e6, 1.5e6, 2.2e6, 1.97e6, 3.0e6],
        Boundary::FixedBase,
    )
    .unwrap();
    let modes = chain.modes().unwrap();
    let psd = Psd::flat(1.0, 1e5, s0).unwrap();
    let resp = BaseExcitation::new(&chain, &modes, q).unwrap().rms(&psd);
    let srss: f64 = modes
        .frequencies_hz
        .iter()
        .zip(&modes.effective_mass_kg)
        .map(|(&f, &me)| (me * G0 * miles_grms(f, q, s0)).powi(2))
        .sum::<f64>()
        .sqrt();
    let got = resp.interface_force_rms_n[0];
    assert!((got / srss - 1.0).abs() < 5e-3, "{got} vs SRSS {srss}");
}

#[test]
fn base_excitation_needs_a_fixed_base() {
    let chain = Chain::uniform(3, 0.2, 1e6, Boundary::FreeFree).unwrap();
    let modes = chain.modes().unwrap();
    assert!(matches!(
        BaseExcitation::new(&chain, &modes, 10.0),
        Err(VibrationError::NeedsFixedBase { .. })
    ));
    let fixed = Chain::uniform(3, 0.2, 1e6, Boundary::FixedBase).unwrap();
    let m = fixed.modes().unwrap();
    assert!(BaseExcitation::new(&fixed, &m, 0.2).is_err());
}

fn baseline_interface(mechanisms: u32, preload_n: f64) -> Interface {
    Interface { wire: ss304(), mechanisms, casing_stiffness_per_mechanism_n_per_m: None, preload_n }
}

#[test]
fn margin_of_safety_follows_its_definition_and_the_base_interface_governs() {
    // Baseline: 8 wet stages, 2 SS304 wires per interface, GEVS qualification, Q = 10.
    let masses = vec![0.2175; 8];
    let interface = baseline_interface(2, 3.0);
    let settings =
        RandomSettings { quality_factor: 10.0, sigma_multiple: 3.0, factor_of_safety: 1.25 };
    let psd = Psd::gevs_qualification();
    let chk = random_vibration_check(&masses, &interface, &psd, settings).unwrap();
    // First mode 8 stages: 88.3 Hz, on the GEVS plateau (0.16 g^2/Hz).
    assert!((chk.first_mode_hz - 88.3).abs() < 0.5);
    assert!((chk.psd_at_first_mode_g2_per_hz - 0.16).abs() < 1e-12);
    let miles = miles_grms(chk.first_mode_hz, 10.0, 0.16);
    assert!((chk.miles_peak_g - 3.0 * miles).abs() < 1e-9);
    for im in &chk.interfaces {
        let expect_miles = 3.0 * miles * G0 * 0.2175 * (8 - im.stage) as f64;
        assert!((im.miles_load_n - expect_miles).abs() < 1e-9 * expect_miles);
        let ms = 32.6 / (1.25 * (3.0 + im.miles_load_n.max(im.modal_load_n))) - 1.0;
        assert!((im.margin_of_safety - ms).abs() < 1e-12);
        assert!(im.margin_of_safety <= im.margin_of_safety_miles);
        assert!(im.margin_of_safety <= im.margin_of_safety_modal);
    }
    // The wire load decreases outwards: the base interface carries the whole stack.
    for w in chk.interfaces.windows(2) {
        assert!(w[0].modal_load_n > w[1].modal_load_n);
    }
    assert_eq!(chk.governing_stage, 0);
    // 0.2 mm SS304 wires alone cannot hold a 1.7 kg stack at ~45 g peak: negative margin.
    assert!(chk.min_margin_of_safety < 0.0);
}

#[test]
fn margin_grows_with_wire_strength_and_shrinks_with_level() {
    let masses = vec![0.2175; 3];
    let psd = Psd::gevs_qualification();
    let s = RandomSettings::default();
    let base = random_vibration_check(&masses, &baseline_interface(4, 0.0), &psd, s).unwrap();
    let mut strong = baseline_interface(4, 0.0);
    strong.wire.holding_strength_n *= 100.0;
    let strong = random_vibration_check(&masses, &strong, &psd, s).unwrap();
    // Strength x100 with the same stiffness: (1 + MS) scales by exactly 100.
    let r = (1.0 + strong.min_margin_of_safety) / (1.0 + base.min_margin_of_safety);
    assert!((r - 100.0).abs() < 1e-9);
    // Halving the PSD level scales every RMS load by 1/sqrt(2).
    let half =
        Psd::new(&psd.points().iter().map(|&(f, v)| (f, 0.5 * v)).collect::<Vec<_>>()).unwrap();
    let h = random_vibration_check(&masses, &baseline_interface(4, 0.0), &half, s).unwrap();
    let ratio = h.interfaces[0].modal_load_n / base.interfaces[0].modal_load_n;
    assert!((ratio - 0.5f64.sqrt()).abs() < 1e-12);
}

#[test]
fn bad_random_settings_are_named_errors() {
    let psd = Psd::gevs_qualification();
    let i = baseline_interface(2, 0.0);
    let bad = RandomSettings { factor_of_safety: 0.5, ..RandomSettings::default() };
    assert!(matches!(
        random_vibration_check(&[0.2], &i, &psd, bad),
        Err(VibrationError::OutOfRange(r)) if r.name == "factor of safety"
    ));
    let bad = RandomSettings { quality_factor: f64::INFINITY, ..RandomSettings::default() };
    assert!(random_vibration_check(&[0.2], &i, &psd, bad).is_err());
}
