//! The `sap2000` format: the tables "Joint Coordinates", "Joint
//! Displacements" and "Modal Periods And Frequencies" as SAP2000 and
//! CSiBridge export them, in one file or several (any `files` keys of
//! [`super::options::Format::Sap2000`]), in either form:
//!
//! - the text database (`.$2k`, `.s2k`): `TABLE:  "JOINT DISPLACEMENTS"`
//!   followed by lines of `Key=Value` pairs (`Joint=1   OutputCase=MODAL
//!   StepType=Mode   StepNum=1   U1=…`; a value may be quoted, a line ending
//!   in ` _` continues on the next), the units in the `PROGRAM CONTROL`
//!   table's `CurrUnits` (`"KN, m, C"`);
//! - the spreadsheet/CSV form: a `TABLE:  Joint Displacements` line (or a
//!   file holding one table, known by its columns), a header row, an
//!   optional units row (`Text, m, Radians, ...`), the data.
//!
//! U1, U2, U3, R1, R2, R3 are read as the global X, Y, Z components (true
//! unless joint local axes were rotated). Only rows with `StepType` `Mode`
//! are read. SAP2000's mode shapes are normalized to ΦᵀMΦ = 1 in the
//! model's units (mass = force·s²/length), so the generalized masses follow
//! from the units alone ([`super::units`]).

use super::nodal::{ModeRow, Nodal, Node, Place, RowKind, ShapeRow, Source};
use super::units::Units;
use crate::case::reader::MAX_MAGNITUDE;
use crate::error::{ErrorCode, Problems};
use crate::io::grid;

/// One row of a table: its line and its fields by column name.
struct Row {
    line: usize,
    fields: Vec<(String, String)>,
}

impl Row {
    fn get(&self, key: &str) -> Option<&str> {
        self.fields
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(key))
            .map(|(_, v)| v.as_str())
    }
}

/// One table found in a file.
struct Table {
    name: String,
    source: Source,
    rows: Vec<Row>,
    /// The length unit of a units row (spreadsheet form), if any.
    length_unit: Option<String>,
}

const TABLES: [&str; 3] = [
    "JOINT COORDINATES",
    "JOINT DISPLACEMENTS",
    "MODAL PERIODS AND FREQUENCIES",
];

/// The table a header row belongs to, when a file holds one table without
/// a title.
fn known_by_columns(header: &[String]) -> Option<&'static str> {
    let has = |c: &str| header.iter().any(|h| h.eq_ignore_ascii_case(c));
    if has("Joint") && has("U1") {
        Some(TABLES[1])
    } else if has("Joint") && (has("GlobalX") || has("XorR")) {
        Some(TABLES[0])
    } else if has("StepNum") && has("Frequency") {
        Some(TABLES[2])
    } else {
        None
    }
}

/// `Key=Value` pairs of one (joined) line; values may be quoted.
fn pairs(line: &str) -> Option<Vec<(String, String)>> {
    let mut out = Vec::new();
    let mut rest = line.trim();
    while !rest.is_empty() {
        let eq = rest.find('=')?;
        let key = rest[..eq].trim().to_string();
        if key.is_empty() || key.contains(char::is_whitespace) {
            return None;
        }
        let after = &rest[eq + 1..];
        let (value, next) = if let Some(q) = after.strip_prefix('"') {
            let end = q.find('"')?;
            (q[..end].to_string(), &q[end + 1..])
        } else {
            let end = after.find(char::is_whitespace).unwrap_or(after.len());
            (after[..end].to_string(), &after[end..])
        };
        out.push((key, value));
        rest = next.trim_start();
    }
    Some(out)
}

/// The table name of a `TABLE:` line.
fn title(line: &str) -> Option<String> {
    let t = line.trim();
    t.get(..6).filter(|h| h.eq_ignore_ascii_case("TABLE:"))?;
    let name = t[6..].trim().trim_matches('"').trim();
    let name = name
        .trim_end_matches([',', ';', '\t'])
        .trim()
        .trim_matches('"');
    Some(name.to_ascii_uppercase())
}

