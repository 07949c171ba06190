//! Tabulated flutter derivatives with linear inter- and extrapolation in
//! reduced velocity U/(NB) = 2π/K, as the paper's program LEAF did
//! (Namini et al. 1992, "pK-F method", step 7), or, for a table in the
//! Polimi form, Zasso's coefficients interpolated linearly and held
//! constant outside the table (docs/method.md §1, "How a table is read").

use super::table_convention::polimi_factor;
use super::values::{Evaluated, Values, NAMES};

/// How a table's columns become derivative values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// The columns are `simiu-scanlan` values, linear in U/(NB) between
    /// rows and extrapolated linearly beyond the ends.
    Linear,
    /// The columns are Polimi coefficients (with the signs of the Polimi
    /// relation and of the table's directions, so ± the case's cells),
    /// linear in U/(NB) between rows and held constant beyond the ends;
    /// derivative d is q_d(v) times that ([`polimi_factor`], v =
    /// U/(ωB) = (U/(NB))/(2π)).
    Polimi,
}

/// Where a table's cells are in the case: the column name of each
/// derivative, the factor from a cell to the stored value, and whether
/// the stored rows are the case's in reverse (a table given falling in
/// U/(NB)). The default is a `simiu-scanlan` table in pkflutter's
/// directions, rows as stored.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Origin {
    pub names: [&'static str; 18],
    pub factors: [f64; 18],
    pub reversed: bool,
}

impl Default for Origin {
    fn default() -> Self {
        Origin {
            names: NAMES,
            factors: [1.0; 18],
            reversed: false,
        }
    }
}

impl Origin {
    /// The case's row index of stored row `r` of a table of `n` rows.
    pub fn case_row(&self, r: usize, n: usize) -> usize {
        if self.reversed {
            n - 1 - r
        } else {
            r
        }
    }
}

/// A derivative table, stored in `simiu-scanlan` convention and
/// pkflutter's directions (for [`Interpolation::Polimi`], as coefficients).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Strictly increasing reduced velocities U/(NB), at least two.
    pub reduced_velocity: Vec<f64>,
    /// One column per derivative (storage order of `NAMES`); `None` = zero.
    pub columns: [Option<Vec<f64>>; 18],
    /// How the columns are read.
    pub interpolation: Interpolation,
    /// Where the cells are in the case.
    pub origin: Origin,
    /// The same values row by row, absent columns as 0.0: what [`Self::eval`]
    /// reads, two contiguous rows per call.
    rows: Vec<[f64; 18]>,
    /// The interior knots at which the table bends ([`bends`]), increasing.
    bends: Vec<f64>,
}

/// Relative change of a column's slope, against its steepest slope, below
/// which a knot is not a bend: the slopes of a column tabulated on one
/// straight line differ only by the rounding of its values (the tables of
/// benchmark (a) are such lines; docs/benchmarks/2026-12-22.md, "One core:
/// starting values that respect the table's knots").
const BEND: f64 = 1e-9;

/// The interior knots x_i (0 < i < n − 1) where some column's slope changes
/// by more than [`BEND`] of that column's steepest slope: where a mode's
/// root curve has a kink when K crosses it. The end knots are not bends
/// when the end segments are extended beyond them (`held` false); when the
/// values are held constant beyond the ends (`held`, the Polimi form) an
/// end knot is a bend where some column's end segment is not flat.
fn bends(x: &[f64], rows: &[[f64; 18]], held: bool) -> Vec<f64> {
    let slope = |c: usize, i: usize| (rows[i + 1][c] - rows[i][c]) / (x[i + 1] - x[i]);
    let n = x.len();
    let steepest: Vec<f64> = (0..18)
        .map(|c| (0..n - 1).map(|i| slope(c, i).abs()).fold(0.0, f64::max))
        .collect();
    let end_bends = |i: usize| (0..18).any(|c| slope(c, i).abs() > BEND * steepest[c]);
    let first = (held && end_bends(0)).then_some(x[0]);
    let last = (held && end_bends(n - 2)).then_some(x[n - 1]);
    first
        .into_iter()
        .chain(
            (1..n - 1)
                .filter(|&i| {
                    (0..18).any(|c| (slope(c, i) - slope(c, i - 1)).abs() > BEND * steepest[c])
                })
                .map(|i| x[i]),
        )
        .chain(last)
        .collect()
}

