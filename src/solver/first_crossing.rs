//! The Monte Carlo fast path (docs/case-format.md, "Uncertainty"): the
//! flutter speed of a system from a sweep that stops at the first flutter
//! crossing and keeps no curves.
//!
//! It calls the analysis's own building blocks: [`sweep::run`] (steps 3-15 of
//! Namini et al. 1992) with the point solver wrapped in [`StopAtCrossing`],
//! then [`flutter::locate`] (eq. 18b, refined to
//! [`flutter::SPEED_TOLERANCE`]). The wrapper watches the roots the sweep
//! keeps; once the outcome can no longer change it makes every further
//! point solve fail at once, so the rest of the sweep costs next to nothing.
//! The sweep is causal (a point depends only on the points before it, and
//! a solver's memory only on the roots kept before it), so the curves up to
//! the stop are bit for bit those of the full sweep, and `locate` on them
//! finds the same bracket as on the full sweep. Only the refinement may end
//! differently within its tolerance, as the solver's memory of later roots
//! is not there.
//!
//! When to stop, checked before each new speed: some mode already unstable
//! at its first converged point (the analysis reports flutter below the
//! range whatever follows), or every mode has a converged point and some
//! mode has crossed (δ < 0 then δ ≥ 0 at consecutive converged points) while
//! every mode that has not crossed has converged at a speed at or above the
//! lowest crossing's upper end (a later crossing of such a mode would start
//! above the refined flutter speed, which `locate` skips).

use super::flutter::{self, delta, Onset};
use super::sweep;
use super::{PointFailure, PointSolver};
use crate::aero::FlutterSystem;
use num_complex::Complex64;

/// What the sweep says about one system, without the curves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FirstCrossing {
    /// Flutter at this speed in m/s (refined).
    Flutter(f64),
    /// No mode crosses in the range.
    Stable,
    /// Some mode is already unstable at its first converged point: flutter
    /// lies below the range.
    BelowRange,
}

/// The flutter outcome of `sys` over `speeds` by the fast path.
pub fn first_crossing(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
) -> FirstCrossing {
    let mut watch = StopAtCrossing::new(solver, sys.m());
    let sw = sweep::run(sys, speeds, &mut watch);
    match flutter::locate(sys, &sw, solver) {
        Onset::Flutter(fp) => FirstCrossing::Flutter(fp.velocity),
        Onset::Stable => FirstCrossing::Stable,
        Onset::UnstableAtStart { .. } => FirstCrossing::BelowRange,
    }
}

/// Per mode, what the kept roots say so far.
#[derive(Debug, Clone, Copy, Default)]
struct Track {
    /// δ at the first and the last kept root; speed of the last.
    first: Option<f64>,
    last: Option<(f64, f64)>,
    /// Upper end (speed) of the mode's first crossing, once it crossed.
    crossed_at: Option<f64>,
}

/// A point solver that passes every solve to `inner` until the outcome is
/// settled, then fails every solve without computing.
pub struct StopAtCrossing<'a> {
    inner: &'a mut dyn PointSolver,
    modes: Vec<Track>,
    /// The speed of the last solve (a new speed means the sweep finished
    /// the previous one: every root of it has been kept).
    speed: f64,
    stopped: bool,
}

impl<'a> StopAtCrossing<'a> {
    pub fn new(inner: &'a mut dyn PointSolver, m: usize) -> Self {
        StopAtCrossing {
            inner,
            modes: vec![Track::default(); m],
            speed: f64::NEG_INFINITY,
            stopped: false,
        }
    }

    /// `solve` by the inner solver, or no root once the sweep has stopped
    /// (checked once per speed).
    fn unless_stopped(
        &mut self,
        u: f64,
        solve: impl FnOnce(&mut dyn PointSolver) -> Result<Complex64, PointFailure>,
    ) -> Result<Complex64, PointFailure> {
        if u != self.speed {
            self.speed = u;
            self.stopped = self.stopped || self.settled();
        }
        if self.stopped {
            return Err(PointFailure::NoConvergence { iterations: 0 });
        }
        solve(&mut *self.inner)
    }

    /// Whether the roots kept so far settle the outcome.
    fn settled(&self) -> bool {
        if self.modes.iter().any(|t| t.first.is_some_and(|d| d >= 0.0)) {
            return true;
        }
        let Some(lowest) = self
            .modes
            .iter()
            .filter_map(|t| t.crossed_at)
            .min_by(f64::total_cmp)
        else {
            return false;
        };
        self.modes
            .iter()
            .all(|t| t.crossed_at.is_some() || t.last.is_some_and(|(_, u)| u >= lowest))
    }
}

impl PointSolver for StopAtCrossing<'_> {
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        self.unless_stopped(u, |inner| inner.solve(sys, u, mode, p1, p2))
    }

    fn solve_precise(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        self.unless_stopped(u, |inner| inner.solve_precise(sys, u, mode, p1, p2))
    }

    fn keep(&mut self, mode: usize, u: f64, p: Complex64) {
        self.inner.keep(mode, u, p);
        let d = delta(p);
        let t = &mut self.modes[mode];
        if t.first.is_none() {
            t.first = Some(d);
        } else if t.crossed_at.is_none() && t.first.is_some_and(|d0| d0 < 0.0) {
            if let Some((d_prev, _)) = t.last {
                if d_prev < 0.0 && d >= 0.0 {
                    t.crossed_at = Some(u);
                }
            }
        }
        t.last = Some((d, u));
    }
}
