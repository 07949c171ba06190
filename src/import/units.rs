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
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    pub length: f64,
    pub mass: f64,
    pub length_name: &'static str,
    pub mass_name: &'static str,
}

impl Default for Units {
    fn default() -> Self {
        Units {
            length: 1.0,
            mass: 1.0,
            length_name: "m",
            mass_name: "kg",
        }
    }
}

const LENGTHS: [(&str, f64); 3] = [("m", 1.0), ("mm", 1e-3), ("ft", 0.3048)];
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
                    u.length_name = name;
                }
                Some(&(name, factor)) => {
                    u.mass = factor;
                    u.mass_name = name;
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

    /// The factor of a generalized mass, M·L².
    pub fn generalized_mass(&self) -> f64 {
        self.mass * self.length * self.length
    }
}
