//! Derivative curves: one derivative of one set scaled by 1 + ε along its
//! whole curve (a table's column, or the curve a flat-plate or quasi-steady
//! set computes): ∂F/∂ε is the aerodynamic term of that derivative alone,
//! δd = e_d · d(K_g) (Namini et al. 1992, eq. 15, linear in the derivatives).
//! For a table this equals Σ_r y_r ∂F/∂y_r over the column's cells; scaling
//! every curve of every set at once is scaling ρ.

use super::point::Linearised;
use crate::aero::FlutterSystem;
use crate::derivatives::{Source, Values, NAMES};
use num_complex::Complex64;

/// (set, derivative index, wᵀ(∂F/∂ε)v) of every curve the main structure
/// reads: a table's given columns, a computed set's derivatives that are
/// not identically zero at the flutter point.
pub fn partials(sys: &FlutterSystem, lin: &Linearised) -> Vec<(usize, usize, Complex64)> {
    let mut out = Vec::new();
    for (s, src) in sys.sets.iter().enumerate() {
        if !sys.groups.iter().any(|g| g.set == s) {
            continue;
        }
        for d in 0..NAMES.len() {
            let present = match src {
                Source::Table(t) => t.columns[d].is_some(),
                _ => sys
                    .groups
                    .iter()
                    .zip(&lin.groups)
                    .any(|(g, f)| g.set == s && f.values.0[d] != 0.0),
            };
            if !present {
                continue;
            }
            let g = lin.aero_partial(sys, s, |f| {
                let mut v = Values::default();
                v.0[d] = f.values.0[d];
                Some(v)
            });
            out.push((s, d, g));
        }
    }
    out
}
