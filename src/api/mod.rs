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
use crate::case::parse_sets::read_convention;
use crate::case::parse_table::{abscissa_of, read_case_table};
use crate::case::reader::{number_array, Problems, Range};
use crate::criterion::scanlan::{self, Outcome};
use crate::derivatives::table::polimi_v;
use crate::derivatives::table_convention::polimi_factor;
use crate::derivatives::{theodorsen, Form, Interpolation, TableConvention, NAMES};
use crate::error::{Error, ErrorCode, Problem};
use crate::result::km_h;
use crate::solver::sweep;
use serde_json::{json, Map, Value};

pub use crate::analysis::Options;
pub use uncertainty::{uncertainty_fosm, uncertainty_samples, uncertainty_summary};

/// The result document of the case given as JSON: [`crate::analyze`] with
/// `options`.
pub fn analyze(v: &Value, options: &Options) -> Result<Value, Error> {
    let case = parse_case(v)?;
    crate::analyze(&case, options).map(|run| run.document)
}

/// The result document of the case given as JSON with its `sensitivity`:
/// [`crate::analyze`] with `options`, then
/// [`crate::analysis::add_sensitivity`].
pub fn sensitivity(v: &Value, options: &Options) -> Result<Value, Error> {
    let case = parse_case(v)?;
    let run = crate::analyze(&case, options)?;
    crate::analysis::add_sensitivity(&case, v, run.analysis).map(|(doc, _)| doc)
}

/// The value of the number at `pointer` (a JSON string, at `/pointer`) of
/// the case `v` for which the governing flutter speed meets `target`
/// (`{"margin": M}` or `{"targetSpeed": U}`, U in the case's `wind.unit`;
/// at `/target`): [`crate::analysis::solve_for::solve_for`] with the
/// default run options. `{"parameter", "value", "velocity_m_s", "margin",
/// "iterations", "notes"}` (`notes`: where U_f kinks, in words).
pub fn solve_for(v: &Value, pointer: &Value, target: &Value) -> Result<Value, Error> {
    use crate::analysis::solve_for::{solve_for, Target};
    let Some(pointer) = pointer.as_str() else {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/pointer",
            format!(
                "pointer is {}, expected the JSON pointer of a number of the case, e.g. \"/deck_width\"",
                args::describe(Some(pointer))
            ),
        ));
    };
    let wanted = "expected {\"margin\": M} (M × the design speed) or {\"targetSpeed\": U} (U in the case's wind.unit)";
    let one = |key: &str, make: fn(f64) -> Target| -> Result<Target, Error> {
        match target.get(key).and_then(Value::as_f64) {
            Some(x) => Ok(make(x)),
            None => Err(Error::one(
                ErrorCode::InvalidInput,
                crate::error::join("/target", key),
                format!(
                    "target.{key} is {}, {wanted}",
                    args::describe(target.get(key))
                ),
            )),
        }
    };
    let target = match target.as_object().map(|o| {
        (
            o.len(),
            o.contains_key("margin"),
            o.contains_key("targetSpeed"),
        )
    }) {
        Some((1, true, false)) => one("margin", Target::Margin)?,
        Some((1, false, true)) => one("targetSpeed", Target::Speed)?,
        _ => {
            return Err(Error::one(
                ErrorCode::InvalidInput,
                "/target",
                format!("target is {}, {wanted}", args::describe(Some(target))),
            ))
        }
    };
    let solved = solve_for(v, pointer, target, &Options::default())?;
    let mut doc = solved.to_json();
    if let Value::Object(o) = &mut doc {
        o.insert("notes".into(), json!(solved.notes));
    }
    Ok(doc)
}

/// Every problem of a case; empty when it is valid.
pub fn validate(v: &Value) -> Vec<Problem> {
    match parse_case(v) {
        Ok(_) => Vec::new(),
        Err(e) => e.problems,
    }
}

fn convention_arg(v: &Value, path: &str) -> Result<TableConvention, Error> {
    let mut p = Problems::default();
    read_convention(&mut p, v, path, "convention")
        .filter(|_| p.is_empty())
        .ok_or(Error { problems: p.list })
}

