//! `stagesim fuse`: the fuse-wire release of one stage (thesis sections 2.1, 2.1.1, 2.4.1).
//!
//! Runs the capacitor + ESR + fuse-wire transient (lumped or 1-D finite volume), the design check
//! (holds the load? fuses? how fast, with what energy margin and release skew?) and the bus
//! charge time; `--survey` prints the material table of thesis Figs 2-3/2-4 instead. `--out DIR`
//! writes the voltage/current traces (thesis Fig 2-14), the temperature profile at release, the
//! Fig 2-3 and Fig 2-4 surveys and an ESR sweep.

use crate::Context;
use crate::plot::{Chart, Kind};
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::fuse::{self, Fuse, FuseRequest};
use review::thermal_fuse::survey::{self, SurveyInputs};
use review::thermal_fuse::{
    Design, FuseOutcome, FuseStatus, Material, SolverOptions, ThermalModel, Topology,
};
use review::units::{HOUR, J_PER_WH};

/// Fuse-wire release: when do the wires of one stage melt, and with what margins?
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: FuseRequest,
}

/// The published vacuum test beside ours, with why they differ (thesis section 2.4.1).
fn print_thesis_comparison(f: &Fuse) {
    let o = &f.check.outcome;
    let mut t = Table::new(
        "thesis vacuum test (section 2.4.1): published vs stagesim",
        &["quantity", "published", "stagesim", "unit"],
    );
    t.row(["time to fuse", "~100", &ms(o.stage_release_time_s()), "ms"])
        .row(["energy drawn from the capacitor", "~4", &sig(o.energy.drawn_j, 3), "J"])
        .row(["final capacitor voltage", "4.2", &sig(o.final_capacitor_voltage_v, 4), "V"]);
    t.print();
    println!(
        "why: the lumped model with no lead resistance fuses in ~80 ms drawing 3.5 J; ~47 mOhm of \
         leads and contacts (--thesis-test's default) gives ~100 ms, 3.9 J, 4.17 V. 4.4 -> 4.2 V on 4 F \
         is only 3.44 J, so the published 4 J and 4.2 V cannot both hold exactly."
    );
}

fn ms(t: Option<f64>) -> String {
    t.map_or("-".to_string(), |t| sig(t * 1e3, 4))
}

fn status_text(s: FuseStatus) -> &'static str {
    match s {
        FuseStatus::AllReleased => "all wires released",
        FuseStatus::PartiallyReleased => "partially released (string opened)",
        FuseStatus::NotFused => "does not fuse",
    }
}

fn model_text(m: ThermalModel) -> String {
    match m {
        ThermalModel::Lumped => "lumped".to_string(),
        ThermalModel::FiniteVolume { cells } => format!("1-D finite volume, {cells} cells"),
    }
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let req = &args.request;
    if req.survey {
        return run_survey(req, ctx);
    }
    let d = ctx.design()?;
    let f = req.run(d).context("fuse analysis")?;
    if let Some(dir) = ctx.out_dir()? {
        write_plots(dir, &f.circuit, &f.options.solver, &f.check.outcome)?;
    }
    if ctx.json {
        return ctx.print_json(&f);
    }
    print_tables(&f, d.release().charge_power_w);
    if req.thesis_test {
        // The published numbers are for the published setup; a modified test is the user's.
        if f.circuit == Design::thesis_vacuum_test(fuse::THESIS_HARNESS_OHM) {
            print_thesis_comparison(&f);
        } else {
            println!(
                "thesis vacuum test modified by the flags given: the published ~100 ms / ~4 J / \
                 4.2 V are for `fuse --thesis-test` alone"
            );
        }
    }
    Ok(())
}

