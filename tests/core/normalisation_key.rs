//! The scene key `specular_normalisation`: read, written back, defaulted, and refused with the
//! key, its place and the allowed values named.

use std::path::Path;

use lightlab::scene::{self, Scene};
use lightlab::shading::SpecularNormalisation;

fn parse(text: &str) -> Result<Scene, String> {
    scene::parse(text, Path::new("s.toml"), None).map_err(|e| e.to_string())
}

#[test]
fn the_key_is_read_defaulted_and_written_back() {
    let energy = parse("model = \"opengl\"\nspecular_normalisation = \"energy\"\n").expect("energy");
    assert_eq!(energy.specular_normalisation, SpecularNormalisation::Energy);
    let none = parse("specular_normalisation = \"none\"\n").expect("none");
    assert_eq!(none.specular_normalisation, SpecularNormalisation::None);
    // Absent: the lecture's term, as before the key existed.
    assert_eq!(
        parse("model = \"textbook\"\n").expect("plain").specular_normalisation,
        SpecularNormalisation::None
    );
    assert_eq!(Scene::default().specular_normalisation, SpecularNormalisation::None);
    let text = scene::to_toml(&energy, None);
    assert!(text.contains("\nspecular_normalisation = \"energy\"\n"), "{text}");
    assert_eq!(parse(&text).expect("round trip"), energy);
}

#[test]
fn a_bad_value_names_the_key_its_place_and_the_allowed_values() {
    for bad in ["\"Energy\"", "\"blinn\"", "\"\""] {
        let e = parse(&format!("model = \"textbook\"\nspecular_normalisation = {bad}\n")).expect_err(bad);
        assert!(e.contains("s.toml:2:"), "{e}");
        assert!(e.contains("specular_normalisation"), "{e}");
        assert!(e.contains("\"none\", \"energy\""), "{e}");
    }
    let e = parse("specular_normalisation = true\n").expect_err("a bool");
    assert!(e.contains("s.toml:1:") && e.contains("specular_normalisation"), "{e}");
}
