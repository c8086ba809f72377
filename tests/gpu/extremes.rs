//! The extremes of `tests/core/extremes.rs`, rendered on the GPU: no NaN or Inf reaches a pixel,
//! and the image agrees with the f64 CPU renderer (edge pixels aside).
//! Needs a GPU adapter (lavapipe is enough); fails, never skips, without one.

use lightlab::cpu::{RenderOptions, render};
use lightlab::gpu::{DrawOptions, Headless, UnclampedTarget};
use lightlab::output::Encoding;
use lightlab::{mesh, scene};

const SIZE: u32 = 96;

fn case(name: &str, text: &str, g: &mut Headless) -> (usize, u8) {
    let s = scene::parse(text, format!("{name}.toml").as_ref(), None).unwrap_or_else(|e| panic!("{name}: {e}"));
    let m = mesh::build(&s.object).unwrap();
    let gi = g
        .render_image(&s, &m, SIZE, SIZE, &DrawOptions::default(), UnclampedTarget::Drawn)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let un = gi.unclamped.as_ref().expect("unclamped image requested");
    assert!(
        un.iter().all(|p| p.iter().all(|c| c.is_finite())),
        "{name}: NaN or Inf in the GPU's unclamped image"
    );
    let cpu = render(
        &s,
        &m,
        &RenderOptions {
            width: SIZE,
            height: SIZE,
            ..Default::default()
        },
    )
    .to_rgb8(s.background, Encoding::Linear);
    let mut over = 0;
    let mut worst = 0u8;
    for (a, b) in cpu.chunks_exact(3).zip(gi.rgb8.chunks_exact(3)) {
        let d = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        worst = worst.max(d);
        over += (d > 2) as usize;
    }
    eprintln!(
        "{name:<28} pixels > 2 steps from f64: {over:>4} of {}, max {worst}",
        SIZE * SIZE
    );
    (over, worst)
}

fn gpu() -> Headless {
    Headless::new().unwrap_or_else(|e| panic!("these tests need a GPU adapter: {e}"))
}

const SPHERE: &str = "[object]\nshape = \"sphere\"\ndetail = 48\n[camera]\neye = [0.0, 0.0, 3.0]\n";

fn light(extra: &str) -> String {
    format!("[[light]]\ntype = \"point\"\nposition = [-1.5, 1.5, 2.0]\n{extra}\n")
}

fn spot(cutoff: &str, exponent: &str) -> String {
    format!(
        "[[light]]\ntype = \"spot\"\nposition = [0.0, 0.0, 2.5]\ndirection = [0.0, 0.0, -1.0]\ncutoff = {cutoff}\nexponent = {exponent}\n"
    )
}

