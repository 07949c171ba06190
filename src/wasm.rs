//! The WebAssembly binding: the raw exports under the npm package's
//! hand-written JS layer (`js/`), which owns the public API.
//!
//! This is the only module that imports `wasm_bindgen`, and it holds no
//! engineering and no argument checking beyond reading the bytes as UTF-8:
//! each export passes its texts to the matching function of
//! [`crate::api::text`] and returns the answer.
//!
//! Conventions of every export:
//!
//! - **Input.** Every parameter is the JSON text of one JS argument as UTF-8
//!   bytes (a `Uint8Array`, `TextEncoder.encode` of the text), `None` when
//!   the argument was `undefined`; scalars and options too, so that one rule
//!   covers every parameter. Bytes rather than a JS string because
//!   wasm-bindgen's glue copies a string into memory one character at a
//!   time in a JS loop, while bytes are one `Uint8Array.set`
//!   (docs/benchmarks/2026-12-22.md, "wasm/native, round four: the case text
//!   as bytes"). Bytes that are not UTF-8 are an `invalid_input` at the
//!   argument's path (see [`utf8`]). The JS layer (`js/api.mjs`, `callExport`)
//!   serialises objects strictly (refusing NaN, `undefined` in arrays,
//!   Maps, ... with their path), passes a case, table or reduced-velocity
//!   argument that the user gave as a string through unchanged, and encodes
//!   each text just before the call.
//! - **Output.** JSON text (the CSV exports: the CSV text itself).
//! - **Errors.** The export throws a JS *string*: the JSON array of problems
//!   `[{"code","path","message"}, ...]`, the most relevant first, never
//!   empty. `validateText` returns that array instead of throwing.
//! - **Panics.** wasm32 builds abort on panic, which JS sees as a
//!   `RuntimeError: unreachable` and which leaves the module unusable. The
//!   core is written never to panic on any input; in case it still does, a
//!   panic hook prints the panic message to `console.error` first, so that
//!   the report can be acted on.
//!
//! Dependencies: `wasm-bindgen` alone. Neither `serde-wasm-bindgen` nor
//! `js-sys` is needed, and both were dropped: every value crosses as JSON
//! text (the engine's `JSON.parse` reads a result faster than
//! serde-wasm-bindgen built it value by value, ~35 ms of case (b)'s 0.86 MB
//! result; docs/benchmarks/2026-12-15.md, "Optimisations", item 18), and the
//! one JS function the binding calls, `console.error`, is declared by the
//! `extern` block below.

use crate::api::text;
use crate::error::{Error, ErrorCode};
use std::sync::Once;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// Route panic messages to `console.error` before the abort (see the module
/// documentation).
fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            console_error(&format!(
                "pkflutter: internal error (please report it with the input): {info}"
            ));
        }));
    });
}

/// What an export throws: the problems as JSON text.
fn throw(e: Error) -> JsValue {
    JsValue::from_str(&text::problems_json(&e))
}

/// The body of an export: `answer`, its error thrown as problems text.
fn run(answer: impl FnOnce() -> Result<String, Error>) -> Result<String, JsValue> {
    install_panic_hook();
    answer().map_err(throw)
}

/// Names of the arguments in [`utf8`]'s message (as the core names them).
const CASE: &str = "the case";
const RESULT: &str = "the result";
const TEXT: &str = "text";
const OPTIONS: &str = "options";

/// The text of argument `name` (located at `path`, as the core locates its
/// problems) from its UTF-8 bytes; `None` stays `None` (an `undefined`
/// argument). Bytes that are not UTF-8 are an `invalid_input` problem.
fn utf8<'a>(bytes: &'a Option<Vec<u8>>, name: &str, path: &str) -> Result<Option<&'a str>, Error> {
    let Some(bytes) = bytes else { return Ok(None) };
    std::str::from_utf8(bytes).map(Some).map_err(|e| {
        Error::one(
            ErrorCode::InvalidInput,
            path,
            format!(
                "{name} is not UTF-8 text (its bytes are valid UTF-8 up to offset {} of {}); \
                 the JS layer must pass TextEncoder.encode(text)",
                e.valid_up_to(),
                bytes.len()
            ),
        )
    })
}

