//! The fuse rows of VALIDATION.md, energy conservation, model agreement and convergence.

use thermal_fuse::survey::{
    ZERO_CELSIUS_K, available_wire_energy, full_melt_energy, holding_load, sensible_fuse_energy,
};
use thermal_fuse::{
    Design, Environment, FuseOutcome, FuseStatus, Material, SolverOptions, SurveyInputs,
    ThermalModel, Topology, Wire, fusing_metric, release, survey,
};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Runs the transient and asserts that both energy books close to 1e-6 relative.
fn run(design: &Design, options: &SolverOptions) -> FuseOutcome {
    let o = release(design, options).unwrap();
    let e = o.energy;
    assert!(e.drawn_j > 0.0);
    assert!(e.circuit_residual_j().abs() <= 1e-6 * e.drawn_j, "circuit books: {e:?}");
    assert!(e.wire_residual_j().abs() <= 1e-6 * e.wire_joule_j, "wire books: {e:?}");
    o
}

fn with_esr(esr: f64, harness: f64) -> Design {
    let mut d = Design::thesis_vacuum_test(harness);
    d.capacitor.esr_ohm = esr;
    d
}

const SS304_D: f64 = 0.203e-3;
const SS304_L: f64 = 6.35e-3;

#[test]
fn fusing_metric_ss304_is_11_09() {
    // VALIDATION.md: rho 8000, c 500, Tm 1400 C, UTS 505 MPa, T0 = 0 C -> 11.09 (1 %).
    let g = fusing_metric(Material::Ss304, ZERO_CELSIUS_K);
    assert!(rel(g, 11.09) < 0.01, "{g}");
}

#[test]
fn ss304_wire_holds_16_3_n() {
    // VALIDATION.md: 0.203 mm SS304 wire -> 16.3 N (2 %), UTS x pi d^2 / 4.
    let f = holding_load(Material::Ss304, SS304_D);
    assert!(rel(f, 16.3) < 0.02, "{f}");
}

#[test]
fn sensible_fuse_energy_is_1_15_j_and_full_melt_about_1_8_j() {
    // VALIDATION.md: E_f = Gamma F l (thesis eq. 2.2) with F the wire's holding load = 1.151 J
    // (1 %). A full melt with the temperature-dependent specific heat and latent heat, from
    // room temperature, needs ~1.8 J (checked to 5 %).
    let f = holding_load(Material::Ss304, SS304_D);
    let e = sensible_fuse_energy(Material::Ss304, f, SS304_L, ZERO_CELSIUS_K);
    assert!(rel(e, 1.151) < 0.01, "{e}");
    let area = Wire::thesis().area_m2();
    let full = full_melt_energy(Material::Ss304, area, SS304_L, 293.15);
    assert!(rel(full, 1.8) < 0.05, "{full}");
}

#[test]
fn pure_tin_fusing_metric_is_about_26_not_1_3() {
    // VALIDATION.md: the thesis prints 1.3; real pure tin (UTS ~15 MPa) gives ~26. We report
    // ours: 7265 x 228 x 231.9 K / 15 MPa = 25.6.
    let g = fusing_metric(Material::PureTin, ZERO_CELSIUS_K);
    assert!((25.0..27.0).contains(&g), "{g}");
}

#[test]
fn vacuum_test_without_contact_resistance_lumped() {
    // VALIDATION.md: lumped model, no lead/contact resistance: ~80 ms, 3.5 J, 4.195 V (10 %).
    let o = run(&with_esr(0.2, 0.0), &SolverOptions::default());
    let t = o.stage_release_time_s().unwrap();
    assert!(rel(t, 0.080) < 0.10, "{t}");
    assert!(rel(o.energy.drawn_j, 3.5) < 0.10, "{}", o.energy.drawn_j);
    assert!((o.final_capacitor_voltage_v - 4.195).abs() < 0.01);
}

