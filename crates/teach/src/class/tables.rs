//! A graded class as the terminal's table, CSV records and JSON (`lightlab grade`'s text,
//! `--csv` and `--json`). Text from files (names, file names, titles, reasons) is escaped for
//! the terminal in the table and guarded against spreadsheet formulas in CSV; JSON holds it
//! as it is.

use std::fmt::Write as _;

use lightlab_model::text::escape;
use lightlab_render::compare::{Check, Comparison};

use super::rows::{Row, summary};
use crate::lesson::{Lesson, fingerprint};

/// What the class JSON's `schema` says; a change to its keys or their meaning changes it.
pub const SCHEMA: &str = "lightlab-class/1";

/// The figures of a comparison, named as the rule's metrics are, in [`Check::NAMES`]'s order.
fn figures(c: &Comparison) -> [(&'static str, f64); 7] {
    [
        ("max_diff", c.max_diff as f64),
        ("rmse", c.rmse),
        ("share_over_1", c.share_over_1),
        ("share_over_4", c.share_over_4),
        ("flip_mean", c.flip_mean),
        ("flip_p95", c.flip_p95),
        ("flip_p99", c.flip_p99),
    ]
}

/// The class as JSON: the lesson, its fingerprint, the summary per step and every row.
pub fn json(l: &Lesson, rows: &[Row]) -> serde_json::Value {
    let rows_json: Vec<serde_json::Value> = rows
        .iter()
        .map(|r| {
            let metrics = r.grade.as_ref().map(|g| {
                let m: serde_json::Map<String, serde_json::Value> = figures(&g.comparison)
                    .into_iter()
                    .map(|(k, v)| (k.to_string(), serde_json::json!(v)))
                    .collect();
                serde_json::Value::Object(m)
            });
            let checks: Vec<serde_json::Value> = r
                .grade
                .iter()
                .flat_map(|g| &g.checks)
                .map(
                    |k| serde_json::json!({"metric": k.name, "value": k.value, "limit": k.limit, "passed": k.passed()}),
                )
                .collect();
            serde_json::json!({
                "file": r.file.display().to_string(),
                "student": r.student,
                "step": r.step,
                "verdict": r.verdict.word(),
                "reason": r.reason,
                "warning": r.warning,
                "metrics": metrics,
                "checks": checks,
                "hints": r.hints,
            })
        })
        .collect();
    let summary: Vec<serde_json::Value> = summary(rows)
        .into_iter()
        .map(|(s, c)| serde_json::json!({"step": s, "passed": c[0], "failed": c[1], "not_graded": c[2]}))
        .collect();
    serde_json::json!({
        "schema": SCHEMA,
        "lesson": l.title,
        "fingerprint": l.fingerprint,
        "renderer": "cpu-f64",
        "summary": summary,
        "rows": rows_json,
    })
}

/// A CSV cell a spreadsheet shows as text: one that starts like a formula (`=`, `+`, `-`, `@`,
/// tab, CR) gets a leading `'`.
fn cell(s: &str) -> String {
    if s.starts_with(['=', '+', '-', '@', '\t', '\r']) {
        format!("'{s}")
    } else {
        s.to_string()
    }
}

/// The class as CSV records, the head first, then one a row; a CSV writer quotes them.
pub fn csv_records(rows: &[Row]) -> Vec<Vec<String>> {
    let mut head: Vec<String> = ["file", "student", "step", "verdict"].map(String::from).to_vec();
    head.extend(Check::NAMES.iter().map(|n| n.to_string()));
    head.extend(["reason", "hints", "warning"].map(String::from));
    let mut out = vec![head];
    for r in rows {
        let mut rec = vec![
            cell(&r.file.display().to_string()),
            cell(r.student.as_deref().unwrap_or("")),
            r.step.map(|s| s.to_string()).unwrap_or_default(),
            r.verdict.word().to_string(),
        ];
        match &r.grade {
            Some(g) => rec.extend(figures(&g.comparison).iter().map(|(_, v)| v.to_string())),
            None => rec.extend(std::iter::repeat_n(String::new(), 7)),
        }
        rec.push(cell(r.reason.as_deref().unwrap_or("")));
        rec.push(cell(&r.hints.join(" | ")));
        rec.push(cell(r.warning.as_deref().unwrap_or("")));
        out.push(rec);
    }
    out
}

/// `s` cut to `n` characters (ending in `…` when cut).
fn cut(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        s.to_string()
    } else {
        format!("{}…", s.chars().take(n - 1).collect::<String>())
    }
}

