//! The cells of Nate Robins' lightmaterial and lightposition tutors (each cell's range, default
//! and drag step), shipped in `assets/nate-tutor-cells.tsv` and compiled in, and how a cell is
//! edited ([`CellSpec`]).

use std::sync::OnceLock;

const TABLE: &str = include_str!("../../../../assets/nate-tutor-cells.tsv");

/// How a drag moves a number.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Scale {
    /// `step` per point dragged.
    #[default]
    Linear,
    /// `ln(1 + v)` moves by `step` per point dragged: an exponent from 0 to 1e4 in about 300
    /// points, and the same feel at 2 as at 2000.
    Log,
}

/// How one cell is edited: its allowed range, its default, how much one dragged point
/// changes it, and how many decimals it is shown with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellSpec {
    /// Smallest value a drag can reach.
    pub min: f64,
    /// Largest value a drag can reach.
    pub max: f64,
    /// Value restored by a double-click.
    pub default: f64,
    /// Change per point dragged.
    pub step: f64,
    /// Decimals shown.
    pub decimals: usize,
    /// How a drag moves it.
    pub scale: Scale,
}

impl CellSpec {
    /// A cell spec from its parts.
    pub const fn new(min: f64, max: f64, default: f64, step: f64, decimals: usize) -> Self {
        Self {
            min,
            max,
            default,
            step,
            decimals,
            scale: Scale::Linear,
        }
    }

    /// The same range dragged on a logarithmic scale, `step` in `ln(1 + v)` per point.
    pub const fn log(self, step: f64) -> Self {
        Self {
            step,
            scale: Scale::Log,
            ..self
        }
    }

    /// The same spec over `[min, max]` (Nate's step and decimals, the model's range).
    pub const fn within(self, min: f64, max: f64) -> Self {
        Self { min, max, ..self }
    }

    /// The value a drag of `points` (upwards positive) makes of `start`, clamped to the range.
    pub fn dragged(&self, start: f64, points: f64) -> f64 {
        let v = match self.scale {
            Scale::Linear => start + points * self.step,
            Scale::Log => (start.max(0.0).ln_1p() + points * self.step).exp_m1(),
        };
        self.clamp(v)
    }

    /// `v` clamped to the range (NaN becomes the default).
    pub fn clamp(&self, v: f64) -> f64 {
        if v.is_nan() {
            self.default
        } else {
            v.clamp(self.min, self.max)
        }
    }

    /// `v` formatted with this spec's decimals.
    pub fn format(&self, v: f64) -> String {
        format!("{v:.*}", self.decimals)
    }
}

/// One cell of a tutor, a row of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct TutorCell {
    /// `lightmaterial.c` or `lightposition.c`.
    pub file: String,
    /// The C array (or scalar) name, e.g. `light_pos`.
    pub array: String,
    /// Index in the array; `None` for scalars.
    pub index: Option<usize>,
    /// The numbers.
    pub spec: CellSpec,
}

/// Every cell of the shipped table.
pub fn tutor_cells() -> &'static [TutorCell] {
    static ROWS: OnceLock<Vec<TutorCell>> = OnceLock::new();
    ROWS.get_or_init(|| parse(TABLE))
}

/// The spec of the cell `array[index]` in `file`, if the table has it.
pub fn find(file: &str, array: &str, index: Option<usize>) -> Option<CellSpec> {
    tutor_cells()
        .iter()
        .find(|r| r.file == file && r.array == array && r.index == index)
        .map(|r| r.spec)
}

fn parse(text: &str) -> Vec<TutorCell> {
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with('#') || line.starts_with("file\t") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() < 8 {
            continue;
        }
        let num = |i: usize| f[i].trim().parse::<f64>().ok();
        let (Some(min), Some(max), Some(default), Some(step)) = (num(3), num(4), num(5), num(6)) else {
            continue;
        };
        let decimals = f[7]
            .trim()
            .trim_start_matches("%.")
            .trim_end_matches('f')
            .parse()
            .unwrap_or(2);
        let index = f[2].trim().parse().ok();
        out.push(TutorCell {
            file: f[0].to_string(),
            array: f[1].to_string(),
            index,
            spec: CellSpec::new(min, max, default, step, decimals),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_read() {
        assert!(tutor_cells().len() >= 60, "{}", tutor_cells().len());
        let s = find("lightmaterial.c", "spot_cutoff", None).expect("spot_cutoff row");
        assert_eq!((s.min, s.max, s.default, s.step, s.decimals), (0.0, 91.0, 91.0, 1.0, 0));
        let p = find("lightmaterial.c", "light_pos", Some(0)).expect("light_pos[0]");
        assert_eq!(
            (p.min, p.max, p.default, p.step, p.decimals),
            (-5.0, 5.0, -2.0, 0.01, 2)
        );
    }
}
