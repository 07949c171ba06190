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
//! (already unstable at `wind.u_min`).

use super::args::describe;
use crate::case::parse_case;
use crate::error::{join, Error, ErrorCode};
use crate::solver::first_crossing::FirstCrossing;
use crate::uncertainty::{self, monte_carlo};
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
        "samples": list.iter().map(sample_json).collect::<Vec<_>>(),
    }))
}

/// The `monte_carlo` summary of samples (the concatenated `samples` arrays
/// of [`uncertainty_samples`], in any order).
pub fn uncertainty_summary(case: &Value, samples: &Value) -> Result<Value, Error> {
    let c = parse_case(case)?;
    let spec = monte_carlo::spec_of(&c)?;
    let list = read_samples(samples, spec.samples)?;
    let s = uncertainty::summarize(&c, &list)?;
    crate::finite_value::finite_document(&s, "")
}

fn sample_json(s: &FirstCrossing) -> Value {
    match s {
        FirstCrossing::Flutter(u) => json!({"outcome": "flutter", "velocity_m_s": u}),
        FirstCrossing::Stable => json!({"outcome": "no_flutter", "velocity_m_s": null}),
        FirstCrossing::BelowRange => json!({"outcome": "below_range", "velocity_m_s": null}),
    }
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

/// At most `most` sample objects, as [`sample_json`] writes them.
fn read_samples(v: &Value, most: usize) -> Result<Vec<FirstCrossing>, Error> {
    let Some(list) = v.as_array() else {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/samples",
            format!(
                "samples is {}, expected an array of samples as uncertaintySamples returns them",
                describe(Some(v))
            ),
        ));
    };
    if list.is_empty() || list.len() > most {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/samples",
            format!(
                "{} samples given, expected 1 to {most} (the case's uncertainty.samples)",
                list.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(list.len());
    let mut problems = Vec::new();
    for (i, s) in list.iter().enumerate() {
        let path = join("/samples", i);
        let outcome = s.get("outcome").and_then(Value::as_str);
        let speed = s.get("velocity_m_s").and_then(Value::as_f64);
        let keys_ok = s
            .as_object()
            .is_some_and(|o| o.keys().all(|k| k == "outcome" || k == "velocity_m_s"));
        match (outcome, speed) {
            (Some("flutter"), Some(u)) if keys_ok && u.is_finite() && u > 0.0 => {
                out.push(FirstCrossing::Flutter(u))
            }
            (Some("no_flutter"), None) if keys_ok => out.push(FirstCrossing::Stable),
            (Some("below_range"), None) if keys_ok => out.push(FirstCrossing::BelowRange),
            _ => problems.push(crate::error::Problem::new(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "sample is {}, expected {{\"outcome\": \"flutter\", \"velocity_m_s\": a positive speed}}, or \"no_flutter\" or \"below_range\" with \"velocity_m_s\": null",
                    describe(Some(s))
                ),
            )),
        }
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        Err(Error { problems })
    }
}