/// Every table of one file, and the units of a `PROGRAM CONTROL` table.
fn tables(p: &mut Problems, source: &Source, text: &str) -> (Vec<Table>, Option<(String, Place)>) {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<&str> = text.lines().collect();
    // sections: (title line index or None, first line, end line)
    let mut starts: Vec<usize> = (0..lines.len())
        .filter(|&i| title(lines[i]).is_some())
        .collect();
    let whole = starts.is_empty();
    if whole {
        starts.push(usize::MAX);
    }
    let mut out = Vec::new();
    let mut units = None;
    for (k, &s) in starts.iter().enumerate() {
        let (name, from) = if s == usize::MAX {
            (None, 0)
        } else {
            (title(lines[s]), s + 1)
        };
        let to = starts
            .get(k + 1)
            .copied()
            .filter(|&e| e != usize::MAX)
            .unwrap_or(lines.len());
        let body = &lines[from..to];
        let first = body
            .iter()
            .position(|l| !l.trim().is_empty() && !l.trim_start().starts_with('$'));
        let Some(first) = first else { continue };
        let is_pairs = pairs(body[first].trim_end_matches(" _")).is_some_and(|v| !v.is_empty());
        if is_pairs {
            let mut rows = Vec::new();
            let mut joined = String::new();
            let mut start_line = 0;
            for (i, l) in body.iter().enumerate() {
                let t = l.trim();
                if joined.is_empty() && (t.is_empty() || t.starts_with('$')) {
                    continue;
                }
                if t.eq_ignore_ascii_case("END TABLE DATA") {
                    break;
                }
                if joined.is_empty() {
                    start_line = from + i + 1;
                }
                if let Some(c) = t.strip_suffix(" _").or_else(|| (t == "_").then_some("")) {
                    joined.push_str(c);
                    joined.push(' ');
                    continue;
                }
                joined.push_str(t);
                match pairs(&joined) {
                    Some(fields) => rows.push(Row {
                        line: start_line,
                        fields,
                    }),
                    None => {
                        let at = source.line(start_line, None);
                        p.push(
                            ErrorCode::InvalidInput,
                            at.path,
                            format!("{}: expected Key=Value pairs (Joint=1   U1=0.5 ...), found \"{joined}\"", at.words),
                        );
                    }
                }
                joined.clear();
            }
            let name = name.unwrap_or_default();
            if name == "PROGRAM CONTROL" {
                if let Some(r) = rows.first() {
                    if let Some(u) = r.get("CurrUnits") {
                        units = Some((u.to_string(), source.line(r.line, Some("CurrUnits"))));
                    }
                }
            }
            out.push(Table {
                name,
                source: source.clone(),
                rows,
                length_unit: None,
            });
        } else {
            let Some(g) = grid::read(&body.join("\n")) else {
                continue;
            };
            let name = name.or_else(|| known_by_columns(&g.header).map(str::to_string));
            let Some(name) = name else {
                let at = source.whole();
                p.push(
                    ErrorCode::InvalidInput,
                    at.path,
                    format!(
                        "{}: a table without a \"TABLE:\" title whose columns ({}) are none of {}",
                        at.words,
                        g.header.join(", "),
                        TABLES.join(", ")
                    ),
                );
                continue;
            };
            let mut rows: Vec<Row> = g
                .rows
                .iter()
                .map(|r| {
                    let line = from + r.line;
                    Row {
                        line,
                        fields: g
                            .header
                            .iter()
                            .cloned()
                            .zip(r.cells.iter().cloned())
                            .collect(),
                    }
                })
                .collect();
            // a units row: "Text" under the first column, or no number where
            // a number is expected
            let mut length_unit = None;
            if rows.first().is_some_and(|r| {
                r.fields.iter().any(|(_, v)| {
                    ["Text", "Unitless", "Radians"]
                        .iter()
                        .any(|w| v.eq_ignore_ascii_case(w))
                })
            }) {
                let r = rows.remove(0);
                length_unit = ["U1", "GlobalX", "XorR"]
                    .iter()
                    .find_map(|c| r.get(c))
                    .map(str::to_string);
            }
            out.push(Table {
                name,
                source: source.clone(),
                rows,
                length_unit,
            });
        }
    }
    (out, units)
}

