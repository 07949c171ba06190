//! A small JSON reader that remembers where it is (JSON pointer) and collects
//! every problem it meets, so that `validate` can list them all at once.

use crate::error::{join, ErrorCode};
use serde_json::{Map, Value};

/// Largest magnitude accepted for any physical number. Beyond it a value is
/// almost surely a paste error and would overflow squared terms.
pub const MAX_MAGNITUDE: f64 = 1e15;

/// The collector every reader of the crate shares (also the pasted-text
/// readers of [`crate::io`]).
pub use crate::error::Problems;

/// Short printable form of a JSON value for messages.
pub fn show(v: &Value) -> String {
    let s = v.to_string();
    if s.chars().count() > 60 {
        let cut: String = s.chars().take(57).collect();
        format!("{cut}...")
    } else {
        s
    }
}

/// A JSON value and its type, for messages: `5 (a number)`, `null`,
/// `["U/NB"] (an array)`; `undefined` for an absent argument.
pub fn describe(v: Option<&Value>) -> String {
    match v {
        None => "undefined".into(),
        Some(Value::Null) => "null".into(),
        Some(v) => format!("{} ({})", show(v), type_name(v)),
    }
}

/// Name of the JSON type of a value, for messages.
pub fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// A range bound for messages: plain up to a million, else `1e15`, `1e-6`.
fn bound(x: f64) -> String {
    if x != 0.0 && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// What a number must satisfy.
#[derive(Debug, Clone, Copy)]
pub enum Range {
    /// Any finite number within ±MAX_MAGNITUDE.
    Finite,
    /// Strictly positive.
    Positive,
    /// Zero or positive.
    NonNegative,
    /// Within [lo, hi].
    Between(f64, f64),
    /// Within [lo, hi).
    BetweenExclusiveHigh(f64, f64),
}

impl Range {
    /// Whether `x` satisfies the range (what [`Range::check`] tests, without
    /// its message: inlined into the readers of every number).
    #[inline]
    pub fn holds(self, x: f64) -> bool {
        let ok = match self {
            Range::Finite => true,
            Range::Positive => x > 0.0,
            Range::NonNegative => x >= 0.0,
            Range::Between(lo, hi) => x >= lo && x <= hi,
            Range::BetweenExclusiveHigh(lo, hi) => x >= lo && x < hi,
        };
        ok && x.abs() <= MAX_MAGNITUDE
    }

    pub fn check(self, x: f64) -> Result<(), String> {
        if self.holds(x) {
            Ok(())
        } else {
            Err(match self {
                Range::Finite => format!("a number of magnitude at most {MAX_MAGNITUDE:e}"),
                Range::Positive => "a positive number".into(),
                Range::NonNegative => "a number zero or greater".into(),
                Range::Between(lo, hi) => format!("a number from {} to {}", bound(lo), bound(hi)),
                Range::BetweenExclusiveHigh(lo, hi) => {
                    format!(
                        "a number from {} up to (not including) {}",
                        bound(lo),
                        bound(hi)
                    )
                }
            })
        }
    }
}

/// Read a number at `path`, checking its range; `what` describes the field with
/// its unit, e.g. "deck width B in m".
pub fn number(p: &mut Problems, v: &Value, path: &str, what: &str, range: Range) -> Option<f64> {
    match v.as_f64() {
        Some(x) if v.is_number() => match range.check(x) {
            Ok(()) => Some(x),
            Err(expected) => {
                p.push(
                    ErrorCode::InvalidInput,
                    path,
                    format!("{what} is {}, expected {expected}", show(v)),
                );
                None
            }
        },
        _ => {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "{what} is {} ({}), expected a number",
                    show(v),
                    type_name(v)
                ),
            );
            None
        }
    }
}

/// Read an array of numbers; every element is checked with `range`.
pub fn number_array(
    p: &mut Problems,
    v: &Value,
    path: &str,
    what: &str,
    range: Range,
) -> Option<Vec<f64>> {
    let Some(items) = v.as_array() else {
        p.push(
            ErrorCode::InvalidInput,
            path,
            format!(
                "{what} is {} ({}), expected an array of numbers",
                show(v),
                type_name(v)
            ),
        );
        return None;
    };
    let before = p.total();
    // the element's path and description are built only for a message: this
    // loop reads every number of a mode shape
    let out: Vec<f64> = items
        .iter()
        .enumerate()
        .map(|(i, x)| match in_range(x, range) {
            Some(v) => v,
            None => number(p, x, &join(path, i), &format!("{what}[{i}]"), range).unwrap_or(0.0),
        })
        .collect();
    (p.total() == before).then_some(out)
}

/// `v` as a number if it is one and within `range` ([`number`] without the
/// message, for the common case).
pub fn in_range(v: &Value, range: Range) -> Option<f64> {
    let x = v.as_f64().filter(|_| v.is_number())?;
    range.holds(x).then_some(x)
}

/// A JSON object being read, with its pointer.
pub struct Obj<'a> {
    pub map: &'a Map<String, Value>,
    pub path: String,
}

