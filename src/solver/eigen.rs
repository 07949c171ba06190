//! A second solver of the flutter equation (Namini et al. 1992, eq. 15): the
//! quadratic eigenproblem in p at fixed reduced frequency K, iterated on
//! K = Im p per mode (docs/method.md §8).
//!
//! At speed U and fixed K the flutter matrix of eq. 15 is a matrix
//! polynomial in p,
//!
//! ```text
//! [ Mg (U/B)² p² + Dg (U/B) p + Kg − ½ρU² (Ags(K) + (iK/B) Agd(K)) ] x = 0,
//! ```
//!
//! whose 2m eigenvalues are all the roots of F(p) = 0 at that K. The root of
//! the mode being followed is picked by continuity (nearest to the previous
//! estimate) and, when two roots are about equally near, by shape (largest MAC
//! with the mode's eigenvector at its previous converged point). Then K is set
//! to Im p and the step repeated until K no longer changes: at that point p is
//! a root of eq. 15 with K = Im p, the same equation the secant iteration
//! of [`super::pkf`] solves, but with no dependence on the secant's choice of
//! branch near coalescence.
//!
//! **Schur forms only where needed.** The 2m roots come from a Schur form of
//! the 2m×2m companion matrix ([`super::qep`]), the costly step. Once a mode
//! has a converged point, each K step (and the first step at the next speed)
//! instead refines the root from the previous estimate by Newton steps on
//! the m×m matrix P(p) (one LU each, [`refine_quadratic_eigenpair`]). The
//! Newton root is used only if the mode's last Schur form shows it to be the
//! root the selection above would pick (`EigenSolver::track`: measured in
//! q = p·U, its distance a from the root of that Schur form and its distance
//! b from the start satisfy a + 3b ≤ g/2, g the distance there to the
//! nearest other root, so that the nearest-root rule with its factor-2
//! ambiguity test picks it as long as no other root moved by g/2 since;
//! and its eigenvector keeps a MAC ≥ 0.9 with the mode's stored shape); otherwise
//! that step computes the Schur form and selects from all roots as before,
//! which also renews the mode's reference. A mode's first point always uses
//! Schur forms. `tracking = false` gives the Schur form at every step, the
//! comparison the tests use; on the benchmark cases it takes 6-50× as long
//! (docs/benchmarks/2026-12-18.md, "Eigen solver on nalgebra").

use super::qep::{mac, quadratic_eigenvalues, quadratic_eigenvector, refine_quadratic_eigenpair};
use super::{PointFailure, PointSolver};
use crate::aero::system::{AeroMatrices, FlutterSystem};
use crate::aero::AeroDamping;
use num_complex::Complex64;

/// The next K of the iteration K ← Im p at fixed U (docs/method.md §8):
/// Im p itself, or, when the fixed point contracts slowly (or not at all:
/// |g| > |g₀|/2 for g = Im p − K), a secant step on g(K) = Im p(K) − K from
/// the previous (K₀, g₀) towards the same root.
pub(crate) fn next_k(k: f64, im_p: f64, prev: Option<(f64, f64)>) -> f64 {
    let g = im_p - k;
    if let Some((k0, g0)) = prev {
        if g.abs() > 0.5 * g0.abs() && g != g0 {
            let ks = k - g * (k - k0) / (g - g0);
            if ks.is_finite() && ks > 0.0 {
                return ks;
            }
        }
    }
    im_p
}

/// Eigenvalue solver for one mode at one wind speed (see the module notes).
#[derive(Debug, Clone)]
pub struct EigenSolver {
    aero: AeroMatrices,
    a2: Vec<Complex64>,
    a1: Vec<Complex64>,
    a0: Vec<Complex64>,
    /// Eigenvector x of each mode at its last converged point (shape memory
    /// for the MAC test).
    vectors: Vec<Option<Vec<Complex64>>>,
    /// Per mode, where its last Schur form put it: q = p·U (p scaled to a
    /// frequency, so that roots can be compared across speeds) and the
    /// distance in q to the nearest other root there.
    anchors: Vec<Option<Anchor>>,
    /// Converged when |ΔK| ≤ tol·K.
    pub tol: f64,
    pub max_iterations: usize,
    /// Two roots are "similarly close" to the prediction, and the MAC decides,
    /// when the second-nearest is within this factor of the nearest distance.
    pub ambiguity_ratio: f64,
    /// Refine the followed root by Newton steps on the m×m matrix (the
    /// default) where the Schur form's roots show it is the one `Self::select`
    /// would pick; `false` computes every step's roots by a Schur form.
    pub tracking: bool,
    /// Schur forms computed (the whole 2m×2m companion), for benchmarks.
    pub schur_count: u64,
}

