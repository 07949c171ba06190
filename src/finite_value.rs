//! A typed result as a [`serde_json::Value`], refusing non-finite numbers.
//!
//! `serde_json::to_value` writes NaN and ±∞ as `null` without a word, so a
//! walk over the `Value` it returns can never find them: a result with a
//! non-finite number in it would reach the user with a `null` where the
//! number was. [`to_finite_value`] builds the same `Value` as
//! `serde_json::to_value` (every scalar is converted by serde_json's own
//! value serializer, so the documents are equal node for node; tested on
//! every example's result) and stops at the first `f32`/`f64` that is not
//! finite, with the JSON pointer of where it sits in the document.
//!
//! The pointer is built only on failure: each level adds its key or index
//! to the error as it returns, so a result that is finite costs no strings.

use crate::error::{join, Error, ErrorCode};
use serde::ser::{self, Serialize};
use serde_json::{Map, Value};
use std::fmt;

/// Why a value could not be converted.
#[derive(Debug, Clone, PartialEq)]
pub enum NotFinite {
    /// A non-finite number; the reference tokens from the number up to the
    /// document's root (innermost first).
    Number { tokens: Vec<String> },
    /// Anything else serde_json's value serializer refuses (a map key that
    /// is not a string or a number, a 128-bit integer out of range).
    Other(String),
}

impl NotFinite {
    /// The JSON pointer of the non-finite number ("" for the root), or None
    /// for [`NotFinite::Other`].
    pub fn pointer(&self) -> Option<String> {
        match self {
            NotFinite::Number { tokens } => {
                Some(tokens.iter().rev().fold(String::new(), |p, t| join(&p, t)))
            }
            NotFinite::Other(_) => None,
        }
    }

    fn under(mut self, token: impl fmt::Display) -> Self {
        if let NotFinite::Number { tokens } = &mut self {
            tokens.push(token.to_string());
        }
        self
    }
}

impl fmt::Display for NotFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NotFinite::Number { .. } => write!(
                f,
                "non-finite number at {:?}",
                self.pointer().unwrap_or_default()
            ),
            NotFinite::Other(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for NotFinite {}

impl ser::Error for NotFinite {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        NotFinite::Other(msg.to_string())
    }
}

/// `value` as serde_json's `Value`, or where its first non-finite number is.
pub fn to_finite_value<T: Serialize + ?Sized>(value: &T) -> Result<Value, NotFinite> {
    value.serialize(Finite { strict: true })
}

/// `value` as `serde_json::to_value` gives it: a non-finite number as
/// `null`. For documents already checked by [`to_finite_value`], so that
/// the result types are serialized by one serializer only (with
/// `serde_json::to_value` beside this one the .wasm grew by 11.4 KB gzip,
/// with this one alone by 6.4 KB: docs/benchmarks/2026-12-22.md, "Where
/// round two stands: 2026-12-22");
/// `null` for a value serde_json's value serializer refuses.
pub fn to_value_lenient<T: Serialize + ?Sized>(value: &T) -> Value {
    value
        .serialize(Finite { strict: false })
        .unwrap_or(Value::Null)
}

/// [`to_finite_value`] with the crate's error: a non-finite number is
/// reported at its pointer under `root` (where the value sits in the
/// document the caller returns), as a computation to report rather than an
/// input to mend.
pub fn finite_document<T: Serialize + ?Sized>(value: &T, root: &str) -> Result<Value, Error> {
    to_finite_value(value).map_err(|e| {
        Error::one(
            ErrorCode::NoConvergence,
            format!("{root}{}", e.pointer().unwrap_or_default()),
            match e {
                NotFinite::Number { .. } => {
                    "the computation produced a non-finite number; please report this case".into()
                }
                NotFinite::Other(m) => format!("the result could not be written: {m}"),
            },
        )
    })
}

/// A scalar through serde_json's own value serializer (the same `Value`
/// `serde_json::to_value` gives).
#[inline(never)]
fn plain<T: Serialize>(v: T) -> Result<Value, NotFinite> {
    v.serialize(serde_json::value::Serializer)
        .map_err(|e| NotFinite::Other(e.to_string()))
}

/// The serializer: a `Value`, checking every float (`strict`), or writing
/// a non-finite one as `null` as serde_json does.
#[derive(Clone, Copy)]
struct Finite {
    strict: bool,
}

impl Finite {
    #[inline(never)]
    fn float(self, x: f64) -> Result<Value, NotFinite> {
        if x.is_finite() {
            plain(x)
        } else if self.strict {
            Err(NotFinite::Number { tokens: Vec::new() })
        } else {
            Ok(Value::Null)
        }
    }
}

/// The elements of a sequence, tuple or tuple variant.
struct Seq {
    ser: Finite,
    items: Vec<Value>,
    /// The variant's name, for a tuple variant (`{"Name": [...]}`).
    variant: Option<&'static str>,
}

