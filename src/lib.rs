//! # pkflutter
//!
//! Flutter velocity of cable-suspended bridges by the pK-F method of Namini,
//! Albrecht & Bosch (1992), "Finite element-based flutter analysis of
//! cable-suspended bridges", J. Struct. Eng. 118(6), 1509-1526, with
//! Scanlan's single-mode criterion beside it. The method as computed here is
//! `docs/method.md`; the case format `docs/case-format.md`; the result
//! `docs/results.md`.
//!
//! ## One route to an analysis
//!
//! Read a case ([`case::parse_case_text`] or [`case::parse_case`]: reading
//! and validating only, every problem with its JSON pointer), then run it
//! with [`analyze`] and the run's [`Options`] (threads, method, an optional
//! time guard):
//!
//! ```ignore
//! let case = pkflutter::case::parse_case_text(&std::fs::read_to_string("examples/flat-plate-section.json")?)?;
//! let run = pkflutter::analyze(&case, &pkflutter::Options::default())?;
//! if let Some(f) = &run.analysis.main.flutter {
//!     println!("flutter at {:.2} m/s", f.velocity_m_s);
//! }
//! println!("{}", run.document); // the result document, docs/results.md
//! ```
//!
//! [`analysis::add_sensitivity`] differentiates the flutter point found
//! ([`sensitivity`]); [`export`] writes results as CSV. [`api`] is the same
//! on JSON values ([`api::text`] on JSON text), for the command-line program
//! and the WebAssembly binding, which lives in one module, `wasm`, compiled
//! only for `wasm32`. The core never imports a wasm type.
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

pub use analysis::{analyze, Analyzed, Options};
pub use error::{Error, ErrorCode, Problem};
