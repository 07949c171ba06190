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
//! (after the parameter scaling of [`companion`]) whose eigenvalues are the
//! diagonal of its complex Schur form, from nalgebra's `Schur::try_new` with
//! an iteration limit, so that a matrix on which the QR iteration stalls gives
//! [`QepError::NoConvergence`] instead of a hang. A2⁻¹ is applied through
//! nalgebra's LU. An eigenvector of a given eigenvalue is the right singular
//! vector of the smallest singular value of the m×m matrix P(λ) (nalgebra's
//! SVD, also with an iteration limit).
//!
//! nalgebra replaced a hand-written balancing, Householder-Hessenberg and
//! single-shift complex QR: the eigen solver's flutter speeds and frequencies
//! moved by ≤ 1e-14 relative, and both solvers agree with an independent
//! numpy/scipy reference to 1e-8 (tests/validation.rs). `Schur::try_new`, the
//! only entry point with an iteration limit, always forms Q and does no
//! balancing, so the eigen solver takes a Schur form only where Newton steps
//! on the m×m P(λ) ([`refine_quadratic_eigenpair`], one LU each) cannot show
//! that they follow the root its selection would pick
//! ([`super::eigen::EigenSolver`]). The Schur forms left are 38 % of
//! benchmark (b)'s instructions, so a Q-free Schur from another crate (a
//! large addition to the .wasm) would save at most a fifth of (b), and
//! balancing is a round-off matter after the parameter scaling of
//! [`companion`]: neither was added (docs/benchmarks/2026-12-18.md, "Eigen
//! solver on nalgebra").
//! nalgebra also has no exceptional shifts: on an exact cyclic permutation
//! matrix it can stall and report `NoConvergence` (see the tests), which
//! flutter matrices have not shown.
//!
//! The slices these functions take and return are dense and row-major:
//! entry (i, j) of an n×n matrix is `a[i*n + j]`.

use nalgebra::{DMatrix, Schur, SVD};
use num_complex::Complex64;

const ZERO: Complex64 = Complex64::new(0.0, 0.0);
const ONE: Complex64 = Complex64::new(1.0, 0.0);

/// Why an eigenvalue computation failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QepError {
    /// The leading coefficient A2 is singular (to working precision) or a
    /// matrix holds a non-finite entry.
    Singular,
    /// The QR (or SVD) iteration did not converge within its iteration limit.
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

/// Iteration limit of the Schur and SVD iterations for an n×n matrix: about
/// 30 double-shift steps per eigenvalue (LAPACK's `zlahqr` allows 30 per
/// eigenvalue; flutter matrices need 2-4).
fn iteration_limit(n: usize) -> usize {
    30 * n.max(1) + 100
}

fn finite(a: &[Complex64]) -> bool {
    a.iter().all(|z| z.re.is_finite() && z.im.is_finite())
}

