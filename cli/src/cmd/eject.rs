//! `stagesim eject`: spring ejection of a stage in MuJoCo (mechanism crate): per-wire release
//! times from the scenario's fusing circuit (thermal-fuse) or given, separation velocity, tip-off,
//! clearance (parry3d and MuJoCo), re-contact, routing-switch closing time, energy and momentum
//! books. `--out DIR` writes `eject_side_view.png` and `eject_clearance.png`.
//!
//! Every ejection of a scenario-generated model is also run in rapier3d-f64
//! (`mechanism::rapier`, same design, timestep and release times) and reported beside MuJoCo's:
//! a second table and a `cross_check` object per ejection in the JSON (`--no-cross-check` skips
//! it; an `--mjcf` file is MuJoCo only, the rapier model is built from the scenario).

use crate::Context;
use crate::plot::Chart;
use crate::scenario::Scenario;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result, bail};
use mechanism::mjcf::EJECTION_TIMESTEP_S;
use mechanism::rapier::{self as rapier, CrossCheck, RapierEjection, RapierResult, RapierSolver};
use mechanism::{
    BoxBody, EjectionModel, EjectionResult, EjectionSettings, InterfaceSpec, StackDesign,
};
use serde_json::{Value, json};
use thermal_fuse::{Capacitor, Design, Environment, SolverOptions, Wire};

/// Spring ejection of one stage (or every stage in turn) in MuJoCo.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Stage to eject, 1 = outermost (fired first).
    #[arg(long, default_value_t = 1, value_name = "K")]
    pub stage: usize,
    /// Eject every stage in turn (each from the stack that remains).
    #[arg(long)]
    pub all_stages: bool,
    /// Release time of each wire, ms, comma separated (default: thermal-fuse transient of the
    /// scenario's circuit).
    #[arg(long, value_delimiter = ',', value_name = "MS")]
    pub release_ms: Option<Vec<f64>>,
    /// Extra delay of wire b, ms (a skewed release on top of the release times).
    #[arg(long, default_value_t = 0.0, value_name = "MS")]
    pub skew_ms: f64,
    /// Simulated span, s.
    #[arg(long, default_value_t = 4.0, value_name = "S")]
    pub duration_s: f64,
    /// Timestep, s.
    #[arg(long, default_value_t = EJECTION_TIMESTEP_S, value_name = "S")]
    pub timestep_s: f64,
    /// Stage CG offset along x, mm (CG study).
    #[arg(long, default_value_t = 0.0, value_name = "MM")]
    pub cg_offset_x_mm: f64,
    /// Simulate this (edited) MJCF instead of generating one from the scenario (no rapier
    /// cross-check: that model is built from the scenario).
    #[arg(long, value_name = "FILE")]
    pub mjcf: Option<std::path::PathBuf>,
    /// Skip the rapier3d-f64 cross-check of the MuJoCo ejection.
    #[arg(long)]
    pub no_cross_check: bool,
}

/// The stack of the scenario in SI units: stages as boxes of base_side x height with the wet mass,
/// the bus the rest of the spacecraft mass filling the remaining `volume_u` x 100 mm of height,
/// the scenario's springs (documented defaults, not from the sources), wires and switch.
pub fn stack_design(s: &Scenario) -> Result<StackDesign> {
    let n = s.stages.count as usize;
    let side = s.stages.base_side_mm * 1e-3;
    let h = s.stages.height_mm * 1e-3;
    let m_stage = s.stages.dry_mass_kg + s.fuel_mass_kg();
    let bus_h = s.spacecraft.volume_u * 0.1 - n as f64 * h;
    if bus_h <= 0.0 {
        bail!(
            "the {n} stages of {} mm fill the {} U envelope: no room left for the bus",
            s.stages.height_mm,
            s.spacecraft.volume_u
        );
    }
    let bus_mass = s.spacecraft.initial_mass_kg - s.stack_mass_kg();
    let sp = &s.springs;
    let d = StackDesign {
        bus: BoxBody::uniform(bus_mass, [side, side, bus_h]),
        stages: vec![BoxBody::uniform(m_stage, [side, side, h]); n],
        interface: InterfaceSpec::default_with(
            s.staging.mechanisms_per_stage as usize,
            sp.per_interface as usize,
            sp.stiffness_n_per_m,
            sp.free_length_mm * 1e-3,
            sp.preload_compression_mm * 1e-3,
            s.routing_switch.plunger_travel_mm * 1e-3,
        ),
    };
    d.validate().context("stack design from the scenario")?;
    Ok(d)
}

