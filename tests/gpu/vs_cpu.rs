//! The GPU renderer (f32 WGSL) against the f64 CPU reference, pixel by pixel.
//!
//! These tests need a wgpu adapter (Mesa's lavapipe is enough: `apt-get install
//! mesa-vulkan-drivers`). Without one they FAIL, with the adapter error; they never skip.
//!
//! Pixels are split three ways:
//! * coverage mismatch: covered by one renderer only (pixel centres a hair from a silhouette
//!   edge, where the GPU's fixed-point rasteriser and the f64 edge functions disagree); each
//!   must lie on the CPU's coverage boundary;
//! * edge: covered by both but next to a coverage boundary or to a pixel whose visible
//!   triangle is not connected to this one's (a self-occlusion silhouette or a crease such as
//!   a cube edge), where the two renderers may see different surfaces; reported, bounded
//!   loosely;
//! * interior: everything else; the bound below applies.
//!
//! Bound on interior pixels: at most 2 steps of 1/255 per channel. Every value in the model is
//! ≤ 1 in magnitude or is scaled back into [0, 1] before storing, and each f32 operation has a
//! relative error of ~6e-8 (a few ulp for exp/log/sqrt); the shader's chains are a few tens of
//! operations, so the colour is off by ~1e-6 — about 3e-4 of a step, far below the half step
//! that rounding to 8 bits forgives. What remains is the rounding boundary: a value within
//! 1e-6 of k + 0.5 steps rounds to k on one side and k + 1 on the other, so 1 step occurs
//! (rarely). The GPU's interpolated positions and normals (from snapped vertex positions) move
//! a value by a further tiny fraction of a step. 2 steps leaves room for both at once.

#![cfg(feature = "gpu")]

use std::path::{Path, PathBuf};

use glam::DVec3;
use lightlab::cpu::{self, Coverage, Image, RenderOptions};
use lightlab::gpu::{DrawOptions, GpuImage, Headless, UnclampedTarget};
use lightlab::mesh::{self, Mesh};
use lightlab::output::Encoding;
use lightlab::scene::{self, Object, Scene, Shading, Shape};
use lightlab::shading::{Attenuation, Light, LightKind, Material, Model, Rgb, Term};

const SIZE: u32 = 256;
/// Interior pixels: largest allowed per-channel difference, 8-bit steps (see the module docs).
const INTERIOR_MAX: u8 = 2;

fn gpu() -> Headless {
    match Headless::new() {
        Ok(h) => {
            eprintln!("GPU adapter: {}", h.adapter_description());
            h
        }
        Err(e) => panic!("these tests need a GPU adapter and none could be created: {e}"),
    }
}

pub fn shipped_scenes() -> Vec<(String, Scene, Mesh)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    assert!(!paths.is_empty(), "no scenes in {}", dir.display());
    paths
        .into_iter()
        .map(|p| {
            let name = p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            let scene = scene::load(&p).unwrap_or_else(|e| panic!("{e}"));
            let mesh = mesh::build(&scene.object).unwrap_or_else(|e| panic!("{e}"));
            (name, scene, mesh)
        })
        .collect()
}

/// The figures of one GPU-vs-CPU comparison.
#[derive(Debug, Default)]
struct Stats {
    cpu_covered: usize,
    gpu_covered: usize,
    /// Covered by one renderer only.
    coverage_mismatch: usize,
    /// Mismatched pixels that are not on the CPU's coverage boundary (must be 0).
    mismatch_off_boundary: usize,
    interior: usize,
    interior_max: u8,
    interior_nonzero: usize,
    edge: usize,
    edge_max: u8,
    edge_over_2: usize,
    /// Flat shading only: edge pixels whose GPU colour is more than [`INTERIOR_MAX`] steps from
    /// every CPU pixel of their 3×3 neighbourhood, i.e. from the colour of every triangle the
    /// CPU shows there. Each triangle has one colour, so a pixel the renderers give to
    /// different triangles still shows one of the triangles around it, except where a triangle
    /// thinner than a pixel (at a sphere's pole) covers a pixel centre on one renderer only:
    /// at most 1 in 2,000 covered pixels.
    flat_edge_unmatched: usize,
    /// Background pixels (uncovered in both) that differ (must be 0).
    background_diff: usize,
    /// Largest |gpu − cpu| / max(1, |cpu|) of the unclamped term over interior pixels.
    unclamped_rel: f64,
    /// Non-finite unclamped GPU values (must be 0).
    non_finite: usize,
    /// The image is flat-shaded.
    flat: bool,
}

