//! Theodorsen's thin flat plate (Theodorsen 1934), elastic axis at mid-chord,
//! in the `simiu-scanlan` convention (docs/method.md §6).

use super::values::Values;
use std::f64::consts::PI;

/// Theodorsen's circulation function C(k) = F + iG at reduced frequency
/// k = bω/U based on the half chord b:
/// C(k) = H1⁽²⁾(k) / (H1⁽²⁾(k) + i H0⁽²⁾(k)), Hn⁽²⁾ = Jn − i Yn.
pub fn circulation(k: f64) -> (f64, f64) {
    let (j0, j1, y0, y1) = (libm::j0(k), libm::j1(k), libm::y0(k), libm::y1(k));
    // H1 = j1 - i y1 ; H0 = j0 - i y0 ; i H0 = y0 + i j0
    let (nr, ni) = (j1, -y1);
    let (dr, di) = (j1 + y0, j0 - y1);
    let den = dr * dr + di * di;
    ((nr * dr + ni * di) / den, (ni * dr - nr * di) / den)
}

/// The flat-plate derivatives at reduced frequency K = Bω/U (full chord B),
/// with C evaluated at k = K/2.
pub fn derivatives(big_k: f64) -> Values {
    let (f, g) = circulation(big_k / 2.0);
    let k = big_k;
    let mut v = [0.0; 18];
    v[0] = -2.0 * PI * f / k; // H1
    v[1] = -(PI / (2.0 * k)) * (1.0 + f + 4.0 * g / k); // H2
    v[2] = -(PI / (k * k)) * (2.0 * f - g * k / 2.0); // H3
    v[3] = (PI / 2.0) * (1.0 + 4.0 * g / k); // H4
    v[12] = PI * f / (2.0 * k); // A1
    v[13] = -(PI / (8.0 * k)) * (1.0 - f - 4.0 * g / k); // A2
    v[14] = (PI / (2.0 * k * k)) * (k * k / 32.0 + f - g * k / 4.0); // A3
    v[15] = -PI * g / (2.0 * k); // A4
    Values(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tabulated C(k) (Theodorsen 1934; Bisplinghoff, Ashley & Halfman 1955,
    /// Table 5-1): k = 0.1 → F = 0.8319, G = −0.1723; k = 0.5 → 0.5979, −0.1507;
    /// k = 1.0 → 0.5394, −0.1003.
    #[test]
    fn circulation_matches_published_values() {
        for (k, f, g) in [
            (0.1, 0.8319, -0.1723),
            (0.5, 0.5979, -0.1507),
            (1.0, 0.5394, -0.1003),
        ] {
            let (fc, gc) = circulation(k);
            assert!((fc - f).abs() < 2e-4, "F({k}) = {fc}, expected {f}");
            assert!((gc - g).abs() < 2e-4, "G({k}) = {gc}, expected {g}");
        }
    }

    #[test]
    fn circulation_limits() {
        let (f, g) = circulation(1e-6);
        assert!((f - 1.0).abs() < 1e-4 && g.abs() < 1e-4);
        let (f, g) = circulation(200.0);
        assert!((f - 0.5).abs() < 1e-3 && g.abs() < 1e-2);
    }
}
