//! The instruments' render cache: the screen view's own pixel grid, as the instruments read it: the scene exactly as the
//! screen view drew it and the size of its image in pixels, rendered by the f64 reference
//! renderer term by term (unclamped). The inspector, the term strip and the over-range view
//! all read the same images, so that they quote the same numbers for the same pixel, and a
//! pixel's coordinates mean the same thing in each of them.
//!
//! The screen view hands its grid over each frame ([`RenderCache::set_grid`]); images are made
//! only when an instrument asks for them and kept while the scene and the size stay the same.

use crate::cpu::{Image, RenderOptions, render_into, render_terms_into};
use crate::mesh::Mesh;
use crate::scene::Scene;
use crate::shading::Term;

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

/// The grid last handed over and the images made on it.
#[derive(Default)]
pub struct RenderCache {
    grid: Option<Grid>,
    /// The screen view's scene.
    shown: Renders,
    /// The term strip's scene when it differs from the screen view's.
    strip: Renders,
    /// Bumped whenever an image is made (so that textures made from them follow).
    generation: u64,
}

impl RenderCache {
    /// The screen view's grid this frame. Returns whether it differs from last frame's.
    pub fn set_grid(&mut self, grid: Grid) -> bool {
        if self.grid.as_ref() == Some(&grid) {
            return false;
        }
        self.shown.for_scene(&grid.scene, grid.size);
        self.grid = Some(grid);
        true
    }

    /// The grid last handed over (`None` until the screen view has been drawn).
    pub fn grid(&self) -> Option<&Grid> {
        self.grid.as_ref()
    }

    /// A counter that changes whenever an image is made.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The screen view's image of `term` on the grid (made now if needed).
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
        let Some(size) = self.grid.as_ref().map(|g| g.size) else {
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
        let size = self.grid.as_ref()?.size;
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