#[test]
fn extremes_are_finite_and_agree_on_the_gpu() {
    let mut g = gpu();
    let mat = |ns: &str| format!("[material]\nspecular = [1.0, 1.0, 1.0]\nshininess = {ns}\n");
    let cases: Vec<(&str, String)> = vec![
        ("ns-0-textbook", format!("{SPHERE}{}{}", mat("0.0"), light(""))),
        ("ns-0-opengl", format!("model = \"opengl\"\n{SPHERE}{}{}", mat("0.0"), light(""))),
        ("ns-1e-30", format!("{SPHERE}{}{}", mat("1e-30"), light(""))),
        ("ns-128-opengl", format!("model = \"opengl\"\n{SPHERE}{}{}", mat("128.0"), light(""))),
        ("ns-1e3", format!("{SPHERE}{}{}", mat("1000.0"), light(""))),
        ("ns-1e6", format!("{SPHERE}{}{}", mat("1e6"), light(""))),
        ("ns-1e30", format!("{SPHERE}{}{}", mat("1e30"), light(""))),
        ("spot-exp-0", format!("{SPHERE}{}", spot("30.0", "0.0"))),
        ("spot-exp-128-opengl", format!("model = \"opengl\"\n{SPHERE}{}", spot("60.0", "128.0"))),
        ("spot-exp-1e6", format!("{SPHERE}{}", spot("60.0", "1e6"))),
        ("spot-exp-1e8", format!("{SPHERE}{}", spot("60.0", "1e8"))),
        ("spot-exp-1e30", format!("{SPHERE}{}", spot("60.0", "1e30"))),
        ("spot-exp-1e6-off-axis", format!("{SPHERE}[[light]]\ntype = \"spot\"\nposition = [0.05, 20.0, 0.03]\ndirection = [0.01, -1.0, 0.02]\ncutoff = 10.0\nexponent = 1e6\n")),
        ("spot-cutoff-0", format!("{SPHERE}{}", spot("0.0", "1.0"))),
        ("spot-cutoff-tiny", format!("{SPHERE}{}", spot("1e-6", "1.0"))),
        ("spot-cutoff-0.001-far", format!("{SPHERE}[[light]]\ntype = \"spot\"\nposition = [0.0, 0.0, 1000.0]\ndirection = [0.0, 0.0, -1.0]\ncutoff = 0.001\n")),
        ("spot-cutoff-1e-6-far", format!("{SPHERE}[[light]]\ntype = \"spot\"\nposition = [0.0, 0.0, 1000.0]\ndirection = [0.0, 0.0, -1.0]\ncutoff = 1e-6\n")),
        ("spot-cutoff-89.999", format!("{SPHERE}{}", spot("89.999", "2.0"))),
        ("spot-cutoff-90-opengl", format!("model = \"opengl\"\n{SPHERE}{}", spot("90.0", "2.0"))),
        ("spot-cutoff-180-opengl", format!("model = \"opengl\"\n{SPHERE}{}", spot("180.0", "128.0"))),
        ("spot-cutoff-180-textbook", format!("{SPHERE}{}", spot("180.0", "3.0"))),
        ("spot-cutoff-180-textbook-exp-0", format!("{SPHERE}{}", spot("180.0", "0.0"))),
        ("spot-cutoff-90-edge-opengl", "model = \"opengl\"\n[object]\nshape = \"plane\"\n[camera]\neye = [0.0, 2.0, 2.0]\n[[light]]\ntype = \"spot\"\nposition = [0.0, 0.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = 90.0\nambient = [1.0, 1.0, 1.0]\n".to_string()),
        ("half-vector-undefined-opengl", "model = \"opengl\"\n[object]\nshape = \"plane\"\n[camera]\neye = [0.0, -3.0, 1.0]\n[material]\nspecular = [1.0, 1.0, 1.0]\nshininess = 1.0\n[[light]]\ntype = \"directional\"\ndirection = [0.0, -3.0, 1.0]\n".to_string()),
        ("attenuation-all-zero", format!("{SPHERE}{}", light("attenuation = [0.0, 0.0, 0.0]"))),
        ("attenuation-a0-tiny", format!("{SPHERE}{}", light("attenuation = [1e-30, 0.0, 0.0]"))),
        ("attenuation-huge", format!("{SPHERE}{}", light("attenuation = [1e30, 1e30, 1e30]"))),
        ("light-1e30-away", format!("{SPHERE}[[light]]\ntype = \"point\"\nposition = [0.0, 0.0, 1e30]\nattenuation = [1.0, 0.0, 1.0]\n")),
        ("light-on-the-surface", format!("{SPHERE}[[light]]\ntype = \"point\"\nposition = [0.0, 0.0, 1.0]\nattenuation = [0.0, 0.0, 1.0]\n")),
        ("colours-1000", format!("{SPHERE}{}", light("color = [1000.0, 1000.0, 1000.0]"))),
        ("all-black", format!("{SPHERE}[ambient]\ncolor = [0.0, 0.0, 0.0]\n[material]\nambient = [0.0, 0.0, 0.0]\ndiffuse = [0.0, 0.0, 0.0]\n")),
        ("camera-inside", "two_sided = true\n[camera]\neye = [0.0, 0.0, 0.3]\n[[light]]\ntype = \"point\"\nposition = [0.0, 0.0, 0.0]\n".into()),
        ("eye-1e20-away", format!("[camera]\neye = [0.0, 0.0, 1e20]\n{}", light(""))),
        ("grazing-light", format!("{SPHERE}[[light]]\ntype = \"directional\"\ndirection = [1.0, 0.0, 1e-7]\n")),
    ];
    let mut failures = Vec::new();
    for (name, text) in &cases {
        let (over, _) = case(name, text, &mut g);
        // Interior pixels agree within 2 steps; only silhouette pixels (coverage decided by
        // f32 vs f64 edge functions) and the rim of hard spot or highlight edges may differ:
        // allow 2% of the image.
        if over * 50 > (SIZE * SIZE) as usize {
            failures.push(format!("{name}: {over} pixels more than 2 steps from f64"));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
