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
/// the panels then draw no background of their own. The picture is the same; on a software
/// rasteriser (lavapipe) each window-sized fill costs about 40 ms a frame at 1280×800, and
/// the clear costs nothing.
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
