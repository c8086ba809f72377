//! The instruments' render cache: the screen view's own pixel grid, as the instruments read it: the scene exactly as the
//! screen view drew it and the size of its image in pixels, rendered by the f64 reference
//! renderer term by term (unclamped). The inspector, the term strip and the over-range view
//! all read the same images, so that they quote the same numbers for the same pixel, and a
//! pixel's coordinates mean the same thing in each of them.
//!
//! The screen view hands its grid over each frame ([`RenderCache::set_grid_at`]); images are made
//! only when an instrument asks for them and kept while the scene and the size stay the same.
//!
//! While the scene moves (the camera orbits, a value is dragged: the scene changed in the frame
//! before too, or within [`REST_SECONDS`] of its last change) the images are a preview, [`Quality::Preview`]: the
//! f64 reference on a grid half as wide and half as high ([`preview_size`], a quarter of the
//! pixels), each of its pixels exactly what the f64 reference gives at that pixel's centre.
//! Once the scene has stayed still for [`REST_SECONDS`] and a frame has handed it over
//! unchanged, they are made again on the screen
//! view's own grid ([`Quality::Full`]); [`RenderCache::settle`] says when to look again, so
//! that an idle explorer asks egui for that frame itself. A single change (a click, a
//! typed value) is drawn in f64 at once.

use std::time::Duration;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::Term;
use lightlab_render::cpu::{Image, RenderOptions, render_into, render_terms_into};

use super::over_range::{OverRange, stats};

/// The screen view's grid: the scene as drawn (field of view fitted, one light alone where
/// the term strip says so) and the image size, pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// The scene exactly as the screen view rendered it.
    pub scene: Scene,
    /// The scene before the term strip's "one light" choice was applied (what the strip shows
    /// when that choice stays out of the screen view).
    pub all_lights: Scene,
    /// The image size in pixels (width, height), each at least 1.
    pub size: [u32; 2],
}

/// The images of one scene on the grid, term by term, made on demand.
#[derive(Default)]
struct Renders {
    scene: Option<Scene>,
    size: [u32; 2],
    images: [Option<Image>; 5],
    /// Over-range figures of the full image, once made.
    stats: Option<OverRange>,
    /// Images of an earlier scene, kept for their memory: the next renders go into them
    /// (while orbiting, fresh images each frame cost more in page faults than the shading).
    spare: Vec<Image>,
}

impl Renders {
    fn for_scene(&mut self, scene: &Scene, size: [u32; 2]) {
        if self.scene.as_ref() != Some(scene) || self.size != size {
            let mut spare = std::mem::take(&mut self.spare);
            spare.extend(std::mem::take(&mut self.images).into_iter().flatten());
            spare.truncate(5);
            *self = Renders {
                scene: Some(scene.clone()),
                size,
                spare,
                ..Default::default()
            };
        }
    }

    /// Makes the images not yet made, all in one pass (`cpu::render_terms`) when more than one
    /// is missing. Returns whether it made any.
    fn fill(&mut self, mesh: &Mesh) -> bool {
        let Some(scene) = self.scene.as_ref() else {
            return false;
        };
        if self.images.iter().filter(|i| i.is_none()).count() < 2 {
            return false;
        }
        let [w, h] = self.size;
        let mut all = Term::ALL.map(|_| self.spare.pop().unwrap_or_else(|| Image::new(0, 0)));
        render_terms_into(scene, mesh, w, h, &mut all);
        for (term, img) in Term::ALL.into_iter().zip(all) {
            let slot = &mut self.images[term.index() as usize];
            match slot {
                None => *slot = Some(img),
                Some(_) => self.spare.push(img),
            }
        }
        true
    }

    fn image(&mut self, mesh: &Mesh, term: Term) -> Option<&Image> {
        let scene = self.scene.as_ref()?;
        let k = term.index() as usize;
        if self.images[k].is_none() {
            let opts = RenderOptions {
                width: self.size[0],
                height: self.size[1],
                term,
            };
            let mut img = self.spare.pop().unwrap_or_else(|| Image::new(0, 0));
            render_into(scene, mesh, &opts, &mut img);
            self.images[k] = Some(img);
        }
        self.images[k].as_ref()
    }
}

/// How long the scene stays still before a preview is refined to the f64 image, seconds.
pub const REST_SECONDS: f64 = 0.15;

pub use super::quality::{PREVIEW_BOUND, PREVIEW_BOUND_FULL, PREVIEW_STEP, Quality};

/// The size of the preview of a grid of `size` pixels: each side divided by [`PREVIEW_STEP`],
/// rounded up.
pub fn preview_size(size: [u32; 2]) -> [u32; 2] {
    size.map(|s| s.div_ceil(PREVIEW_STEP).max(1))
}

/// The grid last handed over and the images made on it.
#[derive(Default)]
pub struct RenderCache {
    grid: Option<Grid>,
    /// The images' quality now.
    quality: Quality,
    /// When the scene last changed (egui's time, seconds), once it has changed after the first
    /// grid.
    last_move: Option<f64>,
    /// Whether the grid handed over last changed the scene (the rest is seen only once a
    /// frame hands it over unchanged: on a slow machine frames are further apart than
    /// [`REST_SECONDS`]).
    last_moved: bool,
    /// The screen view's scene.
    shown: Renders,
    /// The term strip's scene when it differs from the screen view's.
    strip: Renders,
    /// Bumped whenever an image is made (so that textures made from them follow).
    generation: u64,
}

