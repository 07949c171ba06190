//! A mode's identity at its first point (docs/method.md §4 step 8): the
//! root of mode i at the lowest speed is the one whose eigenvector (modal
//! coordinates, §8) is dominated by mode i. In still air the modes are
//! uncoupled, each root's eigenvector a unit vector; at a low speed the wind
//! couples them a little. Two modes of (nearly) equal natural frequency
//! start from (nearly) the same guesses (eqs. 22-23), and the iteration
//! from them may give both one root, or each the other's; the eigenvectors
//! tell them apart.

use super::curves::ModeCurve;
use crate::aero::FlutterSystem;
use crate::solver::eigen::{next_k, EigenSolver};
use crate::solver::{PointFailure, PointSolver};
use num_complex::Complex64;

/// Two roots are one when |Δp| ≤ 1e-6·|p| (as `analysis::findings::merged_modes`).
pub fn same_root(a: Complex64, b: Complex64) -> bool {
    (a - b).norm_sqr() <= 1e-12 * a.norm_sqr()
}

/// Each mode's share of the eigenvector `x` (modal coordinates):
/// Mg_j|x_j|² / Σ Mg_k|x_k|², its share of the motion's kinetic energy.
/// Independent of how each mode shape is scaled (a heave shape in m, a
/// twist in rad), which the raw |x_j| are not.
pub fn shares(sys: &FlutterSystem, x: &[Complex64]) -> Vec<f64> {
    let w: Vec<f64> = x
        .iter()
        .zip(&sys.modes)
        .map(|(z, mode)| mode.generalized_mass * z.norm_sqr())
        .collect();
    let total: f64 = w.iter().sum();
    if total > 0.0 && total.is_finite() {
        w.iter().map(|v| v / total).collect()
    } else {
        vec![0.0; x.len()]
    }
}

/// The mode with the largest share of the eigenvector `x` ([`shares`]; the
/// lowest such index in a tie): the mode that dominates it.
pub fn dominant(sys: &FlutterSystem, x: &[Complex64]) -> usize {
    let s = shares(sys, x);
    let mut best = 0;
    for (j, v) in s.iter().enumerate() {
        if *v > s[best] {
            best = j;
        }
    }
    best
}

/// A point is a root when the flutter matrix's null vector leaves a
/// backward error ‖P(p)x‖/(|p|²‖A2‖ + |p|‖A1‖ + ‖A0‖) of at most this
/// ([`EigenSolver::vector_at`]):
/// the curves' roots (1e-10 relative) leave about 1e-11 and less; an
/// iteration that stopped on a point that is none (|F| = 1e-6 where the
/// roots beside it have 1e-18, seen on a generated case of
/// `tests/tracking.rs`) leaves far more.
pub(super) const ROOT: f64 = 1e-7;

/// A root is clearly a mode's when the mode's share of its eigenvector
/// ([`shares`]) is more than all the others' together.
const CLEAR: f64 = 0.5;

/// Check the roots of the modes at their first point (`curves` empty) and
/// give each mode its own: a root is the mode's when its eigenvector is
/// clearly dominated by the mode ([`CLEAR`]), no mode already on its
/// curve holds it, and it is a root ([`ROOT`]). The
/// others are solved again from the mode's root of the eigen solver's
/// roots ([`assigned_root`]). Roots that pass are left as they are, bit for
/// bit; a failed point is left for the next speed. Where two modes are
/// truly indistinguishable (one root, e.g. two identical modes that do not
/// interact) they may still share a root: `modes_merged` says so.
pub(super) fn own_first_roots(
    sys: &FlutterSystem,
    u: f64,
    solver: &mut dyn PointSolver,
    curves: &[ModeCurve],
    results: &mut [Result<Complex64, PointFailure>],
) {
    let m = results.len();
    if curves.iter().all(|c| !c.p.is_empty()) {
        return;
    }
    let mut eig = EigenSolver::new(m);
    let mut lost = Vec::new();
    for mode in (0..m).filter(|&i| curves[i].p.is_empty()) {
        let Ok(p) = results[mode] else { continue };
        let held = (0..m).any(|j| {
            j != mode && !curves[j].p.is_empty() && matches!(results[j], Ok(q) if same_root(p, q))
        });
        let own = eig
            .vector_at(sys, u, p)
            .is_ok_and(|(x, residual)| residual <= ROOT && shares(sys, &x)[mode] > CLEAR);
        if held || !own {
            lost.push(mode);
        }
    }
    for mode in lost {
        if let Some(r) = assigned_root(&mut eig, sys, u, mode) {
            let r = to_36_bits(r);
            results[mode] = solver.solve(sys, u, mode, r, r * (1.0 + 1e-7));
        }
    }
}

