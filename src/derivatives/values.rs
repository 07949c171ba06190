//! The 18 derivatives by name and their values at one reduced frequency
//! (`simiu-scanlan` convention, storage order H1..H6, P1..P6, A1..A6).

/// Names of the 18 derivatives in storage order: H1..H6, P1..P6, A1..A6.
pub const NAMES: [&str; 18] = [
    "H1", "H2", "H3", "H4", "H5", "H6", "P1", "P2", "P3", "P4", "P5", "P6", "A1", "A2", "A3", "A4",
    "A5", "A6",
];

/// Index of a derivative name (`"A2"` → 13), or None.
pub fn index_of(name: &str) -> Option<usize> {
    NAMES.iter().position(|n| *n == name)
}

/// The 18 derivative values at one reduced frequency, `simiu-scanlan`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Values(pub [f64; 18]);

impl Values {
    pub fn get(&self, name: &str) -> f64 {
        index_of(name).map(|i| self.0[i]).unwrap_or(0.0)
    }
}

/// Derivatives evaluated at one reduced frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluated {
    pub values: Values,
    /// True when a table was extrapolated beyond its reduced-velocity range.
    pub extrapolated: bool,
}
