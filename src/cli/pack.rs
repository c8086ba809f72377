//! `lightlab lessons pack DIR -o PACK/`: the lesson a student receives, made by
//! [`lightlab::class::pack`] and written whole into a new folder.

use std::path::Path;
use std::process::ExitCode;

use lightlab::class::pack::{self, Pack};
use lightlab::files;
use lightlab::lesson;

/// Writes the pack of the teacher's lesson `arg` into the new folder `out`.
pub fn run(arg: &Path, out: &Path) -> anyhow::Result<ExitCode> {
    let l = lesson::open(arg)?;
    pack::refuse_pack(&l)?;
    if l.steps.iter().all(|s| s.exercise.is_none()) {
        eprintln!(
            "lightlab: warning: {}: the lesson has no exercises; the pack is a copy of it",
            lightlab::text::path(&l.file)
        );
    }
    let made = Pack::new(&l)?;
    super::new_folder::write_folder(out, |staging| Ok(made.write_into(staging, out)?))?;
    let packed = pack::load_written(out)?;
    debug_assert_eq!(packed.fingerprint, l.fingerprint);
    eprintln!(
        "lightlab: wrote the student pack of \"{}\" ({} files, {} target images, fingerprint {}) into {}; hand it out, and grade with --exercise {} or the teacher's folder",
        lightlab::text::escape(&l.title),
        made.file_count(),
        made.image_count(),
        lesson::fingerprint::short(&l.fingerprint),
        files::shown(out),
        files::shown(out)
    );
    Ok(ExitCode::SUCCESS)
}
