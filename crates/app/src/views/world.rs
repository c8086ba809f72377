//! The world-space view: the scene from outside. The object (shaded per vertex with the
//! scene's own lighting, as the scene camera sees it), the scene camera as a frustum, the xyz
//! axes and every light as a gizmo in its own colour. Dragging a light moves it in the view
//! plane, with Shift in depth; a spotlight's axis tip and cone rim drag its aim and its cutoff
//! (see [`super::light_handles`]); a light the open exercise locks stays put and says so where
//! it is dragged; with the Plots tab's attenuation spheres on, a positional light's sphere
//! where `f_rad` is the chosen level is drawn (its outline as seen from here) and dragging it
//! solves for a1 or a2; dragging elsewhere orbits this outside camera; scrolling zooms. What the
//! object hides (see [`super::occlusion`]) is drawn faintly.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Ui};
use glam::DVec3;

use super::light_handles::{self, Grab, LightPart, Pointer, handle};
use crate::instruments::Instruments;
use crate::instruments::plots::FalloffGizmo;
use crate::locks::Locks;
use crate::meshes::MeshCache;
use crate::occlusion::{self, Occlusion, faint};
use crate::theme;
use crate::theme::light_color;
use crate::world_camera::{Projector, WorldCamera};
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Light, LightKind, LightSpace, Rgb, Term};
use lightlab_render::output::{Encoding, encode_rgb};

/// How close (points) the pointer must be to grab a light: more than twice the drawn disc's
/// radius ([`DISC_RADIUS`]).
pub const GRAB_RADIUS: f32 = 16.0;
/// The radius of a light's drawn disc, points.
pub const DISC_RADIUS: f32 = 7.0;

/// The world view's own state: the light being dragged and where the view was drawn.
#[derive(Default)]
pub struct WorldView {
    /// The light being dragged, and by which part.
    pub drag: Option<Grab>,
    /// Where the view was drawn last.
    pub rect: Option<Rect>,
    /// What the view says beside the part being dragged (its number, or that it is locked),
    /// as drawn last.
    pub label: Option<String>,
}

/// What the world view edits besides the scene.
pub struct Edits<'a> {
    /// Its outside camera.
    pub camera: &'a mut WorldCamera,
    /// The light shown in the lights tab (grabbing a light selects it).
    pub selected_light: &'a mut usize,
}

/// What the world view reads.
pub struct Reads<'a> {
    /// How intensities become the object's colours.
    pub encoding: Encoding,
    /// Width / height of the screen view (for the camera's frustum).
    pub screen_aspect: f64,
    /// The instruments (they mark the pinned point).
    pub instruments: &'a Instruments,
    /// What the open exercise lets change (a locked light is not moved by a drag).
    pub locks: &'a Locks,
}

impl WorldView {
    /// Where the gizmo of `scene`'s light `i` was drawn (the last layout), seen by `camera`.
    pub fn gizmo(&self, camera: &WorldCamera, scene: &Scene, i: usize) -> Option<Pos2> {
        let light = scene.light_in_world(scene.lights.get(i)?);
        Projector::new(camera, self.rect?)
            .project(handle(&light))
            .map(|(p, _)| p)
    }

    /// Where part `part` of `scene`'s light `i` was drawn (the last layout), seen by `camera`;
    /// `None` where the light has no such part or it is off screen.
    pub fn light_handle(&self, camera: &WorldCamera, scene: &Scene, i: usize, part: LightPart) -> Option<Pos2> {
        let light = scene.light_in_world(scene.lights.get(i)?);
        let (_, at) = light_handles::handles(&light).into_iter().find(|(p, _)| *p == part)?;
        Projector::new(camera, self.rect?).project(at).map(|(p, _)| p)
    }

