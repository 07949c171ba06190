//! The WebAssembly binding: the JS API of the npm package `pkflutter`.
//!
//! This is the only module that imports `wasm_bindgen` or `js_sys`, and it
//! holds no engineering: each export converts its JS arguments to
//! [`serde_json::Value`], calls the matching function of [`crate::api`] (or
//! [`crate::io::table_text`]) and converts the answer back.
//!
//! Conventions of every export:
//!
//! - **Input.** A case (or table) is a plain JS object, or its JSON text.
//!   Objects are read like `JSON.stringify` reads them, but strictly: a
//!   property whose value is `undefined` counts as absent (a TypeScript
//!   optional field), while `undefined` anywhere else, functions, symbols,
//!   BigInts, `NaN`/`±Infinity`, `Map`s, `Set`s, `Date`s and circular
//!   references are errors naming the JSON pointer of the value. Integral
//!   numbers become JSON integers, so a case given as an object reads exactly
//!   like the same case given as text. Typed arrays (`Float64Array`, ...) are
//!   read as arrays of numbers.
//! - **Output.** Plain objects and arrays (never class handles, never `Map`s),
//!   the same JSON as the command-line program. `serde_json::Value` cannot hold
//!   a non-finite number, so the output never contains `NaN`.
//! - **Errors.** A JS `Error` whose `message` is the first problem
//!   (`"invalid_input at /wind/u_min: ..."`), with string properties `code`
//!   and `path` (JSON pointer, `""` for the whole argument) of the first
//!   problem, and `problems`: every problem as `{code, path, message}`.
//!   `validate` returns the problems instead of throwing.
//! - **Panics.** wasm32 builds abort on panic, which JS sees as a
//!   `RuntimeError: unreachable` and which leaves the module unusable. The
//!   core is written never to panic on any input; in case it still does, a
//!   panic hook prints the panic message to `console.error` first, so that
//!   the report can be acted on.

use crate::api;
use crate::error::{join, Error, ErrorCode, Problem};
use crate::io::table_text::{self, TableTextOptions};
use js_sys::{Array, Object, Reflect};
use serde_json::{Map, Value};
use std::sync::Once;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** Convention a derivative table is quoted in (docs/case-format.md):
 * `"namini1992"`: forces referenced to ½ρU²(2B), the paper's nine derivatives
 * H1-H3, P1-P3, A1-A3; `"simiu-scanlan"`: ½ρU²B, all eighteen. */
export type Convention = "namini1992" | "simiu-scanlan";

/** The eighteen flutter-derivative names (without the star). */
export type DerivativeName =
  | "H1" | "H2" | "H3" | "H4" | "H5" | "H6"
  | "P1" | "P2" | "P3" | "P4" | "P5" | "P6"
  | "A1" | "A2" | "A3" | "A4" | "A5" | "A6";

/** A table of flutter derivatives against reduced velocity U/(NB), strictly
 * increasing; each derivative column has one value per row. */
export type DerivativeTable = {
  reduced_velocity: number[];
  /** Where the values come from (free text, ignored by the computation). */
  source?: string;
} & { [D in DerivativeName]?: number[] };

/** Quasi-steady derivatives from static coefficients (referenced to B, B²). */
export interface QuasiSteady {
  cl: number;
  cd: number;
  cm: number;
  /** Slopes per radian. */
  dcl_dalpha: number;
  dcd_dalpha: number;
  dcm_dalpha: number;
  /** Rotation lag as a fraction of B (default 0). */
  rotation_lag?: number;
}

/** One derivative set: exactly one of `table`, `theodorsen`, `quasi_steady`. */
export type DerivativeSet =
  | { table: DerivativeTable }
  | { theodorsen: Record<string, never> }
  | { quasi_steady: QuasiSteady };

/** Name, natural frequency and mechanical damping of a mode. */
export interface ModeHeader {
  /** Default `"mode N"`. Names must be unique within a structure. */
  name?: string;
  frequency_hz: number;
  /** Fraction of critical, e.g. 0.005 for 0.5 %. */
  damping_ratio: number;
}

