//! The options of an import (docs/import-modes.md): format, files, axes,
//! damping ratio, deck nodes, modes, mass normalization, units, torsion.

use super::axes::Axes;
use super::units::Units;
use crate::case::reader::{describe, Obj, Problems, Range};
use crate::error::ErrorCode;
use serde_json::Value;

/// The export formats read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Format {
    /// Three tables: nodes, shapes, modes (CSV, TSV or spaces).
    Table,
    /// wawi's `modal.json` and `element.json`.
    Wawi,
    /// SAP2000/CSiBridge tables, in one file or several.
    Sap2000,
}

impl Format {
    pub fn as_str(self) -> &'static str {
        match self {
            Format::Table => "table",
            Format::Wawi => "wawi",
            Format::Sap2000 => "sap2000",
        }
    }

    /// The `files` keys the format reads.
    pub fn files(self) -> &'static [&'static str] {
        match self {
            Format::Table => &["nodes", "shapes", "modes"],
            Format::Wawi => &["modal", "element"],
            Format::Sap2000 => &["tables", "coordinates", "displacements", "frequencies"],
        }
    }

    /// Whether every key of [`Format::files`] must be given (else at least
    /// one: SAP2000's tables may be in one file or several).
    pub fn all_files(self) -> bool {
        self != Format::Sap2000
    }
}

/// Where twist comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Torsion {
    /// The rotation about the span axis at each deck node.
    Rotation,
    /// The vertical displacements of two girders over their spacing: node
    /// id pairs, each one station.
    Girders(Vec<[String; 2]>),
}

/// The options, read.
#[derive(Debug, Clone)]
pub struct ImportOptions {
    pub format: Format,
    /// The `files` entries (names of the files), by key; a key without one
    /// is named by the key.
    pub file_names: Vec<(String, String)>,
    pub axes: Axes,
    pub damping_ratio: f64,
    /// Deck node ids, or every node.
    pub deck_nodes: Option<Vec<String>>,
    /// Mode numbers, or every mode.
    pub modes: Option<Vec<u64>>,
    pub mass_normalized: bool,
    pub units: Units,
    /// Whether `units` was given (an export that states its own must agree).
    pub units_given: bool,
    pub torsion: Torsion,
    /// A derivative set name to write into the modal block, if given.
    pub derivatives: Option<String>,
}

/// The keys of the options object.
pub const KEYS: [&str; 10] = [
    "format",
    "files",
    "axes",
    "damping_ratio",
    "deck_nodes",
    "modes",
    "mass_normalized",
    "units",
    "torsion_from",
    "derivatives",
];

/// A node id as JSON: a string, or an integer (`7` and `"7"` are the same).
pub fn node_id(v: &Value) -> Option<String> {
    match v {
        Value::String(s) if !s.trim().is_empty() => Some(s.trim().to_string()),
        Value::Number(n) if n.is_u64() || n.is_i64() => Some(n.to_string()),
        _ => None,
    }
}

fn node_list(p: &mut Problems, v: &Value, path: &str, what: &str) -> Option<Vec<String>> {
    let Some(a) = v.as_array() else {
        p.push(
            ErrorCode::InvalidInput,
            path,
            format!(
                "{what} is {}, expected an array of node ids",
                describe(Some(v))
            ),
        );
        return None;
    };
    let before = p.total();
    let ids: Vec<String> = a
        .iter()
        .enumerate()
        .filter_map(|(i, x)| {
            let id = node_id(x);
            if id.is_none() {
                p.push(
                    ErrorCode::InvalidInput,
                    format!("{path}/{i}"),
                    format!(
                        "{what}[{i}] is {}, expected a node id (a whole number or a string)",
                        describe(Some(x))
                    ),
                );
            }
            id
        })
        .collect();
    (p.total() == before).then_some(ids)
}

fn torsion(p: &mut Problems, v: Option<&Value>, path: &str) -> Option<Torsion> {
    let expected = "\"rotation\" or {\"girders\": [[left_id, right_id], ...]}";
    match v {
        None | Some(Value::Null) => Some(Torsion::Rotation),
        Some(Value::String(s)) if s == "rotation" => Some(Torsion::Rotation),
        Some(Value::Object(o)) if o.len() == 1 && o.contains_key("girders") => {
            let gpath = format!("{path}/girders");
            let Some(list) = o["girders"].as_array().filter(|l| !l.is_empty()) else {
                p.push(
                    ErrorCode::InvalidInput,
                    gpath,
                    format!(
                        "girders is {}, expected a non-empty array of node id pairs",
                        describe(o.get("girders"))
                    ),
                );
                return None;
            };
            let before = p.total();
            let mut pairs = Vec::new();
            for (i, pair) in list.iter().enumerate() {
                let ipath = format!("{gpath}/{i}");
                match node_list(p, pair, &ipath, &format!("girders[{i}]")) {
                    Some(ids) if ids.len() == 2 && ids[0] != ids[1] => {
                        pairs.push([ids[0].clone(), ids[1].clone()])
                    }
                    Some(_) => p.push(
                        ErrorCode::InvalidInput,
                        ipath,
                        format!(
                            "girders[{i}] is {}, expected two different node ids [left, right]",
                            describe(Some(pair))
                        ),
                    ),
                    None => {}
                }
            }
            (p.total() == before).then_some(Torsion::Girders(pairs))
        }
        Some(other) => {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "torsion_from is {}, expected {expected}",
                    describe(Some(other))
                ),
            );
            None
        }
    }
}

