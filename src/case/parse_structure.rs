//! Reading the structure kinds: `section`, `modal`, `frame` and
//! `suspension_bridge` (read in [`super::parse_bridge`]).

use super::limits::*;
use super::parse::SetNames;
use super::parse_bridge::parse_bridge;
use super::reader::{number, number_array, show, type_name, Obj, Problems, Range};
use super::{Dof, Frame, FrameMode, Member, Modal, ModalMode, ModeHeader, Section, Structure};
use crate::error::{join, ErrorCode};
use crate::structure::suspension::BridgeModes;
use serde_json::Value;
use std::collections::HashMap;

/// Parse `{"section": ...}`, `{"modal": ...}`, `{"frame": ...}` or
/// `{"suspension_bridge": ...}` at `path`.
pub fn parse_structure(
    p: &mut Problems,
    v: &Value,
    path: &str,
    names: &SetNames,
    deck_width: f64,
) -> Option<Structure> {
    parse_structure_with_modes(p, v, path, names, deck_width).map(|(s, _)| s)
}

/// [`parse_structure`], with the computed modes of a `suspension_bridge`
/// (which becomes the equivalent `modal` structure).
pub fn parse_structure_with_modes(
    p: &mut Problems,
    v: &Value,
    path: &str,
    names: &SetNames,
    deck_width: f64,
) -> Option<(Structure, Option<BridgeModes>)> {
    const KINDS: [&str; 4] = ["section", "modal", "frame", "suspension_bridge"];
    let o = Obj::new(p, v, path, "the structure", &KINDS)?;
    let kind = o.exactly_one(p, "the structure", &KINDS)?;
    let inner = o.get(kind)?;
    let ipath = o.path_of(kind);
    let plain = |s: Option<Structure>| s.map(|s| (s, None));
    match kind {
        "section" => plain(parse_section(p, inner, &ipath, names).map(Structure::Section)),
        "modal" => plain(parse_modal(p, inner, &ipath, names, deck_width).map(Structure::Modal)),
        "frame" => plain(parse_frame(p, inner, &ipath, names, deck_width).map(Structure::Frame)),
        _ => parse_bridge(p, inner, &ipath, names, deck_width)
            .map(|(m, modes)| (Structure::Modal(m), Some(modes))),
    }
}

/// Accepted natural frequencies of a mode, Hz.
pub(crate) const FREQUENCY_HZ: Range = Range::Between(1e-4, 1e3);

/// name, frequency_hz, damping_ratio of a mode object.
fn parse_header(p: &mut Problems, o: &Obj, index: usize) -> Option<ModeHeader> {
    let name = o
        .opt_str(p, "name", "mode name")?
        .map(str::to_string)
        .unwrap_or_else(|| format!("mode {}", index + 1));
    let f = o.req_number(p, "frequency_hz", "natural frequency in Hz", FREQUENCY_HZ);
    let z = o.req_number(
        p,
        "damping_ratio",
        "mechanical damping ratio (fraction of critical, e.g. 0.005 for 0.5 %)",
        Range::BetweenExclusiveHigh(0.0, 1.0),
    );
    Some(ModeHeader {
        name,
        frequency_hz: f?,
        damping_ratio: z?,
    })
}

fn mode_list<'a>(p: &mut Problems, o: &Obj<'a>) -> Option<&'a Vec<Value>> {
    let modes = o.req_array(p, "modes", "list of modes")?;
    if modes.is_empty() {
        p.push(
            ErrorCode::InvalidInput,
            o.path_of("modes"),
            "the structure has no modes; give at least one",
        );
        return None;
    }
    if modes.len() > MAX_MODES {
        p.push(
            ErrorCode::TooLarge,
            o.path_of("modes"),
            format!(
                "{} modes given; at most {MAX_MODES} are supported",
                modes.len()
            ),
        );
        return None;
    }
    Some(modes)
}

fn check_unique_names(p: &mut Problems, path: &str, names: &[&str]) {
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            p.push(
                ErrorCode::InvalidInput,
                join(&join(path, i), "name"),
                format!("mode name \"{n}\" is used twice; mode names must be unique"),
            );
        }
    }
}