export interface SectionMode extends ModeHeader {
  dof: "heave" | "sway" | "torsion";
}

/** A section model per unit span. */
export interface SectionModel {
  /** kg/m */
  mass: number;
  /** Mass moment of inertia, kg·m²/m. */
  inertia: number;
  /** Name of a set in `Case.derivatives`. */
  derivatives: string;
  modes: SectionMode[];
}

/** A portion of the deck with its own derivative set (modal model). */
export interface ModalSegment {
  /** Station x in m. */
  from: number;
  to: number;
  derivatives: string;
  /** Deck width in m (default: the model's width). */
  width?: number;
}

/** A mode of a modal model: shape values at the stations. */
export interface ModalMode extends ModeHeader {
  /** Required unless the model gives mass_per_length and inertia_per_length. */
  generalized_mass?: number;
  /** Heave shape in m (downward), one value per station. */
  heave?: number[];
  /** Sway shape in m (downwind). */
  sway?: number[];
  /** Twist in rad (nose-up). */
  torsion?: number[];
}

/** Stations along the deck with mode shapes there. Give exactly one of
 * `derivatives` and `segments`. */
export interface ModalModel {
  /** x in m, strictly increasing, at least 2. */
  stations: number[];
  derivatives?: string;
  segments?: ModalSegment[];
  /** Deck width in m (default: Case.deck_width). */
  width?: number;
  /** kg/m: one number, or one per station. */
  mass_per_length?: number | number[];
  /** kg·m²/m: one number, or one per station. */
  inertia_per_length?: number | number[];
  modes: ModalMode[];
}

export interface FrameNode {
  /** Default: the index in `nodes`. */
  id?: number | string;
  /** Global coordinates in m: x along the span, y up, z lateral downwind. */
  x: number;
  y: number;
  z: number;
}

export interface FrameMember {
  id?: number | string;
  /** Node ids of the two ends. */
  i: number | string;
  j: number | string;
  /** Deck width in m (default: Case.deck_width). */
  width?: number;
  /** Default: the frame's `derivatives`. */
  derivatives?: string;
}

export interface FrameMode extends ModeHeader {
  /** Φᵀ M Φ */
  generalized_mass: number;
  /** One [ux, uy, uz (m), rx, ry, rz (rad)] per node, in the order of nodes. */
  shape: number[][];
}

/** The paper's space-frame deck (Namini et al. 1992, Fig. 1). */
export interface FrameModel {
  nodes: FrameNode[];
  members: FrameMember[];
  derivatives?: string;
  modes: FrameMode[];
}

/** Exactly one of `section`, `modal`, `frame`. */
export type Structure =
  | { section: SectionModel }
  | { modal: ModalModel }
  | { frame: FrameModel };

export interface WindRange {
  u_min: number;
  u_max: number;
  u_step: number;
  /** Default "m/s". */
  unit?: "m/s" | "km/h";
}

export interface Incidence {
  angle_deg: number;
  /** Derivative set at this angle. */
  derivatives: string;
}

export interface Stage {
  name?: string;
  structure: Structure;
}

/** A flutter case (docs/case-format.md, schema/case.schema.json). SI units. */
export interface Case {
  $schema?: string;
  name?: string;
  description?: string;
  /** kg/m³, default 1.25. */
  air_density?: number;
  /** B in m: the reference width of K = Bω/U and of the derivatives. */
  deck_width: number;
  /** Required when any set is a table; never guessed. */
  derivative_convention?: Convention;
  /** Named derivative sets, referenced by name from the structure. */
  derivatives: { [name: string]: DerivativeSet };
  structure: Structure;
  wind: WindRange;
  /** Default "pkf" (the paper's determinant iteration). */
  method?: "pkf" | "eigen";
  /** A flutter profile: one analysis per angle of incidence. */
  incidence?: Incidence[];
  /** In the unit of wind.unit. */
  design_speed?: number;
  /** Construction stages analysed with the same sets and wind. */
  stages?: Stage[];
}

