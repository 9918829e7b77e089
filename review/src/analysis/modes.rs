//! Natural frequencies of the stack held by its fuse wires (thesis section 2.1.2, eq 2.3,
//! `k = N_mech A E / L`), the first-mode check at every boundary condition, the first mode vs
//! stage count for 2 and 4 mechanisms (thesis Fig 2-5), and the random-vibration wire-load
//! margin (Miles' equation and all-mode superposition on a launch PSD).
//!
//! Inputs are the design's: wire material (Young's modulus and UTS from the thermal-fuse table),
//! wire diameter and length, wires per stage, wet stage mass (dry on request), bus mass = initial
//! mass - wet stack, preload from the ejection springs, the first-mode requirement and Q.

use crate::design::Design;
use crate::error::DesignError;
use serde::{Deserialize, Serialize};
use vibration::margin::{RandomCheck, RandomSettings, random_vibration_check};
use vibration::sweep::{Sweep, SweepConfig, first_mode_sweep};
use vibration::{
    BaseExcitation, Boundary, Chain, Interface, Modes, Psd, StiffnessBound, WireSpring,
};

/// Which boundary the mode table is for (the check covers all three).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum BoundaryChoice {
    /// Stack on a rigid spacecraft.
    Fixed,
    /// Stack alone, free-free.
    Free,
    /// Bus mass at the end, free.
    Bus,
}

/// What `stagesim modes` asks, in its flags' names and units (the launch PSD, a file on the
/// command line, is given to [`ModesRequest::options`] already parsed, [`parse_psd`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct ModesRequest {
    /// Fuse-wire mechanisms per stage interface (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "N"))]
    pub mechanisms: Option<u32>,
    /// Number of stages of the detailed analysis (default: scenario).
    #[cfg_attr(feature = "clap", arg(long, value_name = "N"))]
    pub stages: Option<usize>,
    /// Boundary condition of the mode table and mode-shape plot (the check covers all three).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = BoundaryChoice::Fixed))]
    pub boundary: BoundaryChoice,
    /// Use dry stage masses instead of wet (launch) masses.
    #[cfg_attr(feature = "clap", arg(long))]
    pub dry: bool,
    /// Bus mass for `--boundary bus`, kg (default: spacecraft initial mass - wet stack).
    #[cfg_attr(feature = "clap", arg(long, value_name = "KG"))]
    pub bus_mass_kg: Option<f64>,
    /// Largest stage count of the Fig 2-5 sweep.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = ModesRequest::default().sweep_max, value_name = "N"))]
    pub sweep_max: usize,
    /// Ceramic-casing compression stiffness per mechanism, N/m (not in the sources; when given,
    /// the tension+casing upper bound is reported beside the tension-only one).
    #[cfg_attr(feature = "clap", arg(long, value_name = "N/M"))]
    pub casing_stiffness_n_per_m: Option<f64>,
    /// First-mode requirement, Hz (default: scenario requirements.first_mode_hz).
    #[cfg_attr(feature = "clap", arg(long, value_name = "HZ"))]
    pub requirement_hz: Option<f64>,
    /// Modal quality factor Q = 1/(2 zeta) (default: scenario requirements.q_factor).
    #[cfg_attr(feature = "clap", arg(long, value_name = "Q"))]
    pub q: Option<f64>,
    /// Peak-to-RMS multiple of the wire load.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = ModesRequest::default().sigma, value_name = "SIGMA"))]
    pub sigma: f64,
    /// Factor of safety on the peak wire load in the margin (as `stagesim fuse`).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = ModesRequest::default().factor_of_safety))]
    pub factor_of_safety: f64,
    /// Cross-check the fixed-base first mode by ringing the design's modal MJCF down in MuJoCo
    /// (VALIDATION.md: within 1 %); only for the design's own stack.
    #[cfg_attr(feature = "clap", arg(long))]
    pub ring_down: bool,
}

impl Default for ModesRequest {
    fn default() -> Self {
        Self {
            mechanisms: None,
            stages: None,
            boundary: BoundaryChoice::Fixed,
            dry: false,
            bus_mass_kg: None,
            sweep_max: 10,
            casing_stiffness_n_per_m: None,
            requirement_hz: None,
            q: None,
            sigma: 3.0,
            factor_of_safety: 1.25,
            ring_down: false,
        }
    }
}

