//! The WebAssembly build computes the same numbers as the native one, through
//! the JS binding (`pkflutter::wasm`), to 1e-12 relative.
//!
//! Run: `npm run test:wasm`, which is
//!
//! ```text
//! node js/native-results.mjs        # native CLI on every case → target/native-results.json
//! cargo test --target wasm32-unknown-unknown --test wasm   # this file, under Node
//! ```
//!
//! (the runner, `wasm-bindgen-test-runner`, is set in `.cargo/config.toml`;
//! `wasm-pack test --node -- --test wasm` works as well).
//!
//! Design. The reference numbers are never frozen in this file: the first
//! step runs the native command-line program of the same source on every
//! `examples/*.json`, `tests/data/validation/*.json` and
//! `tests/js/cases/*.json`, and writes each case's text with its result (or,
//! for an invalid case, the CLI's problem list). This file embeds that dump
//! with `include_str!`, so cargo rebuilds the test whenever the dump changes,
//! and a new example is picked up without editing anything here. A stale dump
//! can only come from skipping the first step, which the npm script never
//! does. Natively this file compiles to nothing (`cargo test` skips it).
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Reflect, JSON};
use serde_json::Value;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::{console_log, wasm_bindgen_test};

/// Written by `node js/native-results.mjs` just before this test is built.
const NATIVE: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/target/native-results.json"
));

/// Largest accepted |wasm − native| / max(|wasm|, |native|, scale), where
/// scale is 0 for a single number and, for an element of an array of
/// numbers (a curve), the largest magnitude in that array: a δ or ζ curve
/// crossing zero is compared relative to its own size, since near the
/// crossing the last-bit differences of the platforms' `sin`/`exp` (glibc
/// natively, Rust's libm in wasm) grow without bound relative to the value.
const RELATIVE: f64 = 1e-12;

fn entries() -> Vec<Value> {
    let dump: Value = serde_json::from_str(NATIVE).expect("target/native-results.json is JSON");
    let list = dump["entries"].as_array().expect("entries").clone();
    assert!(!list.is_empty(), "the native dump holds no case");
    list
}

/// A returned JS value as JSON text, parsed back: also proves that the value
/// is plain JSON (a `Map` or a class handle would stringify to `{}`).
fn plain(v: &JsValue) -> Value {
    let text: String = JSON::stringify(v).expect("stringify").into();
    serde_json::from_str(&text).expect("the result is JSON")
}

/// Compare two documents; numbers to [`RELATIVE`]. Returns the worst
/// relative difference seen.
fn compare(got: &Value, want: &Value, path: &str, worst: &mut f64) -> Result<(), String> {
    compare_scaled(got, want, path, 0.0, worst)
}

fn compare_scaled(
    got: &Value,
    want: &Value,
    path: &str,
    scale: f64,
    worst: &mut f64,
) -> Result<(), String> {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if a != b {
                let rel = (a - b).abs() / a.abs().max(b.abs()).max(scale);
                *worst = worst.max(rel);
                if rel > RELATIVE {
                    return Err(format!(
                        "{path}: wasm {a:e} vs native {b:e} (relative difference {rel:e})"
                    ));
                }
            }
            Ok(())
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                return Err(format!(
                    "{path}: wasm has {} items, native {}",
                    a.len(),
                    b.len()
                ));
            }
            let scale = b
                .iter()
                .filter_map(Value::as_f64)
                .fold(0.0_f64, |m, x| m.max(x.abs()));
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare_scaled(x, y, &format!("{path}/{i}"), scale, worst)?;
            }
            Ok(())
        }
        (Value::Object(a), Value::Object(b)) => {
            let ka: Vec<_> = a.keys().collect();
            let kb: Vec<_> = b.keys().collect();
            if ka != kb {
                return Err(format!("{path}: wasm keys {ka:?}, native keys {kb:?}"));
            }
            for (k, x) in a {
                compare(x, &b[k], &format!("{path}/{k}"), worst)?;
            }
            Ok(())
        }
        (a, b) if a == b => Ok(()),
        (a, b) => Err(format!("{path}: wasm {a}, native {b}")),
    }
}

fn prop(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &key.into()).expect("property")
}

fn prop_str(v: &JsValue, key: &str) -> String {
    prop(v, key)
        .as_string()
        .unwrap_or_else(|| panic!("{key} is not a string"))
}

/// `[(code, path, message)]` of a thrown error's `problems`.
fn problems(err: &JsValue) -> Vec<(String, String, String)> {
    Array::from(&prop(err, "problems"))
        .iter()
        .map(|p| {
            (
                prop_str(&p, "code"),
                prop_str(&p, "path"),
                prop_str(&p, "message"),
            )
        })
        .collect()
}

