//! Reading the structure kind `modal`: deck stations, the derivative sets
//! and widths along the deck (one set, or segments), and mode shapes at the
//! stations. A generalized mass that is not given is computed from the
//! masses per length ([`crate::structure::mass`]).

use super::limits::MAX_STATIONS;
use super::parse_modes::{mode_list, parse_header};
use super::ranges::{DECK_WIDTH_M, MAX_MAG};
use super::reader::{number, number_array, show, type_name, Obj, Problems, Range};
use super::set_names::SetNames;
use super::structure_checks::{check_increasing_stations, check_portions, check_unique_names};
use super::{Modal, ModalMode};
use crate::error::{join, ErrorCode};
use crate::structure::mass;
use serde_json::Value;

pub fn parse_modal(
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
    let mut ok = check_increasing_stations(p, &spath, &stations);
    let n = stations.len();
    let width = o.opt_number(
        p,
        "width",
        "deck width of this model in m",
        DECK_WIDTH_M,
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
    let weights = mass::trapezoid_weights(&stations);
    let per_length = match (&mass, &inertia) {
        (Some(Some(mass)), Some(Some(inertia))) => Some(PerLength {
            weights: &weights,
            mass,
            inertia,
        }),
        _ => None,
    };
    let list = mode_list(p, &o)?;
    let mut modes = Vec::new();
    for (i, m) in list.iter().enumerate() {
        let mpath = join(&o.path_of("modes"), i);
        let (mode, mode_ok) = parse_modal_mode(p, m, &mpath, i, n, per_length.as_ref());
        ok &= mode_ok;
        modes.extend(mode);
    }
    let mode_names: Vec<&str> = modes.iter().map(|m| m.header.name.as_str()).collect();
    check_unique_names(p, &o.path_of("modes"), &mode_names);
    if !ok || interval_sets.contains(&usize::MAX) {
        return None;
    }
    let pairs = interval_sets
        .iter()
        .copied()
        .zip(interval_widths.iter().copied());
    if !check_portions(
        p,
        &o.path_of("segments"),
        pairs,
        "segments",
        "round the widths or merge segments",
    ) {
        return None;
    }
    Some(Modal {
        stations,
        interval_sets,
        interval_widths,
        modes,
    })
}

/// Masses per length at the stations, with the trapezoid weights, when both
/// `mass_per_length` and `inertia_per_length` are given and valid.
struct PerLength<'a> {
    weights: &'a [f64],
    mass: &'a [f64],
    inertia: &'a [f64],
}

/// Mode `i` at `mpath` of a model with `n` stations: the mode if it could be
/// read, and false after any problem (a mode can be read and still have
/// one, e.g. in its shape).
fn parse_modal_mode(
    p: &mut Problems,
    m: &Value,
    mpath: &str,
    i: usize,
    n: usize,
    per_length: Option<&PerLength>,
) -> (Option<ModalMode>, bool) {
    let mut ok = true;
    let mkeys = [
        "name",
        "frequency_hz",
        "damping_ratio",
        "generalized_mass",
        "heave",
        "sway",
        "torsion",
    ];
    let Some(mo) = Obj::new(p, m, mpath, "a modal mode", &mkeys) else {
        return (None, false);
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
        p.push(ErrorCode::MissingField, mpath, "the mode has no shape; give at least one of \"heave\", \"sway\", \"torsion\" (values at the stations)");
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
        None => match per_length {
            Some(pl) => {
                let g = mass::generalized_mass(pl.weights, pl.mass, pl.inertia, &shape);
                if g > 0.0 {
                    Some(g)
                } else {
                    p.push(ErrorCode::InvalidInput, mpath, "the generalized mass computed from mass_per_length and inertia_per_length is zero: the mode shape or the mass is all zero");
                    None
                }
            }
            None => {
                p.push(ErrorCode::MissingField, mo.path_of("generalized_mass"), "generalized mass is missing; give \"generalized_mass\" for the mode, or \"mass_per_length\" and \"inertia_per_length\" for the model so that it can be computed");
                None
            }
        },
    };
    match (header, gm) {
        (Some(header), Some(generalized_mass)) => (
            Some(ModalMode {
                header,
                generalized_mass,
                shape,
            }),
            ok,
        ),
        _ => (None, false),
    }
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
            DECK_WIDTH_M,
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
