//! A dark theme with large text and strong contrast, for projectors, and the colour each
//! light is shown in.

use egui::{Color32, FontFamily, FontId, Stroke, TextStyle, Theme};

use lightlab_model::shading::Light;

/// Accent colour (selection, focus).
pub const ACCENT: Color32 = Color32::from_rgb(255, 190, 70);

/// The panels' background: the window's colour behind everything that has no colour of its own
/// (the panels, the gap between the views, the world and command views).
pub const PANEL: Color32 = Color32::from_rgb(28, 30, 36);

/// For a window whose frame is cleared to [`PANEL`] before egui paints ([`eframe::App::clear_color`]):
/// the panels then draw no background of their own. The picture is the same, without a
/// window-sized fill on a software rasteriser (see `docs/performance.md`, "Where the frame
/// goes").
pub fn panels_on_cleared_window(ctx: &egui::Context) {
    ctx.style_mut_of(Theme::Dark, |style| style.visuals.panel_fill = Color32::TRANSPARENT);
}

/// Applies the theme to `ctx`: colours, text sizes and fonts (see [`fonts`]).
pub fn apply(ctx: &egui::Context) {
    ctx.set_fonts(fonts());
    ctx.set_theme(Theme::Dark);
    ctx.style_mut_of(Theme::Dark, |style| {
        style.text_styles = [
            (TextStyle::Small, FontId::new(13.0, FontFamily::Proportional)),
            (TextStyle::Body, FontId::new(15.5, FontFamily::Proportional)),
            (TextStyle::Button, FontId::new(15.5, FontFamily::Proportional)),
            (TextStyle::Heading, FontId::new(20.0, FontFamily::Proportional)),
            (TextStyle::Monospace, FontId::new(14.0, FontFamily::Monospace)),
        ]
        .into();
        style.spacing.item_spacing = egui::vec2(8.0, 6.0);
        style.spacing.button_padding = egui::vec2(8.0, 3.0);
        style.spacing.interact_size.y = 24.0;
        let v = &mut style.visuals;
        v.panel_fill = PANEL;
        v.window_fill = Color32::from_rgb(34, 36, 44);
        v.extreme_bg_color = Color32::from_rgb(16, 17, 21);
        v.faint_bg_color = Color32::from_rgb(36, 38, 46);
        v.override_text_color = Some(Color32::from_rgb(228, 230, 235));
        v.selection.bg_fill = Color32::from_rgb(150, 105, 25);
        v.selection.stroke = Stroke::new(1.0, ACCENT);
        v.hyperlink_color = ACCENT;
        v.widgets.inactive.weak_bg_fill = Color32::from_rgb(48, 51, 61);
        v.widgets.inactive.bg_fill = Color32::from_rgb(48, 51, 61);
        v.widgets.hovered.weak_bg_fill = Color32::from_rgb(66, 70, 84);
        v.widgets.active.weak_bg_fill = Color32::from_rgb(90, 80, 50);
    });
}

/// The font family of a lesson's text: the proportional fonts, then egui's emoji-icon font,
/// which has the icons (🗐 / ✔) of a code block's copy button.
pub const LESSON_TEXT: &str = "lightlab-lesson-text";

/// egui's built-in fonts, with the monospace font (Hack) added as the last fallback of the
/// proportional family: Ubuntu Light has no arrows (→ ← ↑ ↓ ⇒), which lessons and hints use.
/// Also the [`LESSON_TEXT`] family.
pub fn fonts() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::default();
    if fonts.font_data.contains_key("Hack")
        && let Some(family) = fonts.families.get_mut(&FontFamily::Proportional)
        && !family.iter().any(|f| f == "Hack")
    {
        family.push("Hack".to_owned());
    }
    let icons = "emoji-icon-font";
    fonts.font_data.insert(
        icons.to_owned(),
        std::sync::Arc::new(egui::FontData::from_static(epaint_default_fonts::EMOJI_ICON)),
    );
    let mut lesson = fonts
        .families
        .get(&FontFamily::Proportional)
        .cloned()
        .unwrap_or_default();
    lesson.push(icons.to_owned());
    fonts.families.insert(FontFamily::Name(LESSON_TEXT.into()), lesson);
    fonts
}

/// A light's display colour (its diffuse intensity, brightened to be visible).
pub fn light_color(light: &Light) -> Color32 {
    let c = if light.diffuse.max_element() > 1e-6 {
        light.diffuse
    } else {
        light.specular
    };
    let m = c.max_element();
    if m < 0.05 {
        return Color32::from_gray(170);
    }
    let c = c / m.max(1.0);
    let c = c * (0.35 / c.max_element()).max(1.0);
    Color32::from_rgb(to_u8(c.x), to_u8(c.y), to_u8(c.z))
}

fn to_u8(v: f64) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

// The command view's colours.