#[test]
fn vacuum_test_with_47_mohm_contact_resistance_reproduces_100_ms() {
    // VALIDATION.md: ~47 mOhm of leads and contacts gives ~100 ms, 3.9 J, 4.17 V (10 %), i.e.
    // the thesis's ~100 ms, 4 J, 4.2 V (section 2.4.1). Both thermal models.
    for options in [SolverOptions::default(), SolverOptions::finite_volume(50)] {
        let o = run(&Design::thesis_vacuum_test(0.047), &options);
        assert_eq!(o.status, FuseStatus::AllReleased);
        let t = o.stage_release_time_s().unwrap();
        assert!(rel(t, 0.100) < 0.10, "{:?}: {t}", options.model);
        assert!(rel(o.energy.drawn_j, 3.9) < 0.10, "{}", o.energy.drawn_j);
        assert!(rel(o.energy.drawn_j, 4.0) < 0.10);
        assert!((o.final_capacitor_voltage_v - 4.17).abs() < 0.02);
        assert!(rel(o.final_capacitor_voltage_v, 4.2) < 0.10);
        // Energy drawn = C (V0^2 - Vf^2) / 2 (the thesis's 4.4 -> 4.2 V is only 3.44 J).
        let vf = o.final_capacitor_voltage_v;
        assert!(rel(o.energy.drawn_j, 2.0 * (4.4 * 4.4 - vf * vf)) < 1e-9);
        // Split between wire, ESR and harness: the wire takes under half.
        assert!(o.energy.esr_j > o.energy.harness_j && o.energy.wire_joule_j < o.energy.drawn_j);
    }
}

#[test]
fn esr_sweep_lower_esr_fuses_faster() {
    // VALIDATION.md: 0.1 Ohm ~46 ms, 0.5 Ohm ~250 ms (10 %), 2 Ohm does not fuse (lumped model,
    // no contact resistance, 5 s limit).
    let opt = SolverOptions::default();
    let t01 = run(&with_esr(0.1, 0.0), &opt).stage_release_time_s().unwrap();
    let t02 = run(&with_esr(0.2, 0.0), &opt).stage_release_time_s().unwrap();
    let t05 = run(&with_esr(0.5, 0.0), &opt).stage_release_time_s().unwrap();
    assert!(rel(t01, 0.046) < 0.10, "{t01}");
    assert!(rel(t05, 0.250) < 0.10, "{t05}");
    assert!(t01 < t02 && t02 < t05);
    let o = run(&with_esr(2.0, 0.0), &opt);
    assert_eq!(o.status, FuseStatus::NotFused);
    assert!(o.stage_release_time_s().is_none());
    let tp = o.peak_temperature_k();
    assert!(tp > 1000.0 && tp < Material::Ss304.props().melting_point_k, "{tp}");
    // With conduction into the terminals (1-D) the peak stays far lower.
    let o1 = run(&with_esr(2.0, 0.0), &SolverOptions::finite_volume(40));
    assert_eq!(o1.status, FuseStatus::NotFused);
    assert!(o1.peak_temperature_k() < tp);
}

#[test]
fn pure_tin_against_200_mohm_does_not_fuse() {
    // ARCHITECTURE.md / thesis 2.1.1: a tin wire holding 40 N (1.84 mm) has ~0.3 mOhm against the
    // 200 mOhm ESR: almost no power reaches it. A normal NotFused outcome.
    let d = thermal_fuse::survey::diameter_for_load(Material::PureTin, 40.0, 1.0).unwrap();
    let mut design = Design::thesis_vacuum_test(0.0);
    design.wires[0] = Wire { material: Material::PureTin, diameter_m: d, ..Wire::thesis() };
    let o = run(&design, &SolverOptions::finite_volume(20));
    assert_eq!(o.status, FuseStatus::NotFused);
    assert!(o.peak_temperature_k() < 400.0);
}

