//! The panels' widget of one scene field, drawn from the core's table of fields: it reads the
//! field through [`FieldPath::get`], lets the user edit a copy, and writes the copy back
//! through [`FieldPath::set`] only when the field is not locked. Its name, tooltip, unit and
//! range are the table's ([`FieldPath::widget_label`], [`FieldPath::tip`],
//! [`FieldPath::unit`], [`FieldPath::allowed`]), so a panel holds no number of the scene and no
//! range of its own.

use egui::{DragValue, Response, RichText, Ui};

use super::{exponent_row, rgb_row, vec3_row};
use crate::theme;
use lightlab_model::fields::{FieldPath, FieldValue, Locks};
use lightlab_model::scene::{Allowed, Scene, ranges};
use lightlab_model::shading::{Model, Rgb};

/// Draws the widget of `field` (disabled when `locks` lock it) and writes an edit through the
/// table. Returns whether the scene changed. A field the scene does not have draws nothing.
pub fn field_row(ui: &mut Ui, scene: &mut Scene, locks: &Locks, field: FieldPath) -> bool {
    shared_row(ui, scene, locks, &[field], field.widget_label(scene), field.tip(scene))
}

/// One widget for `fields` that hold the same value (the textbook `Il`: a light's diffuse and
/// specular), read from the first, named `label` with tooltip `tip`; an edit is written into
/// each through the table, and only when none is locked. Returns whether the scene changed.
pub fn shared_row(ui: &mut Ui, scene: &mut Scene, locks: &Locks, fields: &[FieldPath], label: &str, tip: &str) -> bool {
    let Some(&first) = fields.first() else { return false };
    let Some(before) = first.get(scene) else { return false };
    let free = fields.iter().all(|f| locks.allows(*f));
    let mut edited = before.clone();
    let drawn = ui
        .add_enabled_ui(free, |ui| draw(ui, first, scene, label, tip, &mut edited))
        .inner;
    drawn && write(scene, locks, fields, &before, edited)
}

/// A checkbox of an on/off `field` showing `text` (its accessible name `name`), disabled when
/// locked; an edit is written through the table. The response carries the field's tooltip.
pub fn field_checkbox(
    ui: &mut Ui,
    scene: &mut Scene,
    locks: &Locks,
    field: FieldPath,
    text: &str,
    name: Option<String>,
) -> Option<Response> {
    let before = field.get(scene)?;
    let mut on = before == FieldValue::Other("true".into());
    let r = ui
        .add_enabled_ui(locks.allows(field), |ui| {
            let r = ui.checkbox(&mut on, text);
            match name {
                Some(n) => r.accessible_name(n),
                None => r,
            }
        })
        .inner
        .on_hover_text(field.tip(scene));
    if r.changed() {
        write(scene, locks, &[field], &before, FieldValue::Other(on.to_string()));
    }
    Some(r)
}

/// The choices of `field` as selectable labels (after the field's name when `labelled`),
/// each with its tooltip; the one chosen is written through the table.
pub fn choice_row(ui: &mut Ui, scene: &mut Scene, locks: &Locks, field: FieldPath, labelled: bool) -> bool {
    let Some(before) = field.get(scene) else { return false };
    let mut chosen = before.clone();
    ui.add_enabled_ui(locks.allows(field), |ui| {
        ui.horizontal(|ui| {
            if labelled {
                ui.label(field.widget_label(scene));
            }
            for c in field.choices() {
                let value = FieldValue::Other(c.value.into());
                if ui
                    .selectable_label(chosen == value, c.text)
                    .on_hover_text(c.tip)
                    .clicked()
                {
                    chosen = value;
                }
            }
        })
    });
    write(scene, locks, &[field], &before, chosen)
}

/// Writes `edited` into each of `fields` when it differs from `before` and none is locked;
/// whether the scene changed. A value the table refuses leaves the scene as it was.
fn write(scene: &mut Scene, locks: &Locks, fields: &[FieldPath], before: &FieldValue, edited: FieldValue) -> bool {
    if edited == *before || fields.iter().any(|f| locks.is_locked(*f)) {
        return false;
    }
    let mut next = scene.clone();
    if fields.iter().all(|f| f.set(&mut next, edited.clone()).is_ok()) {
        *scene = next;
        true
    } else {
        false
    }
}

