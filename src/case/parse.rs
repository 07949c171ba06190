//! Reading a case from JSON: the top level, angles of incidence and
//! stages; the derivative sets ([`super::parse_sets`]), the wind
//! ([`super::parse_wind`]) and the structures ([`super::parse_structure`])
//! have their own readers. Every problem is collected with its JSON pointer.

use super::limits::*;
use super::parse_sets::{parse_convention, parse_sets};
use super::parse_structure::{parse_structure, parse_structure_with_modes};
use super::parse_wind::parse_wind;
use super::ranges::DECK_WIDTH_M;
use super::reader::{number, show, type_name, Obj, Problems, Range};
use super::types::{Case, Incidence, Stage};
use crate::aero::AeroDamping;
use crate::error::{join, Error, ErrorCode};
use crate::solver::Method;
use serde_json::Value;

/// Paths kept for the callers that name them here.
pub use super::set_names::SetNames;

const TOP_KEYS: &[&str] = &[
    "$schema",
    "name",
    "description",
    "air_density",
    "deck_width",
    "derivative_convention",
    "derivatives",
    "structure",
    "wind",
    "method",
    "aerodynamic_damping",
    "incidence",
    "design_speed",
    "stages",
    "uncertainty",
];

/// Parse case text (JSON). Invalid JSON gives `invalid_json` with the line
/// and column.
pub fn parse_case_text(text: &str) -> Result<Case, Error> {
    // a UTF-8 byte-order mark (as some Windows editors write) is not content
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(Error::one(
            ErrorCode::InvalidJson,
            "",
            "the case is empty; expected a JSON object such as those in examples/",
        ));
    }
    let v: Value = serde_json::from_str(text).map_err(|e| {
        Error::one(
            ErrorCode::InvalidJson,
            "",
            format!(
                "the case is not valid JSON: {} (line {}, column {})",
                e,
                e.line(),
                e.column()
            ),
        )
    })?;
    parse_case(&v)
}
/// Parse and validate a case. All problems found are returned together.
pub fn parse_case(v: &Value) -> Result<Case, Error> {
    let mut p = Problems::default();
    let case = parse_inner(&mut p, v);
    match case {
        Some(c) if p.is_empty() => Ok(c),
        _ => {
            if p.is_empty() {
                p.push(ErrorCode::InvalidInput, "", "the case is invalid");
            }
            Err(p.into_error())
        }
    }
}

fn parse_inner(p: &mut Problems, v: &Value) -> Option<Case> {
    let top = Obj::new(p, v, "", "the case", TOP_KEYS)?;
    let name = top
        .opt_str(p, "name", "case name")
        .flatten()
        .map(str::to_string);
    top.opt_str(p, "description", "description");
    let air_density = top.opt_number(
        p,
        "air_density",
        "air density in kg/m³",
        Range::Between(0.01, 10.0),
        1.25,
    );
    let deck_width = top.req_number(p, "deck_width", "deck width B in m", DECK_WIDTH_M);
    let convention = parse_convention(p, top.get("derivative_convention"));
    let (set_names, sets) = parse_sets(p, &top, convention, top.has("derivative_convention"));
    let names = SetNames { names: &set_names };
    let structure = top.req(p, "structure", "structure").and_then(|s| {
        parse_structure_with_modes(p, s, "/structure", &names, deck_width.unwrap_or(1.0))
    });
    let (structure, structure_modes) = match structure {
        Some((s, modes)) => (Some(s), modes),
        None => (None, None),
    };
    let wind = top
        .req(p, "wind", "wind range")
        .and_then(|w| parse_wind(p, w));
    let method = match top.opt_str(p, "method", "method").flatten() {
        None => Some(Method::Pkf),
        Some(other) => Method::parse(other).or_else(|| {
            p.push(
                ErrorCode::InvalidInput,
                "/method",
                format!("method \"{other}\" is unknown; expected \"pkf\" (the paper's determinant iteration) or \"eigen\""),
            );
            None
        }),
    };
    let aerodynamic_damping = match top.opt_str(p, "aerodynamic_damping", "aerodynamic damping").flatten() {
        None => Some(AeroDamping::Harmonic),
        Some(name) => AeroDamping::parse(name).or_else(|| {
            p.push(
                ErrorCode::InvalidInput,
                "/aerodynamic_damping",
                format!("aerodynamic damping \"{name}\" is unknown; expected \"harmonic\" (the damping forces of harmonic motion, the paper's eqs. 13-14) or \"complex\" (on the velocity of the decaying motion, the complex root)"),
            );
            None
        }),
    };
    let incidence = match top.get("incidence") {
        None => Some(Vec::new()),
        Some(list) => parse_incidence(p, list, &names),
    };
    let design_speed = match top.get("design_speed") {
        None => None,
        Some(d) => number(
            p,
            d,
            "/design_speed",
            "design wind speed (in the unit of wind.unit)",
            Range::Positive,
        )
        .and_then(|x| {
            if (MIN_SPEED..=MAX_SPEED).contains(&x) {
                Some(x)
            } else {
                p.push(
                    ErrorCode::InvalidInput,
                    "/design_speed",
                    format!("design wind speed (in the unit of wind.unit) is {}, expected a positive speed from {MIN_SPEED} to {MAX_SPEED} (the same lowest speed as wind.u_min)", show(d)),
                );
                None
            }
        })
        .map(|x| x * wind.map_or(1.0, |w| w.unit.to_m_s())),
    };
    let stages = match top.get("stages") {
        None => Some(Vec::new()),
        Some(list) => parse_stages(p, list, &names, deck_width.unwrap_or(1.0)),
    };
    let uncertainty = super::uncertainty::parse_uncertainty(p, top.get("uncertainty"));
    Some(Case {
        name,
        air_density: air_density?,
        deck_width: deck_width?,
        convention,
        set_names,
        sets: sets?,
        structure: structure?,
        structure_modes,
        wind: wind?,
        method: method?,
        aerodynamic_damping: aerodynamic_damping?,
        incidence: incidence?,
        design_speed,
        stages: stages?,
        source: uncertainty
            .is_some()
            .then(|| std::sync::Arc::new(v.clone())),
        uncertainty,
    })
}

