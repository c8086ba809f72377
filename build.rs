//! Names the folder of the content compiled into the binary (`LIGHTLAB_ASSETS`, read by
//! `include_dir!` in `src/files/shipped.rs`) and rebuilds when a file there is added, changed or
//! removed, so that the binary always carries the assets as they are.

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR for build scripts");
    println!("cargo:rustc-env=LIGHTLAB_ASSETS={manifest}/assets");
    for dir in ["assets/lessons", "assets/scenes", "assets/models"] {
        println!("cargo:rerun-if-changed={dir}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