impl Table {
    /// A table from its reduced velocities and columns (each as long as
    /// `reduced_velocity`, as the case reader checks), `simiu-scanlan`
    /// values read linearly ([`Interpolation::Linear`]).
    pub fn new(reduced_velocity: Vec<f64>, columns: [Option<Vec<f64>>; 18]) -> Self {
        Self::read(
            reduced_velocity,
            columns,
            Interpolation::Linear,
            Origin::default(),
        )
    }

    /// The same table with other columns (e.g. scaled), read alike.
    pub fn with_columns(&self, columns: [Option<Vec<f64>>; 18]) -> Self {
        Self::read(
            self.reduced_velocity.clone(),
            columns,
            self.interpolation,
            self.origin,
        )
    }

    /// A table read by `interpolation`, its cells at `origin` in the case.
    pub fn read(
        reduced_velocity: Vec<f64>,
        columns: [Option<Vec<f64>>; 18],
        interpolation: Interpolation,
        origin: Origin,
    ) -> Self {
        let rows: Vec<[f64; 18]> = (0..reduced_velocity.len())
            .map(|r| {
                let mut row = [0.0; 18];
                for (x, col) in row.iter_mut().zip(&columns) {
                    if let Some(c) = col {
                        *x = c[r];
                    }
                }
                row
            })
            .collect();
        let held = interpolation == Interpolation::Polimi;
        let bends = bends(&reduced_velocity, &rows, held);
        Table {
            reduced_velocity,
            columns,
            interpolation,
            origin,
            rows,
            bends,
        }
    }

    /// (lowest, highest) tabulated reduced velocity.
    pub fn range(&self) -> (f64, f64) {
        (
            self.reduced_velocity[0],
            *self
                .reduced_velocity
                .last()
                .expect("validated: two rows or more"),
        )
    }

    /// Segment index i and weight t so that the value is `(1-t)·y[i] + t·y[i+1]`;
    /// t < 0 or t > 1 means extrapolation.
    pub fn locate(&self, vr: f64) -> (usize, f64) {
        let x = &self.reduced_velocity;
        let n = x.len();
        let i = match x.partition_point(|&xi| xi <= vr) {
            0 => 0,
            j if j >= n => n - 2,
            j => j - 1,
        };
        let t = (vr - x[i]) / (x[i + 1] - x[i]);
        (i, t)
    }

    /// Whether some column bends (changes slope) at an interior knot.
    pub fn bends_anywhere(&self) -> bool {
        !self.bends.is_empty()
    }

    /// The reduced velocities [lo, hi) around `vr` on which every column
    /// is one straight line: between the two bends around it (the interior
    /// knots where some column's slope changes by more than 1e-9 of its
    /// steepest slope, and for [`Interpolation::Polimi`] the end knots
    /// where some column is not flat, as the values are held beyond them),
    /// −∞ and +∞ past the first and the last (the end segments of a
    /// linear table are extended beyond it, and a knot where no column
    /// bends is no border). On a piece every derivative is smooth (a
    /// Polimi derivative is a straight line times its factor q(v)).
    /// A `vr` on a bend lies on the piece above it, as in [`Self::locate`].
    pub fn piece(&self, vr: f64) -> (f64, f64) {
        let j = self.bends.partition_point(|&b| b <= vr);
        let lo = j
            .checked_sub(1)
            .map_or(f64::NEG_INFINITY, |i| self.bends[i]);
        let hi = self.bends.get(j).copied().unwrap_or(f64::INFINITY);
        (lo, hi)
    }