/** The flutter point: the lowest speed where some mode's δ crosses zero. */
export interface Flutter {
  velocity_m_s: number;
  velocity_km_h: number;
  frequency_hz: number;
  /** U/(NB) at flutter, N the flutter frequency. */
  reduced_velocity: number;
  /** K = Bω/U at flutter. */
  reduced_frequency: number;
  /** Name of the critical mode. */
  mode: string;
  kind: "damping-driven" | "stiffness-driven";
}

/** Pre- and postflutter curves of one mode (paper Figs. 13-16). */
export interface Curve {
  velocity_m_s: number[];
  /** δ = Re p / Im p (the paper's "logarithmic decrement"). */
  delta: number[];
  /** ζ = −δ/√(1+δ²); negative means unstable. */
  damping_ratio: number[];
  frequency_hz: number[];
}

export interface ModeResult {
  name: string;
  natural_frequency_hz: number;
  mechanical_damping_ratio: number;
  generalized_mass: number;
  curve: Curve;
}

/** Scanlan's single-mode criterion for one mode. */
export interface Scanlan {
  mode: string;
  velocity_m_s: number;
  velocity_km_h: number;
  frequency_hz: number;
}

export interface ResultWarning {
  code: string;
  message: string;
  /** JSON pointer to the input it concerns. */
  path?: string;
  velocity_m_s?: number;
  mode?: string;
}

export interface StructureResult {
  flutter: Flutter | null;
  modes: ModeResult[];
  /** One entry per mode; null where the criterion predicts no flutter. */
  scanlan: (Scanlan | null)[];
}

export interface ProfilePoint {
  angle_deg: number;
  derivatives: string;
  flutter: Flutter | null;
  scanlan: (Scanlan | null)[];
  /** Flutter speed / design speed. */
  margin?: number;
}

export interface StageResult extends StructureResult {
  name: string;
}

/** The result document: the same JSON as the command-line program. */
export interface AnalysisResult extends StructureResult {
  name?: string;
  method: "pkf" | "eigen";
  derivative_convention: Convention | null;
  air_density: number;
  deck_width: number;
  /** [u_min, u_max, u_step] in m/s. */
  wind_m_s: [number, number, number];
  profile?: ProfilePoint[];
  design_speed_m_s?: number;
  /** Lowest flutter speed / design speed. */
  margin?: number;
  stages?: StageResult[];
  warnings: ResultWarning[];
  /** pkflutter version that computed this. */
  version: string;
}

/** Machine-readable class of a problem (`error.code`). */
export type ErrorCode =
  | "invalid_json"
  | "invalid_input"
  | "missing_field"
  | "unknown_field"
  | "unknown_reference"
  | "too_large"
  | "no_convergence"
  | "invalid_table";

/** One problem with an input or a computation. */
export interface Problem {
  code: ErrorCode;
  /** JSON pointer (RFC 6901) to the offending field; "" for the whole argument. */
  path: string;
  /** A sentence a user can act on. */
  message: string;
}

/** What every function of this package throws. */
export interface PkflutterError extends Error {
  /** Code of the first problem. */
  code: ErrorCode;
  /** Path of the first problem. */
  path: string;
  /** All problems, the most relevant first. */
  problems: Problem[];
}

export interface ParseTableOptions {
  /** true: numbers use a decimal comma (0,25); false: a decimal point;
   * absent or null: detected from the cells. */
  decimalComma?: boolean | null;
}

/** A derivative table read from text. */
export interface ParsedTable {
  /** Ready for `{ table }` in a derivative set; the text says nothing of the
   * convention, so the case must state `derivative_convention`. */
  table: DerivativeTable;
  /** The column delimiter found: "\t", ";", "," or " " (runs of spaces). */
  delimiter: "\t" | ";" | "," | " ";
  /** Whether numbers were read with a decimal comma. */
  decimalComma: boolean;
  /** Things worth knowing that did not prevent reading. */
  warnings: string[];
}
"#;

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

