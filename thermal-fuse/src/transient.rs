//! The fusing transient: capacitor discharge through ESR, harness and wires, coupled to each
//! wire's enthalpy (lumped node or 1-D finite-volume line), until every wire has released, the
//! circuit is open, the capacitor's remaining energy can no longer melt any wire, or the time
//! limit is reached (thesis sections 2.1.1 and 2.4.1, Figs 2-13/2-14). [`FuseOutcome::ended`]
//! says which.
//!
//! Bounded work: the run stops as soon as no wire can melt any more ([`FuseEnd::EnergyExhausted`],
//! see [`ENERGY_STOP_FRACTION`]), so a small or drained capacitor ends in a few thousand steps
//! instead of stepping its exhausted discharge to the time limit; a run that would still need
//! more than [`MAX_CELL_STEPS`] cell updates is an error naming that limit, never a hang.
//!
//! Scheme (conservative by construction, so the energy books close to round-off):
//! - resistances, conduction and surface losses are evaluated at the start of each step;
//! - the capacitor is advanced with the implicit midpoint rule on the linear network, so the
//!   capacitor energy drawn in a step, `C (V_n^2 - V_{n+1}^2) / 2 = dt G V_mid^2`, equals the
//!   Joule heat booked in ESR, harness, contacts, wires and leakage exactly;
//! - each cell's enthalpy takes exactly the Joule heat, conduction fluxes (antisymmetric between
//!   cells, booked to the terminals at the ends) and surface losses that are booked;
//! - the step is adapted to a maximum temperature change, melt-fraction change and capacitor
//!   voltage change per step and to the explicit conduction stability limit; a step in which a
//!   cell would become fully molten is shortened to end exactly there, so release times do not
//!   depend on the step pattern.

use crate::design::{Design, Environment, Topology};
use crate::error::{FuseError, positive};
use crate::heat_loss::{natural_convection_coefficient, radiation_flux};
use crate::materials::MaterialProps;

/// How each wire is resolved thermally.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum ThermalModel {
    /// One node per wire at uniform temperature, losing heat from its surface only (no
    /// conduction to the terminals: valid while the diffusion length `sqrt(alpha t)` is short
    /// against the half length). Melts everywhere at once; the melt location is mid-span.
    Lumped,
    /// A line of `cells` equal finite volumes between the two screw terminals, which are held
    /// at the ambient temperature (heat sinks). The wire releases when any cell (any
    /// cross-section) is fully molten.
    FiniteVolume {
        /// Number of cells along the wire, 1..=2000.
        cells: usize,
    },
}

/// Numerical and modelling options of [`release`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SolverOptions {
    /// Thermal model of the wires.
    pub model: ThermalModel,
    /// Simulated time after which a wire that has not melted is reported as not fused, s.
    pub time_limit_s: f64,
    /// Largest temperature change of any cell in one step, K.
    pub max_temperature_step_k: f64,
    /// Largest change of any cell's liquid fraction in one step.
    pub max_melt_fraction_step: f64,
    /// Largest relative change of the capacitor voltage in one step.
    pub max_voltage_step_fraction: f64,
    /// Surface losses (radiation; plus convection in air). `false` gives the adiabatic wire.
    pub surface_losses: bool,
    /// Finite-volume model only: terminals are heat sinks at ambient (`true`) or insulated.
    pub terminal_heat_sinks: bool,
    /// Record traces of voltages, currents and temperatures at every step.
    pub record_traces: bool,
}

impl Default for SolverOptions {
    /// Lumped model, 5 s limit, 5 K / 2 % melt / 0.2 % voltage per step, losses on, terminal
    /// heat sinks on, no traces.
    fn default() -> Self {
        SolverOptions {
            model: ThermalModel::Lumped,
            time_limit_s: 5.0,
            max_temperature_step_k: 5.0,
            max_melt_fraction_step: 0.02,
            max_voltage_step_fraction: 2e-3,
            surface_losses: true,
            terminal_heat_sinks: true,
            record_traces: false,
        }
    }
}