/// The readable rendering of a [`Fuse`] analysis.
pub fn print_tables(f: &Fuse, charge_power_w: f64) {
    let (design, c, o, charge, skew) = (&f.circuit, &f.check, &f.check.outcome, &f.charge, &f.skew);
    let options = &f.options.solver;
    let w0 = design.wires[0];
    let mut t = Table::new(
        format!(
            "fuse release: {} x {} {} mm x {} mm ({}), {} F / {} mOhm at {} V, harness {} mOhm, {}, {}",
            design.wires.len(),
            w0.material.name(),
            sig(w0.diameter_m * 1e3, 3),
            sig(w0.length_m * 1e3, 3),
            design.topology,
            sig(design.capacitor.capacitance_f, 3),
            sig(design.capacitor.esr_ohm * 1e3, 3),
            sig(design.capacitor.initial_voltage_v, 3),
            sig(design.harness_resistance_ohm * 1e3, 3),
            design.environment,
            model_text(options.model),
        ),
        &["wire", "release ms", "melt at mm", "peak T K", "Joule heat J"],
    );
    for (k, w) in o.wires.iter().enumerate() {
        t.row([
            (k + 1).to_string(),
            ms(w.release_time_s),
            w.melt_position_m.map_or("-".to_string(), |x| sig(x * 1e3, 3)),
            sig(w.peak_temperature_k, 4),
            sig(w.joule_heat_j, 4),
        ]);
    }
    t.print();
    let e = &o.energy;
    let mut t = Table::new("transient outcome and energy split (J)", &["quantity", "value"]);
    // A series string's nominal transient melts identical wires together, but the design check
    // rejects it (review::analysis::fuse::series_string): say so on the status line.
    let status = match fuse::series_string(design) {
        Some(_) if o.status == FuseStatus::AllReleased => {
            "every wire melted together: identical wires, nominal only (series: not a release, see \
             the design check)"
                .to_string()
        }
        _ => status_text(o.status).to_string(),
    };
    t.row(["status".to_string(), status]);
    t.row([
        "run ended".to_string(),
        format!("after {} ms: {}", sig(o.end_time_s * 1e3, 4), o.ended.text()),
    ]);
    t.row(["stage release time ms".to_string(), ms(f.release.release_time_s)]);
    t.row(["release skew ms".to_string(), ms(o.release_skew_s().filter(|_| f.release.releases))]);
    t.row(["peak current A".to_string(), sig(o.peak_current_a, 4)]);
    t.row(["min terminal voltage V (ESR dip)".to_string(), sig(o.min_terminal_voltage_v, 4)]);
    t.row(["final capacitor voltage V".to_string(), sig(o.final_capacitor_voltage_v, 5)]);
    t.row(["energy drawn".to_string(), sig(e.drawn_j, 4)]);
    t.row(["  in ESR".to_string(), sig(e.esr_j, 4)]);
    t.row(["  in harness + contacts".to_string(), sig(e.harness_j + e.contact_j, 4)]);
    t.row(["  in wires (Joule)".to_string(), sig(e.wire_joule_j, 4)]);
    t.row(["    stored (sensible + latent)".to_string(), sig(e.wire_stored_j, 4)]);
    t.row(["    radiated".to_string(), sig(e.radiated_j, 3)]);
    t.row(["    convected".to_string(), sig(e.convected_j, 3)]);
    t.row(["    into terminals".to_string(), sig(e.terminals_j, 3)]);
    t.row(["books residual".to_string(), format!("{:.1e}", e.circuit_residual_j())]);
    t.print();
    let mut t = Table::new("design check", &["check", "value", "verdict"]);
    t.row([
        "holding load per wire N".to_string(),
        format!(
            "{} vs {} x {}",
            sig(c.weakest_wire_holding_n, 4),
            f.options.safety_factor,
            sig(c.load_per_wire_n, 4)
        ),
        format!(
            "{} (margin {:+.0} %)",
            if c.holds { "holds" } else { "FAILS" },
            c.load_margin * 100.0
        ),
    ]);
    t.row([
        "energy available / full melt J".to_string(),
        format!("{} / {}", sig(c.available_energy_j, 4), sig(c.required_energy_j, 4)),
        format!("x {}", sig(c.energy_margin, 3)),
    ]);
    t.row([
        "releases the stage (every wire melts)".to_string(),
        ms(f.release.release_time_s) + " ms",
        if f.release.releases { "yes".to_string() } else { "NO".to_string() },
    ]);
    t.row(["energy left in capacitor J".to_string(), sig(c.remaining_energy_j, 4), String::new()]);
    t.row([
        "energy to fuse one wire J: thesis eq 2.2 / full melt".to_string(),
        format!(
            "{} / {}",
            sig(f.wire_energy.sensible_eq_2_2_j, 4),
            sig(f.wire_energy.full_melt_j, 4)
        ),
        "eq 2.2: sensible heat from 0 C, no latent heat".to_string(),
    ]);
    t.row([
        format!(
            "charge 0 -> {} V at {} W",
            sig(design.capacitor.initial_voltage_v, 3),
            charge_power_w
        ),
        format!("{} min", sig(charge.time_s / 60.0, 3)),
        "ideal charger (the thesis's ~19 min at 0.05 W implies ~68 % end to end)".to_string(),
    ]);
    t.print();
    // The capacitor against its ratings and the wires' static load, as the review judges them.
    let (el, wl) = (&f.electronics, &f.wire_load);
    let verdict = |ok: bool| if ok { "PASS" } else { "FAIL" }.to_string();
    let mut t = Table::new(
        "the capacitor as a part and the wires' static load (the review's rows)",
        &["check", "value", "limit", "verdict"],
    );
    t.row([
        "charge voltage V".to_string(),
        sig(el.charge_voltage_v, 4),
        format!("<= {} ({} V rated)", sig(el.voltage_limit_v, 4), sig(el.rated_voltage_v, 4)),
        verdict(el.within_voltage()),
    ]);
    t.row([
        format!("peak current A over a {} ms pulse", sig(el.pulse_s * 1e3, 3)),
        sig(el.peak_current_a, 4),
        format!("<= {} ({})", sig(el.pulse_current_rating_a, 4), el.pulse_current_rule.text()),
        verdict(el.within_pulse_rating()),
    ]);
    t.row([
        "charge from empty (recharge) h".to_string(),
        format!(
            "{} ({})",
            sig(el.charge_time_from_empty_s / HOUR, 3),
            sig(el.recharge_time_s / HOUR, 3)
        ),
        format!("<= {} (shortest stage firing)", sig(el.shortest_stage_firing_s / HOUR, 4)),
        verdict(el.recharged_in_time()),
    ]);
    t.row([
        "part: Wh/kg, Wh/L at the rated voltage".to_string(),
        format!(
            "{}, {} ({} g, {} cm^3)",
            sig(el.specific_energy_j_per_kg / J_PER_WH, 3),
            sig(el.energy_density_j_per_m3 / 3.6e6, 3),
            sig(el.mass_kg * 1e3, 3),
            sig(el.volume_m3 * 1e6, 3)
        ),
        "<= 10, <= 15".to_string(),
        verdict(el.not_a_part().is_empty()),
    ]);
    t.row([
        format!("static load per wire N ({} governs)", wl.governed_by),
        format!(
            "{} = {} spring preload + {} handling",
            sig(wl.load_per_wire_n, 4),
            sig(wl.spring_preload_per_wire_n, 3),
            sig(wl.handling_per_wire_n, 3)
        ),
        format!("<= {} held / {}", sig(c.weakest_wire_holding_n, 4), f.options.safety_factor),
        verdict(c.load_margin >= 0.0),
    ]);
    t.print();
    if let Some(why) = &f.release.why_not {
        println!("the stage is not released: {why}");
    }
    if let Some(s) = skew {
        let mut t = Table::new(
            format!(
                "release skew Monte Carlo: {} samples, seed {}, sigma d {} um, sigma R_c {} mOhm; fused {:.1} %",
                s.samples.len(),
                s.seed,
                sig(f.options.skew.map_or(0.0, |k| k.tolerances.diameter_sigma_m * 1e6), 3),
                sig(
                    f.options.skew.map_or(0.0, |k| k.tolerances.contact_resistance_sigma_ohm * 1e3),
                    3
                ),
                s.fused_fraction * 100.0
            ),
            &["ms", "mean", "p50", "p95", "p99", "max"],
        );
        for (name, p) in [("stage release", s.release_time_s), ("skew", s.skew_s)] {
            if let Some(p) = p {
                t.row([
                    name.to_string(),
                    ms(Some(p.mean)),
                    ms(Some(p.p50)),
                    ms(Some(p.p95)),
                    ms(Some(p.p99)),
                    ms(Some(p.max)),
                ]);
            }
        }
        t.print();
    }
}

