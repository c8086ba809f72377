//! The keyboard shortcuts: the keys pressed this frame, as [`Action`]s in the order the shell
//! applies them (open, save, undo, redo first, then the keys).

use std::path::PathBuf;

use egui::{Key, Modifiers};

use super::action::{Action, StepMove, View};

/// What decides which keys are taken.
pub struct Modes<'a> {
    /// A lesson is open (the arrows, PageUp / PageDown, Home and End step it).
    pub in_lesson: bool,
    /// Presentation mode is on (Tab and h show the panels).
    pub presenting: bool,
    /// The scene file path of the files tab (Ctrl+O opens it, Ctrl+S saves to it).
    pub scene_path: &'a str,
}

/// Takes this frame's shortcuts from `ctx`'s input (a text field being edited keeps its keys).
pub fn read(ctx: &egui::Context, modes: Modes<'_>) -> Vec<Action> {
    let typing = ctx.egui_wants_keyboard_input();
    let editing = ctx.text_edit_focused();
    let (mut open, mut save, mut undo, mut redo) = (false, false, false, false);
    let mut pressed = Vec::new();
    ctx.input_mut(|i| {
        open = i.consume_key(Modifiers::COMMAND, Key::O);
        save = i.consume_key(Modifiers::COMMAND, Key::S);
        // A text field keeps its own undo. Shift+Z first: Ctrl+Z alone matches it too.
        if !editing {
            redo = i.consume_key(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z)
                || i.consume_key(Modifiers::COMMAND, Key::Y);
            undo = !redo && i.consume_key(Modifiers::COMMAND, Key::Z);
        }
        if i.key_pressed(Key::F1) {
            pressed.push(Key::F1);
        }
        if !editing && i.consume_key(Modifiers::NONE, Key::F5) {
            pressed.push(Key::F5);
        }
        if !editing && modes.in_lesson && !i.modifiers.command && !i.modifiers.alt {
            for k in [
                Key::ArrowRight,
                Key::PageDown,
                Key::ArrowLeft,
                Key::PageUp,
                Key::Home,
                Key::End,
            ] {
                if i.consume_key(Modifiers::NONE, k) {
                    pressed.push(k);
                }
            }
        }
        if !editing && modes.presenting {
            for k in [Key::Tab, Key::H] {
                if i.consume_key(Modifiers::NONE, k) {
                    pressed.push(k);
                }
            }
        }
        // Esc in a text field leaves the field (egui's), and only that.
        if !editing && i.key_pressed(Key::Escape) {
            pressed.push(Key::Escape);
        }
        if !typing && !i.modifiers.command && !i.modifiers.alt {
            for k in [
                Key::Questionmark,
                Key::R,
                Key::Num1,
                Key::Num2,
                Key::Num3,
                Key::M,
                Key::V,
                Key::T,
            ] {
                if i.key_pressed(k) {
                    pressed.push(k);
                }
            }
        }
    });
    let path = || PathBuf::from(modes.scene_path.trim());
    let mut actions = Vec::new();
    if open {
        actions.push(Action::OpenScene(path()));
    }
    if save {
        actions.push(Action::SaveScene(path()));
    }
    if undo {
        actions.push(Action::Undo);
    }
    if redo {
        actions.push(Action::Redo);
    }
    actions.extend(pressed.into_iter().filter_map(|k| {
        Some(match k {
            Key::F1 | Key::Questionmark => Action::ToggleHelp,
            Key::Escape => Action::Escape,
            Key::F5 => Action::Present(!modes.presenting),
            Key::ArrowRight | Key::PageDown => Action::Step(StepMove::Next),
            Key::ArrowLeft | Key::PageUp => Action::Step(StepMove::Previous),
            Key::Home => Action::Step(StepMove::First),
            Key::End => Action::Step(StepMove::Last),
            Key::Tab | Key::H => Action::TogglePresentationPanels,
            Key::R => Action::Reset,
            Key::Num1 => Action::ToggleView(View::Screen),
            Key::Num2 => Action::ToggleView(View::World),
            Key::Num3 => Action::ToggleView(View::Command),
            Key::M => Action::SwitchModel,
            Key::V => Action::SwitchShading,
            Key::T => Action::NextTerm,
            _ => return None,
        })
    }));
    actions
}
