//! The sensitivity CSV (docs/results.md, "Sensitivities (`sensitivityCsv`)"):
//! the `sensitivity` of a result document of `sensitivity`, every input and
//! then every derivative curve, one row each, in the document's order
//! (largest |elasticity| first within each list).

use super::csv::csv_field;
use super::document::{elements, field, At};
use crate::error::{Error, ErrorCode};
use serde_json::Value;
use std::fmt::Write;

/// Header row of [`sensitivity_csv`].
pub const HEADER: &str =
    "kind,path,set,derivative,value,d_velocity_m_s,d_frequency_hz,elasticity\n";

/// The sensitivities of a result document as CSV (columns `HEADER`): a
/// row `input` per `sensitivity.inputs[]` (`path`, `value`, `d_velocity`,
/// `d_frequency`, `elasticity`; `set` and `derivative` empty), then a row
/// `curve` per `sensitivity.curves[]` (`set`, `derivative`, `d_velocity`,
/// `elasticity`; the others empty). Only the header when `sensitivity` is
/// null (no flutter point to differentiate); an error when the document has
/// no `sensitivity` (a document of `analyze`, not of `sensitivity`).
pub fn sensitivity_csv(result: &Value) -> Result<String, Error> {
    let root = At::root(result);
    let Some(sens) = root.object()?.get("sensitivity") else {
        return Err(Error::one(
            ErrorCode::MissingField,
            "/sensitivity",
            "the result has no \"sensitivity\"; give the result document as sensitivity returns it \
             (pkflutter --sensitivity), not analyze's",
        ));
    };
    let mut out = String::from(HEADER);
    if sens.is_null() {
        return Ok(out);
    }
    let sens = At {
        v: sens,
        path: "/sensitivity",
    };
    for x in elements(field(sens, "inputs")?.at())? {
        let at = x.at();
        let path = field(at, "path")?;
        let number = |key: &str| field(at, key).and_then(|f| f.at().number());
        let _ = writeln!(
            out,
            "input,{},,,{},{},{},{}",
            csv_field(path.at().string()?),
            number("value")?,
            number("d_velocity")?,
            number("d_frequency")?,
            number("elasticity")?
        );
    }
    for x in elements(field(sens, "curves")?.at())? {
        let at = x.at();
        let set = field(at, "set")?;
        let derivative = field(at, "derivative")?;
        let number = |key: &str| field(at, key).and_then(|f| f.at().number());
        let _ = writeln!(
            out,
            "curve,,{},{},,{},,{}",
            csv_field(set.at().string()?),
            csv_field(derivative.at().string()?),
            number("d_velocity")?,
            number("elasticity")?
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn inputs_then_curves_numbers_as_the_other_csvs_write_them() {
        // no exponent, and -0 as 0 (the JS route loses the sign of a zero)
        let doc = json!({"sensitivity": {
            "inputs": [
                {"path": "/structure/section/modes/1/frequency_hz", "value": 0.278,
                 "d_velocity": 312.75, "d_frequency": -0.0000000154, "elasticity": 1.5},
                {"path": "/derivatives/a,\"b\"/table/A2/3", "value": 2e21,
                 "d_velocity": -0.0, "d_frequency": 0, "elasticity": -0.25}
            ],
            "curves": [{"set": "deck, west", "derivative": "A2", "d_velocity": -23.5, "elasticity": 1e-7}]
        }});
        assert_eq!(
            sensitivity_csv(&doc).unwrap(),
            format!(
                "{HEADER}\
                 input,/structure/section/modes/1/frequency_hz,,,0.278,312.75,-0.0000000154,1.5\n\
                 input,\"/derivatives/a,\"\"b\"\"/table/A2/3\",,,2000000000000000000000,0,0,-0.25\n\
                 curve,,\"deck, west\",A2,,-23.5,,0.0000001\n"
            )
        );
    }

    #[test]
    fn null_is_the_header_alone_and_a_document_without_sensitivity_an_error() {
        assert_eq!(
            sensitivity_csv(&json!({"sensitivity": null})).unwrap(),
            HEADER
        );
        let e = sensitivity_csv(&json!({"modes": []})).unwrap_err();
        assert_eq!(e.problems[0].code, ErrorCode::MissingField);
        assert_eq!(e.problems[0].path, "/sensitivity");
        let e =
            sensitivity_csv(&json!({"sensitivity": {"inputs": [{"path": "/x"}], "curves": []}}))
                .unwrap_err();
        assert_eq!(e.problems[0].path, "/sensitivity/inputs/0/value");
        let e = sensitivity_csv(
            &json!({"sensitivity": {"inputs": [], "curves": [{"set": 3, "derivative": "A2"}]}}),
        )
        .unwrap_err();
        assert_eq!(e.problems[0].path, "/sensitivity/curves/0/set");
    }
}
