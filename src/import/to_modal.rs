//! Nodal mode shapes (from any reader) to a `structure.modal` block of the
//! case format (docs/case-format.md): pick the deck nodes and the modes,
//! take each deck node's heave, sway and twist in pkflutter's directions
//! ([`super::axes`], docs/method.md §1), sort the nodes along the span into
//! stations, convert the units ([`super::units`]).

use super::axes::Axes;
use super::nodal::{ModeRow, Nodal, Place, DOFS};
use super::options::{ImportOptions, Torsion};
use crate::case::limits::{MAX_MODES, MAX_STATIONS};
use crate::error::{ErrorCode, Problems};
use serde_json::{json, Map, Value};
use std::collections::HashMap;

/// What the import read and did, for the report (standard error in the
/// CLI, `report` in JS).
#[derive(Debug, Clone)]
pub struct Report {
    pub format: &'static str,
    /// One line per file read.
    pub read: Vec<String>,
    pub nodes: usize,
    pub deck_nodes: usize,
    pub modes: Vec<u64>,
    pub axes: String,
    pub units: String,
    pub torsion: String,
    pub dropped: Vec<String>,
    /// Things worth checking that did not stop the import.
    pub notes: Vec<String>,
}

impl Report {
    pub fn to_json(&self) -> Value {
        json!({
            "format": self.format,
            "read": self.read,
            "nodes": self.nodes,
            "deck_nodes": self.deck_nodes,
            "modes": self.modes,
            "axes": self.axes,
            "units": self.units,
            "torsion": self.torsion,
            "dropped": self.dropped,
            "notes": self.notes,
        })
    }

    /// The report as lines of text.
    pub fn to_text(&self) -> String {
        let mut s = format!("format {}\n", self.format);
        for r in &self.read {
            s += &format!("read {r}\n");
        }
        let modes: Vec<String> = self.modes.iter().map(u64::to_string).collect();
        s += &format!(
            "{} nodes, {} on the deck (stations); {} modes: {}\naxes {}\nunits {}\ntorsion from {}\n",
            self.nodes,
            self.deck_nodes,
            self.modes.len(),
            modes.join(", "),
            self.axes,
            self.units,
            self.torsion
        );
        for d in &self.dropped {
            s += &format!("dropped {d}\n");
        }
        for n in &self.notes {
            s += &format!("note: {n}\n");
        }
        s
    }
}

fn push(p: &mut Problems, at: &Place, why: impl std::fmt::Display) {
    p.push(
        ErrorCode::InvalidInput,
        at.path.clone(),
        format!("{}: {why}", at.words),
    );
}

/// One deck station: where it is and which node(s) give it.
struct Station {
    x: f64,
    /// The node (rotation) or the pair of girder nodes (indices into
    /// `nodal.nodes`).
    nodes: Vec<usize>,
    /// Lateral offset (along the wind), for the off-line note.
    across: f64,
}

/// The selected modes in ascending order of number.
fn select_modes<'a>(p: &mut Problems, nodal: &'a Nodal, o: &ImportOptions) -> Vec<&'a ModeRow> {
    let mut by_number: HashMap<u64, &ModeRow> = HashMap::new();
    for m in &nodal.modes {
        if let Some(first) = by_number.get(&m.number) {
            push(
                p,
                &m.at,
                format!(
                    "mode {} is given twice (first at {})",
                    m.number, first.at.words
                ),
            );
        } else {
            by_number.insert(m.number, m);
        }
    }
    let mut selected: Vec<&ModeRow> = match &o.modes {
        Some(list) => list
            .iter()
            .enumerate()
            .filter_map(|(i, n)| {
                let m = by_number.get(n).copied();
                if m.is_none() {
                    p.push(
                        ErrorCode::InvalidInput,
                        format!("/modes/{i}"),
                        format!("modes[{i}]: mode {n} has no frequency: it is not in the modes read ({})", nodal.read.join("; ")),
                    );
                }
                m
            })
            .collect(),
        None => nodal.modes.iter().collect(),
    };
    crate::sort::sort_by(&mut selected, |a, b| a.number.cmp(&b.number));
    selected.dedup_by_key(|m| m.number);
    if selected.is_empty() && p.is_empty() {
        p.push(ErrorCode::InvalidInput, "/files", "no modes were read");
    }
    if selected.len() > MAX_MODES {
        p.push(
            ErrorCode::InvalidInput,
            if o.modes.is_some() { "/modes" } else { "/files" },
            format!(
                "{} modes were read; a structure holds at most {MAX_MODES}: choose them with \"modes\" (e.g. [1, 2, 3])",
                selected.len()
            ),
        );
    }
    selected
}

