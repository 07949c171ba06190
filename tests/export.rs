//! The CSV exports from a result document (`pkflutter::export`, through the
//! text API the page uses) equal the command-line program's `--csv` and
//! `--summary-csv` output byte for byte, for every example; invalid result
//! documents give structured errors naming the field.

mod common;
use pkflutter::api::text;
use pkflutter::error::ErrorCode;
use serde_json::{json, Value};
use std::process::Command;

/// Standard output of the program on `file` with `flag` (or none).
fn cli(flag: Option<&str>, file: &std::path::Path) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_pkflutter"))
        .args(flag)
        .arg(file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn examples() -> Vec<std::path::PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(common::root().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    assert!(files.len() >= 5);
    files
}

#[test]
fn csv_from_the_result_json_equals_the_cli_byte_for_byte() {
    for file in examples() {
        let result = cli(None, &file);
        let curves = cli(Some("--csv"), &file);
        let summary = cli(Some("--summary-csv"), &file);
        assert_eq!(text::curves_csv(Some(&result)).unwrap(), curves, "{file:?}");
        assert_eq!(
            text::summary_csv(Some(&result)).unwrap(),
            summary,
            "{file:?}"
        );
        // the compact text the JS layer sends reads the same
        let compact =
            serde_json::to_string(&serde_json::from_str::<Value>(&result).unwrap()).unwrap();
        assert_eq!(
            text::curves_csv(Some(&compact)).unwrap(),
            curves,
            "{file:?}"
        );
    }
}

/// Fields of a CSV line (no quoted commas in the examples' names).
fn cells(line: &str) -> Vec<&str> {
    line.split(',').collect()
}

#[test]
fn curves_csv_has_one_row_per_curve_point() {
    for file in examples() {
        let r: Value = serde_json::from_str(&cli(None, &file)).unwrap();
        let csv = text::curves_csv(Some(&r.to_string())).unwrap();
        let structures = std::iter::once(&r).chain(r["stages"].as_array().into_iter().flatten());
        let points: usize = structures
            .flat_map(|s| s["modes"].as_array().unwrap())
            .map(|m| m["curve"]["velocity_m_s"].as_array().unwrap().len())
            .sum();
        assert_eq!(csv.lines().count(), 1 + points, "{file:?}");
        let first = r["modes"][0]["curve"]["velocity_m_s"][0].as_f64().unwrap();
        let row = cells(csv.lines().nth(1).unwrap());
        assert_eq!(row[0], "main");
        assert_eq!(row[2].parse::<f64>().unwrap(), first, "exact round trip");
        assert!((row[3].parse::<f64>().unwrap() - 3.6 * first).abs() <= 1e-12 * first);
    }
}

#[test]
fn summary_csv_rows_and_columns() {
    let mut with_profile = 0;
    for file in examples() {
        let r: Value = serde_json::from_str(&cli(None, &file)).unwrap();
        let csv = text::summary_csv(Some(&r.to_string())).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "structure,angle_deg,derivatives,mode,pkf_velocity_m_s,pkf_velocity_km_h,pkf_frequency_hz,kind,scanlan_velocity_m_s,scanlan_velocity_km_h,scanlan_frequency_hz,natural_frequency_hz,mechanical_damping_ratio,generalized_mass,margin,verdict,passes,stage"
        );
        let m = r["modes"].as_array().unwrap().len();
        let angles = r["profile"].as_array().map_or(0, Vec::len);
        let stage_modes: usize = r["stages"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|s| s["modes"].as_array().unwrap().len())
            .sum();
        assert_eq!(lines.len(), 2 + m * (1 + angles) + stage_modes, "{file:?}");
        for line in &lines[1..] {
            assert_eq!(cells(line).len(), 18, "{line}");
        }
        // the last row is the verdict, the only one with a verdict
        let (last, body) = lines[1..].split_last().unwrap();
        assert!(body
            .iter()
            .all(|l| cells(l)[15..].iter().all(|c| c.is_empty())));
        let (row, g) = (cells(last), &r["governing"]);
        assert_eq!(
            (row[0], row[15]),
            ("governing", g["verdict"].as_str().unwrap())
        );
        assert_eq!(row[3], g["mode"].as_str().unwrap_or(""));
        let number = |c: &str| (!c.is_empty()).then(|| c.parse::<f64>().unwrap());
        assert_eq!(number(row[1]), g["angle_deg"].as_f64());
        assert_eq!(number(row[4]), g["velocity_m_s"].as_f64());
        assert_eq!(number(row[14]), g["margin"].as_f64());
        assert_eq!(
            row[16],
            g["passes"]
                .as_bool()
                .map_or(String::new(), |b| b.to_string())
        );
        assert_eq!(row[17], g["stage"].as_str().unwrap_or(""));
        // the critical mode's row carries the flutter point, the others none
        let main: Vec<Vec<&str>> = lines[1..=m].iter().map(|l| cells(l)).collect();
        for (i, row) in main.iter().enumerate() {
            assert_eq!(row[0], "main");
            assert_eq!(row[3], r["modes"][i]["name"]);
            let critical = r["flutter"]["mode"] == r["modes"][i]["name"];
            if critical {
                let u: f64 = row[4].parse().unwrap();
                assert_eq!(u, r["flutter"]["velocity_m_s"].as_f64().unwrap());
                assert_eq!(row[7], r["flutter"]["kind"]);
            } else {
                assert!(row[4..8].iter().all(|c| c.is_empty()), "{row:?}");
            }
            assert_eq!(row[8].is_empty(), r["scanlan"][i].is_null());
            assert_eq!(row[14].is_empty(), !(critical && r["margin"].is_number()));
        }
        if angles > 0 {
            with_profile += 1;
            let row = cells(lines[1 + m]);
            assert_eq!(row[0], "profile");
            assert_eq!(
                row[1].parse::<f64>().unwrap(),
                r["profile"][0]["angle_deg"].as_f64().unwrap()
            );
            assert_eq!(row[2], r["profile"][0]["derivatives"]);
        }
    }
    assert!(with_profile > 0, "an example has a profile");
}

