//! The `table` format: three tables as CSV, TSV or columns separated by
//! spaces, read by the project's one tokenizer ([`crate::io::grid`]: lines,
//! `#` comments, delimiter, quoting, decimal comma):
//!
//! - `nodes`: `node, x, y, z` (global coordinates);
//! - `shapes`: `node, mode, ux, uy, uz, rx, ry, rz` (one row per node and
//!   mode; translations in the length unit, rotations in rad; a column the
//!   axes do not need may be left out);
//! - `modes`: `mode, frequency_hz, generalized_mass` (the mass may be left
//!   out when the shapes are mass-normalized).
//!
//! Column names are matched ignoring case; other columns are dropped and
//! reported.

use super::nodal::{ModeRow, Nodal, Node, RowKind, ShapeRow, Source, DOFS};
use crate::error::{ErrorCode, Problems};
use crate::io::grid::{self, Grid, NumberFormat, Row};

/// One table, tokenized, with the index of each wanted column.
struct Table {
    source: Source,
    grid: Grid,
    format: NumberFormat,
    columns: Vec<Option<usize>>,
}

impl Table {
    /// Tokenize `text` and find `wanted` (the first `required` of them
    /// must be there).
    fn read(
        p: &mut Problems,
        source: Source,
        text: &str,
        wanted: &[&'static str],
        required: usize,
        dropped: &mut Vec<String>,
    ) -> Option<Table> {
        let Some(grid) = grid::read(text) else {
            p.push(
                ErrorCode::InvalidInput,
                source.whole().path,
                format!(
                    "{} is empty; expected a header row {} and one row per entry",
                    source.whole().words,
                    wanted.join(", ")
                ),
            );
            return None;
        };
        let format = match grid.number_format(None) {
            Ok(f) => f,
            Err(e) => {
                let at = source.line(grid.header_line, None);
                p.push(
                    ErrorCode::InvalidInput,
                    at.path,
                    format!("{}: {}", at.words, e.first().message),
                );
                return None;
            }
        };
        let lower: Vec<String> = grid.header.iter().map(|h| h.to_ascii_lowercase()).collect();
        let columns: Vec<Option<usize>> = wanted
            .iter()
            .map(|w| lower.iter().position(|h| h == w))
            .collect();
        let mut ok = true;
        for (i, w) in wanted.iter().enumerate().take(required) {
            if columns[i].is_none() {
                let at = source.line(grid.header_line, None);
                p.push(
                    ErrorCode::InvalidInput,
                    at.path,
                    format!(
                        "{} (the header): no column \"{w}\"; the header has {}; expected {}",
                        at.words,
                        grid.header.join(", "),
                        wanted.join(", ")
                    ),
                );
                ok = false;
            }
        }
        for (h, l) in grid.header.iter().zip(&lower) {
            if !wanted.contains(&l.as_str()) {
                dropped.push(format!(
                    "{} file \"{}\": column \"{h}\"",
                    source.key, source.name
                ));
            }
        }
        ok.then_some(Table {
            source,
            grid,
            format,
            columns,
        })
    }

    fn cell<'r>(&self, row: &'r Row, column: usize) -> &'r str {
        self.columns[column]
            .and_then(|c| row.cells.get(c))
            .map_or("", String::as_str)
    }

    /// The number in `row`, wanted column `column` named `name`.
    fn number(&self, p: &mut Problems, row: &Row, column: usize, name: &str) -> Option<f64> {
        match grid::parse_number(self.cell(row, column), &self.format) {
            Ok(x) if x.abs() <= crate::case::reader::MAX_MAGNITUDE => Some(x),
            Ok(x) => {
                self.problem(
                    p,
                    row,
                    name,
                    &format!("{x:e} is too large (at most 1e15 in magnitude)"),
                );
                None
            }
            Err(why) => {
                self.problem(p, row, name, &why);
                None
            }
        }
    }

    fn problem(&self, p: &mut Problems, row: &Row, column: &str, why: &str) {
        let at = self.source.line(row.line, Some(column));
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!("{}: {why}", at.words),
        );
    }

    /// A node id (any non-empty text).
    fn id(&self, p: &mut Problems, row: &Row, column: usize, name: &str) -> Option<String> {
        let c = self.cell(row, column).trim();
        if c.is_empty() {
            self.problem(p, row, name, "the cell is empty; expected a node id");
            return None;
        }
        Some(c.to_string())
    }

    /// A mode number (a whole number from 1).
    fn mode(&self, p: &mut Problems, row: &Row, column: usize) -> Option<u64> {
        let c = self.cell(row, column).trim();
        let n = c.parse::<u64>().ok().or_else(|| {
            let x = grid::parse_number(c, &self.format).ok()?;
            (x >= 1.0 && x.fract() == 0.0 && x < 1e15).then_some(x as u64)
        });
        match n.filter(|n| *n >= 1) {
            Some(n) => Some(n),
            None => {
                self.problem(
                    p,
                    row,
                    "mode",
                    &format!("\"{c}\" is not a mode number; expected a whole number from 1"),
                );
                None
            }
        }
    }
}