/// `fuse --survey`: the material table of thesis Figs 2-3/2-4 (the thesis' 40 N wire and 50 J
/// capacitor), and with `--out DIR` their figures, Fig 2-4 drawn for the design's circuit (the
/// flags change it as for a transient) beside the thesis' reference.
fn run_survey(req: &FuseRequest, ctx: &Context) -> Result<()> {
    let sv = fuse::survey().context("material survey")?;
    let inputs = sv.inputs;
    if let Some(dir) = ctx.out_dir()? {
        let circuit = req.circuit(ctx.design()?)?;
        let rows: Vec<_> = sv.rows.iter().map(|r| r.row).collect();
        survey_plots(dir, &inputs, &rows, &circuit)?;
    }
    if ctx.json {
        return ctx.print_json(&sv);
    }
    let mut t = Table::new(
        format!(
            "material survey (thesis Figs 2-3/2-4): {} N over {} mm, T0 = 0 C, {} J capacitor",
            inputs.load_n,
            inputs.length_m * 1e3,
            inputs.capacitor_energy_j
        ),
        &[
            "material",
            "Gamma",
            "UTS MPa",
            "rho c dT J/mm3",
            "d mm",
            "R mOhm",
            "E_f J (eq 2.2)",
            "full melt J",
            "avail J 200/100 mOhm",
            "fuses @200",
        ],
    );
    for r in sv.rows.iter().map(|m| &m.row) {
        t.row([
            r.material.name().to_string(),
            sig(r.fusing_metric, 3),
            sig(r.uts_pa / 1e6, 4),
            sig(r.energy_density_j_m3 / 1e9, 3),
            sig(r.diameter_m * 1e3, 3),
            sig(r.resistance_ohm * 1e3, 3),
            sig(r.sensible_fuse_energy_j, 3),
            sig(r.full_melt_energy_j, 3),
            format!("{} / {}", sig(r.available_energy_j[0], 3), sig(r.available_energy_j[1], 3)),
            if r.available_energy_j[0] > r.full_melt_energy_j { "yes" } else { "no" }.to_string(),
        ]);
    }
    t.print();
    println!(
        "thesis: SS304 Gamma ~11, pure tin 1.3 (real pure tin, UTS ~15 MPa, gives ~26); 'fuses' = available > full-melt energy, before losses"
    );
    if let Some(becu) = sv.becu_resistance_above_ss304 {
        let resistance = |m: Material| {
            sv.rows.iter().find(|r| r.row.material == m).map_or(f64::NAN, |r| r.row.resistance_ohm)
        };
        println!(
            "thesis 2.1.1 names BeCu as the only material with a lower fusing energy and a higher \
             resistance than SS304; with these handbook data {} meet both, and BeCu's resistance \
             is {} ({} vs {} mOhm)",
            if sv.better_than_ss304.is_empty() {
                "none".to_string()
            } else {
                sv.better_than_ss304.join(", ")
            },
            if becu { "higher" } else { "lower" },
            sig(resistance(Material::BeCuC17200) * 1e3, 3),
            sig(resistance(Material::Ss304) * 1e3, 3)
        );
    }
    Ok(())
}

