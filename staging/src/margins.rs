//! System margins of Oh et al. (*margins*) applied to a stage stack: the duty cycle as reduced
//! continuous thrust (margins section III.C) and as an on/off schedule, the missed-thrust margins
//! (margins table 5), the recommended margins (margins table 11) with their sub-budgets (tables
//! 6 and 8), the propellant budget (section III.E) and what the margins cost a stack in stages,
//! Delta-V, payload and time.
//!
//! The margins paper is about xenon SEP missions; what carries over to an electrospray stack is
//! stated at each item. Two assumptions are options rather than facts of the sources:
//! [`LifetimeBasis`] (whether a stage's lifetime counts firing hours or elapsed thrust-arc hours)
//! and that an EP power margin is held as a thrust margin (electrospray thrust scales with the
//! emitted current, hence with power at fixed voltage).

use thiserror::Error;

use crate::analytic::{self, AnalyticError, StageStack};
use crate::exact::{self, FuelModel};
use crate::sizing::{Envelope, SizingError, StageHardware, size_stack_with_height};

/// Errors of the margin functions.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MarginsError {
    /// A parameter or a count outside its accepted range (or not finite).
    #[error(transparent)]
    OutOfRange(#[from] units::OutOfRange),
    /// A closed form or exact reference failed (e.g. the margined stack cannot reach the target).
    #[error(transparent)]
    Analytic(#[from] AnalyticError),
    /// Sizing the margined stack failed.
    #[error(transparent)]
    Sizing(#[from] SizingError),
}

fn fraction(name: &'static str, value: f64, upper_inclusive: bool) -> Result<f64, MarginsError> {
    let ok = value.is_finite()
        && value >= 0.0
        && if upper_inclusive { value <= 1.0 } else { value < 1.0 };
    if ok {
        Ok(value)
    } else {
        Err(MarginsError::OutOfRange(units::OutOfRange::new(
            name,
            value,
            if upper_inclusive { "0..=1" } else { "0..1" },
        )))
    }
}

// ---------------------------------------------------------------------------------------------
// Missed-thrust margins (margins table 5)
// ---------------------------------------------------------------------------------------------

/// Length of the thrust outage the trajectory must survive (margins table 5 columns).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Outage {
    /// 7 days.
    Days7,
    /// 14 days (with 85 % coverage: the paper's recommended minimum).
    Days14,
    /// 28 days (Dawn's requirement, margins table 7).
    Days28,
}

impl Outage {
    /// Outage length in days.
    pub fn days(self) -> f64 {
        match self {
            Outage::Days7 => 7.0,
            Outage::Days14 => 14.0,
            Outage::Days28 => 28.0,
        }
    }
}

/// Share of the mission timeline over which an outage must be survivable (margins table 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Coverage {
    /// 85 % of the timeline (the remaining 15 % is a "critical event" for operations).
    Partial85,
    /// Any point of the mission.
    Full100,
}

/// A tabulated margin that may be open-ended (margins table 5 prints "> 50 %").
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum MarginValue {
    /// The margin, as a fraction.
    Exactly(f64),
    /// At least this fraction (the table gives only a lower bound).
    AtLeast(f64),
}

impl MarginValue {
    /// The tabulated number (the lower bound for [`MarginValue::AtLeast`]), fraction.
    pub fn value(self) -> f64 {
        match self {
            MarginValue::Exactly(v) | MarginValue::AtLeast(v) => v,
        }
    }
}

/// Margins that compensate a missed-thrust period (one column of margins table 5), fractions.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MissedThrustMargins {
    /// Power or duty-cycle margin (interchangeable, margins section III.B.1).
    pub power_or_duty_cycle: MarginValue,
    /// Propellant margin.
    pub propellant: f64,
    /// Flight-time margin.
    pub flight_time: f64,
}

