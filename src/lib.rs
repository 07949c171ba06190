//! # pkflutter
//!
//! Flutter velocity of cable-suspended bridges by the pK-F method of Namini,
//! Albrecht & Bosch (1992), "Finite element-based flutter analysis of
//! cable-suspended bridges", J. Struct. Eng. 118(6), 1509-1526, with
//! Scanlan's single-mode criterion beside it.
//!
//! The crate is plain Rust: [`analysis::analyze`] takes a case (JSON, see
//! `docs/case-format.md`) and returns the result JSON. The WebAssembly
//! binding lives in one module, `wasm`, compiled only for `wasm32`.
//!
//! **One route to an analysis: [`analysis`].** [`analysis::analyze`] (JSON
//! in, result JSON out), [`analysis::analyze_case`] (a parsed case in, the
//! typed [`result::Analysis`] out) and their `_on` forms with a thread count
//! are the only implementation. [`analyze`] and [`analyze_case`] here, and
//! [`api::analyze`], are re-exports of the same functions, kept because
//! callers use those names; [`api::text::analyze`] is [`analysis::analyze`]
//! on JSON text (the form the WebAssembly binding calls). The same holds for
//! the sensitivities: [`analysis::sensitivity`] is the implementation,
//! [`api::sensitivity`] its re-export.
//!
//! Layout, from the bottom up: each module imports only modules before it
//! (`tests/module_cycles.rs` fails on any loop). [`derivatives`] (tables,
//! Theodorsen, quasi-steady, conventions) → [`aero`] (eqs. 1-9) →
//! [`structure`] (the structure model and its physics → generalized system)
//! → [`solver`] (pK-F, eigen, oracle) and [`criterion`] (Scanlan, Selberg) →
//! [`case`] (reading and validating input into the model) → [`mechanism`]
//! (why a flutter point flutters) → [`sensitivity`] and [`uncertainty`]
//! (differentiating and sampling the flutter point) → [`result`] (the
//! document's types) → [`analysis`] (solve, findings, warnings, assemble) →
//! [`export`] (CSV) and [`api`] (the JSON-level API; [`api::text`] its
//! JSON-text form that the WebAssembly binding calls). [`io`] reads pasted
//! text (derivative tables, mode shapes); [`import`] turns nodal mode shapes
//! exported by FE programs into a modal structure (docs/import-modes.md). Leaves under everything:
//! [`lanes`] (two f64 lanes, SSE2/simd128, for the determinant's hot loops),
//! [`sort`] (one stable sort for every list, for the .wasm's size) and
//! [`finite_value`] (a typed result as JSON, refusing a non-finite number
//! with its JSON pointer, over [`error`]).

pub mod aero;
pub mod analysis;
pub mod api;
pub mod case;
pub mod criterion;
pub mod derivatives;
pub mod error;
pub mod export;
pub mod finite_value;
pub mod import;
pub mod io;
pub mod lanes;
pub mod mechanism;
pub mod result;
pub mod sensitivity;
pub mod solver;
pub mod sort;
pub mod structure;
pub mod uncertainty;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use analysis::{analyze, analyze_case};
pub use error::{Error, ErrorCode, Problem};
