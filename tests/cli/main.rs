//! Command-line tests: the `lightlab` binary's subcommands, errors and exit codes, and the lesson handouts.

mod bench_own;
mod commands;
mod grade;
mod handouts;
mod light_space;
mod packaging;