fn modes(p: &mut Problems, v: &Value, path: &str) -> Option<Vec<u64>> {
    let Some(a) = v.as_array().filter(|a| !a.is_empty()) else {
        p.push(
            ErrorCode::InvalidInput,
            path,
            format!(
                "modes is {}, expected a non-empty array of mode numbers (1, 2, ...)",
                describe(Some(v))
            ),
        );
        return None;
    };
    let before = p.total();
    let mut out: Vec<u64> = Vec::new();
    for (i, x) in a.iter().enumerate() {
        match x.as_u64().filter(|n| *n >= 1) {
            Some(n) if out.contains(&n) => p.push(
                ErrorCode::InvalidInput,
                format!("{path}/{i}"),
                format!("modes[{i}]: mode {n} is listed twice"),
            ),
            Some(n) => out.push(n),
            None => p.push(
                ErrorCode::InvalidInput,
                format!("{path}/{i}"),
                format!(
                    "modes[{i}] is {}, expected a mode number (a whole number from 1)",
                    describe(Some(x))
                ),
            ),
        }
    }
    (p.total() == before).then_some(out)
}

impl ImportOptions {
    /// Read the options object; every problem found is pushed.
    pub fn read(p: &mut Problems, v: &Value) -> Option<ImportOptions> {
        let o = Obj::new(p, v, "", "the import options", &KEYS)?;
        let format = match o.req_str(p, "format", "export format") {
            Some("table") => Some(Format::Table),
            Some("wawi") => Some(Format::Wawi),
            Some("sap2000") => Some(Format::Sap2000),
            Some(other) => {
                p.push(
                    ErrorCode::InvalidInput,
                    "/format",
                    format!("format is \"{other}\", expected \"table\", \"sap2000\" or \"wawi\""),
                );
                None
            }
            None => None,
        };
        let mut file_names = Vec::new();
        if let Some(files) = o.get("files") {
            match files.as_object() {
                Some(m) => {
                    for (key, name) in m {
                        let allowed = format.map(Format::files);
                        if allowed.is_some_and(|a| !a.contains(&key.as_str())) {
                            p.push(
                                ErrorCode::UnknownField,
                                format!("/files/{key}"),
                                format!(
                                    "unknown file \"{key}\" for format \"{}\"; expected {}",
                                    format.map_or("", Format::as_str),
                                    allowed.unwrap_or(&[]).join(", ")
                                ),
                            );
                        }
                        match name.as_str() {
                            Some(s) => file_names.push((key.clone(), s.to_string())),
                            None => p.push(
                                ErrorCode::InvalidInput,
                                format!("/files/{key}"),
                                format!(
                                    "files.{key} is {}, expected a file name (a string)",
                                    describe(Some(name))
                                ),
                            ),
                        }
                    }
                }
                None => p.push(
                    ErrorCode::InvalidInput,
                    "/files",
                    format!(
                        "files is {}, expected an object of file names by key",
                        describe(Some(files))
                    ),
                ),
            }
        }
        let axes = Axes::read(p, o.get("axes"), "/axes");
        let damping_ratio = o.req_number(
            p,
            "damping_ratio",
            "mechanical damping ratio of every mode (fraction of critical, e.g. 0.005)",
            Range::BetweenExclusiveHigh(0.0, 1.0),
        );
        let deck_nodes = match o.get("deck_nodes") {
            None => Some(None),
            Some(v) => node_list(p, v, "/deck_nodes", "deck_nodes").map(Some),
        };
        if let Some(Some(d)) = &deck_nodes {
            if d.is_empty() {
                p.push(
                    ErrorCode::InvalidInput,
                    "/deck_nodes",
                    "deck_nodes is empty; list the deck's node ids, or leave it out for every node",
                );
            }
        }
        let modes = match o.get("modes") {
            None => Some(None),
            Some(v) => modes(p, v, "/modes").map(Some),
        };
        let mass_normalized = match o.get("mass_normalized") {
            None => Some(false),
            Some(Value::Bool(b)) => Some(*b),
            Some(v) => {
                p.push(
                    ErrorCode::InvalidInput,
                    "/mass_normalized",
                    format!(
                        "mass_normalized is {}, expected true or false",
                        describe(Some(v))
                    ),
                );
                None
            }
        };
        let units = Units::read(p, o.get("units"), "/units");
        let torsion = torsion(p, o.get("torsion_from"), "/torsion_from");
        if matches!(torsion, Some(Torsion::Girders(_))) && o.has("deck_nodes") {
            p.push(
                ErrorCode::InvalidInput,
                "/deck_nodes",
                "deck_nodes and torsion_from.girders are both given; with girders the pairs are \
                 the deck (one station each), so leave deck_nodes out",
            );
        }
        let derivatives = o
            .opt_str(p, "derivatives", "derivative set name")
            .map(|s| s.map(str::to_string));
        Some(ImportOptions {
            format: format?,
            file_names,
            axes: axes?,
            damping_ratio: damping_ratio?,
            deck_nodes: deck_nodes?,
            modes: modes?,
            mass_normalized: mass_normalized?,
            units: units?,
            units_given: o.has("units"),
            torsion: torsion?,
            derivatives: derivatives?,
        })
    }

    /// The name of file `key` for messages.
    pub fn file_name(&self, key: &str) -> String {
        self.file_names
            .iter()
            .find(|(k, _)| k == key)
            .map_or_else(|| key.to_string(), |(_, n)| n.clone())
    }
}
