//! Locating the flutter point: the lowest speed where some mode's δ crosses
//! zero (eq. 18b), refined between sweep points instead of being left at the
//! grid step.

use super::sweep::{prorated_guesses, ModeCurve, Sweep};
use super::PointSolver;
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// δ = Re p / Im p (eq. 16).
pub fn delta(p: Complex64) -> f64 {
    p.re / p.im
}

/// Response frequency in Hz, ω = (U/B) Im p (eq. 17).
pub fn frequency_hz(sys: &FlutterSystem, u: f64, p: Complex64) -> f64 {
    u / sys.b * p.im / (2.0 * std::f64::consts::PI)
}

/// Damping ratio ζ = −δ/√(1+δ²) (docs/method.md §3).
pub fn damping_ratio(p: Complex64) -> f64 {
    let d = delta(p);
    -d / (1.0 + d * d).sqrt()
}

/// Whether the critical mode's own aerodynamic damping cancelled its
/// mechanical damping (damping-driven) or the instability needed coupling to
/// other modes (stiffness-driven, classical coupled flutter).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    DampingDriven,
    StiffnessDriven,
}

impl Kind {
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::DampingDriven => "damping-driven",
            Kind::StiffnessDriven => "stiffness-driven",
        }
    }
}

/// A refined flutter point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlutterPoint {
    pub mode: usize,
    /// Flutter speed in m/s.
    pub velocity: f64,
    /// Root at the flutter speed (δ ≈ 0).
    pub p: Complex64,
    pub kind: Kind,
}

/// Classify a flutter point: damping-driven when the critical mode alone, its
/// own diagonal aerodynamic damping included, has zero or negative net damping
/// Dg − ½ρU·Agd_cc(K) ≤ 0; otherwise the instability comes from coupling.
pub fn classify(sys: &FlutterSystem, mode: usize, u: f64, k: f64) -> Kind {
    let mechanical = sys.modes[mode].dg();
    let aerodynamic = 0.5 * sys.rho * u * sys.aero_diagonal_damping(k, mode);
    let own = mechanical - aerodynamic;
    // rounding allowance: an uncoupled mode sits at own = 0 to round-off
    if own <= 1e-6 * mechanical.abs().max(aerodynamic.abs()) {
        Kind::DampingDriven
    } else {
        Kind::StiffnessDriven
    }
}

/// Relative tolerance of the refined flutter speed.
pub const SPEED_TOLERANCE: f64 = 1e-9;

