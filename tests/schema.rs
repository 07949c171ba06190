//! The JSON schemas in `schema/` against the parser and the result document:
//! every example case (and every complete case in `docs/case-format.md`)
//! validates against `schema/case.schema.json` and is accepted by the parser;
//! the result of `pkflutter::analyze` on each validates against
//! `schema/result.schema.json`; and inputs the parser rejects for a reason a
//! schema can express are rejected by the schema too.
#![cfg(not(target_arch = "wasm32"))]

use jsonschema::Validator;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()))
}

fn validator(name: &str) -> Validator {
    let schema = read_json(&root().join("schema").join(name));
    if let Err(e) = jsonschema::draft202012::meta::validate(&schema) {
        panic!("schema/{name} is not a valid draft 2020-12 schema: {e}");
    }
    jsonschema::draft202012::new(&schema)
        .unwrap_or_else(|e| panic!("schema/{name} does not compile: {e}"))
}

fn case_schema() -> Validator {
    validator("case.schema.json")
}

fn result_schema() -> Validator {
    validator("result.schema.json")
}

/// Every schema error, one per line, with the instance path.
fn errors(v: &Validator, doc: &Value) -> Vec<String> {
    v.iter_errors(doc)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect()
}

fn assert_valid(v: &Validator, doc: &Value, what: &str) {
    let errs = errors(v, doc);
    assert!(
        errs.is_empty(),
        "{what} does not validate:\n  {}",
        errs.join("\n  ")
    );
}

/// The example cases, sorted; new files are picked up automatically.
fn examples() -> Vec<(String, Value)> {
    let dir = root().join("examples");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("examples/ exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            (
                format!("examples/{}", p.file_name().unwrap().to_string_lossy()),
                read_json(&p),
            )
        })
        .collect()
}

/// The ```json blocks of a Markdown file that are whole cases (an object with
/// "structure" and "wind").
fn doc_cases(file: &str) -> Vec<(String, Value)> {
    doc_blocks(file, &["structure", "wind"])
}

/// The ```json blocks of a Markdown file that are objects with all of `keys`.
fn doc_blocks(file: &str, keys: &[&str]) -> Vec<(String, Value)> {
    let text = std::fs::read_to_string(root().join(file)).expect("doc exists");
    let mut out = Vec::new();
    let mut block: Option<(usize, String)> = None;
    for (n, line) in text.lines().enumerate() {
        match &mut block {
            None if line.trim_start().starts_with("```json") => {
                block = Some((n + 1, String::new()))
            }
            None => {}
            Some((start, body)) => {
                if line.trim_start().starts_with("```") {
                    let v: Value = serde_json::from_str(body).unwrap_or_else(|e| {
                        panic!("{file}: the json block at line {start} is not JSON: {e}")
                    });
                    if keys.iter().all(|k| v.get(k).is_some()) {
                        out.push((format!("{file} (block at line {start})"), v));
                    }
                    block = None;
                } else {
                    body.push_str(line);
                    body.push('\n');
                }
            }
        }
    }
    out
}

fn all_cases() -> Vec<(String, Value)> {
    let mut v = examples();
    assert!(!v.is_empty(), "examples/ has no .json case");
    let docs = doc_cases("docs/case-format.md");
    assert!(
        docs.len() >= 3,
        "docs/case-format.md should hold complete examples of the three structure kinds"
    );
    v.extend(docs);
    v
}

#[test]
fn schemas_are_valid_draft_2020_12() {
    case_schema();
    result_schema();
}

#[test]
fn every_case_validates_and_parses() {
    let schema = case_schema();
    for (name, case) in all_cases() {
        assert_valid(&schema, &case, &name);
        if let Err(e) = pkflutter::case::parse_case(&case) {
            panic!("{name} validates against the schema but the parser rejects it:\n{e}");
        }
    }
}

