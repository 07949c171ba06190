//! The generalized symmetric eigenproblem K φ = λ M φ (K symmetric positive
//! definite here, M symmetric positive definite) with nalgebra: M = L Lᵀ by
//! Cholesky, then the standard symmetric problem (L⁻¹ K L⁻ᵀ) y = λ y by
//! `SymmetricEigen`, φ = L⁻ᵀ y (Golub & Van Loan 2013, *Matrix
//! Computations*, §8.7.2).

use nalgebra::{Cholesky, DMatrix, SymmetricEigen};

/// One eigenpair: λ = ω² and φ with φᵀ M φ = 1.
pub struct Pair {
    pub lambda: f64,
    pub phi: Vec<f64>,
}

/// Why no eigenpairs: M not positive definite (a field without mass) or a
/// non-finite or non-positive eigenvalue (a mechanism).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Failure {
    MassNotPositive,
    NotStable,
    /// Subspace iteration only: not converged (the dense solver is used).
    NotConverged,
}

/// The `count` lowest eigenpairs, lowest first.
pub fn lowest(k: DMatrix<f64>, m: DMatrix<f64>, count: usize) -> Result<Vec<Pair>, Failure> {
    let n = k.nrows();
    let chol = Cholesky::new(m).ok_or(Failure::MassNotPositive)?;
    let l = chol.l();
    // C = L⁻¹ K L⁻ᵀ: X = L⁻¹ K, then C = L⁻¹ Xᵀ (K symmetric)
    let x = l
        .solve_lower_triangular(&k)
        .ok_or(Failure::MassNotPositive)?;
    let mut c = l
        .solve_lower_triangular(&x.transpose())
        .ok_or(Failure::MassNotPositive)?;
    // symmetrize against rounding
    for i in 0..n {
        for j in 0..i {
            let v = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = v;
            c[(j, i)] = v;
        }
    }
    let eig = SymmetricEigen::new(c);
    let mut order: Vec<usize> = (0..n).collect();
    crate::sort::sort_by(&mut order, |&a, &b| {
        eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b])
    });
    let lt = l.transpose();
    let mut out = Vec::with_capacity(count);
    for &i in order.iter().take(count) {
        let lambda = eig.eigenvalues[i];
        if !(lambda.is_finite() && lambda > 0.0) {
            return Err(Failure::NotStable);
        }
        let y = eig.eigenvectors.column(i).into_owned();
        let phi = lt.solve_upper_triangular(&y).ok_or(Failure::NotStable)?;
        if phi.iter().any(|v| !v.is_finite()) {
            return Err(Failure::NotStable);
        }
        out.push(Pair {
            lambda,
            phi: phi.iter().copied().collect(),
        });
    }
    Ok(out)
}
