//! The command view: the current settings as OpenGL 1.x code (OpenGL model) or as the
//! lecture's equation with its numbers (textbook model). Every number is a cell
//! ([`lightlab_model::fields::Cell`]): it can be pressed and dragged up or down to change it, as in Nate
//! Robins' tutors; double-click restores its default. The cell under edit is highlighted and
//! explained on the bottom line.

use egui::{Color32, CursorIcon, Label, RichText, Sense, Ui};

use std::collections::HashMap;

use lightlab_model::fields::Cell;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{LightKind, Model};
use lightlab_teach::gl_code::{self, Piece, Style};

/// A drag in progress on one cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edit {
    /// The cell being dragged.
    pub cell: Cell,
    /// Its value when the drag started.
    pub start: f64,
    /// Height of the pointer when the button went down (the drag is measured from it).
    pub origin_y: f32,
    /// The channels that move with it (a linked colour: its three channels and their values
    /// when the drag started), each by the same amount.
    pub linked: Option<[(Cell, f64); 3]>,
}

/// The command view's own state: the drag in progress, the cell under the pointer and the
/// one edited last, and where each cell was drawn.
#[derive(Default)]
pub struct CommandView {
    /// The cell being dragged.
    pub edit: Option<Edit>,
    /// The cell under the pointer this frame.
    pub hover: Option<Cell>,
    /// The cell under the pointer last frame (drawn highlighted).
    pub hover_prev: Option<Cell>,
    /// The cell edited last (its explanation stays on the bottom line).
    pub last: Option<Cell>,
    /// Where each cell was drawn this frame (tests press and drag them).
    pub cell_rects: HashMap<Cell, egui::Rect>,
    /// Whether the view is switched on but left out this frame for lack of room.
    pub hidden: bool,
    /// While hidden: what says so, with the remedies that would bring it back.
    pub hidden_hint: Option<String>,
    /// Where the view was drawn this frame (`None` when it was not).
    pub rect: Option<egui::Rect>,
    /// Colours linked or unlinked by hand, by their red channel's cell; the others are linked
    /// while their three channels are equal.
    pub links: HashMap<Cell, bool>,
    /// Where each colour's link switch was drawn this frame, by its red channel's cell.
    pub link_rects: HashMap<Cell, egui::Rect>,
    /// The fields an open exercise lets change (the shell sets it each frame): the others'
    /// cells are dimmed and cannot be dragged.
    pub locks: crate::locks::Locks,
    /// The cell being typed in (Enter on a focused cell): the cell and the text so far.
    pub typing: Option<(Cell, String)>,
    /// The cell with the keyboard focus this frame.
    pub focused: Option<Cell>,
    /// Each cell's widget id (the focus goes back to it after typing).
    cell_ids: HashMap<Cell, egui::Id>,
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
        let name = if self.scene_name == crate::state::DEFAULT_SCENE_NAME {
            self.scene_name.clone()
        } else {
            format!("{}.toml", self.scene_name)
        };
        gl_code::to_c(scene, &name)
    }

    /// Whether the colour of `group` moves as one: as switched by hand, else while its three
    /// channels are equal.
    pub fn linked(&self, group: [Cell; 3], scene: &Scene) -> bool {
        self.links.get(&group[0]).copied().unwrap_or_else(|| {
            let v = group.map(|f| f.get(scene));
            v[0] == v[1] && v[1] == v[2]
        })
    }
}

/// The view and the scene it edits, while it draws.
struct ViewAndScene<'a> {
    view: &'a mut CommandView,
    scene: &'a mut Scene,
}

const CODE: Color32 = Color32::from_rgb(170, 178, 190);
const KEYWORD: Color32 = Color32::from_rgb(120, 170, 255);
const COMMENT: Color32 = Color32::from_rgb(110, 140, 110);
const NUMBER: Color32 = Color32::from_rgb(255, 200, 90);
const HIGHLIGHT: Color32 = Color32::from_rgb(255, 200, 90);
/// A number OpenGL would refuse (see [`lightlab_model::scene::ranges::beyond_opengl`]).
const BEYOND: Color32 = Color32::from_rgb(255, 110, 110);

/// A cell of a vector or colour, by channel.
type Channel = fn(usize) -> Cell;

fn t(ui: &mut Ui, s: &str, c: Color32) {
    ui.add(
        Label::new(RichText::new(s).monospace().color(c))
            .selectable(false)
            .wrap_mode(egui::TextWrapMode::Extend),
    );
}

