//! Solving one structure: the generalized system (eq. 9), the sweep of the
//! wind speed with the case's point solver, the flutter point and each
//! mode's onset refined (eq. 18b), and Scanlan's criterion per mode. No
//! words here: [`super::warnings`] says what the solution means, and
//! [`super::assemble`] writes it into the result.

use crate::aero::FlutterSystem;
use crate::case::{Case, Structure};
use crate::criterion::scanlan::{self, Outcome};
use crate::solver::flutter::{self, Crossing, Onset};
use crate::solver::sweep::{self, Sweep};
use crate::solver::{Method, PointSolver};

/// Makes the point solver of a structure: `(method, number of modes)`.
pub type MakeSolver = dyn Fn(Method, usize) -> Box<dyn PointSolver>;

/// One structure of a case to analyse: the main structure, the main
/// structure at one angle of incidence (`set_override`), or a stage.
pub struct StructureJob<'a> {
    pub case: &'a Case,
    pub structure: &'a Structure,
    /// Replaces every derivative set (one angle of incidence).
    pub set_override: Option<usize>,
    /// The swept speeds (m/s), the same for every structure of the case.
    pub speeds: &'a [f64],
    pub make_solver: &'a MakeSolver,
    /// Threads of the sweep and of Scanlan's criterion
    /// ([`sweep::run_threads_beside`]).
    pub threads: usize,
    /// Prefix of every warning's message ("angle 2°: ", "stage deck: ").
    pub label: String,
}

impl StructureJob<'_> {
    /// Whether the result shows this structure's modes and curves: profile
    /// angles report only their flutter point and Scanlan's criterion, so
    /// their other modes are not refined and their curves not examined.
    pub fn curves_shown(&self) -> bool {
        self.set_override.is_none()
    }

    /// The highest swept speed (m/s).
    pub fn u_max(&self) -> f64 {
        *self.speeds.last().unwrap_or(&self.case.wind.u_max)
    }
}

/// What solving one structure gives.
pub struct Solved {
    pub sys: FlutterSystem,
    pub sweep: Sweep,
    /// The lowest crossing δ = 0, refined (or why there is none).
    pub onset: Onset,
    /// Each mode's refined crossing, where it crosses; for profile angles
    /// only those found on the way to the flutter point.
    pub crossings: Vec<Option<Crossing>>,
    /// Scanlan's single-mode criterion, per mode.
    pub scanlan: Vec<Outcome>,
}

/// Solve one structure.
pub fn solve(job: &StructureJob) -> Solved {
    let sys = job.case.system(job.structure, job.set_override);
    let mut solver = (job.make_solver)(job.case.method, sys.m());
    // Scanlan's criterion per mode needs nothing of the sweep: it runs on
    // the sweep's threads, beside the first speeds and after the modes
    let criterion = |i| scanlan::single_mode(&sys, i, job.speeds);
    let (sw, scanlan) = sweep::run_threads_beside(
        &sys,
        job.speeds,
        solver.as_mut(),
        job.threads,
        sys.m(),
        &criterion,
    );
    let (onset, crossings) = flutter::locate_with_crossings(&sys, &sw, solver.as_mut());
    let crossings = if job.curves_shown() {
        flutter::mode_onsets(&sys, &sw, solver.as_mut(), crossings)
    } else {
        crossings
    };
    Solved {
        sys,
        sweep: sw,
        onset,
        crossings,
        scanlan,
    }
}
