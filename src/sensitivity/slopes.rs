//! dd/dK: how the 18 derivatives (`simiu-scanlan`) of a set change with the
//! reduced frequency K = Bω/U at which they are read, exactly, for each
//! kind of set ([`crate::derivatives::Source`]). The flutter determinant
//! depends on K through them (Namini et al. 1992, eq. 15), so ∂F/∂K needs
//! these slopes.

use crate::derivatives::table::polimi_v;
use crate::derivatives::table_convention::polimi_factor;
use crate::derivatives::{Interpolation, QuasiSteady, Source, Table, Values};
use num_complex::Complex64;
use std::f64::consts::PI;

/// dd/dK of every derivative of `source` at reduced frequency `k` > 0.
pub fn slope(source: &Source, k: f64) -> Values {
    match source {
        Source::Table(t) => table_slope(t, k),
        Source::Theodorsen => theodorsen_slope(k),
        Source::QuasiSteady(q) => quasi_steady_slope(q, k),
    }
}

/// A linear table is linear in U/(NB) = 2π/K on the segment
/// [`Table::locate`] picks (extrapolated segments included): dd/dK =
/// (Δd/Δv) · dv/dK with dv/dK = −2π/K². A Polimi table's derivative is
/// q(v)·c(U/(NB)) with c linear on that segment and constant beyond the
/// ends, v = U/(ωB) (docs/method.md §1): dd/dK = q′(v)·c·dv/dK + q·c′·dU/(NB)/dK.
fn table_slope(t: &Table, k: f64) -> Values {
    let vr = 2.0 * PI / k;
    let (i, tw) = t.locate(vr);
    let dx = t.reduced_velocity[i + 1] - t.reduced_velocity[i];
    let dv_dk = -2.0 * PI / (k * k);
    let mut out = [0.0; 18];
    match t.interpolation {
        Interpolation::Linear => {
            for (o, col) in out.iter_mut().zip(&t.columns) {
                if let Some(c) = col {
                    *o = (c[i + 1] - c[i]) / dx * dv_dk;
                }
            }
        }
        Interpolation::Polimi => {
            let inside = (0.0..=1.0).contains(&tw);
            let tc = tw.clamp(0.0, 1.0);
            let v = polimi_v(vr);
            // v = U/(NB)/(2π): dv/dK = dv_dk/(2π)
            let dvdk = dv_dk / (2.0 * PI);
            for (d, (o, col)) in out.iter_mut().zip(&t.columns).enumerate() {
                let Some(c) = col else { continue };
                let value = (1.0 - tc) * c[i] + tc * c[i + 1];
                let slope = if inside { (c[i + 1] - c[i]) / dx } else { 0.0 };
                let (q, dq_dv) = match d % 6 {
                    0 | 1 | 4 => (v, 1.0),
                    2 => (v * v, 2.0 * v),
                    _ => (polimi_factor(d, v).0, 0.0),
                };
                *o = dq_dv * dvdk * value + q * slope * dv_dk;
            }
        }
    }
    Values(out)
}

/// Every quasi-steady derivative is a/K + b/K² (docs/method.md §6), so the
/// values at K = 1 and K = 2 give a = 4d(2) − d(1), b = 2d(1) − 4d(2) and
/// dd/dK = −a/K² − 2b/K³, without a second copy of the formulas.
fn quasi_steady_slope(q: &QuasiSteady, k: f64) -> Values {
    let (d1, d2) = (q.derivatives(1.0).0, q.derivatives(2.0).0);
    let mut out = [0.0; 18];
    for (o, (x1, x2)) in out.iter_mut().zip(d1.iter().zip(&d2)) {
        let a = 4.0 * x2 - x1;
        let b = 2.0 * x1 - 4.0 * x2;
        *o = -a / (k * k) - 2.0 * b / (k * k * k);
    }
    Values(out)
}

