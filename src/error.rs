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

/// Escape one JSON-pointer reference token (RFC 6901: `~` → `~0`, `/` → `~1`).
pub fn escape_token(token: &str) -> std::borrow::Cow<'_, str> {
    if token.contains(['~', '/']) {
        token.replace('~', "~0").replace('/', "~1").into()
    } else {
        token.into()
    }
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
