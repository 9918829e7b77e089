//! The design checks: each reads numbers out of one analysis and judges them against a limit with
//! a stated source. A check whose analysis did not run, or whose number is missing, is a FAIL
//! ("not evaluated"): an unverified design is not a passing one.

use super::{Check, Section, Verdict};
use crate::scenario::Scenario;
use crate::table::sig;

/// Builds every check of the report.
pub fn checks(s: &Scenario, sections: &[Section]) -> Vec<Check> {
    let find = |key: &str| sections.iter().find(|x| x.key == key);
    let mut out = Vec::new();
    if let Some(m) = find("mission") {
        mission(s, m, &mut out);
    }
    if let Some(d) = find("degrade") {
        degrade(d, &mut out);
    }
    if let Some(m) = find("simulate") {
        simulate(s, m, &mut out);
    }
    if let Some(f) = find("fuse") {
        fuse(f, &mut out);
    }
    if let Some(e) = find("eject") {
        eject(s, e, &mut out);
    }
    if let Some(st) = find("study") {
        study(s, st, &mut out);
    }
    if let Some(v) = find("modes") {
        modes(s, v, &mut out);
    }
    out
}

fn row(name: &str, verdict: Verdict, value: String, limit: String, source: &str) -> Check {
    Check { name: name.into(), verdict, value, limit, source: source.into() }
}

fn not_evaluated(name: &str, section: &Section, source: &str) -> Check {
    let why = match &section.result {
        Err(e) => format!("not evaluated: {e}"),
        Ok(_) => "not evaluated: number missing from the analysis output".into(),
    };
    row(name, Verdict::Fail, why, String::new(), source)
}

/// PASS when `value >= limit` (or `<=` with `at_most`), else FAIL.
fn at_least(name: &str, value: f64, limit: f64, unit: &str, source: &str) -> Check {
    let v = if value >= limit { Verdict::Pass } else { Verdict::Fail };
    row(
        name,
        v,
        format!("{} {unit}", sig(value, 4)),
        format!(">= {} {unit}", sig(limit, 4)),
        source,
    )
}

fn at_most(name: &str, value: f64, limit: f64, unit: &str, source: &str) -> Check {
    let v = if value <= limit { Verdict::Pass } else { Verdict::Fail };
    row(
        name,
        v,
        format!("{} {unit}", sig(value, 4)),
        format!("<= {} {unit}", sig(limit, 4)),
        source,
    )
}

fn mission(s: &Scenario, m: &Section, out: &mut Vec<Check>) {
    const DV: &str = "Delta-V capability vs mission target";
    const DV_SRC: &str =
        "exact rocket equation per stage; target: paper eq 26 (escape) or scenario";
    match (m.num("/delta_v_capability_m_s/exact_scenario_count"), m.num("/delta_v_m_s")) {
        (Some(cap), Some(target)) => out.push(at_least(DV, cap, target, "m/s", DV_SRC)),
        _ => out.push(not_evaluated(DV, m, DV_SRC)),
    }

    const MG: &str = "Stages vs stages needed with system margins";
    const MG_SRC: &str = "margins tables 5 and 11 (duty cycle, missed thrust, propellant reserve)";
    match m.num("/margins/stages_with_margins") {
        Some(need) => {
            let have = f64::from(s.stages.count);
            let v = if have >= need { Verdict::Pass } else { Verdict::Warn };
            out.push(row(
                MG,
                v,
                format!("{have} stages"),
                format!(
                    ">= {need} stages (nominal {})",
                    m.num("/margins/stages_nominal").unwrap_or(f64::NAN)
                ),
                MG_SRC,
            ));
        }
        None => out.push(not_evaluated(MG, m, MG_SRC)),
    }

    const SP: &str = "Probability of reaching the mission Delta-V";
    const SP_SRC: &str = "paper eqs 14-15 (normal Delta-V distribution from the lifetime spread)";
    match m.num("/success/probability") {
        Some(p) => out.push(at_least(SP, p, s.requirements.success_probability, "", SP_SRC)),
        None => out.push(not_evaluated(SP, m, SP_SRC)),
    }

    const VOL: &str = "Stack volume vs spacecraft form factor";
    const VOL_SRC: &str = "thesis eqs 3.43-3.47 with the published component heights";
    match m.num("/sizing/system_volume_u") {
        Some(v) => out.push(at_most(VOL, v, s.spacecraft.volume_u, "U", VOL_SRC)),
        None => out.push(not_evaluated(VOL, m, VOL_SRC)),
    }

    const MASS: &str = "Stack wet mass vs spacecraft mass";
    const MASS_SRC: &str = "thesis eqs 3.39-3.42; payload = initial mass - stack";
    match (m.num("/sizing/system_mass_kg"), m.num("/sizing/payload_mass_kg")) {
        (Some(mass), Some(payload)) => {
            let v = if payload > 0.0 { Verdict::Pass } else { Verdict::Fail };
            out.push(row(
                MASS,
                v,
                format!("{} kg (payload left {} kg)", sig(mass, 4), sig(payload, 4)),
                format!("< {} kg", sig(s.spacecraft.initial_mass_kg, 4)),
                MASS_SRC,
            ));
        }
        _ => out.push(not_evaluated(MASS, m, MASS_SRC)),
    }
}

