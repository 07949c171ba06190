//! Shared helpers for the integration tests.
#![allow(dead_code)]

use pkflutter::aero::FlutterSystem;
use pkflutter::case::{parse_case, parse_case_text, Case};
use pkflutter::result::Analysis;
use std::path::PathBuf;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn load(rel: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// The JSON files of a folder of the repository, sorted, as paths relative
/// to its root (`"examples/flat-plate-section.json"`).
pub fn json_files(dir: &str) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(root().join(dir))
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| format!("{dir}/{}", p.file_name().unwrap().to_string_lossy()))
        .collect();
    files.sort();
    files
}

pub fn case(rel: &str) -> Case {
    let text = std::fs::read_to_string(root().join(rel)).unwrap();
    parse_case_text(&text).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

pub fn case_with_method(v: &serde_json::Value, method: &str) -> Case {
    let mut v = v.clone();
    v["method"] = serde_json::json!(method);
    parse_case(&v).unwrap()
}

pub fn system(c: &Case) -> FlutterSystem {
    c.system(&c.structure, None)
}

pub fn run(c: &Case) -> Analysis {
    pkflutter::analyze(c, &Default::default())
        .map(|r| r.analysis)
        .unwrap()
}

/// The analysis of `case` (read from `input`) with the sensitivities of its
/// flutter point: the library's route, [`pkflutter::analyze`] then
/// [`pkflutter::analysis::add_sensitivity`].
pub fn sensitivity_of(
    case: &Case,
    input: &serde_json::Value,
) -> Result<
    (
        serde_json::Value,
        Option<pkflutter::sensitivity::Sensitivity>,
    ),
    pkflutter::Error,
> {
    let run = pkflutter::analyze(case, &Default::default())?;
    pkflutter::analysis::add_sensitivity(case, input, run.analysis)
}

pub fn rel_err(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Run the command-line program on `text` from standard input (`-`):
/// (exit status, stdout, stderr).
pub fn run_cli_stdin(text: &str) -> (Option<i32>, String, String) {
    run_cli_stdin_with(&[], text)
}

/// [`run_cli_stdin`] with the options `args` before the `-`.
pub fn run_cli_stdin_with(args: &[&str], text: &str) -> (Option<i32>, String, String) {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_pkflutter"))
        .args(args)
        .arg("-")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(text.as_bytes()).unwrap();
    drop(stdin);
    let out = child.wait_with_output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
