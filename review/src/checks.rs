//! The design checks: each reads typed fields of one analysis and judges them against a limit
//! with a stated source, so a renamed field fails to compile instead of turning a check into "not
//! evaluated". A check whose analysis did not run is FAIL ("not evaluated"): an unverified design
//! is not a passing one. A check that does not apply to the design (no elastic mode) is N/A; a
//! statistical check on too few runs to resolve its limit is WARN "not resolved".

use crate::analysis::modes::ModesAnalysis;
use crate::design::Design;
use crate::format::sig_trim as sig;
use crate::report::{Outcome, ReviewOptions, Sections};
use crate::scenario::Target;
use serde::Serialize;
use staging::constants::{DAY, HOUR, J_PER_WH};
use vibration::Boundary;

/// Verdict of one design check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// Meets the limit.
    #[serde(rename = "PASS")]
    Pass,
    /// Meets the hard limit but not a recommended one, or not resolved by the sample size.
    #[serde(rename = "WARN")]
    Warn,
    /// Does not meet the limit, or could not be evaluated.
    #[serde(rename = "FAIL")]
    Fail,
    /// Does not apply to this design.
    #[serde(rename = "N/A")]
    NotApplicable,
}

impl Verdict {
    /// Upper-case text.
    pub fn text(self) -> &'static str {
        match self {
            Self::Pass => "PASS",
            Self::Warn => "WARN",
            Self::Fail => "FAIL",
            Self::NotApplicable => "N/A",
        }
    }
}

/// One row of the design-check summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// Stable identifier (`delta-v-capability`, ...).
    pub id: String,
    /// The section whose analysis it judges (a key of [`crate::report::SECTIONS`]).
    pub section: &'static str,
    /// What is checked.
    pub name: String,
    /// The verdict.
    pub verdict: Verdict,
    /// The value found, in `unit` (`None` when not evaluated).
    pub value: Option<f64>,
    /// The limit, in `unit` (`None` for a pass/fail property).
    pub limit: Option<f64>,
    /// Unit of `value` and `limit` (empty for a ratio or count).
    pub unit: &'static str,
    /// The value as a reader sees it, with context.
    pub value_text: String,
    /// The limit as a reader sees it.
    pub limit_text: String,
    /// Where the limit (and the method) comes from.
    pub source: &'static str,
    /// What would fix a FAIL or WARN row ([`crate::fix`]; `None` until computed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fix: Option<crate::fix::Fix>,
}

struct Builder {
    out: Vec<Check>,
    /// The section the rows pushed now judge.
    section: &'static str,
}

