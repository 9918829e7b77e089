//! One resolved design: the scenario turned into SI values once, with every open quantity decided
//! by its documented rule, so that every analysis, the report and the FMU parameters see the same
//! numbers (ARCHITECTURE.md, "one design").
//!
//! The rules, each applied here and nowhere else:
//! - **Thrust.** The thruster fires at the operating thrust `F_op = F throttle`; the duty cycle is
//!   modelled as reduced continuous thrust (margins paper, section 3), so the mission sees the
//!   average thrust `F_avg = F_op d` and the mass flow `F_avg / c`. A stage's lifetime `L` counts
//!   operating hours: on the mission clock it lasts `L / d`. Its impulse `F_op L` and the fuel it
//!   burns `F_op L / c` do not depend on `d`. The time-domain model (and the FMU) apply the same
//!   rule: its `thruster.thrust` parameter is `F_op`, its `throttle` input starts at 1.
//! - **Fuel per stage.** As given, or `F_op L / c`, what one lifetime burns (paper section II).
//! - **Stage count.** As given, or `"auto"`: the fewest stages whose exact Delta-V (rocket
//!   equation per stage with the loaded fuel, [`staging::exact::stages_required`]) reaches the
//!   mission target.
//! - **Stage height.** As given, or `"auto"`: thesis eq 3.41 with the published iEPS component
//!   heights and this stage's fuel column.
//! - **Mission Delta-V.** As given, or for an escape target paper eq 26 with the stack's initial
//!   acceleration `F_avg / m0` and the pointing law's converged S (paper Table 2).

use crate::error::DesignError;
use crate::scenario::{self as sc, OrAuto, Override, Problem, Scenario, ScenarioError};
use mechanism::{BoxBody, InterfaceSpec, StackDesign};
use serde::Serialize;
use serde_with::{As, DisplayFromStr};
use staging::analytic::{self, G0, StageStack};
use staging::constants::HOUR;
use staging::sizing::{CUBESAT_UNIT_M3, Envelope, StageHardware};

/// An FMU parameter value as FMI 2.0 types it (enumerations as their item index).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum FmuValue {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer or an Enumeration item (1-based).
    Integer(i64),
    /// fmi2Boolean.
    Boolean(bool),
}

/// How a quantity the scenario could leave open got its value.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Rule {
    /// Given in the scenario.
    Given,
    /// Computed by the named rule (equation and assumption).
    Computed(String),
}

impl Rule {
    /// Short text for tables: `given` or the rule.
    pub fn text(&self) -> &str {
        match self {
            Rule::Given => "given",
            Rule::Computed(why) => why,
        }
    }
}

/// The spacecraft carrying the stack.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spacecraft {
    /// Wet mass at the start, stack included, kg.
    pub initial_mass_kg: f64,
    /// Volume of the form factor, m^3.
    pub volume_m3: f64,
    /// Volume of the form factor, CubeSat units (1 U = 1e-3 m^3).
    pub volume_u: f64,
}

/// The thrusters and the one effective-thrust rule (module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Propulsion {
    /// Thrust at full throttle, N.
    pub full_thrust_n: f64,
    /// Commanded throttle, (0, 1].
    pub throttle: f64,
    /// Fraction of time thrusting, (0, 1].
    pub duty_cycle: f64,
    /// Thrust while firing, `F throttle`, N.
    pub operating_thrust_n: f64,
    /// Thrust averaged over the duty cycle, `F throttle d`, N: what the mission sees.
    pub average_thrust_n: f64,
    /// Specific impulse, s.
    pub specific_impulse_s: f64,
    /// Exhaust velocity `c = Isp g0`, m/s (paper eq 4).
    pub exhaust_velocity_m_s: f64,
    /// Jet power over the thrusters' input power, (0, 1].
    pub thruster_efficiency: f64,
    /// Thruster input power over the PPU's bus draw, (0, 1].
    pub ppu_efficiency: f64,
    /// Bus power the thrusters draw at the average thrust, `F throttle d c / (2 eta_t eta_ppu)`,
    /// W: what `power.available` must cover for the thrust to be met.
    pub bus_power_w: f64,
}