/// The deck's stations, sorted along the span.
fn stations(
    p: &mut Problems,
    nodal: &Nodal,
    o: &ImportOptions,
    index: &HashMap<&str, usize>,
) -> Vec<Station> {
    let a = &o.axes;
    let lookup = |p: &mut Problems, id: &str, path: String, what: &str| -> Option<usize> {
        let i = index.get(id).copied();
        if i.is_none() {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "{what}: node {id} has no coordinates (it is not in the nodes read: {})",
                    nodal.read.join("; ")
                ),
            );
        }
        i
    };
    let mut out: Vec<Station> = match (&o.torsion, &o.deck_nodes) {
        (Torsion::Girders(pairs), _) => pairs
            .iter()
            .enumerate()
            .filter_map(|(i, [l, r])| {
                let li = lookup(p, l, format!("/torsion_from/girders/{i}/0"), &format!("girders[{i}][0]"));
                let ri = lookup(p, r, format!("/torsion_from/girders/{i}/1"), &format!("girders[{i}][1]"));
                let (li, ri) = (li?, ri?);
                let (pl, pr) = (&nodal.nodes[li].xyz, &nodal.nodes[ri].xyz);
                let spacing = a.across(pr) - a.across(pl);
                if spacing == 0.0 {
                    p.push(
                        ErrorCode::InvalidInput,
                        format!("/torsion_from/girders/{i}"),
                        format!("girders[{i}]: nodes {l} and {r} are at the same position across the deck (along the wind axis {}), so they give no twist", a.wind.name()),
                    );
                    return None;
                }
                Some(Station {
                    x: 0.5 * (a.station(pl) + a.station(pr)) + 0.0,
                    nodes: vec![li, ri],
                    across: 0.5 * (a.across(pl) + a.across(pr)),
                })
            })
            .collect(),
        (Torsion::Rotation, Some(ids)) => {
            let found: Vec<Option<usize>> = ids.iter().map(|id| index.get(id.as_str()).copied()).collect();
            if found.iter().all(Option::is_none) {
                p.push(
                    ErrorCode::InvalidInput,
                    "/deck_nodes",
                    format!("deck_nodes matches no node: none of its {} ids is in the nodes read ({})", ids.len(), nodal.read.join("; ")),
                );
                return Vec::new();
            }
            let mut seen: HashMap<usize, usize> = HashMap::new();
            ids.iter()
                .zip(found)
                .enumerate()
                .filter_map(|(k, (id, f))| {
                    let f = f.or_else(|| lookup(p, id, format!("/deck_nodes/{k}"), &format!("deck_nodes[{k}]")))?;
                    if let Some(first) = seen.insert(f, k) {
                        p.push(
                            ErrorCode::InvalidInput,
                            format!("/deck_nodes/{k}"),
                            format!("deck_nodes[{k}]: node {id} is listed twice (also at deck_nodes[{first}])"),
                        );
                        return None;
                    }
                    Some(f)
                })
                .map(|i| Station {
                    x: a.station(&nodal.nodes[i].xyz),
                    nodes: vec![i],
                    across: a.across(&nodal.nodes[i].xyz),
                })
                .collect()
        }
        (Torsion::Rotation, None) => nodal
            .nodes
            .iter()
            .enumerate()
            .map(|(i, n)| Station {
                x: a.station(&n.xyz),
                nodes: vec![i],
                across: a.across(&n.xyz),
            })
            .collect(),
    };
    crate::sort::sort_by(&mut out, |s, t| s.x.total_cmp(&t.x));
    for w in out.windows(2) {
        if w[0].x == w[1].x {
            let name = |s: &Station| {
                let ids: Vec<&str> = s
                    .nodes
                    .iter()
                    .map(|&i| nodal.nodes[i].id.as_str())
                    .collect();
                ids.join(" and ")
            };
            let at = &nodal.nodes[w[1].nodes[0]].at;
            push(
                p,
                at,
                format!(
                    "nodes {} and {} are at the same station {} along the span ({}); a station holds one deck node: list the deck's spine nodes in \"deck_nodes\", or give the girder pairs in \"torsion_from\"",
                    name(&w[0]),
                    name(&w[1]),
                    w[0].x,
                    a.span.name()
                ),
            );
        }
    }
    if out.len() < 2 && p.is_empty() {
        p.push(
            ErrorCode::InvalidInput,
            "/deck_nodes",
            format!(
                "{} deck node(s); the deck needs at least 2 stations",
                out.len()
            ),
        );
    }
    if out.len() > MAX_STATIONS {
        p.push(
            ErrorCode::TooLarge,
            "/deck_nodes",
            format!("{} deck nodes; at most {MAX_STATIONS} stations", out.len()),
        );
    }
    out
}

