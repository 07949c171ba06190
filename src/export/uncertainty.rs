//! The Monte Carlo CSVs (docs/results.md, "Monte Carlo samples and
//! histogram"): every sample of a run ([`uncertainty_samples_csv`]) and the
//! histogram of a run's summary ([`uncertainty_histogram_csv`]), speeds in
//! m/s.

use super::document::unsigned_zero;
use crate::case::reader::describe;
use crate::error::{Error, ErrorCode};
use crate::solver::first_crossing::FirstCrossing;
use crate::uncertainty::sample_json;
use serde_json::Value;
use std::fmt::Write;

/// Header row of [`uncertainty_samples_csv`].
pub const SAMPLES_HEADER: &str = "sample,outcome,velocity_m_s\n";

/// Header row of [`uncertainty_histogram_csv`].
pub const HISTOGRAM_HEADER: &str = "bin_low_m_s,bin_high_m_s,count\n";

/// The samples of a Monte Carlo run as CSV (columns `SAMPLES_HEADER`):
/// `samples` is the array of sample objects as `uncertaintySamples` gives
/// them (its chunks from sample 0 concatenated in order), one row each:
/// `sample` its number (its place in the array), `outcome` (`flutter`,
/// `no_flutter` or `below_range`) and `velocity_m_s` (empty unless it
/// flutters in the range).
pub fn uncertainty_samples_csv(samples: &Value) -> Result<String, Error> {
    let list = sample_json::read(samples, "", None)?;
    let mut out = String::from(SAMPLES_HEADER);
    for (i, s) in list.iter().enumerate() {
        let speed = match s {
            FirstCrossing::Flutter(u) => u.to_string(),
            _ => String::new(),
        };
        let _ = writeln!(out, "{i},{},{speed}", sample_json::outcome(s));
    }
    Ok(out)
}

/// The histogram of a Monte Carlo summary as CSV (columns
/// `HISTOGRAM_HEADER`): `summary` is the `monte_carlo` object
/// (`uncertaintySummary`'s answer, `analyze`'s `uncertainty.monte_carlo`),
/// one row per bin of its `histogram`: `edges[i]`, `edges[i + 1]` and
/// `counts[i]`. Only the header when no sample fluttered in the range (an
/// empty histogram).
pub fn uncertainty_histogram_csv(summary: &Value) -> Result<String, Error> {
    let histogram = member(summary, "", "histogram")?;
    let edges = numbers(histogram, "/histogram", "edges")?;
    let counts = numbers(histogram, "/histogram", "counts")?;
    if let Some(i) = counts.iter().position(|c| c.fract() != 0.0 || *c < 0.0) {
        return Err(wrong(
            &format!("/histogram/counts/{i}"),
            &histogram["counts"][i],
            "a whole number of samples",
        ));
    }
    if edges.len() != counts.len() + usize::from(!counts.is_empty()) {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/histogram/edges",
            format!(
                "the histogram has {} edges for {} counts; it needs one more edge than counts \
                 (none when both are empty)",
                edges.len(),
                counts.len()
            ),
        ));
    }
    let mut out = String::from(HISTOGRAM_HEADER);
    for (i, c) in counts.iter().enumerate() {
        let _ = writeln!(out, "{},{},{c}", edges[i], edges[i + 1]);
    }
    Ok(out)
}

/// What the summary argument must be, for messages.
const SUMMARY: &str =
    "give the monte_carlo summary as uncertaintySummary returns it (analyze's uncertainty.monte_carlo)";

fn wrong(path: &str, v: &Value, expected: &str) -> Error {
    let what = if path.is_empty() {
        "the summary".to_string()
    } else {
        format!("summary field {path}")
    };
    Error::one(
        ErrorCode::InvalidInput,
        path,
        format!(
            "{what} is {}, expected {expected}; {SUMMARY}",
            describe(Some(v))
        ),
    )
}

