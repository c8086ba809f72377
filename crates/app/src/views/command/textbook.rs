//! The textbook model's listing: the lecture's equation, then its numbers as cells (the
//! material, the ambient intensity, each light, the viewer and the camera).

use egui::Ui;

use lightlab_model::fields::Cell;
use lightlab_model::shading::{Light, LightKind, LightSpace};

use super::cells::{num, vec3};
use super::text::{row, t};
use super::view::ViewAndScene;
use crate::theme;

/// A cell of a vector or colour, by channel.
type Channel = fn(usize) -> Cell;

/// The equation and every number of the textbook model, its numbers draggable.
pub(super) fn textbook(ui: &mut Ui, vs: &mut ViewAndScene<'_>) {
    row(ui, |ui| t(ui, "I = ke + ka·Ia", theme::COMMAND_KEYWORD));
    row(ui, |ui| {
        t(
            ui,
            "    + Σ f_rad·f_ang·( kd·Il·(N·L) + ks·Il·(V·R)^ns )",
            theme::COMMAND_KEYWORD,
        )
    });
    row(ui, |ui| {
        t(ui, "R = 2(N·L)N − L       f_ang = cos^al φ", theme::COMMAND_COMMENT)
    });
    row(ui, |ui| t(ui, "f_rad = 1/(a0 + a1·d + a2·d²)", theme::COMMAND_COMMENT));
    ui.add_space(6.0);
    let mats: [(&str, &str, Channel); 4] = [
        ("ka", "ambient reflectance", Cell::MatAmbient),
        ("kd", "diffuse reflectance", Cell::MatDiffuse),
        ("ks", "specular reflectance", Cell::MatSpecular),
        ("ke", "emission", Cell::MatEmission),
    ];
    for (sym, what, f) in mats {
        row(ui, |ui| {
            t(ui, &format!("{sym} = "), theme::COMMAND_CODE);
            vec3(ui, vs, f);
            t(ui, &format!("   {what}"), theme::COMMAND_COMMENT);
        });
    }
    row(ui, |ui| {
        t(ui, "ns = ", theme::COMMAND_CODE);
        num(ui, vs, Cell::Shininess);
        t(ui, "   Phong exponent", theme::COMMAND_COMMENT);
    });
    row(ui, |ui| {
        t(ui, "Ia = ", theme::COMMAND_CODE);
        vec3(ui, vs, Cell::ModelAmbient);
        t(ui, "   ambient intensity", theme::COMMAND_COMMENT);
    });
    ui.add_space(6.0);
    for l in 0..vs.scene.lights.len() {
        let Some(light) = vs.scene.lights.get(l).copied() else {
            break;
        };
        light_rows(ui, vs, l, &light);
        ui.add_space(4.0);
    }
    viewer_rows(ui, vs);
}

/// Light `l`'s rows: its type, position or direction, intensity, and (positional) its
/// attenuation and cone.
fn light_rows(ui: &mut Ui, vs: &mut ViewAndScene<'_>, l: usize, light: &Light) {
    let dim = if light.enabled {
        theme::COMMAND_CODE
    } else {
        theme::COMMAND_DIM
    };
    let state = if light.enabled { "" } else { "  (off)" };
    let fixed = match light.space {
        LightSpace::World => "",
        LightSpace::Eye => ", fixed to the eye (eye coordinates)",
    };
    row(ui, |ui| {
        t(
            ui,
            &format!("light {l}: {}{fixed}{state}", light.kind.name()),
            theme::COMMAND_KEYWORD,
        )
    });
    row(ui, |ui| {
        let what = if light.kind.position().is_some() {
            "  position = "
        } else {
            "  shines from "
        };
        t(ui, what, dim);
        vec3(ui, vs, |i| Cell::LightPos(l, i));
        t(ui, "   w = ", theme::COMMAND_COMMENT);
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
        falloff_rows(ui, vs, l, light, dim);
    } else {
        row(ui, |ui| t(ui, "  f_rad = f_ang = 1   (infinitely far)", dim));
    }
}

/// A positional light's `f_rad` and `f_ang` rows (a spotlight's axis, exponent and cutoff),
/// in `dim` while it is off.
fn falloff_rows(ui: &mut Ui, vs: &mut ViewAndScene<'_>, l: usize, light: &Light, dim: egui::Color32) {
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
}

/// The viewer's and the camera's rows: local viewer, two-sided, eye, target, field of view.
fn viewer_rows(ui: &mut Ui, vs: &mut ViewAndScene<'_>) {
    row(ui, |ui| {
        t(ui, "local viewer = ", theme::COMMAND_CODE);
        num(ui, vs, Cell::LocalViewer);
        t(
            ui,
            if vs.scene.camera.local_viewer {
                "   V = normalize(eye − P)"
            } else {
                "   V = normalize(eye − target) everywhere"
            },
            theme::COMMAND_COMMENT,
        );
    });
    row(ui, |ui| {
        t(ui, "two-sided    = ", theme::COMMAND_CODE);
        num(ui, vs, Cell::TwoSided);
    });
    row(ui, |ui| {
        t(ui, "eye    = ", theme::COMMAND_CODE);
        vec3(ui, vs, Cell::Eye);
    });
    row(ui, |ui| {
        t(ui, "target = ", theme::COMMAND_CODE);
        vec3(ui, vs, Cell::Target);
    });
    row(ui, |ui| {
        t(ui, "fov = ", theme::COMMAND_CODE);
        num(ui, vs, Cell::Fov);
        t(ui, "°", theme::COMMAND_CODE);
    });
}
