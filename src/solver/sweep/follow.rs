//! A mode followed from speed to speed by its eigenvector as well as by its
//! root (docs/method.md §4 step 8). The starting values of the next speed
//! (eqs. 20-23) follow the root; where two modes' roots come close the
//! iteration from them may land on the other mode's root. The eigenvector
//! (modal coordinates, §8) changes little from one speed to the next, so a
//! root whose eigenvector is unlike the mode's at the previous speed is
//! another mode's: the mode is then solved again from the eigen solver's
//! root whose eigenvector is most like its own.

use super::curves::ModeCurve;
use super::identity::{settled_root, to_36_bits, ROOT};
use crate::aero::FlutterSystem;
use crate::solver::eigen::EigenSolver;
use crate::solver::{PointFailure, PointSolver};
use num_complex::Complex64;

/// A root is still the mode's when the MAC of its eigenvector with the
/// mode's at the previous speed ([`mac`]) is at least this: more alike than
/// unlike. Along a curve the MAC from speed to speed is close to 1; two
/// modes that swap roots have eigenvectors each dominated by the other mode.
const FOLLOWS: f64 = 0.9;

/// The solver's own residual estimate below which its vector is trusted
/// without computing the exact one: the pK-F roots of every example and
/// benchmark case estimate at most 1.4e-5 (most 1e-10 and less; the LU is
/// that of the last iterate, not of the root), a point that was no root
/// (exact residual 0.09, seen on a generated case) far more.
const SURE: f64 = 1e-3;

/// The modal assurance criterion of two eigenvectors in modal coordinates,
/// weighted by the generalized masses as the kinetic-energy shares of
/// `identity::shares` are: |Σ Mgⱼ āⱼ bⱼ|² / (Σ Mgⱼ|aⱼ|² · Σ Mgⱼ|bⱼ|²), 1 for
/// one shape, 0 for shapes orthogonal in the mass; independent of how each
/// mode shape is scaled.
pub fn mac(sys: &FlutterSystem, a: &[Complex64], b: &[Complex64]) -> f64 {
    let mut ab = Complex64::new(0.0, 0.0);
    let (mut aa, mut bb) = (0.0, 0.0);
    for ((x, y), mode) in a.iter().zip(b).zip(&sys.modes) {
        let w = mode.generalized_mass;
        ab += x.conj() * y * w;
        aa += w * x.norm_sqr();
        bb += w * y.norm_sqr();
    }
    if aa > 0.0 && bb > 0.0 && (aa * bb).is_finite() {
        ab.norm_sqr() / (aa * bb)
    } else {
        0.0
    }
}

/// What the sweep keeps to follow its modes, per thread: the eigen
/// solver's buffers, made on first use (most sweeps never need them), and
/// the spare vector that the solver's eigenvector of each new root is
/// written into ([`PointSolver::root_vector`]) and swapped with the mode's
/// last one when kept: no allocation per point.
#[derive(Default)]
pub(super) struct Follower {
    eig: Option<EigenSolver>,
    /// The solver's vector of the point being checked.
    pub(super) spare: Vec<Complex64>,
}

impl Follower {
    fn eig(&mut self, m: usize) -> &mut EigenSolver {
        self.eig.get_or_insert_with(|| EigenSolver::new(m))
    }

    /// The outcome of one point of `mode` at speed `u`, checked against the
    /// mode's eigenvector at its last point (`c.vector`, updated to the
    /// eigenvector of the root kept).
    ///
    /// - At the mode's first point (no vector yet) the root is its own
    ///   already (`identity::own_first_roots`); only its eigenvector is
    ///   computed.
    /// - Otherwise the solver's vector (in [`Self::spare`], with the
    ///   residual estimate `cheap`; `None`: the solver has none) settles it
    ///   when that estimate is at most [`SURE`] and its MAC with the last
    ///   vector at least [`FOLLOWS`]: the root is kept bit for bit, as on
    ///   nearly every point.
    /// - Else the exact null vector and its residual are computed
    ///   ([`EigenSolver::vector_near`]). A root whose MAC is below
    ///   [`FOLLOWS`], or a point that is no root (residual above
    ///   `identity::ROOT`: an iteration that stopped where the determinant
    ///   is not zero), is solved again from the root of eq. 15 whose
    ///   eigenvector is most like the last one ([`followed_root`]); the new
    ///   root is taken if it is a root with the larger MAC. A point that is
    ///   no root and cannot be solved again is reported as not converged.
    ///
    /// A failed point is left as it is.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn point(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        solver: &mut dyn PointSolver,
        c: &mut ModeCurve,
        result: Result<Complex64, PointFailure>,
        cheap: Option<f64>,
    ) -> Result<Complex64, PointFailure> {
        let Ok(p) = result else {
            return result;
        };
        let m = sys.m();
        if c.vector.is_empty() {
            let mut e = vec![Complex64::new(0.0, 0.0); m];
            e[mode] = Complex64::new(1.0, 0.0);
            if let Ok((x, _)) = self.eig(m).vector_near(sys, u, p, &e, ROOT) {
                c.vector = x;
            }
            return result;
        }
        if cheap.is_some_and(|r| r <= SURE) && mac(sys, &c.vector, &self.spare) >= FOLLOWS {
            std::mem::swap(&mut c.vector, &mut self.spare);
            return result;
        }
        let last = &c.vector;
        let Ok((x, residual)) = self.eig(m).vector_near(sys, u, p, last, ROOT) else {
            return result;
        };
        let root = residual <= ROOT;
        let kept = if root { mac(sys, last, &x) } else { 0.0 };
        if kept >= FOLLOWS {
            c.vector = x;
            return result;
        }
        let k =
            c.p.last()
                .map_or(p.im, |q| q.im * c.velocity.last().copied().unwrap_or(u) / u);
        if let Some(r) = followed_root(self.eig(m), sys, u, &c.vector, k) {
            let r = to_36_bits(r);
            if let Ok(q) = solver.solve(sys, u, mode, r, r * (1.0 + 1e-7)) {
                let near = self.eig(m).vector_near(sys, u, q, &c.vector, ROOT);
                if let Ok((y, res)) = near {
                    if res <= ROOT && mac(sys, &c.vector, &y) > kept {
                        c.vector = y;
                        return Ok(q);
                    }
                }
            }
        }
        if root {
            c.vector = x;
            result
        } else {
            Err(PointFailure::NoConvergence { iterations: 0 })
        }
    }
}

/// The root of eq. 15 at speed `u` whose eigenvector is most like `last`
/// (largest [`mac`], Im p > 0), at a fixed K from `k` and K ← Im p repeated
/// (`identity::settled_root`).
fn followed_root(
    eig: &mut EigenSolver,
    sys: &FlutterSystem,
    u: f64,
    last: &[Complex64],
    k: f64,
) -> Option<Complex64> {
    settled_root(eig, sys, u, k, |roots| {
        roots
            .iter()
            .filter(|(p, _)| p.im > 0.0 && p.is_finite())
            .map(|(p, x)| (mac(sys, last, x), *p))
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, p)| p)
    })
}
