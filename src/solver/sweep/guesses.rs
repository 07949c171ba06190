//! Starting values of the secant iteration (Namini et al. 1992, eqs. 20-23):
//! at the lowest speed from the mode's Strouhal number, at the next speeds
//! from the mode's own curve (prorated, eqs. 20-21, or extrapolated).

use super::across_knot::q_across_knot;
use super::curves::ModeCurve;
use super::pieces::{split_at_knot, tables_bend};
use super::polynomial::polynomial_at;
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// Starting values at the lowest speed (eqs. 22-23): p1 = S(−0.015 + i),
/// p2 = iS with S = ωᵢB/U the mode's Strouhal number.
pub fn initial_guesses(sys: &FlutterSystem, mode: usize, u: f64) -> (Complex64, Complex64) {
    let s = sys.modes[mode].omega() * sys.b / u;
    (Complex64::new(-0.015 * s, s), Complex64::new(0.0, s))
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
    let q = polynomial_at(u_next, points.len(), |i| {
        let (u, p) = points[i];
        (u, p * u)
    });
    guess_pair(q, points[points.len() - 1], u_next)
}

/// The starting pair at `u_next` from q = p·U predicted there and the
/// mode's last point (u_last, p_last): q/u_next first, the prorated value
/// of eq. 20 second; the prorated pair when q gives no usable root.
fn guess_pair(
    q: Complex64,
    (u_last, p_last): (f64, Complex64),
    u_next: f64,
) -> (Complex64, Complex64) {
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
/// 14 508 (higher degrees amplify the roots' own round-off;
/// docs/benchmarks/2026-12-15.md, "Optimisations", item 14).
const EXTRAPOLATION_POINTS: usize = 4;

/// Up to how many points past a knot are extrapolated across it
/// ([`q_across_knot`]); from the next on, the polynomial through the
/// points past the knot alone. Determinant evaluations on benchmark (b)
/// with 1, 2, 3: 11 448, 10 863, 10 834 (11 621 before); 2 is the one that
/// raises none of (a)-(d) (docs/benchmarks/2026-12-22.md, "One core: starting
/// values that respect the table's knots").
const ACROSS_KNOT_POINTS: usize = 2;

/// The points a starting value may look back on: the polynomial's, and
/// those past a knot before them.
const WINDOW: usize = EXTRAPOLATION_POINTS + ACROSS_KNOT_POINTS;

/// Starting values for `mode` at speed index `k` from its curve so far.
pub(super) fn starting_values(
    sys: &FlutterSystem,
    c: &ModeCurve,
    mode: usize,
    k: usize,
    u: f64,
) -> (Complex64, Complex64) {
    let n = c.p.len();
    // tables without bends: every point on one piece, and no more than the
    // cubic's points are needed
    let bend = tables_bend(sys);
    let window = if bend { WINDOW } else { EXTRAPOLATION_POINTS };
    // converged points at the speeds just before this one
    let run = (1..=n.min(window))
        .take_while(|&j| c.index[n - j] + j == k)
        .count();
    if run >= 2 {
        // a fixed buffer: this runs for every mode at every speed
        let mut points = [(0.0, Complex64::new(0.0, 0.0)); WINDOW];
        for (slot, j) in points.iter_mut().zip(n - run..n) {
            *slot = (c.velocity[j], c.p[j]);
        }
        if bend {
            from_points(sys, &points[..run], u)
        } else {
            extrapolated_guesses(&points[..run], u)
        }
    } else if n >= 1 {
        prorated_guesses(c.p[n - 1], c.velocity[n - 1], u)
    } else {
        initial_guesses(sys, mode, u)
    }
}

/// Starting values at `u` from n ≥ 2 converged points at consecutive
/// speeds, oldest first. The root curve is smooth between the tables'
/// knots and has a kink where K crosses one ([`super::pieces`]), so the
/// polynomial is not laid through a knot: on one piece, the last
/// [`EXTRAPOLATION_POINTS`]; one or two points past a knot, the old piece's
/// curve and the kink ([`q_across_knot`]); more, those points alone. Where
/// the kink cannot be modelled: two points past the knot, the line through
/// them; one, the last points as on one piece.
fn from_points(sys: &FlutterSystem, points: &[(f64, Complex64)], u: f64) -> (Complex64, Complex64) {
    let n = points.len();
    let split = split_at_knot(sys, points, EXTRAPOLATION_POINTS);
    if let Some(knot) = split.knot.filter(|_| split.past <= ACROSS_KNOT_POINTS) {
        let (before, past) = points.split_at(n - split.past);
        let before = &before[before.len() - knot.before..];
        if let Some(q) = q_across_knot(before, past, knot.k, u) {
            return guess_pair(q, points[n - 1], u);
        }
    }
    let from = if split.past >= 2 { split.past } else { n };
    let from = from.min(EXTRAPOLATION_POINTS);
    extrapolated_guesses(&points[n - from..], u)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::sweep::pieces::tests::system;

    /// A root curve whose K = A/U crosses the knot vr = 4 (K = π/2, B = Bg)
    /// at U* = 11.75, and whose damping bends there: Re p = K(δ₀ + s(U − U*)⁺).
    fn kinked(u: f64) -> Complex64 {
        let (a, u_star) = (std::f64::consts::FRAC_PI_2 * 11.75, 11.75);
        let k = a / u;
        let delta = -0.02 + 0.002 * (u - 10.0) + 0.01 * (u - u_star).max(0.0);
        Complex64::new(k * delta, k)
    }

    /// The curve at speeds 10, 10.5, … (indices 0, 1, …) up to index `last`.
    fn curve(p: impl Fn(f64) -> Complex64, last: usize) -> ModeCurve {
        let velocity: Vec<f64> = (0..=last).map(|j| 10.0 + 0.5 * j as f64).collect();
        ModeCurve {
            p: velocity.iter().map(|&u| p(u)).collect(),
            index: (0..=last).collect(),
            velocity,
            ..ModeCurve::default()
        }
    }

    fn error(g: Complex64, p: Complex64) -> f64 {
        (g - p).norm() / p.norm()
    }

    #[test]
    fn no_polynomial_is_laid_through_a_knot() {
        let sys = system(&[(Some(&[1.0, 2.0, 4.0, 8.0]), 30.0)]);
        // one and two points past the knot (U = 12, 12.5), the next speed
        for last in [4, 5] {
            let c = curve(kinked, last);
            let u = 10.0 + 0.5 * (last + 1) as f64;
            let (g, _) = starting_values(&sys, &c, 0, last + 1, u);
            let points: Vec<_> = c
                .velocity
                .iter()
                .copied()
                .zip(c.p.iter().copied())
                .collect();
            let (through, _) = extrapolated_guesses(&points[points.len() - 4..], u);
            let (rule, plain) = (error(g, kinked(u)), error(through, kinked(u)));
            // the cubic through the kink is off by 2.5e-3; the old piece's
            // curve plus the kink is exact but for U*, which the cubic in K
            // through the old points puts 5e-4 off (U = A/K): 5e-6, 7e-6
            assert!(plain > 1e-3, "{plain:e}");
            assert!(rule < 1e-2 * plain, "{rule:e} vs {plain:e}");
        }
    }

    #[test]
    fn on_one_piece_and_three_past_a_knot_the_polynomial_is_the_usual_one() {
        let sys = system(&[(Some(&[1.0, 2.0, 4.0, 8.0]), 30.0)]);
        let points = |c: &ModeCurve, n: usize| -> Vec<(f64, Complex64)> {
            let m = c.p.len();
            (m - n..m).map(|j| (c.velocity[j], c.p[j])).collect()
        };
        // before the knot (the last at U = 11.5): the last four, bit for bit
        let c = curve(kinked, 3);
        let got = starting_values(&sys, &c, 0, 4, 12.0);
        assert_eq!(got, extrapolated_guesses(&points(&c, 4), 12.0));
        // three past it (U = 12, 12.5, 13): the quadratic through those
        let c = curve(kinked, 6);
        let got = starting_values(&sys, &c, 0, 7, 13.5);
        assert_eq!(got, extrapolated_guesses(&points(&c, 3), 13.5));
        // without a table there is no knot: the last four
        let plate = system(&[(None, 30.0)]);
        let got = starting_values(&plate, &c, 0, 7, 13.5);
        assert_eq!(got, extrapolated_guesses(&points(&c, 4), 13.5));
    }
}
