//! Test-only: holds the program at a named point, so that a test can send a signal or stop a
//! command in a known state, whatever the machine's speed or load.
//!
//! When the environment variable `LIGHTLAB_TEST_HOLD` names a point (or a comma-separated
//! list of points), the program, on reaching that point, writes the line
//! `lightlab-test-hold: NAME` to standard error and then waits until a byte arrives on
//! standard input, or standard input closes. With the variable unset, as it is for users, a
//! point does nothing. The variable is not part of the command line and is not in `--help`;
//! `docs/testing.md` lists the points.
//!
//! The points:
//! - [`TEMPORARY_LISTED`]: a temporary file or folder has been made and listed for removal on a
//!   signal (`files::atomic::temporary::Listed::new`).
//! - [`HANDOUT_STEP_WRITTEN`]: a multi-image render (a lesson's handout, a contact sheet) has
//!   written one image into its staging folder, and more are to come.

use std::io::Read;

/// The environment variable that names the points to hold at.
pub const VARIABLE: &str = "LIGHTLAB_TEST_HOLD";

/// The line written to standard error at a held point, before the name.
pub const MARKER: &str = "lightlab-test-hold: ";

/// A temporary file or folder exists and is listed for removal on a signal.
pub const TEMPORARY_LISTED: &str = "temporary-listed";

/// A multi-image render has written its first image into its staging folder.
pub const HANDOUT_STEP_WRITTEN: &str = "handout-step-written";

/// Holds here when `LIGHTLAB_TEST_HOLD` names `name`; otherwise returns at once.
pub fn point(name: &str) {
    let Some(wanted) = std::env::var_os(VARIABLE) else {
        return;
    };
    if !wanted.to_string_lossy().split(',').any(|w| w.trim() == name) {
        return;
    }
    eprintln!("{MARKER}{name}");
    let mut byte = [0u8; 1];
    // A byte, the end of input or an error all release the hold.
    let _ = std::io::stdin().lock().read(&mut byte);
}