/// Eigenvalues of the general complex n×n matrix `a` (row-major), in no
/// particular order: the diagonal of its complex Schur form.
pub fn eigenvalues(a: &[Complex64], n: usize) -> Result<Vec<Complex64>, QepError> {
    assert_eq!(a.len(), n * n, "matrix must be n×n");
    if !finite(a) {
        return Err(QepError::Singular);
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    let m = DMatrix::from_row_slice(n, n, a);
    let schur =
        Schur::try_new(m, f64::EPSILON, iteration_limit(n)).ok_or(QepError::NoConvergence)?;
    // complex arithmetic: the Schur form is triangular, every 2×2 block split
    let ev = schur.eigenvalues().ok_or(QepError::NoConvergence)?;
    if !finite(ev.as_slice()) {
        return Err(QepError::NoConvergence);
    }
    Ok(ev.iter().copied().collect())
}

fn frobenius(a: &[Complex64]) -> f64 {
    a.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt()
}

/// The 2m×2m companion matrix (row-major) of (γ²μ² A2 + γμ A1 + A0) x = 0
/// with the parameter scaling λ = γμ, γ = √(‖A0‖/‖A2‖) (Fan, Lin & Van
/// Dooren 2004), which balances the three coefficients. Returns (C, γ).
pub fn companion(
    a2: &[Complex64],
    a1: &[Complex64],
    a0: &[Complex64],
    m: usize,
) -> Result<(Vec<Complex64>, f64), QepError> {
    assert!(a2.len() == m * m && a1.len() == m * m && a0.len() == m * m);
    if !(finite(a2) && finite(a1) && finite(a0)) {
        return Err(QepError::Singular);
    }
    let (n2, n0) = (frobenius(a2), frobenius(a0));
    if n2 == 0.0 {
        return Err(QepError::Singular);
    }
    let gamma = if n0 > 0.0 { (n0 / n2).sqrt() } else { 1.0 };
    let lead = DMatrix::from_row_slice(m, m, a2) * Complex64::new(gamma * gamma, 0.0);
    let lu = lead.lu();
    // a pivot below 1e3 ε ‖γ²A2‖ counts as zero: A2 singular to working precision
    let tiny = 1e3 * f64::EPSILON * n2 * gamma * gamma;
    let u = lu.u();
    if (0..m).any(|i| u[(i, i)].norm() <= tiny) {
        return Err(QepError::Singular);
    }
    // right-hand sides [A0 | γ A1], m × 2m
    let r = 2 * m;
    let rhs = DMatrix::from_fn(m, r, |i, j| {
        if j < m {
            a0[i * m + j]
        } else {
            a1[i * m + j - m] * gamma
        }
    });
    let sol = lu.solve(&rhs).ok_or(QepError::Singular)?;
    let n = 2 * m;
    let mut c = vec![ZERO; n * n];
    for i in 0..m {
        c[i * n + m + i] = ONE;
        for j in 0..r {
            c[(m + i) * n + j] = -sol[(i, j)];
        }
    }
    if !finite(&c) {
        return Err(QepError::Singular);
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

/// A unit right null vector of the n×n matrix `a` (row-major), normalised
/// as by [`normalize`]: the right singular vector of its smallest singular
/// value (nalgebra's SVD). For a matrix of rank n − 1 to round-off this is
/// the null vector to the accuracy of the SVD, ‖A x‖ ≈ σ_min.
pub fn null_vector(a: &[Complex64], n: usize) -> Result<Vec<Complex64>, QepError> {
    assert_eq!(a.len(), n * n, "matrix must be n×n");
    if !finite(a) {
        return Err(QepError::Singular);
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    let svd = SVD::try_new(
        DMatrix::from_row_slice(n, n, a),
        false,
        true,
        f64::EPSILON,
        iteration_limit(n),
    )
    .ok_or(QepError::NoConvergence)?;
    let v_t = svd.v_t.as_ref().ok_or(QepError::NoConvergence)?;
    let smallest = (0..n)
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .unwrap_or(0);
    // rows of Vᴴ are the conjugated right singular vectors
    let mut x: Vec<Complex64> = (0..n).map(|j| v_t[(smallest, j)].conj()).collect();
    if !finite(&x) {
        return Err(QepError::NoConvergence);
    }
    normalize(&mut x);
    Ok(x)
}

/// The null vector of the nearly singular n×n matrix `a` (row-major) by one
/// step of inverse iteration from `start`: x = A⁻¹·start (nalgebra's LU,
/// partial pivoting), normalised as by [`normalize`]. At a root of eq. 15
/// A's smallest singular value is at round-off and the next ones are not,
/// so one step leaves the null vector to about σ_min/σ₂ (the caller checks
/// the residual). One LU where [`null_vector`] takes an SVD: the sweep
/// computes it at every point to follow each mode (`sweep/follow.rs`).
pub fn null_vector_from(
    a: &[Complex64],
    n: usize,
    start: &[Complex64],
) -> Result<Vec<Complex64>, QepError> {
    assert!(a.len() == n * n && start.len() == n, "matrix must be n×n");
    if !finite(a) || !finite(start) {
        return Err(QepError::Singular);
    }
    let mut y = DMatrix::from_column_slice(n, 1, start);
    if !DMatrix::from_row_slice(n, n, a).lu().solve_mut(&mut y) {
        return Err(QepError::Singular);
    }
    let mut x: Vec<Complex64> = y.iter().copied().collect();
    if !finite(&x) || x.iter().all(|z| z.norm_sqr() == 0.0) {
        return Err(QepError::NoConvergence);
    }
    normalize(&mut x);
    Ok(x)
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
/// P(λ) by [`null_vector`].
pub fn quadratic_eigenvector(
    a2: &[Complex64],
    a1: &[Complex64],
    a0: &[Complex64],
    m: usize,
    lambda: Complex64,
) -> Result<Vec<Complex64>, QepError> {
    null_vector(&quadratic_matrix(a2, a1, a0, m, lambda), m)
}

/// Newton's method for one eigenpair of (λ² A2 + λ A1 + A0) x = 0 (m×m
/// complex, row-major) from a nearby estimate (λ0, x0): the nonlinear
/// inverse iteration of Ruhe (1973), i.e. Newton on
/// [P(λ) u = 0, wᴴu = 1] with w = x0:
///
/// ```text
/// z = P(λ)⁻¹ P′(λ) u,   λ ← λ − 1/(wᴴz),   u ← z/(wᴴz),   P′(λ) = 2λ A2 + A1,
/// ```
///
/// one LU of the m×m matrix P(λ) (nalgebra's, partial pivoting) per step,
/// quadratically convergent to a simple eigenvalue. It stops when a step
/// is below 1e-13 |λ| (the eigenvalue then carries the LU's round-off, about
/// what the Schur form gives) and returns λ with the unit eigenvector u
/// normalised by [`normalize`]; after `max_steps` steps, a singular P(λ), a
/// zero x0 or a non-finite value it returns [`QepError::NoConvergence`].
/// It converges to *an* eigenvalue near λ0, not necessarily the nearest:
/// the caller decides whether it is the one it wanted
/// ([`super::eigen::EigenSolver`] checks it against the roots of its last
/// Schur form).
pub fn refine_quadratic_eigenpair(
    a2: &[Complex64],
    a1: &[Complex64],
    a0: &[Complex64],
    m: usize,
    lambda0: Complex64,
    x0: &[Complex64],
    max_steps: usize,
) -> Result<(Complex64, Vec<Complex64>), QepError> {
    assert!(a2.len() == m * m && a1.len() == m * m && a0.len() == m * m && x0.len() == m);
    let w: Vec<Complex64> = x0.to_vec();
    let wx: Complex64 = w.iter().map(|z| z.norm_sqr()).sum::<f64>().into();
    if m == 0 || !lambda0.is_finite() || !finite(x0) || wx.re == 0.0 {
        return Err(QepError::NoConvergence);
    }
    let mut u: Vec<Complex64> = x0.iter().map(|z| z / wx).collect();
    let mut lambda = lambda0;
    let mut y = DMatrix::from_element(m, 1, ZERO);
    for _ in 0..max_steps {
        let p = DMatrix::from_row_slice(m, m, &quadratic_matrix(a2, a1, a0, m, lambda));
        // y = P′(λ) u
        for i in 0..m {
            let row = i * m..(i + 1) * m;
            y[i] = a2[row.clone()]
                .iter()
                .zip(&a1[row])
                .zip(&u)
                .map(|((b2, b1), uj)| (b2 * (2.0 * lambda) + b1) * uj)
                .sum();
        }
        if !p.lu().solve_mut(&mut y) {
            return Err(QepError::NoConvergence);
        }
        let wz: Complex64 = w.iter().zip(y.iter()).map(|(a, b)| a.conj() * b).sum();
        let step = wz.inv();
        if !step.is_finite() || !finite(y.as_slice()) {
            return Err(QepError::NoConvergence);
        }
        lambda -= step;
        for (ui, zi) in u.iter_mut().zip(y.iter()) {
            *ui = zi * step;
        }
        if step.norm() <= 1e-13 * lambda.norm() {
            normalize(&mut u);
            return Ok((lambda, u));
        }
    }
    Err(QepError::NoConvergence)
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
                let x = null_vector(&s, n).unwrap();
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
    fn cyclic_permutation_gives_roots_of_unity_or_reports_a_stall() {
        // The classic matrix on which a QR iteration without exceptional
        // shifts stalls: nalgebra's double-shift Schur has none, and for
        // some n (5 or 8 here) it reaches its iteration limit and says so
        // instead of looping (the hand-written QR this replaced had
        // exceptional shifts and found the roots of unity). It never returns
        // wrong eigenvalues. Flutter matrices are not of this kind; the eigen
        // solver would report such a point as not converged (a warning).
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
            match eigenvalues(&a, n) {
                Ok(ev) => assert_same_set(&ev, &want, 1e-12),
                Err(QepError::NoConvergence) if n > 3 => println!("n={n}: no convergence"),
                other => panic!("n={n}: {other:?}"),
            }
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
            let x = quadratic_eigenvector(&a2, &a1, &a0, m, *w).unwrap();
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
            let x = quadratic_eigenvector(&a2, &a1, &a0, m, l).unwrap();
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
                let x = quadratic_eigenvector(&a2, &a1, &a0, m, l).unwrap();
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
    fn newton_refinement_reaches_the_schur_eigenvalue_it_starts_near() {
        let mut rng = Lcg(7);
        for m in [1usize, 2, 5, 12] {
            let a2: Vec<Complex64> = (0..m * m)
                .map(|i| if i % (m + 1) == 0 { c(1.0, 0.0) } else { ZERO })
                .collect();
            let a1: Vec<Complex64> = (0..m * m).map(|_| rng.complex() * 0.1).collect();
            let a0: Vec<Complex64> = (0..m * m)
                .map(|i| {
                    if i % (m + 1) == 0 {
                        c((1 + i) as f64, 0.0)
                    } else {
                        rng.complex() * 0.2
                    }
                })
                .collect();
            for &l in &quadratic_eigenvalues(&a2, &a1, &a0, m).unwrap() {
                let x = quadratic_eigenvector(&a2, &a1, &a0, m, l).unwrap();
                // start 1e-4 off, with a perturbed vector
                let start = l * c(1.0 + 1e-4, -1e-4);
                let x0: Vec<Complex64> = x.iter().map(|z| z + rng.complex() * 1e-3).collect();
                let (r, y) = refine_quadratic_eigenpair(&a2, &a1, &a0, m, start, &x0, 8).unwrap();
                assert!((r - l).norm() <= 1e-13 * l.norm(), "m={m}: {r} vs {l}");
                assert!((mac(&x, &y) - 1.0).abs() < 1e-12, "m={m}: MAC");
            }
        }
        // no vector or a non-finite start: an error, not a panic
        let one = [ONE];
        assert!(refine_quadratic_eigenpair(&one, &one, &one, 1, ONE, &[ZERO], 8).is_err());
        let nan = c(f64::NAN, 0.0);
        assert!(refine_quadratic_eigenpair(&one, &one, &one, 1, nan, &one, 8).is_err());
        // an exact eigenvalue as the start: P(λ) singular, reported
        let a0 = [c(-1.0, 0.0)];
        let zero = [ZERO];
        assert!(refine_quadratic_eigenpair(&one, &zero, &a0, 1, ONE, &one, 8).is_err());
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
