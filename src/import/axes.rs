//! The deck's directions in the FE model's global axes, and the one place
//! where global displacements become pkflutter's heave, sway and twist
//! (docs/method.md §1: h positive down, p positive downwind, α positive
//! nose-up).
//!
//! `span` is the direction in which stations increase, `wind` the
//! direction the wind blows to, `up` the upward direction; each is a signed
//! global axis (`"+x"`, `"-z"`, ...). They must be mutually perpendicular
//! and (span, wind, up) right-handed: span × wind = up. Then
//!
//! - h = −(u·up) (heave positive down),
//! - p = u·wind (sway positive downwind),
//! - α = −(r·span): a positive rotation about `span` turns `wind` towards
//!   `up`, so it raises the downwind edge and lowers the upwind (leading)
//!   edge, which is nose-down; nose-up twist is its negative.

use crate::error::{ErrorCode, Problems};
use serde_json::Value;

/// A signed global axis: `index` 0, 1, 2 for x, y, z and `sign` ±1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    pub index: usize,
    pub sign: f64,
}

impl Axis {
    /// `"+x"`, `"x"`, `"-y"`, ... (case ignored).
    pub fn parse(s: &str) -> Option<Axis> {
        let t = s.trim().to_ascii_lowercase();
        let (sign, letter) = match t.as_bytes() {
            [b'+', l] => (1.0, *l),
            [b'-', l] => (-1.0, *l),
            [l] => (1.0, *l),
            _ => return None,
        };
        let index = match letter {
            b'x' => 0,
            b'y' => 1,
            b'z' => 2,
            _ => return None,
        };
        Some(Axis { index, sign })
    }

    /// The component of `v` along this axis.
    pub fn dot(self, v: &[f64]) -> f64 {
        self.sign * v[self.index]
    }

    /// The axis as a unit vector.
    fn vector(self) -> [f64; 3] {
        let mut v = [0.0; 3];
        v[self.index] = self.sign;
        v
    }

    /// `"+x"`, `"-z"`, ...
    pub fn name(self) -> String {
        let s = if self.sign > 0.0 { '+' } else { '-' };
        format!("{s}{}", ['x', 'y', 'z'][self.index])
    }

    /// The same axis reversed.
    pub fn reversed(self) -> Axis {
        Axis {
            index: self.index,
            sign: -self.sign,
        }
    }
}

