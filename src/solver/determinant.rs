//! The flutter matrix and its determinant (Namini et al. 1992, eq. 15).

use crate::aero::system::FlutterSystem;
use num_complex::Complex64;

/// Reusable buffers for one solver thread: no allocation per iteration.
#[derive(Debug, Clone)]
pub struct Workspace {
    /// Real and imaginary parts of the flutter matrix, row-major, in
    /// separate arrays: the aerodynamic sums are accumulated in them and the
    /// LU works on them in place (its row updates then vectorize).
    re: Vec<f64>,
    im: Vec<f64>,
}

impl Workspace {
    pub fn new(m: usize) -> Self {
        Workspace {
            re: vec![0.0; m * m],
            im: vec![0.0; m * m],
        }
    }
}

/// Fill `ws.re`, `ws.im` with the flutter matrix of eq. 15 at speed `u` and
/// complex reduced frequency `p`, the aerodynamic matrices taken at K = `k`:
///
/// F = Mg (U/B)² p² + Dg (U/B) p + Kg − ½ρU² (Ags(K) + (iK/B) Agd(K)),
///
/// each row i divided by Kg_i so that F = I at U = 0, p = 0 and |det F| is
/// scale-free (the paper's tolerance on |F| depended on units). Ags and Agd
/// are summed in place, then scaled: no intermediate matrices.
pub fn fill_matrix(sys: &FlutterSystem, u: f64, p: Complex64, k: f64, ws: &mut Workspace) {
    let m = sys.m();
    let s = u / sys.b;
    let q = 0.5 * sys.rho * u * u;
    let kb = k / sys.b;
    sys.aero_into_slices(k, &mut ws.re, &mut ws.im);
    // F_ij = (−q·Qs_ij, −q·(K/B)·Qd_ij) / Kg_i, plus the structural terms on
    // the diagonal, row by row without a branch per entry
    let (nq, nqkb) = (-q, -q * kb);
    let rows = ws.re.chunks_exact_mut(m).zip(ws.im.chunks_exact_mut(m));
    for (i, (re, im)) in rows.enumerate() {
        let mode = &sys.modes[i];
        let inv = 1.0 / mode.kg();
        let mut v = Complex64::new(nq * re[i], nqkb * im[i]);
        for (x, y) in re.iter_mut().zip(im.iter_mut()) {
            *x = nq * *x * inv;
            *y = nqkb * *y * inv;
        }
        v += mode.generalized_mass * s * s * p * p + mode.dg() * s * p + mode.kg();
        let d = v * inv;
        (re[i], im[i]) = (d.re, d.im);
    }
}

/// Determinant of the m×m complex matrix in `mat` (destroyed) by LU with
/// partial pivoting.
///
/// The elimination works on row slices (no index arithmetic or bounds checks
/// in the inner loop); the arithmetic, and so the result, is bit for bit that
/// of the textbook triple loop.
pub fn determinant_in_place(mat: &mut [Complex64], m: usize) -> Complex64 {
    let mut re: Vec<f64> = mat[..m * m].iter().map(|z| z.re).collect();
    let mut im: Vec<f64> = mat[..m * m].iter().map(|z| z.im).collect();
    determinant_split(&mut re, &mut im, m)
}

