//! Flutter-derivative tables as text: pasted from a spreadsheet (Excel,
//! LibreOffice, Google Sheets copy tab-separated text) or read from a CSV/TSV
//! file.
//!
//! [`table_from_text`] turns such text into a [`ParsedTable`], whose
//! [`ParsedTable::to_json`] is the table object of the case format,
//! `{"reduced_velocity": [...], "H1": [...], "A2": [...], ...}` (or with
//! `reduced_velocity_omega` or `reduced_frequency` for the abscissa). The
//! text says nothing of the convention (form, heave, sway and twist
//! directions): the case's `derivative_convention` does, and the reader only
//! needs the form for the names of the columns ([`TableTextOptions::form`]).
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
//!   columns, in any order. Names are case-insensitive and trimmed (names in
//!   [`super::table_names`]):
//!   - the abscissa (required, exactly one column): the reduced velocity
//!     U/(NB), N in Hz (`U/NB`, `U/(NB)`, `U/(N B)`, `U/(fB)`, `Ur`, `Vr`,
//!     `reduced velocity`, ...; key `reduced_velocity`), the reduced
//!     velocity U/(ωB) = 1/K, ω in rad/s (`U/(ωB)`, `U/(wB)`, `1/K`; key
//!     `reduced_velocity_omega`) or the reduced frequency K = Bω/U (`K`,
//!     `reduced frequency`; key `reduced_frequency`), B the full deck width.
//!     A lower-case `k` or `1/k` is refused (it is as often ωb/U with b =
//!     B/2);
//!   - derivatives (at least one; each at most once): H1..H6, P1..P6,
//!     A1..A6 in the Scanlan forms, h1..h6, p1..p6, a1..a6 in the polimi
//!     form, written `A2`, `A2*`, `a2*`, `A_2`, `A_2*`, `A2star`, `A2^*` or
//!     `A*2`.
//!
//!   Any other name, an empty name between named columns, two columns
//!   meaning the same quantity (`H1` and `H1*`) or two abscissas (`U/NB` and
//!   `K`) is an error.
//! * **Delimiter**, decided from the header row: tab if it contains a tab,
//!   else semicolon if it contains one, else comma if it contains one, else
//!   runs of spaces. With runs of spaces, the two-word names `reduced
//!   velocity` and `U/(N B)` are still recognised. With tab, semicolon or
//!   comma, a cell may be wrapped in double quotes (CSV style, `""` inside
//!   for a quote) and spaces around cells are ignored.
//! * **Rows.** Every data row holds one number per header column. Empty
//!   cells at the end of a row beyond the header's columns (trailing
//!   delimiters) are ignored; an empty cell within the columns, or a row with
//!   fewer or more cells, is an error. At least two data rows are needed, at
//!   most 1 000. The abscissa must be positive and strictly rising or
//!   strictly falling down the table (the first two rows say which; no
//!   duplicates): the rows are kept in the order given, the case reader
//!   orders them. These are the rules of every derivative table, JSON or
//!   text ([`crate::derivatives::table_rules`]).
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
//! rows; c counts all header columns, the abscissa column included),
//! `/rows` for the row count and the empty path for the whole text. Messages
//! name the line, the column header, the cell text and what was expected,
//! e.g. `line 5, column "A2*": "0.1x" is not a number (...)`. Problems are
//! collected rather than stopping at the first; at most [`MAX_PROBLEMS`] are
//! listed (the last then says how many there were). Header problems are
//! reported without reading the rows.

use serde_json::{Map, Value};

use super::grid::{self, parse_number};
pub use super::table_names::{canonical_name, Abscissa, TableForm};
use super::table_names::{column, is_ambiguous_k, Column};
use crate::derivatives::table_rules::{self, Direction, RowCount, Step};
use crate::error::Problems;
use crate::error::{join, Error, ErrorCode};

pub use super::grid::MAX_PROBLEMS;

