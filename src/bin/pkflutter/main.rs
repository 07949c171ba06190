//! `pkflutter CASE.json` (or `-` for standard input) prints the result JSON;
//! `--csv` prints the pre- and postflutter curves instead, `--summary-csv`
//! the summary per structure and mode, `--mechanism-csv` the flutter
//! mechanism (all three: `src/export`); `--sensitivity` adds to the result
//! JSON the derivatives of the flutter speed with respect to every input
//! (`src/sensitivity`), `--sensitivity-csv` prints them as CSV;
//! `--samples-csv` and `--histogram-csv` print the case's Monte Carlo
//! samples and their histogram (`src/uncertainty`, `src/export`);
//! `--samples START:COUNT` prints part of the Monte Carlo run as JSON lines
//! and `--merge-samples PART...` merges such parts into the result
//! (`src/uncertainty/parts.rs`, docs/cluster.md);
//! `--threads` (or PKFLUTTER_THREADS) sets the threads of the analysis in
//! every mode but `--modes` and the Monte Carlo ones; `--method` and
//! `--max-run-seconds` are the rest of the run options
//! (`pkflutter::Options`). `--import-modes OPTIONS.json` imports the modes
//! of a finite-element export (docs/import-modes.md) and prints
//! `{"modal": {...}}`, its report on standard error.
//! `--solve-for POINTER --margin M | --target-speed U` prints the value of
//! that input meeting the target governing flutter speed
//! (`pkflutter::analysis::solve_for`, docs/solve-for.md).
//! Exit status: 0 success, 2 invalid input (message names the JSON-pointer
//! path, the value and what was expected), 1 other failures.

mod import_modes;

use std::ffi::OsString;
use std::io::{Read, Write};
use std::process::ExitCode;

