//! The tokenizer of every pasted-text reader (derivative tables,
//! [`super::table_text`]; mode shapes, [`super::shapes_text`]): lines,
//! comments, the delimiter, cells (CSV-style quoting), the decimal separator
//! and numbers, with the problem collector whose paths and messages name the
//! line. The rules are those of the [`super::table_text`] module
//! documentation (sections *Lines*, *Delimiter*, *Rows* and *Numbers*); what
//! the header means is the caller's.

use crate::error::{Error, ErrorCode, Problems};

/// Most problems listed in one [`Error`]; if there are more, the last entry
/// says how many there were in total.
pub const MAX_PROBLEMS: usize = 20;

/// Spreadsheet error values that may begin a data row (and must not be taken
/// for a `#` comment).
const SPREADSHEET_ERRORS: [&str; 10] = [
    "#N/A",
    "#DIV/0!",
    "#VALUE!",
    "#REF!",
    "#NAME?",
    "#NUM!",
    "#NULL!",
    "#SPILL!",
    "#CALC!",
    "#GETTING_DATA",
];

/// Text split into a header row and data rows.
pub struct Grid {
    /// Cells of the header row (trimmed, unquoted, trailing empty cells
    /// dropped).
    pub header: Vec<String>,
    /// 1-based line number of the header.
    pub header_line: usize,
    /// `'\t'`, `';'`, `','`, or `' '` for runs of spaces.
    pub delimiter: char,
    /// Data rows after the header (blank and comment lines skipped; empty
    /// cells beyond the header's columns dropped).
    pub rows: Vec<Row>,
    /// 1-based numbers of the comment lines skipped after the header.
    pub skipped_comments: Vec<usize>,
}

/// Split `text` into header and rows; `None` when it holds no line that is
/// neither blank nor a comment.
pub fn read(text: &str) -> Option<Grid> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines = split_lines(text);
    let header_index = lines.iter().position(|l| !is_blank(l) && !is_comment(l))?;
    let delimiter = detect_delimiter(lines[header_index]);
    let header = header_cells(lines[header_index], delimiter);
    let ncols = header.len();
    let mut rows = Vec::new();
    let mut skipped_comments = Vec::new();
    for (i, line) in lines.iter().enumerate().skip(header_index + 1) {
        if is_blank(line) {
            continue;
        }
        if is_comment(line) && !starts_with_spreadsheet_error(line) {
            skipped_comments.push(i + 1);
            continue;
        }
        let mut cells = split_cells(line, delimiter);
        while cells.len() > ncols && cells.last().is_some_and(|c| c.is_empty()) {
            cells.pop();
        }
        rows.push(Row { line: i + 1, cells });
    }
    Some(Grid {
        header,
        header_line: header_index + 1,
        delimiter,
        rows,
        skipped_comments,
    })
}

impl Grid {
    /// How the numbers are written: `forced` is the caller's decimal-comma
    /// choice (`None`: a cell such as `0,25` switches it on, unless commas
    /// separate the columns). A decimal comma requested with comma-separated
    /// columns is an error at `/header`.
    pub fn number_format(&self, forced: Option<bool>) -> Result<NumberFormat, Error> {
        if forced == Some(true) && self.delimiter == ',' {
            return Err(Error::one(
                ErrorCode::InvalidTable,
                "/header",
                format!(
                    "line {}: a decimal comma was requested, but commas separate the \
                     columns of the header; separate the columns with tabs or semicolons, or \
                     use decimal points",
                    self.header_line
                ),
            ));
        }
        let comma_example = if self.delimiter == ',' {
            None
        } else {
            self.rows.iter().find_map(|r| {
                r.cells
                    .iter()
                    .find(|c| c.contains(',') && !c.contains('.'))
                    .map(|c| (r.line, c.clone()))
            })
        };
        Ok(NumberFormat {
            decimal_comma: forced.unwrap_or(comma_example.is_some()),
            delimiter: self.delimiter,
            forced,
            comma_example,
        })
    }

    /// Things worth knowing that did not prevent reading: a detected decimal
    /// comma, comment lines skipped inside the table.
    pub fn warnings(&self, format: &NumberFormat) -> Vec<String> {
        let mut warnings = Vec::new();
        if format.forced.is_none() && format.decimal_comma {
            if let Some((line, cell)) = &format.comma_example {
                warnings.push(format!(
                    "numbers were read with a decimal comma, as cells such as \"{cell}\" \
                     (line {line}) use one"
                ));
            }
        }
        let skipped = &self.skipped_comments;
        if !skipped.is_empty() {
            let list = skipped
                .iter()
                .map(|l| l.to_string())
                .collect::<Vec<_>>()
                .join(", ");
            let (noun, verb, was) = if skipped.len() == 1 {
                ("line", "is a comment", "was")
            } else {
                ("lines", "are comments", "were")
            };
            warnings.push(format!(
                "{noun} {list} after the header {verb} and {was} skipped"
            ));
        }
        warnings
    }
}

/// One data row: its 1-based line number and its cells (trimmed, unquoted).
pub struct Row {
    pub line: usize,
    pub cells: Vec<String>,
}

/// A collector for the problems of one pasted text: `invalid_table`
/// problems, at most [`MAX_PROBLEMS`] listed.
pub fn problems() -> Problems {
    Problems::capped(MAX_PROBLEMS, ErrorCode::InvalidTable, "the table")
}

/// How numbers are written in this table.
pub struct NumberFormat {
    pub decimal_comma: bool,
    delimiter: char,
    /// The caller's choice, if any.
    forced: Option<bool>,
    /// A cell with a decimal comma and its line, if any.
    comma_example: Option<(usize, String)>,
}