#[test]
fn every_result_validates() {
    let schema = result_schema();
    for (name, case) in all_cases() {
        let result = pkflutter::api::analyze(&case, &Default::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_valid(&schema, &result, &format!("the result of {name}"));
        check_curves(&result, &name);
    }
}

/// `pkflutter --sensitivity` documents (the result with `sensitivity`, an
/// object or null) validate too.
#[test]
fn every_sensitivity_document_validates() {
    let schema = result_schema();
    for (name, case) in examples() {
        let doc = pkflutter::api::sensitivity(&case, &Default::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(doc["sensitivity"].is_object(), "{name}: no sensitivity");
        assert_valid(
            &schema,
            &doc,
            &format!("the sensitivity document of {name}"),
        );
    }
    let mut none = examples()[0].1.clone();
    none["wind"]["u_max"] = json!(none["wind"]["u_min"].as_f64().unwrap() * 1.5);
    let doc = pkflutter::api::sensitivity(&none, &Default::default()).unwrap();
    assert!(doc["sensitivity"].is_null());
    assert_valid(&schema, &doc, "a sensitivity document without flutter");
}

/// The four arrays of every curve have one entry per converged speed.
fn check_curves(result: &Value, what: &str) {
    let mut structures = vec![result];
    structures.extend(result["stages"].as_array().into_iter().flatten());
    for s in structures {
        for m in s["modes"].as_array().expect("modes") {
            let c = &m["curve"];
            let n = c["velocity_m_s"].as_array().expect("velocities").len();
            for key in ["delta", "damping_ratio", "frequency_hz"] {
                assert_eq!(
                    c[key].as_array().expect("curve array").len(),
                    n,
                    "{what}: curve {key} of mode {} has a different length",
                    m["name"]
                );
            }
        }
    }
}

#[test]
fn the_result_examples_in_the_docs_validate() {
    let schema = result_schema();
    let blocks = doc_blocks("docs/results.md", &["version", "modes", "warnings"]);
    assert!(!blocks.is_empty(), "docs/results.md shows a result");
    for (name, doc) in blocks {
        assert_valid(&schema, &doc, &name);
        check_curves(&doc, &name);
    }
}

/// A small valid case used as the base of the negative cases.
fn base() -> Value {
    json!({
        "air_density": 1.25,
        "deck_width": 31.0,
        "derivatives": { "plate": { "theodorsen": {} } },
        "structure": { "section": {
            "mass": 22740, "inertia": 2470000, "derivatives": "plate",
            "modes": [
                { "name": "heave", "dof": "heave", "frequency_hz": 0.10, "damping_ratio": 0.005 },
                { "name": "torsion", "dof": "torsion", "frequency_hz": 0.278, "damping_ratio": 0.005 }
            ]
        } },
        "wind": { "u_min": 1, "u_max": 80, "u_step": 1 }
    })
}

fn table() -> Value {
    json!({ "reduced_velocity": [2, 4, 6], "H1": [-0.5, -1.5, -2.5], "A2": [0.0, -0.05, -0.1] })
}

fn modal() -> Value {
    json!({ "modal": {
        "stations": [0, 50, 100],
        "derivatives": "plate",
        "mass_per_length": 20000,
        "inertia_per_length": 2.0e6,
        "modes": [ { "name": "T1", "frequency_hz": 0.5, "damping_ratio": 0.005, "torsion": [0, 1, 0] } ]
    } })
}

fn frame() -> Value {
    json!({ "frame": {
        "nodes": [ { "x": 0, "y": 0, "z": 0 }, { "x": 10, "y": 0, "z": 0 } ],
        "members": [ { "i": 0, "j": 1, "derivatives": "plate" } ],
        "modes": [ { "name": "T1", "frequency_hz": 0.5, "damping_ratio": 0.005, "generalized_mass": 1e6,
                     "shape": [[0, 0, 0, 1, 0, 0], [0, 0, 0, 1, 0, 0]] } ]
    } })
}

/// Set the value at a JSON pointer (creating the last key), or remove it.
fn edit(mut v: Value, pointer: &str, new: Option<Value>) -> Value {
    let (parent, key) = pointer.rsplit_once('/').expect("pointer");
    let target = v
        .pointer_mut(parent)
        .unwrap_or_else(|| panic!("no {parent}"));
    match (target, new) {
        (Value::Object(m), Some(x)) => {
            m.insert(key.to_string(), x);
        }
        (Value::Object(m), None) => {
            m.remove(key);
        }
        (Value::Array(a), Some(x)) => a[key.parse::<usize>().unwrap()] = x,
        (Value::Array(a), None) => {
            a.remove(key.parse::<usize>().unwrap());
        }
        _ => panic!("{parent} is not a container"),
    }
    v
}

fn set(v: Value, pointer: &str, x: Value) -> Value {
    edit(v, pointer, Some(x))
}

fn remove(v: Value, pointer: &str) -> Value {
    edit(v, pointer, None)
}

/// Cases that the parser rejects and the schema must reject too, with the
/// error code and path the parser gives.
fn negatives() -> Vec<(&'static str, Value, &'static str, &'static str)> {
    let with_table = set(base(), "/derivatives/plate", json!({ "table": table() }));
    vec![
        (
            "misspelt top-level field",
            set(base(), "/deck_widht", json!(31.0)),
            "unknown_field",
            "/deck_widht",
        ),
        (
            "deck width missing",
            remove(base(), "/deck_width"),
            "missing_field",
            "/deck_width",
        ),
        (
            "deck width as a string",
            set(base(), "/deck_width", json!("31 m")),
            "invalid_input",
            "/deck_width",
        ),
        (
            "air density out of range",
            set(base(), "/air_density", json!(0.0)),
            "invalid_input",
            "/air_density",
        ),
        (
            "table without derivative_convention",
            with_table.clone(),
            "missing_field",
            "/derivative_convention",
        ),
        (
            "unknown convention",
            set(
                with_table.clone(),
                "/derivative_convention",
                json!("scanlan"),
            ),
            "invalid_input",
            "/derivative_convention",
        ),
        (
            "H4 in a namini1992 table",
            set(
                set(
                    with_table.clone(),
                    "/derivative_convention",
                    json!("namini1992"),
                ),
                "/derivatives/plate/table/H4",
                json!([0, 0, 0]),
            ),
            "invalid_input",
            "/derivatives/plate/table/H4",
        ),
        (
            "derivative with a star",
            set(
                set(
                    with_table.clone(),
                    "/derivative_convention",
                    json!("simiu-scanlan"),
                ),
                "/derivatives/plate/table/A2*",
                json!([0, 0, 0]),
            ),
            "unknown_field",
            "/derivatives/plate/table/A2*",
        ),
        (
            "table with one row",
            set(
                set(
                    with_table.clone(),
                    "/derivative_convention",
                    json!("simiu-scanlan"),
                ),
                "/derivatives/plate/table",
                json!({ "reduced_velocity": [4], "H1": [-1] }),
            ),
            "invalid_input",
            "/derivatives/plate/table/reduced_velocity",
        ),
        (
            "two kinds in one set",
            set(
                base(),
                "/derivatives/plate/quasi_steady",
                json!({ "cl": 0, "cd": 0.1, "cm": 0, "dcl_dalpha": 5, "dcd_dalpha": 0, "dcm_dalpha": 1 }),
            ),
            "invalid_input",
            "/derivatives/plate",
        ),
        (
            "theodorsen with a field",
            set(
                base(),
                "/derivatives/plate/theodorsen",
                json!({ "chord": 31 }),
            ),
            "unknown_field",
            "/derivatives/plate/theodorsen/chord",
        ),
        (
            "quasi_steady without dcm_dalpha",
            set(
                base(),
                "/derivatives/plate",
                json!({ "quasi_steady": { "cl": 0, "cd": 0.1, "cm": 0, "dcl_dalpha": 5, "dcd_dalpha": 0 } }),
            ),
            "missing_field",
            "/derivatives/plate/quasi_steady/dcm_dalpha",
        ),
        (
            "negative drag coefficient",
            set(
                base(),
                "/derivatives/plate",
                json!({ "quasi_steady": { "cl": 0, "cd": -0.1, "cm": 0, "dcl_dalpha": 5, "dcd_dalpha": 0, "dcm_dalpha": 1 } }),
            ),
            "invalid_input",
            "/derivatives/plate/quasi_steady/cd",
        ),
        (
            "no derivative sets",
            set(base(), "/derivatives", json!({})),
            "invalid_input",
            "/derivatives",
        ),
        (
            "two structure kinds",
            set(base(), "/structure/modal", modal()["modal"].clone()),
            "invalid_input",
            "/structure",
        ),
        (
            "damping ratio of 1",
            set(
                base(),
                "/structure/section/modes/0/damping_ratio",
                json!(1.0),
            ),
            "invalid_input",
            "/structure/section/modes/0/damping_ratio",
        ),
        (
            "damping in percent as a string",
            set(
                base(),
                "/structure/section/modes/0/damping_ratio",
                json!("0.5%"),
            ),
            "invalid_input",
            "/structure/section/modes/0/damping_ratio",
        ),
        (
            "unknown degree of freedom",
            set(base(), "/structure/section/modes/1/dof", json!("pitch")),
            "invalid_input",
            "/structure/section/modes/1/dof",
        ),
        (
            "frequency in rad/s field name",
            set(base(), "/structure/section/modes/1/omega", json!(1.7)),
            "unknown_field",
            "/structure/section/modes/1/omega",
        ),
        (
            "section without modes",
            set(base(), "/structure/section/modes", json!([])),
            "invalid_input",
            "/structure/section/modes",
        ),
        (
            "modal mode without a shape",
            set(
                base(),
                "/structure",
                remove(modal(), "/modal/modes/0/torsion"),
            ),
            "missing_field",
            "/structure/modal/modes/0",
        ),
        (
            "modal without generalized mass or mass per length",
            set(
                base(),
                "/structure",
                remove(modal(), "/modal/inertia_per_length"),
            ),
            "missing_field",
            "/structure/modal/modes/0/generalized_mass",
        ),
        (
            "modal with both derivatives and segments",
            set(
                base(),
                "/structure",
                set(
                    modal(),
                    "/modal/segments",
                    json!([{ "from": 0, "to": 100, "derivatives": "plate" }]),
                ),
            ),
            "invalid_input",
            "/structure/modal",
        ),
        (
            "frame member without a derivative set",
            set(
                base(),
                "/structure",
                remove(frame(), "/frame/members/0/derivatives"),
            ),
            "missing_field",
            "/structure/frame/members/0/derivatives",
        ),
        (
            "frame shape row of 5 values",
            set(
                base(),
                "/structure",
                set(frame(), "/frame/modes/0/shape/1", json!([0, 0, 0, 1, 0])),
            ),
            "invalid_input",
            "/structure/frame/modes/0/shape/1",
        ),
        (
            "frame node id that is an object",
            set(
                base(),
                "/structure",
                set(frame(), "/frame/nodes/0/id", json!({ "n": 0 })),
            ),
            "invalid_input",
            "/structure/frame/nodes/0/id",
        ),
        (
            "wind unit mph",
            set(base(), "/wind/unit", json!("mph")),
            "invalid_input",
            "/wind/unit",
        ),
        (
            "wind from zero",
            set(base(), "/wind/u_min", json!(0)),
            "invalid_input",
            "/wind/u_min",
        ),
        (
            "wind without a step",
            remove(base(), "/wind/u_step"),
            "missing_field",
            "/wind/u_step",
        ),
        (
            "unknown method",
            set(base(), "/method", json!("pk")),
            "invalid_input",
            "/method",
        ),
        (
            "negative design speed",
            set(base(), "/design_speed", json!(-50)),
            "invalid_input",
            "/design_speed",
        ),
        (
            "incidence beyond 90°",
            set(
                base(),
                "/incidence",
                json!([{ "angle_deg": 120, "derivatives": "plate" }]),
            ),
            "invalid_input",
            "/incidence/0/angle_deg",
        ),
        (
            "stage without a structure",
            set(base(), "/stages", json!([{ "name": "cantilever" }])),
            "missing_field",
            "/stages/0/structure",
        ),
        (
            "too many incidence angles",
            set(
                base(),
                "/incidence",
                json!(vec![json!({ "angle_deg": 0, "derivatives": "plate" }); 65]),
            ),
            "too_large",
            "/incidence",
        ),
    ]
}

#[test]
fn the_schema_rejects_what_the_parser_rejects() {
    let schema = case_schema();
    assert_valid(&schema, &base(), "the base case");
    assert!(pkflutter::case::parse_case(&base()).is_ok());
    for doc in [modal(), frame()] {
        let case = set(base(), "/structure", doc);
        assert_valid(&schema, &case, "a base variant");
        if let Err(e) = pkflutter::case::parse_case(&case) {
            panic!("a base variant is rejected: {e}");
        }
    }
    for (what, case, code, path) in negatives() {
        let err = match pkflutter::case::parse_case(&case) {
            Ok(_) => panic!("{what}: the parser accepts it"),
            Err(e) => e,
        };
        assert!(
            err.problems
                .iter()
                .any(|p| p.code.as_str() == code && p.path == path),
            "{what}: expected {code} at {path}, the parser says:\n{err}"
        );
        assert!(
            !schema.is_valid(&case),
            "{what}: the parser rejects it ({code} at {path}) but the schema accepts it"
        );
    }
}

/// Fields the parser accepts that a too-strict schema might not.
#[test]
fn the_schema_accepts_what_the_parser_accepts() {
    let schema = case_schema();
    let km_h = set(
        set(
            base(),
            "/wind",
            json!({ "u_min": 10, "u_max": 300, "u_step": 10, "unit": "km/h" }),
        ),
        "/design_speed",
        json!(150),
    );
    let with_source = set(
        set(
            set(base(), "/derivative_convention", json!("simiu-scanlan")),
            "/derivatives/box",
            json!({ "table": set(table(), "/source", json!("wind tunnel, 2024")) }),
        ),
        "/$schema",
        json!("../schema/case.schema.json"),
    );
    let segments = set(
        base(),
        "/structure",
        remove(
            set(
                modal(),
                "/modal/segments",
                json!([
                    { "from": 0, "to": 50, "derivatives": "plate", "width": 30 },
                    { "from": 50, "to": 100, "derivatives": "plate" }
                ]),
            ),
            "/modal/derivatives",
        ),
    );
    let string_ids = set(
        base(),
        "/structure",
        json!({ "frame": {
            "derivatives": "plate",
            "nodes": [ { "id": "A", "x": 0, "y": 0, "z": 0 }, { "id": 7, "x": 10, "y": 0.5, "z": 0 } ],
            "members": [ { "id": "M1", "i": "A", "j": "7", "width": 30 } ],
            "modes": [ { "frequency_hz": 0.5, "damping_ratio": 0, "generalized_mass": 1e6,
                         "shape": [[0, 0, 0, 1, 0, 0], [0, 0, 0, 1, 0, 0]] } ]
        } }),
    );
    let quasi = set(
        set(
            base(),
            "/derivatives/qs",
            json!({ "quasi_steady": { "cl": -0.1, "cd": 0.08, "cm": 0.02,
                                      "dcl_dalpha": 4.5, "dcd_dalpha": 0, "dcm_dalpha": 1.1, "rotation_lag": 0.25 } }),
        ),
        "/incidence",
        json!([{ "angle_deg": -3, "derivatives": "qs" }, { "angle_deg": 0, "derivatives": "plate" }]),
    );
    let staged = set(
        set(base(), "/stages", json!([{ "structure": modal() }])),
        "/method",
        json!("eigen"),
    );
    for (what, case) in [
        ("km/h wind and design speed", km_h),
        ("table with source and $schema", with_source),
        ("modal with segments", segments),
        ("frame with string and number ids", string_ids),
        ("quasi-steady set and incidence", quasi),
        ("stages and eigen", staged),
    ] {
        if let Err(e) = pkflutter::case::parse_case(&case) {
            panic!("{what}: the parser rejects it: {e}");
        }
        assert_valid(&schema, &case, what);
    }
}

#[test]
fn the_result_schema_rejects_malformed_results() {
    let schema = result_schema();
    let case = set(base(), "/design_speed", json!(20));
    let good = pkflutter::api::analyze(&case, &Default::default()).expect("base case runs");
    assert_valid(&schema, &good, "the base result");
    assert!(good["flutter"].is_object(), "the base case flutters");
    for (what, bad) in [
        ("without version", remove(good.clone(), "/version")),
        (
            "with an unknown field",
            set(good.clone(), "/flutter_speed", json!(1)),
        ),
        (
            "with an unknown kind",
            set(good.clone(), "/flutter/kind", json!("galloping")),
        ),
        (
            "with a string speed",
            set(good.clone(), "/flutter/velocity_m_s", json!("40")),
        ),
        (
            "with a warning without message",
            set(
                good.clone(),
                "/warnings",
                json!([{ "code": "no_flutter_in_range" }]),
            ),
        ),
        (
            "with a curve without delta",
            remove(good.clone(), "/modes/0/curve/delta"),
        ),
        (
            "with wind_m_s of two numbers",
            set(good.clone(), "/wind_m_s", json!([1, 80])),
        ),
    ] {
        assert!(
            !schema.is_valid(&bad),
            "the result schema accepts a result {what}"
        );
    }
}
