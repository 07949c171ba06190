//! Reading the structure kind `suspension_bridge` (docs/case-format.md,
//! "suspension_bridge") and computing its modes, which become a `modal`
//! structure ([`crate::structure::suspension`]).

use super::limits::MAX_MODES;
use super::ranges::FREQUENCY_HZ;
use super::reader::{show, Obj, Problems, Range};
use super::set_names::SetNames;
use super::Modal;
use crate::error::ErrorCode;
use crate::structure::suspension::{Bridge, BridgeModes, Family};
use serde_json::Value;

/// Fields of `suspension_bridge`.
pub const KEYS: [&str; 11] = [
    "span",
    "sag",
    "hanger_length_mid",
    "cable_spacing",
    "cable",
    "deck",
    "modes",
    "damping_ratio",
    "elements",
    "derivatives",
    "gravity",
];

/// Elements along the span: range and default.
pub const ELEMENTS: (usize, usize, usize) = (8, 400, 100);
/// Modes per family: at most `elements / ELEMENTS_PER_MODE` (each half-wave
/// of the highest mode spans at least 4 elements).
pub const ELEMENTS_PER_MODE: usize = 4;
/// Sag over span: accepted range.
pub const SAG_RATIO: (f64, f64) = (0.001, 0.25);

/// Generalized masses a modal mode accepts (so that `--modes` reads back).
const GENERALIZED_MASS: Range = Range::Between(1e-12, MAX);

/// A stiffness or mass bound: general cap of the case format.
const MAX: f64 = super::reader::MAX_MAGNITUDE;

/// Parse the bridge at `path` and compute its modes: the modal model and
/// the modes (for the result's `structure_modes`).
pub fn parse_bridge(
    p: &mut Problems,
    v: &Value,
    path: &str,
    names: &SetNames,
    deck_width: f64,
) -> Option<(Modal, BridgeModes)> {
    let bridge = read(p, v, path, names)?;
    let modes = match bridge.modes() {
        Ok(m) => m,
        Err(e) => {
            p.push(
                ErrorCode::InvalidInput,
                format!("{path}/deck"),
                format!(
                    "the bridge has no {} modes: {}",
                    e.family.as_str(),
                    e.message
                ),
            );
            return None;
        }
    };
    let mut ok = true;
    for (i, m) in modes.modes.iter().enumerate() {
        if let Err(expected) = FREQUENCY_HZ.check(m.frequency_hz) {
            p.push(
                ErrorCode::InvalidInput,
                format!("{path}/modes"),
                format!("computed mode {} (number {}) has frequency {} Hz, outside what the flutter analysis accepts ({expected}); check the parameters' units", m.name, i + 1, m.frequency_hz),
            );
            ok = false;
        }
        if let Err(expected) = GENERALIZED_MASS.check(m.generalized_mass) {
            p.push(
                ErrorCode::InvalidInput,
                format!("{path}/deck"),
                format!("computed mode {} has generalized mass {:e}, outside what a modal structure accepts ({expected}); check the masses' units", m.name, m.generalized_mass),
            );
            ok = false;
        }
    }
    ok.then(|| {
        (
            modes.modal(bridge.set, deck_width, bridge.damping_ratio),
            modes,
        )
    })
}

/// The bridge's parameters, checked: each part by its own reader, in the
/// order of docs/case-format.md (the problems are listed in that order).
pub fn read(p: &mut Problems, v: &Value, path: &str, names: &SetNames) -> Option<Bridge> {
    let o = Obj::new(p, v, path, "the suspension bridge", &KEYS)?;
    let (span, sag) = read_span_and_sag(p, &o);
    let (modes, elements) = read_modes_and_elements(p, &o);
    let needs = Needs::of(modes);
    let (hanger, spacing) = read_lengths(p, &o, needs);
    let [area, modulus, cable_mass] = read_cable(p, &o);
    let deck = read_deck(p, &o, needs);
    let damping = o.req_number(
        p,
        "damping_ratio",
        "mechanical damping ratio of every mode (fraction of critical, e.g. 0.005 for 0.5 %)",
        Range::BetweenExclusiveHigh(0.0, 1.0),
    );
    let set = o
        .req(p, "derivatives", "derivative set of the deck")
        .and_then(|s| names.lookup(p, s, &o.path_of("derivatives")));
    let gravity = o.opt_number(
        p,
        "gravity",
        "gravitational acceleration g in m/s²",
        Range::Between(0.1, 100.0),
        9.81,
    );
    Some(Bridge {
        span: span?,
        sag: sag?,
        hanger_length_mid: hanger?,
        cable_spacing: spacing?,
        cable_area: area?,
        cable_modulus: modulus?,
        cable_mass: cable_mass?,
        deck_mass: deck[0]?,
        deck_inertia: deck[1]?,
        ei_vertical: deck[2]?,
        ei_lateral: deck[3]?,
        gj: deck[4]?,
        ei_warping: deck[5]?,
        modes: modes?,
        damping_ratio: damping?,
        elements: elements?,
        set: set?,
        gravity: gravity?,
    })
}