/// dC/dk of Theodorsen's C(k) = H1/(H1 + i H0), Hn = Jn − i Yn (k on the
/// half chord): H0′ = −H1, H1′ = H0 − H1/k (the Bessel recurrences).
pub fn circulation_slope(k: f64) -> Complex64 {
    let h0 = Complex64::new(libm::j0(k), -libm::y0(k));
    let h1 = Complex64::new(libm::j1(k), -libm::y1(k));
    let i = Complex64::new(0.0, 1.0);
    let (n, d) = (h1, h1 + i * h0);
    let dn = h0 - h1 / k;
    let dd = dn - i * h1;
    (dn * d - n * dd) / (d * d)
}

/// The K-derivatives of the flat-plate formulas of
/// [`crate::derivatives::theodorsen::derivatives`] (docs/method.md §6), with
/// F, G of C(K/2) and dF/dK = Re C′(K/2)/2, dG/dK = Im C′(K/2)/2.
fn theodorsen_slope(big_k: f64) -> Values {
    let (f, g) = crate::derivatives::theodorsen::circulation(big_k / 2.0);
    let c = circulation_slope(big_k / 2.0) * 0.5;
    let (fk, gk) = (c.re, c.im);
    let k = big_k;
    let (k2, k3) = (k * k, k * k * k);
    let mut v = [0.0; 18];
    // H1 = −2πF/K
    v[0] = -2.0 * PI * (fk / k - f / k2);
    // H2 = −(π/2)(1/K + F/K + 4G/K²)
    v[1] = -(PI / 2.0) * (-1.0 / k2 + fk / k - f / k2 + 4.0 * gk / k2 - 8.0 * g / k3);
    // H3 = −π(2F/K² − G/(2K))
    v[2] = -PI * (2.0 * fk / k2 - 4.0 * f / k3 - gk / (2.0 * k) + g / (2.0 * k2));
    // H4 = (π/2)(1 + 4G/K)
    v[3] = 2.0 * PI * (gk / k - g / k2);
    // A1 = πF/(2K)
    v[12] = (PI / 2.0) * (fk / k - f / k2);
    // A2 = −(π/8)(1/K − F/K − 4G/K²)
    v[13] = -(PI / 8.0) * (-1.0 / k2 - fk / k + f / k2 - 4.0 * gk / k2 + 8.0 * g / k3);
    // A3 = (π/2)(1/32 + F/K² − G/(4K))
    v[14] = (PI / 2.0) * (fk / k2 - 2.0 * f / k3 - gk / (4.0 * k) + g / (4.0 * k2));
    // A4 = −πG/(2K)
    v[15] = -(PI / 2.0) * (gk / k - g / k2);
    Values(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The slopes against a central difference of the values themselves
    /// (smooth in K away from table rows; step 1e-5 relative, error
    /// O(h²) ≈ 1e-10 relative plus round-off ≈ 1e-11/1e-5).
    #[test]
    fn slopes_match_central_differences_of_the_values() {
        let qs = QuasiSteady {
            cl: 0.15,
            cd: 0.09,
            cm: 0.03,
            dcl_dalpha: 4.2,
            dcd_dalpha: 0.2,
            dcm_dalpha: 1.1,
            rotation_lag: 0.25,
        };
        let mut cols: [Option<Vec<f64>>; 18] = Default::default();
        cols[0] = Some(vec![-0.5, -1.5, -2.5]);
        cols[13] = Some(vec![0.0, -0.05, -0.1]);
        let table = Table::new(vec![2.0, 4.0, 6.0], cols);
        let sources = [
            Source::Theodorsen,
            Source::QuasiSteady(qs),
            Source::Table(Box::new(table)),
        ];
        for s in &sources {
            for k in [0.3, 0.9, 1.3, 2.5, 5.0] {
                let h = 1e-5 * k;
                let (a, b) = (s.eval(k + h).values.0, s.eval(k - h).values.0);
                let d = slope(s, k).0;
                for n in 0..18 {
                    let fd = (a[n] - b[n]) / (2.0 * h);
                    let scale = fd.abs().max(1e-3);
                    assert!(
                        (fd - d[n]).abs() <= 1e-6 * scale,
                        "{s:?} K = {k}, derivative {n}: exact {} vs difference {fd}",
                        d[n]
                    );
                }
            }
        }
    }
}