/// Analyse a case; the result document as a plain object.
///
/// Throws a `PkflutterError` for an invalid case (every problem in
/// `error.problems`) or a failed computation.
#[wasm_bindgen(unchecked_return_type = "AnalysisResult")]
pub fn analyze(
    #[wasm_bindgen(
        unchecked_param_type = "Case | string",
        param_description = "the case as an object or as JSON text"
    )]
    case: JsValue,
) -> Result<JsValue, JsValue> {
    install_panic_hook();
    let v = argument(&case, "the case").map_err(|e| js_error(&e))?;
    let out = api::analyze(&v).map_err(|e| js_error(&e))?;
    to_js(&out)
}

/// Every problem of a case, `[]` when it is valid. Never throws for a bad
/// case: an argument that is not a case at all is reported as a problem too.
#[wasm_bindgen(unchecked_return_type = "Problem[]")]
pub fn validate(
    #[wasm_bindgen(
        unchecked_param_type = "Case | string",
        param_description = "the case as an object or as JSON text"
    )]
    case: JsValue,
) -> JsValue {
    install_panic_hook();
    let problems = match argument(&case, "the case") {
        Ok(v) => api::validate(&v),
        Err(e) => e.problems,
    };
    problems
        .iter()
        .map(problem_object)
        .collect::<Array>()
        .into()
}

/// Theodorsen's flat-plate derivatives at the given reduced velocities
/// U/(NB), as a derivative table in `convention`.
#[wasm_bindgen(js_name = theodorsenTable, unchecked_return_type = "DerivativeTable")]
pub fn theodorsen_table(
    #[wasm_bindgen(
        js_name = reducedVelocities,
        unchecked_param_type = "ArrayLike<number> | string",
        param_description = "reduced velocities U/(NB), each in [0.001, 10000]"
    )]
    reduced_velocities: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Convention")] convention: JsValue,
) -> Result<JsValue, JsValue> {
    install_panic_hook();
    let run = || -> Result<Value, Error> {
        let rv = argument_at(
            &reduced_velocities,
            "/reduced_velocities",
            "reducedVelocities",
        )?;
        let conv = string_argument(&convention, "/convention", "convention", CONVENTIONS)?;
        api::theodorsen_table(&rv, &conv)
    };
    run().map_err(|e| js_error(&e)).and_then(|v| to_js(&v))
}

/// Convert a derivative table between conventions.
#[wasm_bindgen(js_name = convertTable, unchecked_return_type = "DerivativeTable")]
pub fn convert_table(
    #[wasm_bindgen(unchecked_param_type = "DerivativeTable | string")] table: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Convention")] from: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Convention")] to: JsValue,
) -> Result<JsValue, JsValue> {
    install_panic_hook();
    let run = || -> Result<Value, Error> {
        let t = argument(&table, "the table")?;
        let from = string_argument(&from, "/from", "from", CONVENTIONS)?;
        let to = string_argument(&to, "/to", "to", CONVENTIONS)?;
        api::convert_table(&t, &from, &to)
    };
    run().map_err(|e| js_error(&e)).and_then(|v| to_js(&v))
}

/// Scanlan's single-mode criterion alone, per mode of the main structure
/// (`null` where it predicts no flutter in the wind range).
#[wasm_bindgen(js_name = scanlanCriterion, unchecked_return_type = "(Scanlan | null)[]")]
pub fn scanlan_criterion(
    #[wasm_bindgen(unchecked_param_type = "Case | string")] case: JsValue,
) -> Result<JsValue, JsValue> {
    install_panic_hook();
    let v = argument(&case, "the case").map_err(|e| js_error(&e))?;
    let out = api::scanlan_criterion(&v).map_err(|e| js_error(&e))?;
    to_js(&out)
}

