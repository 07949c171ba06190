//! The linear pieces of the derivative tables, seen from a mode's curve.
//!
//! A table is linear in reduced velocity between its knots
//! ([`crate::derivatives::Table`]; a Polimi table is a linear one times
//! smooth factors of U/(ωB), held constant beyond its ends, docs/method.md
//! §1), so F(p) and a mode's root curve p(U) are smooth while K = Im p
//! stays between two knots of every table and have a kink where K crosses
//! one at which some column bends (changes slope: [`Table::piece`]; a knot
//! where every column goes on straight is no kink, and "knot" below means
//! one that bends; a Polimi table's end knots bend where a column's end
//! segment is not flat). Each group reads its
//! set at Kg = K·Bg/B (as [`FlutterSystem::aero_into_rows`] does);
//! Theodorsen's and quasi-steady derivatives have no knots.
//!
//! [`Table::piece`]: crate::derivatives::Table::piece

use crate::aero::FlutterSystem;
use crate::derivatives::Source;
use num_complex::Complex64;

/// The reduced frequencies (lo, hi] around `k` on which every table the
/// system reads is linear: the nearest bend of any group below and above,
/// mapped to K. (−∞, +∞) when no table is read, or `k` is not a positive
/// number. A K within a rounding error of a bend may be put on either side.
pub(super) fn piece_around(sys: &FlutterSystem, k: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    if !(k > 0.0 && k.is_finite()) {
        return (lo, hi);
    }
    let two_pi = 2.0 * std::f64::consts::PI;
    for g in &sys.groups {
        let Source::Table(t) = &sys.sets[g.set] else {
            continue;
        };
        // K = c/vr with c = 2πB/Bg, so vr ∈ [a, b) ⇔ K ∈ (c/b, c/a]
        let c = two_pi * sys.b / g.width;
        let (a, b) = t.piece(c / k);
        if a > 0.0 {
            hi = hi.min(c / a);
        }
        lo = lo.max(c / b);
    }
    (lo, hi)
}

/// Whether a table the system reads bends anywhere ([`Table::bends_anywhere`]):
/// if not, its root curves have no kinks from the tables, and every point
/// lies on one piece.
///
/// [`Table::bends_anywhere`]: crate::derivatives::Table::bends_anywhere
pub(super) fn tables_bend(sys: &FlutterSystem) -> bool {
    sys.groups
        .iter()
        .any(|g| matches!(&sys.sets[g.set], Source::Table(t) if t.bends_anywhere()))
}

/// Whether `k` lies in the piece (lo, hi] of [`piece_around`].
fn within(piece: (f64, f64), k: f64) -> bool {
    piece.0 < k && k <= piece.1
}

/// Where a run of converged points (u, p) of a mode, oldest first, last
/// crossed a knot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Split {
    /// The trailing points on the pieces of the last one (all of them when
    /// no knot lies between).
    pub past: usize,
    /// The knot before those and the points on one piece before it, when
    /// there are two or more of them.
    pub knot: Option<Knot>,
}

/// A knot crossed by a mode's curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Knot {
    /// The reduced frequency K of the knot.
    pub k: f64,
    /// How many points (up to the `max_before` of [`split_at_knot`]) lie on
    /// one piece just before it, at least two.
    pub before: usize,
}

