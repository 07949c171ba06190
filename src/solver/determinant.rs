//! The flutter matrix and its determinant (Namini et al. 1992, eq. 15).

use crate::aero::coefficients::per_length;
use crate::aero::family_blocks::NONE;
use crate::aero::system::{AeroGroup, FlutterSystem};
use crate::lanes::{padded, Lanes};
use num_complex::Complex64;

/// Reusable buffers for one solver thread: no allocation per iteration.
#[derive(Debug, Clone)]
pub struct Workspace {
    /// Real and imaginary parts of the flutter matrix, row-major with row
    /// stride [`Self::stride`], in separate arrays: the aerodynamic sums are
    /// accumulated in them and the LU works on them in place, two columns
    /// at a time.
    re: Vec<f64>,
    im: Vec<f64>,
    /// m rounded up to even ([`padded`]); the column past an odd m is zero.
    stride: usize,
    /// The coefficient rows of [`fill_by_families`], per group 3 real, then
    /// 3 imaginary rows of `stride`.
    coef: Vec<f64>,
    /// 1/Kg_i of each row.
    inv: Vec<f64>,
}

impl Workspace {
    pub fn new(m: usize) -> Self {
        let stride = padded(m);
        Workspace {
            re: vec![0.0; m * stride],
            im: vec![0.0; m * stride],
            stride,
            coef: vec![0.0; 6 * stride],
            inv: Vec::with_capacity(m),
        }
    }

    /// The determinant of the m×m matrix last filled (by [`fill_matrix`] or
    /// [`fill_families`]), by the LU of [`determinant_split`] in place.
    pub fn determinant(&mut self, m: usize) -> Complex64 {
        determinant_split(&mut self.re, &mut self.im, m, self.stride)
    }
}

