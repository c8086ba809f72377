//! `lightlab grade`: a submitted scene against an exercise's target (or a target scene), on
//! the f64 CPU reference, with exit status 0 (passed) or 2 (failed); several submissions or a
//! folder of them at once as a class table (see [`super::class`], [`lightlab::class`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use clap::Args;
use lightlab::compare::Thresholds;
use lightlab::grade::{self, Grade, submission};
use lightlab::lesson::{self, exercise};
use lightlab::scene::Scene;

use super::{Size, parse_size};

/// What the JSON output's `schema` says; a change to its keys or their meaning changes it.
const SCHEMA: &str = "lightlab-grade/1";

#[derive(Args, Debug)]
#[command(
    after_help = "Both scenes are rendered on the f64 CPU reference, so the verdict does not depend on a GPU. \
Exit status: 0 passed, 2 failed, 1 not graded (a file that does not load, a locked field changed, a submission \
handed in for another step, lesson or version of the lesson). \
With --target and no rule options the rule is --max-flip-mean 0.02 --max-diff 8.\n\n\
A class at once: give several submissions or a folder of them (its .toml files) with --exercise; each is graded \
for the step its header names (or --step), and the result is a table (--csv, --json, --html REPORT.html). \
Exit status then: 0 all passed, 2 any failed, 1 any not graded."
)]
pub struct GradeArgs {
    /// The submitted scene files (TOML), or folders of them; several, or a folder, grade a class.
    #[arg(required = true, value_name = "SUBMISSION|DIR")]
    pub submissions: Vec<PathBuf>,
    /// Grade against an exercise of this lesson (a shipped lesson's name, a lesson folder or its lesson.toml, or a student pack).
    #[arg(long, value_name = "NAME|DIR", conflicts_with = "target")]
    pub exercise: Option<PathBuf>,
    /// The exercise's step, 1-based as the explorer shows it ("Step 3 of 5"); without it, the step each submission's header names.
    #[arg(long, value_name = "N", requires = "exercise", value_parser = clap::value_parser!(u32).range(1..))]
    pub step: Option<u32>,
    /// Grade against this target scene file instead of an exercise.
    #[arg(long, value_name = "TARGET.toml", required_unless_present = "exercise")]
    pub target: Option<PathBuf>,
    /// Image size for --target, WIDTHxHEIGHT (an exercise sets its own).
    #[arg(long, value_parser = parse_size, conflicts_with = "exercise")]
    pub size: Option<Size>,
    /// Print the result as JSON (keys sorted; `schema` names the format).
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// A class: print the table as CSV (one row per submission).
    #[arg(long, requires = "exercise")]
    pub csv: bool,
    /// A class: also write a self-contained, printable HTML report here.
    #[arg(long, value_name = "REPORT.html", requires = "exercise")]
    pub html: Option<PathBuf>,
    /// Write the FLIP error heat map here (PNG; one submission only).
    #[arg(long)]
    pub diff: Option<PathBuf>,
    /// --target: fail when any channel differs by more than this many 8-bit steps.
    #[arg(long, conflicts_with = "exercise")]
    pub max_diff: Option<u8>,
    /// --target: fail when the RMSE (8-bit steps) exceeds this.
    #[arg(long, conflicts_with = "exercise", value_parser = super::parse_limit)]
    pub max_rmse: Option<f64>,
    /// --target: fail when more than this share (0..1) of pixels is more than 1 step off.
    #[arg(long, conflicts_with = "exercise", value_parser = super::parse_unit_limit)]
    pub max_share_over_1: Option<f64>,
    /// --target: fail when more than this share (0..1) of pixels is more than 4 steps off.
    #[arg(long, conflicts_with = "exercise", value_parser = super::parse_unit_limit)]
    pub max_share_over_4: Option<f64>,
    /// --target: fail when the mean FLIP error exceeds this.
    #[arg(long, conflicts_with = "exercise", value_parser = super::parse_unit_limit)]
    pub max_flip_mean: Option<f64>,
    /// --target: fail when the 95th percentile of FLIP exceeds this.
    #[arg(long, conflicts_with = "exercise", value_parser = super::parse_unit_limit)]
    pub max_flip_p95: Option<f64>,
    /// --target: fail when the 99th percentile of FLIP exceeds this.
    #[arg(long, conflicts_with = "exercise", value_parser = super::parse_unit_limit)]
    pub max_flip_p99: Option<f64>,
}

impl GradeArgs {
    /// Whether this is a class: several submissions, a folder, or a class output asked for.
    fn is_class(&self) -> bool {
        self.submissions.len() > 1 || self.submissions.iter().any(|p| p.is_dir()) || self.csv || self.html.is_some()
    }

    /// The one submission of a single grade.
    fn submission(&self) -> &Path {
        &self.submissions[0]
    }
}

