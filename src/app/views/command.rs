//! The command view: the current settings as OpenGL 1.x code (OpenGL model) or as the
//! lecture's equation with its numbers (textbook model). Every number can be pressed and
//! dragged up or down to change it (Nate Robins' click-and-drag cells); double-click restores
//! its default. The number under edit is highlighted and explained on the bottom line.

use egui::{Color32, CursorIcon, Label, RichText, Sense, Ui};

use std::collections::HashMap;

use crate::fields::Field;
use crate::gl_code::{self, Style, Tok};
use crate::scene::Scene;
use crate::shading::{LightKind, Model};

/// A drag in progress on one number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edit {
    /// The number being dragged.
    pub field: Field,
    /// Its value when the drag started.
    pub start: f64,
    /// Height of the pointer when the button went down (the drag is measured from it).
    pub origin_y: f32,
    /// The channels that move with it (a linked colour: its three channels and their values
    /// when the drag started), each by the same amount.
    pub linked: Option<[(Field, f64); 3]>,
}

/// The command view's own state: the drag in progress, the number under the pointer and the
/// one edited last, and where each number was drawn.
#[derive(Default)]
pub struct CommandView {
    /// The number being dragged.
    pub edit: Option<Edit>,
    /// The number under the pointer this frame.
    pub hover: Option<Field>,
    /// The number under the pointer last frame (drawn highlighted).
    pub hover_prev: Option<Field>,
    /// The number edited last (its explanation stays on the bottom line).
    pub last: Option<Field>,
    /// Where each number was drawn this frame (tests press and drag them).
    pub cell_rects: HashMap<Field, egui::Rect>,
    /// Whether the view is switched on but left out this frame for lack of room.
    pub hidden: bool,
    /// While hidden: what says so, with the remedies that would bring it back.
    pub hidden_hint: Option<String>,
    /// Where the view was drawn this frame (`None` when it was not).
    pub rect: Option<egui::Rect>,
    /// Colours linked or unlinked by hand, by their red channel's field; the others are linked
    /// while their three channels are equal.
    pub links: HashMap<Field, bool>,
    /// Where each colour's link switch was drawn this frame, by its red channel's field.
    pub link_rects: HashMap<Field, egui::Rect>,
    /// The fields an open exercise lets change (the shell sets it each frame): the others'
    /// numbers are dimmed and cannot be dragged.
    pub locks: crate::app::locks::Locks,
    /// The number being typed in (Enter on a focused number): the field and the text so far.
    pub typing: Option<(Field, String)>,
    /// The number with the keyboard focus this frame.
    pub focused: Option<Field>,
    /// Each number's widget id (the focus goes back to it after typing).
    cell_ids: HashMap<Field, egui::Id>,
    /// The scene's name as the title bar shows it (the shell sets it each frame): named in the
    /// listing that "Copy as C" puts on the clipboard.
    pub scene_name: String,
    /// Whether the listing was copied and nothing has been pointed at since (the bottom line
    /// says so).
    pub copied: bool,
}

impl CommandView {
    /// What "Copy as C" puts on the clipboard: the listing as a C function, exactly what
    /// `lightlab code FILE` prints for the scene's file. A scene opened from a file or a
    /// shipped scene is named by its file, `NAME.toml`; the built-in default scene by its name.
    pub fn c_listing(&self, scene: &Scene) -> String {
        let name = if self.scene_name == crate::app::state::DEFAULT_SCENE_NAME {
            self.scene_name.clone()
        } else {
            format!("{}.toml", self.scene_name)
        };
        gl_code::to_c(scene, &name)
    }

    /// Whether the colour of `group` moves as one: as switched by hand, else while its three
    /// channels are equal.
    pub fn linked(&self, group: [Field; 3], scene: &Scene) -> bool {
        self.links.get(&group[0]).copied().unwrap_or_else(|| {
            let v = group.map(|f| f.get(scene));
            v[0] == v[1] && v[1] == v[2]
        })
    }
}