/// Draws the widget the field's kind of value takes, editing `value`; whether it changed.
fn draw(ui: &mut Ui, field: FieldPath, scene: &Scene, label: &str, tip: &str, value: &mut FieldValue) -> bool {
    let id = field.to_string();
    let allowed = field.allowed();
    let (lo, hi) = allowed.range().unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    match (allowed, value) {
        (Allowed::Colour { max }, FieldValue::Triple(c)) => {
            let mut rgb = Rgb::from_array(*c);
            let changed = rgb_row(ui, &id, label, tip, &mut rgb, max);
            *c = rgb.to_array();
            changed
        }
        (Allowed::Point | Allowed::Direction, FieldValue::Triple(c)) => {
            let mut v = glam::DVec3::from_array(*c);
            let (speed, nonzero) = if allowed == Allowed::Direction {
                (0.01, true)
            } else {
                (0.02, false)
            };
            let changed = vec3_row(ui, &id, label, tip, &mut v, hi, speed, nonzero);
            *c = v.to_array();
            changed
        }
        (Allowed::Attenuation, FieldValue::Triple(c)) => attenuation_row(ui, label, tip, c, (lo, hi)),
        (Allowed::Exponent, FieldValue::Number(x)) => exponent_row(ui, label, tip, x, scene.model),
        (Allowed::Cutoff, FieldValue::Number(x)) => cutoff_row(ui, field, label, tip, x, scene.model),
        _ => false,
    }
}

/// Attenuation `[a0, a1, a2]`: three drag values in `range`. An edit that makes all three 0
/// keeps a0 at 0.001 (the light would otherwise have no finite intensity anywhere).
fn attenuation_row(ui: &mut Ui, label: &str, tip: &str, a: &mut [f64; 3], (lo, hi): (f64, f64)) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.add_sized([70.0, 20.0], egui::Label::new(RichText::new(label).strong()))
            .on_hover_text(tip);
        for (k, name) in ["a0", "a1", "a2"].iter().enumerate() {
            changed |= ui
                .add(
                    DragValue::new(&mut a[k])
                        .range(lo..=hi)
                        .speed(0.01)
                        .fixed_decimals(2)
                        .prefix(format!("{name} ")),
                )
                .accessible_name(format!("attenuation {name}"))
                .on_hover_text(["constant", "linear (× d)", "quadratic (× d²)"][k])
                .changed();
        }
    });
    if changed && a.iter().all(|x| *x < 1e-9) {
        a[0] = 1e-3;
    }
    changed
}

/// A spotlight's cutoff: a slider across the model's cone range (OpenGL's 0 to 90, the
/// textbook's 0 to 180) and a "180 (none)" switch; a value OpenGL refuses is marked.
fn cutoff_row(ui: &mut Ui, field: FieldPath, label: &str, tip: &str, cutoff: &mut f64, model: Model) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        let label = ui
            .add_sized([70.0, 20.0], egui::Label::new(RichText::new(label).strong()))
            .on_hover_text(tip);
        let max = ranges::cutoff_max(model);
        let mut c = if *cutoff > max { max } else { *cutoff };
        let no_cone = *cutoff == ranges::CUTOFF_NONE;
        if ui
            .add_enabled(
                !no_cone,
                egui::Slider::new(&mut c, 0.0..=max)
                    .suffix(field.unit())
                    .fixed_decimals(0),
            )
            .labelled_by(label.id)
            .changed()
        {
            *cutoff = c;
            changed = true;
        }
        let mut nc = no_cone;
        if ui
            .checkbox(&mut nc, "180 (none)")
            .on_hover_text("Cutoff 180: not a spotlight")
            .changed()
        {
            *cutoff = if nc { ranges::CUTOFF_NONE } else { 45.0f64.min(max) };
            changed = true;
        }
    });
    if model == Model::OpenGl && !ranges::cutoff_allowed(model, *cutoff) {
        ui.label(
            RichText::new(format!(
                "{}° is beyond OpenGL's 0 to 90 (or 180): {}.",
                *cutoff,
                ranges::OPENGL_REJECTS
            ))
            .small()
            .color(theme::BEYOND_OPENGL_NOTE),
        );
    }
    changed
}