/// The PNG figures of a transient: traces (thesis Fig 2-14), the temperature profile at
/// release, the ESR sweep and the survey figures.
pub fn write_plots(
    dir: &std::path::Path,
    design: &Design,
    options: &SolverOptions,
    o: &FuseOutcome,
) -> Result<()> {
    if let Some(tr) = &o.traces {
        let ms_pts = |v: &[f64]| -> Vec<(f64, f64)> {
            tr.time_s.iter().zip(v).map(|(t, y)| (t * 1e3, *y)).collect()
        };
        Chart::new("capacitor and terminal voltage (thesis Fig 2-14)", "time (ms)", "voltage (V)")
            .line("ideal capacitance", &ms_pts(&tr.capacitor_voltage_v))
            .line("terminals (after ESR)", &ms_pts(&tr.terminal_voltage_v))
            .save(&dir.join("fuse_voltage.png"))?;
        let mut ch = Chart::new("fusing current", "time (ms)", "current (A)")
            .line("total", &ms_pts(&tr.current_a));
        for (k, i) in tr.wire_current_a.iter().enumerate().take(4) {
            ch = ch.dashed(format!("wire {}", k + 1), &ms_pts(i));
        }
        ch.save(&dir.join("fuse_current.png"))?;
        let mut ch = Chart::new("hottest wire temperature", "time (ms)", "temperature (K)");
        for (k, t) in tr.wire_peak_temperature_k.iter().enumerate().take(4) {
            ch = ch.line(format!("wire {}", k + 1), &ms_pts(t));
        }
        ch.hline(design.wires[0].material.props().melting_point_k, "melting point")
            .save(&dir.join("fuse_temperature.png"))?;
    }
    // Temperature profile at release: from the 1-D model (run again if the table used the
    // lumped one, and the title says so: a lumped wire has no profile).
    let rerun = fuse::profile_rerun(design, options).context("1-D profile")?;
    let title = if rerun.is_none() {
        "temperature along the wire at release (1-D finite-volume run)"
    } else {
        "temperature along the wire at release (1-D re-run, 50 cells; table: lumped model)"
    };
    let mut ch = Chart::new(title, "position (mm)", "temperature (K)");
    for (k, w) in rerun.as_ref().unwrap_or(o).wires.iter().enumerate().take(4) {
        let pts: Vec<(f64, f64)> = w.profile.iter().map(|(x, t)| (x * 1e3, *t)).collect();
        ch = ch.line(format!("wire {}", k + 1), &pts);
    }
    ch.save(&dir.join("fuse_profile.png"))?;
    let sweep = fuse::esr_sweep(design, options).context("ESR sweep")?;
    let pts: Vec<(f64, f64)> =
        sweep.iter().filter_map(|p| p.release_time_s.map(|t| (p.esr_ohm * 1e3, t * 1e3))).collect();
    let peak: Vec<(f64, f64)> = sweep
        .iter()
        .filter(|p| p.release_time_s.is_none())
        .map(|p| (p.esr_ohm * 1e3, p.peak_temperature_k))
        .collect();
    Chart::new("ESR sweep: stage release time", "ESR (mOhm)", "release time (ms)")
        .log_x()
        .series("fuses", &pts, Kind::Line)
        .vline(design.capacitor.esr_ohm * 1e3, "this design")
        .save(&dir.join("fuse_esr_sweep.png"))?;
    if !peak.is_empty() {
        Chart::new(
            "ESR sweep: peak temperature where it does not fuse",
            "ESR (mOhm)",
            "peak temperature (K)",
        )
        .log_x()
        .points("does not fuse", &peak)
        .hline(design.wires[0].material.props().melting_point_k, "melting point")
        .save(&dir.join("fuse_esr_sweep_not_fused.png"))?;
    }
    let rows = review::thermal_fuse::survey(&SurveyInputs::thesis()).context("material survey")?;
    survey_plots(dir, &SurveyInputs::thesis(), &rows, design)
}

