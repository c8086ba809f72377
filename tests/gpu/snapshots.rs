//! Snapshot tests: a headless GPU render of every shipped scene at 256×256 against the PNG
//! committed in `tests/snapshots/<scene>.png`, compared with `lightlab::compare`.
//!
//! Pass: FLIP mean ≤ 0.01, FLIP 99th percentile ≤ 0.1, and no channel of any pixel more than 4
//! steps (of 1/255) off. These allow another driver's rasteriser to move a silhouette pixel or
//! two and round a few values the other way, but not a changed formula (a wrong term moves
//! whole regions by far more than 4 steps).
//!
//! On failure the actual image and the FLIP heat map are written to
//! `target/snapshot-failures/<scene>.actual.png` and `<scene>.diff.png`.
//! `LIGHTLAB_UPDATE_SNAPSHOTS=1 cargo test --test gpu snapshots` writes the references instead.
//!
//! Needs a wgpu adapter (Mesa's lavapipe is enough); without one the test FAILS.

#![cfg(feature = "gpu")]

use std::path::{Path, PathBuf};

use lightlab::compare::{Thresholds, compare};
use lightlab::gpu::{DrawOptions, Headless, UnclampedTarget};

const SIZE: u32 = 256;
const LIMITS: Thresholds = Thresholds {
    max_diff: Some(4),
    rmse: None,
    share_over_1: None,
    share_over_4: None,
    flip_mean: Some(0.01),
    flip_p95: None,
    flip_p99: Some(0.1),
};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scene_paths() -> Vec<PathBuf> {
    let dir = root().join("assets/scenes");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

#[test]
fn shipped_scenes_match_snapshots() {
    let update = std::env::var("LIGHTLAB_UPDATE_SNAPSHOTS").is_ok_and(|v| v == "1");
    let mut gpu = Headless::new()
        .unwrap_or_else(|e| panic!("the snapshot test needs a GPU adapter and none could be created: {e}"));
    eprintln!("GPU adapter: {}", gpu.adapter_description());
    let snap_dir = root().join("tests/snapshots");
    let fail_dir = root().join("target/snapshot-failures");
    let mut failures = Vec::new();
    let paths = scene_paths();
    assert!(!paths.is_empty(), "no shipped scenes");
    for path in paths {
        let name = stem(&path);
        let scene = lightlab::scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let mesh = lightlab::mesh::build(&scene.object).unwrap_or_else(|e| panic!("{e}"));
        let (rgb, _) = gpu
            .render(
                &scene,
                &mesh,
                SIZE,
                SIZE,
                &DrawOptions::default(),
                UnclampedTarget::Skipped,
            )
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let actual = image::RgbImage::from_raw(SIZE, SIZE, rgb).expect("buffer size");
        let reference_path = snap_dir.join(format!("{name}.png"));
        if update {
            std::fs::create_dir_all(&snap_dir).expect("create tests/snapshots");
            actual
                .save(&reference_path)
                .unwrap_or_else(|e| panic!("{}: {e}", reference_path.display()));
            println!("{name:<24} reference written: {}", reference_path.display());
            continue;
        }
        let reference = match image::open(&reference_path) {
            Ok(img) => img.to_rgb8(),
            Err(e) => {
                failures.push(format!(
                    "{name}: no reference {} ({e}); run with LIGHTLAB_UPDATE_SNAPSHOTS=1 to create it",
                    reference_path.display()
                ));
                continue;
            }
        };
        let c = compare(&reference, &actual).unwrap_or_else(|e| panic!("{name}: {e}"));
        println!(
            "{name:<24} max_diff {:>3}  rmse {:.4}  >1 {:.5}  >4 {:.5}  FLIP mean {:.5} p95 {:.5} p99 {:.5}",
            c.max_diff, c.rmse, c.share_over_1, c.share_over_4, c.flip_mean, c.flip_p95, c.flip_p99
        );
        let problems = c.failures(&LIMITS);
        if !problems.is_empty() {
            std::fs::create_dir_all(&fail_dir).expect("create target/snapshot-failures");
            let a = fail_dir.join(format!("{name}.actual.png"));
            let d = fail_dir.join(format!("{name}.diff.png"));
            let _ = actual.save(&a);
            let _ = c.diff_image().save(&d);
            failures.push(format!(
                "{name}: {} (actual: {}, FLIP map: {})",
                problems.join("; "),
                a.display(),
                d.display()
            ));
        }
    }
    assert!(failures.is_empty(), "snapshot mismatches:\n{}", failures.join("\n"));
}
