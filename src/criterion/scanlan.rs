//! Scanlan's single-mode (damping-driven) flutter criterion (Namini et al.
//! 1992, eqs. 27-29; Scanlan 1987; Scanlan & Jones 1990).
//!
//! Aerodynamic coupling between modes is ignored: mode i alone obeys
//! Mg ξ̈ + (Dg − ½ρU·Agd_ii(K)) ξ̇ + (Kg − ½ρU²·Ags_ii(K)) ξ = 0,
//! using the diagonal terms of the same generalized matrices as pK-F. Flutter
//! is the lowest U where the net damping vanishes,
//! Dg = ½ρU·Agd_ii(K)  (eq. 27; for a pure torsional mode
//! A2*(K) G_α = 4Iζωᵢ/(ρB⁴ω) in `simiu-scanlan`),
//! with the frequency from the stiffness balance
//! ω² = (Kg − ½ρU²·Ags_ii(K))/Mg  (eq. 28) and K = Bω/U (eq. 29).
//! For a single uncoupled mode this is exactly the pK-F condition at δ = 0.

use crate::aero::FlutterSystem;

/// Flutter of one mode by the criterion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScanlanPoint {
    pub mode: usize,
    /// m/s
    pub velocity: f64,
    /// Hz
    pub frequency_hz: f64,
}

/// What the criterion predicts for one mode over a speed range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Net damping stays positive over the range.
    None,
    /// Net damping is already ≤ 0 at the lowest speed.
    BelowRange,
    /// Stiffness vanished (ω → 0) before any flutter: static divergence.
    Divergence {
        velocity: f64,
    },
    Flutter(ScanlanPoint),
}

/// Frequency ω (rad/s) of mode i alone at speed u, solving eq. 28 with
/// K = Bω/U, i.e. the fixed point ω = φ(ω) = √((Kg − ½ρU²·Ags_ii(Bω/U))/Mg),
/// from `start`: secant steps on φ(ω) − ω (a few evaluations from the
/// previous speed's ω), falling back to the damped fixed-point iteration.
/// None when the stiffness vanishes.
pub fn frequency(sys: &FlutterSystem, mode: usize, u: f64, start: f64) -> Option<f64> {
    let md = &sys.modes[mode];
    let q = 0.5 * sys.rho * u * u;
    let phi = |w: f64| -> Option<f64> {
        let qs = sys.aero_diagonal_stiffness(sys.b * w / u, mode);
        let w2 = (md.kg() - q * qs) / md.generalized_mass;
        (w2 > 0.0).then(|| w2.sqrt())
    };
    if let Some(w) = secant_fixed_point(&phi, start) {
        return Some(w);
    }
    let mut w = start;
    for _ in 0..500 {
        let next = phi(w)?;
        // damped update keeps the iteration stable where Ags_ii varies fast
        let next = 0.5 * (w + next);
        if (next - w).abs() <= 1e-14 * next {
            return Some(next);
        }
        w = next;
    }
    Some(w)
}

/// Fixed point of φ by the secant method on φ(ω) − ω; None if it fails to
/// settle in 50 steps or leaves the domain (the caller then falls back).
fn secant_fixed_point(phi: &impl Fn(f64) -> Option<f64>, start: f64) -> Option<f64> {
    let (mut w0, mut r0) = (start, phi(start)? - start);
    let mut w1 = w0 + r0;
    for _ in 0..50 {
        if !(w1.is_finite() && w1 > 0.0) {
            return None;
        }
        let r1 = phi(w1)? - w1;
        if r1.abs() <= 1e-14 * w1 {
            return Some(w1 + r1);
        }
        let d = r1 - r0;
        let next = if d != 0.0 {
            w1 - r1 * (w1 - w0) / d
        } else {
            w1 + r1
        };
        (w0, r0, w1) = (w1, r1, next);
    }
    None
}

/// Net modal damping Dg − ½ρU·Agd_ii(K) at speed u and frequency ω.
fn net_damping(sys: &FlutterSystem, mode: usize, u: f64, w: f64) -> f64 {
    let k = sys.b * w / u;
    sys.modes[mode].dg() - 0.5 * sys.rho * u * sys.aero_diagonal_damping(k, mode)
}

/// The criterion for `mode` over `speeds` (m/s, increasing), the crossing
/// refined by bisection to 1e-10 relative.
pub fn single_mode(sys: &FlutterSystem, mode: usize, speeds: &[f64]) -> Outcome {
    let mut w = sys.modes[mode].omega();
    let mut prev: Option<(f64, f64, f64)> = None; // (u, w, net damping)
    let mut before: Option<(f64, f64)> = None; // the (u, w) before prev
    for &u in speeds {
        // the secant starts from ω extrapolated linearly from the last two
        // speeds (fewer steps than from the last ω alone)
        let start = match (prev, before) {
            (Some((ua, wa, _)), Some((ub, wb))) if ua > ub => {
                let guess = wa + (wa - wb) * (u - ua) / (ua - ub);
                if guess > 0.0 && guess.is_finite() {
                    guess
                } else {
                    wa
                }
            }
            _ => w,
        };
        let Some(wu) = frequency(sys, mode, u, start) else {
            return Outcome::Divergence { velocity: u };
        };
        w = wu;
        let g = net_damping(sys, mode, u, w);
        match prev {
            None if g <= 0.0 => return Outcome::BelowRange,
            Some((ua, wa, ga)) if g <= 0.0 => {
                return Outcome::Flutter(refine(sys, mode, (ua, wa, ga), (u, w)));
            }
            _ => {}
        }
        before = prev.map(|(ua, wa, _)| (ua, wa));
        prev = Some((u, w, g));
    }
    Outcome::None
}

fn refine(
    sys: &FlutterSystem,
    mode: usize,
    (mut a, mut wa, _): (f64, f64, f64),
    (mut b, mut wb): (f64, f64),
) -> ScanlanPoint {
    for _ in 0..200 {
        if b - a <= 1e-10 * b {
            break;
        }
        let c = 0.5 * (a + b);
        // from ω halfway between the ends' (closer than either end's)
        match frequency(sys, mode, c, 0.5 * (wa + wb)) {
            Some(wc) if net_damping(sys, mode, c, wc) > 0.0 => (a, wa) = (c, wc),
            Some(wc) => (b, wb) = (c, wc),
            None => (b, wb) = (c, wb),
        }
    }
    let _ = wa;
    ScanlanPoint {
        mode,
        velocity: b,
        frequency_hz: wb / (2.0 * std::f64::consts::PI),
    }
}
