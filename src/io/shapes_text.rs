//! Mode shapes as text, pasted from a spreadsheet or read from a CSV/TSV
//! file, for a modal model (`structure.modal`, docs/case-format.md).
//!
//! ```text
//! x      bend1:heave   tors1:torsion   tors1:heave
//! 0      0             0               0
//! 250    0.71          0.70            0.02
//! 500    1             1               0.03
//! ```
//!
//! * **Tokens** (lines, comments, delimiter, quoting, numbers, decimal
//!   comma): as derivative tables, by the same tokenizer ([`super::grid`]).
//! * **Header.** The first column is the station x in m, headed `x`,
//!   `station`, `stations`, `x (m)`, `x[m]` or `x [m]` (case-insensitive).
//!   Every other column is one component of one mode, headed `name:heave`,
//!   `name:sway` or `name:torsion`; the separator may also be `.`, `(`, `[`
//!   or spaces (`bend1 (heave)`, `bend1.h`), and the component may be
//!   written `heave`/`h`/`vertical`/`v` (heave, m, downward), `sway`/`p`/
//!   `lateral` (sway, m, downwind) or `torsion`/`twist`/`alpha`/`a`/`α`/
//!   `rotation` (twist, rad, nose-up), in any case. Columns of one mode name
//!   form one mode, in the order of first appearance.
//! * **Rows.** One number per column; at least two rows; stations strictly
//!   increasing.
//!
//! Errors have code `invalid_table` and paths `/header/{c}`, `/header`,
//! `/rows/{r}`, `/rows/{r}/{c}`, `/rows` and `""` (the whole text), as for
//! derivative tables; messages name the line.

use super::grid::{self, parse_number};
use crate::error::{join, Error, ErrorCode};
use serde_json::{Map, Value};

/// Components of a mode shape: (spelling, component), spellings lower case.
const COMPONENTS: [(&str, Component); 13] = [
    ("heave", Component::Heave),
    ("h", Component::Heave),
    ("vertical", Component::Heave),
    ("v", Component::Heave),
    ("sway", Component::Sway),
    ("p", Component::Sway),
    ("lateral", Component::Sway),
    ("torsion", Component::Torsion),
    ("twist", Component::Torsion),
    ("alpha", Component::Torsion),
    ("a", Component::Torsion),
    ("α", Component::Torsion),
    ("rotation", Component::Torsion),
];

/// Accepted headings of the station column (lower case, spaces collapsed).
const STATION_NAMES: [&str; 6] = ["x", "station", "stations", "x (m)", "x[m]", "x [m]"];

/// One component of a mode shape, as in the case format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    Heave,
    Sway,
    Torsion,
}

impl Component {
    /// The field name in the case format.
    pub fn as_str(self) -> &'static str {
        match self {
            Component::Heave => "heave",
            Component::Sway => "sway",
            Component::Torsion => "torsion",
        }
    }
}

/// One mode read from the text: its name and the components given.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeMode {
    pub name: String,
    /// (component, one value per station), in the order of the columns.
    pub components: Vec<(Component, Vec<f64>)>,
}

/// Mode shapes read from text.
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedShapes {
    /// Station x in m, strictly increasing, two or more.
    pub stations: Vec<f64>,
    pub modes: Vec<ShapeMode>,
    /// The column delimiter found: `'\t'`, `';'`, `','` or `' '`.
    pub delimiter: char,
    /// Whether numbers were read with a decimal comma.
    pub decimal_comma: bool,
    pub warnings: Vec<String>,
}

impl ParsedShapes {
    /// `{"stations", "modes": [{"name", "heave"?, "sway"?, "torsion"?}],
    /// "delimiter", "decimalComma", "warnings"}` (the modes' fields as in a
    /// modal model's modes).
    pub fn to_json(&self) -> Value {
        let modes: Vec<Value> = self
            .modes
            .iter()
            .map(|m| {
                let mut o = Map::new();
                o.insert("name".into(), Value::from(m.name.clone()));
                for (c, values) in &m.components {
                    o.insert(c.as_str().into(), Value::from(values.clone()));
                }
                Value::Object(o)
            })
            .collect();
        serde_json::json!({
            "stations": self.stations,
            "modes": modes,
            "delimiter": self.delimiter.to_string(),
            "decimalComma": self.decimal_comma,
            "warnings": self.warnings,
        })
    }
}

