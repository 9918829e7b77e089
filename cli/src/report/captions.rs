//! Figure captions of the report page, keyed by the PNG's file name: what the figure shows and
//! what to look for. A figure written without an entry gets a caption that says so, which the
//! report test (`cli/tests/report_page.rs`) refuses.

/// Captions by figure file name.
pub const CAPTIONS: &[(&str, &str)] = &[
    (
        "paper_fig3_delta_v_vs_wet_mass.png",
        "Delta-V of 1 to 9 stages (markers, exact rocket equation) against the stages' wet mass (the paper's propulsion wet mass), beside a single stage of unlimited lifetime (dashed). Look for the first marker above the mission Delta-V line: the fewest stages that reach the target.",
    ),
    (
        "paper_fig4_delta_v_error.png",
        "Error of the paper's Delta-V approximation (eq 6) against the exact rocket equation per stage count, for this design's Isp and for 2500 s, and of eq 3 without fuel depletion. Read the error at this design's stage count: a few percent means eq 6 is good enough for sizing.",
    ),
    (
        "paper_fig5_stages_required.png",
        "Stages required against mission Delta-V: ceil(eq 7) and the exact numerical count, each stepping where N stages run out of Delta-V. Where the two steps part, the closed form asks for one stage more than the exact model; it never asks for fewer.",
    ),
    (
        "paper_fig6_thrust_lifetime_tradeoff.png",
        "Thrust (F/F0) needed against lifetime (L/L0) to reach 2.5 km/s with N stages: lines from eq 8, markers the exact boundary, one colour per N. A design reaches 2.5 km/s when it sits above the curve of its N; the gap between line and markers is the error of eq 8.",
    ),
    (
        "paper_fig7_firing_time_ratio.png",
        "Ratio of the staged to the un-staged firing time against mission Delta-V: eq 11 and the exact value (stages fired in turn). Below 1 the stack reaches that Delta-V sooner than one long-lived thruster; read the ratio at the mission Delta-V.",
    ),
    (
        "paper_fig8_delta_v_density.png",
        "Delta-V density with a normal lifetime scatter: the paper's 5 stages (Monte Carlo of the exact rocket equation with burned fuel, and eqs 14-15) beside the design's own count (its loaded tanks, which cut every lifetime longer than a tank: the density stops at the full-tank Delta-V). Eqs 14-15 linearise the rocket equation about mass-averaged stages; look at the offset of the means, and at how much of the design's normal curve lies beyond its full tanks.",
    ),
    (
        "paper_fig10_success_probability.png",
        "Probability of reaching the mission Delta-V with this design's stack against the standard deviation of the stage lifetime: paper eqs 14-16 (line), a Monte Carlo with burned fuel (markers) and the one success definition the checks use (dashed). Read the probability at this design's sigma (vertical line); a steep curve means the verdict hangs on the lifetime scatter.",
    ),
    (
        "thesis_fig3_16_mass_volume.png",
        "Mass and volume of the propulsion stack against stage count (thesis eqs 3.39-3.47), with the spacecraft's mass and volume as limits. The stack fits where both curves stay below their limit lines; look at this design's stage count.",
    ),
    (
        "thesis_fig3_22_optimal_firing_times.png",
        "Optimal firing time of each stage as a fraction of its lifetime (thesis eqs 3.77-3.89) at 2 km/s and at the mission Delta-V. Early stages run short and the last ones to their full lifetime: that backloading is where the saving comes from.",
    ),
    (
        "thesis_fig3_23_timing_savings.png",
        "Firing time saved by the optimal distribution over firing every stage for its full lifetime, against mission Delta-V. The saw-tooth comes from whole stage counts; read the saving at the mission Delta-V.",
    ),
    (
        "escape_spiral.png",
        "Escape spiral from the initial orbit, at equal scale on both axes, with the Moon's orbit and the Earth to scale. The trajectory should spiral out smoothly and leave on an open arc once it escapes.",
    ),
    (
        "escape_radius.png",
        "Orbit radius against time: the propagated trajectory and the analytical reference (thesis A.12). The two should agree until the last revolutions, where the reference stops being valid.",
    ),
    (
        "escape_thrust.png",
        "Radial and tangential thrust components of the pointing law against time. The radial share is thrust the law spends off the tangential direction.",
    ),
    (
        "escape_lqr_radius.png",
        "Radius of the LQR-guided escape against time with the reduced reference it tracks. The radius should stay on the reference; a growing gap means the controller saturates.",
    ),
    (
        "escape_lqr_thrust.png",
        "Thrust the LQR controller commands, as a fraction of the maximum, against normalised time (thesis Fig 4-21). Values pinned at 1 mean the controller is saturated.",
    ),
    (
        "escape_lqr_transfers.png",
        "LQR-guided MEO-to-GEO and LEO-to-GEO transfers at ten times the thrust, with their references (thesis Figs 4-6, 4-12). Each radius should follow its reference and settle on GEO.",
    ),
    (
        "escape_navigation_error.png",
        "Position estimation error of the EKF while the LQR flies MEO to GEO on its estimate, radial and along-track, against the filter's own 3-sigma bounds (thesis 4.2.2). A consistent filter keeps each error under its bound nearly all the time.",
    ),
    (
        "escape_mpc_meo_trajectory.png",
        "MPC-guided MEO-to-GEO transfer at ten times the thrust in the orbit plane, with its reference and both final positions marked (thesis Fig 4-8). The title gives the final angle between them; the spiral should lie on the reference.",
    ),
    (
        "escape_mpc_meo_thrust.png",
        "Radial and angular thrust the MPC applies on the MEO-to-GEO transfer, over the maximum (thesis Fig 4-9). The angular share carries the spiral; the spikes at the start and at arrival are the controller locking on; nothing may pass +-1.",
    ),
    (
        "escape_mpc_leo_trajectory.png",
        "MPC-guided LEO-to-GEO transfer with a four-orbit horizon, against its reference, final positions marked (thesis Fig 4-14). Where the thesis' LQR falls inward, this run should stay on the reference to GEO.",
    ),
    (
        "escape_mpc_leo_thrust.png",
        "Radial and angular thrust of the MPC on the LEO-to-GEO transfer, over the maximum (thesis Fig 4-15). The angular thrust should stay positive through the transfer (the thesis' LQR brakes and falls inward).",
    ),
    (
        "escape_mpc_navigation_error.png",
        "Position estimation error of the EKF while the MPC flies MEO to GEO on its estimate, radial and along-track, against the filter's 3-sigma bounds (thesis 4.2.2). As under LQR, each error should stay under its bound nearly all the time (a brief excursion is expected: a 3-sigma bound is not a hard limit).",
    ),
    (
        "degrade_fig9.png",
        "Total Delta-V density after the stage degrades (paper Fig 9): ejecting the degraded stage at once against holding it, then ejecting. The area right of the target line is the probability of success; the better policy has more of it.",
    ),
    (
        "fuse_voltage.png",
        "Capacitor voltage and terminal voltage after the ESR during the fusing discharge (thesis Fig 2-14). The gap between the curves is the drop across the ESR; the discharge ends when the last wire melts.",
    ),
    (
        "fuse_current.png",
        "Total fusing current and each wire's current against time. Parallel wires should carry equal shares (identical wires share one legend entry); a wire's current falls to zero when it melts.",
    ),
    (
        "fuse_temperature.png",
        "Temperature of the hottest point of each wire against time, with the melting point. A wire releases when its curve reaches the melting line; the time between the first and the last wire is the release skew.",
    ),
    (
        "fuse_profile.png",
        "Temperature along each wire at the moment of release, from the 1-D finite-volume model. The melt zone sits mid-wire, furthest from the clamped ends that conduct heat away; the title says whether the table's release time came from the lumped model instead.",
    ),
    (
        "fuse_esr_sweep.png",
        "Stage release time against the capacitor's ESR, with this design's ESR marked. Look at how close the design sits to the steep part of the curve, where a small rise in ESR makes the release much slower.",
    ),
    (
        "fuse_esr_sweep_not_fused.png",
        "Peak wire temperature at the ESR values where the capacitor does not fuse the wires, with the melting point. Every marker below the line is an ESR at which the stage would not release.",
    ),
    (
        "fuse_fig2_3.png",
        "Ultimate tensile strength against the energy density needed to melt the wire, per material (thesis Fig 2-3), with the Gamma = 10 line. Materials far above the line are strong for the energy they need to fuse.",
    ),
    (
        "fuse_fig2_4.png",
        "Energy a capacitor delivers into the wires against their resistance: the design's capacitor (solid) and the thesis' 50 J reference at 200 and 100 mOhm (dashed), with the sensible energy each material needs to fuse (thesis Fig 2-4) and the design's wires at their full-melt energy. A wire fuses where its marker lies below the curve of the capacitor used.",
    ),
    (
        "simulate_delta_v.png",
        "Delta-V delivered by the time-domain model (the FMU's) against mission time, and delivered plus what the remaining stages can still give. Success needs the dashed curve to stay above the target until the solid one reaches it.",
    ),
    (
        "simulate_mass.png",
        "Spacecraft mass against mission time. The slope is the propellant flow; each step is a stage dropped with its unburnt fuel.",
    ),
    (
        "simulate_radius.png",
        "Radius of the embedded planar orbit against mission time. It should grow steadily until escape.",
    ),
    (
        "eject_side_view.png",
        "Side view of the centres of mass of the ejected stage and the bus after release. The stage should leave along the stack axis; sideways drift is tip-off from a skewed release.",
    ),
    (
        "eject_clearance.png",
        "Clearance between the ejected stage and the stack after the first wire releases, on log axes so that the near-contact phase is visible, with the minimum reached and the requirement. The curve must stay above the requirement line throughout.",
    ),
    (
        "study_separation_hist.png",
        "Separation velocity of every run of the separation Monte Carlo. A narrow peak means the springs, not the tolerances, set the velocity.",
    ),
    (
        "study_tip_off_hist.png",
        "Tip-off rate of every run of the separation Monte Carlo, with its 99th percentile and the requirement. The check passes when the p99 line lies left of the requirement line.",
    ),
    (
        "study_tip_off_vs_skew.png",
        "Tip-off rate against the release skew between the wires, one marker per run. A rising cloud means the skew drives tip-off; the key numbers and study_summary.json rank every sampled input by rank correlation.",
    ),
    (
        "study_side_view.png",
        "Side view of the stage's centre of mass in one run of the study. The stage should leave along the stack axis; sideways motion is the tip-off.",
    ),
    (
        "modes_fig_2_5.png",
        "First natural frequency against the number of stages for each mechanism count and boundary (thesis Fig 2-5), with the requirement. Look where this design's stage count falls below the requirement line.",
    ),
    (
        "modes_psd_response.png",
        "Launch random-vibration input PSD and the response of the outer and the inner stage on the fixed base. The response peak at the first mode sets the wire load of the random-vibration check.",
    ),
    (
        "modes_shapes.png",
        "Axial shapes of the first modes along the stack, normalised to 1. The first mode moves the whole stack in phase; its largest spring stretch, at the base, is where the wires carry the most load.",
    ),
];

/// The caption of figure `path` (its file name looked up in [`CAPTIONS`]).
pub fn caption(path: &str) -> String {
    let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
    CAPTIONS.iter().find(|(f, _)| *f == name).map_or_else(
        || format!("Figure {name}: no caption is written for it yet."),
        |(_, c)| (*c).to_string(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn captions_are_sentences_with_one_entry_per_file() {
        for (i, (file, c)) in CAPTIONS.iter().enumerate() {
            assert!(file.ends_with(".png"), "{file}");
            assert!(
                c.len() > 60 && c.ends_with('.') && c.matches(". ").count() >= 1,
                "{file}: {c}"
            );
            assert!(CAPTIONS[..i].iter().all(|(f, _)| f != file), "{file} twice");
        }
        assert!(caption("mission/paper_fig3_delta_v_vs_wet_mass.png").starts_with("Delta-V of"));
        assert!(caption("x/unknown.png").contains("no caption"));
    }
}
