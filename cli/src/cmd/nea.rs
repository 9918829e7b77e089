//! `stagesim nea`: thesis Table 4.2 (missions to near-Earth asteroids from GEO), rendered from
//! [`review::analysis::nea`].

use crate::Context;
use crate::table::{Table, sig};
use anyhow::{Context as _, Result};
use review::analysis::nea::{self, NeaRequest};

/// Reproduce thesis Table 4.2: stages, payload mass and volume for each near-Earth asteroid.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    options: NeaRequest,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let n = nea::nea(ctx.design()?, &args.options).context("thesis Table 4.2")?;
    if ctx.json {
        return ctx.print_json(&n);
    }
    let mut t = Table::new(
        format!(
            "thesis Table 4.2: near-Earth asteroids from GEO ({} kg, {} U, stage dry mass {} kg); computed (published)",
            n.spacecraft_mass_kg, n.spacecraft_volume_u, n.stage_dry_mass_kg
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
    for r in &n.rows {
        let p = &r.published;
        let ex = |o: Option<u32>| o.map_or("-".to_string(), |v| v.to_string());
        t.row([
            r.asteroid.to_string(),
            sig(r.delta_v_m_s / 1e3, 3),
            format!("{}-{} ({}-{})", r.minimum.stages, r.target.stages, p.stages[0], p.stages[1]),
            format!("{}-{}", ex(r.minimum.stages_exact), ex(r.target.stages_exact)),
            format!(
                "{:.2}-{:.2} ({:.2}-{:.2})",
                r.minimum.payload_mass_kg,
                r.target.payload_mass_kg,
                p.payload_mass_kg[0],
                p.payload_mass_kg[1]
            ),
            format!(
                "{:.2}-{:.2} ({:.2}-{:.2})",
                r.minimum.payload_volume_u,
                r.target.payload_volume_u,
                p.payload_volume_u[0],
                p.payload_volume_u[1]
            ),
            r.next_approaches.first().copied().unwrap_or("").to_string(),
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