/// The view and the scene it edits, while it draws.
struct Cx<'a> {
    view: &'a mut CommandView,
    scene: &'a mut Scene,
}

const CODE: Color32 = Color32::from_rgb(170, 178, 190);
const KEYWORD: Color32 = Color32::from_rgb(120, 170, 255);
const COMMENT: Color32 = Color32::from_rgb(110, 140, 110);
const NUMBER: Color32 = Color32::from_rgb(255, 200, 90);
const HIGHLIGHT: Color32 = Color32::from_rgb(255, 200, 90);
/// A number OpenGL would refuse (see [`crate::scene::ranges::beyond_opengl`]).
const BEYOND: Color32 = Color32::from_rgb(255, 110, 110);

/// A field of a vector or colour, by channel.
type Channel = fn(usize) -> Field;

fn t(ui: &mut Ui, s: &str, c: Color32) {
    ui.add(
        Label::new(RichText::new(s).monospace().color(c))
            .selectable(false)
            .wrap_mode(egui::TextWrapMode::Extend),
    );
}

/// One draggable number.
fn num(ui: &mut Ui, app: &mut Cx<'_>, field: Field) {
    let scene = &*app.scene;
    let text = field.display(scene);
    let active = app.view.edit.map(|e| e.field) == Some(field);
    // A value OpenGL would refuse, in the OpenGL model: shown as it is, in the warning colour.
    let beyond = scene.model == Model::OpenGl && field.beyond_opengl(scene).is_some();
    // Locked in an exercise when a nudge or a whole step either way (a switch, a light's w)
    // would change a locked field.
    let locked = app.view.locks.any()
        && field.get(scene).is_some_and(|v| {
            let d = 1e-3 * (1.0 + v.abs());
            [v + d, v - d, v + 1.0, v - 1.0]
                .into_iter()
                .any(|x| !app.view.locks.allows_edit(scene, |s| _ = field.set(s, x)))
        });
    let mut rt = RichText::new(text).monospace().color(if locked {
        Color32::from_gray(120)
    } else if beyond {
        BEYOND
    } else {
        NUMBER
    });
    if active {
        rt = rt.color(Color32::BLACK).background_color(HIGHLIGHT);
    } else if app.view.hover_prev == Some(field) {
        rt = rt.background_color(Color32::from_rgb(70, 60, 30));
    }
    if !locked && app.view.typing.as_ref().is_some_and(|(f, _)| *f == field) {
        typed(ui, app, field);
        return;
    }
    let resp = ui
        // A stable id: the cell keeps its drag when rows appear above it (w or cutoff edits).
        .scope_builder(
            egui::UiBuilder::new().scope_id(egui::Id::unique(("lightlab-cell", field))),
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
    app.view.cell_rects.insert(field, resp.rect);
    app.view.cell_ids.insert(field, resp.id);
    if resp.hovered() || resp.dragged() {
        app.view.hover = Some(field);
    }
    let model = app.scene.model;
    if resp.drag_started()
        && let Some(v) = field.get(app.scene)
    {
        let origin = ui
            .input(|i| i.pointer.press_origin().or(i.pointer.interact_pos()))
            .map(|p| p.y)
            .unwrap_or(resp.rect.center().y);
        let linked = field
            .rgb_group()
            .filter(|g| app.view.linked(*g, app.scene))
            .map(|g| g.map(|f| (f, f.get(app.scene).unwrap_or(v))));
        app.view.edit = Some(Edit {
            field,
            start: v,
            origin_y: origin,
            linked,
        });
    }
    let pointer_y = ui.input(|i| i.pointer.interact_pos()).map(|p| p.y);
    if resp.dragged()
        && let Some(edit) = app.view.edit.filter(|e| e.field == field)
        && let Some(y) = pointer_y
    {
        // value = start + points dragged upwards × step, as in Nate Robins' tutors.
        let spec = field.spec(model);
        let v = spec.dragged(edit.start, (edit.origin_y - y).round() as f64);
        // Snap to the shown decimals so that 0.1 + 0.2 shows and saves as 0.3.
        let p = 10f64.powi(spec.decimals as i32 + 2);
        let snap = |x: f64| (x * p).round() / p;
        match edit.linked {
            // Every channel by the same amount: equal channels stay equal, a tint stays a tint.
            Some(group) => {
                for (f, start) in group {
                    f.set(app.scene, snap(spec.clamp(start + (v - edit.start))));
                }
            }
            None => {
                field.set(app.scene, snap(v));
            }
        }
        app.view.last = Some(field);
    }
    if resp.drag_stopped() {
        app.view.edit = None;
        app.view.last = Some(field);
    }
    if resp.double_clicked() {
        let spec = field.spec(model);
        field.set(app.scene, spec.default);
        app.view.last = Some(field);
    }
    if resp.has_focus() && !locked {
        keys(ui, app, field, &resp);
    }
}

/// A focused number (Tab moves the focus from number to number): ↑ / ↓ change it by one of
/// Nate's steps (the change one dragged point makes), with Shift by ten; Enter or a digit
/// starts typing it in; Delete restores its default.
fn keys(ui: &mut Ui, app: &mut Cx<'_>, field: Field, resp: &egui::Response) {
    use egui::{Key, Modifiers};
    ui.painter().rect_stroke(
        resp.rect.expand(1.5),
        2.0,
        egui::Stroke::new(1.5, HIGHLIGHT),
        egui::StrokeKind::Outside,
    );
    app.view.hover = Some(field);
    app.view.focused = Some(field);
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
    let Some(v) = field.get(app.scene) else { return };
    let spec = field.spec(app.scene.model);
    if steps != 0.0 {
        set_linked(app, field, v, spec.dragged(v, steps));
    }
    if reset {
        set_linked(app, field, v, spec.default);
    }
    if enter {
        app.view.typing = Some((field, field.display(app.scene).trim().to_string()));
    } else if let Some(d) = digit {
        app.view.typing = Some((field, d));
    }
}

/// Sets `field` (now `from`) to `to`, with the other channels of a linked colour moved by the
/// same amount, snapped to the shown decimals.
fn set_linked(app: &mut Cx<'_>, field: Field, from: f64, to: f64) {
    let spec = field.spec(app.scene.model);
    let p = 10f64.powi(spec.decimals as i32 + 2);
    let snap = |x: f64| (x * p).round() / p;
    match field.rgb_group().filter(|g| app.view.linked(*g, app.scene)) {
        Some(group) => {
            for f in group {
                if let Some(start) = f.get(app.scene) {
                    f.set(app.scene, snap(spec.clamp(start + (to - from))));
                }
            }
        }
        None => {
            field.set(app.scene, snap(to));
        }
    }
    app.view.last = Some(field);
}

/// The number being typed in: a text field in its place. Enter sets it (clamped to its range),
/// Esc or a click elsewhere leaves it as it was; the focus goes back to the number.
fn typed(ui: &mut Ui, app: &mut Cx<'_>, field: Field) {
    let Some((_, text)) = app.view.typing.as_mut() else {
        return;
    };
    let id = egui::Id::unique(("lightlab-cell-typing", field));
    let width = (text.len().max(4) as f32 + 1.0) * 9.0;
    let resp = ui.add(
        egui::TextEdit::singleline(text)
            .id(id)
            .font(egui::TextStyle::Monospace)
            .desired_width(width),
    );
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::TextInput, true, "Type the number, then Enter"));
    app.view.cell_rects.insert(field, resp.rect);
    app.view.hover = Some(field);
    if !resp.has_focus() && !resp.lost_focus() {
        resp.request_focus();
    }
    if resp.lost_focus() {
        let enter = ui.input(|i| i.key_pressed(egui::Key::Enter));
        let text = app.view.typing.take().map(|(_, t)| t).unwrap_or_default();
        if enter
            && let Ok(v) = text.trim().parse::<f64>()
            && v.is_finite()
            && let Some(from) = field.get(app.scene)
        {
            let spec = field.spec(app.scene.model);
            set_linked(app, field, from, spec.clamp(v));
        }
        if let Some(cell) = app.view.cell_ids.get(&field).copied() {
            ui.memory_mut(|m| m.request_focus(cell));
        }
    }
}

