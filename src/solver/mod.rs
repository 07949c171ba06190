//! Solvers of the flutter equation (Namini et al. 1992, eq. 15).
//!
//! - [`pkf`]: the paper's determinant iteration (steps 1-15, eqs. 19-23).
//! - [`eigen`]: a second solver, the quadratic eigenproblem in p at fixed K
//!   with a per-mode iteration on K; modes tracked by continuity and shape.
//! - [`oracle`]: an exact, slow reference for tests (method-notes §7).
//!
//! [`sweep`] steps the wind speed and [`flutter`] locates and refines the
//! crossing δ = 0.

pub mod determinant;
pub mod eigen;
pub mod first_crossing;
pub mod flutter;
pub mod oracle;
pub mod pkf;
pub mod qep;
pub mod real_linear;
pub mod sweep;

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

    /// The sweep kept root `p` for `mode` at speed `u` (after the first
    /// points were shared out between modes): a solver that remembers roots
    /// keeps only those on the mode's curve. Nothing to do by default.
    fn keep(&mut self, _mode: usize, _u: f64, _p: Complex64) {}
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
    pub fn as_str(self) -> &'static str {
        match self {
            Method::Pkf => "pkf",
            Method::Eigen => "eigen",
        }
    }

    /// A fresh solver of this kind for a system with `m` modes.
    pub fn solver(self, m: usize) -> Box<dyn PointSolver> {
        match self {
            Method::Pkf => Box::new(pkf::PkfSolver::new(m)),
            Method::Eigen => Box::new(eigen::EigenSolver::new(m)),
        }
    }
}
