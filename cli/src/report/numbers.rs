//! "Key numbers" of each report section: a curated list read from the typed results
//! (`review::report::Sections`), the numbers a reviewer asks for first, with human names and the
//! units a reader uses (h, d, ms, mm, %). Counts print as integers. Every number, in SI with its
//! field name, stays in report.json.

use review::format::sig_trim as sig;
use review::report::Sections;
use review::units::{DAY, HOUR};

/// One row: what it is (with its unit in the value) and the value as text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Number {
    /// Human name, e.g. "firing time to the target".
    pub name: String,
    /// Value with its unit, e.g. "3 776 h (157.4 d)".
    pub value: String,
}

/// Builds the rows of one section.
#[derive(Debug, Default)]
struct Rows(Vec<Number>);

impl Rows {
    fn add(&mut self, name: impl Into<String>, value: impl Into<String>) {
        self.0.push(Number { name: name.into(), value: value.into() });
    }
}

/// A count, as an integer.
fn int(n: impl Into<u64>) -> String {
    n.into().to_string()
}

/// A duration in hours with days beside it when it is long.
fn hours(s: f64) -> String {
    if s >= 2.0 * DAY {
        format!("{} h ({} d)", sig(s / HOUR, 4), sig(s / DAY, 4))
    } else {
        format!("{} h", sig(s / HOUR, 4))
    }
}

fn ms(s: f64) -> String {
    format!("{} ms", sig(s * 1e3, 4))
}

fn mm(m: f64) -> String {
    format!("{} mm", sig(m * 1e3, 4))
}

fn pct(p: f64) -> String {
    format!("{} %", sig(100.0 * p, 4))
}

fn yes(b: bool) -> String {
    if b { "yes".into() } else { "no".into() }
}

