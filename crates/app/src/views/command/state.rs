//! What the command view holds: the drag in progress, the cells under the pointer and edited
//! last, where each cell was drawn, the colours' links, and the listing "Copy as C" copies.

use std::collections::HashMap;

use lightlab_model::fields::Cell;
use lightlab_model::scene::Scene;
use lightlab_teach::gl_code;

/// A drag in progress on one cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edit {
    /// The cell being dragged.
    pub cell: Cell,
    /// Its value when the drag started.
    pub start: f64,
    /// Height of the pointer when the button went down (the drag is measured from it).
    pub origin_y: f32,
    /// The channels that move with it (a linked colour: its three channels and their values
    /// when the drag started), each by the same amount.
    pub linked: Option<[(Cell, f64); 3]>,
}

/// The command view's own state: the drag in progress, the cell under the pointer and the
/// one edited last, and where each cell was drawn.
#[derive(Default)]
pub struct CommandView {
    /// The cell being dragged.
    pub edit: Option<Edit>,
    /// The cell under the pointer this frame.
    pub hover: Option<Cell>,
    /// The cell under the pointer last frame (drawn highlighted).
    pub hover_prev: Option<Cell>,
    /// The cell edited last (its explanation stays on the bottom line).
    pub last: Option<Cell>,
    /// Where each cell was drawn this frame (tests press and drag them).
    pub cell_rects: HashMap<Cell, egui::Rect>,
    /// Whether the view is switched on but left out this frame for lack of room.
    pub hidden: bool,
    /// While hidden: what says so, with the remedies that would bring it back.
    pub hidden_hint: Option<String>,
    /// Where the view was drawn this frame (`None` when it was not).
    pub rect: Option<egui::Rect>,
    /// Colours linked or unlinked by hand, by their red channel's cell; the others are linked
    /// while their three channels are equal.
    pub links: HashMap<Cell, bool>,
    /// Where each colour's link switch was drawn this frame, by its red channel's cell.
    pub link_rects: HashMap<Cell, egui::Rect>,
    /// The fields an open exercise lets change (the shell sets it each frame): the others'
    /// cells are dimmed and cannot be dragged.
    pub locks: crate::locks::Locks,
    /// The cell being typed in (Enter on a focused cell): the cell and the text so far.
    pub typing: Option<(Cell, String)>,
    /// The cell with the keyboard focus this frame.
    pub focused: Option<Cell>,
    /// Each cell's widget id (the focus goes back to it after typing).
    pub(super) cell_ids: HashMap<Cell, egui::Id>,
    /// The scene's name as the title bar shows it (the shell sets it each frame): named in the
    /// listing that "Copy as C" puts on the clipboard.
    pub scene_name: String,
    /// Whether the listing was copied and nothing has been pointed at since (the bottom line
    /// says so).
    pub copied: bool,
}

impl CommandView {
    /// What "Copy as C" puts on the clipboard: the listing as a C function, exactly what
    /// `lightlab code FILE` prints for the scene's file. A scene opened from a file or a
    /// shipped scene is named by its file, `NAME.toml`; the built-in default scene by its name.
    pub fn c_listing(&self, scene: &Scene) -> String {
        let name = if self.scene_name == crate::state::DEFAULT_SCENE_NAME {
            self.scene_name.clone()
        } else {
            format!("{}.toml", self.scene_name)
        };
        gl_code::to_c(scene, &name)
    }

    /// Whether the colour of `group` moves as one: as switched by hand, else while its three
    /// channels are equal.
    pub fn linked(&self, group: [Cell; 3], scene: &Scene) -> bool {
        self.links.get(&group[0]).copied().unwrap_or_else(|| {
            let v = group.map(|f| f.get(scene));
            v[0] == v[1] && v[1] == v[2]
        })
    }
}
