//! `stagesim mission`: preliminary design of the stack for a Delta-V or for escape.
//!
//! Stages required (paper eq 7 raw and rounded, the exact count), Delta-V capability (eq 6 and
//! the exact rocket equation), stack mass and volume (thesis eqs 3.39-3.47), payload left, firing
//! time staged / un-staged (eqs 9-11 and time propagation), success probability (eqs 14-16), the
//! backloaded stage-timing saving (thesis 3.77-3.89) and what the recommended margins (margins
//! table 11) cost; `--no-fuel` adds the sources' fuel-neglected model beside it. `--out DIR` writes
//! paper Figs 3 to 8 and 10 and thesis Figs 3-16, 3-22, 3-23 as PNG and CSV (the tables `stagesim
//! figure` prints).

use crate::Context;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::Design;
use review::analysis::figures;
use review::analysis::mission::{self, Mission};
use review::scenario::Target;
use review::units::{DAY, HOUR};
use std::path::Path;

/// What the scenario's stack delivers against the mission target, and what the target needs.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: mission::MissionRequest,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let r = &args.request;
    let d = r.design(ctx.design()?).with_context(|| ctx.scenario_name())?;
    let o = r.options()?;
    let m = mission::mission(&d, &o).context("mission analysis")?;
    let mut notes = Vec::new();
    if let Some(dir) = ctx.out_dir()? {
        notes = write_plots(dir, &d, &figures::MISSION_FIGURES, r.mc_samples, r.seed)?;
        if r.no_fuel {
            notes.extend(write_plots(dir, &d, &figures::NO_FUEL_FIGURES, r.mc_samples, r.seed)?);
        }
    }
    if ctx.json {
        return ctx.print_json(&serde_json::json!({ "mission": m, "figures_skipped": notes }));
    }
    // Asked for, so shown first; the fuel-accounted analysis the design is judged by follows.
    if let Some(nf) = &m.fuel_neglected {
        print_fuel_neglected(&m, nf);
    }
    print_tables(&d, &m);
    for n in &notes {
        eprintln!("stagesim: note: {n}");
    }
    Ok(())
}