impl<'a> Obj<'a> {
    /// View `v` as an object with the given allowed keys; unknown keys are
    /// reported (they are usually typos that would otherwise be ignored).
    pub fn new(
        p: &mut Problems,
        v: &'a Value,
        path: &str,
        what: &str,
        allowed: &[&str],
    ) -> Option<Self> {
        Self::at(p, v, path.to_string(), what, allowed)
    }

    /// [`Obj::new`] taking its pointer as an owned string (no copy: for the
    /// elements of long lists, whose paths are built per element).
    pub fn at(
        p: &mut Problems,
        v: &'a Value,
        path: String,
        what: &str,
        allowed: &[&str],
    ) -> Option<Self> {
        let Some(map) = v.as_object() else {
            p.push(
                ErrorCode::InvalidInput,
                path.as_str(),
                format!(
                    "{what} is {} ({}), expected an object",
                    show(v),
                    type_name(v)
                ),
            );
            return None;
        };
        for key in map.keys() {
            if !allowed.contains(&key.as_str()) {
                p.push(
                    ErrorCode::UnknownField,
                    join(&path, key),
                    format!(
                        "unknown field \"{key}\" in {what}; expected one of: {}",
                        allowed.join(", ")
                    ),
                );
            }
        }
        Some(Obj { map, path })
    }

    /// The one key of `keys` present (e.g. the kind of a structure), or a
    /// problem "`what` needs exactly one of ...; found ..." at this object.
    pub fn exactly_one(
        &self,
        p: &mut Problems,
        what: &str,
        keys: &[&'static str],
    ) -> Option<&'static str> {
        let found: Vec<&str> = keys.iter().copied().filter(|k| self.has(k)).collect();
        if found.len() == 1 {
            return Some(found[0]);
        }
        let quoted: Vec<String> = keys.iter().map(|k| format!("\"{k}\"")).collect();
        let (last, rest) = quoted.split_last().expect("at least one key");
        p.push(
            ErrorCode::InvalidInput,
            self.path.clone(),
            format!(
                "{what} needs exactly one of {} or {last}; found {}",
                rest.join(", "),
                if found.is_empty() {
                    "none".to_string()
                } else {
                    found.join(", ")
                }
            ),
        );
        None
    }

    pub fn path_of(&self, key: &str) -> String {
        join(&self.path, key)
    }

    pub fn get(&self, key: &str) -> Option<&'a Value> {
        self.map.get(key).filter(|v| !v.is_null())
    }

    pub fn has(&self, key: &str) -> bool {
        self.get(key).is_some()
    }

    /// A required field.
    pub fn req(&self, p: &mut Problems, key: &str, what: &str) -> Option<&'a Value> {
        let v = self.get(key);
        if v.is_none() {
            // null counts as absent (docs/case-format.md); say which it was
            let found = if self.map.contains_key(key) {
                "is null"
            } else {
                "is missing"
            };
            p.push(
                ErrorCode::MissingField,
                self.path_of(key),
                format!("{what} (\"{key}\") is required but {found}"),
            );
        }
        v
    }

    pub fn req_number(&self, p: &mut Problems, key: &str, what: &str, range: Range) -> Option<f64> {
        let v = self.req(p, key, what)?;
        self.number_of(p, key, v, what, range)
    }

    /// Field `key`'s value `v` as a number in `range`; its path is built
    /// only for a message.
    fn number_of(
        &self,
        p: &mut Problems,
        key: &str,
        v: &Value,
        what: &str,
        range: Range,
    ) -> Option<f64> {
        in_range(v, range).or_else(|| number(p, v, &self.path_of(key), what, range))
    }

    /// An optional number with a default.
    pub fn opt_number(
        &self,
        p: &mut Problems,
        key: &str,
        what: &str,
        range: Range,
        default: f64,
    ) -> Option<f64> {
        match self.get(key) {
            None => Some(default),
            Some(v) => self.number_of(p, key, v, what, range),
        }
    }

    pub fn opt_str(&self, p: &mut Problems, key: &str, what: &str) -> Option<Option<&'a str>> {
        match self.get(key) {
            None => Some(None),
            Some(Value::String(s)) => Some(Some(s.as_str())),
            Some(v) => {
                p.push(
                    ErrorCode::InvalidInput,
                    self.path_of(key),
                    format!(
                        "{what} is {} ({}), expected a string",
                        show(v),
                        type_name(v)
                    ),
                );
                None
            }
        }
    }

    pub fn req_str(&self, p: &mut Problems, key: &str, what: &str) -> Option<&'a str> {
        self.req(p, key, what)?;
        self.opt_str(p, key, what).flatten()
    }

    pub fn req_array(&self, p: &mut Problems, key: &str, what: &str) -> Option<&'a Vec<Value>> {
        let v = self.req(p, key, what)?;
        match v.as_array() {
            Some(a) => Some(a),
            None => {
                p.push(
                    ErrorCode::InvalidInput,
                    self.path_of(key),
                    format!(
                        "{what} is {} ({}), expected an array",
                        show(v),
                        type_name(v)
                    ),
                );
                None
            }
        }
    }
}
