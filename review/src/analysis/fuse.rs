//! Fuse-wire release of one stage (thesis sections 2.1, 2.1.1, 2.4.1): the capacitor + ESR +
//! harness + wire transient, the design check (holds the load, fuses, how fast, energy margin),
//! the bus charge time and, optionally, the release-skew Monte Carlo.

use crate::design::Design;
use crate::error::DesignError;
use serde::{Deserialize, Serialize};
use thermal_fuse::survey::SurveyInputs;
use thermal_fuse::{
    Capacitor, ChargeResult, ChargeSource, DesignCheck, Environment, FuseOutcome, Material,
    Requirements, SkewStudy, SolverOptions, SurveyRow, ThermalModel, Tolerances, Topology, Wire,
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
    /// Load each wire must hold, N; `None`: the design's static load ([`WireLoad`]: the springs'
    /// preload plus the handling load).
    pub load_per_wire_n: Option<f64>,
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
            load_per_wire_n: None,
            safety_factor: WIRE_SAFETY_FACTOR,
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

/// Safety factor on the wires' static load (NASA-STD-5001's 1.25 on yield for metallic flight
/// hardware verified by test; the fuse wire's holding load is its UTS x area, so this is
/// conservative against the ultimate factor only by the test the hardware gets).
pub const WIRE_SAFETY_FACTOR: f64 = 1.25;

/// The static load on one stage interface's wires: the ejection springs' preload, which the
/// wires hold from assembly until release, plus the stages outboard of the interface under the
/// ground-handling acceleration. The innermost interface (stage N on the bus) carries every
/// stage and governs; the preload is the same at every interface.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WireLoad {
    /// Springs' preload on one interface, `n_springs k x_preload`, N.
    pub spring_preload_per_interface_n: f64,
    /// That preload per wire (the wires share it equally), N.
    pub spring_preload_per_wire_n: f64,
    /// Mass outboard of the governing (innermost) interface: every stage, wet, kg.
    pub outboard_mass_kg: f64,
    /// Handling acceleration along the stack axis, m/s^2 (`requirements.handling_load_g` g0).
    pub handling_acceleration_m_s2: f64,
    /// The outboard mass under that acceleration, per wire, N.
    pub handling_per_wire_n: f64,
    /// The static load per wire, preload + handling, N.
    pub load_per_wire_n: f64,
    /// Which of the two is the larger part: `spring preload` or `handling`.
    pub governed_by: &'static str,
}

impl WireLoad {
    /// The design's static wire load (type docs).
    pub fn of(d: &Design) -> Self {
        let sp = &d.springs;
        let preload = f64::from(sp.per_interface) * sp.stiffness_n_per_m * sp.preload_compression_m;
        let wires = f64::from(d.release.wires_per_stage.max(1));
        let outboard = d.stack.wet_mass_kg;
        let accel = d.requirements.handling_load_g * staging::analytic::G0;
        let handling = outboard * accel / wires;
        let spring = preload / wires;
        WireLoad {
            spring_preload_per_interface_n: preload,
            spring_preload_per_wire_n: spring,
            outboard_mass_kg: outboard,
            handling_acceleration_m_s2: accel,
            handling_per_wire_n: handling,
            load_per_wire_n: spring + handling,
            governed_by: if spring >= handling { "spring preload" } else { "handling" },
        }
    }
}