fn number(p: &mut Problems, t: &Table, row: &Row, key: &str) -> Option<f64> {
    let at = t.source.line(row.line, Some(key));
    let Some(v) = row.get(key) else {
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!("{}: the field is missing", at.words),
        );
        return None;
    };
    let fmt_ok = crate::io::decimal::parse_f64(v.trim());
    match fmt_ok {
        Some(x) if x.is_finite() && x.abs() <= MAX_MAGNITUDE => Some(x),
        _ => {
            p.push(
                ErrorCode::InvalidInput,
                at.path,
                format!("{}: \"{v}\" is not a finite number", at.words),
            );
            None
        }
    }
}

fn text<'r>(p: &mut Problems, t: &Table, row: &'r Row, key: &str) -> Option<&'r str> {
    let v = row.get(key).map(str::trim).filter(|v| !v.is_empty());
    if v.is_none() {
        let at = t.source.line(row.line, Some(key));
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!("{}: the field is missing or empty", at.words),
        );
    }
    v
}

fn step(p: &mut Problems, t: &Table, row: &Row) -> Option<u64> {
    let x = number(p, t, row, "StepNum")?;
    if x >= 1.0 && x.fract() == 0.0 {
        Some(x as u64)
    } else {
        let at = t.source.line(row.line, Some("StepNum"));
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!("{}: {x} is not a mode number", at.words),
        );
        None
    }
}

/// Whether a row is a mode's: StepType Mode; without a StepType, a
/// CaseType naming a modal case (or no CaseType either).
fn is_mode(row: &Row) -> bool {
    match (row.get("StepType"), row.get("CaseType")) {
        (Some(s), _) => s.eq_ignore_ascii_case("Mode"),
        (None, Some(c)) => c.to_ascii_lowercase().contains("modal"),
        (None, None) => true,
    }
}

/// The units a CurrUnits value ("KN, m, C") or a units row's length names.
fn units_of(
    p: &mut Problems,
    stated: &str,
    at: &Place,
    force_default: Option<&str>,
) -> Option<Units> {
    let parts: Vec<&str> = stated.split(',').map(str::trim).collect();
    let (force, length) = match (parts.as_slice(), force_default) {
        ([f, l, ..], _) => (*f, *l),
        ([l], Some(f)) => (f, *l),
        _ => ("", ""),
    };
    let u = Units::from_force(length, force);
    if u.is_none() {
        p.push(
            ErrorCode::InvalidInput,
            at.path.clone(),
            format!(
                "{}: the units \"{stated}\" are not known; expected a force (N, KN, Kgf, Tonf, lb, Kip) and a length (m, mm, cm, ft, in)",
                at.words
            ),
        );
    }
    u
}