impl ModesRequest {
    /// The analysis options with the launch PSD (`None`: GEVS qualification) and its source.
    pub fn options(&self, psd: Option<(Psd, String)>) -> ModesOptions {
        ModesOptions {
            mechanisms: self.mechanisms,
            stages: self.stages,
            boundary: self.boundary,
            dry: self.dry,
            bus_mass_kg: self.bus_mass_kg,
            sweep_max: self.sweep_max,
            casing_stiffness_n_per_m: self.casing_stiffness_n_per_m,
            requirement_hz: self.requirement_hz,
            q: self.q,
            psd,
            sigma: self.sigma,
            factor_of_safety: self.factor_of_safety,
            ring_down: self.ring_down,
        }
    }

    /// [`modes`] with [`Self::options`].
    ///
    /// # Errors
    /// As [`modes`].
    pub fn run(
        &self,
        d: &Design,
        psd: Option<(Psd, String)>,
    ) -> Result<ModesAnalysis, DesignError> {
        modes(d, &self.options(psd))
    }
}

/// A launch PSD from a two-column table: one `frequency_Hz  PSD_g2_per_Hz` pair per line,
/// whitespace or comma separated, `#` comments; `source` names it in every error.
///
/// # Errors
/// [`DesignError::Option`] naming the line that is not two numbers, or what the PSD refuses.
pub fn parse_psd(text: &str, source: &str) -> Result<Psd, DesignError> {
    let bad = |accepted: String| DesignError::Option {
        name: "--psd",
        value: source.to_string(),
        accepted,
    };
    let mut points = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let cols: Vec<&str> =
            line.split(|c: char| c == ',' || c.is_whitespace()).filter(|c| !c.is_empty()).collect();
        let numbers: Vec<f64> = cols.iter().filter_map(|c| c.parse::<f64>().ok()).collect();
        if cols.len() != 2 || numbers.len() != 2 {
            return Err(bad(format!(
                "line {}: expected two numbers (Hz, g^2/Hz), found {line:?}",
                n + 1
            )));
        }
        points.push((numbers[0], numbers[1]));
    }
    Psd::new(&points).map_err(|e| bad(e.to_string()))
}

/// What to analyse.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesOptions {
    /// Mechanisms per stage (`None`: the design's wires per stage).
    pub mechanisms: Option<u32>,
    /// Stages (`None`: the design's).
    pub stages: Option<usize>,
    /// Boundary of the mode table.
    pub boundary: BoundaryChoice,
    /// Dry stage masses instead of wet (launch) ones.
    pub dry: bool,
    /// Bus mass, kg (`None`: the design's).
    pub bus_mass_kg: Option<f64>,
    /// Largest stage count of the Fig 2-5 sweep.
    pub sweep_max: usize,
    /// Casing stiffness per mechanism in parallel with the wires, N/m (upper bound).
    pub casing_stiffness_n_per_m: Option<f64>,
    /// First-mode requirement, Hz (`None`: the design's).
    pub requirement_hz: Option<f64>,
    /// Q for Miles' equation (`None`: the design's).
    pub q: Option<f64>,
    /// Launch PSD (`None`: GEVS qualification) and where it came from.
    pub psd: Option<(Psd, String)>,
    /// Sigma multiple of the peak load.
    pub sigma: f64,
    /// Factor of safety on the wire strength.
    pub factor_of_safety: f64,
    /// Cross-check the fixed-base first mode by a MuJoCo ring-down of the design's modal model
    /// (only for the design's own stack: wet masses, its stage and wire counts).
    pub ring_down: bool,
}

impl Default for ModesOptions {
    fn default() -> Self {
        Self {
            mechanisms: None,
            stages: None,
            boundary: BoundaryChoice::Fixed,
            dry: false,
            bus_mass_kg: None,
            sweep_max: 10,
            casing_stiffness_n_per_m: None,
            requirement_hz: None,
            q: None,
            psd: None,
            sigma: 3.0,
            factor_of_safety: 1.25,
            ring_down: false,
        }
    }
}

