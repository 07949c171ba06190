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
//! Layout: [`derivatives`] (tables, Theodorsen, quasi-steady, conventions) →
//! [`case`] (reading and validating input) → [`structure`] (section, modal,
//! frame → generalized system) → [`aero`] (eqs. 1-9) → [`solver`] (pK-F,
//! eigen, oracle) and [`criterion`] (Scanlan, Selberg) → [`analysis`] →
//! [`result`] → [`export`] (CSV); [`mechanism`] explains the flutter point
//! (participation, energy per derivative term, deck motion). [`io`] reads pasted text (derivative
//! tables, mode shapes); [`api`] is the JSON-level API, [`api::text`] its
//! JSON-text form that the WebAssembly binding calls.

pub mod aero;
pub mod analysis;
pub mod api;
pub mod case;
pub mod criterion;
pub mod derivatives;
pub mod error;
pub mod export;
pub mod io;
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
