//! A mode's curve just past a knot of the derivative tables, extrapolated.
//!
//! Between knots q = p·U is a smooth function of U; where K = Im p crosses
//! a knot at U*, q is continuous but its slope jumps (the tables' slopes in
//! reduced velocity do). A polynomial through points on both sides is off
//! by about the slope's jump times the speed step. Written as the old
//! piece's polynomial P (extrapolated) plus a correction L that vanishes at
//! U*, the curve past the knot is smooth again: L is the polynomial through
//! (U*, 0) and the points past the knot, (Uᵢ, qᵢ − P(Uᵢ)).

use super::polynomial::polynomial_at;
use num_complex::Complex64;

/// Most points past the knot this model takes (more than the
/// caller's `ACROSS_KNOT_POINTS` are never passed).
const MAX_PAST: usize = 3;

/// q = p·U at `u_next` from `before` (two or more points on one piece,
/// oldest first, the last just before the knot at reduced frequency `knot`)
/// and `past` (one to three points after it): P(u_next) + L(u_next) as in
/// the module's note, U* where the old piece's curve reaches K = `knot` (U
/// as the polynomial in K through `before`). None when U* does not fall
/// between the two sides, or when `past` is empty or too long.
pub(super) fn q_across_knot(
    before: &[(f64, Complex64)],
    past: &[(f64, Complex64)],
    knot: f64,
    u_next: f64,
) -> Option<Complex64> {
    if before.len() < 2 || past.is_empty() || past.len() > MAX_PAST {
        return None;
    }
    let (u_a, u_b) = (before[before.len() - 1].0, past[0].0);
    let u_star = polynomial_at(knot, before.len(), |i| {
        let (u, p) = before[i];
        (p.im, Complex64::new(u, 0.0))
    })
    .re;
    // (false for NaN too)
    if !(u_a <= u_star && u_star < u_b && u_b - u_star > 1e-9 * u_b) {
        return None;
    }
    let old = |x: f64| {
        polynomial_at(x, before.len(), |i| {
            let (u, p) = before[i];
            (u, p * u)
        })
    };
    // L's nodes: (U*, 0), then the points past the knot
    let mut nodes = [(u_star, Complex64::new(0.0, 0.0)); MAX_PAST + 1];
    for (slot, &(u, p)) in nodes[1..].iter_mut().zip(past) {
        *slot = (u, p * u - old(u));
    }
    let correction = polynomial_at(u_next, past.len() + 1, |i| nodes[i]);
    Some(old(u_next) + correction)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (U, p) with K = 3 − 0.1·U: the knot K = 1.9 is reached at U = 11.
    fn point(u: f64) -> (f64, Complex64) {
        (u, Complex64::new(-0.01, 3.0 - 0.1 * u))
    }

    #[test]
    fn the_model_needs_the_knot_between_the_two_sides() {
        let before = [point(10.0), point(10.5)];
        let past = [point(11.5)];
        assert!(q_across_knot(&before, &past, 1.9, 12.0).is_some());
        // a knot the old piece's curve reaches before its last point or
        // after the first point past it, or never (NaN): no model
        for knot in [2.0, 1.8, f64::NAN] {
            assert_eq!(q_across_knot(&before, &past, knot, 12.0), None);
        }
        // one point before, none or too many past: no model
        assert_eq!(q_across_knot(&before[1..], &past, 1.9, 12.0), None);
        assert_eq!(q_across_knot(&before, &[], 1.9, 12.0), None);
        let four = [point(11.5), point(12.0), point(12.5), point(13.0)];
        assert_eq!(q_across_knot(&before, &four, 1.9, 13.5), None);
    }
}
