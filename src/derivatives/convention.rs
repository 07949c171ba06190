//! The two flutter-derivative conventions (docs/method.md §1).

/// Reference force of a derivative table.
///
/// - `Namini1992`: L = ½ρU²(2B)[K H1* ḣ/U + K H2* Bα̇/U + K² H3* α], likewise D
///   with P1*-P3* and M = ½ρU²(2B²)[...] with A1*-A3* (Namini et al. 1992,
///   eqs. 1-3). Nine derivatives only.
/// - `SimiuScanlan`: ½ρU²B and ½ρU²B², 18 derivatives (Simiu & Scanlan 1996).
///
/// For the same forces a `Namini1992` derivative is half the `SimiuScanlan`
/// one; the sign conventions (h, L downward) are the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Convention {
    Namini1992,
    SimiuScanlan,
}

impl Convention {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "namini1992" => Some(Convention::Namini1992),
            "simiu-scanlan" => Some(Convention::SimiuScanlan),
            _ => None,
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Convention::Namini1992 => "namini1992",
            Convention::SimiuScanlan => "simiu-scanlan",
        }
    }

    /// Factor that turns a value in this convention into `simiu-scanlan`.
    pub fn to_simiu_scanlan(self) -> f64 {
        match self {
            Convention::Namini1992 => 2.0,
            Convention::SimiuScanlan => 1.0,
        }
    }

    /// Whether the derivative `name` (e.g. "H4") exists in this convention.
    pub fn defines(self, name: &str) -> bool {
        match self {
            Convention::SimiuScanlan => super::values::index_of(name).is_some(),
            Convention::Namini1992 => matches!(
                name,
                "H1" | "H2" | "H3" | "P1" | "P2" | "P3" | "A1" | "A2" | "A3"
            ),
        }
    }

    /// Convert one derivative value from `self` to `to`.
    pub fn convert(self, to: Convention, value: f64) -> f64 {
        value * self.to_simiu_scanlan() / to.to_simiu_scanlan()
    }
}