#[test]
fn terminal_voltage_dips_by_the_esr_drop_and_recovers() {
    // At t = 0 the terminal voltage is the divider V0 R / (R + ESR) with the cold wire; after
    // release the circuit is open and the terminal voltage equals the capacitor voltage.
    let opt = SolverOptions { record_traces: true, ..SolverOptions::default() };
    let d = Design::thesis_vacuum_test(0.047);
    let o = run(&d, &opt);
    let tr = o.traces.as_ref().unwrap();
    let r_w = d.wires[0].resistance_at(293.15);
    let expect = 4.4 * (r_w + 0.047) / (r_w + 0.047 + 0.2);
    assert!(rel(tr.terminal_voltage_v[0], expect) < 1e-12);
    assert!(rel(tr.current_a[0], 4.4 / (r_w + 0.247)) < 1e-12);
    let last = tr.time_s.len() - 1;
    assert_eq!(tr.current_a[last], 0.0);
    assert_eq!(tr.terminal_voltage_v[last], o.final_capacitor_voltage_v);
    // The wire heats, its resistance rises, the current falls and the terminal voltage rises.
    assert!(tr.current_a[last - 1] < tr.current_a[0]);
    assert!(tr.terminal_voltage_v[last - 1] > tr.terminal_voltage_v[0]);
    assert_eq!(o.min_terminal_voltage_v, tr.terminal_voltage_v[0]);
}

#[test]
fn lumped_and_1d_agree_in_the_adiabatic_limit() {
    // No surface losses and insulated terminals: every cell sees the same current and heats
    // alike, so the 1-D line must reproduce the lumped node (to the step-pattern level).
    let lumped = SolverOptions { surface_losses: false, ..SolverOptions::default() };
    let mut fv = SolverOptions::finite_volume(30);
    fv.surface_losses = false;
    fv.terminal_heat_sinks = false;
    let d = Design::thesis_vacuum_test(0.047);
    let a = run(&d, &lumped);
    let b = run(&d, &fv);
    let (ta, tb) = (a.stage_release_time_s().unwrap(), b.stage_release_time_s().unwrap());
    assert!(rel(ta, tb) < 1e-9, "{ta} {tb}");
    assert!(rel(a.energy.drawn_j, b.energy.drawn_j) < 1e-9);
    // Adiabatic: the wire's Joule heat is its full-melt enthalpy.
    let full = full_melt_energy(Material::Ss304, d.wires[0].area_m2(), SS304_L, 293.15);
    assert!(rel(a.energy.wire_joule_j, full) < 1e-6);
    // With heat-sinking terminals the mid-span still melts on the adiabatic time scale
    // (diffusion length sqrt(alpha t) ~ 0.6 mm << 3.2 mm half length): within 5 %.
    let c = run(&d, &SolverOptions::finite_volume(50));
    let tc = c.stage_release_time_s().unwrap();
    assert!(rel(tc, ta) < 0.05, "{tc} {ta}");
    let x = c.wires[0].melt_position_m.unwrap();
    assert!((x - SS304_L / 2.0).abs() < 0.2 * SS304_L, "{x}");
}

#[test]
fn grid_convergence_of_the_1d_model() {
    // Release time with 25, 50, 100, 200 cells: successive differences shrink and the
    // result settles to 0.5 %.
    let d = Design::thesis_vacuum_test(0.047);
    let t: Vec<f64> = [25, 50, 100, 200]
        .iter()
        .map(|&n| run(&d, &SolverOptions::finite_volume(n)).stage_release_time_s().unwrap())
        .collect();
    let d1 = (t[1] - t[0]).abs();
    let d2 = (t[2] - t[1]).abs();
    let d3 = (t[3] - t[2]).abs();
    assert!(d2 < d1 && d3 < d2, "{t:?}");
    assert!(rel(t[2], t[3]) < 0.005, "{t:?}");
}

