//! The Monte Carlo driver: samples start..start+count of a case, each by the
//! fast path ([`crate::solver::first_crossing`]) on the main structure with
//! its own perturbation ([`super::perturbation`]).
//!
//! Sample i depends on (case, i) only, so a pool of workers that splits
//! 0..samples into chunks and concatenates the chunks in order gets the
//! same list, bit for bit, as one worker ([`super::summary`] then gives the
//! same summary).

use super::perturbation;
use crate::case::uncertainty::UncertaintySpec;
use crate::case::Case;
use crate::error::{Error, ErrorCode};
use crate::solver::first_crossing::{first_crossing, FirstCrossing};
use crate::solver::sweep;

/// The case's `uncertainty` block, or a `missing_field` error.
pub fn spec_of(case: &Case) -> Result<&UncertaintySpec, Error> {
    case.uncertainty.as_ref().ok_or_else(|| {
        Error::one(
            ErrorCode::MissingField,
            "/uncertainty",
            "the case has no \"uncertainty\" block (\"uncertainty\": {} takes every default)",
        )
    })
}

/// Samples `start` .. `start + count` of the case's Monte Carlo run (at most
/// its `uncertainty.samples`): each sample's flutter outcome.
pub fn samples(case: &Case, start: usize, count: usize) -> Result<Vec<FirstCrossing>, Error> {
    let spec = spec_of(case)?;
    let n = spec.samples;
    if start >= n || count > n - start {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/start",
            format!(
                "samples {start} to {} were asked for; the case's run has samples 0 to {} (uncertainty.samples = {n}): expected start + count at most {n}",
                start as u128 + count as u128,
                n - 1
            ),
        ));
    }
    let speeds = sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let base = case.system(&case.structure, None);
    Ok((start..start + count)
        .map(|i| {
            let p = perturbation::draw(case, spec, i as u64);
            let sys = perturbation::apply(&base, case, &p);
            let mut solver = case.method.solver(sys.m());
            first_crossing(&sys, &speeds, solver.as_mut())
        })
        .collect())
}
