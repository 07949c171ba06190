//! Reading inputs that are not case JSON, pasted from a spreadsheet or
//! loaded from a CSV/TSV file: flutter-derivative tables ([`table_text`],
//! which documents the accepted text) and mode shapes ([`shapes_text`]),
//! both through one tokenizer ([`grid`]).

pub mod decimal;
pub mod grid;
pub mod shapes_text;
pub mod table_names;
pub mod table_text;

pub use table_text::{
    canonical_name, table_from_text, Abscissa, ParsedTable, TableForm, TableTextOptions,
};
