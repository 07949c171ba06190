//! Work per cycle of each flutter-derivative term on the flutter motion.
//!
//! With harmonic motion ξ = Re(v e^{iωt}) the generalized self-excited force
//! of eq. 9 is F̂ = ½ρU² (Qs(K) + (iK/B) Qd(K)) v, and its work per cycle is
//! W = π Im(vᴴ F̂) (= π ∫ Im(q̂ᴴ f̂) dx, the shapes carrying the deck motion).
//! Qs and Qd are linear in the 18 `simiu-scanlan` derivatives of every
//! set (eqs. 1-3 per unit length, [`crate::aero::coefficients`]), so W
//! splits exactly into one W_d per (set, derivative). The structural damping
//! dissipates W_s = π ω vᴴ Dg v per cycle; at flutter (F v = 0, eq. 15)
//! Im(vᴴ F v) = 0 gives Σ W_d = W_s.

use crate::aero::coefficients::per_length;
use crate::aero::FlutterSystem;
use crate::derivatives::{Values, NAMES};
use num_complex::Complex64;

/// Work per cycle of one derivative of one set.
#[derive(Debug, Clone, PartialEq)]
pub struct TermWork {
    pub set: usize,
    /// Index in [`NAMES`].
    pub derivative: usize,
    pub work: f64,
}

/// W_s = π ω vᴴ Dg v.
pub fn structural_damping(sys: &FlutterSystem, v: &[Complex64], omega: f64) -> f64 {
    let s: f64 = sys
        .modes
        .iter()
        .zip(v)
        .map(|(md, z)| md.dg() * z.norm_sqr())
        .sum();
    std::f64::consts::PI * omega * s
}

/// W_d for every set and derivative (zeros included), at speed `u` and
/// reduced frequency `k`, in set order then [`NAMES`] order.
pub fn term_works(sys: &FlutterSystem, v: &[Complex64], u: f64, k: f64) -> Vec<TermWork> {
    let m = sys.m();
    let q = 0.5 * sys.rho * u * u;
    let kb = k / sys.b;
    let mut works = vec![0.0; sys.sets.len() * NAMES.len()];
    for g in &sys.groups {
        // X_ab = vᴴ [∫ φᵢᵃ φⱼᵇ dx] v
        let mut x = [[Complex64::new(0.0, 0.0); 3]; 3];
        for (a, row) in g.integrals.ab.iter().enumerate() {
            for (b, vals) in row.iter().enumerate() {
                let mut s = Complex64::new(0.0, 0.0);
                for &i in &g.integrals.support[a] {
                    let ci = v[i].conj();
                    for &j in &g.integrals.support[b] {
                        let e = vals[i * m + j];
                        if e != 0.0 {
                            s += ci * e * v[j];
                        }
                    }
                }
                x[a][b] = s;
            }
        }
        let kg = k * g.width / sys.b;
        let ev = sys.sets[g.set].eval(kg);
        for (d, &value) in ev.values.0.iter().enumerate() {
            if value == 0.0 {
                continue;
            }
            // the per-length matrices of this one derivative alone
            let mut one = Values::default();
            one.0[d] = value;
            let (cs, cd) = per_length(&one, kg, g.width);
            let mut f = Complex64::new(0.0, 0.0);
            for a in 0..3 {
                for b in 0..3 {
                    f += x[a][b] * Complex64::new(cs[a][b], kb * cd[a][b]);
                }
            }
            works[g.set * NAMES.len() + d] += std::f64::consts::PI * q * f.im;
        }
    }
    works
        .into_iter()
        .enumerate()
        .map(|(e, work)| TermWork {
            set: e / NAMES.len(),
            derivative: e % NAMES.len(),
            work,
        })
        .collect()
}