fn vec3(ui: &mut Ui, app: &mut Cx<'_>, f: impl Fn(usize) -> Field) {
    t(ui, "( ", CODE);
    for i in 0..3 {
        num(ui, app, f(i));
        if i < 2 {
            t(ui, ", ", CODE);
        }
    }
    t(ui, " )", CODE);
    if f(0).rgb_group().is_some() {
        link(ui, app, f(0));
    }
}

fn row(ui: &mut Ui, add: impl FnOnce(&mut Ui)) {
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 0.0;
        add(ui);
    });
}

/// The OpenGL listing of [`crate::gl_code`], its numbers draggable.
fn gl_code(ui: &mut Ui, app: &mut Cx<'_>) {
    for line in gl_code::lines(app.scene) {
        if line.is_empty() {
            ui.add_space(6.0);
            continue;
        }
        row(ui, |ui| {
            for tok in line {
                match tok {
                    Tok::Text(s, style) => t(ui, &s, style_color(style)),
                    Tok::Num(f) => num(ui, app, f),
                    Tok::Alpha => t(ui, "1.00", Color32::from_gray(110)),
                    Tok::Link(f) => link(ui, app, f),
                }
            }
        });
    }
}

/// The "Copy as C" button (and Ctrl+Shift+C while the view is shown): the listing as a C
/// function on the clipboard.
fn copy_as_c(ui: &mut Ui, app: &mut Cx<'_>) {
    let shortcut = egui::KeyboardShortcut::new(egui::Modifiers::COMMAND | egui::Modifiers::SHIFT, egui::Key::C);
    let pressed = !ui.ctx().egui_wants_keyboard_input() && ui.input_mut(|i| i.consume_shortcut(&shortcut));
    let clicked = ui
        .small_button("Copy as C")
        .on_hover_text(format!(
            "Copy this listing to the clipboard as a C function, what lightlab code prints ({})",
            ui.ctx().format_shortcut(&shortcut)
        ))
        .clicked();
    if clicked || pressed {
        ui.ctx().copy_text(app.view.c_listing(app.scene));
        app.view.copied = true;
    }
}