/// `p` with each part rounded to 36 significant bits (1.5e-11 relative),
/// far finer than the pK-F iteration needs of a starting value: the eigen
/// solver's Schur form and SVD take absolute values through the
/// platform's `hypot`, so its root can differ in the last bits between the
/// native build and the WebAssembly one (measured on IABSE step 2a, mode 10:
/// 1e-15 relative), and the pK-F point solved from it would then differ
/// too; from the rounded start both builds give the same bits (the
/// package's CSV is the program's, byte for byte: tests/js/).
pub(super) fn to_36_bits(p: Complex64) -> Complex64 {
    let round = |x: f64| {
        const DROPPED: u32 = 52 - 36;
        let bits = x.to_bits().wrapping_add(1 << (DROPPED - 1)) & !((1u64 << DROPPED) - 1);
        let y = f64::from_bits(bits);
        if y.is_finite() {
            y
        } else {
            x
        }
    };
    Complex64::new(round(p.re), round(p.im))
}

/// The eigen solver's root of `mode` at speed `u` by assignment: at a
/// fixed K every root of eq. 15 with Im p > 0 and its unit eigenvector x
/// ([`EigenSolver::roots_at`]); roots and modes paired greedily by the
/// largest share ([`assign`]; each root and each mode once, ties to the
/// lower indices),
/// the mode's root taken, and K ← Im p repeated (with the eigen solver's
/// secant safeguard, §8) until |ΔK| ≤ 1e-12·K. `None` when the mode gets
/// no root or the iteration does not settle.
pub fn assigned_root(
    eig: &mut EigenSolver,
    sys: &FlutterSystem,
    u: f64,
    mode: usize,
) -> Option<Complex64> {
    let k = sys.modes[mode].omega() * sys.b / u;
    settled_root(eig, sys, u, k, |roots| assign(sys, roots)[mode])
}

/// The root that `pick` chooses among every root of eq. 15 at speed `u`
/// and a fixed K ([`EigenSolver::roots_at`]), K ← Im p repeated from `k`
/// (with the eigen solver's secant safeguard, §8) until |ΔK| ≤ 1e-12·K.
/// `None` when `pick` finds none or the iteration does not settle.
pub(super) fn settled_root(
    eig: &mut EigenSolver,
    sys: &FlutterSystem,
    u: f64,
    mut k: f64,
    pick: impl Fn(&[(Complex64, Vec<Complex64>)]) -> Option<Complex64>,
) -> Option<Complex64> {
    let mut prev: Option<(f64, f64)> = None;
    for _ in 0..200 {
        let roots = eig.roots_at(sys, u, k).ok()?;
        let p = pick(&roots)?;
        let g = p.im - k;
        if g.abs() <= 1e-12 * p.im {
            return Some(p);
        }
        let next = next_k(k, p.im, prev);
        if !(next.is_finite() && next > 0.0) {
            return None;
        }
        prev = Some((k, g));
        k = next;
    }
    None
}

/// Each mode's root among `roots` (with their eigenvectors): the pairs
/// (root with Im p > 0, mode) taken greedily by the largest share of the
/// mode in the root's eigenvector ([`shares`]), each root and each mode
/// once.
pub fn assign(
    sys: &FlutterSystem,
    roots: &[(Complex64, Vec<Complex64>)],
) -> Vec<Option<Complex64>> {
    let m = sys.m();
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for (r, (p, x)) in roots.iter().enumerate() {
        if p.im > 0.0 && p.is_finite() {
            pairs.extend(
                shares(sys, x)
                    .into_iter()
                    .take(m)
                    .enumerate()
                    .map(|(j, w)| (w, r, j)),
            );
        }
    }
    crate::sort::sort_by(&mut pairs, |a, b| {
        b.0.total_cmp(&a.0).then(a.2.cmp(&b.2)).then(a.1.cmp(&b.1))
    });
    let mut out = vec![None; m];
    let mut used = vec![false; roots.len()];
    for (_, r, j) in pairs {
        if out[j].is_none() && !used[r] {
            out[j] = Some(roots[r].0);
            used[r] = true;
        }
    }
    out
}
