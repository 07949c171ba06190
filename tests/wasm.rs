//! The WebAssembly build computes the same numbers as the native one, through
//! the raw exports (`pkflutter::wasm`, JSON text in as UTF-8 bytes, JSON text
//! out), to 1e-12 relative.
//!
//! Run: `npm run test:wasm`, which is
//!
//! ```text
//! node js/native-results.mjs        # native CLI on every case → target/native-results.json
//! cargo test --target wasm32-unknown-unknown --test wasm   # this file, under Node
//! ```
//!
//! (the runner, `wasm-bindgen-test-runner`, is set in `.cargo/config.toml`;
//! `wasm-pack test --node -- --test wasm` works as well).
//!
//! Design. The reference numbers are never frozen in this file: the first
//! step runs the native command-line program of the same source on every
//! `examples/*.json`, `tests/data/validation/*.json` and
//! `tests/js/cases/*.json`, and writes each case's text with its result (or,
//! for an invalid case, the CLI's problem list). This file embeds that dump
//! with `include_str!`, so cargo rebuilds the test whenever the dump changes,
//! and a new example is picked up without editing anything here. A stale dump
//! can only come from skipping the first step, which the npm script never
//! does. Natively this file compiles to nothing (`cargo test` skips it).
#![cfg(target_arch = "wasm32")]

use serde_json::Value;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::{console_log, wasm_bindgen_test};

/// Written by `node js/native-results.mjs` just before this test is built.
const NATIVE: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/target/native-results.json"
));

/// Largest accepted |wasm − native| / max(|wasm|, |native|, scale), where
/// scale is 0 for a single number and, for an element of an array of
/// numbers (a curve), the largest magnitude in that array: a δ or ζ curve
/// crossing zero is compared relative to its own size, since near the
/// crossing the last-bit differences of the platforms' `sin`/`exp` (glibc
/// natively, Rust's libm in wasm) grow without bound relative to the value.
const RELATIVE: f64 = 1e-12;

fn entries() -> Vec<Value> {
    let dump: Value = serde_json::from_str(NATIVE).expect("target/native-results.json is JSON");
    let list = dump["entries"].as_array().expect("entries").clone();
    assert!(!list.is_empty(), "the native dump holds no case");
    list
}

/// Compare two documents; numbers to [`RELATIVE`]. Returns the worst
/// relative difference seen.
fn compare(got: &Value, want: &Value, path: &str, worst: &mut f64) -> Result<(), String> {
    compare_scaled(got, want, path, 0.0, worst)
}

fn compare_scaled(
    got: &Value,
    want: &Value,
    path: &str,
    scale: f64,
    worst: &mut f64,
) -> Result<(), String> {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if a != b {
                let rel = (a - b).abs() / a.abs().max(b.abs()).max(scale);
                *worst = worst.max(rel);
                if rel > RELATIVE {
                    return Err(format!(
                        "{path}: wasm {a:e} vs native {b:e} (relative difference {rel:e})"
                    ));
                }
            }
            Ok(())
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                return Err(format!(
                    "{path}: wasm has {} items, native {}",
                    a.len(),
                    b.len()
                ));
            }
            let scale = b
                .iter()
                .filter_map(Value::as_f64)
                .fold(0.0_f64, |m, x| m.max(x.abs()));
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare_scaled(x, y, &format!("{path}/{i}"), scale, worst)?;
            }
            Ok(())
        }
        (Value::Object(a), Value::Object(b)) => {
            let ka: Vec<_> = a.keys().collect();
            let kb: Vec<_> = b.keys().collect();
            if ka != kb {
                return Err(format!("{path}: wasm keys {ka:?}, native keys {kb:?}"));
            }
            for (k, x) in a {
                compare(x, &b[k], &format!("{path}/{k}"), worst)?;
            }
            Ok(())
        }
        (a, b) if a == b => Ok(()),
        (a, b) => Err(format!("{path}: wasm {a}, native {b}")),
    }
}

/// `[(code, path, message)]` of a thrown error: the JS string holding the
/// JSON array of problems.
fn problems(err: &JsValue) -> Vec<(String, String, String)> {
    let text = err.as_string().expect("the raw exports throw a string");
    problem_list(&text)
}

