//! The harmonic flutter point and its eigenvector (Namini et al. 1992,
//! eq. 15 with p = iK, δ = 0, eq. 16; ω = UK/B, eq. 17).
//!
//! The sweep refines the flutter speed to 10⁻⁹ relative, so the flutter
//! matrix there is singular only to about that level. The energy balance of
//! the mechanism (Σ W_d = W_s) holds to the residual of the null vector, so
//! the point is first polished: a few Newton steps on the two real unknowns
//! (U, K) of det F(U, iK) = 0, with a finite-difference Jacobian, started
//! from the refined point. The polished point differs from the reported
//! flutter point by about the refinement tolerance; when the steps do not
//! improve |det F| the refined point is kept.

use crate::aero::FlutterSystem;
use crate::solver::determinant::determinant_in_place;
use crate::solver::qep::null_vector;
use num_complex::Complex64;

/// The flutter matrix of eq. 15 at speed `u` (m/s), p = iK:
/// F = −ω² Mg + iω Dg + Kg − ½ρU² (Qs(K) + (iK/B) Qd(K)), ω = UK/B, each
/// row i divided by Kg_i (same null vectors, scale-free determinant).
pub fn flutter_matrix(sys: &FlutterSystem, u: f64, k: f64) -> Vec<Complex64> {
    let m = sys.m();
    let a = sys.aero(k);
    let q = 0.5 * sys.rho * u * u;
    let omega = u * k / sys.b;
    let kb = k / sys.b;
    let mut f = vec![Complex64::new(0.0, 0.0); m * m];
    for i in 0..m {
        let md = &sys.modes[i];
        let inv = 1.0 / md.kg();
        for j in 0..m {
            let e = i * m + j;
            let mut z = Complex64::new(-q * a.qs[e], -q * kb * a.qd[e]);
            if i == j {
                z += Complex64::new(
                    md.kg() - omega * omega * md.generalized_mass,
                    omega * md.dg(),
                );
            }
            f[e] = z * inv;
        }
    }
    f
}

fn det(sys: &FlutterSystem, u: f64, k: f64) -> Complex64 {
    let m = sys.m();
    let mut f = flutter_matrix(sys, u, k);
    determinant_in_place(&mut f, m)
}

/// (U, K) with det F(U, iK) = 0 to round-off, by Newton from (`u0`, `k0`).
pub fn polish(sys: &FlutterSystem, u0: f64, k0: f64) -> (f64, f64) {
    let (mut u, mut k) = (u0, k0);
    let mut f = det(sys, u, k);
    let (mut best, mut best_norm) = ((u, k), f.norm());
    for _ in 0..8 {
        if f.norm() == 0.0 {
            break;
        }
        let (hu, hk) = (1e-7 * u, 1e-7 * k);
        let fu = (det(sys, u + hu, k) - f) / hu;
        let fk = (det(sys, u, k + hk) - f) / hk;
        // [Re fu  Re fk; Im fu  Im fk] (du, dk) = −(Re f, Im f)
        let d = fu.re * fk.im - fk.re * fu.im;
        if d == 0.0 || !d.is_finite() {
            break;
        }
        let du = -(f.re * fk.im - fk.re * f.im) / d;
        let dk = -(fu.re * f.im - f.re * fu.im) / d;
        let (un, kn) = (u + du, k + dk);
        // stay near the refined point: a step far away is not this root
        if !(un.is_finite() && kn.is_finite())
            || (un - u0).abs() > 1e-3 * u0
            || (kn - k0).abs() > 1e-3 * k0
        {
            break;
        }
        (u, k) = (un, kn);
        f = det(sys, u, k);
        if f.norm() < best_norm {
            (best, best_norm) = ((u, k), f.norm());
        }
        if du.abs() <= 1e-15 * u && dk.abs() <= 1e-15 * k {
            break;
        }
    }
    best
}

/// The right null vector v of F(U, iK) (F v = 0), scaled so that its
/// largest component is 1 with phase 0.
pub fn eigenvector(sys: &FlutterSystem, u: f64, k: f64) -> Vec<Complex64> {
    let mut f = flutter_matrix(sys, u, k);
    scaled_null_vector(&mut f, sys.m())
}

/// The left null vector w of F(U, iK) (wᵀ F = 0, no conjugation: the null
/// vector of Fᵀ), scaled as [`eigenvector`]. F is [`flutter_matrix`], whose
/// rows are divided by Kg_i: wᵢ/Kgᵢ is the left null vector of the unscaled
/// matrix of eq. 15. With v it gives the derivatives of the determinant,
/// ∂det F/∂x ∝ wᵀ (∂F/∂x) v at a simple root (the sensitivities,
/// [`crate::sensitivity`]).
pub fn left_eigenvector(sys: &FlutterSystem, u: f64, k: f64) -> Vec<Complex64> {
    let m = sys.m();
    let f = flutter_matrix(sys, u, k);
    let mut t: Vec<Complex64> = (0..m * m).map(|e| f[(e % m) * m + e / m]).collect();
    scaled_null_vector(&mut t, m)
}

/// The null vector of the m×m matrix `f` (overwritten), finite, scaled so
/// that its largest component is exactly 1 + 0i.
fn scaled_null_vector(f: &mut [Complex64], m: usize) -> Vec<Complex64> {
    let mut v = null_vector(f, m);
    // degenerate matrices only (never seen on a converged flutter point):
    // keep the result finite rather than fail the whole analysis
    for z in v.iter_mut() {
        if !(z.re.is_finite() && z.im.is_finite()) {
            *z = Complex64::new(0.0, 0.0);
        }
    }
    if m > 0 && v.iter().all(|z| z.norm() == 0.0) {
        v[0] = Complex64::new(1.0, 0.0);
    }
    let big = v
        .iter()
        .copied()
        .max_by(|a, b| a.norm_sqr().total_cmp(&b.norm_sqr()))
        .unwrap_or(Complex64::new(1.0, 0.0));
    if big.norm() > 0.0 && big.norm().is_finite() {
        for z in v.iter_mut() {
            *z /= big;
        }
    }
    // the largest component exactly 1 + 0i
    if let Some(i) = (0..m).max_by(|&a, &b| v[a].norm_sqr().total_cmp(&v[b].norm_sqr())) {
        v[i] = Complex64::new(1.0, 0.0);
    }
    v
}