impl Stats {
    fn line(&self, label: &str) -> String {
        format!(
            "{label:<44} cov cpu {:>6} gpu {:>6} mism {:>4} | interior {:>6} max {} (≠0: {:>5}) | edge {:>5} max {:>3} (>2: {:>4}, flat unmatched {}) | unclamped rel {:.1e}",
            self.cpu_covered,
            self.gpu_covered,
            self.coverage_mismatch,
            self.interior,
            self.interior_max,
            self.interior_nonzero,
            self.edge,
            self.edge_max,
            self.edge_over_2,
            self.flat_edge_unmatched,
            self.unclamped_rel
        )
    }

    fn check(&self, label: &str) {
        assert_eq!(
            self.mismatch_off_boundary, 0,
            "{label}: coverage differs away from a silhouette"
        );
        assert_eq!(self.background_diff, 0, "{label}: background pixels differ");
        assert_eq!(
            self.non_finite, 0,
            "{label}: non-finite values reached the unclamped target"
        );
        assert!(
            self.flat_edge_unmatched * 2000 <= self.cpu_covered,
            "{label}: {} flat-shaded edge pixels whose colour no triangle around them has",
            self.flat_edge_unmatched
        );
        // A flat-shaded mesh finer than 3 pixels has no interior pixel; its edge pixels are
        // then each checked against the triangles around them (above).
        assert!(
            self.interior > 0 || (self.flat && self.edge > 0),
            "{label}: no interior pixels to compare"
        );
        assert!(
            self.interior_max <= INTERIOR_MAX,
            "{label}: interior pixels differ by up to {} steps (allowed {INTERIOR_MAX})",
            self.interior_max
        );
        // Coverage may differ only in a thin line along the silhouette.
        assert!(
            self.coverage_mismatch * 50 <= self.cpu_covered.max(1),
            "{label}: {} coverage mismatches among {} covered pixels",
            self.coverage_mismatch,
            self.cpu_covered
        );
    }
}

fn shares_vertex(mesh: &Mesh, a: u32, b: u32) -> bool {
    if a == b {
        return true;
    }
    let ta = &mesh.indices[3 * a as usize..3 * a as usize + 3];
    let tb = &mesh.indices[3 * b as usize..3 * b as usize + 3];
    ta.iter().any(|i| tb.contains(i))
}

/// Whether triangles `a` and `b` are connected for `shading`'s colour: sharing a vertex where
/// the colour is continuous across edges (per-pixel, per-vertex), the same triangle where it
/// is not (flat: each triangle has its own colour, and the renderers may give a pixel on an
/// edge to different triangles).
fn connected(shading: Shading, mesh: &Mesh, a: u32, b: u32) -> bool {
    match shading {
        Shading::Flat => a == b,
        Shading::Pixel | Shading::Vertex => shares_vertex(mesh, a, b),
    }
}

struct Compared<'a> {
    cpu_img: &'a Image,
    cov: &'a Coverage,
    mesh: &'a Mesh,
    shading: Shading,
}

