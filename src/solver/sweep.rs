//! The wind-speed sweep (Namini et al. 1992, steps 3-15).

use super::{PointFailure, PointSolver};
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// Converged roots of one mode along the sweep (failed points are left out).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModeCurve {
    /// Wind speeds in m/s.
    pub velocity: Vec<f64>,
    /// Roots p = K(δ + i) at those speeds.
    pub p: Vec<Complex64>,
    /// Index into the speed list of each converged point.
    pub index: Vec<usize>,
}

/// A point where a mode did not converge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Failure {
    pub mode: usize,
    pub velocity: f64,
    pub reason: PointFailure,
}

/// Result of a sweep.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sweep {
    pub curves: Vec<ModeCurve>,
    pub failures: Vec<Failure>,
}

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

/// Speeds from `u_min` to `u_max` by `u_step`, the last one being `u_max`
/// when the step does not divide the range.
pub fn speeds(u_min: f64, u_max: f64, u_step: f64) -> Vec<f64> {
    let n = ((u_max - u_min) / u_step + 1e-9).floor() as usize;
    let mut v: Vec<f64> = (0..=n).map(|i| u_min + i as f64 * u_step).collect();
    if let Some(&last) = v.last() {
        if u_max - last > 1e-9 * u_max.abs().max(1.0) {
            v.push(u_max);
        }
    }
    v
}

/// Run every mode across `speeds` (steps 4-15). After a failed point a mode
/// restarts from its last converged root, prorated.
pub fn run(sys: &FlutterSystem, speeds: &[f64], solver: &mut dyn PointSolver) -> Sweep {
    let m = sys.m();
    let mut sweep = Sweep {
        curves: vec![ModeCurve::default(); m],
        failures: Vec::new(),
    };
    for (k, &u) in speeds.iter().enumerate() {
        for mode in 0..m {
            let curve = &sweep.curves[mode];
            let (p1, p2) = match (curve.velocity.last(), curve.p.last()) {
                (Some(&u_prev), Some(&p_prev)) => prorated_guesses(p_prev, u_prev, u),
                _ => initial_guesses(sys, mode, u),
            };
            match solver.solve(sys, u, mode, p1, p2) {
                Ok(p) => {
                    let c = &mut sweep.curves[mode];
                    c.velocity.push(u);
                    c.p.push(p);
                    c.index.push(k);
                }
                Err(reason) => sweep.failures.push(Failure {
                    mode,
                    velocity: u,
                    reason,
                }),
            }
        }
    }
    sweep
}