/// The stack of identical stages, as the scenario gives it (or as its rules size it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stack {
    /// Number of stages.
    pub count: u32,
    /// How the count was decided.
    pub count_rule: Rule,
    /// Dry mass of one stage, kg.
    pub dry_mass_kg: f64,
    /// Fuel loaded in one stage, kg.
    pub fuel_mass_kg: f64,
    /// How the fuel was decided.
    pub fuel_rule: Rule,
    /// Wet mass of one stage, kg.
    pub stage_wet_mass_kg: f64,
    /// Wet mass of the whole stack, kg.
    pub wet_mass_kg: f64,
    /// Spacecraft mass without the stack (bus and payload), kg.
    pub bus_mass_kg: f64,
    /// Mean lifetime of a stage in operating time, s.
    pub lifetime_s: f64,
    /// Standard deviation of the lifetime, s.
    pub lifetime_sigma_s: f64,
    /// Side of the square stage footprint, m.
    pub base_side_m: f64,
    /// Height of one stage, m.
    pub stage_height_m: f64,
    /// How the height was decided.
    pub height_rule: Rule,
}

/// What the stack must deliver.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mission {
    /// Escape or a given Delta-V.
    pub target: sc::Target,
    /// The mission Delta-V every analysis judges against, m/s.
    pub delta_v_target_m_s: f64,
    /// How it was decided.
    pub delta_v_rule: Rule,
    /// Lifetime-spread sigmas the design must cover (paper eq 16).
    pub success_sigmas: f64,
}

/// The release circuit of one stage: ultracapacitor, harness and fuse wires.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Release {
    /// Capacitance, F.
    pub capacitance_f: f64,
    /// Equivalent series resistance, Ohm.
    pub esr_ohm: f64,
    /// Voltage at the start of fusing, V.
    pub charge_voltage_v: f64,
    /// Bus power while charging, W.
    pub charge_power_w: f64,
    /// Rated voltage of the capacitor, V.
    pub capacitor_rated_voltage_v: f64,
    /// Rated pulse current of the capacitor, A; `None`: the datasheet convention at the fusing
    /// pulse ([`thermal_fuse::capacitor::pulse_current_rating_a`]), known once the transient ran.
    pub capacitor_pulse_current_a: Option<f64>,
    /// Mass of the capacitor, kg (counted once: one capacitor fires every stage through the
    /// routing switch, thesis 2.1).
    pub capacitor_mass_kg: f64,
    /// How the mass was decided.
    pub capacitor_mass_rule: Rule,
    /// Volume of the capacitor, m^3.
    pub capacitor_volume_m3: f64,
    /// How the volume was decided.
    pub capacitor_volume_rule: Rule,
    /// Lead and contact resistance in series with the wires, Ohm.
    pub harness_resistance_ohm: f64,
    /// Wire material.
    #[serde(with = "As::<DisplayFromStr>")]
    pub wire_material: thermal_fuse::Material,
    /// Wire diameter, m.
    pub wire_diameter_m: f64,
    /// Free wire length between the terminals, m.
    pub wire_length_m: f64,
    /// Wires (fuse-wire mechanisms) per stage interface.
    pub wires_per_stage: u32,
    /// How one stage's wires sit on the capacitor.
    #[serde(with = "As::<DisplayFromStr>")]
    pub wire_topology: thermal_fuse::Topology,
}

/// The ejection springs of one interface and the routing switch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Springs {
    /// Springs per interface.
    pub per_interface: u32,
    /// Rate of one spring, N/m.
    pub stiffness_n_per_m: f64,
    /// Uncompressed length, m.
    pub free_length_m: f64,
    /// Compression while the stage is held, m.
    pub preload_compression_m: f64,
    /// Separation at which the routing switch hands control to the next stage, m.
    pub switch_travel_m: f64,
}

/// The central body and the initial circular orbit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Orbit {
    /// Whether the time-domain model propagates the orbit.
    pub enabled: bool,
    /// Gravitational parameter, m^3/s^2.
    pub mu_m3_s2: f64,
    /// Radius of the initial circular orbit, m.
    pub initial_radius_m: f64,
    /// Thrust pointing law.
    pub pointing: staging::trajectory::PointingLaw,
}

/// The limits the review judges against, SI (angles per second in deg/s, as specified).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Requirements {
    /// Minimum first natural frequency, Hz.
    pub first_mode_hz: f64,
    /// Resonant amplification for Miles' equation.
    pub q_factor: f64,
    /// Maximum tip-off rate of an ejected stage, deg/s.
    pub tip_off_deg_s: f64,
    /// Minimum relative separation velocity, m/s.
    pub min_separation_velocity_m_s: f64,
    /// Minimum stage-bus clearance while separating, m.
    pub min_clearance_m: f64,
    /// Required probability of reaching the mission Delta-V.
    pub success_probability: f64,
    /// Largest charge voltage as a fraction of the capacitor's rated voltage.
    pub capacitor_voltage_derating: f64,
    /// Ground-handling acceleration along the stack axis, g.
    pub handling_load_g: f64,
}

