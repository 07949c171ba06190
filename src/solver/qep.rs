//! Dense complex eigenvalue routines for the quadratic eigenproblem
//! (λ² A2 + λ A1 + A0) x = 0 of the flutter equation (Namini et al. 1992,
//! eq. 15 read as an eigenproblem in p; docs/method.md §8).
//!
//! The quadratic problem is linearised to the 2m×2m companion matrix
//!
//! ```text
//! C = [    0          I     ]      C [x; λx] = λ [x; λx]
//!     [ −A2⁻¹A0   −A2⁻¹A1 ]
//! ```
//!
//! whose eigenvalues are found by a plain complex Hessenberg-QR iteration
//! (Householder reduction, single Wilkinson shift, deflation), written here
//! rather than taken from nalgebra because nalgebra's `Schur` uses a real
//! double-shift scheme with no iteration limit by default. An eigenvector of
//! a given eigenvalue is the null vector of the m×m matrix P(λ), from an LU
//! factorisation with complete pivoting.
//!
//! All matrices are dense, row-major: entry (i, j) of an n×n matrix is `a[i*n + j]`.

use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);
const ONE: Complex64 = Complex64::new(1.0, 0.0);

/// Why an eigenvalue computation failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QepError {
    /// The leading coefficient A2 is singular (to working precision) or a
    /// matrix holds a non-finite entry.
    Singular,
    /// The QR iteration did not converge within its iteration limit.
    NoConvergence,
}

impl std::fmt::Display for QepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            QepError::Singular => write!(f, "leading coefficient singular or matrix not finite"),
            QepError::NoConvergence => write!(f, "QR iteration did not converge"),
        }
    }
}

impl std::error::Error for QepError {}