fn parse_section(p: &mut Problems, v: &Value, path: &str, names: &SetNames) -> Option<Section> {
    let o = Obj::new(
        p,
        v,
        path,
        "the section model",
        &["mass", "inertia", "derivatives", "modes"],
    )?;
    let mass = o.req_number(
        p,
        "mass",
        "mass per unit length in kg/m",
        Range::Between(1e-6, MAX_MAG),
    );
    let inertia = o.req_number(
        p,
        "inertia",
        "mass moment of inertia per unit length in kg·m²/m",
        Range::Between(1e-6, MAX_MAG),
    );
    let set = o
        .req(p, "derivatives", "derivative set")
        .and_then(|s| names.lookup(p, s, &o.path_of("derivatives")));
    let list = mode_list(p, &o)?;
    let mut modes = Vec::new();
    let mut ok = true;
    for (i, m) in list.iter().enumerate() {
        let mpath = join(&o.path_of("modes"), i);
        let Some(mo) = Obj::new(
            p,
            m,
            &mpath,
            "a section mode",
            &["name", "dof", "frequency_hz", "damping_ratio"],
        ) else {
            ok = false;
            continue;
        };
        let header = parse_header(p, &mo, i);
        let dof = match mo.req_str(p, "dof", "degree of freedom") {
            Some("heave") => Some(Dof::Heave),
            Some("sway") => Some(Dof::Sway),
            Some("torsion") => Some(Dof::Torsion),
            Some(other) => {
                p.push(ErrorCode::InvalidInput, mo.path_of("dof"), format!("degree of freedom \"{other}\" is unknown; expected \"heave\", \"sway\" or \"torsion\""));
                None
            }
            None => None,
        };
        match (header, dof) {
            (Some(h), Some(d)) => modes.push((h, d)),
            _ => ok = false,
        }
    }
    let mode_names: Vec<&str> = modes.iter().map(|(h, _)| h.name.as_str()).collect();
    check_unique_names(p, &o.path_of("modes"), &mode_names);
    if !ok {
        return None;
    }
    Some(Section {
        mass: mass?,
        inertia: inertia?,
        set: set?,
        modes,
    })
}

const MAX_MAG: f64 = super::reader::MAX_MAGNITUDE;

/// A per-station property: one number for all stations or one per station.
fn per_station(p: &mut Problems, v: &Value, path: &str, what: &str, n: usize) -> Option<Vec<f64>> {
    if v.is_number() {
        return number(p, v, path, what, Range::Between(0.0, MAX_MAG)).map(|x| vec![x; n]);
    }
    let a = number_array(p, v, path, what, Range::Between(0.0, MAX_MAG))?;
    if a.len() != n {
        p.push(ErrorCode::InvalidInput, path, format!("{what} has {} values but there are {n} stations; give one number, or one per station", a.len()));
        return None;
    }
    Some(a)
}

/// Trapezoid weights of the stations: w_k = (x_{k+1} − x_{k−1})/2 at interior points.
pub fn trapezoid_weights(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| {
            let left = if k > 0 { x[k] - x[k - 1] } else { 0.0 };
            let right = if k + 1 < n { x[k + 1] - x[k] } else { 0.0 };
            0.5 * (left + right)
        })
        .collect()
}

