//! The flutter point linearised: with the right and left null vectors v, w
//! of the flutter matrix F(U, iK) of eq. 15 (Namini et al. 1992), every
//! partial derivative of the determinant is, up to one common complex
//! factor, g_x = wᵀ (∂F/∂x) v (adj F = c·v wᵀ at a simple root). Flutter
//! stays on G(U, K; θ) = det F = 0, two real equations, so a change dθ of
//! an input moves (U, K) by the real 2×2 solve
//! [Re g_U  Re g_K; Im g_U  Im g_K] (dU, dK) = −(Re g_θ, Im g_θ)
//! (the common factor cancels), and ω = UK/B (eq. 17) by
//! dω = (K dU + U dK)/B.
//!
//! F, unscaled, is
//! F = diag(Mgᵢ(ωᵢ² − ω² + 2iζᵢωᵢω)) − ½ρU² Σ_g K_g² Σ_ab Z_ab(d(K_g), B_g) X_ab,g
//! with ω = UK/B, K_g = K·B_g/B for a deck portion (group) g of width B_g,
//! X_ab,g its shape integrals ∫φᵢᵃφⱼᵇ and Z = Ls + (i/B_g) Ld, where
//! (K² Ls, K Ld) are the per-length matrices of
//! [`crate::aero::coefficients::per_length`] (Cs = K²·Ls, Cd = K·Ld): this
//! is [`crate::mechanism::harmonic::flutter_matrix`] before its rows are
//! divided by Kgᵢ, rewritten with (K/B)·K_g = K_g²/B_g.

use super::slopes::slope;
use crate::aero::coefficients::per_length;
use crate::aero::FlutterSystem;
use crate::derivatives::Values;
use crate::mechanism::harmonic;
use num_complex::Complex64;

/// wᵀ X_ab,g v of one deck portion, with what the portion reads at K.
pub struct GroupForm {
    /// `x[a][b] = Σᵢⱼ wᵢ X_ab,g[i, j] vⱼ`.
    pub x: [[Complex64; 3]; 3],
    /// K_g = K·B_g/B.
    pub kg: f64,
    /// The derivatives at K_g and their K-slope there (per unit K_g).
    pub values: Values,
    pub slope: Values,
}

/// Everything at the polished flutter point.
pub struct Linearised {
    pub u: f64,
    pub k: f64,
    /// ω = UK/B.
    pub omega: f64,
    /// ½ρU².
    pub q: f64,
    /// wᵢvᵢ per mode (w of the unscaled matrix).
    pub wv: Vec<Complex64>,
    pub groups: Vec<GroupForm>,
    /// (g_U, g_K).
    pub g_u: Complex64,
    pub g_k: Complex64,
}

/// Σ_ab Z_ab(values, width)·x_ab, Z = Ls + (i/B_g) Ld.
pub fn contract(x: &[[Complex64; 3]; 3], values: &Values, width: f64) -> Complex64 {
    let (ls, ld) = per_length(values, 1.0, width);
    let mut s = Complex64::new(0.0, 0.0);
    for a in 0..3 {
        for b in 0..3 {
            s += x[a][b] * Complex64::new(ls[a][b], ld[a][b] / width);
        }
    }
    s
}

/// ∂/∂B_g of [`contract`] at fixed values: every entry of Z is a monomial
/// B_g^n, n = 0 for the (h, p) block, 1 for the α row or column, 2 for
/// (α, α) (from the powers of B in `per_length`, Ld divided by B_g).
pub fn contract_width_slope(x: &[[Complex64; 3]; 3], values: &Values, width: f64) -> Complex64 {
    const POWER: [[f64; 3]; 3] = [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [1.0, 1.0, 2.0]];
    let (ls, ld) = per_length(values, 1.0, width);
    let mut s = Complex64::new(0.0, 0.0);
    for a in 0..3 {
        for b in 0..3 {
            let z = Complex64::new(ls[a][b], ld[a][b] / width);
            s += x[a][b] * z * (POWER[a][b] / width);
        }
    }
    s
}