/// The fuel-neglected model beside the fuel-accounted numbers (`--no-fuel`).
fn print_fuel_neglected(m: &Mission, nf: &mission::FuelNeglected) {
    let (a, f) = (&m.achieves, &m.firing_time);
    let opt = |x: Option<f64>, scale: f64, digits: usize| {
        x.map_or("unreachable".to_string(), |v| sig(v / scale, digits))
    };
    let count = |x: Option<u32>| x.map_or("unreachable".to_string(), |n| n.to_string());
    let mut t = Table::new(
        format!(
            "Fuel neglected (the sources' c -> infinity model) against fuel accounted, the design's {} stage(s)",
            a.stages
        ),
        &[
            "quantity",
            "fuel accounted",
            "fuel neglected",
            "unit",
            "equations (accounted / neglected)",
        ],
    );
    let nd = &nf.distribution;
    let md = &m.distribution;
    // quantity, fuel accounted, fuel neglected, unit, equations (accounted / neglected)
    let rows: [(&str, String, String, &str, &str); 13] = [
        (
            "Delta-V capability, exact",
            sig(a.delta_v_capability_m_s, 5),
            sig(nf.delta_v_capability_eq1_m_s, 5),
            "m/s",
            "rocket equation / paper eq 1",
        ),
        (
            "Delta-V capability, closed form",
            sig(a.delta_v_capability_eq6_m_s, 5),
            sig(nf.delta_v_capability_eq3_m_s, 5),
            "m/s",
            "paper eq 6 / eq 3",
        ),
        (
            "stages needed, closed form raw",
            sig(m.needs.stages_eq7_raw, 4),
            sig(m.needs.stages_no_fuel_eq3_36_raw, 4),
            "",
            "paper eq 7 / thesis eq 3.36",
        ),
        (
            "stages needed, exact",
            count(m.needs.stages_exact),
            count(nf.stages_exact),
            "",
            "numerical count",
        ),
        (
            "firing time staged, N_raw L",
            sig(f.staged_eq10_s / DAY, 4),
            sig(nf.staged_eq3_50_s / DAY, 4),
            "days",
            "paper eq 10 / thesis eq 3.50",
        ),
        (
            "firing time staged, exact",
            opt(f.staged_exact_s, DAY, 4),
            opt(nf.staged_exact_s, DAY, 4),
            "days",
            "stages fired in turn",
        ),
        (
            "firing time un-staged",
            sig(f.unstaged_eq9_s / DAY, 4),
            sig(nf.unstaged_eq3_48_s / DAY, 4),
            "days",
            "paper eq 9 / thesis eq 3.48",
        ),
        (
            "ratio tau, closed form",
            sig(f.tau_eq11, 4),
            sig(nf.tau_eq3_51, 4),
            "",
            "paper eq 11 / thesis eq 3.51",
        ),
        (
            "ratio tau, exact",
            opt(f.tau_exact, 1.0, 4),
            opt(nf.tau_exact, 1.0, 4),
            "",
            "stages fired in turn",
        ),
        (
            "Delta-V mean, eqs 14-15 / Monte Carlo",
            format!("{} / {}", sig(md.eq14_mean_m_s, 5), sig(md.monte_carlo_mean_m_s, 5)),
            format!("{} / {}", sig(nd.eq14_mean_m_s, 5), sig(nd.monte_carlo_mean_m_s, 5)),
            "m/s",
            "eq 5 / eq 2 mass average",
        ),
        (
            "Delta-V sigma, eq 15 / Monte Carlo",
            format!("{} / {}", sig(md.eq15_sigma_m_s, 4), sig(md.monte_carlo_sigma_m_s, 4)),
            format!("{} / {}", sig(nd.eq15_sigma_m_s, 4), sig(nd.monte_carlo_sigma_m_s, 4)),
            "m/s",
            "eq 5 / eq 2 mass average",
        ),
        (
            "P(Delta-V >= target), eqs 14-16",
            sig(100.0 * m.success.eq16_probability, 5),
            sig(100.0 * nf.eq16_probability, 5),
            "%",
            "eq 5 / eq 2 mass average",
        ),
        (
            "P(Delta-V >= target), Monte Carlo",
            sig(100.0 * md.monte_carlo_probability, 5),
            sig(100.0 * nd.monte_carlo_probability, 5),
            "%",
            "loaded fuel / eq 1",
        ),
    ];
    for (q, with, without, unit, eqs) in rows {
        t.row([q.to_string(), with, without, unit.to_string(), eqs.to_string()]);
    }
    t.print();
    println!(
        "fuel neglected: what the papers' closed forms start from (paper section II); the design is judged with fuel accounted, below"
    );
    println!();
}