/// The three texts (by `files` key) read into nodes, modes and shapes.
/// `need_mass` is false when the shapes are mass-normalized.
pub fn read(
    p: &mut Problems,
    sources: [Source; 3],
    texts: [&str; 3],
    need_mass: bool,
) -> Option<Nodal> {
    let [node_src, shape_src, mode_src] = sources;
    let mut dropped = Vec::new();
    let mut read = Vec::new();
    let nodes_t = Table::read(
        p,
        node_src,
        texts[0],
        &["node", "x", "y", "z"],
        4,
        &mut dropped,
    );
    let mut wanted = vec!["node", "mode"];
    wanted.extend(DOFS);
    let shapes_source = shape_src.clone();
    let shapes_t = Table::read(p, shape_src, texts[1], &wanted, 2, &mut dropped);
    let mass_cols = if need_mass { 3 } else { 2 };
    let modes_t = Table::read(
        p,
        mode_src,
        texts[2],
        &["mode", "frequency_hz", "generalized_mass"],
        mass_cols,
        &mut dropped,
    );
    let (nodes_t, shapes_t, modes_t) = (nodes_t?, shapes_t?, modes_t?);

    let mut nodes = Vec::with_capacity(nodes_t.grid.rows.len());
    for row in &nodes_t.grid.rows {
        let id = nodes_t.id(p, row, 0, "node");
        let x = nodes_t.number(p, row, 1, "x");
        let y = nodes_t.number(p, row, 2, "y");
        let z = nodes_t.number(p, row, 3, "z");
        if let (Some(id), Some(x), Some(y), Some(z)) = (id, x, y, z) {
            nodes.push(Node {
                id,
                xyz: [x, y, z],
                at: nodes_t.source.line(row.line, None),
            });
        }
    }
    read.push(format!(
        "nodes file \"{}\": {} nodes",
        nodes_t.source.name,
        nodes_t.grid.rows.len()
    ));

    let present: [bool; 6] = std::array::from_fn(|d| shapes_t.columns[2 + d].is_some());
    let mut shapes = Vec::with_capacity(shapes_t.grid.rows.len());
    for row in &shapes_t.grid.rows {
        let node = shapes_t.id(p, row, 0, "node");
        let mode = shapes_t.mode(p, row, 1);
        let mut u = [0.0; 6];
        let mut ok = true;
        for d in 0..6 {
            if present[d] {
                match shapes_t.number(p, row, 2 + d, DOFS[d]) {
                    Some(x) => u[d] = x,
                    None => ok = false,
                }
            }
        }
        if let (Some(node), Some(mode), true) = (node, mode, ok) {
            shapes.push(ShapeRow {
                node,
                mode,
                u,
                row: row.line,
            });
        }
    }
    let cols: Vec<&str> = DOFS
        .iter()
        .zip(present)
        .filter_map(|(d, ok)| ok.then_some(*d))
        .collect();
    read.push(format!(
        "shapes file \"{}\": {} rows, columns {}",
        shapes_t.source.name,
        shapes_t.grid.rows.len(),
        cols.join(", ")
    ));

    let mut modes = Vec::with_capacity(modes_t.grid.rows.len());
    let has_mass = modes_t.columns[2].is_some();
    for row in &modes_t.grid.rows {
        let number = modes_t.mode(p, row, 0);
        let f = modes_t.number(p, row, 1, "frequency_hz");
        let f = f.filter(|f| {
            let ok = *f > 0.0;
            if !ok {
                modes_t.problem(
                    p,
                    row,
                    "frequency_hz",
                    &format!("the frequency is {f}, expected a positive number (Hz)"),
                );
            }
            ok
        });
        let gm = if has_mass && need_mass {
            modes_t.number(p, row, 2, "generalized_mass").and_then(|m| {
                if m > 0.0 {
                    Some(Some(m))
                } else {
                    modes_t.problem(
                        p,
                        row,
                        "generalized_mass",
                        &format!("the generalized mass is {m}, expected a positive number"),
                    );
                    None
                }
            })
        } else {
            Some(None)
        };
        if let (Some(number), Some(frequency_hz), Some(generalized_mass)) = (number, f, gm) {
            modes.push(ModeRow {
                number,
                frequency_hz,
                generalized_mass,
                at: modes_t.source.line(row.line, None),
            });
        }
    }
    if has_mass && !need_mass {
        dropped.push(format!(
            "modes file \"{}\": column \"generalized_mass\" (the shapes are mass-normalized)",
            modes_t.source.name
        ));
    }
    read.push(format!(
        "modes file \"{}\": {} modes",
        modes_t.source.name,
        modes_t.grid.rows.len()
    ));
    Some(Nodal {
        nodes,
        modes,
        shapes,
        present,
        shapes_source,
        shape_rows: RowKind::Lines,
        read,
        dropped,
        units: None,
        mass_normalized: false,
    })
}
