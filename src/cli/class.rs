//! `lightlab grade --exercise DIR SUB... | SUBDIR`: a whole class at once. Every submission is
//! graded on the cores (rayon), each for the step its header names (or `--step`); one that does
//! not load, or answers another lesson, version or step, becomes a row that says why and the
//! batch goes on. The result is a table on standard output (text, `--csv` or `--json`) and,
//! with `--html`, a printable report ([`super::class_report`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use image::RgbImage;
use lightlab::compare::Comparison;
use lightlab::grade::{self, submission};
use lightlab::lesson::{self, Lesson};
use lightlab::text::escape;
use rayon::prelude::*;

use super::class_table::{Row, StepTarget, Verdict, summary};

/// The most submissions graded at once: a folder with more is refused before any is read
/// (each row keeps its figures and, for the report, its image as PNG: about 30 KB).
pub const MAX_SUBMISSIONS: usize = 1000;
/// The most entries of a folder looked at (files of other kinds included) before it is refused.
pub const MAX_FOLDER_ENTRIES: usize = 20_000;

/// What the class JSON's `schema` says.
const SCHEMA: &str = "lightlab-class/1";

/// The submissions that `args` names: files as given, and the `.toml` files of each folder
/// (hidden files left out), sorted by name; refused past [`MAX_SUBMISSIONS`].
pub fn collect(args: &[PathBuf]) -> anyhow::Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let too_many = || {
        anyhow::anyhow!(
            "more than {MAX_SUBMISSIONS} submissions: a class is graded {MAX_SUBMISSIONS} submissions at most at once; split the folder"
        )
    };
    for a in args {
        if !a.is_dir() {
            out.push(a.clone());
            if out.len() > MAX_SUBMISSIONS {
                return Err(too_many());
            }
            continue;
        }
        let mut found = Vec::new();
        let entries =
            std::fs::read_dir(a).with_context(|| format!("{}: cannot read the folder", lightlab::files::shown(a)))?;
        for (seen, e) in entries.enumerate() {
            if seen >= MAX_FOLDER_ENTRIES {
                anyhow::bail!(
                    "{}: the folder holds more than {MAX_FOLDER_ENTRIES} entries; a class is graded from a folder of at most that many (and {MAX_SUBMISSIONS} submissions)",
                    lightlab::files::shown(a)
                );
            }
            let Ok(e) = e else { continue };
            let name = e.file_name();
            let name = name.to_string_lossy();
            if name.starts_with('.') || !name.to_ascii_lowercase().ends_with(".toml") {
                continue;
            }
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                continue;
            }
            found.push(e.path());
            if out.len() + found.len() > MAX_SUBMISSIONS {
                return Err(too_many());
            }
        }
        if found.is_empty() {
            eprintln!(
                "lightlab: warning: {}: no .toml files in the folder",
                lightlab::text::path(a)
            );
        }
        found.sort();
        out.extend(found);
    }
    Ok(out)
}

/// Encodes an RGB image as PNG bytes.
fn png(img: &RgbImage) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .ok()?;
    Some(out)
}

/// The targets of every exercise step of `l`, in parallel.
fn targets(l: &Lesson, with_png: bool) -> Vec<StepTarget> {
    l.steps
        .par_iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let ex = s.exercise.as_ref()?;
            let image = grade::target_image(ex).map_err(|e| e.to_string());
            let png = if with_png {
                image.as_ref().ok().and_then(png)
            } else {
                None
            };
            Some(StepTarget {
                step: i as u32 + 1,
                title: s.title.clone(),
                image,
                png,
            })
        })
        .collect()
}

/// Grades the submission at `file` against `l` (targets made in `targets`).
fn grade_one(l: &Lesson, targets: &[StepTarget], given: Option<u32>, file: &Path, with_png: bool) -> Row {
    let mut row = Row {
        file: file.to_path_buf(),
        student: None,
        step: given,
        verdict: Verdict::NotGraded,
        reason: None,
        warning: None,
        grade: None,
        hints: Vec::new(),
        png: None,
    };
    let loaded = match submission::load(file) {
        Ok(s) => s,
        Err(e) => {
            row.reason = Some(e.to_string());
            return row;
        }
    };
    if let Some(h) = &loaded.header {
        row.student = h.student.clone();
        row.step = Some(given.unwrap_or(h.step));
    }
    let (step, warning) = match super::submission_step::step_of(l, given, loaded.header.as_ref()) {
        Ok(s) => s,
        Err(m) => {
            row.reason = Some(m);
            return row;
        }
    };
    row.warning = warning;
    let Some(s) = l.step(step as usize - 1) else {
        row.reason = Some(format!(
            "step {step} is out of range; the lesson has {} steps ({})",
            l.len(),
            super::submission_step::exercise_steps(l)
        ));
        return row;
    };
    let Some(ex) = &s.exercise else {
        row.reason = Some(format!(
            "step {step} is not an exercise; {}",
            super::submission_step::exercise_steps(l)
        ));
        return row;
    };
    let Some(target) = targets.iter().find(|t| t.step == step) else {
        row.reason = Some(format!("step {step} has no target"));
        return row;
    };
    let target = match &target.image {
        Ok(t) => t,
        Err(e) => {
            row.reason = Some(format!("the target of step {step} cannot be rendered: {e}"));
            return row;
        }
    };
    let result = grade::check_locks(ex, &s.scene, &loaded.scene).and_then(|admitted| {
        let img = grade::render(&admitted, ex.size, "submitted")?;
        let g = grade::grade_images(target, &img, &ex.pass)?;
        Ok((admitted, img, g))
    });
    match result {
        Ok((admitted, img, g)) => {
            row.verdict = if g.passed() { Verdict::Passed } else { Verdict::Failed };
            if !g.passed() {
                row.hints = grade::exercise_hints(ex, &admitted);
            }
            if with_png {
                row.png = png(&img);
            }
            row.grade = Some(g);
        }
        Err(e) => row.reason = Some(e.to_string()),
    }
    row
}

