//! A Monte Carlo run split across machines (docs/cluster.md): parts
//! written by `pkflutter --samples START:COUNT` and merged by
//! `pkflutter --merge-samples` give the document of one run, byte for byte;
//! missing, duplicated and foreign samples are refused, naming them.

mod common;

use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pkflutter"))
}

/// A scratch folder of this test's own.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pkflutter-cluster-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The flat-plate example with a Monte Carlo run of 1 000 samples.
fn case_with_run(seed: u64) -> Value {
    let mut v = common::load("examples/flat-plate-section.json");
    v["uncertainty"] = json!({"samples": 1000, "seed": seed, "derivatives_cov": 0.15});
    v
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Output of the program with `args`: (status, stdout, stderr).
fn run(args: &[&std::ffi::OsStr]) -> (Option<i32>, String, String) {
    let out = bin().args(args).output().unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Part START:COUNT of the run of `case`.
fn part(case: &Path, start: usize, count: usize) -> String {
    let range = format!("{start}:{count}");
    let (status, out, err) = run(&["--samples".as_ref(), range.as_ref(), case.as_os_str()]);
    assert_eq!(status, Some(0), "{err}");
    assert_eq!(out.lines().count(), count);
    out
}

fn merge(parts: &[&Path], case: &Path) -> (Option<i32>, String, String) {
    let mut args: Vec<&std::ffi::OsStr> = vec!["--merge-samples".as_ref()];
    args.extend(parts.iter().map(|p| p.as_os_str()));
    args.push(case.as_os_str());
    run(&args)
}

#[test]
fn seven_uneven_parts_merge_into_the_document_of_one_run() {
    let dir = scratch("seven");
    let case = write(&dir, "case.json", &case_with_run(7).to_string());
    let (status, whole, err) = run(&[case.as_os_str()]);
    assert_eq!(status, Some(0), "{err}");
    // 7 uneven parts, given to the merge out of order
    let bounds = [0, 1, 130, 131, 400, 777, 998, 1000];
    let mut files = Vec::new();
    for (i, w) in bounds.windows(2).enumerate().rev() {
        let text = part(&case, w[0], w[1] - w[0]);
        files.push(write(&dir, &format!("part{i}.jsonl"), &text));
    }
    let refs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let (status, merged, err) = merge(&refs, &case);
    assert_eq!(status, Some(0), "{err}");
    assert!(
        merged == whole,
        "the merged document differs from one run's"
    );
    let doc: Value = serde_json::from_str(&merged).unwrap();
    assert_eq!(
        doc["uncertainty"]["monte_carlo"]["samples"], 1000,
        "{}",
        doc["uncertainty"]
    );
    // a part's samples are those of the run: the first line of part 400:377
    let line: Value = serde_json::from_str(part(&case, 400, 377).lines().next().unwrap()).unwrap();
    assert_eq!(line["sample"], 400);
    assert_eq!(line["seed"], 7);
}

#[test]
fn missing_duplicated_and_foreign_samples_are_refused_naming_them() {
    let dir = scratch("refused");
    let case = write(&dir, "case.json", &case_with_run(7).to_string());
    let a = write(&dir, "a.jsonl", &part(&case, 0, 10));
    let b = write(&dir, "b.jsonl", &part(&case, 10, 10));
    let refuse = |parts: &[&Path], case: &Path, words: &[&str]| {
        let (status, out, err) = merge(parts, case);
        assert_eq!(status, Some(2), "{err}");
        assert!(out.is_empty());
        for w in words {
            assert!(err.contains(w), "stderr lacks {w:?}: {err}");
        }
    };
    // a small run of 20 samples: 0-9 and 10-19
    let mut small = case_with_run(7);
    small["uncertainty"]["samples"] = json!(20);
    let small_case = write(&dir, "small.json", &small.to_string());
    let a20 = write(&dir, "a20.jsonl", &part(&small_case, 0, 10));
    let b20 = write(&dir, "b20.jsonl", &part(&small_case, 10, 10));
    let (status, _, err) = merge(&[&a20, &b20], &small_case);
    assert_eq!(status, Some(0), "{err}");
    // parts of the 1000-sample run against the 20-sample case: another run
    refuse(&[&a, &b], &small_case, &["a.jsonl line 1", "another case"]);
    // missing: 20-999 of the 1000-sample run
    refuse(&[&a, &b], &case, &["samples 20-999", "are in no part"]);
    // duplicated: 15-19 twice
    let b20_dup = write(&dir, "dup.jsonl", &part(&small_case, 15, 5));
    refuse(
        &[&a20, &b20, &b20_dup],
        &small_case,
        &[
            "dup.jsonl line 1: sample 15 is also in ",
            "b20.jsonl line 6",
        ],
    );
    // another seed: the same case otherwise
    let mut seed8 = small.clone();
    seed8["uncertainty"]["seed"] = json!(8);
    let seed8_case = write(&dir, "seed8.json", &seed8.to_string());
    refuse(&[&a20, &b20], &seed8_case, &["another case"]);
    // a line that is not a sample, and a changed value
    let mut lines: Vec<String> = part(&small_case, 10, 10)
        .lines()
        .map(String::from)
        .collect();
    lines[2] = "not json".into();
    let mut v: Value = serde_json::from_str(&lines[3]).unwrap();
    v["outcome"] = json!("maybe");
    lines[3] = v.to_string();
    let bad = write(&dir, "bad.jsonl", &(lines.join("\n") + "\n"));
    refuse(
        &[&a20, &bad],
        &small_case,
        &["bad.jsonl line 3: not a JSON line", "bad.jsonl line 4"],
    );
}

#[test]
fn the_fingerprint_ignores_formatting_and_key_order_and_sees_every_value() {
    use pkflutter::uncertainty::parts::fingerprint;
    let v = case_with_run(1);
    let reordered: Value =
        serde_json::from_str(&serde_json::to_string_pretty(&v).unwrap()).unwrap();
    assert_eq!(fingerprint(&v), fingerprint(&reordered));
    let mut w = v.clone();
    w["deck_width"] = json!(v["deck_width"].as_f64().unwrap() * (1.0 + f64::EPSILON));
    assert_ne!(fingerprint(&v), fingerprint(&w));
}

#[test]
fn bad_sample_ranges_exit_2_saying_what_was_expected() {
    let dir = scratch("ranges");
    let case = write(&dir, "case.json", &case_with_run(7).to_string());
    for (range, words) in [
        ("10", "START:COUNT"),
        ("a:b", "START:COUNT"),
        ("0:0", "START:COUNT"),
        ("990:20", "uncertainty.samples = 1000"),
    ] {
        let (status, out, err) = run(&["--samples".as_ref(), range.as_ref(), case.as_os_str()]);
        assert_eq!(status, Some(2), "{range}: {err}");
        assert!(out.is_empty());
        assert!(err.contains(words), "{range}: {err}");
    }
    let (status, _, err) = run(&["--merge-samples".as_ref(), case.as_os_str()]);
    assert_eq!(status, Some(2));
    assert!(err.contains("needs the parts"), "{err}");
}
