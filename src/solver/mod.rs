//! Solvers of the flutter equation (Namini et al. 1992, eq. 15).
//!
//! - [`pkf`]: the paper's determinant iteration (steps 1-15, eqs. 19-23).
//! - [`eigen`]: a second solver, the quadratic eigenproblem in p at fixed K
//!   with a per-mode iteration on K; modes tracked by continuity and shape.
//! - `oracle`: an exact, slow reference for tests (docs/method.md §7), built
//!   only with the `oracle` feature (tests and benches turn it on).
//!
//! [`sweep`] steps the wind speed and [`flutter`] locates and refines the
//! crossing δ = 0.

pub mod determinant;
pub mod eigen;
pub mod first_crossing;
pub mod flutter;
pub mod make;
#[cfg(feature = "oracle")]
pub mod oracle;
pub mod pkf;
pub mod qep;
pub mod real_linear;
pub mod sweep;

use std::any::Any;

use num_complex::Complex64;

use crate::aero::FlutterSystem;

/// Why one mode at one wind speed has no converged root.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PointFailure {
    /// The iteration did not settle within its iteration limit.
    NoConvergence { iterations: usize },
    /// The response frequency fell to zero (Im p ≤ 0): typically static
    /// divergence, or a mode pushed to zero stiffness by the wind.
    FrequencyCollapsed,
}

/// A solver for one mode at one wind speed.
pub trait PointSolver {
    /// Find the root p = K(δ + i) of the flutter determinant for `mode` at
    /// speed `u` (m/s), starting from two guesses (eqs. 20-23).
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure>;

    /// [`Self::solve`] to the solver's full precision, for the flutter
    /// point's refinement ([`flutter::refine`]): a solver that accepts the
    /// curves' points to a looser test (the pK-F solver's
    /// [`pkf::PkfSolver::curve_tol`]) holds these to its tightest. The
    /// same as `solve` by default.
    fn solve_precise(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        self.solve(sys, u, mode, p1, p2)
    }

    /// The eigenvector (modal coordinates, any scale) of the root that the
    /// last [`Self::solve`] for `mode` gave, written into `out`, where the
    /// solver has it at no cost (the pK-F solver from its last LU, the eigen
    /// solver from its eigenpair), with an estimate of its relative
    /// residual; `None` (the default) otherwise. The sweep follows each
    /// mode by it (`sweep/follow.rs`).
    fn root_vector(
        &mut self,
        _sys: &FlutterSystem,
        _mode: usize,
        _out: &mut Vec<Complex64>,
    ) -> Option<f64> {
        None
    }
    /// The sweep kept root `p` for `mode` at speed `u` (after the first
    /// points were shared out between modes): a solver that remembers roots
    /// keeps only those on the mode's curve. Nothing to do by default.
    fn keep(&mut self, _mode: usize, _u: f64, _p: Complex64) {}

    /// A copy of this solver for another thread, or `None` (the default):
    /// the sweep then runs on one thread. Only a solver whose root for a
    /// mode depends on nothing but the calls made for that mode (its memory
    /// kept per mode, its buffers scratch) may fork: the sweep then gives
    /// each thread whole modes and its results are those of one thread, bit
    /// for bit ([`sweep::run_threads`]).
    fn fork(&self) -> Option<Box<dyn PointSolver + Send>> {
        None
    }

    /// Move what a fork has learnt about `mode` out of it, to give it to the
    /// solver it was forked from ([`Self::put_mode`]).
    fn take_mode(&mut self, _mode: usize) -> Option<Box<dyn Any + Send>> {
        None
    }

    /// Take back the state of `mode` from a fork ([`Self::take_mode`]).
    fn put_mode(&mut self, _mode: usize, _state: Box<dyn Any + Send>) {}
}

/// Which solver a case asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The paper's secant iteration on the determinant.
    Pkf,
    /// Eigenvalues in p at fixed K, iterated on K.
    Eigen,
}

impl Method {
    /// The method named `name` in a case or the run options (`"pkf"`,
    /// `"eigen"`); `None` for any other name.
    pub fn parse(name: &str) -> Option<Method> {
        match name {
            "pkf" => Some(Method::Pkf),
            "eigen" => Some(Method::Eigen),
            _ => None,
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Method::Pkf => "pkf",
            Method::Eigen => "eigen",
        }
    }
}
