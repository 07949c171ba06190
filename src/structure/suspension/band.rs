//! Symmetric banded matrices: assembly, products and the Cholesky
//! factorisation that [`super::subspace`] iterates with. Lower band stored
//! row by row: entry (i, j), i − b ≤ j ≤ i, at `i·(b + 1) + (i − j)`.

/// A symmetric matrix of order `n` with half-bandwidth `b`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymBand {
    pub n: usize,
    pub b: usize,
    data: Vec<f64>,
}

impl SymBand {
    pub fn zeros(n: usize, b: usize) -> Self {
        SymBand {
            n,
            b,
            data: vec![0.0; n * (b + 1)],
        }
    }

    /// Entry (i, j) (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i - j > self.b {
            0.0
        } else {
            self.data[i * (self.b + 1) + (i - j)]
        }
    }

    /// Add `v` to (i, j) and, by symmetry, (j, i); a call for (i, j) and
    /// another for (j, i) both land on the same stored entry, so assemble
    /// only one triangle (or halve). Outside the band: a programming error,
    /// reported by `false`.
    pub fn add_lower(&mut self, i: usize, j: usize, v: f64) -> bool {
        if j > i || i - j > self.b {
            return false;
        }
        self.data[i * (self.b + 1) + (i - j)] += v;
        true
    }

    /// y = A x.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..self.n {
            let row = &self.data[i * (self.b + 1)..(i + 1) * (self.b + 1)];
            y[i] += row[0] * x[i];
            for (d, a) in row.iter().enumerate().skip(1) {
                if d > i {
                    break;
                }
                let j = i - d;
                y[i] += a * x[j];
                y[j] += a * x[i];
            }
        }
    }

    /// The Cholesky factor A = L Lᵀ (same band), or `None` when A is not
    /// positive definite.
    pub fn cholesky(&self) -> Option<BandCholesky> {
        let (n, b) = (self.n, self.b);
        let w = b + 1;
        let mut l = self.data.clone();
        for i in 0..n {
            let j0 = i.saturating_sub(b);
            for j in j0..=i {
                let mut s = l[i * w + (i - j)];
                let k0 = j0.max(j.saturating_sub(b));
                for k in k0..j {
                    s -= l[i * w + (i - k)] * l[j * w + (j - k)];
                }
                if i == j {
                    if !(s > 0.0 && s.is_finite()) {
                        return None;
                    }
                    l[i * w] = s.sqrt();
                } else {
                    l[i * w + (i - j)] = s / l[j * w];
                }
            }
        }
        Some(BandCholesky { n, b, l })
    }
}

/// A banded Cholesky factor.
pub struct BandCholesky {
    n: usize,
    b: usize,
    l: Vec<f64>,
}

impl BandCholesky {
    /// Solve A x = r in place.
    #[allow(clippy::needless_range_loop)] // band indices, clearer as ranges
    pub fn solve(&self, x: &mut [f64]) {
        let (n, w) = (self.n, self.b + 1);
        for i in 0..n {
            let mut s = x[i];
            for k in i.saturating_sub(self.b)..i {
                s -= self.l[i * w + (i - k)] * x[k];
            }
            x[i] = s / self.l[i * w];
        }
        for i in (0..n).rev() {
            let mut s = x[i];
            for k in i + 1..n.min(i + w) {
                s -= self.l[k * w + (k - i)] * x[k];
            }
            x[i] = s / self.l[i * w];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_banded_system() {
        let n = 9;
        let mut a = SymBand::zeros(n, 2);
        for i in 0..n {
            a.add_lower(i, i, 6.0);
            if i >= 1 {
                a.add_lower(i, i - 1, -2.0);
            }
            if i >= 2 {
                a.add_lower(i, i - 2, 0.5);
            }
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64).sin() + 1.0).collect();
        let mut r = vec![0.0; n];
        a.mul(&x, &mut r);
        a.cholesky().unwrap().solve(&mut r);
        for i in 0..n {
            assert!((r[i] - x[i]).abs() < 1e-13);
        }
    }
}