/// Derivative `d`'s cell in convention `to` from its value `x` held
/// internally (`simiu-scanlan`, pkflutter's directions) at reduced velocity
/// `vr`: the inverse of reading the cell ([`TableConvention::cell_factor`],
/// and for `polimi` the relation's q(v), docs/method.md §1). Exact for the
/// signs and the factor 2; one rounding for q.
fn cell_in(to: &TableConvention, d: usize, vr: f64, x: f64) -> f64 {
    let f = to.cell_factor(d);
    match to.form {
        Form::Polimi => (x * f) / polimi_factor(d, polimi_v(vr)).0,
        _ => x / f,
    }
}

/// Theodorsen flat-plate derivatives tabulated at the given reduced
/// velocities U/(NB), as a case-format table in `convention` (a name or a
/// convention object). In `namini1992` only the paper's nine derivatives
/// exist, so H4* and A4* are left out there.
pub fn theodorsen_table(reduced_velocities: &Value, convention: &Value) -> Result<Value, Error> {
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
    for d in 0..NAMES.len() {
        let Some(name) = conv.form.column(d) else {
            continue;
        };
        let col: Vec<f64> = rv
            .iter()
            .map(|&vr| {
                cell_in(
                    &conv,
                    d,
                    vr,
                    theodorsen::derivatives(2.0 * std::f64::consts::PI / vr).0[d],
                )
            })
            .collect();
        if col.iter().any(|x| *x != 0.0) {
            out.insert(name.into(), json!(col));
        }
    }
    Ok(Value::Object(out))
}

/// Convert a case-format table between any two conventions (names or
/// convention objects: form and directions, docs/case-format.md). The
/// abscissa is kept as given (its key, values and row order); each cell is
/// converted row by row through the derivative it stands for at that row,
/// so the conversion is exact at the rows (for `polimi`, whose
/// interpolation and ends differ, only at the rows). A derivative that the
/// target form lacks (H4*-H6*, P4*-P6*, A4*-A6* in `namini1992`) is an
/// error when it is non-zero, never silently dropped.
pub fn convert_table(table: &Value, from: &Value, to: &Value) -> Result<Value, Error> {
    let from_c = convention_arg(from, "/from")?;
    let to_c = convention_arg(to, "/to")?;
    let mut p = Problems::default();
    let t = read_case_table(&mut p, table, "", &from_c);
    let Some(t) = t.filter(|_| p.is_empty()) else {
        return Err(Error { problems: p.list });
    };
    let map = table.as_object().expect("a table that parsed is an object");
    let abscissa = abscissa_of(map).expect("a table that parsed has one abscissa");
    let mut out = Map::new();
    out.insert(abscissa.key.into(), map[abscissa.key].clone());
    let n = t.reduced_velocity.len();
    for (d, col) in t.columns.iter().enumerate() {
        let Some(col) = col else { continue };
        // the values held, stored rows rising in U/(NB)
        let held: Vec<f64> = match t.interpolation {
            Interpolation::Linear => col.clone(),
            Interpolation::Polimi => t
                .reduced_velocity
                .iter()
                .map(|&vr| t.eval_reduced_velocity(vr).values.0[d])
                .collect(),
        };
        let Some(name) = to_c.form.column(d) else {
            if held.iter().any(|x| *x != 0.0) {
                let given = t.origin.names[d];
                return Err(Error::one(
                    ErrorCode::InvalidInput,
                    format!("/{given}"),
                    format!("column {given} (derivative {}) is non-zero but the {} form has no {}; keep the table in simiu-scanlan", NAMES[d], to_c.form.as_str(), NAMES[d]),
                ));
            }
            continue;
        };
        let v: Vec<f64> = (0..n)
            .map(|row| {
                let r = t.origin.case_row(row, n);
                cell_in(&to_c, d, t.reduced_velocity[r], held[r])
            })
            .collect();
        out.insert(name.into(), json!(v));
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
