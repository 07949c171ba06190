//! Reading the arguments of the text-level API ([`super::text`]): each
//! argument is the JSON text of one JS argument (`None` when it was
//! `undefined`), as the npm package's JS layer serialises it.
//!
//! Two kinds of argument:
//!
//! - **Documents** (a case, a table, reduced velocities, a result): the JS
//!   layer passes a string argument through unchanged (it already is JSON
//!   text) and serialises anything else, so invalid JSON here means the user
//!   gave a string that is not JSON.
//! - **Scalars and options** (`text`, `convention`, `from`, `to`,
//!   `options`): always JSON-encoded, so a string arrives as a JSON string
//!   literal and anything else is reported with its type.

pub use crate::case::reader::describe;
use crate::error::{join, Error, ErrorCode};
use serde_json::{Map, Value};

/// A document argument, named `what` in messages ("the case"), whose
/// problems are located under `root` (`""` for the argument itself);
/// `expected` says what to give ("an object or its JSON text").
pub fn document(arg: Option<&str>, what: &str, root: &str, expected: &str) -> Result<Value, Error> {
    let Some(text) = arg else {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            root,
            format!("{what} is undefined; expected {expected}"),
        ));
    };
    // a UTF-8 byte-order mark (as some Windows editors write) is not content
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(Error::one(
            ErrorCode::InvalidJson,
            root,
            format!("{what} is an empty string; expected {expected}"),
        ));
    }
    serde_json::from_str(text).map_err(|e| {
        Error::one(
            ErrorCode::InvalidJson,
            root,
            format!("{what} is a string but not valid JSON: {e}; pass {expected}",),
        )
    })
}

/// A JSON-encoded scalar or options argument (see the module documentation);
/// `None` when the JS argument was `undefined`.
pub fn encoded(arg: Option<&str>, name: &str, path: &str) -> Result<Option<Value>, Error> {
    let Some(text) = arg else { return Ok(None) };
    serde_json::from_str(text).map(Some).map_err(|e| {
        Error::one(
            ErrorCode::InvalidJson,
            path,
            format!(
                "{name} is not JSON-encoded ({e}); the JS layer must pass JSON.stringify(value)"
            ),
        )
    })
}

/// A string argument: `name is <describe>, expected <expected>` at `path`
/// otherwise.
pub fn string(arg: Option<&str>, name: &str, path: &str, expected: &str) -> Result<String, Error> {
    match encoded(arg, name, path)? {
        Some(Value::String(s)) => Ok(s),
        other => Err(Error::one(
            ErrorCode::InvalidInput,
            path,
            format!(
                "{name} is {}, expected {expected}",
                describe(other.as_ref())
            ),
        )),
    }
}

/// An options object at `/options`: empty when absent or `null`; a key not in
/// `known` is an `unknown_field` naming the known ones (`example` shows an
/// options object in the message for a non-object).
pub fn options(
    arg: Option<&str>,
    known: &[&str],
    example: &str,
) -> Result<Map<String, Value>, Error> {
    let v = encoded(arg, "options", "/options")?;
    let map = match v {
        None | Some(Value::Null) => return Ok(Map::new()),
        Some(Value::Object(map)) => map,
        Some(other) => {
            return Err(Error::one(
                ErrorCode::InvalidInput,
                "/options",
                format!(
                    "options is {}, expected an object such as {example}",
                    describe(Some(&other))
                ),
            ))
        }
    };
    if let Some(key) = map.keys().find(|k| !known.contains(&k.as_str())) {
        let list = match known {
            [one] => format!("the only option is {one}"),
            _ => format!("the options are {}", known.join(", ")),
        };
        return Err(Error::one(
            ErrorCode::UnknownField,
            join("/options", key),
            format!("unknown option \"{key}\"; {list}"),
        ));
    }
    Ok(map)
}

/// The `decimalComma` option of the text readers: `Some(true)` (0,25),
/// `Some(false)` (0.25) or `None` (detect; absent or null).
pub fn decimal_comma(options: &Map<String, Value>) -> Result<Option<bool>, Error> {
    match options.get("decimalComma") {
        None | Some(Value::Null) => Ok(None),
        Some(Value::Bool(b)) => Ok(Some(*b)),
        Some(other) => Err(Error::one(
            ErrorCode::InvalidInput,
            "/options/decimalComma",
            format!(
                "decimalComma is {}, expected true (0,25), false (0.25) or null (detect)",
                describe(Some(other))
            ),
        )),
    }
}

/// A `text` argument (pasted table or file contents) as the string itself.
pub fn text(arg: Option<&str>, expected: &str) -> Result<String, Error> {
    string(arg, "text", "/text", expected)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn documents() {
        let e = document(None, "the case", "", "an object or its JSON text").unwrap_err();
        assert_eq!(e.first().code, ErrorCode::InvalidInput);
        assert!(e.first().message.contains("undefined"));
        let e = document(Some(" "), "the case", "", "x").unwrap_err();
        assert_eq!(e.first().code, ErrorCode::InvalidJson);
        let e = document(Some("{\n\"a\": "), "the case", "/r", "x").unwrap_err();
        assert_eq!(
            (e.first().code, e.first().path.as_str()),
            (ErrorCode::InvalidJson, "/r")
        );
        assert!(
            e.first().message.contains("line 2 column"),
            "{}",
            e.first().message
        );
        assert_eq!(
            document(Some("\u{feff}[1]"), "t", "", "x").unwrap(),
            serde_json::json!([1])
        );
    }

    #[test]
    fn strings_and_options() {
        assert_eq!(string(Some("\"a\""), "from", "/from", "x").unwrap(), "a");
        let e = string(Some("5"), "text", "/text", "a string").unwrap_err();
        assert_eq!(e.first().message, "text is 5 (a number), expected a string");
        let e = string(None, "to", "/to", "a name").unwrap_err();
        assert_eq!(
            (e.first().path.as_str(), e.first().message.as_str()),
            ("/to", "to is undefined, expected a name")
        );
        assert!(options(None, &["a"], "{}").unwrap().is_empty());
        assert!(options(Some("null"), &["a"], "{}").unwrap().is_empty());
        let e = options(Some("[]"), &["a"], "{}").unwrap_err();
        assert_eq!(e.first().path, "/options");
        let e = options(Some("{\"b\":1}"), &["a"], "{}").unwrap_err();
        assert_eq!(
            (e.first().code, e.first().path.as_str()),
            (ErrorCode::UnknownField, "/options/b")
        );
        let o = options(Some("{\"decimalComma\":\"yes\"}"), &["decimalComma"], "{}").unwrap();
        assert_eq!(
            decimal_comma(&o).unwrap_err().first().path,
            "/options/decimalComma"
        );
    }
}
