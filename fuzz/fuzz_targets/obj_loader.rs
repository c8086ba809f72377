//! The OBJ loader never panics; an accepted mesh is well formed.
#![no_main]

use libfuzzer_sys::fuzz_target;
use lightlab::mesh;

fuzz_target!(|data: &[u8]| {
    if let Ok(m) = mesh::parse_obj(data, "fuzz.obj".as_ref()) {
        assert!(!m.indices.is_empty());
        assert!(m.indices.iter().all(|&i| (i as usize) < m.positions.len()));
        assert_eq!(m.positions.len(), m.normals.len());
        assert!(m.positions.iter().chain(&m.normals).all(|v| v.is_finite()));
    }
});
