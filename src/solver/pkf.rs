//! The pK-F determinant iteration (Namini et al. 1992, steps 6-12, eq. 19).

use super::determinant::{flutter_determinant, Workspace};
use super::real_linear::{Jacobian, RootMemory};
use super::{PointFailure, PointSolver};
use crate::aero::FlutterSystem;
use num_complex::Complex64;
use std::any::Any;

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
    /// Converged when |p_new − p_old| ≤ tol·|p_new|, or when the error
    /// estimate of `error_within` is within tol. A test on the step, not a
    /// bound on the error. The flutter point's refinement
    /// ([`PointSolver::solve_precise`]) and the paper's secant alone (the
    /// fallback) hold every step to it; a curve point's steps are tested
    /// against [`Self::curve_tol`] instead, its error estimate against tol.
    pub tol: f64,
    /// The step test of a curve point: |p_new − p_old| ≤ curve_tol·|p_new|
    /// (the first Newton step, from the model remembered at the mode's last
    /// roots, included: a point that starts that close takes one
    /// evaluation). 1e-10: on benchmarks (a)-(d), every accepted root
    /// re-solved to 1e-15 lies within 1.6e-10·|p| of the root, for 0.8-11.8 %
    /// fewer evaluations than tol = 1e-12 for every step
    /// (docs/benchmarks/2026-12-18.md, "One core: one evaluation for a smooth
    /// point"). At 1e-12 the first step is rarely small enough: the
    /// extrapolated starting value is itself 1e-12-1e-10 off on smooth curves
    /// (the cubic's truncation error and the roots' own round-off), so F was
    /// evaluated once more only to confirm it.
    pub curve_tol: f64,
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

/// Broyden steps before the point is solved again by the secant alone. Near
/// the root one to four are needed.
const BROYDEN_ITERATIONS: usize = 12;

/// Relative step below which the Broyden update replaces the secant.
const BROYDEN_FROM: f64 = 1e-3;

/// Steps that shrink by ρ = |step|/|previous step| converge linearly (the
/// Broyden model's error sets ρ): the error of p + step is then about
/// ρ/(1 − ρ)·|step|. Accepted when ρ ≤ 0.1 and [`ERROR_MARGIN`] times that
/// estimate is within the tolerance: the tolerance bounds the estimated
/// error instead of the step, one evaluation fewer for the slow points.
/// Squared quantities: `s2` = |step|², `prev2` = |previous step|² (0: none),
/// `tol2p2` = (tol·|p|)².
fn error_within(s2: f64, prev2: f64, tol2p2: f64) -> bool {
    if prev2 <= 0.0 || s2 > 0.01 * prev2 {
        return false;
    }
    let rho = (s2 / prev2).sqrt();
    let e = ERROR_MARGIN * rho / (1.0 - rho);
    e * e * s2 <= tol2p2
}

/// Safety factor on the linear-convergence error estimate of
/// `error_within`. On benchmark (b) (traced against the next step, which
/// measures the true error of the accepted point), a factor of 1 accepted
/// points up to 2e-10 from the root, 10 up to 1.4e-11, for 11 % and 8 % fewer
/// determinant evaluations (docs/benchmarks/2026-12-18.md, "One core: fewer
/// determinant evaluations").
const ERROR_MARGIN: f64 = 10.0;

impl PkfSolver {
    pub fn new(m: usize) -> Self {
        PkfSolver {
            ws: Workspace::new(m),
            tol: 1e-12,
            curve_tol: 1e-10,
            max_iterations: 200,
            evaluations: 0,
            memory: vec![RootMemory::default(); m],
        }
    }

    fn determinant(&mut self, sys: &FlutterSystem, u: f64, p: Complex64) -> Complex64 {
        self.evaluations += 1;
        flutter_determinant(sys, u, p, &mut self.ws)
    }

