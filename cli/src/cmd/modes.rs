//! `stagesim modes`: natural frequencies and mode shapes of the stage stack held by its fuse
//! wires (thesis section 2.1.2, eq 2.3), the first-mode check vs stage count for 2 and 4
//! mechanisms and every boundary condition (thesis Fig 2-5), and the random-vibration wire-load
//! margin of safety (Miles' equation and all-mode superposition on a launch PSD).
//!
//! Inputs come from the scenario: wire material (Young's modulus and UTS from the thermal-fuse
//! materials table), wire diameter and length, mechanisms per stage, stage masses (wet at launch,
//! or dry with `--dry`), bus mass = spacecraft initial mass - wet stack, preload from the
//! ejection springs, the first-mode requirement and Q. `--out DIR` writes
//! `modes_fig_2_5.png`, `modes_shapes.png` and `modes_psd_response.png`.

use crate::Context;
use crate::plot::Chart;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::modes::{self, FirstMode, ModesAnalysis, ModesInputs, ModesRequest};
use review::vibration::margin::RandomCheck;
use review::vibration::sweep::Sweep;
use review::vibration::{Boundary, Chain, Modes};
use std::path::Path;

/// Stack modes, first-mode check (thesis Fig 2-5) and random-vibration wire-load margin.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    request: ModesRequest,
    /// Launch PSD as a table: one `frequency_Hz  PSD_g2_per_Hz` pair per line (whitespace or
    /// comma separated, `#` comments). Default: the GEVS qualification profile (14.1 Grms).
    #[arg(long, value_name = "FILE")]
    psd: Option<std::path::PathBuf>,
}

fn opt_hz(f: Option<f64>) -> String {
    f.map_or("-".to_string(), |f| sig(f, 4))
}

fn boundary_text(b: Boundary) -> &'static str {
    match b {
        Boundary::FixedBase => "fixed base (rigid spacecraft)",
        Boundary::FreeFree => "free-free (stack alone)",
        Boundary::BusAtEnd { .. } => "bus at the end (free)",
    }
}

/// Runs `stagesim modes`.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let psd = match &args.psd {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("reading the PSD file {}", p.display()))?;
            let name = p.display().to_string();
            Some((modes::parse_psd(&text, &name)?, name))
        }
        None => None,
    };
    let m = args.request.run(ctx.design()?, psd).context("modes analysis")?;
    if let Some(dir) = ctx.out_dir()? {
        write_plots(dir, &m)?;
    }
    if ctx.json {
        return ctx.print_json(&m);
    }
    print_analysis(&m);
    if let Some(r) = &m.ring_down {
        println!(
            "MuJoCo ring-down of the modal model: {} Hz vs the chain's {} Hz ({:+.3} %, {} within 1 %; {} zero crossings)",
            sig(r.mujoco_hz, 5),
            sig(r.vibration_hz, 5),
            r.rel_diff * 100.0,
            if r.agrees { "agree" } else { "do NOT agree" },
            r.run.crossings
        );
    } else if args.request.ring_down {
        println!(
            "ring-down: not run (no fixed-base elastic mode, or a chain other than the design's own)"
        );
    }
    if let Some(dir) = &ctx.out {
        println!(
            "plots: {}/modes_fig_2_5.png, modes_shapes.png, modes_psd_response.png",
            dir.display()
        );
    }
    Ok(())
}

/// The PNG figures of a modes analysis.
pub fn write_plots(dir: &Path, m: &ModesAnalysis) -> Result<()> {
    plot_sweep(&m.fig_2_5_sweep, m.inputs.requirement_hz, &dir.join("modes_fig_2_5.png"))?;
    plot_shapes(&m.chain, &m.modes, &dir.join("modes_shapes.png"))?;
    plot_psd_response(m, &dir.join("modes_psd_response.png"))?;
    Ok(())
}

/// The readable rendering of a modes analysis.
pub fn print_analysis(m: &ModesAnalysis) {
    print_tables(
        &m.inputs,
        &m.modes,
        m.modes_with_casing.as_ref(),
        &m.first_mode_check,
        &m.fig_2_5_sweep,
        &m.random_vibration,
    );
}

