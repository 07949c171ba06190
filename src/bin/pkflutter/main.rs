//! `pkflutter CASE.json` (or `-` for standard input) prints the result JSON;
//! `--csv` prints the pre- and postflutter curves instead, `--summary-csv`
//! the summary per structure and mode, `--mechanism-csv` the flutter
//! mechanism (all three: `src/export`); `--sensitivity` adds to the result
//! JSON the derivatives of the flutter speed with respect to every input
//! (`src/sensitivity`); `--threads` (or PKFLUTTER_THREADS) sets the threads
//! of the analysis in every mode but `--modes`.
//! Exit status: 0 success, 2 invalid input (message names the JSON-pointer
//! path, the value and what was expected), 1 other failures.

use std::io::{Read, Write};
use std::process::ExitCode;

const USAGE: &str =
    "usage: pkflutter [--csv | --summary-csv | --mechanism-csv | --sensitivity | --modes] [--threads N] CASE.json   (use - to read the case from standard input)

Computes the flutter velocity by the pK-F method (Namini, Albrecht & Bosch 1992)
and Scanlan's single-mode criterion, and prints the result document (JSON).
  --csv          print the pre- and postflutter curves as CSV instead
                 (structure, mode, speed, delta, damping ratio, frequency)
  --summary-csv  print the summary as CSV instead: per structure and mode, the
                 pK-F flutter point, Scanlan's criterion and the margin
  --mechanism-csv
                 print the flutter mechanism as CSV instead: participation,
                 work per cycle of each derivative term, energy shares and
                 the deck motion at every flutter point (docs/results.md)
  --sensitivity  print the result JSON with its \"sensitivity\": dU_f and df_f
                 per unit of every input (table cells, coefficients, modes,
                 masses, air density, deck width) and per derivative curve,
                 exact at the flutter point (docs/results.md)
  --modes        print the case with its suspension_bridge structure replaced by
                 the equivalent modal structure (computed frequencies, masses
                 and shapes), to edit or store; no flutter analysis
  --threads N    run the sweep's modes on N threads (default: the environment
                 variable PKFLUTTER_THREADS, else every core); the result is
                 the same for any N
The case format is described in docs/case-format.md, the results in
docs/results.md; examples are in examples/.";

/// What to print.
#[derive(Clone, Copy, PartialEq)]
enum Output {
    Json,
    CurvesCsv,
    SummaryCsv,
    MechanismCsv,
    Sensitivity,
    Modes,
}