const USAGE: &str =
    "usage: pkflutter [--csv | --summary-csv | --mechanism-csv | --sensitivity | --sensitivity-csv
                 | --samples-csv | --histogram-csv | --modes] [--threads N]
                 [--method pkf|eigen] [--max-run-seconds S] CASE.json
       pkflutter --samples START:COUNT CASE.json
       pkflutter --merge-samples PART.jsonl... CASE.json
                 (use - to read the case from standard input)
       pkflutter --import-modes OPTIONS.json
       pkflutter --solve-for POINTER (--margin M | --target-speed U) CASE.json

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
  --sensitivity-csv
                 print those sensitivities as CSV instead, one row per input
                 and per derivative curve
  --samples-csv  print every sample of the case's Monte Carlo run (its
                 \"uncertainty\" block) as CSV: number, outcome, flutter speed
  --histogram-csv
                 print the histogram of the Monte Carlo run's flutter speeds
                 as CSV: bin edges (m/s) and counts
  --samples START:COUNT
                 print samples START to START+COUNT-1 of the case's Monte Carlo
                 run as JSON lines (a part of a run split across machines;
                 the same samples, bit for bit, as in one run)
  --merge-samples PART.jsonl... CASE.json
                 print the result document with the Monte Carlo summary of
                 the parts (every sample of the run exactly once, of this
                 case and seed): the same as one run (docs/cluster.md)
  --modes        print the case with its suspension_bridge structure replaced by
                 the equivalent modal structure (computed frequencies, masses
                 and shapes), to edit or store; no flutter analysis
  --import-modes OPTIONS.json
                 import the modes of a finite-element export (the files
                 named in OPTIONS.json, relative to it; docs/import-modes.md)
                 and print {\"modal\": {...}}, a structure.modal block of the
                 case format; what was read goes to standard error
  --solve-for POINTER --margin M | --target-speed U
                 print {\"parameter\", \"value\", \"velocity_m_s\", \"margin\",
                 \"iterations\"}: the value of the case's number at the JSON
                 POINTER (e.g. /structure/section/modes/1/frequency_hz) for
                 which the governing flutter speed is M times the design speed,
                 or U (in the case's wind.unit); status 2 with the best value
                 found when none meets it (docs/solve-for.md)
  --threads N    run the sweep's modes on N threads (default: the environment
                 variable PKFLUTTER_THREADS, else every core); the result is
                 the same for any N
  --method M     solve with method M (\"pkf\" or \"eigen\") instead of the
                 case's \"method\"
  --max-run-seconds S
                 refuse (status 2) a run whose estimated computing time is
                 above S seconds, before it starts (default: no limit; the
                 page uses 60)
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
    SensitivityCsv,
    SamplesCsv,
    HistogramCsv,
    Modes,
    /// `--samples START:COUNT`: those samples of the Monte Carlo run as JSON
    /// lines.
    SamplesPart {
        start: usize,
        count: usize,
    },
    /// `--merge-samples PART...`: the result document with the Monte Carlo
    /// summary of the parts.
    MergeSamples,
    /// `--solve-for POINTER` with `--margin M` or `--target-speed U`: the
    /// value of that input that meets the target
    /// (`pkflutter::analysis::solve_for`).
    SolveFor,
    ImportModes,
}

/// What the command line asks for.
enum Command {
    /// Analyse the case in `file` (`-`: standard input).
    Run {
        output: Output,
        file: OsString,
        /// The parts of `--merge-samples` (every file argument but the last).
        parts: Vec<OsString>,
        options: pkflutter::Options,
        /// `--solve-for`'s pointer and target.
        solve: Option<(String, pkflutter::analysis::solve_for::Target)>,
    },
    Help,
    Version,
}

/// The command line's arguments (lexopt): the command, or the message of a
/// bad one (`None`: no case given, the usage alone). `--threads N`,
/// `--threads=N`; `-` is standard input, and after `--` every argument is
/// a file name.
fn parse_args(mut args: lexopt::Parser) -> Result<Command, Option<String>> {
    use lexopt::Arg::{Long, Short, Value};
    let mut output = Output::Json;
    let mut files: Vec<OsString> = Vec::new();
    let mut options = pkflutter::Options::default();
    let mut pointer: Option<String> = None;
    let mut targets: Vec<pkflutter::analysis::solve_for::Target> = Vec::new();
    // the arguments are taken one by one, each option's value with it, so
    // `next` has no value left over to complain of
    while let Some(arg) = args.next().map_err(|e| Some(e.to_string()))? {
        let wanted = match arg {
            Long("threads") => {
                let value = args.value().ok();
                let value = value.as_ref().map(|v| v.to_string_lossy());
                options.threads = Some(thread_count("--threads", value.as_deref()).map_err(Some)?);
                continue;
            }
            Long("method") => {
                let value = args.value().ok();
                let value = value.as_ref().map(|v| v.to_string_lossy());
                options.method = Some(
                    value
                        .as_deref()
                        .and_then(pkflutter::solver::Method::parse)
                        .ok_or_else(|| {
                            format!(
                                "--method must be \"pkf\" or \"eigen\", got {}",
                                value
                                    .as_deref()
                                    .map_or("nothing".into(), |v| format!("\"{v}\""))
                            )
                        })?,
                );
                continue;
            }
            Long("samples") => {
                let value = args.value().ok();
                let value = value.as_ref().map(|v| v.to_string_lossy());
                let (start, count) = sample_range(value.as_deref()).map_err(Some)?;
                Output::SamplesPart { start, count }
            }
            Long("solve-for") => {
                let value = args.value().map_err(|_| {
                    Some("--solve-for needs a JSON pointer into the case, e.g. /structure/section/modes/1/frequency_hz".to_string())
                })?;
                pointer = Some(value.to_string_lossy().into_owned());
                Output::SolveFor
            }
            Long(flag @ ("margin" | "target-speed")) => {
                use pkflutter::analysis::solve_for::Target;
                let flag = flag.to_string();
                let value = args.value().ok();
                let value = value.as_ref().map(|v| v.to_string_lossy());
                let x = value
                    .as_deref()
                    .and_then(|v| v.trim().parse::<f64>().ok())
                    .filter(|x| x.is_finite() && *x > 0.0)
                    .ok_or_else(|| {
                        format!(
                            "--{flag} must be a positive number, got {}",
                            value
                                .as_deref()
                                .map_or("nothing".into(), |v| format!("\"{v}\""))
                        )
                    })?;
                targets.push(if flag == "margin" {
                    Target::Margin(x)
                } else {
                    Target::Speed(x)
                });
                continue;
            }
            Long("max-run-seconds") => {
                let value = args.value().ok();
                let value = value.as_ref().map(|v| v.to_string_lossy());
                options.max_run_seconds = Some(run_seconds(value.as_deref()).map_err(Some)?);
                continue;
            }
            Long(name) => {
                let name = name.to_string();
                if let Some(v) = args.optional_value() {
                    let v = v.to_string_lossy();
                    return Err(Some(format!("unknown option --{name}={v}")));
                }
                match name.as_str() {
                    "csv" => Output::CurvesCsv,
                    "summary-csv" => Output::SummaryCsv,
                    "mechanism-csv" => Output::MechanismCsv,
                    "sensitivity" => Output::Sensitivity,
                    "sensitivity-csv" => Output::SensitivityCsv,
                    "samples-csv" => Output::SamplesCsv,
                    "histogram-csv" => Output::HistogramCsv,
                    "modes" => Output::Modes,
                    "merge-samples" => Output::MergeSamples,
                    "import-modes" => Output::ImportModes,
                    "help" => return Ok(Command::Help),
                    "version" => return Ok(Command::Version),
                    _ => return Err(Some(format!("unknown option --{name}"))),
                }
            }
            Short(c) => match args.optional_value() {
                None if c == 'h' => return Ok(Command::Help),
                rest => {
                    let rest = rest.as_ref().map_or("".into(), |r| r.to_string_lossy());
                    return Err(Some(format!("unknown option -{c}{rest}")));
                }
            },
            Value(v) => {
                files.push(v);
                continue;
            }
        };
        if output != Output::Json && output != wanted {
            return Err(Some(
                "give one of --csv, --summary-csv, --mechanism-csv, --sensitivity, \
                 --sensitivity-csv, --samples-csv, --histogram-csv, --samples, \
                 --merge-samples, --modes, --import-modes and --solve-for"
                    .into(),
            ));
        }
        output = wanted;
    }
    let solve = match (pointer, targets.as_slice()) {
        (Some(p), [t]) => Some((p, *t)),
        (Some(_), []) => {
            return Err(Some(
                "--solve-for needs its target: --margin M or --target-speed U".into(),
            ))
        }
        (Some(_), _) => {
            return Err(Some(
                "--solve-for takes one target: --margin M or --target-speed U, not both".into(),
            ))
        }
        (None, []) => None,
        (None, _) => {
            return Err(Some(
                "--margin and --target-speed are targets of --solve-for POINTER".into(),
            ))
        }
    };
    let file = files.pop().ok_or(None)?;
    if output == Output::MergeSamples {
        if files.is_empty() {
            return Err(Some(
                "--merge-samples needs the parts and then the case: --merge-samples PART.jsonl... CASE.json"
                    .into(),
            ));
        }
    } else if let Some(second) = files.get(1).or(Some(&file)).filter(|_| !files.is_empty()) {
        return Err(Some(format!(
            "one case at a time (got a second argument {})",
            second.to_string_lossy()
        )));
    }
    Ok(Command::Run {
        output,
        file,
        parts: files,
        options,
        solve,
    })
}

fn main() -> ExitCode {
    let (output, file, parts, mut options, solve) = match parse_args(lexopt::Parser::from_env()) {
        Ok(Command::Run {
            output,
            file,
            parts,
            options,
            solve,
        }) => (output, file, parts, options, solve),
        Ok(Command::Help) => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Ok(Command::Version) => {
            println!("pkflutter {}", env!("CARGO_PKG_VERSION"));
            return ExitCode::SUCCESS;
        }
        Err(Some(message)) => return usage_error(&message),
        Err(None) => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let name = file.to_string_lossy();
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
                eprintln!("pkflutter: cannot read {name}: {e}");
                return ExitCode::from(1);
            }
        }
    };
    if output == Output::Modes {
        return print_modes(&text, &name);
    }
    if output == Output::ImportModes {
        return import_modes::run(&text, &file);
    }
    if options.threads.is_none() {
        options.threads = match std::env::var("PKFLUTTER_THREADS") {
            Ok(v) => match thread_count("PKFLUTTER_THREADS", Some(&v)) {
                Ok(n) => Some(n),
                Err(e) => return usage_error(&e),
            },
            Err(std::env::VarError::NotPresent) => None,
            Err(std::env::VarError::NotUnicode(_)) => {
                return usage_error(
                    &thread_count("PKFLUTTER_THREADS", Some("(not UTF-8)")).unwrap_err(),
                )
            }
        };
    }
    let case = match pkflutter::case::parse_case_text(&text) {
        Ok(c) => c,
        Err(e) => return invalid_case(&name, &e),
    };
    if let Some((pointer, target)) = solve {
        let json: serde_json::Value = serde_json::from_str(&text).expect("the case's JSON");
        return match pkflutter::analysis::solve_for::solve_for(&json, &pointer, target, &options) {
            Ok(solved) => {
                for note in &solved.notes {
                    eprintln!("pkflutter: note: {note}");
                }
                print_json(&solved.to_json())
            }
            Err(e) => {
                eprintln!("pkflutter: {name}:");
                for p in &e.problems {
                    eprintln!("  {p}");
                }
                ExitCode::from(2)
            }
        };
    }
    if output == Output::SamplesCsv || output == Output::HistogramCsv {
        return print_monte_carlo(&case, output, &name);
    }
    if let Output::SamplesPart { start, count } = output {
        // the text was read as a case, so it is JSON
        let json: serde_json::Value = serde_json::from_str(&text).expect("the case's JSON");
        return match pkflutter::uncertainty::parts::part_lines(&case, &json, start, count) {
            Ok(lines) => print_text(|w| w.write_all(lines.as_bytes())),
            Err(e) => invalid_case(&name, &e),
        };
    }
    if output == Output::MergeSamples {
        let json: serde_json::Value = serde_json::from_str(&text).expect("the case's JSON");
        let mut texts = Vec::with_capacity(parts.len());
        for part in &parts {
            match std::fs::read_to_string(part) {
                Ok(t) => texts.push((part.to_string_lossy().into_owned(), t)),
                Err(e) => {
                    eprintln!("pkflutter: cannot read {}: {e}", part.to_string_lossy());
                    return ExitCode::from(1);
                }
            }
        }
        match pkflutter::uncertainty::parts::merge(&case, &json, &texts) {
            Ok(samples) => options.monte_carlo_samples = Some(samples),
            Err(e) => return invalid_case(&name, &e),
        }
    }
    if output == Output::Sensitivity || output == Output::SensitivityCsv {
        // the text was read as a case, so it is JSON
        let input: serde_json::Value = serde_json::from_str(&text).expect("the case's JSON");
        let run = match pkflutter::analyze(&case, &options) {
            Ok(run) => run,
            Err(e) => return failed_run(&name, &e),
        };
        return match pkflutter::analysis::add_sensitivity(&case, &input, run.analysis) {
            Ok((doc, _)) if output == Output::SensitivityCsv => print_csv(
                pkflutter::export::sensitivity_csv(&doc).expect("a result document is readable"),
            ),
            Ok((doc, _)) => print_json(&doc),
            Err(e) => {
                eprintln!("pkflutter: {e}");
                ExitCode::from(1)
            }
        };
    }
    let run = match pkflutter::analyze(&case, &options) {
        Ok(run) => run,
        Err(e) => return failed_run(&name, &e),
    };
    let a = &run.analysis;
    match output {
        Output::CurvesCsv => print_text(|w| w.write_all(a.to_csv().as_bytes())),
        Output::SummaryCsv => print_text(|w| w.write_all(a.to_summary_csv().as_bytes())),
        Output::MechanismCsv => print_text(|w| w.write_all(a.to_mechanism_csv().as_bytes())),
        _ => print_json(&run.document),
    }
}