fn print_tables(
    inp: &ModesInputs,
    modes: &Modes,
    casing: Option<&Modes>,
    checks: &[FirstMode],
    sweep: &Sweep,
    random: &RandomCheck,
) {
    let mut t = Table::new("Stack model (thesis section 2.1.2, eq 2.3)", &["input", "value"]);
    t.row([
        "wire".to_string(),
        format!(
            "{} d {} mm x L {} mm, E {} GPa, holds {} N",
            inp.material.props().name,
            sig(inp.wire.diameter_m * 1e3, 3),
            sig(inp.wire.length_m * 1e3, 3),
            sig(inp.wire.youngs_modulus_pa * 1e-9, 3),
            sig(inp.wire.holding_strength_n, 3)
        ),
    ]);
    t.row(["k per wire A E / L (N/m)".to_string(), sig(inp.wire.stiffness_n_per_m(), 4)]);
    t.row(["mechanisms per stage".to_string(), inp.interface.mechanisms.to_string()]);
    t.row([
        "interface k = N A E / L (N/m)".to_string(),
        sig(inp.interface.tension_stiffness_n_per_m(), 4),
    ]);
    if let Some(kc) = inp.interface.casing_stiffness_per_mechanism_n_per_m {
        t.row(["casing k per mechanism (N/m)".to_string(), sig(kc, 4)]);
    }
    t.row([
        format!(
            "stage mass, {} (kg)",
            if inp.stage_mass_kg < inp.wet_stage_mass_kg { "dry" } else { "wet" }
        ),
        sig(inp.stage_mass_kg, 4),
    ]);
    t.row(["stages".to_string(), inp.stages.to_string()]);
    t.row(["bus mass (kg)".to_string(), sig(inp.bus_mass_kg, 4)]);
    t.row(["wire preload per interface (N)".to_string(), sig(inp.interface.preload_n, 3)]);
    t.print();

    let title =
        format!("Natural frequencies, {} stages, {}", inp.stages, boundary_text(inp.boundary));
    let mut header = vec!["mode", "f tension-only (Hz)"];
    if casing.is_some() {
        header.push("f tension+casing (Hz)");
    }
    header.push("effective mass (%)");
    let mut t = Table::new(title, &header);
    for j in 0..modes.len() {
        let mut row = vec![
            (j + 1).to_string(),
            if j < modes.rigid_body_modes {
                "0 (rigid)".to_string()
            } else {
                sig(modes.frequencies_hz[j], 5)
            },
        ];
        if let Some(c) = casing {
            row.push(if j < c.rigid_body_modes {
                "0 (rigid)".to_string()
            } else {
                sig(c.frequencies_hz[j], 5)
            });
        }
        row.push(sig(100.0 * modes.effective_mass_fraction[j], 4));
        t.row(row);
    }
    let mut sum_row = vec!["sum".to_string(), String::new()];
    if casing.is_some() {
        sum_row.push(String::new());
    }
    sum_row.push(sig(100.0 * modes.effective_mass_fraction_sum(), 6));
    t.row(sum_row);
    t.print();

    let mut t = Table::new(
        format!(
            "First-mode check, {} stages, {} mechanisms, requirement >= {} Hz",
            inp.stages,
            inp.interface.mechanisms,
            sig(inp.requirement_hz, 4)
        ),
        &["boundary", "f1 tension-only (Hz)", "check", "f1 tension+casing (Hz)", "check"],
    );
    for c in checks {
        t.row([
            boundary_text(c.boundary).to_string(),
            opt_hz(c.first_mode_hz),
            c.verdict.label().to_string(),
            opt_hz(c.first_mode_with_casing_hz),
            c.verdict_with_casing.map_or("-", |v| v.label()).to_string(),
        ]);
    }
    t.print();

    let mut header = vec!["stages".to_string()];
    let series = sweep.series();
    for s in &series {
        header.push(format!("{} mech {}", s.mechanisms, s.boundary.label()));
    }
    let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
    let max_n = sweep.cases.iter().map(|c| c.stages).max().unwrap_or(0);
    let mut t = Table::new(
        format!(
            "Thesis Fig 2-5: first mode (Hz, tension-only) vs stages; * = below {} Hz",
            sig(sweep.requirement_hz, 4)
        ),
        &hdr,
    );
    for n in 1..=max_n {
        let mut row = vec![n.to_string()];
        for s in &series {
            let c = sweep.case(n, s.mechanisms, s.boundary.label());
            row.push(c.map_or("-".to_string(), |c| match c.first_mode_hz {
                None => "n/a".to_string(),
                Some(f) => format!("{}{}", sig(f, 4), if c.verdict.passes() { "" } else { "*" }),
            }));
        }
        t.row(row);
    }
    t.print();
    let mut t = Table::new(
        "Thesis claim \"first mode always > 100 Hz\" per case",
        &["mechanisms", "boundary", "min f1 (Hz)", "at stages", "first failing", "verdict"],
    );
    for s in &series {
        t.row([
            s.mechanisms.to_string(),
            boundary_text(s.boundary).to_string(),
            opt_hz(s.min_first_mode_hz),
            s.stages_at_min.map_or("-".into(), |n| n.to_string()),
            s.first_failing_stages.map_or("-".into(), |n| n.to_string()),
            if s.all_pass { "PASS" } else { "FAIL" }.to_string(),
        ]);
    }
    t.print();

    let mut t = Table::new(
        format!(
            "Random vibration, fixed base, {} ({} Grms), Q {}, {} sigma",
            inp.psd_source,
            sig(random.input_grms, 3),
            sig(random.settings.quality_factor, 3),
            sig(random.settings.sigma_multiple, 2)
        ),
        &["quantity", "value"],
    );
    t.row(["first mode (Hz)".to_string(), sig(random.first_mode_hz, 4)]);
    t.row(["PSD at first mode (g^2/Hz)".to_string(), sig(random.psd_at_first_mode_g2_per_hz, 3)]);
    t.row(["Miles response (g rms)".to_string(), sig(random.miles_grms, 4)]);
    t.row([
        format!("Miles peak, {} sigma (g)", sig(random.settings.sigma_multiple, 2)),
        sig(random.miles_peak_g, 4),
    ]);
    t.row([
        "outer stage, all modes (g rms)".to_string(),
        sig(*random.modal.stage_acceleration_grms.last().unwrap_or(&f64::NAN), 4),
    ]);
    t.print();
    let mut t = Table::new(
        format!(
            "Wire load vs holding strength (factor of safety {}); the interface under stage k holds stage k and every stage outboard (stage 1 = outermost, fired first)",
            sig(random.settings.factor_of_safety, 3)
        ),
        &[
            "under stage",
            "mass held (kg)",
            "Miles load (N)",
            "modal load (N)",
            "preload (N)",
            "peak/wire (N)",
            "strength/wire (N)",
            "MS",
        ],
    );
    let n = random.interfaces.len();
    for m in random.interfaces.iter().rev() {
        t.row([
            format!("{}", n - m.stage),
            sig(m.supported_mass_kg, 4),
            sig(m.miles_load_n, 4),
            sig(m.modal_load_n, 4),
            sig(m.preload_n, 3),
            sig(m.peak_tension_per_wire_n, 4),
            sig(inp.wire.holding_strength_n, 3),
            sig(m.margin_of_safety, 3),
        ]);
    }
    t.print();
    println!(
        "minimum margin of safety {} at the interface under stage {} (1 = outermost): {}",
        sig(random.min_margin_of_safety, 3),
        n - random.governing_stage,
        if random.min_margin_of_safety >= 0.0 {
            "the wires hold"
        } else {
            "the wires alone do NOT hold the random-vibration load"
        }
    );
    if inp.boundary != Boundary::FixedBase {
        println!(
            "note: the random-vibration check always uses the fixed base (base excitation needs a \
             shaking spacecraft); --boundary only selects the mode table."
        );
    }
}