/// The command view's code: calls, punctuation, the names before a value.
pub const COMMAND_CODE: Color32 = Color32::from_rgb(170, 178, 190);
/// The command view's keywords and equations.
pub const COMMAND_KEYWORD: Color32 = Color32::from_rgb(120, 170, 255);
/// The command view's comments, and a colour's link switch while linked.
pub const COMMAND_COMMENT: Color32 = Color32::from_rgb(110, 140, 110);
/// The command view's dimmed text (a light switched off, what the listing leaves alone).
pub const COMMAND_DIM: Color32 = Color32::from_gray(100);
/// A number in the command view that is not a cell (the alpha OpenGL takes, fixed at 1).
pub const COMMAND_FIXED: Color32 = Color32::from_gray(110);
/// A colour's link switch while unlinked.
pub const COMMAND_UNLINKED: Color32 = Color32::from_gray(110);
/// A cell's number.
pub const COMMAND_NUMBER: Color32 = Color32::from_rgb(255, 200, 90);
/// A cell an open exercise locks.
pub const COMMAND_LOCKED: Color32 = Color32::from_gray(120);
/// A cell whose value OpenGL would refuse (see [`lightlab_model::scene::ranges::beyond_opengl`]).
pub const COMMAND_BEYOND_OPENGL: Color32 = Color32::from_rgb(255, 110, 110);
/// The ground of the cell being dragged, and the outline of the focused one.
pub const COMMAND_EDITED: Color32 = Color32::from_rgb(255, 200, 90);
/// The ground of the cell under the pointer.
pub const COMMAND_HOVERED: Color32 = Color32::from_rgb(70, 60, 30);
/// The command view's title.
pub const COMMAND_TITLE: Color32 = Color32::from_gray(150);
/// The ground of the command view's bottom line, which explains the cell in hand.
pub const COMMAND_EXPLANATION_BAR: Color32 = Color32::from_rgb(34, 37, 46);
/// The text of the command view's bottom line.
pub const COMMAND_EXPLANATION: Color32 = Color32::from_rgb(235, 225, 190);

// The plots' colours.

/// The specular lobe's reference exponents (sky blue, bluish green, reddish purple, light
/// grey): apart from each other, from the material's curve (the accent) and from the lights.
pub const PLOT_REFERENCES: [Color32; 4] = [
    Color32::from_rgb(86, 180, 233),
    Color32::from_rgb(0, 170, 120),
    Color32::from_rgb(214, 110, 180),
    Color32::from_rgb(190, 190, 190),
];
/// A spotlight's cutoff, a line across the angular plot.
pub const PLOT_CUTOFF: Color32 = Color32::from_rgb(255, 110, 110);

// The views', panels' and instruments' colours.