/// Three significant digits without trailing zeros, for a legend: "4", "4.4", "38.7".
fn short(x: f64) -> String {
    review::format::sig_trim(x, 3)
}

/// The wires of `circuit` as thesis Fig 2-4 places a load: their room-temperature (ambient)
/// network resistance, Ohm, and the energy that melts every one of them completely, J (the
/// design check's `required_energy_j`). Contact resistances count with the wire they sit on.
fn wire_load(circuit: &Design) -> (f64, f64) {
    let t0 = circuit.ambient_temperature_k;
    let branch = circuit.wires.iter().map(|w| w.resistance_at(t0) + w.contact_resistance_ohm);
    let r_ohm = match circuit.topology {
        Topology::Series => branch.sum::<f64>(),
        Topology::Parallel => 1.0 / branch.map(|r| 1.0 / r).sum::<f64>(),
    };
    let melt_j =
        circuit.wires.iter().map(|w| w.mass_kg() * w.material.props().enthalpy_to_liquid(t0)).sum();
    (r_ohm, melt_j)
}

/// Thesis Figs 2-3 and 2-4 as PNG. Fig 2-4 is drawn for the design's capacitor `circuit`
/// (`1/2 C V^2` at its charge voltage, behind its ESR + harness), with its stage's wires as a
/// marker; the thesis' 50 J capacitor at its two ESRs stays as the dashed, labelled reference, as
/// do the materials' markers (wires sized for the thesis' load and length).
fn survey_plots(
    dir: &std::path::Path,
    inputs: &SurveyInputs,
    rows: &[review::thermal_fuse::SurveyRow],
    circuit: &Design,
) -> Result<()> {
    // Fig 2-3: UTS vs fusing energy density, with the Gamma = 10 line through the origin.
    let mut ch = Chart::new(
        "fusing metric (thesis Fig 2-3), T0 = 0 C",
        "rho c (Tm - T0) (J/mm^3)",
        "UTS (MPa)",
    );
    let xmax = rows.iter().map(|r| r.energy_density_j_m3 / 1e9).fold(0.0, f64::max) * 1.1;
    for r in rows {
        ch = ch.points(r.material.name(), &[(r.energy_density_j_m3 / 1e9, r.uts_pa / 1e6)]);
    }
    // UTS = rho c dT / Gamma -> MPa = (J/mm^3 x 1e9) / 10 / 1e6.
    ch = ch.dashed("Gamma = 10", &[(0.0, 0.0), (xmax, xmax * 1e9 / 10.0 / 1e6)]);
    ch.save(&dir.join("fuse_fig2_3.png"))?;
    fig2_4_chart(inputs, rows, circuit)?.save(&dir.join("fuse_fig2_4.png"))
}

