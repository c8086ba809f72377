//! How the instruments and the handout write numbers: a [`NumberFormat`] of so many
//! significant digits, handed to whatever writes them.

use glam::DVec3;

/// Significant digits of the numbers the instruments show, unless the user asks for more.
pub const DEFAULT_DIGITS: usize = 3;

/// The most significant digits a user can ask for.
pub const MAX_DIGITS: usize = 10;

/// Numbers written with a number of significant digits, 1 to [`MAX_DIGITS`]
/// ([`DEFAULT_DIGITS`] by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct NumberFormat {
    digits: usize,
}

impl Default for NumberFormat {
    fn default() -> Self {
        NumberFormat { digits: DEFAULT_DIGITS }
    }
}

impl NumberFormat {
    /// `digits` significant digits, clamped to 1–[`MAX_DIGITS`].
    pub fn new(digits: usize) -> Self {
        NumberFormat {
            digits: digits.clamp(1, MAX_DIGITS),
        }
    }

    /// The significant digits, 1 to [`MAX_DIGITS`].
    pub fn digits(self) -> usize {
        self.digits
    }

    /// `x` with this format's significant digits ([`fmt_sig`]).
    pub fn num(self, x: f64) -> String {
        fmt_sig(x, self.digits)
    }

    /// A vector as `(x, y, z)`, each with [`NumberFormat::num`].
    pub fn vec(self, v: DVec3) -> String {
        format!("({}, {}, {})", self.num(v.x), self.num(v.y), self.num(v.z))
    }

    /// An exponent: whole numbers without decimals, others as [`NumberFormat::num`].
    pub fn exp(self, e: f64) -> String {
        if e.fract() == 0.0 && e.abs() < 1e15 {
            format!("{e:.0}")
        } else {
            self.num(e)
        }
    }
}

/// `x` with `digits` significant digits: fixed-point from 1e-4 to below 1e6 (`0.907`,
/// `1.17`, `32.0`, `0.000123`), else scientific (`1.23e-7`); zero as `0` with the digits'
/// places (`0.00`); no negative zero. Not-a-number and infinities as Rust writes them.
pub fn fmt_sig(x: f64, digits: usize) -> String {
    let digits = digits.clamp(1, MAX_DIGITS);
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    let s = if a == 0.0 {
        format!("{:.*}", digits - 1, 0.0)
    } else if (1e-4..1e6).contains(&a) {
        let mag = a.log10().floor() as i32;
        let places = (digits as i32 - 1 - mag).max(0) as usize;
        let s = format!("{x:.places$}");
        // Rounding up may add a digit (9.996 → 10.00): one place fewer then.
        let rounded: f64 = s.parse().unwrap_or(x);
        if places > 0 && rounded.abs() >= 10f64.powi(mag + 1) {
            format!("{x:.*}", places - 1)
        } else {
            s
        }
    } else {
        format!("{x:.*e}", digits - 1)
    };
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// The angle whose cosine is `c`, in whole degrees and tenths: `57.3°`.
pub fn fmt_deg(c: f64) -> String {
    format!("{:.1}°", c.clamp(-1.0, 1.0).acos().to_degrees())
}

#[cfg(test)]
mod tests {
    use super::fmt_sig;

    #[test]
    fn significant_digits() {
        for (x, d, want) in [
            (0.907_012, 3, "0.907"),
            (1.1737, 3, "1.17"),
            (1.1769, 3, "1.18"),
            (32.0, 3, "32.0"),
            (0.0, 3, "0.00"),
            (-0.0001, 2, "-0.00010"),
            (-0.000_000_4, 3, "-4.00e-7"),
            (9.996, 3, "10.0"),
            (0.09996, 3, "0.100"),
            (123_456.0, 3, "123456"),
            (2.5e6, 3, "2.50e6"),
            (-1e-12, 1, "-1e-12"),
            (1.1737, 5, "1.1737"),
        ] {
            assert_eq!(fmt_sig(x, d), want, "{x} to {d} digits");
        }
        // No negative zero.
        assert_eq!(fmt_sig(-0.0, 3), "0.00");
        assert_eq!(fmt_sig(-0.00004, 1), "-4e-5");
    }
}