/// One-sigma hardware tolerances, SI (scenario `[tolerances]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerances {
    /// Spring rate, relative (0.05 = 5 %), per spring.
    pub spring_rate_rel_sigma: f64,
    /// Spring free length, m, per spring.
    pub spring_free_length_sigma_m: f64,
    /// Stage CG offset in x and in y, m.
    pub cg_offset_sigma_m: f64,
    /// Fuse-wire diameter and contact resistance, per wire.
    pub wire: thermal_fuse::Tolerances,
}

/// The resolved design every analysis takes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Design {
    /// The spacecraft.
    pub(crate) spacecraft: Spacecraft,
    /// The thrusters and the effective-thrust rule.
    pub(crate) propulsion: Propulsion,
    /// The stack.
    pub(crate) stack: Stack,
    /// The mission target.
    pub(crate) mission: Mission,
    /// When a stage is released.
    pub(crate) policy: staging::model::Policy,
    /// The release circuit.
    pub(crate) release: Release,
    /// Ejection springs and routing switch.
    pub(crate) springs: Springs,
    /// The orbit.
    pub(crate) orbit: Orbit,
    /// The limits.
    pub(crate) requirements: Requirements,
    /// The hardware's tolerances.
    pub(crate) tolerances: Tolerances,
    /// The validated scenario this design was resolved from (kept so that a variant is made by
    /// resolving again, [`Design::with_overrides`], never by editing resolved fields).
    #[serde(skip)]
    scenario: Scenario,
}

impl Design {
    /// The spacecraft.
    pub fn spacecraft(&self) -> &Spacecraft {
        &self.spacecraft
    }

    /// The thrusters and the effective-thrust rule.
    pub fn propulsion(&self) -> &Propulsion {
        &self.propulsion
    }

    /// The stack.
    pub fn stack(&self) -> &Stack {
        &self.stack
    }

    /// The mission target.
    pub fn mission(&self) -> &Mission {
        &self.mission
    }

    /// When a stage is released.
    pub fn policy(&self) -> &staging::model::Policy {
        &self.policy
    }

    /// The release circuit.
    pub fn release(&self) -> &Release {
        &self.release
    }

    /// Ejection springs and routing switch.
    pub fn springs(&self) -> &Springs {
        &self.springs
    }

    /// The orbit.
    pub fn orbit(&self) -> &Orbit {
        &self.orbit
    }

    /// The limits.
    pub fn requirements(&self) -> &Requirements {
        &self.requirements
    }

    /// The hardware's tolerances.
    pub fn tolerances(&self) -> &Tolerances {
        &self.tolerances
    }

