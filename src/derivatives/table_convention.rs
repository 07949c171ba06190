//! How a lab writes a derivative table (docs/method.md §1, "How a table is
//! read"): the form of its columns (Scanlan's 18 on ½ρU²B, the paper's nine
//! on ½ρU²(2B), or the Politecnico di Milano coefficients h1…p6 of Zasso
//! 1996) and the directions of its three axes. `derivative_convention` of
//! the case format is one of these; the two names are shorthands for the
//! Scanlan forms in pkflutter's own directions.

use super::values::NAMES;
use super::Convention;
use std::f64::consts::PI;

/// The form of a table's columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// H1…A6 on ½ρU²B (`simiu-scanlan`).
    Scanlan,
    /// The paper's nine on ½ρU²(2B) (`namini1992`).
    Namini1992,
    /// Zasso's h1…h6, a1…a6, p1…p6 against U/(fB) (docs/method.md §1).
    Polimi,
}

impl Form {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "scanlan" => Some(Form::Scanlan),
            "namini1992" => Some(Form::Namini1992),
            "polimi" => Some(Form::Polimi),
            _ => None,
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Form::Scanlan => "scanlan",
            Form::Namini1992 => "namini1992",
            Form::Polimi => "polimi",
        }
    }

    /// The Scanlan convention whose reference force the values are read
    /// against: `namini1992` for that form, `simiu-scanlan` for the others
    /// (the Polimi relation gives Scanlan's 18 on ½ρU²B).
    pub fn reference(self) -> Convention {
        match self {
            Form::Namini1992 => Convention::Namini1992,
            _ => Convention::SimiuScanlan,
        }
    }

    /// The case-format column name of Scanlan derivative `d` (storage order
    /// of `NAMES`) in this form, `None` where the form has no such column.
    /// Polimi: H_j ← h_j, A_j ← a_j, and P1 ← p5, P2 ← p2, P3 ← p3,
    /// P4 ← p6, P5 ← p1, P6 ← p4.
    pub fn column(self, d: usize) -> Option<&'static str> {
        match self {
            Form::Scanlan => Some(NAMES[d]),
            Form::Namini1992 => (d % 6 < 3).then_some(NAMES[d]),
            Form::Polimi => Some(POLIMI[d]),
        }
    }

    /// The Scanlan derivative whose column is `name` in this form.
    pub fn derivative_of(self, name: &str) -> Option<usize> {
        (0..18).find(|&d| self.column(d) == Some(name))
    }

    /// The column names of this form, in the order written in messages.
    pub fn columns_text(self) -> &'static str {
        match self {
            Form::Scanlan => "H1-H6, P1-P6, A1-A6 (without the star)",
            Form::Namini1992 => "the paper's nine: H1-H3, P1-P3, A1-A3",
            Form::Polimi => "h1-h6, a1-a6, p1-p6 (lower case)",
        }
    }
}

/// The Polimi column of each Scanlan derivative (storage order of `NAMES`).
const POLIMI: [&str; 18] = [
    "h1", "h2", "h3", "h4", "h5", "h6", "p5", "p2", "p3", "p6", "p1", "p4", "a1", "a2", "a3", "a4",
    "a5", "a6",
];

/// The factor q with |Scanlan value| = q · Polimi coefficient at
/// v = U/(ωB) = (U/(fB))/(2π) for derivative `d` (storage order), and
/// the sign s of that relation: X1 = −v·x, X2 = −v·x, X3 = v²·x,
/// X4 = (π/2)·x, X5 = −v·x, X6 = (π/2)·x (docs/method.md §1). One
/// product, so the value at a row is rounded once.
#[inline]
pub fn polimi_factor(d: usize, v: f64) -> (f64, f64) {
    match d % 6 {
        0 | 1 | 4 => (v, -1.0),
        2 => (v * v, 1.0),
        _ => (PI / 2.0, 1.0),
    }
}

/// The directions of a table's axes. `false` everywhere is pkflutter's:
/// heave and lift down, sway and drag downwind, twist and moment nose-up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Directions {
    pub heave_up: bool,
    pub sway_upwind: bool,
    pub twist_nose_down: bool,
}

/// The axis (0 heave, 1 sway, 2 twist) of the motion that derivative `d`
/// multiplies: H1, H4, P5, P6, A1, A4 heave; H5, H6, P1, P4, A5, A6 sway;
/// the 2s and 3s twist (docs/method.md §1's force equations).
fn motion_axis(d: usize) -> usize {
    const HEAVE: usize = 0;
    const SWAY: usize = 1;
    const TWIST: usize = 2;
    match (d / 6, d % 6) {
        (_, 1 | 2) => TWIST,
        (1, 0 | 3) => SWAY,
        (_, 0 | 3) => HEAVE,
        (1, _) => HEAVE,
        _ => SWAY,
    }
}

impl Directions {
    fn flipped(&self, axis: usize) -> bool {
        [self.heave_up, self.sway_upwind, self.twist_nose_down][axis]
    }

