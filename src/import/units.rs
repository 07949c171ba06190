//! The export's units and what they do to the modal block (docs/case-format.md:
//! stations and translations in m, rotations in rad, the generalized mass
//! Mg = ΦᵀMΦ consistent with the shapes).
//!
//! With lengths in unit L (metres per unit) and masses in unit M (kg per
//! unit), a translation t becomes t·L, a rotation stays (rad), a station x
//! becomes x·L and a generalized mass Mg becomes Mg·M·L²: each term m·t²
//! (or I·θ², I in M·L²) of ΦᵀMΦ scales by M·L². A mass-normalized export
//! (ΦᵀMΦ = 1 in its own units) therefore has Mg = M·L² in SI.

use crate::error::{ErrorCode, Problems};
use serde_json::Value;

/// Metres and kilograms per unit of the export.
#[derive(Debug, Clone, PartialEq)]
pub struct Units {
    pub length: f64,
    pub mass: f64,
    pub length_name: String,
    pub mass_name: String,
}

impl Default for Units {
    fn default() -> Self {
        Units {
            length: 1.0,
            mass: 1.0,
            length_name: "m".into(),
            mass_name: "kg".into(),
        }
    }
}

const LENGTHS: [(&str, f64); 3] = [("m", 1.0), ("mm", 1e-3), ("ft", 0.3048)];

/// Length units an export may state (SAP2000's), metres per unit.
pub const LENGTH_UNITS: [(&str, f64); 5] = [
    ("m", 1.0),
    ("mm", 1e-3),
    ("cm", 1e-2),
    ("ft", 0.3048),
    ("in", 0.0254),
];

/// Force units an export may state (SAP2000's), newtons per unit.
pub const FORCE_UNITS: [(&str, f64); 6] = [
    ("N", 1.0),
    ("KN", 1e3),
    ("Kgf", 9.80665),
    ("Tonf", 9806.65),
    ("lb", 4.448_221_615_260_5),
    ("Kip", 4_448.221_615_260_5),
];
const MASSES: [(&str, f64); 2] = [("kg", 1.0), ("t", 1e3)];

impl Units {
    /// Read `{"length", "mass"}` at `path` (absent: m and kg).
    pub fn read(p: &mut Problems, v: Option<&Value>, path: &str) -> Option<Units> {
        let mut u = Units::default();
        let Some(v) = v.filter(|v| !v.is_null()) else {
            return Some(u);
        };
        let Some(o) = v.as_object() else {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "units are {}, expected an object such as {{\"length\": \"mm\", \"mass\": \"t\"}}",
                    crate::case::reader::show(v)
                ),
            );
            return None;
        };
        let mut ok = true;
        for (key, value) in o {
            let table: &[(&'static str, f64)] = match key.as_str() {
                "length" => &LENGTHS,
                "mass" => &MASSES,
                _ => {
                    p.push(
                        ErrorCode::UnknownField,
                        format!("{path}/{key}"),
                        format!("unknown field \"{key}\" in units; expected length, mass"),
                    );
                    ok = false;
                    continue;
                }
            };
            let found = value
                .as_str()
                .and_then(|s| table.iter().find(|(n, _)| *n == s));
            match found {
                Some(&(name, factor)) if key == "length" => {
                    u.length = factor;
                    u.length_name = name.into();
                }
                Some(&(name, factor)) => {
                    u.mass = factor;
                    u.mass_name = name.into();
                }
                None => {
                    let names: Vec<String> =
                        table.iter().map(|(n, _)| format!("\"{n}\"")).collect();
                    p.push(
                        ErrorCode::InvalidInput,
                        format!("{path}/{key}"),
                        format!(
                            "the {key} unit {} is not known; expected one of {}",
                            crate::case::reader::show(value),
                            names.join(", ")
                        ),
                    );
                    ok = false;
                }
            }
        }
        ok.then_some(u)
    }

    /// The units of an export in `length` (a name of [`LENGTH_UNITS`])
    /// and force `force` (a name of [`FORCE_UNITS`]) per s²: the mass unit
    /// is force·s²/length. `None` for a name not known.
    pub fn from_force(length: &str, force: &str) -> Option<Units> {
        let find = |table: &[(&'static str, f64)], name: &str| {
            table
                .iter()
                .find(|(n, _)| n.eq_ignore_ascii_case(name.trim()))
                .copied()
        };
        let (ln, l) = find(&LENGTH_UNITS, length)?;
        let (fname, f) = find(&FORCE_UNITS, force)?;
        Some(Units {
            length: l,
            mass: f / l,
            length_name: ln.into(),
            mass_name: format!("{fname}·s²/{ln}"),
        })
    }

    /// The factor of a generalized mass, M·L².
    pub fn generalized_mass(&self) -> f64 {
        self.mass * self.length * self.length
    }
}