/// The texts of the files given (keys, texts) read into nodes, modes and
/// shapes.
/// `options_units`: the options' units when given.
pub fn read(
    p: &mut Problems,
    files: &[(Source, &str)],
    options_units: Option<&Units>,
) -> Option<Nodal> {
    let mut all = Vec::new();
    let mut stated = None;
    for (source, text) in files {
        let (t, u) = tables(p, source, text);
        all.extend(t);
        stated = stated.or(u);
    }
    let mut find = |name: &str| -> Option<Table> {
        let mut found: Vec<usize> = (0..all.len()).filter(|&i| all[i].name == name).collect();
        if found.len() > 1 {
            let t = &all[found[1]];
            let at = t.source.whole();
            p.push(
                ErrorCode::InvalidInput,
                at.path,
                format!("{}: a second table \"{name}\"; give it once", at.words),
            );
            return None;
        }
        match found.pop() {
            Some(i) => Some(all.remove(i)),
            None => {
                p.push(
                    ErrorCode::InvalidInput,
                    "/files",
                    format!("no table \"{name}\" in the files given; export Joint Coordinates, Joint Displacements and Modal Periods And Frequencies"),
                );
                None
            }
        }
    };
    let coords = find(TABLES[0]);
    let disp = find(TABLES[1]);
    let freqs = find(TABLES[2]);
    let (coords, disp, freqs) = (coords?, disp?, freqs?);

    let units = match (&stated, &disp.length_unit) {
        (Some((s, at)), _) => {
            let u = units_of(p, s, at, None)?;
            if let Some(o) = options_units {
                if (o.length, o.mass) != (u.length, u.mass) {
                    p.push(
                        ErrorCode::InvalidInput,
                        "/units",
                        format!(
                            "units (length {}, mass {}) differ from the export's CurrUnits \"{s}\" (length {}, mass {}) at {}; leave units out",
                            o.length_name, o.mass_name, u.length_name, u.mass_name, at.words
                        ),
                    );
                    return None;
                }
            }
            Some(u)
        }
        (None, Some(l)) => {
            // the spreadsheet form states lengths only: the mass unit (of
            // the mass-normalized shapes) must come from the options
            let at = disp.source.line(1, Some("U1"));
            let length = super::units::LENGTH_UNITS
                .iter()
                .find(|(n, _)| n.eq_ignore_ascii_case(l.trim()));
            match (options_units, length) {
                (Some(o), Some(&(_, factor))) if o.length == factor => None,
                (Some(o), Some(_)) => {
                    p.push(
                        ErrorCode::InvalidInput,
                        "/units/length",
                        format!(
                            "units.length is {}, but the displacements are in \"{l}\" ({})",
                            o.length_name, at.words
                        ),
                    );
                    return None;
                }
                (_, None) => {
                    p.push(
                        ErrorCode::InvalidInput,
                        at.path,
                        format!(
                            "{}: the length unit \"{l}\" is not known (m, mm, cm, ft, in)",
                            at.words
                        ),
                    );
                    return None;
                }
                (None, Some(_)) => {
                    p.push(
                        ErrorCode::InvalidInput,
                        "/units",
                        format!(
                            "the export states lengths in \"{l}\" but not its force unit, so the mass unit of SAP2000's mass-normalized shapes is not known; give units {{\"length\": \"{l}\", \"mass\": ...}} (with kN and m: \"t\")"
                        ),
                    );
                    return None;
                }
            }
        }
        (None, None) => None,
    };

    let mut nodes = Vec::new();
    for r in &coords.rows {
        let Some(id) = text(p, &coords, r, "Joint") else {
            continue;
        };
        let keys = if r.get("GlobalX").is_some() {
            ["GlobalX", "GlobalY", "GlobalZ"]
        } else {
            ["XorR", "Y", "Z"]
        };
        if r.get("GlobalX").is_none() {
            let cs = r.get("CoordSys").unwrap_or("GLOBAL");
            let ct = r.get("CoordType").unwrap_or("Cartesian");
            if !cs.eq_ignore_ascii_case("GLOBAL") || !ct.eq_ignore_ascii_case("Cartesian") {
                let at = coords.source.line(r.line, Some("CoordSys"));
                p.push(ErrorCode::InvalidInput, at.path, format!("{}: joint {id} is given in {cs} {ct} coordinates; export GlobalX, GlobalY, GlobalZ", at.words));
                continue;
            }
        }
        let xyz: Vec<Option<f64>> = keys.iter().map(|k| number(p, &coords, r, k)).collect();
        if let (Some(x), Some(y), Some(z)) = (xyz[0], xyz[1], xyz[2]) {
            nodes.push(Node {
                id: id.to_string(),
                xyz: [x, y, z],
                at: coords.source.line(r.line, None),
            });
        }
    }

    // one modal case
    let cases: Vec<&str> = {
        let mut c: Vec<&str> = disp
            .rows
            .iter()
            .filter(|r| is_mode(r))
            .filter_map(|r| r.get("OutputCase"))
            .collect();
        c.sort_unstable();
        c.dedup();
        c
    };
    if cases.len() > 1 {
        let at = disp.source.whole();
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!(
                "{}: modes of several load cases ({}); export the displacements of one modal case",
                at.words,
                cases.join(", ")
            ),
        );
        return None;
    }
    let case = cases.first().map(|c| c.to_string());
    let in_case =
        |r: &Row| is_mode(r) && (case.is_none() || r.get("OutputCase") == case.as_deref());

    let mut shapes = Vec::new();
    for r in disp.rows.iter().filter(|r| in_case(r)) {
        let id = text(p, &disp, r, "Joint");
        let mode = step(p, &disp, r);
        let u: Vec<Option<f64>> = ["U1", "U2", "U3", "R1", "R2", "R3"]
            .iter()
            .map(|k| number(p, &disp, r, k))
            .collect();
        if let (Some(id), Some(mode), true) = (id, mode, u.iter().all(Option::is_some)) {
            shapes.push(ShapeRow {
                node: id.to_string(),
                mode,
                u: std::array::from_fn(|d| u[d].expect("checked")),
                row: r.line,
            });
        }
    }
    let mut modes = Vec::new();
    for r in freqs.rows.iter().filter(|r| is_mode(r)) {
        if let (Some(c), Some(r_case)) = (&case, r.get("OutputCase")) {
            if c != r_case {
                continue;
            }
        }
        let number = step(p, &freqs, r);
        let f = number_f(p, &freqs, r);
        if let (Some(number), Some(frequency_hz)) = (number, f) {
            modes.push(ModeRow {
                number,
                frequency_hz,
                generalized_mass: None,
                at: freqs.source.line(r.line, None),
            });
        }
    }
    let name = |t: &Table| t.source.name.clone();
    let read = vec![
        format!("{} (\"{}\"): {} joints", TABLES[0], name(&coords), coords.rows.len()),
        format!(
            "{} (\"{}\"): {} rows of case {}, U1 U2 U3 R1 R2 R3 as global X Y Z (joint local axes not rotated)",
            TABLES[1],
            name(&disp),
            shapes.len(),
            case.as_deref().unwrap_or("(none named)")
        ),
        format!("{} (\"{}\"): {} modes; shapes mass-normalized (SAP2000's)", TABLES[2], name(&freqs), modes.len()),
    ];
    let dropped = all
        .iter()
        .map(|t| format!("table \"{}\" ({})", t.name, t.source.name))
        .collect();
    Some(Nodal {
        nodes,
        modes,
        shapes,
        present: [true; 6],
        shapes_source: disp.source.clone(),
        shape_rows: RowKind::Lines,
        read,
        dropped,
        units,
        mass_normalized: true,
    })
}

/// The frequency of a row: `Frequency`, else 1/`Period`.
fn number_f(p: &mut Problems, t: &Table, r: &Row) -> Option<f64> {
    let f = if r.get("Frequency").is_some() {
        number(p, t, r, "Frequency")
    } else {
        number(p, t, r, "Period").map(|period| 1.0 / period)
    }?;
    if f > 0.0 && f.is_finite() {
        Some(f)
    } else {
        let at = t.source.line(r.line, Some("Frequency"));
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!(
                "{}: the frequency is {f}, expected a positive number (Hz)",
                at.words
            ),
        );
        None
    }
}