fn parse_incidence(p: &mut Problems, v: &Value, names: &SetNames) -> Option<Vec<Incidence>> {
    let Some(items) = v.as_array() else {
        p.push(
            ErrorCode::InvalidInput,
            "/incidence",
            format!(
                "incidence is {} ({}), expected an array of {{\"angle_deg\", \"derivatives\"}}",
                show(v),
                type_name(v)
            ),
        );
        return None;
    };
    if items.len() > MAX_ANGLES {
        p.push(
            ErrorCode::TooLarge,
            "/incidence",
            format!("{} angles of incidence; at most {MAX_ANGLES}", items.len()),
        );
        return None;
    }
    let mut out = Vec::new();
    let mut ok = true;
    for (i, item) in items.iter().enumerate() {
        let path = join("/incidence", i);
        let Some(o) = Obj::new(
            p,
            item,
            &path,
            "an angle of incidence",
            &["angle_deg", "derivatives"],
        ) else {
            ok = false;
            continue;
        };
        let angle = o.req_number(
            p,
            "angle_deg",
            "angle of incidence in degrees",
            Range::Between(-90.0, 90.0),
        );
        let set = o
            .req(p, "derivatives", "derivative set of this angle")
            .and_then(|s| names.lookup(p, s, &o.path_of("derivatives")));
        match (angle, set) {
            (Some(angle_deg), Some(set)) => out.push(Incidence { angle_deg, set }),
            _ => ok = false,
        }
    }
    ok.then_some(out)
}

fn parse_stages(
    p: &mut Problems,
    v: &Value,
    names: &SetNames,
    deck_width: f64,
) -> Option<Vec<Stage>> {
    let Some(items) = v.as_array() else {
        p.push(
            ErrorCode::InvalidInput,
            "/stages",
            format!(
                "stages is {} ({}), expected an array of {{\"name\", \"structure\"}}",
                show(v),
                type_name(v)
            ),
        );
        return None;
    };
    if items.len() > MAX_STAGES {
        p.push(
            ErrorCode::TooLarge,
            "/stages",
            format!("{} stages; at most {MAX_STAGES}", items.len()),
        );
        return None;
    }
    let mut out = Vec::new();
    let mut ok = true;
    for (i, item) in items.iter().enumerate() {
        let path = join("/stages", i);
        let Some(o) = Obj::new(
            p,
            item,
            &path,
            "a construction stage",
            &["name", "structure"],
        ) else {
            ok = false;
            continue;
        };
        let name = o
            .opt_str(p, "name", "stage name")
            .flatten()
            .map(str::to_string)
            .unwrap_or_else(|| format!("stage {}", i + 1));
        let s = o
            .req(p, "structure", "structure of this stage")
            .and_then(|s| parse_structure(p, s, &o.path_of("structure"), names, deck_width));
        match s {
            Some(structure) => out.push(Stage { name, structure }),
            None => ok = false,
        }
    }
    ok.then_some(out)
}