/// The readable rendering of [`Mission`].
pub fn print_tables(d: &Design, m: &Mission) {
    let a = &m.achieves;
    let target = match d.mission().target {
        Target::Escape => format!("escape ({})", d.mission().delta_v_rule.text()),
        Target::DeltaV => "Delta-V given (scenario or --delta-v)".to_string(),
    };
    let needs_exact = m.needs.stages_exact.map_or("unreachable".to_string(), |n| n.to_string());
    let mut t = Table::new(
        format!(
            "stagesim mission: the design has {} stage{}, the target needs {} (exact) / {} (paper eq 7)",
            a.stages,
            if a.stages == 1 { "" } else { "s" },
            needs_exact,
            m.needs.stages_eq7
        ),
        &["quantity", "value", "unit"],
    );
    t.row(["mission Delta-V", &sig(m.delta_v_target_m_s, 5), "m/s"])
        .row(["average thrust F x throttle x duty", &sig(m.average_thrust_n * 1e3, 4), "mN"])
        .row([
            format!("Delta-V capability of the design's {} stage(s), exact", a.stages),
            sig(a.delta_v_capability_m_s, 5),
            "m/s".into(),
        ])
        .row(["Delta-V capability, paper eq 6", &sig(a.delta_v_capability_eq6_m_s, 5), "m/s"])
        .row([
            "the capacitor releases a stage (every wire melts)",
            if a.releases_stages { "yes" } else { "NO" },
            "",
        ])
        .row([
            "reaches the target",
            if a.reaches_target {
                "yes"
            } else if !a.releases_stages && a.stages > 1 {
                "NO: no stage can be released"
            } else {
                "NO"
            },
            "",
        ])
        .row(["stages needed, exact (numerical)", &needs_exact, ""])
        .row([
            "stages needed, paper eq 7 raw / rounded up",
            &format!("{} / {}", sig(m.needs.stages_eq7_raw, 4), m.needs.stages_eq7),
            "",
        ])
        .row([
            "stages needed, thesis eq 3.36 (no fuel) raw",
            &sig(m.needs.stages_no_fuel_eq3_36_raw, 4),
            "",
        ])
        .row([
            format!("{} stages (paper eq 7) fit", m.needs.fits_eq7.stages),
            fit_text(&m.needs.fits_eq7),
            String::new(),
        ]);
    if let Some(f) = &m.needs.fits_exact {
        t.row([format!("{} stages (exact) fit", f.stages), fit_text(f), String::new()]);
    }
    t.row(["fuel per stage", &sig(m.sizing.fuel_per_stage_kg, 4), "kg"])
        .row([
            format!("stage height ({})", d.stack().height_rule.text()),
            sig(m.sizing.stage_height_m * 1e3, 4),
            "mm".into(),
        ])
        .row([
            "propulsion system mass, stages + PPU (thesis eq 3.40)",
            &sig(m.sizing.system_mass_eq3_40_kg, 4),
            "kg",
        ])
        .row([
            "propulsion system volume, stages + PPU (thesis eq 3.47)",
            &sig(m.sizing.system_volume_eq3_47_u, 4),
            "U",
        ])
        .row([
            format!(
                "release capacitor, one for all stages ({})",
                d.release().capacitor_mass_rule.text()
            ),
            format!(
                "{} kg, {} U",
                sig(m.sizing.release_capacitor_mass_kg, 3),
                sig(m.sizing.release_capacitor_volume_u, 3)
            ),
            String::new(),
        ])
        .row([
            "propulsion system mass, stages + PPU + capacitor",
            &sig(m.sizing.system_mass_kg, 4),
            "kg",
        ])
        .row([
            "propulsion system volume, stages + PPU + capacitor",
            &sig(m.sizing.system_volume_u, 4),
            "U",
        ])
        .row(["payload mass left", &sig(m.sizing.payload_mass_kg, 4), "kg"])
        .row(["payload volume left", &sig(m.sizing.payload_volume_u, 4), "U"])
        .row([
            "firing time staged, N_raw L (eq 10)",
            &sig(m.firing_time.staged_eq10_s / DAY, 4),
            "days",
        ])
        .row([
            &match m.firing_time.stage_times_exact_s.len() {
                0 => "firing time staged, exact rocket equation per stage".to_string(),
                n => format!("firing time staged, exact rocket equation per stage ({n} stages)"),
            },
            &m.firing_time.staged_exact_s.map_or("unreachable".into(), |t| sig(t / DAY, 4)),
            "days",
        ])
        .row(["firing time un-staged (eq 9)", &sig(m.firing_time.unstaged_eq9_s / DAY, 4), "days"])
        .row([
            "ratio tau staged / un-staged, eq 11 / exact",
            &format!(
                "{} / {}",
                sig(m.firing_time.tau_eq11, 4),
                m.firing_time.tau_exact.map_or("-".into(), |t| sig(t, 4))
            ),
            "",
        ])
        .row([
            format!(
                "success probability, exact law of the loaded stages (sigma_L = {} h)",
                sig(d.stack().lifetime_sigma_s / HOUR, 3)
            ),
            format!(
                "{} (error {:.0e})",
                sig(100.0 * m.success.probability, 5),
                100.0 * m.success.probability_error_estimate
            ),
            "%".into(),
        ])
        .row([
            "  paper eqs 14-16, the paper's normal approximation (eq 5 mass average)",
            &sig(100.0 * m.success.eq16_probability, 5),
            "%",
        ])
        .row([
            format!(
                "Delta-V reached at {} sigma ({} %)",
                m.success.sigmas,
                sig(100.0 * m.success.cutoff_probability, 4)
            ),
            m.success.cutoff_delta_v_m_s.map_or_else(
                || "none: more than the rest of the outcomes give 0 m/s".to_string(),
                |c| sig(c, 5),
            ),
            "m/s".into(),
        ]);
    let dist = |t: &mut Table, label: String, x: &mission::Distribution| {
        t.row([
            format!("{label}: mean, eqs 14-15 / Monte Carlo"),
            format!(
                "{} / {} ({:+.2} %)",
                sig(x.eq14_mean_m_s, 5),
                sig(x.monte_carlo_mean_m_s, 5),
                100.0 * x.eq14_mean_error_fraction
            ),
            "m/s".into(),
        ])
        .row([
            format!("{label}: sigma, eq 15 / Monte Carlo"),
            if x.eq15_sigma_error_fraction.is_finite() {
                format!(
                    "{} / {} ({:+.1} %)",
                    sig(x.eq15_sigma_m_s, 4),
                    sig(x.monte_carlo_sigma_m_s, 4),
                    100.0 * x.eq15_sigma_error_fraction
                )
            } else {
                // Every sample the same (e.g. tanks that run dry before any lifetime ends).
                format!(
                    "{} / {} (no spread to compare)",
                    sig(x.eq15_sigma_m_s, 4),
                    sig(x.monte_carlo_sigma_m_s, 4)
                )
            },
            "m/s".into(),
        ]);
    };
    dist(
        &mut t,
        format!("Delta-V of the design's {} stage(s)", m.distribution.stages),
        &m.distribution,
    );
    t.row([
        "  Monte Carlo P(Delta-V >= target), loaded fuel".to_string(),
        sig(100.0 * m.distribution.monte_carlo_probability, 5),
        "%".into(),
    ]);
    if let Some(f8) = &m.paper_fig8_five_stages {
        dist(&mut t, "paper Fig 8, 5 stages, burned fuel".to_string(), f8);
    }
    if let Some(ts) = &m.stage_timing {
        let head = format!("backloaded timing ({} stages, fuel neglected)", ts.stages);
        t.row([format!("{head}: lambda_N (thesis eq 3.87)"), sig(ts.lambda_n, 4), String::new()]);
        t.row([
            format!("{head}: saving available / max"),
            format!(
                "{} / {}",
                sig(ts.available_saving_s / HOUR, 4),
                sig(ts.max_saving_s / HOUR, 4)
            ),
            "h".into(),
        ]);
    }
    t.print();
    println!("mission Delta-V: {target}");
    if let (false, Some(why)) = (a.releases_stages, &a.release_why_not) {
        println!(
            "release: the capacitor cannot release a stage ({why}): the stack flies its first \
             stage only, whatever the Delta-V rows above say it could give (stagesim fuse)"
        );
    }
    println!(
        "success: {} % is the exact probability of the design's loaded stages (each fires to its \
         lifetime or its empty tank; lattice convolution, error estimate {:.0e} %; the FMU's \
         successProbability at t = 0) and is what the review judges; the seeded Monte Carlo of \
         the same stages gives {} % ({} samples, standard error {} %); paper eqs 14-16 give {} % \
         with the eq 5 mass average (sigma {} against the exact {} m/s{}).",
        sig(100.0 * m.success.probability, 5),
        100.0 * m.success.probability_error_estimate,
        sig(100.0 * m.distribution.monte_carlo_probability, 5),
        m.distribution.samples,
        sig(100.0 * m.distribution.monte_carlo_standard_error, 2),
        sig(100.0 * m.success.eq16_probability, 5),
        sig(m.success.eq15_sigma_m_s, 4),
        sig(m.success.delta_v_sigma_m_s, 4),
        if m.success.narrower_than_eq15 {
            ": the exact law is narrower, because a stage that outlives its tank stops, so the \
             normal upside is not there"
        } else {
            ""
        }
    );
    if d.propulsion().duty_cycle < 1.0 {
        println!(
            "times are on the mission clock: at duty cycle {} a stage's {} h of thruster-on life \
             last {} h (the thrust is averaged over the duty cycle, margins paper section 3)",
            sig(d.propulsion().duty_cycle, 3),
            sig(d.stack().lifetime_s / HOUR, 4),
            sig(d.stack().lifetime_s / HOUR / d.propulsion().duty_cycle, 4)
        );
    }
    let (tank, burn) = (m.sizing.fuel_per_stage_kg, m.sizing.fuel_burned_per_lifetime_kg);
    if m.sizing.tank_limits_stage {
        println!(
            "tank: each stage's {} kg runs dry at {} % of its lifetime (a lifetime would burn \
             F L / c = {} kg): the closed forms (eqs 6-16) take each stage as it burns, {} kg \
             over {} % of L; the exact rows and the Monte Carlo fire it until its tank or its \
             lifetime ends",
            sig(tank, 4),
            sig(100.0 * tank / burn, 3),
            sig(burn, 4),
            sig(tank, 4),
            sig(100.0 * tank / burn, 3)
        );
    } else if tank > burn * (1.0 + 1e-9) {
        println!(
            "tank: each stage carries {} kg more than its lifetime burns (F L / c = {} kg); every \
             model drops it unburnt with the stage",
            sig(tank - burn, 3),
            sig(burn, 4)
        );
    }
    if let Some(tau) = m.firing_time.tau_exact {
        println!(
            "tau: eq 11 is {:+.1} % off the exact ratio here; the paper's ~1 % (section IV) holds near \
             1970 m/s with Isp 1000 s, or with Isp 2500 s (at 3 km/s, Isp 1000 s it is +2.1 %)",
            100.0 * (m.firing_time.tau_eq11 / tau - 1.0)
        );
    }
    if let Some(x) = &m.transition_no_fuel {
        println!(
            "{} -> {} stages (fuel neglected) at {} m/s by paper eq 3, {} m/s exact (eq 1): {} m/s \
             apart{}",
            x.stages,
            x.stages + 1,
            sig(x.eq3_m_s, 5),
            sig(x.eq1_m_s, 5),
            sig(x.eq1_m_s - x.eq3_m_s, 3),
            // Paper section III quotes its baseline's 8 -> 9 step.
            if x.stages == 8 {
                "; the paper quotes 9 m/s for its baseline's 8 -> 9 (its eqs 1 and 3 as printed \
                 give the difference here)"
            } else {
                ""
            }
        );
    }
    let p = &d.propulsion();
    let target_perf = (p.full_thrust_n - 2.56e-3).abs() < 1e-12
        && p.specific_impulse_s == 2500.0
        && (d.stack().lifetime_s - 1000.0 * HOUR).abs() < 1e-6;
    if target_perf {
        println!(
            "thesis Table 3.2 prints 1.3 kg for the target-performance stack; thesis eqs 3.39-3.42 \
             give {} kg with this {} kg stage dry mass (1.31 kg needs 0.2 kg)",
            sig(m.sizing.system_mass_eq3_40_kg, 3),
            d.stack().dry_mass_kg
        );
    }
    if let Some(line) = eq7_versus_exact(m) {
        println!("{line}");
    }

    if let Some(i) = &m.margins {
        let mo = &i.options;
        let mut t = Table::new(
            format!(
                "margins (table 11 {} end; table 5: {} d outage, {} % coverage)",
                match mo.end {
                    mission::TableEnd::Low => "low",
                    mission::TableEnd::High => "high",
                },
                mo.outage.days(),
                match mo.coverage {
                    review::staging::margins::Coverage::Partial85 => 85,
                    review::staging::margins::Coverage::Full100 => 100,
                }
            ),
            &["quantity", "no margins", "with margins", "unit"],
        );
        t.row(["stages, eq 7 raw", &sig(i.stages_raw[0], 4), &sig(i.stages_raw[1], 4), ""])
            .row([
                "stages to build (eq 7 rounded up)",
                &i.stages[0].to_string(),
                &i.stages[1].to_string(),
                "",
            ])
            .row([
                format!("Delta-V of {} stages, exact", i.stages[0]),
                sig(i.delta_v_capability_m_s[0], 5),
                sig(i.delta_v_capability_m_s[1], 5),
                "m/s".into(),
            ])
            .row([
                "fuel per stage",
                &sig(i.fuel_per_stage_kg[0], 4),
                &sig(i.fuel_per_stage_kg[1], 4),
                "kg",
            ])
            .row([
                "payload mass left",
                &sig(i.payload_mass_kg[0], 4),
                &sig(i.payload_mass_kg[1], 4),
                "kg",
            ])
            .row([
                "payload volume left",
                &sig(i.payload_volume_u[0], 4),
                &sig(i.payload_volume_u[1], 4),
                "U",
            ])
            .row([
                "elapsed firing time",
                &sig(i.elapsed_time_s[0] / DAY, 4),
                &sig(i.elapsed_time_s[1] / DAY, 4),
                "days",
            ]);
        t.print();
        if i.stages[0] != m.achieves.stages {
            println!(
                "the margins columns build paper eq 7's counts ({} and {} stages), not the design's \
                 {}: their payload differs from the sizing table's",
                i.stages[0], i.stages[1], m.achieves.stages
            );
        }
        println!(
            "margins cost {} extra stage(s); table 5 ({} d): power/duty {}{} % (split into the duty-cycle \
             and power budgets below), propellant {} % (in the propellant budget), flight time {} % \
             (not applied: the analysis does not lengthen the mission)",
            i.extra_stages,
            mo.outage.days(),
            if i.missed_thrust_power_or_duty_is_lower_bound { "> " } else { "" },
            sig(100.0 * i.missed_thrust_power_or_duty_fraction, 2),
            sig(100.0 * i.missed_thrust_propellant_fraction, 2),
            sig(100.0 * i.missed_thrust_flight_time_fraction, 2)
        );
        let mut t = Table::new("margin sub-elements", &["budget", "item", "%"]);
        let total = |v: &[mission::MarginItem]| v.iter().map(|x| x.fraction).sum::<f64>();
        for (budget, list) in [
            ("duty cycle", &i.duty_cycle_items),
            ("EP power", &i.power_items),
            ("propellant", &i.propellant_items),
        ] {
            for x in list.iter() {
                t.row([budget.to_string(), x.name.clone(), sig(100.0 * x.fraction, 3)]);
            }
            t.row([budget.to_string(), "total".to_string(), sig(100.0 * total(list), 3)]);
        }
        t.print();
        let p = total(&i.propellant_items);
        let [lo, hi] = i.table_11_propellant_range_fraction;
        println!(
            "propellant margin {} % against table 11's recommended {}-{} %: {}",
            sig(100.0 * p, 3),
            sig(100.0 * lo, 2),
            sig(100.0 * hi, 2),
            if p < lo {
                "below the range"
            } else if p > hi {
                "above the range"
            } else {
                "inside the range"
            }
        );
    } else {
        println!("margins: the margined stack cannot reach the target Delta-V");
    }
}

