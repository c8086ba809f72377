//! The class report, `--html REPORT.html`: one self-contained page to print (the images are
//! inline PNG data and the style is in the page, as in the handout). At its head, passed,
//! failed and not graded per step; then one row per submission: the student's name, the step,
//! the verdict, the figures against their limits, the student's image beside the target's,
//! and the direction-only hints (or why it was not graded). Every text from a file (names,
//! file names, titles) is escaped for HTML ([`lightlab_model::text::html`]).

use std::fmt::Write as _;

use lightlab_model::text;

use super::rows::{Row, StepTarget, Verdict, summary};
use crate::grade::submission;
use crate::lesson::{Lesson, fingerprint};

const STYLE: &str = r#"
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", Arial, Helvetica, sans-serif; color: #111; background: #fff; margin: 0; font-size: 9pt; line-height: 1.25; }
header { padding: 6mm 10mm 2mm; }
h1 { font-size: 17pt; margin: 0 0 1mm; }
header p { margin: 0.5mm 0; }
table { border-collapse: collapse; }
table.summary th, table.summary td { border: 1px solid #888; padding: 0.4mm 2mm; text-align: left; }
table.summary th { background: #e6e6e6; }
table.class { width: 100%; margin-top: 3mm; }
table.class > thead th { background: #e6e6e6; border: 1px solid #888; padding: 0.5mm 1.5mm; text-align: left; }
table.class > tbody > tr { break-inside: avoid; page-break-inside: avoid; }
table.class > tbody > tr > td { border: 1px solid #888; padding: 1mm 1.5mm; vertical-align: top; }
thead { display: table-header-group; }
.imgs { display: flex; gap: 2mm; }
.imgs figure { margin: 0; text-align: center; font-size: 7.5pt; }
.imgs img { width: 28mm; height: auto; display: block; border: 1px solid #444; image-rendering: pixelated; }
td.passed { color: #176b2c; font-weight: bold; }
td.failed { color: #a33a12; font-weight: bold; }
td.notgraded { color: #555; font-weight: bold; }
table.figs td { border: none; padding: 0 1.5mm 0 0; font-family: "DejaVu Sans Mono", monospace; font-size: 7.5pt; white-space: nowrap; }
td.over { color: #a33a12; }
ul.hints { margin: 0; padding-left: 4mm; }
.file { color: #555; font-size: 7.5pt; word-break: break-all; }
@page { size: A4; margin: 8mm; }
@media print { header { padding: 0 2mm 2mm; } }
"#;

fn img(png: &[u8], alt: &str) -> String {
    format!(
        "<img alt=\"{}\" src=\"data:image/png;base64,{}\">",
        text::html(alt),
        text::base64(png)
    )
}

/// The report of a graded class as one HTML document: `targets` from the class's grader
/// ([`super::Grader::targets`]), `rows` graded with images (`with_png`) to show them.
pub fn html(l: &Lesson, targets: &[StepTarget], rows: &[Row]) -> String {
    let mut o = String::new();
    let title = format!("Class report: {}", l.title);
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n",
        text::html(&title)
    );
    let _ = writeln!(o, "<header><h1>{}</h1>", text::html(&title));
    let _ = writeln!(
        o,
        "<p>{} submissions · lesson fingerprint {} · graded by lightlab {} on the f64 CPU reference</p>",
        rows.len(),
        text::html(&fingerprint::short(&l.fingerprint)),
        text::html(submission::VERSION)
    );
    o += "<table class=\"summary\"><tr><th>step</th><th>passed</th><th>failed</th><th>not graded</th></tr>\n";
    for (s, c) in summary(rows) {
        let name = match s {
            Some(s) => {
                let t = targets
                    .iter()
                    .find(|t| t.step == s)
                    .map(|t| t.title.as_str())
                    .unwrap_or("");
                format!("{s}. {}", text::html(t))
            }
            None => "no step".into(),
        };
        let _ = writeln!(
            o,
            "<tr><td>{name}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            c[0], c[1], c[2]
        );
    }
    o += "</table></header>\n";
    o += "<table class=\"class\"><thead><tr><th>student</th><th>step</th><th>verdict</th><th>yours · target</th><th>figures</th><th>hints</th></tr></thead>\n<tbody>\n";
    for r in rows {
        let file = r
            .file
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let student = r.student.as_deref().unwrap_or("(no name)");
        let (class, word) = match r.verdict {
            Verdict::Passed => ("passed", "passed"),
            Verdict::Failed => ("failed", "failed"),
            Verdict::NotGraded => ("notgraded", "not graded"),
        };
        let step = r.step.map(|s| s.to_string()).unwrap_or_else(|| "–".into());
        let _ = write!(
            o,
            "<tr class=\"row {class}\"><td>{}<div class=\"file\">{}</div></td><td>{step}</td><td class=\"{class}\">{word}</td>",
            text::html(student),
            text::html(&file)
        );
        o += "<td><div class=\"imgs\">";
        if let Some(p) = &r.png {
            let _ = write!(
                o,
                "<figure>{}<figcaption>yours</figcaption></figure>",
                img(p, "the student's image")
            );
        }
        if r.grade.is_some()
            && let Some(t) = r.step.and_then(|s| targets.iter().find(|t| t.step == s))
            && let Some(p) = &t.png
        {
            let _ = write!(
                o,
                "<figure>{}<figcaption>target</figcaption></figure>",
                img(p, "the target's image")
            );
        }
        o += "</div></td><td>";
        if let Some(g) = &r.grade {
            o += "<table class=\"figs\">";
            for c in &g.checks {
                let v = if c.name == "max_diff" {
                    format!("{:.0}", c.value)
                } else {
                    format!("{:.4}", c.value)
                };
                let over = if c.passed() { "" } else { " class=\"over\"" };
                let _ = write!(
                    o,
                    "<tr><td>{}</td><td{over}>{v}</td><td>≤ {}</td></tr>",
                    text::html(c.name),
                    c.limit
                );
            }
            o += "</table>";
        }
        o += "</td><td>";
        if let Some(why) = &r.reason {
            let _ = write!(o, "{}", text::html(why));
        } else if !r.hints.is_empty() {
            o += "<ul class=\"hints\">";
            for h in &r.hints {
                let _ = write!(o, "<li>{}</li>", text::html(h));
            }
            o += "</ul>";
        }
        if let Some(w) = &r.warning {
            let _ = write!(o, "<div class=\"file\">warning: {}</div>", text::html(w));
        }
        o += "</td></tr>\n";
    }
    o += "</tbody></table>\n</body>\n</html>\n";
    o
}
