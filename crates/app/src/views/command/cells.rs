//! The editing widget of one cell: dragged up or down, stepped with the arrow keys, typed in,
//! reset to its default; a colour's three channels moving together while linked.

use egui::{Color32, CursorIcon, Label, RichText, Sense, Ui};

use lightlab_model::fields::Cell;
use lightlab_model::shading::Model;

use super::state::Edit;
use super::text::t;
use super::view::ViewAndScene;
use crate::theme;

/// One draggable cell.
pub(super) fn num(ui: &mut Ui, vs: &mut ViewAndScene<'_>, cell: Cell) {
    let scene = &*vs.scene;
    let text = cell.display(scene);
    let active = vs.view.edit.map(|e| e.cell) == Some(cell);
    // A value OpenGL would refuse, in the OpenGL model: shown as it is, in the warning colour.
    let beyond = scene.model == Model::OpenGl && cell.beyond_opengl(scene).is_some();
    // Locked in an exercise when its edit would write a locked field (a light's w its type).
    let locked = vs.view.locks.is_cell_locked(cell, scene);
    let mut rt = RichText::new(text).monospace().color(if locked {
        theme::COMMAND_LOCKED
    } else if beyond {
        theme::COMMAND_BEYOND_OPENGL
    } else {
        theme::COMMAND_NUMBER
    });
    if active {
        rt = rt.color(Color32::BLACK).background_color(theme::COMMAND_EDITED);
    } else if vs.view.hover_prev == Some(cell) {
        rt = rt.background_color(theme::COMMAND_HOVERED);
    }
    if !locked && vs.view.typing.as_ref().is_some_and(|(f, _)| *f == cell) {
        typed(ui, vs, cell);
        return;
    }
    let resp = ui
        // A stable id: the cell keeps its drag when rows appear above it (w or cutoff edits).
        .scope_builder(
            egui::UiBuilder::new().scope_id(egui::Id::unique(("lightlab-cell", cell))),
            |ui| {
                let sense = if locked {
                    Sense::hover()
                } else {
                    Sense::click_and_drag()
                };
                ui.add(Label::new(rt).selectable(false).sense(sense))
            },
        )
        .inner;
    let resp = if locked {
        resp.on_hover_text("Locked in this exercise")
    } else {
        resp.on_hover_cursor(CursorIcon::ResizeVertical)
    };
    vs.view.cell_rects.insert(cell, resp.rect);
    vs.view.cell_ids.insert(cell, resp.id);
    if resp.hovered() || resp.dragged() {
        vs.view.hover = Some(cell);
    }
    let model = vs.scene.model;
    if resp.drag_started()
        && let Some(v) = cell.get(vs.scene)
    {
        let origin = ui
            .input(|i| i.pointer.press_origin().or(i.pointer.interact_pos()))
            .map(|p| p.y)
            .unwrap_or(resp.rect.center().y);
        let linked = cell
            .rgb_group()
            .filter(|g| vs.view.linked(*g, vs.scene))
            .map(|g| g.map(|f| (f, f.get(vs.scene).unwrap_or(v))));
        vs.view.edit = Some(Edit {
            cell,
            start: v,
            origin_y: origin,
            linked,
        });
    }
    let pointer_y = ui.input(|i| i.pointer.interact_pos()).map(|p| p.y);
    if resp.dragged()
        && let Some(edit) = vs.view.edit.filter(|e| e.cell == cell)
        && let Some(y) = pointer_y
    {
        // value = start + points dragged upwards × step, as in Nate Robins' tutors.
        let spec = cell.spec(model);
        let v = spec.dragged(edit.start, (edit.origin_y - y).round() as f64);
        // Snap to the shown decimals so that 0.1 + 0.2 shows and saves as 0.3.
        let p = 10f64.powi(spec.decimals as i32 + 2);
        let snap = |x: f64| (x * p).round() / p;
        match edit.linked {
            // Every channel by the same amount: equal channels stay equal, a tint stays a tint.
            Some(group) => {
                for (f, start) in group {
                    f.set(vs.scene, snap(spec.clamp(start + (v - edit.start))));
                }
            }
            None => {
                cell.set(vs.scene, snap(v));
            }
        }
        vs.view.last = Some(cell);
    }
    if resp.drag_stopped() {
        vs.view.edit = None;
        vs.view.last = Some(cell);
    }
    if resp.double_clicked() {
        let spec = cell.spec(model);
        cell.set(vs.scene, spec.default);
        vs.view.last = Some(cell);
    }
    if resp.has_focus() && !locked {
        keys(ui, vs, cell, &resp);
    }
}