/// The release capacitor as a part, against its ratings and the staging timeline.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Electronics {
    /// Charge voltage, V.
    pub charge_voltage_v: f64,
    /// Rated voltage, V.
    pub rated_voltage_v: f64,
    /// Largest charge voltage allowed, derating x rated, V.
    pub voltage_limit_v: f64,
    /// Peak current of the fusing discharge (the transient's), A.
    pub peak_current_a: f64,
    /// Duration of the fusing pulse: until the last wire melts, or the transient's end, s.
    pub pulse_s: f64,
    /// Rated pulse current, A (given, or the datasheet convention at `pulse_s`).
    pub pulse_current_rating_a: f64,
    /// How the rating was decided.
    pub pulse_current_rule: crate::design::Rule,
    /// Charge from empty to the charge voltage at the bus power (the first release), s.
    pub charge_time_from_empty_s: f64,
    /// Recharge from the voltage left after a release back to the charge voltage, s.
    pub recharge_time_s: f64,
    /// Shortest firing time of a stage on the mission clock (`min(L, tank) / d`), s: the
    /// capacitor must be charged again within it, so that charged while a stage fires it is ready
    /// when that stage ends.
    pub shortest_stage_firing_s: f64,
    /// The coasting the staging sequence adds as the time-domain model flies it (it charges only
    /// once a stage has ended): one charge from empty, a recharge for every later release and a
    /// fusing pulse per release, s.
    pub staging_dead_time_s: f64,
    /// Energy stored at the rated voltage per kg of the part, J/kg.
    pub specific_energy_j_per_kg: f64,
    /// Energy stored at the rated voltage per m^3 of the part, J/m^3.
    pub energy_density_j_per_m3: f64,
    /// The part's short circuit at its rated voltage, `V_R / ESR`, A.
    pub short_circuit_current_a: f64,
    /// Mass counted in the propulsion system budget, kg.
    pub mass_kg: f64,
    /// Volume counted in the propulsion system budget, m^3.
    pub volume_m3: f64,
}

impl Electronics {
    /// Charged at most to the derated voltage.
    pub fn within_voltage(&self) -> bool {
        self.charge_voltage_v <= self.voltage_limit_v
    }

    /// The fusing pulse's peak current within the pulse rating.
    pub fn within_pulse_rating(&self) -> bool {
        self.peak_current_a <= self.pulse_current_rating_a
    }

    /// The longer of the charge from empty and the recharge after a release, s.
    pub fn longest_charge_s(&self) -> f64 {
        self.charge_time_from_empty_s.max(self.recharge_time_s)
    }

    /// Charged within the shortest stage firing.
    pub fn recharged_in_time(&self) -> bool {
        self.longest_charge_s() <= self.shortest_stage_firing_s
    }