fn parse_modal(
    p: &mut Problems,
    v: &Value,
    path: &str,
    names: &SetNames,
    deck_width: f64,
) -> Option<Modal> {
    let keys = [
        "stations",
        "derivatives",
        "segments",
        "width",
        "mass_per_length",
        "inertia_per_length",
        "modes",
    ];
    let o = Obj::new(p, v, path, "the modal model", &keys)?;
    let spath = o.path_of("stations");
    let stations = o
        .req(p, "stations", "deck stations x in m")
        .and_then(|s| number_array(p, s, &spath, "station x in m", Range::Finite))?;
    if stations.len() < 2 {
        p.push(
            ErrorCode::InvalidInput,
            spath.clone(),
            format!(
                "{} station(s) given; at least 2 are needed to integrate along the deck",
                stations.len()
            ),
        );
        return None;
    }
    if stations.len() > MAX_STATIONS {
        p.push(
            ErrorCode::TooLarge,
            spath.clone(),
            format!("{} stations; at most {MAX_STATIONS}", stations.len()),
        );
        return None;
    }
    let mut ok = true;
    for k in 1..stations.len() {
        if stations[k] <= stations[k - 1] {
            p.push(ErrorCode::InvalidInput, join(&spath, k), format!("station x = {} m at index {k} is not greater than {} m before it; stations must be strictly increasing", stations[k], stations[k - 1]));
            ok = false;
        }
    }
    let n = stations.len();
    let width = o.opt_number(
        p,
        "width",
        "deck width of this model in m",
        Range::Between(1e-3, 1e4),
        deck_width,
    );
    let intervals = n - 1;
    let mut interval_sets = vec![usize::MAX; intervals];
    let mut interval_widths = vec![width.unwrap_or(deck_width); intervals];
    match (o.get("derivatives"), o.get("segments")) {
        (Some(s), None) => {
            if let Some(set) = names.lookup(p, s, &o.path_of("derivatives")) {
                interval_sets.iter_mut().for_each(|x| *x = set);
            }
        }
        (None, Some(segs)) if ok => parse_segments(
            p,
            segs,
            &o.path_of("segments"),
            names,
            &stations,
            &mut interval_sets,
            &mut interval_widths,
            width.unwrap_or(deck_width),
        ),
        (None, Some(_)) => {}
        _ => {
            p.push(ErrorCode::InvalidInput, path, "the modal model needs exactly one of \"derivatives\" (one set for the whole deck) or \"segments\" (sets per deck portion)");
            ok = false;
        }
    }
    let mass = o.get("mass_per_length").map(|m| {
        per_station(
            p,
            m,
            &o.path_of("mass_per_length"),
            "mass per length in kg/m",
            n,
        )
    });
    let inertia = o.get("inertia_per_length").map(|m| {
        per_station(
            p,
            m,
            &o.path_of("inertia_per_length"),
            "mass moment of inertia per length in kg·m²/m",
            n,
        )
    });
    let weights = trapezoid_weights(&stations);
    let list = mode_list(p, &o)?;
    let mut modes = Vec::new();
    for (i, m) in list.iter().enumerate() {
        let mpath = join(&o.path_of("modes"), i);
        let mkeys = [
            "name",
            "frequency_hz",
            "damping_ratio",
            "generalized_mass",
            "heave",
            "sway",
            "torsion",
        ];
        let Some(mo) = Obj::new(p, m, &mpath, "a modal mode", &mkeys) else {
            ok = false;
            continue;
        };
        let header = parse_header(p, &mo, i);
        let mut shape = vec![[0.0; 3]; n];
        let mut any = false;
        for (c, (key, unit)) in [("heave", "m"), ("sway", "m"), ("torsion", "rad")]
            .iter()
            .enumerate()
        {
            let Some(sv) = mo.get(key) else { continue };
            any = true;
            let kp = mo.path_of(key);
            match number_array(
                p,
                sv,
                &kp,
                &format!("{key} shape in {unit}"),
                Range::Between(-1e6, 1e6),
            ) {
                Some(vals) if vals.len() == n => {
                    vals.iter().enumerate().for_each(|(k, x)| shape[k][c] = *x)
                }
                Some(vals) => {
                    p.push(ErrorCode::InvalidInput, kp, format!("{key} shape has {} values but there are {n} stations; give one value per station", vals.len()));
                    ok = false;
                }
                None => ok = false,
            }
        }
        if !any {
            p.push(ErrorCode::MissingField, mpath.clone(), "the mode has no shape; give at least one of \"heave\", \"sway\", \"torsion\" (values at the stations)");
            ok = false;
        }
        let gm = match mo.get("generalized_mass") {
            Some(g) => number(
                p,
                g,
                &mo.path_of("generalized_mass"),
                "generalized mass",
                Range::Between(1e-12, MAX_MAG),
            ),
            None => match (&mass, &inertia) {
                (Some(Some(mm)), Some(Some(ii))) => {
                    // Mg = ∫ m (h² + p²) + I α² dx by the trapezoid rule
                    let g: f64 = (0..n)
                        .map(|k| {
                            weights[k]
                                * (mm[k] * (shape[k][0].powi(2) + shape[k][1].powi(2))
                                    + ii[k] * shape[k][2].powi(2))
                        })
                        .sum();
                    if g > 0.0 {
                        Some(g)
                    } else {
                        p.push(ErrorCode::InvalidInput, mpath.clone(), "the generalized mass computed from mass_per_length and inertia_per_length is zero: the mode shape or the mass is all zero");
                        None
                    }
                }
                _ => {
                    p.push(ErrorCode::MissingField, mo.path_of("generalized_mass"), "generalized mass is missing; give \"generalized_mass\" for the mode, or \"mass_per_length\" and \"inertia_per_length\" for the model so that it can be computed");
                    None
                }
            },
        };
        match (header, gm) {
            (Some(header), Some(generalized_mass)) => modes.push(ModalMode {
                header,
                generalized_mass,
                shape,
            }),
            _ => ok = false,
        }
    }
    let mode_names: Vec<&str> = modes.iter().map(|m| m.header.name.as_str()).collect();
    check_unique_names(p, &o.path_of("modes"), &mode_names);
    if !ok || interval_sets.contains(&usize::MAX) {
        return None;
    }
    let portions = super::count_portions(
        interval_sets
            .iter()
            .copied()
            .zip(interval_widths.iter().copied()),
    );
    if portions > MAX_PORTIONS {
        p.push(ErrorCode::TooLarge, o.path_of("segments"), format!("the segments give {portions} deck portions with different derivative sets or widths; at most {MAX_PORTIONS} are supported: round the widths or merge segments"));
        return None;
    }
    Some(Modal {
        stations,
        interval_sets,
        interval_widths,
        modes,
    })
}

