//! The OpenGL model's listing: the calls of [`lightlab_teach::gl_code`], its numbers as cells.

use egui::{Color32, Ui};

use lightlab_teach::gl_code::{self, Piece, Style};

use super::cells::{link, num};
use super::text::{row, t};
use super::view::ViewAndScene;
use crate::theme;

/// The OpenGL listing of [`lightlab_teach::gl_code`], its numbers draggable.
pub(super) fn gl_code(ui: &mut Ui, vs: &mut ViewAndScene<'_>) {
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
                    Piece::Alpha => t(ui, "1.00", theme::COMMAND_FIXED),
                    Piece::Link(f) => link(ui, vs, f),
                }
            }
        });
    }
}

/// The colour of a piece of the listing's text.
fn style_color(style: Style) -> Color32 {
    match style {
        Style::Code => theme::COMMAND_CODE,
        Style::Keyword => theme::COMMAND_KEYWORD,
        Style::Comment => theme::COMMAND_COMMENT,
        Style::Dim => theme::COMMAND_DIM,
    }
}
