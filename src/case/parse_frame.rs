//! Reading the structure kind `frame`: the paper's space-frame deck (nodes,
//! deck members with their widths and derivative sets, mode shapes of six
//! DOFs per node; Namini et al. 1992, Figs. 1-2).

use super::limits::{MAX_MEMBERS, MAX_NODES};
use super::parse_modes::{mode_list, parse_header};
use super::ranges::{DECK_WIDTH_M, MAX_MAG};
use super::reader::{in_range, number_array, show, type_name, Obj, Problems, Range};
use super::set_names::SetNames;
use super::structure_checks::{check_member_geometry, check_portions, check_unique_names};
use super::{Frame, FrameMode, Member};
use crate::error::{join_index, ErrorCode};
use serde_json::Value;
use std::collections::HashMap;

/// The key of a node id: a string as it is, a number as JSON writes it (so
/// that `"3"` and `3` name the same node).
fn node_key(v: &Value) -> Option<String> {
    match v {
        Value::String(s) => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        _ => None,
    }
}

pub fn parse_frame(
    p: &mut Problems,
    v: &Value,
    path: &str,
    names: &SetNames,
    deck_width: f64,
) -> Option<Frame> {
    let o = Obj::new(
        p,
        v,
        path,
        "the frame model",
        &["nodes", "members", "derivatives", "modes"],
    )?;
    let (nodes, mut ok) = parse_nodes(p, &o)?;
    let default_set = match o.get("derivatives") {
        Some(s) => names.lookup(p, s, &o.path_of("derivatives")),
        None => None,
    };
    let members_v = o.req_array(p, "members", "list of deck members")?;
    if members_v.is_empty() {
        p.push(
            ErrorCode::InvalidInput,
            o.path_of("members"),
            "the frame has no members; list the deck members that carry wind load",
        );
        ok = false;
    }
    if members_v.len() > MAX_MEMBERS {
        p.push(
            ErrorCode::TooLarge,
            o.path_of("members"),
            format!("{} members; at most {MAX_MEMBERS}", members_v.len()),
        );
        return None;
    }
    let mut members = Vec::with_capacity(members_v.len());
    let members_path = o.path_of("members");
    for (k, mv) in members_v.iter().enumerate() {
        let mp = join_index(&members_path, k);
        match parse_member(p, mv, mp, &nodes, names, default_set, deck_width) {
            Some(member) => members.push(member),
            None => ok = false,
        }
    }
    let pairs = members.iter().map(|b| (b.set, b.width));
    if !check_portions(
        p,
        &o.path_of("members"),
        pairs,
        "members",
        "round the widths",
    ) {
        return None;
    }
    let list = mode_list(p, &o)?;
    let mut modes = Vec::with_capacity(list.len());
    for (m, mv) in list.iter().enumerate() {
        let mp = join_index(&o.path_of("modes"), m);
        match parse_frame_mode(p, mv, &mp, m, nodes.count) {
            Some(mode) => modes.push(mode),
            None => ok = false,
        }
    }
    let mode_names: Vec<&str> = modes.iter().map(|m| m.header.name.as_str()).collect();
    check_unique_names(p, &o.path_of("modes"), &mode_names);
    ok.then_some(Frame {
        nodes: nodes.points,
        members,
        modes,
    })
}

/// The nodes read: their points, in the order given (a node that could not
/// be read has none), and the index of each id.
struct Nodes {
    points: Vec<[f64; 3]>,
    ids: HashMap<String, usize>,
    /// How many nodes the case lists (a mode shape has one row each).
    count: usize,
}

/// `nodes` of the frame `o`, and false after any problem; None when there
/// is no list to read or it is too long.
fn parse_nodes(p: &mut Problems, o: &Obj) -> Option<(Nodes, bool)> {
    let nodes_v = o.req_array(p, "nodes", "list of nodes")?;
    if nodes_v.len() > MAX_NODES {
        p.push(
            ErrorCode::TooLarge,
            o.path_of("nodes"),
            format!("{} nodes; at most {MAX_NODES}", nodes_v.len()),
        );
        return None;
    }
    let mut ok = true;
    let mut ids: HashMap<String, usize> = HashMap::with_capacity(nodes_v.len());
    let mut nodes = Vec::with_capacity(nodes_v.len());
    let nodes_path = o.path_of("nodes");
    let coordinate = ["x", "y", "z"].map(|k| (k, format!("node coordinate {k} in m")));
    for (i, nv) in nodes_v.iter().enumerate() {
        let np = join_index(&nodes_path, i);
        let Some(no) = Obj::at(p, nv, np, "a node", &["id", "x", "y", "z"]) else {
            ok = false;
            continue;
        };
        let id = match no.get("id") {
            None => i.to_string(),
            Some(idv) => match node_key(idv) {
                Some(k) => k,
                None => {
                    p.push(
                        ErrorCode::InvalidInput,
                        no.path_of("id"),
                        format!(
                            "node id is {} ({}), expected a number or a string",
                            show(idv),
                            type_name(idv)
                        ),
                    );
                    ok = false;
                    continue;
                }
            },
        };
        let c = coordinate
            .each_ref()
            .map(|(k, what)| no.req_number(p, k, what, Range::Finite));
        if ids.insert(id.clone(), nodes.len()).is_some() {
            p.push(
                ErrorCode::InvalidInput,
                no.path_of("id"),
                format!("node id {id} is used twice"),
            );
            ok = false;
        }
        nodes.push([
            c[0].unwrap_or(0.0),
            c[1].unwrap_or(0.0),
            c[2].unwrap_or(0.0),
        ]);
        ok &= c.iter().all(Option::is_some);
    }
    let count = nodes_v.len();
    Some((
        Nodes {
            points: nodes,
            ids,
            count,
        },
        ok,
    ))
}