/// Fill `ws.re`, `ws.im` with the flutter matrix of eq. 15 at speed `u` and
/// complex reduced frequency `p`, the aerodynamic matrices taken at K = `k`:
///
/// F = Mg (U/B)² p² + Dg (U/B) p + Kg − ½ρU² (Ags(K) + (iK/B) Agd(K)),
///
/// each row i divided by Kg_i so that F = I at U = 0, p = 0 and |det F| is
/// scale-free (the paper's tolerance on |F| depended on units). Ags and Agd
/// are summed in place, then scaled: no intermediate matrices. This is the
/// general form; [`flutter_determinant`] uses [`fill_by_families`] when the
/// modes allow it.
pub fn fill_matrix(sys: &FlutterSystem, u: f64, p: Complex64, k: f64, ws: &mut Workspace) {
    let m = sys.m();
    let s = u / sys.b;
    let q = 0.5 * sys.rho * u * u;
    let kb = k / sys.b;
    let n = ws.stride;
    sys.aero_into_rows(k, &mut ws.re, &mut ws.im, n);
    // F_ij = (−q·Qs_ij, −q·(K/B)·Qd_ij) / Kg_i, plus the structural terms on
    // the diagonal, row by row without a branch per entry
    let (nq, nqkb) = (-q, -q * kb);
    let rows = ws.re.chunks_exact_mut(n).zip(ws.im.chunks_exact_mut(n));
    for (i, (re, im)) in rows.take(m).enumerate() {
        let (re, im) = (&mut re[..m], &mut im[..m]);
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

/// [`fill_matrix`] when every mode moves in one degree of freedom, with the
/// same families in every aerodynamic group ([`FamilyBlocks`]): row i is
/// Σ_groups (coefficients of row family a over the columns' families) ×
/// (integrals of row i) × 1/Kg_i, the factors −½ρU² and −½ρU²K/B taken into
/// the coefficient rows, two columns at a time over whole rows, two groups
/// at a time, the first written over the row: no zero fill, no per-entry
/// index, no scaling pass. False (nothing written) when the system is not of
/// that form. Entries differ from [`fill_matrix`]'s at round-off (the
/// scales are applied to each term rather than to the sum).
///
/// [`FamilyBlocks`]: crate::aero::family_blocks::FamilyBlocks
fn fill_by_families(sys: &FlutterSystem, u: f64, p: Complex64, k: f64, ws: &mut Workspace) -> bool {
    sys.m() >= FAMILIES_FROM && fill_families(sys, u, p, k, ws)
}

/// [`fill_by_families`] whatever the number of modes (public for the check
/// in tests/solver_steps.rs that both fills give one determinant).
pub fn fill_families(
    sys: &FlutterSystem,
    u: f64,
    p: Complex64,
    k: f64,
    ws: &mut Workspace,
) -> bool {
    let Some(first) = sys.groups.first().and_then(|g| g.integrals.family_blocks()) else {
        return false;
    };
    let same = |g: &AeroGroup| {
        g.integrals
            .family_blocks()
            .is_some_and(|b| b.family == first.family)
    };
    if !sys.groups.iter().all(same) {
        return false;
    }
    let n = ws.stride;
    let family = &first.family;
    let q = 0.5 * sys.rho * u * u;
    let kb = k / sys.b;
    let Workspace {
        re, im, coef, inv, ..
    } = ws;
    // per group, 6 rows of n: coef[a·n + j] = −q·Cs[a][b_j] and
    // coef[(3 + a)·n + j] = −q(K/B)·Cd[a][b_j], b_j the family of column j
    coef.resize(6 * n * sys.groups.len(), 0.0);
    for (g, coef) in sys.groups.iter().zip(coef.chunks_exact_mut(6 * n)) {
        let kg = k * g.width / sys.b;
        let ev = sys.sets[g.set].eval(kg);
        let (cs, cd) = per_length(&ev.values, kg, g.width);
        let mut by_family = [[0.0; 4]; 6];
        for a in 0..3 {
            for b in 0..3 {
                by_family[a][b] = -q * cs[a][b];
                by_family[3 + a][b] = -q * kb * cd[a][b];
            }
        }
        for (row, by_family) in coef.chunks_exact_mut(n).zip(&by_family) {
            for (c, &b) in row.iter_mut().zip(family) {
                *c = by_family[(b & 3) as usize];
            }
        }
    }
    // 1/Kg_i of each row (Kg_i ≠ 0: validated frequencies and masses)
    inv.clear();
    inv.extend(sys.modes.iter().map(|mode| 1.0 / mode.kg()));
    let groups = sys.groups.len();
    let mut g = 0;
    while g < groups {
        let two = g + 1 < groups;
        let (s, t) = (
            term_rows(sys, coef, g, n),
            term_rows(sys, coef, g + usize::from(two), n),
        );
        let rows = re.chunks_exact_mut(n).zip(im.chunks_exact_mut(n));
        let xs = s.2.chunks_exact(n).zip(t.2.chunks_exact(n));
        for ((((re, im), &a), &inv), (x, y)) in rows.zip(family).zip(inv.iter()).zip(xs) {
            if a == NONE {
                if g == 0 {
                    re.fill(0.0);
                    im.fill(0.0);
                }
                continue;
            }
            let a = a as usize;
            let (s, t) = ((s.0[a], s.1[a], x), (t.0[a], t.1[a], y));
            if two {
                two_terms(re, im, [s, t], inv, g > 0);
            } else {
                one_term(re, im, s, inv, g > 0);
            }
        }
        g += if two { 2 } else { 1 };
    }
    // the structural terms Mg (U/B)² p² + Dg (U/B) p + Kg on the diagonal
    let sp = p * (u / sys.b);
    let sp2 = sp * sp;
    let rows = re.chunks_exact_mut(n).zip(im.chunks_exact_mut(n));
    for (i, ((re, im), &inv)) in rows.zip(inv.iter()).enumerate() {
        let mode = &sys.modes[i];
        let v = (mode.generalized_mass * sp2 + mode.dg() * sp + mode.kg()) * inv;
        re[i] += v.re;
        im[i] += v.im;
    }
    true
}

/// Group `g`'s real and imaginary coefficient rows by row family, and its
/// integrals (row stride `n`).
fn term_rows<'a>(
    sys: &'a FlutterSystem,
    coef: &'a [f64],
    g: usize,
    n: usize,
) -> ([&'a [f64]; 3], [&'a [f64]; 3], &'a [f64]) {
    let c = &coef[g * 6 * n..(g + 1) * 6 * n];
    let row = |r: usize| &c[r * n..(r + 1) * n];
    let x = match sys.groups[g].integrals.family_blocks() {
        Some(b) => &b.values[..],
        None => &[][..], // (not called then)
    };
    ([row(0), row(1), row(2)], [row(3), row(4), row(5)], x)
}

/// Modes from which [`fill_by_families`] is used. Its fixed cost per
/// evaluation (the derivative sets' coefficient rows, the families' check)
/// is larger than the general sum's for small systems: instructions
/// (callgrind, release CLI) with it against without, 2 modes 15.5 M vs
/// 13.7 M, 3 modes 23.6 M vs 21.3 M, 6 modes 57.7 M vs 56.5 M, 12 modes
/// 437 M vs 462 M, 18 modes 573 M vs 718 M (benchmark cases `s-modes-*`,
/// (c) and (b); "without" is the tree before this form and the SIMD LU).
const FAMILIES_FROM: usize = 8;

/// (Real coefficients, imaginary coefficients, integrals) of one group's
/// term in one row.
type Term<'a> = (&'a [f64], &'a [f64], &'a [f64]);