/// Margins table 5: system margins required to compensate for missed thrust.
pub fn missed_thrust_margins(outage: Outage, coverage: Coverage) -> MissedThrustMargins {
    use MarginValue::{AtLeast, Exactly};
    let (p, prop, ft) = match (coverage, outage) {
        (Coverage::Partial85, Outage::Days7) => (Exactly(0.05), 0.04, 0.02),
        (Coverage::Partial85, Outage::Days14) => (Exactly(0.10), 0.04, 0.04),
        (Coverage::Partial85, Outage::Days28) => (Exactly(0.24), 0.18, 0.06),
        (Coverage::Full100, Outage::Days7) => (Exactly(0.13), 0.04, 0.04),
        (Coverage::Full100, Outage::Days14) => (Exactly(0.20), 0.06, 0.06),
        (Coverage::Full100, Outage::Days28) => (AtLeast(0.50), 0.30, 0.09),
    };
    MissedThrustMargins { power_or_duty_cycle: p, propellant: prop, flight_time: ft }
}

/// Conservative table-5 lookup for any outage length and coverage: the next tabulated outage at
/// or above `outage_days` (7, 14, 28 d) and the next coverage at or above `coverage` (0.85, 1).
/// Outages above 28 days are outside the table and an error.
pub fn missed_thrust_margins_for(
    outage_days: f64,
    coverage: f64,
) -> Result<(Outage, Coverage, MissedThrustMargins), MarginsError> {
    if !(outage_days.is_finite() && outage_days > 0.0 && outage_days <= 28.0) {
        return Err(MarginsError::OutOfRange(units::OutOfRange::new(
            "outage (days)",
            outage_days,
            "(0, 28] (margins table 5)",
        )));
    }
    if !(coverage.is_finite() && coverage > 0.0 && coverage <= 1.0) {
        return Err(MarginsError::OutOfRange(units::OutOfRange::new(
            "coverage (fraction of the timeline)",
            coverage,
            "(0, 1]",
        )));
    }
    let outage = if outage_days <= 7.0 {
        Outage::Days7
    } else if outage_days <= 14.0 {
        Outage::Days14
    } else {
        Outage::Days28
    };
    let cov = if coverage <= 0.85 { Coverage::Partial85 } else { Coverage::Full100 };
    Ok((outage, cov, missed_thrust_margins(outage, cov)))
}

// ---------------------------------------------------------------------------------------------
// Recommended margins (margins tables 6, 8, 11) and small budget items
// ---------------------------------------------------------------------------------------------

/// A closed range of fractions `low..=high`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FractionRange {
    /// Low end, fraction.
    pub low: f64,
    /// High end, fraction.
    pub high: f64,
}

/// Margins table 11: recommended system margins for deep-space SEP missions (fractions).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RecommendedMargins {
    /// EP power margin (includes missed thrust, thrust performance and harness losses).
    pub ep_power: f64,
    /// Propellant margin (missed thrust, thrust performance, commissioning, leakage, fill error,
    /// residuals).
    pub propellant: FractionRange,
    /// Thrust margin: 0, carried by the power and propellant margins.
    pub thrust: f64,
    /// Duty-cycle margin (the table's comment quotes a duty cycle of "86-95 %"; 1 minus the
    /// margin range gives 86-90 %).
    pub duty_cycle_margin: FractionRange,
    /// Free flight-time variation allowed in the study.
    pub flight_time_variation: f64,
}

/// Margins table 11 as published.
pub const RECOMMENDED_MARGINS: RecommendedMargins = RecommendedMargins {
    ep_power: 0.10,
    propellant: FractionRange { low: 0.09, high: 0.13 },
    thrust: 0.0,
    duty_cycle_margin: FractionRange { low: 0.10, high: 0.14 },
    flight_time_variation: 0.05,
};

/// One line of a margin sub-budget, fractions.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct BudgetItem {
    /// What the item is for.
    pub name: &'static str,
    /// Allocation range (low = high for a single value).
    pub allocation: FractionRange,
    /// Whether the item is this budget's share of table 5's missed-thrust power/duty margin
    /// (table 6's fault detection and recovery "assumes 5 % power margin (see Table 5)"; table
    /// 8's uncertainty is "based on missed-thrust analysis").
    pub missed_thrust_share: bool,
}