/// The link switch of the colour whose red channel is `red`: "⇔ linked" moves its three
/// channels together, "≠" one at a time. A click switches it.
fn link(ui: &mut Ui, app: &mut Cx<'_>, red: Field) {
    let Some(group) = red.rgb_group() else { return };
    let on = app.view.linked(group, app.scene);
    let text = RichText::new(if on { "  =rgb" } else { "  ≠rgb" })
        .monospace()
        .color(if on { COMMENT } else { Color32::from_gray(110) });
    let resp = ui
        .add(Label::new(text).selectable(false).sense(Sense::click()))
        .on_hover_text(if on {
            "Linked: dragging one channel moves all three. Click to edit the channels one at a time."
        } else {
            "Unlinked: each channel on its own. Click to link them (a drag then moves all three by the same amount)."
        });
    app.view.link_rects.insert(red, resp.rect);
    if resp.clicked() {
        app.view.links.insert(red, !on);
    }
}

fn style_color(style: Style) -> Color32 {
    match style {
        Style::Code => CODE,
        Style::Keyword => KEYWORD,
        Style::Comment => COMMENT,
        Style::Dim => Color32::from_gray(100),
    }
}

fn textbook(ui: &mut Ui, app: &mut Cx<'_>) {
    row(ui, |ui| t(ui, "I = ke + ka·Ia", KEYWORD));
    row(ui, |ui| {
        t(ui, "    + Σ f_rad·f_ang·( kd·Il·(N·L) + ks·Il·(V·R)^ns )", KEYWORD)
    });
    row(ui, |ui| t(ui, "R = 2(N·L)N − L       f_ang = cos^al φ", COMMENT));
    row(ui, |ui| t(ui, "f_rad = 1/(a0 + a1·d + a2·d²)", COMMENT));
    ui.add_space(6.0);
    let mats: [(&str, &str, Channel); 4] = [
        ("ka", "ambient reflectance", Field::MatAmbient),
        ("kd", "diffuse reflectance", Field::MatDiffuse),
        ("ks", "specular reflectance", Field::MatSpecular),
        ("ke", "emission", Field::MatEmission),
    ];
    for (sym, what, f) in mats {
        row(ui, |ui| {
            t(ui, &format!("{sym} = "), CODE);
            vec3(ui, app, f);
            t(ui, &format!("   {what}"), COMMENT);
        });
    }
    row(ui, |ui| {
        t(ui, "ns = ", CODE);
        num(ui, app, Field::Shininess);
        t(ui, "   Phong exponent", COMMENT);
    });
    row(ui, |ui| {
        t(ui, "Ia = ", CODE);
        vec3(ui, app, Field::ModelAmbient);
        t(ui, "   ambient intensity", COMMENT);
    });
    ui.add_space(6.0);
    for l in 0..app.scene.lights.len() {
        let Some(light) = app.scene.lights.get(l).copied() else {
            break;
        };
        let dim = if light.enabled { CODE } else { Color32::from_gray(100) };
        let state = if light.enabled { "" } else { "  (off)" };
        let fixed = match light.space {
            crate::shading::LightSpace::World => "",
            crate::shading::LightSpace::Eye => ", fixed to the eye (eye coordinates)",
        };
        row(ui, |ui| {
            t(ui, &format!("light {l}: {}{fixed}{state}", light.kind.name()), KEYWORD)
        });
        row(ui, |ui| {
            let what = if light.kind.position().is_some() {
                "  position = "
            } else {
                "  shines from "
            };
            t(ui, what, dim);
            vec3(ui, app, |i| Field::LightPos(l, i));
            t(ui, "   w = ", COMMENT);
            num(ui, app, Field::LightPos(l, 3));
        });
        if light.diffuse == light.specular {
            row(ui, |ui| {
                t(ui, "  Il = ", dim);
                vec3(ui, app, |i| Field::LightColor(l, i));
            });
        } else {
            row(ui, |ui| {
                t(ui, "  Il (diffuse)  = ", dim);
                vec3(ui, app, |i| Field::LightDiffuse(l, i));
            });
            row(ui, |ui| {
                t(ui, "  Il (specular) = ", dim);
                vec3(ui, app, |i| Field::LightSpecular(l, i));
            });
        }
        if light.kind.position().is_some() {
            row(ui, |ui| {
                t(ui, "  f_rad = 1/( ", dim);
                num(ui, app, Field::Atten(l, 0));
                t(ui, " + ", dim);
                num(ui, app, Field::Atten(l, 1));
                t(ui, "·d + ", dim);
                num(ui, app, Field::Atten(l, 2));
                t(ui, "·d² )", dim);
            });
            if let LightKind::Spot { .. } = light.kind {
                row(ui, |ui| {
                    t(ui, "  axis = ", dim);
                    vec3(ui, app, |i| Field::SpotDir(l, i));
                });
                row(ui, |ui| {
                    t(ui, "  f_ang = cos^", dim);
                    num(ui, app, Field::SpotExponent(l));
                    t(ui, " φ   for φ <= θl = ", dim);
                    num(ui, app, Field::SpotCutoff(l));
                    t(ui, "°", dim);
                });
            } else {
                row(ui, |ui| {
                    t(ui, "  f_ang = 1   (θl = ", dim);
                    num(ui, app, Field::SpotCutoff(l));
                    t(ui, "°: not a spotlight)", dim);
                });
            }
        } else {
            row(ui, |ui| t(ui, "  f_rad = f_ang = 1   (infinitely far)", dim));
        }
        ui.add_space(4.0);
    }
    row(ui, |ui| {
        t(ui, "local viewer = ", CODE);
        num(ui, app, Field::LocalViewer);
        t(
            ui,
            if app.scene.camera.local_viewer {
                "   V = normalize(eye − P)"
            } else {
                "   V = normalize(eye − target) everywhere"
            },
            COMMENT,
        );
    });
    row(ui, |ui| {
        t(ui, "two-sided    = ", CODE);
        num(ui, app, Field::TwoSided);
    });
    row(ui, |ui| {
        t(ui, "eye    = ", CODE);
        vec3(ui, app, Field::Eye);
    });
    row(ui, |ui| {
        t(ui, "target = ", CODE);
        vec3(ui, app, Field::Target);
    });
    row(ui, |ui| {
        t(ui, "fov = ", CODE);
        num(ui, app, Field::Fov);
        t(ui, "°", CODE);
    });
}