impl SolverOptions {
    /// The 1-D finite-volume model with `cells` cells and otherwise default options.
    pub fn finite_volume(cells: usize) -> SolverOptions {
        SolverOptions { model: ThermalModel::FiniteVolume { cells }, ..SolverOptions::default() }
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), FuseError> {
        positive("options.time_limit_s", self.time_limit_s)?;
        positive("options.max_temperature_step_k", self.max_temperature_step_k)?;
        positive("options.max_melt_fraction_step", self.max_melt_fraction_step)?;
        positive("options.max_voltage_step_fraction", self.max_voltage_step_fraction)?;
        if let ThermalModel::FiniteVolume { cells } = self.model
            && !(1..=2000).contains(&cells)
        {
            return Err(FuseError::OutOfRange(units::OutOfRange::new(
                "options.model.cells",
                cells as f64,
                "1..=2000",
            )));
        }
        Ok(())
    }
}

/// Overall result of a fusing attempt.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum FuseStatus {
    /// Every wire melted through: the stage is free.
    AllReleased,
    /// Some wires melted, the others did not (e.g. a series string opened at its first melt).
    PartiallyReleased,
    /// No wire melted within the time limit (ESR too high, wire too thick, too little energy).
    NotFused,
}

/// What happened to one wire.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct WireOutcome {
    /// Time at which a cross-section became fully molten, s; `None` if it did not.
    pub release_time_s: Option<f64>,
    /// Distance of the molten cross-section from the first terminal, m.
    pub melt_position_m: Option<f64>,
    /// Highest temperature anywhere in the wire during the run, K.
    pub peak_temperature_k: f64,
    /// Joule heat dissipated in the wire itself (not its contacts), J.
    pub joule_heat_j: f64,
    /// Temperature profile `(x m from the first terminal, T K)` at cell centres, taken at the
    /// wire's release (or at the end of the run if it did not release).
    pub profile: Vec<(f64, f64)>,
}

/// Where the capacitor's energy went, J. The books close:
/// `drawn = esr + harness + contact + leakage + wire_joule` and
/// `wire_joule = wire_stored + radiated + convected + terminals`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct EnergySplit {
    /// Energy drawn from the ideal capacitance, `C (V0^2 - Vf^2) / 2`.
    pub drawn_j: f64,
    /// Dissipated in the capacitor's ESR.
    pub esr_j: f64,
    /// Dissipated in the common harness resistance.
    pub harness_j: f64,
    /// Dissipated in the wires' contact resistances.
    pub contact_j: f64,
    /// Dissipated in the capacitor's leakage resistance.
    pub leakage_j: f64,
    /// Joule heat in the wires.
    pub wire_joule_j: f64,
    /// Enthalpy gained by the wires (sensible + latent) at the end.
    pub wire_stored_j: f64,
    /// Radiated from the wire surfaces.
    pub radiated_j: f64,
    /// Convected to the air.
    pub convected_j: f64,
    /// Conducted into the screw terminals.
    pub terminals_j: f64,
}

impl EnergySplit {
    /// `drawn - (esr + harness + contact + leakage + wire_joule)`, J (zero up to round-off).
    pub fn circuit_residual_j(&self) -> f64 {
        self.drawn_j
            - (self.esr_j + self.harness_j + self.contact_j + self.leakage_j + self.wire_joule_j)
    }

    /// `wire_joule - (stored + radiated + convected + terminals)`, J (zero up to round-off).
    pub fn wire_residual_j(&self) -> f64 {
        self.wire_joule_j
            - (self.wire_stored_j + self.radiated_j + self.convected_j + self.terminals_j)
    }
}