/// One draggable cell.
fn num(ui: &mut Ui, vs: &mut ViewAndScene<'_>, cell: Cell) {
    let scene = &*vs.scene;
    let text = cell.display(scene);
    let active = vs.view.edit.map(|e| e.cell) == Some(cell);
    // A value OpenGL would refuse, in the OpenGL model: shown as it is, in the warning colour.
    let beyond = scene.model == Model::OpenGl && cell.beyond_opengl(scene).is_some();
    // Locked in an exercise when its edit would write a locked field (a light's w its type).
    let locked = vs.view.locks.is_cell_locked(cell, scene);
    let mut rt = RichText::new(text).monospace().color(if locked {
        Color32::from_gray(120)
    } else if beyond {
        BEYOND
    } else {
        NUMBER
    });
    if active {
        rt = rt.color(Color32::BLACK).background_color(HIGHLIGHT);
    } else if vs.view.hover_prev == Some(cell) {
        rt = rt.background_color(Color32::from_rgb(70, 60, 30));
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
        egui::Stroke::new(1.5, HIGHLIGHT),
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

fn vec3(ui: &mut Ui, vs: &mut ViewAndScene<'_>, f: impl Fn(usize) -> Cell) {
    t(ui, "( ", CODE);
    for i in 0..3 {
        num(ui, vs, f(i));
        if i < 2 {
            t(ui, ", ", CODE);
        }
    }
    t(ui, " )", CODE);
    if f(0).rgb_group().is_some() {
        link(ui, vs, f(0));
    }
}

fn row(ui: &mut Ui, add: impl FnOnce(&mut Ui)) {
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 0.0;
        add(ui);
    });
}

/// The OpenGL listing of [`lightlab_teach::gl_code`], its numbers draggable.
fn gl_code(ui: &mut Ui, vs: &mut ViewAndScene<'_>) {
    for line in gl_code::lines(vs.scene) {
        if line.is_empty() {
            ui.add_space(6.0);
            continue;
        }
        row(ui, |ui| {
            for tok in line {
                match tok {
                    Piece::Text(s, style) => t(ui, &s, style_color(style)),
                    Piece::Cell(f) => num(ui, vs, f),
                    Piece::Alpha => t(ui, "1.00", Color32::from_gray(110)),
                    Piece::Link(f) => link(ui, vs, f),
                }
            }
        });
    }
}

/// The "Copy as C" button (and Ctrl+Shift+C while the view is shown): the listing as a C
/// function on the clipboard.
fn copy_as_c(ui: &mut Ui, vs: &mut ViewAndScene<'_>) {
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
        ui.ctx().copy_text(vs.view.c_listing(vs.scene));
        vs.view.copied = true;
    }
}

