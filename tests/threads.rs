//! The sweep on several threads (`sweep::run_threads`, `--threads`,
//! `PKFLUTTER_THREADS`): the result document is the same text, byte for
//! byte, on 1, 2 and 3 threads, for every example and both methods (the
//! eigen solver does not fork and runs on one thread whatever is asked).

mod common;
use std::process::Command;

fn examples() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(common::root().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".json"))
        .collect();
    names.sort();
    assert!(names.len() >= 6, "{names:?}");
    names
}

/// The result document's text with the analysis on `threads` threads.
fn result_text(case: &pkflutter::case::Case, threads: usize) -> String {
    let a = pkflutter::analysis::analyze_case_on(case, threads).expect("analysis runs");
    serde_json::to_string_pretty(&a.to_json()).unwrap()
}

#[test]
fn every_example_gives_the_same_text_on_one_two_and_three_threads() {
    for name in examples() {
        let v = common::load(&format!("examples/{name}"));
        for method in ["pkf", "eigen"] {
            let case = common::case_with_method(&v, method);
            let one = result_text(&case, 1);
            for threads in [2, 3] {
                assert!(
                    result_text(&case, threads) == one,
                    "{name} ({method}) differs on {threads} threads"
                );
            }
        }
    }
}

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pkflutter"))
}

#[test]
fn cli_threads_option_and_variable_give_the_same_output() {
    let file = common::root().join("examples/suspension-bridge-parameters.json");
    let run = |args: &[&str], env: Option<&str>| {
        let mut c = bin();
        c.args(args).arg(&file).env_remove("PKFLUTTER_THREADS");
        if let Some(v) = env {
            c.env("PKFLUTTER_THREADS", v);
        }
        let out = c.output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        out.stdout
    };
    let one = run(&["--threads", "1"], None);
    assert!(one.len() > 1000);
    assert_eq!(run(&["--threads", "2"], None), one);
    assert_eq!(run(&["--threads=3"], None), one);
    assert_eq!(run(&[], Some("2")), one);
    assert_eq!(run(&[], None), one);
    // the option wins over the variable
    assert_eq!(run(&["--threads", "1"], Some("nonsense")), one);
}

#[test]
fn cli_rejects_bad_thread_counts_with_status_2() {
    let file = common::root().join("examples/flat-plate-section.json");
    for (args, env, needle) in [
        (vec!["--threads", "0"], None, "\"0\""),
        (vec!["--threads", "two"], None, "\"two\""),
        (vec!["--threads=-1"], None, "\"-1\""),
        (vec!["--threads", "100000"], None, "\"100000\""),
        (vec![], Some("0"), "PKFLUTTER_THREADS"),
        (vec![], Some("1.5"), "\"1.5\""),
        (vec![], Some(""), "PKFLUTTER_THREADS"),
    ] {
        let mut c = bin();
        c.args(&args).env_remove("PKFLUTTER_THREADS");
        if let Some(v) = env {
            c.env("PKFLUTTER_THREADS", v);
        }
        let out = c.arg(&file).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?} {env:?}: {err}");
        assert!(
            err.contains(needle) && err.contains("1 to 1024"),
            "{args:?} {env:?}: {err}"
        );
        assert!(out.stdout.is_empty());
    }
    // a missing count
    let out = bin().arg(&file).arg("--threads").output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--threads needs a number"));
}
