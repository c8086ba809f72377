//! Which illumination model a scene is lit with.

use serde::{Deserialize, Serialize};

/// Which illumination model to evaluate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The lecture's model (Hearn & Baker): `I = ke + ka·Ia + Σ f_rad·f_ang·(kd·Il·(N·L) +
    /// ks·Il·(V·R)^ns)` with the Phong reflection vector `R = 2(N·L)N − L`.
    #[default]
    Textbook,
    /// OpenGL 1.x fixed-function lighting: `ke + ka·Ia + Σ att·spot·(Ka·La + (N·L)·Kd·Ld +
    /// f·(N·H)^s·Ks·Ls)`, Blinn half vector `H = normalize(L + V)`, per-light ambient.
    #[serde(rename = "opengl")]
    OpenGl,
}

impl Model {
    /// The scene-file spelling: `"textbook"` or `"opengl"`.
    pub fn name(self) -> &'static str {
        match self {
            Model::Textbook => "textbook",
            Model::OpenGl => "opengl",
        }
    }
}
