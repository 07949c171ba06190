//! The command-line program: result JSON, CSV, and exit status 2 with a
//! message naming the field on invalid input.

mod common;
use std::io::Write;
use std::process::{Command, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pkflutter"))
}

#[test]
fn prints_result_json() {
    let out = bin()
        .arg(common::root().join("examples/flat-plate-section.json"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let u = v["flutter"]["velocity_m_s"].as_f64().unwrap();
    assert!((u - 76.687523).abs() < 1e-4);
}

#[test]
fn prints_csv_curves() {
    let out = bin()
        .arg("--csv")
        .arg(common::root().join("examples/flat-plate-section.json"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "structure,mode,velocity_m_s,velocity_km_h,delta,damping_ratio,frequency_hz"
    );
    assert!(lines.next().unwrap().starts_with("main,heave,1,3.6,"));
}

fn run_stdin(text: &str) -> (i32, String) {
    let mut child = bin()
        .arg("-")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn invalid_input_exits_2_naming_the_field() {
    let mut v = common::load("examples/flat-plate-section.json");
    v["deck_width"] = serde_json::json!(-3);
    let (code, err) = run_stdin(&v.to_string());
    assert_eq!(code, 2);
    assert!(
        err.contains("/deck_width") && err.contains("-3") && err.contains("expected"),
        "{err}"
    );
}

#[test]
fn text_that_is_not_json_exits_2() {
    let (code, err) = run_stdin("{ \"deck_width\": 3,");
    assert_eq!(code, 2);
    assert!(
        err.contains("invalid_json") && err.contains("line"),
        "{err}"
    );
}