const fn item(name: &'static str, low: f64, high: f64) -> BudgetItem {
    BudgetItem { name, allocation: FractionRange { low, high }, missed_thrust_share: false }
}

/// A [`BudgetItem`] that is its budget's share of table 5's power/duty margin.
const fn missed_thrust_item(name: &'static str, low: f64, high: f64) -> BudgetItem {
    BudgetItem { name, allocation: FractionRange { low, high }, missed_thrust_share: true }
}

/// Margins table 6: the non-zero duty-cycle margin items (planned shutdowns modelled directly and
/// the "small" inefficiencies are left out, as the table's total does).
pub const DUTY_CYCLE_ITEMS: [BudgetItem; 3] = [
    item("communications and tracking (1 weekly DSN pass)", 0.05, 0.05),
    item("uploads, regular maintenance", 0.0, 0.04),
    missed_thrust_item("fault detection and recovery", 0.05, 0.05),
];

/// Margins table 8: EP power margin items.
pub const POWER_ITEMS: [BudgetItem; 3] = [
    missed_thrust_item("uncertainty (missed-thrust analysis), of thruster power", 0.05, 0.05),
    item("PPU dissipation, of PPU power", 0.02, 0.02),
    item("thruster performance, of thruster power", 0.03, 0.03),
];

/// Directly summed total of a sub-budget (margins table 11, note 2).
pub fn sum_items(items: &[BudgetItem]) -> FractionRange {
    FractionRange {
        low: items.iter().map(|i| i.allocation.low).sum(),
        high: items.iter().map(|i| i.allocation.high).sum(),
    }
}

/// Root-sum-square of independent fractional uncertainties (margins section III.E.1: the
/// specific-impulse uncertainty; table 11 note 2 allows RSS of sub-elements).
pub fn root_sum_square(fractions: &[f64]) -> f64 {
    fractions.iter().map(|f| f * f).sum::<f64>().sqrt()
}

/// Duty-cycle loss of a recurring non-thrusting pass, `pass / period` (margins section
/// III.C.1: one 8-hour DSN pass per week is the 5 % allocation).
pub fn recurring_pass_loss(pass_s: f64, period_s: f64) -> Result<f64, MarginsError> {
    if !(period_s.is_finite() && period_s > 0.0 && pass_s.is_finite() && pass_s >= 0.0) {
        return Err(MarginsError::OutOfRange(units::OutOfRange::new(
            "pass and period (s)",
            pass_s,
            "pass >= 0, period > 0",
        )));
    }
    fraction("pass / period", pass_s / period_s, true)
}

/// Thrust lost to a pointing error, `1 - cos(error)` (margins section III.C.3: 1.5 deg gives
/// 0.034 %).
pub fn pointing_loss(error_rad: f64) -> f64 {
    1.0 - error_rad.cos()
}

/// Unusable residual as a share of the maximum load, `rho_min / rho_max` (margins section
/// III.E.5: 16.6-39.1 g/l against 748-2155 g/l gives 0.8-5.2 %).
pub fn residual_fraction(
    end_of_life_density: f64,
    max_load_density: f64,
) -> Result<f64, MarginsError> {
    if !(max_load_density.is_finite() && max_load_density > 0.0) {
        return Err(MarginsError::OutOfRange(units::OutOfRange::new(
            "max_load_density (kg/m^3)",
            max_load_density,
            "> 0",
        )));
    }
    fraction(
        "end_of_life_density / max_load_density",
        end_of_life_density / max_load_density,
        false,
    )
}

// ---------------------------------------------------------------------------------------------
// Propellant budget (margins section III.E)
// ---------------------------------------------------------------------------------------------

