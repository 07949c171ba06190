//! The case: everything one flutter analysis needs, read from JSON
//! (`docs/case-format.md`, `schema/case.schema.json`).
//!
//! Units: SI throughout (m, kg, s, rad, Hz) except where a field says
//! otherwise (`wind.unit` may be `"km/h"`, incidence in degrees).

pub mod limits;
pub mod parse;
pub mod parse_bridge;
pub mod parse_frame;
pub mod parse_modal;
pub mod parse_modes;
pub mod parse_section;
pub mod parse_sets;
pub mod parse_structure;
pub mod parse_table;
pub mod parse_wind;
pub mod ranges;
pub mod reader;
pub mod set_names;
pub mod structure_checks;
pub mod types;
pub mod uncertainty;

/// The structure a case describes is the model of [`crate::structure`];
/// the case only reads it (these names are kept for the code that uses them).
pub use crate::structure::model::{
    count_portions, Dof, Frame, FrameMode, Member, Modal, ModalMode, ModeHeader, Section, Structure,
};
pub use parse::{parse_case, parse_case_text};
pub use types::{Case, Incidence, SpeedUnit, Stage, Wind};
