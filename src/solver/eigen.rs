//! Placeholder, replaced by the eigen-solver work.
use super::{PointFailure, PointSolver};
use crate::aero::FlutterSystem;
use num_complex::Complex64;

pub struct EigenSolver;
impl EigenSolver {
    pub fn new(_m: usize) -> Self {
        EigenSolver
    }
}
impl PointSolver for EigenSolver {
    fn solve(
        &mut self,
        _: &FlutterSystem,
        _: f64,
        _: usize,
        _: Complex64,
        _: Complex64,
    ) -> Result<Complex64, PointFailure> {
        Err(PointFailure::NoConvergence { iterations: 0 })
    }
}