/// The scenario's fusing circuit (one stage's wires on the capacitor).
pub fn fuse_design(s: &Scenario) -> Result<Design> {
    let st = &s.staging;
    let material = st.wire_material.material();
    let topology = st.wire_topology.topology();
    let capacitor = Capacitor {
        capacitance_f: st.capacitance_f,
        esr_ohm: st.esr_ohm,
        initial_voltage_v: st.charge_voltage_v,
        leakage_resistance_ohm: None,
    };
    let wire = Wire {
        material,
        diameter_m: st.wire_diameter_mm * 1e-3,
        length_m: st.wire_length_mm * 1e-3,
        contact_resistance_ohm: 0.0,
    };
    let wires = st.mechanisms_per_stage as usize;
    let env: Environment = "vacuum".parse().context("environment")?;
    Ok(Design::uniform(capacitor, st.harness_resistance_ohm, wire, wires, topology, env))
}

/// Per-wire release times, s: given, or from the thermal-fuse transient.
pub fn release_times(
    s: &Scenario,
    given_ms: Option<&[f64]>,
    wires: usize,
) -> Result<(Vec<f64>, &'static str)> {
    if let Some(ms) = given_ms {
        if ms.len() != wires {
            bail!("--release-ms has {} values; the interface has {wires} wires", ms.len());
        }
        return Ok((ms.iter().map(|t| t * 1e-3).collect(), "given"));
    }
    let out = thermal_fuse::release(&fuse_design(s)?, &SolverOptions::default())
        .context("fuse transient")?;
    let t: Vec<f64> = out.wires.iter().filter_map(|w| w.release_time_s).collect();
    if t.len() != wires {
        bail!(
            "the scenario's fusing circuit does not release all {wires} wires (status {:?})",
            out.status
        );
    }
    Ok((t, "thermal-fuse transient of the scenario circuit"))
}

/// One ejection: stage, MuJoCo result, rapier result and comparison (when cross-checked).
type Ejection = (usize, EjectionResult, Option<(RapierResult, CrossCheck)>);

/// The MuJoCo-rapier table: both values and `rapier / MuJoCo - 1`.
fn cross_check_table(results: &[Ejection]) -> Table {
    let mut t = Table::new(
        "Cross-check: MuJoCo vs rapier3d-f64 (same design, timestep, release times)".to_string(),
        &[
            "stage",
            "v_sep MuJoCo m/s",
            "v_sep rapier m/s",
            "diff",
            "|tip-off| MuJoCo deg/s",
            "|tip-off| rapier deg/s",
            "diff",
            "KE/E rapier",
            "dp rel rapier",
            "agree",
        ],
    );
    for (k, _, cross) in results {
        let Some((ra, c)) = cross else { continue };
        t.row([
            format!("stage_{k}"),
            sig(c.separation_velocity_m_s[0], 6),
            sig(c.separation_velocity_m_s[1], 6),
            format!("{:+.2e}", c.separation_velocity_rel_diff),
            sig(c.tip_off_deg_s[0], 4),
            sig(c.tip_off_deg_s[1], 4),
            match c.tip_off_rel_diff {
                Some(d) => format!("{d:+.2e}"),
                None => format!("{:.1e} deg/s", c.tip_off_abs_diff_deg_s),
            },
            sig(ra.kinetic_energy_j / ra.spring_energy_j, 5),
            format!("{:.1e}", ra.momentum_error_rel),
            if c.separation_agrees() && c.tip_off_agrees() { "yes".into() } else { "NO".into() },
        ]);
    }
    t
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".into(), |x| sig(x, 4))
}

