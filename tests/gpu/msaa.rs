//! Multisample anti-aliasing (MSAA) on the GPU renderer: which sample counts the device
//! offers, that multisampling changes the silhouette and nothing else, that it brings the edges
//! closer to the supersampled f64 reference, and that bad requests are refused with an error.
//! Needs a GPU adapter (lavapipe is enough); fails, never skips, without one.

use lightlab::bench::reference_image;
use lightlab::compare::compare;
use lightlab::gpu::{DrawOptions, GpuError, Headless, UnclampedTarget};
use lightlab::{mesh, scene};

const SIZE: u32 = 128;

fn gpu() -> Headless {
    Headless::new().unwrap_or_else(|e| panic!("these tests need a GPU adapter: {e}"))
}

fn msaa(samples: u32) -> DrawOptions {
    DrawOptions {
        samples,
        ..DrawOptions::default()
    }
}

/// Pixels within one pixel of the silhouette (a pixel whose coverage differs from a
/// 4-neighbour's, in the single-sample render), and the rest.
fn edge_mask(covered: &[bool], w: usize, h: usize) -> Vec<bool> {
    let mut edge = vec![false; w * h];
    for y in 0..h {
        for x in 0..w {
            let c = covered[y * w + x];
            let mut differs = false;
            for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                if nx >= 0
                    && ny >= 0
                    && (nx as usize) < w
                    && (ny as usize) < h
                    && covered[ny as usize * w + nx as usize] != c
                {
                    differs = true;
                }
            }
            edge[y * w + x] = differs;
        }
    }
    edge
}

/// Root mean square channel difference over the pixels where `mask` is true, 8-bit steps.
fn rmse_where(a: &[u8], b: &[u8], mask: &[bool]) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for (i, m) in mask.iter().enumerate() {
        if *m {
            for c in 0..3 {
                let d = a[i * 3 + c] as f64 - b[i * 3 + c] as f64;
                sum += d * d;
                n += 1;
            }
        }
    }
    (sum / n.max(1) as f64).sqrt()
}

#[test]
fn the_device_offers_webgpus_guaranteed_four_samples() {
    let g = gpu();
    let counts = g.renderer.sample_counts();
    eprintln!("{}: sample counts {counts:?}", g.adapter_description());
    assert_eq!(counts.first(), Some(&1), "1 (no multisampling) comes first");
    assert!(
        counts.contains(&4),
        "WebGPU guarantees 4 samples for Rgba8Unorm and Depth32Float: {counts:?}"
    );
    assert!(counts.windows(2).all(|w| w[0] < w[1]), "ascending: {counts:?}");
}

#[test]
fn multisampling_smooths_the_silhouette_towards_the_reference() {
    let mut g = gpu();
    let counts = g.renderer.sample_counts().to_vec();
    let s = scene::Scene::default();
    let m = mesh::build(&s.object).expect("default mesh");
    let one = g
        .render_image(&s, &m, SIZE, SIZE, &DrawOptions::default(), UnclampedTarget::Drawn)
        .expect("1 sample");
    let covered = one.covered.clone().expect("coverage");
    let edge = edge_mask(&covered, SIZE as usize, SIZE as usize);
    let edge_pixels = edge.iter().filter(|e| **e).count();
    assert!(
        edge_pixels > 100,
        "the default scene has a silhouette ({edge_pixels} edge pixels)"
    );
    let reference = reference_image(&s, &m, SIZE, SIZE).expect("reference");
    let interior: Vec<bool> = edge.iter().map(|e| !e).collect();
    let one_edge = rmse_where(reference.as_raw(), &one.rgb8, &edge);
    for &n in counts.iter().filter(|&&n| n > 1) {
        let img = g
            .render_image(&s, &m, SIZE, SIZE, &msaa(n), UnclampedTarget::Skipped)
            .expect("multisampled render");
        assert_eq!(g.renderer.samples(), n);
        let edge_err = rmse_where(reference.as_raw(), &img.rgb8, &edge);
        let interior_change = rmse_where(&one.rgb8, &img.rgb8, &interior);
        let worst_interior = interior
            .iter()
            .enumerate()
            .filter(|(_, m)| **m)
            .map(|(i, _)| {
                (0..3)
                    .map(|c| one.rgb8[i * 3 + c].abs_diff(img.rgb8[i * 3 + c]))
                    .max()
                    .unwrap_or(0)
            })
            .max()
            .unwrap_or(0);
        eprintln!(
            "{n} samples: silhouette RMSE vs reference {edge_err:.2} steps (1 sample: {one_edge:.2}); interior change RMSE {interior_change:.3}, max {worst_interior}"
        );
        // Lighting is still evaluated once per pixel, so away from the silhouette the image
        // barely moves (pixels on the mesh's inner triangle edges may be shaded from either
        // triangle: a step or two).
        assert!(
            interior_change < 0.25,
            "{n} samples changed the interior: RMSE {interior_change}"
        );
        assert!(
            worst_interior <= 4,
            "{n} samples changed an interior pixel by {worst_interior} steps"
        );
        // On the silhouette the multisampled image is clearly closer to the 4×4 supersampled
        // reference.
        assert!(
            edge_err < 0.7 * one_edge,
            "{n} samples: silhouette error {edge_err} is not clearly below 1 sample's {one_edge}"
        );
        let whole = compare(
            &reference,
            &image::RgbImage::from_raw(SIZE, SIZE, img.rgb8.clone()).expect("image"),
        )
        .expect("compare");
        let whole_one = compare(
            &reference,
            &image::RgbImage::from_raw(SIZE, SIZE, one.rgb8.clone()).expect("image"),
        )
        .expect("compare");
        eprintln!(
            "{n} samples: FLIP mean {:.5} (1 sample {:.5})",
            whole.flip_mean, whole_one.flip_mean
        );
        assert!(
            whole.flip_mean < whole_one.flip_mean,
            "{n} samples: FLIP {} not below 1 sample's {}",
            whole.flip_mean,
            whole_one.flip_mean
        );
    }
}