fn compare(c: &Compared<'_>, bg: Rgb, enc: Encoding, gpu: &GpuImage) -> Stats {
    let Compared {
        cpu_img,
        cov,
        mesh,
        shading,
    } = *c;
    let (w, h) = (cpu_img.width as usize, cpu_img.height as usize);
    let cpu_rgb = cpu_img.to_rgb8(bg, enc);
    let gpu_cov = gpu.covered.as_ref().expect("coverage was read back");
    let gpu_un = gpu.unclamped.as_ref().expect("unclamped image was read back");
    let mut s = Stats {
        flat: shading == Shading::Flat,
        ..Stats::default()
    };
    let at = |x: i64, y: i64| -> Option<usize> {
        (x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h).then(|| y as usize * w + x as usize)
    };
    for y in 0..h as i64 {
        for x in 0..w as i64 {
            let i = y as usize * w + x as usize;
            let (cc, gc) = (cpu_img.covered[i], gpu_cov[i]);
            s.cpu_covered += cc as usize;
            s.gpu_covered += gc as usize;
            if gpu_un[i].iter().any(|v| !v.is_finite()) {
                s.non_finite += 1;
            }
            let d = (0..3)
                .map(|c| cpu_rgb[3 * i + c].abs_diff(gpu.rgb8[3 * i + c]))
                .max()
                .unwrap_or(0);
            if !cc && !gc {
                s.background_diff += (d != 0) as usize;
                continue;
            }
            let neighbours = (-1..=1).flat_map(|dy| (-1..=1).map(move |dx| (x + dx, y + dy)));
            if cc != gc {
                s.coverage_mismatch += 1;
                let on_boundary = neighbours
                    .clone()
                    .any(|(nx, ny)| at(nx, ny).is_none_or(|j| cpu_img.covered[j] != cc));
                s.mismatch_off_boundary += (!on_boundary) as usize;
                continue;
            }
            let tri = cov.fragments[i].map(|f| f.triangle);
            let interior = neighbours.into_iter().all(|(nx, ny)| match at(nx, ny) {
                None => false,
                Some(j) => {
                    cpu_img.covered[j]
                        && gpu_cov[j]
                        && match (tri, cov.fragments[j].map(|f| f.triangle)) {
                            (Some(a), Some(b)) => connected(shading, mesh, a, b),
                            _ => false,
                        }
                }
            });
            if interior {
                s.interior += 1;
                s.interior_max = s.interior_max.max(d);
                s.interior_nonzero += (d != 0) as usize;
                let cu = cpu_img.unclamped[i].to_array();
                for c in 0..3 {
                    let rel = (gpu_un[i][c] as f64 - cu[c]).abs() / cu[c].abs().max(1.0);
                    s.unclamped_rel = s.unclamped_rel.max(rel);
                }
            } else {
                if s.flat {
                    let nearest = (-1..=1)
                        .flat_map(|dy| (-1..=1).map(move |dx| (x + dx, y + dy)))
                        .filter_map(|(nx, ny)| at(nx, ny))
                        .filter(|&j| cpu_img.covered[j])
                        .map(|j| {
                            (0..3)
                                .map(|c| cpu_rgb[3 * j + c].abs_diff(gpu.rgb8[3 * i + c]))
                                .max()
                                .unwrap_or(0)
                        })
                        .min()
                        .unwrap_or(u8::MAX);
                    s.flat_edge_unmatched += (nearest > INTERIOR_MAX) as usize;
                }
                s.edge += 1;
                s.edge_max = s.edge_max.max(d);
                s.edge_over_2 += (d > 2) as usize;
            }
        }
    }
    s
}

fn run_case(
    gpu: &mut Headless,
    label: &str,
    scene: &Scene,
    mesh: &Mesh,
    term: Term,
    enc: Encoding,
    specialised: bool,
) -> Stats {
    let cpu_img = cpu::render(
        scene,
        mesh,
        &RenderOptions {
            width: SIZE,
            height: SIZE,
            term,
        },
    );
    let cov = cpu::rasterize(scene, mesh, SIZE, SIZE);
    let opts = DrawOptions {
        term,
        encoding: enc,
        specialised,
        samples: 1,
    };
    let g = gpu
        .render_image(scene, mesh, SIZE, SIZE, &opts, UnclampedTarget::Drawn)
        .unwrap_or_else(|e| panic!("{label}: {e}"));
    let compared = Compared {
        cpu_img: &cpu_img,
        cov: &cov,
        mesh,
        shading: scene.shading,
    };
    let s = compare(&compared, scene.background, enc, &g);
    println!("{}", s.line(label));
    s
}

#[test]
fn shipped_scenes_every_shading_mode() {
    let mut gpu = gpu();
    let mut all = Vec::new();
    // Both ways a specialised pipeline gets its values: baked in as constants (the headless
    // path's default) and read from the uniforms (the explorer's).
    for bake in [true, false] {
        gpu.renderer.set_bake_values(if bake {
            lightlab::gpu::BakeValues::Always
        } else {
            lightlab::gpu::BakeValues::Never
        });
        for (name, scene, mesh) in shipped_scenes() {
            for shading in Shading::ALL {
                let mut scene = scene.clone();
                scene.shading = shading;
                let how = if bake { "baked" } else { "uniforms" };
                let label = format!("{name} / {} / {how}", shading.name());
                let s = run_case(&mut gpu, &label, &scene, &mesh, Term::Full, Encoding::Linear, true);
                all.push((label, s));
            }
        }
    }
    for (label, s) in &all {
        s.check(label);
    }
}

