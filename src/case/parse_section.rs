//! Reading the structure kind `section`: a section model per unit span.

use super::parse_modes::{mode_list, parse_header};
use super::ranges::MAX_MAG;
use super::reader::{Obj, Problems, Range};
use super::set_names::SetNames;
use super::structure_checks::check_unique_names;
use super::{Dof, Section};
use crate::error::{join, ErrorCode};
use serde_json::Value;

pub fn parse_section(p: &mut Problems, v: &Value, path: &str, names: &SetNames) -> Option<Section> {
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
