//! The screen-space view: the lit object as the scene camera sees it. Drag to orbit the
//! camera around its target, scroll to zoom, double-click to reset the camera.

use std::sync::Arc;

use egui::{Align2, Color32, FontId, Rect, Sense, Ui, Vec2};
use glam::{DQuat, DVec3};

use crate::action::Action;
use crate::instruments::Instruments;
use crate::mesh_overlay::{self, MeshOverlay, OverlayInputs, needs_occlusion};
use crate::meshes::MeshCache;
use crate::occlusion::Occlusion;
use crate::theme;
use crate::viewport::Viewport;
use lightlab_model::scene::{Camera, Scene};
use lightlab_render::gpu::DrawOptions;

/// Radians of orbit per point dragged.
const ORBIT_PER_POINT: f64 = 0.01;

/// Rotates the eye around the target: `d.x` around the up axis, `d.y` over the top, never
/// crossing the poles (where up and the view direction would be parallel).
pub fn orbit(cam: &mut Camera, d: Vec2) {
    let up = cam.up.try_normalize().unwrap_or(DVec3::Y);
    let offset = cam.eye - cam.target;
    let dist = offset.length();
    if dist < 1e-9 {
        return;
    }
    let yawed = DQuat::from_axis_angle(up, -d.x as f64 * ORBIT_PER_POINT) * offset;
    let Some(right) = up.cross(yawed).try_normalize() else {
        return;
    };
    let pitched = DQuat::from_axis_angle(right, -d.y as f64 * ORBIT_PER_POINT) * yawed;
    let polar = (pitched / dist).dot(up).clamp(-1.0, 1.0).acos();
    cam.eye = cam.target
        + if (0.02..std::f64::consts::PI - 0.02).contains(&polar) {
            pitched
        } else {
            yawed
        };
}

/// Moves the eye towards (`scroll` > 0) or away from the target.
pub fn zoom(cam: &mut Camera, scroll: f32) {
    let offset = cam.eye - cam.target;
    let dist = offset.length();
    if dist < 1e-9 {
        return;
    }
    let new = (dist * (-(scroll as f64) * 0.002).exp()).clamp(0.3, 100.0);
    cam.eye = cam.target + offset * (new / dist);
}

/// The scene as the view shows it: in a view taller than wide the field of view applies to
/// the width, so that the object is never cut off at the sides.
pub fn fit_fov(scene: &lightlab_model::scene::Scene, aspect: f32) -> lightlab_model::scene::Scene {
    let mut s = scene.clone();
    if aspect < 1.0 && aspect > 0.0 {
        let half = (s.camera.fov_y.to_radians() * 0.5).tan() / aspect as f64;
        s.camera.fov_y = (2.0 * half.atan()).to_degrees().clamp(
            lightlab_model::scene::ranges::FOV_MIN,
            lightlab_model::scene::ranges::FOV_MAX,
        );
    }
    s
}

/// The screen view's own state: where it was drawn and its shape.
pub struct ScreenView {
    /// Where the view was drawn last (tests click into it).
    pub rect: Option<Rect>,
    /// Width / height of the view (for the world view's camera frustum).
    pub aspect: f64,
}

impl Default for ScreenView {
    fn default() -> Self {
        Self {
            rect: None,
            aspect: 1.3,
        }
    }
}

/// How the screen view draws, from the explorer's settings.
pub struct Look {
    /// The camera a double-click returns to (the loaded scene's).
    pub home_camera: Camera,
    /// Rendered pixels per screen pixel, 0.25 to 1.
    pub render_scale: f32,
    /// Term, encoding and multisampling.
    pub options: DrawOptions,
    /// While the command view is switched on but left out for lack of room: what the view
    /// says about it (the remedies that would bring it back).
    pub command_hidden: Option<String>,
    /// The wireframe and vertex-normal overlays drawn over the image.
    pub overlay: MeshOverlay,
}