#[test]
fn srgb_encoding_matches() {
    let mut gpu = gpu();
    for (name, scene, mesh) in shipped_scenes().into_iter().take(3) {
        let mut scene = scene.clone();
        scene.background = Rgb::new(0.1, 0.2, 0.3);
        let label = format!("{name} / {} / srgb", scene.shading.name());
        run_case(&mut gpu, &label, &scene, &mesh, Term::Full, Encoding::Srgb, true).check(&label);
    }
}

/// A flat sheet seen from below, lit from below: only two-sided lighting lights it (with −N),
/// and only if the GPU takes "front" to mean what the CPU does (counter-clockwise on screen).
/// A second camera above sees the front, where the light is behind the sheet.
#[test]
fn two_sided_lighting_and_facing() {
    let mut gpu = gpu();
    let base = Scene {
        model: Model::OpenGl,
        two_sided: true,
        background: Rgb::new(0.0, 0.0, 0.2),
        camera: lightlab::scene::Camera {
            eye: DVec3::new(0.4, -2.5, 1.2),
            target: DVec3::ZERO,
            up: DVec3::Y,
            fov_y: 45.0,
            local_viewer: true,
        },
        ambient: Rgb::splat(0.1),
        material: Material {
            ambient: Rgb::new(0.3, 0.2, 0.1),
            diffuse: Rgb::new(0.7, 0.5, 0.3),
            specular: Rgb::splat(0.6),
            emission: Rgb::ZERO,
            shininess: 30.0,
        },
        material_preset: None,
        object: Object::Shape {
            shape: Shape::Plane,
            detail: 12,
        },
        lights: vec![Light::white(LightKind::Point {
            position: DVec3::new(-0.5, -1.5, 0.8),
            attenuation: Attenuation::default(),
        })],
        ..Scene::default()
    };
    let mesh = mesh::build(&base.object).expect("plane");
    for (view, eye) in [
        ("from below", DVec3::new(0.4, -2.5, 1.2)),
        ("from above", DVec3::new(0.3, 2.5, 1.4)),
    ] {
        for two_sided in [true, false] {
            for shading in Shading::ALL {
                let mut scene = base.clone();
                scene.camera.eye = eye;
                scene.two_sided = two_sided;
                scene.shading = shading;
                let label = format!("plane {view} / two_sided {two_sided} / {}", shading.name());
                run_case(&mut gpu, &label, &scene, &mesh, Term::Full, Encoding::Linear, true).check(&label);
            }
        }
    }
    // The lit underside really is lit (so the comparison above was not between two black
    // images): its diffuse term is far above the ambient floor.
    let mut scene = base.clone();
    scene.shading = Shading::Pixel;
    let g = gpu
        .render_image(
            &scene,
            &mesh,
            SIZE,
            SIZE,
            &DrawOptions {
                term: Term::Diffuse,
                ..DrawOptions::default()
            },
            UnclampedTarget::Drawn,
        )
        .expect("render");
    let lit = g
        .unclamped
        .as_ref()
        .expect("unclamped")
        .iter()
        .filter(|c| c[0] > 0.2)
        .count();
    println!("two-sided underside: {lit} pixels with diffuse red > 0.2");
    assert!(
        lit > 1000,
        "the underside seen from below is not lit two-sided ({lit} pixels)"
    );
}

#[test]
fn term_isolation_matches() {
    let mut gpu = gpu();
    for (name, scene, mesh) in shipped_scenes() {
        if !(name.starts_with("spotlight") || name.starts_with("nate") || name.starts_with("gouraud")) {
            continue;
        }
        let mut scene = scene.clone();
        scene.material.emission = Rgb::new(0.12, 0.05, 0.0);
        for term in Term::ALL {
            let label = format!("{name} / {} / {}", scene.shading.name(), term.name());
            run_case(&mut gpu, &label, &scene, &mesh, term, Encoding::Linear, true).check(&label);
        }
    }
}

