//! Command-line tests: the `lightlab` binary's subcommands, errors and exit codes, and the lesson handouts.

#[cfg(feature = "gpu")]
mod bench_own;
mod class;
mod commands;
mod confinement;
mod grade;
mod handouts;
mod hostile;
#[cfg(feature = "app")]
mod lesson_start;
mod light_space;
mod packaging;
mod shipped;