/// A root's position in q = p·U and its distance to the nearest other root
/// of the same Schur form.
#[derive(Debug, Clone, Copy)]
struct Anchor {
    q: Complex64,
    gap: f64,
}

/// A tracked root must show this MAC with the mode's stored shape.
const TRACKING_MAC: f64 = 0.9;
/// Newton steps allowed per refinement (from a start within 1e-6 it takes
/// 2-3).
const NEWTON_STEPS: usize = 8;

impl EigenSolver {
    pub fn new(m: usize) -> Self {
        EigenSolver {
            aero: AeroMatrices::zeros(m),
            a2: vec![Complex64::new(0.0, 0.0); m * m],
            a1: vec![Complex64::new(0.0, 0.0); m * m],
            a0: vec![Complex64::new(0.0, 0.0); m * m],
            vectors: vec![None; m],
            anchors: vec![None; m],
            tol: 1e-12,
            max_iterations: 200,
            ambiguity_ratio: 2.0,
            tracking: true,
            schur_count: 0,
        }
    }

    /// Forget the stored mode shapes (e.g. before a new, unrelated sweep).
    pub fn reset(&mut self) {
        self.vectors.iter_mut().for_each(|v| *v = None);
        self.anchors.iter_mut().for_each(|a| *a = None);
    }

    /// The eigenvector stored for `mode` at its last converged point.
    pub fn vector(&self, mode: usize) -> Option<&[Complex64]> {
        self.vectors.get(mode).and_then(|v| v.as_deref())
    }

    fn ensure_size(&mut self, m: usize) {
        if self.vectors.len() != m || self.a0.len() != m * m {
            *self = EigenSolver {
                tol: self.tol,
                max_iterations: self.max_iterations,
                ambiguity_ratio: self.ambiguity_ratio,
                tracking: self.tracking,
                schur_count: self.schur_count,
                ..EigenSolver::new(m)
            };
        }
    }

    /// Coefficients of the quadratic in p at speed `u` and reduced frequency
    /// `k` (eq. 15 with K fixed), each row i divided by Kg_i as in
    /// [`super::determinant::fill_matrix`]:
    /// A2 = Mg (U/B)², A1 = Dg (U/B), A0 = Kg − ½ρU² (Ags(K) + (iK/B) Agd(K));
    /// with the `Complex` aerodynamic damping (docs/method.md §3) the
    /// damping term moves to A1 = Dg (U/B) − ½ρU² Agd(K)/B, and
    /// A0 = Kg − ½ρU² Ags(K).
    fn fill(&mut self, sys: &FlutterSystem, u: f64, k: f64) {
        let m = sys.m();
        sys.aero_into(k, &mut self.aero);
        let s = u / sys.b;
        let q = 0.5 * sys.rho * u * u;
        let kb = k / sys.b;
        let complex = sys.damping == AeroDamping::Complex;
        for i in 0..m {
            let mode = &sys.modes[i];
            let inv = 1.0 / mode.kg();
            for j in 0..m {
                let idx = i * m + j;
                let (mut a0, mut a1, mut a2) = if complex {
                    let d = -q * self.aero.qd[idx] / sys.b;
                    (Complex64::new(-q * self.aero.qs[idx], 0.0), d, 0.0)
                } else {
                    let a0 = Complex64::new(-q * self.aero.qs[idx], -q * kb * self.aero.qd[idx]);
                    (a0, 0.0, 0.0)
                };
                if i == j {
                    a0 += mode.kg();
                    a1 += mode.dg() * s;
                    a2 = mode.generalized_mass * s * s;
                }
                self.a0[idx] = a0 * inv;
                self.a1[idx] = Complex64::new(a1 * inv, 0.0);
                self.a2[idx] = Complex64::new(a2 * inv, 0.0);
            }
        }
    }

