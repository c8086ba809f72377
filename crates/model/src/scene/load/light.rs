//! A `[[light]]` table: kind, colours, keys its kind does not use, position and direction,
//! attenuation, cone.

use std::ops::Range;

use glam::DVec3;
use toml::Spanned;

use super::raw::RawLight;
use crate::scene::allowed::Allowed;
use crate::scene::diagnostics::Diagnostics;
use crate::shading::{Attenuation, Light, LightKind, LightSpace, Rgb};

impl Diagnostics<'_> {
    /// One `[[light]]` table, in its steps: kind, colours, keys the kind does not use, position
    /// and direction, attenuation, cone.
    pub(super) fn light(&mut self, raw: &Spanned<RawLight>, i: usize) -> Light {
        let span = raw.span();
        let r = raw.get_ref();
        let k = |name: &str| format!("light[{i}].{name}");
        let homogeneous = r
            .position
            .as_ref()
            .map(|p| (self.homogeneous(p, &k("position")), p.span()));
        let kind = self.light_kind(r, span.clone(), &homogeneous, &k);
        let mut light = self.light_colours(r, &k);
        let Some(kind) = kind else { return light };
        self.unused_light_keys(r, &kind, &k);
        let (position, direction) = self.light_place(r, &kind, homogeneous, span.clone(), &k);
        let attenuation = self.light_attenuation(r, &k);
        light.kind = match kind {
            LightKind::Directional { .. } => LightKind::Directional { direction },
            LightKind::Point { .. } => LightKind::Point { position, attenuation },
            LightKind::Spot { .. } => {
                let (cutoff, exponent) = self.light_cone(r, span, &k);
                LightKind::Spot {
                    position,
                    direction,
                    cutoff,
                    exponent,
                    attenuation,
                }
            }
        };
        light
    }

    /// The light's kind from `type`, or from OpenGL's `position` `[x, y, z, w]` alone (w = 0
    /// directional, else point); its parameters are filled in by the later steps.
    pub(super) fn light_kind(
        &mut self,
        r: &RawLight,
        span: Range<usize>,
        homogeneous: &Option<Homogeneous>,
        k: &dyn Fn(&str) -> String,
    ) -> Option<LightKind> {
        match (&r.kind, homogeneous) {
            (Some(t), _) => self.choice(t, &k("type"), &LIGHT_KINDS.map(|l| (l.name(), l))),
            (None, Some((Some((_, Some(w))), _))) => Some(LIGHT_KINDS[if *w == 0.0 { 0 } else { 1 }]),
            (None, Some((None, _))) => None, // the position's own problem is reported
            (None, _) => {
                self.missing(
                    span,
                    &k("type"),
                    "`type` = \"directional\", \"point\" or \"spot\" (or OpenGL's `position` = [x, y, z, w])",
                );
                None
            }
        }
    }

    /// `color`, `diffuse`, `specular`, `ambient` and `enabled`, on a directional placeholder.
    pub(super) fn light_colours(&mut self, r: &RawLight, k: &dyn Fn(&str) -> String) -> Light {
        let color = r.color.as_ref().map(|c| self.rgb(c, &k("color"))).unwrap_or(Rgb::ONE);
        let mut light = Light::white(LightKind::Directional {
            direction: DVec3::NEG_Z,
        });
        light.diffuse = r.diffuse.as_ref().map(|c| self.rgb(c, &k("diffuse"))).unwrap_or(color);
        light.specular = r
            .specular
            .as_ref()
            .map(|c| self.rgb(c, &k("specular")))
            .unwrap_or(color);
        light.ambient = r
            .ambient
            .as_ref()
            .map(|c| self.rgb(c, &k("ambient")))
            .unwrap_or(Rgb::ZERO);
        light.enabled = r.enabled.as_ref().map(|b| *b.get_ref()).unwrap_or(true);
        if let Some(sp) = &r.space {
            let spaces = [LightSpace::World, LightSpace::Eye].map(|s| (s.name(), s));
            light.space = self.choice(sp, &k("space"), &spaces).unwrap_or_default();
        }
        light
    }

    /// Keys a kind does not use are errors, so that a typo'd `type` is noticed.
    pub(super) fn unused_light_keys(&mut self, r: &RawLight, kind: &LightKind, k: &dyn Fn(&str) -> String) {
        let word = kind.name();
        let mut unused = |present: Option<Range<usize>>, key: &str, users: &str| {
            if let Some(s) = present {
                self.push(
                    s,
                    &k(key),
                    format!("a {word} light has no `{key}` (only {users} lights do)"),
                );
            }
        };
        let vector_span = |o: &Option<Spanned<[f64; 3]>>| o.as_ref().map(|v| v.span());
        let number_span = |o: &Option<Spanned<f64>>| o.as_ref().map(|v| v.span());
        if matches!(kind, LightKind::Directional { .. }) {
            unused(vector_span(&r.attenuation), "attenuation", "point and spot");
        }
        if !matches!(kind, LightKind::Spot { .. }) {
            unused(number_span(&r.cutoff), "cutoff", "spot");
            unused(number_span(&r.exponent), "exponent", "spot");
        }
        if matches!(kind, LightKind::Point { .. }) {
            unused(vector_span(&r.direction), "direction", "directional and spot");
        }
    }

    /// Position and direction (each `(0, 0, 0)` / `−z` where the kind has none): `position` as
    /// `[x, y, z]` or `[x, y, z, w]` (a directional light's `[x, y, z, 0]` shines from
    /// `(x, y, z)`), `direction` where its light travels.
    pub(super) fn light_place(
        &mut self,
        r: &RawLight,
        kind: &LightKind,
        homogeneous: Option<Homogeneous>,
        span: Range<usize>,
        k: &dyn Fn(&str) -> String,
    ) -> (DVec3, DVec3) {
        let word = kind.name();
        let directional = matches!(kind, LightKind::Directional { .. });
        let mut position = DVec3::ZERO;
        // A directional light given as OpenGL's [x, y, z, 0]: it shines from (x, y, z).
        let mut from_gl = None;
        match homogeneous {
            Some((None, _)) => {} // already reported
            Some((Some((c, Some(w))), s)) if directional && w == 0.0 => {
                if r.direction.is_some() {
                    self.push(s, &k("position"), "give `direction` or `position` = [x, y, z, 0], not both".into());
                } else {
                    from_gl = Some(-self.coords(c, s, &k("position"), Allowed::Direction));
                }
            }
            Some((Some(_), s)) if directional => self.push(
                s,
                &k("position"),
                "a directional light has no `position` (only point and spot lights do); OpenGL's [x, y, z, 0] names where it shines from".into(),
            ),
            Some((Some((_, Some(0.0))), s)) => self.push(
                s,
                &k("position"),
                format!("w = 0 makes a directional light; a {word} light needs w ≠ 0, or [x, y, z]"),
            ),
            Some((Some((c, w)), s)) => {
                let w = w.unwrap_or(1.0);
                position = self.coords(c.map(|x| x / w), s, &k("position"), Allowed::Point);
            }
            None if directional => {}
            None => self.missing(
                span.clone(),
                &k("position"),
                &format!("a {word} light needs `position` = [x, y, z]"),
            ),
        }
        let mut direction = DVec3::NEG_Z;
        if !matches!(kind, LightKind::Point { .. }) {
            match (&r.direction, from_gl) {
                (_, Some(d)) => direction = d,
                (Some(d), None) => direction = self.vector(d, &k("direction"), Allowed::Direction),
                (None, None) if directional && r.position.is_some() => {} // its position was reported
                (None, None) => self.missing(
                    span,
                    &k("direction"),
                    &format!("a {word} light needs `direction` = [x, y, z], where its light travels"),
                ),
            }
        }
        (position, direction)
    }

    /// `attenuation` = `[a0, a1, a2]`, each 0 to `ATTENUATION_MAX`; none is `[1, 0, 0]`.
    pub(super) fn light_attenuation(&mut self, r: &RawLight, k: &dyn Fn(&str) -> String) -> Attenuation {
        let Some(a) = &r.attenuation else {
            return Attenuation::default();
        };
        let c = *a.get_ref();
        if let Err(message) = Allowed::Attenuation.check_triple(c) {
            self.push(a.span(), &k("attenuation"), message);
            return Attenuation::default();
        }
        Attenuation(c)
    }

    /// A spotlight's `cutoff` (required; 45 after a problem) and `exponent` (default 0).
    pub(super) fn light_cone(&mut self, r: &RawLight, span: Range<usize>, k: &dyn Fn(&str) -> String) -> (f64, f64) {
        let cutoff = match &r.cutoff {
            Some(c) => match Allowed::Cutoff.check_number(*c.get_ref()) {
                Ok(()) => *c.get_ref(),
                Err(message) => {
                    self.push(c.span(), &k("cutoff"), message);
                    45.0
                }
            },
            None => {
                self.missing(
                    span,
                    &k("cutoff"),
                    "a spot light needs `cutoff`, its cone's half-angle in degrees",
                );
                45.0
            }
        };
        let exponent = match &r.exponent {
            Some(e) => self.number(e, &k("exponent"), Allowed::Exponent),
            None => 0.0,
        };
        (cutoff, exponent)
    }
}

/// A light's `position` read as `[x, y, z]` plus OpenGL's `w` (None: `[x, y, z]`; the outer
/// None: a problem was recorded), and where it is in the file.
type Homogeneous = (Option<([f64; 3], Option<f64>)>, Range<usize>);

/// The kinds of light a scene file names, in `type`'s order; their parameters are placeholders.
const LIGHT_KINDS: [LightKind; 3] = [
    LightKind::Directional {
        direction: DVec3::NEG_Z,
    },
    LightKind::Point {
        position: DVec3::ZERO,
        attenuation: Attenuation([1.0, 0.0, 0.0]),
    },
    LightKind::Spot {
        position: DVec3::ZERO,
        direction: DVec3::NEG_Z,
        cutoff: 45.0,
        exponent: 0.0,
        attenuation: Attenuation([1.0, 0.0, 0.0]),
    },
];
