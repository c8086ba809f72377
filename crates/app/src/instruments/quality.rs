//! Which image an instrument reads: the f64 reference on the screen view's grid, or its
//! preview on a coarser grid while the scene moves ([`super::render_cache`]), with the label
//! and the help that say so.

/// A preview's grid is this many times coarser than the screen view's in each direction.
pub const PREVIEW_STEP: u32 = 2;

/// Which image the instruments read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Quality {
    /// The f64 reference on the screen view's own grid.
    #[default]
    Full,
    /// While the scene moves: the f64 reference on a grid [`PREVIEW_STEP`] times coarser in
    /// each direction ([`super::render_cache::preview_size`]).
    Preview,
}

impl Quality {
    /// The label on an image of this quality.
    pub fn label(self) -> &'static str {
        match self {
            Quality::Full => "f64",
            Quality::Preview => "preview ¼ res",
        }
    }

    /// What the label means, and the bound between a preview and the f64 image (hover text and
    /// help).
    pub fn help(self) -> &'static str {
        match self {
            Quality::Full => PREVIEW_BOUND_FULL,
            Quality::Preview => PREVIEW_BOUND,
        }
    }
}

/// The help of an f64 image (see [`Quality::help`]).
pub const PREVIEW_BOUND_FULL: &str = "f64: the f64 reference on the screen view's own pixel grid, one value per screen pixel. \
While the view moves the instruments show a preview on a grid of a quarter of the pixels, and come back to this \
image 0.15 s after the last change.";

/// The bound between a preview and the f64 image (see [`Quality::help`]).
pub const PREVIEW_BOUND: &str = "preview ¼ res: while the view or a value moves, the f64 reference on a grid half as wide \
and half as high (a quarter of the pixels). Each preview pixel is exactly the f64 value at its own centre, bit for \
bit; a screen pixel shows the nearest preview pixel, whose centre is at most one screen pixel away, so what differs \
is sampling: edges, highlights and pixel counts. On the shipped scenes the over-range share stays within 1 \
percentage point and the brightest value within 5 % of the f64 image's (checked by a test). 0.15 s after the last \
change the f64 image on the screen view's own grid replaces it, and every number is the f64 answer again.";
