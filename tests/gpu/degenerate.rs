//! The model's degenerate edges rendered on the GPU beside the f64 CPU renderer: the
//! undefined half vector, a spot exponent of 1e6, tiny cutoffs and the 90° cutoff's edge.
//! (The textbook's 180° backward axis is one direction, not an image: `shader_functions.rs`
//! checks it on the shader's own `spot_factor`.)

use lightlab::cpu::{RenderOptions, render};
use lightlab::gpu::{DrawOptions, Headless, UnclampedTarget};
use lightlab::output::Encoding;
use lightlab::shading::Term;
use lightlab::{mesh, scene};

struct Pair {
    cpu: Vec<u8>,
    gpu: Vec<u8>,
    covered: Vec<bool>,
}

impl Pair {
    /// Pixels more than 2 steps apart in some channel.
    fn over_2(&self) -> usize {
        self.cpu
            .chunks_exact(3)
            .zip(self.gpu.chunks_exact(3))
            .filter(|(a, b)| a.iter().zip(*b).any(|(x, y)| x.abs_diff(*y) > 2))
            .count()
    }

    /// Covered pixels with some channel above 0, on the CPU and on the GPU.
    fn lit(&self) -> (usize, usize) {
        let lit = |img: &[u8]| {
            img.chunks_exact(3)
                .zip(&self.covered)
                .filter(|(p, c)| **c && p.iter().any(|&x| x > 0))
                .count()
        };
        (lit(&self.cpu), lit(&self.gpu))
    }
}

fn render_both(g: &mut Headless, name: &str, text: &str, size: u32, term: Term) -> Pair {
    let s = scene::parse(text, format!("{name}.toml").as_ref(), None).unwrap_or_else(|e| panic!("{name}: {e}"));
    let m = mesh::build(&s.object).unwrap();
    let opts = DrawOptions {
        term,
        ..DrawOptions::default()
    };
    let gi = g
        .render_image(&s, &m, size, size, &opts, UnclampedTarget::Drawn)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let ci = render(
        &s,
        &m,
        &RenderOptions {
            width: size,
            height: size,
            term,
        },
    );
    Pair {
        cpu: ci.to_rgb8(s.background, Encoding::Linear),
        gpu: gi.rgb8,
        covered: ci.covered,
    }
}

fn gpu() -> Headless {
    Headless::new().unwrap_or_else(|e| panic!("these tests need a GPU adapter: {e}"))
}

#[test]
fn no_half_vector_no_specular_on_the_gpu() {
    // L = −V (eye (0, −3, 1), infinite viewer, light shining along the view ray): H is
    // undefined. The specular term is black on both renderers (not 0.5, 128 steps).
    let text = "model = \"opengl\"\n[object]\nshape = \"plane\"\n[camera]\neye = [0.0, -3.0, 1.0]\nlocal_viewer = false\n\
                [material]\nspecular = [1.0, 1.0, 1.0]\nshininess = 1.0\n\
                [[light]]\ntype = \"directional\"\ndirection = [0.0, -3.0, 1.0]\n";
    let mut g = gpu();
    for (term, want_lit) in [(Term::Specular, false), (Term::Diffuse, true)] {
        let p = render_both(&mut g, "half-vector", text, 64, term);
        let (cpu, gpu) = p.lit();
        let covered = p.covered.iter().filter(|&&c| c).count();
        eprintln!(
            "L = −V, {}: lit pixels cpu {cpu} gpu {gpu} of {covered} covered",
            term.name()
        );
        assert!(covered > 1000);
        if want_lit {
            assert_eq!((cpu, gpu), (covered, covered), "diffuse N·L = 3/√10 everywhere");
        } else {
            assert_eq!((cpu, gpu), (0, 0), "no specular where L + V = 0");
        }
        assert_eq!(p.over_2(), 0);
    }
}

#[test]
fn spot_exponent_1e6_agrees_with_the_cpu() {
    // A textbook plane, spot at (0.05, 20, 0.03) along
    // (0.01, −1, 0.02), cutoff 10°, exponent 1e6, 512², the camera over the lit patch (about
    // 30 pixels in radius). An f32 dot product raised to 1e6 would put hundreds of pixels
    // more than 2 steps from the f64 image.
    let text = "[object]\nshape = \"plane\"\n[camera]\neye = [0.25, 1.2, 0.9]\ntarget = [0.25, 0.0, 0.43]\n\
                [ambient]\ncolor = [0.0, 0.0, 0.0]\n[material]\ndiffuse = [1.0, 1.0, 1.0]\n\
                [[light]]\ntype = \"spot\"\nposition = [0.05, 20.0, 0.03]\ndirection = [0.01, -1.0, 0.02]\ncutoff = 10.0\nexponent = 1e6\n";
    let mut g = gpu();
    let p = render_both(&mut g, "spot-1e6", text, 512, Term::Full);
    let (cpu, gpu) = p.lit();
    let over = p.over_2();
    eprintln!("spot exponent 1e6, 512²: lit cpu {cpu} gpu {gpu}; pixels > 2 steps apart: {over}");
    assert!(cpu > 1000, "the lit patch is in view");
    assert_eq!(over, 0, "{over} pixels more than 2 steps apart");
}

