//! The Monte Carlo run split for a pool of workers (docs/api.md,
//! `uncertaintySamples`, `uncertaintySummary`): each worker computes a chunk
//! of samples ([`uncertainty_samples`]), the caller concatenates the chunks
//! and summarizes them ([`uncertainty_summary`]). Sample i depends only on
//! the case and i, so any split gives the summary that `analyze` puts in the
//! result's `uncertainty.monte_carlo`, bit for bit.
//!
//! A sample is `{"outcome": "flutter", "velocity_m_s": U_f}`,
//! `{"outcome": "no_flutter", "velocity_m_s": null}` (stable up to
//! `wind.u_max`) or `{"outcome": "below_range", "velocity_m_s": null}`
//! (already unstable at `wind.u_min`): [`sample_json`].
//!
//! Beside the samples, [`uncertainty_fosm`] gives the first-order estimate
//! that `analyze` puts in `uncertainty.fosm`, with the deterministic flutter
//! speed and the design speed it is compared with, without the whole
//! analysis or any sample.

use super::args::describe;
use crate::case::parse_case;
use crate::error::{Error, ErrorCode};
use crate::uncertainty::{self, fosm, monte_carlo, sample_json};
use serde::Serialize;
use serde_json::{json, Value};

/// Samples `start` .. `start + count` of the case's Monte Carlo run:
/// `{"start", "count", "seed", "samples": [...]}`.
pub fn uncertainty_samples(case: &Value, start: &Value, count: &Value) -> Result<Value, Error> {
    let c = parse_case(case)?;
    let spec = monte_carlo::spec_of(&c)?;
    let n = spec.samples as u64;
    let start = index(start, "start", "/start", 0, n.saturating_sub(1))?;
    let count = index(count, "count", "/count", 0, n - start)?;
    let list = monte_carlo::samples(&c, start as usize, count as usize)?;
    Ok(json!({
        "start": start,
        "count": count,
        "seed": spec.seed,
        "samples": list.iter().map(sample_json::to_json).collect::<Vec<_>>(),
    }))
}

/// The `monte_carlo` summary of samples (the concatenated `samples` arrays
/// of [`uncertainty_samples`], in any order).
pub fn uncertainty_summary(case: &Value, samples: &Value) -> Result<Value, Error> {
    let c = parse_case(case)?;
    let spec = monte_carlo::spec_of(&c)?;
    let list = sample_json::read(samples, "/samples", Some(spec.samples))?;
    let s = uncertainty::summarize(&c, &list)?;
    crate::finite_value::finite_document(&s, "")
}

/// What [`uncertainty_fosm`] gives.
#[derive(Serialize)]
struct FosmEstimate {
    /// The main structure's flutter speed (the result's `flutter.velocity_m_s`).
    flutter_velocity_m_s: Option<f64>,
    /// The case's `design_speed` in m/s (the result's `design_speed_m_s`).
    design_speed_m_s: Option<f64>,
    /// The result's `uncertainty.fosm`.
    fosm: Option<fosm::Fosm>,
}

/// The first-order estimate of a case with an `uncertainty` block:
/// `{"flutter_velocity_m_s", "design_speed_m_s", "fosm": {"mean_m_s",
/// "std_m_s"}}`, each null where `analyze` has none, the same numbers as
/// `analyze`'s `flutter.velocity_m_s`, `design_speed_m_s` and
/// `uncertainty.fosm`; only the main structure's flutter point is solved
/// (no profile angle, stage or sample).
pub fn uncertainty_fosm(case: &Value) -> Result<Value, Error> {
    let c = parse_case(case)?;
    monte_carlo::spec_of(&c)?;
    let point = crate::analysis::main_flutter_point_on(&c, crate::analysis::available_threads());
    let estimate = FosmEstimate {
        flutter_velocity_m_s: point.map(|(u, _)| u),
        design_speed_m_s: c.design_speed,
        fosm: fosm::of_case(&c, point),
    };
    crate::finite_value::finite_document(&estimate, "")
}

/// A whole number in [lo, hi] at `path`.
fn index(v: &Value, name: &str, path: &str, lo: u64, hi: u64) -> Result<u64, Error> {
    match v.as_f64() {
        Some(x) if x.fract() == 0.0 && x >= lo as f64 && x <= hi as f64 => Ok(x as u64),
        _ => Err(Error::one(
            ErrorCode::InvalidInput,
            path,
            format!(
                "{name} is {}, expected a whole number from {lo} to {hi} (the case's run has uncertainty.samples samples, numbered from 0)",
                describe(Some(v))
            ),
        )),
    }
}