/// The ground of a notice (a passing message over the views).
pub const NOTICE_FILL: Color32 = Color32::from_rgb(48, 44, 30);
/// A view's title in its corner (WORLD, SCREEN).
pub const VIEW_TITLE: Color32 = Color32::from_gray(150);
/// The world view's line of hints along its bottom.
pub const VIEW_FOOTER: Color32 = Color32::from_gray(130);
/// The world view's ground grid.
pub const WORLD_GRID: Color32 = Color32::from_rgb(38, 42, 52);
/// The world view's x axis.
pub const WORLD_AXIS_X: Color32 = Color32::from_rgb(230, 80, 80);
/// The world view's y axis.
pub const WORLD_AXIS_Y: Color32 = Color32::from_rgb(90, 210, 90);
/// The world view's z axis.
pub const WORLD_AXIS_Z: Color32 = Color32::from_rgb(90, 140, 255);
/// The scene camera's frustum in the world view.
pub const WORLD_CAMERA: Color32 = Color32::from_rgb(220, 220, 230);
/// The scene camera's line of sight in the world view.
pub const WORLD_LINE_OF_SIGHT: Color32 = Color32::from_gray(120);
/// The label of the scene camera's eye in the world view.
pub const WORLD_EYE_LABEL: Color32 = Color32::from_gray(220);
/// A light switched off, in the world view.
pub const WORLD_LIGHT_OFF: Color32 = Color32::from_gray(90);
/// What the screen view says when it cannot draw.
pub const VIEW_ERROR: Color32 = Color32::from_rgb(255, 120, 100);
/// The screen view's label of what it shows, in its top right corner.
pub const VIEW_LABEL: Color32 = Color32::from_gray(150);
/// The screen view's note on a dark ground.
pub const VIEW_NOTE: Color32 = Color32::from_gray(190);
/// "Solved", in the exercise and the lesson panel.
pub const EXERCISE_SOLVED: Color32 = Color32::from_rgb(90, 200, 110);
/// A light switched off, in the lights tab.
pub const PANEL_LIGHT_OFF: Color32 = Color32::from_gray(80);
/// The panels' note on a value OpenGL would refuse.
pub const BEYOND_OPENGL_NOTE: Color32 = Color32::from_rgb(255, 120, 120);
/// An exercise's figure past its limit.
pub const EXERCISE_OVER: Color32 = Color32::from_rgb(235, 130, 90);
/// A line of the error window.
pub const ERROR_LINE: Color32 = Color32::from_rgb(255, 140, 120);
/// The screen view's wireframe.
pub const MESH_WIRE: Color32 = Color32::from_rgba_premultiplied(150, 150, 150, 150);
/// The screen view's normals and vertex dots.
pub const MESH_NORMALS: Color32 = Color32::from_rgb(255, 205, 60);
/// The two greys of the stripes on pixels where a factor is undefined: no colour of
/// either factor map is this grey.
pub const FACTOR_UNDEFINED: [Color32; 2] = [Color32::from_gray(70), Color32::from_gray(110)];
/// What the comparison says when it cannot draw.
pub const COMPARE_ERROR: Color32 = Color32::from_rgb(255, 120, 100);
/// The energy plots' line at the current θi and ns.
pub const ENERGY_CURRENT: Color32 = Color32::from_rgb(255, 110, 110);
/// The outline of a factor map's image.
pub const FACTOR_IMAGE_OUTLINE: Color32 = Color32::from_gray(70);
/// The outline of a factor map's colour bar.
pub const FACTOR_BAR_OUTLINE: Color32 = Color32::from_gray(90);
/// The diffuse term, in the plane of incidence and the energy plots (the accent is
/// their sum's).
pub const TERM_DIFFUSE: Color32 = Color32::from_rgb(240, 228, 66);
/// The specular term, in the plane of incidence and the energy plots.
pub const TERM_SPECULAR: Color32 = Color32::from_rgb(86, 180, 233);
/// The ambient term, in the plane of incidence.
pub const TERM_AMBIENT: Color32 = Color32::from_rgb(150, 150, 150);
/// The light's direction in the plane of incidence.
pub const INCIDENCE_LIGHT: Color32 = Color32::from_rgb(230, 159, 0);
/// The normal in the plane of incidence.
pub const INCIDENCE_NORMAL: Color32 = Color32::from_gray(200);
/// The view direction in the plane of incidence.
pub const INCIDENCE_VIEW: Color32 = Color32::from_rgb(255, 110, 110);
/// The stripes on over-range pixels.
pub const OVER_RANGE_STRIPE: Color32 = Color32::from_rgb(255, 0, 220);
/// An over-range channel's value.
pub const OVER_RANGE_VALUE: Color32 = Color32::from_rgb(255, 90, 220);
/// The outline of a term view that is not the screen view's.
pub const TERMS_THUMBNAIL_OUTLINE: Color32 = Color32::from_gray(70);
/// The label of an f64 image.
pub const QUALITY_FULL: Color32 = Color32::from_gray(225);
/// The label of a preview.
pub const QUALITY_PREVIEW: Color32 = Color32::from_rgb(255, 200, 90);
/// The ground of the inspector's diagram.
pub const DIAGRAM_GROUND: Color32 = Color32::from_rgb(18, 19, 24);
/// The surface, edge-on, in the inspector's diagram.
pub const DIAGRAM_SURFACE: Color32 = Color32::from_gray(150);
/// The hatching under the surface in the inspector's diagram.
pub const DIAGRAM_HATCHING: Color32 = Color32::from_gray(90);
/// The ground of an arrow's label in the inspector's diagram.
pub fn diagram_label_ground() -> Color32 {
    Color32::from_rgba_unmultiplied(18, 19, 24, 220)
}
/// The caption of the inspector's diagram.
pub const DIAGRAM_CAPTION: Color32 = Color32::from_gray(150);
/// The pinned point's marker in the views.
pub const PIN_MARKER: Color32 = Color32::from_rgb(255, 80, 200);
/// The inspector's equation where it shows one channel.
pub const INSPECTOR_EQUATION: Color32 = Color32::from_gray(235);
/// The outline of the inspector's colour swatch.
pub const INSPECTOR_SWATCH_OUTLINE: Color32 = Color32::from_gray(200);
/// The inspector's arrows: N, L, V, R/H.
pub const INSPECTOR_ARROWS: [Color32; 4] = [
    Color32::from_rgb(235, 235, 235),
    Color32::from_rgb(255, 200, 60),
    Color32::from_rgb(110, 220, 120),
    Color32::from_rgb(90, 200, 255),
];
/// The inspector's equations of the red, green and blue channels.
pub const INSPECTOR_CHANNELS: [Color32; 3] = [
    Color32::from_rgb(255, 130, 120),
    Color32::from_rgb(130, 230, 130),
    Color32::from_rgb(140, 170, 255),
];
