//! The `lightlab` command: the explorer with no arguments, headless subcommands otherwise.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let args = match cli::Cli::try_parse() {
        Ok(a) => a,
        // Status 2 means "compared and failed" (`compare`, `grade`) and nothing else: a usage
        // error exits 1 like every other error, so that a script never reads a mistyped
        // command as a failed comparison. `--help` and `--version` print and exit 0.
        Err(e) if e.use_stderr() => {
            // clap quotes the argument it refused: escaped, as every message is.
            eprint!("{}", lightlab::text::escape_lines(&e.render().to_string()));
            return ExitCode::from(1);
        }
        Err(e) => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
    };
    if args.command.is_some() {
        remove_temporaries_on_signals();
    }
    match cli::run(args) {
        Ok(code) => code,
        // The reader of standard output went away (`lightlab code | head`): stop quietly, with
        // the status a program stopped by SIGPIPE has (128 + 13).
        Err(e) if cli::is_broken_pipe(&e) => ExitCode::from(141),
        Err(e) => {
            // Every message is escaped once more here, whatever built it: nothing a file or
            // an argument holds reaches the terminal as a control character.
            eprintln!("lightlab: error: {}", lightlab::text::escape_lines(&format!("{e:#}")));
            ExitCode::from(1)
        }
    }
}

/// On SIGINT or SIGTERM: remove the temporary files and folders a write has open (see
/// `lightlab::files::atomic::temporary`), then exit with 128 + the signal's number, as a
/// program the signal stopped would.
#[cfg(unix)]
fn remove_temporaries_on_signals() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            lightlab::files::atomic::temporary::remove_all();
            std::process::exit(128 + signal);
        }
    });
}

/// Elsewhere the system's default handling stays (temporary files may be left behind).
#[cfg(not(unix))]
fn remove_temporaries_on_signals() {}