    /// Where the attenuation sphere of `scene`'s light `i` at `level` is grabbed (the last
    /// layout), seen by `camera`; `None` where it has none or it is off screen.
    pub fn falloff_handle(&self, camera: &WorldCamera, scene: &Scene, i: usize, level: f64) -> Option<Pos2> {
        let light = scene.light_in_world(scene.lights.get(i)?);
        let proj = Projector::new(camera, self.rect?);
        let at = light_handles::falloff_handle(&light, level, proj.right())?;
        proj.project(at).map(|(p, _)| p)
    }

    /// Draws the view of `scene` into `rect` and handles its input: drag a light to move it,
    /// drag elsewhere to orbit, scroll to zoom, double-click to reset the outside camera.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        rect: Rect,
        scene: &mut Scene,
        edits: Edits<'_>,
        reads: Reads<'_>,
        meshes: &mut MeshCache,
    ) {
        self.rect = Some(rect);
        self.label = show(ui, rect, &mut self.drag, scene, edits, reads, meshes);
    }
}

#[allow(clippy::too_many_arguments)]
fn show(
    ui: &mut Ui,
    rect: Rect,
    drag: &mut Option<Grab>,
    scene: &mut Scene,
    edits: Edits<'_>,
    reads: Reads<'_>,
    meshes: &mut MeshCache,
) -> Option<String> {
    let Edits { camera, selected_light } = edits;
    let gizmo = reads.instruments.state.falloff;
    let id = ui.scope_id().with("world-view");
    let response = super::tip_unless_dragging(
        ui,
        ui.interact(rect, id, Sense::click_and_drag()),
        "The scene from outside.\nDrag a light to move it (Shift: in depth) · a spot's tip: aim · its rim: cutoff\nDrag elsewhere: orbit · Scroll: zoom · Double-click: reset this view",
    );
    let proj = Projector::new(camera, rect);
    let mesh = meshes.coarse(&scene.object);
    if response.drag_started() {
        *drag = None;
        // Where the button went down, not where the drag was recognised (some points on):
        // a quick drag that starts on a light's disc moves the light.
        let pressed = ui.input(|i| i.pointer.press_origin());
        if let Some(p) = pressed.or(response.interact_pointer_pos()) {
            let mut best = (GRAB_RADIUS, None);
            for (i, l) in scene.lights.iter().enumerate() {
                let w = scene.light_in_world(l);
                let sphere = (gizmo.show && l.enabled)
                    .then(|| light_handles::falloff_handle(&w, gizmo.level, proj.right()))
                    .flatten()
                    .map(|at| (LightPart::Falloff, at));
                for (part, at) in light_handles::handles(&w).into_iter().chain(sphere) {
                    if let Some((s, _)) = proj.project(at) {
                        let d = s.distance(p);
                        if d < best.0 {
                            let locked = !reads.locks.allows(part.field(i, &l.kind));
                            best = (d, Some(Grab { light: i, part, locked }));
                        }
                    }
                }
            }
            *drag = best.1;
            if let Some(g) = best.1 {
                *selected_light = g.light;
            }
        }
    }
    if response.dragged() {
        // A grab's first move counts from where the button went down: the part follows the
        // pointer by all of it.
        let d = match (
            response.drag_started(),
            ui.input(|i| i.pointer.press_origin()),
            response.interact_pointer_pos(),
        ) {
            (true, Some(from), Some(to)) if drag.is_some() => to - from,
            _ => response.drag_delta(),
        };
        match *drag {
            Some(Grab { locked: true, .. }) => {}
            Some(Grab { light: i, part, .. }) => {
                if let (Some(l), Some(at)) = (scene.lights.get(i).copied(), response.interact_pointer_pos()) {
                    // Moved in the world, written back in the light's own space.
                    let mut w = scene.light_in_world(&l);
                    if part == LightPart::Falloff {
                        let max = lightlab_model::scene::ranges::ATTENUATION_MAX;
                        light_handles::drag_falloff(&mut w, gizmo.level, gizmo.solve, &proj, d, max);
                    } else {
                        let pointer = Pointer {
                            at,
                            delta: d,
                            depth: ui.input(|i| i.modifiers.shift),
                            object: mesh.as_deref(),
                        };
                        light_handles::drag(&mut w, part, &proj, &pointer);
                    }
                    scene.lights[i] = scene.light_from_world(&w, l.space);
                }
            }
            None => {
                let wc = &mut *camera;
                wc.yaw -= d.x as f64 * 0.01;
                wc.pitch = (wc.pitch + d.y as f64 * 0.01).clamp(-1.5, 1.5);
            }
        }
    }
    if response.drag_stopped() {
        *drag = None;
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta().y);
        if scroll != 0.0 {
            let wc = &mut *camera;
            wc.distance = (wc.distance * (-(scroll as f64) * 0.002).exp()).clamp(2.0, 80.0);
        }
    }
    if response.double_clicked() {
        *camera = WorldCamera::default();
    }
    let proj = Projector::new(camera, rect);

    let painter = ui.painter_at(rect);
    // On the window's own background, outlined (a fill of its own costs a software rasteriser
    // ~7 ms a frame at 1280×800).
    painter.rect_stroke(
        rect,
        0.0,
        ui.visuals().widgets.noninteractive.bg_stroke,
        egui::StrokeKind::Inside,
    );
    let own: Vec<Light> = scene.lights.clone();
    let scene = &*scene.in_world();
    let mut occ: Option<std::sync::Arc<Occlusion>> = None;
    if let Some(mesh) = mesh {
        // Closed objects hide their back faces; the plane is seen from both sides.
        let cull = !matches!(
            scene.object,
            lightlab_model::scene::Object::Shape {
                shape: lightlab_model::scene::Shape::Plane,
                ..
            }
        );
        painter.add(shaded_object(scene, &mesh, &proj, reads.encoding, cull));
        // The occlusion image is remade only when the outside camera, the view or the mesh changes.
        let occ_id = id.with("occlusion");
        let cached: Option<std::sync::Arc<Occlusion>> = ui.data(|d| d.get_temp(occ_id));
        occ = Some(match cached {
            Some(o) if o.is_for(&proj.camera, &mesh, rect) => o,
            _ => {
                let o = std::sync::Arc::new(Occlusion::new(&proj.camera, mesh, rect));
                ui.data_mut(|d| d.insert_temp(occ_id, o.clone()));
                o
            }
        });
    }
    let occ = occ.as_deref();
    // Drawn after the object, each part faint where the object hides it.
    draw_grid(&painter, &proj, occ);
    draw_axes(&painter, &proj, occ);
    draw_camera(&painter, &proj, occ, scene, reads.screen_aspect);
    let mut label = None;
    for (i, (l, own)) in scene.lights.iter().zip(&own).enumerate() {
        let grabbed = drag.filter(|g| g.light == i);
        draw_light(&painter, &proj, occ, i, l, grabbed.is_some() || *selected_light == i);
        label = draw_spot_handles(&painter, &proj, l, grabbed, own).or(label);
        if gizmo.show && l.enabled {
            draw_falloff(
                &painter,
                &proj,
                l,
                &gizmo,
                grabbed.map(|g| g.part) == Some(LightPart::Falloff),
            );
        }
    }
    for (l, own) in scene.lights.iter().zip(&own) {
        if own.space == LightSpace::Eye {
            draw_attachment(&painter, &proj, scene, l);
        }
    }
    painter.text(
        rect.left_top() + egui::vec2(8.0, 6.0),
        Align2::LEFT_TOP,
        "WORLD",
        FontId::proportional(13.0),
        theme::VIEW_TITLE,
    );
    // Wrapped on a view too narrow for one line.
    let footer = painter.layout(
        "drag a light (Shift: depth), a spot's tip or rim · elsewhere: orbit".into(),
        FontId::proportional(13.0),
        theme::VIEW_FOOTER,
        (rect.width() - 16.0).max(40.0),
    );
    let at = rect.left_bottom() + egui::vec2(8.0, -6.0 - footer.size().y);
    painter.galley(at, footer, theme::VIEW_FOOTER);
    // The pinned point over everything else, clipped to the view.
    let marker = ui.ctx().layer_painter(egui::LayerId::background()).with_clip_rect(rect);
    reads.instruments.paint_world_marker(&marker, &proj, scene);
    label
}

