//! Member aerodynamic stiffness and damping matrices of a 12-DOF space-frame
//! member (Namini et al. 1992, eqs. 4-6), written out explicitly.
//!
//! DOFs in member axes (Fig. 1): at end i 1 = axial x, 2 = y (up, h = −q2),
//! 3 = z (lateral downwind, p = q3), 4 = rotation about x (α), 5, 6 =
//! rotations about y, z; 7-12 the same at end j. Half of the distributed load
//! acts at each end. Joint loads A = ½ρU²(As q + (1/U) Ad q̇).
//!
//! The solvers do not use these 12×12 matrices: they use the equivalent
//! shape integrals of [`crate::aero::system`], which are linear in the
//! derivatives and need no re-assembly per K. These matrices are the
//! reference that the tests check that shortcut against.

use super::coefficients::per_length;
use crate::derivatives::Values;

/// 12×12 matrix, row-major.
pub type Mat12 = [[f64; 12]; 12];

/// (As, Ad) in member axes for a member of length `length`, deck width `b`, at
/// reduced frequency `k`, derivatives in `simiu-scanlan`.
///
/// In the `namini1992` convention the non-zero terms are those of eqs. 5a-c and
/// 6a-f; e.g. As(2,4) = −B L K² H3*, Ad(4,4) = B³ L K A2*. With `simiu-scanlan`
/// values every term is half of that and the 18-derivative terms are added.
pub fn matrices(v: &Values, k: f64, b: f64, length: f64) -> (Mat12, Mat12) {
    let (cs, cd) = per_length(v, k, b);
    // local DOF index (0-based) of h, p, α within one end, with its sign
    // relative to q: h = −q2, p = q3, α = q4.
    let dof = [(1usize, -1.0), (2usize, 1.0), (3usize, 1.0)];
    let mut a_s = [[0.0; 12]; 12];
    let mut a_d = [[0.0; 12]; 12];
    for end in [0usize, 6] {
        for (a, &(ra, sa)) in dof.iter().enumerate() {
            for (bb, &(cb, sb)) in dof.iter().enumerate() {
                let w = 0.5 * length * sa * sb;
                a_s[end + ra][end + cb] = w * cs[a][bb];
                a_d[end + ra][end + cb] = w * cd[a][bb];
            }
        }
    }
    (a_s, a_d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::derivatives::{index_of, Convention};

    /// The paper's printed terms (eqs. 5-6), namini1992 values converted to
    /// simiu-scanlan before the call.
    #[test]
    fn reproduces_equations_5_and_6() {
        let (b, l, k) = (28.0, 12.5, 0.7);
        let mut nam = [0.0; 18];
        for (name, val) in [
            ("H1", -1.1),
            ("H2", 0.3),
            ("H3", -0.7),
            ("P1", -0.2),
            ("P2", 0.05),
            ("P3", 0.1),
            ("A1", 0.4),
            ("A2", 0.12),
            ("A3", 0.33),
        ] {
            nam[index_of(name).unwrap()] = val;
        }
        let ss = Values(nam.map(|x| Convention::Namini1992.convert(Convention::SimiuScanlan, x)));
        let (a_s, a_d) = matrices(&ss, k, b, l);
        let g = |n: &str| nam[index_of(n).unwrap()];
        let close = |x: f64, y: f64| (x - y).abs() < 1e-9 * (1.0 + y.abs());
        for e in [0, 6] {
            assert!(close(a_s[e + 1][e + 3], -b * l * k * k * g("H3")));
            assert!(close(a_s[e + 2][e + 3], b * l * k * k * g("P3")));
            assert!(close(a_s[e + 3][e + 3], b * b * l * k * k * g("A3")));
            assert!(close(a_d[e + 1][e + 1], b * l * k * g("H1")));
            assert!(close(a_d[e + 1][e + 3], -b * b * l * k * g("H2")));
            assert!(close(a_d[e + 2][e + 2], b * l * k * g("P1")));
            assert!(close(a_d[e + 2][e + 3], b * b * l * k * g("P2")));
            assert!(close(a_d[e + 3][e + 1], -b * b * l * k * g("A1")));
            assert!(close(a_d[e + 3][e + 3], b * b * b * l * k * g("A2")));
        }
        // nothing else is non-zero for the nine paper derivatives
        let nonzero = a_s
            .iter()
            .chain(a_d.iter())
            .flatten()
            .filter(|x| **x != 0.0)
            .count();
        assert_eq!(nonzero, 2 * 9);
    }
}