/// The class as the terminal's table, each line ending in a line feed: the lesson, one line a
/// submission (file, student, step, verdict, mean FLIP, largest difference, a note), then the
/// summary per step.
pub fn table(l: &Lesson, rows: &[Row]) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "lesson        {} ({})",
        escape(&l.title),
        fingerprint::short(&l.fingerprint)
    );
    let names: Vec<String> = rows
        .iter()
        .map(|r| {
            cut(
                &escape(
                    &r.file
                        .file_name()
                        .map(|n| n.to_string_lossy().into_owned())
                        .unwrap_or_default(),
                ),
                32,
            )
        })
        .collect();
    let students: Vec<String> = rows
        .iter()
        .map(|r| cut(&escape(r.student.as_deref().unwrap_or("-")), 24))
        .collect();
    let wf = names.iter().map(|n| n.chars().count()).max().unwrap_or(4).max(4);
    let ws = students.iter().map(|n| n.chars().count()).max().unwrap_or(7).max(7);
    let _ = writeln!(
        o,
        "{:<wf$}  {:<ws$}  step  {:<10}  {:>9}  {:>8}  note",
        "file", "student", "verdict", "flip_mean", "max_diff"
    );
    for ((r, name), student) in rows.iter().zip(&names).zip(&students) {
        let step = r.step.map(|s| s.to_string()).unwrap_or_else(|| "-".into());
        let (flip, diff) = match &r.grade {
            Some(g) => (
                format!("{:.4}", g.comparison.flip_mean),
                g.comparison.max_diff.to_string(),
            ),
            None => ("-".into(), "-".into()),
        };
        let note = match (&r.reason, r.hints.first(), &r.warning) {
            (Some(why), _, _) => escape(why),
            (None, Some(h), _) => format!("{}{}", escape(h), if r.hints.len() > 1 { " …" } else { "" }),
            (None, None, Some(w)) => format!("warning: {}", escape(w)),
            _ => String::new(),
        };
        let _ = writeln!(
            o,
            "{name:<wf$}  {student:<ws$}  {step:>4}  {:<10}  {flip:>9}  {diff:>8}  {note}",
            r.verdict.word()
        );
    }
    for (s, c) in summary(rows) {
        let s = s.map(|s| format!("step {s}")).unwrap_or_else(|| "no step".into());
        let _ = writeln!(
            o,
            "summary       {s}: {} passed, {} failed, {} not graded",
            c[0], c[1], c[2]
        );
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::class::Verdict;

    fn row(step: Option<u32>, verdict: Verdict, student: &str) -> Row {
        Row {
            file: format!("{student}.toml").into(),
            student: Some(student.to_string()),
            step,
            verdict,
            reason: None,
            warning: None,
            grade: None,
            hints: Vec::new(),
            png: None,
        }
    }

    #[test]
    fn cells_that_start_like_a_formula_are_text_and_long_names_are_cut() {
        assert_eq!(cell("=1+1"), "'=1+1");
        assert_eq!(cell("-x"), "'-x");
        assert_eq!(cell("Ada"), "Ada");
        assert_eq!(cut("abcdef", 4), "abc…");
        assert_eq!(cut("abcd", 4), "abcd");
        let rows = [row(Some(2), Verdict::Passed, "@sum")];
        let records = csv_records(&rows);
        assert_eq!(records[0].len(), 4 + Check::NAMES.len() + 3);
        assert_eq!(records[1][1], "'@sum");
        assert_eq!(records[1][4..11], [""; 7]);
    }

    #[test]
    fn the_summary_counts_each_step_with_the_unknown_step_last_and_the_status_is_the_worst() {
        let rows = [
            row(None, Verdict::NotGraded, "a"),
            row(Some(3), Verdict::Failed, "b"),
            row(Some(1), Verdict::Passed, "c"),
            row(Some(3), Verdict::Passed, "d"),
        ];
        assert_eq!(
            summary(&rows),
            [(Some(1), [1, 0, 0]), (Some(3), [1, 1, 0]), (None, [0, 0, 1])]
        );
        assert_eq!(crate::class::exit_status(&rows), 1);
        assert_eq!(crate::class::exit_status(&rows[1..]), 2);
        assert_eq!(crate::class::exit_status(&rows[2..]), 0);
    }
}
