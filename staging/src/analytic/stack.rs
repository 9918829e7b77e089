//! The parameters of a stack of identical stages (paper Table 1, thesis section 1.1.1) and the
//! derived per-stage quantities every closed form shares.

use super::error::{AnalyticError, non_negative, positive};

pub use crate::constants::{G0, HOUR};

/// A stack of `stages` identical stages on a spacecraft of initial wet mass `initial_mass`.
///
/// All quantities are SI: kg, N, s. `initial_mass` (paper `m0`) includes the whole stack, its
/// fuel and the payload. `stage_dry_mass` (paper `m_s`) is dropped at every ejection.
/// `fuel_per_stage` is what each stage's tanks hold; the paper sizes it as `F L / c` (paper eq 4
/// divided by N), which is what [`StageStack::baseline`] uses.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StageStack {
    /// Initial spacecraft wet mass `m0`, kg.
    #[cfg_attr(feature = "serde", serde(rename = "initial_mass_kg"))]
    pub initial_mass: f64,
    /// Number of stages `N`.
    pub stages: u32,
    /// Dry mass of one stage `m_s`, kg.
    #[cfg_attr(feature = "serde", serde(rename = "stage_dry_mass_kg"))]
    pub stage_dry_mass: f64,
    /// Fuel loaded in one stage, kg.
    #[cfg_attr(feature = "serde", serde(rename = "fuel_per_stage_kg"))]
    pub fuel_per_stage: f64,
    /// Thrust of the active stage `F`, N.
    #[cfg_attr(feature = "serde", serde(rename = "thrust_n"))]
    pub thrust: f64,
    /// Specific impulse `Isp`, s.
    #[cfg_attr(feature = "serde", serde(rename = "specific_impulse_s"))]
    pub specific_impulse: f64,
    /// Mean stage lifetime `L`, s.
    #[cfg_attr(feature = "serde", serde(rename = "lifetime_s"))]
    pub lifetime: f64,
    /// Standard deviation of the stage lifetime `sigma_L`, s (paper eq 13).
    #[cfg_attr(feature = "serde", serde(rename = "lifetime_sigma_s"))]
    pub lifetime_sigma: f64,
}

impl StageStack {
    /// The paper's baseline (paper Table 1, ARCHITECTURE.md default scenario): 4 kg 3U CubeSat, 8 stages
    /// of 0.1 kg dry mass, 0.64 mN, 1000 s, 500 h lifetime with sigma 50 h, fuel per stage
    /// `F L / c` (0.1175 kg).
    pub fn baseline() -> Self {
        Self::sized(4.0, 8, 0.1, 0.64e-3, 1000.0, 500.0 * HOUR, 50.0 * HOUR)
    }

    /// The target-performance iEPS stack (thesis section 1.1.1: 2.56 mN, 2500 s, 1000 h) on the
    /// same 4 kg spacecraft, 8 stages, fuel per stage `F L / c`, sigma 50 h.
    pub fn target_performance() -> Self {
        Self::sized(4.0, 8, 0.1, 2.56e-3, 2500.0, 1000.0 * HOUR, 50.0 * HOUR)
    }

    /// A stack whose stages carry exactly the fuel their mean lifetime burns, `F L / c`.
    pub fn sized(
        initial_mass: f64,
        stages: u32,
        stage_dry_mass: f64,
        thrust: f64,
        specific_impulse: f64,
        lifetime: f64,
        lifetime_sigma: f64,
    ) -> Self {
        Self {
            initial_mass,
            stages,
            stage_dry_mass,
            fuel_per_stage: thrust * lifetime / (specific_impulse * G0),
            thrust,
            specific_impulse,
            lifetime,
            lifetime_sigma,
        }
    }

    /// The same stack with `stages` stages (all else unchanged).
    pub fn with_stages(mut self, stages: u32) -> Self {
        self.stages = stages;
        self
    }

    /// Checks every field: masses, thrust, specific impulse and lifetime finite and positive
    /// (dry mass, fuel and sigma may be zero). The stage count is checked by the functions that
    /// use it.
    pub fn validate(&self) -> Result<(), AnalyticError> {
        positive("initial_mass (kg)", self.initial_mass)?;
        non_negative("stage_dry_mass (kg)", self.stage_dry_mass)?;
        non_negative("fuel_per_stage (kg)", self.fuel_per_stage)?;
        positive("thrust (N)", self.thrust)?;
        positive("specific_impulse (s)", self.specific_impulse)?;
        positive("lifetime (s)", self.lifetime)?;
        non_negative("lifetime_sigma (s)", self.lifetime_sigma)?;
        Ok(())
    }

    /// Validates and also requires at least one stage.
    pub fn validate_with_stages(&self) -> Result<(), AnalyticError> {
        self.validate()?;
        if self.stages == 0 {
            return Err(AnalyticError::OutOfRange(units::OutOfRange::new(
                "stages", 0 as f64, ">= 1",
            )));
        }
        Ok(())
    }

    /// Exhaust velocity `c = Isp g0`, m/s (paper eq 4).
    pub fn exhaust_velocity(&self) -> f64 {
        self.specific_impulse * G0
    }

    /// Impulse of one stage over its mean lifetime, `F L`, N s.
    pub fn stage_impulse(&self) -> f64 {
        self.thrust * self.lifetime
    }

    /// Fuel one stage burns over its mean lifetime, `F L / c`, kg (paper eq 4 per stage).
    pub fn fuel_burned_per_stage(&self) -> f64 {
        self.stage_impulse() / self.exhaust_velocity()
    }

    /// Mass flow of the active stage at full thrust, `F / c`, kg/s.
    pub fn mass_flow(&self) -> f64 {
        self.thrust / self.exhaust_velocity()
    }

    /// Initial propulsive acceleration `a_p = F / m0`, m/s^2 (paper eq 23).
    pub fn initial_acceleration(&self) -> f64 {
        self.thrust / self.initial_mass
    }

    /// The stack as the closed forms must see it when a stage's tank is not what its lifetime
    /// burns (the papers take `fuel = F L / c`): each stage burns `min(fuel, F L / c)`, over
    /// `min(L, fuel c / F)`, and drops the rest of its load unburnt with its dry mass, as
    /// [`crate::exact::FuelModel::Loaded`] flies it. The same stack when the tank is `F L / c`.
    pub fn as_burned(&self) -> StageStack {
        let lifetime_burn = self.fuel_burned_per_stage();
        let burn = lifetime_burn.min(self.fuel_per_stage);
        let mut s = *self;
        s.stage_dry_mass += self.fuel_per_stage - burn;
        s.fuel_per_stage = burn;
        if burn < lifetime_burn {
            s.lifetime = burn / self.mass_flow();
        }
        s
    }
}

/// Which time-averaged mass a closed form uses.
///
/// The sources differ for the hold-and-eject mass average over the remaining stages: paper eq 20
/// includes the fuel term, thesis eq 3.66 leaves it out (thesis eq 3.67 has it). Both are offered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum MassAverage {
    /// Dry-mass drop only: paper eq 2, thesis eqs 3.25, 3.57, 3.66.
    NoFuel,
    /// Dry-mass drop plus half the fuel burned: paper eqs 5 and 20, thesis eqs 3.32, 3.67.
    WithFuel,
}