    /// All derivatives at reduced frequency K (`simiu-scanlan`).
    pub fn eval(&self, k: f64) -> Evaluated {
        self.eval_reduced_velocity(2.0 * std::f64::consts::PI / k)
    }

    /// All derivatives at reduced velocity U/(NB) = 2π/K (`simiu-scanlan`):
    /// linear in U/(NB) between rows, the end segments extended beyond them.
    /// A Polimi table: the coefficients linear between rows, held beyond
    /// the ends, each times its q(v).
    #[inline]
    pub fn eval_reduced_velocity(&self, vr: f64) -> Evaluated {
        let (i, t) = self.locate(vr);
        let (y0, y1) = (&self.rows[i], &self.rows[i + 1]);
        let mut values = [0.0; 18];
        match self.interpolation {
            Interpolation::Linear => {
                for ((out, &a), &b) in values.iter_mut().zip(y0).zip(y1) {
                    *out = lerp(t, a, b);
                }
            }
            Interpolation::Polimi => {
                let (t, v) = (t.clamp(0.0, 1.0), polimi_v(vr));
                for (d, ((out, &a), &b)) in values.iter_mut().zip(y0).zip(y1).enumerate() {
                    *out = polimi_factor(d, v).0 * lerp(t, a, b);
                }
            }
        }
        let (lo, hi) = self.range();
        Evaluated {
            values: Values(values),
            extrapolated: vr < lo || vr > hi,
        }
    }

    /// The derivatives `which` (storage order of `NAMES`) at reduced
    /// velocity `vr`: [`Self::eval_reduced_velocity`]'s values of those
    /// columns, bit for bit, without interpolating the others.
    pub fn eval_columns<const N: usize>(&self, vr: f64, which: &[usize; N]) -> [f64; N] {
        let (i, t) = self.locate(vr);
        let (y0, y1) = (&self.rows[i], &self.rows[i + 1]);
        match self.interpolation {
            Interpolation::Linear => which.map(|c| lerp(t, y0[c], y1[c])),
            Interpolation::Polimi => {
                let (t, v) = (t.clamp(0.0, 1.0), polimi_v(vr));
                which.map(|c| polimi_factor(c, v).0 * lerp(t, y0[c], y1[c]))
            }
        }
    }

    /// ∂(derivative `d` at `vr`)/∂(stored cell `r` of column `d`): the
    /// interpolation weight of that row (1 − t, t or 0; clamped to the
    /// ends for a Polimi table), times q_d(v) for a Polimi table; `None`
    /// for a row off the segment read. Every value is linear in its
    /// column's cells.
    pub fn cell_weight(&self, vr: f64, r: usize, d: usize) -> Option<f64> {
        let (i, t) = self.locate(vr);
        let t = match self.interpolation {
            Interpolation::Linear => t,
            Interpolation::Polimi => t.clamp(0.0, 1.0),
        };
        let w = if r == i {
            1.0 - t
        } else if r == i + 1 {
            t
        } else {
            return None;
        };
        Some(match self.interpolation {
            Interpolation::Linear => w,
            Interpolation::Polimi => w * polimi_factor(d, polimi_v(vr)).0,
        })
    }
}

/// v = U/(ωB) of the Polimi relation at reduced velocity U/(NB).
#[inline(always)]
pub fn polimi_v(vr: f64) -> f64 {
    vr / (2.0 * std::f64::consts::PI)
}