/// `[(code, path, message)]` of a JSON array of problems (never empty when
/// thrown).
fn problem_list(text: &str) -> Vec<(String, String, String)> {
    let list: Value = serde_json::from_str(text).expect("the problems are JSON");
    list.as_array()
        .expect("an array of problems")
        .iter()
        .map(|p| {
            let field = |k: &str| {
                p[k].as_str()
                    .unwrap_or_else(|| panic!("{k} in {p}"))
                    .to_string()
            };
            (field("code"), field("path"), field("message"))
        })
        .collect()
}

/// The CLI prints each problem as `  CODE at PATH: MESSAGE` (PATH `/` for
/// the whole document).
fn cli_problems(stderr: &str) -> Vec<(String, String, String)> {
    stderr
        .lines()
        .filter_map(|l| l.strip_prefix("  "))
        .map(|l| {
            let (code, rest) = l.split_once(" at ").expect("CODE at PATH: MESSAGE");
            let (path, message) = rest.split_once(": ").expect("PATH: MESSAGE");
            let path = if path == "/" { "" } else { path };
            (code.to_string(), path.to_string(), message.to_string())
        })
        .collect()
}

#[wasm_bindgen_test]
fn every_case_gives_the_native_result() {
    let mut worst = 0.0_f64;
    let mut analysed = 0;
    for e in entries() {
        let file = e["file"].as_str().unwrap();
        let text = e["case"].as_str().unwrap();
        // as given (a string passes through the JS layer unchanged) and as
        // the JS layer serialises an object (compact JSON.stringify)
        let compact = serde_json::to_string(&serde_json::from_str::<Value>(text).unwrap()).unwrap();
        for (how, input) in [
            ("file text", text.to_string()),
            ("serialised object", compact),
        ] {
            let got = pkflutter::wasm::analyze_text(Some(input.into_bytes()), None);
            match (&e["result"], &e["error"]) {
                (want @ Value::Object(_), _) => {
                    let got =
                        got.unwrap_or_else(|err| panic!("{file} ({how}): wasm threw {err:?}"));
                    let got: Value = serde_json::from_str(&got).expect("the result is JSON text");
                    if let Err(msg) = compare(&got, want, "", &mut worst) {
                        panic!("{file} ({how}): {msg}");
                    }
                    analysed += 1;
                }
                (_, Value::String(stderr)) => {
                    let err = got.expect_err("native rejects this case, wasm must too");
                    let want = cli_problems(stderr);
                    assert!(!want.is_empty(), "{file}: no problem in {stderr}");
                    assert_eq!(problems(&err), want, "{file} ({how})");
                }
                _ => panic!("{file}: the dump has neither result nor error"),
            }
        }
    }
    assert!(analysed > 0);
    console_log!("{analysed} analyses match native; worst relative difference {worst:e}");
}

#[wasm_bindgen_test]
fn validate_agrees_with_analyze() {
    for e in entries() {
        let list = problem_list(&pkflutter::wasm::validate_text(Some(
            e["case"].as_str().unwrap().into(),
        )));
        let valid = e["result"].is_object();
        assert_eq!(list.is_empty(), valid, "{}", e["file"]);
        if let Value::String(stderr) = &e["error"] {
            assert_eq!(list, cli_problems(stderr), "{}", e["file"]);
        }
    }
}

#[wasm_bindgen_test]
fn bad_arguments_throw_structured_errors() {
    // (JSON text of the JS argument, or None for undefined; code; path)
    let cases: Vec<(Option<&str>, &str, &str)> = vec![
        (None, "invalid_input", ""),
        (Some("null"), "invalid_input", ""),
        (Some("3"), "invalid_input", ""),
        (Some("{\"deck_width\": "), "invalid_json", ""),
        (Some(""), "invalid_json", ""),
        (Some("[]"), "invalid_input", ""),
        (Some("{\"deck_width\": 1}"), "missing_field", "/derivatives"),
    ];
    for (input, code, path) in cases {
        let err = pkflutter::wasm::analyze_text(input.map(Vec::from), None)
            .expect_err(&format!("{input:?}"));
        let all = problems(&err);
        assert_eq!(
            (all[0].0.as_str(), all[0].1.as_str()),
            (code, path),
            "{input:?}"
        );
        assert!(!all[0].2.is_empty());
        // validate reports the same first problem instead of throwing
        let listed = problem_list(&pkflutter::wasm::validate_text(input.map(Vec::from)));
        assert_eq!(listed[0], all[0], "{input:?}");
    }
    let err = pkflutter::wasm::analyze_text(Some("{\n \"a\": }".into()), None).unwrap_err();
    assert!(
        problems(&err)[0].2.contains("line 2 column"),
        "{:?}",
        problems(&err)
    );
}

