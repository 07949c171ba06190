//! The WebAssembly binding: the raw exports under the npm package's
//! hand-written JS layer (`js/`), which owns the public API.
//!
//! This is the only module that imports `wasm_bindgen`, and it holds no
//! engineering and no argument checking: each export passes its strings to
//! the matching function of [`crate::api::text`] and returns the answer.
//!
//! Conventions of every export:
//!
//! - **Input.** Every parameter is the JSON text of one JS argument, `None`
//!   when the argument was `undefined`. The JS layer serialises objects
//!   strictly (refusing NaN, `undefined` in arrays, Maps, ... with their
//!   path) and passes a case, table or reduced-velocity argument that the
//!   user gave as a string through unchanged.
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
//! result; BENCHMARKS.md, item 18), and the one JS function the binding
//! calls, `console.error`, is declared by the `extern` block below.

use crate::api::text;
use crate::error::Error;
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

/// The result document of a case.
#[wasm_bindgen(js_name = analyzeText)]
pub fn analyze_text(case: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::analyze(case.as_deref()).map_err(throw)
}

/// The result document of a case with its sensitivities.
#[wasm_bindgen(js_name = sensitivityText)]
pub fn sensitivity_text(case: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::sensitivity(case.as_deref()).map_err(throw)
}

/// Every problem of a case as a JSON array, `[]` when it is valid.
#[wasm_bindgen(js_name = validateText)]
pub fn validate_text(case: Option<String>) -> String {
    install_panic_hook();
    text::validate(case.as_deref())
}

/// The case with its `suspension_bridge` structures replaced by their
/// equivalent modal structures.
#[wasm_bindgen(js_name = bridgeModesText)]
pub fn bridge_modes_text(case: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::bridge_modes(case.as_deref()).map_err(throw)
}

/// Scanlan's single-mode criterion per mode of the main structure.
#[wasm_bindgen(js_name = scanlanCriterionText)]
pub fn scanlan_criterion_text(case: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::scanlan_criterion(case.as_deref()).map_err(throw)
}

/// Theodorsen's flat-plate derivatives at reduced velocities U/(NB).
#[wasm_bindgen(js_name = theodorsenTableText)]
pub fn theodorsen_table_text(
    reduced_velocities: Option<String>,
    convention: Option<String>,
) -> Result<String, JsValue> {
    install_panic_hook();
    text::theodorsen_table(reduced_velocities.as_deref(), convention.as_deref()).map_err(throw)
}

/// A derivative table converted between conventions.
#[wasm_bindgen(js_name = convertTableText)]
pub fn convert_table_text(
    table: Option<String>,
    from: Option<String>,
    to: Option<String>,
) -> Result<String, JsValue> {
    install_panic_hook();
    text::convert_table(table.as_deref(), from.as_deref(), to.as_deref()).map_err(throw)
}

/// A derivative table read from pasted text.
#[wasm_bindgen(js_name = parseTableText)]
pub fn parse_table_text(text: Option<String>, options: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::parse_table(text.as_deref(), options.as_deref()).map_err(throw)
}

/// Derivative curves of a case's sets at chosen reduced velocities.
#[wasm_bindgen(js_name = derivativeCurvesText)]
pub fn derivative_curves_text(
    case: Option<String>,
    options: Option<String>,
) -> Result<String, JsValue> {
    install_panic_hook();
    text::derivative_curves(case.as_deref(), options.as_deref()).map_err(throw)
}

/// The curves CSV of a result document (as `pkflutter --csv`).
#[wasm_bindgen(js_name = curvesCsvText)]
pub fn curves_csv_text(result: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::curves_csv(result.as_deref()).map_err(throw)
}

/// The summary CSV of a result document (as `pkflutter --summary-csv`).
#[wasm_bindgen(js_name = summaryCsvText)]
pub fn summary_csv_text(result: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::summary_csv(result.as_deref()).map_err(throw)
}

/// The flutter-mode CSV of a result document (participation, works, shares,
/// deck motion of every flutter point).
#[wasm_bindgen(js_name = mechanismCsvText)]
pub fn mechanism_csv_text(result: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::mechanism_csv(result.as_deref()).map_err(throw)
}

/// Mode shapes read from pasted text.
#[wasm_bindgen(js_name = parseShapesText)]
pub fn parse_shapes_text(text: Option<String>, options: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::parse_shapes(text.as_deref(), options.as_deref()).map_err(throw)
}

/// A frame model from the text of a JSON file.
#[wasm_bindgen(js_name = importFrameText)]
pub fn import_frame_text(text: Option<String>) -> Result<String, JsValue> {
    install_panic_hook();
    text::import_frame(text.as_deref()).map_err(throw)
}

/// Samples start..start+count of a case's Monte Carlo run (issue 12).
#[wasm_bindgen(js_name = uncertaintySamplesText)]
pub fn uncertainty_samples_text(
    case: Option<String>,
    start: Option<String>,
    count: Option<String>,
) -> Result<String, JsValue> {
    install_panic_hook();
    text::uncertainty_samples(case.as_deref(), start.as_deref(), count.as_deref()).map_err(throw)
}

/// The Monte Carlo summary of collected samples.
#[wasm_bindgen(js_name = uncertaintySummaryText)]
pub fn uncertainty_summary_text(
    case: Option<String>,
    samples: Option<String>,
) -> Result<String, JsValue> {
    install_panic_hook();
    text::uncertainty_summary(case.as_deref(), samples.as_deref()).map_err(throw)
}

/// The version of pkflutter (the crate's version), e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    text::version()
}
