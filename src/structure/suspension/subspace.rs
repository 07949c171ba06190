//! The lowest eigenpairs of K φ = λ M φ for banded K (plus a few rank-one
//! terms) and banded M by subspace iteration (Bathe 2014, *Finite Element
//! Procedures*, §11.6): q = max(2p, p + 8) vectors, each step one solve
//! with the banded Cholesky factor of K (Woodbury's identity for the
//! rank-one terms) and a Rayleigh-Ritz projection, whose q × q generalized
//! eigenproblem is solved with nalgebra ([`super::eigen::lowest`]).
//!
//! Measured on the example bridge (100 elements, 12 modes): 6.6 ms native
//! against 148 ms for the dense reduction of the whole problem, whose cost
//! grows as n³ (docs/benchmarks/2026-12-15.md, "Suspension-bridge modes");
//! the eigenvalues agree to 2e-9 (tests/suspension.rs,
//! `subspace_matches_dense`).

use super::eigen::{self, Failure, Pair};
use super::line::Matrices;
use nalgebra::{DMatrix, DVector};

/// Converged when every wanted pair's residual ‖Kφ − λMφ‖ is below this
/// fraction of ‖Kφ‖.
const TOLERANCE: f64 = 1e-11;
/// Iterations before giving up (then the caller solves densely).
const MAX_ITERATIONS: usize = 200;

/// The `count` lowest pairs, lowest first, φᵀ M φ = 1; `Err` when K is not
/// positive definite or the iteration did not converge.
pub fn lowest(mats: &Matrices, count: usize) -> Result<Vec<Pair>, Failure> {
    let n = mats.k.n;
    let q = (2 * count).max(count + 8).min(n);
    let solver = Solver::new(mats)?;
    // deterministic pseudo-random start (a linear congruential generator)
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    let x0: Vec<Vec<f64>> = (0..q).map(|_| (0..n).map(|_| next()).collect()).collect();
    // y = M x for the current vectors
    let mut y: Vec<Vec<f64>> = x0
        .iter()
        .map(|x| {
            let mut v = vec![0.0; n];
            mats.m.mul(x, &mut v);
            v
        })
        .collect();
    for _ in 0..MAX_ITERATIONS {
        // x̄ = K⁻¹ y, so K x̄ = y
        let xb: Vec<Vec<f64>> = y
            .iter()
            .map(|yc| {
                let mut v = yc.clone();
                solver.solve(&mut v);
                v
            })
            .collect();
        let mxb: Vec<Vec<f64>> = xb
            .iter()
            .map(|x| {
                let mut v = vec![0.0; n];
                mats.m.mul(x, &mut v);
                v
            })
            .collect();
        let kr = DMatrix::from_fn(q, q, |i, j| 0.5 * (dot(&xb[i], &y[j]) + dot(&xb[j], &y[i])));
        let mr = DMatrix::from_fn(q, q, |i, j| {
            0.5 * (dot(&xb[i], &mxb[j]) + dot(&xb[j], &mxb[i]))
        });
        let ritz = eigen::lowest(kr, mr, q)?;
        let combine = |cols: &[Vec<f64>], coef: &[f64]| -> Vec<f64> {
            let mut v = vec![0.0; n];
            for (c, a) in cols.iter().zip(coef) {
                v.iter_mut().zip(c).for_each(|(o, x)| *o += a * x);
            }
            v
        };
        let mut converged = true;
        let mut pairs = Vec::with_capacity(count);
        let mut next_y = Vec::with_capacity(q);
        for (j, r) in ritz.iter().enumerate() {
            let mx = combine(&mxb, &r.phi);
            if j < count {
                let kx = combine(&y, &r.phi);
                let res: f64 = kx
                    .iter()
                    .zip(&mx)
                    .map(|(a, b)| (a - r.lambda * b).powi(2))
                    .sum::<f64>()
                    .sqrt();
                converged &= res <= TOLERANCE * dot(&kx, &kx).sqrt();
                pairs.push(Pair {
                    lambda: r.lambda,
                    phi: combine(&xb, &r.phi),
                });
            }
            next_y.push(mx);
        }
        if converged {
            return Ok(pairs);
        }
        y = next_y;
    }
    Err(Failure::NotConverged)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Solves K x = r with K = B + Σ c g gᵀ: B's banded Cholesky factor and
/// Woodbury's identity, x = B⁻¹r − Z S⁻¹ Gᵀ B⁻¹ r with Z = B⁻¹G,
/// S = C⁻¹ + Gᵀ Z.
struct Solver {
    chol: super::band::BandCholesky,
    g: Vec<Vec<f64>>,
    z: Vec<Vec<f64>>,
    s_inv: DMatrix<f64>,
}

impl Solver {
    fn new(mats: &Matrices) -> Result<Self, Failure> {
        let chol = mats.k.cholesky().ok_or(Failure::NotStable)?;
        let g: Vec<Vec<f64>> = mats.stretch.iter().map(|(_, g)| g.clone()).collect();
        let z: Vec<Vec<f64>> = g
            .iter()
            .map(|gc| {
                let mut v = gc.clone();
                chol.solve(&mut v);
                v
            })
            .collect();
        let r = g.len();
        let s = DMatrix::from_fn(r, r, |i, j| {
            dot(&g[i], &z[j]) + if i == j { 1.0 / mats.stretch[i].0 } else { 0.0 }
        });
        let s_inv = s.try_inverse().ok_or(Failure::NotStable)?;
        Ok(Solver { chol, g, z, s_inv })
    }

    fn solve(&self, x: &mut [f64]) {
        self.chol.solve(x);
        if self.g.is_empty() {
            return;
        }
        let gx = DVector::from_iterator(self.g.len(), self.g.iter().map(|g| dot(g, x)));
        let w = &self.s_inv * gx;
        for (zc, wi) in self.z.iter().zip(w.iter()) {
            x.iter_mut().zip(zc).for_each(|(o, zv)| *o -= wi * zv);
        }
    }
}