/// JSON of one result.
pub fn result_json(r: &EjectionResult) -> Value {
    json!({
        "timestep_s": r.timestep_s, "release_window_s": r.release_window_s,
        "stage_delta_v_m_s": r.stage_delta_v_m_s, "bus_delta_v_m_s": r.bus_delta_v_m_s,
        "separation_velocity_m_s": r.separation_velocity_m_s, "relative_speed_m_s": r.relative_speed_m_s,
        "stage_tip_off_deg_s": r.stage_tip_off_deg_s, "bus_tip_off_deg_s": r.bus_tip_off_deg_s,
        "time_to_clear_0_1_m_s": r.time_to_clear_s[0], "time_to_clear_1_m_s": r.time_to_clear_s[1],
        "min_clearance_m": r.min_clearance_m, "min_clearance_mujoco_m": r.min_clearance_mujoco_m,
        "clearance_disagreement_m": r.clearance_disagreement_m, "recontact": r.recontact,
        "switch_close_time_s": r.switch_close_time_s, "springs_free_time_s": r.springs_free_time_s,
        "spring_energy_j": r.spring_energy_j, "kinetic_energy_j": r.kinetic_energy_j,
        "energy_error_rel": r.energy_error_rel, "momentum_error_rel": r.momentum_error_rel,
        "stage_mass_kg": r.stage_mass_kg, "bus_mass_kg": r.bus_mass_kg,
    })
}