/// The chain the analysis is built on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesInputs {
    /// Wire material.
    pub material: thermal_fuse::Material,
    /// One wire as a spring.
    pub wire: WireSpring,
    /// One stage interface.
    pub interface: Interface,
    /// Stages in the chain.
    pub stages: usize,
    /// Mass of one stage in the chain, kg.
    pub stage_mass_kg: f64,
    /// Wet mass of one stage, kg.
    pub wet_stage_mass_kg: f64,
    /// Bus mass, kg.
    pub bus_mass_kg: f64,
    /// Boundary of the mode table.
    pub boundary: Boundary,
    /// First-mode requirement, Hz.
    pub requirement_hz: f64,
    /// Miles' equation settings.
    pub settings: RandomSettings,
    /// Launch PSD.
    pub psd: Psd,
    /// Where the PSD came from.
    pub psd_source: String,
}

/// The first mode at one boundary condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FirstMode {
    /// The boundary condition.
    pub boundary: Boundary,
    /// First elastic mode with the wires alone (tension-only bound), Hz; `None`: the chain has
    /// no elastic mode here (one stage, free-free), so the check does not apply.
    pub first_mode_hz: Option<f64>,
    /// The same with the casing in parallel (upper bound), Hz.
    pub first_mode_with_casing_hz: Option<f64>,
    /// The wires-alone first mode against the requirement.
    pub verdict: vibration::Verdict,
    /// The casing bound against the requirement (`None` without a casing stiffness).
    pub verdict_with_casing: Option<vibration::Verdict>,
}

/// The acceleration PSD at the stack's ends on a fixed base (base excitation of the chain, the
/// transfer functions behind Miles' equation): what the random-vibration margins rest on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PsdResponse {
    /// Frequencies, Hz: log-spaced over the PSD's band, with the chain's modes in it.
    pub frequencies_hz: Vec<f64>,
    /// The input PSD, g^2/Hz.
    pub input_g2_per_hz: Vec<f64>,
    /// Stage 1 (on the bus), g^2/Hz.
    pub stage1_g2_per_hz: Vec<f64>,
    /// The outer stage, g^2/Hz.
    pub outer_stage_g2_per_hz: Vec<f64>,
}

/// [`PsdResponse`] of the design's wires-alone chain, fixed base, at `points + 1` log-spaced
/// frequencies plus the modes.
///
/// # Errors
/// [`DesignError::Vibration`] when the chain has no modes.
fn psd_response(
    inp: &ModesInputs,
    random: &RandomCheck,
    points: usize,
) -> Result<PsdResponse, DesignError> {
    let chain = Chain::with_interface(
        vec![inp.stage_mass_kg; inp.stages],
        &inp.interface,
        StiffnessBound::TensionOnly,
        Boundary::FixedBase,
    )?;
    let modes = chain.modes()?;
    let base = BaseExcitation::new(&chain, &modes, inp.settings.quality_factor)?;
    let (lo, hi) = inp.psd.band_hz();
    let mut f: Vec<f64> =
        (0..=points).map(|i| lo * (hi / lo).powf(i as f64 / points as f64)).collect();
    f.extend(random.frequencies_hz.iter().copied().filter(|x| *x > lo && *x < hi));
    f.sort_by(f64::total_cmp);
    let mut r = PsdResponse {
        input_g2_per_hz: f.iter().map(|&x| inp.psd.at(x)).collect(),
        stage1_g2_per_hz: Vec::with_capacity(f.len()),
        outer_stage_g2_per_hz: Vec::with_capacity(f.len()),
        frequencies_hz: Vec::new(),
    };
    for (&x, s) in f.iter().zip(&r.input_g2_per_hz) {
        let g = base.acceleration_gain2(x);
        r.stage1_g2_per_hz.push(g[0] * s);
        r.outer_stage_g2_per_hz.push(g[g.len() - 1] * s);
    }
    r.frequencies_hz = f;
    Ok(r)
}

/// The MuJoCo ring-down of the design's modal model against the chain's fixed-base first mode
/// (two independent models of the same stack: a rigid-body simulation of small free vibration and
/// the eigenproblem of thesis eq 2.3).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RingDownCheck {
    /// First frequency measured from the MuJoCo response, Hz.
    pub mujoco_hz: f64,
    /// Fixed-base first mode of the chain, Hz.
    pub vibration_hz: f64,
    /// `mujoco / vibration - 1`.
    pub rel_diff: f64,
    /// Within [`RING_DOWN_TOLERANCE`].
    pub agrees: bool,
    /// The MuJoCo run.
    pub run: mechanism::ringdown::RingDown,
}

