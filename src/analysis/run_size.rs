//! How long a case would take: the estimate behind the time guard of a run
//! ([`super::Options::max_run_seconds`]), which refuses it with `too_large`
//! before any solving.

use crate::case::Case;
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

/// Refuse a run whose estimated computing time exceeds `limit` seconds: the
/// structures' sweeps ([`estimated_run_seconds`]), then the Monte Carlo
/// samples when the run computes them (`with_samples`).
pub fn check(c: &Case, limit: f64, with_samples: bool) -> Result<(), Error> {
    check_structures(c, limit)?;
    if with_samples {
        check_samples(c, limit)?;
    }
    Ok(())
}

/// Refuse a Monte Carlo run that would take longer than `limit` seconds:
/// each sample sweeps the main structure at most once (the fast path stops
/// at the first crossing, so this overestimates).
fn check_samples(c: &Case, limit: f64) -> Result<(), Error> {
    let Some(spec) = &c.uncertainty else {
        return Ok(());
    };
    let n = crate::solver::sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step).len();
    let m = c.structure.mode_count();
    let one = n as f64 * m as f64 * point_seconds(c.method, m, c.structure.portions(false));
    let secs = spec.samples as f64 * one;
    if secs <= limit {
        return Ok(());
    }
    let most = (limit / one).floor().max(1.0);
    Err(Error::one(
        ErrorCode::TooLarge,
        "/uncertainty/samples",
        format!(
            "the Monte Carlo run is too large: {} samples × {n} speeds × {m} modes would take an estimated {secs:.0} s of computation; at most about {limit:.0} s are accepted: ask for at most about {most:.0} samples, or increase wind.u_step",
            spec.samples
        ),
    ))
}

/// Refuse a case whose run as a whole would take longer than `limit`
/// seconds, even though each field is within its own limit (many modes ×
/// many speeds × many angles or stages).
fn check_structures(c: &Case, limit: f64) -> Result<(), Error> {
    let n = crate::solver::sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step).len();
    let secs = estimated_run_seconds(c, n);
    if secs <= limit {
        return Ok(());
    }
    let counts: Vec<usize> = std::iter::once(c.structure.mode_count())
        .chain(c.stages.iter().map(|s| s.structure.mode_count()))
        .collect();
    let most = counts.iter().copied().max().unwrap_or(0);
    let modes = if counts.iter().all(|&m| m == most) {
        format!("{most} modes")
    } else {
        format!("up to {most} modes")
    };
    let mut parts = vec!["the main structure".to_string()];
    if !c.incidence.is_empty() {
        parts.push(format!("{} angles of incidence", c.incidence.len()));
    }
    if !c.stages.is_empty() {
        parts.push(format!("{} stages", c.stages.len()));
    }
    let analyses = 1 + c.incidence.len() + c.stages.len();
    let time = if secs >= 7200.0 {
        format!("{:.0} hours", secs / 3600.0)
    } else if secs >= 120.0 {
        format!("{:.0} minutes", secs / 60.0)
    } else {
        format!("{secs:.0} s")
    };
    let u = c.wind.unit;
    Err(Error::one(
        ErrorCode::TooLarge,
        "/wind/u_step",
        format!(
            "the run is too large: {n} speeds (u_step = {} {}) × {modes} × {analyses} structure analyses ({}) by method \"{}\" would take an estimated {time} of computation; at most about {limit:.0} s are accepted: increase wind.u_step (the flutter speed is refined between steps anyway), narrow the wind range, or use fewer modes, angles of incidence or stages",
            c.wind.u_step / u.to_m_s(),
            u.as_str(),
            parts.join(", "),
            c.method.as_str(),
        ),
    ))
}