impl RenderCache {
    /// The screen view's grid this frame, handed over at `now` (egui's time, seconds). Returns
    /// whether it differs from last frame's. A scene that changes again within
    /// [`REST_SECONDS`] of its last change is moving: the images become previews until
    /// [`RenderCache::settle`] finds it still; a change of size alone keeps the quality.
    pub fn set_grid_at(&mut self, grid: Grid, now: f64) -> bool {
        if self.grid.as_ref() == Some(&grid) {
            self.last_moved = false;
            return false;
        }
        let moved = self
            .grid
            .as_ref()
            .is_some_and(|g| g.scene != grid.scene || g.all_lights != grid.all_lights);
        let before = std::mem::replace(&mut self.last_moved, moved);
        if moved {
            let again = before || self.last_move.is_some_and(|t| (now - t).abs() < REST_SECONDS);
            self.quality = if again { Quality::Preview } else { Quality::Full };
            self.last_move = Some(now);
        }
        self.grid = Some(grid);
        self.reshape();
        true
    }

    /// At `now` (egui's time, seconds): refines a preview to the f64 image once the scene has
    /// stayed still for [`REST_SECONDS`] and the last grid handed over was unchanged. Returns how long to wait before asking again while
    /// the images are a preview (the caller asks egui for a frame then), `None` once they are
    /// f64.
    pub fn settle(&mut self, now: f64) -> Option<Duration> {
        if self.quality != Quality::Preview {
            return None;
        }
        let still = self.last_move.map_or(REST_SECONDS, |t| (now - t).abs());
        if still >= REST_SECONDS && !self.last_moved {
            self.quality = Quality::Full;
            self.reshape();
            return None;
        }
        // A millisecond more, so that the frame asked for finds the scene still.
        Some(Duration::from_secs_f64((REST_SECONDS - still).max(0.0) + 1e-3))
    }

    /// The screen view's images made for the grid and the quality now.
    fn reshape(&mut self) {
        if let Some(g) = &self.grid {
            let size = self.image_size_of(g.size);
            self.shown.for_scene(&g.scene, size);
        }
    }

    /// The quality of the images made now.
    pub fn quality(&self) -> Quality {
        self.quality
    }

    /// The size of the images made now for a grid of `size` pixels.
    fn image_size_of(&self, size: [u32; 2]) -> [u32; 2] {
        match self.quality {
            Quality::Full => size,
            Quality::Preview => preview_size(size),
        }
    }

    /// The size of the images made now, pixels (`None` until the screen view has been drawn).
    pub fn image_size(&self) -> Option<[u32; 2]> {
        self.grid.as_ref().map(|g| self.image_size_of(g.size))
    }

    /// The image pixel holding the grid's pixel `p` (column, row).
    pub fn image_pixel(&self, p: [u32; 2]) -> [u32; 2] {
        match self.quality {
            Quality::Full => p,
            Quality::Preview => p.map(|v| v / PREVIEW_STEP),
        }
    }

    /// The grid's pixel at the top left of image pixel `p` (column, row), inside the grid.
    pub fn grid_pixel(&self, p: [u32; 2]) -> [u32; 2] {
        let size = self.grid.as_ref().map_or([1, 1], |g| g.size);
        let step = match self.quality {
            Quality::Full => 1,
            Quality::Preview => PREVIEW_STEP,
        };
        [0, 1].map(|k| (p[k] * step).min(size[k].saturating_sub(1)))
    }

    /// The grid last handed over (`None` until the screen view has been drawn).
    pub fn grid(&self) -> Option<&Grid> {
        self.grid.as_ref()
    }

    /// A counter that changes whenever an image is made.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The screen view's image of `term` on the grid, at the quality now (made now if needed).
    pub fn shown(&mut self, mesh: &Mesh, term: Term) -> Option<&Image> {
        let k = term.index() as usize;
        if self.shown.images[k].is_none() && self.shown.scene.is_some() {
            self.generation += 1;
        }
        self.shown.image(mesh, term)
    }

    /// The over-range figures of the screen view's full image.
    pub fn stats(&mut self, mesh: &Mesh) -> Option<OverRange> {
        if self.shown.stats.is_none() {
            let s = stats(self.shown(mesh, Term::Full)?);
            self.shown.stats = Some(s);
        }
        self.shown.stats
    }

    /// Makes every term's image of the strip's `scene` on the grid at once (one scan and, per
    /// pixel, one evaluation for all five), before the strip asks for them one by one.
    pub fn strip_all(&mut self, mesh: &Mesh, scene: &Scene) {
        let Some(size) = self.image_size() else {
            return;
        };
        let renders = if self.shown.scene.as_ref() == Some(scene) {
            &mut self.shown
        } else {
            self.strip.for_scene(scene, size);
            &mut self.strip
        };
        if renders.fill(mesh) {
            self.generation += 1;
        }
    }