fn degrade(d: &Section, out: &mut Vec<Check>) {
    const NAME: &str = "Degraded stage 1 (75 % thrust after 100 h): hold-and-eject success";
    const SRC: &str = "paper eqs 17-22, Monte Carlo of paper Fig 9";
    let Some(p) = d.num("/monte_carlo/hold_and_eject/success_probability") else {
        out.push(not_evaluated(NAME, d, SRC));
        return;
    };
    // Eq 22's hold guarantees the 3-sigma margin only if the stage can fire that long; past its
    // remaining life the Monte Carlo holds to end of life, and the probability is what is left.
    let hold = match (d.num("/decision/hold_time_s"), d.num("/max_hold_time_s")) {
        (Some(need), Some(max)) if need > max => format!(
            " (eq 22 asks a {} h hold, the stage has {} h left: held to end of life)",
            sig(need / 3600.0, 4),
            sig(max / 3600.0, 4)
        ),
        (Some(need), Some(_)) => format!(" (hold {} h, eq 22)", sig(need / 3600.0, 4)),
        _ => String::new(),
    };
    let v = if p >= 0.99 { Verdict::Pass } else { Verdict::Warn };
    out.push(row(NAME, v, format!("{}{hold}", sig(p, 4)), ">= 0.99".into(), SRC));
}

fn simulate(s: &Scenario, m: &Section, out: &mut Vec<Check>) {
    const SRC: &str =
        "staging::model (the FMU's model): staging sequence with fuse and charge times";
    if s.mission.target == crate::scenario::Target::Escape && s.orbit.enabled {
        const NAME: &str = "Escape reached in the time-domain model with its orbit";
        match m.get("/escape_time_s") {
            Some(v) if v.is_f64() => out.push(row(
                NAME,
                Verdict::Pass,
                format!("after {} days", sig(v.as_f64().unwrap_or(f64::NAN) / 86_400.0, 4)),
                "specific energy reaches 0 before the stack is spent".into(),
                SRC,
            )),
            Some(_) => out.push(row(
                NAME,
                Verdict::Fail,
                "no escape".into(),
                "specific energy reaches 0 before the stack is spent".into(),
                SRC,
            )),
            None => out.push(not_evaluated(NAME, m, SRC)),
        }
    } else {
        const NAME: &str = "Delta-V delivered by the time-domain model";
        match (m.num("/final/delta_v_m_s"), m.num("/delta_v_target_m_s")) {
            (Some(dv), Some(target)) => out.push(at_least(NAME, dv, target, "m/s", SRC)),
            _ => out.push(not_evaluated(NAME, m, SRC)),
        }
    }
}

