//! The sweep's steps at one speed (Namini et al. 1992, steps 4-15): every
//! mode at one speed, the first roots shared out between modes, and one mode
//! across the speeds on its own (for the threads, `threads.rs`).

use super::curves::{Failure, ModeCurve, Sweep};
use super::follow::Follower;
use super::guesses::starting_values;
use super::identity::own_first_roots;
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
    follower: &mut Follower,
) -> usize {
    let mut k = 0;
    while k < speeds.len() && sweep.curves.iter().any(|c| c.p.is_empty()) {
        step_all(sys, speeds, k, solver, sweep, follower);
        k += 1;
    }
    k
}

/// One speed (index `k`) for every mode, each mode at its first point
/// given its own root ([`own_first_roots`]) and after it followed by its
/// eigenvector ([`Follower::point`]; docs/method.md §4 step 8).
pub(super) fn step_all(
    sys: &FlutterSystem,
    speeds: &[f64],
    k: usize,
    solver: &mut dyn PointSolver,
    sweep: &mut Sweep,
    follower: &mut Follower,
) {
    let (m, u) = (sys.m(), speeds[k]);
    if sweep.curves.iter().all(|c| !c.p.is_empty()) {
        // every mode holds a root: each on its own, as `run_mode` does
        for (mode, c) in sweep.curves.iter_mut().enumerate() {
            step_one(
                sys,
                speeds,
                k,
                mode,
                solver,
                c,
                &mut sweep.failures,
                follower,
            );
        }
        return;
    }
    let mut results = Vec::with_capacity(m);
    let mut vectors = Vec::with_capacity(m);
    for mode in 0..m {
        let (p1, p2) = starting_values(sys, &sweep.curves[mode], mode, k, u);
        results.push(solver.solve(sys, u, mode, p1, p2));
        let mut x = Vec::new();
        let cheap = solver.root_vector(sys, mode, &mut x);
        vectors.push((x, cheap));
    }
    own_first_roots(sys, u, solver, &sweep.curves, &mut results);
    for (mode, (result, (x, cheap))) in results.into_iter().zip(vectors).enumerate() {
        follower.spare = x;
        let c = &mut sweep.curves[mode];
        let result = follower.point(sys, u, mode, solver, c, result, cheap);
        record(solver, mode, k, u, result, c, &mut sweep.failures);
    }
}

/// One mode at speed index `k`, solved, followed by its eigenvector
/// ([`Follower::point`]) and recorded.
#[allow(clippy::too_many_arguments)]
fn step_one(
    sys: &FlutterSystem,
    speeds: &[f64],
    k: usize,
    mode: usize,
    solver: &mut dyn PointSolver,
    c: &mut ModeCurve,
    failures: &mut Vec<Failure>,
    follower: &mut Follower,
) {
    let u = speeds[k];
    let (p1, p2) = starting_values(sys, c, mode, k, u);
    let result = solver.solve(sys, u, mode, p1, p2);
    let cheap = solver.root_vector(sys, mode, &mut follower.spare);
    let result = follower.point(sys, u, mode, solver, c, result, cheap);
    record(solver, mode, k, u, result, c, failures);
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
    let mut follower = Follower::default();
    for k in from..speeds.len() {
        step_one(sys, speeds, k, mode, solver, c, failures, &mut follower);
    }
}