#[test]
fn step_convergence_is_first_order() {
    // Lumped model (no conduction limit on the step): halving every step limit (temperature,
    // melt fraction, voltage) roughly halves the change in the release time (first-order
    // lagged resistance), and the result settles to 1e-4.
    let d = Design::thesis_vacuum_test(0.047);
    let times = |options: SolverOptions| -> Vec<f64> {
        [1.0, 0.5, 0.25, 0.125]
            .iter()
            .map(|&s| {
                let mut o = options;
                o.max_temperature_step_k = 16.0 * s;
                o.max_melt_fraction_step = 0.08 * s;
                o.max_voltage_step_fraction = 8e-3 * s;
                run(&d, &o).stage_release_time_s().unwrap()
            })
            .collect()
    };
    let t = times(SolverOptions::default());
    let d1 = (t[1] - t[0]).abs();
    let d2 = (t[2] - t[1]).abs();
    let d3 = (t[3] - t[2]).abs();
    assert!(d2 < 0.7 * d1 && d3 < 0.7 * d2, "{t:?}");
    assert!(d2 > 0.3 * d1 && d3 > 0.3 * d2, "{t:?}");
    assert!(rel(t[2], t[3]) < 1e-4, "{t:?}");
    // 1-D, 50 cells: the conduction stability limit already keeps steps small; refinement
    // changes the release time by less than 1e-4.
    let t = times(SolverOptions::finite_volume(50));
    assert!(rel(t[0], t[3]) < 1e-4, "{t:?}");
}

#[test]
fn parallel_wires_share_then_the_survivor_takes_the_current() {
    // Two parallel wires at the same voltage heat per unit volume as V^2 / (rho L^2), whatever
    // their diameter; a 10 mOhm contact on wire 1 lowers its voltage, so wire 0 melts first.
    // The survivor then carries all the network current (its current jumps) and melts later.
    let mut d = Design::uniform(
        thermal_fuse::Capacitor::thesis(),
        0.0,
        Wire::thesis(),
        2,
        Topology::Parallel,
        Environment::Vacuum,
    );
    d.wires[1].contact_resistance_ohm = 0.010;
    let opt = SolverOptions { record_traces: true, ..SolverOptions::default() };
    let o = run(&d, &opt);
    assert_eq!(o.status, FuseStatus::AllReleased);
    let t0 = o.wires[0].release_time_s.unwrap();
    let t1 = o.wires[1].release_time_s.unwrap();
    assert!(t0 < t1);
    assert!(o.release_skew_s().unwrap() > 0.0);
    let tr = o.traces.unwrap();
    let k = tr.time_s.iter().position(|&t| t >= t0).unwrap();
    assert!(tr.wire_current_a[1][k] > 1.2 * tr.wire_current_a[1][k - 1]);
    assert_eq!(tr.wire_current_a[0][k], 0.0);
    // Diameter alone makes almost no skew in parallel (only through surface losses).
    let mut d = Design::uniform(
        thermal_fuse::Capacitor::thesis(),
        0.0,
        Wire::thesis(),
        2,
        Topology::Parallel,
        Environment::Vacuum,
    );
    d.wires[0].diameter_m *= 0.98;
    let o = run(&d, &SolverOptions::default());
    let t = o.stage_release_time_s().unwrap();
    assert!(o.release_skew_s().unwrap() < 0.01 * t);
}

#[test]
fn series_string_opens_at_its_first_melt() {
    // Identical series wires melt together; a 2 % thicker one is left intact when the thinner
    // one opens the string.
    let mut d = Design::uniform(
        thermal_fuse::Capacitor::thesis(),
        0.0,
        Wire::thesis(),
        2,
        Topology::Series,
        Environment::Vacuum,
    );
    let o = run(&d, &SolverOptions::default());
    assert_eq!(o.status, FuseStatus::AllReleased);
    assert_eq!(o.release_skew_s(), Some(0.0));
    d.wires[1].diameter_m *= 1.02;
    let o = run(&d, &SolverOptions::default());
    assert_eq!(o.status, FuseStatus::PartiallyReleased);
    assert!(o.wires[0].release_time_s.is_some() && o.wires[1].release_time_s.is_none());
}

#[test]
fn air_adds_convective_loss() {
    // In air the wire loses heat by convection too: a slow discharge releases later.
    let mut d = with_esr(0.5, 0.0);
    let tv = run(&d, &SolverOptions::default()).stage_release_time_s().unwrap();
    d.environment = Environment::Air;
    let o = run(&d, &SolverOptions::default());
    assert!(o.energy.convected_j > 0.0);
    assert!(o.stage_release_time_s().unwrap() > tv);
}

