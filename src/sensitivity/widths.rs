//! Which deck portions have the width B of the case (`deck_width`) by
//! default, and so move with it. The deck width enters the flutter matrix
//! through K = Bω/U and ω = UK/B, and also through every portion whose
//! width is not given (a section model; a modal model without `width`, or
//! a segment without one; a frame member without `width`; every interval
//! of a `suspension_bridge`): d/dB must carry those too, and only those
//! (an explicit width equal to B does not move).

use crate::aero::FlutterSystem;
use crate::case::parse::SetNames;
use crate::case::parse_structure::parse_structure;
use crate::case::reader::Problems;
use crate::case::{Case, Structure};
use serde_json::Value;

/// The main structure's system with the portions of default width kept in
/// groups of their own, and per group whether its width is B by default.
/// The system is that of [`crate::structure::build`] up to the grouping (the same
/// flutter matrix, sums in another order).
pub fn system_by_width(case: &Case, input: &Value) -> (FlutterSystem, Vec<bool>) {
    let b = case.deck_width;
    // widths that follow B are tagged −B (no given width is negative), so
    // that the groups keep them apart from given widths equal to B
    let tag = -b;
    let tagged = match &case.structure {
        Structure::Section(_) => None,
        Structure::Modal(md) if case.structure_modes.is_some() => {
            let mut md = md.clone();
            md.interval_widths.iter_mut().for_each(|w| *w = tag);
            Some(Structure::Modal(md))
        }
        Structure::Modal(_) => {
            // the parser's own rules (model width, segments, the later
            // segment winning), with the default width −B
            let mut p = Problems::default();
            let names = SetNames {
                names: &case.set_names,
            };
            let reread = input
                .get("structure")
                .and_then(|s| parse_structure(&mut p, s, "/structure", &names, tag));
            // (the case was read from `input`, so this does not happen; if
            // it did, widths equal to B would be taken as following it)
            reread.or_else(|| match &case.structure {
                Structure::Modal(md) => {
                    let mut md = md.clone();
                    md.interval_widths
                        .iter_mut()
                        .filter(|w| **w == b)
                        .for_each(|w| *w = tag);
                    Some(Structure::Modal(md))
                }
                _ => None,
            })
        }
        Structure::Frame(f) => {
            let mut f = f.clone();
            let members = input
                .pointer("/structure/frame/members")
                .and_then(Value::as_array);
            for (j, mem) in f.members.iter_mut().enumerate() {
                let given = members
                    .and_then(|m| m.get(j))
                    .and_then(|m| m.get("width"))
                    .is_some_and(|w| !w.is_null());
                if !given {
                    mem.width = tag;
                }
            }
            Some(Structure::Frame(f))
        }
    };
    let Some(tagged) = tagged else {
        let sys = case.system(&case.structure, None);
        let n = sys.groups.len();
        return (sys, vec![true; n]);
    };
    let mut sys = case.system(&tagged, None);
    let follows = sys
        .groups
        .iter_mut()
        .map(|g| {
            let f = g.width == tag;
            if f {
                g.width = b;
            }
            f
        })
        .collect();
    (sys, follows)
}