/// Refine a crossing of δ between (ua, pa) with δ < 0 and (ub, pb) with δ ≥ 0 by
/// the Illinois variant of regula falsi on δ(U); each δ(U) is a point solve
/// started from the stable end, prorated (eqs. 20-21).
pub fn refine(
    sys: &FlutterSystem,
    solver: &mut dyn PointSolver,
    mode: usize,
    (ua, pa): (f64, Complex64),
    (ub, pb): (f64, Complex64),
) -> (f64, Complex64) {
    let (mut a, mut fa, mut qa) = (ua, delta(pa), pa);
    let (mut b, mut fb, mut qb) = (ub, delta(pb), pb);
    let mut side = 0i32;
    for _ in 0..200 {
        if (b - a).abs() <= SPEED_TOLERANCE * b.abs() {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        if !(c > a && c < b) {
            c = 0.5 * (a + b);
        }
        let (g1, g2) = prorated_guesses(qa, a, c);
        let Ok(q) = solver.solve_precise(sys, c, mode, g1, g2) else {
            // fall back to bisection from the other side
            let mid = 0.5 * (a + b);
            let (g1, g2) = prorated_guesses(qa, a, mid);
            match solver.solve_precise(sys, mid, mode, g1, g2) {
                Ok(q) if delta(q) < 0.0 => {
                    (a, fa, qa) = (mid, delta(q), q);
                }
                Ok(q) => {
                    (b, fb, qb) = (mid, delta(q), q);
                }
                Err(_) => break,
            }
            continue;
        };
        let fc = delta(q);
        if fc == 0.0 {
            return (c, q);
        }
        if fc < 0.0 {
            (a, fa, qa) = (c, fc, q);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb, qb) = (c, fc, q);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    // the end with the smaller |δ| is the answer
    if delta(qa).abs() <= delta(qb).abs() {
        (a, qa)
    } else {
        (b, qb)
    }
}

/// What the sweep says about the lowest speed.
#[derive(Debug, Clone, PartialEq)]
pub enum Onset {
    /// δ < 0 for every mode at every converged point.
    Stable,
    /// Some mode has δ ≥ 0 already at its first converged point.
    UnstableAtStart {
        mode: usize,
        velocity: f64,
        delta: f64,
    },
    /// A refined crossing.
    Flutter(FlutterPoint),
}

/// The first sweep index k of a mode's curve with δ(k−1) < 0 ≤ δ(k) (eq.
/// 18b), unless the mode is already unstable at its first converged point.
fn first_crossing(c: &ModeCurve) -> Option<usize> {
    if c.p.first().is_some_and(|p0| delta(*p0) >= 0.0) {
        return None;
    }
    (1..c.p.len()).find(|&k| delta(c.p[k - 1]) < 0.0 && delta(c.p[k]) >= 0.0)
}

/// A mode's refined crossing δ = 0: speed (m/s) and root there.
pub type Crossing = (f64, Complex64);

/// The lowest crossing over all modes, refined. A mode whose first point is
/// already unstable is reported as such (flutter lies below the range).
pub fn locate(sys: &FlutterSystem, sweep: &Sweep, solver: &mut dyn PointSolver) -> Onset {
    locate_with_crossings(sys, sweep, solver).0
}

/// [`locate`], and each mode's crossings refined on the way (`None` where a
/// mode does not cross, or was skipped because its crossing lies above a
/// lower one already refined: [`mode_onsets`] completes those).
pub fn locate_with_crossings(
    sys: &FlutterSystem,
    sweep: &Sweep,
    solver: &mut dyn PointSolver,
) -> (Onset, Vec<Option<Crossing>>) {
    let mut best: Option<FlutterPoint> = None;
    let mut unstable: Option<(usize, f64, f64)> = None;
    let mut crossings = vec![None; sweep.curves.len()];
    for (mode, c) in sweep.curves.iter().enumerate() {
        if let Some(&p0) = c.p.first() {
            if delta(p0) >= 0.0 {
                let u0 = c.velocity[0];
                if unstable.is_none_or(|(_, u, _)| u0 < u) {
                    unstable = Some((mode, u0, delta(p0)));
                }
                continue;
            }
        }
        let Some(k) = first_crossing(c) else {
            continue;
        };
        if best.is_some_and(|b| b.velocity <= c.velocity[k - 1]) {
            continue;
        }
        let (u, p) = refine(
            sys,
            solver,
            mode,
            (c.velocity[k - 1], c.p[k - 1]),
            (c.velocity[k], c.p[k]),
        );
        crossings[mode] = Some((u, p));
        if best.is_none_or(|b| u < b.velocity) {
            let kind = classify(sys, mode, u, p.im);
            best = Some(FlutterPoint {
                mode,
                velocity: u,
                p,
                kind,
            });
        }
    }
    let onset = match (unstable, best) {
        (Some((mode, velocity, delta)), _) => Onset::UnstableAtStart {
            mode,
            velocity,
            delta,
        },
        (None, Some(f)) => Onset::Flutter(f),
        (None, None) => Onset::Stable,
    };
    (onset, crossings)
}

/// Each mode's onset: its lowest crossing from δ < 0 to δ ≥ 0 in the range,
/// refined as the flutter point is ([`refine`], to [`SPEED_TOLERANCE`]);
/// `None` for a mode that does not cross (or is unstable from its first
/// point). `known` are the crossings [`locate_with_crossings`] refined
/// already (the critical mode's among them, so its onset is the flutter
/// point itself); only the other modes that cross are refined, after it, so
/// that the flutter point does not depend on this call.
pub fn mode_onsets(
    sys: &FlutterSystem,
    sweep: &Sweep,
    solver: &mut dyn PointSolver,
    known: Vec<Option<Crossing>>,
) -> Vec<Option<Crossing>> {
    let mut out = known;
    for (mode, c) in sweep.curves.iter().enumerate() {
        if out[mode].is_some() {
            continue;
        }
        let Some(k) = first_crossing(c) else {
            continue;
        };
        out[mode] = Some(refine(
            sys,
            solver,
            mode,
            (c.velocity[k - 1], c.p[k - 1]),
            (c.velocity[k], c.p[k]),
        ));
    }
    out
}
