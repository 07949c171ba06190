//! A decimal number in Rust's `f64::from_str` syntax, converted by the JSON
//! reader's correctly rounded float parser.
//!
//! Why not `str::parse::<f64>`: the .wasm already holds serde_json's exact
//! decimal-to-binary conversion (feature `float_roundtrip`, for every case
//! file); `str::parse` would add core's second one, with its 10 KB table of
//! powers of five (docs/benchmarks/2026-12-18.md, ".wasm size, round two").
//! Both round correctly, so the value is the same bit for bit; the test below
//! compares them on a few thousand strings.
//!
//! Accepted, as `f64::from_str` accepts: an optional sign, digits with at most
//! one decimal point (`1`, `1.`, `.5`, `1.5`), an optional exponent (`e`/`E`,
//! optional sign, digits), or `inf`, `infinity`, `nan` in any case. Values
//! beyond the range of f64 are ±infinity, as from `f64::from_str`; the caller
//! decides what a non-finite number means.

/// The value of `s`, or `None` if it is not a number in the syntax above.
pub fn parse_f64(s: &str) -> Option<f64> {
    let (negative, body) = match s.as_bytes().first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    };
    let signed = |x: f64| if negative { -x } else { x };
    for word in ["inf", "infinity"] {
        if body.eq_ignore_ascii_case(word) {
            return Some(signed(f64::INFINITY));
        }
    }
    if body.eq_ignore_ascii_case("nan") {
        return Some(f64::NAN);
    }
    let json = json_number(body)?;
    // read as a `Value`, whose reader the case reader already instantiates
    // (a reader of `f64` alone would be another 3 KB of .wasm). A
    // syntactically valid number that it refuses is out of f64's range (it
    // reads underflow as 0): ±infinity, as from_str gives
    let magnitude = match serde_json::from_str::<serde_json::Value>(&json) {
        Ok(v) => v.as_f64()?,
        Err(_) => f64::INFINITY,
    };
    Some(signed(magnitude))
}

/// `body` (unsigned) rewritten in JSON's number syntax: leading zeros of the
/// integer part dropped (`0` if it is empty), a point without fraction digits
/// dropped; `None` if `body` is not a number.
fn json_number(body: &str) -> Option<String> {
    let digits = |t: &str| t.bytes().take_while(u8::is_ascii_digit).count();
    let int_len = digits(body);
    let (int, rest) = body.split_at(int_len);
    let (frac, rest) = match rest.strip_prefix('.') {
        Some(after) => after.split_at(digits(after)),
        None => ("", rest),
    };
    if int.is_empty() && frac.is_empty() {
        return None;
    }
    let exponent = match rest.as_bytes().first() {
        None => "",
        Some(b'e' | b'E') => {
            let e = &rest[1..];
            let unsigned = e.strip_prefix(['+', '-']).unwrap_or(e);
            if unsigned.is_empty() || digits(unsigned) != unsigned.len() {
                return None;
            }
            rest
        }
        Some(_) => return None,
    };
    let int = int.trim_start_matches('0');
    let mut json = String::with_capacity(body.len() + 2);
    json.push_str(if int.is_empty() { "0" } else { int });
    if !frac.is_empty() {
        json.push('.');
        json.push_str(frac);
    }
    json.push_str(exponent);
    Some(json)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same_as_from_str(s: &str) {
        let ours = parse_f64(s);
        let std = s.parse::<f64>().ok();
        match (ours, std) {
            (Some(a), Some(b)) => assert!(
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                "{s:?}: {a:e} against from_str's {b:e}"
            ),
            (None, None) => {}
            _ => panic!("{s:?}: {ours:?} against from_str's {std:?}"),
        }
    }

    #[test]
    fn syntax_as_from_str() {
        for s in [
            "0",
            "1",
            "-1",
            "+1",
            "01",
            "007.5",
            "1.",
            ".5",
            "-.5",
            "+.5e2",
            "1.e3",
            "1e",
            "1e+",
            "1e-",
            "e5",
            ".",
            "-",
            "+",
            "",
            "1.2.3",
            "1e2.5",
            "1,5",
            " 1",
            "1 ",
            "0x10",
            "1_000",
            "inf",
            "-inf",
            "+Infinity",
            "INF",
            "NaN",
            "-nan",
            "infinit",
            "1e400",
            "-1e400",
            "1e-400",
            "0e999999999999",
            "1e-999999999999",
            "1e999999999999",
            "00000",
            "-0",
            "-0.0e-0",
            "2.2250738585072011e-308",
            "4.9406564584124654e-324",
            "1.7976931348623157e308",
            "1.7976931348623158e308",
            "1.7976931348623159e308",
            "0.1",
            "0.30000000000000004",
            "9007199254740993",
            "123456789012345678901234567890",
        ] {
            same_as_from_str(s);
        }
    }

    /// Random decimals of 1-25 significant digits and exponents across the
    /// whole range, and halfway cases that need the slow exact path.
    #[test]
    fn values_bit_for_bit_as_from_str() {
        let mut state = 0x9e3779b97f4a7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..20_000 {
            let len = 1 + (next() % 25) as usize;
            let digits: String = (0..len)
                .map(|_| char::from(b'0' + (next() % 10) as u8))
                .collect();
            let point = (next() % (len as u64 + 1)) as usize;
            let exp = (next() % 700) as i64 - 350;
            same_as_from_str(&format!("{}.{}e{exp}", &digits[..point], &digits[point..]));
            same_as_from_str(&digits);
        }
        // exactly halfway between two doubles, and a hair either side
        for s in [
            "9007199254740995",
            "1.00000000000000011102230246251565404236316680908203125",
            "1.00000000000000011102230246251565404236316680908203124",
            "1.00000000000000011102230246251565404236316680908203126",
        ] {
            same_as_from_str(s);
        }
    }
}
