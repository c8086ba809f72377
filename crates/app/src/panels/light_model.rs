//! The light-model tab: textbook or OpenGL, the specular term as it stands or normalised, per-pixel, per-vertex or flat, Ia, local viewer,
//! two-sided lighting, and what the screen view shows (term, encoding, background, the
//! wireframe and normals overlays).

use egui::Ui;

use super::field_row::{choice_row, field_checkbox, field_row};
use super::{heading, note};
use crate::mesh_overlay::MeshOverlay;
use lightlab_model::fields::{CameraField, FieldPath, Locks};
use lightlab_model::scene::Scene;
use lightlab_model::shading::Term;
use lightlab_render::output::Encoding;

/// How the screen view draws, as the tab edits it.
pub struct Display<'a> {
    /// The term shown.
    pub term: &'a mut Term,
    /// How intensities become pixels.
    pub encoding: &'a mut Encoding,
    /// Rendered pixels per screen pixel (1, 0.75 or 0.5).
    pub render_scale: &'a mut f32,
    /// Samples per pixel: one of `sample_counts`.
    pub samples: &'a mut u32,
    /// The screen view's wireframe and vertex-normal overlays.
    pub overlay: &'a mut MeshOverlay,
}

/// Draws the tab (the speed-and-accuracy control goes below it, see
/// [`super::quality::QualityPanel`]): the scene's fields through the table's widgets, drawn
/// disabled where `locks` lock them. `sample_counts` are the multisample counts offered.
pub fn show(ui: &mut Ui, scene: &mut Scene, locks: &Locks, display: Display<'_>, sample_counts: &[u32]) {
    heading(ui, "Light model");
    choice_row(ui, scene, locks, FieldPath::Model, false);
    choice_row(ui, scene, locks, FieldPath::SpecularNormalisation, true);
    choice_row(ui, scene, locks, FieldPath::Shading, false);
    ui.horizontal(|ui| {
        ui.label("Show");
        ui.checkbox(&mut display.overlay.wireframe, "Wireframe")
            .on_hover_text("The triangles' edges over the screen view");
        ui.checkbox(&mut display.overlay.normals, "Normals")
            .on_hover_text("The vertex normals over the screen view: the points per-vertex shading lights");
    });
    ui.add_space(4.0);
    field_row(ui, scene, locks, FieldPath::Ambient);
    let local_viewer = FieldPath::Camera(CameraField::LocalViewer);
    field_checkbox(ui, scene, locks, local_viewer, local_viewer.widget_label(scene), None);
    field_checkbox(
        ui,
        scene,
        locks,
        FieldPath::TwoSided,
        FieldPath::TwoSided.widget_label(scene),
        None,
    );
    ui.add_space(8.0);
    heading(ui, "Display");
    ui.horizontal_wrapped(|ui| {
        ui.label("Term");
        for t in Term::ALL {
            ui.selectable_value(display.term, t, t.name()).on_hover_text(match t {
                Term::Full => "Everything: emission + ambient + diffuse + specular",
                Term::Emission => "ke only",
                Term::Ambient => "ka·Ia (+ the lights' ambient in OpenGL)",
                Term::Diffuse => "Σ diffuse terms kd·Il·(N·L)",
                Term::Specular => "Σ specular terms",
            });
        }
    });
    ui.horizontal(|ui| {
        ui.label("Pixels");
        ui.selectable_value(display.encoding, Encoding::Linear, "linear")
            .on_hover_text("pixel = round(255·I): the formula's value is the pixel's value, as GL 1.x wrote it");
        ui.selectable_value(display.encoding, Encoding::Srgb, "sRGB")
            .on_hover_text("The sRGB transfer function applied to I (physically based display)");
    });
    ui.horizontal(|ui| {
        ui.label("Resolution");
        for (v, name) in [(1.0f32, "100 %"), (0.75, "75 %"), (0.5, "50 %")] {
            ui.selectable_value(display.render_scale, v, name).on_hover_text(
                "Pixels rendered per screen pixel in the screen view; lower is faster on a software GPU",
            );
        }
    });
    if !sample_counts.contains(display.samples) {
        // Saved on a GPU with other sample counts: the view draws with 1, so show that.
        *display.samples = 1;
    }
    ui.horizontal(|ui| {
        ui.label("Edges");
        for &n in sample_counts {
            let name = if n == 1 { "1 sample".to_string() } else { format!("{n}× MSAA") };
            ui.selectable_value(display.samples, n, name).on_hover_text(
                "Multisample anti-aliasing: coverage is tested this many times per pixel, so the silhouette is smoothed; \
                 lighting is still computed once per pixel. Also used for exported PNGs.",
            );
        }
    });
    field_row(ui, scene, locks, FieldPath::Background);
    ui.add_space(6.0);
    note(ui, "Keys 1 2 3 toggle the screen, world and command views.");
}