#[test]
fn invalid_result_documents_name_the_field() {
    let file = common::root().join("examples/frame-deck-stages.json");
    let good: Value = serde_json::from_str(&cli(None, &file)).unwrap();
    assert!(good["stages"].is_array());
    let edit = |f: &dyn Fn(&mut Value)| {
        let mut v = good.clone();
        f(&mut v);
        v.to_string()
    };
    type Case = (String, ErrorCode, &'static str);
    let cases: Vec<Case> = vec![
        ("[]".into(), ErrorCode::InvalidInput, ""),
        ("{".into(), ErrorCode::InvalidJson, ""),
        (
            edit(&|v| {
                v.as_object_mut().unwrap().remove("modes");
            }),
            ErrorCode::MissingField,
            "/modes",
        ),
        (
            edit(&|v| v["modes"][1]["curve"]["delta"] = json!([1])),
            ErrorCode::InvalidInput,
            "/modes/1/curve/delta",
        ),
        (
            edit(&|v| v["modes"][0]["curve"]["velocity_m_s"][2] = json!("x")),
            ErrorCode::InvalidInput,
            "/modes/0/curve/velocity_m_s/2",
        ),
        (
            edit(&|v| v["modes"][0]["name"] = json!(7)),
            ErrorCode::InvalidInput,
            "/modes/0/name",
        ),
        (
            edit(&|v| v["stages"][0]["name"] = json!(null)),
            ErrorCode::InvalidInput,
            "/stages/0/name",
        ),
        (
            edit(&|v| v["stages"] = json!({})),
            ErrorCode::InvalidInput,
            "/stages",
        ),
    ];
    for (doc, code, path) in &cases {
        let e = text::curves_csv(Some(doc)).expect_err(path);
        assert_eq!(
            (e.first().code, e.first().path.as_str()),
            (*code, *path),
            "{e}"
        );
    }
    let summary_cases: Vec<Case> = vec![
        (
            edit(&|v| v["scanlan"] = json!([null])),
            ErrorCode::InvalidInput,
            "/scanlan",
        ),
        (
            edit(&|v| v["modes"][0]["generalized_mass"] = json!("1")),
            ErrorCode::InvalidInput,
            "/modes/0/generalized_mass",
        ),
        (
            edit(&|v| v["stages"][0]["flutter"] = json!({"velocity_m_s": 1})),
            ErrorCode::MissingField,
            "/stages/0/flutter/mode",
        ),
    ];
    for (doc, code, path) in &summary_cases {
        let e = text::summary_csv(Some(doc)).expect_err(path);
        assert_eq!(
            (e.first().code, e.first().path.as_str()),
            (*code, *path),
            "{e}"
        );
    }
    assert_eq!(
        text::summary_csv(None).unwrap_err().first().code,
        ErrorCode::InvalidInput
    );
}

/// The number in CSV cell `cell`, read back.
fn number(cell: &str) -> f64 {
    cell.parse()
        .unwrap_or_else(|_| panic!("{cell:?} is not a number"))
}

#[test]
fn sensitivity_csv_from_the_result_json_equals_the_cli_byte_for_byte() {
    for file in examples() {
        let result = cli(Some("--sensitivity"), &file);
        let csv = cli(Some("--sensitivity-csv"), &file);
        assert_eq!(
            text::sensitivity_csv(Some(&result)).unwrap(),
            csv,
            "{file:?}"
        );
        let r: Value = serde_json::from_str(&result).unwrap();
        let mut lines = csv.lines();
        assert_eq!(
            lines.next(),
            Some("kind,path,set,derivative,value,d_velocity_m_s,d_frequency_hz,elasticity")
        );
        let s = &r["sensitivity"];
        let (inputs, curves) = (
            s["inputs"].as_array().unwrap(),
            s["curves"].as_array().unwrap(),
        );
        assert_eq!(
            csv.lines().count(),
            1 + inputs.len() + curves.len(),
            "{file:?}"
        );
        // the first input's row and the first curve's, read back exactly
        let row = cells(lines.next().unwrap());
        let x = &inputs[0];
        assert_eq!(&row[..4], ["input", x["path"].as_str().unwrap(), "", ""]);
        for (cell, key) in row[4..]
            .iter()
            .zip(["value", "d_velocity", "d_frequency", "elasticity"])
        {
            assert_eq!(number(cell), x[key].as_f64().unwrap(), "{file:?} {key}");
        }
        if let Some(c) = curves.first() {
            let line = csv.lines().nth(1 + inputs.len()).unwrap();
            let row = cells(line);
            assert_eq!(
                [row[0], row[1], row[2], row[3], row[4], row[6]],
                [
                    "curve",
                    "",
                    c["set"].as_str().unwrap(),
                    c["derivative"].as_str().unwrap(),
                    "",
                    ""
                ],
                "{file:?}"
            );
            assert_eq!(number(row[5]), c["d_velocity"].as_f64().unwrap());
            assert_eq!(number(row[7]), c["elasticity"].as_f64().unwrap());
        }
    }
    // no flutter in the range: no sensitivities, the header alone
    let mut v = common::load("examples/flat-plate-section.json");
    v["wind"] = json!({"u_min": 1, "u_max": 20, "u_step": 1});
    let doc = pkflutter::api::sensitivity(&v, &Default::default()).unwrap();
    assert_eq!(doc["sensitivity"], Value::Null);
    assert_eq!(
        text::sensitivity_csv(Some(&doc.to_string())).unwrap(),
        "kind,path,set,derivative,value,d_velocity_m_s,d_frequency_hz,elasticity\n"
    );
    // analyze's document has none to write
    let plain = cli(None, &examples()[0]);
    let e = text::sensitivity_csv(Some(&plain)).unwrap_err();
    assert_eq!(
        (e.problems[0].code, e.problems[0].path.as_str()),
        (ErrorCode::MissingField, "/sensitivity")
    );
}

#[test]
fn monte_carlo_csvs_from_the_json_equal_the_cli_byte_for_byte() {
    let file = common::root().join("examples/luling-like-uncertainty.json");
    let v = common::load("examples/luling-like-uncertainty.json");
    let n = v["uncertainty"]["samples"].as_u64().unwrap();
    let samples =
        pkflutter::api::uncertainty_samples(&v, &json!(0), &json!(n)).unwrap()["samples"].clone();
    // samples: the package's chunks as JSON text, one row each
    let csv = cli(Some("--samples-csv"), &file);
    assert_eq!(
        text::uncertainty_samples_csv(Some(&samples.to_string())).unwrap(),
        csv
    );
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("sample,outcome,velocity_m_s"));
    assert_eq!(csv.lines().count() as u64, 1 + n);
    let first = cells(lines.next().unwrap());
    assert_eq!(first[..2], ["0", samples[0]["outcome"].as_str().unwrap()]);
    assert_eq!(
        number(first[2]),
        samples[0]["velocity_m_s"].as_f64().unwrap()
    );
    // the histogram of analyze's own summary
    let analysed: Value = serde_json::from_str(&cli(None, &file)).unwrap();
    let summary = &analysed["uncertainty"]["monte_carlo"];
    let csv = cli(Some("--histogram-csv"), &file);
    assert_eq!(
        text::uncertainty_histogram_csv(Some(&summary.to_string())).unwrap(),
        csv
    );
    let h = &summary["histogram"];
    let counts = h["counts"].as_array().unwrap();
    assert_eq!(csv.lines().next(), Some("bin_low_m_s,bin_high_m_s,count"));
    assert_eq!(csv.lines().count(), 1 + counts.len());
    let row = cells(csv.lines().nth(2).unwrap());
    assert_eq!(
        [number(row[0]), number(row[1]), number(row[2])],
        [
            h["edges"][1].as_f64().unwrap(),
            h["edges"][2].as_f64().unwrap(),
            counts[1].as_f64().unwrap()
        ]
    );
    let total: f64 = csv.lines().skip(1).map(|l| number(cells(l)[2])).sum();
    let fluttered =
        n - summary["no_flutter"].as_u64().unwrap() - summary["below_range"].as_u64().unwrap();
    assert_eq!(
        total as u64, fluttered,
        "every sample that flutters in the range is in a bin"
    );
}

#[test]
fn monte_carlo_csvs_of_a_case_without_a_block_are_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_pkflutter"))
        .arg("--histogram-csv")
        .arg(common::root().join("examples/flat-plate-section.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing_field at /uncertainty"));
    let e = text::uncertainty_samples_csv(Some("{")).unwrap_err();
    assert_eq!(e.problems[0].code, ErrorCode::InvalidJson);
    let e = text::uncertainty_histogram_csv(None).unwrap_err();
    assert_eq!(e.problems[0].code, ErrorCode::InvalidInput);
}
