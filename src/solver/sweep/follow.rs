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

/// An eigenvector in modal coordinates with the relative residual it
/// leaves ([`PointSolver::root_vector`]).
pub type RootVector = (Vec<Complex64>, f64);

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

/// The outcome of one point of `mode` at speed `u`, checked against the
/// mode's eigenvector at its last point (`c.vector`), with the eigenvector
/// of the root kept (empty when there is none).
///
/// - At the mode's first point (no vector yet) the root is its own already
///   (`identity::own_first_roots`); only its eigenvector is computed.
/// - Otherwise `cheap`, the vector the solver had at no cost with its
///   residual estimate ([`PointSolver::root_vector`], taken right after the
///   solve), settles it when that estimate is at most [`SURE`] and its MAC
///   with the last vector at least [`FOLLOWS`]: the root is kept bit for
///   bit, as on nearly every point.
/// - Else the exact null vector and its residual are computed
///   ([`EigenSolver::vector_near`]). A root whose MAC is below [`FOLLOWS`],
///   or a point that is no root (residual above `identity::ROOT`: an
///   iteration that stopped where the determinant is not zero), is solved
///   again from the root of eq. 15 whose eigenvector is most like the last
///   one ([`followed_root`]); the new root is taken if it is a root with
///   the larger MAC. A point that is no root and cannot be solved again is
///   reported as not converged.
///
/// A failed point is left as it is.
pub(super) fn follow(
    eig: &mut Option<EigenSolver>,
    sys: &FlutterSystem,
    u: f64,
    mode: usize,
    solver: &mut dyn PointSolver,
    c: &ModeCurve,
    (result, cheap): (Result<Complex64, PointFailure>, Option<RootVector>),
) -> (Result<Complex64, PointFailure>, Vec<Complex64>) {
    let Ok(p) = result else {
        return (result, c.vector.clone());
    };
    let m = sys.m();
    let last = &c.vector;
    if last.is_empty() {
        let mut e = vec![Complex64::new(0.0, 0.0); m];
        e[mode] = Complex64::new(1.0, 0.0);
        let x = made(eig, m).vector_near(sys, u, p, &e, ROOT).ok();
        return (result, x.map(|(x, _)| x).unwrap_or_default());
    }
    if let Some((x, residual)) = cheap {
        if residual <= SURE && mac(sys, last, &x) >= FOLLOWS {
            return (result, x);
        }
    }
    let Ok((x, residual)) = made(eig, m).vector_near(sys, u, p, last, ROOT) else {
        return (result, last.clone());
    };
    let root = residual <= ROOT;
    let kept = if root { mac(sys, last, &x) } else { 0.0 };
    if kept >= FOLLOWS {
        return (result, x);
    }
    let k =
        c.p.last()
            .map_or(p.im, |q| q.im * c.velocity.last().copied().unwrap_or(u) / u);
    if let Some(r) = followed_root(made(eig, m), sys, u, last, k) {
        let r = to_36_bits(r);
        if let Ok(q) = solver.solve(sys, u, mode, r, r * (1.0 + 1e-7)) {
            if let Ok((y, res)) = made(eig, m).vector_near(sys, u, q, last, ROOT) {
                if res <= ROOT && mac(sys, last, &y) > kept {
                    return (Ok(q), y);
                }
            }
        }
    }
    if root {
        (result, x)
    } else {
        let failed = Err(PointFailure::NoConvergence { iterations: 0 });
        (failed, last.clone())
    }
}

/// The eigen solver's buffers, made on first use (most points never need
/// them).
fn made(eig: &mut Option<EigenSolver>, m: usize) -> &mut EigenSolver {
    eig.get_or_insert_with(|| EigenSolver::new(m))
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
