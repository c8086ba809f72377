//! The `lightlab` command: the explorer with no arguments, headless subcommands otherwise.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("lightlab: error: {e:#}");
            ExitCode::from(1)
        }
    }
}