#[test]
fn survey_fig_2_4_ordering() {
    // Thesis Fig 2-4 inputs: 40 N, 6.35 mm, 50 J, 200 / 100 mOhm. SS304 sized for 40 N has
    // ~58 mOhm; copper and the aluminium alloys ~5 mOhm or less and cannot get their fusing
    // energy out of the capacitor at 200 mOhm; SS304 can, with margin.
    let rows = survey(&SurveyInputs::thesis()).unwrap();
    let row = |m: Material| *rows.iter().find(|r| r.material == m).unwrap();
    let ss = row(Material::Ss304);
    assert!(rel(ss.resistance_ohm, 0.0577) < 0.01, "{}", ss.resistance_ohm);
    assert!(ss.available_energy_j[0] > 2.0 * ss.sensible_fuse_energy_j);
    assert!(ss.available_energy_j[1] > ss.available_energy_j[0]);
    for m in [Material::Copper, Material::Al6061T6] {
        let r = row(m);
        assert!(r.resistance_ohm < 0.006, "{m}: {}", r.resistance_ohm);
        assert!(r.available_energy_j[0] < r.sensible_fuse_energy_j, "{m}");
    }
    // Al 7075-T6 (4.7 mOhm) gets 1.14 J on the ideal divider against 0.57 J sensible and
    // 1.05 J full melt: only marginally, before any loss — ours, not stated in the thesis.
    let al = row(Material::Al7075T6);
    assert!(al.resistance_ohm < 0.006);
    assert!(al.available_energy_j[0] < 1.2 * al.full_melt_energy_j);
    let tin = row(Material::PureTin);
    assert!(tin.resistance_ohm < 0.02 * 0.2);
    // Materials beating SS304 on both fusing energy and resistance. The thesis names BeCu;
    // with handbook data (C17200 22 % IACS) BeCu has ~16 mOhm, so ours are SS316, NiCr and Ti-6Al-4V.
    let better: Vec<Material> = rows
        .iter()
        .filter(|r| {
            r.sensible_fuse_energy_j < ss.sensible_fuse_energy_j
                && r.resistance_ohm > ss.resistance_ohm
        })
        .map(|r| r.material)
        .collect();
    assert_eq!(better, vec![Material::Ss316, Material::Nichrome8020, Material::Ti6Al4V]);
    // Fig 2-4 divider at R = ESR gives half the energy.
    assert!(rel(available_wire_energy(50.0, 0.2, 0.2).unwrap(), 25.0) < 1e-15);
}

#[test]
fn invalid_inputs_are_errors_not_panics() {
    let mut d = Design::thesis_vacuum_test(0.0);
    d.capacitor.esr_ohm = -1.0;
    let e = release(&d, &SolverOptions::default()).unwrap_err();
    assert!(e.to_string().contains("capacitor.esr_ohm"), "{e}");
    let mut d = Design::thesis_vacuum_test(0.0);
    d.wires.clear();
    assert!(release(&d, &SolverOptions::default()).is_err());
    let opt = SolverOptions {
        model: ThermalModel::FiniteVolume { cells: 0 },
        ..SolverOptions::default()
    };
    let e = release(&Design::thesis_vacuum_test(0.0), &opt).unwrap_err();
    assert!(e.to_string().contains("cells"), "{e}");
}

