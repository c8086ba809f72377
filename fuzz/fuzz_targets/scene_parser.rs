//! The scene parser never panics; an accepted scene renders (tiny) without NaN pixels.
#![no_main]

use libfuzzer_sys::fuzz_target;
use lightlab::cpu::{RenderOptions, render};
use lightlab::{mesh, scene};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match scene::parse(text, "fuzz.toml".as_ref(), None) {
        Ok(s) => {
            if let Ok(m) = mesh::build(&s.object) {
                if m.triangle_count() <= 20_000 {
                    let img = render(&s, &m, &RenderOptions { width: 8, height: 6, ..Default::default() });
                    assert!(img.color.iter().chain(&img.unclamped).all(|c| c.is_finite()));
                }
            }
        }
        Err(e) => assert!(e.to_string().starts_with("fuzz.toml:")),
    }
});
