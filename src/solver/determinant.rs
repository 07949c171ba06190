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
    /// The coefficient rows of `fill_by_families`, per group 3 real, then
    /// 3 imaginary rows of `stride`.
    coef: Vec<f64>,
    /// 1/Kg_i of each row.
    inv: Vec<f64>,
    /// Whether `re`, `im` hold the LU of the matrix last filled (its
    /// determinant taken with no zero pivot column): [`Self::null_vector`].
    factored: bool,
    /// The real and imaginary parts of [`Self::null_vector`]'s vector.
    scratch: Vec<f64>,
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
            factored: false,
            scratch: Vec::new(),
        }
    }

    /// The determinant of the m×m matrix last filled (by [`fill_matrix`] or
    /// [`fill_families`]), by the LU of [`determinant_split`] in place.
    pub fn determinant(&mut self, m: usize) -> Complex64 {
        let det = determinant_split(&mut self.re, &mut self.im, m, self.stride);
        self.factored = det != Complex64::new(0.0, 0.0);
        det
    }

    /// A null vector of the m×m matrix whose determinant was taken last, into `out`,
    /// from its LU left in place ([`determinant_split`]): P·A = L·U, so
    /// A x = 0 where U x = 0. At a root of eq. 15 one pivot u_kk of U is at
    /// round-off; x_k = 1, x_j = 0 below k and back substitution above give
    /// U x = u_kk·e_k. O(m²) on the split arrays, no new factorisation and
    /// not normalised (a MAC does not need it), with an estimate of the
    /// relative residual, |u_kk|/(max(1, max_j |u_jj|)·‖x‖), which is
    /// at round-off where the matrix is singular: the sweep takes the
    /// eigenvector of every pK-F root this way to follow its mode
    /// (`sweep/follow.rs`). `None` when no LU is held or a value is not
    /// finite.
    pub fn null_vector(&mut self, m: usize, out: &mut Vec<Complex64>) -> Option<f64> {
        if !self.factored || m == 0 {
            return None;
        }
        let n = self.stride;
        let (re, im) = (&self.re, &self.im);
        let pivot = |r: usize| re[r * n + r] * re[r * n + r] + im[r * n + r] * im[r * n + r];
        // the smallest pivot (the first of equals) and the largest, at least 1
        let (mut k, mut small, mut big) = (0, f64::INFINITY, 1.0f64);
        for r in 0..m {
            let v = pivot(r);
            if v < small {
                (k, small) = (r, v);
            }
            big = big.max(v);
        }
        let big = big.sqrt();
        // x past k (and x_j itself while it is computed) is zero, so each
        // row's sum may run over whole pairs of columns to the stride
        self.scratch.clear();
        self.scratch.resize(2 * n, 0.0);
        let (xr, xi) = self.scratch.split_at_mut(n);
        xr[k] = 1.0;
        for j in (0..k).rev() {
            let from = (j + 1) & !1;
            let row = j * n + from..(j + 1) * n;
            let (ar, ai) = (
                re[row.clone()].as_chunks::<2>().0,
                im[row].as_chunks::<2>().0,
            );
            let (cr, ci) = (xr[from..].as_chunks::<2>().0, xi[from..].as_chunks::<2>().0);
            let (mut sr, mut si) = (Lanes::splat(0.0), Lanes::splat(0.0));
            for (((a, b), c), d) in ar.iter().zip(ai).zip(cr).zip(ci) {
                let (a, b, c, d) = (
                    Lanes::load(a),
                    Lanes::load(b),
                    Lanes::load(c),
                    Lanes::load(d),
                );
                sr = sr + (a * c - b * d);
                si = si + (a * d + b * c);
            }
            let (mut tr, mut ti) = ([0.0; 2], [0.0; 2]);
            sr.store(&mut tr);
            si.store(&mut ti);
            let (sr, si) = (tr[0] + tr[1], ti[0] + ti[1]);
            // x_j = −s / u_jj
            let (ur, ui) = (re[j * n + j], im[j * n + j]);
            let den = ur * ur + ui * ui;
            xr[j] = -(sr * ur + si * ui) / den;
            xi[j] = -(si * ur - sr * ui) / den;
        }
        out.clear();
        out.extend(
            xr[..m]
                .iter()
                .zip(&xi[..m])
                .map(|(&a, &b)| Complex64::new(a, b)),
        );
        let x = &out[..];
        // ‖A x‖ = |u_kk|·‖L e_k‖ (the factors of L at most 1 in size), and
        // the terms of A are of the size of U's largest pivot, and at least
        // 1 (each row holds Kg_i/Kg_i on the diagonal): the relative
        // residual, at round-off for a root
        let norm = x.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        let residual = small.sqrt() / (big * norm);
        (x.iter().all(|z| z.is_finite()) && residual.is_finite()).then_some(residual)
    }
}