/// What the screen view draws with: the renderer, the meshes and the instruments, which
/// choose the lights shown and draw the pinned point over the image.
pub struct Tools<'a> {
    /// The renderer.
    pub viewport: &'a mut Viewport,
    /// The object's meshes.
    pub meshes: &'a mut MeshCache,
    /// The teaching instruments.
    pub instruments: &'a mut Instruments,
}

impl ScreenView {
    /// Draws the view of `scene` into `rect` and handles its input (orbit, zoom, reset the
    /// camera; pin a point while the instruments are open). Returns what the status line
    /// should say after a pin.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        rect: Rect,
        scene: &mut Scene,
        look: &Look,
        tools: Tools<'_>,
    ) -> Option<Action> {
        self.aspect = (rect.width() / rect.height().max(1.0)) as f64;
        self.rect = Some(rect);
        show(ui, rect, scene, look, tools)
    }
}

/// `rect` (points) shrunk to the whole pixels whose centres it covers (the pixels egui fills
/// for it): a paint callback's viewport is then exactly those pixels, the image has their
/// count, and the blit and the texture path cover the same pixels.
fn snap_to_pixels(rect: Rect, pixels_per_point: f32) -> Rect {
    let ppp = pixels_per_point.max(1e-3);
    // Pixel k (from k to k + 1) is covered when its centre k + ½ lies in [min, max).
    let first = |v: f32| (v * ppp - 0.5).ceil();
    let (x0, y0, x1, y1) = (
        first(rect.left()),
        first(rect.top()),
        first(rect.right()),
        first(rect.bottom()),
    );
    Rect::from_min_max(
        egui::pos2(x0 / ppp, y0 / ppp),
        egui::pos2(x1.max(x0) / ppp, y1.max(y0) / ppp),
    )
}