/// How budget items are combined (margins table 11, note 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Combination {
    /// Items directly summed (the table 11 values).
    DirectSum,
    /// Root-sum-square of the items (lower, acceptable "in some cases").
    RootSumSquare,
}

/// Propellant margin items for one stage; fractions are of the stage's nominal burn `F L / c`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PropellantBudget {
    /// Missed-thrust propellant margin (margins table 5).
    pub missed_thrust: f64,
    /// Specific-impulse (thruster performance) uncertainty, ~4 % (margins section III.E.1).
    pub thruster_performance: f64,
    /// Unusable residuals, ~1.5 % typical (margins section III.E.5).
    pub residuals: f64,
    /// Commissioning and start-up propellant per stage, kg (margins table 9 is per xenon
    /// thruster; an electrospray stage needs no cathode conditioning: 0 by default).
    pub commissioning_kg: f64,
    /// Leakage per stage over the mission, kg (margins table 10 is valve leakage of xenon; the
    /// ionic liquid has near-zero vapour pressure and no valves: 0 by default).
    pub leakage_kg: f64,
    /// Fill error per stage, kg (margins section III.E.4: the scale resolution).
    pub fill_error_kg: f64,
    /// How the items combine.
    pub combination: Combination,
}

impl PropellantBudget {
    /// The margins paper's items as they apply to an electrospray stage: 4 % missed thrust
    /// (14 days, 85 % coverage), 4 % thruster performance, 1.5 % residuals, no commissioning,
    /// leakage or fill-error mass, directly summed: 9.5 %, inside table 11's 9-13 %.
    pub fn electrospray_default() -> Self {
        Self {
            missed_thrust: missed_thrust_margins(Outage::Days14, Coverage::Partial85).propellant,
            thruster_performance: 0.04,
            residuals: 0.015,
            commissioning_kg: 0.0,
            leakage_kg: 0.0,
            fill_error_kg: 0.0,
            combination: Combination::DirectSum,
        }
    }

    /// No margin at all (for the nominal comparison).
    pub fn none() -> Self {
        Self {
            missed_thrust: 0.0,
            thruster_performance: 0.0,
            residuals: 0.0,
            commissioning_kg: 0.0,
            leakage_kg: 0.0,
            fill_error_kg: 0.0,
            combination: Combination::DirectSum,
        }
    }

