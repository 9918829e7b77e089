//! documentation/index.html of the packaged FMU, written from the variable table: every variable
//! with its value reference, causality, type, unit, range, start value and description, the
//! enumerations, and the staging sequence the model follows.

use crate::vars::{ENUM_TYPES, Kind, VARIABLES};
use crate::xml::{MODEL_IDENTIFIER, guid_for, start_value_in};
use staging::model::Parameters;
use std::fmt::Write as _;

/// Escapes `&`, `<`, `>` and `"` for HTML text and attributes.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn opt(v: Option<f64>) -> String {
    v.map(|x| if x == f64::MIN_POSITIVE { "> 0".to_string() } else { crate::vars::real_text(x) })
        .unwrap_or_default()
}

/// The HTML page of the baseline FMU.
pub fn documentation_html() -> String {
    documentation_html_for(&crate::vars::default_parameters())
}

/// The HTML page of an FMU whose parameters start at `p` ([`crate::start`]).
pub fn documentation_html_for(p: &Parameters) -> String {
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
<h2>In a spacecraft simulation</h2>\n<ul>\n\
<li><b>Power</b>: <code>power.available</code> is what the bus gives propulsion. The thrusters need \
<code>thrust &times; c / (2 thruster.efficiency thruster.ppuEfficiency)</code>; with less, they fire that fraction of the \
time, so thrust, mass flow and lifetime use fall in proportion (each stage's impulse is kept, it takes longer). The \
charger draws at most <code>power.available</code> (it waits at 0). <code>power.demand</code> and \
<code>power.energyDrawn</code> are what propulsion draws, never more than is available. The start value (1e9 W) \
limits only a demand above a gigawatt.</li>\n\
<li><b>Thrust vector</b>: <code>thrust.radial</code> and <code>thrust.tangential</code> in the orbit frame from the \
pointing law, <code>thrust.bodyZ</code> along the stack axis (negative: towards the bus).</li>\n\
<li><b>Mass properties</b>: <code>centerOfMass.z</code> and <code>inertia.*</code> of the bus and the attached stages \
as uniform boxes (<code>stack.baseSide</code>, <code>bus.height</code>, <code>stage.height</code>), z from the bus's \
outer face.</li>\n\
<li><b>Ejections</b>: at each release <code>stagesEjected</code> counts up and <code>ejection.time</code>, \
<code>ejection.busDeltaV</code> and <code>ejection.busTipOffRate</code> give the kick to the rest of the \
spacecraft, from the mechanism results <code>ejection.separationEnergy</code> and \
<code>ejection.angularImpulse</code> (stagesim's MuJoCo analysis of the design; <code>stagesim ssp</code> fills \
them in).</li>\n\
<li><b>thrustFactor</b> describes whichever stage fires: restore it to 1 when <code>activeStage</code> changes, \
or the next stage fires degraded too. Under <code>immediateEject</code> a factor held below 1 ejects every later \
stage at once.</li>\n</ul>\n\
<p>Every event is resolved at its exact time inside <code>fmi2DoStep</code>, so results do not depend on the \
communication step size. With <code>orbit.enabled</code> a planar two-body orbit is integrated (angular or velocity \
pointing) and <code>orbit.escaped</code> turns true when the specific energy reaches zero. FMU states can be saved, \
restored and serialized (versioned bytes; anything else is rejected).</p>\n<h2>Variables</h2>\n<table>\n\
<tr><th>name</th><th>vr</th><th>causality</th><th>type</th><th>unit (display)</th><th>min</th><th>max</th>\
<th>start</th><th>description</th></tr>\n",
        esc(&guid_for(p))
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
            opt(start_value_in(v, p)),
            esc(v.description)
        );
    }
    h.push_str("</table>\n<h2>Enumerations</h2>\n");
    // The four enumeration parameters' start values, by item name.
    let item = |name: &str| {
        crate::start::values(p)
            .find(|(v, _)| v.name == name)
            .map_or_else(|| "?".to_string(), |(v, x)| crate::start::text(v, x))
    };
    let _ = writeln!(
        h,
        "<p>Importers without FMI 2.0 Enumeration support (libcosim, for one, warns and ignores \
         them) leave these variables at their start values: the staging policy \
         (<code>{}</code>), the wire material (<code>{}</code>), the wire topology \
         (<code>{}</code>) and the pointing law (<code>{}</code>), and the \
         <code>stagingState</code> output cannot be read there (its phases still show in \
         <code>capacitorVoltage</code>, <code>thrust</code> and <code>stagesEjected</code>). To \
         run other values there, package the design with <code>stagesim ssp</code>: that FMU \
         carries the design's values as its start values (<code>resources/start-values.txt</code>, \
         read by fmi2Instantiate, and modelDescription.xml), so they hold in every importer.</p>",
        item("staging.policy"),
        item("staging.wireMaterial"),
        item("staging.wireTopology"),
        item("orbit.pointing")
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
