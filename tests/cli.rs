//! The command-line program: result JSON, CSV, and exit status 2 with a
//! message naming the field on invalid input.

mod common;
use std::process::Command;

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

/// Exit status and standard error of the program run on `text` from stdin.
fn run_stdin(text: &str) -> (i32, String) {
    let (code, _, err) = common::run_cli_stdin(text);
    (code.expect("exit status"), err)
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

#[test]
fn prints_the_summary_csv_and_refuses_two_formats() {
    let file = common::root().join("examples/flat-plate-section.json");
    let out = bin().arg("--summary-csv").arg(&file).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert!(lines
        .next()
        .unwrap()
        .starts_with("structure,angle_deg,derivatives,mode,pkf_velocity_m_s,"));
    assert!(lines.next().unwrap().starts_with("main,,,heave,"));
    assert!(lines.next().unwrap().starts_with("main,,,torsion,76.6875"));
    let out = bin()
        .args(["--csv", "--summary-csv"])
        .arg(&file)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr)
        .contains("one of --csv, --summary-csv, --mechanism-csv, --sensitivity, --sensitivity-csv, --samples-csv, --histogram-csv, --samples, --merge-samples, --modes, --import-modes and --solve-for"));
    let out = bin()
        .args(["--sensitivity", "--samples-csv"])
        .arg(&file)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let help = bin().arg("--help").output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout).into_owned();
    for flag in [
        "--summary-csv",
        "--sensitivity-csv",
        "--samples-csv",
        "--histogram-csv",
        "--import-modes",
    ] {
        assert!(help.contains(flag), "{flag} in the usage");
    }
}

#[test]
fn prints_the_mechanism_csv_as_the_library_writes_it() {
    let file = common::root().join("examples/flat-plate-section.json");
    let out = bin().arg("--mechanism-csv").arg(&file).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let case = std::fs::read_to_string(&file).unwrap();
    let case = pkflutter::case::parse_case_text(&case).unwrap();
    let result = pkflutter::analyze(&case, &Default::default()).unwrap();
    assert_eq!(text, result.analysis.to_mechanism_csv());
    assert!(text.starts_with("structure,angle_deg,quantity,set,name,x_m,value,phase_deg,share"));
    // the torsion mode of the flat plate takes part in the flutter motion
    assert!(
        text.lines()
            .any(|l| l.contains("participation") && l.contains("torsion")),
        "{text}"
    );
}

/// A reader that stops early (`pkflutter case.json | head`) closes the pipe:
/// the program stops writing quietly (status 0, nothing on standard error),
/// not with a panic ("failed printing to stdout: Broken pipe", status 101
/// before). The result JSON (104 KB) and the curves CSV (73 KB) of this
/// case are larger than a pipe's buffer, so they are still being written
/// when the pipe closes; the two small CSVs fit in it and are checked too.
#[test]
fn a_reader_that_stops_early_ends_the_output_quietly() {
    use std::io::Read;
    use std::process::Stdio;
    let case = common::root().join("examples/luling-like-profile.json");
    for option in [
        None,
        Some("--csv"),
        Some("--summary-csv"),
        Some("--mechanism-csv"),
    ] {
        let mut cmd = bin();
        cmd.args(option).arg(&case);
        let mut child = cmd
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = [0u8; 16];
        child.stdout.take().unwrap().read_exact(&mut first).unwrap();
        // the read end is closed here, long before the output is written
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{option:?}: {:?} {err}", out.status);
        assert!(err.is_empty(), "{option:?}: {err}");
    }
}

/// `--threads` and PKFLUTTER_THREADS govern the `--sensitivity` run as they
/// do the plain one (before, `--sensitivity` swept on every core whatever
/// they said). Seen through `PKFLUTTER_THREAD_REPORT`, which makes each
/// threaded sweep say on standard error how many threads it ran on: on one
/// thread there is no threaded sweep and no report; on three, "sweep on 3
/// threads" (the flat plate's 2 modes and Scanlan's criterion per mode are
/// 4 pieces of work, so all three are used). The two cases together fail on
/// any machine of two or more cores if the option is ignored. The output is
/// the same bytes on 1, 2 and 3 threads.
#[test]
fn threads_govern_the_sensitivity_run() {
    let file = common::root().join("examples/flat-plate-section.json");
    let run = |args: &[&str], env: Option<&str>| {
        let mut c = bin();
        c.arg("--sensitivity")
            .args(args)
            .arg(&file)
            .env("PKFLUTTER_THREAD_REPORT", "1")
            .env_remove("PKFLUTTER_THREADS");
        if let Some(v) = env {
            c.env("PKFLUTTER_THREADS", v);
        }
        let out = c.output().unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(out.status.success(), "{args:?} {env:?}: {err}");
        let reports: Vec<String> = err
            .lines()
            .filter(|l| l.starts_with("pkflutter: sweep on "))
            .map(String::from)
            .collect();
        (out.stdout, reports)
    };
    let (one, reports) = run(&["--threads", "1"], None);
    assert!(reports.is_empty(), "--threads 1: {reports:?}");
    let v: serde_json::Value = serde_json::from_slice(&one).unwrap();
    assert!(v["sensitivity"]["inputs"].as_array().unwrap().len() > 5);
    let (out, reports) = run(&[], Some("1"));
    assert!(reports.is_empty(), "PKFLUTTER_THREADS=1: {reports:?}");
    assert!(out == one, "PKFLUTTER_THREADS=1");
    for (args, env) in [
        (&["--threads", "3"][..], None),
        (&["--threads=3"][..], Some("1")),
        (&[][..], Some("3")),
    ] {
        let (out, reports) = run(args, env);
        assert_eq!(
            reports,
            ["pkflutter: sweep on 3 threads"],
            "{args:?} {env:?}"
        );
        assert!(out == one, "{args:?} {env:?}: not the one-thread output");
    }
    let (out, reports) = run(&["--threads", "2"], None);
    assert_eq!(reports, ["pkflutter: sweep on 2 threads"]);
    assert!(out == one, "--threads 2: not the one-thread output");
}