/// Time histories of the transient, one entry per step (plus the final state).
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Traces {
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Voltage of the ideal capacitance, V.
    pub capacitor_voltage_v: Vec<f64>,
    /// Voltage at the capacitor's terminals (after the ESR drop) — what thesis Fig 2-14 shows, V.
    pub terminal_voltage_v: Vec<f64>,
    /// Current out of the capacitor into the load, A.
    pub current_a: Vec<f64>,
    /// Current through each wire, A (`[wire][sample]`).
    pub wire_current_a: Vec<Vec<f64>>,
    /// Hottest temperature in each wire, K (`[wire][sample]`).
    pub wire_peak_temperature_k: Vec<Vec<f64>>,
}

/// Stop when the capacitor's remaining energy `C V^2 / 2` is below this fraction of the least
/// energy any unreleased wire still needs to melt one cross-section (`m_cell (h_liquid - h_max)`
/// of its hottest cell). Below the full amount (fraction 1) no wire can melt any more: Joule heat
/// is the only source that raises the hottest cell's enthalpy, and all of it comes out of the
/// capacitor. The smaller fraction keeps the reported peak temperatures honest: what is left could
/// raise the hottest cell by at most 0.1 % of its enthalpy gap to melting.
pub const ENERGY_STOP_FRACTION: f64 = 1e-3;

/// Most cell updates (steps x cells per wire x wires) one [`release`] may take before it is an
/// error ([`FuseError::WorkLimit`]): a few seconds of work. The default lumped model needs a few
/// hundred to a few thousand; a fine 1-D model over a long time limit can need more.
pub const MAX_CELL_STEPS: u64 = 100_000_000;

/// Why the transient ended.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum FuseEnd {
    /// Every wire melted through.
    AllReleased,
    /// No current can flow any more (a series string opened at its first melt).
    CircuitOpen,
    /// The capacitor's remaining energy can no longer melt any unreleased wire
    /// ([`ENERGY_STOP_FRACTION`]).
    EnergyExhausted {
        /// Energy left in the capacitor, `C V^2 / 2`, J.
        remaining_j: f64,
        /// The least energy an unreleased wire still needs to melt one cross-section, J.
        needed_j: f64,
    },
    /// The time limit of [`SolverOptions::time_limit_s`] was reached.
    TimeLimit,
}

impl FuseEnd {
    /// Why the run ended, in words.
    pub fn text(&self) -> String {
        match self {
            FuseEnd::AllReleased => "every wire melted through".into(),
            FuseEnd::CircuitOpen => "the circuit opened (no current can flow)".into(),
            FuseEnd::EnergyExhausted { remaining_j, needed_j } => format!(
                "the capacitor's remaining energy ({remaining_j:.3e} J) cannot melt any wire any \
                 more (the closest needs {needed_j:.3e} J)"
            ),
            FuseEnd::TimeLimit => "the time limit was reached".into(),
        }
    }
}

/// Result of [`release`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FuseOutcome {
    /// Overall status.
    pub status: FuseStatus,
    /// Why the run ended (released, open circuit, energy exhausted, time limit).
    pub ended: FuseEnd,
    /// Per wire, in the order of [`Design::wires`].
    pub wires: Vec<WireOutcome>,
    /// Time at which the run ended (last release, open circuit, exhausted energy or time
    /// limit; [`FuseOutcome::ended`] says which), s.
    pub end_time_s: f64,
    /// Voltage of the ideal capacitance at the end (= terminal voltage once the circuit is
    /// open: the recovered voltage of thesis Fig 2-14), V.
    pub final_capacitor_voltage_v: f64,
    /// Largest current drawn from the capacitor, A.
    pub peak_current_a: f64,
    /// Lowest terminal voltage during the discharge (the ESR dip), V.
    pub min_terminal_voltage_v: f64,
    /// Energy books.
    pub energy: EnergySplit,
    /// Traces, if requested.
    pub traces: Option<Traces>,
    /// Number of time steps taken.
    pub steps: usize,
}

impl FuseOutcome {
    /// Time at which the last wire released, s — the stage release time — if all released.
    pub fn stage_release_time_s(&self) -> Option<f64> {
        if self.status != FuseStatus::AllReleased {
            return None;
        }
        self.wires.iter().filter_map(|w| w.release_time_s).reduce(f64::max)
    }

