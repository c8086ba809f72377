//! `lightlab lessons`: the lessons shipped inside the binary, `lessons copy NAME DIR`, which
//! writes one out as the start of a teacher's own, and `lessons pack DIR -o PACK/`, which
//! writes the student pack of a teacher's lesson (see [`super::pack`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use clap::{Args, Subcommand};
use lightlab::files;
use lightlab::lesson;

#[derive(Args, Debug)]
#[command(
    args_conflicts_with_subcommands = true,
    after_help = "With no subcommand: one line per shipped lesson, its name, number of steps (and exercises) and title. \
A shipped lesson's name works wherever a lesson folder does: `lightlab render --lesson NAME -o OUT/`, \
`lightlab grade SUBMISSION --exercise NAME --step N`."
)]
pub struct LessonsArgs {
    #[command(subcommand)]
    pub command: Option<LessonsCommand>,
}

#[derive(Subcommand, Debug)]
pub enum LessonsCommand {
    /// Write a shipped lesson's files (lesson.toml, the steps' scenes and texts) into DIR, as the start of your own lesson.
    Copy {
        /// The shipped lesson (`lightlab lessons` lists them).
        name: String,
        /// The folder to write; created if missing, refused if it exists and is not empty.
        dir: PathBuf,
    },
    /// Write the student pack of a lesson: every exercise's target scene replaced by its image as grading renders it, with the lesson's fingerprint (no answers in it).
    Pack {
        /// The teacher's lesson (a shipped lesson's name, a lesson folder or its lesson.toml).
        lesson: PathBuf,
        /// The folder to write; created if missing, refused if it exists and is not empty.
        #[arg(short, long, value_name = "PACK")]
        out: PathBuf,
    },
}

pub fn run(a: LessonsArgs) -> anyhow::Result<ExitCode> {
    match a.command {
        None => list(),
        Some(LessonsCommand::Copy { name, dir }) => copy(&name, &dir),
        Some(LessonsCommand::Pack { lesson, out }) => super::pack::run(&lesson, &out),
    }
}

/// One line per shipped lesson: name, steps, exercises, title.
fn list() -> anyhow::Result<ExitCode> {
    let names = lesson::shipped_names();
    let width = names.iter().map(|n| n.chars().count()).max().unwrap_or(0);
    for name in names {
        let l = lesson::load(&lesson::shipped_dir().join(&name))?;
        let exercises = l.steps.iter().filter(|s| s.exercise.is_some()).count();
        let steps = match exercises {
            0 => format!("{} steps", l.len()),
            n => format!("{} steps, {n} exercises", l.len()),
        };
        outln!("{name:<width$}  {steps:<20}  {}", l.title)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Writes the shipped lesson `name` into `dir`: staged in a hidden folder beside it and
/// renamed into place, so that a failure leaves nothing half-written.
fn copy(name: &str, dir: &Path) -> anyhow::Result<ExitCode> {
    let names = lesson::shipped_names();
    if !names.iter().any(|n| n == name) {
        anyhow::bail!(
            "{}: no shipped lesson of that name; the shipped lessons are {}",
            files::shown(Path::new(name)),
            names.join(", ")
        );
    }
    let source = lesson::shipped_dir().join(name);
    // What is copied loads: the shipped lesson is checked before anything is written.
    lesson::load(&source)?;
    let list = files::shipped::files_under(&source);
    let written = super::new_folder::write_folder(dir, |staging| {
        for (rel, bytes) in &list {
            let to = staging.join(rel);
            if let Some(p) = to.parent() {
                std::fs::create_dir_all(p).with_context(|| format!("{}: cannot create the folder", files::shown(p)))?;
            }
            std::fs::write(&to, bytes).with_context(|| format!("{}: cannot write", files::shown(&dir.join(rel))))?;
        }
        Ok(list.len())
    })?;
    eprintln!(
        "lightlab: wrote the lesson {name} ({written} files) into {}; open it with --lesson {}",
        files::shown(dir),
        files::shown(dir)
    );
    Ok(ExitCode::SUCCESS)
}
