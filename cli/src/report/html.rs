//! The report page: one self-contained HTML file (no scripts, no network), figures as PNG files
//! beside it.

use crate::cmd::report::Section;
use crate::table::sig;
use review::checks::Verdict;
use review::report::Review;
use review::scenario::Target;
use serde_json::Value;
use std::fmt::Write as _;

/// Scalars shown per section, at most; everything is in report.json.
const MAX_NUMBERS: usize = 40;

/// Renders the whole page.
pub fn html(review: &Review, scenario_text: &str, sections: &[Section], runtime_s: f64) -> String {
    let d = &review.design;
    let checks = &review.checks;
    let seed = review.options.seed;
    let mut h = String::new();
    let fails = checks.iter().filter(|c| c.verdict == Verdict::Fail).count();
    let warns = checks.iter().filter(|c| c.verdict == Verdict::Warn).count();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>stagesim design review</title><style>{CSS}</style></head><body>\n\
         <h1>stagesim design review</h1>\n<p class=\"lead\">{} stages of {} mN / {} s / {} h \
         thrusters on a {} kg spacecraft; mission: {}. <b>{} checks: {} FAIL, {} WARN.</b>{}</p>\n",
        d.stack.count,
        sig(d.propulsion.full_thrust_n * 1e3, 3),
        sig(d.propulsion.specific_impulse_s, 4),
        sig(d.stack.lifetime_s / 3600.0, 4),
        sig(d.spacecraft.initial_mass_kg, 3),
        match d.mission.target {
            Target::Escape => format!(
                "escape from r0 = {} km ({} m/s)",
                sig(d.orbit.initial_radius_m / 1e3, 6),
                sig(d.mission.delta_v_target_m_s, 5)
            ),
            Target::DeltaV => format!("Delta-V {} m/s", sig(d.mission.delta_v_target_m_s, 5)),
        },
        checks.len(),
        fails,
        warns,
        if review.options.quick {
            " <span class=\"warn\">Quick run: small Monte Carlo sizes; statistical checks say \
             whether their sample resolves the limit.</span>"
        } else {
            ""
        }
    );

    h.push_str("<h2 id=\"checks\">Design checks</h2>\n<table class=\"checks\"><tr><th>verdict</th>\
                <th>check</th><th>value</th><th>limit</th><th>source of the limit / method</th></tr>\n");
    for c in checks {
        let _ = writeln!(
            h,
            "<tr><td class=\"{cls}\">{v}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&c.name),
            esc(&c.value_text),
            esc(&c.limit_text),
            esc(c.source),
            cls = match c.verdict {
                Verdict::Pass => "pass",
                Verdict::Warn => "warn",
                Verdict::Fail => "fail",
                Verdict::NotApplicable => "na",
            },
            v = c.verdict.text()
        );
    }
    h.push_str("</table>\n");

    h.push_str("<nav><b>Sections:</b> ");
    for s in sections {
        let _ = write!(h, "<a href=\"#{}\">{}</a> · ", s.key, esc(s.title));
    }
    h.push_str("<a href=\"#scenario\">Scenario and reproduction</a></nav>\n");

    for s in sections {
        section(&mut h, s);
    }

    let _ = write!(
        h,
        "<h2 id=\"scenario\">Scenario and reproduction</h2>\n<p>stagesim {} · seed {seed} · \
         run time {:.1} s · every number of this page and more is in <a href=\"report.json\">\
         report.json</a>; the scenario below is saved as <a href=\"scenario.toml\">scenario.toml</a>. \
         Reproduce with <code>stagesim --scenario scenario.toml report --seed {seed}{} --out DIR</code>.\
         </p>\n<pre>{}</pre>\n</body></html>\n",
        env!("CARGO_PKG_VERSION"),
        runtime_s,
        if review.options.quick { " --quick" } else { "" },
        esc(scenario_text)
    );
    h
}