/// Which families of modes are asked for: a parameter only they need is
/// then required.
#[derive(Clone, Copy)]
struct Needs {
    vertical: bool,
    torsional: bool,
    lateral: bool,
}

impl Needs {
    fn of(modes: Option<[usize; 3]>) -> Needs {
        let [vertical, torsional, lateral] = modes.unwrap_or([0; 3]).map(|c| c > 0);
        Needs {
            vertical,
            torsional,
            lateral,
        }
    }
}

/// `span` and `sag`, the sag within [`SAG_RATIO`] of the span.
fn read_span_and_sag(p: &mut Problems, o: &Obj) -> (Option<f64>, Option<f64>) {
    let span = o.req_number(
        p,
        "span",
        "span L between the towers in m",
        Range::Between(10.0, 1e4),
    );
    let sag = o.req_number(p, "sag", "cable sag d at mid-span in m", Range::Positive);
    let sag = match (span, sag) {
        (Some(l), Some(d)) if d < SAG_RATIO.0 * l || d > SAG_RATIO.1 * l => {
            p.push(
                ErrorCode::InvalidInput,
                o.path_of("sag"),
                format!(
                    "cable sag d is {d} m, {} times the span {l} m; expected from {} to {} times the span ({} to {} m)",
                    d / l,
                    SAG_RATIO.0,
                    SAG_RATIO.1,
                    SAG_RATIO.0 * l,
                    SAG_RATIO.1 * l
                ),
            );
            None
        }
        (_, d) => d,
    };
    (span, sag)
}

/// `modes` per family and `elements`, enough elements for the highest mode
/// of each family ([`ELEMENTS_PER_MODE`]).
fn read_modes_and_elements(p: &mut Problems, o: &Obj) -> (Option<[usize; 3]>, Option<usize>) {
    let modes = parse_modes(p, o);
    let elements = integer(
        p,
        o,
        "elements",
        "number of finite elements along the span",
        ELEMENTS,
    );
    if let (Some(e), Some(m)) = (elements, modes) {
        for (f, c) in Family::ALL.iter().zip(m) {
            if c * ELEMENTS_PER_MODE > e {
                p.push(ErrorCode::InvalidInput, format!("{}/{}", o.path_of("modes"), f.as_str()), format!("{c} {} modes requested but {e} elements support at most {} (each half-wave needs {ELEMENTS_PER_MODE} elements); increase \"elements\" or ask for fewer modes", f.as_str(), e / ELEMENTS_PER_MODE));
            }
        }
    }
    (modes, elements)
}

/// `hanger_length_mid` (required for lateral modes) and `cable_spacing`
/// (for torsional ones); 0 when not needed and absent.
fn read_lengths(p: &mut Problems, o: &Obj, needs: Needs) -> (Option<f64>, Option<f64>) {
    let length = |p: &mut Problems, key: &str, what: &str, needed: bool| {
        let range = Range::Between(0.01, 1e3);
        if needed {
            o.req_number(p, key, what, range)
        } else {
            o.opt_number(p, key, what, range, 0.0)
        }
    };
    let hanger = length(
        p,
        "hanger_length_mid",
        "hanger length at mid-span in m (needed for lateral modes)",
        needs.lateral,
    );
    let spacing = length(
        p,
        "cable_spacing",
        "distance between the two cables in m (needed for torsional modes)",
        needs.torsional,
    );
    (hanger, spacing)
}

