//! The light-model tab: textbook or OpenGL, the specular term as it stands or normalised, per-pixel, per-vertex or flat, Ia, local viewer,
//! two-sided lighting, and what the screen view shows (term, encoding, background, the
//! wireframe and normals overlays).

use egui::Ui;

use super::{heading, note, rgb_row};
use crate::app::mesh_overlay::MeshOverlay;
use crate::output::Encoding;
use crate::scene::{Scene, Shading};
use crate::shading::{Model, SpecularNormalisation, Term};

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
/// [`super::quality::QualityPanel`]). `sample_counts` are the multisample counts offered.
pub fn show(ui: &mut Ui, scene: &mut Scene, display: Display<'_>, sample_counts: &[u32]) {
    heading(ui, "Light model");
    ui.horizontal(|ui| {
        let mut m = scene.model;
        ui.selectable_value(&mut m, Model::Textbook, "Textbook")
            .on_hover_text("The lecture's model: Phong reflection vector R, local viewer by default, Il per light");
        ui.selectable_value(&mut m, Model::OpenGl, "OpenGL 1.x")
            .on_hover_text("Fixed-function OpenGL: Blinn half vector H, per-light ambient, limits of 128 and 90°");
        if m != scene.model {
            scene.set_model(m);
        }
    });
    ui.horizontal(|ui| {
        ui.label("Specular");
        let n = &mut scene.specular_normalisation;
        ui.selectable_value(n, SpecularNormalisation::None, "as it stands")
            .on_hover_text("The model's specular term ks·Il·cos^ns as the lecture and OpenGL write it");
        ui.selectable_value(n, SpecularNormalisation::Energy, "normalised")
            .on_hover_text(
                "Times the factor that makes it send back π·ks at normal incidence, as Lambert sends back π·kd: \
                 (ns+2)/2 for Phong (docs/energy.md)",
            );
    });
    ui.horizontal(|ui| {
        ui.selectable_value(&mut scene.shading, Shading::Pixel, "Per-pixel")
            .on_hover_text("Phong shading: the normal is interpolated and the model evaluated at every pixel");
        ui.selectable_value(&mut scene.shading, Shading::Vertex, "Per-vertex")
            .on_hover_text(
                "Gouraud shading: the model is evaluated at the vertices and the colours interpolated (as GL 1.x)",
            );
        ui.selectable_value(&mut scene.shading, Shading::Flat, "Flat")
            .on_hover_text(
                "Flat shading: the model is evaluated once per triangle, at its centroid with its face normal",
            );
    });
    ui.horizontal(|ui| {
        ui.label("Show");
        ui.checkbox(&mut display.overlay.wireframe, "Wireframe")
            .on_hover_text("The triangles' edges over the screen view");
        ui.checkbox(&mut display.overlay.normals, "Normals")
            .on_hover_text("The vertex normals over the screen view: the points per-vertex shading lights");
    });
    ui.add_space(4.0);
    rgb_row(
        ui,
        "ia",
        "Ia",
        "Scene ambient intensity (GL_LIGHT_MODEL_AMBIENT)",
        &mut scene.ambient,
        10.0,
    );
    ui.checkbox(&mut scene.camera.local_viewer, "Local viewer")
        .on_hover_text("On: V runs from each point to the eye. Off: V is the same everywhere (eye infinitely far), OpenGL's default");
    ui.checkbox(&mut scene.two_sided, "Two-sided lighting")
        .on_hover_text("Back faces are lit with the reversed normal (GL_LIGHT_MODEL_TWO_SIDE)");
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
    let mut bg = scene.background;
    if rgb_row(ui, "bg", "Back", "Background colour", &mut bg, 1.0) {
        scene.background = bg.clamp(glam::DVec3::ZERO, glam::DVec3::ONE);
    }
    ui.add_space(6.0);
    note(ui, "Keys 1 2 3 toggle the screen, world and command views.");
}
