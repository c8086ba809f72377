//! `lightlab code SCENE.toml`: the scene as the OpenGL 1.x C code of the command view, for a
//! teacher to paste into a GL program.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;

#[derive(Args, Debug)]
pub struct CodeArgs {
    /// The scene file.
    pub scene: PathBuf,
}

pub fn run(a: CodeArgs) -> anyhow::Result<ExitCode> {
    let scene = lightlab::scene::load(&a.scene)?;
    let name = a
        .scene
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    // The file name goes into a comment of the listing: escaped, as every printed name is.
    let code = lightlab::gl_code::to_c(&scene, &lightlab::text::escape(&name));
    out!("{}", lightlab::text::escape_lines(&code))?;
    Ok(ExitCode::SUCCESS)
}