/// The entries of a map, struct or struct variant.
struct Obj {
    ser: Finite,
    map: Map<String, Value>,
    /// The key waiting for its value (`serialize_key`).
    key: Option<String>,
    variant: Option<&'static str>,
}

fn wrap(variant: Option<&'static str>, v: Value) -> Value {
    match variant {
        Some(name) => {
            let mut m = Map::new();
            m.insert(name.to_string(), v);
            Value::Object(m)
        }
        None => v,
    }
}

/// The error of an element of a variant's `{"Name": ...}`, under the name.
fn in_variant(e: NotFinite, variant: Option<&'static str>) -> NotFinite {
    match variant {
        Some(name) => e.under(name),
        None => e,
    }
}

impl Seq {
    #[inline(never)]
    fn push<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), NotFinite> {
        let i = self.items.len();
        let v = v.serialize(self.ser);
        self.items
            .push(v.map_err(|e| in_variant(e.under(i), self.variant))?);
        Ok(())
    }
    fn done(self) -> Result<Value, NotFinite> {
        Ok(wrap(self.variant, Value::Array(self.items)))
    }
}

impl Obj {
    fn new(ser: Finite, variant: Option<&'static str>) -> Self {
        Obj {
            ser,
            map: Map::new(),
            key: None,
            variant,
        }
    }
    #[inline(never)]
    fn insert<T: Serialize + ?Sized>(&mut self, key: String, v: &T) -> Result<(), NotFinite> {
        let v = v.serialize(self.ser);
        let v = v.map_err(|e| in_variant(e.under(&key), self.variant))?;
        self.map.insert(key, v);
        Ok(())
    }
    fn done(self) -> Result<Value, NotFinite> {
        Ok(wrap(self.variant, Value::Object(self.map)))
    }
}

/// A map key as serde_json writes it: a string, or a number or bool as
/// its text.
fn key_text<T: Serialize + ?Sized>(ser: Finite, key: &T) -> Result<String, NotFinite> {
    match key.serialize(ser)? {
        Value::String(s) => Ok(s),
        v @ (Value::Number(_) | Value::Bool(_)) => Ok(v.to_string()),
        _ => Err(NotFinite::Other("key must be a string".into())),
    }
}

macro_rules! plain_scalars {
    ($($method:ident: $t:ty),* $(,)?) => {
        $(fn $method(self, v: $t) -> Result<Value, NotFinite> { plain(v) })*
    };
}

impl ser::Serializer for Finite {
    type Ok = Value;
    type Error = NotFinite;
    type SerializeSeq = Seq;
    type SerializeTuple = Seq;
    type SerializeTupleStruct = Seq;
    type SerializeTupleVariant = Seq;
    type SerializeMap = Obj;
    type SerializeStruct = Obj;
    type SerializeStructVariant = Obj;

    plain_scalars!(
        serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_i128: i128, serialize_u8: u8, serialize_u16: u16,
        serialize_u32: u32, serialize_u64: u64, serialize_u128: u128, serialize_char: char,
        serialize_str: &str, serialize_bytes: &[u8],
    );