    /// Why the given part is not one (empty when it is): lighter or smaller than any part at its
    /// rated voltage, or rated above its own short circuit (`thermal_fuse::capacitor`).
    pub fn not_a_part(&self) -> Vec<String> {
        use thermal_fuse::capacitor::{MAX_ENERGY_DENSITY_J_PER_M3, MAX_SPECIFIC_ENERGY_J_PER_KG};
        // Four decimals at most, trailing zeros dropped.
        let short = |x: f64| {
            let t = format!("{x:.4}");
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        };
        let mut wrong = Vec::new();
        if self.specific_energy_j_per_kg > MAX_SPECIFIC_ENERGY_J_PER_KG {
            wrong.push(format!(
                "{} Wh/kg is lighter than any part",
                short(self.specific_energy_j_per_kg / staging::constants::J_PER_WH)
            ));
        }
        if self.energy_density_j_per_m3 > MAX_ENERGY_DENSITY_J_PER_M3 {
            wrong.push(format!(
                "{} Wh/L is smaller than any part",
                short(self.energy_density_j_per_m3 / 3.6e6)
            ));
        }
        if self.pulse_current_rating_a > self.short_circuit_current_a * (1.0 + 1e-12) {
            wrong.push(format!(
                "a {} A rating exceeds its {} A short circuit",
                short(self.pulse_current_rating_a),
                short(self.short_circuit_current_a)
            ));
        }
        wrong
    }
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
    /// The static load the wires hold.
    pub wire_load: WireLoad,
    /// The capacitor against its ratings and the timeline.
    pub electronics: Electronics,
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

/// Whether `d`'s release circuit frees a stage (the transient of [`fuse`] without its traces,
/// charge and skew): what `mission` needs before it may count on more than one stage.
///
/// # Errors
/// When thermal-fuse rejects the circuit.
pub fn releases(d: &Design) -> Result<StageRelease, DesignError> {
    let circuit = d.fuse_design();
    let req = Requirements {
        stage_load_n: WireLoad::of(d).load_per_wire_n * circuit.wires.len() as f64,
        load_safety_factor: WIRE_SAFETY_FACTOR,
    };
    let check = thermal_fuse::check(&circuit, &req, &SolverOptions::default())?;
    Ok(stage_release(&circuit, &check))
}

/// Runs the fuse analysis.
///
/// # Errors
/// When thermal-fuse rejects the circuit or the options (named, with the accepted range). A
/// circuit that does not fuse is a result ([`StageRelease::releases`] false), not an error.
pub fn fuse(d: &Design, o: &FuseOptions) -> Result<Fuse, DesignError> {
    let circuit = o.circuit.clone().unwrap_or_else(|| d.fuse_design());
    let wire_load = WireLoad::of(d);
    let req = Requirements {
        stage_load_n: o.load_per_wire_n.unwrap_or(wire_load.load_per_wire_n)
            * circuit.wires.len() as f64,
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
    let electronics = electronics(d, &circuit, &check, &charge)?;
    Ok(Fuse {
        wire_energy,
        wire_load,
        electronics,
        release: stage_release(&circuit, &check),
        circuit,
        options: o.clone(),
        check,
        charge,
        skew,
        assumptions: ASSUMPTIONS.to_vec(),
    })
}

/// The capacitor of `circuit` against its ratings and `d`'s staging timeline.
fn electronics(
    d: &Design,
    circuit: &thermal_fuse::Design,
    check: &DesignCheck,
    charge: &ChargeResult,
) -> Result<Electronics, DesignError> {
    let cap = &circuit.capacitor;
    let r = &d.release;
    let pulse = check.release_time_s.unwrap_or(check.outcome.end_time_s);
    let (rating, rule) = match r.capacitor_pulse_current_a {
        Some(i) => (i, crate::design::Rule::Given),
        None => (
            thermal_fuse::capacitor::pulse_current_rating_a(
                cap.capacitance_f,
                r.capacitor_rated_voltage_v,
                cap.esr_ohm,
                pulse,
            ),
            crate::design::Rule::Computed(format!(
                "auto: C V_R / 2 / (pulse + ESR C), the datasheet convention at the {:.1} ms \
                 fusing pulse",
                pulse * 1e3
            )),
        ),
    };
    let left = check.outcome.final_capacitor_voltage_v.clamp(0.0, cap.initial_voltage_v);
    let source = ChargeSource {
        bus_power_w: d.release.charge_power_w,
        current_limit_a: None,
        efficiency: 1.0,
    };
    let recharge = if left < cap.initial_voltage_v {
        thermal_fuse::charge(cap, &source, left, cap.initial_voltage_v)?.time_s
    } else {
        0.0
    };
    let p = &d.propulsion;
    let burn = d.stack.fuel_mass_kg * p.exhaust_velocity_m_s / p.operating_thrust_n;
    let stored =
        thermal_fuse::capacitor::rated_energy_j(cap.capacitance_f, r.capacitor_rated_voltage_v);
    Ok(Electronics {
        charge_voltage_v: cap.initial_voltage_v,
        rated_voltage_v: r.capacitor_rated_voltage_v,
        voltage_limit_v: d.requirements.capacitor_voltage_derating * r.capacitor_rated_voltage_v,
        peak_current_a: check.outcome.peak_current_a,
        pulse_s: pulse,
        pulse_current_rating_a: rating,
        pulse_current_rule: rule,
        charge_time_from_empty_s: charge.time_s,
        recharge_time_s: recharge,
        shortest_stage_firing_s: d.stack.lifetime_s.min(burn) / p.duty_cycle,
        staging_dead_time_s: charge.time_s
            + f64::from(d.stack.count.saturating_sub(1)) * recharge
            + f64::from(d.stack.count) * pulse,
        specific_energy_j_per_kg: stored / r.capacitor_mass_kg,
        energy_density_j_per_m3: stored / r.capacitor_volume_m3,
        short_circuit_current_a: thermal_fuse::capacitor::short_circuit_current_a(
            r.capacitor_rated_voltage_v,
            cap.esr_ohm,
        ),
        mass_kg: r.capacitor_mass_kg,
        volume_m3: r.capacitor_volume_m3,
    })
}

/// What `stagesim fuse` asks, in its flags' names and units: a circuit (the design's, or the
/// thesis vacuum test's, with the flags' changes), how to solve it and what it must hold; or,
/// with `survey`, the material survey.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct FuseRequest {
    /// Print the material survey (thesis Figs 2-3/2-4: fusing metric, load-sized resistance,
    /// fuse energy, energy available from a 50 J capacitor) instead of a transient.
    #[cfg_attr(feature = "clap", arg(long))]
    pub survey: bool,
    /// Wire material: ss304 ss316 nichrome tin becu al6061 al7075 copper ti64 (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "NAME"))]
    pub material: Option<String>,
    /// Wire diameter, mm (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "MM"))]
    pub diameter_mm: Option<f64>,
    /// Wire free length between the terminals, mm (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "MM"))]
    pub length_mm: Option<f64>,
    /// Number of wires (mechanisms) of the stage, 1 to 16 as in the scenario (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "N"))]
    pub wires: Option<usize>,
    /// How the wires sit on the capacitor: series | parallel (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "KIND"))]
    pub topology: Option<String>,
    /// Capacitor ESR, mOhm (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "MOHM"))]
    pub esr_mohm: Option<f64>,
    /// Capacitance, F (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "F"))]
    pub capacitance_f: Option<f64>,
    /// Capacitor voltage at the start of fusing, V (default: scenario charge voltage).
    #[cfg_attr(feature = "clap", arg(long, value_name = "V"))]
    pub voltage_v: Option<f64>,
    /// Lead and contact resistance in series, mOhm (default: scenario; the thesis vacuum test's
    /// ~100 ms is reproduced with ~47).
    #[cfg_attr(feature = "clap", arg(long, value_name = "MOHM"))]
    pub harness_mohm: Option<f64>,
    /// The thesis vacuum test (section 2.4.1, Figs 2-13/2-14) instead of the design's circuit:
    /// 4 F / 0.2 Ohm at 4.4 V into ONE SS304 wire 0.203 mm x 6.35 mm, with 47 mOhm of leads and
    /// contacts, printed beside the published ~100 ms, 4 J, 4.2 V. The other flags change it
    /// (e.g. `--esr-mohm 500` for the ESR sensitivity, `--harness-mohm 0` for the bare lumped model).
    #[cfg_attr(feature = "clap", arg(long, conflicts_with = "survey"))]
    pub thesis_test: bool,
    /// Surroundings: vacuum | air.
    #[cfg_attr(feature = "clap", arg(long, default_value = "vacuum", value_name = "ENV"))]
    pub environment: String,
    /// Thermal model: lumped | 1d.
    #[cfg_attr(feature = "clap", arg(long, default_value = "lumped", value_name = "MODEL"))]
    pub model: String,
    /// Cells of the 1-D model.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = FuseRequest::default().cells, value_name = "N"))]
    pub cells: usize,
    /// Time after which an unmelted wire counts as not fused, s.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = FuseRequest::default().time_limit_s, value_name = "S"))]
    pub time_limit_s: f64,
    /// Load each wire must hold, N [default: the design's static load, the springs' preload
    /// shared by the wires plus every stage under the handling acceleration].
    #[cfg_attr(feature = "clap", arg(long, value_name = "N"))]
    pub load_per_wire_n: Option<f64>,
    /// Required safety factor on the wire load.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = WIRE_SAFETY_FACTOR))]
    pub safety_factor: f64,
    /// Release-skew Monte Carlo samples (0 = none), with the scenario's `[tolerances]` of the wires.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0, value_name = "N"))]
    pub skew_samples: usize,
    /// Seed of the skew Monte Carlo.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 1))]
    pub seed: u64,
}

impl Default for FuseRequest {
    fn default() -> Self {
        Self {
            survey: false,
            material: None,
            diameter_mm: None,
            length_mm: None,
            wires: None,
            topology: None,
            esr_mohm: None,
            capacitance_f: None,
            voltage_v: None,
            harness_mohm: None,
            thesis_test: false,
            environment: "vacuum".into(),
            model: "lumped".into(),
            cells: 50,
            time_limit_s: SolverOptions::default().time_limit_s,
            load_per_wire_n: None,
            safety_factor: WIRE_SAFETY_FACTOR,
            skew_samples: 0,
            seed: 1,
        }
    }
}

/// Lead and contact resistance that reproduces the thesis vacuum test's ~100 ms (ARCHITECTURE.md,
/// VALIDATION.md: the lumped model alone gives ~80 ms, 3.5 J, 4.195 V), Ohm.
pub const THESIS_HARNESS_OHM: f64 = 0.047;

impl FuseRequest {
    /// The stage's fusing circuit: the design's (or the thesis vacuum test's) with the flags'
    /// changes.
    ///
    /// # Errors
    /// [`DesignError::Option`] naming a flag whose value is not accepted (an unknown material,
    /// topology or environment, a wire count outside 1..=16); [`DesignError::Fuse`] when the
    /// circuit is not valid.
    pub fn circuit(&self, d: &Design) -> Result<thermal_fuse::Design, DesignError> {
        let base = if self.thesis_test {
            thermal_fuse::Design::thesis_vacuum_test(THESIS_HARNESS_OHM)
        } else {
            d.fuse_design()
        };
        let w0 = base.wires[0];
        let bad = |name, value: &str, accepted: String| DesignError::Option {
            name,
            value: value.to_string(),
            accepted,
        };
        let material = match &self.material {
            Some(m) => m.parse::<Material>().map_err(|e| bad("--material", m, e.to_string()))?,
            None => w0.material,
        };
        let topology = match &self.topology {
            Some(t) => t.parse::<Topology>().map_err(|e| bad("--topology", t, e.to_string()))?,
            None => base.topology,
        };
        let environment = self
            .environment
            .parse::<Environment>()
            .map_err(|e| bad("--environment", &self.environment, e.to_string()))?;
        let max = staging::model::MAX_WIRES_PER_STAGE as usize;
        let wires = self.wires.unwrap_or(base.wires.len());
        if wires == 0 || wires > max {
            return Err(bad(
                "--wires",
                &wires.to_string(),
                format!(
                    "must be from 1 to {max} (the scenario's staging.mechanisms_per_stage range)"
                ),
            ));
        }
        let cap = base.capacitor;
        let capacitor = Capacitor {
            capacitance_f: self.capacitance_f.unwrap_or(cap.capacitance_f),
            esr_ohm: self.esr_mohm.map_or(cap.esr_ohm, |m| m * 1e-3),
            initial_voltage_v: self.voltage_v.unwrap_or(cap.initial_voltage_v),
            leakage_resistance_ohm: None,
        };
        let wire = Wire {
            material,
            diameter_m: self.diameter_mm.map_or(w0.diameter_m, |mm| mm * 1e-3),
            length_m: self.length_mm.map_or(w0.length_m, |mm| mm * 1e-3),
            contact_resistance_ohm: 0.0,
        };
        let harness = self.harness_mohm.map_or(base.harness_resistance_ohm, |m| m * 1e-3);
        let circuit =
            thermal_fuse::Design::uniform(capacitor, harness, wire, wires, topology, environment);
        circuit.validate()?;
        Ok(circuit)
    }

