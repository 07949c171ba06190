//! The `wawi` format: `modal.json` and `element.json` as the Python toolbox
//! wawi (K. A. Kvåle) keeps a modal model, the form in which the IABSE
//! TG3.1 benchmark's step 2a bridge is published:
//!
//! - `modal`: `m` (modal masses, one per mode), `k` (modal stiffnesses;
//!   ω² = k/m, so f = √(k/m)/2π), `phi.full` (6 rows per node in the order
//!   of `element.node_matrix`, ux uy uz rx ry rz of the global axes, one
//!   column per mode), `local` (must be false: global axes);
//! - `element`: `node_matrix` (rows `[id, x, y, z]`); `element_matrix` is
//!   not needed.

use super::nodal::{ModeRow, Nodal, Node, RowKind, ShapeRow, Source};
use crate::case::reader::{describe, MAX_MAGNITUDE};
use crate::error::{ErrorCode, Problems};
use serde_json::Value;

fn parse(p: &mut Problems, source: &Source, text: &str) -> Option<Value> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    match serde_json::from_str(text) {
        Ok(v) => Some(v),
        Err(e) => {
            let at = source.whole();
            p.push(
                ErrorCode::InvalidInput,
                at.path,
                format!(
                    "{} is not valid JSON: {e} (line {}, column {})",
                    at.words,
                    e.line(),
                    e.column()
                ),
            );
            None
        }
    }
}

/// A finite number within ±10¹⁵ at `pointer` of `source`, or a problem.
fn number(
    p: &mut Problems,
    source: &Source,
    v: Option<&Value>,
    pointer: &str,
    what: &str,
) -> Option<f64> {
    match v.and_then(Value::as_f64) {
        Some(x) if x.abs() <= MAX_MAGNITUDE => Some(x),
        _ => {
            let at = source.pointer(pointer);
            p.push(
                ErrorCode::InvalidInput,
                at.path,
                format!(
                    "{}: {what} is {}, expected a finite number",
                    at.words,
                    describe(v)
                ),
            );
            None
        }
    }
}

fn array<'a>(
    p: &mut Problems,
    source: &Source,
    v: Option<&'a Value>,
    pointer: &str,
    what: &str,
) -> Option<&'a Vec<Value>> {
    let a = v.and_then(Value::as_array);
    if a.is_none() {
        let at = source.pointer(pointer);
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!("{}: {what} is {}, expected an array", at.words, describe(v)),
        );
    }
    a
}