    /// Pick the root of `mode` among `roots`: nearest to `target`; when the
    /// second-nearest is within `ambiguity_ratio` of that distance and a shape
    /// is stored, the one whose eigenvector has the larger MAC with it.
    fn select(&self, roots: &[Complex64], target: Complex64, mode: usize, m: usize) -> Complex64 {
        let mut order: Vec<(f64, Complex64)> =
            roots.iter().map(|&r| ((r - target).norm(), r)).collect();
        // the crate's one stable sort (the same order as `slice::sort_by`,
        // without a copy of std's driftsort for this element type)
        crate::sort::sort_by(&mut order, |a, b| a.0.total_cmp(&b.0));
        let (d1, r1) = order[0];
        let Some(&(d2, r2)) = order.get(1) else {
            return r1;
        };
        let Some(shape) = self.vector(mode) else {
            // Before the mode's first converged point its shape in modal
            // coordinates is its own unit vector (in still air the modes are
            // uncoupled): among the roots near the guess, take the one whose
            // eigenvector is most this mode's. This tells apart modes of equal
            // natural frequency, which start from the same guess (eqs. 22-23).
            let near = order.iter().filter(|(d, _)| *d <= 0.5 * target.norm());
            let own = |r: Complex64| {
                quadratic_eigenvector(&self.a2, &self.a1, &self.a0, m, r)
                    .map_or(0.0, |x| x[mode].norm())
            };
            return near
                .map(|&(_, r)| (own(r), r))
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .map_or(r1, |(_, r)| r);
        };
        if d2 > self.ambiguity_ratio * d1 {
            return r1;
        }
        let shape_mac = |r: Complex64| {
            quadratic_eigenvector(&self.a2, &self.a1, &self.a0, m, r)
                .map_or(0.0, |x| mac(&x, shape))
        };
        if shape_mac(r2) > shape_mac(r1) {
            r2
        } else {
            r1
        }
    }
}

impl EigenSolver {
    /// Every root of eq. 15 at speed `u` and the fixed reduced frequency `k`
    /// (the 2m eigenvalues of §8, each with its unit eigenvector in modal
    /// coordinates, normalised by [`super::qep::normalize`]), for the
    /// sweep's assignment of roots to modes at their first point
    /// (docs/method.md §4 step 8). The solver's stored shapes are untouched.
    pub fn roots_at(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        k: f64,
    ) -> Result<Vec<(Complex64, Vec<Complex64>)>, super::qep::QepError> {
        let m = sys.m();
        self.ensure_size(m);
        self.fill(sys, u, k);
        self.schur_count += 1;
        let roots = quadratic_eigenvalues(&self.a2, &self.a1, &self.a0, m)?;
        roots
            .into_iter()
            .map(|r| {
                Ok((
                    r,
                    quadratic_eigenvector(&self.a2, &self.a1, &self.a0, m, r)?,
                ))
            })
            .collect()
    }

    /// The unit eigenvector x (modal coordinates) of a root `p` of eq. 15 at
    /// speed `u`: the null vector of the flutter matrix P(p) at K = Im p
    /// (§8), which tells whose mode the root is (docs/method.md §4 step 8),
    /// with its backward error (`Self::backward_error`), which is at round-off
    /// for a root and not for a point that is none.
    pub fn vector_at(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        p: Complex64,
    ) -> Result<(Vec<Complex64>, f64), super::qep::QepError> {
        let a = self.matrix_at(sys, u, p);
        self.svd_vector(&a, p)
    }

