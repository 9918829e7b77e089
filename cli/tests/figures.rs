//! The tables behind the papers' figures (`stagesim figure`) and the fuel-neglected model
//! (`--no-fuel`), run as a user runs them: each published number within the tolerance of
//! VALIDATION.md, each table equal to what `mission` reports for the same quantity, and the
//! CSV and PNG written from the same cells.

use serde_json::Value;
use std::process::Command;

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_stagesim")).args(args).output().unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = run(&[args, &["--json"]].concat());
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The one figure table `stagesim figure NAME [extra]` gives.
fn figure(name: &str, extra: &[&str]) -> Value {
    let j = json(&[&["figure", name], extra].concat());
    let f = j["figures"].as_array().unwrap();
    assert_eq!(f.len(), 1, "{j}");
    f[0].clone()
}

/// Column `name` of a figure table as (x, value) pairs (cells without a value left out).
fn column(t: &Value, name: &str) -> Vec<(f64, f64)> {
    let k = t["columns"]
        .as_array()
        .unwrap()
        .iter()
        .position(|c| c["name"] == name)
        .unwrap_or_else(|| panic!("no column {name} in {}", t["columns"]));
    t["rows"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|r| Some((r[0].as_f64()?, r[k].as_f64()?)))
        .collect()
}

fn at(col: &[(f64, f64)], x: f64) -> f64 {
    col.iter().find(|p| (p.0 - x).abs() < 1e-9).unwrap_or_else(|| panic!("no x = {x}")).1
}