    /// The solver options (traces recorded, for the figures).
    ///
    /// # Errors
    /// [`DesignError::Option`] for an unknown model; [`DesignError::Fuse`] for a cell count or
    /// time limit the solver refuses.
    pub fn solver(&self) -> Result<SolverOptions, DesignError> {
        let model = match self.model.to_ascii_lowercase().as_str() {
            "lumped" => ThermalModel::Lumped,
            "1d" | "1-d" | "fv" => ThermalModel::FiniteVolume { cells: self.cells },
            _ => {
                return Err(DesignError::Option {
                    name: "--model",
                    value: self.model.clone(),
                    accepted: "lumped | 1d".into(),
                });
            }
        };
        let o = SolverOptions {
            model,
            time_limit_s: self.time_limit_s,
            record_traces: true,
            ..SolverOptions::default()
        };
        o.validate()?;
        Ok(o)
    }

    /// The analysis options.
    ///
    /// # Errors
    /// As [`Self::circuit`] and [`Self::solver`].
    pub fn options(&self, d: &Design) -> Result<FuseOptions, DesignError> {
        Ok(FuseOptions {
            circuit: Some(self.circuit(d)?),
            solver: self.solver()?,
            load_per_wire_n: self.load_per_wire_n,
            safety_factor: self.safety_factor,
            skew: (self.skew_samples > 0).then_some(SkewOptions {
                samples: self.skew_samples,
                seed: self.seed,
                tolerances: d.tolerances.wire,
            }),
        })
    }