/// A world line, faint where the object hides it.
fn line(painter: &egui::Painter, proj: &Projector, occ: Option<&Occlusion>, a: DVec3, b: DVec3, stroke: Stroke) {
    if let (Some((pa, _)), Some((pb, _))) = (proj.project(a), proj.project(b)) {
        occlusion::segment(
            painter,
            occ,
            (a, pa),
            (b, pb),
            stroke,
            Some(Stroke::new(stroke.width, faint(stroke.color))),
        );
    }
}

/// `color`, faint when the object hides `p` (drawn at `at`).
fn seen(occ: Option<&Occlusion>, p: DVec3, at: Pos2, color: Color32) -> Color32 {
    if occ.is_some_and(|o| o.hidden(p, at)) {
        faint(color)
    } else {
        color
    }
}

/// The screen segment from `a` towards `b` up to where the object first hides it.
fn visible_part(occ: Option<&Occlusion>, a: (DVec3, Pos2), b: (DVec3, Pos2)) -> [Pos2; 2] {
    let n = 48;
    let end = (1..=n)
        .map(|k| k as f64 / n as f64)
        .find(|&t| occ.is_some_and(|o| o.hidden(a.0.lerp(b.0, t), a.1.lerp(b.1, t as f32))))
        .unwrap_or(1.0);
    [a.1, a.1.lerp(b.1, end as f32)]
}

