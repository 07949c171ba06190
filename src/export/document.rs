//! Reading a result document back, field by field: every problem is a
//! structured error naming the field by JSON pointer.

use crate::case::reader::{show, type_name};
use crate::error::{join, Error, ErrorCode};
use serde_json::{Map, Value};

/// A value of the document and where it is.
#[derive(Clone, Copy)]
pub struct At<'a, 'p> {
    pub v: &'a Value,
    pub path: &'p str,
}

fn wrong(path: &str, v: &Value, expected: &str) -> Error {
    let what = if path.is_empty() {
        "the result document".to_string()
    } else {
        format!("result field {path}")
    };
    Error::one(
        ErrorCode::InvalidInput,
        path,
        format!(
            "{what} is {} ({}), expected {expected}; give the result document as analyze returns it",
            show(v),
            type_name(v)
        ),
    )
}

impl<'a> At<'a, '_> {
    pub fn root(v: &'a Value) -> Self {
        At { v, path: "" }
    }

    pub fn object(&self) -> Result<&'a Map<String, Value>, Error> {
        self.v
            .as_object()
            .ok_or_else(|| wrong(self.path, self.v, "an object"))
    }

    pub fn array(&self) -> Result<&'a Vec<Value>, Error> {
        self.v
            .as_array()
            .ok_or_else(|| wrong(self.path, self.v, "an array"))
    }

    /// A number, a zero read as `0` whatever its sign ([`unsigned_zero`]).
    pub fn number(&self) -> Result<f64, Error> {
        self.v
            .as_f64()
            .filter(|_| self.v.is_number())
            .map(unsigned_zero)
            .ok_or_else(|| wrong(self.path, self.v, "a number"))
    }

    pub fn string(&self) -> Result<&'a str, Error> {
        self.v
            .as_str()
            .ok_or_else(|| wrong(self.path, self.v, "a string"))
    }

    /// An array of numbers (zeros as [`Self::number`] reads them).
    pub fn numbers(&self) -> Result<Vec<f64>, Error> {
        self.array()?
            .iter()
            .enumerate()
            .map(|(i, x)| {
                x.as_f64()
                    .filter(|_| x.is_number())
                    .map(unsigned_zero)
                    .ok_or_else(|| wrong(&join(self.path, i), x, "a number"))
            })
            .collect()
    }
}

/// `x` with a negative zero made `0`, every other value unchanged. A CSV
/// must not depend on the sign of a zero: the page hands the core a
/// document it holds as JS values, and the JS layer writes them back as JSON
/// with `JSON.stringify`, which writes -0 as `0`; so the program's CSV of a
/// document (where serde_json keeps `-0.0`) and the page's are the same
/// bytes only when both write `0`.
pub fn unsigned_zero(x: f64) -> f64 {
    x + 0.0
}

/// An owned path with the value it names (for fields of fields).
pub struct Field<'a> {
    pub v: &'a Value,
    pub path: String,
}

impl<'a> Field<'a> {
    pub fn at(&self) -> At<'a, '_> {
        At {
            v: self.v,
            path: &self.path,
        }
    }
}

/// Field `key` of the object at `at` (required).
pub fn field<'a>(at: At<'a, '_>, key: &str) -> Result<Field<'a>, Error> {
    let path = join(at.path, key);
    match at.object()?.get(key) {
        Some(v) => Ok(Field { v, path }),
        None => Err(Error::one(
            ErrorCode::MissingField,
            path,
            format!(
                "the result has no \"{key}\" here; give the result document as analyze returns it"
            ),
        )),
    }
}

/// Field `key` of the object at `at`, `None` when absent or null.
pub fn optional<'a>(at: At<'a, '_>, key: &str) -> Result<Option<Field<'a>>, Error> {
    Ok(match at.object()?.get(key) {
        None | Some(Value::Null) => None,
        Some(v) => Some(Field {
            v,
            path: join(at.path, key),
        }),
    })
}

/// The elements of the array at `at`.
pub fn elements<'a>(at: At<'a, '_>) -> Result<Vec<Field<'a>>, Error> {
    Ok(at
        .array()?
        .iter()
        .enumerate()
        .map(|(i, v)| Field {
            v,
            path: join(at.path, i),
        })
        .collect())
}

/// An error at `path` that a result document does not have.
pub fn inconsistent(path: &str, message: String) -> Error {
    Error::one(ErrorCode::InvalidInput, path, message)
}