/// Agreement asked of the ring-down and the chain (VALIDATION.md: 1 %).
pub const RING_DOWN_TOLERANCE: f64 = 0.01;

/// The modes analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesAnalysis {
    /// The chain's inputs.
    pub inputs: ModesInputs,
    /// The assumptions behind the numbers.
    pub assumptions: &'static str,
    /// Every mode of the chain at the chosen boundary.
    pub modes: Modes,
    /// The same with the casing in parallel.
    pub modes_with_casing: Option<Modes>,
    /// The first mode at every boundary condition.
    pub first_mode_check: Vec<FirstMode>,
    /// Thesis Fig 2-5: first mode vs stage count for 2 and 4 mechanisms.
    pub fig_2_5_sweep: Sweep,
    /// Random-vibration wire loads and margins (fixed base).
    pub random_vibration: RandomCheck,
    /// The input and response PSDs behind it.
    pub psd_response: PsdResponse,
    /// The MuJoCo ring-down cross-check, when asked.
    pub ring_down: Option<RingDownCheck>,
    /// The chain at the chosen boundary (for mode-shape plots).
    #[serde(skip)]
    pub chain: Chain,
}

const ASSUMPTIONS: &str = "lumped spring-mass chain, one mass per stage, interface k = N A E / L (thesis eq 2.3); wires carry tension and compression (tension-only bound); casing in parallel = upper bound; random vibration on a fixed base (base excitation)";

/// The chain's inputs from the design and the options.
///
/// # Errors
/// [`DesignError::Option`] for a non-positive bus mass; vibration's own range errors.
pub fn inputs(d: &Design, o: &ModesOptions) -> Result<ModesInputs, DesignError> {
    let material = d.release.wire_material;
    let props = material.props();
    let mut wire = WireSpring {
        youngs_modulus_pa: props.youngs_modulus_pa,
        diameter_m: d.release.wire_diameter_m,
        length_m: d.release.wire_length_m,
        holding_strength_n: 0.0,
    };
    wire.holding_strength_n = props.uts_pa * wire.area_m2();
    let sp = &d.springs;
    let interface = Interface {
        wire,
        mechanisms: o.mechanisms.unwrap_or(d.release.wires_per_stage),
        casing_stiffness_per_mechanism_n_per_m: o.casing_stiffness_n_per_m,
        preload_n: f64::from(sp.per_interface) * sp.stiffness_n_per_m * sp.preload_compression_m,
    };
    interface.validate()?;
    let bus_mass_kg = o.bus_mass_kg.unwrap_or(d.stack.bus_mass_kg);
    if !(bus_mass_kg.is_finite() && bus_mass_kg > 0.0) {
        return Err(DesignError::Option {
            name: "bus mass (kg)",
            value: bus_mass_kg.to_string(),
            accepted: "> 0 (spacecraft initial mass - wet stack, or given)".into(),
        });
    }
    let (psd, psd_source) = match &o.psd {
        Some((p, src)) => (p.clone(), src.clone()),
        None => (Psd::gevs_qualification(), "GEVS qualification (default)".to_string()),
    };
    Ok(ModesInputs {
        material,
        wire,
        interface,
        stages: o.stages.unwrap_or(d.stack.count as usize),
        stage_mass_kg: if o.dry { d.stack.dry_mass_kg } else { d.stack.stage_wet_mass_kg },
        wet_stage_mass_kg: d.stack.stage_wet_mass_kg,
        bus_mass_kg,
        boundary: match o.boundary {
            BoundaryChoice::Fixed => Boundary::FixedBase,
            BoundaryChoice::Free => Boundary::FreeFree,
            BoundaryChoice::Bus => Boundary::BusAtEnd { bus_mass_kg },
        },
        requirement_hz: o.requirement_hz.unwrap_or(d.requirements.first_mode_hz),
        settings: RandomSettings {
            quality_factor: o.q.unwrap_or(d.requirements.q_factor),
            sigma_multiple: o.sigma,
            factor_of_safety: o.factor_of_safety,
        },
        psd,
        psd_source,
    })
}