/// Read a derivative table from text pasted from a spreadsheet or loaded from
/// a CSV/TSV file: a header row naming the columns (`U/NB`, `H1*`, `A2*`, ...)
/// and rows of numbers. Errors have code `invalid_table` and a path naming the
/// line or column; `/text` and `/options/...` name a bad argument.
#[wasm_bindgen(js_name = parseTable, unchecked_return_type = "ParsedTable")]
pub fn parse_table(
    #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "ParseTableOptions | null")] options: JsValue,
) -> Result<JsValue, JsValue> {
    install_panic_hook();
    let run = || -> Result<Value, Error> {
        let Some(text) = text.as_string() else {
            return Err(Error::one(
                ErrorCode::InvalidInput,
                "/text",
                format!(
                    "text is {}, expected the table as a string (text copied from a spreadsheet, or a CSV/TSV file's contents)",
                    describe(&text)
                ),
            ));
        };
        let options = table_options(&options)?;
        let t = table_text::parse_table(&text, &options)?;
        Ok(serde_json::json!({
            "table": t.to_json(),
            "delimiter": t.delimiter.to_string(),
            "decimalComma": t.decimal_comma,
            "warnings": t.warnings,
        }))
    };
    run().map_err(|e| js_error(&e)).and_then(|v| to_js(&v))
}

/// The version of pkflutter (the crate's version), e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

const CONVENTIONS: &str = "\"namini1992\" or \"simiu-scanlan\"";

fn table_options(options: &JsValue) -> Result<TableTextOptions, Error> {
    let mut out = TableTextOptions::default();
    if options.is_undefined() || options.is_null() {
        return Ok(out);
    }
    let v = js_to_json(options, "/options", 0).map_err(Error::from)?;
    let Value::Object(map) = v else {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/options",
            format!(
                "options is {}, expected an object such as {{decimalComma: true}}",
                describe(options)
            ),
        ));
    };
    for (key, value) in &map {
        match (key.as_str(), value) {
            ("decimalComma", Value::Bool(b)) => out.decimal_comma = Some(*b),
            ("decimalComma", Value::Null) => out.decimal_comma = None,
            ("decimalComma", other) => {
                let message = format!(
                    "decimalComma is {other}, expected true (0,25), false (0.25) or null (detect)"
                );
                return Err(Error::one(
                    ErrorCode::InvalidInput,
                    "/options/decimalComma",
                    message,
                ));
            }
            (other, _) => {
                return Err(Error::one(
                    ErrorCode::UnknownField,
                    join("/options", other),
                    format!("unknown option \"{other}\"; the only option is decimalComma"),
                ))
            }
        }
    }
    Ok(out)
}

/// A string argument (a convention name).
fn string_argument(v: &JsValue, path: &str, name: &str, expected: &str) -> Result<String, Error> {
    v.as_string().ok_or_else(|| {
        Error::one(
            ErrorCode::InvalidInput,
            path,
            format!("{name} is {}, expected {expected}", describe(v)),
        )
    })
}

/// A structured argument given as a JS value or as JSON text; problems are
/// located relative to the argument (path `""` is the argument itself).
fn argument(v: &JsValue, what: &str) -> Result<Value, Error> {
    if let Some(text) = v.as_string() {
        return json_text(&text, what, "");
    }
    if v.is_undefined() {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "",
            format!("{what} is undefined; expected an object or its JSON text"),
        ));
    }
    js_to_json(v, "", 0).map_err(Error::from)
}

/// Like [`argument`], for an argument whose problems the core reports under
/// `root` (e.g. `/reduced_velocities`).
fn argument_at(v: &JsValue, root: &str, name: &str) -> Result<Value, Error> {
    if let Some(text) = v.as_string() {
        return json_text(&text, name, root);
    }
    if v.is_undefined() {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            root,
            format!("{name} is undefined; expected an array of numbers"),
        ));
    }
    js_to_json(v, root, 0).map_err(Error::from)
}

