//! CSV exports of a result document (docs/results.md): the pre- and
//! postflutter curves ([`curves_csv`], `pkflutter --csv`) and the summary
//! per structure and mode ([`summary_csv`], `pkflutter --summary-csv`), the
//! flutter mode of every flutter point ([`mechanism_csv`], `pkflutter
//! --mechanism-csv`) and the sensitivities ([`sensitivity_csv`], `pkflutter
//! --sensitivity-csv`); and of a Monte Carlo run: its samples
//! ([`uncertainty_samples_csv`], `pkflutter --samples-csv`) and the histogram
//! of its summary ([`uncertainty_histogram_csv`], `pkflutter
//! --histogram-csv`).
//!
//! Each reads the *JSON* (the result document, the samples as
//! `uncertaintySamples` gives them, the `monte_carlo` summary), so that the
//! command-line program (which writes its own result through
//! [`crate::result::Analysis::to_csv`]) and the page (which holds the JSON)
//! share one function and get the same bytes. Numbers are written by Rust's
//! shortest round-trip formatting (`{}` of f64: `0.0000001`, never `1e-7`;
//! integral values without a decimal point), strings quoted as RFC 4180
//! requires.

mod csv;
mod curves;
mod document;
mod mechanism;
mod sensitivity;
mod summary;
mod uncertainty;

pub use csv::csv_field;
pub use curves::curves_csv;
pub use mechanism::mechanism_csv;
pub use sensitivity::sensitivity_csv;
pub use summary::summary_csv;
pub use uncertainty::{uncertainty_histogram_csv, uncertainty_samples_csv};

/// The CSV forms of a result the command-line program prints: each the
/// export of the result's own document, so that they are the page's bytes.
impl crate::result::Analysis {
    /// The curves as CSV ([`curves_csv`] of this document).
    pub fn to_csv(&self) -> String {
        curves_csv(&self.to_json()).expect("a result document is readable")
    }

    /// The summary per structure and mode as CSV ([`summary_csv`] of this
    /// document).
    pub fn to_summary_csv(&self) -> String {
        summary_csv(&self.to_json()).expect("a result document is readable")
    }

    /// The flutter mechanism of every flutter point as CSV
    /// ([`mechanism_csv`], `mechanismCsv`).
    pub fn to_mechanism_csv(&self) -> String {
        mechanism_csv(&self.to_json()).expect("a result document is readable")
    }
}