    fn serialize_f32(self, v: f32) -> Result<Value, NotFinite> {
        if v.is_finite() {
            plain(v)
        } else {
            self.float(f64::NAN)
        }
    }
    fn serialize_f64(self, v: f64) -> Result<Value, NotFinite> {
        self.float(v)
    }
    fn serialize_none(self) -> Result<Value, NotFinite> {
        Ok(Value::Null)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<Value, NotFinite> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<Value, NotFinite> {
        Ok(Value::Null)
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Value, NotFinite> {
        Ok(Value::Null)
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<Value, NotFinite> {
        Ok(Value::String(variant.to_string()))
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<Value, NotFinite> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<Value, NotFinite> {
        let mut o = Obj::new(self, None);
        o.insert(variant.to_string(), v)?;
        o.done()
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<Seq, NotFinite> {
        Ok(Seq {
            ser: self,
            items: Vec::with_capacity(len.unwrap_or(0)),
            variant: None,
        })
    }
    fn serialize_tuple(self, len: usize) -> Result<Seq, NotFinite> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_struct(self, _: &'static str, len: usize) -> Result<Seq, NotFinite> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<Seq, NotFinite> {
        Ok(Seq {
            ser: self,
            items: Vec::with_capacity(len),
            variant: Some(variant),
        })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Obj, NotFinite> {
        Ok(Obj::new(self, None))
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Obj, NotFinite> {
        Ok(Obj::new(self, None))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Obj, NotFinite> {
        Ok(Obj::new(self, Some(variant)))
    }
}

macro_rules! seq_like {
    ($($tr:ident :: $method:ident),* $(,)?) => {
        $(impl ser::$tr for Seq {
            type Ok = Value;
            type Error = NotFinite;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), NotFinite> {
                self.push(v)
            }
            fn end(self) -> Result<Value, NotFinite> {
                self.done()
            }
        })*
    };
}
seq_like!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field,
);

impl ser::SerializeMap for Obj {
    type Ok = Value;
    type Error = NotFinite;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), NotFinite> {
        self.key = Some(key_text(self.ser, key)?);
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), NotFinite> {
        let key = self
            .key
            .take()
            .ok_or_else(|| NotFinite::Other("a map value without its key".into()))?;
        self.insert(key, v)
    }
    fn end(self) -> Result<Value, NotFinite> {
        self.done()
    }
}

macro_rules! struct_like {
    ($($tr:ident),* $(,)?) => {
        $(impl ser::$tr for Obj {
            type Ok = Value;
            type Error = NotFinite;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                v: &T,
            ) -> Result<(), NotFinite> {
                self.insert(key.to_string(), v)
            }
            fn end(self) -> Result<Value, NotFinite> {
                self.done()
            }
        })*
    };
}
struct_like!(SerializeStruct, SerializeStructVariant);

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;
    use std::collections::BTreeMap;

    #[derive(Serialize)]
    enum Kind {
        Unit,
        New(f64),
        Pair(f64, u8),
        Named { x: f64 },
    }

    #[derive(Serialize)]
    struct Inner {
        x: f64,
        #[serde(skip_serializing_if = "Option::is_none")]
        gone: Option<f64>,
        kinds: Vec<Kind>,
    }

    #[derive(Serialize)]
    struct Doc {
        name: String,
        #[serde(rename = "a/b~c")]
        odd_key: Vec<Inner>,
        #[serde(flatten)]
        extra: BTreeMap<String, f64>,
        by_number: BTreeMap<u32, f32>,
        unit: (),
        none: Option<f64>,
        tuple: (i64, u128, bool, char),
    }

    fn doc(x: f64) -> Doc {
        Doc {
            name: "Tórsion – ž".into(),
            odd_key: vec![
                Inner {
                    x: 1.5,
                    gone: None,
                    kinds: vec![Kind::Unit, Kind::New(2.0)],
                },
                Inner {
                    x: -0.0,
                    gone: Some(3.0),
                    kinds: vec![Kind::Pair(4.0, 5), Kind::Named { x }],
                },
            ],
            extra: [("flat".to_string(), 6.25)].into(),
            by_number: [(7, 0.1f32)].into(),
            unit: (),
            none: None,
            tuple: (-8, 9, true, 'ç'),
        }
    }

    #[test]
    fn finite_documents_equal_serde_json_to_value() {
        let d = doc(1e-300);
        assert_eq!(
            to_finite_value(&d).unwrap(),
            serde_json::to_value(&d).unwrap()
        );
    }

    #[test]
    fn a_non_finite_number_is_found_where_to_value_writes_null() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let d = doc(bad);
            // what the walk over to_value's document could never see
            assert_eq!(
                serde_json::to_value(&d).unwrap()["a/b~c"][1]["kinds"][1]["Named"]["x"],
                Value::Null
            );
            let e = to_finite_value(&d).unwrap_err();
            assert_eq!(e.pointer().as_deref(), Some("/a~1b~0c/1/kinds/1/Named/x"));
        }
        let e = to_finite_value(&Kind::Pair(f64::NAN, 0)).unwrap_err();
        assert_eq!(e.pointer().as_deref(), Some("/Pair/0"));
        let e = to_finite_value(&Kind::New(f64::NAN)).unwrap_err();
        assert_eq!(e.pointer().as_deref(), Some("/New"));
        let e = to_finite_value(&[1.0, f64::NAN]).unwrap_err();
        assert_eq!(e.pointer().as_deref(), Some("/1"));
        let e = to_finite_value(&f64::NAN).unwrap_err();
        assert_eq!(e.pointer().as_deref(), Some(""));
        let e = to_finite_value(&BTreeMap::from([(3u8, f32::NAN)])).unwrap_err();
        assert_eq!(e.pointer().as_deref(), Some("/3"));
    }

    #[test]
    fn the_lenient_form_is_serde_json_to_value_nan_as_null() {
        for x in [0.5, f64::NAN, f64::NEG_INFINITY] {
            let d = doc(x);
            assert_eq!(to_value_lenient(&d), serde_json::to_value(&d).unwrap());
        }
    }

    #[test]
    fn keys_that_are_not_strings_or_numbers_are_refused() {
        let m = BTreeMap::from([((1, 2), 0.0)]);
        assert!(matches!(to_finite_value(&m), Err(NotFinite::Other(_))));
        assert!(serde_json::to_value(&m).is_err());
    }
}