/// The two texts read into nodes, modes and shapes.
pub fn read(p: &mut Problems, sources: [Source; 2], texts: [&str; 2]) -> Option<Nodal> {
    let [modal_src, element_src] = sources;
    let modal = parse(p, &modal_src, texts[0]);
    let element = parse(p, &element_src, texts[1]);
    let (modal, element) = (modal?, element?);
    let mut dropped = Vec::new();

    let rows = array(
        p,
        &element_src,
        element.get("node_matrix"),
        "/node_matrix",
        "node_matrix",
    )?;
    let mut nodes = Vec::with_capacity(rows.len());
    for (i, r) in rows.iter().enumerate() {
        let ptr = format!("/node_matrix/{i}");
        let Some(r) = array(p, &element_src, Some(r), &ptr, "a node row [id, x, y, z]") else {
            continue;
        };
        let id = r.first().and_then(super::options::node_id);
        if id.is_none() {
            let at = element_src.pointer(&format!("{ptr}/0"));
            p.push(
                ErrorCode::InvalidInput,
                at.path,
                format!(
                    "{}: the node id is {}, expected a whole number or a string",
                    at.words,
                    describe(r.first())
                ),
            );
        }
        let xyz: Vec<Option<f64>> = (1..4)
            .map(|c| {
                number(
                    p,
                    &element_src,
                    r.get(c),
                    &format!("{ptr}/{c}"),
                    ["x", "y", "z"][c - 1],
                )
            })
            .collect();
        if let (Some(id), Some(x), Some(y), Some(z)) = (id, xyz[0], xyz[1], xyz[2]) {
            nodes.push(Node {
                id,
                xyz: [x, y, z],
                at: element_src.pointer(&ptr),
            });
        }
    }
    if let Some(o) = element.as_object() {
        dropped.extend(
            o.keys()
                .filter(|k| *k != "node_matrix")
                .map(|k| format!("element file \"{}\": field \"{k}\"", element_src.name)),
        );
    }

    if modal.get("local").and_then(Value::as_bool) == Some(true) {
        let at = modal_src.pointer("/local");
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!("{}: the shapes are in local (element) axes; only global axes (\"local\": false) can be read", at.words),
        );
        return None;
    }
    let m = array(p, &modal_src, modal.get("m"), "/m", "m (modal masses)");
    let k = array(p, &modal_src, modal.get("k"), "/k", "k (modal stiffnesses)");
    let phi = array(
        p,
        &modal_src,
        modal.get("phi").and_then(|f| f.get("full")),
        "/phi/full",
        "phi.full (mode shapes)",
    );
    let (m, k, phi) = (m?, k?, phi?);
    let n_modes = m.len();
    if k.len() != n_modes {
        let at = modal_src.pointer("/k");
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!(
                "{}: {} stiffnesses for {} masses; expected one per mode",
                at.words,
                k.len(),
                n_modes
            ),
        );
        return None;
    }
    let mut modes = Vec::with_capacity(n_modes);
    for j in 0..n_modes {
        let mj = number(
            p,
            &modal_src,
            m.get(j),
            &format!("/m/{j}"),
            "the modal mass",
        );
        let kj = number(
            p,
            &modal_src,
            k.get(j),
            &format!("/k/{j}"),
            "the modal stiffness",
        );
        let (Some(mj), Some(kj)) = (mj, kj) else {
            continue;
        };
        if mj <= 0.0 || kj <= 0.0 {
            let at = modal_src.pointer(&format!("/{}/{j}", if mj <= 0.0 { "m" } else { "k" }));
            p.push(
                ErrorCode::InvalidInput,
                at.path,
                format!(
                    "{}: mode {}'s modal mass {mj} and stiffness {kj} must both be positive",
                    at.words,
                    j + 1
                ),
            );
            continue;
        }
        modes.push(ModeRow {
            number: j as u64 + 1,
            frequency_hz: (kj / mj).sqrt() / (2.0 * std::f64::consts::PI),
            generalized_mass: Some(mj),
            at: modal_src.pointer(&format!("/m/{j}")),
        });
    }
    if phi.len() != 6 * rows.len() {
        let at = modal_src.pointer("/phi/full");
        p.push(
            ErrorCode::InvalidInput,
            at.path,
            format!(
                "{}: {} rows for {} nodes; expected 6 per node (ux, uy, uz, rx, ry, rz) in the order of node_matrix",
                at.words,
                phi.len(),
                rows.len()
            ),
        );
        return None;
    }
    let mut shapes = Vec::with_capacity(rows.len() * n_modes);
    let before = p.total();
    let mut columns: Vec<Vec<f64>> = Vec::with_capacity(phi.len());
    for (r, row) in phi.iter().enumerate() {
        let ptr = format!("/phi/full/{r}");
        let Some(row) = array(p, &modal_src, Some(row), &ptr, "a row of phi.full") else {
            columns.push(Vec::new());
            continue;
        };
        if row.len() != n_modes {
            let at = modal_src.pointer(&ptr);
            p.push(
                ErrorCode::InvalidInput,
                at.path,
                format!(
                    "{}: {} values, expected one per mode ({n_modes})",
                    at.words,
                    row.len()
                ),
            );
        }
        columns.push(
            row.iter()
                .enumerate()
                .map(|(j, v)| {
                    number(
                        p,
                        &modal_src,
                        Some(v),
                        &format!("{ptr}/{j}"),
                        "a shape value",
                    )
                    .unwrap_or(0.0)
                })
                .collect(),
        );
    }
    if p.total() > before {
        return None;
    }
    for (n, node) in rows.iter().enumerate() {
        let Some(id) = node.get(0).and_then(super::options::node_id) else {
            continue;
        };
        let block = &columns[6 * n..6 * n + 6];
        shapes.extend((0..n_modes).map(|j| ShapeRow {
            node: id.clone(),
            mode: j as u64 + 1,
            u: std::array::from_fn(|d| block[d][j]),
            row: 6 * n,
        }));
    }
    if let Some(o) = modal.as_object() {
        dropped.extend(
            o.keys()
                .filter(|k| !["m", "k", "phi", "local"].contains(&k.as_str()))
                .map(|k| format!("modal file \"{}\": field \"{k}\"", modal_src.name)),
        );
    }
    let read = vec![
        format!(
            "element file \"{}\": {} nodes",
            element_src.name,
            rows.len()
        ),
        format!(
            "modal file \"{}\": {n_modes} modes, 6 rows per node (ux, uy, uz, rx, ry, rz)",
            modal_src.name
        ),
    ];
    Some(Nodal {
        nodes,
        modes,
        shapes,
        present: [true; 6],
        shapes_source: modal_src,
        shape_rows: RowKind::PhiRows,
        read,
        dropped,
        units: None,
        mass_normalized: false,
    })
}
