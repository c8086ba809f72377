//! `lightlab grade --exercise DIR SUB... | SUBDIR`: a whole class at once, graded by
//! [`lightlab::class`]. The result is a table on standard output (text, `--csv` or `--json`)
//! and, with `--html`, a printable report ([`lightlab::class::report`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use lightlab::class::{self, Class, Row, tables};
use lightlab::lesson;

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
    let class = Class::new(&l, step)?;
    let files = class::collect(args, |folder| {
        eprintln!(
            "lightlab: warning: {}: no .toml files in the folder",
            lightlab::text::path(folder)
        );
    })?;
    if files.is_empty() {
        anyhow::bail!("no submissions to grade");
    }
    if let Some(h) = html {
        let mut inputs = super::lesson_inputs(&l);
        inputs.extend(files.iter().cloned());
        super::check_output(h, &inputs)?;
    }
    let grader = class.grader(html.is_some());
    let bar = indicatif::ProgressBar::new(files.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("grading {bar:30} {pos}/{len}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let rows: Vec<Row> = grader.grade_all(&files, || bar.inc(1));
    bar.finish_and_clear();
    if let Some(h) = html {
        let page = class::report::html(&l, grader.targets(), &rows);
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
        outln!("{}", serde_json::to_string_pretty(&tables::json(&l, &rows))?)?;
    } else if csv {
        let mut w = ::csv::Writer::from_writer(std::io::stdout().lock());
        for record in tables::csv_records(&rows) {
            w.write_record(&record)?;
        }
        w.flush()?;
    } else {
        out!("{}", tables::table(&l, &rows))?;
    }
    Ok(ExitCode::from(class::exit_status(&rows)))
}