impl Linearised {
    /// Linearise `sys` at the flutter point near (`u0`, `k0`), polished to
    /// det F = 0 first ([`harmonic::polish`], the point the mechanism
    /// explains).
    pub fn at(sys: &FlutterSystem, u0: f64, k0: f64) -> Linearised {
        let (u, k) = harmonic::polish(sys, u0, k0);
        let m = sys.m();
        let v = harmonic::eigenvector(sys, u, k);
        // left null vector of the row-scaled matrix; of the unscaled one
        // after dividing by Kgᵢ
        let ws = harmonic::left_eigenvector(sys, u, k);
        let w: Vec<Complex64> = ws
            .iter()
            .zip(&sys.modes)
            .map(|(z, md)| z / md.kg())
            .collect();
        let omega = u * k / sys.b;
        let q = 0.5 * sys.rho * u * u;
        let wv: Vec<Complex64> = w.iter().zip(&v).map(|(a, b)| a * b).collect();
        let groups: Vec<GroupForm> = sys
            .groups
            .iter()
            .map(|g| {
                let mut x = [[Complex64::new(0.0, 0.0); 3]; 3];
                for (a, row) in g.integrals.ab.iter().enumerate() {
                    for (b, vals) in row.iter().enumerate() {
                        let mut s = Complex64::new(0.0, 0.0);
                        for &i in &g.integrals.support[a] {
                            let mut r = Complex64::new(0.0, 0.0);
                            for &j in &g.integrals.support[b] {
                                let e = vals[i * m + j];
                                if e != 0.0 {
                                    r += e * v[j];
                                }
                            }
                            s += w[i] * r;
                        }
                        x[a][b] = s;
                    }
                }
                let kg = k * g.width / sys.b;
                GroupForm {
                    x,
                    kg,
                    values: sys.sets[g.set].eval(kg).values,
                    slope: slope(&sys.sets[g.set], kg),
                }
            })
            .collect();
        let mut lin = Linearised {
            u,
            k,
            omega,
            q,
            wv,
            groups,
            g_u: Complex64::new(0.0, 0.0),
            g_k: Complex64::new(0.0, 0.0),
        };
        // ∂ω/∂U = K/B, ∂ω/∂K = U/B
        let d_omega = lin.structural_omega_slope(sys);
        let mut g_u = d_omega * (k / sys.b);
        let mut g_k = d_omega * (u / sys.b);
        for (g, f) in sys.groups.iter().zip(&lin.groups) {
            let c = contract(&f.x, &f.values, g.width);
            let c_slope = contract(&f.x, &f.slope, g.width);
            // ∂(½ρU²)/∂U = ρU
            g_u -= sys.rho * u * f.kg * f.kg * c;
            // ∂(K_g² Z(d(K_g)))/∂K = (B_g/B)(2K_g Z(d) + K_g² Z(d′))
            g_k -= q * (g.width / sys.b) * (2.0 * f.kg * c + f.kg * f.kg * c_slope);
        }
        lin.g_u = g_u;
        lin.g_k = g_k;
        lin
    }

    /// Σᵢ wᵢvᵢ ∂Fᵢᵢ/∂ω = Σᵢ wᵢvᵢ Mgᵢ(−2ω + 2iζᵢωᵢ).
    pub fn structural_omega_slope(&self, sys: &FlutterSystem) -> Complex64 {
        sys.modes
            .iter()
            .zip(&self.wv)
            .map(|(md, wv)| {
                wv * md.generalized_mass
                    * Complex64::new(-2.0 * self.omega, 2.0 * md.damping_ratio * md.omega())
            })
            .sum()
    }

    /// wᵀ(∂F/∂θ)v of the aerodynamic term when the derivatives of set
    /// `set` change by `delta(group)` (a function of the group's K_g and
    /// values): −½ρU² Σ_g K_g² Z(δd).
    pub fn aero_partial(
        &self,
        sys: &FlutterSystem,
        set: usize,
        mut delta: impl FnMut(&GroupForm) -> Option<Values>,
    ) -> Complex64 {
        let mut s = Complex64::new(0.0, 0.0);
        for (g, f) in sys.groups.iter().zip(&self.groups) {
            if g.set != set {
                continue;
            }
            if let Some(d) = delta(f) {
                s -= self.q * f.kg * f.kg * contract(&f.x, &d, g.width);
            }
        }
        s
    }

    /// (dU, dK) for g_θ, or None where the 2×2 system is singular.
    pub fn solve(&self, g_theta: Complex64) -> Option<(f64, f64)> {
        let (a, b, c, d) = (self.g_u.re, self.g_k.re, self.g_u.im, self.g_k.im);
        let det = a * d - b * c;
        // singular to round-off: the flutter curve is tangent to the range
        let singular = det.abs() <= 1e-13 * (a * d).abs().max((b * c).abs());
        if singular || !det.is_finite() {
            return None;
        }
        let (r, s) = (-g_theta.re, -g_theta.im);
        Some(((r * d - b * s) / det, (a * s - c * r) / det))
    }

    /// Whether the 2×2 system can be solved.
    pub fn regular(&self) -> bool {
        self.solve(Complex64::new(1.0, 0.0))
            .is_some_and(|(x, y)| x.is_finite() && y.is_finite())
    }
}