    /// +1 or −1: the factor between derivative `d` written in these
    /// directions and in pkflutter's. A derivative couples the force of
    /// its letter's axis (H lift/heave, P drag/sway, A moment/twist) with
    /// one motion; it changes sign when exactly one of the two axes is
    /// reversed.
    pub fn sign(&self, d: usize) -> f64 {
        if self.flipped(d / 6) != self.flipped(motion_axis(d)) {
            -1.0
        } else {
            1.0
        }
    }

    pub fn is_default(&self) -> bool {
        *self == Directions::default()
    }
}

/// A table's convention: its form and its directions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TableConvention {
    pub form: Form,
    pub directions: Directions,
}

impl TableConvention {
    /// The convention a name stands for: `"namini1992"` or
    /// `"simiu-scanlan"`, in pkflutter's directions.
    pub fn named(s: &str) -> Option<Self> {
        Convention::parse(s).map(Self::from)
    }

    /// The factor between a case-format cell of derivative `d` and the
    /// value held internally (`simiu-scanlan`, pkflutter's directions):
    /// the sign of the directions times 2 for `namini1992`; for `polimi`
    /// also the relation's sign (its factor q is applied at evaluation).
    pub fn cell_factor(&self, d: usize) -> f64 {
        let s = self.directions.sign(d);
        match self.form {
            Form::Polimi => s * polimi_factor(d, 1.0).1,
            f => s * f.reference().to_simiu_scanlan(),
        }
    }

    /// The JSON of this convention as the result and the curves report it:
    /// the name when it is one of the two names, else the object with
    /// every field.
    pub fn to_json(&self) -> serde_json::Value {
        match (self.form, self.directions.is_default()) {
            (Form::Scanlan, true) => "simiu-scanlan".into(),
            (Form::Namini1992, true) => "namini1992".into(),
            (form, _) => {
                let d = &self.directions;
                serde_json::json!({
                    "form": form.as_str(),
                    "heave": if d.heave_up { "up" } else { "down" },
                    "sway": if d.sway_upwind { "upwind" } else { "downwind" },
                    "twist": if d.twist_nose_down { "nose-down" } else { "nose-up" },
                })
            }
        }
    }
}

impl From<Convention> for TableConvention {
    fn from(c: Convention) -> Self {
        TableConvention {
            form: match c {
                Convention::Namini1992 => Form::Namini1992,
                Convention::SimiuScanlan => Form::Scanlan,
            },
            directions: Directions::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::derivatives::index_of;

    fn flips(d: Directions) -> Vec<&'static str> {
        (0..18)
            .filter(|&i| d.sign(i) < 0.0)
            .map(|i| NAMES[i])
            .collect()
    }

    /// From the force equations of docs/method.md §1: reversing an axis
    /// reverses its force and its motion, so a derivative changes sign
    /// when it couples that axis with another one.
    #[test]
    fn each_axis_flips_the_derivatives_that_couple_it_with_the_others() {
        let heave = Directions {
            heave_up: true,
            ..Default::default()
        };
        let sway = Directions {
            sway_upwind: true,
            ..Default::default()
        };
        let twist = Directions {
            twist_nose_down: true,
            ..Default::default()
        };
        assert_eq!(
            flips(heave),
            ["H2", "H3", "H5", "H6", "P5", "P6", "A1", "A4"]
        );
        assert_eq!(
            flips(sway),
            ["H5", "H6", "P2", "P3", "P5", "P6", "A5", "A6"]
        );
        assert_eq!(
            flips(twist),
            ["H2", "H3", "P2", "P3", "A1", "A4", "A5", "A6"]
        );
        assert!(flips(Directions::default()).is_empty());
        // all three reversed: every coupling has both ends reversed
        let all = Directions {
            heave_up: true,
            sway_upwind: true,
            twist_nose_down: true,
        };
        assert!(flips(all).is_empty());
    }

    #[test]
    fn polimi_columns_follow_the_relation() {
        assert_eq!(Form::Polimi.derivative_of("p5"), index_of("P1"));
        assert_eq!(Form::Polimi.derivative_of("p1"), index_of("P5"));
        assert_eq!(Form::Polimi.derivative_of("p4"), index_of("P6"));
        assert_eq!(Form::Polimi.derivative_of("p6"), index_of("P4"));
        assert_eq!(Form::Polimi.derivative_of("a3"), index_of("A3"));
        assert_eq!(Form::Polimi.derivative_of("H1"), None);
        assert_eq!(Form::Namini1992.derivative_of("H4"), None);
        assert_eq!(Form::Scanlan.derivative_of("h1"), None);
        let v = 0.75;
        assert_eq!(polimi_factor(0, v), (0.75, -1.0));
        assert_eq!(polimi_factor(8, v), (0.5625, 1.0));
        assert_eq!(polimi_factor(15, v), (PI / 2.0, 1.0));
        assert_eq!(polimi_factor(16, v), (0.75, -1.0));
    }
}