/// The three boundary conditions, in report order.
pub fn boundaries(bus_mass_kg: f64) -> [Boundary; 3] {
    [Boundary::FixedBase, Boundary::FreeFree, Boundary::BusAtEnd { bus_mass_kg }]
}

/// Runs the modes analysis.
///
/// # Errors
/// When the vibration crate rejects the chain (named, with the accepted range).
pub fn modes(d: &Design, o: &ModesOptions) -> Result<ModesAnalysis, DesignError> {
    let inp = inputs(d, o)?;
    let masses = vec![inp.stage_mass_kg; inp.stages];
    let chain_with = |bound, b| Chain::with_interface(masses.clone(), &inp.interface, bound, b);
    let chain = chain_with(StiffnessBound::TensionOnly, inp.boundary)?;
    let modes = chain.modes()?;
    let casing = inp.interface.casing_stiffness_per_mechanism_n_per_m.is_some();
    let modes_with_casing = if casing {
        Some(chain_with(StiffnessBound::WithCasing, inp.boundary)?.modes()?)
    } else {
        None
    };
    let mut first_mode_check = Vec::new();
    for b in boundaries(inp.bus_mass_kg) {
        let lo = chain_with(StiffnessBound::TensionOnly, b)?.modes()?.first_elastic_hz();
        let hi = if casing {
            chain_with(StiffnessBound::WithCasing, b)?.modes()?.first_elastic_hz()
        } else {
            None
        };
        first_mode_check.push(FirstMode {
            boundary: b,
            first_mode_hz: lo,
            first_mode_with_casing_hz: hi,
            verdict: vibration::Verdict::judge(lo, inp.requirement_hz),
            verdict_with_casing: hi.map(|h| vibration::Verdict::judge(Some(h), inp.requirement_hz)),
        });
    }
    let fig_2_5_sweep = first_mode_sweep(&SweepConfig {
        stage_mass_kg: inp.stage_mass_kg,
        wire: inp.wire,
        casing_stiffness_per_mechanism_n_per_m: inp
            .interface
            .casing_stiffness_per_mechanism_n_per_m,
        bus_mass_kg: inp.bus_mass_kg,
        max_stages: o.sweep_max,
        mechanisms: vec![2, 4],
        requirement_hz: inp.requirement_hz,
    })?;
    let random_vibration = random_vibration_check(&masses, &inp.interface, &inp.psd, inp.settings)?;
    let psd_response = psd_response(&inp, &random_vibration, 1500)?;
    let own_stack =
        !o.dry && o.stages.is_none() && o.mechanisms.is_none() && o.bus_mass_kg.is_none();
    let ring_down = match first_mode_check.first().and_then(|c| c.first_mode_hz) {
        Some(f) if o.ring_down && own_stack => Some(ring_down_check(d, &inp, f)?),
        _ => None,
    };
    Ok(ModesAnalysis {
        inputs: inp,
        assumptions: ASSUMPTIONS,
        modes,
        modes_with_casing,
        first_mode_check,
        fig_2_5_sweep,
        random_vibration,
        psd_response,
        ring_down,
        chain,
    })
}

/// Rings the design's modal MJCF down in MuJoCo for about 20 periods of the chain's first mode.
fn ring_down_check(
    d: &Design,
    inp: &ModesInputs,
    vibration_hz: f64,
) -> Result<RingDownCheck, DesignError> {
    use mechanism::mjcf::{MODAL_TIMESTEP_S, modal_mjcf};
    let stack = d.stack_design()?;
    let k_wire = inp.wire.stiffness_n_per_m();
    let xml = modal_mjcf(&stack, k_wire, MODAL_TIMESTEP_S)?;
    let k_interface = k_wire * f64::from(inp.interface.mechanisms);
    let run = mechanism::ringdown::ring_down(
        &xml,
        "the design's modal model",
        k_interface,
        1e-6,
        20.0 / vibration_hz,
    )?;
    let rel_diff = run.first_frequency_hz / vibration_hz - 1.0;
    Ok(RingDownCheck {
        mujoco_hz: run.first_frequency_hz,
        vibration_hz,
        rel_diff,
        agrees: rel_diff.abs() <= RING_DOWN_TOLERANCE,
        run,
    })
}
