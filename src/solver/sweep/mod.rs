//! The wind-speed sweep (Namini et al. 1992, steps 3-15).
//!
//! - `curves`: what a sweep gives ([`ModeCurve`], [`Failure`], [`Sweep`]);
//! - `guesses`: the starting values (eqs. 20-23), with `pieces` (where a
//!   mode's curve crosses a knot of the derivative tables) and
//!   `across_knot` (the starting values just past one) and `polynomial`
//!   (Lagrange's form, which both extrapolate with);
//! - `step`: every mode at one speed and one mode across the speeds;
//! - `identity`: each mode's own root at its first point, by eigenvector;
//! - `follow`: each mode from speed to speed by its eigenvector (MAC);
//! - `threads`: the modes and independent tasks on several threads (not on
//!   wasm32), with `cpu_time` for its report.
//!
//! This file holds the entry points, which choose between one thread and
//! several.

mod across_knot;
#[cfg(not(target_arch = "wasm32"))]
mod cpu_time;
mod curves;
mod follow;
mod guesses;
pub mod identity;
mod pieces;
mod polynomial;
mod step;
#[cfg(not(target_arch = "wasm32"))]
mod threads;

pub use curves::{Failure, ModeCurve, Sweep};
pub use follow::mac;
pub use guesses::{extrapolated_guesses, initial_guesses, prorated_guesses};

use super::PointSolver;
use crate::aero::FlutterSystem;
use step::{first_roots, step_all};
#[cfg(not(target_arch = "wasm32"))]
use threads::on_threads;

/// Speeds from `u_min` to `u_max` by `u_step`, the last one being `u_max`
/// when the step does not divide the range.
pub fn speeds(u_min: f64, u_max: f64, u_step: f64) -> Vec<f64> {
    let n = ((u_max - u_min) / u_step + 1e-9).floor() as usize;
    let mut v: Vec<f64> = (0..=n).map(|i| u_min + i as f64 * u_step).collect();
    if let Some(&last) = v.last() {
        if u_max - last > 1e-9 * u_max.abs().max(1.0) {
            v.push(u_max);
        }
    }
    v
}

/// Run every mode across `speeds` (steps 4-15) on one thread. After a
/// failed point a mode restarts from its last converged root, prorated.
pub fn run(sys: &FlutterSystem, speeds: &[f64], solver: &mut dyn PointSolver) -> Sweep {
    run_threads(sys, speeds, solver, 1)
}

/// [`run`] on up to `threads` threads, with the same result bit for bit
/// ([`run_threads_beside`] with no other work).
pub fn run_threads(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
    threads: usize,
) -> Sweep {
    run_threads_beside(sys, speeds, solver, threads, 0, &|_| ()).0
}

/// [`run`] on up to `threads` threads, with the same result bit for bit,
/// and beside it `tasks` independent pieces of work: `task(0)`, …,
/// `task(tasks - 1)` (in the analysis, Scanlan's criterion per mode), their
/// results in that order.
///
/// The modes are independent of one another once each holds a root: the
/// starting values of a mode come from its own curve (eqs. 20-23) and a
/// solver that forks ([`PointSolver::fork`]) keeps its memory per mode.
/// Only the first roots are shared out between modes, by eigenvector
/// ([`identity`]). So the speeds are stepped for all modes together until every mode holds
/// a root (usually the first speed alone); then each thread takes whole
/// modes, one after the other, and runs each across the remaining speeds
/// with its own fork of the solver; once every mode is taken the threads
/// take the tasks, one by one (small pieces last, so that the threads end
/// together). The modes' states go back to `solver` and the failures are
/// listed in the one-thread order (speed, then mode). A solver that does not
/// fork runs speed by speed on the calling thread while the other threads
/// take the tasks. `threads` ≤ 1 and wasm32 (no threads) run everything on
/// the calling thread, the tasks after the sweep.
pub fn run_threads_beside<T: Send>(
    sys: &FlutterSystem,
    speeds: &[f64],
    solver: &mut dyn PointSolver,
    threads: usize,
    tasks: usize,
    task: &(dyn Fn(usize) -> T + Sync),
) -> (Sweep, Vec<T>) {
    let m = sys.m();
    let mut sweep = Sweep {
        curves: vec![ModeCurve::default(); m],
        failures: Vec::new(),
    };
    #[cfg(not(target_arch = "wasm32"))]
    {
        let workers = threads.min(m + tasks);
        if workers > 1 {
            let done = on_threads(sys, speeds, solver, workers, tasks, task, &mut sweep);
            return (sweep, done);
        }
    }
    #[cfg(target_arch = "wasm32")]
    let _ = threads; // no threads in wasm32-unknown-unknown
    let mut follower = follow::Follower::default();
    let from = first_roots(sys, speeds, solver, &mut sweep, &mut follower);
    for k in from..speeds.len() {
        step_all(sys, speeds, k, solver, &mut sweep, &mut follower);
    }
    (sweep, (0..tasks).map(task).collect())
}