    /// Resolves a validated scenario once (module docs list the rules).
    ///
    /// # Errors
    /// [`DesignError::Invalid`] naming each problem that needs several fields together (the
    /// stack heavier than the spacecraft, a target the stage design cannot reach with `"auto"`
    /// stages); [`DesignError::Analytic`] when a closed form rejects the values.
    pub fn resolve(s: &Scenario) -> Result<Design, DesignError> {
        let th = &s.thruster;
        let full = th.thrust_mn * 1e-3;
        let operating = full * th.throttle;
        let c = th.specific_impulse_s * G0;
        let propulsion = Propulsion {
            full_thrust_n: full,
            throttle: th.throttle,
            duty_cycle: th.duty_cycle,
            operating_thrust_n: operating,
            average_thrust_n: operating * th.duty_cycle,
            specific_impulse_s: th.specific_impulse_s,
            exhaust_velocity_m_s: c,
            thruster_efficiency: th.efficiency,
            ppu_efficiency: th.ppu_efficiency,
            bus_power_w: operating * th.duty_cycle * c / (2.0 * th.efficiency * th.ppu_efficiency),
        };
        let st = &s.stages;
        let lifetime_s = st.lifetime_h * HOUR;
        let (fuel, fuel_rule) = match st.fuel_mass_kg {
            Some(f) => (f, Rule::Given),
            None => (
                operating * lifetime_s / c,
                Rule::Computed(
                    "F throttle L / c: what one lifetime burns (paper section II)".into(),
                ),
            ),
        };
        let m0 = s.spacecraft.initial_mass_kg;
        let mut stack = Stack {
            count: 0,
            count_rule: Rule::Given,
            dry_mass_kg: st.dry_mass_kg,
            fuel_mass_kg: fuel,
            fuel_rule,
            stage_wet_mass_kg: st.dry_mass_kg + fuel,
            wet_mass_kg: 0.0,
            bus_mass_kg: 0.0,
            lifetime_s,
            lifetime_sigma_s: st.lifetime_sigma_h * HOUR,
            base_side_m: st.base_side_mm * 1e-3,
            stage_height_m: 0.0,
            height_rule: Rule::Given,
        };
        let orbit = Orbit {
            enabled: s.orbit.enabled,
            mu_m3_s2: s.orbit.mu_m3_s2,
            initial_radius_m: s.orbit.initial_radius_km * 1e3,
            pointing: s.orbit.pointing,
        };
        let mut design = Design {
            spacecraft: Spacecraft {
                initial_mass_kg: m0,
                volume_m3: s.spacecraft.volume_u * CUBESAT_UNIT_M3,
                volume_u: s.spacecraft.volume_u,
            },
            propulsion,
            stack: stack.clone(),
            mission: Mission {
                target: s.mission.target,
                delta_v_target_m_s: 0.0,
                delta_v_rule: Rule::Given,
                success_sigmas: s.mission.success_sigmas,
            },
            policy: s.staging.policy,
            release: Release {
                capacitance_f: s.staging.capacitance_f,
                esr_ohm: s.staging.esr_ohm,
                charge_voltage_v: s.staging.charge_voltage_v,
                charge_power_w: s.staging.charge_power_w,
                capacitor_rated_voltage_v: s.staging.capacitor_rated_voltage_v,
                capacitor_pulse_current_a: match s.staging.capacitor_pulse_current_a {
                    OrAuto::Value(i) => Some(i),
                    OrAuto::Auto => None,
                },
                capacitor_mass_kg: 0.0,
                capacitor_mass_rule: Rule::Given,
                capacitor_volume_m3: 0.0,
                capacitor_volume_rule: Rule::Given,
                harness_resistance_ohm: s.staging.harness_resistance_ohm,
                wire_material: s.staging.wire_material,
                wire_diameter_m: s.staging.wire_diameter_mm * 1e-3,
                wire_length_m: s.staging.wire_length_mm * 1e-3,
                wires_per_stage: s.staging.mechanisms_per_stage,
                wire_topology: s.staging.wire_topology,
            },
            springs: Springs {
                per_interface: s.springs.per_interface,
                stiffness_n_per_m: s.springs.stiffness_n_per_m,
                free_length_m: s.springs.free_length_mm * 1e-3,
                preload_compression_m: s.springs.preload_compression_mm * 1e-3,
                switch_travel_m: s.routing_switch.plunger_travel_mm * 1e-3,
            },
            orbit,
            requirements: Requirements {
                first_mode_hz: s.requirements.first_mode_hz,
                q_factor: s.requirements.q_factor,
                tip_off_deg_s: s.requirements.tip_off_deg_s,
                min_separation_velocity_m_s: s.requirements.min_separation_velocity_m_s,
                min_clearance_m: s.requirements.min_clearance_mm * 1e-3,
                success_probability: s.requirements.success_probability,
                capacitor_voltage_derating: s.requirements.capacitor_voltage_derating,
                handling_load_g: s.requirements.handling_load_g,
            },
            tolerances: Tolerances {
                spring_rate_rel_sigma: s.tolerances.spring_rate_sigma_pct / 100.0,
                spring_free_length_sigma_m: s.tolerances.spring_free_length_sigma_mm * 1e-3,
                cg_offset_sigma_m: s.tolerances.cg_offset_sigma_mm * 1e-3,
                wire: thermal_fuse::Tolerances {
                    diameter_sigma_m: s.tolerances.wire_diameter_sigma_um * 1e-6,
                    contact_resistance_sigma_ohm: s.tolerances.contact_resistance_sigma_mohm * 1e-3,
                },
            },
            scenario: s.clone(),
        };
        let (cap, rated) = (s.staging.capacitance_f, s.staging.capacitor_rated_voltage_v);
        let family = format!(
            "auto: the ultracapacitor family ({} Wh/kg at the rated voltage, {} g/cm^3)",
            thermal_fuse::capacitor::SPECIFIC_ENERGY_J_PER_KG / staging::constants::J_PER_WH,
            thermal_fuse::capacitor::PACKAGED_DENSITY_KG_M3 / 1000.0
        );
        let r = &mut design.release;
        (r.capacitor_mass_kg, r.capacitor_mass_rule) = match s.staging.capacitor_mass_kg {
            OrAuto::Value(m) => (m, Rule::Given),
            OrAuto::Auto => (
                thermal_fuse::capacitor::family_mass_kg(cap, rated),
                Rule::Computed(family.clone()),
            ),
        };
        (r.capacitor_volume_m3, r.capacitor_volume_rule) = match s.staging.capacitor_volume_cm3 {
            OrAuto::Value(v) => (v * 1e-6, Rule::Given),
            OrAuto::Auto => {
                (thermal_fuse::capacitor::family_volume_m3(cap, rated), Rule::Computed(family))
            }
        };

        // The mission Delta-V: escape needs only the initial acceleration, not the count.
        let (dv, dv_rule) = match s.mission.target {
            sc::Target::DeltaV => (s.mission.delta_v_m_s, Rule::Given),
            sc::Target::Escape => {
                let probe = design.stage_stack_with(1);
                let scale = design.pointing().scale_factor();
                let dv = analytic::stack_escape_delta_v(
                    &probe,
                    design.orbit.mu_m3_s2,
                    design.orbit.initial_radius_m,
                    scale,
                )?;
                (
                    dv,
                    Rule::Computed(format!(
                        "escape: paper eq 26 with a_p = F_avg / m0 and S = {scale} ({} pointing, paper Table 2)",
                        design.pointing().id()
                    )),
                )
            }
        };
        design.mission.delta_v_target_m_s = dv;
        design.mission.delta_v_rule = dv_rule;

        (stack.stage_height_m, stack.height_rule) = match st.height_mm {
            OrAuto::Value(h) => (h * 1e-3, Rule::Given),
            OrAuto::Auto => (
                StageHardware::ieps().stage_height_m(fuel),
                Rule::Computed(
                    "auto: thesis eq 3.41, iEPS component heights and this fuel column".into(),
                ),
            ),
        };
        stack.count = match st.count {
            OrAuto::Value(n) => n,
            OrAuto::Auto => {
                design.stack = stack.clone();
                let n = design.count_for_success()?;
                stack.count_rule = Rule::Computed(format!(
                    "auto: fewest stages that fit and reach {dv:.1} m/s with probability >= {} \
                     (exact law of the loaded stages)",
                    design.requirements.success_probability
                ));
                n
            }
        };
        stack.wet_mass_kg = f64::from(stack.count) * stack.stage_wet_mass_kg;
        stack.bus_mass_kg = m0 - stack.wet_mass_kg;
        if stack.bus_mass_kg <= 0.0 {
            return Err(DesignError::Invalid(vec![Problem {
                key: "spacecraft.initial_mass_kg".into(),
                value: m0.to_string(),
                accepted: format!(
                    "must exceed the wet mass of the stages {:.4} kg ({} stages x ({} kg dry + {:.4} kg \
                     fuel)); lower stages.count or the stage mass",
                    stack.wet_mass_kg, stack.count, stack.dry_mass_kg, stack.fuel_mass_kg
                ),
            }]));
        }
        design.stack = stack;
        limits::check(&design)?;
        Ok(design)
    }

