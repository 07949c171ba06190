//! What a sweep gives (Namini et al. 1992, steps 4-15): each mode's
//! converged roots p = K(δ + i) along the speeds, and the points where a
//! mode did not converge.

use crate::solver::PointFailure;
use num_complex::Complex64;

/// Converged roots of one mode along the sweep (failed points are left out).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModeCurve {
    /// Wind speeds in m/s.
    pub velocity: Vec<f64>,
    /// Roots p = K(δ + i) at those speeds.
    pub p: Vec<Complex64>,
    /// Index into the speed list of each converged point, ascending.
    pub index: Vec<usize>,
    /// The eigenvector (modal coordinates, any scale) of the root at the
    /// last converged point, by which the mode is followed to the next
    /// speed (`follow.rs`); empty before the first point.
    pub vector: Vec<Complex64>,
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