fn json_text(text: &str, what: &str, path: &str) -> Result<Value, Error> {
    if text.trim().is_empty() {
        return Err(Error::one(
            ErrorCode::InvalidJson,
            path,
            format!("{what} is an empty string; expected an object or its JSON text"),
        ));
    }
    serde_json::from_str(text).map_err(|e| {
        Error::one(
            ErrorCode::InvalidJson,
            path,
            format!("{what} is a string but not valid JSON: {e}; pass an object, or JSON text"),
        )
    })
}

/// Deepest nesting accepted; a case needs under ten levels, so more means a
/// circular reference or a mistake.
const MAX_DEPTH: usize = 64;

/// Largest integer that every f64 below it represents exactly (2^53).
const EXACT_INTEGERS: f64 = 9_007_199_254_740_992.0;

/// Convert a JS value to JSON, strictly (see the module documentation).
fn js_to_json(v: &JsValue, path: &str, depth: usize) -> Result<Value, Problem> {
    let bad = |what: String| Problem::new(ErrorCode::InvalidInput, path, what);
    // the subject of a message is built only when there is a message: this
    // runs for every value of a case, mostly on success
    let at = || subject(path);
    if v.is_null() {
        return Ok(Value::Null);
    }
    if let Some(b) = v.as_bool() {
        return Ok(Value::Bool(b));
    }
    if let Some(x) = v.as_f64() {
        return number(x).ok_or_else(|| {
            bad(format!(
                "{} is {}, which JSON cannot hold; give a finite number",
                at(),
                describe(v)
            ))
        });
    }
    if let Some(s) = v.as_string() {
        return Ok(Value::String(s));
    }
    if v.is_undefined() {
        return Err(bad(format!(
            "{} is undefined; give a value (JSON has no undefined; use null where null is allowed, or leave the field out)",
            at()
        )));
    }
    if v.is_function() || v.is_symbol() || v.is_bigint() || !v.is_object() {
        return Err(bad(format!(
            "{} is {}; expected a JSON value (object, array, string, number, boolean or null)",
            at(),
            describe(v)
        )));
    }
    if depth >= MAX_DEPTH {
        return Err(Problem::new(
            ErrorCode::TooLarge,
            path,
            format!(
                "{} is nested more than {MAX_DEPTH} levels deep; is there a circular reference?",
                at()
            ),
        ));
    }
    if Array::is_array(v) {
        let a = Array::from(v);
        if let Some(numbers) = numeric_array(&a, depth) {
            return Ok(numbers);
        }
        let mut out = Vec::with_capacity(a.length() as usize);
        for (i, item) in a.iter().enumerate() {
            // fast path for the bulk of a case (tables, shapes): finite numbers
            if let Some(x) = item.as_f64() {
                if let Some(n) = number(x) {
                    out.push(n);
                    continue;
                }
            }
            let p = join(path, i);
            if item.is_undefined() {
                return Err(Problem::new(
                    ErrorCode::InvalidInput,
                    p.clone(),
                    format!(
                        "{} is undefined (an empty slot or an undefined entry); give a value",
                        subject(&p)
                    ),
                ));
            }
            out.push(js_to_json(&item, &p, depth + 1)?);
        }
        return Ok(Value::Array(out));
    }
    if let Some(kind) = unsupported_object(v) {
        return Err(bad(format!(
            "{} is {kind}; expected a plain object or array{}",
            at(),
            if kind == "a Map" {
                " (convert it with Object.fromEntries(map))"
            } else {
                ""
            }
        )));
    }
    if js_sys::ArrayBuffer::is_view(v) {
        let numbers = js_sys::Float64Array::new(v).to_vec();
        return numbers
            .iter()
            .enumerate()
            .map(|(i, x)| {
                number(*x).ok_or_else(|| {
                    Problem::new(
                        ErrorCode::InvalidInput,
                        join(path, i),
                        format!(
                            "element {} is {x}, which JSON cannot hold; give a finite number",
                            join(path, i)
                        ),
                    )
                })
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Value::Array);
    }
    let obj: &Object = v.unchecked_ref();
    let mut out = Map::new();
    for key in Object::keys(obj).iter() {
        let Some(k) = key.as_string() else { continue };
        let p = join(path, &k);
        let item = Reflect::get(obj, &key).map_err(|_| {
            Problem::new(
                ErrorCode::InvalidInput,
                p.clone(),
                format!("reading {} threw an exception", subject(&p)),
            )
        })?;
        if item.is_undefined() {
            continue; // an optional field left out
        }
        out.insert(k, js_to_json(&item, &p, depth + 1)?);
    }
    Ok(Value::Object(out))
}

/// Shortest array worth [`numeric_array`]'s one `JSON.stringify` call.
const NUMERIC_ARRAY_MIN: u32 = 16;

/// An array of finite numbers, or of arrays of them to any depth (mode
/// shapes, derivative columns: the bulk of a large case), read with one
/// `JSON.stringify` call and serde_json instead of two or three calls into JS
/// per element. None (the caller then reads element by element, which names
/// any bad element) when it holds anything else: JSON.stringify turns NaN,
/// ±Infinity, undefined, holes and functions into `null` and typed arrays
/// into objects, all of which fail the check that every leaf is a number;
/// circular arrays and BigInts make it throw. Each number goes through
/// [`number`], as element by element, so both read the same values.
fn numeric_array(a: &Array, depth: usize) -> Option<Value> {
    if a.length() < NUMERIC_ARRAY_MIN {
        return None;
    }
    let first = a.get(0);
    if first.as_f64().is_none() && !Array::is_array(&first) {
        return None;
    }
    let text = js_sys::JSON::stringify(a).ok()?.as_string()?;
    let parsed: Value = serde_json::from_str(&text).ok()?;
    renumber(parsed, depth)
}

/// `v` with every number mapped through [`number`], if it is an array whose
/// leaves are all numbers and it nests no deeper than [`MAX_DEPTH`].
fn renumber(v: Value, depth: usize) -> Option<Value> {
    match v {
        Value::Number(n) => number(n.as_f64()?),
        Value::Array(items) if depth < MAX_DEPTH => items
            .into_iter()
            .map(|x| renumber(x, depth + 1))
            .collect::<Option<Vec<_>>>()
            .map(Value::Array),
        _ => None,
    }
}

/// What a path names, for messages: `"u_min"`, `element 3 of "stations"`,
/// `the argument`.
fn subject(path: &str) -> String {
    let unescape = |t: &str| t.replace("~1", "/").replace("~0", "~");
    let mut tokens = path.rsplitn(3, '/');
    let last = tokens.next().unwrap_or("");
    if path.is_empty() {
        return "the argument".to_string();
    }
    if last.parse::<usize>().is_ok() {
        return match tokens.next() {
            Some(parent) if !parent.is_empty() => {
                format!("element {last} of \"{}\"", unescape(parent))
            }
            _ => format!("element {last} of the argument"),
        };
    }
    format!("\"{}\"", unescape(last))
}

/// A JSON number: integral values within ±2^53 as integers (as
/// `JSON.parse(JSON.stringify(x))` would give), others as floats; `None` for
/// NaN and ±Infinity.
fn number(x: f64) -> Option<Value> {
    if !x.is_finite() {
        return None;
    }
    if x.fract() == 0.0 && x.abs() < EXACT_INTEGERS {
        return Some(Value::from(x as i64));
    }
    serde_json::Number::from_f64(x).map(Value::Number)
}

/// Objects that would silently turn into `{}` (or worse) as JSON.
fn unsupported_object(v: &JsValue) -> Option<&'static str> {
    if v.is_instance_of::<js_sys::Map>() {
        Some("a Map")
    } else if v.is_instance_of::<js_sys::Set>() {
        Some("a Set")
    } else if v.is_instance_of::<js_sys::Date>() {
        Some("a Date")
    } else if v.is_instance_of::<js_sys::RegExp>() {
        Some("a RegExp")
    } else if v.is_instance_of::<js_sys::Promise>() {
        Some("a Promise (await it first)")
    } else if v.is_instance_of::<js_sys::Error>() {
        Some("an Error")
    } else if v.is_instance_of::<js_sys::WeakMap>() || v.is_instance_of::<js_sys::WeakSet>() {
        Some("a WeakMap or WeakSet")
    } else if v.is_instance_of::<js_sys::ArrayBuffer>()
        || v.is_instance_of::<js_sys::DataView>()
        || v.is_instance_of::<js_sys::BigInt64Array>()
        || v.is_instance_of::<js_sys::BigUint64Array>()
    {
        Some("binary data (ArrayBuffer, DataView or a BigInt array)")
    } else {
        None
    }
}