fn plot_sweep(sweep: &Sweep, requirement_hz: f64, path: &Path) -> Result<()> {
    let mut chart = Chart::new(
        "First mode vs number of stages (thesis Fig 2-5)",
        "number of stages",
        "first mode (Hz)",
    )
    .integer_x();
    for s in sweep.series() {
        let pts: Vec<(f64, f64)> = sweep
            .cases
            .iter()
            .filter(|c| c.mechanisms == s.mechanisms && c.boundary == s.boundary)
            .filter_map(|c| c.first_mode_hz.map(|f| (c.stages as f64, f)))
            .collect();
        chart = chart.line(format!("{} mech, {}", s.mechanisms, boundary_text(s.boundary)), &pts);
        let hi: Vec<(f64, f64)> = sweep
            .cases
            .iter()
            .filter(|c| c.mechanisms == s.mechanisms && c.boundary == s.boundary)
            .filter_map(|c| c.first_mode_with_casing_hz.map(|f| (c.stages as f64, f)))
            .collect();
        if !hi.is_empty() {
            chart = chart
                .dashed(format!("{} mech, {}, +casing", s.mechanisms, s.boundary.label()), &hi);
        }
    }
    chart.hline(requirement_hz, format!("requirement {} Hz", sig(requirement_hz, 4))).save(path)
}