    /// [`Self::vector_at`] by one step of inverse iteration from `start`
    /// (the mode's eigenvector at the previous speed:
    /// [`super::qep::null_vector_from`]), one LU instead of an SVD; by the
    /// SVD when that step leaves a residual above `tolerance`.
    pub fn vector_near(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        p: Complex64,
        start: &[Complex64],
        tolerance: f64,
    ) -> Result<(Vec<Complex64>, f64), super::qep::QepError> {
        let a = self.matrix_at(sys, u, p);
        if let Ok(x) = super::qep::null_vector_from(&a, sys.m(), start) {
            let r = self.backward_error(&a, &x, p);
            if r <= tolerance {
                return Ok((x, r));
            }
        }
        self.svd_vector(&a, p)
    }

    /// The matrix P(p) of eq. 15 at speed `u`, the quadratic's coefficients
    /// filled at K = Im p.
    fn matrix_at(&mut self, sys: &FlutterSystem, u: f64, p: Complex64) -> Vec<Complex64> {
        let m = sys.m();
        self.ensure_size(m);
        self.fill(sys, u, p.im);
        super::qep::quadratic_matrix(&self.a2, &self.a1, &self.a0, m, p)
    }

    /// The null vector of `a` = P(p) by the SVD, with its backward error.
    fn svd_vector(
        &self,
        a: &[Complex64],
        p: Complex64,
    ) -> Result<(Vec<Complex64>, f64), super::qep::QepError> {
        let x = super::qep::null_vector(a, self.vectors.len())?;
        let r = self.backward_error(a, &x, p);
        Ok((x, r))
    }
}

impl EigenSolver {
    /// The backward error of the eigenpair (`p`, unit `x`) of the quadratic
    /// last filled, whose matrix at `p` is `a`:
    /// ‖P(p)x‖/(|p|²‖A2‖ + |p|‖A1‖ + ‖A0‖) (Frobenius norms; Tisseur 2000),
    /// at round-off for a root and not for a point that is none, for any
    /// number of modes (‖P(p)x‖/‖P(p)‖ would be 1 for one mode).
    fn backward_error(&self, a: &[Complex64], x: &[Complex64], p: Complex64) -> f64 {
        let m = x.len();
        let norm = |b: &[Complex64]| b.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        let scale = p.norm_sqr() * norm(&self.a2) + p.norm() * norm(&self.a1) + norm(&self.a0);
        let px = (0..m)
            .map(|i| {
                let row = &a[i * m..(i + 1) * m];
                row.iter()
                    .zip(x)
                    .map(|(b, y)| b * y)
                    .sum::<Complex64>()
                    .norm_sqr()
            })
            .sum::<f64>()
            .sqrt();
        let xn = norm(x);
        if scale > 0.0 && xn > 0.0 {
            px / (scale * xn)
        } else {
            px
        }
    }
}

impl EigenSolver {
    /// The root of `mode` at speed `u` and the current K by Newton steps
    /// from `start` (with eigenvector estimate `x0`), or `None` when it cannot
    /// be shown to be the root `Self::select` would pick from the full set
    /// (the caller then computes the Schur form).
    ///
    /// Accepted only if the mode has a shape and an anchor, and with
    /// a = |qᵣ − q_anchor|, b = |qᵣ − q_start| (q = p·U) and g the anchor's
    /// gap: a + (1 + ambiguity_ratio)·b ≤ g/2, and MAC(x, shape) ≥ 0.9.
    /// Then every other root, which was at least g from the anchor, is still
    /// more than `ambiguity_ratio`·b from the start unless it moved by more
    /// than g/2 since the anchor, while this root moved by at most g/2: the
    /// nearest root to the start, unambiguously, which is what `select`
    /// returns. A new anchor (one Schur form) is made whenever this fails.
    fn track(
        &self,
        u: f64,
        mode: usize,
        start: Complex64,
        x0: &[Complex64],
    ) -> Option<(Complex64, Vec<Complex64>)> {
        let anchor = self.anchors[mode]?;
        let shape = self.vector(mode)?;
        let m = shape.len();
        let (r, x) =
            refine_quadratic_eigenpair(&self.a2, &self.a1, &self.a0, m, start, x0, NEWTON_STEPS)
                .ok()?;
        let a = (r * u - anchor.q).norm();
        let b = (r - start).norm() * u;
        let within = a + (1.0 + self.ambiguity_ratio) * b <= 0.5 * anchor.gap;
        (within && r.im > 0.0 && mac(&x, shape) >= TRACKING_MAC).then_some((r, x))
    }