/// The result document of a case, with the run options (JSON-encoded,
/// undefined for the defaults).
#[wasm_bindgen(js_name = analyzeText)]
pub fn analyze_text(case: Option<Vec<u8>>, options: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::analyze(utf8(&case, CASE, "")?, utf8(&options, OPTIONS, "/options")?))
}

/// The result document of a case with its sensitivities, with the run
/// options.
#[wasm_bindgen(js_name = sensitivityText)]
pub fn sensitivity_text(
    case: Option<Vec<u8>>,
    options: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| text::sensitivity(utf8(&case, CASE, "")?, utf8(&options, OPTIONS, "/options")?))
}

/// The value of one input of a case that meets a target flutter speed.
#[wasm_bindgen(js_name = solveForText)]
pub fn solve_for_text(
    case: Option<Vec<u8>>,
    pointer: Option<Vec<u8>>,
    target: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::solve_for(
            utf8(&case, CASE, "")?,
            utf8(&pointer, "pointer", "/pointer")?,
            utf8(&target, "target", "/target")?,
        )
    })
}

/// Every problem of a case as a JSON array, `[]` when it is valid (bytes
/// that are not UTF-8 are such a problem too).
#[wasm_bindgen(js_name = validateText)]
pub fn validate_text(case: Option<Vec<u8>>) -> String {
    install_panic_hook();
    match utf8(&case, CASE, "") {
        Ok(case) => text::validate(case),
        Err(e) => text::problems_json(&e),
    }
}

/// The case with its `suspension_bridge` structures replaced by their
/// equivalent modal structures.
#[wasm_bindgen(js_name = bridgeModesText)]
pub fn bridge_modes_text(case: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::bridge_modes(utf8(&case, CASE, "")?))
}

/// Scanlan's single-mode criterion per mode of the main structure.
#[wasm_bindgen(js_name = scanlanCriterionText)]
pub fn scanlan_criterion_text(case: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::scanlan_criterion(utf8(&case, CASE, "")?))
}

/// Theodorsen's flat-plate derivatives at reduced velocities U/(NB).
#[wasm_bindgen(js_name = theodorsenTableText)]
pub fn theodorsen_table_text(
    reduced_velocities: Option<Vec<u8>>,
    convention: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::theodorsen_table(
            utf8(
                &reduced_velocities,
                "reducedVelocities",
                "/reduced_velocities",
            )?,
            utf8(&convention, "convention", "/convention")?,
        )
    })
}

/// A derivative table converted between conventions.
#[wasm_bindgen(js_name = convertTableText)]
pub fn convert_table_text(
    table: Option<Vec<u8>>,
    from: Option<Vec<u8>>,
    to: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::convert_table(
            utf8(&table, "the table", "")?,
            utf8(&from, "from", "/from")?,
            utf8(&to, "to", "/to")?,
        )
    })
}

/// A derivative table read from pasted text.
#[wasm_bindgen(js_name = parseTableText)]
pub fn parse_table_text(
    text: Option<Vec<u8>>,
    options: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::parse_table(
            utf8(&text, TEXT, "/text")?,
            utf8(&options, OPTIONS, "/options")?,
        )
    })
}

/// Derivative curves of a case's sets at chosen reduced velocities.
#[wasm_bindgen(js_name = derivativeCurvesText)]
pub fn derivative_curves_text(
    case: Option<Vec<u8>>,
    options: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| text::derivative_curves(utf8(&case, CASE, "")?, utf8(&options, OPTIONS, "/options")?))
}

/// The curves CSV of a result document (as `pkflutter --csv`).
#[wasm_bindgen(js_name = curvesCsvText)]
pub fn curves_csv_text(result: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::curves_csv(utf8(&result, RESULT, "")?))
}

