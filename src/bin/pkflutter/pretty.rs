//! The command line's pretty JSON: the bytes of `serde_json::to_vec_pretty`
//! (two spaces per level), each line break and its indentation written at
//! once from one buffer instead of a write per level. serde_json's
//! `PrettyFormatter` writes `"\n"` and then the indentation `depth` times;
//! in a result document every number of a curve sits six levels deep, so
//! that was most of the text's writes (benchmark (b): 12.8 M instructions of
//! serial work after the sweep; docs/benchmarks/2026-12-22.md, "Where round
//! two stands: 2026-12-22").

use serde::Serialize;
use serde_json::ser::{Formatter, Serializer};
use std::io::{self, Write};

/// A line break and the indentation of up to `LEVELS` levels.
const LEVELS: usize = 32;
const BREAK: [u8; 1 + 2 * LEVELS] = {
    let mut b = [b' '; 1 + 2 * LEVELS];
    b[0] = b'\n';
    b
};

/// `value` as pretty JSON, equal byte for byte to `serde_json::to_vec_pretty`.
pub fn to_vec_pretty<T: Serialize + ?Sized>(value: &T) -> serde_json::Result<Vec<u8>> {
    let mut out = Vec::with_capacity(1 << 16);
    value.serialize(&mut Serializer::with_formatter(
        &mut out,
        Indented::default(),
    ))?;
    Ok(out)
}

/// serde_json's `PrettyFormatter` with two-space indentation, the line
/// breaks written whole.
#[derive(Default)]
struct Indented {
    depth: usize,
    has_value: bool,
}

impl Indented {
    /// `"\n"` and the indentation of the current depth.
    fn line<W: ?Sized + Write>(&self, w: &mut W) -> io::Result<()> {
        if self.depth <= LEVELS {
            w.write_all(&BREAK[..1 + 2 * self.depth])
        } else {
            w.write_all(&BREAK)?;
            (LEVELS..self.depth).try_for_each(|_| w.write_all(b"  "))
        }
    }

    /// `[` or `{`: one level deeper, nothing in it yet.
    fn open<W: ?Sized + Write>(&mut self, w: &mut W, bracket: &[u8]) -> io::Result<()> {
        self.depth += 1;
        self.has_value = false;
        w.write_all(bracket)
    }

    /// `]` or `}`, on a line of its own when something was in it.
    fn close<W: ?Sized + Write>(&mut self, w: &mut W, bracket: &[u8]) -> io::Result<()> {
        self.depth -= 1;
        if self.has_value {
            self.line(w)?;
        }
        w.write_all(bracket)
    }

    /// Before an element or a key: a comma after the previous one, a line.
    fn next<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        if !first {
            w.write_all(b",")?;
        }
        self.line(w)
    }
}

impl Formatter for Indented {
    fn begin_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.open(w, b"[")
    }
    fn end_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.close(w, b"]")
    }
    fn begin_array_value<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        self.next(w, first)
    }
    fn end_array_value<W: ?Sized + Write>(&mut self, _: &mut W) -> io::Result<()> {
        self.has_value = true;
        Ok(())
    }
    fn begin_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.open(w, b"{")
    }
    fn end_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.close(w, b"}")
    }
    fn begin_object_key<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        self.next(w, first)
    }
    fn begin_object_value<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        w.write_all(b": ")
    }
    fn end_object_value<W: ?Sized + Write>(&mut self, _: &mut W) -> io::Result<()> {
        self.has_value = true;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn equals_serde_json_pretty_byte_for_byte() {
        // empty and nested containers, deeper than the buffer's levels
        let mut deep = json!([1.5, {"k": []}]);
        for i in 0..40 {
            deep =
                json!({ format!("level {i}"): [deep, {}, [], "s\n\"", null, true, -0.0, 1e300] });
        }
        for v in [
            json!(null),
            json!([]),
            json!({}),
            json!([[]]),
            json!({"a": {}, "b": [[], [{}]], "c": [1, 2.5, "x"]}),
            deep,
        ] {
            assert_eq!(
                to_vec_pretty(&v).unwrap(),
                serde_json::to_vec_pretty(&v).unwrap(),
                "{v}"
            );
        }
    }
}
