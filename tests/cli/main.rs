//! Command-line tests: the `lightlab` binary's subcommands, errors and exit codes, and the lesson handouts.

mod bench_own;
mod commands;
mod grade;
mod handouts;
mod lesson_start;
mod light_space;