/// What a single grade compares with.
enum TaskTarget {
    /// An exercise's target (a scene, or a pack's image).
    Exercise(lesson::Exercise),
    /// A target scene file (`--target`).
    Scene(Scene),
}

/// What is graded against what.
struct Task {
    target: TaskTarget,
    target_path: PathBuf,
    pass: Thresholds,
    size: [u32; 2],
    /// `(lesson folder as given, step 1-based, step title, free fields)` for an exercise.
    exercise: Option<(PathBuf, u32, String, Vec<lesson::FieldPath>)>,
    /// The lesson's files, for an exercise (an output may not replace them).
    inputs: Vec<PathBuf>,
}

/// The exercise's task and the submission as graded (see [`grade::check_locks`]).
fn exercise_task(
    l: &lesson::Lesson,
    dir: &Path,
    step: u32,
    submission: &Scene,
    sub_path: &Path,
) -> anyhow::Result<(Task, Scene)> {
    let which = lightlab::class::exercise_steps(l);
    let Some(s) = l.step(step as usize - 1) else {
        anyhow::bail!(
            "{}: --step {step} is out of range; the lesson has {} steps ({which})",
            l.file.display(),
            l.len()
        );
    };
    let Some(ex) = &s.exercise else {
        anyhow::bail!(
            "{}: step {step} ({}) is not an exercise; {which}",
            l.file.display(),
            s.title
        );
    };
    let admitted = grade::check_locks(ex, &s.scene, submission).with_context(|| format!("{}", sub_path.display()))?;
    let task = Task {
        target: TaskTarget::Exercise(ex.clone()),
        target_path: ex.target_path.clone(),
        pass: ex.pass,
        size: ex.size,
        exercise: Some((dir.to_path_buf(), step, s.title.clone(), ex.fields.clone())),
        inputs: super::lesson_inputs(l),
    };
    Ok((task, admitted))
}

fn target_task(a: &GradeArgs, target: &Path) -> anyhow::Result<Task> {
    let scene = lightlab::scene::load(target)?;
    let mut pass = Thresholds::default();
    let given = [
        ("max_diff", a.max_diff.map(f64::from)),
        ("rmse", a.max_rmse),
        ("share_over_1", a.max_share_over_1),
        ("share_over_4", a.max_share_over_4),
        ("flip_mean", a.max_flip_mean),
        ("flip_p95", a.max_flip_p95),
        ("flip_p99", a.max_flip_p99),
    ];
    for (key, v) in given {
        if let Some(v) = v {
            exercise::set_limit(&mut pass, key, v)
                .map_err(|e| anyhow::anyhow!("--max-{}: {e}", key.replace('_', "-")))?;
        }
    }
    if !exercise::any_limit(&pass) {
        pass.flip_mean = Some(0.02);
        pass.max_diff = Some(8);
    }
    let size = a
        .size
        .map(|s| [s.width, s.height])
        .unwrap_or([exercise::DEFAULT_SIZE; 2]);
    if size.iter().any(|v| *v > exercise::MAX_SIZE) {
        anyhow::bail!(
            "--size {}x{}: grading renders at most {} pixels a side",
            size[0],
            size[1],
            exercise::MAX_SIZE
        );
    }
    Ok(Task {
        target: TaskTarget::Scene(scene),
        target_path: target.to_path_buf(),
        pass,
        size,
        exercise: None,
        inputs: Vec::new(),
    })
}

