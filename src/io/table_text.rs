//! Flutter-derivative tables as text: pasted from a spreadsheet (Excel,
//! LibreOffice, Google Sheets copy tab-separated text) or read from a CSV/TSV
//! file.
//!
//! [`parse_table`] turns such text into a [`ParsedTable`], whose
//! [`ParsedTable::to_json`] is the table object of the case format,
//! `{"reduced_velocity": [...], "H1": [...], "A2": [...], ...}`.
//!
//! # Format
//!
//! ```text
//! # Deck section, wind tunnel 2024-03     <- comment lines are ignored
//! U/NB    H1*     H4*     A2*     A3*     <- header row naming the columns
//! 2       -0.52   0.10    -0.04   0.02    <- one row per reduced velocity
//! 4       -1.60   0.21    -0.09   0.11
//! 6       -2.90   0.40    -0.11   0.30
//! ```
//!
//! * **Lines.** Blank lines and comment lines (first non-space characters
//!   `#`, `//` or `%`) are ignored anywhere, also before the header. Lines
//!   made only of delimiters (`;;;`, `,,,`, an empty spreadsheet row) count as
//!   blank. A row that begins with a spreadsheet error value such as `#N/A`
//!   or `#DIV/0!` is *not* taken for a comment: it is reported as an error. A
//!   UTF-8 byte-order mark and `\n`, `\r\n` or `\r` line endings are accepted.
//!   Line numbers in messages count every line of the text from 1, including
//!   comments and blank lines.
//! * **Header.** The first line that is neither blank nor a comment names the
//!   columns, in any order. Names are case-insensitive and trimmed:
//!   - reduced velocity U/(NB) (required, exactly once): `U/NB`, `U/(NB)`,
//!     `U/(N B)`, `Ur`, `Vr`, `reduced velocity`, `reduced_velocity`,
//!     `reduced-velocity`;
//!   - derivatives H1..H6, P1..P6, A1..A6 (at least one; each at most once),
//!     written `A2`, `A2*`, `a2*`, `A_2`, `A_2*`, `A2star`, `A2^*` or `A*2`.
//!
//!   Any other name, an empty name between named columns, or two columns
//!   meaning the same quantity (`H1` and `H1*`) is an error.
//! * **Delimiter**, decided from the header row: tab if it contains a tab,
//!   else semicolon if it contains one, else comma if it contains one, else
//!   runs of spaces. With runs of spaces, the two-word names `reduced
//!   velocity` and `U/(N B)` are still recognised. With tab, semicolon or
//!   comma, a cell may be wrapped in double quotes (CSV style, `""` inside
//!   for a quote) and spaces around cells are ignored.
//! * **Rows.** Every data row holds one number per header column. Empty
//!   cells at the end of a row beyond the header's columns (trailing
//!   delimiters) are ignored; an empty cell within the columns, or a row with
//!   fewer or more cells, is an error. At least two data rows are needed.
//!   The reduced velocity must be positive and strictly increasing down the
//!   table (no duplicates); at most 1 000 rows. These are the rules of every
//!   derivative table, JSON or text ([`crate::derivatives::table_rules`]).
//! * **Numbers.** Decimal numbers with an optional sign (`+`, `-` or the
//!   Unicode minus `−`) and exponent (`1e-3`, `2.5E+2`). NaN and infinities
//!   are rejected. *Decimal comma* (`0,25`): with tab, semicolon or space
//!   delimiters it is detected automatically (any cell like `0,25` switches
//!   it on, and then a cell with a decimal point is an error because it is
//!   ambiguous) or set with [`TableTextOptions::decimal_comma`]; with comma
//!   delimiters it is impossible. Thousands separators (`1.234,5`,
//!   `1,234.5`) are not supported and are reported as such.
//!
//! # Errors
//!
//! Every problem has code [`ErrorCode::InvalidTable`] (more than 1 000 rows:
//! [`ErrorCode::TooLarge`], as in the case format) and a JSON-pointer-like
//! `path`: `/header/{c}` for a header cell (0-based column index c),
//! `/header` for the header as a whole, `/rows/{r}` for a data row and
//! `/rows/{r}/{c}` for a cell (0-based data-row index r, counting only data
//! rows; c counts all header columns, the reduced-velocity column included),
//! `/rows` for the row count and the empty path for the whole text. Messages
//! name the line, the column header, the cell text and what was expected,
//! e.g. `line 5, column "A2*": "0.1x" is not a number (...)`. Problems are
//! collected rather than stopping at the first; at most [`MAX_PROBLEMS`] are
//! listed (the last then says how many there were). Header problems are
//! reported without reading the rows.

use serde_json::{Map, Value};

use super::grid::{self, parse_number};
use crate::derivatives::index_of;
use crate::derivatives::table_rules::{self, Order, RowCount};
use crate::error::Problems;
use crate::error::{join, Error, ErrorCode};

pub use super::grid::MAX_PROBLEMS;