    /// `stages.count = "auto"`: the fewest stages whose exact success probability reaches the
    /// requirement and whose stack (stages, PPU and release capacitor) fits the spacecraft's mass
    /// and volume; when none does, the problem says how close the best count comes and what
    /// binds. `self.stack` holds everything but the count.
    fn count_for_success(&mut self) -> Result<u32, DesignError> {
        let m0 = self.spacecraft.initial_mass_kg;
        let need = self.requirements.success_probability;
        let dv = self.mission.delta_v_target_m_s;
        let (hw, env) = (self.hardware(), self.envelope());
        let mut best: Option<(u32, f64)> = None;
        let mut why_stop = String::new();
        for n in 1..=sc::MAX_STAGES {
            let fit = staging::sizing::size_stack_with_height(
                &self.stage_stack_with(n),
                &hw,
                &env,
                self.stack.stage_height_m,
            );
            match fit {
                Ok(sz) if sz.fits() => {}
                Ok(sz) => {
                    why_stop = if sz.payload_mass_kg < 0.0 {
                        format!(
                            "{n} stages are {:.3} kg over the spacecraft mass",
                            -sz.payload_mass_kg
                        )
                    } else {
                        format!(
                            "{n} stages are {:.3} U over the spacecraft volume",
                            -sz.payload_volume_u()
                        )
                    };
                    break;
                }
                Err(e) => {
                    why_stop = format!("{n} stages cannot be sized: {e}");
                    break;
                }
            }
            self.stack.count = n;
            let p = crate::analysis::success::probability_at_start(&self.model_parameters());
            if p >= need {
                return Ok(n);
            }
            // More stages only add Delta-V: the last count that fits comes closest.
            best = Some((n, p));
            if n == sc::MAX_STAGES {
                why_stop = format!("the scenario's limit of {} stages binds", sc::MAX_STAGES);
            }
        }
        let best = best.map_or("no stage fits at all".to_string(), |(n, p)| {
            let at_mean = staging::exact::delta_v(
                &self.stage_stack_with(n),
                staging::exact::FuelModel::Loaded,
            )
            .map_or(String::new(), |v| format!(" ({v:.1} m/s at mean lifetimes)"));
            format!("the most that fit, {n}, reach it with probability {p:.6}{at_mean}")
        });
        Err(DesignError::Invalid(vec![Problem {
            key: "stages.count".into(),
            value: "\"auto\"".into(),
            accepted: format!(
                "no stage count that fits the {m0} kg, {} U spacecraft reaches the mission \
                 Delta-V {dv:.1} m/s with probability >= {need}: {best}; {why_stop}. Raise \
                 thrust x lifetime, lower the lifetime spread or the target, or give more mass \
                 or volume",
                self.spacecraft.volume_u
            ),
        }]))
    }

