//! The pK-F determinant iteration (Namini et al. 1992, steps 6-12, eq. 19).

use super::determinant::{flutter_determinant, Workspace};
use super::{PointFailure, PointSolver};
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// Secant iteration on the normalised flutter determinant, K = Im p updated at
/// every step (step 11: "the next K1 corresponds to the previous Im(p2)").
#[derive(Debug, Clone)]
pub struct PkfSolver {
    ws: Workspace,
    /// Converged when |p_new − p_old| ≤ tol·|p_new|.
    pub tol: f64,
    pub max_iterations: usize,
    /// dF/dp (secant slope) at each mode's last converged root: from it the
    /// second starting point is a Newton step from the first, one determinant
    /// evaluation cheaper than the paper's p2 = 1.01·p1 and closer to the root.
    slopes: Vec<Option<Complex64>>,
}

impl PkfSolver {
    pub fn new(m: usize) -> Self {
        PkfSolver {
            ws: Workspace::new(m),
            tol: 1e-12,
            max_iterations: 200,
            slopes: vec![None; m],
        }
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
        // squared moduli are compared: no hypot in the inner loop
        let tol2 = self.tol * self.tol;
        let (mut p1, mut p2) = (p1, p2);
        let mut f1 = flutter_determinant(sys, u, p1, &mut self.ws);
        if self.slopes.len() <= mode {
            self.slopes.resize(mode + 1, None);
        }
        if let Some(slope) = self.slopes[mode] {
            let step = f1 / slope;
            if step.norm_sqr() <= tol2 * p1.norm_sqr() {
                return Ok(p1);
            }
            let newton = p1 - step;
            if newton.is_finite() && newton.im > 0.0 && step.norm_sqr() < 0.0025 * p1.norm_sqr() {
                p2 = newton;
            }
        }
        let mut f2 = flutter_determinant(sys, u, p2, &mut self.ws);
        for it in 0..self.max_iterations {
            let den = f2 - f1;
            // |den| == 0 exactly when both parts are ±0 (no hypot needed)
            if (den.re == 0.0 && den.im == 0.0) || !den.is_finite() {
                return if (p2 - p1).norm() <= 1e3 * self.tol * p2.norm() {
                    Ok(p2)
                } else {
                    Err(PointFailure::NoConvergence { iterations: it })
                };
            }
            // eq. 19: linear root predictor through (p1, F1) and (p2, F2)
            let p3 = (p1 * f2 - p2 * f1) / den;
            if !p3.is_finite() {
                return Err(PointFailure::NoConvergence { iterations: it });
            }
            if p3.im <= 0.0 {
                return Err(PointFailure::FrequencyCollapsed);
            }
            // converged: the secant step estimates the error of p2 and p3 is
            // better still, so F(p3) need not be evaluated
            if (p3 - p2).norm_sqr() <= tol2 * p3.norm_sqr() {
                self.slopes[mode] = Some(den / (p2 - p1));
                return Ok(p3);
            }
            p1 = p2;
            f1 = f2;
            p2 = p3;
            f2 = flutter_determinant(sys, u, p2, &mut self.ws);
            if (p2 - p1).norm_sqr() <= tol2 * p2.norm_sqr() || (f2.re == 0.0 && f2.im == 0.0) {
                self.slopes[mode] = None;
                return Ok(p2);
            }
        }
        Err(PointFailure::NoConvergence {
            iterations: self.max_iterations,
        })
    }
}