impl Builder {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        id: &str,
        name: impl Into<String>,
        verdict: Verdict,
        value: Option<f64>,
        limit: Option<f64>,
        unit: &'static str,
        value_text: String,
        limit_text: String,
        source: &'static str,
    ) {
        self.out.push(Check {
            id: id.into(),
            section: self.section,
            name: name.into(),
            verdict,
            value,
            limit,
            unit,
            value_text,
            limit_text,
            source,
            fix: None,
        });
    }

    /// PASS when `value >= limit`, else FAIL.
    fn at_least(
        &mut self,
        id: &str,
        name: &str,
        v: f64,
        lim: f64,
        unit: &'static str,
        src: &'static str,
    ) {
        self.compare(id, name, v, lim, unit, src, true);
    }

    /// PASS when `value <= limit`, else FAIL.
    fn at_most(
        &mut self,
        id: &str,
        name: &str,
        v: f64,
        lim: f64,
        unit: &'static str,
        src: &'static str,
    ) {
        self.compare(id, name, v, lim, unit, src, false);
    }

    /// PASS when `v` is on the right side of `lim` (`>=` with `at_least`, else `<=`), else FAIL.
    #[allow(clippy::too_many_arguments)]
    fn compare(
        &mut self,
        id: &str,
        name: &str,
        v: f64,
        lim: f64,
        unit: &'static str,
        src: &'static str,
        at_least: bool,
    ) {
        let (meets, op) = if at_least { (v >= lim, ">=") } else { (v <= lim, "<=") };
        let u = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        let verdict = if meets { Verdict::Pass } else { Verdict::Fail };
        let (value, limit) = (format!("{}{u}", sig(v, 4)), format!("{op} {}{u}", sig(lim, 4)));
        self.push(id, name, verdict, Some(v), Some(lim), unit, value, limit, src);
    }

    /// A margin of safety: PASS when `>= 0`, else FAIL; `text` describes it.
    fn margin(&mut self, id: &str, name: &str, mos: f64, text: String, src: &'static str) {
        let verdict = if mos >= 0.0 { Verdict::Pass } else { Verdict::Fail };
        self.push(id, name, verdict, Some(mos), Some(0.0), "", text, "MoS >= 0".into(), src);
    }

    /// The analysis' result, or `None` after marking every one of its checks (`id`, `name`,
    /// source) FAIL "not evaluated".
    fn ran<'a, T>(
        &mut self,
        o: &'a Outcome<T>,
        rows: &[(&str, &str, &'static str)],
    ) -> Option<&'a T> {
        let r = o.ok();
        if r.is_none() {
            self.not_run(o, rows);
        }
        r
    }

    /// Marks every check of `rows` FAIL "not evaluated" with the analysis' error.
    fn not_run<T>(&mut self, o: &Outcome<T>, rows: &[(&str, &str, &'static str)]) {
        for &(id, name, src) in rows {
            self.not_evaluated(id, name, o, src);
        }
    }

    /// FAIL "not evaluated" with the analysis' error (N/A when a partial review skipped it).
    fn not_evaluated<T>(&mut self, id: &str, name: &str, o: &Outcome<T>, src: &'static str) {
        let skipped = matches!(o, Outcome::Skipped);
        let why = match o {
            Outcome::Skipped => "not run in this partial review",
            _ => o.error().unwrap_or("number missing from the analysis"),
        };
        self.push(
            id,
            name,
            if skipped { Verdict::NotApplicable } else { Verdict::Fail },
            None,
            None,
            "",
            format!("not evaluated: {why}"),
            String::new(),
            src,
        );
    }
}

/// Runs needed before a 1st/99th percentile is resolved (at least one run beyond each tail).
pub const PERCENTILE_RUNS: usize = 200;
/// Runs needed before zero re-contacts support "below 1 %" (rule of three: 95 % bound 3 / N).
pub const RECONTACT_RUNS: usize = 300;

/// Builds every check of the review from the typed results.
pub fn checks(d: &Design, s: &Sections, o: &ReviewOptions) -> Vec<Check> {
    let mut b = Builder { out: Vec::new(), section: "" };
    b.section = "mission";
    mission(d, s, &mut b);
    b.section = "degrade";
    degrade(d, s, &mut b);
    b.section = "simulate";
    simulate(d, s, &mut b);
    b.section = "fuse";
    fuse(s, &mut b);
    b.section = "eject";
    eject(d, s, o, &mut b);
    b.section = "study";
    study(d, s, o, &mut b);
    b.section = "modes";
    modes(d, s, &mut b);
    b.out
}

fn mission(d: &Design, s: &Sections, b: &mut Builder) {
    const DV_SRC: &str =
        "exact rocket equation per stage; target: paper eq 26 (escape) or scenario";
    const MG_SRC: &str = "margins tables 5 and 11 (duty cycle, missed thrust, propellant reserve)";
    const SP_SRC: &str = "exact law of the loaded stages, normal lifetimes (paper eq 13) censored by the tank; the FMU's successProbability at t = 0";
    const VOL_SRC: &str =
        "thesis eqs 3.43-3.47 with the design's stage height, plus the release capacitor";
    const MASS_SRC: &str =
        "thesis eqs 3.39-3.42 plus the release capacitor; payload = initial mass - system";
    let names = [
        (
            "delta-v-capability",
            "Delta-V capability of the design's stack vs mission target",
            DV_SRC,
        ),
        ("margins-stages", "Stages vs stages needed with system margins", MG_SRC),
        ("success-probability", "Probability of reaching the mission Delta-V", SP_SRC),
        (
            "stack-volume",
            "Propulsion system volume (stages + PPU + capacitor) vs spacecraft form factor",
            VOL_SRC,
        ),
        (
            "stack-mass",
            "Propulsion system mass (stages + PPU + capacitor) vs spacecraft mass",
            MASS_SRC,
        ),
    ];
    let Some(m) = b.ran(&s.mission, &names) else { return };
    let a = &m.achieves;
    let need = m.needs.stages_exact.map_or("unreachable".into(), |n| format!("{n} needed"));
    // What flies: stage 1 alone when the capacitor releases no stage.
    let flown = a.delta_v_without_release_m_s.unwrap_or(a.delta_v_capability_m_s);
    b.push(
        names[0].0,
        names[0].1,
        if a.reaches_target { Verdict::Pass } else { Verdict::Fail },
        Some(flown),
        Some(m.delta_v_target_m_s),
        "m/s",
        match a.delta_v_without_release_m_s {
            Some(one) => format!(
                "{} m/s: the capacitor releases no stage, so only stage 1 of {} flies ({} m/s if \
                 they were released; {need})",
                sig(one, 4),
                a.stages,
                sig(a.delta_v_capability_m_s, 4)
            ),
            None => {
                format!("{} m/s ({} stages; {need})", sig(a.delta_v_capability_m_s, 4), a.stages)
            }
        },
        format!(">= {} m/s", sig(m.delta_v_target_m_s, 4)),
        DV_SRC,
    );
    match &m.margins {
        Some(g) => {
            let have = d.stack.count;
            b.push(
                names[1].0,
                names[1].1,
                if have >= g.stages[1] { Verdict::Pass } else { Verdict::Warn },
                Some(f64::from(have)),
                Some(f64::from(g.stages[1])),
                "",
                format!("{have} stages"),
                format!(
                    ">= {} stages (paper eq 7 with margins; {} without)",
                    g.stages[1], g.stages[0]
                ),
                MG_SRC,
            );
        }
        None => b.push(
            names[1].0,
            names[1].1,
            Verdict::Fail,
            None,
            None,
            "",
            "the margined stack cannot reach the target".into(),
            String::new(),
            MG_SRC,
        ),
    }
    // The exact law of the loaded stages (the FMU's prediction) judges; the seeded Monte Carlo
    // of the same stages and the paper's normal approximation are shown beside it.
    let (p, lim) = (m.success.probability, d.requirements.success_probability);
    let mc = &m.distribution;
    b.push(
        names[2].0,
        names[2].1,
        if p >= lim { Verdict::Pass } else { Verdict::Fail },
        Some(p),
        Some(lim),
        "",
        format!(
            "{} (exact, error {:.0e}; Monte Carlo {} +- {}; paper eq 16 approximation {})",
            sig(p, 5),
            m.success.probability_error_estimate,
            sig(mc.monte_carlo_probability, 5),
            sig(mc.monte_carlo_standard_error, 1),
            sig(m.success.eq16_probability, 4)
        ),
        format!(">= {}", sig(lim, 4)),
        SP_SRC,
    );
    b.at_most(
        names[3].0,
        names[3].1,
        m.sizing.system_volume_u,
        d.spacecraft.volume_u,
        "U",
        VOL_SRC,
    );
    let sz = &m.sizing;
    b.push(
        names[4].0,
        names[4].1,
        if sz.payload_mass_kg > 0.0 { Verdict::Pass } else { Verdict::Fail },
        Some(sz.system_mass_kg),
        Some(d.spacecraft.initial_mass_kg),
        "kg",
        format!(
            "{} kg (capacitor {} kg; payload left {} kg)",
            sig(sz.system_mass_kg, 4),
            sig(sz.release_capacitor_mass_kg, 3),
            sig(sz.payload_mass_kg, 4)
        ),
        format!("< {} kg", sig(d.spacecraft.initial_mass_kg, 4)),
        MASS_SRC,
    );
}

fn degrade(d: &Design, s: &Sections, b: &mut Builder) {
    const ID: &str = "degraded-stage";
    const NAME: &str = "Degraded stage 1 (75 % thrust after 100 h): hold-and-eject success";
    const SRC: &str =
        "paper eqs 17-22, Monte Carlo of paper Fig 9; the hold cut to the stage's remaining life";
    if d.stack.count < 2 {
        b.push(
            ID,
            NAME,
            Verdict::NotApplicable,
            None,
            None,
            "",
            "one stage: there is no next stage to eject to".into(),
            String::new(),
            SRC,
        );
        return;
    }
    let Some(r) = s.degrade.ok() else {
        b.not_evaluated(ID, NAME, &s.degrade, SRC);
        return;
    };
    let p = r.monte_carlo.hold.success_probability;
    let hold = if r.hold_limited {
        format!(
            "eq 22 asks a {} h hold, the stage has {} h left: held {} h",
            sig(r.decision.hold_time / HOUR, 4),
            sig(r.max_hold_s / HOUR, 4),
            sig(r.hold_flown_s / HOUR, 4)
        )
    } else {
        format!("hold {} h, eq 22", sig(r.hold_flown_s / HOUR, 4))
    };
    let limit = r.success_level.min(0.99);
    let verdict = if p >= limit { Verdict::Pass } else { Verdict::Warn };
    b.push(
        ID,
        NAME,
        verdict,
        Some(p),
        Some(limit),
        "",
        format!("{} ({hold})", sig(p, 4)),
        format!(">= {}", sig(limit, 4)),
        SRC,
    );
}

fn simulate(d: &Design, s: &Sections, b: &mut Builder) {
    const SRC: &str =
        "staging::model (the FMU's model): staging sequence with fuse and charge times";
    let escape = d.mission.target == Target::Escape && d.orbit.enabled;
    let (id, name) = if escape {
        ("model-escape", "Escape reached in the time-domain model with its orbit")
    } else {
        ("model-delta-v", "Delta-V delivered by the time-domain model")
    };
    let Some(m) = s.simulate.ok() else {
        b.not_evaluated(id, name, &s.simulate, SRC);
        return;
    };
    if escape {
        let limit = "specific energy reaches 0 before the stack is spent".to_string();
        match m.escape_time_s {
            Some(t) => b.push(
                id,
                name,
                Verdict::Pass,
                Some(t / DAY),
                None,
                "days",
                format!("after {} days", sig(t / DAY, 4)),
                limit,
                SRC,
            ),
            None => b.push(
                id,
                name,
                Verdict::Fail,
                None,
                None,
                "days",
                if m.options.max_time_s >= crate::analysis::simulate::MAX_HORIZON_S {
                    "no escape within 100 years, the longest run the review makes".to_string()
                } else {
                    format!("no escape: {}", m.ending.text())
                },
                limit,
                SRC,
            ),
        }
    } else {
        b.at_least(id, name, m.last.delta_v_m_s, m.delta_v_target_m_s, "m/s", SRC);
    }
}

fn fuse(s: &Sections, b: &mut Builder) {
    const SRC: &str =
        "thesis 2.1.1/2.4.1; lumped electrothermal transient with ESR; every wire must melt";
    const EN_SRC: &str = "full-melt energy of every wire (sensible + latent heat; thesis eq 2.2 counts the sensible part); Fig 2-4 energy available behind the ESR";
    const HOLD_SRC: &str = "wire UTS x area (thesis 2.1: ~16 N for SS304 0.203 mm) / 1.25 (NASA-STD-5001 yield factor); load: springs' preload shared by the wires + every stage at the handling acceleration";
    const V_SRC: &str =
        "capacitor rated voltage (scenario; thesis 2.4.1: 5.4 V) x derating (scenario)";
    const I_SRC: &str = "transient's peak current vs the rated pulse current (scenario, or C V_R / 2 / (pulse + ESR C): the datasheet convention at the fusing pulse)";
    const PART_SRC: &str = "stored energy at the rated voltage per kg and per litre against 10 Wh/kg and 15 Wh/L (an assumption, above today's EDLC cells); a pulse rating at most the part's short circuit V_R / ESR";
    const CH_SRC: &str = "charge at the bus power (ideal charger, thesis 2.4.1) within the shortest stage firing time on the mission clock, so that charged while a stage fires it is ready at that stage's end; the time-domain model charges after the stage ends (conservative: its escape time includes the coasting)";
    let ids = [
        ("release", "Capacitor releases the stage (every wire melts)", SRC),
        ("fuse-energy", "Fuse energy margin (available to wires / needed)", EN_SRC),
        ("wire-load", "Wires hold the static spring and handling load", HOLD_SRC),
        ("capacitor-voltage", "Capacitor charge voltage within its derated rating", V_SRC),
        ("capacitor-current", "Capacitor peak current within its pulse rating", I_SRC),
        ("capacitor-recharge", "Capacitor recharged before the next release is needed", CH_SRC),
        ("capacitor-part", "The capacitor's given mass, volume and rating are a part's", PART_SRC),
    ];
    let Some(f) = b.ran(&s.fuse, &ids) else { return };
    let limit = "every wire melts within the time limit".to_string();
    match (&f.release.release_time_s, &f.release.why_not) {
        (Some(t), _) => b.push(
            ids[0].0,
            ids[0].1,
            Verdict::Pass,
            Some(t * 1e3),
            None,
            "ms",
            format!("released after {} ms", sig(t * 1e3, 3)),
            limit,
            SRC,
        ),
        (None, why) => b.push(
            ids[0].0,
            ids[0].1,
            Verdict::Fail,
            None,
            None,
            "ms",
            format!("not released: {}", why.as_deref().unwrap_or("")),
            limit,
            SRC,
        ),
    }
    let r = f.check.energy_margin;
    let v = if r >= 2.0 {
        Verdict::Pass
    } else if r >= 1.0 {
        Verdict::Warn
    } else {
        Verdict::Fail
    };
    b.push(
        ids[1].0,
        ids[1].1,
        v,
        Some(r),
        Some(2.0),
        "",
        format!(
            "{} x ({} J available / {} J full melt)",
            sig(r, 3),
            sig(f.check.available_energy_j, 4),
            sig(f.check.required_energy_j, 4)
        ),
        ">= 2 x (>= 1 x fuses at all)".into(),
        EN_SRC,
    );
    let m = f.check.load_margin;
    let wl = &f.wire_load;
    b.margin(
        ids[2].0,
        ids[2].1,
        m,
        format!(
            "MoS {}: {} N per wire ({} N spring preload + {} N handling at {} g; {} governs) vs \
             {} N held / {}",
            sig(m, 3),
            sig(f.check.load_per_wire_n, 4),
            sig(wl.spring_preload_per_wire_n, 3),
            sig(wl.handling_per_wire_n, 3),
            sig(wl.handling_acceleration_m_s2 / staging::analytic::G0, 3),
            wl.governed_by,
            sig(f.check.weakest_wire_holding_n, 4),
            f.options.safety_factor
        ),
        HOLD_SRC,
    );
    let e = &f.electronics;
    b.push(
        ids[3].0,
        ids[3].1,
        if e.within_voltage() { Verdict::Pass } else { Verdict::Fail },
        Some(e.charge_voltage_v),
        Some(e.voltage_limit_v),
        "V",
        format!("{} V (rated {} V)", sig(e.charge_voltage_v, 4), sig(e.rated_voltage_v, 4)),
        format!(
            "<= {} V ({} % of rated)",
            sig(e.voltage_limit_v, 4),
            sig(100.0 * e.voltage_limit_v / e.rated_voltage_v, 3)
        ),
        V_SRC,
    );
    b.push(
        ids[4].0,
        ids[4].1,
        if e.within_pulse_rating() { Verdict::Pass } else { Verdict::Fail },
        Some(e.peak_current_a),
        Some(e.pulse_current_rating_a),
        "A",
        format!("{} A peak over a {} ms pulse", sig(e.peak_current_a, 4), sig(e.pulse_s * 1e3, 3)),
        format!(
            "<= {} A ({})",
            sig(e.pulse_current_rating_a, 4),
            if matches!(e.pulse_current_rule, crate::design::Rule::Given) {
                "the part's rating"
            } else {
                "datasheet convention at this pulse"
            }
        ),
        I_SRC,
    );
    let hours = 1.0 / HOUR;
    let charge = e.longest_charge_s();
    b.push(
        ids[5].0,
        ids[5].1,
        if e.recharged_in_time() { Verdict::Pass } else { Verdict::Fail },
        Some(charge * hours),
        Some(e.shortest_stage_firing_s * hours),
        "h",
        format!(
            "{} h from empty ({} h recharge after a release); the time-domain model charges \
             after each stage ends: {} h of coasting over the stack",
            sig(e.charge_time_from_empty_s * hours, 3),
            sig(e.recharge_time_s * hours, 3),
            sig(e.staging_dead_time_s * hours, 3)
        ),
        format!("<= {} h (shortest stage firing)", sig(e.shortest_stage_firing_s * hours, 4)),
        CH_SRC,
    );
    let wh_kg = e.specific_energy_j_per_kg / J_PER_WH;
    let wh_l = e.energy_density_j_per_m3 / (J_PER_WH * 1e3);
    let wrong = e.not_a_part();
    b.push(
        ids[6].0,
        ids[6].1,
        if wrong.is_empty() { Verdict::Pass } else { Verdict::Fail },
        Some(wh_kg),
        Some(thermal_fuse::capacitor::MAX_SPECIFIC_ENERGY_J_PER_KG / J_PER_WH),
        "Wh/kg",
        if wrong.is_empty() {
            format!(
                "{} Wh/kg, {} Wh/L at {} V rated",
                sig(wh_kg, 3),
                sig(wh_l, 3),
                sig(e.rated_voltage_v, 3)
            )
        } else {
            format!("not a part: {}", wrong.join("; "))
        },
        "<= 10 Wh/kg, <= 15 Wh/L, rating <= V_R / ESR".into(),
        PART_SRC,
    );
}

fn eject(d: &Design, s: &Sections, o: &ReviewOptions, b: &mut Builder) {
    const SRC: &str = "MuJoCo ejection; limit from the scenario (deployer practice)";
    const XC_SRC: &str = "rapier3d-f64 on the same design; tolerances 1 % (velocity), 5 % (tip-off) or, for a near-zero tip-off, 1 % of the tip-off limit per axis";
    let ids = [
        ("separation-velocity", "Separation velocity, nominal release", SRC),
        ("cross-check", "MuJoCo-rapier cross-check of the nominal ejection", XC_SRC),
    ];
    let Some(e) = s.eject.ok().and_then(|e| e.ejections.first()) else {
        b.not_run(&s.eject, &ids);
        return;
    };
    b.at_least(
        ids[0].0,
        ids[0].1,
        e.result.separation_velocity_m_s,
        d.requirements.min_separation_velocity_m_s,
        "m/s",
        SRC,
    );
    match &e.cross_check {
        Some(c) => {
            use mechanism::rapier::{SEPARATION_TOLERANCE_REL, TIP_OFF_TOLERANCE_REL};
            let cc = &c.comparison;
            let abs_tol = c.tip_off_tolerance_abs_deg_s;
            // Each disagreement over its tolerance: <= 1 agrees. The tip-off agrees by the
            // relative rule or, near zero, by the absolute one, whichever is met.
            let sep = cc.separation_velocity_rel_diff.abs() / SEPARATION_TOLERANCE_REL;
            let tip_rel =
                cc.tip_off_rel_diff.map_or(f64::INFINITY, |r| r.abs() / TIP_OFF_TOLERANCE_REL);
            let tip_abs =
                if abs_tol > 0.0 { cc.tip_off_abs_diff_deg_s / abs_tol } else { f64::INFINITY };
            let worst = sep.max(tip_rel.min(tip_abs));
            let tip = match cc.tip_off_rel_diff {
                Some(r) => format!(
                    "tip-off {} % apart ({} vs {} deg/s)",
                    sig(r * 100.0, 2),
                    sig(cc.tip_off_deg_s[0], 3),
                    sig(cc.tip_off_deg_s[1], 3)
                ),
                None => {
                    format!("tip-off {} deg/s apart per axis", sig(cc.tip_off_abs_diff_deg_s, 2))
                }
            };
            let ok = c.separation_agrees && c.tip_off_agrees;
            b.push(
                ids[1].0,
                ids[1].1,
                if ok { Verdict::Pass } else { Verdict::Warn },
                Some(worst),
                Some(1.0),
                "",
                format!("velocity {} %, {tip}", sig(cc.separation_velocity_rel_diff * 100.0, 2)),
                format!(
                    "disagreement / tolerance <= 1 (velocity 1 %; tip-off 5 %, or {} deg/s per \
                     axis near zero: 1 % of the {} deg/s limit)",
                    sig(abs_tol, 2),
                    sig(d.requirements.tip_off_deg_s, 3)
                ),
                XC_SRC,
            );
        }
        None if o.screen => b.push(
            ids[1].0,
            ids[1].1,
            Verdict::NotApplicable,
            None,
            None,
            "",
            "not run in a design search's screening review".into(),
            String::new(),
            XC_SRC,
        ),
        None => b.not_evaluated(ids[1].0, ids[1].1, &s.eject, XC_SRC),
    }
}

fn study(d: &Design, s: &Sections, o: &ReviewOptions, b: &mut Builder) {
    const SRC: &str = "Monte Carlo separation study (MuJoCo); limit from the scenario";
    let ids = [
        ("tip-off-p99", "Tip-off rate of the ejected stage, 99th percentile", SRC),
        ("clearance-p01", "Minimum stage-bus clearance, 1st percentile", SRC),
        ("recontact", "Re-contact probability", SRC),
    ];
    let Some(st) = b.ran(&s.study, &ids) else { return };
    let r = &st.result;
    let n = r.runs.len();
    let quick = if o.quick { ", quick run" } else { "" };
    let resolved = n >= PERCENTILE_RUNS;
    let tip_limit = d.requirements.tip_off_deg_s;
    let clr_limit = d.requirements.min_clearance_m * 1e3;
    // A percentile the sample cannot resolve is WARN unless the sample already fails it.
    let pct = |b: &mut Builder, id: &str, name: &str, v: f64, lim: f64, at_most: bool| {
        let meets = if at_most { v <= lim } else { v >= lim };
        let verdict = match (meets, resolved) {
            (false, _) => Verdict::Fail,
            (true, true) => Verdict::Pass,
            (true, false) => Verdict::Warn,
        };
        let interval = if at_most {
            st.confidence.tip_off_p99_interval_deg_s
        } else {
            st.confidence.min_clearance_p01_interval_m.map(|[a, b]| [a * 1e3, b * 1e3])
        };
        let ci = interval.map_or(
            format!("; a 95 % interval needs {} runs", st.confidence.runs_for_percentile_intervals),
            |[a, b]| format!("; 95 % interval {} to {}", sig(a, 3), sig(b, 3)),
        );
        let note = if resolved {
            format!("{n} runs{quick}{ci}")
        } else {
            format!("not resolved: {n} runs{quick}, {PERCENTILE_RUNS} needed{ci}")
        };
        let op = if at_most { "<=" } else { ">=" };
        let unit = if at_most { "deg/s" } else { "mm" };
        b.push(
            id,
            name,
            verdict,
            Some(v),
            Some(lim),
            unit,
            format!("{} {unit} ({note})", sig(v, 4)),
            format!("{op} {} {unit}", sig(lim, 4)),
            SRC,
        );
    };
    pct(b, ids[0].0, ids[0].1, r.tip_off_deg_s.p99, tip_limit, true);
    pct(b, ids[1].0, ids[1].1, r.min_clearance_m.p01 * 1e3, clr_limit, false);
    let hits = r.runs.iter().filter(|x| x.recontact).count();
    let p = r.recontact_probability;
    let verdict = if hits > 0 {
        Verdict::Fail
    } else if n >= RECONTACT_RUNS {
        Verdict::Pass
    } else {
        Verdict::Warn
    };
    let upper = sig(st.confidence.recontact_probability_upper, 2);
    let note = if hits == 0 && n < RECONTACT_RUNS {
        format!(
            "0 of {n} runs{quick}: not resolved, {RECONTACT_RUNS} runs needed to bound it below 1 \
             %; 95 % upper bound {upper}"
        )
    } else {
        format!("{hits} of {n} runs{quick}; 95 % upper bound {upper}")
    };
    b.push(
        ids[2].0,
        ids[2].1,
        verdict,
        Some(p),
        Some(0.0),
        "",
        format!("{} ({note})", sig(p, 3)),
        "0".into(),
        SRC,
    );
}

fn modes(d: &Design, s: &Sections, b: &mut Builder) {
    const SRC: &str = "thesis eq 2.3 chain, Fig 2-5; requirement from the scenario";
    const RV_SRC: &str =
        "Miles' equation (3 sigma) and modal superposition on the GEVS qualification PSD";
    let rows = [
        ("first-mode", "First natural frequency", SRC),
        ("random-vibration", "Fuse wires hold the random-vibration load (worst interface)", RV_SRC),
    ];
    let Some(m): Option<&ModesAnalysis> = b.ran(&s.modes, &rows) else { return };
    for c in &m.first_mode_check {
        let (id, label) = match c.boundary {
            Boundary::FixedBase => ("first-mode-fixed", "fixed"),
            Boundary::FreeFree => ("first-mode-free", "free-free"),
            Boundary::BusAtEnd { .. } => ("first-mode-bus", "bus-at-end"),
        };
        let name = format!("First natural frequency, {label} boundary");
        match c.first_mode_hz {
            Some(f) => b.at_least(id, &name, f, d.requirements.first_mode_hz, "Hz", SRC),
            None => b.push(
                id,
                name,
                Verdict::NotApplicable,
                None,
                Some(d.requirements.first_mode_hz),
                "Hz",
                format!(
                    "no elastic mode ({} stage(s), {label}: rigid-body motion only)",
                    m.inputs.stages
                ),
                format!(">= {} Hz", sig(d.requirements.first_mode_hz, 4)),
                SRC,
            ),
        }
    }
    const RD_SRC: &str = "MuJoCo ring-down of the modal MJCF vs the chain eigenproblem; tolerance 1 % (VALIDATION.md)";
    match &m.ring_down {
        Some(r) => b.push(
            "ring-down",
            "MuJoCo ring-down vs the chain's fixed-base first mode",
            if r.agrees { Verdict::Pass } else { Verdict::Warn },
            Some(r.rel_diff),
            Some(crate::analysis::modes::RING_DOWN_TOLERANCE),
            "",
            format!(
                "{} Hz vs {} Hz ({} %)",
                sig(r.mujoco_hz, 5),
                sig(r.vibration_hz, 5),
                sig(r.rel_diff * 100.0, 2)
            ),
            "models agree within 1 %".into(),
            RD_SRC,
        ),
        None => b.push(
            "ring-down",
            "MuJoCo ring-down vs the chain's fixed-base first mode",
            Verdict::NotApplicable,
            None,
            None,
            "",
            "no fixed-base elastic mode to ring down".into(),
            "models agree within 1 %".into(),
            RD_SRC,
        ),
    }
    let rv = &m.random_vibration;
    // Per wire, as `modes` prints it; the interface is named by the stage above it in firing
    // order (1 = outermost), as `eject` numbers stages.
    let worst = rv.interfaces.get(rv.governing_stage);
    let load = worst.map_or(f64::NAN, |i| i.peak_tension_per_wire_n);
    let mos = rv.min_margin_of_safety;
    b.margin(
        "random-vibration",
        "Fuse wires hold the random-vibration load (worst interface)",
        mos,
        format!(
            "MoS {} under stage {} ({} N peak per wire vs {} N held)",
            sig(mos, 3),
            m.inputs.stages - rv.governing_stage,
            sig(load, 4),
            sig(m.inputs.wire.holding_strength_n, 4)
        ),
        RV_SRC,
    );
}