/// Thesis Fig 2-4 for `circuit`: the energy its capacitor delivers into a wire behind its ESR +
/// harness against the wire's resistance (first series), the thesis' 50 J capacitor at its two
/// ESRs as the labelled reference (dashed), the design's wires at their full-melt energy, and
/// the materials at their eq 2.2 energy for the thesis' load and length.
fn fig2_4_chart(
    inputs: &SurveyInputs,
    rows: &[review::thermal_fuse::SurveyRow],
    circuit: &Design,
) -> Result<Chart> {
    let cap = &circuit.capacitor;
    let energy_j = cap.energy_at(cap.initial_voltage_v);
    let series_ohm = cap.esr_ohm + circuit.harness_resistance_ohm;
    let (load_ohm, melt_j) = wire_load(circuit);
    let mut ch = Chart::new(
        format!(
            "thesis Fig 2-4: energy available behind the ESR, this design's capacitor ({} J)",
            short(energy_j)
        ),
        "wire resistance (mOhm)",
        "energy (J)",
    )
    .log_x()
    .log_y();
    let (rmin, rmax) = rows
        .iter()
        .fold((load_ohm, load_ohm), |(a, b), r| (a.min(r.resistance_ohm), b.max(r.resistance_ohm)));
    let curve = |e_j: f64, r_ohm: f64| -> Result<Vec<(f64, f64)>> {
        let c = survey::available_energy_curve(e_j, r_ohm, rmin / 3.0, rmax * 3.0, 80)?;
        Ok(c.iter().map(|(r, e)| (r * 1e3, *e)).collect())
    };
    ch = ch.line(
        format!(
            "this design: {} F at {} V = {} J, ESR + harness {} mOhm",
            short(cap.capacitance_f),
            short(cap.initial_voltage_v),
            short(energy_j),
            short(series_ohm * 1e3)
        ),
        &curve(energy_j, series_ohm)?,
    );
    for esr in inputs.esr_ohm {
        ch = ch.dashed(
            format!(
                "thesis reference: {} J, ESR {} mOhm",
                short(inputs.capacitor_energy_j),
                short(esr * 1e3)
            ),
            &curve(inputs.capacitor_energy_j, esr)?,
        );
    }
    if let Some(w0) = circuit.wires.first() {
        ch = ch.points(
            format!(
                "this design's {} x {} {} mm ({}): full melt",
                circuit.wires.len(),
                w0.material.name(),
                short(w0.diameter_m * 1e3),
                circuit.topology
            ),
            &[(load_ohm * 1e3, melt_j)],
        );
    }
    for r in rows {
        ch = ch.points(r.material.name(), &[(r.resistance_ohm * 1e3, r.sensible_fuse_energy_j)]);
    }
    ch = ch.note(format!(
        "material markers: eq 2.2, one wire holding {} N over {} mm (thesis)",
        short(inputs.load_n),
        short(inputs.length_m * 1e3)
    ));
    Ok(ch)
}