#[wasm_bindgen_test]
fn every_raw_export_reads_and_writes_text() {
    use pkflutter::wasm::*;
    let s = |x: &str| Some(Vec::from(x));
    let table = theodorsen_table_text(s("[2, 4, 8]"), s("\"namini1992\"")).expect("table");
    let t: Value = serde_json::from_str(&table).unwrap();
    let rv: Vec<f64> = serde_json::from_value(t["reduced_velocity"].clone()).unwrap();
    assert_eq!(rv, [2.0, 4.0, 8.0]);
    let back = convert_table_text(s(&table), s("\"namini1992\""), s("\"simiu-scanlan\""));
    let back: Value = serde_json::from_str(&back.expect("converted")).unwrap();
    let a2 = |v: &Value| v["A2"][1].as_f64().unwrap();
    assert!((a2(&back) - 2.0 * a2(&t)).abs() < 1e-12 * a2(&back).abs());
    let parsed = parse_table_text(s("\"U/NB\\tH1*\\n2\\t-1\\n4\\t-2\\n\""), None).expect("parsed");
    let parsed: Value = serde_json::from_str(&parsed).unwrap();
    assert_eq!(parsed["table"]["H1"], serde_json::json!([-1.0, -2.0]));
    assert_eq!(parsed["delimiter"], "\t");
    // (argument, expected path)
    let bad: Vec<(Result<String, JsValue>, &str)> = vec![
        (
            theodorsen_table_text(None, s("\"namini1992\"")),
            "/reduced_velocities",
        ),
        (
            theodorsen_table_text(s("[2, 4"), s("\"namini1992\"")),
            "/reduced_velocities",
        ),
        (theodorsen_table_text(s("[2, 4]"), s("1992")), "/convention"),
        (theodorsen_table_text(s("[2, 4]"), None), "/convention"),
        (
            convert_table_text(s(&table), s("\"simiu\""), s("\"namini1992\"")),
            "/from",
        ),
        (
            convert_table_text(s(&table), s("\"namini1992\""), s("null")),
            "/to",
        ),
        (parse_table_text(s("5"), None), "/text"),
        (parse_table_text(None, None), "/text"),
        (parse_table_text(s("\"x\""), s("[]")), "/options"),
        (
            parse_table_text(s("\"x\""), s("{\"decimalComma\": \"yes\"}")),
            "/options/decimalComma",
        ),
        (
            parse_table_text(s("\"x\""), s("{\"decimal_comma\": true}")),
            "/options/decimal_comma",
        ),
    ];
    for (i, (got, path)) in bad.into_iter().enumerate() {
        let err = got.expect_err(path);
        assert_eq!(problems(&err)[0].1, path, "case {i}");
    }
    let e = &entries()[0];
    let case = e["case"].as_str().unwrap();
    let scanlan: Value =
        serde_json::from_str(&scanlan_criterion_text(s(case)).expect("scanlan")).unwrap();
    if let Value::Object(result) = &e["result"] {
        assert_eq!(
            scanlan.as_array().map(Vec::len),
            result["scanlan"].as_array().map(Vec::len)
        );
    }
    assert_eq!(version(), env!("CARGO_PKG_VERSION"));
}

