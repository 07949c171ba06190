//! The sweep on several threads (`sweep::run_threads`, `--threads`,
//! `PKFLUTTER_THREADS`): the result document is the same text, byte for
//! byte, on 1, 2 and 3 threads, for every example and both methods (the
//! eigen solver does not fork: its sweep runs on the calling thread while
//! the other threads take Scanlan's criterion per mode), and so is the
//! result with its sensitivities. The work beside
//! the sweep (`sweep::run_threads_beside`) comes back complete and in order.

mod common;
use num_complex::Complex64;
use pkflutter::aero::FlutterSystem;
use pkflutter::solver::sweep::{self, run_threads_beside};
use pkflutter::solver::{Method, PointFailure, PointSolver};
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
    let a = pkflutter::analyze(case, &on(threads)).expect("analysis runs");
    serde_json::to_string_pretty(&a.analysis.to_json()).unwrap()
}

fn on(threads: usize) -> pkflutter::Options {
    pkflutter::Options {
        threads: Some(threads),
        ..Default::default()
    }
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

/// The sensitivities (`analysis::add_sensitivity` after the analysis) are the same
/// text, byte for byte, on 1, 2 and 3 threads, for every example and both
/// methods: only the analysis before them runs on several threads.
#[test]
fn every_example_gives_the_same_sensitivities_on_one_two_and_three_threads() {
    let mut differentiated = 0;
    for name in examples() {
        let v = common::load(&format!("examples/{name}"));
        for method in ["pkf", "eigen"] {
            let case = common::case_with_method(&v, method);
            let mut input = v.clone();
            input["method"] = serde_json::json!(method);
            let text = |threads| {
                let run = pkflutter::analyze(&case, &on(threads)).expect("analysis runs");
                let (doc, s) = pkflutter::analysis::add_sensitivity(&case, &input, run.analysis)
                    .expect("sensitivities run");
                (serde_json::to_string_pretty(&doc).unwrap(), s.is_some())
            };
            let (one, some) = text(1);
            differentiated += usize::from(some);
            for threads in [2, 3] {
                assert!(
                    text(threads).0 == one,
                    "{name} ({method}) differs on {threads} threads"
                );
            }
        }
    }
    assert!(differentiated >= 10, "{differentiated}");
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

/// The sweep and the tasks beside it on 1 to 4 threads: the sweep equal to
/// the one-thread sweep, the tasks' results in their order, for the pK-F
/// solver (forks) and the eigen solver (does not fork), with fewer and more
/// tasks than modes, none, and a speed range of one speed (nothing left
/// after the first roots).
#[test]
fn tasks_beside_the_sweep_come_back_complete_and_in_order() {
    let v = common::load("examples/suspension-bridge-parameters.json");
    for method in [Method::Pkf, Method::Eigen] {
        let case = common::case_with_method(
            &v,
            if method == Method::Pkf {
                "pkf"
            } else {
                "eigen"
            },
        );
        let sys = common::system(&case);
        let m = sys.m();
        let all = sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
        for speeds in [&all[..], &all[..1]] {
            let reference = sweep::run(&sys, speeds, method.solver(m).as_mut());
            for tasks in [0, 1, m, 3 * m + 1] {
                // a task whose result shows which task it was
                let task = |i: usize| (i, (i as f64).sqrt().to_bits());
                let want: Vec<_> = (0..tasks).map(task).collect();
                for threads in 1..=4 {
                    let mut solver = method.solver(m);
                    let (sw, done) =
                        run_threads_beside(&sys, speeds, solver.as_mut(), threads, tasks, &task);
                    assert!(
                        sw == reference,
                        "{method:?}, {} speeds, {tasks} tasks, {threads} threads",
                        speeds.len()
                    );
                    assert_eq!(done, want, "{method:?}, {tasks} tasks, {threads} threads");
                }
            }
        }
    }
}

/// A solver that panics at the first speed, where the calling thread finds
/// the first roots while the other threads wait for the modes.
struct Panics;

impl PointSolver for Panics {
    fn solve(
        &mut self,
        _: &FlutterSystem,
        _: f64,
        _: usize,
        _: Complex64,
        _: Complex64,
    ) -> Result<Complex64, PointFailure> {
        panic!("injected")
    }
}

/// A panic in the sweep before the modes are handed out, or in a task,
/// reaches the caller (the other threads do not wait for ever).
#[test]
fn a_panic_on_any_thread_reaches_the_caller() {
    let case = common::case("examples/suspension-bridge-parameters.json");
    let sys = common::system(&case);
    let speeds = sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    for threads in [2, 3] {
        let r = std::panic::catch_unwind(|| {
            run_threads_beside(&sys, &speeds, &mut Panics, threads, 5, &|i| i)
        });
        assert!(r.is_err(), "{threads} threads");
        let r = std::panic::catch_unwind(|| {
            let mut solver = Method::Pkf.solver(sys.m());
            run_threads_beside(&sys, &speeds, solver.as_mut(), threads, 40, &|i| {
                assert!(i != 37, "injected");
                i
            })
        });
        assert!(r.is_err(), "{threads} threads");
    }
}