/// The deck's three directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes {
    pub span: Axis,
    pub wind: Axis,
    pub up: Axis,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Axes {
    /// Read `{"span", "wind", "up"}` at `path`; a problem for a missing or
    /// unreadable axis, axes that are not perpendicular, or a left-handed
    /// triple.
    pub fn read(p: &mut Problems, v: Option<&Value>, path: &str) -> Option<Axes> {
        let expected = "{\"span\": \"+x\", \"wind\": \"+y\", \"up\": \"+z\"}";
        let Some(o) = v.and_then(Value::as_object) else {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "axes are {}, expected an object such as {expected} (each a signed global axis)",
                    crate::case::reader::describe(v)
                ),
            );
            return None;
        };
        for key in o.keys() {
            if !["span", "wind", "up"].contains(&key.as_str()) {
                p.push(
                    ErrorCode::UnknownField,
                    format!("{path}/{key}"),
                    format!("unknown field \"{key}\" in axes; expected span, wind, up"),
                );
            }
        }
        let mut one = |key: &str, meaning: &str| -> Option<Axis> {
            let v = o.get(key);
            let axis = v.and_then(Value::as_str).and_then(Axis::parse);
            if axis.is_none() {
                p.push(
                    ErrorCode::InvalidInput,
                    format!("{path}/{key}"),
                    format!(
                        "axes.{key} ({meaning}) is {}, expected a signed global axis: \"+x\", \
                         \"-x\", \"+y\", \"-y\", \"+z\" or \"-z\"",
                        crate::case::reader::describe(v)
                    ),
                );
            }
            axis
        };
        let span = one("span", "the direction in which stations increase");
        let wind = one("wind", "the direction the wind blows to");
        let up = one("up", "the upward direction");
        let (span, wind, up) = (span?, wind?, up?);
        let axes = Axes { span, wind, up };
        if span.index == wind.index || span.index == up.index || wind.index == up.index {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "axes span {}, wind {}, up {} are not mutually perpendicular; each must be \
                     a different global axis",
                    span.name(),
                    wind.name(),
                    up.name()
                ),
            );
            return None;
        }
        if cross(span.vector(), wind.vector()) != up.vector() {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "axes span {}, wind {}, up {} are left-handed (span × wind = {}); with this \
                     span and wind the upward direction is {}: check the sign of one axis",
                    span.name(),
                    wind.name(),
                    up.name(),
                    up.reversed().name(),
                    up.reversed().name()
                ),
            );
            return None;
        }
        Some(axes)
    }

    /// Heave h = −(u·up), positive down.
    pub fn heave(&self, u: &[f64; 6]) -> f64 {
        -self.up.dot(&u[..3]) + 0.0
    }

    /// Sway p = u·wind, positive downwind.
    pub fn sway(&self, u: &[f64; 6]) -> f64 {
        self.wind.dot(&u[..3]) + 0.0
    }

    /// Twist α = −(r·span), positive nose-up.
    pub fn twist(&self, u: &[f64; 6]) -> f64 {
        -self.span.dot(&u[3..]) + 0.0
    }

    /// The position along the span (the station) of a point.
    pub fn station(&self, xyz: &[f64; 3]) -> f64 {
        self.span.dot(xyz) + 0.0
    }

    /// The position across the deck, positive downwind.
    pub fn across(&self, xyz: &[f64; 3]) -> f64 {
        self.wind.dot(xyz)
    }

    /// The upward displacement u·up.
    pub fn lift(&self, u: &[f64; 6]) -> f64 {
        self.up.dot(&u[..3])
    }

    /// In words: "heave = -uz, sway = +uy, torsion = -rx".
    pub fn describe(&self) -> String {
        let dof = |a: Axis, rot: bool, negate: bool| {
            let s = if (a.sign > 0.0) != negate { '+' } else { '-' };
            let c = ['x', 'y', 'z'][a.index];
            format!("{s}{}{c}", if rot { 'r' } else { 'u' })
        };
        format!(
            "span {}, wind {}, up {}: heave = {}, sway = {}, torsion = {}",
            self.span.name(),
            self.wind.name(),
            self.up.name(),
            dof(self.up, false, true),
            dof(self.wind, false, false),
            dof(self.span, true, true)
        )
    }

    /// Every one of the 24 right-handed choices (6 span directions × 4
    /// wind directions), for tests and the documentation.
    pub fn all_proper() -> Vec<Axes> {
        let mut out = Vec::new();
        for si in 0..3 {
            for ss in [1.0, -1.0] {
                for wi in 0..3 {
                    for ws in [1.0, -1.0] {
                        if wi == si {
                            continue;
                        }
                        let span = Axis {
                            index: si,
                            sign: ss,
                        };
                        let wind = Axis {
                            index: wi,
                            sign: ws,
                        };
                        let u = cross(span.vector(), wind.vector());
                        let ui = (0..3).find(|&i| u[i] != 0.0).expect("a unit vector");
                        let up = Axis {
                            index: ui,
                            sign: u[ui],
                        };
                        out.push(Axes { span, wind, up });
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn read(v: Value) -> Result<Axes, Vec<String>> {
        let mut p = Problems::default();
        Axes::read(&mut p, Some(&v), "/axes").ok_or_else(|| {
            p.list
                .iter()
                .map(|x| format!("{} {}", x.path, x.message))
                .collect()
        })
    }

    #[test]
    fn the_usual_axes_give_the_documented_signs() {
        let a = read(json!({"span": "+x", "wind": "+y", "up": "+z"})).unwrap();
        let u = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        assert_eq!((a.heave(&u), a.sway(&u), a.twist(&u)), (-3.0, 2.0, -4.0));
        assert_eq!(
            a.describe(),
            "span +x, wind +y, up +z: heave = -uz, sway = +uy, torsion = -rx"
        );
        // y up, wind towards -z... span +x: x × (-z) = +y
        let b = read(json!({"span": "x", "wind": "-z", "up": "+Y"})).unwrap();
        assert_eq!((b.heave(&u), b.sway(&u), b.twist(&u)), (-2.0, -3.0, -4.0));
    }

    #[test]
    fn twenty_four_proper_orientations() {
        let all = Axes::all_proper();
        assert_eq!(all.len(), 24);
        for a in &all {
            let v = json!({"span": a.span.name(), "wind": a.wind.name(), "up": a.up.name()});
            assert_eq!(read(v).unwrap(), *a);
            let left =
                json!({"span": a.span.name(), "wind": a.wind.name(), "up": a.up.reversed().name()});
            let e = read(left).unwrap_err();
            assert!(e[0].contains("left-handed"), "{e:?}");
        }
    }

    #[test]
    fn bad_axes() {
        let e = read(json!({"span": "+x", "wind": "+x", "up": "+z"})).unwrap_err();
        assert!(
            e[0].starts_with("/axes ") && e[0].contains("perpendicular"),
            "{e:?}"
        );
        let e = read(json!({"span": "+w", "wind": "+y", "up": "+z"})).unwrap_err();
        assert!(
            e[0].starts_with("/axes/span ") && e[0].contains("\"+w\""),
            "{e:?}"
        );
        let e = read(json!({"span": "+x", "wind": "+y"})).unwrap_err();
        assert!(
            e[0].starts_with("/axes/up ") && e[0].contains("undefined"),
            "{e:?}"
        );
    }
}
