//! `lightlab generate`: man pages and shell completions, made from the same clap definitions
//! the program parses its arguments with (hidden from `--help`; packaging scripts call it).

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use clap::{Args, CommandFactory, Subcommand};
use clap_complete::Shell;

#[derive(Args, Debug)]
pub struct GenerateArgs {
    #[command(subcommand)]
    pub what: What,
}

#[derive(Subcommand, Debug)]
pub enum What {
    /// Write the man pages into DIR: lightlab.1, and lightlab-NAME.1 for each subcommand.
    Man {
        /// Output folder (created if needed).
        #[arg(value_name = "DIR")]
        dir: PathBuf,
    },
    /// Write the completion script for SHELL into DIR (lightlab.bash, _lightlab for zsh,
    /// lightlab.fish, _lightlab.ps1 for PowerShell, lightlab.elv for Elvish).
    Completions {
        /// The shell the script is for.
        #[arg(value_enum)]
        shell: Shell,
        /// Output folder (created if needed).
        #[arg(value_name = "DIR")]
        dir: PathBuf,
    },
}

/// The program's name on the command line, in man pages and completion scripts.
const BIN: &str = "lightlab";

pub fn run(a: GenerateArgs) -> anyhow::Result<ExitCode> {
    let written = match &a.what {
        What::Man { dir } => man_pages(dir)?,
        What::Completions { shell, dir } => vec![completions(*shell, dir)?],
    };
    for path in written {
        outln!("{}", path.display())?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Every man page, the top-level one first: (file name, roff text). Hidden subcommands (this
/// one) get none, and neither does clap's `help`.
pub fn man_page_texts() -> anyhow::Result<Vec<(String, Vec<u8>)>> {
    fn walk(cmd: &clap::Command, pages: &mut Vec<(String, Vec<u8>)>) -> anyhow::Result<()> {
        let man = clap_mangen::Man::new(cmd.clone())
            .source(format!("{BIN} {}", env!("CARGO_PKG_VERSION")))
            .manual("lightlab manual");
        let mut text = Vec::new();
        man.render(&mut text)
            .with_context(|| format!("cannot render the man page of `{}`", cmd.get_name()))?;
        pages.push((man.get_filename(), text));
        for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set()) {
            walk(sub, pages)?;
        }
        Ok(())
    }
    let mut cmd = public_command().disable_help_subcommand(true);
    // Building names every subcommand `lightlab-NAME` (its display name), which is the page's
    // file name and title.
    cmd.build();
    let mut pages = Vec::new();
    walk(&cmd, &mut pages)?;
    Ok(pages)
}

/// `lightlab` as its users see it: the derived command line without its hidden subcommands
/// (clap cannot remove a subcommand, so the top level is rebuilt around the visible ones).
fn public_command() -> clap::Command {
    let full = super::Cli::command();
    let mut cmd = clap::Command::new(BIN)
        .version(env!("CARGO_PKG_VERSION"))
        .args(full.get_arguments().cloned())
        .groups(full.get_groups().cloned())
        .subcommands(full.get_subcommands().filter(|s| !s.is_hide_set()).cloned());
    if let Some(about) = full.get_about() {
        cmd = cmd.about(about.clone());
    }
    if let Some(long_about) = full.get_long_about() {
        cmd = cmd.long_about(long_about.clone());
    }
    if let Some(after) = full.get_after_help() {
        cmd = cmd.after_help(after.clone());
    }
    cmd
}

fn man_pages(dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let pages = man_page_texts()?;
    create_folder(dir)?;
    pages
        .iter()
        .map(|(name, text)| write_atomically(&dir.join(name), text))
        .collect()
}

fn completions(shell: Shell, dir: &Path) -> anyhow::Result<PathBuf> {
    use clap_complete::Generator as _;
    let mut cmd = public_command();
    let mut text = Vec::new();
    clap_complete::generate(shell, &mut cmd, BIN, &mut text);
    create_folder(dir)?;
    write_atomically(&dir.join(shell.file_name(BIN)), &text)
}

fn create_folder(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the output folder", dir.display()))
}

/// Writes `bytes` to a temporary file beside `path`, then renames it into place: a reader
/// never sees half a file, and a failure leaves any earlier file as it was.
fn write_atomically(path: &Path, bytes: &[u8]) -> anyhow::Result<PathBuf> {
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut tmp = tempfile::Builder::new()
        .prefix(".lightlab-generate-")
        .tempfile_in(dir)
        .with_context(|| format!("{}: cannot write into the folder", dir.display()))?;
    // A man page or script is read by everyone: rw-r--r-- as a plain file gets, not the
    // owner-only mode of a temporary file.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))
            .with_context(|| format!("{}: cannot set the file's permissions", path.display()))?;
    }
    tmp.write_all(bytes)
        .with_context(|| format!("{}: cannot write", path.display()))?;
    tmp.persist(path)
        .with_context(|| format!("{}: cannot move the file into place", path.display()))?;
    Ok(path.to_path_buf())
}