    /// The term strip's image of `term` for `scene` on the grid: the screen view's own image
    /// when `scene` is the one it drew.
    pub fn strip(&mut self, mesh: &Mesh, scene: &Scene, term: Term) -> Option<&Image> {
        let size = self.image_size()?;
        if self.shown.scene.as_ref() == Some(scene) {
            return self.shown(mesh, term);
        }
        self.strip.for_scene(scene, size);
        let k = term.index() as usize;
        if self.strip.images[k].is_none() {
            self.generation += 1;
        }
        self.strip.image(mesh, term)
    }
}

/// The largest unclamped channel over the covered pixels of `img` (0 when none is covered).
pub fn max_of(img: &Image) -> f64 {
    img.unclamped
        .iter()
        .zip(&img.covered)
        .filter(|(_, c)| **c)
        .map(|(v, _)| v.max_element())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(yaw: f64, size: [u32; 2]) -> Grid {
        let mut scene = Scene::default();
        scene.camera.eye.x += yaw;
        Grid {
            scene: scene.clone(),
            all_lights: scene,
            size,
        }
    }

    #[test]
    fn a_scene_that_changes_again_within_the_rest_time_is_previewed_until_it_rests() {
        let mut c = RenderCache::default();
        assert!(c.set_grid_at(grid(0.0, [400, 300]), 10.0));
        assert_eq!(c.quality(), Quality::Full, "the first grid");
        // One change alone (a click, a typed value) is drawn in f64 at once.
        c.set_grid_at(grid(0.1, [400, 300]), 11.0);
        assert_eq!(c.quality(), Quality::Full);
        assert_eq!(c.settle(11.0), None);
        // A second change 0.05 s later: moving.
        c.set_grid_at(grid(0.2, [400, 300]), 11.05);
        assert_eq!(c.quality(), Quality::Preview);
        assert_eq!(c.image_size(), Some([200, 150]));
        // 0.1 s after it, still a preview, and the wait until 0.15 s (plus 1 ms) is asked for.
        let wait = c.settle(11.15).expect("a preview asks for a frame at rest");
        assert!((wait.as_secs_f64() - 0.051).abs() < 1e-9, "{wait:?}");
        assert_eq!(c.quality(), Quality::Preview);
        // The next frame hands the same grid over.
        assert!(!c.set_grid_at(grid(0.2, [400, 300]), 11.16));
        assert!(c.settle(11.16).is_some());
        // 0.2 s after the last change: f64 on the screen view's grid.
        assert_eq!(c.settle(11.25), None);
        assert_eq!(c.quality(), Quality::Full);
        assert_eq!(c.image_size(), Some([400, 300]));
        // A change long after the last one is a single change again.
        c.set_grid_at(grid(0.3, [400, 300]), 12.0);
        assert_eq!(c.quality(), Quality::Full);
    }

    #[test]
    fn a_scene_that_changes_every_frame_is_previewed_however_slow_the_frames() {
        let mut c = RenderCache::default();
        c.set_grid_at(grid(0.0, [400, 300]), 0.0);
        c.set_grid_at(grid(0.1, [400, 300]), 1.0);
        c.set_grid_at(grid(0.2, [400, 300]), 1.3);
        assert_eq!(c.quality(), Quality::Preview);
        // The next frame, 0.3 s later, before it hands its grid over: not yet seen at rest.
        assert!(c.settle(1.6).is_some());
        assert_eq!(c.quality(), Quality::Preview);
        c.set_grid_at(grid(0.3, [400, 300]), 1.6);
        assert_eq!(c.quality(), Quality::Preview);
        // A frame hands it over unchanged, 0.3 s after the last change: f64.
        c.set_grid_at(grid(0.3, [400, 300]), 1.9);
        assert_eq!(c.settle(1.9), None);
        assert_eq!(c.quality(), Quality::Full);
    }

    #[test]
    fn a_change_of_size_alone_is_not_a_move() {
        let mut c = RenderCache::default();
        c.set_grid_at(grid(0.0, [400, 300]), 0.0);
        c.set_grid_at(grid(0.0, [401, 300]), 0.01);
        c.set_grid_at(grid(0.0, [402, 300]), 0.02);
        assert_eq!(c.quality(), Quality::Full);
    }

    #[test]
    fn preview_pixels_map_to_the_grid_and_back() {
        assert_eq!(preview_size([401, 300]), [201, 150]);
        assert_eq!(preview_size([1, 1]), [1, 1]);
        let mut c = RenderCache::default();
        c.set_grid_at(grid(0.0, [401, 301]), 0.0);
        c.set_grid_at(grid(0.1, [401, 301]), 0.01);
        c.set_grid_at(grid(0.2, [401, 301]), 0.02);
        assert_eq!(c.quality(), Quality::Preview);
        assert_eq!(c.image_pixel([400, 300]), [200, 150]);
        assert_eq!(c.image_pixel([7, 6]), [3, 3]);
        assert_eq!(c.grid_pixel([3, 3]), [6, 6]);
        assert_eq!(c.grid_pixel([200, 150]), [400, 300]);
    }
}