    /// [`fuse`] with [`Self::options`] (the survey is [`survey`]).
    ///
    /// # Errors
    /// As [`Self::options`] and [`fuse`].
    pub fn run(&self, d: &Design) -> Result<Fuse, DesignError> {
        fuse(d, &self.options(d)?)
    }
}

/// One material of the survey with its handbook properties.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurveyMaterial {
    /// Name (`SS304`; the row's `material` is the identifier, `ss304`).
    pub name: &'static str,
    /// Density, kg/m^3.
    pub density_kg_m3: f64,
    /// Nominal room-temperature specific heat, J/(kg K).
    pub specific_heat_j_kg_k: f64,
    /// Melting point, K.
    pub melting_point_k: f64,
    /// Latent heat of fusion, J/kg.
    pub latent_heat_j_kg: f64,
    /// Young's modulus, Pa (the UTS is the row's `uts_pa`).
    pub youngs_modulus_pa: f64,
    /// Resistivity at 20 C, Ohm m.
    pub resistivity_20c_ohm_m: f64,
    /// Emissivity.
    pub emissivity: f64,
    /// The survey's row.
    #[serde(flatten)]
    pub row: SurveyRow,
}

/// The material survey of thesis Figs 2-3/2-4 and the thesis 2.1.1 comparison with SS304.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Survey {
    /// The thesis' load, length, temperature and capacitor.
    pub inputs: SurveyInputs,
    /// Every material.
    pub rows: Vec<SurveyMaterial>,
    /// The materials with both a lower fusing metric and a higher load-sized resistance than
    /// SS304: what thesis 2.1.1 calls better (it names BeCu alone).
    pub better_than_ss304: Vec<&'static str>,
    /// Whether BeCu's load-sized resistance is above SS304's (thesis 2.1.1 says it is).
    pub becu_resistance_above_ss304: Option<bool>,
    /// What the numbers assume.
    pub assumptions: [&'static str; 5],
}

