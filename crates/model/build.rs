//! Names the folder of the content compiled into the binary (`LIGHTLAB_ASSETS`, read by
//! `include_dir!` in `src/files/shipped.rs`): the repository's top-level `assets`. Rebuilds when
//! a file there is added, changed or removed, so that the binary always carries the assets as
//! they are.

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR for build scripts");
    let assets = std::path::Path::new(&manifest).join("../../assets");
    let assets = std::fs::canonicalize(&assets).unwrap_or(assets);
    println!("cargo:rustc-env=LIGHTLAB_ASSETS={}", assets.display());
    for dir in ["lessons", "scenes", "models"] {
        println!("cargo:rerun-if-changed=../../assets/{dir}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
