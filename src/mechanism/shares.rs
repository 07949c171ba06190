//! Kinetic-energy shares of heave, sway and twist in the flutter motion.
//!
//! The modes are mass-orthogonal (Mg diagonal, eq. 9), so the kinetic
//! energy of ξ = Re(v e^{iωt}) is ½ω² Σᵢ Mgᵢ |vᵢ|². Each mode's part is
//! split between heave, sway and twist in proportion to ∫ m φᵢʰ², ∫ m φᵢᵖ²
//! and ∫ I φᵢᵅ² over the deck. The generalized system carries no mass
//! distribution, so the split takes a uniform deck whose mass has the
//! radius of gyration B/2 of each portion (I = m B²/4), integrated like the
//! aerodynamic loads (the shape integrals of [`crate::aero::system`]). A mode
//! that moves one degree of freedom only (every section-model mode, pure
//! heave, sway or torsion modes) is attributed exactly, whatever the mass.

use crate::aero::FlutterSystem;
use num_complex::Complex64;
use serde::Serialize;

/// Kinetic-energy shares of heave, sway and twist (they add up to 1).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct DofShare {
    pub heave: f64,
    pub sway: f64,
    pub torsion: f64,
}

pub fn dof_share(sys: &FlutterSystem, v: &[Complex64]) -> DofShare {
    let m = sys.m();
    let mut t = [0.0; 3];
    for (i, md) in sys.modes.iter().enumerate() {
        let mut c = [0.0; 3];
        for g in &sys.groups {
            let r2 = 0.25 * g.width * g.width;
            for (a, ca) in c.iter_mut().enumerate() {
                let w = if a == 2 { r2 } else { 1.0 };
                *ca += w * g.integrals.ab[a][a][i * m + i];
            }
        }
        let sum: f64 = c.iter().sum();
        if !(sum > 0.0 && sum.is_finite()) {
            continue;
        }
        let e = md.generalized_mass * v[i].norm_sqr();
        for a in 0..3 {
            t[a] += e * c[a] / sum;
        }
    }
    let total: f64 = t.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return DofShare::default();
    }
    DofShare {
        heave: t[0] / total,
        sway: t[1] / total,
        torsion: t[2] / total,
    }
}