/// Determinant of the m×m complex matrix with real parts `re` and imaginary
/// parts `im` (row-major, both destroyed), by LU with partial pivoting. The
/// same operations in the same order as complex arithmetic
/// ((a+bi)(c+di) = (ac − bd) + (ad + bc)i), on split arrays.
pub fn determinant_split(re: &mut [f64], im: &mut [f64], m: usize) -> Complex64 {
    let zero = Complex64::new(0.0, 0.0);
    let mut det = Complex64::new(1.0, 0.0);
    let (re, im) = (&mut re[..m * m], &mut im[..m * m]);
    for c in 0..m {
        let mut piv = c;
        let mut best = re[c * m + c] * re[c * m + c] + im[c * m + c] * im[c * m + c];
        for r in c + 1..m {
            let v = re[r * m + c] * re[r * m + c] + im[r * m + c] * im[r * m + c];
            if v > best {
                best = v;
                piv = r;
            }
        }
        if best == 0.0 {
            return zero;
        }
        let (rtop, rbot) = re.split_at_mut((c + 1) * m);
        let (itop, ibot) = im.split_at_mut((c + 1) * m);
        let (prow_r, prow_i) = (&mut rtop[c * m..], &mut itop[c * m..]);
        if piv != c {
            let k = (piv - c - 1) * m;
            prow_r.swap_with_slice(&mut rbot[k..k + m]);
            prow_i.swap_with_slice(&mut ibot[k..k + m]);
            det = -det;
        }
        let d = Complex64::new(prow_r[c], prow_i[c]);
        det *= d;
        if rbot.is_empty() {
            break; // last column: no rows left to eliminate
        }
        let inv = 1.0 / d;
        let (tr, ti) = (&prow_r[c + 1..], &prow_i[c + 1..]);
        for (xr, xi) in rbot.chunks_exact_mut(m).zip(ibot.chunks_exact_mut(m)) {
            let f = Complex64::new(xr[c], xi[c]) * inv;
            if f == zero {
                continue;
            }
            row_update(&mut xr[c + 1..], &mut xi[c + 1..], tr, ti, f.re, f.im);
        }
    }
    det
}

/// x ← x − f·t on split arrays: xr −= fr·tr − fi·ti, xi −= fr·ti + fi·tr.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
fn row_update(xr: &mut [f64], xi: &mut [f64], tr: &[f64], ti: &[f64], fr: f64, fi: f64) {
    for (((xr, xi), &tr), &ti) in xr.iter_mut().zip(xi.iter_mut()).zip(tr).zip(ti) {
        *xr -= fr * tr - fi * ti;
        *xi -= fr * ti + fi * tr;
    }
}

/// The same with wasm SIMD, two columns at a time: the same operations in the
/// same order (wasm has no fused multiply-add), so the same bits.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn row_update(xr: &mut [f64], xi: &mut [f64], tr: &[f64], ti: &[f64], fr: f64, fi: f64) {
    use core::arch::wasm32::*;
    let n = xr.len().min(xi.len()).min(tr.len()).min(ti.len());
    let pairs = n / 2 * 2;
    let (vfr, vfi) = (f64x2_splat(fr), f64x2_splat(fi));
    let mut j = 0;
    while j < pairs {
        // SAFETY: j + 1 < n ≤ the length of each slice, and wasm loads and
        // stores need no alignment
        unsafe {
            let a = v128_load(tr.as_ptr().add(j) as *const v128);
            let b = v128_load(ti.as_ptr().add(j) as *const v128);
            let pr = xr.as_mut_ptr().add(j) as *mut v128;
            let pi = xi.as_mut_ptr().add(j) as *mut v128;
            let re = f64x2_sub(f64x2_mul(vfr, a), f64x2_mul(vfi, b));
            let im = f64x2_add(f64x2_mul(vfr, b), f64x2_mul(vfi, a));
            v128_store(pr, f64x2_sub(v128_load(pr), re));
            v128_store(pi, f64x2_sub(v128_load(pi), im));
        }
        j += 2;
    }
    if pairs < n {
        xr[j] -= fr * tr[j] - fi * ti[j];
        xi[j] -= fr * ti[j] + fi * tr[j];
    }
}

/// The normalised flutter determinant F(p) at speed `u` with K = Im p (eq. 15).
pub fn flutter_determinant(
    sys: &FlutterSystem,
    u: f64,
    p: Complex64,
    ws: &mut Workspace,
) -> Complex64 {
    fill_matrix(sys, u, p, p.im, ws);
    determinant_split(&mut ws.re, &mut ws.im, sys.m())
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