/// The material survey (thesis Figs 2-3/2-4) with the thesis' inputs.
///
/// # Errors
/// [`DesignError::Fuse`] when a material's data are refused.
pub fn survey() -> Result<Survey, DesignError> {
    let inputs = SurveyInputs::thesis();
    let rows = thermal_fuse::survey(&inputs)?;
    let ss = rows.iter().find(|r| r.material == Material::Ss304).copied();
    let becu = rows.iter().find(|r| r.material == Material::BeCuC17200).copied();
    let better_than_ss304 = ss.map_or_else(Vec::new, |ss| {
        rows.iter()
            .filter(|r| r.fusing_metric < ss.fusing_metric && r.resistance_ohm > ss.resistance_ohm)
            .map(|r| r.material.name())
            .collect()
    });
    Ok(Survey {
        inputs,
        better_than_ss304,
        becu_resistance_above_ss304: ss.zip(becu).map(|(s, b)| b.resistance_ohm > s.resistance_ohm),
        rows: rows
            .iter()
            .map(|r| {
                let p = r.material.props();
                SurveyMaterial {
                    name: p.name,
                    density_kg_m3: p.density_kg_m3,
                    specific_heat_j_kg_k: p.specific_heat_nominal_j_kg_k,
                    melting_point_k: p.melting_point_k,
                    latent_heat_j_kg: p.latent_heat_j_kg,
                    youngs_modulus_pa: p.youngs_modulus_pa,
                    resistivity_20c_ohm_m: p.resistivity.eval(293.15),
                    emissivity: p.emissivity,
                    row: *r,
                }
            })
            .collect(),
        assumptions: [
            "fusing metric thesis eq 2.1 at T0 = 0 C with the nominal room-temperature specific heat",
            "wire sized to hold the load: area = safety factor x load / UTS (thesis Fig 2-4: 40 N = 4 wires x 10 N, 6.35 mm)",
            "fuse energy eq 2.2 = Gamma F l (sensible heat only); full melt adds latent heat with c(T) tables",
            "available energy: full discharge of the capacitor through ESR + wire, E R_w / (R_w + ESR)",
            "thesis: pure tin Gamma 1.3; with real pure tin UTS ~15 MPa it is ~26 (reported as ours)",
        ],
    })
}