    /// One point solve: `broyden` false is the paper's secant throughout
    /// (`tests/solver_steps.rs` compares the two).
    pub fn iterate(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        (p1, p2): (Complex64, Complex64),
        broyden: bool,
    ) -> Result<Complex64, PointFailure> {
        // squared moduli are compared: no hypot in the inner loop
        let tol2 = self.tol * self.tol;
        // the curve's step test (the paper's secant alone keeps tol's)
        let step2 = if broyden {
            self.curve_tol * self.curve_tol
        } else {
            tol2
        };
        let (mut p1, mut p2) = (p1, p2);
        let mut f1 = self.determinant(sys, u, p1);
        let mut jac = None;
        // |last Newton step|², 0 while p2 is a starting value
        let mut last_step2 = 0.0;
        let expected = self.memory[mode].expected_at(u).filter(|_| broyden);
        if let Some(stored) = expected {
            if let Some(step) = stored.newton_step(f1) {
                let p = p1 + step;
                // (not remembered: the model is an extrapolation, and models
                // extrapolated from extrapolations drift)
                if step.norm_sqr() <= step2 * p.norm_sqr() && p.im > 0.0 {
                    return Ok(p);
                }
                // a Newton step of more than 5 % is not trusted: the model
                // belongs to a root farther away
                if p.im > 0.0 && step.norm_sqr() < 0.0025 * p1.norm_sqr() {
                    p2 = p;
                    jac = Some(stored);
                    last_step2 = step.norm_sqr();
                }
            }
        }
        let mut f2 = self.determinant(sys, u, p2);
        // Broyden's steps are fast near the root but can wander: after too
        // many of them the point is solved by the paper's secant alone (solve)
        let mut broyden_steps = 0;
        for it in 0..self.max_iterations {
            let (dp, df) = (p2 - p1, f2 - f1);
            // |df| == 0 exactly when both parts are ±0 (no hypot needed)
            if (df.re == 0.0 && df.im == 0.0) || !df.is_finite() {
                return if dp.norm() <= 1e3 * self.tol * p2.norm() {
                    Ok(p2)
                } else {
                    Err(PointFailure::NoConvergence { iterations: it })
                };
            }
            // far from the root (steps over 1e-3 |p|, e.g. from the guesses of
            // eqs. 22-23) the paper's secant is the more robust of the two
            let near = dp.norm_sqr() <= BROYDEN_FROM * BROYDEN_FROM * p2.norm_sqr();
            let model = match jac.as_mut() {
                Some(j) if broyden && near => {
                    broyden_steps += 1;
                    if broyden_steps > BROYDEN_ITERATIONS {
                        return Err(PointFailure::NoConvergence { iterations: it });
                    }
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
            let (s2, p32) = (step.norm_sqr(), p3.norm_sqr());
            // (the estimate only on the Broyden iteration: the paper's secant
            // alone, the fallback, keeps the plain test)
            // A small step bounds the error only while the steps shrink: where
            // two roots nearly coincide Broyden's iteration can stall with
            // steps below the test and the point still far off (benchmark (c),
            // mode T2 beside V4: 6e-8·|p| off; tests/accepted_roots.rs), so
            // there the step test also asks for a step at most half the one
            // before. (A stalled iteration ends after BROYDEN_ITERATIONS and
            // the point is solved by the paper's secant, which keeps its test.)
            let shrinking = !broyden || last_step2 == 0.0 || s2 <= 0.25 * last_step2;
            if (s2 <= step2 * p32 && shrinking)
                || (broyden && error_within(s2, last_step2, tol2 * p32))
            {
                self.memory[mode].remember(u, p3, model);
                return Ok(p3);
            }
            last_step2 = s2;
            p1 = p2;
            f1 = f2;
            p2 = p3;
            f2 = self.determinant(sys, u, p2);
            if f2.re == 0.0 && f2.im == 0.0 {
                return Ok(p2);
            }
        }
        Err(PointFailure::NoConvergence {
            iterations: self.max_iterations,
        })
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

    /// [`Self::solve`] with every step held to [`Self::tol`].
    fn solve_precise(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        let curve = std::mem::replace(&mut self.curve_tol, self.tol);
        let root = self.solve(sys, u, mode, p1, p2);
        self.curve_tol = curve;
        root
    }

    /// From the LU of the last evaluation, within the step tolerance of the
    /// root ([`Workspace::null_vector`]).
    fn root_vector(
        &mut self,
        sys: &FlutterSystem,
        _mode: usize,
        out: &mut Vec<Complex64>,
    ) -> Option<f64> {
        self.ws.null_vector(sys.m(), out)
    }

    fn keep(&mut self, mode: usize, u: f64, p: Complex64) {
        if let Some(m) = self.memory.get_mut(mode) {
            m.keep(u, p);
        }
    }

    /// The memory is per mode and the workspace scratch: a mode's roots
    /// depend only on the calls for it, so forks give the same roots.
    fn fork(&self) -> Option<Box<dyn PointSolver + Send>> {
        Some(Box::new(PkfSolver {
            evaluations: 0,
            ..self.clone()
        }))
    }

    /// The mode's memory, with the evaluations the fork has counted since
    /// the last take (so that the solver forked from counts them all).
    fn take_mode(&mut self, mode: usize) -> Option<Box<dyn Any + Send>> {
        let memory = self.memory.get(mode).copied().unwrap_or_default();
        Some(Box::new((memory, std::mem::take(&mut self.evaluations))))
    }

    fn put_mode(&mut self, mode: usize, state: Box<dyn Any + Send>) {
        if let Ok(state) = state.downcast::<(RootMemory, u64)>() {
            let (memory, evaluations) = *state;
            if self.memory.len() <= mode {
                self.memory.resize(mode + 1, RootMemory::default());
            }
            self.memory[mode] = memory;
            self.evaluations += evaluations;
        }
    }
}
