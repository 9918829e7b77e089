//! What `stagesim scenario --check` names before any costly analysis: the checks a resolved
//! design will fail that the closed forms and the lumped fuse transient already show (the
//! separation study and the launch vibration need the full review, [`crate::report`]).

use crate::design::Design;
use staging::constants::HOUR;
use staging::exact;

/// What a valid design already shows it will fail from its quick analyses (milliseconds): a
/// stack that does not fit the spacecraft (thesis eqs 3.39-3.47), a stack short of the mission
/// Delta-V at mean lifetimes or of the success requirement, a release circuit that cannot
/// release a stage, wires the static load breaks, a capacitor beyond its ratings or too slow to
/// recharge, no springs. The separation study and the launch vibration need the full review.
pub fn findings(d: &Design) -> Vec<String> {
    let mut out = Vec::new();
    let fit = crate::analysis::mission::stack_fit(d, d.stack.count);
    if let Some(why) = fit.why_not {
        out.push(format!(
            "{why} (the review's stack checks fail; `stagesim mission` sizes the stack)"
        ));
    }
    let target = d.mission.delta_v_target_m_s;
    if let Ok(cap) = exact::delta_v(&d.stage_stack(), exact::FuelModel::Loaded)
        && cap < target
    {
        out.push(format!(
            "the {} stage(s) give {cap:.1} m/s at mean lifetimes (exact rocket equation) against \
             the mission's {target:.1} m/s: the Delta-V and success checks fail (`stages.count = \
             \"auto\"` sizes the stack to the success requirement)",
            d.stack.count
        ));
    }
    let need = d.requirements.success_probability;
    let p = crate::analysis::success::probability_at_start(&d.model_parameters());
    if p < need {
        out.push(format!(
            "the stages reach the mission Delta-V with probability {p:.5} (exact law of the \
             loaded stages), below the required {need}: the success check fails"
        ));
    }
    if let Some(why) = crate::analysis::fuse::series_string(&d.fuse_design()) {
        out.push(format!("{why}: simulate, eject and study refuse this design"));
        return out;
    }
    let quick = crate::analysis::fuse::FuseOptions {
        solver: thermal_fuse::SolverOptions::default(),
        ..Default::default()
    };
    let Ok(f) = crate::analysis::fuse::fuse(d, &quick) else { return out };
    if let Some(why) = &f.release.why_not {
        out.push(format!("the capacitor cannot release a stage: {why} (`stagesim fuse`)"));
    }
    let (w, e) = (&f.wire_load, &f.electronics);
    if f.check.load_margin < 0.0 {
        out.push(format!(
            "the wires hold {:.2} N each with the safety factor, the static load is {:.2} N \
             ({} governs): the wire-load check fails",
            f.check.weakest_wire_holding_n / f.options.safety_factor,
            w.load_per_wire_n,
            w.governed_by
        ));
    }
    if !e.within_voltage() {
        out.push(format!(
            "the capacitor is charged to {} V, above {:.3} V ({} x its {} V rating): the \
             capacitor-voltage check fails",
            e.charge_voltage_v,
            e.voltage_limit_v,
            d.requirements.capacitor_voltage_derating,
            e.rated_voltage_v
        ));
    }
    if !e.within_pulse_rating() {
        out.push(format!(
            "the fusing pulse peaks at {:.2} A, above the capacitor's {:.2} A pulse rating: the \
             capacitor-current check fails",
            e.peak_current_a, e.pulse_current_rating_a
        ));
    }
    let charge = e.longest_charge_s();
    if !e.recharged_in_time() {
        out.push(format!(
            "charging the capacitor takes {:.4} h, longer than a stage fires ({:.4} h): the \
             capacitor-recharge check fails",
            charge / HOUR,
            e.shortest_stage_firing_s / HOUR
        ));
    }
    for why in e.not_a_part() {
        out.push(format!("the capacitor is not a part: {why}: the capacitor-part check fails"));
    }
    if d.springs.per_interface == 0 {
        out.push(
            "no ejection springs: eject, study and the vibration model of the stack cannot run"
                .into(),
        );
    }
    out
}