/// Degenerate parameters: 0^0 (shininess 0, spot exponent 0), a huge exponent, every
/// attenuation coefficient zero (the 1e-12 floor: unclamped values near 1e12), a textbook spot
/// with cutoff 180, an OpenGL spot with cutoff 180, a disabled light, a light inside the sphere.
#[test]
fn degenerate_parameters_stay_finite_and_agree() {
    let mut gpu = gpu();
    let sphere = Object::Shape {
        shape: Shape::Sphere,
        detail: 48,
    };
    let mesh = mesh::build(&sphere).expect("sphere");
    // Lights are placed off the sphere grid's symmetry lines: with shininess 0 (OpenGL) the
    // specular term jumps from ks·Ls to 0 at N·L = 0, and with a 1e12 gain so does the clamped
    // diffuse term; a vertex exactly on that terminator has a sign of N·L that is rounding noise
    // in both f64 and f32, and Gouraud shading spreads the flip over its triangles.
    let spot = |cutoff, exponent| {
        Light::white(LightKind::Spot {
            position: DVec3::new(0.17, 2.05, 1.93),
            direction: DVec3::new(0.0, -1.0, -1.0),
            cutoff,
            exponent,
            attenuation: Attenuation::default(),
        })
    };
    let mut off = Light::white(LightKind::Directional {
        direction: DVec3::new(0.0, 0.0, -1.0),
    });
    off.enabled = false;
    let cases: Vec<(&str, Model, f64, Vec<Light>)> = vec![
        (
            "ns 0, spot al 0 cutoff 180",
            Model::Textbook,
            0.0,
            vec![spot(180.0, 0.0)],
        ),
        ("ns 1e30", Model::Textbook, 1e30, vec![spot(180.0, 2.0)]),
        ("ns 1e4, spot al 1e4", Model::Textbook, 1e4, vec![spot(30.0, 1e4)]),
        (
            "opengl spot 180, disabled light",
            Model::OpenGl,
            128.0,
            vec![spot(180.0, 5.0), off],
        ),
        ("opengl ns 0, spot al 0", Model::OpenGl, 0.0, vec![spot(45.0, 0.0)]),
        (
            "zero attenuation (floor 1e-12)",
            Model::Textbook,
            20.0,
            vec![Light::white(LightKind::Point {
                position: DVec3::new(0.11, 0.07, 2.03),
                attenuation: Attenuation([0.0, 0.0, 0.0]),
            })],
        ),
        (
            "light inside the sphere",
            Model::OpenGl,
            10.0,
            vec![Light::white(LightKind::Point {
                position: DVec3::ZERO,
                attenuation: Attenuation([0.0, 1.0, 0.0]),
            })],
        ),
    ];
    for (label, model, ns, lights) in cases {
        for shading in Shading::ALL {
            for specialised in [true, false] {
                let scene = Scene {
                    model,
                    shading,
                    material: Material {
                        specular: Rgb::splat(0.5),
                        shininess: ns,
                        ..Material::default()
                    },
                    object: sphere.clone(),
                    lights: lights.clone(),
                    camera: lightlab::scene::Camera {
                        local_viewer: model == Model::Textbook,
                        ..Default::default()
                    },
                    ..Scene::default()
                };
                let label = format!(
                    "{label} / {} / {}",
                    shading.name(),
                    if specialised { "spec" } else { "all" }
                );
                for term in [Term::Full, Term::Specular] {
                    let s = run_case(
                        &mut gpu,
                        &format!("{label} / {}", term.name()),
                        &scene,
                        &mesh,
                        term,
                        Encoding::Linear,
                        specialised,
                    );
                    s.check(&label);
                }
            }
        }
    }
}

#[test]
fn specialised_and_all_features_agree() {
    let mut gpu = gpu();
    for (name, scene, mesh) in shipped_scenes() {
        for shading in Shading::ALL {
            let mut scene = scene.clone();
            scene.shading = shading;
            let render = |gpu: &mut Headless, specialised| {
                let o = DrawOptions {
                    specialised,
                    ..DrawOptions::default()
                };
                gpu.render_image(&scene, &mesh, SIZE, SIZE, &o, UnclampedTarget::Skipped)
                    .unwrap_or_else(|e| panic!("{name}: {e}"))
                    .rgb8
            };
            let a = render(&mut gpu, true);
            let b = render(&mut gpu, false);
            let max = a.iter().zip(&b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
            let n = a.chunks_exact(3).zip(b.chunks_exact(3)).filter(|(p, q)| p != q).count();
            let far = a
                .chunks_exact(3)
                .zip(b.chunks_exact(3))
                .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 1))
                .count();
            println!(
                "{name:<24} {:<6} specialised vs all-features: max {max} steps, {n} pixels differ",
                shading.name()
            );
            // The specialised pipeline culls back faces of a closed mesh; where a back face
            // ties a front one in depth on a silhouette the all-features pipeline may show it.
            // Smooth shading hides that (the faces share the silhouette's vertices); a flat
            // back face has a colour of its own, so a few such pixels (at most 1 in 10,000)
            // may differ by more.
            let allowed = if shading == Shading::Flat {
                (SIZE * SIZE / 10_000) as usize
            } else {
                0
            };
            assert!(
                far <= allowed,
                "{name} / {}: specialised and all-features pipelines differ by {max} steps at {far} pixels",
                shading.name()
            );
            if shading != Shading::Flat {
                assert!(max <= 1, "{name} / {}: differ by {max} steps", shading.name());
            }
        }
    }
}