    /// The validated scenario this design was resolved from.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The design resolved again from its scenario with `overrides` applied in order (the
    /// `--set` syntax): the one way to a variant, so every derived value follows the change.
    ///
    /// # Errors
    /// [`DesignError::Invalid`] naming each override the scenario format refuses or each value
    /// out of range; the errors of [`Design::resolve`].
    pub fn with_overrides(&self, overrides: &[Override]) -> Result<Design, DesignError> {
        if overrides.is_empty() {
            return Ok(self.clone());
        }
        let s = Scenario::parse(&self.scenario.to_toml(), overrides).map_err(|e| match e {
            ScenarioError::Invalid(problems) => DesignError::Invalid(problems),
            ScenarioError::Parse(msg) => DesignError::Invalid(vec![Problem {
                key: overrides.iter().map(ToString::to_string).collect::<Vec<_>>().join(" "),
                value: "(override)".into(),
                accepted: msg,
            }]),
        })?;
        Design::resolve(&s)
    }

    /// The embedded default scenario, resolved.
    pub fn default_design() -> Design {
        Design::resolve(&Scenario::default_scenario())
            .expect("the embedded default scenario resolves (tested)")
    }

    /// The stack as the analytical framework sees it, on the mission clock: average thrust
    /// `F_avg`, lifetime `L / d` and its sigma `sigma_L / d` (so the impulse `F_op L` is kept),
    /// the loaded fuel. Every closed form, exact reference and Monte Carlo takes this.
    pub fn stage_stack(&self) -> StageStack {
        self.stage_stack_with(self.stack.count)
    }

    /// [`Design::stage_stack`] with another stage count (for sweeps over N).
    pub fn stage_stack_with(&self, stages: u32) -> StageStack {
        let d = self.propulsion.duty_cycle;
        StageStack {
            initial_mass: self.spacecraft.initial_mass_kg,
            stages,
            stage_dry_mass: self.stack.dry_mass_kg,
            fuel_per_stage: self.stack.fuel_mass_kg,
            thrust: self.propulsion.average_thrust_n,
            specific_impulse: self.propulsion.specific_impulse_s,
            lifetime: self.stack.lifetime_s / d,
            lifetime_sigma: self.stack.lifetime_sigma_s / d,
        }
    }

    /// The pointing law (the analytical framework's, the trajectory's and the model's one enum).
    pub fn pointing(&self) -> staging::trajectory::PointingLaw {
        self.orbit.pointing
    }

    /// The time-domain model's parameters (= the FMU's parameter table, same names in the field
    /// docs of [`staging::model::Parameters`]): `thruster.thrust` is the operating thrust
    /// `F throttle` (the model's `throttle` input then starts at 1), mean lifetimes
    /// (`stage.lifetimeSeed` 0).
    pub fn model_parameters(&self) -> staging::model::Parameters {
        use staging::model::Parameters;
        let r = &self.release;
        Parameters {
            initial_mass: self.spacecraft.initial_mass_kg,
            stage_count: self.stack.count,
            stage_dry_mass: self.stack.dry_mass_kg,
            stage_fuel_mass: self.stack.fuel_mass_kg,
            lifetime: self.stack.lifetime_s,
            lifetime_sigma: self.stack.lifetime_sigma_s,
            lifetime_seed: 0,
            thrust: self.propulsion.operating_thrust_n,
            specific_impulse: self.propulsion.specific_impulse_s,
            duty_cycle: self.propulsion.duty_cycle,
            delta_v_target: self.mission.delta_v_target_m_s,
            success_sigmas: self.mission.success_sigmas,
            policy: self.policy,
            capacitance: r.capacitance_f,
            esr: r.esr_ohm,
            charge_voltage: r.charge_voltage_v,
            charge_power: r.charge_power_w,
            wire_material: r.wire_material,
            wire_diameter: r.wire_diameter_m,
            wire_length: r.wire_length_m,
            wires_per_stage: r.wires_per_stage,
            wire_topology: r.wire_topology,
            harness_resistance: r.harness_resistance_ohm,
            orbit_enabled: self.orbit.enabled,
            orbit_mu: self.orbit.mu_m3_s2,
            orbit_initial_radius: self.orbit.initial_radius_m,
            orbit_pointing: self.orbit.pointing,
            thruster_efficiency: self.propulsion.thruster_efficiency,
            ppu_efficiency: self.propulsion.ppu_efficiency,
            base_side: self.stack.base_side_m,
            // 0 when the stages fill the envelope: such a design does not fit (the mission and
            // ejection rows say so), and its time-domain run still means something.
            bus_height: self.bus_height_m().max(0.0),
            stage_height: self.stack.stage_height_m,
            // The mechanism's results are not part of the resolution (they need MuJoCo):
            // `analysis::eject::fmu_ejection` supplies them where an FMU runs the design.
            separation_energy: 0.0,
            angular_impulse: 0.0,
        }
    }

