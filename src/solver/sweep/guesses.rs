//! Starting values of the secant iteration (Namini et al. 1992, eqs. 20-23):
//! at the lowest speed from the mode's Strouhal number, at the next speeds
//! from the mode's own curve (prorated, eqs. 20-21, or extrapolated).

use super::curves::ModeCurve;
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// Starting values at the lowest speed (eqs. 22-23): p1 = S(−0.015 + i),
/// p2 = iS with S = ωᵢB/U the mode's Strouhal number.
pub fn initial_guesses(sys: &FlutterSystem, mode: usize, u: f64) -> (Complex64, Complex64) {
    let s = sys.modes[mode].omega() * sys.b / u;
    (Complex64::new(-0.015 * s, s), Complex64::new(0.0, s))
}

/// Other starting values at the lowest speed, tried when those of eqs. 22-23
/// converge to a root that another mode already holds (equal natural
/// frequencies): the Strouhal number shifted by a few per cent and other
/// damping levels.
pub fn alternative_guesses(
    sys: &FlutterSystem,
    mode: usize,
    u: f64,
) -> impl Iterator<Item = (Complex64, Complex64)> {
    let s = sys.modes[mode].omega() * sys.b / u;
    [
        (1.03, -0.015),
        (0.97, -0.015),
        (1.0, -0.2),
        (1.0, 0.1),
        (1.1, -0.05),
        (0.9, -0.05),
        (1.25, -0.015),
        (0.8, -0.015),
    ]
    .into_iter()
    .map(move |(f, d)| {
        let p1 = Complex64::new(d * s * f, s * f);
        (p1, Complex64::new(0.0, s * f * 1.01))
    })
}

/// Starting values at the next speed by prorating (eqs. 20-21):
/// p1 = p_c·U_cur/U_next, p2 = 1.01·p1.
pub fn prorated_guesses(p_c: Complex64, u_cur: f64, u_next: f64) -> (Complex64, Complex64) {
    let p1 = p_c * (u_cur / u_next);
    (p1, p1 * 1.01)
}

/// Starting values at the next speed from the last n ≥ 2 converged points
/// (u, p) of a mode, oldest first: q = p·U (= B(ωδ + iω), which prorating
/// holds constant) extrapolated in U by the polynomial through them (a line
/// through two, a cubic through four) gives the first guess; the prorated
/// value of eq. 20 is the second. The first lies O(ΔUⁿ) from the root, so
/// the iteration needs fewer steps than from the prorated pair. When the two
/// coincide (q does not change with U) the second is 1.01 times the first,
/// as in eq. 21.
pub fn extrapolated_guesses(points: &[(f64, Complex64)], u_next: f64) -> (Complex64, Complex64) {
    let (u_last, p_last) = points[points.len() - 1];
    // Lagrange form: q(u_next) = Σ q_i Π_{j≠i} (u_next − u_j)/(u_i − u_j)
    let mut q = Complex64::new(0.0, 0.0);
    for (i, &(ui, pi)) in points.iter().enumerate() {
        let mut w = 1.0;
        for (j, &(uj, _)) in points.iter().enumerate() {
            if j != i {
                w *= (u_next - uj) / (ui - uj);
            }
        }
        q += pi * ui * w;
    }
    let g1 = q / u_next;
    let g2 = p_last * (u_last / u_next);
    if !g1.is_finite() || g1.im <= 0.0 {
        return prorated_guesses(p_last, u_last, u_next);
    }
    if (g2 - g1).norm() <= 1e-9 * g1.norm() {
        return (g1, g1 * 1.01);
    }
    (g1, g2)
}

/// How many converged points at consecutive speeds the next starting value
/// is extrapolated from: a cubic through four. Determinant evaluations in
/// benchmark (b) with 2, 3, 4, 5, 6 points: 20 871, 16 286, 13 736, 13 652,
/// 14 508 (higher degrees amplify the roots' own round-off).
const EXTRAPOLATION_POINTS: usize = 4;

/// Starting values for `mode` at speed index `k` from its curve so far.
pub(super) fn starting_values(
    sys: &FlutterSystem,
    c: &ModeCurve,
    mode: usize,
    k: usize,
    u: f64,
) -> (Complex64, Complex64) {
    let n = c.p.len();
    // converged points at the speeds just before this one
    let run = (1..=n.min(EXTRAPOLATION_POINTS))
        .take_while(|&j| c.index[n - j] + j == k)
        .count();
    if run >= 2 {
        // a fixed buffer: this runs for every mode at every speed
        let mut points = [(0.0, Complex64::new(0.0, 0.0)); EXTRAPOLATION_POINTS];
        for (slot, j) in points.iter_mut().zip(n - run..n) {
            *slot = (c.velocity[j], c.p[j]);
        }
        extrapolated_guesses(&points[..run], u)
    } else if n >= 1 {
        prorated_guesses(c.p[n - 1], c.velocity[n - 1], u)
    } else {
        initial_guesses(sys, mode, u)
    }
}