#[test]
fn unchanged_key_builds_no_pipeline_and_keeps_the_mesh() {
    let mut gpu = gpu();
    // The explorer's way: values through the uniforms (baked pipelines: tests/gpu/baked.rs).
    gpu.renderer.set_bake_values(lightlab::gpu::BakeValues::Never);
    let (_, scene, mesh) = shipped_scenes()
        .into_iter()
        .find(|(n, ..)| n.starts_with("three"))
        .expect("three-lights scene");
    let opts = DrawOptions::default();
    gpu.render_image(&scene, &mesh, 64, 64, &opts, UnclampedTarget::Skipped)
        .expect("first render");
    let (built, uploads) = (gpu.renderer.pipelines_built(), gpu.renderer.mesh_uploads());
    assert_eq!((built, uploads), (1, 1));

    // Edits that keep the key: colours, positions, material numbers, camera, background.
    let mut edited = scene.clone();
    edited.lights[0].diffuse = Rgb::new(0.3, 0.9, 0.1);
    edited.lights[1].kind = LightKind::Point {
        position: DVec3::new(1.0, 2.0, 3.0),
        attenuation: Attenuation::default(),
    };
    edited.material.shininess = 7.0;
    edited.camera.eye = DVec3::new(0.5, 0.5, 4.0);
    edited.background = Rgb::splat(0.5);
    let before = gpu
        .render_image(&scene, &mesh, 64, 64, &opts, UnclampedTarget::Skipped)
        .expect("render")
        .rgb8;
    let after = gpu
        .render_image(&edited, &mesh, 64, 64, &opts, UnclampedTarget::Skipped)
        .expect("render")
        .rgb8;
    assert_ne!(before, after, "the edit changed nothing visible");
    assert_eq!(
        gpu.renderer.pipelines_built(),
        built,
        "an edit that keeps the key built a pipeline"
    );
    assert_eq!(
        gpu.renderer.mesh_uploads(),
        uploads,
        "an unchanged mesh was uploaded again"
    );

    // A new key builds exactly one pipeline, and going back reuses the cached one.
    let sel = DrawOptions {
        term: Term::Specular,
        ..opts
    };
    gpu.render_image(&edited, &mesh, 64, 64, &sel, UnclampedTarget::Skipped)
        .expect("render");
    assert_eq!(gpu.renderer.pipelines_built(), built + 1);
    gpu.render_image(&edited, &mesh, 64, 64, &opts, UnclampedTarget::Skipped)
        .expect("render");
    gpu.render_image(&edited, &mesh, 64, 64, &sel, UnclampedTarget::Skipped)
        .expect("render");
    assert_eq!(
        gpu.renderer.pipelines_built(),
        built + 1,
        "a cached key was built again"
    );

    // The all-features pipeline covers any scene: a different light count needs no new one.
    let all = DrawOptions {
        specialised: false,
        ..opts
    };
    gpu.render_image(&edited, &mesh, 64, 64, &all, UnclampedTarget::Skipped)
        .expect("render");
    let n = gpu.renderer.pipelines_built();
    let mut fewer = edited.clone();
    fewer.lights.truncate(1);
    gpu.render_image(&fewer, &mesh, 64, 64, &all, UnclampedTarget::Skipped)
        .expect("render");
    assert_eq!(gpu.renderer.pipelines_built(), n);

    // A different mesh is uploaded.
    let other = mesh::build(&Object::Shape {
        shape: Shape::Torus,
        detail: 16,
    })
    .expect("torus");
    gpu.render_image(&edited, &other, 64, 64, &opts, UnclampedTarget::Skipped)
        .expect("render");
    assert_eq!(gpu.renderer.mesh_uploads(), uploads + 1);
    println!(
        "pipelines built: {}, mesh uploads: {}",
        gpu.renderer.pipelines_built(),
        gpu.renderer.mesh_uploads()
    );
}