#[test]
fn tiny_cutoffs_light_the_same_cone_on_the_gpu() {
    // A spot 1000 above the plane, exponent 0. Its cone of 0.001° meets the plane in a disc
    // of radius 0.017 (a few pixels); a test of f32 cos φ against the cutoff would light every
    // pixel whose cos φ rounds to 1, a disc of radius ~0.3. At 1e-6° the disc (radius 1.7e-5) covers
    // no pixel centre.
    let mut g = gpu();
    for (cutoff, max_cpu) in [("0.001", 40), ("1e-6", 0)] {
        let text = format!(
            "[object]\nshape = \"plane\"\n[camera]\neye = [0.0, 2.0, 1.0]\n[ambient]\ncolor = [0.0, 0.0, 0.0]\n\
             [[light]]\ntype = \"spot\"\nposition = [0.0, 1000.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = {cutoff}\n"
        );
        let p = render_both(&mut g, "tiny-cutoff", &text, 128, Term::Full);
        let (cpu, gpu) = p.lit();
        let over = p.over_2();
        eprintln!("cutoff {cutoff}°: lit pixels cpu {cpu} gpu {gpu}; pixels > 2 steps apart: {over}");
        assert!(cpu <= max_cpu);
        assert!(gpu.abs_diff(cpu) <= 2, "cutoff {cutoff}: gpu lights {gpu}, cpu {cpu}");
        assert!(over <= 2, "cutoff {cutoff}: {over} pixels differ");
    }
}

#[test]
fn cutoff_90_edge_is_inside_on_the_gpu() {
    // An OpenGL spot in the plane y = 0 pointing down, cutoff 90, exponent
    // 0, light ambient 1: every point of the plane is on the cone's edge, so inside, and the
    // ambient term Ka·La = 1 shows everywhere (not 0).
    let text = "model = \"opengl\"\n[object]\nshape = \"plane\"\n[camera]\neye = [0.0, 2.0, 2.0]\n[ambient]\ncolor = [0.0, 0.0, 0.0]\n\
                [material]\nambient = [1.0, 1.0, 1.0]\n\
                [[light]]\ntype = \"spot\"\nposition = [0.0, 0.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = 90.0\nambient = [1.0, 1.0, 1.0]\n";
    let mut g = gpu();
    let p = render_both(&mut g, "cutoff-90", text, 64, Term::Ambient);
    let covered = p.covered.iter().filter(|&&c| c).count();
    let full = |img: &[u8]| {
        img.chunks_exact(3)
            .zip(&p.covered)
            .filter(|(px, c)| **c && px.iter().all(|&x| x == 255))
            .count()
    };
    let (cpu, gpu) = (full(&p.cpu), full(&p.gpu));
    eprintln!("cutoff 90 edge: ambient 1 at cpu {cpu} gpu {gpu} of {covered} covered pixels");
    assert!(covered > 1000);
    assert_eq!((cpu, gpu), (covered, covered));
}

#[test]
fn opengl_shininess_0_lights_where_n_dot_h_is_negative_on_the_gpu() {
    // (max(N·H, 0))^0 = 1 wherever N·L > 0: the plane seen from below (N·V < 0) with the light
    // above it, where N·H < 0. The specular term is Ks·Ls = 1 on every covered pixel of both
    // renderers (before: 0 on both; Mesa gives 1).
    let text = "model = \"opengl\"\n[object]\nshape = \"plane\"\n[camera]\neye = [-3.0, -2.7, 0.0]\nlocal_viewer = false\n\
                [material]\nspecular = [1.0, 1.0, 1.0]\nshininess = 0.0\n\
                [[light]]\ntype = \"directional\"\ndirection = [-1.0, -0.2, 0.0]\n";
    let mut g = gpu();
    let p = render_both(&mut g, "shininess-0", text, 64, Term::Specular);
    let covered = p.covered.iter().filter(|&&c| c).count();
    let full = |img: &[u8]| {
        img.chunks_exact(3)
            .zip(&p.covered)
            .filter(|(px, c)| **c && px.iter().all(|&x| x == 255))
            .count()
    };
    let (cpu, gpu) = (full(&p.cpu), full(&p.gpu));
    eprintln!("shininess 0, N·H < 0: specular 1 at cpu {cpu} gpu {gpu} of {covered} covered pixels");
    assert!(covered > 500);
    assert_eq!((cpu, gpu), (covered, covered));
}
