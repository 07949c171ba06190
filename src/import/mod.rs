//! Modes from the engineer's finite-element model: nodal mode shapes as FE
//! programs export them (global axes, 6 DOF per node) turned into a
//! `structure.modal` block of the case format (docs/import-modes.md,
//! docs/case-format.md). One conversion ([`to_modal`]) behind one reader
//! per export format ([`table_format`], [`wawi_format`]).

pub mod axes;
pub mod nodal;
pub mod options;
pub mod sap2000_format;
pub mod table_format;
pub mod to_modal;
pub mod units;
pub mod wawi_format;

use crate::error::{Error, ErrorCode, Problems};
use serde_json::{json, Value};
use std::collections::BTreeMap;

/// The result of an import: `{"modal": {...}}` and what was read.
#[derive(Debug, Clone)]
pub struct Imported {
    pub modal: Value,
    pub report: to_modal::Report,
}

impl Imported {
    /// `{"modal": {...}}`, what `pkflutter --import-modes` prints.
    pub fn modal_document(&self) -> Value {
        json!({ "modal": self.modal })
    }
}

/// Most problems listed in one error.
const MAX_PROBLEMS: usize = 20;

/// Import the modes of the files' texts (`files`: text by the key of
/// `options.files`, e.g. `nodes`, `shapes`, `modes`) as `options` say.
/// Errors: `invalid_input` (and `unknown_field`, `missing_field` in the
/// options) naming the file, line and column, or the option.
pub fn import_modes(files: &BTreeMap<String, String>, options: &Value) -> Result<Imported, Error> {
    let mut p = Problems::capped(MAX_PROBLEMS, ErrorCode::InvalidInput, "the import");
    let o = options::ImportOptions::read(&mut p, options);
    let Some(o) = o.filter(|_| p.is_empty()) else {
        return Err(fail(p));
    };
    let keys = o.format.files();
    for key in files.keys() {
        if !keys.contains(&key.as_str()) {
            p.push(
                ErrorCode::UnknownField,
                format!("/files/{key}"),
                format!(
                    "a file \"{key}\" was given, but format \"{}\" reads {}",
                    o.format.as_str(),
                    keys.join(", ")
                ),
            );
        }
    }
    let sources: Vec<nodal::Source> = keys
        .iter()
        .map(|k| nodal::Source {
            key: k,
            name: o.file_name(k),
        })
        .collect();
    let texts: Vec<&str> = keys
        .iter()
        .map(|k| match files.get(*k) {
            Some(t) => t.as_str(),
            None if !o.format.all_files() => "",
            None => {
                p.push(
                    ErrorCode::MissingField,
                    format!("/files/{k}"),
                    format!(
                        "the {k} file is required for format \"{}\" (files: {})",
                        o.format.as_str(),
                        keys.join(", ")
                    ),
                );
                ""
            }
        })
        .collect();
    if !o.format.all_files() && !keys.iter().any(|k| files.contains_key(*k)) {
        p.push(
            ErrorCode::MissingField,
            "/files",
            format!(
                "format \"{}\" needs at least one file: {}",
                o.format.as_str(),
                keys.join(", ")
            ),
        );
    }
    if !p.is_empty() {
        return Err(fail(p));
    }
    let nodal = match o.format {
        options::Format::Table => table_format::read(
            &mut p,
            [sources[0].clone(), sources[1].clone(), sources[2].clone()],
            [texts[0], texts[1], texts[2]],
            !o.mass_normalized,
        ),
        options::Format::Wawi => wawi_format::read(
            &mut p,
            [sources[0].clone(), sources[1].clone()],
            [texts[0], texts[1]],
        ),
        options::Format::Sap2000 => {
            let given: Vec<(nodal::Source, &str)> = sources
                .iter()
                .zip(&texts)
                .filter(|(s, _)| files.contains_key(s.key))
                .map(|(s, t)| (s.clone(), *t))
                .collect();
            sap2000_format::read(&mut p, &given, o.units_given.then_some(&o.units))
        }
    };
    let Some(nodal) = nodal.filter(|_| p.is_empty()) else {
        return Err(fail(p));
    };
    match to_modal::to_modal(&mut p, &nodal, &o) {
        Some((modal, report)) if p.is_empty() => Ok(Imported { modal, report }),
        _ => Err(fail(p)),
    }
}

/// The error of `p`, never empty.
fn fail(mut p: Problems) -> Error {
    if p.is_empty() {
        p.push(
            ErrorCode::InvalidInput,
            "",
            "the modes could not be imported",
        );
    }
    p.into_error()
}
