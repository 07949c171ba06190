//! The catalogue of bad input in `tests/data/invalid/` (format in its
//! README.md): every file must be rejected by `parse_case_text`, by
//! `api::validate` and by the command-line program (exit status 2), with the
//! expected code and JSON pointer first and a message that names the field,
//! the value and what was expected.

mod common;

use pkflutter::api;
use pkflutter::case::parse_case_text;
use pkflutter::error::Problem;
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::PathBuf;

struct Entry {
    name: String,
    /// The text fed to the parser.
    text: String,
    /// The case as JSON, when it is JSON (not raw text).
    json: Option<Value>,
    code: String,
    path: String,
    contains: Vec<String>,
    also: Vec<(String, String)>,
}

fn catalogue_dir() -> PathBuf {
    common::root().join("tests/data/invalid")
}

fn catalogue() -> Vec<Entry> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(catalogue_dir())
        .expect("tests/data/invalid exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|f| {
            let name = f.file_stem().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&f).unwrap();
            let v: Value =
                serde_json::from_str(&text).unwrap_or_else(|e| panic!("{name}: not JSON: {e}"));
            let e = &v["expect"];
            let s = |x: &Value, what: &str| {
                x.as_str()
                    .unwrap_or_else(|| panic!("{name}: {what} must be a string"))
                    .to_string()
            };
            assert!(v["description"].is_string(), "{name}: needs a description");
            let (text, json) = match &v["case"] {
                Value::String(raw) => (raw.clone(), None),
                other => (other.to_string(), Some(other.clone())),
            };
            Entry {
                code: s(&e["code"], "expect.code"),
                path: s(&e["path"], "expect.path"),
                contains: e["message_contains"]
                    .as_array()
                    .unwrap_or_else(|| panic!("{name}: expect.message_contains"))
                    .iter()
                    .map(|x| s(x, "message_contains[]"))
                    .collect(),
                also: e["also"]
                    .as_array()
                    .map(|a| {
                        a.iter()
                            .map(|x| (s(&x["code"], "also.code"), s(&x["path"], "also.path")))
                            .collect()
                    })
                    .unwrap_or_default(),
                name,
                text,
                json,
            }
        })
        .collect()
}

/// Check a problem list against an entry; the reasons it does not match.
fn check(entry: &Entry, problems: &[Problem], via: &str) -> Vec<String> {
    let mut bad = Vec::new();
    let Some(first) = problems.first() else {
        return vec![format!("{}: {via} accepted the case", entry.name)];
    };
    if first.code.as_str() != entry.code || first.path != entry.path {
        bad.push(format!(
            "{}: {via} first problem is {first}, expected {} at {}",
            entry.name, entry.code, entry.path
        ));
    }
    for c in &entry.contains {
        if !first.message.contains(c.as_str()) {
            bad.push(format!(
                "{}: {via} message {:?} lacks {c:?}",
                entry.name, first.message
            ));
        }
    }
    for (code, path) in &entry.also {
        if !problems
            .iter()
            .any(|p| p.code.as_str() == code && &p.path == path)
        {
            bad.push(format!(
                "{}: {via} does not also report {code} at {path}: {problems:?}",
                entry.name
            ));
        }
    }
    for p in problems {
        if p.message.trim().is_empty() {
            bad.push(format!("{}: {via} empty message for {p}", entry.name));
        }
        if !p.path.is_empty() && !p.path.starts_with('/') {
            bad.push(format!(
                "{}: {via} path {:?} is no pointer",
                entry.name, p.path
            ));
        }
    }
    bad
}