/// Fill `ws.re`, `ws.im` with the flutter matrix of eq. 15 at speed `u` and
/// complex reduced frequency `p`, the aerodynamic matrices taken at K = `k`:
///
/// F = Mg (U/B)² p² + Dg (U/B) p + Kg − ½ρU² (Ags(K) + (iK/B) Agd(K)),
///
/// with (p/B) Agd(K) in place of (iK/B) Agd(K) when the system's
/// aerodynamic damping is `Complex` (docs/method.md §3); each row i divided by Kg_i so that F = I at U = 0, p = 0 and |det F| is
/// scale-free (the paper's tolerance on |F| depended on units). Ags and Agd
/// are summed in place, then scaled: no intermediate matrices. This is the
/// general form; [`flutter_determinant`] uses `fill_by_families` when the
/// modes allow it.
pub fn fill_matrix(sys: &FlutterSystem, u: f64, p: Complex64, k: f64, ws: &mut Workspace) {
    ws.factored = false;
    let m = sys.m();
    let s = u / sys.b;
    let q = 0.5 * sys.rho * u * u;
    let kb = k / sys.b;
    let n = ws.stride;
    sys.aero_into_rows(k, &mut ws.re, &mut ws.im, n);
    // F_ij = (−q·Qs_ij, −q·(K/B)·Qd_ij) / Kg_i, plus the structural terms on
    // the diagonal, row by row without a branch per entry
    let (nq, nqkb) = (-q, -q * kb);
    // Complex: the real part −q·(Re p/B)·Qd_ij as well
    let nqpb = -q * sys.damping.real_part(p) / sys.b;
    let complex = nqpb != 0.0;
    let rows = ws.re.chunks_exact_mut(n).zip(ws.im.chunks_exact_mut(n));
    for (i, (re, im)) in rows.take(m).enumerate() {
        let (re, im) = (&mut re[..m], &mut im[..m]);
        let mode = &sys.modes[i];
        let inv = 1.0 / mode.kg();
        let mut v = Complex64::new(nq * re[i], nqkb * im[i]);
        if complex {
            v.re += nqpb * im[i];
            for (x, y) in re.iter_mut().zip(im.iter_mut()) {
                *x = (nq * *x + nqpb * *y) * inv;
                *y = nqkb * *y * inv;
            }
        } else {
            for (x, y) in re.iter_mut().zip(im.iter_mut()) {
                *x = nq * *x * inv;
                *y = nqkb * *y * inv;
            }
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

/// `fill_by_families` whatever the number of modes (public for the check
/// in tests/solver_steps.rs that both fills give one determinant).
pub fn fill_families(
    sys: &FlutterSystem,
    u: f64,
    p: Complex64,
    k: f64,
    ws: &mut Workspace,
) -> bool {
    ws.factored = false;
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
    // Complex: the real coefficient −q·(Re p/B)·Cd as well
    let pb = sys.damping.real_part(p) / sys.b;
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
                by_family[a][b] = if pb == 0.0 {
                    -q * cs[a][b]
                } else {
                    -q * (cs[a][b] + pb * cd[a][b])
                };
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

/// Modes from which `fill_by_families` is used. Its fixed cost per
/// evaluation (the derivative sets' coefficient rows, the families' check)
/// is larger than the general sum's for small systems: instructions with it
/// against without, 57.7 M vs 56.5 M at 6 modes, 437 M vs 462 M at 12
/// (docs/benchmarks/2026-12-18.md, "One core: a cheaper determinant
/// evaluation").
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
    if m == 0 {
        // the empty product (`chunks_exact(0)` below would panic)
        return Complex64::new(1.0, 0.0);
    }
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
/// in the same order as the textbook triple loop in complex arithmetic
/// ((a+bi)(c+di) = (ac − bd) + (ad + bc)i), so bit for bit its result.
///
/// Two pivots per pass (`two_pivots`): each entry of the trailing matrix
/// is read and written once per two columns, and takes the two updates of
/// the textbook loop in its order, x ← (x − f·t) − g·u. The updates work
/// two columns at a time ([`Lanes`]) from an even column, over whole pairs.
/// Odd m ends with one column alone.
pub fn determinant_split(re: &mut [f64], im: &mut [f64], m: usize, n: usize) -> Complex64 {
    debug_assert!(n >= m && n.is_multiple_of(2));
    let mut det = Complex64::new(1.0, 0.0);
    let (re, im) = (&mut re[..m * n], &mut im[..m * n]);
    let mut c = 0;
    while c + 1 < m {
        if !two_pivots(re, im, m, n, c, &mut det) {
            return Complex64::new(0.0, 0.0);
        }
        c += 2;
    }
    if c < m {
        // the last column of odd m: its pivot is the one entry left
        let d = Complex64::new(re[c * n + c], im[c * n + c]);
        if d.re * d.re + d.im * d.im == 0.0 {
            return Complex64::new(0.0, 0.0);
        }
        det *= d;
    }
    det
}

/// One pass of [`determinant_split`] over columns c and c + 1 (c even,
/// c + 1 < m): the pivot of column c (largest |·|² below the diagonal, the
/// first of equals) swapped into row c; the factors f_r = x_rc / d of the
/// rows below stored in column c, and column c + 1 of those rows updated
/// (x_r,c+1 − f_r·t_c+1) while its pivot is searched; that pivot's row
/// swapped into row c + 1 and updated in full (u = x − f·t); then the
/// factors g_r of column c + 1 and the rank-2 update x ← (x − f·t) − g·u
/// of every row below, from column c + 2. A row whose factor is zero skips
/// that update (as the textbook loop skips it). `det` takes the swaps' signs
/// and the pivots in the textbook order. False when a pivot column is zero
/// (the determinant is then zero).
#[inline(always)]
fn two_pivots(
    re: &mut [f64],
    im: &mut [f64],
    m: usize,
    n: usize,
    c: usize,
    det: &mut Complex64,
) -> bool {
    let zero = Complex64::new(0.0, 0.0);
    let at =
        |re: &[f64], im: &[f64], r: usize, j: usize| Complex64::new(re[r * n + j], im[r * n + j]);
    let norm = |z: Complex64| z.re * z.re + z.im * z.im;
    // column c: pivot search, swap
    let mut piv = c;
    let mut best = norm(at(re, im, c, c));
    for r in c + 1..m {
        let v = norm(at(re, im, r, c));
        if v > best {
            best = v;
            piv = r;
        }
    }
    if best == 0.0 {
        return false;
    }
    if piv != c {
        swap_rows(re, im, n, c, piv, c);
        *det = -*det;
    }
    let d = at(re, im, c, c);
    *det *= d;
    let inv = 1.0 / d;
    let t1 = at(re, im, c, c + 1);
    // the factors of column c into column c, column c + 1 updated, its pivot
    let factor = |x: &mut [f64], y: &mut [f64]| {
        let (x, y) = (&mut x[c..c + 2], &mut y[c..c + 2]);
        let f = Complex64::new(x[0], y[0]) * inv;
        (x[0], y[0]) = (f.re, f.im);
        if f != zero {
            x[1] -= f.re * t1.re - f.im * t1.im;
            y[1] -= f.re * t1.im + f.im * t1.re;
        }
        x[1] * x[1] + y[1] * y[1]
    };
    let (x, rbot) = re[(c + 1) * n..].split_at_mut(n);
    let (y, ibot) = im[(c + 1) * n..].split_at_mut(n);
    let mut piv = c + 1;
    let mut best = factor(x, y);
    let rows = rbot.chunks_exact_mut(n).zip(ibot.chunks_exact_mut(n));
    for (r, (x, y)) in (c + 2..).zip(rows) {
        let v = factor(x, y);
        if v > best {
            best = v;
            piv = r;
        }
    }
    if best == 0.0 {
        return false;
    }
    if piv != c + 1 {
        swap_rows(re, im, n, c + 1, piv, c);
        *det = -*det;
    }
    let d = at(re, im, c + 1, c + 1);
    *det *= d;
    // row c + 1 in full: u = x − f·t from column c + 2
    let from = c + 2;
    let (rtop, rbot) = re.split_at_mut((c + 2) * n);
    let (itop, ibot) = im.split_at_mut((c + 2) * n);
    let (tr, ur) = rtop[c * n..].split_at_mut(n);
    let (ti, ui) = itop[c * n..].split_at_mut(n);
    let f = Complex64::new(ur[c], ui[c]);
    if f != zero {
        row_update(
            &mut ur[from..],
            &mut ui[from..],
            f,
            &tr[from..],
            &ti[from..],
        );
    }
    if rbot.is_empty() {
        return true;
    }
    let inv = 1.0 / d;
    let (tr, ti, ur, ui) = (&tr[from..], &ti[from..], &ur[from..], &ui[from..]);
    for (xr, xi) in rbot.chunks_exact_mut(n).zip(ibot.chunks_exact_mut(n)) {
        let f = Complex64::new(xr[c], xi[c]);
        let g = Complex64::new(xr[c + 1], xi[c + 1]) * inv;
        let (xr, xi) = (&mut xr[from..], &mut xi[from..]);
        match (f != zero, g != zero) {
            (true, true) => rank2_update(xr, xi, f, g, [tr, ti, ur, ui]),
            (true, false) => row_update(xr, xi, f, tr, ti),
            (false, true) => row_update(xr, xi, g, ur, ui),
            (false, false) => {}
        }
    }
    true
}

/// Swap rows a and b of both arrays from column `from` (the columns before
/// it are never read again).
#[inline(always)]
fn swap_rows(re: &mut [f64], im: &mut [f64], n: usize, a: usize, b: usize, from: usize) {
    let (a, b) = (a.min(b), a.max(b));
    for x in [re, im] {
        let (top, bot) = x.split_at_mut(b * n);
        top[a * n + from..(a + 1) * n].swap_with_slice(&mut bot[from..n]);
    }
}

/// x ← x − f·t on split arrays, xr −= fr·tr − fi·ti, xi −= fr·ti + fi·tr,
/// over whole pairs of columns.
#[inline(always)]
fn row_update(xr: &mut [f64], xi: &mut [f64], f: Complex64, tr: &[f64], ti: &[f64]) {
    let (xr, xi) = (xr.as_chunks_mut::<2>().0, xi.as_chunks_mut::<2>().0);
    let (tr, ti) = (tr.as_chunks::<2>().0, ti.as_chunks::<2>().0);
    let (fr, fi) = (Lanes::splat(f.re), Lanes::splat(f.im));
    for ((xr, xi), (tr, ti)) in xr.iter_mut().zip(xi.iter_mut()).zip(tr.iter().zip(ti)) {
        let (r, i) = update(
            Lanes::load(xr),
            Lanes::load(xi),
            fr,
            fi,
            Lanes::load(tr),
            Lanes::load(ti),
        );
        r.store(xr);
        i.store(xi);
    }
}

/// x ← (x − f·t) − g·u, rounded as the two updates one after the other,
/// with one load and one store of x.
#[inline(always)]
fn rank2_update(
    xr: &mut [f64],
    xi: &mut [f64],
    f: Complex64,
    g: Complex64,
    [tr, ti, ur, ui]: [&[f64]; 4],
) {
    let (xr, xi) = (xr.as_chunks_mut::<2>().0, xi.as_chunks_mut::<2>().0);
    let (tr, ti) = (tr.as_chunks::<2>().0, ti.as_chunks::<2>().0);
    let (ur, ui) = (ur.as_chunks::<2>().0, ui.as_chunks::<2>().0);
    let (fr, fi) = (Lanes::splat(f.re), Lanes::splat(f.im));
    let (gr, gi) = (Lanes::splat(g.re), Lanes::splat(g.im));
    let x = xr.iter_mut().zip(xi.iter_mut());
    let t = tr.iter().zip(ti).zip(ur.iter().zip(ui));
    for ((xr, xi), ((tr, ti), (ur, ui))) in x.zip(t) {
        let (r, i) = update(
            Lanes::load(xr),
            Lanes::load(xi),
            fr,
            fi,
            Lanes::load(tr),
            Lanes::load(ti),
        );
        let (r, i) = update(r, i, gr, gi, Lanes::load(ur), Lanes::load(ui));
        r.store(xr);
        i.store(xi);
    }
}

/// One pair of columns of x − f·t, with t = a + ib.
#[inline(always)]
fn update(xr: Lanes, xi: Lanes, fr: Lanes, fi: Lanes, a: Lanes, b: Lanes) -> (Lanes, Lanes) {
    (xr - (fr * a - fi * b), xi - (fr * b + fi * a))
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
    fn empty_matrix_has_determinant_one() {
        assert_eq!(determinant_in_place(&mut [], 0), Complex64::new(1.0, 0.0));
    }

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
    /// The textbook LU with partial pivoting on complex numbers, one pivot
    /// at a time, the whole trailing matrix updated per pivot, a row with a
    /// zero factor skipped: what [`determinant_split`] must equal bit for bit.
    fn textbook(a: &[Complex64], m: usize) -> Complex64 {
        let zero = Complex64::new(0.0, 0.0);
        let mut a = a.to_vec();
        let mut det = Complex64::new(1.0, 0.0);
        for c in 0..m {
            let norm = |z: Complex64| z.re * z.re + z.im * z.im;
            let mut piv = c;
            for r in c + 1..m {
                if norm(a[r * m + c]) > norm(a[piv * m + c]) {
                    piv = r;
                }
            }
            if norm(a[piv * m + c]) == 0.0 {
                return zero;
            }
            if piv != c {
                for j in 0..m {
                    a.swap(c * m + j, piv * m + j);
                }
                det = -det;
            }
            let d = a[c * m + c];
            det *= d;
            let inv = 1.0 / d;
            for r in c + 1..m {
                let f = a[r * m + c] * inv;
                if f == zero {
                    continue;
                }
                for j in c + 1..m {
                    let t = a[c * m + j];
                    a[r * m + j] -= f * t;
                }
            }
        }
        det
    }

    /// Random complex m×m matrices (xorshift), a share `zeros` of the
    /// entries exactly zero, so that factors f and g of either column of a
    /// pass are zero in some rows, and rows are swapped at most pivots.
    fn random_matrix(m: usize, zeros: f64, seed: &mut u64) -> Vec<Complex64> {
        let mut next = || {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            (*seed >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..m * m)
            .map(|_| match next() < zeros {
                true => Complex64::new(0.0, 0.0),
                false => Complex64::new(2.0 * next() - 1.0, 2.0 * next() - 1.0),
            })
            .collect()
    }

    #[test]
    fn two_pivots_per_pass_give_the_textbook_lu_bit_for_bit() {
        let mut seed = 0x9e37_79b9_7f4a_7c15;
        let same = |a: Complex64, b: Complex64| {
            a.re.to_bits() == b.re.to_bits() && a.im.to_bits() == b.im.to_bits()
        };
        for m in 1..=40 {
            for zeros in [0.0, 0.3, 0.7] {
                for _ in 0..4 {
                    let a = random_matrix(m, zeros, &mut seed);
                    let (want, got) = (textbook(&a, m), determinant_in_place(&mut a.clone(), m));
                    assert!(same(got, want), "m = {m}, zeros {zeros}: {got} vs {want}");
                }
            }
        }
        // a zero pivot column, first and second of a pass, and the last of odd m
        for (m, col) in [(6, 2), (6, 3), (7, 5), (7, 6), (1, 0)] {
            let mut a = random_matrix(m, 0.0, &mut seed);
            for r in 0..m {
                a[r * m + col] = Complex64::new(0.0, 0.0);
            }
            assert_eq!(textbook(&a, m), Complex64::new(0.0, 0.0));
            assert!(same(
                determinant_in_place(&mut a, m),
                Complex64::new(0.0, 0.0)
            ));
        }
    }
}