/// re = cr·(x·inv), im = ci·(x·inv), or added to them (`add`), over whole
/// pairs of columns.
#[inline(always)]
fn one_term(re: &mut [f64], im: &mut [f64], (cr, ci, x): Term, inv: f64, add: bool) {
    let (re, im) = (re.as_chunks_mut::<2>().0, im.as_chunks_mut::<2>().0);
    let (cr, ci, x) = (
        cr.as_chunks::<2>().0,
        ci.as_chunks::<2>().0,
        x.as_chunks::<2>().0,
    );
    let inv = Lanes::splat(inv);
    let dst = re.iter_mut().zip(im.iter_mut());
    for ((re, im), ((cr, ci), x)) in dst.zip(cr.iter().zip(ci).zip(x)) {
        let x = Lanes::load(x) * inv;
        let (mut r, mut i) = (Lanes::load(cr) * x, Lanes::load(ci) * x);
        if add {
            (r, i) = (Lanes::load(re) + r, Lanes::load(im) + i);
        }
        r.store(re);
        i.store(im);
    }
}

/// [`one_term`] of two groups in one pass.
#[inline(always)]
fn two_terms(re: &mut [f64], im: &mut [f64], [s, t]: [Term; 2], inv: f64, add: bool) {
    let (re, im) = (re.as_chunks_mut::<2>().0, im.as_chunks_mut::<2>().0);
    let (sr, si, sx) = (
        s.0.as_chunks::<2>().0,
        s.1.as_chunks::<2>().0,
        s.2.as_chunks::<2>().0,
    );
    let (tr, ti, tx) = (
        t.0.as_chunks::<2>().0,
        t.1.as_chunks::<2>().0,
        t.2.as_chunks::<2>().0,
    );
    let inv = Lanes::splat(inv);
    let dst = re.iter_mut().zip(im.iter_mut());
    let s = sr.iter().zip(si).zip(sx);
    let t = tr.iter().zip(ti).zip(tx);
    for ((re, im), (((sr, si), sx), ((tr, ti), tx))) in dst.zip(s.zip(t)) {
        let (x, y) = (Lanes::load(sx) * inv, Lanes::load(tx) * inv);
        let mut r = Lanes::load(sr) * x + Lanes::load(tr) * y;
        let mut i = Lanes::load(si) * x + Lanes::load(ti) * y;
        if add {
            (r, i) = (Lanes::load(re) + r, Lanes::load(im) + i);
        }
        r.store(re);
        i.store(im);
    }
}