/// Bytes that are not UTF-8 (which the JS layer never passes: TextEncoder
/// writes UTF-8) are an `invalid_input` naming the argument, at its path,
/// thrown as any problem is (listed by `validateText`), never a trap; and
/// they are found before any other argument is read.
#[wasm_bindgen_test]
fn bytes_that_are_not_utf8_are_a_problem_of_their_argument() {
    use pkflutter::wasm::*;
    // "Tórsion" in Latin-1: 0xF3 is no UTF-8 continuation of what precedes
    let latin1: &[u8] = b"{\"name\": \"T\xf3rsion\"}";
    let bad = || Some(latin1.to_vec());
    let s = |x: &str| Some(Vec::from(x));
    // (export's answer, name in the message, path)
    let calls: Vec<(Result<String, JsValue>, &str, &str)> = vec![
        (analyze_text(bad(), None), "the case", ""),
        (sensitivity_text(bad(), None), "the case", ""),
        (analyze_text(s("{}"), bad()), "options", "/options"),
        (bridge_modes_text(bad()), "the case", ""),
        (scanlan_criterion_text(bad()), "the case", ""),
        (
            theodorsen_table_text(bad(), s("\"namini1992\"")),
            "reducedVelocities",
            "/reduced_velocities",
        ),
        (
            theodorsen_table_text(s("[2]"), bad()),
            "convention",
            "/convention",
        ),
        (
            convert_table_text(bad(), s("\"namini1992\""), s("\"namini1992\"")),
            "the table",
            "",
        ),
        (convert_table_text(s("{}"), bad(), None), "from", "/from"),
        (convert_table_text(s("{}"), None, bad()), "to", "/to"),
        (parse_table_text(bad(), None), "text", "/text"),
        (parse_table_text(None, bad()), "options", "/options"),
        (derivative_curves_text(bad(), None), "the case", ""),
        (derivative_curves_text(None, bad()), "options", "/options"),
        (curves_csv_text(bad()), "the result", ""),
        (summary_csv_text(bad()), "the result", ""),
        (mechanism_csv_text(bad()), "the result", ""),
        (parse_shapes_text(bad(), None), "text", "/text"),
        (parse_shapes_text(None, bad()), "options", "/options"),
        (import_frame_text(bad()), "text", "/text"),
        (uncertainty_samples_text(bad(), None, None), "the case", ""),
        (
            uncertainty_samples_text(None, bad(), None),
            "start",
            "/start",
        ),
        (
            uncertainty_samples_text(None, None, bad()),
            "count",
            "/count",
        ),
        (uncertainty_summary_text(bad(), None), "the case", ""),
        (uncertainty_summary_text(None, bad()), "samples", "/samples"),
        (sensitivity_csv_text(bad()), "the result", ""),
        (uncertainty_fosm_text(bad()), "the case", ""),
        (uncertainty_samples_csv_text(bad()), "samples", ""),
        (uncertainty_histogram_csv_text(bad()), "the summary", ""),
    ];
    let want = |name: &str, path: &str| {
        (
            "invalid_input".to_string(),
            path.to_string(),
            format!(
                "{name} is not UTF-8 text (its bytes are valid UTF-8 up to offset 11 of 19); \
                 the JS layer must pass TextEncoder.encode(text)"
            ),
        )
    };
    assert_eq!(latin1.len(), 19);
    for (i, (got, name, path)) in calls.into_iter().enumerate() {
        let err = got.expect_err(&format!("call {i} ({path})"));
        assert_eq!(problems(&err), [want(name, path)], "call {i}");
    }
    assert_eq!(problem_list(&validate_text(bad())), [want("the case", "")]);
    // the same text as UTF-8 is read (and is a case with problems of its own)
    let utf8 = "{\"name\": \"T\u{f3}rsion\"}";
    let err = analyze_text(s(utf8), None).unwrap_err();
    assert_ne!(problems(&err)[0].2, want("the case", "").2);
}

/// The numbers of a CSV row after the first `text_columns` cells.
fn row_numbers(line: &str, text_columns: usize) -> Vec<f64> {
    line.split(',')
        .skip(text_columns)
        .map(|c| c.parse().unwrap_or_else(|_| panic!("{c} in {line}")))
        .collect()
}

#[wasm_bindgen_test]
fn csv_exports_of_the_native_results_read_back_exactly() {
    let mut files = 0;
    for e in entries() {
        let Value::Object(_) = &e["result"] else {
            continue;
        };
        let result = serde_json::to_string(&e["result"]).unwrap();
        let csv = pkflutter::wasm::curves_csv_text(Some(result.clone().into_bytes()))
            .expect("curves CSV");
        let mut lines = csv.lines();
        assert_eq!(
            lines.next(),
            Some("structure,mode,velocity_m_s,velocity_km_h,delta,damping_ratio,frequency_hz")
        );
        // the main structure's rows come first, mode by mode, point by point
        let mut rows = lines.filter(|l| l.starts_with("main,"));
        for m in e["result"]["modes"].as_array().unwrap() {
            let c = &m["curve"];
            for k in 0..c["velocity_m_s"].as_array().unwrap().len() {
                let got = row_numbers(rows.next().expect("a row per point"), 2);
                let want: Vec<f64> = ["velocity_m_s", "delta", "damping_ratio", "frequency_hz"]
                    .iter()
                    .map(|key| c[key][k].as_f64().unwrap())
                    .collect();
                assert_eq!([got[0], got[2], got[3], got[4]], want[..], "{}", e["file"]);
                assert_eq!(got[1], want[0] * 3.6);
            }
        }
        let summary =
            pkflutter::wasm::summary_csv_text(Some(result.into_bytes())).expect("summary CSV");
        let modes = e["result"]["modes"].as_array().unwrap().len();
        let angles = e["result"]["profile"].as_array().map_or(0, Vec::len);
        assert!(
            summary.lines().count() > modes * (1 + angles),
            "{}",
            e["file"]
        );
        if let Some(u) = e["result"]["flutter"]["velocity_m_s"].as_f64() {
            let critical = summary
                .lines()
                .find(|l| l.starts_with("main,") && !l.split(',').nth(4).unwrap().is_empty())
                .expect("the critical mode's row");
            assert_eq!(
                critical.split(',').nth(4).unwrap().parse::<f64>().unwrap(),
                u
            );
        }
        files += 1;
    }
    assert!(files > 0);
    let err = pkflutter::wasm::curves_csv_text(Some("{\"modes\": 3}".into())).unwrap_err();
    assert_eq!(problems(&err)[0].1, "/modes");
}