    /// All roots by the Schur form, the mode's root picked by `Self::select`,
    /// and the mode's anchor set from them.
    fn schur_root(
        &mut self,
        u: f64,
        mode: usize,
        target: Complex64,
    ) -> Result<Complex64, super::qep::QepError> {
        let m = self.a0.len().isqrt();
        self.schur_count += 1;
        let roots = quadratic_eigenvalues(&self.a2, &self.a1, &self.a0, m)?;
        let p = self.select(&roots, target, mode, m);
        let own = roots.iter().position(|&r| r == p);
        let gap = roots
            .iter()
            .enumerate()
            .filter(|&(j, _)| Some(j) != own)
            .map(|(_, r)| (r - p).norm())
            .fold(f64::INFINITY, f64::min);
        self.anchors[mode] = Some(Anchor {
            q: p * u,
            gap: gap * u,
        });
        Ok(p)
    }
}

impl PointSolver for EigenSolver {
    /// The eigenvector of the eigenpair the last solve for `mode` converged to.
    fn root_vector(
        &mut self,
        _sys: &FlutterSystem,
        mode: usize,
        out: &mut Vec<Complex64>,
    ) -> Option<f64> {
        let x = self.vector(mode)?;
        out.clear();
        out.extend_from_slice(x);
        Some(0.0)
    }

