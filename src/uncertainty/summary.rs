//! The Monte Carlo summary (the fields pinned by docs/results.md,
//! `uncertainty`) from a list of sample outcomes.
//!
//! - `mean_m_s`, `std_m_s` (sample standard deviation, n − 1) and the
//!   histogram are over the samples that flutter in the wind range: the
//!   distribution of U_f given flutter in the range. `null` when there are
//!   none (the std also with one).
//!   `fluttered` counts them.
//! - `quantiles` rank every sample: those below the range (flutter below
//!   `wind.u_min`) lowest, those without flutter (U_f above `wind.u_max`)
//!   highest. A quantile is the linear interpolation between the two
//!   ranked samples around rank (n − 1)·q (numpy's default); `null` when
//!   one of them is censored (its speed is not known), and then
//!   `quantiles_censored` says on which side and bounds it: at least the
//!   interpolation with the unknown speeds taken as `u_max` (they are
//!   above), at most the one with them taken as `u_min` (they are below).
//! - `p_below_design`: the fraction of all samples with U_f below the
//!   design speed; a sample below the range counts as below, one without
//!   flutter as not below; `null` without a design speed, and when the
//!   design speed lies outside the range while some sample's U_f is
//!   censored on that side (the fraction is then unknown).
//!
//! Every sum runs over the speeds sorted, so the summary does not depend on
//! the order in which workers return their chunks.

use crate::solver::first_crossing::FirstCrossing;
use serde::Serialize;

/// Most histogram bins.
pub const MAX_BINS: usize = 20;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Quantiles {
    pub p05: Option<f64>,
    pub p50: Option<f64>,
    pub p95: Option<f64>,
}

/// A quantile that needs a sample whose flutter speed is outside the range.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Censored {
    /// `"above_u_max"`: it needs samples without flutter up to u_max (and
    /// none below the range), so it is at least `bound_m_s`;
    /// `"below_u_min"`: samples below the range (and none without flutter),
    /// so it is at most `bound_m_s`; `"both_ends"`: one of each, unbounded.
    pub side: &'static str,
    /// The bound in m/s; null for `both_ends`.
    pub bound_m_s: Option<f64>,
}

/// Which quantiles are censored ([`Censored`]), null for a known one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CensoredQuantiles {
    pub p05: Option<Censored>,
    pub p50: Option<Censored>,
    pub p95: Option<Censored>,
}

/// `counts[i]` speeds in `[edges[i], edges[i+1])`, the last bin closed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Histogram {
    pub edges: Vec<f64>,
    pub counts: Vec<usize>,
}

/// The `monte_carlo` object of the result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    pub samples: usize,
    pub seed: u64,
    /// Samples that flutter within the wind range: the mean, the standard
    /// deviation and the histogram are of these only.
    pub fluttered: usize,
    pub mean_m_s: Option<f64>,
    pub std_m_s: Option<f64>,
    pub quantiles: Quantiles,
    /// For each quantile that is null: why, and its bound.
    pub quantiles_censored: CensoredQuantiles,
    pub histogram: Histogram,
    /// Samples without flutter in the range.
    pub no_flutter: usize,
    /// Samples already unstable at the lowest speed (flutter below the range).
    pub below_range: usize,
    pub p_below_design: Option<f64>,
}

/// What the summary needs of the case besides the samples (speeds in m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub seed: u64,
    pub u_min: f64,
    pub u_max: f64,
    pub design_speed: Option<f64>,
}