/// `prepare_shared` skips hashing a mesh it already holds, yet a changed mesh (a new `Arc`, or
/// the same content changed through `prepare`) is still uploaded, and equal content in a new
/// `Arc` is not.
#[test]
fn shared_meshes_are_uploaded_only_when_their_content_changes() {
    use std::sync::Arc;
    let mut g = Headless::new().unwrap_or_else(|e| panic!("this test needs a GPU adapter: {e}"));
    let scene = Scene::default();
    let opts = DrawOptions::default();
    let draw = |g: &mut Headless, m: &Arc<Mesh>| -> Vec<u8> {
        g.renderer.resize(&g.gpu.device, 48, 48).expect("resize");
        g.renderer
            .prepare_shared(&g.gpu.device, &g.gpu.queue, &scene, m, &opts)
            .expect("prepare");
        let mut enc = g.gpu.device.create_command_encoder(&Default::default());
        g.renderer.paint(&mut enc);
        g.gpu.queue.submit([enc.finish()]);
        lightlab::gpu::read_texture(
            &g.gpu.device,
            &g.gpu.queue,
            g.renderer.color_texture().expect("target"),
            4,
        )
        .expect("readback")
    };
    let a = Arc::new(mesh::build_shape(Shape::Sphere, 32));
    let first = draw(&mut g, &a);
    assert_eq!(g.renderer.mesh_uploads(), 1);
    assert_eq!(draw(&mut g, &a), first);
    assert_eq!(g.renderer.mesh_uploads(), 1, "the same Arc again");
    let same_content = Arc::new((*a).clone());
    assert_eq!(draw(&mut g, &same_content), first);
    assert_eq!(
        g.renderer.mesh_uploads(),
        1,
        "equal content in a new Arc is not uploaded"
    );
    let mut moved = (*a).clone();
    for p in &mut moved.positions {
        p.x += 0.3;
    }
    let moved = Arc::new(moved);
    assert_ne!(draw(&mut g, &moved), first, "the moved sphere is drawn moved");
    assert_eq!(g.renderer.mesh_uploads(), 2);
    // `prepare` with a plain reference forgets the shared mesh: the next `prepare_shared`
    // hashes again and sees the change back.
    g.render_image(&scene, &a, 48, 48, &opts, UnclampedTarget::Skipped)
        .expect("render");
    assert_eq!(g.renderer.mesh_uploads(), 3);
    assert_eq!(draw(&mut g, &moved), draw(&mut g, &moved));
    assert_eq!(g.renderer.mesh_uploads(), 4, "back to the moved sphere: uploaded again");
}

#[cfg(feature = "app")]
fn lightlab_cmd() -> std::process::Command {
    std::process::Command::new(env!("CARGO_BIN_EXE_lightlab"))
}