fn plot_shapes(chain: &Chain, modes: &Modes, path: &Path) -> Result<()> {
    let fixed = chain.boundary() == Boundary::FixedBase;
    let mut chart = Chart::new(
        format!("Mode shapes, {} stages, {}", chain.stages(), boundary_text(chain.boundary())),
        if matches!(chain.boundary(), Boundary::BusAtEnd { .. }) {
            "position in stack (0 = bus, i = stage i)"
        } else {
            "position in stack (0 = base, i = stage i)"
        },
        "axial displacement (normalised to max 1)",
    )
    .integer_x();
    let first_pos = if matches!(chain.boundary(), Boundary::FreeFree) { 1.0 } else { 0.0 };
    for j in modes.rigid_body_modes..modes.len().min(modes.rigid_body_modes + 4) {
        let shape = modes.shape(j);
        let max = shape.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        let mut pts = Vec::new();
        if fixed {
            pts.push((0.0, 0.0));
        }
        for (i, v) in shape.iter().enumerate() {
            pts.push((first_pos + i as f64 + if fixed { 1.0 } else { 0.0 }, v / max));
        }
        chart =
            chart.line(format!("mode {} ({} Hz)", j + 1, sig(modes.frequencies_hz[j], 4)), &pts);
    }
    chart.save(path)
}

fn plot_psd_response(m: &ModesAnalysis, path: &Path) -> Result<()> {
    let (inp, random, r) = (&m.inputs, &m.random_vibration, &m.psd_response);
    let pts = |y: &[f64]| -> Vec<(f64, f64)> {
        r.frequencies_hz.iter().copied().zip(y.iter().copied()).collect()
    };
    let (input, inner, outer) =
        (pts(&r.input_g2_per_hz), pts(&r.stage1_g2_per_hz), pts(&r.outer_stage_g2_per_hz));
    // Show three decades below the input's lowest level; deep anti-resonances are clipped.
    let fold = |pts: &[(f64, f64)], init: f64, pick: fn(f64, f64) -> f64| {
        pts.iter().map(|p| p.1).filter(|v| *v > 0.0).fold(init, pick)
    };
    let y_lo = 1e-3 * fold(&input, f64::INFINITY, f64::min);
    let y_hi = 2.0 * fold(&outer, fold(&input, 0.0, f64::max), f64::max);
    Chart::new(
        format!(
            "Input PSD ({} Grms) and stage response, fixed base, Q {}",
            sig(random.input_grms, 3),
            sig(inp.settings.quality_factor, 3)
        ),
        "frequency (Hz)",
        "acceleration PSD (g^2/Hz)",
    )
    .line(format!("input: {}", inp.psd_source), &input)
    .line(
        format!(
            "outer stage {} ({} g rms)",
            inp.stages,
            sig(*random.modal.stage_acceleration_grms.last().unwrap_or(&f64::NAN), 3)
        ),
        &outer,
    )
    .dashed(
        format!("stage 1 on the bus ({} g rms)", sig(random.modal.stage_acceleration_grms[0], 3)),
        &inner,
    )
    .vline(random.first_mode_hz, format!("first mode {} Hz", sig(random.first_mode_hz, 4)))
    .y_range(y_lo, y_hi)
    .log_x()
    .log_y()
    .save(path)
}