    /// Root p = K(δ + i) of eq. 15 for `mode` at speed `u`, starting from
    /// `p1` (`p2` is not needed: the eigenproblem yields every root at once).
    /// δ = Re p / Im p (eq. 16) and ω = (U/B) Im p (eq. 17) follow from it.
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        _p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        let m = sys.m();
        self.ensure_size(m);
        if !p1.is_finite() || p1.im <= 0.0 {
            return Err(PointFailure::FrequencyCollapsed);
        }
        let mut k = p1.im;
        let mut target = p1;
        // previous (K, Im p(K) − K), for the secant safeguard
        let mut prev: Option<(f64, f64)> = None;
        // eigenvector estimate at `target` for the Newton steps: the mode's
        // shape at its last point, then each step's own vector. Before the
        // mode's first converged point (no shape) every step takes the Schur
        // form, whose `select` then looks at the mode's own component.
        let mut estimate: Option<Vec<Complex64>> = if self.tracking {
            self.vectors[mode].clone()
        } else {
            None
        };
        for it in 0..self.max_iterations {
            self.fill(sys, u, k);
            let tracked = estimate
                .as_deref()
                .and_then(|x0| self.track(u, mode, target, x0));
            let (p, x) = match tracked {
                Some((p, x)) => (p, Some(x)),
                None => {
                    let p = self
                        .schur_root(u, mode, target)
                        .map_err(|_| PointFailure::NoConvergence { iterations: it })?;
                    (p, None)
                }
            };
            if p.im.is_nan() || p.im <= 0.0 {
                return Err(PointFailure::FrequencyCollapsed);
            }
            let g = p.im - k;
            if g.abs() <= self.tol * p.im {
                let x = match x {
                    Some(x) => x,
                    None => quadratic_eigenvector(&self.a2, &self.a1, &self.a0, m, p)
                        .map_err(|_| PointFailure::NoConvergence { iterations: it })?,
                };
                self.vectors[mode] = Some(x);
                return Ok(p);
            }
            if x.is_some() {
                estimate = x;
            }
            let k_next = next_k(k, p.im, prev);
            prev = Some((k, g));
            k = k_next;
            target = p;
        }
        Err(PointFailure::NoConvergence {
            iterations: self.max_iterations,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::{AeroGroup, ModeProps, ShapeIntegrals};
    use crate::derivatives::Source;
    use crate::solver::determinant::{flutter_determinant, Workspace};
    use crate::solver::flutter::{delta, frequency_hz};
    use crate::solver::pkf::PkfSolver;
    use crate::solver::sweep::initial_guesses;

    /// Flat-plate section model (heave, torsion), per unit length.
    fn section(b: f64, fh: f64, fa: f64, zeta: f64, mass: f64, inertia: f64) -> FlutterSystem {
        let mut integrals = ShapeIntegrals::zeros(2);
        integrals.add_point(1.0, &[[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        let mode = |name: &str, f: f64, mg: f64| ModeProps {
            name: name.into(),
            frequency_hz: f,
            damping_ratio: zeta,
            generalized_mass: mg,
        };
        FlutterSystem {
            b,
            rho: 1.225,
            damping: Default::default(),
            modes: vec![mode("heave", fh, mass), mode("torsion", fa, inertia)],
            sets: vec![Source::Theodorsen],
            set_names: vec!["plate".into()],
            groups: vec![AeroGroup {
                set: 0,
                width: b,
                integrals,
            }],
        }
    }

    fn bridge() -> FlutterSystem {
        section(30.0, 0.2, 0.5, 0.005, 20_000.0, 20_000.0 * 81.0)
    }

    #[test]
    fn converged_root_zeroes_the_flutter_determinant_and_matches_pkf() {
        let sys = bridge();
        let mut eig = EigenSolver::new(2);
        let mut pkf = PkfSolver::new(2);
        let mut ws = Workspace::new(2);
        for &u in &[10.0, 40.0, 80.0, 110.0] {
            let mut roots = [Complex64::new(0.0, 0.0); 2];
            for (mode, root) in roots.iter_mut().enumerate() {
                let (g1, g2) = initial_guesses(&sys, mode, u);
                let pe = eig.solve(&sys, u, mode, g1, g2).unwrap();
                let pp = pkf.solve(&sys, u, mode, g1, g2).unwrap();
                let f = flutter_determinant(&sys, u, pe, &mut ws);
                assert!(f.norm() < 1e-10, "U={u}, mode {mode}: |F| = {}", f.norm());
                assert!(
                    (pe - pp).norm() <= 1e-9 * pp.norm(),
                    "U={u}, mode {mode}: eigen {pe} vs pK-F {pp}"
                );
                // the root belongs to the mode it was started on (torsion
                // softens by about a quarter towards flutter)
                let f_hz = frequency_hz(&sys, u, pe);
                let fn_hz = sys.modes[mode].frequency_hz;
                assert!(
                    (f_hz - fn_hz).abs() < 0.3 * fn_hz,
                    "U={u}, mode {mode}: {f_hz} Hz"
                );
                assert!(eig.vector(mode).is_some());
                *root = pe;
            }
            assert!(
                (roots[0] - roots[1]).norm() > 0.1 * roots[1].norm(),
                "U={u}: {roots:?}"
            );
        }
    }

    #[test]
    fn uncoupled_still_air_root_is_the_damped_natural_frequency() {
        // ρ = 0: p = K(δ + i) with ω = ωn√(1 − ζ²), δ = −ζ/√(1 − ζ²)
        let mut sys = bridge();
        sys.rho = 0.0;
        let mut eig = EigenSolver::new(2);
        let u = 25.0;
        for mode in 0..2 {
            let (g1, g2) = initial_guesses(&sys, mode, u);
            let p = eig.solve(&sys, u, mode, g1, g2).unwrap();
            let z = sys.modes[mode].damping_ratio;
            let wd = sys.modes[mode].omega() * (1.0 - z * z).sqrt();
            assert!(
                (frequency_hz(&sys, u, p) * 2.0 * std::f64::consts::PI - wd).abs() < 1e-12 * wd
            );
            assert!((delta(p) + z / (1.0 - z * z).sqrt()).abs() < 1e-12);
        }
    }

    #[test]
    fn follows_each_mode_through_a_sweep_to_flutter() {
        // step the speed with prorated guesses (eqs. 20-21) and check that
        // the torsion branch of the eigen solver crosses δ = 0 where pK-F does
        let sys = bridge();
        let mut eig = EigenSolver::new(2);
        let mut schur = EigenSolver::new(2);
        schur.tracking = false;
        let mut pkf = PkfSolver::new(2);
        let mut last = [None::<Complex64>; 2];
        let mut last_p = [None::<Complex64>; 2];
        let mut u_prev = 0.0;
        let mut crossed = false;
        for step in 0..60 {
            let u = 5.0 + 2.5 * step as f64;
            for mode in 0..2 {
                let (g1, g2) = match last[mode] {
                    Some(p) => (p * (u_prev / u), p * (u_prev / u) * 1.01),
                    None => initial_guesses(&sys, mode, u),
                };
                let pe = eig.solve(&sys, u, mode, g1, g2).unwrap();
                // Newton-tracked and Schur-only: the same root to round-off
                let ps = schur.solve(&sys, u, mode, g1, g2).unwrap();
                assert!(
                    (pe - ps).norm() <= 1e-12 * ps.norm(),
                    "U={u}, mode {mode}: tracked {pe} vs Schur {ps}"
                );
                let (h1, h2) = match last_p[mode] {
                    Some(p) => (p * (u_prev / u), p * (u_prev / u) * 1.01),
                    None => initial_guesses(&sys, mode, u),
                };
                let pp = pkf.solve(&sys, u, mode, h1, h2).unwrap();
                assert!(
                    (pe - pp).norm() <= 1e-9 * pp.norm(),
                    "U={u}, mode {mode}: {pe} vs {pp}"
                );
                if mode == 1 && delta(pe) > 0.0 {
                    crossed = true;
                }
                last[mode] = Some(pe);
                last_p[mode] = Some(pp);
            }
            u_prev = u;
        }
        assert!(crossed, "the flat-plate section flutters below 152.5 m/s");
        // a Schur form at each mode's first point and where tracking could
        // not show the root to be select's; every K step otherwise
        assert!(
            4 * eig.schur_count < schur.schur_count,
            "Schur forms: tracked {}, Schur-only {}",
            eig.schur_count,
            schur.schur_count
        );
    }

    #[test]
    fn mac_keeps_the_mode_when_two_roots_are_about_equally_near() {
        // still air, two uncoupled modes 0.1 % apart in frequency: started
        // from a guess a little nearer the other mode's root, the solver
        // keeps the mode whose shape it stored at the previous point
        let mut sys = bridge();
        sys.rho = 0.0;
        sys.modes[0].frequency_hz = 0.5;
        sys.modes[1].frequency_hz = 0.5005;
        let u = 30.0;
        let mut eig = EigenSolver::new(2);
        let (g0, _) = initial_guesses(&sys, 0, u);
        let (g1, _) = initial_guesses(&sys, 1, u);
        let p0 = eig.solve(&sys, u, 0, g0, g0).unwrap();
        let p1 = eig.solve(&sys, u, 1, g1, g1).unwrap();
        assert!((p1 - p0).norm() > 1e-4 * p0.norm());
        // 60 % of the way from p0 to p1: nearer p1, but within the ratio
        let guess = p0 + (p1 - p0) * 0.6;
        let again = eig.solve(&sys, u, 0, guess, guess).unwrap();
        assert!((again - p0).norm() < 1e-12 * p0.norm(), "{again} vs {p0}");
        let other = eig.solve(&sys, u, 1, p0 + (p1 - p0) * 0.4, guess).unwrap();
        assert!((other - p1).norm() < 1e-12 * p1.norm(), "{other} vs {p1}");
        // without a stored shape the mode's own unit vector decides, so the
        // guess nearer the other mode's root still gives this mode's root
        eig.reset();
        let first = eig.solve(&sys, u, 0, guess, guess).unwrap();
        assert!((first - p0).norm() < 1e-12 * p0.norm(), "{first} vs {p0}");
    }

    #[test]
    fn collapsed_frequency_is_reported() {
        let sys = bridge();
        let mut eig = EigenSolver::new(2);
        let r = eig.solve(
            &sys,
            20.0,
            0,
            Complex64::new(0.1, -0.2),
            Complex64::new(0.0, 0.0),
        );
        assert_eq!(r, Err(PointFailure::FrequencyCollapsed));
    }
}
