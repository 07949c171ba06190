//! The sweep's steps at one speed (Namini et al. 1992, steps 4-15): every
//! mode at one speed, the first roots shared out between modes, and one mode
//! across the speeds on its own (for the threads, `threads.rs`).

use super::curves::{Failure, ModeCurve, Sweep};
use super::guesses::{alternative_guesses, starting_values};
use crate::aero::FlutterSystem;
use crate::solver::{PointFailure, PointSolver};
use num_complex::Complex64;

/// The speeds stepped for all modes together until every mode holds a root
/// (usually the first speed alone); the index of the next speed.
pub(super) fn first_roots(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
    sweep: &mut Sweep,
) -> usize {
    let mut k = 0;
    while k < speeds.len() && sweep.curves.iter().any(|c| c.p.is_empty()) {
        step_all(sys, speeds, k, solver, sweep);
        k += 1;
    }
    k
}

/// One speed (index `k`) for every mode, the first roots shared out.
pub(super) fn step_all(
    sys: &FlutterSystem,
    speeds: &[f64],
    k: usize,
    solver: &mut dyn PointSolver,
    sweep: &mut Sweep,
) {
    let (m, u) = (sys.m(), speeds[k]);
    let mut results = Vec::with_capacity(m);
    let mut starts = Vec::with_capacity(m);
    for mode in 0..m {
        let (p1, p2) = starting_values(sys, &sweep.curves[mode], mode, k, u);
        starts.push((p1, p2));
        results.push(solver.solve(sys, u, mode, p1, p2));
    }
    separate_first_roots(sys, u, solver, &sweep.curves, &starts, &mut results);
    for (mode, result) in results.into_iter().enumerate() {
        record(
            solver,
            mode,
            k,
            u,
            result,
            &mut sweep.curves[mode],
            &mut sweep.failures,
        );
    }
}

/// The outcome of one point: on the mode's curve, or a failure.
fn record(
    solver: &mut dyn PointSolver,
    mode: usize,
    k: usize,
    u: f64,
    result: Result<Complex64, PointFailure>,
    c: &mut ModeCurve,
    failures: &mut Vec<Failure>,
) {
    match result {
        Ok(p) => {
            solver.keep(mode, u, p);
            c.velocity.push(u);
            c.p.push(p);
            c.index.push(k);
        }
        Err(reason) => failures.push(Failure {
            mode,
            velocity: u,
            reason,
        }),
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// One mode (which holds a root) across the speeds from index `from` on.
pub(super) fn run_mode(
    sys: &FlutterSystem,
    speeds: &[f64],
    from: usize,
    mode: usize,
    solver: &mut dyn PointSolver,
    c: &mut ModeCurve,
    failures: &mut Vec<Failure>,
) {
    for (k, &u) in speeds.iter().enumerate().skip(from) {
        let (p1, p2) = starting_values(sys, c, mode, k, u);
        let result = solver.solve(sys, u, mode, p1, p2);
        record(solver, mode, k, u, result, c, failures);
    }
}

/// Two modes with (nearly) equal natural frequencies start from the same
/// guesses (eqs. 22-23) and may land on the same root. Among modes at their
/// first point, the one whose natural frequency is nearer the root's keeps it
/// (a mode already on its curve always does), so that the outcome does not
/// depend on the order of the modes; the others look for another root from
/// [`alternative_guesses`], and keep the shared one if there is none.
fn separate_first_roots(
    sys: &FlutterSystem,
    u: f64,
    solver: &mut dyn PointSolver,
    curves: &[ModeCurve],
    starts: &[(Complex64, Complex64)],
    results: &mut [Result<Complex64, PointFailure>],
) {
    let m = results.len();
    let same = |a: Complex64, b: Complex64| (a - b).norm() <= 1e-6 * a.norm();
    for mode in 0..m {
        if !curves[mode].p.is_empty() {
            continue;
        }
        let Ok(p) = results[mode] else { continue };
        let w = p.im * u / sys.b;
        let dist = |i: usize| (w - sys.modes[i].omega()).abs();
        let loses = (0..m).any(|j| {
            j != mode
                && matches!(results[j], Ok(q) if same(p, q))
                && (!curves[j].p.is_empty()
                    || dist(j) < dist(mode)
                    || (dist(j) == dist(mode) && j < mode))
        });
        if !loses {
            continue;
        }
        let mut found = None;
        for (g1, g2) in alternative_guesses(sys, mode, u) {
            if let Ok(q) = solver.solve(sys, u, mode, g1, g2) {
                let taken = (0..m).any(|j| j != mode && matches!(results[j], Ok(x) if same(q, x)));
                if !taken {
                    found = Some(q);
                    break;
                }
            }
        }
        match found {
            Some(q) => results[mode] = Ok(q),
            None => {
                // solve again from the usual start so that a solver with a
                // memory (the eigen solver's shapes) keeps that root's
                let (p1, p2) = starts[mode];
                results[mode] = solver.solve(sys, u, mode, p1, p2);
            }
        }
    }
}
