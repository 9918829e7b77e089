//! Thesis Table 4.2: missions to near-Earth asteroids from GEO, recomputed from its Delta-V
//! column for the minimum and the target iEPS performance (thesis section 4.1; stage counts from
//! paper eq 7 rounded up, sizing from thesis eqs 3.39-3.47).

use crate::{Design, DesignError};
use serde::{Deserialize, Serialize};
use staging::analytic::StageStack;
use staging::sizing::{self, MissionDesign, StageHardware};

/// What to compute (the `stagesim nea` flags).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(default, deny_unknown_fields)]
pub struct NeaRequest {
    /// Stage dry mass used for both performance levels, kg (the thesis' target-performance
    /// payload masses correspond to 0.2 kg; its stated value is 0.1 kg).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = NeaRequest::default().dry_mass_kg, value_name = "KG"))]
    pub dry_mass_kg: f64,
}

impl Default for NeaRequest {
    fn default() -> Self {
        Self { dry_mass_kg: 0.1 }
    }
}

/// One performance level's design for an asteroid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NeaDesign {
    /// Paper eq 7 before rounding up.
    pub stages_eq7_raw: f64,
    /// Paper eq 7 rounded up: the stages the thesis sizes.
    pub stages: u32,
    /// Fewest stages whose rocket equation per stage (each burning `F L / c`) reaches the
    /// Delta-V; `None` when the stages that fit cannot.
    pub stages_exact: Option<u32>,
    /// Propulsion system mass of `stages`, kg.
    pub system_mass_kg: f64,
    /// Propulsion system volume, U.
    pub system_volume_u: f64,
    /// What is left of the spacecraft's mass, kg.
    pub payload_mass_kg: f64,
    /// What is left of the spacecraft's volume, U.
    pub payload_volume_u: f64,
    /// Staged firing time `N_raw L` (paper eq 10), s.
    pub firing_time_s: f64,
}

impl From<&MissionDesign> for NeaDesign {
    fn from(m: &MissionDesign) -> Self {
        Self {
            stages_eq7_raw: m.stages.raw,
            stages: m.stages.rounded,
            stages_exact: m.stages_exact,
            system_mass_kg: m.sizing.system_mass_kg,
            system_volume_u: m.sizing.system_volume_u(),
            payload_mass_kg: m.sizing.payload_mass_kg,
            payload_volume_u: m.sizing.payload_volume_u(),
            firing_time_s: m.firing_time_s,
        }
    }
}

/// What the thesis printed for a row, minimum and target performance (kept to compare, never
/// used to compute).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NeaPublished {
    /// Stages.
    pub stages: [u32; 2],
    /// Payload mass, kg.
    pub payload_mass_kg: [f64; 2],
    /// Payload volume, U.
    pub payload_volume_u: [f64; 2],
}

/// One asteroid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NeaRow {
    /// Designation.
    pub asteroid: &'static str,
    /// Delta-V from GEO to rendezvous (the thesis' column, taken as data), m/s.
    pub delta_v_m_s: f64,
    /// With minimum-performance stages.
    pub minimum: NeaDesign,
    /// With target-performance stages.
    pub target: NeaDesign,
    /// The thesis' values.
    pub published: NeaPublished,
    /// Next closest approaches the thesis lists.
    pub next_approaches: &'static [&'static str],
}

/// Thesis Table 4.2 recomputed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Nea {
    /// The rows, in the thesis' order.
    pub rows: Vec<NeaRow>,
    /// What the numbers assume.
    pub assumptions: [&'static str; 5],
    /// The scenario's spacecraft mass, kg.
    pub spacecraft_mass_kg: f64,
    /// The scenario's spacecraft volume, U.
    pub spacecraft_volume_u: f64,
    /// Stage dry mass of both performance levels, kg.
    pub stage_dry_mass_kg: f64,
}

/// Thesis Table 4.2 on the design's spacecraft mass and envelope.
///
/// # Errors
/// [`DesignError::Option`] for a dry mass that is not finite and positive;
/// [`DesignError::Sizing`] when the sizing rejects the values.
pub fn nea(d: &Design, o: &NeaRequest) -> Result<Nea, DesignError> {
    let dry = o.dry_mass_kg;
    if !(dry.is_finite() && dry > 0.0 && dry < d.spacecraft.initial_mass_kg) {
        return Err(DesignError::Option {
            name: "--dry-mass-kg",
            value: dry.to_string(),
            accepted: format!(
                "a finite stage dry mass > 0 and below the spacecraft's {} kg",
                d.spacecraft.initial_mass_kg
            ),
        });
    }
    let m0 = d.spacecraft.initial_mass_kg;
    let mut minimum = StageStack::baseline();
    let mut target = StageStack::target_performance();
    for st in [&mut minimum, &mut target] {
        st.initial_mass = m0;
        st.stage_dry_mass = dry;
    }
    let rows = sizing::nea_table(&minimum, &target, &StageHardware::ieps(), &d.envelope())?;
    Ok(Nea {
        rows: rows
            .iter()
            .map(|r| {
                let p = &r.target;
                NeaRow {
                    asteroid: p.name,
                    delta_v_m_s: p.delta_v_m_s,
                    minimum: (&r.minimum).into(),
                    target: (&r.target_performance).into(),
                    published: NeaPublished {
                        stages: [p.published_stages.0, p.published_stages.1],
                        payload_mass_kg: [
                            p.published_payload_mass_kg.0,
                            p.published_payload_mass_kg.1,
                        ],
                        payload_volume_u: [
                            p.published_payload_volume_u.0,
                            p.published_payload_volume_u.1,
                        ],
                    },
                    next_approaches: p.next_approaches,
                }
            })
            .collect(),
        assumptions: [
            "Delta-V column of thesis Table 4.2 taken as data (2.67 km/s escape + JPL SBDT low-thrust estimate)",
            "stages: paper eq 7 rounded up; exact = rocket equation per stage burning F L / c",
            "minimum: 0.64 mN, 1000 s, 500 h; target: 2.56 mN, 2500 s, 1000 h; stage dry mass as --dry-mass-kg",
            "sizing: thesis eqs 3.39-3.47 with the published iEPS component heights, on the scenario's spacecraft mass and volume",
            "the thesis prints 2.69 kg target payload: that needs 0.2 kg dry stages; 0.1 kg gives 2.89 kg",
        ],
        spacecraft_mass_kg: m0,
        spacecraft_volume_u: d.spacecraft.volume_u,
        stage_dry_mass_kg: dry,
    })
}