/// A run that did not give a result: refused by the time guard
/// (`too_large`, status 2, as invalid input: the message says what to
/// change), or failed (status 1).
fn failed_run(file: &str, e: &pkflutter::Error) -> ExitCode {
    if e.problems
        .iter()
        .any(|p| p.code == pkflutter::ErrorCode::TooLarge)
    {
        return invalid_case(file, e);
    }
    eprintln!("pkflutter: {e}");
    ExitCode::from(1)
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

/// An invalid case: each problem on standard error, status 2.
fn invalid_case(file: &str, e: &pkflutter::Error) -> ExitCode {
    eprintln!("pkflutter: invalid case {file}:");
    for p in &e.problems {
        eprintln!("  {p}");
    }
    ExitCode::from(2)
}

/// CSV text on standard output.
fn print_csv(text: String) -> ExitCode {
    print_text(|w| w.write_all(text.as_bytes()))
}

/// `--samples-csv` and `--histogram-csv`: every sample of the case's Monte
/// Carlo run, or their summary's histogram, as CSV, each written from the
/// JSON the package's `uncertaintySamples` and `uncertaintySummary` give
/// (the page's route); a case without an `uncertainty` block is invalid
/// input (status 2).
fn print_monte_carlo(case: &pkflutter::case::Case, output: Output, file: &str) -> ExitCode {
    use pkflutter::uncertainty::{monte_carlo, sample_json, summarize};
    let samples =
        monte_carlo::spec_of(case).and_then(|spec| monte_carlo::samples(case, 0, spec.samples));
    let samples = match samples {
        Ok(s) => s,
        Err(e) => return invalid_case(file, &e),
    };
    let csv = if output == Output::SamplesCsv {
        let list = samples.iter().map(sample_json::to_json).collect();
        pkflutter::export::uncertainty_samples_csv(&serde_json::Value::Array(list))
    } else {
        summarize(case, &samples)
            .and_then(|s| pkflutter::finite_value::finite_document(&s, ""))
            .and_then(|s| pkflutter::export::uncertainty_histogram_csv(&s))
    };
    match csv {
        Ok(text) => print_csv(text),
        Err(e) => {
            eprintln!("pkflutter: {e}");
            ExitCode::from(1)
        }
    }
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

use pkflutter::analysis::MAX_THREADS;

/// START:COUNT of `--samples`: two whole numbers (checked against the
/// case's run when it is read).
fn sample_range(value: Option<&str>) -> Result<(usize, usize), String> {
    let expected =
        "--samples needs START:COUNT, two whole numbers (e.g. 0:250 for the first 250 samples)";
    let v = value.ok_or_else(|| expected.to_string())?;
    let parsed = v
        .split_once(':')
        .and_then(|(a, b)| Some((a.trim().parse().ok()?, b.trim().parse().ok()?)));
    match parsed {
        Some((start, count)) if count > 0 => Ok((start, count)),
        _ => Err(format!("{expected}; got \"{v}\"")),
    }
}

/// The seconds of `--max-run-seconds`: a positive number.
fn run_seconds(value: Option<&str>) -> Result<f64, String> {
    match value.map(|v| (v, v.trim().parse::<f64>())) {
        Some((_, Ok(s))) if s.is_finite() && s > 0.0 => Ok(s),
        Some((v, _)) => Err(format!(
            "--max-run-seconds must be a positive number of seconds, got \"{v}\""
        )),
        None => Err("--max-run-seconds needs a number of seconds".into()),
    }
}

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
        Err(e) => invalid_case(file, &e),
    }
}