#[allow(clippy::too_many_arguments)]
fn parse_segments(
    p: &mut Problems,
    v: &Value,
    path: &str,
    names: &SetNames,
    stations: &[f64],
    interval_sets: &mut [usize],
    interval_widths: &mut [f64],
    default_width: f64,
) {
    let Some(items) = v.as_array() else {
        p.push(
            ErrorCode::InvalidInput,
            path,
            format!(
                "segments is {} ({}), expected an array of {{\"from\", \"to\", \"derivatives\"}}",
                show(v),
                type_name(v)
            ),
        );
        return;
    };
    for (s, item) in items.iter().enumerate() {
        let sp = join(path, s);
        let Some(o) = Obj::new(
            p,
            item,
            &sp,
            "a deck segment",
            &["from", "to", "derivatives", "width"],
        ) else {
            continue;
        };
        let from = o.req_number(p, "from", "segment start x in m", Range::Finite);
        let to = o.req_number(p, "to", "segment end x in m", Range::Finite);
        let set = o
            .req(p, "derivatives", "derivative set of the segment")
            .and_then(|x| names.lookup(p, x, &o.path_of("derivatives")));
        let width = o.opt_number(
            p,
            "width",
            "deck width of the segment in m",
            Range::Between(1e-3, 1e4),
            default_width,
        );
        let (Some(from), Some(to), Some(set), Some(width)) = (from, to, set, width) else {
            continue;
        };
        if to <= from {
            p.push(
                ErrorCode::InvalidInput,
                o.path_of("to"),
                format!("segment end {to} m is not after its start {from} m"),
            );
            continue;
        }
        for k in 0..interval_sets.len() {
            let mid = 0.5 * (stations[k] + stations[k + 1]);
            if mid >= from && mid <= to {
                interval_sets[k] = set;
                interval_widths[k] = width;
            }
        }
    }
    if let Some(k) = interval_sets.iter().position(|&s| s == usize::MAX) {
        p.push(
            ErrorCode::InvalidInput,
            path,
            format!("the deck between stations x = {} m and {} m is in no segment; segments must cover the whole deck", stations[k], stations[k + 1]),
        );
    }
}

fn node_key(v: &Value) -> Option<String> {
    match v {
        Value::String(s) => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        _ => None,
    }
}