/// Accepted column names, for messages.
fn accepted(form: TableForm) -> String {
    format!(
        "exactly one abscissa: U/NB, U/(NB), U/(fB), Ur, Vr or reduced velocity for U/(NB) \
         (N in Hz); U/(ωB), U/(wB) or 1/K for U/(ωB) (ω in rad/s); K or reduced frequency \
         for K = Bω/U (B the full deck width); and the derivatives {}, also written with \
         a star (H1*), H_1, H*1 or H1star; names are case-insensitive",
        form.derivative_names()
    )
}

/// How to read the text.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct TableTextOptions {
    /// `Some(true)`: numbers use a decimal comma (`0,25`); `Some(false)`: a
    /// decimal point; `None`: detect from the cells (decimal comma only when
    /// columns are not comma-separated).
    pub decimal_comma: Option<bool>,
    /// The form the derivatives are in: it names the columns (`H1` in the
    /// Scanlan forms, `h1` in the polimi form).
    pub form: TableForm,
}

/// A table read from text.
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedTable {
    /// Which of the three reduced quantities the rows are tabulated at.
    pub abscissa: Abscissa,
    /// Its values, positive and strictly rising or strictly falling, in the
    /// order of the text; two or more.
    pub abscissa_values: Vec<f64>,
    /// Derivative columns by canonical name (`"H1"`, `"A2"`, ..., or
    /// `"h1"`, `"a2"`, ... in the polimi form) in the order of the header,
    /// each as long as `abscissa_values`.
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
    /// The table object of the case format, e.g.
    /// `{"reduced_frequency": [...], "H1": [...], ...}`.
    pub fn to_json(&self) -> Value {
        let mut map = Map::new();
        map.insert(
            self.abscissa.key().to_string(),
            Value::from(self.abscissa_values.clone()),
        );
        for (name, values) in &self.columns {
            map.insert(name.clone(), Value::from(values.clone()));
        }
        Value::Object(map)
    }
}