/// Field `key` of the object `v` at `path`.
fn member<'a>(v: &'a Value, path: &str, key: &str) -> Result<&'a Value, Error> {
    let Some(o) = v.as_object() else {
        return Err(wrong(path, v, "an object"));
    };
    o.get(key).ok_or_else(|| {
        Error::one(
            ErrorCode::MissingField,
            format!("{path}/{key}"),
            format!("the summary has no \"{key}\" here; {SUMMARY}"),
        )
    })
}

/// The array of numbers at field `key` of `v` (at `path`).
fn numbers(v: &Value, path: &str, key: &str) -> Result<Vec<f64>, Error> {
    let at = format!("{path}/{key}");
    let a = member(v, path, key)?;
    let Some(list) = a.as_array() else {
        return Err(wrong(&at, a, "an array of numbers"));
    };
    list.iter()
        .enumerate()
        .map(|(i, x)| {
            x.as_f64()
                .map(unsigned_zero)
                .ok_or_else(|| wrong(&format!("{at}/{i}"), x, "a number"))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn one_row_per_sample_in_order() {
        let samples = json!([
            {"outcome": "flutter", "velocity_m_s": 70.25},
            {"outcome": "no_flutter", "velocity_m_s": null},
            {"outcome": "below_range", "velocity_m_s": null},
            {"outcome": "flutter", "velocity_m_s": 1e21}
        ]);
        assert_eq!(
            uncertainty_samples_csv(&samples).unwrap(),
            format!(
                "{SAMPLES_HEADER}0,flutter,70.25\n1,no_flutter,\n2,below_range,\n\
                 3,flutter,1000000000000000000000\n"
            )
        );
        assert_eq!(uncertainty_samples_csv(&json!([])).unwrap(), SAMPLES_HEADER);
        let e = uncertainty_samples_csv(&json!([{"outcome": "flutter"}])).unwrap_err();
        assert_eq!(e.problems[0].path, "/0");
        let e = uncertainty_samples_csv(&json!({"samples": []})).unwrap_err();
        assert_eq!(e.problems[0].path, "");
    }

    #[test]
    fn one_row_per_bin() {
        let summary = json!({"samples": 5, "histogram": {"edges": [100, 100.5, 101.0000001], "counts": [2, 3]}});
        assert_eq!(
            uncertainty_histogram_csv(&summary).unwrap(),
            format!("{HISTOGRAM_HEADER}100,100.5,2\n100.5,101.0000001,3\n")
        );
        let empty = json!({"histogram": {"edges": [], "counts": []}});
        assert_eq!(uncertainty_histogram_csv(&empty).unwrap(), HISTOGRAM_HEADER);
    }

    #[test]
    fn a_histogram_that_is_not_one_names_its_field() {
        let at = |v: Value| {
            let e = uncertainty_histogram_csv(&v).unwrap_err();
            (e.problems[0].code, e.problems[0].path.clone())
        };
        assert_eq!(at(json!([])), (ErrorCode::InvalidInput, "".into()));
        assert_eq!(
            at(json!({})),
            (ErrorCode::MissingField, "/histogram".into())
        );
        assert_eq!(
            at(json!({"histogram": {"edges": [1, 2]}})),
            (ErrorCode::MissingField, "/histogram/counts".into())
        );
        assert_eq!(
            at(json!({"histogram": {"edges": [1, "2"], "counts": [1]}})),
            (ErrorCode::InvalidInput, "/histogram/edges/1".into())
        );
        assert_eq!(
            at(json!({"histogram": {"edges": [1, 2], "counts": [1.5]}})),
            (ErrorCode::InvalidInput, "/histogram/counts/0".into())
        );
        assert_eq!(
            at(json!({"histogram": {"edges": [1, 2, 3], "counts": [1]}})),
            (ErrorCode::InvalidInput, "/histogram/edges".into())
        );
        assert_eq!(
            at(json!({"histogram": {"edges": [1], "counts": []}})),
            (ErrorCode::InvalidInput, "/histogram/edges".into())
        );
    }
}