    fn validate(&self) -> Result<(), MarginsError> {
        fraction("missed_thrust", self.missed_thrust, true)?;
        fraction("thruster_performance", self.thruster_performance, true)?;
        fraction("residuals", self.residuals, true)?;
        for (name, v) in [
            ("commissioning (kg)", self.commissioning_kg),
            ("leakage (kg)", self.leakage_kg),
            ("fill_error (kg)", self.fill_error_kg),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(MarginsError::OutOfRange(units::OutOfRange::new(name, v, ">= 0")));
            }
        }
        Ok(())
    }

    /// Reserve carried per stage on top of the nominal burn `nominal_kg`, kg.
    pub fn reserve_kg(&self, nominal_kg: f64) -> Result<f64, MarginsError> {
        self.validate()?;
        let items = [
            self.missed_thrust * nominal_kg,
            self.thruster_performance * nominal_kg,
            self.residuals * nominal_kg,
            self.commissioning_kg,
            self.leakage_kg,
            self.fill_error_kg,
        ];
        Ok(match self.combination {
            Combination::DirectSum => items.iter().sum(),
            Combination::RootSumSquare => root_sum_square(&items),
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Duty cycle: reduced continuous thrust vs on/off schedule
// ---------------------------------------------------------------------------------------------

/// What a stage's lifetime counts (an assumption: the sources give the lifetime, not its basis).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum LifetimeBasis {
    /// Firing hours (emitter wear accrues only while firing; the default): a duty cycle only
    /// stretches each stage's elapsed time to `L / d`; its impulse `F L` is unchanged.
    FiringTime,
    /// Elapsed thrust-arc hours (the stage ages whether it fires or not): with the margins
    /// paper's model of duty cycle as continuous thrust `d F`, a stage gives `d F L`.
    ThrustArcTime,
}

/// The margins paper's duty-cycle model applied to a stack (margins section III.C: "a 90 % duty
/// cycle ... modelled as a system operating continuously at only 90 % of its nominal thrust"):
/// thrust `d F`, and the stage lifetime in elapsed time `L / d` ([`LifetimeBasis::FiringTime`])
/// or `L` ([`LifetimeBasis::ThrustArcTime`]). Fuel per stage follows the burn, `F' L' / c`.
pub fn reduced_continuous_thrust(
    stack: &StageStack,
    duty_cycle: f64,
    basis: LifetimeBasis,
) -> Result<StageStack, MarginsError> {
    stack.validate()?;
    if !(duty_cycle.is_finite() && duty_cycle > 0.0 && duty_cycle <= 1.0) {
        return Err(MarginsError::OutOfRange(units::OutOfRange::new(
            "duty_cycle",
            duty_cycle,
            "(0, 1]",
        )));
    }
    let mut s = *stack;
    s.thrust = stack.thrust * duty_cycle;
    if basis == LifetimeBasis::FiringTime {
        s.lifetime = stack.lifetime / duty_cycle;
        s.lifetime_sigma = stack.lifetime_sigma / duty_cycle;
    }
    s.fuel_per_stage = s.thrust * s.lifetime / s.exhaust_velocity();
    Ok(s)
}

/// Exact Delta-V of a stack (rocket equation per stage, each stage burning `F t / c` and dropping
/// its dry mass) after a total firing time `on_time_s`, with stages fired to `stack.lifetime` in
/// turn; capped at `stack.stages` stages. m/s.
fn delta_v_after_firing(stack: &StageStack, on_time_s: f64) -> f64 {
    let c = stack.exhaust_velocity();
    let mdot = stack.mass_flow();
    let mut m = stack.initial_mass;
    let mut left = on_time_s.max(0.0);
    let mut dv = 0.0;
    for _ in 0..stack.stages {
        if left <= 0.0 {
            break;
        }
        let t = left.min(stack.lifetime);
        dv += -c * (-(mdot * t) / m).ln_1p();
        m -= mdot * t + stack.stage_dry_mass;
        left -= t;
    }
    dv
}

/// Reduced-continuous-thrust model against the on/off schedule it stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DutyCycleComparison {
    /// Delta-V of the whole stack, on/off schedule, m/s.
    pub delta_v_on_off_m_s: f64,
    /// Delta-V of the whole stack, continuous thrust `d F`, m/s.
    pub delta_v_continuous_m_s: f64,
    /// Elapsed time to the end of the last stage, on/off schedule, s.
    pub elapsed_on_off_s: f64,
    /// Elapsed time to the end of the last stage, continuous model, `N L / d`, s.
    pub elapsed_continuous_s: f64,
    /// Largest lead of the on/off schedule's Delta-V over the continuous model along the way
    /// (reached at the end of an on-period), m/s.
    pub max_delta_v_lead_m_s: f64,
    /// Upper bound of that lead: at most `d (1-d) P` of firing time at the largest acceleration,
    /// `d (1-d) P F / m_end` with `m_end` the mass at the end of the last burn, m/s.
    pub lead_bound_m_s: f64,
}

/// Compares the duty cycle `d` flown as an on/off schedule (on for `d P`, off for `(1-d) P`,
/// starting on) with the margins paper's continuous-thrust model `d F`, for a stack whose
/// lifetime counts firing hours ([`LifetimeBasis::FiringTime`]). Both burn the same fuel and drop
/// the same stages, so the final Delta-V agrees; the schedule leads the continuous model by at
/// most `d (1-d) P` of firing time, and the elapsed times differ by less than one period.
pub fn compare_duty_cycle_models(
    stack: &StageStack,
    duty_cycle: f64,
    period_s: f64,
) -> Result<DutyCycleComparison, MarginsError> {
    stack.validate_with_stages()?;
    if !(duty_cycle.is_finite() && duty_cycle > 0.0 && duty_cycle <= 1.0) {
        return Err(MarginsError::OutOfRange(units::OutOfRange::new(
            "duty_cycle",
            duty_cycle,
            "(0, 1]",
        )));
    }
    let total_on = f64::from(stack.stages) * stack.lifetime;
    let on_per_period = duty_cycle * period_s;
    if !(period_s.is_finite() && period_s > 0.0) || total_on / on_per_period > 1e7 {
        return Err(MarginsError::OutOfRange(units::OutOfRange::new(
            "period (s)",
            period_s,
            "> 0 and at most 1e7 on-periods over the stack's firing time",
        )));
    }
    let elapsed_continuous_s = total_on / duty_cycle;
    // Elapsed time at which the schedule's firing time reaches total_on.
    let full_periods = (total_on / on_per_period).floor();
    let rest = total_on - full_periods * on_per_period;
    let elapsed_on_off_s = if rest > 0.0 {
        full_periods * period_s + rest
    } else {
        // Ends exactly at the end of an on-period.
        (full_periods - 1.0) * period_s + on_per_period
    };
    // Largest lead: evaluate at the end of each on-period.
    let mut max_lead: f64 = 0.0;
    let mut k = 0.0;
    loop {
        let t_end_on = k * period_s + on_per_period;
        let on_time = ((k + 1.0) * on_per_period).min(total_on);
        let cont_on = duty_cycle * t_end_on;
        let lead = delta_v_after_firing(stack, on_time) - delta_v_after_firing(stack, cont_on);
        max_lead = max_lead.max(lead);
        if on_time >= total_on {
            break;
        }
        k += 1.0;
    }
    let m_end = stack.initial_mass
        - f64::from(stack.stages) * stack.fuel_burned_per_stage()
        - f64::from(stack.stages - 1) * stack.stage_dry_mass;
    let lead_bound_m_s = duty_cycle * (1.0 - duty_cycle) * period_s * stack.thrust / m_end;
    Ok(DutyCycleComparison {
        delta_v_on_off_m_s: delta_v_after_firing(stack, total_on),
        delta_v_continuous_m_s: delta_v_after_firing(stack, duty_cycle * elapsed_continuous_s),
        elapsed_on_off_s,
        elapsed_continuous_s,
        max_delta_v_lead_m_s: max_lead,
        lead_bound_m_s,
    })
}

// ---------------------------------------------------------------------------------------------
// Margins applied to a stack design
// ---------------------------------------------------------------------------------------------

/// The margins a stack is designed with.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MarginPolicy {
    /// Planned duty cycle `d` (1 minus the duty-cycle margin).
    pub duty_cycle: f64,
    /// EP power margin, held as a thrust margin: the design thrust is `(1 - margin) F`.
    pub power_margin: f64,
    /// What a stage's lifetime counts.
    pub lifetime_basis: LifetimeBasis,
    /// Propellant carried per stage beyond its nominal burn.
    pub propellant: PropellantBudget,
}

