//! The text-level API: every argument is JSON text (see [`super::args`]) and
//! every answer is JSON text (or CSV text), so that a binding only moves
//! strings. The WebAssembly exports (`src/wasm.rs`) are one line each over
//! these functions; on failure they throw [`problems_json`] of the error.

use super::args::{self, document};
use super::derivative_curves;
use crate::error::{Error, ErrorCode, Problem};
use crate::io::shapes_text;
use crate::io::table_text::{self, TableForm, TableTextOptions};
use serde_json::{json, Value};

/// What a case argument must be, for messages.
const CASE: &str = "an object or its JSON text";

/// What a convention argument must be, for messages.
const CONVENTIONS: &str =
    "\"namini1992\", \"simiu-scanlan\" or a convention object {form, heave, sway, twist}";

/// A convention argument (JSON-encoded: a name or a convention object).
fn convention(arg: Option<&str>, name: &str, path: &str) -> Result<Value, Error> {
    args::encoded(arg, name, path)?.ok_or_else(|| {
        Error::one(
            ErrorCode::InvalidInput,
            path,
            format!("{name} is undefined; expected {CONVENTIONS}"),
        )
    })
}

/// What a table text argument must be, for messages.
const TABLE_TEXT: &str =
    "the table as a string (text copied from a spreadsheet, or a CSV/TSV file's contents)";

fn to_text(v: &Value) -> String {
    // serde_json::Value cannot hold a non-finite number, so this cannot fail
    serde_json::to_string(v).unwrap_or_else(|e| format!("\"{e}\""))
}

/// The problems of `e` as a JSON array `[{code, path, message}]`, never
/// empty (what the WebAssembly exports throw).
pub fn problems_json(e: &Error) -> String {
    let list: Vec<Value> = if e.problems.is_empty() {
        vec![Problem::new(ErrorCode::InvalidInput, "", "the input is invalid").to_json()]
    } else {
        e.problems.iter().map(Problem::to_json).collect()
    };
    to_text(&Value::Array(list))
}

fn case(arg: Option<&str>) -> Result<Value, Error> {
    document(arg, "the case", "", CASE)
}

/// The run options argument (JSON-encoded; undefined or null: the
/// defaults), [`super::Options::from_json`].
fn run_options(arg: Option<&str>) -> Result<super::Options, Error> {
    let v = args::encoded(arg, "the run options", "/options")?;
    super::Options::from_json(v.as_ref(), "/options")
}

/// [`super::analyze`]: the result document.
pub fn analyze(case_text: Option<&str>, options_text: Option<&str>) -> Result<String, Error> {
    let options = run_options(options_text)?;
    super::analyze(&case(case_text)?, &options).map(|v| to_text(&v))
}

/// [`super::sensitivity`]: the result document with its `sensitivity`.
pub fn sensitivity(case_text: Option<&str>, options_text: Option<&str>) -> Result<String, Error> {
    let options = run_options(options_text)?;
    super::sensitivity(&case(case_text)?, &options).map(|v| to_text(&v))
}

/// [`super::solve_for`]: the value that meets the target.
pub fn solve_for(
    case_text: Option<&str>,
    pointer: Option<&str>,
    target: Option<&str>,
) -> Result<String, Error> {
    let case = case(case_text)?;
    let pointer = args::encoded(pointer, "pointer", "/pointer")?.unwrap_or(Value::Null);
    let target = args::encoded(target, "target", "/target")?.unwrap_or(Value::Null);
    super::solve_for(&case, &pointer, &target).map(|v| to_text(&v))
}

/// [`super::validate`]: a JSON array of problems, `[]` for a valid case; an
/// argument that is not a case at all is a problem too (never fails).
pub fn validate(case_text: Option<&str>) -> String {
    let problems = match case(case_text) {
        Ok(v) => super::validate(&v),
        Err(e) => e.problems,
    };
    to_text(&Value::Array(
        problems.iter().map(Problem::to_json).collect(),
    ))
}

/// [`super::bridge_modes`]: the equivalent modal case.
pub fn bridge_modes(case_text: Option<&str>) -> Result<String, Error> {
    super::bridge_modes(&case(case_text)?).map(|v| to_text(&v))
}

/// [`super::scanlan_criterion`].
pub fn scanlan_criterion(case_text: Option<&str>) -> Result<String, Error> {
    super::scanlan_criterion(&case(case_text)?).map(|v| to_text(&v))
}