/// One deck member at `mp`; `default_set` is the frame's `derivatives`.
/// None after a problem.
fn parse_member(
    p: &mut Problems,
    mv: &Value,
    mp: String,
    nodes: &Nodes,
    names: &SetNames,
    default_set: Option<usize>,
    deck_width: f64,
) -> Option<Member> {
    let mo = Obj::at(
        p,
        mv,
        mp,
        "a member",
        &["id", "i", "j", "width", "derivatives"],
    )?;
    let mut end = |key: &str| -> Option<usize> {
        let what = if key == "i" {
            "member end node i"
        } else {
            "member end node j"
        };
        let ev = mo.req(p, key, what)?;
        let found = node_key(ev).and_then(|id| nodes.ids.get(&id).copied());
        if found.is_none() {
            p.push(
                ErrorCode::UnknownReference,
                mo.path_of(key),
                format!(
                    "member end {key} refers to node {}, which is not in \"nodes\"",
                    show(ev)
                ),
            );
        }
        found
    };
    let (i, j) = (end("i"), end("j"));
    let width = mo.opt_number(
        p,
        "width",
        "member deck width in m",
        DECK_WIDTH_M,
        deck_width,
    );
    let set = match mo.get("derivatives") {
        Some(s) => names
            .find(s)
            .or_else(|| names.lookup(p, s, &mo.path_of("derivatives"))),
        None if default_set.is_some() => default_set,
        None => {
            p.push(
                ErrorCode::MissingField,
                mo.path_of("derivatives"),
                "member has no derivative set; give \"derivatives\" on the member or on the frame",
            );
            None
        }
    };
    let (i, j, width, set) = (i?, j?, width?, set?);
    let ends = (nodes.points[i], nodes.points[j]);
    check_member_geometry(p, &mo.path, mv, ends).then_some(Member { i, j, width, set })
}

/// Mode `m` of a frame with `n_nodes` nodes, at `mp`; None after a problem.
fn parse_frame_mode(
    p: &mut Problems,
    mv: &Value,
    mp: &str,
    m: usize,
    n_nodes: usize,
) -> Option<FrameMode> {
    let mo = Obj::new(
        p,
        mv,
        mp,
        "a frame mode",
        &[
            "name",
            "frequency_hz",
            "damping_ratio",
            "generalized_mass",
            "shape",
        ],
    )?;
    let header = parse_header(p, &mo, m);
    let gm = mo.req_number(
        p,
        "generalized_mass",
        "generalized mass Φᵀ M Φ",
        Range::Between(1e-12, MAX_MAG),
    );
    let shape = parse_frame_shape(p, &mo, n_nodes);
    Some(FrameMode {
        header: header?,
        generalized_mass: gm?,
        shape: shape?,
    })
}

fn parse_frame_shape(p: &mut Problems, mo: &Obj, n_nodes: usize) -> Option<Vec<[f64; 6]>> {
    let sp = mo.path_of("shape");
    let rows = mo.req_array(
        p,
        "shape",
        "mode shape, one [ux, uy, uz, rx, ry, rz] per node",
    )?;
    if rows.len() != n_nodes {
        p.push(ErrorCode::InvalidInput, sp, format!("shape has {} rows but there are {n_nodes} nodes; give one [ux, uy, uz, rx, ry, rz] per node, in the order of \"nodes\"", rows.len()));
        return None;
    }
    let mut out = Vec::with_capacity(n_nodes);
    let mut ok = true;
    for (r, row) in rows.iter().enumerate() {
        if let Some(values) = shape_row(row) {
            out.push(values);
            continue;
        }
        // a row with a problem: read as before, for its messages
        let rp = join_index(&sp, r);
        match number_array(
            p,
            row,
            &rp,
            "shape row [ux, uy, uz (m), rx, ry, rz (rad)]",
            SHAPE_VALUE,
        ) {
            Some(vals) if vals.len() == 6 => {
                out.push([vals[0], vals[1], vals[2], vals[3], vals[4], vals[5]])
            }
            Some(vals) => {
                p.push(
                    ErrorCode::InvalidInput,
                    rp,
                    format!(
                        "shape row has {} values, expected 6: [ux, uy, uz, rx, ry, rz]",
                        vals.len()
                    ),
                );
                ok = false;
            }
            None => ok = false,
        }
    }
    ok.then_some(out)
}

/// Range of a mode-shape value (`parse_frame_shape`).
const SHAPE_VALUE: Range = Range::Between(-1e6, 1e6);

/// A shape row of six numbers in range, read without a path or a vector
/// (every row of every mode comes here); None when the row has a problem,
/// which `parse_frame_shape` then reads again for its messages.
fn shape_row(row: &Value) -> Option<[f64; 6]> {
    let items = row.as_array()?;
    if items.len() != 6 {
        return None;
    }
    let mut out = [0.0; 6];
    for (x, v) in out.iter_mut().zip(items) {
        *x = in_range(v, SHAPE_VALUE)?;
    }
    Some(out)
}
