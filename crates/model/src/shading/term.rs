use serde::{Deserialize, Serialize};

use super::{PointTerms, Rgb};

/// Which part of the model an image shows: the lecture's term-by-term views.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Term {
    /// Everything: emission + ambient + diffuse + specular.
    #[default]
    Full,
    /// `ke` only.
    Emission,
    /// `ka·Ia` (+ the lights' ambient terms in the OpenGL model).
    Ambient,
    /// Σ diffuse terms.
    Diffuse,
    /// Σ specular terms.
    Specular,
}

impl Term {
    pub const ALL: [Term; 5] = [Term::Full, Term::Emission, Term::Ambient, Term::Diffuse, Term::Specular];

    pub fn name(self) -> &'static str {
        match self {
            Term::Full => "full",
            Term::Emission => "emission",
            Term::Ambient => "ambient",
            Term::Diffuse => "diffuse",
            Term::Specular => "specular",
        }
    }

    /// The index used by the GPU shader's term selector (0 = full … 4 = specular).
    pub fn index(self) -> u32 {
        self as u32
    }
}

impl PointTerms {
    /// The selected term, unclamped.
    pub fn term(&self, t: Term) -> Rgb {
        match t {
            Term::Full => self.unclamped,
            Term::Emission => self.emission,
            Term::Ambient => self.ambient,
            Term::Diffuse => self.diffuse,
            Term::Specular => self.specular,
        }
    }
}