/// Determinant of the m×m complex matrix in `mat` (destroyed) by LU with
/// partial pivoting: [`determinant_split`], bit for bit the textbook triple
/// loop.
pub fn determinant_in_place(mat: &mut [Complex64], m: usize) -> Complex64 {
    let n = padded(m);
    let mut re = vec![0.0; m * n];
    let mut im = vec![0.0; m * n];
    for (r, row) in mat[..m * m].chunks_exact(m).enumerate() {
        for (j, z) in row.iter().enumerate() {
            (re[r * n + j], im[r * n + j]) = (z.re, z.im);
        }
    }
    determinant_split(&mut re, &mut im, m, n)
}

/// Determinant of the m×m complex matrix with real parts `re` and imaginary
/// parts `im` (row-major with an even row stride `n` ≥ m, the columns past
/// m zero; both destroyed), by LU with partial pivoting. The same operations
/// in the same order as complex arithmetic ((a+bi)(c+di) = (ac − bd) +
/// (ad + bc)i), on split arrays, so bit for bit the textbook LU.
///
/// The row updates work two columns at a time ([`Lanes`]); each starts at
/// the even column at or before c + 1 (updating column c too, which is
/// never read again), so that it is whole pairs; and the rows below the
/// pivot are updated two at a time, each pair of pivot-row entries loaded
/// once for both. None of this changes a bit of the result.
pub fn determinant_split(re: &mut [f64], im: &mut [f64], m: usize, n: usize) -> Complex64 {
    debug_assert!(n >= m && n.is_multiple_of(2));
    let zero = Complex64::new(0.0, 0.0);
    let mut det = Complex64::new(1.0, 0.0);
    let (re, im) = (&mut re[..m * n], &mut im[..m * n]);
    for c in 0..m {
        let mut piv = c;
        let mut best = re[c * n + c] * re[c * n + c] + im[c * n + c] * im[c * n + c];
        for r in c + 1..m {
            let v = re[r * n + c] * re[r * n + c] + im[r * n + c] * im[r * n + c];
            if v > best {
                best = v;
                piv = r;
            }
        }
        if best == 0.0 {
            return zero;
        }
        let (rtop, rbot) = re.split_at_mut((c + 1) * n);
        let (itop, ibot) = im.split_at_mut((c + 1) * n);
        let (prow_r, prow_i) = (&mut rtop[c * n..], &mut itop[c * n..]);
        if piv != c {
            let k = (piv - c - 1) * n;
            prow_r.swap_with_slice(&mut rbot[k..k + n]);
            prow_i.swap_with_slice(&mut ibot[k..k + n]);
            det = -det;
        }
        let d = Complex64::new(prow_r[c], prow_i[c]);
        det *= d;
        if rbot.is_empty() {
            break; // last column: no rows left to eliminate
        }
        let inv = 1.0 / d;
        let from = (c + 1) & !1;
        let (tr, ti) = (&prow_r[from..], &prow_i[from..]);
        // a row waiting for a second one to be updated with
        let mut waiting: Option<(&mut [f64], &mut [f64], Complex64)> = None;
        for (xr, xi) in rbot.chunks_exact_mut(n).zip(ibot.chunks_exact_mut(n)) {
            let f = Complex64::new(xr[c], xi[c]) * inv;
            if f == zero {
                continue;
            }
            let (xr, xi) = (&mut xr[from..], &mut xi[from..]);
            match waiting.take() {
                None => waiting = Some((xr, xi, f)),
                Some((yr, yi, g)) => rows_update([(yr, yi, g), (xr, xi, f)], tr, ti),
            }
        }
        if let Some((yr, yi, g)) = waiting {
            row_update(yr, yi, g, tr, ti);
        }
    }
    det
}

/// x ← x − f·t on split arrays, xr −= fr·tr − fi·ti, xi −= fr·ti + fi·tr,
/// over whole pairs of columns.
#[inline(always)]
fn row_update(xr: &mut [f64], xi: &mut [f64], f: Complex64, tr: &[f64], ti: &[f64]) {
    let (xr, xi) = (xr.as_chunks_mut::<2>().0, xi.as_chunks_mut::<2>().0);
    let (tr, ti) = (tr.as_chunks::<2>().0, ti.as_chunks::<2>().0);
    let (fr, fi) = (Lanes::splat(f.re), Lanes::splat(f.im));
    for ((xr, xi), (tr, ti)) in xr.iter_mut().zip(xi.iter_mut()).zip(tr.iter().zip(ti)) {
        let (a, b) = (Lanes::load(tr), Lanes::load(ti));
        update(xr, xi, fr, fi, a, b);
    }
}