impl NumberFormat {
    fn expected(&self) -> &'static str {
        if self.decimal_comma {
            "a number such as 0,25 or -1,5e-3"
        } else {
            "a number such as 0.25 or -1.5e-3"
        }
    }
}

/// Read one cell; on failure, a phrase naming the cell and what was expected.
pub fn parse_number(cell: &str, format: &NumberFormat) -> Result<f64, String> {
    let t = cell.trim();
    if t.is_empty() {
        return Err(format!("the cell is empty; expected {}", format.expected()));
    }
    if t.starts_with('#') {
        return Err(format!(
            "\"{t}\" is not a number but a spreadsheet error value; expected {}",
            format.expected()
        ));
    }
    let s: String = t
        .chars()
        .map(|ch| if ch == '\u{2212}' { '-' } else { ch })
        .collect();
    let commas = s.matches(',').count();
    let points = s.matches('.').count();
    if commas > 0 && points > 0 {
        let comma_last = s.rfind(',') > s.rfind('.');
        let fixed = if comma_last {
            t.replace('.', "")
        } else {
            t.replace(',', "")
        };
        return Err(format!(
            "\"{t}\" looks like a number with a thousands separator, which is not supported; \
             write it without one (\"{fixed}\")"
        ));
    }
    let normalized = if commas > 0 {
        if !format.decimal_comma {
            let why = if format.delimiter == ',' {
                "a decimal comma cannot be used when commas separate the columns; use a \
                 decimal point, or separate the columns with tabs or semicolons"
            } else {
                "reading decimal commas is switched off; use a decimal point"
            };
            return Err(format!("\"{t}\" is not a number ({why})"));
        }
        if commas > 1 {
            return Err(format!(
                "\"{t}\" is not a number (more than one comma; thousands separators are not \
                 supported); expected {}",
                format.expected()
            ));
        }
        s.replace(',', ".")
    } else if points > 0 && format.decimal_comma {
        let why = match (&format.forced, &format.comma_example) {
            (None, Some((line, example))) => {
                format!("other cells use a decimal comma (\"{example}\" on line {line})")
            }
            _ => "a decimal comma was requested".to_string(),
        };
        return Err(format!(
            "\"{t}\" has a decimal point but {why}; use one decimal separator throughout the \
             table (thousands separators are not supported)"
        ));
    } else {
        s
    };
    match super::decimal::parse_f64(&normalized) {
        Some(v) if v.is_finite() => Ok(v),
        Some(_) => Err(format!(
            "\"{t}\" is not a finite number; expected {}",
            format.expected()
        )),
        None => Err(format!(
            "\"{t}\" is not a number (expected {})",
            format.expected()
        )),
    }
}

/// Split on `\n`, `\r\n` or a lone `\r`.
fn split_lines(text: &str) -> Vec<&str> {
    let bytes = text.as_bytes();
    let mut lines = Vec::new();
    let mut start = 0;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => {
                lines.push(&text[start..i]);
                i += 1;
                start = i;
            }
            b'\r' => {
                lines.push(&text[start..i]);
                i += 1;
                if bytes.get(i) == Some(&b'\n') {
                    i += 1;
                }
                start = i;
            }
            _ => i += 1,
        }
    }
    if start < bytes.len() {
        lines.push(&text[start..]);
    }
    lines
}

/// Empty, spaces only, or delimiters only (an empty spreadsheet row).
fn is_blank(line: &str) -> bool {
    line.chars()
        .all(|c| c.is_whitespace() || c == ',' || c == ';')
}

fn is_comment(line: &str) -> bool {
    let t = line.trim_start();
    t.starts_with('#') || t.starts_with("//") || t.starts_with('%')
}

fn starts_with_spreadsheet_error(line: &str) -> bool {
    let t = line.trim_start().to_ascii_uppercase();
    SPREADSHEET_ERRORS.iter().any(|e| t.starts_with(e))
}

/// Tab if the header has a tab, else semicolon, else comma, else `' '`
/// (runs of spaces).
fn detect_delimiter(header: &str) -> char {
    ['\t', ';', ',']
        .into_iter()
        .find(|d| header.contains(*d))
        .unwrap_or(' ')
}

/// Header cells without trailing empty ones.
fn header_cells(line: &str, delimiter: char) -> Vec<String> {
    let mut cells = split_cells(line, delimiter);
    while cells.len() > 1 && cells.last().is_some_and(|c| c.is_empty()) {
        cells.pop();
    }
    cells
}

/// Cells of one line, trimmed; with a character delimiter, a cell may be
/// quoted CSV-style (`"…"`, `""` for a quote inside).
fn split_cells(line: &str, delimiter: char) -> Vec<String> {
    if delimiter == ' ' {
        return line
            .split_whitespace()
            .map(|c| {
                c.strip_prefix('"')
                    .and_then(|c| c.strip_suffix('"'))
                    .unwrap_or(c)
                    .to_string()
            })
            .collect();
    }
    let mut cells = Vec::new();
    let mut current = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(ch) = chars.next() {
        if quoted {
            if ch == '"' {
                if chars.peek() == Some(&'"') {
                    current.push('"');
                    chars.next();
                } else {
                    quoted = false;
                }
            } else {
                current.push(ch);
            }
        } else if ch == '"' && current.trim().is_empty() {
            current.clear();
            quoted = true;
        } else if ch == delimiter {
            cells.push(current.trim().to_string());
            current.clear();
        } else {
            current.push(ch);
        }
    }
    cells.push(current.trim().to_string());
    cells
}
