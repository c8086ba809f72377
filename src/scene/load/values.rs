//! The checks of single values every table shares: a number in its range, a colour, a vector,
//! a light's homogeneous position, a choice among names, a missing key.

use std::ops::Range;

use glam::DVec3;
use toml::Spanned;

use crate::scene::diagnostics::Diagnostics;
use crate::scene::ranges::{self, COLOR_MAX, COORD_MAX};
use crate::shading::Rgb;

/// `x` as a message shows it (exponent notation from a million on).
pub(super) fn fmt_num(x: f64) -> String {
    if x.abs() >= 1e6 && x.is_finite() {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// The value checks: each records what it finds wrong and returns a value to go on with.
impl Diagnostics<'_> {
    pub(super) fn number(&mut self, v: &Spanned<f64>, key: &str, min: f64, max: f64, range: &str) -> f64 {
        let x = *v.get_ref();
        if !x.is_finite() {
            self.push(
                v.span(),
                key,
                format!("{} is not a finite number; allowed: {range}", fmt_num(x)),
            );
        } else if x < min || x > max {
            self.push(
                v.span(),
                key,
                format!("{} is out of range; allowed: {range}", fmt_num(x)),
            );
        }
        if x.is_finite() { x.clamp(min, max) } else { min }
    }

    pub(super) fn rgb(&mut self, v: &Spanned<[f64; 3]>, key: &str) -> Rgb {
        let c = *v.get_ref();
        for (i, x) in c.iter().enumerate() {
            if !x.is_finite() || *x < 0.0 || *x > COLOR_MAX {
                let ch = ["red", "green", "blue"][i];
                let what = if x.is_finite() {
                    "is out of range"
                } else {
                    "is not a finite number"
                };
                self.push(
                    v.span(),
                    key,
                    format!(
                        "{ch} channel {} {what}; allowed: 0 to {COLOR_MAX} (linear RGB)",
                        fmt_num(*x)
                    ),
                );
                return Rgb::ZERO;
            }
        }
        Rgb::from_array(c)
    }

    pub(super) fn vector(&mut self, v: &Spanned<[f64; 3]>, key: &str, nonzero: bool) -> DVec3 {
        self.coords(*v.get_ref(), v.span(), key, nonzero)
    }

    pub(super) fn coords(&mut self, c: [f64; 3], span: Range<usize>, key: &str, nonzero: bool) -> DVec3 {
        if c.iter().any(|x| !x.is_finite() || x.abs() > COORD_MAX) {
            self.push(
                span,
                key,
                format!("{c:?} has a coordinate that is not finite or beyond ±{COORD_MAX:e}"),
            );
            return DVec3::ZERO;
        }
        let d = DVec3::from_array(c);
        if nonzero && d == DVec3::ZERO {
            self.push(span, key, "must not be the zero vector (it gives a direction)".into());
        }
        d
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
        let names: Vec<String> = allowed.iter().map(|(n, _)| format!("\"{n}\"")).collect();
        self.push(v.span(), key, format!("\"{s}\" is not one of {}", names.join(", ")));
        None
    }

    pub(super) fn missing(&mut self, span: Range<usize>, key: &str, why: &str) {
        self.push(span, key, format!("missing: {why}"));
    }
}

/// The allowed range of a shininess or spot exponent, as messages say it.
pub(super) fn exponent_range_text() -> String {
    format!(
        "0 to {:e} (OpenGL itself takes 0 to 128; lightlab keeps larger values in model = \"opengl\" and marks them)",
        ranges::EXPONENT_MAX_TEXTBOOK
    )
}