/// Read a flutter-derivative table from spreadsheet or CSV/TSV text (format
/// in the module documentation).
pub fn table_from_text(text: &str, options: &TableTextOptions) -> Result<ParsedTable, Error> {
    let Some(grid) = grid::read(text) else {
        return Err(Error::one(
            ErrorCode::InvalidTable,
            "",
            "no table found: the text is empty or holds only blank and comment lines; \
             expected a header row naming the columns (e.g. U/NB, H1*, A2*) followed by \
             at least two rows of numbers",
        ));
    };
    let form = options.form;
    let header_line = grid.header_line;
    let delimiter = grid.delimiter;
    let format = grid.number_format(options.decimal_comma)?;
    let header = join_two_word_names(&grid.header, delimiter, form);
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
    let (names, abscissa, x_col) = read_header(&header, header_line, form, &mut problems);
    if !problems.is_empty() {
        return Err(problems.into_error());
    }
    let ncols = header.len();
    let rows = &grid.rows;
    let warnings = grid.warnings(&format);
    let decimal_comma = format.decimal_comma;
    let quantity = abscissa.quantity();

    // Cells: every one read first, then the abscissa checked; problems are
    // listed row by row, cell by cell.
    let parsed: Vec<Option<Vec<Result<f64, String>>>> = rows
        .iter()
        .map(|row| {
            (row.cells.len() == ncols)
                .then(|| row.cells.iter().map(|c| parse_number(c, &format)).collect())
        })
        .collect();
    // the abscissa values read, with their row
    let (x_rows, x_values): (Vec<usize>, Vec<f64>) = parsed
        .iter()
        .enumerate()
        .filter_map(|(r, cells)| match cells.as_ref()?[x_col] {
            Ok(v) => Some((r, v)),
            Err(_) => None,
        })
        .unzip();
    // the rules of every table with an abscissa (the case format's too)
    let mut x_fault: Vec<Option<Step>> = vec![None; rows.len()];
    for (i, fault) in table_rules::abscissa_faults(&x_values).1 {
        x_fault[x_rows[i]] = Some(fault);
    }
    // the line and text of the abscissa value number i (of those read)
    let at_value = |i: usize| {
        let row = &rows[x_rows[i]];
        (row.line, row.cells[x_col].as_str())
    };
    let mut values: Vec<Vec<f64>> = vec![Vec::with_capacity(rows.len()); ncols];
    let mut read: usize = 0; // abscissa values read so far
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
            if c != x_col {
                continue;
            }
            read += 1;
            let Some(fault) = x_fault[r] else {
                continue;
            };
            let (pline, ptext) = at_value(read.saturating_sub(2));
            let message = match fault {
                Step::NotPositive => {
                    format!("{at}: {quantity} \"{cell}\" must be positive")
                }
                Step::Repeats => format!(
                    "{at}: {quantity} \"{cell}\" repeats the value \"{ptext}\" of line \
                     {pline}; the column must rise or fall strictly from row to row (no \
                     duplicates)"
                ),
                Step::Turns(direction) => {
                    // the direction is that of the first two rows
                    let rising = direction == Direction::Rising;
                    let (l0, t0) = at_value(0);
                    let (l1, t1) = at_value(1);
                    format!(
                        "{at}: {quantity} \"{cell}\" is {} \"{ptext}\" on line {pline}, but \
                         the column {} from \"{t0}\" (line {l0}) to \"{t1}\" (line {l1}); it \
                         must rise strictly throughout or fall strictly throughout (sort the \
                         table)",
                        if rising { "less than" } else { "greater than" },
                        if rising { "rises" } else { "falls" },
                    )
                }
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

    let mut abscissa_values = Vec::new();
    let mut columns = Vec::new();
    for (c, (name, column)) in names.into_iter().zip(values).enumerate() {
        if c == x_col {
            abscissa_values = column;
        } else {
            columns.push((name, column));
        }
    }
    Ok(ParsedTable {
        abscissa,
        abscissa_values,
        columns,
        delimiter,
        decimal_comma,
        warnings,
    })
}

/// Canonical names of the header cells (the abscissa's key for its column),
/// the abscissa and its column; problems for unknown, empty and duplicate
/// names, for a second abscissa and for a missing abscissa or derivative
/// column. (Where there are problems, the abscissa and column returned mean
/// nothing.)
fn read_header(
    header: &[String],
    header_line: usize,
    form: TableForm,
    problems: &mut Problems,
) -> (Vec<String>, Abscissa, usize) {
    let mut names: Vec<String> = Vec::with_capacity(header.len());
    let mut abscissa: Option<(Abscissa, usize)> = None;
    for (c, h) in header.iter().enumerate() {
        let path = join("/header", c);
        let number = c + 1;
        let refuse = |problems: &mut Problems, message: String| {
            problems.push(ErrorCode::InvalidTable, path.clone(), message);
            String::new()
        };
        let name = if h.is_empty() {
            refuse(
                problems,
                format!(
                    "line {header_line}, column {number}: the header cell is empty; every \
                     column needs a name ({})",
                    accepted(form)
                ),
            )
        } else if is_ambiguous_k(h) {
            refuse(
                problems,
                format!(
                    "line {header_line}, column {number} \"{h}\": a lower-case k is often \
                     ωb/U with the half width b = B/2; write K for K = Bω/U (B the full deck \
                     width), 1/K or U/(ωB) for its inverse, or convert the column"
                ),
            )
        } else if let Some(col) = column(h, form) {
            let name = match &col {
                Column::Abscissa(a) => a.key().to_string(),
                Column::Derivative(d) => d.clone(),
            };
            if let Some(first) = names.iter().position(|n| *n == name) {
                let what = match col {
                    Column::Abscissa(a) => format!("the {}", a.quantity()),
                    Column::Derivative(_) => name.clone(),
                };
                refuse(
                    problems,
                    format!(
                        "line {header_line}, column {number} \"{h}\" repeats column {} \"{}\" \
                         (both are {what}); each column may appear only once",
                        first + 1,
                        header[first]
                    ),
                )
            } else if let (Column::Abscissa(a), Some((b, first))) = (&col, abscissa) {
                refuse(
                    problems,
                    format!(
                        "line {header_line}, column {number} \"{h}\" ({}) is a second abscissa \
                         besides column {} \"{}\" ({}); a table has exactly one of U/(NB), \
                         U/(ωB) and K",
                        a.quantity(),
                        first + 1,
                        header[first],
                        b.quantity()
                    ),
                )
            } else {
                if let Column::Abscissa(a) = col {
                    abscissa = Some((a, c));
                }
                name
            }
        } else {
            refuse(
                problems,
                format!(
                    "line {header_line}, column {number} \"{h}\" is not a known column name; \
                     accepted: {}",
                    accepted(form)
                ),
            )
        };
        names.push(name);
    }
    let header_ok = problems.is_empty();
    if abscissa.is_none() && header_ok {
        problems.push(
            ErrorCode::InvalidTable,
            "/header".to_string(),
            format!(
                "line {header_line}: the header has no abscissa column; name one U/NB (or \
                 U/(fB)) for U/(NB), U/(ωB) or 1/K for U/(ωB), or K for K = Bω/U"
            ),
        );
    }
    let x_col = abscissa.map_or(0, |(_, c)| c);
    if header_ok
        && !names
            .iter()
            .enumerate()
            .any(|(c, n)| !n.is_empty() && c != x_col)
    {
        problems.push(
            ErrorCode::InvalidTable,
            "/header".to_string(),
            format!(
                "line {header_line}: the header has no derivative column; add at least one of \
                 {}",
                form.derivative_names()
            ),
        );
    }
    let a = abscissa.map_or(Abscissa::ReducedVelocity, |(a, _)| a);
    (names, a, x_col)
}

/// With space delimiters, the two-word names (`reduced velocity`,
/// `U/(N B)`, `reduced frequency`) split by the tokenizer joined again.
fn join_two_word_names(cells: &[String], delimiter: char, form: TableForm) -> Vec<String> {
    if delimiter != ' ' {
        return cells.to_vec();
    }
    let mut joined = Vec::with_capacity(cells.len());
    let mut i = 0;
    while i < cells.len() {
        if column(&cells[i], form).is_none() && i + 1 < cells.len() {
            let two = format!("{} {}", cells[i], cells[i + 1]);
            if column(&two, form).is_some() {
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
        table_from_text(text, &TableTextOptions::default())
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
        assert_eq!(t.abscissa_values, vec![2.0, 4.0, 6.0]);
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
        assert_eq!(t.abscissa_values, vec![1.5, 3.0]);
        assert_eq!(names(&t), vec!["H1", "H4", "A1", "A2", "A3", "P1"]);
        assert_eq!(column(&t, "P1"), &[0.0, 0.1]);
    }

    #[test]
    fn csv_with_quotes_and_spaces() {
        let text = "\"U/(N B)\", \"H1*\" , \"A2*\"\n\"1.0\", -0.1 , \"0.2\"\n2.0,-0.3,0.4\n";
        let t = parse(text).unwrap();
        assert_eq!(t.abscissa_values, vec![1.0, 2.0]);
        assert_eq!(column(&t, "H1"), &[-0.1, -0.3]);
        assert_eq!(column(&t, "A2"), &[0.2, 0.4]);
    }

    #[test]
    fn semicolon_with_decimal_comma() {
        let text = "U/(NB);H1*;A2*\n2,5;\u{2212}0,1;0,05\n5;-1,25;1,5E-2\n";
        let t = parse(text).unwrap();
        assert_eq!(t.delimiter, ';');
        assert!(t.decimal_comma);
        assert_eq!(t.abscissa_values, vec![2.5, 5.0]);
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
        assert_eq!(t.abscissa_values, vec![1.5, 2.5]);
        assert!(t.warnings.is_empty());
    }

    #[test]
    fn whitespace_delimited_with_two_word_names() {
        let text = "  reduced velocity   H1*   A2*\n  1.0   -0.1   0.01\n  2.0   -0.4   0.02\n";
        let t = parse(text).unwrap();
        assert_eq!(t.delimiter, ' ');
        assert_eq!(names(&t), vec!["H1", "A2"]);
        assert_eq!(t.abscissa_values, vec![1.0, 2.0]);

        let t = parse("U/(N B) H1\n1 0,5\n2 0,6\n").unwrap();
        assert_eq!(t.delimiter, ' ');
        assert!(t.decimal_comma);
        assert_eq!(column(&t, "H1"), &[0.5, 0.6]);
    }

    #[test]
    fn comments_and_blank_lines() {
        let text = "# deck section A\n// measured 2024\n% matlab style\n\n   \nU/NB\tH1*\n\n1\t0.1\n# 1.5\t0.15  (suspect point)\n\n2\t0.2\n  // note\n3\t0.3\n\n";
        let t = parse(text).unwrap();
        assert_eq!(t.abscissa_values, vec![1.0, 2.0, 3.0]);
        assert_eq!(column(&t, "H1"), &[0.1, 0.2, 0.3]);
        assert_eq!(t.warnings.len(), 1, "{:?}", t.warnings);
        assert!(t.warnings[0].contains("lines 9, 12"), "{:?}", t.warnings);
    }

    #[test]
    fn old_mac_line_endings() {
        let t = parse("U/NB,H1\r1,0.1\r2,0.2\r").unwrap();
        assert_eq!(t.abscissa_values, vec![1.0, 2.0]);
    }

    #[test]
    fn reduced_velocity_column_anywhere() {
        let t = parse("A2*\tH1*\tVr\n0.1\t1\t2\n0.2\t2\t4\n").unwrap();
        assert_eq!(names(&t), vec!["A2", "H1"]);
        assert_eq!(t.abscissa_values, vec![2.0, 4.0]);
        assert_eq!(column(&t, "A2"), &[0.1, 0.2]);
        assert_eq!(column(&t, "H1"), &[1.0, 2.0]);
    }

    #[test]
    fn number_forms() {
        let text = "U/NB\tH1\tH2\tH3\tH4\n+1\t1e-3\t1E+2\t\u{2212}0.5\t-.5\n2.\t+2.5e1\t-1e\u{2212}2\t0\t-0\n";
        let t = parse(text).unwrap();
        assert_eq!(t.abscissa_values, vec![1.0, 2.0]);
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
            ..TableTextOptions::default()
        };
        let point = TableTextOptions {
            decimal_comma: Some(false),
            ..TableTextOptions::default()
        };
        // Forced on, no commas in the cells.
        let t = table_from_text("U/NB\tH1\n1\t2\n2\t3\n", &comma).unwrap();
        assert!(t.decimal_comma);
        assert!(t.warnings.is_empty());
        // Forced on: decimal point is an error.
        let e = table_from_text("U/NB\tH1\n1\t2.5\n2\t3\n", &comma).unwrap_err();
        let p = only(&e);
        assert_eq!(p.path, "/rows/0/1");
        has(
            p,
            &["line 2", "\"H1\"", "\"2.5\"", "decimal point", "requested"],
        );
        // Forced on with comma-separated columns.
        let e = table_from_text("U/NB,H1\n1,2\n2,3\n", &comma).unwrap_err();
        let p = only(&e);
        assert_eq!(p.path, "/header");
        has(p, &["line 1", "decimal comma", "tabs or semicolons"]);
        // Forced off: a decimal comma is an error.
        let e = table_from_text("U/NB\tH1\n1\t0,5\n2\t3\n", &point).unwrap_err();
        let p = only(&e);
        assert_eq!(p.path, "/rows/0/1");
        has(p, &["line 2", "\"0,5\"", "is not a number", "switched off"]);
        // Forced off with decimal points: fine.
        let t = table_from_text("U/NB;H1\n1;0.5\n2;3\n", &point).unwrap();
        assert!(!t.decimal_comma);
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
        has(p, &["\"Vr\"", "\"Ur\"", "reduced velocity U/(NB)"]);
    }

    #[test]
    fn missing_abscissa() {
        let e = parse_err("H1\tA2\n1\t2\n2\t3\n");
        let p = only(&e);
        assert_eq!(p.path, "/header");
        has(
            p,
            &["line 1", "no abscissa column", "U/NB", "U/(ωB)", "K = Bω/U"],
        );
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
        // 0, then -1 (not positive), then 1: the first two rows fall (the
        // rules of every table, table_rules::abscissa_faults), so 1 turns
        assert_eq!(e.problems.len(), 3, "{e}");
        has(
            &e.problems[2],
            &["line 4", "\"1\" is greater than \"-1\"", "falls"],
        );
        assert_eq!(e.problems[0].path, "/rows/0/0");
        has(
            &e.problems[0],
            &["line 2, column \"U/NB\"", "\"0\"", "positive"],
        );
        assert_eq!(e.problems[1].path, "/rows/1/0");
        has(&e.problems[1], &["line 3", "\"-1\"", "positive"]);
    }

    #[test]
    fn abscissa_rising_then_falling() {
        let e = parse_err("H1;U/NB\n0.1;1\n0.2;3\n0.3;2\n0.4;4\n");
        let p = only(&e);
        assert_eq!(p.path, "/rows/2/1");
        has(
            p,
            &[
                "line 4, column \"U/NB\"",
                "reduced velocity U/(NB) \"2\"",
                "less than \"3\" on line 3",
                "rises from \"1\" (line 2) to \"3\" (line 3)",
                "rise strictly throughout or fall strictly throughout",
            ],
        );
    }

    #[test]
    fn abscissa_falling_then_rising() {
        // a K column falls; a row that rises again is named with its line,
        // after a skipped duplicate
        let e = parse_err("K\tH1*\n1.2\t0.1\n0.8\t0.2\n0.8\t0.25\n\n0.9\t0.3\n0.4\t0.4\n");
        assert_eq!(e.problems.len(), 2, "{e}");
        assert_eq!(e.problems[0].path, "/rows/2/0");
        has(
            &e.problems[0],
            &[
                "line 4, column \"K\"",
                "reduced frequency K = Bω/U \"0.8\"",
                "repeats",
                "line 3",
            ],
        );
        assert_eq!(e.problems[1].path, "/rows/3/0");
        has(
            &e.problems[1],
            &[
                "line 6, column \"K\"",
                "\"0.9\" is greater than \"0.8\" on line 4",
                "falls from \"1.2\" (line 2) to \"0.8\" (line 3)",
            ],
        );
    }

    #[test]
    fn falling_rows_are_kept_as_given() {
        let t = parse("1/K\tA2*\tH1*\n12\t-0.5\t-3\n8\t-0.3\t-2\n4\t-0.1\t-1\n").unwrap();
        assert_eq!(t.abscissa, Abscissa::ReducedVelocityOmega);
        assert_eq!(t.abscissa_values, vec![12.0, 8.0, 4.0]);
        assert_eq!(column(&t, "A2"), &[-0.5, -0.3, -0.1]);
        assert_eq!(
            t.to_json(),
            serde_json::json!({
                "reduced_velocity_omega": [12.0, 8.0, 4.0],
                "A2": [-0.5, -0.3, -0.1],
                "H1": [-3.0, -2.0, -1.0],
            })
        );
    }

    #[test]
    fn every_abscissa_header_gives_its_key() {
        for (h, a) in [
            ("U/NB", Abscissa::ReducedVelocity),
            ("U/(NB)", Abscissa::ReducedVelocity),
            ("U/(fB)", Abscissa::ReducedVelocity),
            ("U/(ωB)", Abscissa::ReducedVelocityOmega),
            ("U/(wB)", Abscissa::ReducedVelocityOmega),
            ("1/K", Abscissa::ReducedVelocityOmega),
            ("K", Abscissa::ReducedFrequency),
        ] {
            let t = parse(&format!("{h};H1*\n0,5;-0,1\n0,25;-0,2\n")).unwrap();
            assert_eq!(t.abscissa, a, "{h}");
            assert_eq!(t.abscissa_values, vec![0.5, 0.25], "{h}");
            let j = t.to_json();
            assert_eq!(j[a.key()], serde_json::json!([0.5, 0.25]), "{h}");
            assert_eq!(j.as_object().unwrap().len(), 2, "{h}");
        }
        // with runs of spaces, the two-word names
        let t = parse("reduced frequency  H1\n0.2  -1\n0.1  -2\n").unwrap();
        assert_eq!(t.abscissa, Abscissa::ReducedFrequency);
        let t = parse("U/(ω B)  H1\n2  -1\n4  -2\n").unwrap();
        assert_eq!(t.abscissa, Abscissa::ReducedVelocityOmega);
        let t = parse("U/(f B)  H1\n2  -1\n4  -2\n").unwrap();
        assert_eq!(t.abscissa, Abscissa::ReducedVelocity);
    }

    #[test]
    fn two_abscissas() {
        let e = parse_err("U/NB\tH1\tK\n1\t2\t3\n2\t3\t4\n");
        let p = only(&e);
        assert_eq!(p.path, "/header/2");
        has(
            p,
            &[
                "line 1, column 3 \"K\"",
                "reduced frequency K = Bω/U",
                "second abscissa",
                "column 1 \"U/NB\"",
                "exactly one",
            ],
        );
        // the same abscissa twice is a repeat
        let e = parse_err("K\tH1\treduced_frequency\n1\t2\t3\n2\t3\t4\n");
        let p = only(&e);
        assert_eq!(p.path, "/header/2");
        has(p, &["repeats column 1 \"K\"", "only once"]);
    }

    #[test]
    fn lower_case_k_is_refused_with_the_reason() {
        for h in ["k", "1/k"] {
            let e = parse_err(&format!("H1*\t{h}\n1\t2\n2\t3\n"));
            let p = only(&e);
            assert_eq!(p.path, "/header/1");
            has(
                p,
                &[
                    "column 2",
                    &format!("\"{h}\""),
                    "b = B/2",
                    "write K",
                    "full deck width",
                ],
            );
        }
    }

    #[test]
    fn polimi_form_names_the_columns_in_lower_case() {
        let polimi = TableTextOptions {
            form: TableForm::Polimi,
            ..TableTextOptions::default()
        };
        let text = "K\th1*\tH4\ta_2\tP1*\n0.1\t1\t2\t3\t4\n0.5\t5\t6\t7\t8\n";
        let t = table_from_text(text, &polimi).unwrap();
        assert_eq!(names(&t), vec!["h1", "h4", "a2", "p1"]);
        assert_eq!(
            t.to_json(),
            serde_json::json!({
                "reduced_frequency": [0.1, 0.5],
                "h1": [1.0, 5.0],
                "h4": [2.0, 6.0],
                "a2": [3.0, 7.0],
                "p1": [4.0, 8.0],
            })
        );
        // the Scanlan forms name the same columns in upper case
        for form in [TableForm::Scanlan, TableForm::Namini1992] {
            let o = TableTextOptions {
                form,
                ..TableTextOptions::default()
            };
            let t = table_from_text(text, &o).unwrap();
            assert_eq!(names(&t), vec!["H1", "H4", "A2", "P1"]);
        }
        // a duplicate in the polimi form, and the polimi names in messages
        let e = table_from_text("K\th1\tH1*\n1\t2\t3\n2\t3\t4\n", &polimi).unwrap_err();
        let p = only(&e);
        has(p, &["(both are h1)"]);
        let e = table_from_text("K\th7\n1\t2\n2\t3\n", &polimi).unwrap_err();
        has(only(&e), &["\"h7\"", "h1..h6, p1..p6, a1..a6"]);
        let e = table_from_text("K\n1\n2\n", &polimi).unwrap_err();
        has(only(&e), &["no derivative column", "h1..h6"]);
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
        let ok = table_from_text(&table(max), &TableTextOptions::default()).unwrap();
        assert_eq!(ok.abscissa_values.len(), max);
        let e = parse_err(&table(max + 1));
        assert_eq!(e.problems.len(), 1, "{e}");
        assert_eq!(e.problems[0].code, ErrorCode::TooLarge);
        assert_eq!(e.problems[0].path, "/rows");
        has(&e.problems[0], &["1001 data rows", "at most 1000"]);
    }
}