/// Accepted column names, for messages.
const ACCEPTED: &str = "U/NB, U/(NB), U/(N B), Ur, Vr or reduced velocity \
     (also reduced_velocity, reduced-velocity) for the reduced velocity, and \
     H1..H6, P1..P6, A1..A6 for the derivatives, also written H1*, H_1, H*1 or \
     H1star; names are case-insensitive";

/// Accepted spellings of the reduced-velocity column (lower case, inner
/// whitespace collapsed to one space).
const REDUCED_VELOCITY_NAMES: [&str; 8] = [
    "u/nb",
    "u/(nb)",
    "u/(n b)",
    "ur",
    "vr",
    "reduced velocity",
    "reduced_velocity",
    "reduced-velocity",
];

/// Canonical name of the reduced-velocity column.
const REDUCED_VELOCITY: &str = "reduced_velocity";

/// How to read the text.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct TableTextOptions {
    /// `Some(true)`: numbers use a decimal comma (`0,25`); `Some(false)`: a
    /// decimal point; `None`: detect from the cells (decimal comma only when
    /// columns are not comma-separated).
    pub decimal_comma: Option<bool>,
}

/// A table read from text.
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedTable {
    /// Reduced velocities U/(NB), positive and strictly increasing, two or
    /// more.
    pub reduced_velocity: Vec<f64>,
    /// Derivative columns by canonical name (`"H1"`, `"A2"`, ...) in the order
    /// of the header, each as long as `reduced_velocity`.
    pub columns: Vec<(String, Vec<f64>)>,
    /// The column delimiter found: `'\t'`, `';'`, `','`, or `' '` for runs of
    /// spaces.
    pub delimiter: char,
    /// Whether numbers were read with a decimal comma.
    pub decimal_comma: bool,
    /// Things the user may want to know that did not prevent reading (decimal
    /// comma detected, comment lines skipped inside the table).
    pub warnings: Vec<String>,
}

impl ParsedTable {
    /// The table object of the case format:
    /// `{"reduced_velocity": [...], "H1": [...], ...}`.
    pub fn to_json(&self) -> Value {
        let mut map = Map::new();
        map.insert(
            REDUCED_VELOCITY.to_string(),
            Value::from(self.reduced_velocity.clone()),
        );
        for (name, values) in &self.columns {
            map.insert(name.clone(), Value::from(values.clone()));
        }
        Value::Object(map)
    }
}

/// Canonical name of a column header: `"reduced_velocity"` for the
/// reduced-velocity column (`U/NB`, `Ur`, `reduced velocity`, ...), `"A2"`
/// for `A2`, `a2*`, `A_2`, `A2star`, `A*2`, ...; `None` if not recognised.
pub fn canonical_name(header: &str) -> Option<String> {
    let lower = header
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_ascii_lowercase();
    if lower.is_empty() {
        return None;
    }
    if REDUCED_VELOCITY_NAMES.contains(&lower.as_str()) {
        return Some(REDUCED_VELOCITY.to_string());
    }
    derivative_name(&lower)
}

/// `"a2*"` → `"A2"` (input lower-cased and trimmed).
fn derivative_name(lower: &str) -> Option<String> {
    let mut chars = lower.chars();
    let letter = match chars.next()? {
        'h' => 'H',
        'p' => 'P',
        'a' => 'A',
        _ => return None,
    };
    let rest = chars.as_str();
    let (star_before, rest) = if let Some(r) = rest.strip_prefix('*') {
        (true, r)
    } else if let Some(r) = rest.strip_prefix('_') {
        (false, r)
    } else {
        (false, rest)
    };
    let mut chars = rest.chars();
    let digit = chars.next()?;
    if !('1'..='6').contains(&digit) {
        return None;
    }
    let suffix = chars.as_str();
    let suffix_ok = if star_before {
        suffix.is_empty()
    } else {
        matches!(suffix, "" | "*" | "star" | "^*")
    };
    if !suffix_ok {
        return None;
    }
    let name = format!("{letter}{digit}");
    index_of(&name).map(|_| name)
}