#[wasm_bindgen_test]
fn derivative_curves_shapes_and_frames_through_the_raw_exports() {
    use pkflutter::wasm::*;
    let mut sets = 0;
    for e in entries() {
        let Value::Object(_) = &e["result"] else {
            continue;
        };
        let case: Value = serde_json::from_str(e["case"].as_str().unwrap()).unwrap();
        let out = derivative_curves_text(Some(e["case"].as_str().unwrap().into()), None)
            .unwrap_or_else(|err| panic!("{}: {err:?}", e["file"]));
        let out: Value = serde_json::from_str(&out).unwrap();
        let names: Vec<&String> = case["derivatives"].as_object().unwrap().keys().collect();
        let got: Vec<&str> = out["sets"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["set"].as_str().unwrap())
            .collect();
        assert_eq!(got, names, "{}", e["file"]);
        for s in out["sets"].as_array().unwrap() {
            let n = s["reduced_velocity"].as_array().unwrap().len();
            assert!(n >= 100);
            for d in s["derivatives"].as_array().unwrap() {
                assert_eq!(d["values"].as_array().unwrap().len(), n);
            }
            sets += 1;
        }
        assert!(
            out["reached"].is_array(),
            "{}: a valid case reaches a range",
            e["file"]
        );
    }
    assert!(sets > 0);
    let err = derivative_curves_text(
        Some("{\"derivatives\": {}}".into()),
        Some("{\"set\": \"x\"}".into()),
    )
    .unwrap_err();
    assert_eq!(
        problems(&err)[0],
        (
            "unknown_reference".into(),
            "/options/set".into(),
            problems(&err)[0].2.clone()
        )
    );

    let shapes = parse_shapes_text(
        Some("\"x;m:heave;m:torsion\\n0;0;0\\n1;0,5;\u{2212}0,25\\n\"".into()),
        None,
    )
    .expect("shapes");
    let shapes: Value = serde_json::from_str(&shapes).unwrap();
    assert_eq!(shapes["modes"][0]["torsion"][1].as_f64(), Some(-0.25));
    assert_eq!(shapes["decimalComma"], true);
    let err = parse_shapes_text(Some("\"x;m:bend\\n0;0\\n1;1\\n\"".into()), None).unwrap_err();
    assert_eq!(problems(&err)[0].1, "/header/1");
    let err = parse_shapes_text(Some("[]".into()), None).unwrap_err();
    assert_eq!(problems(&err)[0].1, "/text");

    let frame = import_frame_text(Some(
        "\"{\\\"structure\\\": {\\\"frame\\\": {\\\"nodes\\\": []}}}\"".into(),
    ))
    .expect("frame");
    assert_eq!(frame, "{\"frame\":{\"nodes\":[]}}");
    let err = import_frame_text(Some("\"{\\\"nodes\\\": \"".into())).unwrap_err();
    assert_eq!(problems(&err)[0].0, "invalid_json");
}

/// Every number of `got` and `want` the same f64, bit for bit (the dump
/// went through JSON.parse/JSON.stringify, which writes 0.0 as 0, so the
/// texts may differ where the numbers do not).
fn same_bits(got: &Value, want: &Value, path: &str) -> Result<(), String> {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if a.to_bits() == b.to_bits() {
                Ok(())
            } else {
                Err(format!("{path}: wasm {a:e}, native {b:e}"))
            }
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => a
            .iter()
            .zip(b)
            .enumerate()
            .try_for_each(|(i, (x, y))| same_bits(x, y, &format!("{path}/{i}"))),
        (Value::Object(a), Value::Object(b)) if a.len() == b.len() => {
            a.iter().try_for_each(|(k, x)| {
                let y = b
                    .get(k)
                    .ok_or_else(|| format!("{path}/{k}: not in native"))?;
                same_bits(x, y, &format!("{path}/{k}"))
            })
        }
        (a, b) if a == b => Ok(()),
        (a, b) => Err(format!("{path}: wasm {a}, native {b}")),
    }
}