/// One point of the ESR sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EsrPoint {
    /// The capacitor's ESR, Ohm.
    pub esr_ohm: f64,
    /// When the stage is released, s; `None` where it does not fuse.
    pub release_time_s: Option<f64>,
    /// The hottest wire's peak temperature, K.
    pub peak_temperature_k: f64,
}

/// Points of [`esr_sweep`].
pub const ESR_SWEEP_POINTS: usize = 30;

/// The stage release time of `circuit` against its capacitor's ESR, 20 mOhm to 2.5 Ohm in
/// [`ESR_SWEEP_POINTS`] log-spaced points (what the ESR costs: thesis 2.1.1).
///
/// # Errors
/// [`DesignError::Fuse`] when the transient fails.
pub fn esr_sweep(
    circuit: &thermal_fuse::Design,
    solver: &SolverOptions,
) -> Result<Vec<EsrPoint>, DesignError> {
    let last = (ESR_SWEEP_POINTS - 1) as f64;
    (0..ESR_SWEEP_POINTS)
        .map(|i| {
            let esr_ohm = 0.02 * (2.5f64 / 0.02).powf(i as f64 / last);
            let mut c = circuit.clone();
            c.capacitor.esr_ohm = esr_ohm;
            let r = thermal_fuse::release(&c, &SolverOptions { record_traces: false, ..*solver })?;
            Ok(EsrPoint {
                esr_ohm,
                release_time_s: r.stage_release_time_s(),
                peak_temperature_k: r.peak_temperature_k(),
            })
        })
        .collect()
}

/// The transient whose wires carry a temperature profile at release: `outcome` itself when it
/// came from the 1-D model, else `circuit` solved again with the 1-D model at 50 cells (a lumped
/// wire has no profile); `None` in the first case.
///
/// # Errors
/// [`DesignError::Fuse`] when the 1-D transient fails.
pub fn profile_rerun(
    circuit: &thermal_fuse::Design,
    solver: &SolverOptions,
) -> Result<Option<FuseOutcome>, DesignError> {
    if matches!(solver.model, ThermalModel::FiniteVolume { .. }) {
        return Ok(None);
    }
    let opt = SolverOptions {
        model: ThermalModel::FiniteVolume { cells: 50 },
        record_traces: false,
        ..*solver
    };
    Ok(Some(thermal_fuse::release(circuit, &opt)?))
}
