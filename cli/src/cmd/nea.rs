//! `stagesim nea`: thesis Table 4.2 (missions to near-Earth asteroids from GEO) recomputed from
//! its Delta-V column for the minimum and target iEPS performance.

use crate::Context;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use serde_json::json;
use staging::analytic::StageStack;
use staging::sizing::{self, StageHardware};

/// Reproduce thesis Table 4.2: stages, payload mass and volume for each near-Earth asteroid.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Stage dry mass used for both performance levels, kg (the thesis' target-performance
    /// payload masses correspond to 0.2 kg; its stated value is 0.1 kg).
    #[arg(long, default_value_t = 0.1, value_name = "KG")]
    dry_mass_kg: f64,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let s = &ctx.scenario;
    let m0 = s.spacecraft.initial_mass_kg;
    let mut minimum = StageStack::baseline();
    let mut target = StageStack::target_performance();
    for st in [&mut minimum, &mut target] {
        st.initial_mass = m0;
        st.stage_dry_mass = args.dry_mass_kg;
    }
    let hw = StageHardware::ieps();
    let env = ctx.design()?.envelope();
    let rows = sizing::nea_table(&minimum, &target, &hw, &env).context("thesis Table 4.2")?;

    if ctx.json {
        let out: Vec<_> = rows
            .iter()
            .map(|r| {
                let d = |m: &sizing::MissionDesign| {
                    json!({
                        "stages_eq7_raw": m.stages.raw,
                        "stages": m.stages.rounded,
                        "stages_exact": m.stages_exact,
                        "system_mass_kg": m.sizing.system_mass_kg,
                        "system_volume_u": m.sizing.system_volume_u(),
                        "payload_mass_kg": m.sizing.payload_mass_kg,
                        "payload_volume_u": m.sizing.payload_volume_u(),
                        "firing_time_s": m.firing_time_s,
                    })
                };
                json!({
                    "asteroid": r.target.name,
                    "delta_v_m_s": r.target.delta_v_m_s,
                    "minimum": d(&r.minimum),
                    "target": d(&r.target_performance),
                    "published": {
                        "stages": [r.target.published_stages.0, r.target.published_stages.1],
                        "payload_mass_kg": [r.target.published_payload_mass_kg.0, r.target.published_payload_mass_kg.1],
                        "payload_volume_u": [r.target.published_payload_volume_u.0, r.target.published_payload_volume_u.1],
                    },
                    "next_approaches": r.target.next_approaches,
                })
            })
            .collect();
        return ctx.print_json(&json!({
            "rows": out,
            "assumptions": [
                "Delta-V column of thesis Table 4.2 taken as data (2.67 km/s escape + JPL SBDT low-thrust estimate)",
                "stages: paper eq 7 rounded up; exact = rocket equation per stage burning F L / c",
                "minimum: 0.64 mN, 1000 s, 500 h; target: 2.56 mN, 2500 s, 1000 h; stage dry mass as --dry-mass-kg",
                "sizing: thesis eqs 3.39-3.47 with the published iEPS component heights, on the scenario's spacecraft mass and volume",
                "the thesis prints 2.69 kg target payload: that needs 0.2 kg dry stages; 0.1 kg gives 2.89 kg",
            ],
            "spacecraft_mass_kg": m0,
            "stage_dry_mass_kg": args.dry_mass_kg,
        }));
    }

    let mut t = Table::new(
        format!(
            "thesis Table 4.2: near-Earth asteroids from GEO ({} kg, {} U, stage dry mass {} kg); computed (published)",
            m0, s.spacecraft.volume_u, args.dry_mass_kg
        ),
        &[
            "asteroid",
            "Delta-V km/s",
            "stages min-target",
            "exact",
            "payload kg",
            "payload U",
            "next approach",
        ],
    );
    for r in &rows {
        let p = &r.target;
        let ex = |o: Option<u32>| o.map_or("-".to_string(), |v| v.to_string());
        t.row([
            p.name.to_string(),
            sig(p.delta_v_m_s / 1e3, 3),
            format!(
                "{}-{} ({}-{})",
                r.minimum.stages.rounded,
                r.target_performance.stages.rounded,
                p.published_stages.0,
                p.published_stages.1
            ),
            format!("{}-{}", ex(r.minimum.stages_exact), ex(r.target_performance.stages_exact)),
            format!(
                "{:.2}-{:.2} ({:.2}-{:.2})",
                r.minimum.sizing.payload_mass_kg,
                r.target_performance.sizing.payload_mass_kg,
                p.published_payload_mass_kg.0,
                p.published_payload_mass_kg.1
            ),
            format!(
                "{:.2}-{:.2} ({:.2}-{:.2})",
                r.minimum.sizing.payload_volume_u(),
                r.target_performance.sizing.payload_volume_u(),
                p.published_payload_volume_u.0,
                p.published_payload_volume_u.1
            ),
            p.next_approaches.first().copied().unwrap_or("").to_string(),
        ]);
    }
    t.print();
    println!(
        "stage counts: paper eq 7 rounded up, as the thesis sizes them; 'exact' is the fewest stages whose \
         rocket equation per stage (each burning F L / c) reaches the Delta-V (fewer where eq 7's \
         conservative closed form asks for more); payloads are for eq 7's count. The thesis' target payload \
         mass 2.69 kg follows with 0.2 kg dry stages (try --dry-mass-kg 0.2)"
    );
    Ok(())
}
