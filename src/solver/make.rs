//! Making the point solver a case asks for. Here rather than beside
//! [`Method`], so that the module's root, which the solvers build on
//! ([`PointSolver`]), imports none of them.

use super::eigen::EigenSolver;
use super::pkf::PkfSolver;
use super::{Method, PointSolver};

impl Method {
    /// A fresh solver of this kind for a system with `m` modes.
    pub fn solver(self, m: usize) -> Box<dyn PointSolver> {
        match self {
            Method::Pkf => Box::new(PkfSolver::new(m)),
            Method::Eigen => Box::new(EigenSolver::new(m)),
        }
    }
}
