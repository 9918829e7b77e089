//! Fuse-wire release of one stage (thesis sections 2.1, 2.1.1, 2.4.1): the capacitor + ESR +
//! harness + wire transient, the design check (holds the load, fuses, how fast, energy margin),
//! the bus charge time and, optionally, the release-skew Monte Carlo.

use crate::design::Design;
use crate::error::DesignError;
use serde::Serialize;
use thermal_fuse::{
    ChargeResult, ChargeSource, DesignCheck, Requirements, SkewStudy, SolverOptions, Tolerances,
    Topology,
};

/// The skew Monte Carlo: wire diameter and contact resistance scatter (our assumption; the
/// sources give none).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SkewOptions {
    /// Samples.
    pub samples: usize,
    /// Seed.
    pub seed: u64,
    /// One-sigma tolerances.
    pub tolerances: Tolerances,
}

/// What to run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FuseOptions {
    /// The circuit to solve; `None`: the design's (what the FMU and the ejection use).
    pub circuit: Option<thermal_fuse::Design>,
    /// Thermal model, time limit, traces.
    pub solver: SolverOptions,
    /// Load each wire must hold, N (thesis Fig 2-4: 4 wires x 10 N).
    pub load_per_wire_n: f64,
    /// Required safety factor on the wire load.
    pub safety_factor: f64,
    /// The release-skew Monte Carlo, if any.
    pub skew: Option<SkewOptions>,
}

impl Default for FuseOptions {
    fn default() -> Self {
        Self {
            circuit: None,
            solver: SolverOptions { record_traces: true, ..SolverOptions::default() },
            load_per_wire_n: 10.0,
            safety_factor: 1.25,
            skew: None,
        }
    }
}

/// Whether the release circuit frees the stage: every wire must melt through.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StageRelease {
    /// Every wire of the stage releases (and would with any manufacturing scatter).
    pub releases: bool,
    /// When the last wire releases, s (`None` when the stage is not released).
    pub release_time_s: Option<f64>,
    /// Why the stage is not released, in words.
    pub why_not: Option<String>,
}

/// The energy it takes to fuse one of the circuit's wires (thesis section 2.1.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WireEnergy {
    /// Thesis eq 2.2, `E_f = Gamma F l`: sensible heat from 0 C to the melting point with the
    /// nominal specific heat, `F` the wire's holding load (UTS x area), J (1.151 J for SS304
    /// 0.203 mm x 6.35 mm).
    pub sensible_eq_2_2_j: f64,
    /// A full melt from the ambient temperature: tabulated specific heat to the solidus plus the
    /// latent heat, J (~1.8 J for the thesis wire): what the transient actually has to deliver.
    pub full_melt_j: f64,
    /// Holding load of the wire, N (thesis 2.1: ~16 N for SS304 0.203 mm).
    pub holding_load_n: f64,
}

/// The fuse analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fuse {
    /// The circuit solved.
    pub circuit: thermal_fuse::Design,
    /// The options it ran with.
    pub options: FuseOptions,
    /// The stage release verdict.
    pub release: StageRelease,
    /// Design check with the transient (per-wire release, energy books, peak temperatures).
    pub check: DesignCheck,
    /// Charge from 0 V to the charge voltage from the bus power (ideal charger).
    pub charge: ChargeResult,
    /// Release-skew Monte Carlo, if asked.
    pub skew: Option<SkewStudy>,
    /// Energy to fuse the first wire: thesis eq 2.2 beside the full melt.
    pub wire_energy: WireEnergy,
    /// The assumptions behind the numbers.
    pub assumptions: Vec<&'static str>,
}

const ASSUMPTIONS: [&str; 5] = [
    "circuit: ideal capacitance + ESR + harness + wires (series string or parallel branches); a melted wire opens its branch",
    "thermal model: enthalpy method with latent heat, temperature-dependent resistivity and specific heat (materials table with sources); radiation in vacuum",
    "release: a cross-section fully molten; the stage is released when every wire has melted",
    "charge time: constant bus power, 100 % charger efficiency, from 0 V (the thesis's 19 min at 0.05 W imply ~68 % end-to-end)",
    "design check: wires share the stage load equally; available energy = full discharge through the room-temperature divider",
];

