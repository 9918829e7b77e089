//! documentation/index.html of the packaged FMU, written from the variable table: every variable
//! with its value reference, causality, type, unit, range, start value and description, the
//! enumerations, and the staging sequence the model follows.

use crate::vars::{ENUM_TYPES, Kind, VARIABLES};
use crate::xml::{MODEL_IDENTIFIER, guid, start_value};
use std::fmt::Write as _;

/// Escapes `&`, `<`, `>` and `"` for HTML text and attributes.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn opt(v: Option<f64>) -> String {
    v.map(|x| if x == f64::MIN_POSITIVE { "> 0".to_string() } else { crate::vars::real_text(x) })
        .unwrap_or_default()
}

/// The HTML page.
pub fn documentation_html() -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{MODEL_IDENTIFIER}</title>\
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border:1px solid #ccc;padding:2px 6px}}\
table{{border-collapse:collapse}}</style></head><body>\n<h1>{MODEL_IDENTIFIER} (FMI 2.0 Co-Simulation)</h1>\n\
<p>GUID {}. Stage-based electrospray propulsion for CubeSats: a stack of thruster arrays fired one after another.</p>\n\
<h2>Staging sequence</h2>\n<ol>\n\
<li><b>firing</b>: the active stage fires with thrust <code>throttle &times; thrustFactor &times; thruster.thrust</code> \
(times the duty cycle), mass flow thrust / (Isp g0), while <code>thrustEnable</code> is true; it consumes its lifetime.</li>\n\
<li>The stage ends at its end of life, when its fuel is exhausted, on an <code>ejectCommand</code> rising edge, or by \
the policy (<code>staging.policy</code>: fire to lifetime; immediate eject on degradation; hold-and-eject, holding a \
degraded stage for t_n<sup>+</sup> of paper eqs 17-22 computed from the Delta-V achieved; backloaded optimum of thesis \
eqs 3.77-3.86).</li>\n\
<li><b>charging</b>: the ultracapacitor charges from bus power (<code>staging.chargePower</code>) to \
<code>staging.chargeVoltage</code>.</li>\n\
<li><b>fusing</b>: it discharges through its ESR into the stage's fuse wires until they melt after \
<code>staging.fuseTime</code> (thermal-fuse model).</li>\n\
<li>Release: the stage's dry mass <b>and its unburnt fuel</b> leave; the next stage fires. With no stage left the \
state is <b>exhausted</b>.</li>\n</ol>\n\
<p>Every event is resolved at its exact time inside <code>fmi2DoStep</code>, so results do not depend on the \
communication step size. With <code>orbit.enabled</code> a planar two-body orbit is integrated (angular or velocity \
pointing) and <code>orbit.escaped</code> turns true when the specific energy reaches zero. FMU states can be saved, \
restored and serialized (versioned bytes; anything else is rejected).</p>\n<h2>Variables</h2>\n<table>\n\
<tr><th>name</th><th>vr</th><th>causality</th><th>type</th><th>unit (display)</th><th>min</th><th>max</th>\
<th>start</th><th>description</th></tr>\n",
        esc(&guid())
    );
    for v in VARIABLES {
        let ty = match v.kind {
            Kind::Enumeration(e) => format!("Enumeration {}", e.name),
            k => k.name().to_string(),
        };
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} ({d})"),
            (Some(u), None) => u.to_string(),
            _ => String::new(),
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(v.name),
            v.vr,
            v.causality.name(),
            esc(&ty),
            esc(&unit),
            opt(v.min),
            opt(v.max),
            opt(start_value(v)),
            esc(v.description)
        );
    }
    h.push_str("</table>\n<h2>Enumerations</h2>\n");
    h.push_str(
        "<p>Importers without FMI 2.0 Enumeration support (libcosim, for one, warns and ignores \
         them) leave these variables at their start values: the staging policy \
         (<code>fireToLifetime</code>), the wire material (<code>ss304</code>), the wire topology \
         (<code>parallel</code>) and the pointing law (<code>angular</code>) stay at the defaults \
         below, and the <code>stagingState</code> output cannot be read there (its phases still \
         show in <code>capacitorVoltage</code>, <code>thrust</code> and \
         <code>stagesEjected</code>). In such a tool these four parameters cannot be changed; \
         run another policy, material, topology or pointing law in an importer with Enumeration \
         support (fmpy, OMSimulator, Simulink, Dymola).</p>\n",
    );
    for e in ENUM_TYPES {
        let _ = writeln!(h, "<h3>{}</h3>\n<p>{}</p>\n<ol>", esc(e.name), esc(e.description));
        for (name, desc) in e.items() {
            let _ = writeln!(h, "<li><code>{}</code>: {}</li>", esc(name), esc(desc));
        }
        h.push_str("</ol>\n");
    }
    h.push_str("</body></html>\n");
    h
}