/// Read a flutter-derivative table from spreadsheet or CSV/TSV text (format
/// in the module documentation).
pub fn parse_table(text: &str, options: &TableTextOptions) -> Result<ParsedTable, Error> {
    let Some(grid) = grid::read(text) else {
        return Err(Error::one(
            ErrorCode::InvalidTable,
            "",
            "no table found: the text is empty or holds only blank and comment lines; \
             expected a header row naming the columns (e.g. U/NB, H1*, A2*) followed by \
             at least two rows of numbers",
        ));
    };
    let header_line = grid.header_line;
    let delimiter = grid.delimiter;
    let format = grid.number_format(options.decimal_comma)?;
    let header = join_two_word_names(&grid.header, delimiter);
    if header.iter().all(|h| looks_numeric(h)) {
        return Err(Error::one(
            ErrorCode::InvalidTable,
            "/header",
            format!(
                "line {header_line} should be the header row naming the columns, but it holds \
                 numbers (\"{}\"); add a first row naming the columns, e.g. U/NB, H1*, A2*",
                header[0]
            ),
        ));
    }

    let mut problems = grid::problems();
    let names = read_header(&header, header_line, &mut problems);
    if !problems.is_empty() {
        return Err(problems.into_error());
    }
    let vr_col = names
        .iter()
        .position(|n| n == REDUCED_VELOCITY)
        .expect("checked by read_header");
    let ncols = header.len();
    let rows = &grid.rows;
    let warnings = grid.warnings(&format);
    let decimal_comma = format.decimal_comma;

    // Cells: every one read first, then the reduced velocities checked by
    // the rules every table obeys; problems are listed row by row, cell by
    // cell.
    let parsed: Vec<Option<Vec<Result<f64, String>>>> = rows
        .iter()
        .map(|row| {
            (row.cells.len() == ncols)
                .then(|| row.cells.iter().map(|c| parse_number(c, &format)).collect())
        })
        .collect();
    // the reduced velocities read, with their row
    let (vr_rows, vr_values): (Vec<usize>, Vec<f64>) = parsed
        .iter()
        .enumerate()
        .filter_map(|(r, cells)| match cells.as_ref()?[vr_col] {
            Ok(v) => Some((r, v)),
            Err(_) => None,
        })
        .unzip();
    let mut vr_fault: Vec<Option<(Order, usize)>> = vec![None; rows.len()];
    for (i, fault) in table_rules::reduced_velocity_faults(&vr_values) {
        // (the row before is the one of the value before)
        vr_fault[vr_rows[i]] = Some((fault, i.saturating_sub(1)));
    }
    let mut values: Vec<Vec<f64>> = vec![Vec::with_capacity(rows.len()); ncols];
    for (r, (row, cells)) in rows.iter().zip(&parsed).enumerate() {
        let row_path = join("/rows", r);
        let Some(cells) = cells else {
            problems.push(
                ErrorCode::InvalidTable,
                row_path,
                format!(
                    "line {}: the row has {} cell{} but the header (line {header_line}) has {} \
                     columns ({}); every row needs one value per column",
                    row.line,
                    row.cells.len(),
                    if row.cells.len() == 1 { "" } else { "s" },
                    ncols,
                    header.join(", ")
                ),
            );
            continue;
        };
        for (c, (cell, value)) in row.cells.iter().zip(cells).enumerate() {
            let path = join(&row_path, c);
            let at = format!("line {}, column \"{}\"", row.line, header[c]);
            let v = match value {
                Ok(v) => *v,
                Err(why) => {
                    problems.push(ErrorCode::InvalidTable, path, format!("{at}: {why}"));
                    continue;
                }
            };
            values[c].push(v);
            if c != vr_col {
                continue;
            }
            let Some((fault, before)) = vr_fault[r] else {
                continue;
            };
            let prev = &rows[vr_rows[before]];
            let (pline, ptext) = (prev.line, &prev.cells[vr_col]);
            let message = match fault {
                Order::NotPositive => {
                    format!("{at}: reduced velocity \"{cell}\" must be positive")
                }
                Order::Repeats => format!(
                    "{at}: reduced velocity \"{cell}\" repeats the value \"{ptext}\" of \
                     line {pline}; reduced velocities must increase strictly from row to \
                     row (no duplicates)"
                ),
                Order::Decreases => format!(
                    "{at}: reduced velocity \"{cell}\" is less than \"{ptext}\" on line \
                     {pline}; reduced velocities must increase strictly from row to row \
                     (sort the table by reduced velocity)"
                ),
            };
            problems.push(ErrorCode::InvalidTable, path, message);
        }
    }
    match table_rules::row_count(rows.len()) {
        Some(RowCount::TooFew) => problems.push(
            ErrorCode::InvalidTable,
            "/rows",
            format!(
                "the table has {} data row{} after the header (line {header_line}); at least 2 \
                 are needed",
                rows.len(),
                if rows.len() == 1 { "" } else { "s" }
            ),
        ),
        Some(RowCount::TooMany) => problems.push(
            ErrorCode::TooLarge,
            "/rows",
            format!(
                "the table has {} data rows after the header (line {header_line}); at most {} \
                 are accepted",
                rows.len(),
                table_rules::MAX_ROWS
            ),
        ),
        None => {}
    }
    if !problems.is_empty() {
        return Err(problems.into_error());
    }

    let mut reduced_velocity = Vec::new();
    let mut columns = Vec::new();
    for (c, (name, column)) in names.into_iter().zip(values).enumerate() {
        if c == vr_col {
            reduced_velocity = column;
        } else {
            columns.push((name, column));
        }
    }
    Ok(ParsedTable {
        reduced_velocity,
        columns,
        delimiter,
        decimal_comma,
        warnings,
    })
}