impl CommandView {
    /// Draws the view of `scene` into `rect`: its numbers can be dragged to change it.
    pub fn show(&mut self, ui: &mut Ui, rect: egui::Rect, scene: &mut Scene) {
        self.cell_rects.clear();
        self.link_rects.clear();
        self.rect = Some(rect);
        self.focused = None;
        show(ui, &mut Cx { view: self, scene }, rect);
    }
}

fn show(ui: &mut Ui, app: &mut Cx<'_>, rect: egui::Rect) {
    // On the window's own background, outlined (a fill of its own costs a software rasteriser
    // ~13 ms a frame at 1280×800).
    ui.painter().rect_stroke(
        rect,
        0.0,
        ui.visuals().widgets.noninteractive.bg_stroke,
        egui::StrokeKind::Inside,
    );
    app.view.hover_prev = app.view.hover.take();
    // Room for the explanation: more while it says what OpenGL does with a refused value.
    let refused =
        |f: Option<Field>| f.is_some_and(|f| app.scene.model == Model::OpenGl && f.beyond_opengl(app.scene).is_some());
    let explain_h = if refused(app.view.edit.map(|e| e.field).or(app.view.hover_prev).or(app.view.last)) {
        84.0
    } else {
        46.0
    };
    let code_rect = egui::Rect::from_min_max(
        rect.min + egui::vec2(8.0, 4.0),
        egui::pos2(rect.max.x - 4.0, rect.max.y - explain_h),
    );
    let mut code_ui = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(code_rect)
            .layout(egui::Layout::top_down(egui::Align::Min)),
    );
    code_ui.set_clip_rect(code_rect);
    code_ui.spacing_mut().item_spacing.y = 1.0;
    egui::ScrollArea::both()
        .id_salt("command-scroll")
        .auto_shrink([false, false])
        .show(&mut code_ui, |ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new("COMMAND").size(13.0).color(Color32::from_gray(150)));
                copy_as_c(ui, app);
            });
            match app.scene.model {
                Model::OpenGl => gl_code(ui, app),
                Model::Textbook => textbook(ui, app),
            }
        });
    let shown = app.view.edit.map(|e| e.field).or(app.view.hover).or(app.view.last);
    if app.view.edit.is_some() || app.view.hover.is_some() {
        app.view.copied = false;
    }
    let text = match shown {
        _ if app.view.copied => "Copied as C: the listing is on the clipboard, as lightlab code prints it.".into(),
        Some(f) if app.scene.model == Model::OpenGl && f.beyond_opengl(app.scene).is_some() => {
            let b = f.beyond_opengl(app.scene).map(|b| b.describe()).unwrap_or_default();
            format!("{b}: {}.", crate::scene::ranges::OPENGL_REJECTS)
        }
        Some(f) => f.explain(app.scene.model),
        None => "Press a number and drag up or down to change it; double-click it for its default.".into(),
    };
    let bar = egui::Rect::from_min_max(egui::pos2(rect.min.x, rect.max.y - explain_h), rect.max);
    ui.painter().rect_filled(bar, 0.0, Color32::from_rgb(34, 37, 46));
    let mut bar_ui = ui.new_child(egui::UiBuilder::new().max_rect(bar.shrink2(egui::vec2(8.0, 4.0))));
    bar_ui.add(Label::new(RichText::new(text).color(Color32::from_rgb(235, 225, 190))).wrap());
}
