//! Structured errors: every problem names the offending field by JSON pointer
//! (RFC 6901), the value found and what was expected.

use std::fmt;

/// Machine-readable error class, stable across releases (the JS API exposes it
/// as `error.code`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorCode {
    /// The input is not valid JSON text.
    InvalidJson,
    /// A field has the wrong type, is out of range or is inconsistent.
    InvalidInput,
    /// A required field is absent.
    MissingField,
    /// A field name that the case format does not define (often a typo).
    UnknownField,
    /// A referenced name (derivative set, node, mode) does not exist.
    UnknownReference,
    /// The run would be too large to finish in reasonable time.
    TooLarge,
    /// An iteration did not converge where no partial answer is possible.
    NoConvergence,
    /// Pasted table text that cannot be read.
    InvalidTable,
}

impl ErrorCode {
    /// The snake_case name used in JSON and in JS `error.code`.
    pub fn as_str(self) -> &'static str {
        match self {
            ErrorCode::InvalidJson => "invalid_json",
            ErrorCode::InvalidInput => "invalid_input",
            ErrorCode::MissingField => "missing_field",
            ErrorCode::UnknownField => "unknown_field",
            ErrorCode::UnknownReference => "unknown_reference",
            ErrorCode::TooLarge => "too_large",
            ErrorCode::NoConvergence => "no_convergence",
            ErrorCode::InvalidTable => "invalid_table",
        }
    }
}

/// One problem with the input or the computation.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub code: ErrorCode,
    /// JSON pointer to the offending field, e.g. `/derivatives/deck/table/A2/3`;
    /// empty for the whole document.
    pub path: String,
    /// A sentence a user can act on: the field, the value and what was expected.
    pub message: String,
}

impl Problem {
    pub fn new(code: ErrorCode, path: impl Into<String>, message: impl Into<String>) -> Self {
        Problem {
            code,
            path: path.into(),
            message: message.into(),
        }
    }

    /// The problem as a JSON object `{code, path, message}`.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "code": self.code.as_str(),
            "path": self.path,
            "message": self.message,
        })
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = if self.path.is_empty() {
            "/"
        } else {
            &self.path
        };
        write!(f, "{} at {}: {}", self.code.as_str(), path, self.message)
    }
}

/// A failed call: one or more problems, the first being the most relevant.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    pub problems: Vec<Problem>,
}

impl Error {
    pub fn one(code: ErrorCode, path: impl Into<String>, message: impl Into<String>) -> Self {
        Error {
            problems: vec![Problem::new(code, path, message)],
        }
    }

    /// The first (most relevant) problem.
    pub fn first(&self) -> &Problem {
        &self.problems[0]
    }
}

impl From<Problem> for Error {
    fn from(p: Problem) -> Self {
        Error { problems: vec![p] }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {}

/// The problems found so far while reading one input (a case, a derivative
/// table as JSON or as pasted text, mode shapes): every reader collects all
/// of them, so that one answer lists them together.
///
/// [`Problems::default`] keeps every problem. [`Problems::capped`] keeps the
/// first `limit` (a pasted text can hold thousands of bad cells) and counts
/// the rest: [`Problems::into_error`] then ends the list with a problem that
/// says how many there were in all.
#[derive(Debug)]
pub struct Problems {
    /// The problems kept, in the order found.
    pub list: Vec<Problem>,
    /// How many were pushed (kept or not).
    total: usize,
    limit: usize,
    /// Code and subject of the closing "N problems in all" entry.
    summary: (ErrorCode, &'static str),
}

impl Default for Problems {
    fn default() -> Self {
        Problems {
            list: Vec::new(),
            total: 0,
            limit: usize::MAX,
            summary: (ErrorCode::InvalidInput, "the input"),
        }
    }
}

impl Problems {
    /// A collector that lists at most `limit` (≥ 2) problems; the closing
    /// entry has `code` and names `subject` ("the table").
    pub fn capped(limit: usize, code: ErrorCode, subject: &'static str) -> Self {
        Problems {
            limit,
            summary: (code, subject),
            ..Problems::default()
        }
    }

    pub fn push(&mut self, code: ErrorCode, path: impl Into<String>, message: impl Into<String>) {
        self.total += 1;
        if self.list.len() < self.limit {
            self.list.push(Problem::new(code, path, message));
        }
    }

    pub fn is_empty(&self) -> bool {
        self.total == 0
    }

    /// How many problems were pushed, listed or not.
    pub fn total(&self) -> usize {
        self.total
    }

    /// The error listing the problems; past the limit, the first `limit − 1`
    /// and a last entry saying how many there were.
    pub fn into_error(mut self) -> Error {
        if self.total > self.list.len() {
            self.list.truncate(self.limit - 1);
            let shown = self.list.len();
            let (code, subject) = self.summary;
            self.list.push(Problem::new(
                code,
                "",
                format!(
                    "{} problems in {subject} in all; only the first {shown} are listed",
                    self.total
                ),
            ));
        }
        Error {
            problems: self.list,
        }
    }
}

/// Escape one JSON-pointer reference token (RFC 6901: `~` → `~0`, `/` → `~1`).
pub fn escape_token(token: &str) -> std::borrow::Cow<'_, str> {
    if token.contains(['~', '/']) {
        token.replace('~', "~0").replace('/', "~1").into()
    } else {
        token.into()
    }
}

/// `path` with the array index `i` appended: [`join`] for an index (digits
/// need no escaping) in one allocation, for the readers of long lists.
pub fn join_index(path: &str, i: usize) -> String {
    format!("{path}/{i}")
}

/// Append a reference token to a JSON pointer.
pub fn join(path: &str, token: impl fmt::Display) -> String {
    let token = token.to_string();
    let token = escape_token(&token);
    let mut out = String::with_capacity(path.len() + 1 + token.len());
    out.push_str(path);
    out.push('/');
    out.push_str(&token);
    out
}