/// [`row_update`] of two rows with the same pivot row t: the same
/// operations per entry, t loaded once.
#[inline(always)]
fn rows_update(rows: [(&mut [f64], &mut [f64], Complex64); 2], tr: &[f64], ti: &[f64]) {
    let [(xr, xi, f), (yr, yi, g)] = rows;
    let (xr, xi) = (xr.as_chunks_mut::<2>().0, xi.as_chunks_mut::<2>().0);
    let (yr, yi) = (yr.as_chunks_mut::<2>().0, yi.as_chunks_mut::<2>().0);
    let (tr, ti) = (tr.as_chunks::<2>().0, ti.as_chunks::<2>().0);
    let (fr, fi) = (Lanes::splat(f.re), Lanes::splat(f.im));
    let (gr, gi) = (Lanes::splat(g.re), Lanes::splat(g.im));
    let x = xr.iter_mut().zip(xi.iter_mut());
    let y = yr.iter_mut().zip(yi.iter_mut());
    for (((xr, xi), (yr, yi)), (tr, ti)) in x.zip(y).zip(tr.iter().zip(ti)) {
        let (a, b) = (Lanes::load(tr), Lanes::load(ti));
        update(xr, xi, fr, fi, a, b);
        update(yr, yi, gr, gi, a, b);
    }
}

/// One pair of columns of x ← x − f·t, with t = a + ib.
#[inline(always)]
fn update(xr: &mut [f64; 2], xi: &mut [f64; 2], fr: Lanes, fi: Lanes, a: Lanes, b: Lanes) {
    let re = fr * a - fi * b;
    let im = fr * b + fi * a;
    (Lanes::load(xr) - re).store(xr);
    (Lanes::load(xi) - im).store(xi);
}

/// The normalised flutter determinant F(p) at speed `u` with K = Im p (eq. 15).
pub fn flutter_determinant(
    sys: &FlutterSystem,
    u: f64,
    p: Complex64,
    ws: &mut Workspace,
) -> Complex64 {
    let m = sys.m();
    if ws.re.len() != m * padded(m) {
        *ws = Workspace::new(m); // (made for another number of modes)
    }
    if !fill_by_families(sys, u, p, p.im, ws) {
        fill_matrix(sys, u, p, p.im, ws);
    }
    ws.determinant(m)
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

    /// Laplace expansion along the first row: obviously right, O(m!).
    fn cofactor(a: &[Complex64], m: usize) -> Complex64 {
        if m == 1 {
            return a[0];
        }
        let mut det = Complex64::new(0.0, 0.0);
        for j in 0..m {
            let minor: Vec<Complex64> = (1..m)
                .flat_map(|r| (0..m).filter(move |&c| c != j).map(move |c| a[r * m + c]))
                .collect();
            let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
            det += sign * a[j] * cofactor(&minor, m - 1);
        }
        det
    }

    #[test]
    fn lu_of_odd_and_even_sizes_matches_the_cofactor_expansion() {
        for m in 1..=7 {
            // a fixed, full, non-symmetric matrix with pivoting needed
            let a: Vec<Complex64> = (0..m * m)
                .map(|e| {
                    let (r, c) = ((e / m) as f64, (e % m) as f64);
                    Complex64::new(
                        (1.3 * r + 0.7 * c * c).sin(),
                        (0.4 * r * c + 0.2).cos() - 0.5,
                    )
                })
                .collect();
            let want = cofactor(&a, m);
            let got = determinant_in_place(&mut a.clone(), m);
            assert!(
                (got - want).norm() <= 1e-12 * want.norm(),
                "m = {m}: {got} vs {want}"
            );
        }
    }
}
