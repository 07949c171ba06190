//! The pK-F determinant iteration (Namini et al. 1992, steps 6-12, eq. 19).

use super::determinant::{flutter_determinant, Workspace};
use super::real_linear::{Jacobian, RootMemory};
use super::{PointFailure, PointSolver};
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// Root finder on the normalised flutter determinant F(p) of eq. 15, K = Im p
/// updated at every step (step 11: "the next K1 corresponds to the previous
/// Im(p2)").
///
/// The first step from the two starting values is the paper's secant (eq.
/// 19). F is not analytic in p (it depends on K = Im p), so the complex
/// secant alone converges only linearly, slowly where the aerodynamic terms
/// are large; the later steps use the real-linear model of
/// [`super::real_linear`], updated by Broyden's rule. Same equation, same
/// root and convergence test, fewer determinant evaluations. Should that
/// iteration fail, the point is solved again with the paper's secant alone.
#[derive(Debug, Clone)]
pub struct PkfSolver {
    ws: Workspace,
    /// Converged when |p_new − p_old| ≤ tol·|p_new|.
    pub tol: f64,
    pub max_iterations: usize,
    /// Determinant evaluations so far (benchmarks count them: `cargo bench
    /// --bench flutter -- --counts`).
    pub evaluations: u64,
    /// The models at each mode's last roots: from them (extrapolated in U)
    /// the second starting point is a Newton step from the first, one
    /// determinant evaluation cheaper than the paper's p2 = 1.01·p1 and much
    /// closer to the root.
    memory: Vec<RootMemory>,
}

/// Steps of the Broyden iteration before the point is solved again by the
/// secant. Near the root it needs 1-4; (b) of BENCHMARKS.md never more than 10.
const BROYDEN_ITERATIONS: usize = 12;

impl PkfSolver {
    pub fn new(m: usize) -> Self {
        PkfSolver {
            ws: Workspace::new(m),
            tol: 1e-12,
            max_iterations: 200,
            evaluations: 0,
            memory: vec![RootMemory::default(); m],
        }
    }

    fn determinant(&mut self, sys: &FlutterSystem, u: f64, p: Complex64) -> Complex64 {
        self.evaluations += 1;
        flutter_determinant(sys, u, p, &mut self.ws)
    }

    /// One point solve: `broyden` false is the paper's secant throughout.
    fn iterate(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        (p1, p2): (Complex64, Complex64),
        broyden: bool,
    ) -> Result<Complex64, PointFailure> {
        // squared moduli are compared: no hypot in the inner loop
        let tol2 = self.tol * self.tol;
        let (mut p1, mut p2) = (p1, p2);
        let mut f1 = self.determinant(sys, u, p1);
        let mut jac = None;
        let expected = self.memory[mode].expected_at(u).filter(|_| broyden);
        if let Some(stored) = expected {
            if let Some(step) = stored.newton_step(f1) {
                let p = p1 + step;
                // (not remembered: the model is an extrapolation, and models
                // extrapolated from extrapolations drift)
                if step.norm_sqr() <= tol2 * p.norm_sqr() && p.im > 0.0 {
                    return Ok(p);
                }
                // a Newton step of more than 5 % is not trusted: the model
                // belongs to a root farther away
                if p.im > 0.0 && step.norm_sqr() < 0.0025 * p1.norm_sqr() {
                    p2 = p;
                    jac = Some(stored);
                }
            }
        }
        let mut f2 = self.determinant(sys, u, p2);
        // Broyden's iteration is fast near the root but can wander from far
        // away: after a few steps the paper's secant takes over (solve)
        let limit = if broyden {
            BROYDEN_ITERATIONS.min(self.max_iterations)
        } else {
            self.max_iterations
        };
        for it in 0..limit {
            let (dp, df) = (p2 - p1, f2 - f1);
            // |df| == 0 exactly when both parts are ±0 (no hypot needed)
            if (df.re == 0.0 && df.im == 0.0) || !df.is_finite() {
                return if dp.norm() <= 1e3 * self.tol * p2.norm() {
                    Ok(p2)
                } else {
                    Err(PointFailure::NoConvergence { iterations: it })
                };
            }
            let model = match jac.as_mut() {
                Some(j) if broyden => {
                    j.update(dp, df);
                    *j
                }
                // eq. 19: the secant through (p1, F1) and (p2, F2)
                _ => *jac.insert(Jacobian::secant(dp, df)),
            };
            let Some(step) = model.newton_step(f2) else {
                return Err(PointFailure::NoConvergence { iterations: it });
            };
            let p3 = p2 + step;
            if p3.im <= 0.0 {
                return Err(PointFailure::FrequencyCollapsed);
            }
            // converged: the step estimates the error of p2 and p3 is better
            // still, so F(p3) need not be evaluated
            if step.norm_sqr() <= tol2 * p3.norm_sqr() {
                self.memory[mode].remember(u, p3, model);
                return Ok(p3);
            }
            p1 = p2;
            f1 = f2;
            p2 = p3;
            f2 = self.determinant(sys, u, p2);
            if f2.re == 0.0 && f2.im == 0.0 {
                return Ok(p2);
            }
        }
        Err(PointFailure::NoConvergence { iterations: limit })
    }
}

impl PointSolver for PkfSolver {
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        if self.memory.len() <= mode {
            self.memory.resize(mode + 1, RootMemory::default());
        }
        self.iterate(sys, u, mode, (p1, p2), true).or_else(|_| {
            self.memory[mode].forget();
            self.iterate(sys, u, mode, (p1, p2), false)
        })
    }

    fn keep(&mut self, mode: usize, u: f64, p: Complex64) {
        if let Some(m) = self.memory.get_mut(mode) {
            m.keep(u, p);
        }
    }
}