/// JSON of one MuJoCo-rapier cross-check: the rapier figures, both values side by side with
/// `rapier / MuJoCo - 1`, and whether they agree within the tolerances.
pub fn cross_check_json(ra: &RapierResult, c: &CrossCheck) -> Value {
    json!({
        "engine": "rapier3d-f64 0.36",
        "timestep_s": ra.timestep_s, "substeps": ra.solver.substeps,
        "pgs_iterations": ra.solver.pgs_iterations,
        "rapier": {
            "separation_velocity_m_s": ra.separation_velocity_m_s,
            "relative_speed_m_s": ra.relative_speed_m_s,
            "stage_delta_v_m_s": ra.stage_delta_v_m_s, "bus_delta_v_m_s": ra.bus_delta_v_m_s,
            "stage_tip_off_deg_s": ra.stage_tip_off_deg_s, "bus_tip_off_deg_s": ra.bus_tip_off_deg_s,
            "time_to_clear_0_1_m_s": ra.time_to_clear_s[0], "time_to_clear_1_m_s": ra.time_to_clear_s[1],
            "min_clearance_m": ra.min_clearance_m, "recontact": ra.recontact,
            "switch_close_time_s": ra.switch_close_time_s, "springs_free_time_s": ra.springs_free_time_s,
            "wire_drift_m": ra.wire_drift_m,
            "spring_energy_j": ra.spring_energy_j, "kinetic_energy_j": ra.kinetic_energy_j,
            "energy_error_rel": ra.energy_error_rel, "momentum_error_rel": ra.momentum_error_rel,
            "stage_mass_kg": ra.stage_mass_kg, "bus_mass_kg": ra.bus_mass_kg,
        },
        "separation_velocity_m_s": {
            "mujoco": c.separation_velocity_m_s[0], "rapier": c.separation_velocity_m_s[1],
            "rel_diff": c.separation_velocity_rel_diff,
            "tolerance_rel": rapier::SEPARATION_TOLERANCE_REL, "agrees": c.separation_agrees(),
        },
        "relative_speed_m_s": { "mujoco": c.relative_speed_m_s[0], "rapier": c.relative_speed_m_s[1] },
        "tip_off_deg_s": {
            "mujoco": c.tip_off_deg_s[0], "rapier": c.tip_off_deg_s[1],
            "mujoco_axes": c.stage_tip_off_axes_deg_s[0], "rapier_axes": c.stage_tip_off_axes_deg_s[1],
            "rel_diff": c.tip_off_rel_diff, "abs_diff": c.tip_off_abs_diff_deg_s,
            "tolerance_rel": rapier::TIP_OFF_TOLERANCE_REL,
            "tolerance_abs_deg_s": rapier::TIP_OFF_TOLERANCE_ABS_DEG_S, "agrees": c.tip_off_agrees(),
        },
        "stage_delta_v_z_m_s": { "mujoco": c.stage_delta_v_z_m_s[0], "rapier": c.stage_delta_v_z_m_s[1] },
        "bus_delta_v_z_m_s": { "mujoco": c.bus_delta_v_z_m_s[0], "rapier": c.bus_delta_v_z_m_s[1] },
        "spring_energy_j": { "mujoco": c.spring_energy_j[0], "rapier": c.spring_energy_j[1] },
        "kinetic_energy_j": { "mujoco": c.kinetic_energy_j[0], "rapier": c.kinetic_energy_j[1] },
        "momentum_error_rel": { "mujoco": c.momentum_error_rel[0], "rapier": c.momentum_error_rel[1] },
        "energy_error_rel": { "mujoco": c.energy_error_rel[0], "rapier": c.energy_error_rel[1] },
        "recontact": { "mujoco": c.recontact[0], "rapier": c.recontact[1] },
    })
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let s = &ctx.scenario;
    let mut design = stack_design(s)?;
    let stages: Vec<usize> =
        if args.all_stages { (1..=design.stage_count()).collect() } else { vec![args.stage] };
    let wires = design.interface.wire_positions_m.len();
    let (mut times, source) = release_times(s, args.release_ms.as_deref(), wires)?;
    if wires > 1 {
        times[1] += args.skew_ms * 1e-3;
    }
    let cross_check = !args.no_cross_check && args.mjcf.is_none();
    let mut results: Vec<Ejection> = Vec::new();
    for &k in &stages {
        if k == 0 || k > design.stage_count() {
            bail!("--stage = {k} is outside 1..={}", design.stage_count());
        }
        design.stages[k - 1].cg_offset_m[0] = args.cg_offset_x_mm * 1e-3;
        let model = match &args.mjcf {
            Some(p) => {
                let xml = std::fs::read_to_string(p)
                    .with_context(|| format!("reading {}", p.display()))?;
                EjectionModel::from_mjcf(&xml, &p.display().to_string())?
            }
            None => EjectionModel::from_design(&design, k, args.timestep_s)?,
        };
        let settings = EjectionSettings {
            release_times_s: times.clone(),
            duration_s: args.duration_s,
            sample_every: 20,
        };
        let r = model.run(&settings).with_context(|| format!("ejection of stage_{k}"))?;
        let cross = if cross_check {
            let ra = RapierEjection::new(&design, k, args.timestep_s, RapierSolver::default())?
                .run(&settings)
                .with_context(|| format!("rapier cross-check of the ejection of stage_{k}"))?;
            let c = rapier::compare(&r, &ra);
            Some((ra, c))
        } else {
            None
        };
        results.push((k, r, cross));
    }
    if ctx.json {
        let list: Vec<Value> = results
            .iter()
            .map(|(k, r, cross)| {
                let mut v = json!({"stage": k, "result": result_json(r)});
                if let Some((ra, c)) = cross {
                    v["cross_check"] = cross_check_json(ra, c);
                }
                v
            })
            .collect();
        ctx.print_json(&json!({
            "assumptions": {
                "release_times_s": times, "release_source": source,
                "springs": "scenario [springs]: documented defaults, not from the sources",
                "solver": "MuJoCo Euler, Newton solver, tolerance 1e-12, zero gravity",
                "wire_equality_time_constant_s": mechanism::mjcf::WIRE_SOLREF_TIMECONST_S,
                "duration_s": args.duration_s,
                "cross_check": if cross_check {
                    "rapier3d-f64, same design, timestep and release times: symplectic Euler, 1 substep, \
                     8 Gauss-Seidel joint iterations, wires as spherical joints removed at release, \
                     springs as compression-only point forces"
                } else if args.mjcf.is_some() {
                    "not run: --mjcf model (rapier builds from the scenario)"
                } else {
                    "not run: --no-cross-check"
                },
            },
            "ejections": list,
        }))?;
    } else {
        let mut t = Table::new(
            format!(
                "Spring ejection in MuJoCo (timestep {} s; release: {source})",
                results[0].1.timestep_s
            ),
            &[
                "stage",
                "v_sep m/s",
                "tip-off x,y,z deg/s",
                "min clear mm",
                "t 10cm s",
                "t 1m s",
                "switch ms",
                "recontact",
                "dE rel",
                "dp rel",
            ],
        );
        for (k, r, _) in &results {
            let w = r.stage_tip_off_deg_s;
            t.row([
                format!("stage_{k}"),
                sig(r.separation_velocity_m_s, 5),
                format!("{} {} {}", sig(w[0], 3), sig(w[1], 3), sig(w[2], 3)),
                sig(r.min_clearance_m * 1e3, 4),
                opt(r.time_to_clear_s[0]),
                opt(r.time_to_clear_s[1]),
                opt(r.switch_close_time_s.map(|x| x * 1e3)),
                if r.recontact { "YES".into() } else { "no".into() },
                format!("{:.1e}", r.energy_error_rel),
                format!("{:.1e}", r.momentum_error_rel),
            ]);
        }
        t.print();
        if cross_check {
            cross_check_table(&results).print();
            for (k, _, cross) in &results {
                if let Some((_, c)) = cross
                    && !(c.separation_agrees() && c.tip_off_agrees())
                {
                    println!(
                        "stage_{k}: MuJoCo and rapier DISAGREE beyond 1 % (separation velocity) or \
                         5 % (tip-off): see the table above"
                    );
                }
            }
        }
        let r = &results[0].1;
        println!(
            "stage_{}: Delta-v stage {} m/s, bus {} m/s (z); spring energy {} J -> kinetic {} J; parry3d vs MuJoCo clearance differ by <= {} m",
            results[0].0,
            sig(r.stage_delta_v_m_s[2], 5),
            sig(r.bus_delta_v_m_s[2], 5),
            sig(r.spring_energy_j, 5),
            sig(r.kinetic_energy_j, 5),
            sig(r.clearance_disagreement_m, 2)
        );
    }
    if let Some(dir) = ctx.out_dir()? {
        let (k, r, _) = &results[0];
        let side: Vec<(f64, f64)> =
            r.trajectory.iter().map(|p| (p.stage_com_m[0] * 1e3, p.stage_com_m[2] * 1e3)).collect();
        let bus: Vec<(f64, f64)> =
            r.trajectory.iter().map(|p| (p.bus_com_m[0] * 1e3, p.bus_com_m[2] * 1e3)).collect();
        Chart::new(format!("Side view, ejection of stage_{k}"), "x (mm)", "z (mm)")
            .line("stage CoM", &side)
            .line("bus CoM", &bus)
            .save(&dir.join("eject_side_view.png"))?;
        let clr: Vec<(f64, f64)> =
            r.trajectory.iter().map(|p| (p.t_s, p.clearance_m * 1e3)).collect();
        Chart::new(format!("Clearance, stage_{k} to the stack"), "time (s)", "clearance (mm)")
            .line("parry3d distance", &clr)
            .save(&dir.join("eject_clearance.png"))?;
    }
    Ok(())
}