fn notes(t: &Value) -> String {
    t["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn paper_fig4_error_of_the_approximation_per_stage_count() {
    // VALIDATION.md: eq 6 at Isp 1000 s: under 5 %, always an under-estimate, -4.6 % at N = 10
    // (0.05 pp); eq 3 against eq 1 without fuel: ~0.7 % at N = 10, -0.66 % (0.02 pp).
    let t = figure("paper-fig4", &[]);
    let isp1000 = column(&t, "eq 6 against exact, Isp 1000 s");
    let no_fuel = column(&t, "eq 3 against eq 1, fuel neglected");
    assert_eq!(isp1000.len(), 10);
    assert!(isp1000.iter().all(|p| p.1 <= 0.0 && p.1 > -5.0), "{isp1000:?}");
    assert!((at(&isp1000, 10.0) + 4.6).abs() < 0.05, "{isp1000:?}");
    assert!((at(&no_fuel, 10.0) + 0.66).abs() < 0.02, "{no_fuel:?}");
    // A higher Isp burns less fuel: a smaller error at every N (paper Fig 4).
    let isp2500 = column(&t, "eq 6 against exact, Isp 2500 s");
    for ((_, a), (_, b)) in isp1000.iter().zip(&isp2500).skip(1) {
        assert!(b.abs() < a.abs(), "{isp2500:?}");
    }
    // Thesis Fig 3-8 is the fuel-neglected column, the same numbers under the same name, and
    // `--no-fuel` on the paper's name gives it.
    let t38 = figure("thesis-fig3-8", &[]);
    assert_eq!(column(&t38, "eq 3 against eq 1, fuel neglected"), no_fuel);
    assert_eq!(figure("paper-fig4", &["--no-fuel"])["entry"]["name"], "thesis-fig3-8");
    assert_eq!(figure("thesis-fig3-10", &[])["entry"]["name"], "paper-fig4");
}

#[test]
fn thesis_fig3_9_error_below_1_percent_at_the_expected_mass_ratio() {
    // Thesis 3.2.1: for rho ~ 0.025 and fewer than 10 stages the error is below 1 %; it grows
    // with rho and with N (thesis eq 3.30).
    let t = figure("thesis-fig3-9", &[]);
    let ns = ["N = 2", "N = 4", "N = 6", "N = 8", "N = 10"];
    for n in ns {
        assert!(at(&column(&t, n), 0.025).abs() < 1.0, "{n}");
    }
    for w in ns.windows(2) {
        let (a, b) = (column(&t, w[0]), column(&t, w[1]));
        for ((_, ea), (_, eb)) in a.iter().zip(&b) {
            assert!(eb.abs() > ea.abs());
        }
        assert!(b.windows(2).all(|p| p[1].1.abs() > p[0].1.abs()));
    }
}

#[test]
fn paper_fig5_and_thesis_fig3_11_steps_agree_with_mission() {
    // The closed form under-estimates the Delta-V of every N (paper section II), so ceil(eq 7)
    // never asks for fewer stages than the exact count.
    for (name, closed, exact) in [
        (
            "paper-fig5",
            "largest Delta-V of N stages, eq 6 (ceil(eq 7) steps past it)",
            "largest Delta-V of N stages, exact rocket equation, fuel burned",
        ),
        (
            "thesis-fig3-11",
            "largest Delta-V of N stages, eq 3 (ceil(thesis eq 3.36) steps past it)",
            "largest Delta-V of N stages, eq 1",
        ),
    ] {
        let t = figure(name, &[]);
        let (c, x) = (column(&t, closed), column(&t, exact));
        assert!(c.len() >= 12);
        assert!(c.iter().zip(&x).all(|(a, b)| a.1 <= b.1 + 1e-9), "{name}");
    }
    // One value, one name: the N = 8 row is mission's 8 -> 9 transition (10.0 m/s apart against
    // the paper's 9 m/s; VALIDATION.md, 0.5 m/s) and the eq 6 / exact capability of its 8 stages.
    let m = &json(&["mission"])["mission"];
    let t = figure("thesis-fig3-11", &[]);
    let eq3 = at(
        &column(&t, "largest Delta-V of N stages, eq 3 (ceil(thesis eq 3.36) steps past it)"),
        8.0,
    );
    let eq1 = at(&column(&t, "largest Delta-V of N stages, eq 1"), 8.0);
    assert_eq!(eq3, m["transition_no_fuel"]["eq3_m_s"].as_f64().unwrap());
    assert_eq!(eq1, m["transition_no_fuel"]["eq1_m_s"].as_f64().unwrap());
    assert!((eq1 - eq3 - 10.0).abs() < 0.5);
    assert!(notes(&t).contains("9 m/s apart"), "{}", notes(&t));
    let t5 = figure("paper-fig5", &[]);
    let eq6 = at(&column(&t5, "largest Delta-V of N stages, eq 6 (ceil(eq 7) steps past it)"), 8.0);
    assert_eq!(eq6, m["achieves"]["delta_v_capability_eq6_m_s"].as_f64().unwrap());
    let ex =
        at(&column(&t5, "largest Delta-V of N stages, exact rocket equation, fuel burned"), 8.0);
    assert!((ex / m["achieves"]["delta_v_capability_m_s"].as_f64().unwrap() - 1.0).abs() < 1e-12);
}

#[test]
fn paper_fig6_boundaries_eq8_is_conservative_and_close() {
    // Paper Fig 6: eq 8 and the exact boundary show no visible difference at 2.5 km/s; eq 8
    // under-estimates the Delta-V, so it asks for at least the exact thrust. Tolerance 3 %.
    let t = figure("paper-fig6", &[]);
    let cols = t["columns"].as_array().unwrap();
    assert_eq!(cols[0]["name"], "lifetime L / L0");
    let mut pairs = 0;
    for n in 1..=10 {
        let name = format!("N = {n}, eq 8");
        if !cols.iter().any(|c| c["name"] == name.as_str()) {
            continue;
        }
        let (a, x) = (column(&t, &name), column(&t, &format!("N = {n}, exact")));
        assert_eq!(a.len(), 11);
        for (p, q) in a.iter().zip(&x) {
            assert!(p.1 >= q.1 && p.1 / q.1 - 1.0 < 0.03, "N = {n}: {p:?} {q:?}");
        }
        // F L is constant along a line (thesis eq 3.38).
        assert!((a[0].1 - 2.0 * a[10].1).abs() < 1e-9 * a[0].1);
        pairs += 1;
    }
    assert!(pairs >= 8, "{cols:?}");
    // The baseline's 8 stages reach 2.5 km/s at their own thrust: the N = 8 boundary at L0 is
    // below F0 (mission: 2972.8 m/s exact).
    assert!(at(&column(&t, "N = 8, exact"), 1.0) < 1.0);
    // Without fuel (thesis Fig 3-13) every stage count needs more thrust: no fuel mass flow
    // leaves the spacecraft heavier.
    let t13 = figure("thesis-fig3-13", &[]);
    for n in [4, 8] {
        let a = at(&column(&t13, &format!("N = {n}, exact")), 1.0);
        assert!(a > at(&column(&t, &format!("N = {n}, exact")), 1.0));
    }
}

#[test]
fn paper_fig7_and_thesis_fig3_17_firing_time_ratio() {
    // VALIDATION.md: thesis eq 3.51 (no fuel) +0.53 % at 3 km/s (0.05 pp); eq 11 with fuel
    // +2.1 % (0.1 pp) against the paper's ~1 %, with the reason printed; staging saves ~10 % at
    // 3 km/s (time-propagated 10.3 %, 0.2 pp).
    let t17 = figure("thesis-fig3-17", &[]);
    assert!((at(&column(&t17, "closed form against exact"), 3000.0) - 0.53).abs() < 0.05);
    let t7 = figure("paper-fig7", &[]);
    assert!((at(&column(&t7, "closed form against exact"), 3000.0) - 2.1).abs() < 0.1);
    assert!(
        notes(&t7).contains("+2.06 % off the exact tau (paper section IV: ~1 %"),
        "{}",
        notes(&t7)
    );
    assert!(notes(&t7).contains("10.3 % shorter"), "{}", notes(&t7));
    let tau = at(&column(&t7, "tau, exact (stages fired in turn)"), 3000.0);
    assert!((100.0 * (1.0 - tau) - 10.3).abs() < 0.2, "{tau}");
}

#[test]
fn paper_fig8_and_thesis_fig3_19_are_missions_distribution() {
    // VALIDATION.md: mean -0.8 % (0.1 pp), std -9 % (1 pp) with fuel; the figure's statistics
    // are mission's paper_fig8_five_stages (same samples, same seed) and its density
    // integrates to the Monte Carlo's in-range fraction.
    let mission = json(&["mission"]);
    let m = &mission["mission"]["paper_fig8_five_stages"];
    let t = figure("paper-fig8", &[]);
    let text = notes(&t);
    let pct = |x: f64| format!("({:+.2} %)", 100.0 * x);
    assert!(text.contains(&pct(m["eq14_mean_error_fraction"].as_f64().unwrap())), "{text}");
    let mean = 100.0 * m["eq14_mean_error_fraction"].as_f64().unwrap();
    assert!((mean + 0.8).abs() < 0.1, "{mean}");
    let mc = column(&t, "5 stages, paper: Monte Carlo, fuel burned, 200000 samples, seed 1");
    let w = mc[1].0 - mc[0].0;
    let area: f64 = mc.iter().map(|p| p.1 * w).sum();
    assert!(area > 0.999 && area <= 1.0 + 1e-12, "{area}");
    let pdf = column(&t, "5 stages, paper: normal density, eqs 14-15");
    let area: f64 = pdf.iter().map(|p| p.1 * w).sum();
    assert!((area - 1.0).abs() < 0.01, "{area}");
    // Beside the paper's five, the design's own 8 stages, as mission reports them (its
    // distribution, the loaded tank: same samples, same seed), each curve on its own bins.
    assert!(t["title"].as_str().unwrap().contains("5 stages (paper) and 8 (design)"));
    let own = &mission["mission"]["distribution"];
    assert_eq!(own["stages"], 8);
    assert!(
        text.contains(&format!(
            "8 stages, design: eq 14 mean {:.1} m/s, Monte Carlo {:.1} m/s",
            own["eq14_mean_m_s"].as_f64().unwrap(),
            own["monte_carlo_mean_m_s"].as_f64().unwrap()
        )),
        "{text}"
    );
    let mc8 = column(&t, "8 stages, design: Monte Carlo, loaded tank, 200000 samples, seed 1");
    let w8 = mc8[1].0 - mc8[0].0;
    let area: f64 = mc8.iter().map(|p| p.1 * w8).sum();
    assert!(area > 0.999 && area <= 1.0 + 1e-12, "{area}");
    let pdf8 = column(&t, "8 stages, design: normal density, eqs 14-15");
    assert_eq!(pdf8.len(), mc8.len());
    assert!(mc8[0].0 > mc.last().unwrap().0, "8 stages reach further than 5");
    // Without fuel (thesis Fig 3-19) the normal density is a good fit: both moments within 1 %
    // (the eq 2 mass average against eq 1's per-stage masses).
    let t19 = figure("paper-fig8", &["--no-fuel"]);
    assert_eq!(t19["entry"]["name"], "thesis-fig3-19");
    let nf = &json(&["mission", "--no-fuel"])["mission"]["fuel_neglected"]["distribution"];
    assert_eq!(nf["mass_average"], "no-fuel");
    assert_eq!(nf["fuel_model"], "neglected");
    let n19 = notes(&t19);
    let mean = n19.split('(').nth(1).unwrap().split(' ').next().unwrap();
    assert!(mean.parse::<f64>().unwrap().abs() < 1.0, "{n19}");
    assert!(
        n19.contains(&format!(
            "8 stages, design: eq 14 mean {:.1} m/s, Monte Carlo {:.1} m/s",
            nf["eq14_mean_m_s"].as_f64().unwrap(),
            nf["monte_carlo_mean_m_s"].as_f64().unwrap()
        )),
        "{n19}"
    );
}

#[test]
fn paper_fig8_of_a_five_stage_design_says_so() {
    // Five stages without fuel are the paper's case exactly: one pair of curves, and a note
    // that says the design has the paper's count. With fuel, the design's loaded tank is
    // another model, so its pair is drawn beside the paper's.
    let t = figure("thesis-fig3-19", &["--set", "stages.count=5"]);
    assert_eq!(t["columns"].as_array().unwrap().len(), 3, "{}", t["columns"]);
    assert!(notes(&t).contains("the design has the paper's 5 stages"), "{}", notes(&t));
    let t = figure("paper-fig8", &["--set", "stages.count=5"]);
    assert_eq!(t["columns"].as_array().unwrap().len(), 5, "{}", t["columns"]);
    column(&t, "5 stages, design: Monte Carlo, loaded tank, 200000 samples, seed 1");
}

#[test]
fn paper_fig10_is_missions_success_at_the_designs_sigma() {
    // One value, one name: at the design's 50 h the table holds mission's eqs 14-16 probability
    // and the one success definition. VALIDATION.md: the paper's "> 99.7 % below 40 h" is a
    // Monte Carlo with burned fuel (99.75 % at 40 h), not eqs 14-16 (99.34 %).
    let m = &json(&["mission"])["mission"]["success"];
    let t = figure("paper-fig10", &[]);
    let eq16 = at(&column(&t, "eqs 14-16"), 50.0);
    assert!((eq16 / 100.0 - m["eq16_probability"].as_f64().unwrap()).abs() < 1e-12);
    let one = at(&column(&t, "the review's: exact, loaded tanks"), 50.0);
    assert!((one / 100.0 - m["probability"].as_f64().unwrap()).abs() < 1e-12);
    assert!((at(&column(&t, "eqs 14-16"), 40.0) - 99.34).abs() < 0.01);
    let mc = at(&column(&t, "Monte Carlo, fuel burned, 200000 samples"), 40.0);
    assert!(mc > 99.7 && mc < 99.8, "{mc}");
    assert!(
        notes(&t).contains(
            "eqs 14-16 99.34 % (below 99.7 %), Monte Carlo with burned fuel 99.77 % (above)"
        ),
        "{}",
        notes(&t)
    );
}

#[test]
fn thesis_fig3_16_nine_stages_leave_1_9_kg_and_0_9_u() {
    // Thesis 3.2.3: nine stages leave a 1.9 kg payload of 0.9 U; VALIDATION.md: 1.883 kg /
    // 0.902 U (0.5 %). The design's own row is mission's sizing.
    let t = figure("thesis-fig3-16", &[]);
    assert!((at(&column(&t, "payload mass left"), 9.0) / 1.883 - 1.0).abs() < 0.005);
    assert!((at(&column(&t, "payload volume left"), 9.0) / 0.902 - 1.0).abs() < 0.005);
    let s = &json(&["mission"])["mission"]["sizing"];
    assert_eq!(
        at(&column(&t, "propulsion system mass, stages + PPU"), 8.0),
        s["system_mass_eq3_40_kg"].as_f64().unwrap()
    );
    assert!(
        (at(&column(&t, "propulsion system volume, stages + PPU"), 8.0)
            - s["system_volume_eq3_47_u"].as_f64().unwrap())
        .abs()
            < 1e-12
    );
}

#[test]
fn thesis_fig3_23_saving_at_2_km_s_is_missions_stage_timing() {
    // Thesis 3.3.1: at 2 km/s the bound lambda_N L is ~90 h (88.2 h, 0.5 %); the row at 2 km/s
    // is what `mission --delta-v 2000` reports.
    let t = figure("thesis-fig3-23", &[]);
    let m = &json(&["mission", "--delta-v", "2000"])["mission"]["stage_timing"];
    let h = 3600.0;
    assert_eq!(
        at(&column(&t, "saving available"), 2000.0),
        m["available_saving_s"].as_f64().unwrap() / h
    );
    assert_eq!(
        at(&column(&t, "bound lambda_N L"), 2000.0),
        m["max_saving_s"].as_f64().unwrap() / h
    );
    assert!((at(&column(&t, "bound lambda_N L"), 2000.0) / 88.2 - 1.0).abs() < 0.005);
    let t22 = figure("thesis-fig3-22", &[]);
    let first =
        at(&column(&t22, "2000 m/s (7 stages, fuel neglected), firing time / lifetime"), 1.0);
    assert!((first / 0.355 - 1.0).abs() < 0.005, "{first}");
}

#[test]
fn mission_no_fuel_is_the_fuel_neglected_model_beside_the_design() {
    // --no-fuel adds the sources' fuel-neglected model; the design's own numbers do not change.
    let with = &json(&["mission"])["mission"];
    let j = &json(&["mission", "--no-fuel"])["mission"];
    assert!(with["fuel_neglected"].is_null());
    assert_eq!(with["achieves"], j["achieves"]);
    assert_eq!(with["success"], j["success"]);
    let nf = &j["fuel_neglected"];
    // Paper eq 1 of the 8 stages is the N = 8 step of thesis Fig 3-11 (and mission's
    // transition); neglecting fuel loses Delta-V (the fuel never leaves), so the baseline no
    // longer reaches GEO escape and needs the 9 stages of thesis eq 3.36.
    assert_eq!(nf["delta_v_capability_eq1_m_s"], j["transition_no_fuel"]["eq1_m_s"]);
    assert_eq!(nf["reaches_target"], false);
    assert_eq!(nf["stages_exact"], 9);
    assert_eq!(j["needs"]["stages_no_fuel_eq3_36"], 9);
    // Thesis eq 3.48 is exact for the un-staged system: dV m0 / F.
    let dv = j["delta_v_target_m_s"].as_f64().unwrap();
    let f = j["average_thrust_n"].as_f64().unwrap();
    assert!((nf["unstaged_eq3_48_s"].as_f64().unwrap() / (dv * 4.0 / f) - 1.0).abs() < 1e-12);
    let out = run(&["mission", "--no-fuel"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("Fuel neglected (the sources' c -> infinity model)"), "{text}");
    assert!(text.contains("paper eq 11 / thesis eq 3.51"), "{text}");
}

#[test]
fn out_writes_the_csv_and_png_of_the_printed_table() {
    let dir = std::env::temp_dir().join(format!("stagesim-figures-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let out = run(&["--out", d, "figure", "paper-fig4", "thesis-fig3-16"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let csv = std::fs::read_to_string(dir.join("paper_fig4_delta_v_error.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "stages,\"eq 6 against exact, Isp 1000 s (%)\",\"eq 6 against exact, Isp 2500 s (%)\",\"eq 3 against eq 1, fuel neglected (%)\""
    );
    // Every CSV number is the JSON's, at full precision (to the last bit serde_json's fast float
    // parser keeps).
    let t = figure("paper-fig4", &[]);
    for (line, row) in lines.zip(t["rows"].as_array().unwrap()) {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        let json: Vec<f64> = row.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        assert_eq!(cells.len(), json.len());
        for (a, b) in cells.iter().zip(&json) {
            assert!((a - b).abs() <= 1e-15 * a.abs(), "{a} {b}");
        }
    }
    assert!(dir.join("paper_fig4_delta_v_error.png").is_file());
    assert!(dir.join("thesis_fig3_16_mass_volume.csv").is_file());
    assert!(dir.join("thesis_fig3_16_mass_volume.png").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_figure_name_or_a_figure_without_a_no_fuel_form_is_refused() {
    let out = run(&["figure", "paper-fig9"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("unknown figure 'paper-fig9'") && err.contains("paper-fig10"), "{err}");
    let out = run(&["figure", "paper-fig3", "--no-fuel"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("no fuel-neglected form"), "{err}");
    let out = run(&["figure", "thesis-fig3-12", "--no-fuel"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("thesis-fig3-11"), "{err}");
    // Without a name: the list of every figure.
    let out = run(&["figure"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && text.contains("thesis-fig3-19"), "{text}");
}

#[test]
fn thesis_fig4_2_and_4_4_reference_trajectory_error() {
    // Thesis Fig 4-2: from 20 000 km to GEO the reference's r, theta and v_theta stay below
    // 0.5 % of a propagation; Fig 4-4: to escape, the error turns from decaying oscillations to
    // fast growth once thrust is ~10 % of local gravity (VALIDATION.md: r 1-20 % there).
    let t = figure("thesis-fig4-2", &[]);
    for k in ["radius r", "angle theta", "angular velocity v_theta"] {
        let worst = column(&t, k).iter().map(|p| p.1).fold(0.0, f64::max);
        assert!(worst < 0.5 && worst > 0.0, "{k}: {worst} %");
    }
    let t = figure("thesis-fig4-4", &[]);
    let r = column(&t, "radius r");
    let ratio = column(&t, "propulsive / local gravitational acceleration");
    let knee = r.iter().zip(&ratio).find(|(_, g)| g.1 >= 10.0).map(|(e, _)| e.1).unwrap();
    assert!((1.0..20.0).contains(&knee), "{knee} %");
    let early =
        r.iter().zip(&ratio).filter(|(_, g)| g.1 < 1.0).map(|(e, _)| e.1).fold(0.0, f64::max);
    assert!(early < 0.1, "{early} %");
    // The printed table thins the 1679 rows; the JSON and the CSV keep every one.
    assert!(t["rows"].as_array().unwrap().len() > 1000);
    let out = run(&["figure", "thesis-fig4-4"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("--out DIR writes all") && text.lines().count() < 80, "{text}");
}
