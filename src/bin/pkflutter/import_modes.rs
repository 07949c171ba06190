//! `pkflutter --import-modes OPTIONS.json`: read the options, read the
//! files they name (relative to the options file; to the working directory
//! when the options come from standard input), import the modes
//! (`pkflutter::import`) and print `{"modal": {...}}` on standard output,
//! the report of what was read on standard error. Invalid input: status 2
//! with every problem; a file that cannot be read: status 1.

use std::collections::BTreeMap;
use std::ffi::OsString;
use std::path::Path;
use std::process::ExitCode;

/// Import with the options `text` read from `file` (`-`: standard input).
pub fn run(text: &str, file: &OsString) -> ExitCode {
    let name = file.to_string_lossy();
    let options: serde_json::Value = match serde_json::from_str(text.trim_start_matches('\u{feff}'))
    {
        Ok(v) => v,
        Err(e) => {
            let e = pkflutter::Error::one(
                pkflutter::ErrorCode::InvalidJson,
                "",
                format!(
                    "the options are not valid JSON: {e} (line {}, column {})",
                    e.line(),
                    e.column()
                ),
            );
            return invalid_options(&name, &e);
        }
    };
    let dir = if file == "-" {
        Path::new(".")
    } else {
        Path::new(file).parent().unwrap_or(Path::new("."))
    };
    let mut files = BTreeMap::new();
    if let Some(m) = options.get("files").and_then(serde_json::Value::as_object) {
        for (key, path) in m {
            // a name that is not a string is the core's to report
            let Some(path) = path.as_str() else { continue };
            let full = dir.join(path);
            match std::fs::read_to_string(&full) {
                Ok(t) => {
                    files.insert(key.clone(), t);
                }
                Err(e) => {
                    eprintln!(
                        "pkflutter: cannot read the {key} file {} (files.{key} of {name}): {e}",
                        full.display()
                    );
                    return ExitCode::from(1);
                }
            }
        }
    }
    match pkflutter::import::import_modes(&files, &options) {
        Ok(imported) => {
            eprint!("{}", imported.report.to_text());
            super::print_json(&imported.modal_document())
        }
        Err(e) => invalid_options(&name, &e),
    }
}

/// The problems of an import, status 2.
fn invalid_options(file: &str, e: &pkflutter::Error) -> ExitCode {
    eprintln!("pkflutter: cannot import the modes of {file}:");
    for p in &e.problems {
        eprintln!("  {p}");
    }
    ExitCode::from(2)
}