/// Canonical names of the header cells; problems for unknown, empty and
/// duplicate names and for a missing reduced-velocity or derivative column.
fn read_header(header: &[String], header_line: usize, problems: &mut Problems) -> Vec<String> {
    let mut names: Vec<String> = Vec::with_capacity(header.len());
    for (c, h) in header.iter().enumerate() {
        let path = join("/header", c);
        let number = c + 1;
        let name = if h.is_empty() {
            problems.push(
                ErrorCode::InvalidTable,
                path,
                format!(
                    "line {header_line}, column {number}: the header cell is empty; every \
                     column needs a name ({ACCEPTED})"
                ),
            );
            String::new()
        } else if let Some(name) = canonical_name(h) {
            if let Some(first) = names.iter().position(|n| *n == name) {
                let what = if name == REDUCED_VELOCITY {
                    "the reduced velocity".to_string()
                } else {
                    name.clone()
                };
                problems.push(
                    ErrorCode::InvalidTable,
                    path,
                    format!(
                        "line {header_line}, column {number} \"{h}\" repeats column {} \"{}\" \
                         (both are {what}); each column may appear only once",
                        first + 1,
                        header[first]
                    ),
                );
                String::new()
            } else {
                name
            }
        } else {
            problems.push(
                ErrorCode::InvalidTable,
                path,
                format!(
                    "line {header_line}, column {number} \"{h}\" is not a known column name; \
                     accepted: {ACCEPTED}"
                ),
            );
            String::new()
        };
        names.push(name);
    }
    let header_ok = problems.is_empty();
    if !names.iter().any(|n| n == REDUCED_VELOCITY) {
        problems.push(
            ErrorCode::InvalidTable,
            "/header".to_string(),
            format!(
                "line {header_line}: the header has no reduced-velocity column; name one U/NB, \
                 U/(NB), U/(N B), Ur, Vr or reduced velocity"
            ),
        );
    }
    if header_ok && !names.iter().any(|n| !n.is_empty() && n != REDUCED_VELOCITY) {
        problems.push(
            ErrorCode::InvalidTable,
            "/header".to_string(),
            format!(
                "line {header_line}: the header has no derivative column; add at least one of \
                 H1..H6, P1..P6, A1..A6"
            ),
        );
    }
    names
}

/// With space delimiters, the two-word names (`reduced velocity`,
/// `U/(N B)`) split by the tokenizer joined again.
fn join_two_word_names(cells: &[String], delimiter: char) -> Vec<String> {
    if delimiter != ' ' {
        return cells.to_vec();
    }
    let mut joined = Vec::with_capacity(cells.len());
    let mut i = 0;
    while i < cells.len() {
        if canonical_name(&cells[i]).is_none() && i + 1 < cells.len() {
            let two = format!("{} {}", cells[i], cells[i + 1]);
            if canonical_name(&two).is_some() {
                joined.push(two);
                i += 2;
                continue;
            }
        }
        joined.push(cells[i].clone());
        i += 1;
    }
    joined
}

