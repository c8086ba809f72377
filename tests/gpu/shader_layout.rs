//! Every WGSL file parses and validates with naga, and the uniform structs the WGSL declares
//! have exactly the size and member offsets of their Rust mirrors in `lightlab::gpu::uniforms`.

#![cfg(feature = "gpu")]

use std::mem::{offset_of, size_of};
use std::path::Path;

use lightlab::gpu::uniforms::{FrameUniforms, LightUniform, LightsUniform, Vertex};
use lightlab::gpu::{LIGHTING_WGSL, SCENE_WGSL, shader_source};

fn validate(label: &str, source: &str) -> naga::Module {
    let module =
        naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(source)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(source)));
    module
}

#[test]
fn every_shader_file_parses_and_validates() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "wgsl"))
        .collect();
    files.sort();
    assert!(
        files.len() >= 2,
        "expected lighting.wgsl and scene.wgsl in {}",
        dir.display()
    );
    let lighting = std::fs::read_to_string(dir.join("lighting.wgsl")).expect("lighting.wgsl");
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let name = f
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        // lighting.wgsl, view_blit.wgsl (the explorer's blit) and ui_paint.wgsl (its window)
        // stand alone; every other file is appended to lighting.wgsl (WGSL has no #include).
        let source = if ["lighting.wgsl", "view_blit.wgsl", "ui_paint.wgsl"].contains(&name.as_str()) {
            text
        } else {
            format!("{lighting}\n{text}")
        };
        let module = validate(&name, &source);
        println!(
            "{name}: {} types, {} functions, {} entry points, {} overrides",
            module.types.len(),
            module.functions.len(),
            module.entry_points.len(),
            module.overrides.len()
        );
    }
    // What the renderer compiles is exactly the files on disk.
    assert_eq!(shader_source(), format!("{LIGHTING_WGSL}\n{SCENE_WGSL}"));
    let module = validate("shader_source()", &shader_source());
    let entry: Vec<&str> = module.entry_points.iter().map(|e| e.name.as_str()).collect();
    for e in ["vs_pixel", "fs_pixel", "vs_vertex", "fs_vertex"] {
        assert!(entry.contains(&e), "entry point {e} missing (have {entry:?})");
    }
}

/// Size and member offsets of the WGSL struct `name`.
fn wgsl_layout(module: &naga::Module, name: &str) -> (u32, Vec<(String, u32)>) {
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).expect("layout");
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no WGSL struct {name}"));
    let members = match &ty.inner {
        naga::TypeInner::Struct { members, .. } => members
            .iter()
            .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
            .collect(),
        other => panic!("{name} is not a struct: {other:?}"),
    };
    (layouter[handle].size, members)
}

fn check(module: &naga::Module, name: &str, rust_size: usize, rust_offsets: &[(&str, usize)]) {
    let (size, members) = wgsl_layout(module, name);
    println!("{name}: WGSL {size} bytes, Rust {rust_size} bytes");
    assert_eq!(
        size as usize, rust_size,
        "{name}: WGSL size {size} != Rust size {rust_size}"
    );
    assert_eq!(
        members.len(),
        rust_offsets.len(),
        "{name}: WGSL has {} members, Rust {}",
        members.len(),
        rust_offsets.len()
    );
    for ((wn, wo), (rn, ro)) in members.iter().zip(rust_offsets) {
        assert_eq!(wn, rn, "{name}: member order differs");
        assert_eq!(*wo as usize, *ro, "{name}.{wn}: WGSL offset {wo} != Rust offset {ro}");
    }
}

#[test]
fn uniform_structs_match_rust() {
    let module = validate("lighting.wgsl", LIGHTING_WGSL);
    macro_rules! offsets {
        ($t:ty: $($f:ident),*) => { &[$((stringify!($f), offset_of!($t, $f))),*] };
    }
    check(
        &module,
        "FrameUniforms",
        size_of::<FrameUniforms>(),
        offsets!(FrameUniforms: view_proj, eye, view_dir, base_ambient, emission, shininess, light_count, term, encoding, model, two_sided, local_viewer, _pad0),
    );
    check(
        &module,
        "LightUniform",
        size_of::<LightUniform>(),
        offsets!(LightUniform: position, direction, ambient, diffuse, specular, attenuation, spot_cutoff_versin, spot_exponent, kind, spot_cone),
    );
    check(
        &module,
        "LightsUniform",
        size_of::<LightsUniform>(),
        offsets!(LightsUniform: items),
    );
    assert_eq!(
        size_of::<LightsUniform>(),
        lightlab::scene::MAX_LIGHTS * size_of::<LightUniform>()
    );
    // Vertex attributes: two vec3<f32> at 0 and 12, stride 24.
    assert_eq!(
        (
            offset_of!(Vertex, position),
            offset_of!(Vertex, normal),
            size_of::<Vertex>()
        ),
        (0, 12, 24)
    );
}

/// The explorer window's shader (`app::ui_paint`): what the app compiles is the file, its
/// uniform matches the Rust mirror, and its vertex input is egui's vertex (position and
/// texture coordinates as two vec2<f32>, the colour as one u32: 20 bytes).
#[cfg(feature = "app")]
#[test]
fn the_ui_paint_shader_matches_its_rust_mirrors() {
    use lightlab::app::ui_paint::{ScreenUniform, UI_PAINT_WGSL};
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let file = std::fs::read_to_string(dir.join("ui_paint.wgsl")).expect("ui_paint.wgsl");
    assert_eq!(UI_PAINT_WGSL, file);
    let module = validate("ui_paint.wgsl", UI_PAINT_WGSL);
    check(
        &module,
        "ScreenUniform",
        size_of::<ScreenUniform>(),
        &[
            ("size_in_points", offset_of!(ScreenUniform, size_in_points)),
            ("pad", offset_of!(ScreenUniform, pad)),
        ],
    );
    assert_eq!(
        (
            offset_of!(egui::epaint::Vertex, pos),
            offset_of!(egui::epaint::Vertex, uv),
            offset_of!(egui::epaint::Vertex, color),
            size_of::<egui::epaint::Vertex>()
        ),
        (0, 8, 16, 20)
    );
    let vs = module.entry_points.iter().find(|e| e.name == "vs_ui").expect("vs_ui");
    let inputs: Vec<String> = vs
        .function
        .arguments
        .iter()
        .map(|a| format!("{:?}", module.types[a.ty].inner))
        .collect();
    assert_eq!(inputs.len(), 3, "vs_ui takes position, uv and colour: {inputs:?}");
    assert!(inputs[2].contains("Uint"), "the colour is one u32: {inputs:?}");
}
