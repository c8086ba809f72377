//! The checks of single values every table shares: a number in its range, a colour, a vector,
//! a light's homogeneous position, a choice among names, a missing key.

use std::ops::Range;

use glam::DVec3;
use toml::Spanned;

use crate::scene::allowed::{self, Allowed};
use crate::scene::diagnostics::Diagnostics;
use crate::shading::Rgb;

use crate::scene::allowed::fmt_num;

/// The value checks: each records what it finds wrong and returns a value to go on with. The
/// ranges and messages are [`Allowed`]'s, the ones an edit through the table of fields gets.
impl Diagnostics<'_> {
    /// A number `allowed` takes (clamped into its range after a problem).
    pub(super) fn number(&mut self, v: &Spanned<f64>, key: &str, allowed: Allowed) -> f64 {
        let x = *v.get_ref();
        let (min, max) = allowed.range().unwrap_or((x, x));
        if let Err(message) = allowed.check_number(x) {
            self.push(v.span(), key, message);
        }
        if x.is_finite() { x.clamp(min, max) } else { min }
    }

    /// A colour `allowed` takes (black after a problem).
    pub(super) fn colour(&mut self, v: &Spanned<[f64; 3]>, key: &str, allowed: Allowed) -> Rgb {
        let c = *v.get_ref();
        match allowed.check_triple(c) {
            Ok(()) => Rgb::from_array(c),
            Err(message) => {
                self.push(v.span(), key, message);
                Rgb::ZERO
            }
        }
    }

    /// A colour or intensity other than the background: 0 to [`crate::scene::ranges::COLOR_MAX`].
    pub(super) fn rgb(&mut self, v: &Spanned<[f64; 3]>, key: &str) -> Rgb {
        self.colour(v, key, allowed::COLOUR)
    }

    /// A point or direction (`Allowed::Point` or `Allowed::Direction`).
    pub(super) fn vector(&mut self, v: &Spanned<[f64; 3]>, key: &str, allowed: Allowed) -> DVec3 {
        self.coords(*v.get_ref(), v.span(), key, allowed)
    }

    /// Three coordinates read from `span` (zero after a problem).
    pub(super) fn coords(&mut self, c: [f64; 3], span: Range<usize>, key: &str, allowed: Allowed) -> DVec3 {
        match allowed.check_triple(c) {
            Ok(()) => DVec3::from_array(c),
            Err(message) => {
                self.push(span, key, message);
                DVec3::ZERO
            }
        }
    }

    /// A light's `position`: `[x, y, z]` (w = None) or OpenGL's `[x, y, z, w]`; None (with a
    /// problem recorded) for any other length or a non-finite w.
    pub(super) fn homogeneous(&mut self, v: &Spanned<Vec<f64>>, key: &str) -> Option<([f64; 3], Option<f64>)> {
        match v.get_ref()[..] {
            [x, y, z] => Some(([x, y, z], None)),
            [x, y, z, w] if w.is_finite() => Some(([x, y, z], Some(w))),
            [_, _, _, w] => {
                self.push(v.span(), key, format!("w = {} is not a finite number", fmt_num(w)));
                None
            }
            ref c => {
                let n = c.len();
                self.push(v.span(), key, format!("has {n} numbers; allowed: [x, y, z], or OpenGL's [x, y, z, w] where w = 0 makes a directional light"));
                None
            }
        }
    }

    pub(super) fn choice<T: Copy>(&mut self, v: &Spanned<String>, key: &str, allowed: &[(&str, T)]) -> Option<T> {
        let s = v.get_ref().as_str();
        if let Some((_, t)) = allowed.iter().find(|(n, _)| *n == s) {
            return Some(*t);
        }
        let names: Vec<&str> = allowed.iter().map(|(n, _)| *n).collect();
        self.push(v.span(), key, allowed::not_one_of(s, &names));
        None
    }

    pub(super) fn missing(&mut self, span: Range<usize>, key: &str, why: &str) {
        self.push(span, key, format!("missing: {why}"));
    }
}
