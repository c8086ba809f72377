//! A small, repeatable workload of the f64 reference's instrument images, for instruction
//! counts (`valgrind --tool=callgrind`) and timings of the renderer alone:
//!
//! ```text
//! cargo build --release --no-default-features --example f64_images
//! valgrind --tool=callgrind target/release/examples/f64_images terms 450x360 4
//! ```
//!
//! Arguments: `terms` (`cpu::render_terms_into`, the five images the Terms tab reads) or
//! `full` (`cpu::render_into`, the one image the Inspector and Over-range read), the size
//! `WxH`, the number of frames, and optionally a scene file (the lecture scene by default).
//! The images' memory is reused from frame to frame, as the explorer's cache does. It prints
//! the covered pixels and a checksum of every value's bits, so that two builds' images can be
//! compared.

use std::path::PathBuf;

use lightlab::cpu::{Image, RenderOptions, render_into, render_terms_into};
use lightlab::shading::Term;
use lightlab::{mesh, scene};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: f64_images terms|full WxH FRAMES [SCENE.toml]";
    let (Some(what), Some(size), Some(frames)) = (args.first(), args.get(1), args.get(2)) else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let parsed = size
        .split_once('x')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)));
    let (Some((w, h)), Ok(frames)) = (parsed, frames.parse::<usize>()) else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let path = args
        .get(3)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/lecture-point-light.toml"));
    let s = match scene::load(&path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let m = match mesh::build(&s.object) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let mut images = Term::ALL.map(|_| Image::new(0, 0));
    for _ in 0..frames {
        match what.as_str() {
            "terms" => render_terms_into(&s, &m, w, h, &mut images),
            "full" => {
                let opts = RenderOptions {
                    width: w,
                    height: h,
                    term: Term::Full,
                };
                render_into(&s, &m, &opts, &mut images[0]);
            }
            _ => {
                eprintln!("{usage}");
                std::process::exit(2);
            }
        }
    }
    let used = if what == "terms" { 5 } else { 1 };
    // FNV-1a over every value's bits and the coverage.
    let mut sum: u64 = 0xcbf2_9ce4_8422_2325;
    let mut add = |v: u64| {
        sum ^= v;
        sum = sum.wrapping_mul(0x0000_0100_0000_01b3);
    };
    for img in &images[..used] {
        for (c, (u, &k)) in img.color.iter().zip(img.unclamped.iter().zip(&img.covered)) {
            c.to_array()
                .into_iter()
                .chain(u.to_array())
                .for_each(|x| add(x.to_bits()));
            add(k as u64);
        }
    }
    let covered = images[0].covered.iter().filter(|&&c| c).count();
    println!("{what} {w}x{h} x{frames}: {covered} covered pixels, checksum {sum:016x}");
}