/// "payload X kg, Y U left" of a stack fit.
fn left_text(f: &mission::StackFit) -> String {
    match (f.payload_mass_kg, f.payload_volume_u) {
        (Some(m), Some(v)) => format!("payload {} kg, {} U left", sig(m, 4), sig(v, 4)),
        _ => "no sizing".to_string(),
    }
}

/// "yes (payload ...)" or "NO: why (payload ...)".
fn fit_text(f: &mission::StackFit) -> String {
    if f.fits {
        format!("yes ({})", left_text(f))
    } else {
        format!("NO: {} ({})", f.why_not.as_deref().unwrap_or("does not fit"), left_text(f))
    }
}

/// The line that offers the fitting design when paper eq 7's rounded-up count does not fit the
/// spacecraft but the exact count does.
pub fn eq7_versus_exact(m: &Mission) -> Option<String> {
    m.needs.exact_fits_where_eq7_does_not?;
    let (e7, ex) = (&m.needs.fits_eq7, m.needs.fits_exact.as_ref()?);
    Some(format!(
        "paper eq 7 asks {} stages, which do not fit ({}; {}); the exact count {} fits ({}): \
         --set stages.count={} (or \"auto\")",
        e7.stages,
        e7.why_not.as_deref().unwrap_or("does not fit"),
        left_text(e7),
        ex.stages,
        left_text(ex),
        ex.stages
    ))
}

/// Writes `names`' figures as PNG and CSV (`stagesim figure NAME --out DIR` writes the same
/// files); a figure the design cannot give (five stages that do not fit, for paper Fig 8) is a
/// note, not an error.
pub fn write_plots(
    dir: &Path,
    d: &Design,
    names: &[&str],
    mc_samples: u64,
    seed: u64,
) -> Result<Vec<String>> {
    let o = figures::FigureOptions { mc_samples, seed };
    let mut notes = Vec::new();
    for name in names {
        let e = figures::lookup(name).with_context(|| format!("no figure named {name}"))?;
        match figures::table(d, e, &o) {
            Ok(t) => crate::figures::write(dir, &t, d)?,
            Err(err) => notes.push(format!("{} ({}) skipped: {err:#}", e.label(), e.name)),
        }
    }
    Ok(notes)
}