fn fuse(f: &Section, out: &mut Vec<Check>) {
    const FUSES: &str = "Capacitor fuses the stage's wires";
    const SRC: &str = "thesis 2.1.1/2.4.1; lumped electrothermal transient with ESR";
    match (f.get("/check/fuses").and_then(|v| v.as_bool()), f.num("/check/release_time_s")) {
        (Some(true), Some(t)) => out.push(row(
            FUSES,
            Verdict::Pass,
            format!("released after {} ms", sig(t * 1e3, 3)),
            "all wires melt within the time limit".into(),
            SRC,
        )),
        (Some(false), _) => out.push(row(
            FUSES,
            Verdict::Fail,
            format!(
                "does not fuse (peak {} K)",
                sig(f.num("/outcome/peak_temperature_k").unwrap_or(f64::NAN), 4)
            ),
            "all wires melt within the time limit".into(),
            SRC,
        )),
        _ => out.push(not_evaluated(FUSES, f, SRC)),
    }

    const EN: &str = "Fuse energy margin (available to wires / needed)";
    const EN_SRC: &str = "thesis eq 2.2 energy to melt; Fig 2-4 energy available behind the ESR";
    match f.num("/check/energy_margin") {
        Some(r) => {
            let v = if r >= 2.0 {
                Verdict::Pass
            } else if r >= 1.0 {
                Verdict::Warn
            } else {
                Verdict::Fail
            };
            out.push(row(
                EN,
                v,
                format!("{} x", sig(r, 3)),
                ">= 2 x (>= 1 x fuses at all)".into(),
                EN_SRC,
            ));
        }
        None => out.push(not_evaluated(EN, f, EN_SRC)),
    }

    const HOLD: &str = "Wires hold the static spring and handling load";
    const HOLD_SRC: &str =
        "wire UTS x area (thesis 2.1: ~16 N for SS304 0.203 mm) with safety factor";
    match f.num("/check/load_margin") {
        Some(m) => {
            let v = if m >= 0.0 { Verdict::Pass } else { Verdict::Fail };
            out.push(row(
                HOLD,
                v,
                format!("margin of safety {}", sig(m, 3)),
                ">= 0".into(),
                HOLD_SRC,
            ));
        }
        None => out.push(not_evaluated(HOLD, f, HOLD_SRC)),
    }
}

