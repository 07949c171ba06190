//! The time guard is a choice of the run (`Options::max_run_seconds`), not
//! a property of the case: a case whose run would take hours is valid input
//! (the reader accepts it, `validate` finds nothing), and the run refuses it
//! with `too_large`, naming the field to change, only when a limit is given.
//! The cases are in `tests/data/run-guard/` (the format of
//! `tests/data/invalid/`).

mod common;

use pkflutter::analysis::PAGE_RUN_SECONDS;
use pkflutter::api;
use pkflutter::case::parse_case;
use pkflutter::{ErrorCode, Options};
use serde_json::{json, Value};

fn guarded(limit: f64) -> Options {
    Options {
        max_run_seconds: Some(limit),
        ..Default::default()
    }
}

/// Each case of the folder: (name, case, expected path, words of the message).
fn cases() -> Vec<(String, Value, String, Vec<String>)> {
    let dir = common::root().join("tests/data/run-guard");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/data/run-guard exists")
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 2, "{files:?}");
    files
        .iter()
        .map(|f| {
            let v: Value = serde_json::from_str(&std::fs::read_to_string(f).unwrap()).unwrap();
            let words = v["expect"]["message_contains"]
                .as_array()
                .unwrap()
                .iter()
                .map(|w| w.as_str().unwrap().to_string())
                .collect();
            assert_eq!(v["expect"]["code"], "too_large");
            (
                f.file_name().unwrap().to_string_lossy().into_owned(),
                v["case"].clone(),
                v["expect"]["path"].as_str().unwrap().to_string(),
                words,
            )
        })
        .collect()
}

#[test]
fn a_run_of_hours_is_valid_input_and_refused_only_under_a_time_limit() {
    for (name, case, path, words) in cases() {
        assert!(parse_case(&case).is_ok(), "{name}: the reader refused it");
        assert_eq!(api::validate(&case), vec![], "{name}");
        let e = api::analyze(&case, &guarded(PAGE_RUN_SECONDS)).unwrap_err();
        let first = &e.problems[0];
        assert_eq!(
            (first.code, first.path.as_str()),
            (ErrorCode::TooLarge, path.as_str()),
            "{name}: {e}"
        );
        for w in &words {
            assert!(
                first.message.contains(w.as_str()),
                "{name}: {:?} lacks {w:?}",
                first.message
            );
        }
        assert!(
            first.message.contains("at most about 60 s"),
            "{}",
            first.message
        );
    }
}

#[test]
fn the_guard_refuses_only_when_the_estimate_exceeds_its_limit() {
    let v = common::load("examples/flat-plate-section.json");
    // a limit far below any run: refused, naming the wind step
    let e = api::analyze(&v, &guarded(1e-9)).unwrap_err();
    assert_eq!(e.problems[0].code, ErrorCode::TooLarge, "{e}");
    assert_eq!(e.problems[0].path, "/wind/u_step", "{e}");
    // a limit above it, and no limit: the same result as the default run
    let free = api::analyze(&v, &Options::default()).unwrap();
    assert_eq!(api::analyze(&v, &guarded(PAGE_RUN_SECONDS)).unwrap(), free);
}

#[test]
fn a_monte_carlo_run_too_large_is_refused_at_the_sample_count() {
    let mut v = common::load("examples/luling-like-profile.json");
    v["uncertainty"] = json!({"samples": 100000});
    assert!(parse_case(&v).is_ok());
    let e = api::analyze(&v, &guarded(PAGE_RUN_SECONDS)).unwrap_err();
    let first = &e.problems[0];
    assert_eq!(
        (first.code, first.path.as_str()),
        (ErrorCode::TooLarge, "/uncertainty/samples")
    );
    assert!(
        first.message.contains("100000 samples") && first.message.contains("at most about"),
        "{}",
        first.message
    );
}

#[test]
fn the_program_refuses_under_max_run_seconds_with_status_2() {
    for (name, case, path, _) in cases() {
        let text = serde_json::to_string(&case).unwrap();
        let (status, stdout, stderr) =
            common::run_cli_stdin_with(&["--max-run-seconds", "60", "--summary-csv"], &text);
        assert_eq!(status, Some(2), "{name}: {stderr}");
        assert!(stdout.is_empty(), "{name}");
        assert!(
            stderr.contains(&format!("too_large at {path}: ")),
            "{name}: {stderr}"
        );
    }
    for bad in ["0", "-1", "x", "inf"] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_pkflutter"))
            .args(["--max-run-seconds", bad, "examples/flat-plate-section.json"])
            .current_dir(common::root())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "--max-run-seconds {bad}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("--max-run-seconds"));
    }
}

#[test]
fn run_options_as_json_name_the_field_that_is_wrong() {
    let read = |v: Value| Options::from_json(Some(&v), "/options");
    assert_eq!(read(json!(null)).unwrap(), Options::default());
    assert_eq!(
        read(json!({"threads": 2, "method": "eigen", "max_run_seconds": 60})).unwrap(),
        Options {
            threads: Some(2),
            method: Some(pkflutter::solver::Method::Eigen),
            max_run_seconds: Some(60.0),
            monte_carlo_samples: None,
        }
    );
    for (bad, path) in [
        (json!({"threads": 0}), "/options/threads"),
        (json!({"threads": 1.5}), "/options/threads"),
        (json!({"threads": 5000}), "/options/threads"),
        (json!({"method": "newton"}), "/options/method"),
        (json!({"max_run_seconds": -1}), "/options/max_run_seconds"),
        (json!({"max_run_second": 60}), "/options/max_run_second"),
        (json!([1]), "/options"),
    ] {
        let e = read(bad.clone()).unwrap_err();
        assert_eq!(e.problems[0].path, path, "{bad}: {e}");
    }
}

#[test]
fn the_method_option_solves_with_that_method() {
    let v = common::load("examples/flat-plate-section.json");
    let mut eigen_case = v.clone();
    eigen_case["method"] = json!("eigen");
    let by_option = api::analyze(
        &v,
        &Options {
            method: Some(pkflutter::solver::Method::Eigen),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(
        by_option,
        api::analyze(&eigen_case, &Options::default()).unwrap()
    );
    assert_ne!(by_option, api::analyze(&v, &Options::default()).unwrap());
}