    /// Height of the bus box: what the stages leave of the form factor's height (a 1 U cube per
    /// 0.1 m, as CubeSats are specified), m; not positive when the stages fill the envelope.
    pub fn bus_height_m(&self) -> f64 {
        self.spacecraft.volume_u * 0.1 - f64::from(self.stack.count) * self.stack.stage_height_m
    }

    /// The FMU's parameter start values for this design, by FMI variable name (the table of
    /// `fmu/src/vars.rs`; enumerations as their 1-based item index): what an importer (or an
    /// SSP file) sets so that the FMU runs this design. The same values as
    /// [`Design::model_parameters`]; the FMU's `throttle` input then starts at 1.
    pub fn fmu_parameters(&self) -> Vec<(&'static str, FmuValue)> {
        use FmuValue::{Boolean, Integer, Real};
        let p = self.model_parameters();
        let item = |i: Option<usize>| Integer(i.map_or(0, |i| i as i64 + 1));
        vec![
            ("spacecraft.initialMass", Real(p.initial_mass)),
            ("stage.count", Integer(i64::from(p.stage_count))),
            ("stage.dryMass", Real(p.stage_dry_mass)),
            ("stage.fuelMass", Real(p.stage_fuel_mass)),
            ("stage.lifetime", Real(p.lifetime)),
            ("stage.lifetimeSigma", Real(p.lifetime_sigma)),
            ("thruster.thrust", Real(p.thrust)),
            ("thruster.specificImpulse", Real(p.specific_impulse)),
            ("thruster.dutyCycle", Real(p.duty_cycle)),
            ("mission.deltaVTarget", Real(p.delta_v_target)),
            ("mission.successSigmas", Real(p.success_sigmas)),
            (
                "staging.policy",
                item(staging::model::Policy::ALL.iter().position(|&x| x == p.policy)),
            ),
            ("staging.capacitance", Real(p.capacitance)),
            ("staging.esr", Real(p.esr)),
            ("staging.chargeVoltage", Real(p.charge_voltage)),
            ("staging.chargePower", Real(p.charge_power)),
            ("staging.wireMaterial", Integer(p.wire_material.index() as i64 + 1)),
            ("staging.wireDiameter", Real(p.wire_diameter)),
            ("staging.wireLength", Real(p.wire_length)),
            ("staging.wiresPerStage", Integer(i64::from(p.wires_per_stage))),
            (
                "staging.wireTopology",
                item(thermal_fuse::Topology::ALL.iter().position(|&x| x == p.wire_topology)),
            ),
            ("staging.harnessResistance", Real(p.harness_resistance)),
            ("orbit.enabled", Boolean(p.orbit_enabled)),
            ("orbit.mu", Real(p.orbit_mu)),
            ("orbit.initialRadius", Real(p.orbit_initial_radius)),
            (
                "orbit.pointing",
                item(staging::model::Pointing::ALL.iter().position(|&x| x == p.orbit_pointing)),
            ),
            ("thruster.efficiency", Real(p.thruster_efficiency)),
            ("thruster.ppuEfficiency", Real(p.ppu_efficiency)),
            ("stack.baseSide", Real(p.base_side)),
            ("bus.height", Real(p.bus_height)),
            ("stage.height", Real(p.stage_height)),
            ("ejection.separationEnergy", Real(p.separation_energy)),
            ("ejection.angularImpulse", Real(p.angular_impulse)),
        ]
    }

