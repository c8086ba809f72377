//! Explorer tests: egui_kittest drives the app on wgpu (widgets, views, instruments, lessons, undo, UI scale).

mod accessibility;
mod cleared_window;
mod common;
mod dock;
mod editing;
mod exercises;
mod explorer;
mod factors;
mod field_rows;
mod instruments;
mod lesson_room;
mod lessons;
mod lights_tab;
mod narrow_dock;
mod preview;
mod quality;
mod scale;
mod shading_overlays;
mod ui_paint;
mod undo;
mod world_handles;