/// Summarize the samples (in any order).
pub fn summarize(samples: &[FirstCrossing], r: Range) -> MonteCarloSummary {
    let mut speeds: Vec<f64> = samples
        .iter()
        .filter_map(|s| match s {
            FirstCrossing::Flutter(u) => Some(*u),
            _ => None,
        })
        .collect();
    crate::sort::sort_by(&mut speeds, f64::total_cmp);
    let below = samples
        .iter()
        .filter(|s| **s == FirstCrossing::BelowRange)
        .count();
    let none = samples.len() - below - speeds.len();
    let nf = speeds.len();
    let mean = (nf > 0).then(|| speeds.iter().sum::<f64>() / nf as f64);
    let std = mean
        .filter(|_| nf > 1)
        .map(|m| (speeds.iter().map(|u| (u - m) * (u - m)).sum::<f64>() / (nf - 1) as f64).sqrt());
    let quantile = |q: f64| quantile(&speeds, below, none, q);
    let censored = |q: f64| censored(&speeds, below, none, q, r);
    MonteCarloSummary {
        samples: samples.len(),
        seed: r.seed,
        fluttered: nf,
        mean_m_s: mean,
        std_m_s: std,
        quantiles: Quantiles {
            p05: quantile(0.05),
            p50: quantile(0.50),
            p95: quantile(0.95),
        },
        quantiles_censored: CensoredQuantiles {
            p05: censored(0.05),
            p50: censored(0.50),
            p95: censored(0.95),
        },
        histogram: histogram(&speeds),
        no_flutter: none,
        below_range: below,
        p_below_design: p_below(&speeds, below, none, samples.len(), r),
    }
}

/// Quantile q of all samples ranked (below-range ones first, no-flutter
/// ones last), `None` when it needs a censored sample.
fn quantile(sorted: &[f64], below: usize, none: usize, q: f64) -> Option<f64> {
    let n = sorted.len() + below + none;
    if n == 0 {
        return None;
    }
    let h = (n - 1) as f64 * q;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    let at = |rank: usize| rank.checked_sub(below).and_then(|i| sorted.get(i)).copied();
    let a = at(lo)?;
    if hi == lo {
        return Some(a);
    }
    let b = at(hi)?;
    Some(a + (h - lo as f64) * (b - a))
}

/// Why quantile q is not known, and its bound: `None` when it is known
/// ([`quantile`] gives it).
fn censored(sorted: &[f64], below: usize, none: usize, q: f64, r: Range) -> Option<Censored> {
    let n = sorted.len() + below + none;
    if n == 0 {
        return None;
    }
    let h = (n - 1) as f64 * q;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    // the ranked speed, an unknown one as the end of the range it is beyond
    let at = |rank: usize| match rank.checked_sub(below) {
        None => (r.u_min, Some("below_u_min")),
        Some(i) => sorted
            .get(i)
            .map_or((r.u_max, Some("above_u_max")), |&u| (u, None)),
    };
    let ((a, sa), (b, sb)) = (at(lo), at(hi));
    let side = match (sa.or(sb), sa.and(sb).is_some() && sa != sb) {
        (None, _) => return None,
        (_, true) => {
            return Some(Censored {
                side: "both_ends",
                bound_m_s: None,
            })
        }
        (Some(side), false) => side,
    };
    Some(Censored {
        side,
        bound_m_s: Some(if hi == lo {
            a
        } else {
            a + (h - lo as f64) * (b - a)
        }),
    })
}

/// Equal bins from the lowest to the highest speed, ⌈√n⌉ of them up to
/// [`MAX_BINS`]; one bin of zero width when every speed is the same.
fn histogram(sorted: &[f64]) -> Histogram {
    let (Some(&lo), Some(&hi)) = (sorted.first(), sorted.last()) else {
        return Histogram {
            edges: Vec::new(),
            counts: Vec::new(),
        };
    };
    if hi == lo {
        return Histogram {
            edges: vec![lo, hi],
            counts: vec![sorted.len()],
        };
    }
    let bins = ((sorted.len() as f64).sqrt().ceil() as usize).clamp(1, MAX_BINS);
    let width = (hi - lo) / bins as f64;
    let mut edges: Vec<f64> = (0..bins).map(|i| lo + i as f64 * width).collect();
    edges.push(hi);
    let mut counts = vec![0; bins];
    for &u in sorted {
        // the bin whose [edge, next edge) holds u (by the edges as written)
        let i = edges[1..bins].partition_point(|&e| e <= u);
        counts[i] += 1;
    }
    Histogram { edges, counts }
}