pub fn run(a: GradeArgs) -> anyhow::Result<ExitCode> {
    if a.is_class() {
        if a.diff.is_some() {
            anyhow::bail!("--diff writes one heat map: give it with one submission, not a class");
        }
        return super::class::run(
            &a.submissions,
            a.exercise.as_deref(),
            a.step,
            a.json,
            a.csv,
            a.html.as_deref(),
        );
    }
    let sub_path = a.submission().to_path_buf();
    let (task, submission) = match (&a.exercise, &a.target) {
        (Some(dir), _) => {
            let loaded = submission::load(&sub_path)?;
            let l = lesson::open(dir)?;
            let (step, warning) = lightlab::class::step_of(&l, a.step, loaded.header.as_ref())
                .map_err(|m| anyhow::anyhow!("{}: {m}", lightlab::files::shown(&sub_path)))?;
            if let Some(w) = warning {
                eprintln!("lightlab: warning: {}: {w}", lightlab::text::path(&sub_path));
            }
            exercise_task(&l, dir, step, &loaded.scene, &sub_path)?
        }
        (None, Some(t)) => {
            let submitted = lightlab::scene::load(&sub_path)?;
            let task = target_task(&a, t)?;
            let TaskTarget::Scene(target) = &task.target else {
                unreachable!("a --target task holds a scene")
            };
            let admitted =
                grade::admit_object(&target.object, &submitted).with_context(|| format!("{}", sub_path.display()))?;
            (task, admitted)
        }
        _ => anyhow::bail!("give --exercise NAME|DIR [--step N], or --target TARGET.toml"),
    };
    if let Some(d) = &a.diff {
        let mut inputs = super::scene_inputs(&sub_path, &submission);
        match &task.target {
            TaskTarget::Scene(t) => inputs.extend(super::scene_inputs(&task.target_path, t)),
            TaskTarget::Exercise(_) => inputs.push(task.target_path.clone()),
        }
        inputs.extend(task.inputs.iter().cloned());
        super::check_output(d, &inputs)?;
    }
    let (g, hints) = match &task.target {
        TaskTarget::Scene(t) => (grade::grade(t, &submission, &task.pass, task.size)?, Vec::new()),
        TaskTarget::Exercise(ex) => {
            let target = grade::target_image(ex)?;
            let s = grade::render(&submission, task.size, "submitted")?;
            let g = grade::grade_images(&target, &s, &task.pass)?;
            let hints = if g.passed() {
                Vec::new()
            } else {
                grade::exercise_hints(ex, &submission)
            };
            (g, hints)
        }
    };
    if let Some(d) = &a.diff {
        let img = g.comparison.diff_image();
        lightlab::output::write_png_rgb8(d, img.width(), img.height(), img.as_raw())?;
    }
    if a.json {
        outln!("{}", serde_json::to_string_pretty(&json(&a, &task, &g, &hints))?)?;
    } else {
        print_text(&a, &task, &g, &hints)?;
    }
    Ok(if g.passed() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    })
}

/// The JSON result: keys sorted (serde_json's map), figures as numbers, paths as given.
fn json(a: &GradeArgs, task: &Task, g: &Grade, hints: &[String]) -> serde_json::Value {
    let c = &g.comparison;
    let checks: Vec<serde_json::Value> = g
        .checks
        .iter()
        .map(|k| {
            serde_json::json!({
                "metric": k.name, "value": k.value, "limit": k.limit, "passed": k.passed(), "over": k.over(),
            })
        })
        .collect();
    let exercise = task.exercise.as_ref().map(|(dir, step, title, fields)| {
        serde_json::json!({
            "lesson": dir.display().to_string(), "step": step, "title": title,
            "fields": fields.iter().map(|f| f.to_string()).collect::<Vec<_>>(),
        })
    });
    serde_json::json!({
        "schema": SCHEMA,
        "submission": a.submission().display().to_string(),
        "target": task.target_path.display().to_string(),
        "exercise": exercise,
        "renderer": "cpu-f64",
        "width": c.width, "height": c.height,
        "metrics": {
            "max_diff": c.max_diff, "rmse": c.rmse, "share_over_1": c.share_over_1,
            "share_over_4": c.share_over_4, "flip_mean": c.flip_mean, "flip_p95": c.flip_p95,
            "flip_p99": c.flip_p99,
        },
        "checks": checks,
        "passed": g.passed(),
        "hints": hints,
    })
}

fn print_text(a: &GradeArgs, task: &Task, g: &Grade, hints: &[String]) -> std::io::Result<()> {
    let c = &g.comparison;
    // Paths and titles come from others (a submission's file name, a lesson's step title):
    // escaped, so that none of them can move the cursor or recolour the verdict below.
    use lightlab::text::{escape, path};
    outln!("submission    {}", path(a.submission()))?;
    match &task.exercise {
        Some((dir, step, title, fields)) => {
            outln!("exercise      {} step {step}: {}", path(dir), escape(title))?;
            let f: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
            outln!("fields        {}", escape(&f.join(", ")))?;
        }
        None => outln!("target        {}", path(&task.target_path))?,
    }
    outln!("size          {}x{} (f64 CPU reference)", c.width, c.height)?;
    let figures = [
        ("max_diff", c.max_diff as f64, "steps"),
        ("rmse", c.rmse, "steps"),
        ("share_over_1", c.share_over_1, ""),
        ("share_over_4", c.share_over_4, ""),
        ("flip_mean", c.flip_mean, ""),
        ("flip_p95", c.flip_p95, ""),
        ("flip_p99", c.flip_p99, ""),
    ];
    for (name, value, unit) in figures {
        let shown = if name == "max_diff" {
            format!("{value:.0} {unit}")
        } else {
            format!("{value:.6} {unit}")
        };
        match g.checks.iter().find(|k| k.name == name) {
            Some(k) if k.passed() => outln!("{name:<13} {shown:<18} limit {}  ok", k.limit)?,
            Some(k) => outln!("{name:<13} {shown:<18} limit {}  FAIL ({:.6} over)", k.limit, k.over())?,
            None => outln!("{name:<13} {shown}")?,
        }
    }
    for h in hints {
        outln!("hint          {}", escape(h))?;
    }
    outln!("result        {}", if g.passed() { "passed" } else { "failed" })
}