/// `"bend1:heave"` → `("bend1", Heave)`; `None` when the heading is not a
/// mode name, a separator and a component (module documentation).
pub fn mode_column(heading: &str) -> Option<(String, Component)> {
    let t = heading.trim_end();
    let t = t
        .strip_suffix(')')
        .or_else(|| t.strip_suffix(']'))
        .unwrap_or(t)
        .trim_end();
    let is_separator = |c: char| matches!(c, ':' | '.' | '(' | '[') || c.is_whitespace();
    let at = t.rfind(is_separator)?;
    let separator_len = t[at..].chars().next().map_or(1, char::len_utf8);
    let word = t[at + separator_len..].to_ascii_lowercase();
    let component = COMPONENTS.iter().find(|(s, _)| *s == word)?.1;
    let name = t[..at].trim();
    (!name.is_empty()).then(|| (name.to_string(), component))
}

fn is_station_heading(cell: &str) -> bool {
    let lower = cell
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_ascii_lowercase();
    STATION_NAMES.contains(&lower.as_str())
}

/// Read mode shapes from text (format in the module documentation);
/// `decimal_comma` as for derivative tables (`None`: detect).
pub fn parse_shapes(text: &str, decimal_comma: Option<bool>) -> Result<ParsedShapes, Error> {
    let Some(grid) = grid::read(text) else {
        return Err(Error::one(
            ErrorCode::InvalidTable,
            "",
            "nothing pasted: expected a header row such as \"x, bend1:heave, tors1:torsion\" \
             followed by one row of numbers per station",
        ));
    };
    let line = grid.header_line;
    let format = grid.number_format(decimal_comma)?;
    let header = &grid.header;
    let mut problems = grid::problems();
    if !is_station_heading(&header[0]) {
        problems.push(
ErrorCode::InvalidTable,
            "/header/0",
            format!(
                "line {line}: the first column must be the station x (m), headed \"x\"; found \"{}\"",
                header[0]
            ),
        );
    }
    let mut modes: Vec<ShapeMode> = Vec::new();
    // column c ≥ 1 → (mode index, component index)
    let mut columns: Vec<(usize, usize)> = Vec::with_capacity(header.len());
    for (c, heading) in header.iter().enumerate().skip(1) {
        let path = join("/header", c);
        let Some((name, component)) = mode_column(heading) else {
            problems.push(
ErrorCode::InvalidTable,
                path,
                format!(
                    "line {line}, column {}: \"{heading}\" is not \"mode:heave\", \"mode:sway\" or \"mode:torsion\"",
                    c + 1
                ),
            );
            continue;
        };
        let m = match modes.iter().position(|m| m.name == name) {
            Some(m) => m,
            None => {
                modes.push(ShapeMode {
                    name: name.clone(),
                    components: Vec::new(),
                });
                modes.len() - 1
            }
        };
        if modes[m].components.iter().any(|(k, _)| *k == component) {
            problems.push(
                ErrorCode::InvalidTable,
                path,
                format!(
                    "line {line}: \"{name}:{}\" appears twice (column {})",
                    component.as_str(),
                    c + 1
                ),
            );
            continue;
        }
        modes[m].components.push((component, Vec::new()));
        columns.push((m, modes[m].components.len() - 1));
    }
    if !problems.is_empty() {
        return Err(problems.into_error());
    }
    if modes.is_empty() {
        return Err(Error::one(
            ErrorCode::InvalidTable,
            "/header",
            format!("line {line}: no mode columns: add columns like \"bend1:heave\" after the station column"),
        ));
    }
    let ncols = header.len();
    let mut stations = Vec::with_capacity(grid.rows.len());
    for (r, row) in grid.rows.iter().enumerate() {
        let row_path = join("/rows", r);
        if row.cells.len() != ncols {
            problems.push(
ErrorCode::InvalidTable,
                row_path,
                format!(
                    "line {}: {} cells but the header (line {line}) has {ncols} columns; every row needs one value per column",
                    row.line,
                    row.cells.len()
                ),
            );
            continue;
        }
        for (c, cell) in row.cells.iter().enumerate() {
            let x = match parse_number(cell, &format) {
                Ok(x) => x,
                Err(why) => {
                    problems.push(
                        ErrorCode::InvalidTable,
                        join(&row_path, c),
                        format!("line {}, column \"{}\": {why}", row.line, header[c]),
                    );
                    continue;
                }
            };
            if c == 0 {
                if let Some(&before) = stations.last() {
                    if x <= before {
                        problems.push(
ErrorCode::InvalidTable,
                            join(&row_path, 0),
                            format!(
                                "line {}: station x = {x} is not greater than {before} before it; stations must increase strictly",
                                row.line
                            ),
                        );
                    }
                }
                stations.push(x);
            } else {
                let (m, k) = columns[c - 1];
                modes[m].components[k].1.push(x);
            }
        }
    }
    if grid.rows.len() < 2 {
        problems.push(
            ErrorCode::InvalidTable,
            "/rows",
            format!(
                "{} station row(s) after the header (line {line}); at least 2 are needed",
                grid.rows.len()
            ),
        );
    }
    if !problems.is_empty() {
        return Err(problems.into_error());
    }
    Ok(ParsedShapes {
        stations,
        modes,
        delimiter: grid.delimiter,
        decimal_comma: format.decimal_comma,
        warnings: grid.warnings(&format),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> Error {
        parse_shapes(text, None).expect_err(text)
    }

    #[test]
    fn reads_modes_by_name_and_component() {
        let s = parse_shapes(
            "# shapes\nx\tbend1:heave\ttors1:torsion\ttors1 (heave)\n0\t0\t0\t0\n250\t0,71\t−0,70\t0,02\n500\t1\t1\t0,03\n",
            None,
        )
        .unwrap();
        assert_eq!(s.stations, [0.0, 250.0, 500.0]);
        assert_eq!(s.delimiter, '\t');
        assert!(s.decimal_comma);
        assert_eq!(s.modes.len(), 2);
        assert_eq!(s.modes[0].name, "bend1");
        assert_eq!(
            s.modes[0].components,
            [(Component::Heave, vec![0.0, 0.71, 1.0])]
        );
        assert_eq!(
            s.modes[1].components[0],
            (Component::Torsion, vec![0.0, -0.70, 1.0])
        );
        assert_eq!(s.modes[1].components[1].0, Component::Heave);
        let j = s.to_json();
        assert_eq!(j["modes"][1]["torsion"][1], -0.7);
        assert_eq!(j["delimiter"], "\t");
        assert_eq!(j["decimalComma"], true);
        assert!(j["warnings"][0].as_str().unwrap().contains("decimal comma"));
    }

    #[test]
    fn headings() {
        for (h, name, c) in [
            ("bend1:heave", "bend1", Component::Heave),
            ("bend 1 (heave)", "bend 1", Component::Heave),
            ("T1.a", "T1", Component::Torsion),
            ("L1 [Lateral]", "L1", Component::Sway),
            ("a:b:α", "a:b", Component::Torsion),
            ("m  twist", "m", Component::Torsion),
            ("V1:V", "V1", Component::Heave),
        ] {
            assert_eq!(mode_column(h), Some((name.to_string(), c)), "{h}");
        }
        for h in [":heave", "bend1", "bend1:bending", "heave", "b:heavy"] {
            assert_eq!(mode_column(h), None, "{h}");
        }
    }

    #[test]
    fn signs_are_plus_minus_and_unicode_minus_only() {
        let s = parse_shapes("x,m:h\n0,+1\n1,-2\n2,\u{2212}3\n", None).unwrap();
        assert_eq!(s.modes[0].components[0].1, [1.0, -2.0, -3.0]);
        // characters between '+' and U+2212 in code order are not signs
        for bad in ["/1", "=1", "a1", "\u{2010}1", "\u{2211}1", "--1", "+-1"] {
            let e = err(&format!("x;m:h\n0;0\n1;{bad}\n"));
            assert_eq!(e.first().path, "/rows/1/1", "{bad}: {e}");
            assert!(
                e.first().message.starts_with("line 3, column \"m:h\""),
                "{e}"
            );
        }
    }

    #[test]
    fn errors_name_the_field_and_line() {
        let e = err("");
        assert_eq!(
            (e.first().code, e.first().path.as_str()),
            (ErrorCode::InvalidTable, "")
        );
        let e = err("pos\tm:heave\n0\t1\n1\t2\n");
        assert_eq!(e.first().path, "/header/0");
        assert!(e.first().message.contains("line 1") && e.first().message.contains("\"pos\""));
        let e = err("x\tm:heave\tm:bend\tm:h\n0\t1\t1\t1\n");
        let paths: Vec<&str> = e.problems.iter().map(|p| p.path.as_str()).collect();
        assert_eq!(paths, ["/header/2", "/header/3"]);
        assert!(e.problems[1].message.contains("appears twice"));
        assert_eq!(err("x\n0\n1\n").first().path, "/header");
        let e = err("x\tm:h\n\n0\t1\n1\t2\t3\n");
        assert_eq!(e.first().path, "/rows/1");
        assert!(e.first().message.starts_with("line 4:"), "{e}");
        let e = err("x\tm:h\n0\t1\n0\t2\n");
        assert_eq!(e.first().path, "/rows/1/0");
        let e = err("x\tm:h\n0\t1\n");
        assert_eq!(e.first().path, "/rows");
        let e = parse_shapes("x,m:h\n0,1\n1,2\n", Some(true)).unwrap_err();
        assert_eq!(e.first().path, "/header");
    }
}