fn p_below(sorted: &[f64], below: usize, none: usize, n: usize, r: Range) -> Option<f64> {
    let d = r.design_speed?;
    if n == 0 || (none > 0 && d > r.u_max) || (below > 0 && d < r.u_min) {
        return None;
    }
    let flutter_below = sorted.partition_point(|&u| u < d);
    Some((flutter_below + below) as f64 / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use FirstCrossing::*;

    const R: Range = Range {
        seed: 1,
        u_min: 10.0,
        u_max: 100.0,
        design_speed: Some(50.0),
    };

    #[test]
    fn statistics_of_a_small_list() {
        let s = [Flutter(60.0), Flutter(40.0), Flutter(50.0), Flutter(70.0)];
        let m = summarize(&s, R);
        assert_eq!(m.mean_m_s, Some(55.0));
        let std = (500.0f64 / 3.0).sqrt();
        assert!((m.std_m_s.unwrap() - std).abs() < 1e-12);
        // ranks 0..3: p50 at 1.5 → 55; p05 at 0.15 → 41.5
        assert_eq!(m.quantiles.p50, Some(55.0));
        assert!((m.quantiles.p05.unwrap() - 41.5).abs() < 1e-12);
        assert_eq!(m.p_below_design, Some(0.25));
        assert_eq!(m.histogram.counts.iter().sum::<usize>(), 4);
        assert_eq!(m.histogram.edges.len(), m.histogram.counts.len() + 1);
    }

    #[test]
    fn censored_samples() {
        let s = [Flutter(60.0), Stable, Stable, BelowRange, Flutter(40.0)];
        let m = summarize(&s, R);
        assert_eq!((m.no_flutter, m.below_range, m.samples), (2, 1, 5));
        assert_eq!(m.mean_m_s, Some(50.0));
        // ranked: [below, 40, 60, none, none]; p50 at rank 2 → 60
        assert_eq!(m.quantiles.p50, Some(60.0));
        assert_eq!(m.quantiles.p05, None);
        assert_eq!(m.quantiles.p95, None);
        assert_eq!(m.fluttered, 2);
        // p05 at rank 0.2, between below-range and 40: at most 10 + 0.2·30
        let c = m.quantiles_censored.clone();
        assert_eq!(c.p50, None, "known");
        let p05 = c.p05.unwrap();
        assert_eq!(p05.side, "below_u_min");
        assert!((p05.bound_m_s.unwrap() - 16.0).abs() < 1e-12);
        // p95 at rank 3.8, between two without flutter: above u_max
        assert_eq!(
            c.p95,
            Some(Censored {
                side: "above_u_max",
                bound_m_s: Some(100.0)
            })
        );
        // a quantile between a known speed and an unknown one: at least the
        // interpolation to u_max, which the true speed exceeds
        let one = summarize(&[Flutter(40.0), Flutter(60.0), Stable], R);
        assert_eq!(one.quantiles.p95, None);
        let p95 = one.quantiles_censored.p95.unwrap();
        assert_eq!(p95.side, "above_u_max");
        assert!((p95.bound_m_s.unwrap() - (60.0 + 0.9 * 40.0)).abs() < 1e-12);
        assert_eq!(one.quantiles.p50, Some(60.0));
        // one of each: nothing bounds the median
        let ends = summarize(&[BelowRange, Stable], R);
        assert_eq!(ends.quantiles_censored.p50.unwrap().side, "both_ends");
        assert_eq!(ends.fluttered, 0);
        // below range and 40 are below 50
        assert_eq!(m.p_below_design, Some(0.4));
        let far = Range {
            design_speed: Some(150.0),
            ..R
        };
        assert_eq!(summarize(&s, far).p_below_design, None);
    }

    #[test]
    fn equal_speeds_give_one_bin() {
        let m = summarize(&[Flutter(3.0); 5], R);
        assert_eq!(m.histogram.edges, vec![3.0, 3.0]);
        assert_eq!(m.histogram.counts, vec![5]);
        assert_eq!(m.std_m_s, Some(0.0));
    }

    #[test]
    fn order_does_not_matter() {
        let s: Vec<FirstCrossing> = (0..50)
            .map(|i| Flutter(30.0 + ((i * 37) % 50) as f64 * 0.173))
            .collect();
        let mut r = s.clone();
        r.reverse();
        assert_eq!(summarize(&s, R), summarize(&r, R));
    }
}