/// The summary CSV of a result document (as `pkflutter --summary-csv`).
#[wasm_bindgen(js_name = summaryCsvText)]
pub fn summary_csv_text(result: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::summary_csv(utf8(&result, RESULT, "")?))
}

/// The flutter-mode CSV of a result document (participation, works, shares,
/// deck motion of every flutter point).
#[wasm_bindgen(js_name = mechanismCsvText)]
pub fn mechanism_csv_text(result: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::mechanism_csv(utf8(&result, RESULT, "")?))
}

/// The sensitivity CSV of a result document of `sensitivity` (as
/// `pkflutter --sensitivity-csv`).
#[wasm_bindgen(js_name = sensitivityCsvText)]
pub fn sensitivity_csv_text(result: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::sensitivity_csv(utf8(&result, RESULT, "")?))
}

/// Mode shapes read from pasted text.
#[wasm_bindgen(js_name = parseShapesText)]
pub fn parse_shapes_text(
    text: Option<Vec<u8>>,
    options: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::parse_shapes(
            utf8(&text, TEXT, "/text")?,
            utf8(&options, OPTIONS, "/options")?,
        )
    })
}

/// A frame model from the text of a JSON file.
#[wasm_bindgen(js_name = importFrameText)]
pub fn import_frame_text(text: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::import_frame(utf8(&text, TEXT, "/text")?))
}

/// Samples start..start+count of a case's Monte Carlo run (docs/api.md,
/// `uncertaintySamples`).
#[wasm_bindgen(js_name = uncertaintySamplesText)]
pub fn uncertainty_samples_text(
    case: Option<Vec<u8>>,
    start: Option<Vec<u8>>,
    count: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::uncertainty_samples(
            utf8(&case, CASE, "")?,
            utf8(&start, "start", "/start")?,
            utf8(&count, "count", "/count")?,
        )
    })
}

/// The Monte Carlo summary of collected samples.
#[wasm_bindgen(js_name = uncertaintySummaryText)]
pub fn uncertainty_summary_text(
    case: Option<Vec<u8>>,
    samples: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::uncertainty_summary(
            utf8(&case, CASE, "")?,
            utf8(&samples, "samples", "/samples")?,
        )
    })
}

/// The first-order estimate of a case's flutter speed, with the
/// deterministic flutter speed and the design speed (docs/api.md,
/// `uncertaintyFosm`).
#[wasm_bindgen(js_name = uncertaintyFosmText)]
pub fn uncertainty_fosm_text(case: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::uncertainty_fosm(utf8(&case, CASE, "")?))
}

/// The samples CSV of a Monte Carlo run's samples (as `pkflutter
/// --samples-csv`).
#[wasm_bindgen(js_name = uncertaintySamplesCsvText)]
pub fn uncertainty_samples_csv_text(samples: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::uncertainty_samples_csv(utf8(&samples, "samples", "")?))
}

/// The histogram CSV of a Monte Carlo summary (as `pkflutter
/// --histogram-csv`).
#[wasm_bindgen(js_name = uncertaintyHistogramCsvText)]
pub fn uncertainty_histogram_csv_text(summary: Option<Vec<u8>>) -> Result<String, JsValue> {
    run(|| text::uncertainty_histogram_csv(utf8(&summary, "the summary", "")?))
}

/// The version of pkflutter (the crate's version), e.g. `"0.1.0"` (no
/// argument, so nothing to encode).
#[wasm_bindgen]
pub fn version() -> String {
    text::version()
}

/// Modes imported from a finite-element export (docs/import-modes.md):
/// `{modal, report}`.
#[wasm_bindgen(js_name = importModesText)]
pub fn import_modes_text(
    files: Option<Vec<u8>>,
    options: Option<Vec<u8>>,
) -> Result<String, JsValue> {
    run(|| {
        text::import_modes(
            utf8(&files, "files", "/files")?,
            utf8(&options, OPTIONS, "")?,
        )
    })
}