/// |re| + |im|, the cheap norm used by LAPACK's complex routines.
#[inline]
fn abs1(z: Complex64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// Eigenvalues of the general complex n×n matrix `a` (row-major), in no
/// particular order.
pub fn eigenvalues(a: &[Complex64], n: usize) -> Result<Vec<Complex64>, QepError> {
    assert_eq!(a.len(), n * n, "matrix must be n×n");
    if a.iter().any(|z| !z.is_finite()) {
        return Err(QepError::Singular);
    }
    let mut h = a.to_vec();
    balance(&mut h, n);
    hessenberg(&mut h, n);
    hessenberg_qr(&mut h, n)
}

/// Diagonal similarity scaling by powers of two (Parlett & Reinsch) so that
/// rows and columns have comparable norms; leaves the eigenvalues unchanged
/// and makes the QR iteration's rounding error relative to the balanced norm.
fn balance(a: &mut [Complex64], n: usize) {
    const RADIX: f64 = 2.0;
    let mut done = false;
    let mut sweeps = 0;
    while !done && sweeps < 100 {
        done = true;
        sweeps += 1;
        for i in 0..n {
            let mut c = 0.0;
            let mut r = 0.0;
            for j in 0..n {
                if j != i {
                    c += abs1(a[j * n + i]);
                    r += abs1(a[i * n + j]);
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut cc = c;
            let mut g = r / RADIX;
            while cc < g {
                f *= RADIX;
                cc *= RADIX * RADIX;
            }
            g = r * RADIX;
            while cc > g {
                f /= RADIX;
                cc /= RADIX * RADIX;
            }
            if (cc + r / f) / f < 0.95 * s {
                done = false;
                // row i divided by f, column i multiplied by f
                for j in 0..n {
                    a[i * n + j] /= f;
                    a[j * n + i] *= f;
                }
            }
        }
    }
}

/// Reduce `a` to upper Hessenberg form in place by Householder reflections.
fn hessenberg(a: &mut [Complex64], n: usize) {
    if n < 3 {
        return;
    }
    let mut v = vec![ZERO; n];
    for k in 0..n - 2 {
        let norm = (k + 1..n)
            .map(|i| a[i * n + k].norm_sqr())
            .sum::<f64>()
            .sqrt();
        if norm == 0.0 {
            continue;
        }
        let x0 = a[(k + 1) * n + k];
        let phase = if x0.norm() == 0.0 {
            ONE
        } else {
            x0 / x0.norm()
        };
        let alpha = -phase * norm;
        // v = x − α e1, H = I − 2 v vᴴ / (vᴴ v)
        for i in k + 1..n {
            v[i] = a[i * n + k];
        }
        v[k + 1] -= alpha;
        let vnorm2: f64 = (k + 1..n).map(|i| v[i].norm_sqr()).sum();
        if vnorm2 == 0.0 {
            continue;
        }
        let beta = 2.0 / vnorm2;
        // left: A ← H A on rows k+1.., columns k..
        for j in k..n {
            let mut s = ZERO;
            for i in k + 1..n {
                s += v[i].conj() * a[i * n + j];
            }
            s *= beta;
            for i in k + 1..n {
                a[i * n + j] -= v[i] * s;
            }
        }
        // right: A ← A H on all rows, columns k+1..
        for i in 0..n {
            let mut s = ZERO;
            for j in k + 1..n {
                s += a[i * n + j] * v[j];
            }
            s *= beta;
            for j in k + 1..n {
                a[i * n + j] -= s * v[j].conj();
            }
        }
        a[(k + 1) * n + k] = alpha;
        for i in k + 2..n {
            a[i * n + k] = ZERO;
        }
    }
}

/// Givens rotation G = [c s; −s̄ c] (c real) with G [a; b] = [r; 0].
fn givens(a: Complex64, b: Complex64) -> (f64, Complex64) {
    if b == ZERO {
        return (1.0, ZERO);
    }
    let na = a.norm();
    let rho = na.hypot(b.norm());
    if na == 0.0 {
        return (0.0, b.conj() / b.norm());
    }
    (na / rho, (a / na) * b.conj() / rho)
}

/// Eigenvalues of the upper Hessenberg matrix `h` (destroyed) by the
/// explicitly shifted complex QR iteration with Wilkinson shifts.
fn hessenberg_qr(h: &mut [Complex64], n: usize) -> Result<Vec<Complex64>, QepError> {
    let mut eig = vec![ZERO; n];
    if n == 0 {
        return Ok(eig);
    }
    let eps = f64::EPSILON;
    let hnorm = h.iter().map(|z| abs1(*z)).fold(0.0, f64::max);
    if hnorm == 0.0 {
        return Ok(eig);
    }
    let small = f64::MIN_POSITIVE / eps;
    let mut rot = vec![(0.0, ZERO); n];
    let mut hi = n - 1;
    let mut its = 0usize;
    let mut total = 0usize;
    let max_total = 60 * n.max(1) + 100;
    loop {
        // find the start l of the active unreduced block ending at hi
        let mut l = hi;
        while l > 0 {
            let sub = abs1(h[l * n + l - 1]);
            let mut diag = abs1(h[(l - 1) * n + l - 1]) + abs1(h[l * n + l]);
            if diag == 0.0 {
                diag = hnorm;
            }
            if sub <= eps * diag || sub <= small {
                h[l * n + l - 1] = ZERO;
                break;
            }
            l -= 1;
        }
        if l == hi {
            eig[hi] = h[hi * n + hi];
            if hi == 0 {
                return Ok(eig);
            }
            hi -= 1;
            its = 0;
            continue;
        }
        its += 1;
        total += 1;
        if total > max_total {
            return Err(QepError::NoConvergence);
        }
        // shift
        let mu = if its.is_multiple_of(10) {
            // exceptional shift to break cycles
            h[hi * n + hi] + Complex64::new(0.75 * abs1(h[hi * n + hi - 1]), 0.0)
        } else {
            let a = h[(hi - 1) * n + hi - 1];
            let b = h[(hi - 1) * n + hi];
            let c = h[hi * n + hi - 1];
            let d = h[hi * n + hi];
            let half = (a - d) * 0.5;
            let bc = b * c;
            let disc = (half * half + bc).sqrt();
            let den1 = half + disc;
            let den2 = half - disc;
            let den = if den1.norm() >= den2.norm() {
                den1
            } else {
                den2
            };
            if den.norm() == 0.0 {
                d
            } else {
                d - bc / den
            }
        };
        // one QR step on rows/columns l..=hi: H − μI = QR, H ← RQ + μI
        for k in l..=hi {
            h[k * n + k] -= mu;
        }
        for k in l..hi {
            let (c, s) = givens(h[k * n + k], h[(k + 1) * n + k]);
            rot[k] = (c, s);
            for j in k..=hi {
                let x = h[k * n + j];
                let y = h[(k + 1) * n + j];
                h[k * n + j] = x * c + s * y;
                h[(k + 1) * n + j] = -s.conj() * x + y * c;
            }
            h[(k + 1) * n + k] = ZERO;
        }
        for k in l..hi {
            let (c, s) = rot[k];
            let last = (k + 2).min(hi);
            for i in l..=last {
                let x = h[i * n + k];
                let y = h[i * n + k + 1];
                h[i * n + k] = x * c + y * s.conj();
                h[i * n + k + 1] = -x * s + y * c;
            }
        }
        for k in l..=hi {
            h[k * n + k] += mu;
        }
    }
}

/// LU factorisation with partial pivoting of the n×n matrix `a` in place;
/// returns the row permutation, or None when a pivot is zero relative to
/// `tiny`.
fn lu_partial(a: &mut [Complex64], n: usize, tiny: f64) -> Option<Vec<usize>> {
    let mut perm: Vec<usize> = (0..n).collect();
    for c in 0..n {
        let mut piv = c;
        let mut best = a[c * n + c].norm();
        for r in c + 1..n {
            let v = a[r * n + c].norm();
            if v > best {
                best = v;
                piv = r;
            }
        }
        if best <= tiny || !best.is_finite() {
            return None;
        }
        if piv != c {
            for j in 0..n {
                a.swap(c * n + j, piv * n + j);
            }
            perm.swap(c, piv);
        }
        let inv = ONE / a[c * n + c];
        for r in c + 1..n {
            let f = a[r * n + c] * inv;
            a[r * n + c] = f;
            if f == ZERO {
                continue;
            }
            for j in c + 1..n {
                let t = a[c * n + j];
                a[r * n + j] -= f * t;
            }
        }
    }
    Some(perm)
}

/// Solve A X = B in place in `b` (n×r, row-major) from the factors of
/// [`lu_partial`].
fn lu_solve(lu: &[Complex64], perm: &[usize], n: usize, b: &mut [Complex64], r: usize) {
    let src = b.to_vec();
    for i in 0..n {
        for j in 0..r {
            b[i * r + j] = src[perm[i] * r + j];
        }
    }
    for i in 0..n {
        for k in 0..i {
            let f = lu[i * n + k];
            if f != ZERO {
                for j in 0..r {
                    let t = b[k * r + j];
                    b[i * r + j] -= f * t;
                }
            }
        }
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            let f = lu[i * n + k];
            if f != ZERO {
                for j in 0..r {
                    let t = b[k * r + j];
                    b[i * r + j] -= f * t;
                }
            }
        }
        let inv = ONE / lu[i * n + i];
        for j in 0..r {
            b[i * r + j] *= inv;
        }
    }
}

fn frobenius(a: &[Complex64]) -> f64 {
    a.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt()
}

/// The 2m×2m companion matrix of (γ²μ² A2 + γμ A1 + A0) x = 0 with the
/// parameter scaling λ = γμ, γ = √(‖A0‖/‖A2‖) (Fan, Lin & Van Dooren 2004),
/// which balances the three coefficients. Returns (C, γ).
pub fn companion(
    a2: &[Complex64],
    a1: &[Complex64],
    a0: &[Complex64],
    m: usize,
) -> Result<(Vec<Complex64>, f64), QepError> {
    assert!(a2.len() == m * m && a1.len() == m * m && a0.len() == m * m);
    if [a2, a1, a0]
        .iter()
        .any(|a| a.iter().any(|z| !z.is_finite()))
    {
        return Err(QepError::Singular);
    }
    let (n2, n0) = (frobenius(a2), frobenius(a0));
    if n2 == 0.0 {
        return Err(QepError::Singular);
    }
    let gamma = if n0 > 0.0 { (n0 / n2).sqrt() } else { 1.0 };
    let mut lu: Vec<Complex64> = a2.iter().map(|z| z * (gamma * gamma)).collect();
    let tiny = 1e3 * f64::EPSILON * n2 * gamma * gamma;
    let perm = lu_partial(&mut lu, m, tiny).ok_or(QepError::Singular)?;
    // right-hand sides [A0 | γ A1], m × 2m
    let r = 2 * m;
    let mut rhs = vec![ZERO; m * r];
    for i in 0..m {
        for j in 0..m {
            rhs[i * r + j] = a0[i * m + j];
            rhs[i * r + m + j] = a1[i * m + j] * gamma;
        }
    }
    lu_solve(&lu, &perm, m, &mut rhs, r);
    let n = 2 * m;
    let mut c = vec![ZERO; n * n];
    for i in 0..m {
        c[i * n + m + i] = ONE;
        for j in 0..r {
            c[(m + i) * n + j] = -rhs[i * r + j];
        }
    }
    Ok((c, gamma))
}

/// The 2m eigenvalues λ of (λ² A2 + λ A1 + A0) x = 0 (m×m complex,
/// row-major), A2 invertible, by companion linearisation. Infinite
/// eigenvalues are not supported: a singular A2 gives [`QepError::Singular`].
pub fn quadratic_eigenvalues(
    a2: &[Complex64],
    a1: &[Complex64],
    a0: &[Complex64],
    m: usize,
) -> Result<Vec<Complex64>, QepError> {
    let (c, gamma) = companion(a2, a1, a0, m)?;
    let mu = eigenvalues(&c, 2 * m)?;
    Ok(mu.into_iter().map(|z| z * gamma).collect())
}

/// P(λ) = λ² A2 + λ A1 + A0, row-major m×m.
pub fn quadratic_matrix(
    a2: &[Complex64],
    a1: &[Complex64],
    a0: &[Complex64],
    m: usize,
    lambda: Complex64,
) -> Vec<Complex64> {
    let l2 = lambda * lambda;
    (0..m * m)
        .map(|i| a2[i] * l2 + a1[i] * lambda + a0[i])
        .collect()
}

/// A unit right null vector of the n×n matrix `a` (destroyed): LU with
/// complete pivoting, the last (smallest) pivot treated as zero and the
/// triangular system back-substituted with that unknown set to one.
pub fn null_vector(a: &mut [Complex64], n: usize) -> Vec<Complex64> {
    if n == 0 {
        return Vec::new();
    }
    let mut cols: Vec<usize> = (0..n).collect();
    let scale = a.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let floor = if scale > 0.0 {
        scale * f64::EPSILON * 1e-3
    } else {
        f64::MIN_POSITIVE
    };
    for c in 0..n {
        let (mut pr, mut pc, mut best) = (c, c, -1.0);
        for r in c..n {
            for j in c..n {
                let v = a[r * n + j].norm();
                if v > best {
                    best = v;
                    pr = r;
                    pc = j;
                }
            }
        }
        if pr != c {
            for j in 0..n {
                a.swap(c * n + j, pr * n + j);
            }
        }
        if pc != c {
            for r in 0..n {
                a.swap(r * n + c, r * n + pc);
            }
            cols.swap(c, pc);
        }
        if c == n - 1 {
            break;
        }
        let d = a[c * n + c];
        if d.norm() <= floor {
            // rank deficiency before the last column: the remaining block is
            // zero; any vector supported on it lies in the null space
            break;
        }
        let inv = ONE / d;
        for r in c + 1..n {
            let f = a[r * n + c] * inv;
            if f == ZERO {
                continue;
            }
            for j in c + 1..n {
                let t = a[c * n + j];
                a[r * n + j] -= f * t;
            }
            a[r * n + c] = ZERO;
        }
    }
    // find the first (numerically) zero pivot, at most the last one
    let mut z = vec![ZERO; n];
    let mut q = n - 1;
    for c in 0..n - 1 {
        if a[c * n + c].norm() <= floor {
            q = c;
            break;
        }
    }
    z[q] = ONE;
    for i in (0..q).rev() {
        let mut s = ZERO;
        for j in i + 1..=q {
            s += a[i * n + j] * z[j];
        }
        z[i] = -s / a[i * n + i];
    }
    let mut x = vec![ZERO; n];
    for (c, &col) in cols.iter().enumerate() {
        x[col] = z[c];
    }
    normalize(&mut x);
    x
}

/// Scale to unit 2-norm with the largest component real and positive (a
/// deterministic phase, so vectors can be compared across calls).
pub fn normalize(x: &mut [Complex64]) {
    let norm = x.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    if norm == 0.0 || !norm.is_finite() {
        return;
    }
    let big = x
        .iter()
        .copied()
        .max_by(|a, b| a.norm_sqr().total_cmp(&b.norm_sqr()))
        .unwrap_or(ONE);
    let phase = big.conj() / big.norm();
    for z in x.iter_mut() {
        *z = *z * phase / norm;
    }
}

/// A unit eigenvector x of (λ² A2 + λ A1 + A0) x = 0 for the eigenvalue
/// `lambda` (as returned by [`quadratic_eigenvalues`]): the null vector of
/// P(λ), improved by two steps of inverse iteration.
pub fn quadratic_eigenvector(
    a2: &[Complex64],
    a1: &[Complex64],
    a0: &[Complex64],
    m: usize,
    lambda: Complex64,
) -> Vec<Complex64> {
    let p = quadratic_matrix(a2, a1, a0, m, lambda);
    let mut work = p.clone();
    let mut x = null_vector(&mut work, m);
    // inverse iteration: solve P(λ) y = x; P is nearly singular, which is the
    // point; a pivot that is exactly zero is nudged to the rounding level
    let mut lu = p;
    let scale = lu.iter().map(|z| z.norm()).fold(0.0, f64::max);
    if scale > 0.0 {
        if let Some(perm) = lu_partial_nudged(&mut lu, m, scale * f64::EPSILON) {
            for _ in 0..2 {
                let mut y = x.clone();
                lu_solve(&lu, &perm, m, &mut y, 1);
                if y.iter().all(|z| z.is_finite()) {
                    normalize(&mut y);
                    x = y;
                }
            }
        }
    }
    x
}

/// Like [`lu_partial`] but pivots smaller than `nudge` are replaced by
/// `nudge` (inverse iteration wants a nearly singular factorisation).
fn lu_partial_nudged(a: &mut [Complex64], n: usize, nudge: f64) -> Option<Vec<usize>> {
    let mut perm: Vec<usize> = (0..n).collect();
    for c in 0..n {
        let mut piv = c;
        let mut best = a[c * n + c].norm();
        for r in c + 1..n {
            let v = a[r * n + c].norm();
            if v > best {
                best = v;
                piv = r;
            }
        }
        if !best.is_finite() {
            return None;
        }
        if piv != c {
            for j in 0..n {
                a.swap(c * n + j, piv * n + j);
            }
            perm.swap(c, piv);
        }
        if a[c * n + c].norm() < nudge {
            a[c * n + c] = Complex64::new(nudge, 0.0);
        }
        let inv = ONE / a[c * n + c];
        for r in c + 1..n {
            let f = a[r * n + c] * inv;
            a[r * n + c] = f;
            if f == ZERO {
                continue;
            }
            for j in c + 1..n {
                let t = a[c * n + j];
                a[r * n + j] -= f * t;
            }
        }
    }
    Some(perm)
}

/// Modal assurance criterion of two complex vectors,
/// MAC = |aᴴb|² / ((aᴴa)(bᴴb)) ∈ [0, 1]; 1 for parallel vectors.
pub fn mac(a: &[Complex64], b: &[Complex64]) -> f64 {
    let ab: Complex64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let aa: f64 = a.iter().map(|z| z.norm_sqr()).sum();
    let bb: f64 = b.iter().map(|z| z.norm_sqr()).sum();
    if aa == 0.0 || bb == 0.0 {
        return 0.0;
    }
    ab.norm_sqr() / (aa * bb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::determinant::determinant_in_place;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    /// Deterministic pseudo-random numbers in [−1, 1).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
        fn complex(&mut self) -> Complex64 {
            c(self.next(), self.next())
        }
    }

    fn matvec(a: &[Complex64], x: &[Complex64], n: usize) -> Vec<Complex64> {
        (0..n)
            .map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum())
            .collect()
    }

    /// Every computed eigenvalue is within `tol` of a distinct expected one.
    fn assert_same_set(got: &[Complex64], want: &[Complex64], tol: f64) {
        assert_eq!(got.len(), want.len());
        let mut used = vec![false; want.len()];
        for g in got {
            let (j, d) = want
                .iter()
                .enumerate()
                .filter(|(j, _)| !used[*j])
                .map(|(j, w)| (j, (g - w).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            assert!(
                d <= tol * want[j].norm().max(1.0),
                "eigenvalue {g} vs {}: {d}",
                want[j]
            );
            used[j] = true;
        }
    }

    #[test]
    fn eigenvalues_of_triangular_matrix_are_its_diagonal() {
        let n = 4;
        let mut a = vec![ZERO; n * n];
        let diag = [c(1.0, 2.0), c(-3.0, 0.5), c(0.0, -1.0), c(7.0, 0.0)];
        let mut rng = Lcg(1);
        for i in 0..n {
            a[i * n + i] = diag[i];
            for j in i + 1..n {
                a[i * n + j] = rng.complex();
            }
        }
        assert_same_set(&eigenvalues(&a, n).unwrap(), &diag, 1e-13);
    }

    #[test]
    fn eigenvalues_of_random_matrix_satisfy_trace_det_and_eigen_equation() {
        for (seed, n) in [(3u64, 1usize), (4, 2), (5, 3), (6, 6), (7, 12), (8, 24)] {
            let mut rng = Lcg(seed);
            let a: Vec<Complex64> = (0..n * n).map(|_| rng.complex()).collect();
            let ev = eigenvalues(&a, n).unwrap();
            let trace: Complex64 = (0..n).map(|i| a[i * n + i]).sum();
            let sum: Complex64 = ev.iter().sum();
            assert!(
                (trace - sum).norm() < 1e-12 * n as f64,
                "n={n}: trace {trace} vs {sum}"
            );
            let prod: Complex64 = ev.iter().product();
            let det = determinant_in_place(&mut a.clone(), n);
            assert!(
                (prod - det).norm() < 1e-11 * det.norm().max(1.0),
                "n={n}: det {det} vs {prod}"
            );
            // A x = λ x with x the null vector of A − λI
            for &l in &ev {
                let mut s = a.clone();
                for i in 0..n {
                    s[i * n + i] -= l;
                }
                let x = null_vector(&mut s, n);
                let ax = matvec(&a, &x, n);
                let res: f64 = ax
                    .iter()
                    .zip(&x)
                    .map(|(p, q)| (p - l * q).norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                assert!(res < 1e-12 * n as f64, "n={n}, λ={l}: residual {res}");
            }
        }
    }

    #[test]
    fn eigenvalues_of_badly_scaled_and_defective_matrices() {
        // companion of (x−1)²(x+2): a double root, then a graded matrix
        let a = vec![
            c(0.0, 0.0),
            c(1.0, 0.0),
            c(0.0, 0.0),
            c(0.0, 0.0),
            c(0.0, 0.0),
            c(1.0, 0.0),
            c(-2.0, 0.0),
            c(3.0, 0.0),
            c(0.0, 0.0),
        ];
        let ev = eigenvalues(&a, 3).unwrap();
        // a double root is only accurate to √ε
        assert_same_set(&ev, &[c(1.0, 0.0), c(1.0, 0.0), c(-2.0, 0.0)], 1e-7);
        let d = [c(1e-6, 1e-6), c(1.0, 0.0), c(1e6, -3e5)];
        let mut g = vec![ZERO; 9];
        for i in 0..3 {
            g[i * 3 + i] = d[i];
        }
        g[1] = c(1e3, 0.0);
        g[2] = c(-1e5, 1.0);
        g[5] = c(1e4, 2.0);
        let ev = eigenvalues(&g, 3).unwrap();
        for w in d.iter() {
            let best = ev
                .iter()
                .map(|z| (z - w).norm() / w.norm())
                .fold(f64::INFINITY, f64::min);
            assert!(best < 1e-10, "{w}: {best}");
        }
    }

    #[test]
    fn eigenvalues_of_cyclic_permutation_are_roots_of_unity() {
        // the classic case where an unshifted or Wilkinson-shifted QR stalls
        for n in [2usize, 3, 5, 8] {
            let mut a = vec![ZERO; n * n];
            for i in 0..n {
                a[((i + 1) % n) * n + i] = ONE;
            }
            let want: Vec<Complex64> = (0..n)
                .map(|k| {
                    Complex64::from_polar(1.0, 2.0 * std::f64::consts::PI * k as f64 / n as f64)
                })
                .collect();
            assert_same_set(&eigenvalues(&a, n).unwrap(), &want, 1e-12);
        }
        // zero and identity matrices
        assert_same_set(&eigenvalues(&[ZERO; 9], 3).unwrap(), &[ZERO; 3], 0.0);
        let id = [ONE, ZERO, ZERO, ONE];
        assert_same_set(&eigenvalues(&id, 2).unwrap(), &[ONE, ONE], 1e-15);
    }

    #[test]
    fn eigenvalues_of_many_random_matrices_converge() {
        let mut rng = Lcg(99);
        for trial in 0..300 {
            let n = 1 + trial % 30;
            let a: Vec<Complex64> = (0..n * n).map(|_| rng.complex()).collect();
            let ev = eigenvalues(&a, n).unwrap_or_else(|e| panic!("trial {trial}, n={n}: {e}"));
            let trace: Complex64 = (0..n).map(|i| a[i * n + i]).sum();
            let sum: Complex64 = ev.iter().sum();
            assert!((trace - sum).norm() < 1e-11 * n as f64);
        }
    }

    #[test]
    fn quadratic_diagonal_system_has_analytic_roots() {
        // m_i λ² + d_i λ + k_i = 0 per diagonal entry (complex coefficients)
        let m = 3;
        let md = [c(2.0, 0.0), c(1.0, 0.5), c(1e-3, 0.0)];
        let dd = [c(0.1, 0.0), c(0.0, -1.0), c(0.02, 0.0)];
        let kd = [c(8.0, 0.0), c(3.0, 1.0), c(5.0, 0.0)];
        let (mut a2, mut a1, mut a0) = (vec![ZERO; 9], vec![ZERO; 9], vec![ZERO; 9]);
        let mut want = Vec::new();
        for i in 0..m {
            a2[i * m + i] = md[i];
            a1[i * m + i] = dd[i];
            a0[i * m + i] = kd[i];
            let disc = (dd[i] * dd[i] - 4.0 * md[i] * kd[i]).sqrt();
            want.push((-dd[i] + disc) / (2.0 * md[i]));
            want.push((-dd[i] - disc) / (2.0 * md[i]));
        }
        let ev = quadratic_eigenvalues(&a2, &a1, &a0, m).unwrap();
        assert_same_set(&ev, &want, 1e-12);
        // eigenvectors are the unit vectors
        for (i, w) in want.iter().enumerate() {
            let x = quadratic_eigenvector(&a2, &a1, &a0, m, *w);
            let mut e = vec![ZERO; m];
            e[i / 2] = ONE;
            assert!((mac(&x, &e) - 1.0).abs() < 1e-12, "mode {i}: {x:?}");
        }
    }

    #[test]
    fn quadratic_coupled_system_determinant_vanishes_at_each_eigenvalue() {
        // a 2×2 coupled, non-symmetric, complex system (flutter-like)
        let m = 2;
        let a2 = vec![c(1.0, 0.0), ZERO, ZERO, c(0.5, 0.0)];
        let a1 = vec![c(0.02, 0.0), c(0.0, 0.3), c(-0.1, 0.05), c(0.01, 0.0)];
        let a0 = vec![c(1.0, 0.0), c(0.4, -0.2), c(-0.7, 0.1), c(3.0, 0.0)];
        let ev = quadratic_eigenvalues(&a2, &a1, &a0, m).unwrap();
        assert_eq!(ev.len(), 4);
        // det P(λ) is a quartic with leading coefficient det A2 = 0.5: the
        // product of the roots is det A0 / det A2
        let prod: Complex64 = ev.iter().product();
        let d0 = determinant_in_place(&mut a0.clone(), 2);
        assert!((prod - d0 / 0.5).norm() < 1e-12 * prod.norm());
        for &l in &ev {
            let p = quadratic_matrix(&a2, &a1, &a0, m, l);
            let scale = (p[0] * p[3]).norm() + (p[1] * p[2]).norm() + l.norm_sqr() * l.norm_sqr();
            let det = determinant_in_place(&mut p.clone(), 2);
            assert!(det.norm() < 1e-13 * scale, "λ={l}: det {det}");
            let x = quadratic_eigenvector(&a2, &a1, &a0, m, l);
            let px = matvec(&p, &x, m);
            let res = px.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
            assert!(res < 1e-12 * (1.0 + l.norm_sqr()), "λ={l}: residual {res}");
        }
    }

    #[test]
    fn quadratic_random_system_residuals_are_small() {
        let mut rng = Lcg(42);
        for m in [1usize, 3, 6, 12] {
            let a2: Vec<Complex64> = (0..m * m)
                .map(|i| {
                    if i % (m + 1) == 0 {
                        c(2.0, 0.0) + rng.complex() * 0.1
                    } else {
                        rng.complex() * 0.1
                    }
                })
                .collect();
            let a1: Vec<Complex64> = (0..m * m).map(|_| rng.complex()).collect();
            let a0: Vec<Complex64> = (0..m * m).map(|_| rng.complex() * 100.0).collect();
            let ev = quadratic_eigenvalues(&a2, &a1, &a0, m).unwrap();
            assert_eq!(ev.len(), 2 * m);
            for &l in &ev {
                let x = quadratic_eigenvector(&a2, &a1, &a0, m, l);
                let p = quadratic_matrix(&a2, &a1, &a0, m, l);
                let res = matvec(&p, &x, m)
                    .iter()
                    .map(|z| z.norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                let scale =
                    frobenius(&a2) * l.norm_sqr() + frobenius(&a1) * l.norm() + frobenius(&a0);
                assert!(
                    res < 1e-13 * scale * m as f64,
                    "m={m}, λ={l}: residual {res} (scale {scale})"
                );
            }
        }
    }

    #[test]
    fn singular_leading_coefficient_is_reported() {
        let z = vec![ZERO; 4];
        let one = vec![ONE, ZERO, ZERO, ONE];
        assert_eq!(
            quadratic_eigenvalues(&z, &one, &one, 2),
            Err(QepError::Singular)
        );
        let nan = vec![c(f64::NAN, 0.0), ZERO, ZERO, ONE];
        assert_eq!(
            quadratic_eigenvalues(&one, &one, &nan, 2),
            Err(QepError::Singular)
        );
    }

    #[test]
    fn mac_is_one_for_parallel_and_zero_for_orthogonal_vectors() {
        let a = [c(1.0, 1.0), c(0.0, 2.0)];
        let b: Vec<Complex64> = a.iter().map(|z| z * c(0.3, -2.0)).collect();
        assert!((mac(&a, &b) - 1.0).abs() < 1e-15);
        assert!(mac(&[ONE, ZERO], &[ZERO, ONE]).abs() < 1e-15);
    }
}