fn show(ui: &mut Ui, rect: Rect, scene: &mut Scene, look: &Look, tools: Tools<'_>) -> Option<Action> {
    let rect = snap_to_pixels(rect, ui.ctx().pixels_per_point());
    let Tools {
        viewport,
        meshes,
        instruments,
    } = tools;
    let id = ui.scope_id().with("screen-view");
    let response = super::tip_unless_dragging(
        ui,
        ui.interact(rect, id, Sense::click_and_drag()),
        "The lit object as the scene camera sees it.\nDrag: orbit the camera · Scroll: zoom · Double-click: reset the camera",
    );
    let cam = &mut scene.camera;
    if response.dragged() {
        orbit(cam, response.drag_delta());
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta().y);
        if scroll != 0.0 {
            zoom(cam, scroll);
        }
    }
    if response.double_clicked() {
        let local = cam.local_viewer;
        *cam = Camera {
            local_viewer: local,
            ..look.home_camera
        };
    }

    let ppp = ui.ctx().pixels_per_point() * look.render_scale.clamp(0.25, 1.0);
    let size = [
        (rect.width() * ppp).round().max(1.0) as u32,
        (rect.height() * ppp).round().max(1.0) as u32,
    ];
    let painter = ui.painter_at(rect);
    let all_lights = fit_fov(scene, rect.width() / rect.height().max(1.0));
    let shown = instruments.screen_scene(all_lights.clone());
    let texture = viewport.update(ui.ctx(), meshes, &shown, look.options, size);
    // The image is opaque and covers the view: black underneath only when there is none (a
    // second window-sized fill costs a software rasteriser as much as the image itself). The
    // GPU renderer's image is drawn into egui's pass directly (view_blit), the CPU stand-in's
    // as a texture.
    let blit = texture.and_then(|_| viewport.blit(rect));
    match (texture, blit) {
        (Some(_), Some(blit)) => painter.add(blit),
        (Some(t), None) => painter.image(
            t.id,
            rect,
            Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
            Color32::WHITE,
        ),
        (None, _) => painter.rect_filled(rect, 0.0, Color32::BLACK),
    };
    if look.overlay.any()
        && let Ok(mesh) = meshes.full(&shown.object)
    {
        let frame = lightlab_render::cpu::scene_frame(&shown, &mesh, size[0], size[1]);
        let solid = meshes.full_solid(&shown.object);
        // What a non-convex mesh covers, from the coarse mesh, remade only when the camera,
        // the view or the mesh changes.
        let coarse = meshes.coarse(&shown.object).filter(|c| needs_occlusion(solid, c));
        let occlusion = coarse.map(|coarse| {
            let id = ui.scope_id().with("overlay occlusion");
            let cached: Option<Arc<Occlusion>> = ui.data(|d| d.get_temp(id));
            match cached {
                Some(o) if o.is_for(&shown.camera, &coarse, rect) => o,
                _ => {
                    let o = Arc::new(Occlusion::new(&shown.camera, coarse, rect));
                    ui.data_mut(|d| d.insert_temp(id, o.clone()));
                    o
                }
            }
        });
        let inputs = OverlayInputs {
            rect,
            view_projection: frame.view_projection,
            eye: shown.camera.eye,
            mesh: &mesh,
            solid,
            occlusion: occlusion.as_deref(),
        };
        mesh_overlay::draw(&painter, look.overlay, &inputs);
    }
    if let Some(e) = &viewport.error {
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            e,
            FontId::proportional(15.0),
            theme::VIEW_ERROR,
        );
    }
    let s = &*scene;
    let samples = look.options.samples;
    let msaa = if samples > 1 && viewport.sample_counts().contains(&samples) {
        format!(" · {samples}× MSAA")
    } else {
        String::new()
    };
    let label = format!(
        "{} model · {} · {} · {}{msaa}",
        if s.model == lightlab_model::shading::Model::OpenGl {
            "OpenGL"
        } else {
            "textbook"
        },
        match s.shading {
            lightlab_model::scene::Shading::Pixel => "per-pixel",
            lightlab_model::scene::Shading::Vertex => "per-vertex",
            lightlab_model::scene::Shading::Flat => "flat",
        },
        look.options.term.name(),
        if look.options.encoding == lightlab_render::output::Encoding::Srgb {
            "sRGB"
        } else {
            "linear"
        },
    );
    // Right-aligned; on a view too narrow for one line it wraps rather than running off the
    // view's left edge.
    let galley = painter.layout(
        label,
        FontId::proportional(13.0),
        theme::VIEW_LABEL,
        (rect.width() - 16.0).max(40.0),
    );
    let caption = egui::Rect::from_min_size(
        rect.right_top() + egui::vec2(-8.0 - galley.size().x, 6.0),
        galley.size(),
    );
    painter.galley(caption.min, galley, theme::VIEW_LABEL);
    // The view's name only where the caption leaves room for it.
    if caption.left() - rect.left() > 80.0 {
        painter.text(
            rect.left_top() + egui::vec2(8.0, 6.0),
            Align2::LEFT_TOP,
            "SCREEN",
            FontId::proportional(13.0),
            theme::VIEW_TITLE,
        );
    }
    if let Some(note) = &look.command_hidden {
        let galley = painter.layout(
            note.clone(),
            FontId::proportional(13.0),
            theme::VIEW_NOTE,
            (rect.width() - 16.0).max(40.0),
        );
        let at = rect.left_bottom() + egui::vec2(8.0, -6.0 - galley.size().y);
        painter.rect_filled(
            egui::Rect::from_min_size(at, galley.size()).expand(3.0),
            3.0,
            Color32::from_black_alpha(170),
        );
        painter.galley(at, galley, theme::VIEW_NOTE);
    }
    let mesh = meshes.full(&shown.object).ok()?;
    let grid = crate::instruments::render_cache::Grid {
        scene: shown,
        all_lights,
        size,
    };
    instruments
        .screen_overlay(ui, &response, rect, grid, &mesh, look.options.encoding)
        .map(Action::Status)
}