fn parse_frame(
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
    let mut ids: HashMap<String, usize> = HashMap::new();
    let mut nodes = Vec::new();
    let nodes_path = o.path_of("nodes");
    let coordinate = ["x", "y", "z"].map(|k| (k, format!("node coordinate {k} in m")));
    for (i, nv) in nodes_v.iter().enumerate() {
        let np = join(&nodes_path, i);
        let Some(no) = Obj::new(p, nv, &np, "a node", &["id", "x", "y", "z"]) else {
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
        let c: Vec<Option<f64>> = coordinate
            .iter()
            .map(|(k, what)| no.req_number(p, k, what, Range::Finite))
            .collect();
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
    let mut members = Vec::new();
    let members_path = o.path_of("members");
    for (k, mv) in members_v.iter().enumerate() {
        let mp = join(&members_path, k);
        let Some(mo) = Obj::new(
            p,
            mv,
            &mp,
            "a member",
            &["id", "i", "j", "width", "derivatives"],
        ) else {
            ok = false;
            continue;
        };
        let mut end = |key: &str| -> Option<usize> {
            let what = if key == "i" {
                "member end node i"
            } else {
                "member end node j"
            };
            let ev = mo.req(p, key, what)?;
            let found = node_key(ev).and_then(|id| ids.get(&id).copied());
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
            Range::Between(1e-3, 1e4),
            deck_width,
        );
        let set = match mo.get("derivatives") {
            Some(s) => names.lookup(p, s, &mo.path_of("derivatives")),
            None if default_set.is_some() => default_set,
            None => {
                p.push(ErrorCode::MissingField, mo.path_of("derivatives"), "member has no derivative set; give \"derivatives\" on the member or on the frame");
                None
            }
        };
        let (Some(i), Some(j), Some(width), Some(set)) = (i, j, width, set) else {
            ok = false;
            continue;
        };
        let (a, b) = (nodes[i], nodes[j]);
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        if len <= 1e-9 {
            p.push(
                ErrorCode::InvalidInput,
                mp.clone(),
                format!(
                    "member from node {} to node {} has zero length",
                    show(&mv["i"]),
                    show(&mv["j"])
                ),
            );
            ok = false;
            continue;
        }
        let horizontal = (d[0] * d[0] + d[2] * d[2]).sqrt();
        if horizontal <= 1e-6 * len {
            p.push(ErrorCode::InvalidInput, mp.clone(), "member is vertical (along global y); deck members carrying lift, drag and moment must not be vertical");
            ok = false;
            continue;
        }
        members.push(Member { i, j, width, set });
    }
    let portions = super::count_portions(members.iter().map(|b| (b.set, b.width)));
    if portions > MAX_PORTIONS {
        p.push(ErrorCode::TooLarge, o.path_of("members"), format!("the members give {portions} deck portions with different derivative sets or widths; at most {MAX_PORTIONS} are supported: round the widths"));
        return None;
    }
    let list = mode_list(p, &o)?;
    let mut modes = Vec::new();
    for (m, mv) in list.iter().enumerate() {
        let mp = join(&o.path_of("modes"), m);
        let Some(mo) = Obj::new(
            p,
            mv,
            &mp,
            "a frame mode",
            &[
                "name",
                "frequency_hz",
                "damping_ratio",
                "generalized_mass",
                "shape",
            ],
        ) else {
            ok = false;
            continue;
        };
        let header = parse_header(p, &mo, m);
        let gm = mo.req_number(
            p,
            "generalized_mass",
            "generalized mass Φᵀ M Φ",
            Range::Between(1e-12, MAX_MAG),
        );
        let shape = parse_frame_shape(p, &mo, nodes_v.len());
        match (header, gm, shape) {
            (Some(header), Some(generalized_mass), Some(shape)) => modes.push(FrameMode {
                header,
                generalized_mass,
                shape,
            }),
            _ => ok = false,
        }
    }
    let mode_names: Vec<&str> = modes.iter().map(|m| m.header.name.as_str()).collect();
    check_unique_names(p, &o.path_of("modes"), &mode_names);
    ok.then_some(Frame {
        nodes,
        members,
        modes,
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
        let rp = join(&sp, r);
        match number_array(
            p,
            row,
            &rp,
            "shape row [ux, uy, uz (m), rx, ry, rz (rad)]",
            Range::Between(-1e6, 1e6),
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
