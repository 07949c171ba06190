//! How sure is the flutter speed (docs/case-format.md, "Uncertainty";
//! docs/results.md, `uncertainty`): the case's `uncertainty` block
//! ([`crate::case::uncertainty`]) says how uncertain the inputs are;
//! [`perturbation`] draws them ([`sampler`]: one counter-based stream per
//! sample), [`monte_carlo`] computes each sample's flutter speed by the fast
//! path ([`crate::solver::first_crossing`]), [`summary`] turns the samples
//! into the result's `monte_carlo` object, and [`fosm`] gives the first-order
//! estimate from the exact sensitivities.

pub mod fosm;
pub mod model;
pub mod monte_carlo;
pub mod parts;
pub mod perturbation;
pub mod sample_json;
pub mod sampler;
pub mod summary;

use crate::case::uncertainty::UncertaintySpec;
use crate::case::Case;
use crate::solver::first_crossing::FirstCrossing;
use serde::Serialize;

pub use model::UncertaintyModel;

/// The result's top-level `uncertainty` object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UncertaintyResult {
    /// First-order estimate from the exact sensitivities ([`fosm`]); null
    /// without a flutter point to differentiate.
    pub fosm: Option<fosm::Fosm>,
    pub monte_carlo: summary::MonteCarloSummary,
}

/// What the summary needs of the case.
pub fn range_of(case: &Case, spec: &UncertaintySpec) -> summary::Range {
    let speeds = crate::solver::sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    summary::Range {
        seed: spec.seed,
        u_min: speeds.first().copied().unwrap_or(case.wind.u_min),
        u_max: speeds.last().copied().unwrap_or(case.wind.u_max),
        design_speed: case.design_speed,
    }
}

/// Summarize samples of `case` (its `uncertainty` block gives the seed).
pub fn summarize(
    case: &Case,
    samples: &[FirstCrossing],
) -> Result<summary::MonteCarloSummary, crate::error::Error> {
    let spec = monte_carlo::spec_of(case)?;
    Ok(summary::summarize(samples, range_of(case, spec)))
}

/// The `uncertainty` result of a case: `None` without an `uncertainty`
/// block; otherwise every sample of the Monte Carlo run (`samples`, or
/// computed here when `None`), summarized, and
/// the first-order estimate at the main structure's flutter point
/// `flutter` = (U_f in m/s, K) of the deterministic analysis (FOSM is null
/// when there is none, or when the sensitivities are not defined there).
pub fn for_case(
    case: &Case,
    flutter: Option<(f64, f64)>,
    samples: Option<&[FirstCrossing]>,
) -> Option<UncertaintyResult> {
    let spec = case.uncertainty.as_ref()?;
    let computed;
    let samples = match samples {
        Some(s) => s,
        None => {
            computed = monte_carlo::samples(case, 0, spec.samples).ok()?;
            &computed
        }
    };
    Some(UncertaintyResult {
        fosm: fosm::of_case(case, flutter),
        monte_carlo: summary::summarize(samples, range_of(case, spec)),
    })
}