/// The link switch of the colour whose red channel is `red`: "⇔ linked" moves its three
/// channels together, "≠" one at a time. A click switches it.
fn link(ui: &mut Ui, vs: &mut ViewAndScene<'_>, red: Cell) {
    let Some(group) = red.rgb_group() else { return };
    let on = vs.view.linked(group, vs.scene);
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
    vs.view.link_rects.insert(red, resp.rect);
    if resp.clicked() {
        vs.view.links.insert(red, !on);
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

fn textbook(ui: &mut Ui, vs: &mut ViewAndScene<'_>) {
    row(ui, |ui| t(ui, "I = ke + ka·Ia", KEYWORD));
    row(ui, |ui| {
        t(ui, "    + Σ f_rad·f_ang·( kd·Il·(N·L) + ks·Il·(V·R)^ns )", KEYWORD)
    });
    row(ui, |ui| t(ui, "R = 2(N·L)N − L       f_ang = cos^al φ", COMMENT));
    row(ui, |ui| t(ui, "f_rad = 1/(a0 + a1·d + a2·d²)", COMMENT));
    ui.add_space(6.0);
    let mats: [(&str, &str, Channel); 4] = [
        ("ka", "ambient reflectance", Cell::MatAmbient),
        ("kd", "diffuse reflectance", Cell::MatDiffuse),
        ("ks", "specular reflectance", Cell::MatSpecular),
        ("ke", "emission", Cell::MatEmission),
    ];
    for (sym, what, f) in mats {
        row(ui, |ui| {
            t(ui, &format!("{sym} = "), CODE);
            vec3(ui, vs, f);
            t(ui, &format!("   {what}"), COMMENT);
        });
    }
    row(ui, |ui| {
        t(ui, "ns = ", CODE);
        num(ui, vs, Cell::Shininess);
        t(ui, "   Phong exponent", COMMENT);
    });
    row(ui, |ui| {
        t(ui, "Ia = ", CODE);
        vec3(ui, vs, Cell::ModelAmbient);
        t(ui, "   ambient intensity", COMMENT);
    });
    ui.add_space(6.0);
    for l in 0..vs.scene.lights.len() {
        let Some(light) = vs.scene.lights.get(l).copied() else {
            break;
        };
        let dim = if light.enabled { CODE } else { Color32::from_gray(100) };
        let state = if light.enabled { "" } else { "  (off)" };
        let fixed = match light.space {
            lightlab_model::shading::LightSpace::World => "",
            lightlab_model::shading::LightSpace::Eye => ", fixed to the eye (eye coordinates)",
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
            vec3(ui, vs, |i| Cell::LightPos(l, i));
            t(ui, "   w = ", COMMENT);
            num(ui, vs, Cell::LightPos(l, 3));
        });
        if light.diffuse == light.specular {
            row(ui, |ui| {
                t(ui, "  Il = ", dim);
                vec3(ui, vs, |i| Cell::LightColor(l, i));
            });
        } else {
            row(ui, |ui| {
                t(ui, "  Il (diffuse)  = ", dim);
                vec3(ui, vs, |i| Cell::LightDiffuse(l, i));
            });
            row(ui, |ui| {
                t(ui, "  Il (specular) = ", dim);
                vec3(ui, vs, |i| Cell::LightSpecular(l, i));
            });
        }
        if light.kind.position().is_some() {
            row(ui, |ui| {
                t(ui, "  f_rad = 1/( ", dim);
                num(ui, vs, Cell::Atten(l, 0));
                t(ui, " + ", dim);
                num(ui, vs, Cell::Atten(l, 1));
                t(ui, "·d + ", dim);
                num(ui, vs, Cell::Atten(l, 2));
                t(ui, "·d² )", dim);
            });
            if let LightKind::Spot { .. } = light.kind {
                row(ui, |ui| {
                    t(ui, "  axis = ", dim);
                    vec3(ui, vs, |i| Cell::SpotDir(l, i));
                });
                row(ui, |ui| {
                    t(ui, "  f_ang = cos^", dim);
                    num(ui, vs, Cell::SpotExponent(l));
                    t(ui, " φ   for φ <= θl = ", dim);
                    num(ui, vs, Cell::SpotCutoff(l));
                    t(ui, "°", dim);
                });
            } else {
                row(ui, |ui| {
                    t(ui, "  f_ang = 1   (θl = ", dim);
                    num(ui, vs, Cell::SpotCutoff(l));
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
        num(ui, vs, Cell::LocalViewer);
        t(
            ui,
            if vs.scene.camera.local_viewer {
                "   V = normalize(eye − P)"
            } else {
                "   V = normalize(eye − target) everywhere"
            },
            COMMENT,
        );
    });
    row(ui, |ui| {
        t(ui, "two-sided    = ", CODE);
        num(ui, vs, Cell::TwoSided);
    });
    row(ui, |ui| {
        t(ui, "eye    = ", CODE);
        vec3(ui, vs, Cell::Eye);
    });
    row(ui, |ui| {
        t(ui, "target = ", CODE);
        vec3(ui, vs, Cell::Target);
    });
    row(ui, |ui| {
        t(ui, "fov = ", CODE);
        num(ui, vs, Cell::Fov);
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
        show(ui, &mut ViewAndScene { view: self, scene }, rect);
    }
}

fn show(ui: &mut Ui, vs: &mut ViewAndScene<'_>, rect: egui::Rect) {
    // On the window's own background, outlined (a fill of its own costs a software rasteriser
    // ~13 ms a frame at 1280×800).
    ui.painter().rect_stroke(
        rect,
        0.0,
        ui.visuals().widgets.noninteractive.bg_stroke,
        egui::StrokeKind::Inside,
    );
    vs.view.hover_prev = vs.view.hover.take();
    // Room for the explanation: more while it says what OpenGL does with a refused value.
    let refused =
        |f: Option<Cell>| f.is_some_and(|f| vs.scene.model == Model::OpenGl && f.beyond_opengl(vs.scene).is_some());
    let explain_h = if refused(vs.view.edit.map(|e| e.cell).or(vs.view.hover_prev).or(vs.view.last)) {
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
                copy_as_c(ui, vs);
            });
            match vs.scene.model {
                Model::OpenGl => gl_code(ui, vs),
                Model::Textbook => textbook(ui, vs),
            }
        });
    let shown = vs.view.edit.map(|e| e.cell).or(vs.view.hover).or(vs.view.last);
    if vs.view.edit.is_some() || vs.view.hover.is_some() {
        vs.view.copied = false;
    }
    let text = match shown {
        _ if vs.view.copied => "Copied as C: the listing is on the clipboard, as lightlab code prints it.".into(),
        Some(f) if vs.scene.model == Model::OpenGl && f.beyond_opengl(vs.scene).is_some() => {
            let b = f.beyond_opengl(vs.scene).map(|b| b.describe()).unwrap_or_default();
            format!("{b}: {}.", lightlab_model::scene::ranges::OPENGL_REJECTS)
        }
        Some(f) => f.explain(vs.scene.model),
        None => {
            "Each number here is a cell: press one and drag up or down to change it; double-click it for its default."
                .into()
        }
    };
    let bar = egui::Rect::from_min_max(egui::pos2(rect.min.x, rect.max.y - explain_h), rect.max);
    ui.painter().rect_filled(bar, 0.0, Color32::from_rgb(34, 37, 46));
    let mut bar_ui = ui.new_child(egui::UiBuilder::new().max_rect(bar.shrink2(egui::vec2(8.0, 4.0))));
    bar_ui.add(Label::new(RichText::new(text).color(Color32::from_rgb(235, 225, 190))).wrap());
}