/// `render --backend gpu` and `--backend cpu` store the same pixels for `--srgb`, `--term` and
/// `--background` (the GPU is the default backend).
#[cfg(feature = "app")]
#[test]
fn cli_backends_agree() {
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/lecture-point-light.toml");
    for extra in [
        &["--srgb"][..],
        &["--term", "diffuse"][..],
        &["--background", "0.2,0.3,0.4", "--srgb"][..],
    ] {
        let mut images = Vec::new();
        for backend in [None, Some("cpu")] {
            let out = dir.path().join(format!("{}.png", backend.unwrap_or("default")));
            let mut cmd = lightlab_cmd();
            cmd.arg("render")
                .arg(&scene)
                .arg("-o")
                .arg(&out)
                .args(["--size", "128x128"])
                .args(extra);
            if let Some(b) = backend {
                cmd.args(["--backend", b]);
            }
            let o = cmd.output().expect("run lightlab");
            assert!(
                o.status.success(),
                "lightlab render {extra:?} {backend:?} failed: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            images.push(image::open(&out).expect("png").to_rgb8());
        }
        let (g, c) = (&images[0], &images[1]);
        let over = g
            .pixels()
            .zip(c.pixels())
            .filter(|(p, q)| (0..3).any(|i| p[i].abs_diff(q[i]) > 2))
            .count();
        println!(
            "CLI {extra:?}: {over} of {} pixels differ by more than 2 steps",
            128 * 128
        );
        assert!(
            over * 500 <= 128 * 128,
            "CLI {extra:?}: {over} pixels differ between the GPU and CPU backends"
        );
    }
}

/// Without any adapter, `render --backend gpu` exits non-zero with the advice, and no panic.
#[cfg(feature = "app")]
#[test]
fn cli_without_adapter_fails_cleanly() {
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/three-lights.toml");
    let o = lightlab_cmd()
        .arg("render")
        .arg(&scene)
        .arg("-o")
        .arg(dir.path().join("x.png"))
        .args(["--backend", "gpu"])
        // Vulkan only, and no Vulkan driver: no adapter at all.
        .env("WGPU_BACKEND", "vulkan")
        .env("VK_ICD_FILENAMES", dir.path().join("no-such-icd.json"))
        .env("VK_DRIVER_FILES", dir.path().join("no-such-icd.json"))
        .output()
        .expect("run lightlab");
    let err = String::from_utf8_lossy(&o.stderr);
    println!("stderr: {err}");
    assert!(!o.status.success(), "expected failure without an adapter");
    assert!(
        err.contains("no GPU adapter"),
        "message does not say what is missing: {err}"
    );
    assert!(
        err.contains("mesa-vulkan-drivers") && err.contains("--backend cpu"),
        "message does not say how to fix it: {err}"
    );
    assert!(!err.contains("panicked"), "lightlab panicked: {err}");
}

/// Eye-fixed lights (`space = "eye"`): the GPU renderer places them for the camera as the CPU
/// one does, for every kind in both models and both shading modes; and the image is not the one
/// of the same numbers fixed to the world.
#[test]
fn eye_fixed_lights_match() {
    let mut gpu = gpu();
    let eye = |kind| Light {
        space: lightlab::shading::LightSpace::Eye,
        ..Light::white(kind)
    };
    let lights = vec![
        eye(LightKind::Directional {
            direction: DVec3::new(0.4, -0.3, -1.0),
        }),
        eye(LightKind::Point {
            position: DVec3::new(1.0, 1.2, 0.0),
            attenuation: Attenuation([1.0, 0.1, 0.02]),
        }),
        eye(LightKind::Spot {
            position: DVec3::new(-0.5, 0.5, 0.5),
            direction: DVec3::new(0.1, -0.1, -1.0),
            cutoff: 25.0,
            exponent: 4.0,
            attenuation: Attenuation::default(),
        }),
    ];
    for model in [Model::Textbook, Model::OpenGl] {
        for shading in Shading::ALL {
            let mut s = Scene {
                model,
                shading,
                lights: lights.clone(),
                ..Scene::default()
            };
            s.camera.eye = DVec3::new(2.5, 1.5, 1.8);
            let mesh = mesh::build(&s.object).unwrap();
            let label = format!("eye-fixed / {} / {}", model.name(), shading.name());
            run_case(&mut gpu, &label, &s, &mesh, Term::Full, Encoding::Linear, true).check(&label);
            let mut world = s.clone();
            for l in &mut world.lights {
                l.space = lightlab::shading::LightSpace::World;
            }
            let opts = RenderOptions {
                width: 64,
                height: 64,
                term: Term::Full,
            };
            assert_ne!(
                cpu::render(&s, &mesh, &opts).color,
                cpu::render(&world, &mesh, &opts).color,
                "{label}"
            );
        }
    }
}

/// Normalised specular (`specular_normalisation = "energy"`, the factor taken into the lights'
/// `ks·Ls` in f64 before the cast) keeps the bound of every other scene, in both models and
/// every shading mode; the normalised image is not the plain one.
#[test]
fn normalised_specular_matches() {
    let mut gpu = gpu();
    for (model, ks) in [(Model::Textbook, 0.04), (Model::OpenGl, 0.15)] {
        for shading in Shading::ALL {
            let mut s = Scene {
                model,
                shading,
                specular_normalisation: lightlab::shading::SpecularNormalisation::Energy,
                ..Scene::default()
            };
            s.material.specular = Rgb::splat(ks);
            s.material.shininess = 30.0;
            s.lights.push(Light::white(LightKind::Directional {
                direction: DVec3::new(-0.3, -0.2, -1.0),
            }));
            let mesh = mesh::build(&s.object).unwrap();
            let label = format!("normalised / {} / {}", model.name(), shading.name());
            run_case(&mut gpu, &label, &s, &mesh, Term::Full, Encoding::Linear, true).check(&label);
            run_case(&mut gpu, &label, &s, &mesh, Term::Specular, Encoding::Linear, false).check(&label);
            let plain = Scene {
                specular_normalisation: Default::default(),
                ..s.clone()
            };
            let opts = RenderOptions {
                width: 64,
                height: 64,
                term: Term::Specular,
            };
            assert_ne!(
                cpu::render(&s, &mesh, &opts).color,
                cpu::render(&plain, &mesh, &opts).color,
                "{label}"
            );
        }
    }
}