#[test]
fn one_d_steady_state_matches_the_uniform_source_parabola() {
    // A small, nearly constant current (1e5 F, 21 mV) heats the wire a few kelvin; with the
    // terminals as heat sinks and no surface loss, the steady mid-span rise is
    // q''' L^2 / (8 k), q''' = j^2 rho_e (properties at the mean temperature, 1 %), reached after
    // a few L^2 / (pi^2 alpha) ~ 1 s; at steady state the Joule power leaves through the
    // terminals.
    let mut d = Design::thesis_vacuum_test(0.0);
    d.capacitor.esr_ohm = 0.0;
    d.capacitor.capacitance_f = 1e5;
    d.capacitor.initial_voltage_v = 0.0207;
    let opt = SolverOptions {
        time_limit_s: 8.0,
        surface_losses: false,
        ..SolverOptions::finite_volume(21)
    };
    let o = run(&d, &opt);
    assert_eq!(o.status, FuseStatus::NotFused);
    let w = &d.wires[0];
    let p = Material::Ss304.props();
    let mid = &o.wires[0].profile[10];
    assert!((mid.0 - SS304_L / 2.0).abs() < 1e-12);
    let rise = mid.1 - 293.15;
    let t_mean = 293.15 + 2.0 / 3.0 * rise;
    let i = d.capacitor.initial_voltage_v / (w.resistance_at(t_mean));
    let j = i / w.area_m2();
    let expect = j * j * p.resistivity.eval(t_mean) * SS304_L * SS304_L
        / (8.0 * p.thermal_conductivity.eval(t_mean));
    assert!(rise > 3.0 && rel(rise, expect) < 0.01, "{rise} vs {expect}");
    // Symmetric profile, terminals coldest.
    let pr = &o.wires[0].profile;
    assert!((pr[0].1 - pr[20].1).abs() < 1e-9 && pr[0].1 < mid.1);
    assert!(o.energy.terminals_j > 0.5 * o.energy.wire_joule_j);
}

#[test]
fn a_capacitor_too_small_to_melt_a_wire_stops_at_once() {
    // 1 uF at 4.4 V holds 9.7 uJ; a full melt of the thesis wire needs 1.80 J. Before the energy
    // stop the drained discharge was stepped at 0.4 ns to the 5 s limit (50 million steps, ~1 min).
    let mut d = Design::thesis_vacuum_test(0.0);
    d.capacitor.capacitance_f = 1e-6;
    let started = std::time::Instant::now();
    let o = release(&d, &SolverOptions::default()).unwrap();
    assert!(started.elapsed().as_secs_f64() < 0.5, "{:?}", started.elapsed());
    assert_eq!(o.status, FuseStatus::NotFused);
    let thermal_fuse::FuseEnd::EnergyExhausted { remaining_j, needed_j } = o.ended else {
        panic!("ended by {:?}", o.ended)
    };
    assert!(remaining_j < 1e-5 && needed_j > 1.7, "{remaining_j} {needed_j}");
    assert!(o.ended.text().contains("cannot melt any wire"), "{}", o.ended.text());
}

#[test]
fn a_draining_capacitor_stops_when_no_wire_can_melt() {
    // 50 mF at 4.4 V: 0.48 J, a quarter of what one wire needs. The run follows the discharge
    // until the rest could not melt a wire, far short of the 5 s limit, and the books close.
    let mut d = Design::thesis_vacuum_test(0.0);
    d.capacitor.capacitance_f = 0.05;
    let o = run(&d, &SolverOptions::default());
    assert_eq!(o.status, FuseStatus::NotFused);
    assert!(matches!(o.ended, thermal_fuse::FuseEnd::EnergyExhausted { .. }), "{:?}", o.ended);
    assert!(o.end_time_s < 1.0 && o.steps < 20_000, "{} s, {} steps", o.end_time_s, o.steps);
    // What was left could not have heated the wire noticeably: the drawn energy is the whole.
    assert!(o.energy.drawn_j > 0.99 * 0.5 * 0.05 * 4.4 * 4.4, "{:?}", o.energy);
    // A design that fuses is not cut short.
    let f = run(&Design::thesis_vacuum_test(0.0), &SolverOptions::default());
    assert_eq!(f.ended, thermal_fuse::FuseEnd::AllReleased);
}

#[test]
fn a_transient_past_the_work_limit_is_an_error_naming_it() {
    // A 100 F capacitor behind 2 Ohm does not drain within 1000 s, and the 2000-cell model's
    // conduction limit asks sub-microsecond steps: billions of cell updates.
    let mut d = with_esr(2.0, 0.0);
    d.capacitor.capacitance_f = 100.0;
    let o = SolverOptions { time_limit_s: 1000.0, ..SolverOptions::finite_volume(2000) };
    let e = release(&d, &o).unwrap_err().to_string();
    assert!(e.contains("work limit") && e.contains("cell updates"), "{e}");
}