fn modes(s: &Scenario, v: &Section, out: &mut Vec<Check>) {
    const SRC: &str = "thesis eq 2.3 chain, Fig 2-5; requirement from the scenario";
    let cases = v.get("/first_mode_check").and_then(|c| c.as_array()).cloned().unwrap_or_default();
    if cases.is_empty() {
        out.push(not_evaluated("First natural frequency", v, SRC));
    }
    for c in &cases {
        let boundary = c.get("boundary").and_then(|b| b.as_str()).unwrap_or("?");
        let name = format!("First natural frequency, {boundary} boundary");
        match c.get("first_mode_hz").and_then(|f| f.as_f64()) {
            Some(f) => out.push(at_least(&name, f, s.requirements.first_mode_hz, "Hz", SRC)),
            None => out.push(not_evaluated(&name, v, SRC)),
        }
    }

    const RV: &str = "Fuse wires hold the random-vibration load (worst interface)";
    const RV_SRC: &str =
        "Miles' equation (3 sigma) and modal superposition on the GEVS qualification PSD";
    let worst = v.get("/random_vibration/interfaces").and_then(|i| i.as_array()).and_then(|list| {
        list.iter()
            .filter_map(|i| Some((i.get("margin_of_safety")?.as_f64()?, i)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    });
    match worst {
        Some((mos, i)) => {
            let load = i.get("peak_tension_n").and_then(|x| x.as_f64()).unwrap_or(f64::NAN);
            let hold = i.get("holding_strength_n").and_then(|x| x.as_f64()).unwrap_or(f64::NAN);
            let verdict = if mos >= 0.0 { Verdict::Pass } else { Verdict::Fail };
            out.push(row(
                RV,
                verdict,
                format!("MoS {} ({} N peak vs {} N held)", sig(mos, 3), sig(load, 4), sig(hold, 4)),
                "MoS >= 0".into(),
                RV_SRC,
            ));
        }
        None => out.push(not_evaluated(RV, v, RV_SRC)),
    }
}

fn eject(s: &Scenario, e: &Section, out: &mut Vec<Check>) {
    const NAME: &str = "Separation velocity, nominal release";
    const SRC: &str = "MuJoCo ejection; limit from the scenario (deployer practice)";
    match e.num("/ejections/0/result/separation_velocity_m_s") {
        Some(v) => {
            out.push(at_least(NAME, v, s.requirements.min_separation_velocity_m_s, "m/s", SRC))
        }
        None => out.push(not_evaluated(NAME, e, SRC)),
    }
    const XC: &str = "MuJoCo-rapier cross-check of the nominal ejection";
    const XC_SRC: &str =
        "rapier3d-f64 on the same design; tolerances 1 % (velocity), 5 % (tip-off)";
    let c = "/ejections/0/cross_check";
    match (
        e.num(&format!("{c}/separation_velocity_m_s/rel_diff")),
        e.get(&format!("{c}/separation_velocity_m_s/agrees")).and_then(|v| v.as_bool()),
        e.get(&format!("{c}/tip_off_deg_s/agrees")).and_then(|v| v.as_bool()),
    ) {
        (Some(dv), Some(v_ok), Some(tip_ok)) => {
            let tip = match e.num(&format!("{c}/tip_off_deg_s/rel_diff")) {
                Some(r) => format!("tip-off {} %", sig(r * 100.0, 2)),
                None => format!(
                    "tip-off {} deg/s apart (near zero)",
                    sig(e.num(&format!("{c}/tip_off_deg_s/abs_diff")).unwrap_or(f64::NAN), 2)
                ),
            };
            let v = if v_ok && tip_ok { Verdict::Pass } else { Verdict::Warn };
            let value = format!("velocity {} %, {tip}", sig(dv * 100.0, 2));
            out.push(row(XC, v, value, "engines agree within tolerance".into(), XC_SRC));
        }
        _ => out.push(not_evaluated(XC, e, XC_SRC)),
    }
}

fn study(s: &Scenario, st: &Section, out: &mut Vec<Check>) {
    const SRC: &str = "Monte Carlo separation study (MuJoCo); limit from the scenario";
    const TIP: &str = "Tip-off rate of the ejected stage, 99th percentile";
    match st.num("/tip_off_deg_s/p99") {
        Some(v) => out.push(at_most(TIP, v, s.requirements.tip_off_deg_s, "deg/s", SRC)),
        None => out.push(not_evaluated(TIP, st, SRC)),
    }
    const CLR: &str = "Minimum stage-bus clearance, 1st percentile";
    match st.num("/min_clearance_m/p01") {
        Some(v) => out.push(at_least(CLR, v * 1e3, s.requirements.min_clearance_mm, "mm", SRC)),
        None => out.push(not_evaluated(CLR, st, SRC)),
    }
    const RE: &str = "Re-contact probability";
    match st.num("/recontact_probability") {
        Some(p) => {
            let v = if p == 0.0 { Verdict::Pass } else { Verdict::Fail };
            let runs = st.num("/assumptions/runs").unwrap_or(f64::NAN);
            out.push(row(RE, v, format!("{} ({runs} runs)", sig(p, 3)), "0".into(), SRC));
        }
        None => out.push(not_evaluated(RE, st, SRC)),
    }
}