fn section(h: &mut String, s: &Section) {
    let _ = write!(
        h,
        "<h2 id=\"{}\">{}</h2>\n<p class=\"src\">Rests on: {}.</p>\n<p class=\"cmd\">Reproduce: \
         <code>{}</code> ({:.1} s)</p>\n",
        s.key,
        esc(s.title),
        esc(s.sources),
        esc(&s.command),
        s.seconds
    );
    match &s.result {
        Err(e) => {
            let _ = writeln!(h, "<p class=\"fail\">This analysis did not run: {}</p>", esc(e));
        }
        Ok(v) => {
            let mut rows = Vec::new();
            scalars(v, "", &mut rows);
            h.push_str("<details open><summary>Key numbers</summary><table class=\"nums\">\n");
            for (k, val) in rows.iter().take(MAX_NUMBERS) {
                let _ = writeln!(h, "<tr><td>{}</td><td>{}</td></tr>", esc(k), esc(val));
            }
            if rows.len() > MAX_NUMBERS {
                let _ = writeln!(
                    h,
                    "<tr><td colspan=\"2\">… {} more in report.json</td></tr>",
                    rows.len() - MAX_NUMBERS
                );
            }
            h.push_str("</table></details>\n");
        }
    }
    if !s.figures.is_empty() {
        h.push_str("<div class=\"figs\">\n");
        for f in &s.figures {
            let p = f.display().to_string();
            let _ = writeln!(
                h,
                "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{0}\"></a><figcaption>{0}</figcaption></figure>",
                esc(&p)
            );
        }
        h.push_str("</div>\n");
    }
}

/// Flattens scalar leaves (numbers, strings, booleans) up to two levels deep, skipping arrays.
fn scalars(v: &Value, prefix: &str, out: &mut Vec<(String, String)>) {
    let Value::Object(map) = v else { return };
    let depth = prefix.matches('.').count() + usize::from(!prefix.is_empty());
    for (k, x) in map {
        let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
        match x {
            Value::Number(n) => out.push((key, n.as_f64().map(|f| sig(f, 5)).unwrap_or_default())),
            Value::Bool(b) => out.push((key, b.to_string())),
            Value::String(s) => out.push((key, s.clone())),
            Value::Object(_) if depth < 2 => scalars(x, &key, out),
            _ => {}
        }
    }
}

/// Escapes text for HTML.
fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            _ => o.push(c),
        }
    }
    o
}

const CSS: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
h1{margin-bottom:.2em}h2{border-bottom:1px solid #ccc;margin-top:2em}.lead{font-size:1.1em}\
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ddd;padding:3px 8px;text-align:left;vertical-align:top}\
th{background:#f3f3f3}.pass{background:#d9f2d9;font-weight:bold}.warn{background:#fff2c2;font-weight:bold}\
.fail{background:#f8d0d0;font-weight:bold}.na{background:#eee;font-weight:bold}.src,.cmd{color:#555}.nums td:first-child{font-family:monospace}\
.figs{display:flex;flex-wrap:wrap;gap:10px}figure{margin:0;width:520px}figure img{width:100%;border:1px solid #ddd}\
figcaption{font-size:.8em;color:#666}pre{background:#f7f7f7;padding:1em;overflow:auto;font-size:.85em}\
nav{margin:1em 0;line-height:1.8}code{background:#f3f3f3;padding:0 3px}";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(esc("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
    }

    #[test]
    fn flattens_two_levels_of_scalars() {
        let v = serde_json::json!({"a": 1.5, "b": {"c": true, "d": {"e": "x", "f": {"g": 1}}}, "h": [1, 2]});
        let mut rows = vec![];
        scalars(&v, "", &mut rows);
        assert_eq!(
            rows,
            [
                ("a".into(), "1.5000".into()),
                ("b.c".into(), "true".into()),
                ("b.d.e".into(), "x".into())
            ]
        );
    }
}
