//! The command view: the current settings as OpenGL 1.x code (OpenGL model) or as the
//! lecture's equation with its numbers (textbook model). Every number is a cell
//! ([`lightlab_model::fields::Cell`]): it can be pressed and dragged up or down to change it, as in Nate
//! Robins' tutors; double-click restores its default. The cell under edit is highlighted and
//! explained on the bottom line.
//!
//! Read in this order: what the view holds ([`state`]), how it is drawn ([`view`]: the frame,
//! the listing's title and the explanation below it), the two listings ([`gl_listing`],
//! [`textbook`]), the editing widget of a cell ([`cells`]) and the text around the cells
//! ([`text`]).

pub mod cells;
pub mod gl_listing;
pub mod state;
pub mod text;
pub mod textbook;
pub mod view;

pub use state::{CommandView, Edit};
