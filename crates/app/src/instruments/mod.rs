//! Teaching instruments: a pixel inspector that writes the lecture's equation with the
//! numbers put in, live plots of the attenuation functions and the specular lobe, the share
//! of a beam each term sends back (energy), the term-by-term views, maps of one factor at a
//! time (factors), an over-range view and a split-screen comparison.
//!
//! Every instrument is a self-contained widget taking the scene (plus its mesh) and a small
//! serde state of its own ([`InstrumentsState`]); nothing here knows the explorer. The
//! explorer shows them in a dock below or beside the views, which it resizes
//! ([`Instruments::dock`]), or popped out in a window of their own ([`Instruments::pop_out`]),
//! or large beside the object in presentation mode ([`Instruments::presentation_panel`]). The
//! screen view asks which scene to draw ([`Instruments::screen_scene`]) and hands over its
//! pixel grid; over it the instruments pin and mark points, stripe the over-range pixels and
//! draw the comparison's split ([`Instruments::screen_overlay`]); the world view lets them
//! mark the pinned point ([`Instruments::paint_world_marker`]).
//!
//! Every number and image is made by the f64 reference renderer on the screen view's own
//! pixel grid ([`render_cache`]): the inspector, the term strip and the over-range view read the same
//! unclamped values, so they agree to the digit. Images are cached: nothing is recomputed, and
//! nothing repaints, while the scene and the view's size stay the same. While the scene moves
//! they are previews on a coarser grid, labelled so on the image, and 0.15 s after the last
//! change they are the f64 image again ([`render_cache::Quality`]).
//!
//! Read in this order: the tabs ([`tabs`]), where they are shown ([`placement`]), what they
//! remember ([`state`]) and hold ([`instrument_set`]), what they do in the views
//! ([`view_hooks`]), then the pieces they share ([`widgets`], [`textures`]) and each
//! instrument in its own module.

pub mod colour_map;
pub mod compare;
pub mod energy;
pub mod factors;
pub mod incidence;
pub mod inspector;
pub mod instrument_set;
pub mod over_range;
pub mod placement;
pub mod plots;
pub mod quality;
pub mod render_cache;
pub mod split;
pub mod state;
pub mod tabs;
pub mod terms;
pub mod textures;
pub mod view_hooks;
pub mod widgets;

pub use instrument_set::{Inputs, Instruments};
pub use placement::Placement;
pub use state::InstrumentsState;
pub use tabs::InstrumentTab;
pub use textures::color_image;
pub use view_hooks::solo;
pub use widgets::{apply_theme, paint_quality_tag};

pub use lightlab_teach::readout::{Pin, pick};