/// A focused cell (Tab moves the focus from cell to cell): ↑ / ↓ change it by one of
/// Nate's steps (the change one dragged point makes), with Shift by ten; Enter or a digit
/// starts typing it in; Delete restores its default.
fn keys(ui: &mut Ui, vs: &mut ViewAndScene<'_>, cell: Cell, resp: &egui::Response) {
    use egui::{Key, Modifiers};
    ui.painter().rect_stroke(
        resp.rect.expand(1.5),
        2.0,
        egui::Stroke::new(1.5, theme::COMMAND_EDITED),
        egui::StrokeKind::Outside,
    );
    vs.view.hover = Some(cell);
    vs.view.focused = Some(cell);
    // The arrows change the number (or step a lesson) rather than move the focus.
    let filter = egui::EventFilter {
        horizontal_arrows: true,
        vertical_arrows: true,
        ..Default::default()
    };
    ui.memory_mut(|m| m.set_focus_lock_filter(resp.id, filter));
    let (steps, enter, digit, reset) = ui.input_mut(|i| {
        let mut steps = 0.0;
        // Shift first: a key without Shift in its pattern matches with Shift held too.
        for (m, k, n) in [
            (Modifiers::SHIFT, Key::ArrowUp, 10.0),
            (Modifiers::SHIFT, Key::ArrowDown, -10.0),
            (Modifiers::NONE, Key::ArrowUp, 1.0),
            (Modifiers::NONE, Key::ArrowDown, -1.0),
        ] {
            if i.consume_key(m, k) {
                steps += n;
            }
        }
        let enter = i.consume_key(Modifiers::NONE, Key::Enter);
        let digit = i.events.iter().find_map(|e| match e {
            egui::Event::Text(t) if t.chars().all(|c| c.is_ascii_digit() || c == '.' || c == '-') => Some(t.clone()),
            _ => None,
        });
        let reset = i.consume_key(Modifiers::NONE, Key::Delete);
        (steps, enter, digit, reset)
    });
    let Some(v) = cell.get(vs.scene) else { return };
    let spec = cell.spec(vs.scene.model);
    if steps != 0.0 {
        set_linked(vs, cell, v, spec.dragged(v, steps));
    }
    if reset {
        set_linked(vs, cell, v, spec.default);
    }
    if enter {
        vs.view.typing = Some((cell, cell.display(vs.scene).trim().to_string()));
    } else if let Some(d) = digit {
        vs.view.typing = Some((cell, d));
    }
}

/// Sets `cell` (now `from`) to `to`, with the other channels of a linked colour moved by the
/// same amount, snapped to the shown decimals.
fn set_linked(vs: &mut ViewAndScene<'_>, cell: Cell, from: f64, to: f64) {
    let spec = cell.spec(vs.scene.model);
    let p = 10f64.powi(spec.decimals as i32 + 2);
    let snap = |x: f64| (x * p).round() / p;
    match cell.rgb_group().filter(|g| vs.view.linked(*g, vs.scene)) {
        Some(group) => {
            for f in group {
                if let Some(start) = f.get(vs.scene) {
                    f.set(vs.scene, snap(spec.clamp(start + (to - from))));
                }
            }
        }
        None => {
            cell.set(vs.scene, snap(to));
        }
    }
    vs.view.last = Some(cell);
}

/// The cell being typed in: a text field in its place. Enter sets it (clamped to its range),
/// Esc or a click elsewhere leaves it as it was; the focus goes back to the cell.
fn typed(ui: &mut Ui, vs: &mut ViewAndScene<'_>, cell: Cell) {
    let Some((_, text)) = vs.view.typing.as_mut() else {
        return;
    };
    let id = egui::Id::unique(("lightlab-cell-typing", cell));
    let width = (text.len().max(4) as f32 + 1.0) * 9.0;
    let resp = ui.add(
        egui::TextEdit::singleline(text)
            .id(id)
            .font(egui::TextStyle::Monospace)
            .desired_width(width),
    );
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::TextInput, true, "Type the cell's value, then Enter"));
    vs.view.cell_rects.insert(cell, resp.rect);
    vs.view.hover = Some(cell);
    if !resp.has_focus() && !resp.lost_focus() {
        resp.request_focus();
    }
    if resp.lost_focus() {
        let enter = ui.input(|i| i.key_pressed(egui::Key::Enter));
        let text = vs.view.typing.take().map(|(_, t)| t).unwrap_or_default();
        if enter
            && let Ok(v) = text.trim().parse::<f64>()
            && v.is_finite()
            && let Some(from) = cell.get(vs.scene)
        {
            let spec = cell.spec(vs.scene.model);
            set_linked(vs, cell, from, spec.clamp(v));
        }
        if let Some(cell) = vs.view.cell_ids.get(&cell).copied() {
            ui.memory_mut(|m| m.request_focus(cell));
        }
    }
}

/// A vector or colour as `( x, y, z )`, each a cell, a colour with its link switch.
pub(super) fn vec3(ui: &mut Ui, vs: &mut ViewAndScene<'_>, f: impl Fn(usize) -> Cell) {
    t(ui, "( ", theme::COMMAND_CODE);
    for i in 0..3 {
        num(ui, vs, f(i));
        if i < 2 {
            t(ui, ", ", theme::COMMAND_CODE);
        }
    }
    t(ui, " )", theme::COMMAND_CODE);
    if f(0).rgb_group().is_some() {
        link(ui, vs, f(0));
    }
}

/// The link switch of the colour whose red channel is `red`: "⇔ linked" moves its three
/// channels together, "≠" one at a time. A click switches it.
pub(super) fn link(ui: &mut Ui, vs: &mut ViewAndScene<'_>, red: Cell) {
    let Some(group) = red.rgb_group() else { return };
    let on = vs.view.linked(group, vs.scene);
    let text = RichText::new(if on { "  =rgb" } else { "  ≠rgb" })
        .monospace()
        .color(if on {
            theme::COMMAND_COMMENT
        } else {
            theme::COMMAND_UNLINKED
        });
    let resp = ui
        .add(Label::new(text).selectable(false).sense(Sense::click()))
        .on_hover_text(if on {
            "Linked: dragging one channel moves all three. Click to edit the channels one at a time."
        } else {
            "Unlinked: each channel on its own. Click to link them (a drag then moves all three by the same amount)."
        });
    vs.view.link_rects.insert(red, resp.rect);
    if resp.clicked() {
        vs.view.links.insert(red, !on);
    }
}
