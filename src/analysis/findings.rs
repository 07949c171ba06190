//! What a solved structure says about itself, as plain facts (no words:
//! [`super::warnings`] writes them): static divergence, derivatives read
//! beyond their table, modes that merged.

use crate::aero::{AeroDamping, FlutterSystem};
use crate::derivatives::Source;
use crate::solver::sweep::Sweep;
use crate::solver::PointFailure;

/// The lowest speed at which some mode's frequency collapsed (static
/// divergence).
pub struct Divergence {
    pub mode: usize,
    /// The speed (m/s) where it collapsed.
    pub velocity: f64,
    /// The mode's last converged speed before it (m/s).
    pub stable_to: f64,
}

/// [`Divergence`] of a sweep, if any mode's frequency collapsed.
pub fn first_divergence(sw: &Sweep, u_min: f64) -> Option<Divergence> {
    let f = sw
        .failures
        .iter()
        .filter(|f| f.reason == PointFailure::FrequencyCollapsed)
        .min_by(|a, b| a.velocity.total_cmp(&b.velocity))?;
    let stable_to = sw.curves[f.mode]
        .velocity
        .iter()
        .copied()
        .filter(|u| *u < f.velocity)
        .fold(u_min, f64::max);
    Some(Divergence {
        mode: f.mode,
        velocity: f.velocity,
        stable_to,
    })
}

/// The static divergence the result reports: [`first_divergence`] with the
/// harmonic definition; none with the complex one, where a collapsed
/// frequency is as often a mode made overdamped by the aerodynamic damping
/// (two real roots) as a static divergence, and the sweep cannot tell which
/// (the point failures say both; docs/results.md).
pub fn reported_divergence(sys: &FlutterSystem, sw: &Sweep, u_min: f64) -> Option<Divergence> {
    match sys.damping {
        AeroDamping::Harmonic => first_divergence(sw, u_min),
        AeroDamping::Complex => None,
    }
}

/// Up to which speed (m/s) a structure without flutter in the range is known
/// to be stable: the last speed before a static divergence, `u_min` when no
/// point converged (nothing is known), else `u_max` (δ < 0 at every
/// converged point). The `no_flutter_in_range` warning's speed and the
/// governing verdict's `stable_to_m_s` (docs/results.md).
pub fn stable_to(sw: &Sweep, divergence: Option<&Divergence>, u_min: f64, u_max: f64) -> f64 {
    let converged = sw.curves.iter().any(|c| !c.p.is_empty());
    match divergence {
        Some(d) => d.stable_to,
        None if !converged => u_min,
        None => u_max,
    }
}

/// Table sets extrapolated at reduced frequency K (per group width).
pub fn extrapolated_sets(sys: &FlutterSystem, k: f64) -> Vec<usize> {
    let mut out = Vec::new();
    note_extrapolated(sys, k, &mut out);
    out
}

/// Whether some table set is extrapolated at K; adds each such set to `found`
/// once (no allocation once they are all there: called at every curve point).
fn note_extrapolated(sys: &FlutterSystem, k: f64, found: &mut Vec<usize>) -> bool {
    let mut any = false;
    for g in &sys.groups {
        if let Source::Table(t) = &sys.sets[g.set] {
            let vr = 2.0 * std::f64::consts::PI / (k * g.width / sys.b);
            let (lo, hi) = t.range();
            if vr < lo || vr > hi {
                any = true;
                if !found.contains(&g.set) {
                    found.push(g.set);
                }
            }
        }
    }
    any
}

/// Curve points whose derivatives were extrapolated beyond a table.
pub struct CurveExtrapolation {
    /// Points extrapolated, of `total` computed.
    pub points: usize,
    pub total: usize,
    /// Lowest and highest speed (m/s) of an extrapolated point.
    pub lo: f64,
    pub hi: f64,
    /// The table sets extrapolated, in the order met.
    pub sets: Vec<usize>,
}

/// [`CurveExtrapolation`] of a sweep's curves, if some point was.
pub fn curve_extrapolation(sys: &FlutterSystem, sw: &Sweep) -> Option<CurveExtrapolation> {
    let mut points = 0usize;
    let mut total = 0usize;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut sets = Vec::new();
    for c in &sw.curves {
        for (u, p) in c.velocity.iter().zip(&c.p) {
            total += 1;
            if note_extrapolated(sys, p.im, &mut sets) {
                points += 1;
                lo = lo.min(*u);
                hi = hi.max(*u);
            }
        }
    }
    (points > 0).then_some(CurveExtrapolation {
        points,
        total,
        lo,
        hi,
        sets,
    })
}

/// Two modes whose curves reached the same root.
pub struct Merged {
    pub first: usize,
    pub second: usize,
    /// The first speed (m/s) where they coincide.
    pub velocity: f64,
}

/// Pairs of modes whose roots coincide (|Δp| ≤ 1e-6 |p|) at a common
/// speed: for each mode, the first later mode it meets, from the first such
/// speed. pK-F cannot tell such modes apart (paper, Table 3 case).
pub fn merged_modes(sw: &Sweep) -> Vec<Merged> {
    let mut out = Vec::new();
    'outer: for i in 0..sw.curves.len() {
        for j in i + 1..sw.curves.len() {
            let (ci, cj) = (&sw.curves[i], &sw.curves[j]);
            // the speeds both curves hold, in order: one walk over the two
            // sorted index lists (a binary search per speed and pair was
            // 4.5 M serial instructions on benchmark (b))
            let (mut a, mut b) = (0, 0);
            while a < ci.index.len() && b < cj.index.len() {
                match ci.index[a].cmp(&cj.index[b]) {
                    std::cmp::Ordering::Less => a += 1,
                    std::cmp::Ordering::Greater => b += 1,
                    std::cmp::Ordering::Equal => {
                        let (pa, pb) = (ci.p[a], cj.p[b]);
                        // squared: |Δp|² ≤ 1e-12 |p|², no hypot per pair and speed
                        // (123 036 of them on benchmark (b), 6.9 M serial instructions)
                        if (pa - pb).norm_sqr() <= 1e-12 * pa.norm_sqr() {
                            out.push(Merged {
                                first: i,
                                second: j,
                                velocity: ci.velocity[a],
                            });
                            continue 'outer;
                        }
                        (a, b) = (a + 1, b + 1);
                    }
                }
            }
        }
    }
    out
}