fn draw_grid(painter: &egui::Painter, proj: &Projector, occ: Option<&Occlusion>) {
    let stroke = Stroke::new(1.0, theme::WORLD_GRID);
    for k in -4..=4 {
        let t = k as f64;
        // The floor is not shown through the object.
        for (a, b) in [
            (DVec3::new(t, 0.0, -4.0), DVec3::new(t, 0.0, 4.0)),
            (DVec3::new(-4.0, 0.0, t), DVec3::new(4.0, 0.0, t)),
        ] {
            if let (Some((pa, _)), Some((pb, _))) = (proj.project(a), proj.project(b)) {
                occlusion::segment(painter, occ, (a, pa), (b, pb), stroke, None);
            }
        }
    }
}

fn draw_axes(painter: &egui::Painter, proj: &Projector, occ: Option<&Occlusion>) {
    let axes = [
        (DVec3::X, theme::WORLD_AXIS_X, "x"),
        (DVec3::Y, theme::WORLD_AXIS_Y, "y"),
        (DVec3::Z, theme::WORLD_AXIS_Z, "z"),
    ];
    for (dir, color, name) in axes {
        line(painter, proj, occ, DVec3::ZERO, dir * 2.0, Stroke::new(2.0, color));
        if let Some((p, _)) = proj.project(dir * 2.2) {
            painter.text(
                p,
                Align2::CENTER_CENTER,
                name,
                FontId::proportional(15.0),
                seen(occ, dir * 2.2, p, color),
            );
        }
    }
}