#[test]
fn switching_the_sample_count_back_reproduces_the_single_sample_image() {
    let mut g = gpu();
    let s = scene::Scene::default();
    let m = mesh::build(&s.object).expect("default mesh");
    let before = g
        .render_image(&s, &m, SIZE, SIZE, &DrawOptions::default(), UnclampedTarget::Drawn)
        .expect("1 sample");
    let built = g.renderer.pipelines_built();
    let ms = g
        .render_image(&s, &m, SIZE, SIZE, &msaa(4), UnclampedTarget::Skipped)
        .expect("4 samples");
    assert_eq!(
        g.renderer.pipelines_built(),
        built + 1,
        "4 samples need their own pipeline"
    );
    assert_eq!(g.renderer.current_key().map(|k| k.samples), Some(4));
    assert_ne!(ms.rgb8, before.rgb8, "4 samples change the silhouette");
    // Resizing keeps the sample count; going back to 1 sample draws the unclamped target again.
    let small = g
        .render_image(&s, &m, SIZE / 2, SIZE / 2, &msaa(4), UnclampedTarget::Skipped)
        .expect("4 samples, resized");
    assert_eq!(small.rgb8.len(), (SIZE * SIZE / 4 * 3) as usize);
    assert!(
        g.renderer.unclamped_texture().is_none(),
        "the unclamped target is not drawn with MSAA"
    );
    let after = g
        .render_image(&s, &m, SIZE, SIZE, &DrawOptions::default(), UnclampedTarget::Drawn)
        .expect("1 sample again");
    assert_eq!(
        after, before,
        "back at 1 sample, the image (and the unclamped target) is byte-identical"
    );
    assert_eq!(
        g.renderer.pipelines_built(),
        built + 1,
        "the 1-sample pipeline came from the cache"
    );
}

#[test]
fn unavailable_sample_counts_are_refused_with_or_without_the_unclamped_image() {
    let mut g = gpu();
    let s = scene::Scene::default();
    let m = mesh::build(&s.object).expect("default mesh");
    for bad in [0u32, 3, 5, 64] {
        match g.render_image(&s, &m, 32, 32, &msaa(bad), UnclampedTarget::Skipped) {
            Err(e @ GpuError::Samples { .. }) => {
                let text = e.to_string();
                assert!(
                    text.contains(&bad.to_string()) && text.contains("allowed: 1, "),
                    "{text}"
                );
            }
            other => panic!("{bad} samples: expected a Samples error, got {other:?}"),
        }
    }
    match g.render_image(&s, &m, 32, 32, &msaa(3), UnclampedTarget::Drawn) {
        Err(GpuError::Samples { asked: 3, .. }) => {}
        other => panic!("3 samples with the unclamped image: expected a Samples error, got {other:?}"),
    }
    // A refused request leaves the renderer working.
    assert!(
        g.render_image(&s, &m, 32, 32, &DrawOptions::default(), UnclampedTarget::Drawn)
            .is_ok()
    );
}

#[test]
fn with_multisampling_the_unclamped_image_is_the_single_sample_one() {
    // The RGB8 image is the multisampled one; the unclamped values and the coverage are those
    // of the pixel centres (a second, single-sample pass), identical to a 1-sample render.
    let mut g = gpu();
    let mut s = scene::Scene::default();
    s.material.specular = glam::DVec3::splat(0.9);
    s.lights[0].diffuse = glam::DVec3::splat(1.6); // over 1 where the highlight is
    let m = mesh::build(&s.object).expect("default mesh");
    let single = g
        .render_image(&s, &m, 96, 96, &DrawOptions::default(), UnclampedTarget::Drawn)
        .expect("1 sample");
    let smooth_only = g
        .render_image(&s, &m, 96, 96, &msaa(4), UnclampedTarget::Skipped)
        .expect("4 samples");
    let both = g
        .render_image(&s, &m, 96, 96, &msaa(4), UnclampedTarget::Drawn)
        .expect("4 samples with the unclamped image");
    assert_eq!(both.rgb8, smooth_only.rgb8, "the RGB8 image is the multisampled one");
    assert_ne!(both.rgb8, single.rgb8, "multisampling changed the edge pixels");
    assert_eq!(
        both.unclamped, single.unclamped,
        "unclamped values at the pixel centres"
    );
    assert_eq!(both.covered, single.covered);
    let over = both
        .unclamped
        .as_ref()
        .expect("unclamped")
        .iter()
        .filter(|p| p.iter().any(|&c| c > 1.0))
        .count();
    assert!(over > 0, "the scene has over-range pixels to find");
}