/// The CLI prints each problem as `  CODE at PATH: MESSAGE` (PATH `/` for
/// the whole document).
fn cli_problems(stderr: &str) -> Vec<(String, String, String)> {
    stderr
        .lines()
        .filter_map(|l| l.strip_prefix("  "))
        .map(|l| {
            let (code, rest) = l.split_once(" at ").expect("CODE at PATH: MESSAGE");
            let (path, message) = rest.split_once(": ").expect("PATH: MESSAGE");
            let path = if path == "/" { "" } else { path };
            (code.to_string(), path.to_string(), message.to_string())
        })
        .collect()
}

#[wasm_bindgen_test]
fn every_case_gives_the_native_result() {
    let mut worst = 0.0_f64;
    let mut analysed = 0;
    for e in entries() {
        let file = e["file"].as_str().unwrap();
        let text = e["case"].as_str().unwrap();
        let object = JSON::parse(text).expect("case JSON");
        for (how, input) in [("object", object), ("JSON text", JsValue::from_str(text))] {
            let got = pkflutter::wasm::analyze(input);
            match (&e["result"], &e["error"]) {
                (want @ Value::Object(_), _) => {
                    let got = got.unwrap_or_else(|err| {
                        panic!("{file} ({how}): wasm threw {}", prop_str(&err, "message"))
                    });
                    if let Err(msg) = compare(&plain(&got), want, "", &mut worst) {
                        panic!("{file} ({how}): {msg}");
                    }
                    analysed += 1;
                }
                (_, Value::String(stderr)) => {
                    let err = got.expect_err("native rejects this case, wasm must too");
                    assert!(
                        err.is_instance_of::<js_sys::Error>(),
                        "{file}: not an Error"
                    );
                    let want = cli_problems(stderr);
                    assert!(!want.is_empty(), "{file}: no problem in {stderr}");
                    assert_eq!(problems(&err), want, "{file} ({how})");
                    assert_eq!(prop_str(&err, "code"), want[0].0);
                    assert_eq!(prop_str(&err, "path"), want[0].1);
                }
                _ => panic!("{file}: the dump has neither result nor error"),
            }
        }
    }
    assert!(analysed > 0);
    console_log!("{analysed} analyses match native; worst relative difference {worst:e}");
}

#[wasm_bindgen_test]
fn validate_agrees_with_analyze() {
    for e in entries() {
        let object = JSON::parse(e["case"].as_str().unwrap()).unwrap();
        let list = Array::from(&pkflutter::wasm::validate(object));
        let valid = e["result"].is_object();
        assert_eq!(list.length() == 0, valid, "{}", e["file"]);
    }
}

#[wasm_bindgen_test]
fn bad_arguments_throw_structured_errors() {
    let cases: Vec<(JsValue, &str, &str)> = vec![
        (JsValue::UNDEFINED, "invalid_input", ""),
        (JsValue::NULL, "invalid_input", ""),
        (JsValue::from_f64(3.0), "invalid_input", ""),
        (JsValue::from_str("{\"deck_width\": "), "invalid_json", ""),
        (JsValue::from_str(""), "invalid_json", ""),
        (Array::new().into(), "invalid_input", ""),
        (
            JSON::parse("{\"deck_width\": 1}").unwrap(),
            "missing_field",
            "/derivatives",
        ),
    ];
    for (input, code, path) in cases {
        let shown = format!("{input:?}");
        let err = pkflutter::wasm::analyze(input).expect_err(&shown);
        let err: &js_sys::Error = err.dyn_ref().expect("an Error object");
        let err: &JsValue = err.as_ref();
        assert_eq!(prop_str(err, "code"), code, "{shown}");
        assert_eq!(prop_str(err, "path"), path, "{shown}");
        assert!(!prop_str(err, "message").is_empty());
        let all = problems(err);
        assert_eq!((all[0].0.as_str(), all[0].1.as_str()), (code, path));
    }
}

#[wasm_bindgen_test]
fn a_nan_inside_the_case_is_named_by_its_path() {
    let e = &entries()[0];
    let case = JSON::parse(e["case"].as_str().unwrap()).unwrap();
    let wind = prop(&case, "wind");
    Reflect::set(&wind, &"u_step".into(), &JsValue::from_f64(f64::NAN)).unwrap();
    let err = pkflutter::wasm::analyze(case).expect_err("NaN");
    assert_eq!(prop_str(&err, "code"), "invalid_input");
    assert_eq!(prop_str(&err, "path"), "/wind/u_step");
}