/// The object as an egui mesh, shaded at its vertices with the scene's lighting, triangles
/// sorted back to front (the painter has no depth buffer).
fn shaded_object(
    scene: &Scene,
    mesh: &lightlab_model::mesh::Mesh,
    proj: &Projector,
    encoding: Encoding,
    cull: bool,
) -> egui::Shape {
    // The colours the CPU renderer's per-vertex shading gives the vertices, encoded like its pixels.
    let (front, back) = lightlab_render::cpu::light_vertices(scene, mesh, Term::Full);
    let encoded = |lit: Vec<(Rgb, Rgb)>| -> Vec<Color32> {
        lit.into_iter()
            .map(|(_, c)| {
                let [r, g, b] = encode_rgb(c, encoding);
                Color32::from_rgb(r, g, b)
            })
            .collect()
    };
    let (front, back) = (encoded(front), encoded(back));
    let projected: Vec<Option<(Pos2, f64)>> = mesh.positions.iter().map(|p| proj.project(*p)).collect();
    let mut tris: Vec<(f64, [usize; 3], bool)> = Vec::with_capacity(mesh.triangle_count());
    for t in mesh.indices.chunks_exact(3) {
        let idx = [t[0] as usize, t[1] as usize, t[2] as usize];
        let (Some(a), Some(b), Some(c)) = (projected[idx[0]], projected[idx[1]], projected[idx[2]]) else {
            continue;
        };
        // Screen y runs down: counter-clockwise in the world shows as negative area here.
        let area = (b.0.x - a.0.x) * (c.0.y - a.0.y) - (b.0.y - a.0.y) * (c.0.x - a.0.x);
        if cull && area >= 0.0 {
            continue;
        }
        tris.push((a.1 + b.1 + c.1, idx, area < 0.0));
    }
    tris.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut out = egui::Mesh::default();
    for (_, idx, is_front) in tris {
        let base = out.vertices.len() as u32;
        for &i in &idx {
            if let Some((p, _)) = projected[i] {
                out.colored_vertex(p, if is_front { front[i] } else { back[i] });
            }
        }
        out.add_triangle(base, base + 1, base + 2);
    }
    egui::Shape::mesh(out)
}

fn draw_camera(painter: &egui::Painter, proj: &Projector, occ: Option<&Occlusion>, scene: &Scene, aspect: f64) {
    let shown = super::screen::fit_fov(scene, aspect as f32);
    let cam = &shown.camera;
    let Some(fwd) = (cam.target - cam.eye).try_normalize() else {
        return;
    };
    let Some(right) = fwd.cross(cam.up).try_normalize() else {
        return;
    };
    let up = right.cross(fwd);
    let d = 0.7;
    let hh = d * (cam.fov_y.to_radians() * 0.5).tan();
    let hw = hh * aspect.clamp(0.2, 5.0);
    let c = cam.eye + fwd * d;
    let corners = [
        c - right * hw - up * hh,
        c + right * hw - up * hh,
        c + right * hw + up * hh,
        c - right * hw + up * hh,
    ];
    let stroke = Stroke::new(1.5, theme::WORLD_CAMERA);
    for k in 0..4 {
        line(painter, proj, occ, cam.eye, corners[k], stroke);
        line(painter, proj, occ, corners[k], corners[(k + 1) % 4], stroke);
    }
    // The "up" tick on the top edge.
    line(painter, proj, occ, c + up * hh, c + up * hh * 1.4, stroke);
    if let (Some((e, _)), Some((t, _))) = (proj.project(cam.eye), proj.project(cam.target)) {
        // The line of sight ends inside the object: only its visible part is dashed.
        let sight = Stroke::new(1.0, theme::WORLD_LINE_OF_SIGHT);
        painter.add(egui::Shape::dashed_line(
            &visible_part(occ, (cam.eye, e), (cam.target, t)),
            sight,
            5.0,
            4.0,
        ));
        painter.circle_filled(e, 4.0, seen(occ, cam.eye, e, Color32::WHITE));
        // The label sits behind the eye, on the side away from the frustum.
        let d = if (t - e).length() > 1.0 {
            (t - e).normalized()
        } else {
            egui::vec2(1.0, -1.0).normalized()
        };
        let align = Align2([
            if d.x > 0.0 { egui::Align::Max } else { egui::Align::Min },
            if d.y > 0.0 { egui::Align::Max } else { egui::Align::Min },
        ]);
        painter.text(
            e - d * 8.0,
            align,
            "eye",
            FontId::proportional(14.0),
            seen(occ, cam.eye, e, theme::WORLD_EYE_LABEL),
        );
    }
}

