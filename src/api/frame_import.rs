//! Importing a space-frame model (Namini et al. 1992, Fig. 1) from the text
//! of a JSON file, for `structure.frame` of a case.

use crate::case::reader::{show, type_name};
use crate::error::{Error, ErrorCode};
use serde_json::{json, Value};

/// What a frame file may be, for messages.
const ACCEPTED: &str = "a frame model {\"nodes\": [...], \"members\": [...], \"modes\": [...]}, \
     the same wrapped as {\"frame\": {...}}, or a whole case with \"structure\": {\"frame\": {...}}";

/// `{"frame": F}` where F is the frame object of `text` as given (not
/// checked further: the case reader does that when it is used): `text` is
/// a frame model (an object with `"nodes"`), `{"frame": F}`, or a case with
/// `structure.frame`. Errors: `invalid_json` with the line and column, or
/// `invalid_input` at `""` when no object with `"nodes"` is found.
pub fn import_frame(text: &str) -> Result<Value, Error> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(Error::one(
            ErrorCode::InvalidJson,
            "",
            format!("the file is empty; expected {ACCEPTED}"),
        ));
    }
    let v: Value = serde_json::from_str(text).map_err(|e| {
        Error::one(
            ErrorCode::InvalidJson,
            "",
            format!(
                "the file is not valid JSON: {e} (line {}, column {})",
                e.line(),
                e.column()
            ),
        )
    })?;
    let candidates = [
        Some(&v),
        v.get("frame"),
        v.get("structure").and_then(|s| s.get("frame")),
    ];
    let found = candidates
        .into_iter()
        .flatten()
        .find(|f| f.as_object().is_some_and(|o| o.contains_key("nodes")));
    match found {
        Some(frame) => Ok(json!({ "frame": frame })),
        None => {
            let what = match &v {
                Value::Object(o) if o.is_empty() => "an empty object".to_string(),
                Value::Object(o) => format!(
                    "an object with {}",
                    o.keys()
                        .take(6)
                        .map(|k| format!("\"{k}\""))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                other => format!("{} ({})", show(other), type_name(other)),
            };
            Err(Error::one(
                ErrorCode::InvalidInput,
                "",
                format!("no \"nodes\" were found: the file holds {what}; expected {ACCEPTED}"),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_three_shapes_as_given() {
        let frame =
            json!({"nodes": [{"x": 0, "y": 0, "z": 0}], "members": [], "modes": [], "extra": 1});
        for text in [
            frame.to_string(),
            json!({ "frame": frame }).to_string(),
            json!({"deck_width": 3, "structure": { "frame": frame }}).to_string(),
        ] {
            assert_eq!(
                import_frame(&text).unwrap(),
                json!({ "frame": frame }),
                "{text}"
            );
        }
    }

    #[test]
    fn errors() {
        let e = import_frame("{\n  \"nodes\": [1,\n}").unwrap_err();
        assert_eq!(e.first().code, ErrorCode::InvalidJson);
        assert!(e.first().message.contains("line 3"), "{e}");
        for text in [
            "{}",
            "[1]",
            "{\"frame\": {\"members\": []}}",
            "{\"structure\": {\"modal\": {}}}",
            "5",
        ] {
            let e = import_frame(text).unwrap_err();
            assert_eq!(
                (e.first().code, e.first().path.as_str()),
                (ErrorCode::InvalidInput, ""),
                "{text}"
            );
            assert!(e.first().message.contains("no \"nodes\" were found"), "{e}");
        }
        assert_eq!(
            import_frame(" ").unwrap_err().first().code,
            ErrorCode::InvalidJson
        );
    }
}