/// Whether a header cell is really a number (the header row is missing).
fn looks_numeric(cell: &str) -> bool {
    let s: String = cell
        .chars()
        .map(|ch| match ch {
            '\u{2212}' => '-',
            ',' => '.',
            c => c,
        })
        .collect();
    super::decimal::parse_f64(&s).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Problem;

    fn parse(text: &str) -> Result<ParsedTable, Error> {
        parse_table(text, &TableTextOptions::default())
    }

    fn parse_err(text: &str) -> Error {
        match parse(text) {
            Ok(t) => panic!("expected an error, got {t:?}"),
            Err(e) => e,
        }
    }

    fn column<'a>(t: &'a ParsedTable, name: &str) -> &'a [f64] {
        &t.columns
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("no column {name}"))
            .1
    }

    fn names(t: &ParsedTable) -> Vec<&str> {
        t.columns.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// The only problem of an error, checked for code.
    fn only(e: &Error) -> &Problem {
        assert_eq!(e.problems.len(), 1, "{e}");
        let p = e.first();
        assert_eq!(p.code, ErrorCode::InvalidTable);
        p
    }

    fn has(p: &Problem, parts: &[&str]) {
        for part in parts {
            assert!(
                p.message.contains(part),
                "message {:?} lacks {:?}",
                p.message,
                part
            );
        }
    }

    // ----- reading -----

    #[test]
    fn excel_tsv_with_bom_crlf_and_trailing_tabs() {
        let text = "\u{feff}U/NB\tH1*\tA2*\t\r\n2\t-0.52\t-0.04\t\r\n4\t-1.6\t-0.09\t\r\n6\t-2.9\t0.11\t\r\n";
        let t = parse(text).unwrap();
        assert_eq!(t.delimiter, '\t');
        assert!(!t.decimal_comma);
        assert_eq!(t.reduced_velocity, vec![2.0, 4.0, 6.0]);
        assert_eq!(names(&t), vec!["H1", "A2"]);
        assert_eq!(column(&t, "H1"), &[-0.52, -1.6, -2.9]);
        assert_eq!(column(&t, "A2"), &[-0.04, -0.09, 0.11]);
        assert!(t.warnings.is_empty(), "{:?}", t.warnings);
    }

    #[test]
    fn csv_with_several_columns() {
        let text = "reduced_velocity,H1,H4,A1,A2,A3,P1\n1.5,-0.2,0.01,0.1,-0.02,0.01,0\n3,-0.9,0.05,0.3,-0.05,0.04,0.1\n";
        let t = parse(text).unwrap();
        assert_eq!(t.delimiter, ',');
        assert!(!t.decimal_comma);
        assert_eq!(t.reduced_velocity, vec![1.5, 3.0]);
        assert_eq!(names(&t), vec!["H1", "H4", "A1", "A2", "A3", "P1"]);
        assert_eq!(column(&t, "P1"), &[0.0, 0.1]);
    }

    #[test]
    fn csv_with_quotes_and_spaces() {
        let text = "\"U/(N B)\", \"H1*\" , \"A2*\"\n\"1.0\", -0.1 , \"0.2\"\n2.0,-0.3,0.4\n";
        let t = parse(text).unwrap();
        assert_eq!(t.reduced_velocity, vec![1.0, 2.0]);
        assert_eq!(column(&t, "H1"), &[-0.1, -0.3]);
        assert_eq!(column(&t, "A2"), &[0.2, 0.4]);
    }

    #[test]
    fn semicolon_with_decimal_comma() {
        let text = "U/(NB);H1*;A2*\n2,5;\u{2212}0,1;0,05\n5;-1,25;1,5E-2\n";
        let t = parse(text).unwrap();
        assert_eq!(t.delimiter, ';');
        assert!(t.decimal_comma);
        assert_eq!(t.reduced_velocity, vec![2.5, 5.0]);
        assert_eq!(column(&t, "H1"), &[-0.1, -1.25]);
        assert_eq!(column(&t, "A2"), &[0.05, 0.015]);
        assert_eq!(t.warnings.len(), 1);
        assert!(t.warnings[0].contains("decimal comma"), "{:?}", t.warnings);
        assert!(t.warnings[0].contains("line 2"), "{:?}", t.warnings);
    }

    #[test]
    fn tab_with_decimal_comma() {
        let text = "Ur\tA2\n1\t0,5\n2\t0,75\n";
        let t = parse(text).unwrap();
        assert!(t.decimal_comma);
        assert_eq!(column(&t, "A2"), &[0.5, 0.75]);
    }

    #[test]
    fn semicolon_with_decimal_point_is_not_decimal_comma() {
        let text = "U/NB;H1\n1.5;0.1\n2.5;0.2;;\n;;\n";
        let t = parse(text).unwrap();
        assert_eq!(t.delimiter, ';');
        assert!(!t.decimal_comma);
        assert_eq!(t.reduced_velocity, vec![1.5, 2.5]);
        assert!(t.warnings.is_empty());
    }

    #[test]
    fn whitespace_delimited_with_two_word_names() {
        let text = "  reduced velocity   H1*   A2*\n  1.0   -0.1   0.01\n  2.0   -0.4   0.02\n";
        let t = parse(text).unwrap();
        assert_eq!(t.delimiter, ' ');
        assert_eq!(names(&t), vec!["H1", "A2"]);
        assert_eq!(t.reduced_velocity, vec![1.0, 2.0]);

        let t = parse("U/(N B) H1\n1 0,5\n2 0,6\n").unwrap();
        assert_eq!(t.delimiter, ' ');
        assert!(t.decimal_comma);
        assert_eq!(column(&t, "H1"), &[0.5, 0.6]);
    }

    #[test]
    fn comments_and_blank_lines() {
        let text = "# deck section A\n// measured 2024\n% matlab style\n\n   \nU/NB\tH1*\n\n1\t0.1\n# 1.5\t0.15  (suspect point)\n\n2\t0.2\n  // note\n3\t0.3\n\n";
        let t = parse(text).unwrap();
        assert_eq!(t.reduced_velocity, vec![1.0, 2.0, 3.0]);
        assert_eq!(column(&t, "H1"), &[0.1, 0.2, 0.3]);
        assert_eq!(t.warnings.len(), 1, "{:?}", t.warnings);
        assert!(t.warnings[0].contains("lines 9, 12"), "{:?}", t.warnings);
    }

    #[test]
    fn old_mac_line_endings() {
        let t = parse("U/NB,H1\r1,0.1\r2,0.2\r").unwrap();
        assert_eq!(t.reduced_velocity, vec![1.0, 2.0]);
    }

    #[test]
    fn reduced_velocity_column_anywhere() {
        let t = parse("A2*\tH1*\tVr\n0.1\t1\t2\n0.2\t2\t4\n").unwrap();
        assert_eq!(names(&t), vec!["A2", "H1"]);
        assert_eq!(t.reduced_velocity, vec![2.0, 4.0]);
        assert_eq!(column(&t, "A2"), &[0.1, 0.2]);
        assert_eq!(column(&t, "H1"), &[1.0, 2.0]);
    }

    #[test]
    fn number_forms() {
        let text = "U/NB\tH1\tH2\tH3\tH4\n+1\t1e-3\t1E+2\t\u{2212}0.5\t-.5\n2.\t+2.5e1\t-1e\u{2212}2\t0\t-0\n";
        let t = parse(text).unwrap();
        assert_eq!(t.reduced_velocity, vec![1.0, 2.0]);
        assert_eq!(column(&t, "H1"), &[1e-3, 25.0]);
        assert_eq!(column(&t, "H2"), &[100.0, -0.01]);
        assert_eq!(column(&t, "H3"), &[-0.5, 0.0]);
        assert_eq!(column(&t, "H4"), &[-0.5, 0.0]);
    }

    #[test]
    fn to_json_is_the_case_table_object() {
        let t = parse("U/NB\tH1*\tA2*\n2\t-0.5\t0.1\n4\t-1.5\t0.25\n").unwrap();
        let j = t.to_json();
        assert_eq!(
            j,
            serde_json::json!({
                "reduced_velocity": [2.0, 4.0],
                "H1": [-0.5, -1.5],
                "A2": [0.1, 0.25],
            })
        );
        assert_eq!(j.as_object().unwrap().len(), 3);
    }

    #[test]
    fn forced_decimal_comma_options() {
        let comma = TableTextOptions {
            decimal_comma: Some(true),
        };
        let point = TableTextOptions {
            decimal_comma: Some(false),
        };
        // Forced on, no commas in the cells.
        let t = parse_table("U/NB\tH1\n1\t2\n2\t3\n", &comma).unwrap();
        assert!(t.decimal_comma);
        assert!(t.warnings.is_empty());
        // Forced on: decimal point is an error.
        let e = parse_table("U/NB\tH1\n1\t2.5\n2\t3\n", &comma).unwrap_err();
        let p = only(&e);
        assert_eq!(p.path, "/rows/0/1");
        has(
            p,
            &["line 2", "\"H1\"", "\"2.5\"", "decimal point", "requested"],
        );
        // Forced on with comma-separated columns.
        let e = parse_table("U/NB,H1\n1,2\n2,3\n", &comma).unwrap_err();
        let p = only(&e);
        assert_eq!(p.path, "/header");
        has(p, &["line 1", "decimal comma", "tabs or semicolons"]);
        // Forced off: a decimal comma is an error.
        let e = parse_table("U/NB\tH1\n1\t0,5\n2\t3\n", &point).unwrap_err();
        let p = only(&e);
        assert_eq!(p.path, "/rows/0/1");
        has(p, &["line 2", "\"0,5\"", "is not a number", "switched off"]);
        // Forced off with decimal points: fine.
        let t = parse_table("U/NB;H1\n1;0.5\n2;3\n", &point).unwrap();
        assert!(!t.decimal_comma);
    }

    // ----- canonical names -----

    #[test]
    fn canonical_names() {
        for h in [
            "U/NB",
            "u/nb",
            "U/(NB)",
            "U/(N B)",
            "u/(n  b)",
            " Ur ",
            "VR",
            "reduced velocity",
            "Reduced  Velocity",
            "reduced_velocity",
            "Reduced-Velocity",
        ] {
            assert_eq!(
                canonical_name(h).as_deref(),
                Some("reduced_velocity"),
                "{h}"
            );
        }
        for (h, want) in [
            ("H1", "H1"),
            ("H1*", "H1"),
            ("h1*", "H1"),
            ("H_1", "H1"),
            ("H_1*", "H1"),
            ("H1star", "H1"),
            ("H1STAR", "H1"),
            ("H*1", "H1"),
            ("H1^*", "H1"),
            ("A2*", "A2"),
            (" a6 ", "A6"),
            ("P3*", "P3"),
            ("p_5", "P5"),
            ("A*4", "A4"),
        ] {
            assert_eq!(canonical_name(h).as_deref(), Some(want), "{h}");
        }
        for h in [
            "", "  ", "H", "H0", "H7", "H12", "B1", "Q2*", "H1**", "H*1*", "H_*1", "H 1", "U/N",
            "U", "velocity", "K", "H1 star", "A2x", "*A2",
        ] {
            assert_eq!(canonical_name(h), None, "{h:?}");
        }
    }

    // ----- header errors -----

    #[test]
    fn unknown_column() {
        let e = parse_err("U/NB\tH1*\tQ2*\n1\t0.1\t0.2\n2\t0.2\t0.3\n");
        let p = only(&e);
        assert_eq!(p.path, "/header/2");
        has(
            p,
            &[
                "line 1",
                "column 3",
                "\"Q2*\"",
                "not a known column name",
                "U/NB",
                "A1..A6",
                "H1*",
            ],
        );
    }

    #[test]
    fn unknown_columns_are_all_reported_with_header_line() {
        let e = parse_err("# comment\nU/NB;H7;X;A2\n1;2;3;4\n");
        assert_eq!(e.problems.len(), 2, "{e}");
        assert_eq!(e.problems[0].path, "/header/1");
        has(&e.problems[0], &["line 2", "column 2", "\"H7\""]);
        assert_eq!(e.problems[1].path, "/header/2");
        has(&e.problems[1], &["column 3", "\"X\""]);
    }

    #[test]
    fn duplicate_columns() {
        let e = parse_err("U/NB,H1,A2,H1*\n1,2,3,4\n2,3,4,5\n");
        let p = only(&e);
        assert_eq!(p.path, "/header/3");
        has(
            p,
            &["column 4", "\"H1*\"", "column 2", "\"H1\"", "only once"],
        );

        let e = parse_err("Ur\tH1\tVr\n1\t2\t3\n2\t3\t4\n");
        let p = only(&e);
        assert_eq!(p.path, "/header/2");
        has(p, &["\"Vr\"", "\"Ur\"", "reduced velocity"]);
    }

    #[test]
    fn missing_reduced_velocity() {
        let e = parse_err("H1\tA2\n1\t2\n2\t3\n");
        let p = only(&e);
        assert_eq!(p.path, "/header");
        has(p, &["line 1", "no reduced-velocity column", "U/NB"]);
    }

    #[test]
    fn missing_derivatives() {
        let e = parse_err("U/NB\n1\n2\n");
        let p = only(&e);
        assert_eq!(p.path, "/header");
        has(p, &["no derivative column"]);
    }

    #[test]
    fn empty_header_cell() {
        let e = parse_err("U/NB\t\tA2\n1\t2\t3\n2\t3\t4\n");
        let p = only(&e);
        assert_eq!(p.path, "/header/1");
        has(p, &["column 2", "empty"]);
    }

    #[test]
    fn header_missing_numbers_first() {
        let e = parse_err("1\t0.1\t0.2\n2\t0.2\t0.3\n");
        let p = only(&e);
        assert_eq!(p.path, "/header");
        has(p, &["line 1", "header", "numbers", "\"1\""]);
    }

    #[test]
    fn empty_text() {
        for text in [
            "",
            "\n\n",
            "# only a comment\n// another\n",
            "\u{feff}",
            ";;;\n",
        ] {
            let e = parse_err(text);
            let p = only(&e);
            assert_eq!(p.path, "");
            has(p, &["no table found"]);
        }
    }

    // ----- row and cell errors -----

    #[test]
    fn not_a_number() {
        let text = "# test\n\nU/NB\tH1*\tA2*\n1\t0.1\t0.2\n2\t0.2\t0.1x\n";
        let e = parse_err(text);
        let p = only(&e);
        assert_eq!(p.path, "/rows/1/2");
        has(
            p,
            &["line 5, column \"A2*\": \"0.1x\" is not a number", "0.25"],
        );
    }

    #[test]
    fn row_with_wrong_cell_count() {
        let e = parse_err("U/NB,H1,A2\n1,2,3\n2,3\n3,4,5,6\n4,5,6,,\n");
        assert_eq!(e.problems.len(), 2, "{e}");
        assert_eq!(e.problems[0].path, "/rows/1");
        has(
            &e.problems[0],
            &["line 3", "2 cells", "3 columns", "U/NB, H1, A2"],
        );
        assert_eq!(e.problems[1].path, "/rows/2");
        has(&e.problems[1], &["line 4", "4 cells"]);
    }

    #[test]
    fn empty_cell_in_the_middle() {
        let e = parse_err("U/NB\tH1*\tA2*\n1\t\t0.2\n2\t0.2\t\n3\t0.3\t0.4\n");
        assert_eq!(e.problems.len(), 2, "{e}");
        assert_eq!(e.problems[0].path, "/rows/0/1");
        has(
            &e.problems[0],
            &["line 2, column \"H1*\"", "empty", "expected a number"],
        );
        assert_eq!(e.problems[1].path, "/rows/1/2");
        has(&e.problems[1], &["line 3, column \"A2*\"", "empty"]);
    }

    #[test]
    fn fewer_than_two_rows() {
        let e = parse_err("U/NB\tH1\n1\t0.1\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows");
        has(p, &["1 data row ", "at least 2"]);

        let e = parse_err("U/NB\tH1\n# nothing\n\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows");
        has(p, &["0 data rows"]);
    }

    #[test]
    fn reduced_velocity_positive() {
        let e = parse_err("U/NB\tH1\n0\t0.1\n-1\t0.2\n1\t0.3\n");
        // 0, then -1 (not positive), then 1: only the positivity problems.
        assert_eq!(e.problems.len(), 2, "{e}");
        assert_eq!(e.problems[0].path, "/rows/0/0");
        has(
            &e.problems[0],
            &["line 2, column \"U/NB\"", "\"0\"", "positive"],
        );
        assert_eq!(e.problems[1].path, "/rows/1/0");
        has(&e.problems[1], &["line 3", "\"-1\"", "positive"]);
    }

    #[test]
    fn reduced_velocity_increasing() {
        let e = parse_err("H1;U/NB\n0.1;1\n0.2;3\n0.3;2\n0.4;4\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows/2/1");
        has(
            p,
            &[
                "line 4, column \"U/NB\"",
                "\"2\"",
                "less than \"3\" on line 3",
                "increase strictly",
            ],
        );
    }

    #[test]
    fn reduced_velocity_duplicate() {
        let e = parse_err("U/NB\tH1\n1\t0.1\n\n2.5\t0.2\n2.50\t0.3\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows/2/0");
        has(
            p,
            &["line 5", "\"2.50\"", "repeats", "line 4", "duplicates"],
        );
    }

    #[test]
    fn non_finite_numbers() {
        let e = parse_err("U/NB\tH1\tH2\tH3\n1\tNaN\tinf\t-Infinity\n2\t1e400\t0\t0\n");
        assert_eq!(e.problems.len(), 4, "{e}");
        let paths: Vec<&str> = e.problems.iter().map(|p| p.path.as_str()).collect();
        assert_eq!(
            paths,
            vec!["/rows/0/1", "/rows/0/2", "/rows/0/3", "/rows/1/1"]
        );
        for p in &e.problems {
            has(p, &["not a finite number"]);
        }
        has(&e.problems[0], &["line 2, column \"H1\": \"NaN\""]);
        has(&e.problems[3], &["\"1e400\""]);
    }

    #[test]
    fn thousands_separators() {
        let e = parse_err("U/NB;H1\n1;1.234,5\n2;0,5\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows/0/1");
        has(
            p,
            &[
                "line 2",
                "\"1.234,5\"",
                "thousands separator",
                "not supported",
                "\"1234,5\"",
            ],
        );

        let e = parse_err("U/NB,H1\n1,\"1,234.5\"\n2,0.5\n");
        let p = only(&e);
        has(p, &["\"1,234.5\"", "thousands separator", "\"1234.5\""]);

        let e = parse_err("U/NB\tH1\n1\t1,234,567\n2\t0,5\n");
        let p = only(&e);
        has(p, &["\"1,234,567\"", "thousands"]);
    }

    #[test]
    fn decimal_comma_in_comma_separated_file() {
        let e = parse_err("U/NB,H1\n1,\"0,5\"\n2,0.5\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows/0/1");
        has(
            p,
            &["\"0,5\" is not a number", "commas separate the columns"],
        );
    }

    #[test]
    fn mixed_decimal_separators() {
        let e = parse_err("U/NB;H1\n1;0,5\n2;0.5\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows/1/1");
        has(
            p,
            &["line 3", "\"0.5\"", "decimal point", "\"0,5\" on line 2"],
        );
    }

    #[test]
    fn spreadsheet_error_row_is_not_a_comment() {
        let e = parse_err("U/NB\tH1\n#N/A\t0.1\n1\t#DIV/0!\n2\t0.2\n");
        assert_eq!(e.problems.len(), 2, "{e}");
        assert_eq!(e.problems[0].path, "/rows/0/0");
        has(&e.problems[0], &["line 2", "\"#N/A\"", "spreadsheet error"]);
        assert_eq!(e.problems[1].path, "/rows/1/1");
        has(&e.problems[1], &["line 3", "\"#DIV/0!\""]);
    }

    #[test]
    fn problems_are_collected_and_capped() {
        let mut text = String::from("U/NB\tH1\n");
        for i in 1..=30 {
            text.push_str(&format!("{i}\tx{i}\n"));
        }
        let e = parse_err(&text);
        assert_eq!(e.problems.len(), MAX_PROBLEMS);
        assert_eq!(e.problems[0].path, "/rows/0/1");
        assert_eq!(e.problems[MAX_PROBLEMS - 2].path, "/rows/18/1");
        let last = e.problems.last().unwrap();
        assert_eq!(last.code, ErrorCode::InvalidTable);
        assert_eq!(last.path, "");
        has(last, &["30 problems", "first 19"]);

        // Exactly MAX_PROBLEMS: no summary.
        let mut text = String::from("U/NB\tH1\n");
        for i in 1..=MAX_PROBLEMS {
            text.push_str(&format!("{i}\tx\n"));
        }
        let e = parse_err(&text);
        assert_eq!(e.problems.len(), MAX_PROBLEMS);
        assert!(e.problems.iter().all(|p| p.path.starts_with("/rows/")));
    }

    #[test]
    fn different_problem_kinds_together() {
        let e = parse_err("U/NB\tH1*\tA2*\n1\t0.1\t0.2\n1\tabc\t0.3\n2\t0.1\n");
        let paths: Vec<&str> = e.problems.iter().map(|p| p.path.as_str()).collect();
        assert_eq!(paths, vec!["/rows/1/0", "/rows/1/1", "/rows/2"], "{e}");
        assert!(e
            .to_string()
            .starts_with("invalid_table at /rows/1/0: line 3"));
    }

    /// The rows obey the rules of every derivative table, those of the case
    /// format's JSON tables too: at most 1 000 rows.
    #[test]
    fn more_rows_than_a_case_accepts_are_too_large() {
        let table = |rows: usize| {
            let mut text = String::from("U/NB\tH1\n");
            for i in 1..=rows {
                text.push_str(&format!("{i}\t-0.5\n"));
            }
            text
        };
        let max = crate::derivatives::table_rules::MAX_ROWS;
        let ok = parse_table(&table(max), &TableTextOptions::default()).unwrap();
        assert_eq!(ok.reduced_velocity.len(), max);
        let e = parse_err(&table(max + 1));
        assert_eq!(e.problems.len(), 1, "{e}");
        assert_eq!(e.problems[0].code, ErrorCode::TooLarge);
        assert_eq!(e.problems[0].path, "/rows");
        has(&e.problems[0], &["1001 data rows", "at most 1000"]);
    }
}