#[cfg(test)]
mod tests {
    use super::*;
    use review::thermal_fuse::{Capacitor, Environment, Wire};

    #[test]
    fn fig2_4_draws_the_designs_capacitor_through_the_checks_available_energy() {
        // The default design's circuit: 4 F / 0.2 Ohm at 4.4 V, 10 mOhm of harness, two SS304
        // wires in parallel.
        let circuit = Design::uniform(
            Capacitor::thesis(),
            0.01,
            Wire::thesis(),
            2,
            Topology::Parallel,
            Environment::Vacuum,
        );
        let inputs = SurveyInputs::thesis();
        let rows = review::thermal_fuse::survey(&inputs).unwrap();
        let chart = fig2_4_chart(&inputs, &rows, &circuit).unwrap();
        let s = chart.series_list();
        assert_eq!(s[0].label, "this design: 4 F at 4.4 V = 38.7 J, ESR + harness 210 mOhm");
        assert_eq!(s[1].label, "thesis reference: 50 J, ESR 200 mOhm");
        assert_eq!(s[2].label, "thesis reference: 50 J, ESR 100 mOhm");
        assert_eq!(s[1].kind, Kind::Dashed);
        // The design's wires sit where the design check puts them: at their full-melt energy,
        // below the design's curve, which passes through the check's available energy there.
        let check = review::thermal_fuse::check(
            &circuit,
            &review::thermal_fuse::Requirements { stage_load_n: 20.0, load_safety_factor: 1.0 },
            &SolverOptions::default(),
        )
        .unwrap();
        let (r_mohm, melt_j) = s[3].points[0];
        assert!(s[3].label.starts_with("this design's 2 x SS304"), "{}", s[3].label);
        assert!((melt_j / check.required_energy_j - 1.0).abs() < 1e-12);
        let curve = &s[0].points;
        let k = curve.windows(2).position(|w| w[0].0 <= r_mohm && r_mohm <= w[1].0).unwrap();
        let (a, b) = (curve[k], curve[k + 1]);
        let e = a.1 + (b.1 - a.1) * (r_mohm - a.0) / (b.0 - a.0);
        assert!((e / check.available_energy_j - 1.0).abs() < 0.01, "{e} vs {check:?}");
        assert!(melt_j < e);
    }
}
