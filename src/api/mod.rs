//! JSON-in, JSON-out entry points shared by the command-line program and the
//! WebAssembly binding. [`text`] wraps each in a function of JSON text (the
//! binding only moves strings); [`args`] reads those text arguments.
//! Every function is listed with its input and output in `docs/api.md`.

pub mod args;
pub mod derivative_curves;
pub mod frame_import;
pub mod text;
pub mod uncertainty;

use crate::case::parse_case;
use crate::case::parse_table::parse_table;
use crate::case::reader::{number_array, Problems, Range};
use crate::criterion::scanlan::{self, Outcome};
use crate::derivatives::{theodorsen, Convention, NAMES};
use crate::error::{Error, ErrorCode, Problem};
use crate::result::km_h;
use crate::solver::sweep;
use serde_json::{json, Map, Value};

// Re-exports of the one implementation of each (see the crate's docs: the
// route to an analysis is `crate::analysis`), under the names callers use.
pub use crate::analysis::analyze;
pub use crate::analysis::sensitivity;
pub use uncertainty::{uncertainty_samples, uncertainty_summary};

/// Every problem of a case; empty when it is valid.
pub fn validate(v: &Value) -> Vec<Problem> {
    match parse_case(v) {
        Ok(_) => Vec::new(),
        Err(e) => e.problems,
    }
}

fn convention_arg(s: &str, path: &str) -> Result<Convention, Error> {
    Convention::parse(s).ok_or_else(|| {
        Error::one(
            ErrorCode::InvalidInput,
            path,
            format!("convention \"{s}\" is unknown; expected \"namini1992\" or \"simiu-scanlan\""),
        )
    })
}

/// Theodorsen flat-plate derivatives tabulated at the given reduced
/// velocities U/(NB), as a case-format table in `convention`. In
/// `namini1992` only the paper's nine derivatives exist, so H4* and A4* are
/// left out there.
pub fn theodorsen_table(reduced_velocities: &Value, convention: &str) -> Result<Value, Error> {
    let conv = convention_arg(convention, "/convention")?;
    let mut p = Problems::default();
    let rv = number_array(
        &mut p,
        reduced_velocities,
        "/reduced_velocities",
        "reduced velocity U/(NB)",
        Range::Between(1e-3, 1e4),
    );
    let Some(rv) = rv.filter(|_| p.is_empty()) else {
        return Err(Error { problems: p.list });
    };
    let mut out = Map::new();
    out.insert("reduced_velocity".into(), json!(rv));
    for (idx, name) in NAMES.iter().enumerate() {
        let col: Vec<f64> = rv
            .iter()
            .map(|vr| theodorsen::derivatives(2.0 * std::f64::consts::PI / vr).0[idx])
            .map(|x| Convention::SimiuScanlan.convert(conv, x))
            .collect();
        if conv.defines(name) && col.iter().any(|x| *x != 0.0) {
            out.insert((*name).into(), json!(col));
        }
    }
    Ok(Value::Object(out))
}

/// Convert a case-format table between conventions. A derivative that the
/// target convention lacks (H4*-H6*, P4*-P6*, A4*-A6* in `namini1992`) is an
/// error when it is non-zero, never silently dropped.
pub fn convert_table(table: &Value, from: &str, to: &str) -> Result<Value, Error> {
    let from_c = convention_arg(from, "/from")?;
    let to_c = convention_arg(to, "/to")?;
    let mut p = Problems::default();
    let t = parse_table(&mut p, table, "", from_c);
    let Some(t) = t.filter(|_| p.is_empty()) else {
        return Err(Error { problems: p.list });
    };
    let mut out = Map::new();
    out.insert("reduced_velocity".into(), json!(t.reduced_velocity));
    for (idx, name) in NAMES.iter().enumerate() {
        let Some(col) = &t.columns[idx] else { continue };
        if !to_c.defines(name) {
            if col.iter().any(|x| *x != 0.0) {
                return Err(Error::one(
                    ErrorCode::InvalidInput,
                    format!("/{name}"),
                    format!("derivative {name} is non-zero but the {} convention has no {name}; keep the table in simiu-scanlan", to_c.as_str()),
                ));
            }
            continue;
        }
        let v: Vec<f64> = col
            .iter()
            .map(|x| Convention::SimiuScanlan.convert(to_c, *x))
            .collect();
        out.insert((*name).into(), json!(v));
    }
    Ok(Value::Object(out))
}

/// Scanlan's single-mode criterion alone (no pK-F sweep), per mode of the
/// main structure: `[{mode, velocity_m_s, velocity_km_h, frequency_hz} | null]`.
pub fn scanlan_criterion(v: &Value) -> Result<Value, Error> {
    let case = parse_case(v)?;
    let speeds = sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let sys = case.system(&case.structure, None);
    let out: Vec<Value> = (0..sys.m())
        .map(|i| match scanlan::single_mode(&sys, i, &speeds) {
            Outcome::Flutter(s) => json!({
                "mode": sys.modes[i].name,
                "velocity_m_s": s.velocity,
                "velocity_km_h": km_h(s.velocity),
                "frequency_hz": s.frequency_hz,
            }),
            _ => Value::Null,
        })
        .collect();
    Ok(Value::Array(out))
}

/// The case with every `suspension_bridge` structure (the main one and
/// those of stages) replaced by its equivalent `modal` structure: computed
/// frequencies, generalized masses and shapes at the deck stations
/// (`pkflutter --modes`, JS `bridgeModes`). An error when no structure is a
/// `suspension_bridge`.
pub fn bridge_modes(v: &Value) -> Result<Value, Error> {
    use crate::case::parse_bridge::read;
    use crate::case::set_names::SetNames;
    let case = parse_case(v)?;
    let mut out = v.clone();
    let mut any = false;
    // the main structure's modes are in the parsed case; a stage's are
    // computed again (the case keeps only its modal model)
    let mut replace = |slot: &mut Value, path: &str, main: bool| -> Result<(), Error> {
        let Some(inner) = slot.get("suspension_bridge") else {
            return Ok(());
        };
        let mut p = Problems::default();
        let names = SetNames {
            names: &case.set_names,
        };
        let bridge = read(&mut p, inner, path, &names).ok_or(Error { problems: p.list })?;
        let computed;
        let modes = match &case.structure_modes {
            Some(m) if main => m,
            _ => {
                computed = bridge
                    .modes()
                    .map_err(|e| Error::one(ErrorCode::InvalidInput, path, e.message))?;
                &computed
            }
        };
        let set = &case.set_names[bridge.set];
        *slot = json!({ "modal": modes.modal_json(set, bridge.damping_ratio) });
        any = true;
        Ok(())
    };
    if let Some(s) = out.get_mut("structure") {
        replace(s, "/structure/suspension_bridge", true)?;
    }
    if let Some(stages) = out.get_mut("stages").and_then(Value::as_array_mut) {
        for (i, st) in stages.iter_mut().enumerate() {
            if let Some(s) = st.get_mut("structure") {
                replace(
                    s,
                    &format!("/stages/{i}/structure/suspension_bridge"),
                    false,
                )?;
            }
        }
    }
    if !any {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/structure",
            "the case has no \"suspension_bridge\" structure, so there are no modes to compute; the modes of section, modal and frame structures are given in the case itself",
        ));
    }
    Ok(out)
}