/// The class's exit status: 1 when any is not graded, else 2 when any failed, else 0.
fn status(rows: &[Row]) -> ExitCode {
    if rows.iter().any(|r| r.verdict == Verdict::NotGraded) {
        ExitCode::from(1)
    } else if rows.iter().any(|r| r.verdict == Verdict::Failed) {
        ExitCode::from(2)
    } else {
        ExitCode::SUCCESS
    }
}

/// Grades a class: the submissions `args` names against the exercise `dir`.
pub fn run(
    args: &[PathBuf],
    dir: Option<&Path>,
    step: Option<u32>,
    json: bool,
    csv: bool,
    html: Option<&Path>,
) -> anyhow::Result<ExitCode> {
    let Some(dir) = dir else {
        anyhow::bail!("a class is graded against an exercise: give --exercise NAME|DIR");
    };
    let l = lesson::open(dir)?;
    if l.steps.iter().all(|s| s.exercise.is_none()) {
        anyhow::bail!(
            "{}: {}",
            lightlab::files::shown(&l.file),
            super::submission_step::exercise_steps(&l)
        );
    }
    if let Some(n) = step {
        match l.step(n as usize - 1) {
            Some(s) if s.exercise.is_some() => {}
            _ => anyhow::bail!(
                "{}: --step {n} is not an exercise of the lesson; {}",
                lightlab::files::shown(&l.file),
                super::submission_step::exercise_steps(&l)
            ),
        }
    }
    let files = collect(args)?;
    if files.is_empty() {
        anyhow::bail!("no submissions to grade");
    }
    if let Some(h) = html {
        let mut inputs = super::lesson_inputs(&l);
        inputs.extend(files.iter().cloned());
        super::check_output(h, &inputs)?;
    }
    let with_png = html.is_some();
    let targets = targets(&l, with_png);
    let bar = indicatif::ProgressBar::new(files.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("grading {bar:30} {pos}/{len}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let rows: Vec<Row> = files
        .par_iter()
        .map(|f| {
            let r = grade_one(&l, &targets, step, f, with_png);
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    if let Some(h) = html {
        let page = super::class_report::html(&l, &targets, &rows);
        lightlab::files::atomic::write_atomically(h, ".html", |out| {
            use std::io::Write as _;
            out.write_all(page.as_bytes()).map_err(|e| e.to_string())
        })?;
        eprintln!(
            "lightlab: wrote the class report {} ({} bytes)",
            lightlab::text::path(h),
            page.len()
        );
    }
    if json {
        outln!("{}", serde_json::to_string_pretty(&to_json(&l, &rows))?)?;
    } else if csv {
        print_csv(&rows)?;
    } else {
        print_table(&l, &rows)?;
    }
    Ok(status(&rows))
}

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

fn to_json(l: &Lesson, rows: &[Row]) -> serde_json::Value {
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

fn print_csv(rows: &[Row]) -> anyhow::Result<()> {
    let mut w = csv::Writer::from_writer(std::io::stdout().lock());
    let mut head = vec!["file", "student", "step", "verdict"];
    head.extend(lightlab::compare::Check::NAMES);
    head.extend(["reason", "hints", "warning"]);
    w.write_record(&head)?;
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
        w.write_record(&rec)?;
    }
    w.flush()?;
    Ok(())
}

/// `s` cut to `n` characters (ending in `…` when cut).
fn cut(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        s.to_string()
    } else {
        format!("{}…", s.chars().take(n - 1).collect::<String>())
    }
}

fn print_table(l: &Lesson, rows: &[Row]) -> anyhow::Result<()> {
    outln!(
        "lesson        {} ({})",
        escape(&l.title),
        lesson::fingerprint::short(&l.fingerprint)
    )?;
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
    outln!(
        "{:<wf$}  {:<ws$}  step  {:<10}  {:>9}  {:>8}  note",
        "file",
        "student",
        "verdict",
        "flip_mean",
        "max_diff"
    )?;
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
        outln!(
            "{name:<wf$}  {student:<ws$}  {step:>4}  {:<10}  {flip:>9}  {diff:>8}  {note}",
            r.verdict.word()
        )?;
    }
    for (s, c) in summary(rows) {
        let s = s.map(|s| format!("step {s}")).unwrap_or_else(|| "no step".into());
        outln!(
            "summary       {s}: {} passed, {} failed, {} not graded",
            c[0],
            c[1],
            c[2]
        )?;
    }
    Ok(())
}