/// Nodes off the line of the deck: lateral offsets (along the wind) that
/// differ from the median by more than 1 % of the deck's length.
fn off_line_note(nodal: &Nodal, stations: &[Station]) -> Option<String> {
    let n = stations.len();
    if n < 2 {
        return None;
    }
    let length = stations[n - 1].x - stations[0].x;
    let mut across: Vec<f64> = stations.iter().map(|s| s.across).collect();
    crate::sort::sort_by(&mut across, f64::total_cmp);
    let median = across[n / 2];
    let off: Vec<&Station> = stations
        .iter()
        .filter(|s| (s.across - median).abs() > 0.01 * length)
        .collect();
    if off.is_empty() {
        return None;
    }
    let ids: Vec<String> = off
        .iter()
        .take(5)
        .map(|s| {
            let id = &nodal.nodes[s.nodes[0]].id;
            format!("{id} ({:+})", s.across - median)
        })
        .collect();
    Some(format!(
        "{} deck node(s) are off the deck line by more than 1 % of its length across the deck: {}{}; check deck_nodes",
        off.len(),
        ids.join(", "),
        if off.len() > 5 { ", ..." } else { "" }
    ))
}

/// The modal block and the report.
pub fn to_modal(p: &mut Problems, nodal: &Nodal, o: &ImportOptions) -> Option<(Value, Report)> {
    let a: &Axes = &o.axes;
    let mut index: HashMap<&str, usize> = HashMap::with_capacity(nodal.nodes.len());
    for (i, n) in nodal.nodes.iter().enumerate() {
        if let Some(&first) = index.get(n.id.as_str()) {
            push(
                p,
                &n.at,
                format!(
                    "node {} is given twice (first at {})",
                    n.id, nodal.nodes[first].at.words
                ),
            );
        } else {
            index.insert(n.id.as_str(), i);
        }
    }
    // the columns the axes and the torsion need
    let rotation = o.torsion == Torsion::Rotation;
    let mut needed = vec![(a.up.index, "up"), (a.wind.index, "wind")];
    if rotation {
        needed.push((
            3 + a.span.index,
            "span (the twist is the rotation about it)",
        ));
    }
    for (d, why) in needed {
        if !nodal.present[d] {
            let at = nodal.shapes_source.whole();
            push(
                p,
                &at,
                format!("no column \"{}\", which the axes need ({why})", DOFS[d]),
            );
        }
    }
    let modes = select_modes(p, nodal, o);
    let stations = stations(p, nodal, o, &index);
    if !p.is_empty() {
        return None;
    }
    // selected mode number → column
    let col_of: HashMap<u64, usize> = modes
        .iter()
        .enumerate()
        .map(|(c, m)| (m.number, c))
        .collect();
    let known: std::collections::HashSet<u64> = nodal.modes.iter().map(|m| m.number).collect();
    let explicit_deck = o.deck_nodes.is_some() || !rotation;
    // shape rows by (node, mode column)
    let mut rows: Vec<Option<usize>> = vec![None; nodal.nodes.len() * modes.len()];
    for (r, row) in nodal.shapes.iter().enumerate() {
        let col = col_of.get(&row.mode).copied();
        if col.is_none() {
            if o.modes.is_none() && !known.contains(&row.mode) {
                push(
                    p,
                    &nodal.shape_place(row.row),
                    format!(
                        "mode {} has shapes but no frequency: it is not in the modes read",
                        row.mode
                    ),
                );
            }
            continue;
        }
        let Some(&n) = index.get(row.node.as_str()) else {
            if !explicit_deck {
                push(
                    p,
                    &nodal.shape_place(row.row),
                    format!(
                        "node {} has no coordinates: it is not in the nodes read",
                        row.node
                    ),
                );
            }
            continue;
        };
        let slot = &mut rows[n * modes.len() + col.expect("checked")];
        if let Some(first) = *slot {
            push(
                p,
                &nodal.shape_place(row.row),
                format!(
                    "node {} in mode {} is given twice (first at {})",
                    row.node,
                    row.mode,
                    nodal.shape_place(nodal.shapes[first].row).words
                ),
            );
        } else {
            *slot = Some(r);
        }
    }
    for st in &stations {
        for &n in &st.nodes {
            for (c, m) in modes.iter().enumerate() {
                if rows[n * modes.len() + c].is_none() {
                    let at = nodal.shapes_source.whole();
                    push(
                        p,
                        &at,
                        format!(
                            "mode {} has no shape row for deck node {}",
                            m.number, nodal.nodes[n].id
                        ),
                    );
                }
            }
        }
    }
    if !p.is_empty() {
        return None;
    }
    let u = nodal.units.as_ref().unwrap_or(&o.units);
    let mass_normalized = o.mass_normalized || nodal.mass_normalized;
    let shape = |n: usize, c: usize| &nodal.shapes[rows[n * modes.len() + c].expect("checked")].u;
    let mut out_modes = Vec::with_capacity(modes.len());
    for (c, m) in modes.iter().enumerate() {
        let mut heave = Vec::with_capacity(stations.len());
        let mut sway = Vec::with_capacity(stations.len());
        let mut twist = Vec::with_capacity(stations.len());
        for st in &stations {
            match st.nodes[..] {
                [n] => {
                    let s = shape(n, c);
                    heave.push(a.heave(s) * u.length + 0.0);
                    sway.push(a.sway(s) * u.length + 0.0);
                    twist.push(a.twist(s));
                }
                [l, r] => {
                    let (sl, sr) = (shape(l, c), shape(r, c));
                    let spacing = a.across(&nodal.nodes[r].xyz) - a.across(&nodal.nodes[l].xyz);
                    heave.push(0.5 * (a.heave(sl) + a.heave(sr)) * u.length + 0.0);
                    sway.push(0.5 * (a.sway(sl) + a.sway(sr)) * u.length + 0.0);
                    // a rotation θ about span lifts the point at y across
                    // the deck by θ·y; α = −θ (see super::axes)
                    twist.push(-(a.lift(sr) - a.lift(sl)) / spacing + 0.0);
                }
                _ => unreachable!("a station has one node or two"),
            }
        }
        let gm = if mass_normalized {
            u.generalized_mass()
        } else {
            match m.generalized_mass {
                Some(g) => g * u.generalized_mass(),
                None => {
                    push(p, &m.at, format!("mode {} has no generalized mass; give the column generalized_mass, or set \"mass_normalized\": true", m.number));
                    continue;
                }
            }
        };
        let values = heave
            .iter()
            .chain(&sway)
            .chain(&twist)
            .chain([&gm, &m.frequency_hz]);
        if values.into_iter().any(|x| !x.is_finite()) {
            push(p, &m.at, format!("mode {}: a value overflows once converted (check the units and the girder spacing)", m.number));
            continue;
        }
        let mut mo = Map::new();
        mo.insert("name".into(), json!(format!("mode {}", m.number)));
        mo.insert("frequency_hz".into(), json!(m.frequency_hz));
        mo.insert("damping_ratio".into(), json!(o.damping_ratio));
        mo.insert("generalized_mass".into(), json!(gm));
        mo.insert("heave".into(), json!(heave));
        mo.insert("sway".into(), json!(sway));
        mo.insert("torsion".into(), json!(twist));
        out_modes.push(Value::Object(mo));
    }
    if !p.is_empty() {
        return None;
    }
    let xs: Vec<f64> = stations.iter().map(|s| s.x * u.length + 0.0).collect();
    let mut modal = Map::new();
    modal.insert("stations".into(), json!(xs));
    if let Some(d) = &o.derivatives {
        modal.insert("derivatives".into(), json!(d));
    }
    modal.insert("modes".into(), Value::Array(out_modes));
    let mut notes = Vec::new();
    notes.extend(off_line_note(nodal, &stations));
    let deck_nodes: usize = stations.iter().map(|s| s.nodes.len()).sum();
    let report = Report {
        format: o.format.as_str(),
        read: nodal.read.clone(),
        nodes: nodal.nodes.len(),
        deck_nodes,
        modes: modes.iter().map(|m| m.number).collect(),
        axes: a.describe(),
        units: format!(
            "length {} (× {} to m), mass {} (× {} to kg); generalized masses × {}",
            u.length_name,
            u.length,
            u.mass_name,
            u.mass,
            u.generalized_mass()
        ),
        torsion: match &o.torsion {
            Torsion::Rotation => format!("the rotation about the span axis ({})", a.span.name()),
            Torsion::Girders(g) => format!(
                "{} girder pairs: −(lift right − lift left) / spacing",
                g.len()
            ),
        },
        dropped: nodal.dropped.clone(),
        notes,
    };
    Some((Value::Object(modal), report))
}