/// A JS value and its type, for messages: `5 (a number)`, `undefined`.
fn describe(v: &JsValue) -> String {
    if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if let Some(b) = v.as_bool() {
        format!("{b} (a boolean)")
    } else if let Some(x) = v.as_f64() {
        let s = if x.is_nan() {
            "NaN".to_string()
        } else if x.is_infinite() {
            if x > 0.0 { "Infinity" } else { "-Infinity" }.to_string()
        } else {
            format!("{x}")
        };
        format!("{s} (a number)")
    } else if let Some(s) = v.as_string() {
        let short: String = s.chars().take(40).collect();
        let dots = if short.len() < s.len() { "..." } else { "" };
        format!("\"{short}{dots}\" (a string)")
    } else if v.is_function() {
        "a function".into()
    } else if v.is_symbol() {
        "a symbol".into()
    } else if v.is_bigint() {
        "a BigInt".into()
    } else if Array::is_array(v) {
        "an array".into()
    } else {
        "an object".into()
    }
}

/// A JSON value as plain JS objects and arrays: its text, made by serde_json
/// and read by the engine's own `JSON.parse` (one call into JS; building the
/// objects value by value from Rust made one call per value).
fn to_js(v: &Value) -> Result<JsValue, JsValue> {
    let text = serde_json::to_string(v).map_err(|e| e.to_string());
    text.and_then(|t| js_sys::JSON::parse(&t).map_err(|e| format!("{e:?}")))
        .map_err(|e| {
            js_error(&Error::one(
                ErrorCode::InvalidInput,
                "",
                format!("the result could not be converted to JS ({e}); please report this input"),
            ))
        })
}