/// An eye-fixed light's tie to the camera gizmo: a dotted line from the eye to its handle and
/// "eye" beside the handle (it moves with the camera).
fn draw_attachment(painter: &egui::Painter, proj: &Projector, scene: &Scene, light: &Light) {
    let h = handle(light);
    let (Some((e, _)), Some((hp, _))) = (proj.project(scene.camera.eye), proj.project(h)) else {
        return;
    };
    let color = light_color(light).gamma_multiply(0.8);
    painter.add(egui::Shape::dotted_line(&[e, hp], color, 6.0, 1.5));
    painter.text(
        hp + egui::vec2(12.0, 4.0),
        Align2::LEFT_TOP,
        "eye-fixed",
        FontId::proportional(12.0),
        color,
    );
}

fn draw_light(
    painter: &egui::Painter,
    proj: &Projector,
    occ: Option<&Occlusion>,
    i: usize,
    light: &Light,
    selected: bool,
) {
    let color = if light.enabled {
        light_color(light)
    } else {
        theme::WORLD_LIGHT_OFF
    };
    let thin = Stroke::new(1.0, color.gamma_multiply(0.6));
    let thick = Stroke::new(2.0, color);
    let h = handle(light);
    let Some((hp, _)) = proj.project(h) else { return };
    // An arrow from the handle: its shaft faint where hidden, its head as its tip is.
    let arrow = |tip: DVec3| {
        if let Some((tp, _)) = proj.project(tip) {
            line(painter, proj, occ, h, tip, thick);
            let head = Stroke::new(2.0, seen(occ, tip, tp, color));
            let back = (hp - tp).normalized() * 10.0;
            for angle in [-0.45f32, 0.45] {
                painter.line_segment([tp, tp + egui::emath::Rot2::from_angle(angle) * back], head);
            }
        }
    };
    let line = |a: DVec3, b: DVec3, stroke: Stroke| line(painter, proj, occ, a, b, stroke);
    match light.kind {
        LightKind::Point { position, .. } => {
            line(position, DVec3::ZERO, thin);
        }
        LightKind::Directional { direction } => {
            let n = direction.try_normalize().unwrap_or(DVec3::NEG_Z);
            let tip = h + n * 1.4;
            arrow(tip);
            line(tip, DVec3::ZERO, thin);
        }
        LightKind::Spot {
            position,
            direction,
            cutoff,
            ..
        } => {
            let axis = direction.try_normalize().unwrap_or(DVec3::NEG_Z);
            let len = light_handles::SPOT_AXIS;
            if cutoff < 89.0 {
                let r = len * cutoff.to_radians().tan();
                let a = axis.any_orthonormal_vector();
                let b = axis.cross(a);
                let ring: Vec<DVec3> = (0..=32)
                    .map(|k| {
                        let t = k as f64 / 32.0 * std::f64::consts::TAU;
                        position + axis * len + (a * t.cos() + b * t.sin()) * r
                    })
                    .collect();
                for k in 0..32 {
                    line(ring[k], ring[k + 1], thick);
                }
                for k in [0, 8, 16, 24] {
                    line(position, ring[k], thin);
                }
            }
            arrow(position + axis * len);
        }
    }
    // Behind the object the handle is drawn faintly, but stays grabbable.
    let color = seen(occ, h, hp, color);
    if light.enabled {
        painter.circle_filled(hp, DISC_RADIUS, color);
    } else {
        painter.circle_stroke(hp, DISC_RADIUS, Stroke::new(2.0, color));
    }
    if selected {
        painter.circle_stroke(hp, 11.0, Stroke::new(1.5, seen(occ, h, hp, Color32::WHITE)));
    }
    painter.text(
        hp + egui::vec2(12.0, -10.0),
        Align2::LEFT_BOTTOM,
        format!("L{i}"),
        FontId::proportional(14.0),
        color,
    );
}

