//! The report page: one self-contained HTML file (no scripts, no network), figures as PNG files
//! beside it.
//!
//! What makes it read like a design review: a header naming scenario, stagesim version and date
//! (on screen and at the top of the printed document); a paragraph saying whether the design is
//! the shipped baseline and why its FAILs are expected; the checks; per section the key numbers
//! ([`super::numbers`], curated from the typed results, human names and units) and each figure
//! at its natural width with a caption saying what it shows and what to look for
//! ([`super::captions`]). Print CSS makes a paginated document: no table row split across
//! pages, figures kept with their captions, headings kept with what follows.

use super::captions::{CAPTIONS, caption};
use super::numbers::key_numbers;
use crate::cmd::report::Section;
use crate::table::sig;
use review::Design;
use review::checks::Verdict;
use review::report::Review;
use review::scenario::Target;
use std::fmt::Write as _;

/// The README's description of the demo repeats this sentence word for word (a test checks it).
pub const BASELINE_NOTE: &str = "The embedded default is the published minimum-performance \
    baseline (paper Table 1, thesis sections 1.1.1 and 2.1), reviewed as published: it is \
    expected to fail the checks it fails, and those findings are real properties of that design \
    (the limits come from the scenario's requirements and the standards named in the source \
    column), not errors of the review.";

/// What the page is a review of, for its header.
#[derive(Debug, Clone)]
pub struct Header {
    /// The scenario file, or the embedded default.
    pub scenario: String,
    /// Date of the run, `YYYY-MM-DD` (UTC).
    pub date: String,
}