/// The [`Split`] of `points` (oldest first) at the last knot they cross.
pub(super) fn split_at_knot(
    sys: &FlutterSystem,
    points: &[(f64, Complex64)],
    max_before: usize,
) -> Split {
    let n = points.len();
    let trailing = |end: usize, piece: (f64, f64)| {
        points[..end]
            .iter()
            .rev()
            .take_while(|(_, p)| within(piece, p.im))
            .count()
    };
    let last = piece_around(sys, points[n - 1].1.im);
    let past = trailing(n, last);
    if past == n {
        return Split { past, knot: None };
    }
    let k_before = points[n - past - 1].1.im;
    let before = trailing(n - past, piece_around(sys, k_before)).min(max_before);
    // the knot of the last piece on the side of the points before it
    let k = if k_before <= last.0 { last.0 } else { last.1 };
    Split {
        past,
        knot: (before >= 2 && k.is_finite()).then_some(Knot { k, before }),
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::aero::{AeroGroup, ModeProps, ShapeIntegrals};
    use crate::derivatives::Table;

    /// One mode and one group per (set, width): `tables` are the reduced
    /// velocities of tables (one column, with a kink at every knot), `None`
    /// is Theodorsen's plate. B = 30 m.
    pub(in crate::solver::sweep) fn system(groups: &[(Option<&[f64]>, f64)]) -> FlutterSystem {
        let sets = groups
            .iter()
            .map(|(vr, _)| match vr {
                Some(vr) => {
                    let mut columns: [Option<Vec<f64>>; 18] = Default::default();
                    columns[0] = Some(vr.iter().map(|v| v * v).collect());
                    Source::Table(Box::new(Table::new(vr.to_vec(), columns)))
                }
                None => Source::Theodorsen,
            })
            .collect::<Vec<_>>();
        FlutterSystem {
            b: 30.0,
            rho: 1.225,
            modes: vec![ModeProps {
                name: "m".into(),
                frequency_hz: 0.2,
                damping_ratio: 0.005,
                generalized_mass: 1e6,
            }],
            set_names: (0..sets.len()).map(|s| format!("s{s}")).collect(),
            sets,
            groups: groups
                .iter()
                .enumerate()
                .map(|(g, &(_, width))| AeroGroup {
                    set: g,
                    width,
                    integrals: ShapeIntegrals::zeros(1),
                })
                .collect(),
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-14 * b.abs()
    }

    #[test]
    fn a_piece_is_bounded_by_the_nearest_knots_of_every_table() {
        let two_pi = 2.0 * std::f64::consts::PI;
        // a 30 m group sees K, a 15 m group K/2 (vr twice as large)
        let sys = system(&[(Some(&[1.0, 2.0, 4.0, 8.0]), 30.0), (None, 30.0)]);
        // K = 2π/3: vr = 3, between the knots 2 and 4
        let (lo, hi) = piece_around(&sys, two_pi / 3.0);
        assert!(close(lo, two_pi / 4.0) && close(hi, two_pi / 2.0));
        // the end pieces are extended: beyond the last knot down to K = 0,
        // before the first up to +∞
        assert_eq!(piece_around(&sys, two_pi / 20.0).0, 0.0);
        assert_eq!(piece_around(&sys, two_pi * 3.0).1, f64::INFINITY);
        let both = system(&[
            (Some(&[1.0, 2.0, 4.0, 8.0]), 30.0),
            (Some(&[1.0, 7.0, 9.0]), 15.0),
        ]);
        // the second group reads vr = 6 here, its knot 7 is K = 2π·2/7
        let (lo, hi) = piece_around(&both, two_pi / 3.0);
        assert!(close(lo, two_pi * 2.0 / 7.0) && close(hi, two_pi / 2.0));
        // no table, or no frequency: one piece
        let none = system(&[(None, 30.0)]);
        let all = (f64::NEG_INFINITY, f64::INFINITY);
        assert_eq!(piece_around(&none, 1.0), all);
        assert_eq!(piece_around(&sys, -1.0), all);
        assert_eq!(piece_around(&sys, f64::NAN), all);
    }

    #[test]
    fn a_run_is_split_at_the_last_knot_it_crosses() {
        let two_pi = 2.0 * std::f64::consts::PI;
        let sys = system(&[(Some(&[1.0, 2.0, 4.0, 8.0]), 30.0)]);
        let at = |vr: &[f64]| -> Vec<(f64, Complex64)> {
            vr.iter()
                .enumerate()
                .map(|(i, v)| (10.0 + i as f64, Complex64::new(-0.01, two_pi / v)))
                .collect()
        };
        // all on one piece
        let one = split_at_knot(&sys, &at(&[2.2, 2.4, 2.6, 2.8]), 4);
        assert_eq!(
            one,
            Split {
                past: 4,
                knot: None
            }
        );
        // two past the knot vr = 4 (K = 2π/4), three before it
        let two = split_at_knot(&sys, &at(&[3.4, 3.6, 3.8, 4.2, 4.4]), 4);
        assert_eq!(two.past, 2);
        let knot = two.knot.expect("three points before the knot");
        assert!(close(knot.k, two_pi / 4.0) && knot.before == 3);
        // at most `max_before` before it; fewer than two: no knot to use
        assert_eq!(
            split_at_knot(&sys, &at(&[3.4, 3.6, 3.8, 4.2]), 2)
                .knot
                .unwrap()
                .before,
            2
        );
        let short = split_at_knot(&sys, &at(&[1.8, 3.8, 4.2]), 4);
        assert_eq!(
            short,
            Split {
                past: 1,
                knot: None
            }
        );
    }
}
