//! How long a case would take: the estimate behind the `too_large` refusals
//! of a run ([`super::limits::MAX_RUN_SECONDS`]).

use super::limits::MAX_RUN_SECONDS;
use super::types::Case;
use crate::error::{Error, ErrorCode};
use crate::solver::Method;
use crate::structure::model::Structure;

/// Estimated computing time in seconds of one mode at one wind speed (point
/// solve, its share of the flutter refinement and Scanlan's criterion) for a
/// structure of `m` modes and `portions` aerodynamic groups; fitted to
/// release-build timings (within a factor of about 2). `pkf` refitted on
/// 2026-12-15 to the native scaling series (1.2-9.2 µs per point at 2-24
/// modes), 1.0-1.5× above it, about what wasm takes
/// (docs/benchmarks/2026-12-15.md, "Optimisations", item 21).
pub fn point_seconds(method: Method, m: usize, portions: usize) -> f64 {
    let (m, g) = (m as f64, portions as f64);
    let micro = match method {
        Method::Pkf => 1.0 + 4.0e-4 * m.powi(3) + 0.004 * g * m * (m + 12.0),
        Method::Eigen => 40.0 + 0.12 * m.powi(3) + 0.05 * g * m * (m + 12.0),
    };
    micro * 1e-6
}

/// Estimated computing time in seconds of a whole case with `n_speeds`
/// speeds: the main structure, once more per angle of incidence, and each
/// stage.
pub fn estimated_run_seconds(case_: &Case, n_speeds: usize) -> f64 {
    let n = n_speeds as f64;
    let per = |s: &Structure, one_set: bool| {
        let m = s.mode_count();
        n * m as f64 * point_seconds(case_.method, m, s.portions(one_set))
    };
    per(&case_.structure, false)
        + case_.incidence.len() as f64 * per(&case_.structure, true)
        + case_
            .stages
            .iter()
            .map(|s| per(&s.structure, false))
            .sum::<f64>()
}

/// Reject a Monte Carlo run that would take longer than the run-time limit:
/// each sample sweeps the main structure at most once (the fast path stops
/// at the first crossing, so this overestimates).
pub fn check_run_size(c: &Case) -> Result<(), Error> {
    let Some(spec) = &c.uncertainty else {
        return Ok(());
    };
    let n = crate::solver::sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step).len();
    let m = c.structure.mode_count();
    let one = n as f64 * m as f64 * point_seconds(c.method, m, c.structure.portions(false));
    let secs = spec.samples as f64 * one;
    if secs <= MAX_RUN_SECONDS {
        return Ok(());
    }
    let most = (MAX_RUN_SECONDS / one).floor().max(1.0);
    Err(Error::one(
        ErrorCode::TooLarge,
        "/uncertainty/samples",
        format!(
            "the Monte Carlo run is too large: {} samples × {n} speeds × {m} modes would take an estimated {secs:.0} s of computation; at most about {MAX_RUN_SECONDS:.0} s are accepted: ask for at most about {most:.0} samples, or increase wind.u_step",
            spec.samples
        ),
    ))
}