#[test]
fn catalogue_is_rejected_by_the_library_with_code_path_and_message() {
    let entries = catalogue();
    assert!(entries.len() >= 100, "only {} entries", entries.len());
    let mut bad = Vec::new();
    for e in &entries {
        match parse_case_text(&e.text) {
            Ok(_) => bad.push(format!("{}: parse_case_text accepted it", e.name)),
            Err(err) => bad.extend(check(e, &err.problems, "parse_case_text")),
        }
        if let Some(v) = &e.json {
            bad.extend(check(e, &api::validate(v), "api::validate"));
            // analyze goes through the same parser
            match api::analyze(v, &Default::default()) {
                Ok(_) => bad.push(format!("{}: api::analyze accepted it", e.name)),
                Err(err) => bad.extend(check(e, &err.problems, "api::analyze")),
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn catalogue_exits_2_from_the_program_naming_code_and_path() {
    let mut bad = Vec::new();
    for e in catalogue() {
        let (status, stdout, stderr) = common::run_cli_stdin(&e.text);
        if status != Some(2) {
            bad.push(format!("{}: exit status {status:?}, expected 2", e.name));
        }
        if !stdout.is_empty() {
            bad.push(format!("{}: printed a result on stdout", e.name));
        }
        let path = if e.path.is_empty() { "/" } else { &e.path };
        let line = format!("{} at {path}: ", e.code);
        if !stderr.contains(&line) {
            bad.push(format!("{}: stderr lacks {line:?}:\n{stderr}", e.name));
        }
        for c in &e.contains {
            if !stderr.contains(c.as_str()) {
                bad.push(format!("{}: stderr lacks {c:?}", e.name));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} mismatches:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// The classes the issue asks for are all present, and every input error code
/// is exercised.
#[test]
fn catalogue_covers_the_classes_of_bad_input() {
    let entries = catalogue();
    let names: BTreeSet<&str> = entries.iter().map(|e| e.name.as_str()).collect();
    let required = [
        "deck-width-missing",
        "deck-width-zero",
        "deck-width-negative",
        "air-density-zero",
        "mass-zero",
        "mass-negative",
        "inertia-zero",
        "frequency-zero",
        "frequency-negative",
        "damping-negative",
        "deck-width-string",
        "deck-width-null",
        "deck-width-huge",
        "rv-decreasing",
        "rv-duplicate",
        "rv-one-row",
        "column-short",
        "derivative-unknown",
        "set-unknown",
        "convention-unknown",
        "dof-unknown",
        "shape-short",
        "member-zero-length",
        "member-unknown-node",
        "wind-reversed",
        "wind-step-zero",
        "wind-too-many-speeds",
        "text-not-json",
        "text-empty",
        "case-empty-object",
    ];
    let missing: Vec<&&str> = required.iter().filter(|r| !names.contains(**r)).collect();
    assert!(missing.is_empty(), "catalogue lacks {missing:?}");
    let codes: BTreeSet<&str> = entries.iter().map(|e| e.code.as_str()).collect();
    for code in [
        "invalid_json",
        "invalid_input",
        "missing_field",
        "unknown_field",
        "unknown_reference",
        "too_large",
    ] {
        assert!(codes.contains(code), "no catalogue entry has code {code}");
    }
    let readme = std::fs::read_to_string(catalogue_dir().join("README.md")).unwrap();
    assert!(readme.contains("message_contains"));
}

/// `null` for an optional field means "absent": the default is taken and the
/// case is valid (docs/case-format.md, General rules).
#[test]
fn null_for_an_optional_field_takes_its_default() {
    let mut v = common::load("examples/flat-plate-section.json");
    v["air_density"] = Value::Null;
    v["name"] = Value::Null;
    v["method"] = Value::Null;
    v["wind"]["unit"] = Value::Null;
    v["structure"]["section"]["modes"][0]["name"] = Value::Null;
    let c = pkflutter::case::parse_case(&v).unwrap();
    assert_eq!(c.air_density, 1.25);
    assert_eq!(c.name, None);
    assert_eq!(c.method, pkflutter::solver::Method::Pkf);
    let pkflutter::case::Structure::Section(s) = &c.structure else {
        panic!()
    };
    assert_eq!(s.modes[0].0.name, "mode 1");
}

/// A UTF-8 byte-order mark (Windows editors) is not an error.
#[test]
fn byte_order_mark_is_accepted() {
    let text =
        std::fs::read_to_string(common::root().join("examples/flat-plate-section.json")).unwrap();
    let with_bom = format!("\u{feff}{text}");
    let c = parse_case_text(&with_bom).unwrap();
    assert_eq!(c.deck_width, 31.0);
    let (status, _, stderr) = common::run_cli_stdin(&with_bom);
    assert_eq!(status, Some(0), "{stderr}");
}

/// All problems come together, each with its own pointer.
#[test]
fn every_problem_is_listed_at_once() {
    let mut v = common::load("examples/flat-plate-section.json");
    v["deck_width"] = serde_json::json!(-1);
    v["structure"]["section"]["modes"][1]["damping_ratio"] = serde_json::json!(-0.1);
    v["wind"]["u_step"] = serde_json::json!(0);
    let paths: Vec<String> = api::validate(&v).into_iter().map(|p| p.path).collect();
    assert_eq!(
        paths,
        [
            "/deck_width",
            "/structure/section/modes/1/damping_ratio",
            "/wind/u_step"
        ]
    );
}