    /// The release circuit of one stage, in vacuum, for thermal-fuse.
    pub fn fuse_design(&self) -> thermal_fuse::Design {
        let r = &self.release;
        thermal_fuse::Design::uniform(
            thermal_fuse::Capacitor {
                capacitance_f: r.capacitance_f,
                esr_ohm: r.esr_ohm,
                initial_voltage_v: r.charge_voltage_v,
                leakage_resistance_ohm: None,
            },
            r.harness_resistance_ohm,
            thermal_fuse::Wire {
                material: r.wire_material,
                diameter_m: r.wire_diameter_m,
                length_m: r.wire_length_m,
                contact_resistance_ohm: 0.0,
            },
            r.wires_per_stage as usize,
            r.wire_topology,
            thermal_fuse::Environment::Vacuum,
        )
    }

    /// The stage and PPU components of the sizing (thesis section 3.2.4, iEPS) with this
    /// design's release capacitor counted beside the PPU.
    pub fn hardware(&self) -> StageHardware {
        StageHardware::ieps().with_release_electronics(
            self.release.capacitor_mass_kg,
            self.release.capacitor_volume_m3,
        )
    }

    /// The spacecraft envelope for the sizing (square stage footprint, form-factor volume).
    pub fn envelope(&self) -> Envelope {
        let side = self.stack.base_side_m;
        Envelope { base_area_m2: side * side, volume_m3: self.spacecraft.volume_m3 }
    }

    /// The stack as rigid bodies for the mechanism crate: stages as boxes of footprint x the
    /// resolved stage height with the wet stage mass; the bus (the rest of the mass) fills the
    /// rest of the form factor's height (volume / footprint).
    ///
    /// # Errors
    /// [`DesignError::Invalid`] (`stages.height_mm`) when the stages fill the whole envelope,
    /// (`springs.per_interface`) when the interfaces have no springs.
    pub fn stack_design(&self) -> Result<StackDesign, DesignError> {
        let n = self.stack.count as usize;
        let side = self.stack.base_side_m;
        let h = self.stack.stage_height_m;
        let envelope_h = self.spacecraft.volume_u * 0.1;
        let bus_h = self.bus_height_m();
        if bus_h <= 0.0 {
            return Err(DesignError::Invalid(vec![Problem {
                key: "stages.height_mm".into(),
                value: format!("{:.4}", h * 1e3),
                accepted: format!(
                    "{n} stages of {:.2} mm fill the {} U envelope ({:.0} mm): no room is left \
                     for the bus; fewer or lower stages, or a larger form factor",
                    h * 1e3,
                    self.spacecraft.volume_u,
                    envelope_h * 1e3
                ),
            }]));
        }
        let sp = &self.springs;
        if sp.per_interface == 0 {
            // The stack model hangs each stage's push on its springs: name the scenario's key, not
            // the mechanism crate's.
            return Err(DesignError::Invalid(vec![Problem {
                key: "springs.per_interface".into(),
                value: "0".into(),
                accepted: "1..16 for the ejection, the separation study and the MJCF: without \
                           springs nothing pushes a released stage away"
                    .into(),
            }]));
        }
        let d = StackDesign {
            bus: BoxBody::uniform(self.stack.bus_mass_kg, [side, side, bus_h]),
            stages: vec![BoxBody::uniform(self.stack.stage_wet_mass_kg, [side, side, h]); n],
            interface: InterfaceSpec::default_with(
                self.release.wires_per_stage as usize,
                sp.per_interface as usize,
                sp.stiffness_n_per_m,
                sp.free_length_m,
                sp.preload_compression_m,
                sp.switch_travel_m,
            ),
        };
        // The held spring sits in a pocket of the body below it: its seat must fit the lowest
        // body (named by the scenario's keys, not the mechanism crate's parameters).
        let seat = sp.free_length_m - sp.preload_compression_m - d.interface.standoff_m;
        let lowest = h.min(bus_h);
        if seat > lowest {
            return Err(DesignError::Invalid(vec![Problem {
                key: "springs.free_length_mm".into(),
                value: format!("{}", sp.free_length_m * 1e3),
                accepted: format!(
                    "a held spring (free length - preload compression - the {} mm stand-off = {} \
                     mm) must fit in the pocket of a {} mm body (the lower of the stage height and \
                     the bus); shorter springs, more preload or taller stages",
                    d.interface.standoff_m * 1e3,
                    (seat * 1e3 * 1e3).round() / 1e3,
                    (lowest * 1e3 * 1e3).round() / 1e3
                ),
            }]));
        }
        d.validate()?;
        Ok(d)
    }
}

mod limits;
#[cfg(test)]
mod tests;