fn norm3(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// The key numbers of section `key` (a key of `review::report::SECTIONS`); empty when the
/// analysis did not run (the page says why instead).
pub fn key_numbers(key: &str, s: &Sections) -> Vec<Number> {
    let mut r = Rows::default();
    match key {
        "mission" => {
            let Some(m) = s.mission.ok() else { return vec![] };
            r.add("mission Delta-V", format!("{} m/s", sig(m.delta_v_target_m_s, 5)));
            r.add("stages in the design", int(m.achieves.stages));
            match m.needs.stages_exact {
                Some(n) => r.add("stages the target needs (exact)", int(n)),
                None => r.add("stages the target needs (exact)", "none reach it"),
            }
            r.add("stages the target needs (paper eq 7)", int(m.needs.stages_eq7));
            r.add(
                "Delta-V capability of the design",
                format!("{} m/s", sig(m.achieves.delta_v_capability_m_s, 5)),
            );
            r.add("reaches the target", yes(m.achieves.reaches_target));
            r.add("probability of success", pct(m.success.probability));
            if let Some(t) = m.firing_time.staged_exact_s {
                let n = m.firing_time.stage_times_exact_s.len();
                r.add(
                    format!("firing time to the target (exact, {n} stages; mission clock)"),
                    hours(t),
                );
            }
            r.add(
                "firing time of all stages (mission clock)",
                hours(m.achieves.firing_time_all_stages_s),
            );
            r.add(
                "propulsion system mass, stages + PPU + capacitor",
                format!("{} kg", sig(m.sizing.system_mass_kg, 4)),
            );
            r.add(
                "propulsion system volume, stages + PPU + capacitor",
                format!("{} U", sig(m.sizing.system_volume_u, 3)),
            );
            r.add("payload mass left", format!("{} kg", sig(m.sizing.payload_mass_kg, 4)));
            r.add("payload volume left", format!("{} U", sig(m.sizing.payload_volume_u, 3)));
            r.add("fits the spacecraft", yes(m.sizing.fits));
            r.add("stage height", mm(m.sizing.stage_height_m));
            r.add("fuel per stage", format!("{} g", sig(m.sizing.fuel_per_stage_kg * 1e3, 4)));
            if m.sizing.tank_limits_stage {
                let f = m.sizing.fuel_per_stage_kg / m.sizing.fuel_burned_per_lifetime_kg;
                r.add("tank runs dry before the lifetime ends", format!("yes, at {}", pct(f)));
            }
            r.add("average thrust", format!("{} mN", sig(m.average_thrust_n * 1e3, 4)));
            if let Some(t) = &m.stage_timing {
                r.add(
                    format!(
                        "firing-time saving of optimal timing ({} stages, fuel neglected)",
                        t.stages
                    ),
                    hours(t.available_saving_s),
                );
            }
            if let Some(g) = &m.margins {
                r.add("stages with system margins", int(g.stages[1]));
                r.add("extra stages the margins cost", g.extra_stages.to_string());
            }
        }
        "escape" => {
            let Some(e) = s.escape.ok() else { return vec![] };
            for (what, sp) in [("un-staged", Some(&e.unstaged)), ("staged", e.staged.as_ref())] {
                let Some(sp) = sp else { continue };
                r.add(format!("escapes ({what})"), yes(sp.escaped));
                if let Some(t) = sp.escape_time_s {
                    r.add(format!("escape time ({what})"), hours(t));
                }
                r.add(
                    format!("time under averaged thrust, mission clock ({what})"),
                    hours(sp.run.firing_time),
                );
                r.add(format!("Delta-V flown ({what})"), format!("{} m/s", sig(sp.run.delta_v, 5)));
                r.add(format!("revolutions ({what})"), sig(sp.run.revolutions, 4));
            }
            if let Some(t) = e.eq25_escape_time_s {
                r.add("escape time, paper eq 25", hours(t));
            }
            if let Some(dv) = e.eq26_delta_v_m_s {
                r.add("escape Delta-V, paper eq 26", format!("{} m/s", sig(dv, 5)));
            }
            r.add("average thrust", format!("{} mN", sig(e.average_thrust_n * 1e3, 4)));
            r.add("pointing law", format!("{:?}", e.law).to_lowercase());
        }
        "degrade" => {
            let Some(g) = s.degrade.ok() else { return vec![] };
            r.add("degraded stage", int(g.degradation.stage));
            r.add("thrust factor after the drop", pct(g.degradation.thrust_factor));
            r.add("decision (paper eqs 17-22)", format!("{:?}", g.decision.regime).to_lowercase());
            r.add("hold the target asks (eq 22)", hours(g.decision.hold_time));
            r.add("hold flown", hours(g.hold_flown_s));
            r.add("hold limited by the stage's life", yes(g.hold_limited));
            r.add("success, eject immediately", pct(g.monte_carlo.immediate.success_probability));
            r.add("success, hold then eject", pct(g.monte_carlo.hold.success_probability));
            r.add("probability the stage lasts the hold", pct(g.probability_stage_lasts_hold));
            r.add("Monte Carlo samples", int(g.options.monte_carlo.samples));
        }
        "fuse" => {
            let Some(f) = s.fuse.ok() else { return vec![] };
            r.add("stage releases", yes(f.release.releases));
            match f.release.release_time_s {
                Some(t) => r.add("stage release time (every wire melted)", ms(t)),
                None => r.add(
                    "stage release time",
                    f.release.why_not.clone().unwrap_or_else(|| "does not release".into()),
                ),
            }
            if let Some(k) = f.check.release_skew_s {
                r.add("release skew between wires", ms(k));
            }
            r.add("peak current", format!("{} A", sig(f.check.outcome.peak_current_a, 4)));
            r.add(
                "lowest terminal voltage",
                format!("{} V", sig(f.check.outcome.min_terminal_voltage_v, 4)),
            );
            r.add("energy margin (available / required)", sig(f.check.energy_margin, 3));
            r.add("wires per stage", int(f.circuit.wires.len() as u64));
            r.add("capacitor charge time", format!("{} s", sig(f.charge.time_s, 4)));
            r.add("wire load margin (static)", sig(f.check.load_margin, 3));
            if let Some(k) = &f.skew {
                r.add("skew Monte Carlo: fraction fused", pct(k.fused_fraction));
                if let Some(p) = &k.release_time_s {
                    r.add("skew Monte Carlo: release time p99", ms(p.p99));
                }
                if let Some(p) = &k.skew_s {
                    r.add("skew Monte Carlo: skew p99", ms(p.p99));
                }
                r.add("skew Monte Carlo samples", int(k.samples.len() as u64));
            }
        }
        "simulate" => {
            let Some(m) = s.simulate.ok() else { return vec![] };
            r.add("what ended the run", m.ending.text());
            if let Some(t) = m.escape_time_s {
                r.add("escape time", hours(t));
            }
            if let Some(t) = m.exhausted_time_s {
                r.add("stack spent at", hours(t));
            }
            r.add("Delta-V delivered", format!("{} m/s", sig(m.last.delta_v_m_s, 5)));
            r.add("mission target", format!("{} m/s", sig(m.delta_v_target_m_s, 5)));
            r.add("stages ejected", int(m.last.stages_ejected));
            r.add("success probability at t = 0", pct(m.initial.success_probability));
            r.add("thruster-on time, all stages", hours(m.last.total_firing_time_s));
            r.add("final mass", format!("{} kg", sig(m.last.mass_kg, 4)));
            r.add("fuse time per release", ms(m.fuse_time_s));
            r.add("communication steps", int(m.steps as u64));
        }
        "eject" => {
            let Some(e) = s.eject.ok() else { return vec![] };
            let Some(j) = e.ejections.first() else { return vec![] };
            let x = &j.result;
            r.add("stage ejected", int(j.stage as u64));
            r.add("separation velocity", format!("{} m/s", sig(x.separation_velocity_m_s, 4)));
            r.add(
                "tip-off rate of the stage",
                format!("{} deg/s", sig(norm3(x.stage_tip_off_deg_s), 3)),
            );
            r.add(
                "tip-off rate of the bus",
                format!("{} deg/s", sig(norm3(x.bus_tip_off_deg_s), 3)),
            );
            r.add("minimum clearance", mm(x.min_clearance_m));
            r.add("re-contact", yes(x.recontact));
            r.add(
                "release window (first, last wire)",
                format!("{} - {}", ms(x.release_window_s[0]), ms(x.release_window_s[1])),
            );
            if let Some(t) = x.switch_close_time_s {
                r.add("routing switch closes", ms(t));
            }
            if let Some(t) = x.time_to_clear_s[0] {
                r.add("time to 10 cm clear", format!("{} s", sig(t, 3)));
            }
            if let Some(c) = &j.cross_check {
                r.add("rapier3d cross-check agrees", yes(c.separation_agrees && c.tip_off_agrees));
            }
        }
        "study" => {
            let Some(st) = s.study.ok() else { return vec![] };
            let q = &st.result;
            r.add("runs", int(q.runs.len() as u64));
            r.add("tip-off rate p99", format!("{} deg/s", sig(q.tip_off_deg_s.p99, 3)));
            r.add("tip-off rate p50", format!("{} deg/s", sig(q.tip_off_deg_s.p50, 3)));
            r.add("minimum clearance p1", mm(q.min_clearance_m.p01));
            r.add(
                "separation velocity p1",
                format!("{} m/s", sig(q.separation_velocity_m_s.p01, 4)),
            );
            r.add("re-contact probability", pct(q.recontact_probability));
            r.add("release skew p99", ms(q.skew_s.p99));
            r.add("stage release time p50", ms(q.release_time_s.p50));
            if let Some(d) = st.tip_off_drivers.first() {
                r.add(
                    "strongest tip-off driver (rank correlation)",
                    format!("{} ({:+.2})", d.input, d.spearman_rho),
                );
            }
            r.add("seed", st.options.seed.to_string());
        }
        "modes" => {
            let Some(m) = s.modes.ok() else { return vec![] };
            let rv = &m.random_vibration;
            r.add("first mode, fixed base", format!("{} Hz", sig(rv.first_mode_hz, 4)));
            r.add("first-mode requirement", format!("{} Hz", sig(m.inputs.requirement_hz, 4)));
            r.add("wire-load margin of safety (worst)", sig(rv.min_margin_of_safety, 3));
            r.add(
                "weakest interface: under stage (1 = outermost, fired first)",
                int((m.inputs.stages - rv.governing_stage) as u64),
            );
            r.add("input level", format!("{} g rms", sig(rv.input_grms, 3)));
            r.add("Miles response at the first mode", format!("{} g rms", sig(rv.miles_grms, 3)));
            r.add("stages in the stack", int(m.inputs.stages as u64));
            for f in &m.first_mode_check {
                if let Some(hz) = f.first_mode_hz {
                    r.add(
                        format!("first mode, {}", f.boundary.label()),
                        format!("{} Hz", sig(hz, 4)),
                    );
                }
            }
        }
        _ => {}
    }
    r.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_values_print_without_decimals() {
        assert_eq!(sig(2695.0, 5), "2695");
        assert_eq!(sig(0.64, 4), "0.64");
        assert_eq!(hours(3600.0 * 3711.0), "3711 h (154.6 d)");
        assert_eq!(ms(0.196), "196 ms");
        assert_eq!(pct(0.99721), "99.72 %");
        assert_eq!(int(8u32), "8");
    }
}