/// [`super::theodorsen_table`].
pub fn theodorsen_table(
    reduced_velocities: Option<&str>,
    convention: Option<&str>,
) -> Result<String, Error> {
    let rv = document(
        reduced_velocities,
        "reducedVelocities",
        "/reduced_velocities",
        "an array of numbers or its JSON text",
    )?;
    let conv = self::convention(convention, "convention", "/convention")?;
    super::theodorsen_table(&rv, &conv).map(|v| to_text(&v))
}

/// [`super::convert_table`].
pub fn convert_table(
    table: Option<&str>,
    from: Option<&str>,
    to: Option<&str>,
) -> Result<String, Error> {
    let t = document(table, "the table", "", CASE)?;
    let from = self::convention(from, "from", "/from")?;
    let to = self::convention(to, "to", "/to")?;
    super::convert_table(&t, &from, &to).map(|v| to_text(&v))
}

/// [`table_text::table_from_text`]: `{table, abscissa, delimiter, decimalComma,
/// warnings}`; `abscissa` is the table's abscissa key (`reduced_velocity`,
/// `reduced_velocity_omega` or `reduced_frequency`). Options:
/// `decimalComma`, and `form` (`"scanlan"`, the default, `"namini1992"` or
/// `"polimi"`), which names the derivative columns.
pub fn parse_table(text: Option<&str>, options: Option<&str>) -> Result<String, Error> {
    let text = args::text(text, TABLE_TEXT)?;
    let o = args::options(
        options,
        &["decimalComma", "form"],
        "{decimalComma: true, form: \"polimi\"}",
    )?;
    let options = TableTextOptions {
        decimal_comma: args::decimal_comma(&o)?,
        form: table_form(&o)?,
    };
    let t = table_text::table_from_text(&text, &options)?;
    Ok(to_text(&json!({
        "table": t.to_json(),
        "abscissa": t.abscissa.key(),
        "delimiter": t.delimiter.to_string(),
        "decimalComma": t.decimal_comma,
        "warnings": t.warnings,
    })))
}

/// The `form` option of [`parse_table`] (`parseTable`): the Scanlan form when absent or
/// null.
fn table_form(options: &serde_json::Map<String, Value>) -> Result<TableForm, Error> {
    let v = match options.get("form") {
        None | Some(Value::Null) => return Ok(TableForm::default()),
        Some(v) => v,
    };
    v.as_str().and_then(TableForm::parse).ok_or_else(|| {
        Error::one(
            ErrorCode::InvalidInput,
            "/options/form",
            format!(
                "form is {}, expected \"scanlan\", \"namini1992\" or \"polimi\" (or null: \
                 \"scanlan\")",
                args::describe(Some(v))
            ),
        )
    })
}

/// [`super::uncertainty_samples`]: samples `start` .. `start + count` of
/// the case's Monte Carlo run (`start`, `count`: JSON numbers).
pub fn uncertainty_samples(
    case_text: Option<&str>,
    start: Option<&str>,
    count: Option<&str>,
) -> Result<String, Error> {
    let c = case(case_text)?;
    let number = |arg: Option<&str>, name: &str, path: &str| {
        args::encoded(arg, name, path).map(|v| v.unwrap_or(Value::Null))
    };
    let start = number(start, "start", "/start")?;
    let count = number(count, "count", "/count")?;
    super::uncertainty_samples(&c, &start, &count).map(|v| to_text(&v))
}

/// [`super::uncertainty_summary`]: the `monte_carlo` summary of samples
/// (an array of samples as [`uncertainty_samples`] gives them, or its
/// JSON text).
pub fn uncertainty_summary(
    case_text: Option<&str>,
    samples: Option<&str>,
) -> Result<String, Error> {
    let c = case(case_text)?;
    let s = document(
        samples,
        "samples",
        "/samples",
        "an array of samples as uncertaintySamples returns them, or its JSON text",
    )?;
    super::uncertainty_summary(&c, &s).map(|v| to_text(&v))
}

/// [`super::uncertainty_fosm`]: the first-order estimate with the
/// deterministic flutter speed and the design speed.
pub fn uncertainty_fosm(case_text: Option<&str>) -> Result<String, Error> {
    super::uncertainty_fosm(&case(case_text)?).map(|v| to_text(&v))
}

/// The crate's version, e.g. `"0.1.0"`.
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// [`derivative_curves::derivative_curves`]: the curves of the case's
/// derivative sets.
pub fn derivative_curves(case_text: Option<&str>, options: Option<&str>) -> Result<String, Error> {
    let c = case(case_text)?;
    let o = args::options(
        options,
        &derivative_curves::OPTION_KEYS,
        "{set: \"deck\", points: 100}",
    )?;
    let o = derivative_curves::CurveOptions::read(&o)?;
    derivative_curves::derivative_curves(&c, &o).map(|v| to_text(&v))
}

