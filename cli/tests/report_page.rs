//! The report page reads like a design review (issue 16): rendered for the default and the
//! 3u-target scenarios with `report --quick`, it must give every figure a caption of at least one
//! sentence, print counts as integers in its key numbers, name quick mode, carry the print CSS
//! that keeps table rows and figures whole, head the page with scenario, version and date, and
//! say whether the design is the shipped baseline (with the README repeating that sentence).

use std::path::{Path, PathBuf};

mod support;

fn render(scenario: Option<&Path>, name: &str) -> (String, PathBuf) {
    let dir = support::quick_report(scenario, &format!("page-{name}"));
    (std::fs::read_to_string(dir.join("index.html")).expect("index.html"), dir)
}

/// The texts between `open` and `close`, in order.
fn between<'a>(s: &'a str, open: &str, close: &str) -> Vec<&'a str> {
    let mut out = vec![];
    let mut rest = s;
    while let Some(i) = rest.find(open) {
        let after = &rest[i + open.len()..];
        let Some(j) = after.find(close) else { break };
        out.push(&after[..j]);
        rest = &after[j + close.len()..];
    }
    out
}

fn strip_tags(s: &str) -> String {
    let mut out = String::new();
    let mut inside = false;
    for c in s.chars() {
        match c {
            '<' => inside = true,
            '>' => inside = false,
            _ if !inside => out.push(c),
            _ => {}
        }
    }
    out
}

fn words(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Key-number rows that are counts: their value must be a bare integer.
const COUNTS: [&str; 10] = [
    "stages in the design",
    "stages the target needs (exact)",
    "stages the target needs (paper eq 7)",
    "stages with system margins",
    "stages ejected",
    "stages in the stack",
    "wires per stage",
    "runs",
    "Monte Carlo samples",
    "communication steps",
];

fn check_page(html: &str, dir: &Path) {
    // Figures: one caption each, at least one sentence, not a file name.
    let figures = between(html, "<figure>", "</figure>");
    let pngs = between(html, "<img src=\"", "\"");
    assert!(figures.len() >= 25, "only {} figures", figures.len());
    assert_eq!(figures.len(), pngs.len(), "a figure without an image or the other way round");
    for f in &figures {
        let cap = between(f, "<figcaption>", "<span class=\"file\">");
        assert_eq!(cap.len(), 1, "figure without a caption: {f}");
        let text = words(&strip_tags(cap[0]));
        assert!(
            text.ends_with('.') && text.split(' ').count() >= 8,
            "caption is not a sentence: {text:?} in {f}"
        );
        assert!(!text.contains(".png") && !text.contains("no caption"), "placeholder: {text}");
    }
    for p in &pngs {
        assert!(dir.join(p).is_file(), "figure {p} missing");
    }

    // Key numbers: a table per section, counts as integers, no whole value printed as "x.0".
    let tables = between(html, "<table class=\"nums\">", "</table>");
    assert_eq!(tables.len(), 8, "a key-number table per section");
    let mut counts_seen = 0;
    for t in &tables {
        for row in between(t, "<tr><td>", "</td></tr>") {
            let (name, value) = row.split_once("</td><td>").expect("two cells");
            for token in value.split(|c: char| c.is_whitespace() || c == '(' || c == ')') {
                let frac = token.split_once('.').map(|(_, f)| f);
                assert!(
                    !frac.is_some_and(|f| !f.is_empty() && f.bytes().all(|b| b == b'0')),
                    "{name}: {value} prints a whole number as a float"
                );
            }
            if COUNTS.contains(&name) {
                counts_seen += 1;
                assert!(
                    !value.is_empty() && value.bytes().all(|b| b.is_ascii_digit()),
                    "{name} is a count, printed {value:?}"
                );
            }
        }
    }
    assert!(counts_seen >= 6, "only {counts_seen} count rows found");

    // Quick mode named, in the header and in the lead.
    assert!(html.contains("QUICK RUN") && html.contains("Quick run:"), "quick mode not named");

    // Header: scenario, version, date.
    let head = between(html, "<header class=\"head\">", "</header>");
    assert_eq!(head.len(), 1, "no page header");
    let head = head[0];
    assert!(head.contains("scenario: "), "{head}");
    assert!(head.contains(&format!("stagesim {}", env!("CARGO_PKG_VERSION"))), "{head}");
    assert!(
        head.split(" · ").any(|p| p.len() == 10
            && p.bytes().enumerate().all(|(i, b)| if i == 4 || i == 7 {
                b == b'-'
            } else {
                b.is_ascii_digit()
            })),
        "no YYYY-MM-DD date in {head}"
    );

    // Print CSS: a paginated document.
    let css = between(html, "<style>", "</style>").concat();
    let print = css.split_once("@media print{").map(|(_, p)| p).expect("print CSS");
    for rule in ["tr{break-inside:avoid}", "figure{break-inside:avoid}", "h2,h3{break-after:avoid}"]
    {
        assert!(print.contains(rule), "print CSS lacks {rule}");
    }
    assert!(css.contains("@page{"), "no @page rule");
    // Every printed page says which review it is and which page.
    assert!(css.contains("@top-left{content:\"stagesim design review"), "no running header");
    assert!(css.contains("counter(pages)"), "no page numbers");

    // The numbers behind a figure, where its command wrote them, are linked and there.
    let data = between(html, "<a class=\"file\" href=\"", "\"");
    assert!(data.iter().any(|d| d.ends_with("mission/paper_fig4_delta_v_error.csv")), "{data:?}");
    for d in &data {
        assert!(dir.join(d).is_file(), "data file {d} missing");
    }
}

#[test]
fn default_page_is_a_readable_review_of_the_baseline() {
    let (html, dir) = render(None, "default");
    check_page(&html, &dir);
    assert!(html.contains("embedded default"), "header does not name the default");
    let para = between(&html, "<b>The shipped baseline.</b> ", " On this run");
    assert_eq!(para.len(), 1, "no baseline paragraph on the default design's page");
    let sentence = words(para[0]);
    assert!(sentence.contains("expected to fail"), "{sentence}");
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md"))
        .expect("README.md");
    assert!(
        words(&readme.replace("> ", " ")).contains(&sentence),
        "the README's demo description must repeat: {sentence}"
    );
    assert!(html.contains("On this run it fails "), "the FAILed checks are not named");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn target_page_is_a_readable_review_of_another_design() {
    let scenario = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/3u-target.toml"));
    let (html, dir) = render(Some(scenario), "target");
    check_page(&html, &dir);
    assert!(html.contains("3u-target.toml"), "header does not name the scenario");
    assert!(!html.contains("The shipped baseline."), "the target is not the baseline");
    assert!(html.contains("differs from the embedded default"));
    std::fs::remove_dir_all(&dir).unwrap();
}