fn problem_object(p: &Problem) -> JsValue {
    let o = Object::new();
    set(&o, "code", &p.code.as_str().into());
    set(&o, "path", &p.path.as_str().into());
    set(&o, "message", &p.message.as_str().into());
    o.into()
}

fn set(target: &Object, key: &str, value: &JsValue) {
    // Setting a data property on a fresh Object or Error cannot fail.
    let _ = Reflect::set(target, &key.into(), value);
}

/// The JS `Error` thrown for `e` (see the module documentation).
fn js_error(e: &Error) -> JsValue {
    let fallback;
    let problems: &[Problem] = if e.problems.is_empty() {
        fallback = [Problem::new(
            ErrorCode::InvalidInput,
            "",
            "the input is invalid",
        )];
        &fallback
    } else {
        &e.problems
    };
    let first = &problems[0];
    let message = match problems.len() {
        1 => first.to_string(),
        2 => format!("{first} (and 1 more problem, see error.problems)"),
        n => format!("{first} (and {} more problems, see error.problems)", n - 1),
    };
    let err = js_sys::Error::new(&message);
    set(&err, "code", &first.code.as_str().into());
    set(&err, "path", &first.path.as_str().into());
    let list: Array = problems.iter().map(problem_object).collect();
    set(&err, "problems", &list.into());
    err.into()
}