/// Renders the whole page.
pub fn html(
    review: &Review,
    header: &Header,
    scenario_text: &str,
    sections: &[Section],
    runtime_s: f64,
) -> String {
    let d = &review.design;
    let checks = &review.checks;
    let seed = review.options.seed;
    let mut h = String::new();
    let fails = checks.iter().filter(|c| c.verdict == Verdict::Fail).count();
    let warns = checks.iter().filter(|c| c.verdict == Verdict::Warn).count();
    let quick = review.options.quick;
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>stagesim design review: {scn}</title><style>{CSS}</style><style>{running}</style>\
         </head><body>\n\
         <header class=\"head\"><b>stagesim design review</b> · scenario: {scn} · stagesim \
         {ver} · {date} · seed {seed}{q}</header>\n<h1>stagesim design review</h1>\n<p class=\"lead\">{} stages of {} mN / {} s / {} h \
         thrusters on a {} kg spacecraft; mission: {}. <b>{} checks: {} FAIL, {} WARN.</b>{}</p>\n",
        d.stack().count,
        sig(d.propulsion().full_thrust_n * 1e3, 3),
        sig(d.propulsion().specific_impulse_s, 4),
        sig(d.stack().lifetime_s / review::units::HOUR, 4),
        sig(d.spacecraft().initial_mass_kg, 3),
        match d.mission().target {
            Target::Escape => format!(
                "escape from r0 = {} km ({} m/s)",
                sig(d.orbit().initial_radius_m / 1e3, 6),
                sig(d.mission().delta_v_target_m_s, 5)
            ),
            Target::DeltaV => format!("Delta-V {} m/s", sig(d.mission().delta_v_target_m_s, 5)),
        },
        checks.len(),
        fails,
        warns,
        if quick {
            " <span class=\"warn\">Quick run: small Monte Carlo sizes; statistical checks say \
             whether their sample resolves the limit.</span>"
        } else {
            ""
        },
        scn = esc(&header.scenario),
        ver = env!("CARGO_PKG_VERSION"),
        date = esc(&header.date),
        q = if quick { " · QUICK RUN (small Monte Carlo sizes)" } else { "" },
        running = running_header(header, seed, quick, fails, warns),
    );
    baseline(&mut h, review);

    h.push_str(
        "<h2 id=\"checks\">Design checks</h2>\n<table class=\"checks\"><thead><tr><th>verdict</th>\
         <th>check</th><th>value</th><th>limit</th><th>source of the limit / method</th></tr>\
         </thead>\n",
    );
    for c in checks {
        let _ = writeln!(
            h,
            "<tr><td class=\"{cls}\">{v}</td><td>{}</td><td>{}{}</td><td>{}</td><td>{}</td></tr>",
            esc(&c.name),
            esc(&c.value_text),
            c.fix.as_ref().map_or(String::new(), |f| format!(
                "<div class=\"fix\">What would fix it: {}</div>",
                esc(&super::fix_text(f))
            )),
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
        section(&mut h, s, review);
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

/// The paragraph on the shipped baseline: for the embedded default's design, that its FAILs are
/// expected and real, naming them; for any other design, that the verdicts are about it.
fn baseline(h: &mut String, review: &Review) {
    if review.design != Design::default_design() {
        h.push_str(
            "<p class=\"baseline\">This design differs from the embedded default (the published \
             baseline): every verdict below is about this design.</p>\n",
        );
        return;
    }
    let failed: Vec<String> = review
        .checks
        .iter()
        .filter(|c| c.verdict == Verdict::Fail)
        .map(|c| format!("<i>{}</i>", esc(&c.name)))
        .collect();
    let which = if failed.is_empty() {
        "On this run it fails none.".to_string()
    } else {
        format!(
            "On this run it fails {}: {}. Clearing them takes a change of design (wires, springs, \
             stack), not of the limits.",
            failed.len(),
            failed.join("; ")
        )
    };
    let _ = writeln!(
        h,
        "<p class=\"baseline\"><b>The shipped baseline.</b> {} {which}</p>",
        esc(BASELINE_NOTE)
    );
}

fn section(h: &mut String, s: &Section, review: &Review) {
    let _ = write!(
        h,
        "<section><h2 id=\"{}\">{}</h2>\n<p class=\"src\">Rests on: {}.</p>\n<p class=\"cmd\">\
         Reproduce: <code>{}</code> ({:.1} s)</p>\n",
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
        Ok(_) => {
            h.push_str(
                "<h3>Key numbers</h3>\n<table class=\"nums\"><thead><tr><th>quantity</th>\
                 <th>value</th></tr></thead>\n",
            );
            for n in key_numbers(s.key, &review.sections) {
                let _ = writeln!(h, "<tr><td>{}</td><td>{}</td></tr>", esc(&n.name), esc(&n.value));
            }
            let _ = writeln!(
                h,
                "</table>\n<p class=\"more\">Every number of this section, in SI units under its \
                 field name, is in <a href=\"report.json\">report.json</a> \
                 (<code>review.sections.{}</code>).</p>",
                s.key
            );
        }
    }
    // Figures in the order of the caption table (the papers' figure order, then the rest), not
    // alphabetical (which puts Fig 10 before Fig 3).
    let mut figures: Vec<String> = s.figures.iter().map(|f| f.display().to_string()).collect();
    figures.sort_by_key(|p| {
        let name = p.rsplit(['/', '\\']).next().unwrap_or(p);
        CAPTIONS.iter().position(|(f, _)| *f == name).unwrap_or(usize::MAX)
    });
    for p in &figures {
        // The figure's numbers, where its command wrote them beside it (`x.png` and `x.csv`).
        let csv = p.strip_suffix(".png").map(|stem| format!("{stem}.csv"));
        let data = match csv {
            Some(c) if s.data.iter().any(|d| d.display().to_string() == c) => {
                format!(" <a class=\"file\" href=\"{0}\">data: {0}</a>", esc(&c))
            }
            _ => String::new(),
        };
        let _ = writeln!(
            h,
            "<figure><a href=\"{0}\" title=\"open at full size\"><img src=\"{0}\" alt=\"{1}\">\
             </a><figcaption>{1} <span class=\"file\">{0}</span>{data}</figcaption></figure>",
            esc(p),
            esc(&caption(p))
        );
    }
    h.push_str("</section>\n");
}

/// The printed page's running header and footer (CSS page-margin boxes): what the review is of
/// and its verdict count on every page, and "page N of M", so a loose printed page still says
/// which review it belongs to.
fn running_header(header: &Header, seed: u64, quick: bool, fails: usize, warns: usize) -> String {
    let title = format!(
        "stagesim design review · {} · {} · seed {seed}{} · {fails} FAIL, {warns} WARN",
        header.scenario,
        header.date,
        if quick { " · QUICK RUN" } else { "" }
    );
    format!(
        "@page{{@top-left{{content:\"{}\";font:8pt sans-serif;color:#666}}\
         @bottom-right{{content:\"page \" counter(page) \" of \" counter(pages);font:8pt sans-serif;color:#666}}}}",
        css_string(&title)
    )
}

/// `s` as the inside of a CSS string: quotes and backslashes escaped, `<` written as a CSS
/// escape (so no `</style>` can close the block), line breaks (CSS counts form feed as one) as
/// spaces.
fn css_string(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' => o.push_str("\\\\"),
            '"' => o.push_str("\\\""),
            '<' => o.push_str("\\3c "),
            '\n' | '\r' | '\x0c' => o.push(' '),
            _ => o.push(c),
        }
    }
    o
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

/// Screen and print styles. Figures show at their natural width (1000 px, scaled down only to
/// the content width), one per row, so their 15 px axis text stays legible. Print: A4 pages, no
/// table row split across pages (`tr { break-inside: avoid }`), a figure kept with its caption
/// (`figure { break-inside: avoid }`), headings kept with what follows, table headers repeated.
const CSS: &str = "body{font-family:sans-serif;max-width:1040px;margin:1em auto;padding:0 1em;color:#222;line-height:1.4}\
h1{margin:.3em 0 .2em}h2{border-bottom:1px solid #ccc;margin-top:2em}h3{margin:1em 0 .3em;font-size:1.05em}\
.lead{font-size:1.1em}.head{font-size:.85em;color:#444;border-bottom:1px solid #ddd;padding:.3em 0}\
.baseline{background:#f4f4fb;border-left:4px solid #99c;padding:.5em .8em}\
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ddd;padding:3px 8px;text-align:left;vertical-align:top}\
th{background:#f3f3f3}.pass{background:#d9f2d9;font-weight:bold}.warn{background:#fff2c2;font-weight:bold}\
.fail{background:#f8d0d0;font-weight:bold}.na{background:#eee;font-weight:bold}.src,.cmd,.more{color:#555}\
.nums td:last-child{font-variant-numeric:tabular-nums}\
.fix{margin-top:.3em;font-size:.9em;color:#234;border-left:3px solid #6a8;padding-left:.4em}\
figure{margin:1.2em 0;max-width:1000px}figure img{width:100%;height:auto;border:1px solid #ddd}\
figcaption{font-size:.95em;color:#333;margin-top:.3em}.file{color:#888;font-size:.85em}\
pre{background:#f7f7f7;padding:1em;overflow:auto;font-size:.85em}\
nav{margin:1em 0;line-height:1.8}code{background:#f3f3f3;padding:0 3px}\
@page{size:A4;margin:14mm 12mm}\
@media print{body{max-width:none;margin:0;padding:0;font-size:10pt}nav{display:none}\
tr{break-inside:avoid}thead{display:table-header-group}figure{break-inside:avoid}\
h2,h3{break-after:avoid}figure img{width:100%;max-width:170mm}\
a{color:inherit;text-decoration:none}pre{white-space:pre-wrap}.head{font-size:9pt}}";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(esc("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
    }

    #[test]
    fn a_scenario_name_cannot_break_the_running_header() {
        let h =
            Header { scenario: "my \"odd\" </style> \\ name".into(), date: "2026-12-15".into() };
        let css = running_header(&h, 1, false, 2, 3);
        assert!(!css.contains("</style>") && css.contains("\\3c /style>"), "{css}");
        assert!(css.contains("my \\\"odd\\\"") && css.contains("2 FAIL, 3 WARN"), "{css}");
    }

    #[test]
    fn print_css_keeps_rows_and_figures_whole() {
        for rule in ["tr{break-inside:avoid}", "figure{break-inside:avoid}", "@page{"] {
            assert!(CSS.contains(rule), "{rule} missing");
        }
    }
}
