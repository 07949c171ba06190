//! Tabulated flutter derivatives with linear inter- and extrapolation in
//! reduced velocity U/(NB) = 2π/K, as the paper's program LEAF did
//! (Namini et al. 1992, "pK-F method", step 7).

use super::values::{Evaluated, Values};

/// A derivative table, stored in `simiu-scanlan` convention.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Strictly increasing reduced velocities U/(NB), at least two.
    pub reduced_velocity: Vec<f64>,
    /// One column per derivative (storage order of `NAMES`); `None` = zero.
    pub columns: [Option<Vec<f64>>; 18],
    /// The same values row by row, absent columns as 0.0: what [`Self::eval`]
    /// reads, two contiguous rows per call.
    rows: Vec<[f64; 18]>,
}

impl Table {
    /// A table from its reduced velocities and columns (each as long as
    /// `reduced_velocity`, as the case reader checks).
    pub fn new(reduced_velocity: Vec<f64>, columns: [Option<Vec<f64>>; 18]) -> Self {
        let rows = (0..reduced_velocity.len())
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
        Table {
            reduced_velocity,
            columns,
            rows,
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

    /// Segment index i and weight t so that the value is (1-t)·y[i] + t·y[i+1];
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

    /// The reduced velocities [lo, hi) of the linear piece [`Self::locate`]
    /// puts `vr` on: the two knots around it, the end pieces extended to
    /// −∞ and +∞ (the table is extrapolated linearly beyond its ends).
    pub fn piece(&self, vr: f64) -> (f64, f64) {
        let x = &self.reduced_velocity;
        let i = x.partition_point(|&xi| xi <= vr).clamp(1, x.len() - 1) - 1;
        let lo = if i == 0 { f64::NEG_INFINITY } else { x[i] };
        let hi = if i + 2 == x.len() {
            f64::INFINITY
        } else {
            x[i + 1]
        };
        (lo, hi)
    }

    /// All derivatives at reduced frequency K (`simiu-scanlan`).
    pub fn eval(&self, k: f64) -> Evaluated {
        self.eval_reduced_velocity(2.0 * std::f64::consts::PI / k)
    }

    /// All derivatives at reduced velocity U/(NB) = 2π/K (`simiu-scanlan`):
    /// linear in U/(NB) between rows, the end segments extended beyond them.
    #[inline]
    pub fn eval_reduced_velocity(&self, vr: f64) -> Evaluated {
        let (i, t) = self.locate(vr);
        let (y0, y1) = (&self.rows[i], &self.rows[i + 1]);
        let mut values = [0.0; 18];
        for ((out, &a), &b) in values.iter_mut().zip(y0).zip(y1) {
            *out = lerp(t, a, b);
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
        which.map(|c| lerp(t, y0[c], y1[c]))
    }
}

/// (1 − t)·a + t·b, the linear inter- and extrapolation of every table
/// value. An absent column (a = b = 0) gives +0.0, as if skipped.
#[inline(always)]
fn lerp(t: f64, a: f64, b: f64) -> f64 {
    (1.0 - t) * a + t * b
}