/// A positional light's attenuation sphere (where `f_rad` is the gizmo's level) as its outline
/// seen by the outside camera, with its handle on the right and, while dragged, its radius and
/// coefficients.
fn draw_falloff(painter: &egui::Painter, proj: &Projector, light: &Light, gizmo: &FalloffGizmo, grabbed: bool) {
    let Some((centre, r)) = light_handles::falloff_sphere(light, gizmo.level) else {
        return;
    };
    let Some(at) = light_handles::falloff_handle(light, gizmo.level, proj.right()) else {
        return;
    };
    let (Some((c, _)), Some((h, _))) = (proj.project(centre), proj.project(at)) else {
        return;
    };
    let color = light_color(light);
    let radius = c.distance(h);
    if radius.is_finite() && radius < 1e5 {
        painter.circle_stroke(c, radius, Stroke::new(1.5, color.gamma_multiply(0.8)));
    }
    if grabbed {
        painter.circle_filled(h, 5.0, color);
        let a = light.kind.attenuation().map(|a| a.0).unwrap_or([1.0, 0.0, 0.0]);
        painter.text(
            h + egui::vec2(8.0, 0.0),
            Align2::LEFT_CENTER,
            format!(
                "f_rad = {} at d = {r:.3} · a = [{}, {}, {}]",
                gizmo.level, a[0], a[1], a[2]
            ),
            FontId::proportional(13.0),
            color,
        );
    } else {
        painter.circle_stroke(h, 5.0, Stroke::new(1.5, color));
    }
}

/// A spotlight's aim (axis tip) and cone (rim) handles, small rings (`light` in world
/// coordinates); the part being dragged (`grabbed`) filled, with its number beside it: the
/// cutoff in degrees, or the direction or position as the Lights tab shows it, in the space
/// the light is fixed to (`own`: the light as the scene holds it) and named so. A locked part
/// says so instead. Returns what it wrote beside the dragged part.
fn draw_spot_handles(
    painter: &egui::Painter,
    proj: &Projector,
    light: &Light,
    grabbed: Option<Grab>,
    own: &Light,
) -> Option<String> {
    let mut said = None;
    let color = light_color(light);
    let space = match own.space {
        LightSpace::World => "World",
        LightSpace::Eye => "Eye",
    };
    for (part, at) in light_handles::handles(light) {
        let Some((p, _)) = proj.project(at) else { continue };
        let this = grabbed.filter(|g| g.part == part);
        if part != LightPart::Position {
            if this.is_some() {
                painter.circle_filled(p, 5.0, color);
            } else {
                painter.circle_stroke(p, 5.0, Stroke::new(1.5, color));
            }
        }
        let Some(grab) = this else { continue };
        let text = match (part, own.kind) {
            (LightPart::Cone, LightKind::Spot { cutoff, .. }) => format!("cutoff {cutoff:.1}°"),
            (LightPart::Aim, LightKind::Spot { direction: d, .. })
            | (LightPart::Position, LightKind::Directional { direction: d }) => {
                format!("{space} direction ({:.2}, {:.2}, {:.2})", d.x, d.y, d.z)
            }
            (_, LightKind::Point { position: q, .. } | LightKind::Spot { position: q, .. }) => {
                format!("{space} position ({:.2}, {:.2}, {:.2})", q.x, q.y, q.z)
            }
            _ => continue,
        };
        let (text, text_color) = if grab.locked {
            (
                format!(
                    "Locked: this exercise keeps L{}'s {}",
                    grab.light,
                    what_part(part, &own.kind)
                ),
                crate::theme::ACCENT,
            )
        } else {
            (text, Color32::WHITE)
        };
        painter.text(
            p + egui::vec2(16.0, 12.0),
            Align2::LEFT_TOP,
            &text,
            FontId::proportional(13.0),
            text_color,
        );
        said = Some(text);
    }
    said
}

/// What a drag of `part` of a light of kind `kind` changes, in words.
fn what_part(part: LightPart, kind: &LightKind) -> &'static str {
    match (part, kind) {
        (LightPart::Cone, _) => "cutoff",
        (LightPart::Falloff, _) => "attenuation",
        (LightPart::Aim, _) | (LightPart::Position, LightKind::Directional { .. }) => "direction",
        (LightPart::Position, _) => "position",
    }
}