/// The Monte Carlo samples of every case with an `uncertainty` block,
/// computed here in three chunks through the raw exports and summarized, give
/// the summary of this build's own `analyze` and the native result's
/// `uncertainty.monte_carlo`, every number bit for bit: the random draws are
/// the same bits on both targets (ChaCha20, pure-Rust `libm`), and so, on
/// these cases, are the flutter speeds computed from them.
#[wasm_bindgen_test]
fn monte_carlo_samples_are_the_native_ones_bit_for_bit() {
    let mut checked = 0;
    for e in entries() {
        let text = e["case"].as_str().unwrap();
        let case: Value = serde_json::from_str(text).unwrap();
        let Some(n) = case["uncertainty"]["samples"].as_u64() else {
            continue;
        };
        let file = e["file"].as_str().unwrap();
        let want = &e["result"]["uncertainty"]["monte_carlo"];
        assert!(want.is_object(), "{file}: native gives no summary");
        let mut samples = Vec::new();
        for (start, count) in [(0, n / 3), (n / 3, n / 2 - n / 3), (n / 2, n - n / 2)] {
            let chunk = pkflutter::wasm::uncertainty_samples_text(
                Some(text.into()),
                Some(start.to_string().into_bytes()),
                Some(count.to_string().into_bytes()),
            )
            .unwrap_or_else(|err| panic!("{file}: {err:?}"));
            let chunk: Value = serde_json::from_str(&chunk).unwrap();
            samples.extend(chunk["samples"].as_array().unwrap().iter().cloned());
        }
        let got = pkflutter::wasm::uncertainty_summary_text(
            Some(text.into()),
            Some(Value::Array(samples.clone()).to_string().into_bytes()),
        )
        .unwrap_or_else(|err| panic!("{file}: {err:?}"));
        let got: Value = serde_json::from_str(&got).unwrap();
        let own: Value =
            serde_json::from_str(&pkflutter::wasm::analyze_text(Some(text.into()), None).unwrap())
                .unwrap();
        assert_eq!(
            got, own["uncertainty"]["monte_carlo"],
            "{file}: chunks vs analyze"
        );
        if let Err(msg) = same_bits(&got, want, "") {
            panic!("{file}: {msg}");
        }
        // the CSVs of those samples and of that summary: the native ones'
        // bytes, since the numbers are the same bits
        let csv =
            |text: Result<String, JsValue>| text.unwrap_or_else(|err| panic!("{file}: {err:?}"));
        let native_samples = pkflutter::api::text::uncertainty_samples_csv(Some(
            &Value::Array(samples.clone()).to_string(),
        ))
        .unwrap();
        assert_eq!(
            csv(pkflutter::wasm::uncertainty_samples_csv_text(Some(
                Value::Array(samples).to_string().into_bytes()
            ))),
            native_samples,
            "{file}"
        );
        assert_eq!(
            csv(pkflutter::wasm::uncertainty_histogram_csv_text(Some(
                got.to_string().into_bytes()
            ))),
            pkflutter::api::text::uncertainty_histogram_csv(Some(&want.to_string())).unwrap(),
            "{file}"
        );
        // the first-order estimate alone: this build's analyze's, and the
        // native one's to the analysis's tolerance
        let fosm: Value = serde_json::from_str(&csv(pkflutter::wasm::uncertainty_fosm_text(Some(
            text.into(),
        ))))
        .unwrap();
        assert_eq!(fosm["fosm"], own["uncertainty"]["fosm"], "{file}");
        assert_eq!(
            fosm["flutter_velocity_m_s"], own["flutter"]["velocity_m_s"],
            "{file}"
        );
        let mut worst = 0.0;
        if let Err(msg) = compare(
            &fosm["fosm"],
            &e["result"]["uncertainty"]["fosm"],
            "/fosm",
            &mut worst,
        ) {
            panic!("{file}: {msg}");
        }
        checked += 1;
    }
    assert!(checked > 0, "no case with an uncertainty block in the dump");
    console_log!("{checked} Monte Carlo runs match native bit for bit");
}