/// Why a circuit can never release a stage whatever its transient shows: a series string of two
/// or more wires (the first melt opens the circuit; identical wires melt together only in the
/// ideal nominal case). `None` for a circuit that can.
pub fn series_string(circuit: &thermal_fuse::Design) -> Option<String> {
    let n = circuit.wires.len();
    (circuit.topology == Topology::Series && n > 1).then(|| {
        format!(
            "a series string of {n} wires cannot release the stage: the first wire to melt opens \
             the circuit and the others never melt (identical wires melt together only in the \
             ideal nominal case; any scatter leaves {} wire(s) holding)",
            n - 1
        )
    })
}

/// Whether the circuit releases the stage (module docs of [`StageRelease`]).
pub fn stage_release(circuit: &thermal_fuse::Design, check: &DesignCheck) -> StageRelease {
    let n = circuit.wires.len();
    if let Some(why) = series_string(circuit) {
        return StageRelease { releases: false, release_time_s: None, why_not: Some(why) };
    }
    match check.release_time_s {
        Some(t) => StageRelease { releases: true, release_time_s: Some(t), why_not: None },
        None => StageRelease {
            releases: false,
            release_time_s: None,
            why_not: Some(format!(
                "{} of {n} wires melt; the transient ended after {} s: {} (peak temperature \
                 {:.0} K)",
                check.outcome.wires.iter().filter(|w| w.release_time_s.is_some()).count(),
                check.outcome.end_time_s,
                check.outcome.ended.text(),
                check.outcome.peak_temperature_k()
            )),
        },
    }
}

/// Runs the fuse analysis.
///
/// # Errors
/// When thermal-fuse rejects the circuit or the options (named, with the accepted range). A
/// circuit that does not fuse is a result ([`StageRelease::releases`] false), not an error.
pub fn fuse(d: &Design, o: &FuseOptions) -> Result<Fuse, DesignError> {
    let circuit = o.circuit.clone().unwrap_or_else(|| d.fuse_design());
    let req = Requirements {
        stage_load_n: o.load_per_wire_n * circuit.wires.len() as f64,
        load_safety_factor: o.safety_factor,
    };
    let check = thermal_fuse::check(&circuit, &req, &o.solver)?;
    let charge = thermal_fuse::charge(
        &circuit.capacitor,
        &ChargeSource {
            bus_power_w: d.release.charge_power_w,
            current_limit_a: None,
            efficiency: 1.0,
        },
        0.0,
        circuit.capacitor.initial_voltage_v,
    )?;
    let skew = match o.skew {
        Some(s) if s.samples > 0 => {
            let opt = SolverOptions { record_traces: false, ..o.solver };
            Some(thermal_fuse::skew_monte_carlo(&circuit, &s.tolerances, s.samples, s.seed, &opt)?)
        }
        _ => None,
    };
    let w = circuit.wires[0];
    let holding = thermal_fuse::survey::holding_load(w.material, w.diameter_m);
    let wire_energy = WireEnergy {
        sensible_eq_2_2_j: thermal_fuse::survey::sensible_fuse_energy(
            w.material,
            holding,
            w.length_m,
            thermal_fuse::survey::ZERO_CELSIUS_K,
        ),
        full_melt_j: thermal_fuse::survey::full_melt_energy(
            w.material,
            w.area_m2(),
            w.length_m,
            circuit.ambient_temperature_k,
        ),
        holding_load_n: holding,
    };
    Ok(Fuse {
        wire_energy,
        release: stage_release(&circuit, &check),
        circuit,
        options: o.clone(),
        check,
        charge,
        skew,
        assumptions: ASSUMPTIONS.to_vec(),
    })
}
