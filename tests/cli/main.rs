//! Command-line tests: the `lightlab` binary's subcommands, errors and exit codes, and the lesson handouts.

mod commands;
mod handouts;