/// The command line as the usage gives it (parsed by lexopt): help on
/// standard output with status 0, the usage alone without a case, and a
/// bad argument named, then the usage, with status 2; `--` ends the
/// options.
#[test]
fn arguments_are_read_as_the_usage_says() {
    let file = common::root().join("examples/flat-plate-section.json");
    let run = |args: &[&str]| {
        let out = bin()
            .args(args)
            .env_remove("PKFLUTTER_THREADS")
            .output()
            .unwrap();
        let text = |b: Vec<u8>| String::from_utf8(b).unwrap();
        (out.status.code(), text(out.stdout), text(out.stderr))
    };
    let (code, usage, err) = run(&["--help"]);
    assert_eq!((code, err.as_str()), (Some(0), ""));
    assert!(
        usage.starts_with("usage: pkflutter [--csv | --summary-csv"),
        "{usage}"
    );
    assert_eq!(run(&["-h"]), (Some(0), usage.clone(), String::new()));
    assert_eq!(run(&[]), (Some(2), String::new(), usage.clone()));
    let (code, version, _) = run(&["--version"]);
    assert_eq!(code, Some(0));
    assert_eq!(
        version,
        format!("pkflutter {}\n", env!("CARGO_PKG_VERSION"))
    );
    let f = file.to_str().unwrap();
    for (args, message) in [
        (vec!["--bogus", f], "unknown option --bogus"),
        (vec!["--csv=1", f], "unknown option --csv=1"),
        (vec!["-x", f], "unknown option -x"),
        (
            vec![f, "second.json"],
            "one case at a time (got a second argument second.json)",
        ),
        (
            vec!["--threads"],
            "--threads needs a number of threads (1 to 1024)",
        ),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!((code, out.as_str()), (Some(2), ""), "{args:?}");
        assert_eq!(err, format!("pkflutter: {message}\n{usage}"), "{args:?}");
    }
    let (code, out, _) = run(&["--summary-csv", "--", f]);
    assert_eq!(code, Some(0));
    assert!(out.starts_with("structure,angle_deg,"), "{out}");
}

#[test]
fn import_modes_prints_the_modal_block_alone_and_reports_on_stderr() {
    let out = bin()
        .arg("--import-modes")
        .arg(common::root().join("tests/data/import/iabse-2a/options.json"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let example = common::load("examples/iabse-2a-bb3.json");
    assert_eq!(v.as_object().unwrap().len(), 1, "only {{\"modal\"}}");
    assert_eq!(v["modal"], example["structure"]["modal"]);
    let err = String::from_utf8(out.stderr).unwrap();
    for words in [
        "71 nodes, 71 on the deck",
        "12 modes",
        "heave = -uz, sway = +uy, torsion = -rx",
        "dropped element file \"element.json\": field \"element_matrix\"",
    ] {
        assert!(err.contains(words), "{words}: {err}");
    }
}

#[test]
fn import_modes_reads_tables_relative_to_the_options_and_names_bad_cells() {
    let dir = std::env::temp_dir().join(format!("pkflutter-import-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("fe")).unwrap();
    std::fs::write(dir.join("fe/nodes.csv"), "node,x,y,z\n1,0,0,0\n2,0,10,0\n").unwrap();
    std::fs::write(
        dir.join("fe/shapes.tsv"),
        "node\tmode\tux\tuy\tuz\trx\try\trz\n1\t1\t0\t0\t0.5\t0\t0\t0\n2\t1\t0\t0\t1\t0\t0\t0\n",
    )
    .unwrap();
    std::fs::write(dir.join("fe/modes.txt"), "mode frequency_hz\n1 0.25\n").unwrap();
    let options = serde_json::json!({
        "format": "table",
        "files": {"nodes": "fe/nodes.csv", "shapes": "fe/shapes.tsv", "modes": "fe/modes.txt"},
        "axes": {"span": "+y", "wind": "-x", "up": "+z"},
        "damping_ratio": 0.01,
        "mass_normalized": true,
    });
    std::fs::write(dir.join("options.json"), options.to_string()).unwrap();
    let out = bin()
        .arg("--import-modes")
        .arg(dir.join("options.json"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["modal"]["stations"], serde_json::json!([0.0, 10.0]));
    assert_eq!(
        v["modal"]["modes"][0]["heave"],
        serde_json::json!([-0.5, -1.0])
    );
    assert_eq!(
        v["modal"]["modes"][0]["generalized_mass"],
        serde_json::json!(1.0)
    );

    std::fs::write(
        dir.join("fe/shapes.tsv"),
        "node\tmode\tux\tuy\tuz\trx\try\trz\n1\t1\t0\t0\tNaN\t0\t0\t0\n2\t1\t0\t0\t1\t0\t0\t0\n",
    )
    .unwrap();
    let out = bin()
        .arg("--import-modes")
        .arg(dir.join("options.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("invalid_input at /files/shapes/2/uz")
            && err.contains("shapes file \"fe/shapes.tsv\", line 2, column uz"),
        "{err}"
    );

    std::fs::remove_file(dir.join("fe/modes.txt")).unwrap();
    let out = bin()
        .arg("--import-modes")
        .arg(dir.join("options.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("cannot read the modes file") && err.contains("modes.txt"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
