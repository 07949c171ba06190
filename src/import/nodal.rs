//! What a reader of a finite-element export gives the conversion
//! ([`super::to_modal`]): nodes with their global coordinates, modes with
//! their frequencies and generalized masses, and one row of six nodal
//! displacements per node and mode, each with the place it was read from.

/// Where a value was read: a JSON-pointer-like path (`/files/shapes/13/uz`:
/// the options' `files` key, the line or the pointer inside the file, the
/// column) and the same in words for the message.
#[derive(Debug, Clone)]
pub struct Place {
    pub path: String,
    pub words: String,
}

/// One input file: its key in `files` and its name (the options' path, or
/// the key when none is given).
#[derive(Debug, Clone)]
pub struct Source {
    pub key: &'static str,
    pub name: String,
}

impl Source {
    /// The place of line `line` (1-based), column `column` if any.
    pub fn line(&self, line: usize, column: Option<&str>) -> Place {
        let (key, name) = (self.key, &self.name);
        match column {
            Some(c) => Place {
                path: format!("/files/{key}/{line}/{}", crate::error::escape_token(c)),
                words: format!("{key} file \"{name}\", line {line}, column {c}"),
            },
            None => Place {
                path: format!("/files/{key}/{line}"),
                words: format!("{key} file \"{name}\", line {line}"),
            },
        }
    }

    /// The place of the JSON pointer `pointer` inside the file.
    pub fn pointer(&self, pointer: &str) -> Place {
        let (key, name) = (self.key, &self.name);
        Place {
            path: format!("/files/{key}{pointer}"),
            words: format!("{key} file \"{name}\" at {pointer}"),
        }
    }

    /// The file as a whole.
    pub fn whole(&self) -> Place {
        Place {
            path: format!("/files/{}", self.key),
            words: format!("{} file \"{}\"", self.key, self.name),
        }
    }
}

/// A node: id (numbers as written, `7` and `"7"` the same), global x, y, z
/// in the export's length unit.
#[derive(Debug, Clone)]
pub struct Node {
    pub id: String,
    pub xyz: [f64; 3],
    pub at: Place,
}

/// A mode: its number (1-based, as the FE program numbers it), natural
/// frequency and, if given, generalized mass ΦᵀMΦ in the export's units.
#[derive(Debug, Clone)]
pub struct ModeRow {
    pub number: u64,
    pub frequency_hz: f64,
    pub generalized_mass: Option<f64>,
    pub at: Place,
}

/// The displacements of one node in one mode: ux, uy, uz (length unit),
/// rx, ry, rz (rad), global axes.
#[derive(Debug, Clone)]
pub struct ShapeRow {
    pub node: String,
    pub mode: u64,
    pub u: [f64; 6],
    /// Where it was read, as [`Nodal::shape_place`] names it (a line, or
    /// wawi's first row of the node in `phi.full`): built only for a
    /// message, as an export may hold 10⁵ rows.
    pub row: usize,
}

/// What [`ShapeRow::row`] counts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RowKind {
    /// Lines of the shapes file.
    Lines,
    /// Rows of wawi's `phi.full`.
    PhiRows,
}

impl Nodal {
    /// The place of shape row `row` ([`ShapeRow::row`]).
    pub fn shape_place(&self, row: usize) -> Place {
        match self.shape_rows {
            RowKind::Lines => self.shapes_source.line(row, None),
            RowKind::PhiRows => self.shapes_source.pointer(&format!("/phi/full/{row}")),
        }
    }
}

/// The names of the six displacement columns.
pub const DOFS: [&str; 6] = ["ux", "uy", "uz", "rx", "ry", "rz"];

/// Everything read from one export.
#[derive(Debug, Clone)]
pub struct Nodal {
    pub nodes: Vec<Node>,
    pub modes: Vec<ModeRow>,
    pub shapes: Vec<ShapeRow>,
    /// Which of [`DOFS`] the export holds (an absent one reads as 0 and may
    /// not be needed by the axes).
    pub present: [bool; 6],
    /// The source of the shapes, for a message about a missing column.
    pub shapes_source: Source,
    /// What the shape rows' `row` counts.
    pub shape_rows: RowKind,
    /// What was read, one line per file, for the report.
    pub read: Vec<String>,
    /// Columns (or fields) found but not used.
    pub dropped: Vec<String>,
    /// The units the export states, if it does (they replace the options').
    pub units: Option<super::units::Units>,
    /// The export's shapes are mass-normalized whatever the options say.
    pub mass_normalized: bool,
}