    /// Time between the first and the last wire release, s, if all released.
    pub fn release_skew_s(&self) -> Option<f64> {
        let last = self.stage_release_time_s()?;
        let first = self.wires.iter().filter_map(|w| w.release_time_s).reduce(f64::min)?;
        Some(last - first)
    }

    /// Highest temperature reached in any wire, K.
    pub fn peak_temperature_k(&self) -> f64 {
        self.wires.iter().map(|w| w.peak_temperature_k).fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Per-wire discretisation and state.
struct WireState {
    props: &'static MaterialProps,
    cells: usize,
    dx: f64,
    area: f64,
    perimeter: f64,
    diameter: f64,
    cell_mass: f64,
    contact: f64,
    h_liquid: f64,
    /// Specific enthalpy of each cell relative to ambient, J/kg.
    h: Vec<f64>,
    t: Vec<f64>,
    f: Vec<f64>,
    r_cell: Vec<f64>,
    /// Heat flow into each cell other than Joule heat, W (conduction + surface losses).
    q_other: Vec<f64>,
    rad: Vec<f64>,
    conv: Vec<f64>,
    q_term: f64,
    released: Option<(f64, usize)>,
    peak_t: f64,
    joule: f64,
    profile: Vec<(f64, f64)>,
}

impl WireState {
    fn resistance(&self) -> f64 {
        self.r_cell.iter().sum::<f64>()
    }

    fn update_state(&mut self, t_amb: f64) {
        for j in 0..self.cells {
            let (t, f) = self.props.state_from_enthalpy(t_amb, self.h[j]);
            self.t[j] = t;
            self.f[j] = f;
            self.r_cell[j] = self.props.resistivity_at(t, f) * self.dx / self.area;
            self.peak_t = self.peak_t.max(t);
        }
    }

    fn profile_now(&self) -> Vec<(f64, f64)> {
        (0..self.cells).map(|j| ((j as f64 + 0.5) * self.dx, self.t[j])).collect()
    }
}

/// When does each wire release? Runs the fusing transient of `design` with `options`.
///
/// Returns per-wire release times (or the normal "does not fuse within the limit" outcome with
/// the peak temperature), the energy books, and optionally traces. Deterministic: the same
/// inputs give bit-identical outputs.
pub fn release(design: &Design, options: &SolverOptions) -> Result<FuseOutcome, FuseError> {
    design.validate()?;
    options.validate()?;
    let t_amb = design.ambient_temperature_k;
    let cap = design.capacitor;
    let c_f = cap.capacitance_f;
    let g_leak = cap.leakage_resistance_ohm.map_or(0.0, |r| 1.0 / r);
    let (cells, fv) = match options.model {
        ThermalModel::Lumped => (1, false),
        ThermalModel::FiniteVolume { cells } => (cells, true),
    };
    let sinks = fv && options.terminal_heat_sinks;

    let mut wires: Vec<WireState> = design
        .wires
        .iter()
        .map(|w| {
            let props = w.material.props();
            let area = w.area_m2();
            let dx = w.length_m / cells as f64;
            let mut s = WireState {
                props,
                cells,
                dx,
                area,
                perimeter: std::f64::consts::PI * w.diameter_m,
                diameter: w.diameter_m,
                cell_mass: props.density_kg_m3 * area * dx,
                contact: w.contact_resistance_ohm,
                h_liquid: props.enthalpy_to_liquid(t_amb),
                h: vec![0.0; cells],
                t: vec![t_amb; cells],
                f: vec![0.0; cells],
                r_cell: vec![0.0; cells],
                q_other: vec![0.0; cells],
                rad: vec![0.0; cells],
                conv: vec![0.0; cells],
                q_term: 0.0,
                released: None,
                peak_t: t_amb,
                joule: 0.0,
                profile: Vec::new(),
            };
            s.update_state(t_amb);
            s
        })
        .collect();
    let n = wires.len();

    let mut traces = options.record_traces.then(|| Traces {
        wire_current_a: vec![Vec::new(); n],
        wire_peak_temperature_k: vec![Vec::new(); n],
        ..Traces::default()
    });

    let mut e = EnergySplit::default();
    let mut v = cap.initial_voltage_v;
    let mut time = 0.0;
    let mut steps = 0usize;
    let mut peak_current: f64 = 0.0;
    let mut min_terminal = v;
    let mut branch_r = vec![0.0; n];
    let cell_updates_per_step = (cells * n) as u64;
    let ended;

    loop {
        // Network at the start of the step: branch resistances (INFINITY = open).
        let string_open =
            design.topology == Topology::Series && wires.iter().any(|w| w.released.is_some());
        for (k, w) in wires.iter().enumerate() {
            branch_r[k] =
                if w.released.is_some() { f64::INFINITY } else { w.resistance() + w.contact };
        }
        // Conductance of the wire network (between harness and return).
        let g_net = match design.topology {
            Topology::Series => {
                if string_open {
                    0.0
                } else {
                    1.0 / branch_r.iter().sum::<f64>()
                }
            }
            Topology::Parallel => branch_r.iter().map(|r| 1.0 / r).sum::<f64>(),
        };
        let closed = g_net > 0.0;
        let r_ext = if closed {
            cap.esr_ohm + design.harness_resistance_ohm + 1.0 / g_net
        } else {
            f64::INFINITY
        };
        let g_ext = if closed { 1.0 / r_ext } else { 0.0 };
        let g_eq = g_ext + g_leak;

        // Instantaneous values for traces and extremes.
        let i_now = v * g_ext;
        peak_current = peak_current.max(i_now);
        let v_term = v - i_now * cap.esr_ohm;
        min_terminal = min_terminal.min(v_term);
        if let Some(tr) = traces.as_mut() {
            tr.time_s.push(time);
            tr.capacitor_voltage_v.push(v);
            tr.terminal_voltage_v.push(v_term);
            tr.current_a.push(i_now);
            let i_branch = branch_currents(design.topology, &branch_r, g_net, i_now);
            for (k, w) in wires.iter().enumerate() {
                tr.wire_current_a[k].push(i_branch(k));
                tr.wire_peak_temperature_k[k].push(w.t.iter().copied().fold(t_amb, f64::max));
            }
        }

        let all_released = wires.iter().all(|w| w.released.is_some());
        if all_released {
            ended = FuseEnd::AllReleased;
            break;
        }
        if !closed {
            ended = FuseEnd::CircuitOpen;
            break;
        }
        if time >= options.time_limit_s {
            ended = FuseEnd::TimeLimit;
            break;
        }
        // No wire can melt any more: stop instead of stepping the drained discharge.
        let remaining_j = 0.5 * c_f * v * v;
        let needed_j = wires
            .iter()
            .filter(|w| w.released.is_none())
            .map(|w| {
                let h_max = w.h.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                w.cell_mass * (w.h_liquid - h_max).max(0.0)
            })
            .fold(f64::INFINITY, f64::min);
        if remaining_j < ENERGY_STOP_FRACTION * needed_j {
            ended = FuseEnd::EnergyExhausted { remaining_j, needed_j };
            break;
        }
        if (steps as u64).saturating_mul(cell_updates_per_step) > MAX_CELL_STEPS {
            return Err(FuseError::WorkLimit {
                steps,
                cell_updates: MAX_CELL_STEPS,
                time_s: time,
                time_limit_s: options.time_limit_s,
            });
        }

        // Non-Joule heat flows at the start of the step, and the step limit they imply.
        let mut dt_max = options.time_limit_s - time;
        dt_max = dt_max.min(options.max_voltage_step_fraction * c_f / g_eq);
        for w in wires.iter_mut() {
            surface_and_conduction(w, design.environment, options, sinks, t_amb);
            let k_scale = if sinks || (fv && w.cells > 1) {
                // Explicit conduction stability: dt < m c / sum(conductances).
                let kmax =
                    w.props.thermal_conductivity.points.iter().map(|p| p.1).fold(0.0, f64::max);
                let cmin =
                    w.props.specific_heat.points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
                0.45 * w.cell_mass * cmin / (4.0 * kmax * w.area / w.dx)
            } else {
                f64::INFINITY
            };
            dt_max = dt_max.min(k_scale);
        }
        // Joule heating estimate at V_n for the accuracy limit.
        let i_est = v * g_ext;
        let ib = branch_currents(design.topology, &branch_r, g_net, i_est);
        for (k, w) in wires.iter().enumerate() {
            if w.released.is_some() {
                continue;
            }
            let i = ib(k);
            for j in 0..w.cells {
                let p = i * i * w.r_cell[j] + w.q_other[j];
                let rate = p.abs() / w.cell_mass; // J/(kg s)
                if rate <= 0.0 {
                    continue;
                }
                let limit = if w.f[j] > 0.0 && w.f[j] < 1.0 {
                    options.max_melt_fraction_step * w.props.latent_heat_j_kg
                } else {
                    options.max_temperature_step_k * w.props.specific_heat.eval(w.t[j])
                };
                dt_max = dt_max.min(limit / rate);
            }
        }
        let mut dt = dt_max.max(1e-12);

        // Advance; shorten the step so that the first cell to become fully molten ends it.
        let mut melt_event: Option<(usize, usize)> = None;
        for _ in 0..6 {
            let v_mid = v / (1.0 + 0.5 * dt * g_eq / c_f);
            let i_load = v_mid * g_ext;
            let ib = branch_currents(design.topology, &branch_r, g_net, i_load);
            let mut first: Option<(f64, usize, usize)> = None;
            for (k, w) in wires.iter().enumerate() {
                if w.released.is_some() {
                    continue;
                }
                let i = ib(k);
                for j in 0..w.cells {
                    let p = i * i * w.r_cell[j] + w.q_other[j];
                    let h_new = w.h[j] + dt * p / w.cell_mass;
                    if h_new >= w.h_liquid && p > 0.0 {
                        let dt_hit = (w.h_liquid - w.h[j]) * w.cell_mass / p;
                        if first.is_none_or(|(d, _, _)| dt_hit < d) {
                            first = Some((dt_hit, k, j));
                        }
                    }
                }
            }
            match first {
                Some((dt_hit, k, j)) if dt_hit < dt * (1.0 - 1e-12) => {
                    dt = dt_hit.max(1e-15);
                    melt_event = Some((k, j));
                }
                Some((_, k, j)) => {
                    melt_event = Some((k, j));
                    break;
                }
                None => {
                    melt_event = None;
                    break;
                }
            }
        }

        // Commit the step with the final dt.
        let v_mid = v / (1.0 + 0.5 * dt * g_eq / c_f);
        let v_new = 2.0 * v_mid - v;
        let i_load = v_mid * g_ext;
        let ib = branch_currents(design.topology, &branch_r, g_net, i_load);
        e.drawn_j += 0.5 * c_f * (v * v - v_new * v_new);
        e.esr_j += dt * i_load * i_load * cap.esr_ohm;
        e.harness_j += dt * i_load * i_load * design.harness_resistance_ohm;
        e.leakage_j += dt * v_mid * v_mid * g_leak;
        for (k, w) in wires.iter_mut().enumerate() {
            if w.released.is_some() {
                continue;
            }
            let i = ib(k);
            e.contact_j += dt * i * i * w.contact;
            for j in 0..w.cells {
                let pj = i * i * w.r_cell[j];
                w.joule += dt * pj;
                e.wire_joule_j += dt * pj;
                e.radiated_j += dt * w.rad[j];
                e.convected_j += dt * w.conv[j];
                w.h[j] += dt * (pj + w.q_other[j]) / w.cell_mass;
            }
            e.terminals_j += dt * w.q_term;
        }
        v = v_new;
        time += dt;
        steps += 1;
        for w in wires.iter_mut() {
            if w.released.is_none() {
                w.update_state(t_amb);
            }
        }
        // Release: the event cell, and any other cell that reached full melt in this step.
        for (k, w) in wires.iter_mut().enumerate() {
            if w.released.is_some() {
                continue;
            }
            let hit = (0..w.cells)
                .filter(|&j| w.h[j] >= w.h_liquid * (1.0 - 1e-9))
                .max_by(|&a, &b| w.h[a].total_cmp(&w.h[b]))
                .or(match melt_event {
                    Some((kk, j)) if kk == k => Some(j),
                    _ => None,
                });
            if let Some(j) = hit {
                w.released = Some((time, j));
                w.profile = w.profile_now();
            }
        }
    }

    for w in wires.iter() {
        e.wire_stored_j += w.h.iter().map(|h| h * w.cell_mass).sum::<f64>();
    }
    let outcomes: Vec<WireOutcome> = wires
        .iter()
        .map(|w| WireOutcome {
            release_time_s: w.released.map(|r| r.0),
            melt_position_m: w.released.map(|(_, j)| (j as f64 + 0.5) * w.dx),
            peak_temperature_k: w.peak_t,
            joule_heat_j: w.joule,
            profile: if w.released.is_some() { w.profile.clone() } else { w.profile_now() },
        })
        .collect();
    let released = outcomes.iter().filter(|w| w.release_time_s.is_some()).count();
    let status = if released == n {
        FuseStatus::AllReleased
    } else if released > 0 {
        FuseStatus::PartiallyReleased
    } else {
        FuseStatus::NotFused
    };
    Ok(FuseOutcome {
        status,
        ended,
        wires: outcomes,
        end_time_s: time,
        final_capacitor_voltage_v: v,
        peak_current_a: peak_current,
        min_terminal_voltage_v: min_terminal,
        energy: e,
        traces,
        steps,
    })
}

/// Current through each branch given the total load current `i_load`.
fn branch_currents(
    topology: Topology,
    branch_r: &[f64],
    g_net: f64,
    i_load: f64,
) -> impl Fn(usize) -> f64 + '_ {
    move |k| {
        if !branch_r[k].is_finite() || g_net <= 0.0 {
            return 0.0;
        }
        match topology {
            Topology::Series => i_load,
            Topology::Parallel => i_load / g_net / branch_r[k],
        }
    }
}

/// Surface losses and conduction between cells and into the terminals, W, at the current state.
fn surface_and_conduction(
    w: &mut WireState,
    env: Environment,
    options: &SolverOptions,
    sinks: bool,
    t_amb: f64,
) {
    let n = w.cells;
    for j in 0..n {
        let (rad, conv) = if options.surface_losses {
            let a_s = w.perimeter * w.dx;
            let rad = a_s * radiation_flux(w.props.emissivity, w.t[j], t_amb);
            let conv = match env {
                Environment::Vacuum => 0.0,
                Environment::Air => {
                    a_s * natural_convection_coefficient(w.diameter, w.t[j], t_amb)
                        * (w.t[j] - t_amb)
                }
            };
            (rad, conv)
        } else {
            (0.0, 0.0)
        };
        w.rad[j] = rad;
        w.conv[j] = conv;
        w.q_other[j] = -(rad + conv);
    }
    w.q_term = 0.0;
    if n > 1 {
        for j in 0..n - 1 {
            let k = 0.5
                * (w.props.thermal_conductivity.eval(w.t[j])
                    + w.props.thermal_conductivity.eval(w.t[j + 1]));
            let q = k * w.area * (w.t[j] - w.t[j + 1]) / w.dx;
            w.q_other[j] -= q;
            w.q_other[j + 1] += q;
        }
    }
    if sinks {
        // A single cell touches both terminals, so it is visited once per end.
        for j in [0, n - 1] {
            let k = w.props.thermal_conductivity.eval(w.t[j]);
            let q = k * w.area * (w.t[j] - t_amb) / (0.5 * w.dx);
            w.q_other[j] -= q;
            w.q_term += q;
        }
    }
}
