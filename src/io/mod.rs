//! Reading inputs that are not case JSON: for now, flutter-derivative tables
//! pasted from a spreadsheet or loaded from a CSV/TSV file (see
//! [`table_text`] for the accepted format).

pub mod table_text;

pub use table_text::{canonical_name, parse_table, ParsedTable, TableTextOptions};