impl MarginPolicy {
    /// Margins table 11 at its low end for an electrospray stack: duty cycle 90 % (10 %
    /// margin), EP power 10 %, propellant 9.5 % ([`PropellantBudget::electrospray_default`]),
    /// lifetime counting firing hours.
    pub fn recommended() -> Self {
        Self {
            duty_cycle: 1.0 - RECOMMENDED_MARGINS.duty_cycle_margin.low,
            power_margin: RECOMMENDED_MARGINS.ep_power,
            lifetime_basis: LifetimeBasis::FiringTime,
            propellant: PropellantBudget::electrospray_default(),
        }
    }

    /// The stack as designed with these margins: thrust `(1 - power margin) F`, times the duty
    /// cycle if the lifetime counts thrust-arc time (reduced continuous thrust over the same
    /// `L`); for firing-time lifetimes the duty cycle stretches elapsed time only. Without
    /// `tank_kg` each stage loads its nominal burn `F' L / c` plus the propellant reserve; with it
    /// each stage keeps that load and burns what it holds beside its reserve (`burn +
    /// reserve(burn) = tank`). The reserve is dropped unburnt with the stage. Returns the stack
    /// and the fuel one stage burns, kg.
    fn design_stages(
        &self,
        stack: &StageStack,
        tank_kg: Option<f64>,
    ) -> Result<(StageStack, f64), MarginsError> {
        stack.validate()?;
        fraction("power_margin", self.power_margin, false)?;
        let d = self.duty_cycle;
        if !(d.is_finite() && d > 0.0 && d <= 1.0) {
            return Err(MarginsError::OutOfRange(units::OutOfRange::new(
                "duty_cycle",
                d,
                "(0, 1]",
            )));
        }
        let mut s = *stack;
        s.thrust = stack.thrust * (1.0 - self.power_margin);
        if self.lifetime_basis == LifetimeBasis::ThrustArcTime {
            s.thrust *= d;
        }
        let burn = s.thrust * s.lifetime / s.exhaust_velocity();
        match tank_kg {
            None => {
                s.fuel_per_stage = burn + self.propellant.reserve_kg(burn)?;
                Ok((s, burn))
            }
            Some(tank) => {
                s.fuel_per_stage = tank;
                Ok((s, burn.min(self.propellant.usable_kg(tank)?)))
            }
        }
    }
}