fn result_document(arg: Option<&str>) -> Result<Value, Error> {
    document(
        arg,
        "the result",
        "",
        "the result document (an object as analyze returns it) or its JSON text",
    )
}

/// [`crate::export::curves_csv`]: the CSV text itself (as `pkflutter --csv`).
pub fn curves_csv(result: Option<&str>) -> Result<String, Error> {
    crate::export::curves_csv(&result_document(result)?)
}

/// [`crate::export::summary_csv`]: the CSV text itself (as `pkflutter
/// --summary-csv`).
pub fn summary_csv(result: Option<&str>) -> Result<String, Error> {
    crate::export::summary_csv(&result_document(result)?)
}

/// [`crate::export::mechanism_csv`]: the flutter-mode CSV text itself.
pub fn mechanism_csv(result: Option<&str>) -> Result<String, Error> {
    crate::export::mechanism_csv(&result_document(result)?)
}

/// [`crate::export::sensitivity_csv`]: the sensitivity CSV text itself (as
/// `pkflutter --sensitivity-csv`).
pub fn sensitivity_csv(result: Option<&str>) -> Result<String, Error> {
    crate::export::sensitivity_csv(&result_document(result)?)
}

/// [`crate::export::uncertainty_samples_csv`]: the samples CSV text itself
/// (as `pkflutter --samples-csv`).
pub fn uncertainty_samples_csv(samples: Option<&str>) -> Result<String, Error> {
    let s = document(
        samples,
        "samples",
        "",
        "an array of samples as uncertaintySamples returns them, or its JSON text",
    )?;
    crate::export::uncertainty_samples_csv(&s)
}

/// [`crate::export::uncertainty_histogram_csv`]: the histogram CSV text
/// itself (as `pkflutter --histogram-csv`).
pub fn uncertainty_histogram_csv(summary: Option<&str>) -> Result<String, Error> {
    let s = document(
        summary,
        "the summary",
        "",
        "the monte_carlo summary (an object as uncertaintySummary returns it) or its JSON text",
    )?;
    crate::export::uncertainty_histogram_csv(&s)
}

/// [`shapes_text::parse_shapes`]: `{stations, modes, delimiter,
/// decimalComma, warnings}`.
pub fn parse_shapes(text: Option<&str>, options: Option<&str>) -> Result<String, Error> {
    let text = args::text(
        text,
        "the mode shapes as a string (text copied from a spreadsheet, or a CSV/TSV file's contents)",
    )?;
    let o = args::options(options, &["decimalComma"], "{decimalComma: true}")?;
    let shapes = shapes_text::parse_shapes(&text, args::decimal_comma(&o)?)?;
    Ok(to_text(&shapes.to_json()))
}

/// [`super::frame_import::import_frame`]: `{frame}`.
pub fn import_frame(text: Option<&str>) -> Result<String, Error> {
    let text = args::text(text, "the text of a JSON file holding a frame model")?;
    super::frame_import::import_frame(&text).map(|v| to_text(&v))
}

/// [`crate::import::import_modes`]: `{modal, report}` from the files'
/// texts (an object of strings by the keys of `options.files`: `nodes`,
/// `shapes`, `modes` for the table format, `modal`, `element` for wawi) and
/// the import options (docs/import-modes.md). Both arguments are
/// JSON-encoded objects.
pub fn import_modes(files: Option<&str>, options: Option<&str>) -> Result<String, Error> {
    let files = match args::encoded(files, "files", "/files")? {
        Some(Value::Object(m)) => {
            let mut out = std::collections::BTreeMap::new();
            for (k, v) in m {
                match v {
                    Value::String(s) => {
                        out.insert(k, s);
                    }
                    other => {
                        return Err(Error::one(
                            ErrorCode::InvalidInput,
                            crate::error::join("/files", &k),
                            format!(
                                "files.{k} is {}, expected the file's text (a string)",
                                args::describe(Some(&other))
                            ),
                        ))
                    }
                }
            }
            out
        }
        other => {
            return Err(Error::one(
                ErrorCode::InvalidInput,
                "/files",
                format!(
                    "files is {}, expected an object of file texts by key, e.g. {{nodes: \
                     \"node,x,y,z\\n...\", shapes: \"...\", modes: \"...\"}}",
                    args::describe(other.as_ref())
                ),
            ))
        }
    };
    let options = args::encoded(options, "options", "")?.unwrap_or(Value::Null);
    let imported = crate::import::import_modes(&files, &options)?;
    Ok(to_text(&json!({
        "modal": imported.modal,
        "report": imported.report.to_json(),
    })))
}
