//! One Monte Carlo sample as JSON (docs/api.md, `uncertaintySamples`):
//! `{"outcome": "flutter", "velocity_m_s": U_f}`, `{"outcome":
//! "no_flutter", "velocity_m_s": null}` (stable up to `wind.u_max`) or
//! `{"outcome": "below_range", "velocity_m_s": null}` (already unstable at
//! `wind.u_min`). Written by `uncertaintySamples`, read back by
//! `uncertaintySummary` and the samples CSV
//! ([`crate::export::uncertainty_samples_csv`]), so that the three agree on
//! the form.

use crate::case::reader::describe;
use crate::error::{join, Error, ErrorCode, Problem};
use crate::solver::first_crossing::FirstCrossing;
use serde_json::{json, Value};

/// The `outcome` of a sample.
pub fn outcome(s: &FirstCrossing) -> &'static str {
    match s {
        FirstCrossing::Flutter(_) => "flutter",
        FirstCrossing::Stable => "no_flutter",
        FirstCrossing::BelowRange => "below_range",
    }
}

/// A sample as JSON.
pub fn to_json(s: &FirstCrossing) -> Value {
    let speed = match s {
        FirstCrossing::Flutter(u) => json!(u),
        _ => Value::Null,
    };
    json!({"outcome": outcome(s), "velocity_m_s": speed})
}

/// The samples of the array `v`, each as [`to_json`] writes it, problems
/// located under `root` (the argument's path: `/samples/3` for the fourth
/// sample of root `/samples`); `most` bounds their number (1 to `most`),
/// `None` takes any number.
pub fn read(v: &Value, root: &str, most: Option<usize>) -> Result<Vec<FirstCrossing>, Error> {
    let Some(list) = v.as_array() else {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            root,
            format!(
                "samples is {}, expected an array of samples as uncertaintySamples returns them",
                describe(Some(v))
            ),
        ));
    };
    if let Some(most) = most {
        if list.is_empty() || list.len() > most {
            return Err(Error::one(
                ErrorCode::InvalidInput,
                root,
                format!(
                    "{} samples given, expected 1 to {most} (the case's uncertainty.samples)",
                    list.len()
                ),
            ));
        }
    }
    let mut out = Vec::with_capacity(list.len());
    let mut problems = Vec::new();
    for (i, s) in list.iter().enumerate() {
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
            _ => problems.push(Problem::new(
                ErrorCode::InvalidInput,
                join(root, i),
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