impl PropellantBudget {
    /// The burn `u` a tank of `tank_kg` holds beside its reserve, `u + reserve(u) = tank`, kg
    /// (the reserve grows with the burn, so the root is unique); 0 when the fixed reserve items
    /// (commissioning, leakage, fill error) alone fill the tank.
    pub fn usable_kg(&self, tank_kg: f64) -> Result<f64, MarginsError> {
        if !(tank_kg.is_finite() && tank_kg >= 0.0) {
            return Err(MarginsError::OutOfRange(units::OutOfRange::new(
                "tank (kg)",
                tank_kg,
                ">= 0",
            )));
        }
        let excess = |u: f64| self.reserve_kg(u).map(|r| u + r - tank_kg);
        if excess(0.0)? >= 0.0 {
            return Ok(0.0);
        }
        let (mut lo, mut hi) = (0.0, tank_kg);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if excess(mid)? > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Ok(0.5 * (lo + hi))
    }
}

/// What a design fixes about its stages, which margins then do not resize.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FixedHardware {
    /// Fuel each stage's tank is loaded with, kg; `None`: each stage loads its nominal burn
    /// `F L / c` (plus the reserve, with margins).
    pub tank_kg: Option<f64>,
    /// Height of a stage, m; `None`: thesis eq 3.41 from the fuel a stage holds.
    pub stage_height_m: Option<f64>,
}

/// What the margins cost one mission.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MarginImpact {
    /// Mission Delta-V, m/s.
    pub delta_v_m_s: f64,
    /// Stages without margins, paper eq. 7 (raw, rounded).
    pub stages_nominal: analytic::StagesRequired,
    /// Stages with margins, paper eq. 7 with the design thrust and the reserve counted as dry
    /// mass (it is dropped unburnt), raw and rounded.
    pub stages_with_margins: analytic::StagesRequired,
    /// Exact stage counts (rocket equation, `FuelModel::Loaded`), nominal / with margins; `None`
    /// when unreachable.
    pub stages_exact: (Option<u32>, Option<u32>),
    /// Extra stages the margins cost (rounded counts).
    pub extra_stages: i64,
    /// Exact Delta-V of the nominal stage count without / with margins, m/s.
    pub delta_v_capability_m_s: (f64, f64),
    /// Fuel loaded per stage without / with margins, kg.
    pub fuel_per_stage_kg: (f64, f64),
    /// Payload mass left by the nominal count without margins and by the margined count with
    /// margins, kg.
    pub payload_mass_kg: (f64, f64),
    /// Payload volume left likewise, m^3.
    pub payload_volume_m3: (f64, f64),
    /// Elapsed mission firing time `N_raw L` without margins and `N_raw' L / d` (firing-time
    /// lifetime) or `N_raw' L` (thrust-arc lifetime) with margins, s.
    pub elapsed_time_s: (f64, f64),
}