/// `cable`: area, modulus and mass per length of one cable.
fn read_cable(p: &mut Problems, o: &Obj) -> [Option<f64>; 3] {
    let cable = o.req(p, "cable", "the main cables").and_then(|c| {
        Obj::new(
            p,
            c,
            &o.path_of("cable"),
            "the cable",
            &["area", "modulus", "mass_per_length"],
        )
    });
    let Some(c) = &cable else {
        return [None; 3];
    };
    [
        c.req_number(
            p,
            "area",
            "cross-section area of one cable in m²",
            Range::Between(1e-6, 100.0),
        ),
        c.req_number(
            p,
            "modulus",
            "elastic modulus of the cable in Pa",
            Range::Between(1e6, 1e13),
        ),
        c.req_number(
            p,
            "mass_per_length",
            "mass per length of one cable in kg/m",
            Range::Between(0.01, 1e6),
        ),
    ]
}

/// `deck`: mass and inertia per length and the four stiffnesses, in the
/// order of `DECK_KEYS`; a stiffness only some family needs is required
/// when that family is asked for, else 0 by default.
fn read_deck(p: &mut Problems, o: &Obj, needs: Needs) -> [Option<f64>; 6] {
    const DECK_KEYS: [&str; 6] = [
        "mass_per_length",
        "inertia_per_length",
        "ei_vertical",
        "ei_lateral",
        "gj",
        "ei_warping",
    ];
    let deck = o
        .req(p, "deck", "the deck")
        .and_then(|d| Obj::new(p, d, &o.path_of("deck"), "the deck", &DECK_KEYS));
    let mut out = [None; 6];
    let Some(d) = &deck else {
        return out;
    };
    let spec: [(&str, Range, bool); 6] = [
        (
            "deck mass per length in kg/m",
            Range::Between(1.0, 1e7),
            true,
        ),
        (
            "deck mass moment of inertia per length in kg·m²/m",
            Range::Between(1e-3, MAX),
            needs.torsional,
        ),
        (
            "deck vertical bending stiffness EI in N·m²",
            Range::Between(0.0, MAX),
            needs.vertical,
        ),
        (
            "deck lateral bending stiffness EI in N·m²",
            Range::Between(0.0, MAX),
            needs.lateral,
        ),
        (
            "deck St Venant torsional stiffness GJ in N·m²",
            Range::Between(0.0, MAX),
            needs.torsional,
        ),
        (
            "deck warping stiffness EI_w in N·m⁴",
            Range::Between(0.0, MAX),
            false,
        ),
    ];
    for (k, (key, (what, range, required))) in DECK_KEYS.iter().zip(spec).enumerate() {
        out[k] = if required {
            d.req_number(p, key, what, range)
        } else {
            d.opt_number(p, key, what, range, 0.0)
        };
    }
    out
}

/// `modes`: `{"vertical", "torsional", "lateral"}`, each a count ≥ 0
/// (absent 0), 1 to 48 in all.
fn parse_modes(p: &mut Problems, o: &Obj) -> Option<[usize; 3]> {
    let path = o.path_of("modes");
    let v = o.req(p, "modes", "modes per family")?;
    let keys = Family::ALL.map(Family::as_str);
    let mo = Obj::new(p, v, &path, "modes per family", &keys)?;
    let mut out = [Some(0); 3];
    for (i, key) in keys.iter().enumerate() {
        if mo.has(key) {
            out[i] = integer(
                p,
                &mo,
                key,
                &format!("number of {key} modes"),
                (0, MAX_MODES, 0),
            );
        }
    }
    let out = [out[0]?, out[1]?, out[2]?];
    let total: usize = out.iter().sum();
    if total == 0 {
        p.push(ErrorCode::InvalidInput, path, "no modes requested; give at least one of \"vertical\", \"torsional\", \"lateral\" above zero");
        return None;
    }
    if total > MAX_MODES {
        p.push(
            ErrorCode::TooLarge,
            path,
            format!("{total} modes requested; at most {MAX_MODES} are supported"),
        );
        return None;
    }
    Some(out)
}

/// An optional whole number in `lo..=hi` (default `def`).
fn integer(
    p: &mut Problems,
    o: &Obj,
    key: &str,
    what: &str,
    (lo, hi, def): (usize, usize, usize),
) -> Option<usize> {
    let range = Range::Between(lo as f64, hi as f64);
    let x = o.opt_number(p, key, what, range, def as f64)?;
    if x.fract() != 0.0 {
        p.push(
            ErrorCode::InvalidInput,
            o.path_of(key),
            format!(
                "{what} is {}, expected a whole number from {lo} to {hi}",
                o.get(key).map_or_else(|| x.to_string(), show)
            ),
        );
        return None;
    }
    Some(x as usize)
}