fn main() -> ExitCode {
    let mut output = Output::Json;
    let mut file: Option<String> = None;
    let mut threads: Option<usize> = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--threads" => match thread_count("--threads", args.next().as_deref()) {
                Ok(n) => threads = Some(n),
                Err(e) => return usage_error(&e),
            },
            other if other.starts_with("--threads=") => {
                match thread_count("--threads", Some(&other["--threads=".len()..])) {
                    Ok(n) => threads = Some(n),
                    Err(e) => return usage_error(&e),
                }
            }
            "--csv" | "--summary-csv" | "--mechanism-csv" | "--sensitivity" | "--modes" => {
                let wanted = match arg.as_str() {
                    "--csv" => Output::CurvesCsv,
                    "--summary-csv" => Output::SummaryCsv,
                    "--mechanism-csv" => Output::MechanismCsv,
                    "--sensitivity" => Output::Sensitivity,
                    _ => Output::Modes,
                };
                if output != Output::Json && output != wanted {
                    eprintln!("pkflutter: give one of --csv, --summary-csv, --mechanism-csv, --sensitivity and --modes\n{USAGE}");
                    return ExitCode::from(2);
                }
                output = wanted;
            }
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            "--version" => {
                println!("pkflutter {}", env!("CARGO_PKG_VERSION"));
                return ExitCode::SUCCESS;
            }
            other if other.starts_with("--") => {
                eprintln!("pkflutter: unknown option {other}\n{USAGE}");
                return ExitCode::from(2);
            }
            other if file.is_none() => file = Some(other.to_string()),
            other => {
                eprintln!("pkflutter: one case at a time (got a second argument {other})\n{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    let Some(file) = file else {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    };
    let text = if file == "-" {
        let mut s = String::new();
        if let Err(e) = std::io::stdin().read_to_string(&mut s) {
            eprintln!("pkflutter: cannot read standard input: {e}");
            return ExitCode::from(1);
        }
        s
    } else {
        match std::fs::read_to_string(&file) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("pkflutter: cannot read {file}: {e}");
                return ExitCode::from(1);
            }
        }
    };
    if output == Output::Modes {
        return print_modes(&text, &file);
    }
    let threads = match threads {
        Some(n) => n,
        None => match std::env::var("PKFLUTTER_THREADS") {
            Ok(v) => match thread_count("PKFLUTTER_THREADS", Some(&v)) {
                Ok(n) => n,
                Err(e) => return usage_error(&e),
            },
            Err(std::env::VarError::NotPresent) => pkflutter::analysis::available_threads(),
            Err(std::env::VarError::NotUnicode(_)) => {
                return usage_error(
                    &thread_count("PKFLUTTER_THREADS", Some("(not UTF-8)")).unwrap_err(),
                )
            }
        },
    };
    let case = match pkflutter::case::parse_case_text(&text) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("pkflutter: invalid case {file}:");
            for p in &e.problems {
                eprintln!("  {p}");
            }
            return ExitCode::from(2);
        }
    };
    if output == Output::Sensitivity {
        // the text was read as a case, so it is JSON
        let input: serde_json::Value = serde_json::from_str(&text).expect("the case's JSON");
        return match pkflutter::analysis::sensitivity_of_case_on(&case, &input, threads) {
            Ok((doc, _)) => print_json(&doc),
            Err(e) => {
                eprintln!("pkflutter: {e}");
                ExitCode::from(1)
            }
        };
    }
    match pkflutter::analysis::analyze_case_document_on(&case, threads) {
        Ok((a, _)) if output == Output::CurvesCsv => {
            print_text(|w| w.write_all(a.to_csv().as_bytes()))
        }
        Ok((a, _)) if output == Output::SummaryCsv => {
            print_text(|w| w.write_all(a.to_summary_csv().as_bytes()))
        }
        Ok((a, _)) if output == Output::MechanismCsv => {
            print_text(|w| w.write_all(a.to_mechanism_csv().as_bytes()))
        }
        Ok((_, doc)) => print_json(&doc),
        Err(e) => {
            eprintln!("pkflutter: {e}");
            ExitCode::from(1)
        }
    }
}

/// `doc` as pretty JSON and a newline on standard output. Formatted into
/// memory first: the formatter's many small writes are cheaper into a `Vec`
/// than through `dyn Write` (+3 M instructions on benchmark (b), measured).
fn print_json(doc: &serde_json::Value) -> ExitCode {
    let text = serde_json::to_vec_pretty(doc).expect("a Value serializes");
    print_text(|w| {
        w.write_all(&text)?;
        w.write_all(b"\n")
    })
}

/// Write to standard output through `write`. A reader that stops early
/// (`pkflutter case.json | head`) closes the pipe: that ends the output
/// quietly, as for any Unix filter, instead of a panic; any other write
/// error is reported (status 1).
fn print_text(write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> ExitCode {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    match write(&mut out).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("pkflutter: cannot write the result: {e}");
            ExitCode::from(1)
        }
    }
}

/// Most threads accepted: far above any core count, low enough that a typo
/// does not try to start millions.
const MAX_THREADS: usize = 1024;

/// The number of threads given by `what` (`--threads` or PKFLUTTER_THREADS).
fn thread_count(what: &str, value: Option<&str>) -> Result<usize, String> {
    let Some(v) = value else {
        return Err(format!(
            "{what} needs a number of threads (1 to {MAX_THREADS})"
        ));
    };
    match v.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_THREADS).contains(&n) => Ok(n),
        _ => Err(format!(
            "{what} must be a whole number of threads from 1 to {MAX_THREADS}, got \"{v}\""
        )),
    }
}

/// A bad option: the message and the usage, status 2.
fn usage_error(message: &str) -> ExitCode {
    eprintln!("pkflutter: {message}\n{USAGE}");
    ExitCode::from(2)
}

/// `--modes`: the equivalent modal case, or the problems (status 2).
fn print_modes(text: &str, file: &str) -> ExitCode {
    match pkflutter::api::text::bridge_modes(Some(text)) {
        Ok(json) => {
            let v: serde_json::Value = serde_json::from_str(&json).expect("the core's JSON");
            print_json(&v)
        }
        Err(e) => {
            eprintln!("pkflutter: invalid case {file}:");
            for p in &e.problems {
                eprintln!("  {p}");
            }
            ExitCode::from(2)
        }
    }
}