/// (1 − t)·a + t·b, the linear inter- and extrapolation of every table
/// value. An absent column (a = b = 0) gives +0.0, as if skipped.
#[inline(always)]
fn lerp(t: f64, a: f64, b: f64) -> f64 {
    (1.0 - t) * a + t * b
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(vr: &[f64], cols: &[(usize, &[f64])]) -> Table {
        let mut columns: [Option<Vec<f64>>; 18] = Default::default();
        for &(c, v) in cols {
            columns[c] = Some(v.to_vec());
        }
        Table::new(vr.to_vec(), columns)
    }

    #[test]
    fn a_table_bends_only_where_a_column_changes_slope() {
        let vr = [2.0, 4.0, 6.0, 8.0, 10.0];
        // straight lines with decimal values (slopes equal to rounding),
        // and a constant column: no bends, one piece
        let straight = table(
            &vr,
            &[
                (0, &[-0.3, -0.6, -0.9, -1.2, -1.5]),
                (5, &[0.055, 0.07, 0.085, 0.1, 0.115]),
                (9, &[1.0; 5]),
            ],
        );
        assert!(straight.bends.is_empty());
        assert_eq!(straight.piece(5.0), (f64::NEG_INFINITY, f64::INFINITY));
        // one column bent at vr = 6 only: the piece borders are 6 alone,
        // a vr on the bend lies on the piece above it
        let bent = table(
            &vr,
            &[
                (0, &[-0.3, -0.6, -0.9, -1.2, -1.5]),
                (3, &[0.0, 1.0, 2.0, 2.5, 3.0]),
            ],
        );
        assert_eq!(bent.bends, vec![6.0]);
        assert_eq!(bent.piece(3.0), (f64::NEG_INFINITY, 6.0));
        assert_eq!(bent.piece(6.0), (6.0, f64::INFINITY));
        assert_eq!(bent.piece(50.0), (6.0, f64::INFINITY));
        // a kink at every interior knot; the end knots are never bends
        let kinked = table(&vr, &[(2, &[4.0, 16.0, 36.0, 64.0, 100.0])]);
        assert_eq!(kinked.bends, vec![4.0, 6.0, 8.0]);
        assert_eq!(kinked.piece(1.0), (f64::NEG_INFINITY, 4.0));
        assert_eq!(kinked.piece(7.0), (6.0, 8.0));
        assert_eq!(kinked.piece(11.0), (8.0, f64::INFINITY));
    }

    #[test]
    fn a_polimi_table_is_held_beyond_its_ends_and_bends_there() {
        let vr = [2.0, 4.0, 6.0];
        let mut columns: [Option<Vec<f64>>; 18] = Default::default();
        columns[0] = Some(vec![1.0, 2.0, 3.0]); // H1 ← h1, straight
        columns[3] = Some(vec![0.5, 0.5, 0.5]); // H4 ← h4, flat
        let t = Table::read(
            vr.to_vec(),
            columns.clone(),
            Interpolation::Polimi,
            Origin::default(),
        );
        // the end knots bend (the values are held beyond them), the
        // interior one does not
        assert_eq!(t.bends, vec![2.0, 6.0]);
        let v = |x: f64| x / (2.0 * std::f64::consts::PI);
        let at = |x: f64| t.eval_reduced_velocity(x).values.0;
        assert_eq!(at(4.0)[0], v(4.0) * 2.0);
        assert_eq!(at(5.0)[0], v(5.0) * 2.5);
        assert_eq!(at(9.0)[0], v(9.0) * 3.0);
        assert_eq!(at(1.0)[0], v(1.0) * 1.0);
        assert_eq!(at(9.0)[3], std::f64::consts::PI / 2.0 * 0.5);
        assert!(t.eval_reduced_velocity(9.0).extrapolated);
        assert_eq!(t.eval_columns(9.0, &[0, 3]), [at(9.0)[0], at(9.0)[3]]);
        // beyond the end only the end row has weight, times q(v)
        assert_eq!(t.cell_weight(9.0, 2, 0), Some(v(9.0)));
        assert_eq!(t.cell_weight(9.0, 1, 0), Some(0.0));
        assert_eq!(t.cell_weight(9.0, 0, 0), None);
        // a flat Polimi table has no bends
        columns[0] = Some(vec![1.0; 3]);
        let flat = Table::read(
            vr.to_vec(),
            columns,
            Interpolation::Polimi,
            Origin::default(),
        );
        assert!(!flat.bends_anywhere());
    }
}
