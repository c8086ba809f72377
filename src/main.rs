//! The `lightlab` command: the explorer with no arguments, headless subcommands otherwise.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let args = match cli::Cli::try_parse() {
        Ok(a) => a,
        // `grade` keeps 2 for "failed": its usage errors exit 1, like every other error it
        // reports (an auto-grader must not read a mistyped command as a failed submission).
        Err(e) if e.use_stderr() && std::env::args().nth(1).as_deref() == Some("grade") => {
            let _ = e.print();
            return ExitCode::from(1);
        }
        Err(e) => e.exit(),
    };
    match cli::run(args) {
        Ok(code) => code,
        // The reader of standard output went away (`lightlab code | head`): stop quietly, with
        // the status a program stopped by SIGPIPE has (128 + 13).
        Err(e) if cli::is_broken_pipe(&e) => ExitCode::from(141),
        Err(e) => {
            eprintln!("lightlab: error: {e:#}");
            ExitCode::from(1)
        }
    }
}
