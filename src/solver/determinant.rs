//! The flutter matrix and its determinant (Namini et al. 1992, eq. 15).

use crate::aero::system::{AeroMatrices, FlutterSystem};
use num_complex::Complex64;

/// Reusable buffers for one solver thread: no allocation per iteration.
#[derive(Debug, Clone)]
pub struct Workspace {
    pub aero: AeroMatrices,
    pub mat: Vec<Complex64>,
    /// K at which `aero` was last evaluated (NaN = never).
    aero_k: f64,
}

impl Workspace {
    pub fn new(m: usize) -> Self {
        Workspace {
            aero: AeroMatrices::zeros(m),
            mat: vec![Complex64::new(0.0, 0.0); m * m],
            aero_k: f64::NAN,
        }
    }

    /// Generalized aerodynamic matrices at K, reusing the last evaluation.
    pub fn aero_at(&mut self, sys: &FlutterSystem, k: f64) -> &AeroMatrices {
        if self.aero_k != k {
            sys.aero_into(k, &mut self.aero);
            self.aero_k = k;
        }
        &self.aero
    }
}

/// Fill `ws.mat` with the flutter matrix of eq. 15 at speed `u` and complex
/// reduced frequency `p`, the aerodynamic matrices taken at K = `k`:
///
/// F = Mg (U/B)² p² + Dg (U/B) p + Kg − ½ρU² (Ags(K) + (iK/B) Agd(K)),
///
/// each row i divided by Kg_i so that F = I at U = 0, p = 0 and |det F| is
/// scale-free (the paper's tolerance on |F| depended on units).
pub fn fill_matrix(sys: &FlutterSystem, u: f64, p: Complex64, k: f64, ws: &mut Workspace) {
    let m = sys.m();
    let s = u / sys.b;
    let q = 0.5 * sys.rho * u * u;
    let kb = k / sys.b;
    ws.aero_at(sys, k);
    let aero = &ws.aero;
    // same operations as v = (−q·Qs_ij, −q·(K/B)·Qd_ij), v += diagonal term,
    // F_ij = v / Kg_i, in row slices without a branch per entry
    let (nq, nqkb) = (-q, -q * kb);
    let rows = ws
        .mat
        .chunks_exact_mut(m)
        .zip(aero.qs.chunks_exact(m).zip(aero.qd.chunks_exact(m)));
    for (i, (row, (qs, qd))) in rows.enumerate() {
        let mode = &sys.modes[i];
        let inv = 1.0 / mode.kg();
        for ((x, &a), &b) in row.iter_mut().zip(qs).zip(qd) {
            *x = Complex64::new(nq * a, nqkb * b) * inv;
        }
        let mut v = Complex64::new(nq * qs[i], nqkb * qd[i]);
        v += mode.generalized_mass * s * s * p * p + mode.dg() * s * p + mode.kg();
        row[i] = v * inv;
    }
}

/// Determinant of the m×m complex matrix in `mat` (destroyed) by LU with
/// partial pivoting.
///
/// The elimination works on row slices (no index arithmetic or bounds checks
/// in the inner loop); the arithmetic, and so the result, is bit for bit that
/// of the textbook triple loop.
pub fn determinant_in_place(mat: &mut [Complex64], m: usize) -> Complex64 {
    let zero = Complex64::new(0.0, 0.0);
    let mut det = Complex64::new(1.0, 0.0);
    let mat = &mut mat[..m * m];
    for c in 0..m {
        let mut piv = c;
        let mut best = mat[c * m + c].norm_sqr();
        for r in c + 1..m {
            let v = mat[r * m + c].norm_sqr();
            if v > best {
                best = v;
                piv = r;
            }
        }
        if best == 0.0 {
            return zero;
        }
        let (top, bottom) = mat.split_at_mut((c + 1) * m);
        let prow = &mut top[c * m..];
        if piv != c {
            let other = &mut bottom[(piv - c - 1) * m..(piv - c) * m];
            prow.swap_with_slice(other);
            det = -det;
        }
        let d = prow[c];
        det *= d;
        if bottom.is_empty() {
            break; // last column: no rows left to eliminate
        }
        let inv = 1.0 / d;
        let pivot_tail = &prow[c + 1..];
        for row in bottom.chunks_exact_mut(m) {
            let f = row[c] * inv;
            if f == zero {
                continue;
            }
            for (x, &t) in row[c + 1..].iter_mut().zip(pivot_tail) {
                *x -= f * t;
            }
        }
    }
    det
}

/// The normalised flutter determinant F(p) at speed `u` with K = Im p (eq. 15).
pub fn flutter_determinant(
    sys: &FlutterSystem,
    u: f64,
    p: Complex64,
    ws: &mut Workspace,
) -> Complex64 {
    fill_matrix(sys, u, p, p.im, ws);
    let m = sys.m();
    determinant_in_place(&mut ws.mat, m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn determinant_of_known_matrix() {
        let c = |r: f64, i: f64| Complex64::new(r, i);
        // [[1, 2i], [3, 4]] → 4 − 6i
        let mut a = vec![c(1.0, 0.0), c(0.0, 2.0), c(3.0, 0.0), c(4.0, 0.0)];
        let d = determinant_in_place(&mut a, 2);
        assert!((d - c(4.0, -6.0)).norm() < 1e-14);
        // permutation needs a pivot: [[0,1],[1,0]] → −1
        let mut b = vec![c(0.0, 0.0), c(1.0, 0.0), c(1.0, 0.0), c(0.0, 0.0)];
        assert!((determinant_in_place(&mut b, 2) - c(-1.0, 0.0)).norm() < 1e-15);
    }
}