/// Applies `policy` to a design for `delta_v_m_s` and reports the cost: extra stages, Delta-V
/// lost at the nominal count, payload mass and volume lost, extra time.
///
/// What `fixed` fixes (a built tank, a given stage height) both columns keep; the rest is sized
/// for each column (tank = burn + reserve, height by thesis eq 3.41).
pub fn margin_impact(
    stack: &StageStack,
    policy: &MarginPolicy,
    hardware: &StageHardware,
    envelope: &Envelope,
    delta_v_m_s: f64,
    fixed: FixedHardware,
) -> Result<MarginImpact, MarginsError> {
    let (designed, burn) = policy.design_stages(stack, fixed.tank_kg)?;
    // For the closed form the unburnt reserve is mass dropped at each ejection, and a tank that
    // holds less than a lifetime's burn ends its stage early.
    let mut effective = StageStack { fuel_per_stage: burn, ..designed }.as_burned();
    effective.stage_dry_mass += designed.fuel_per_stage - burn;

    // Without margins: the given tank, or the tank each stage's lifetime burns; the closed
    // forms take it as it burns.
    let nominal_loaded = match fixed.tank_kg {
        Some(tank) => StageStack { fuel_per_stage: tank, ..*stack },
        None => StageStack { fuel_per_stage: stack.fuel_burned_per_stage(), ..*stack },
    };
    let nominal_stack = nominal_loaded.as_burned();
    let stages_nominal = analytic::stages_required_with_fuel(&nominal_stack, delta_v_m_s)?;
    let stages_with_margins = analytic::stages_required_with_fuel(&effective, delta_v_m_s)?;
    let stages_exact = (
        exact::stages_required(&nominal_loaded, delta_v_m_s, FuelModel::Loaded).ok(),
        exact::stages_required(&effective, delta_v_m_s, FuelModel::Loaded).ok(),
    );
    let n0 = stages_nominal.rounded;
    let n1 = stages_with_margins.rounded;
    let cap_nominal = exact::delta_v(&nominal_loaded.with_stages(n0), FuelModel::Loaded)?;
    let cap_margined = exact::delta_v(&effective.with_stages(n0), FuelModel::Loaded)?;
    let size = |s: &StageStack, n: u32| {
        let h = fixed.stage_height_m.unwrap_or_else(|| hardware.stage_height_m(s.fuel_per_stage));
        size_stack_with_height(&s.with_stages(n), hardware, envelope, h)
    };
    let s0 = size(&nominal_loaded, n0)?;
    let s1 = size(&designed, n1)?;
    let stretch = match policy.lifetime_basis {
        LifetimeBasis::FiringTime => 1.0 / policy.duty_cycle,
        LifetimeBasis::ThrustArcTime => 1.0,
    };
    Ok(MarginImpact {
        delta_v_m_s,
        stages_nominal,
        stages_with_margins,
        stages_exact,
        extra_stages: i64::from(n1) - i64::from(n0),
        delta_v_capability_m_s: (cap_nominal, cap_margined),
        fuel_per_stage_kg: (nominal_loaded.fuel_per_stage, designed.fuel_per_stage),
        payload_mass_kg: (s0.payload_mass_kg, s1.payload_mass_kg),
        payload_volume_m3: (s0.payload_volume_m3, s1.payload_volume_m3),
        elapsed_time_s: (
            stages_nominal.raw * nominal_stack.lifetime,
            stages_with_margins.raw * effective.lifetime * stretch,
        ),
    })
}
