//! Reading the structure: which of the kinds `section`, `modal`, `frame`
//! and `suspension_bridge` it is, each read by its own reader.

use super::parse_bridge::parse_bridge;
use super::parse_frame::parse_frame;
use super::parse_modal::parse_modal;
use super::parse_section::parse_section;
use super::reader::{Obj, Problems};
use super::set_names::SetNames;
use super::Structure;
use crate::structure::suspension::BridgeModes;
use serde_json::Value;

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
