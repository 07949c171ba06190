//! Flutter-derivative curves of a case's sets, for plotting: every value
//! comes from the evaluation the solver uses ([`Source::eval_reduced_velocity`]:
//! the tables' linear inter- and extrapolation in U/(NB), as the paper's
//! program LEAF, Namini et al. 1992 step 7; Theodorsen's flat plate;
//! quasi-steady theory, docs/method.md §6), never from a copy of it.
//!
//! Only what the curves need is read, so that a case being edited can be
//! plotted: `derivatives` and `derivative_convention`, and, only where they
//! are valid, `deck_width`, `wind` and the main structure's mode
//! frequencies, for the reduced velocities the wind range reaches. Problems
//! elsewhere in the case are ignored.

use crate::case::parse_sets::{parse_convention, parse_set};
use crate::case::parse_wind::parse_wind;
use crate::case::ranges::{DECK_WIDTH_M, FREQUENCY_HZ};
use crate::case::reader::{number, number_array, show, type_name, Problems, Range};
use crate::derivatives::{Convention, Interpolation, Source, TableConvention, NAMES};
use crate::error::{join, Error, ErrorCode};
use serde_json::{json, Map, Value};

/// Option names of [`CurveOptions::read`].
pub const OPTION_KEYS: [&str; 3] = ["set", "reduced_velocities", "points"];

/// Default number of evenly spaced points of the default grid.
pub const DEFAULT_POINTS: usize = 100;

/// Most points of a grid (given or default).
pub const MAX_POINTS: usize = 10_000;

/// Range of reduced velocities U/(NB) evaluated (as `theodorsen_table`).
const REDUCED_VELOCITY: Range = Range::Between(1e-3, 1e4);

/// Span plotted for a set that is not a table when the case does not give
/// the reached range (no valid deck width, wind or frequencies).
const FALLBACK_SPAN: (f64, f64) = (1.0, 16.0);

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveOptions {
    /// Only this set (default: every set, in the case's order).
    pub set: Option<String>,
    /// The reduced velocities U/(NB) to evaluate at (default: the grid of
    /// [`derivative_curves`]).
    pub reduced_velocities: Option<Vec<f64>>,
    /// Evenly spaced points of the default grid.
    pub points: usize,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            set: None,
            reduced_velocities: None,
            points: DEFAULT_POINTS,
        }
    }
}

impl CurveOptions {
    /// Read `{set?, reduced_velocities?, points?}` (problems at
    /// `/options/...`; unknown keys are the caller's to reject, see
    /// [`OPTION_KEYS`]).
    pub fn read(options: &Map<String, Value>) -> Result<Self, Error> {
        let mut p = Problems::default();
        let mut out = CurveOptions::default();
        match options.get("set") {
            None | Some(Value::Null) => {}
            Some(Value::String(s)) => out.set = Some(s.clone()),
            Some(other) => p.push(
                ErrorCode::InvalidInput,
                "/options/set",
                format!(
                    "set is {} ({}), expected the name of a derivative set of the case",
                    show(other),
                    type_name(other)
                ),
            ),
        }
        if let Some(v) = options.get("reduced_velocities").filter(|v| !v.is_null()) {
            let path = "/options/reduced_velocities";
            let rv = number_array(&mut p, v, path, "reduced velocity U/(NB)", REDUCED_VELOCITY);
            match rv {
                Some(rv) if rv.is_empty() => p.push(
                    ErrorCode::InvalidInput,
                    path,
                    "reduced_velocities is empty; give at least one U/(NB), or leave it out for the default grid",
                ),
                Some(rv) if rv.len() > MAX_POINTS => p.push(
                    ErrorCode::TooLarge,
                    path,
                    format!("{} reduced velocities given; at most {MAX_POINTS}", rv.len()),
                ),
                Some(rv) => out.reduced_velocities = Some(rv),
                None => {}
            }
        }
        if let Some(v) = options.get("points").filter(|v| !v.is_null()) {
            let path = "/options/points";
            let what = "points (of the default grid)";
            let range = Range::Between(2.0, MAX_POINTS as f64);
            if let Some(n) = number(&mut p, v, path, what, range) {
                if n.fract() != 0.0 {
                    p.push(
                        ErrorCode::InvalidInput,
                        path,
                        format!("points is {n}, expected a whole number from 2 to {MAX_POINTS}"),
                    );
                } else if out.reduced_velocities.is_some() {
                    p.push(
                        ErrorCode::InvalidInput,
                        path,
                        "points sets the default grid, but reduced_velocities is given; give one of them",
                    );
                } else {
                    out.points = n as usize;
                }
            }
        }
        if p.is_empty() {
            Ok(out)
        } else {
            Err(Error { problems: p.list })
        }
    }
}

/// The curves of the case's derivative sets (docs/api.md):
///
/// `{"convention": the case's convention (its name, or the object with
/// every field) or null, "reached": [lo, hi] | null, "sets": [{"set",
/// "kind", "form", "convention", "directions", "reduced_velocity",
/// "table_range", "derivatives": [{"name", "values", "extrapolated"}],
/// "tabulated"}]}`.
///
/// The values are Scanlan derivatives in the convention (`namini1992` or
/// `simiu-scanlan`) and the directions (`{heave, sway, twist}`) the case's
/// tables are given in, so a table's own cells come back as given (a
/// `polimi` table's as the Scanlan derivatives of the Polimi relation, in
/// `simiu-scanlan`, at its rows; docs/method.md §1); `form` is the table's
/// (`scanlan`, `namini1992`, `polimi`), null for a computed set.
///
/// `reached` is the span of U/(NB) the wind range reaches, lo = u_min/(f_max·B),
/// hi = u_max/(f_min·B) over the main structure's modes (null unless the
/// deck width, the wind range and at least one frequency are valid). The
/// default grid of a set is `points` evenly spaced U/(NB) over the union of
/// the table's range (tables) and `reached` (or 1 to 16 when a set that is
/// not a table has no reached range), clamped to [0.001, 10000], plus a
/// table's tabulated points, sorted.
pub fn derivative_curves(case: &Value, options: &CurveOptions) -> Result<Value, Error> {
    let Some(top) = case.as_object() else {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "",
            format!(
                "the case is {} ({}), expected an object",
                show(case),
                type_name(case)
            ),
        ));
    };
    let present = |key: &str| top.get(key).filter(|v| !v.is_null());
    let mut convention_problems = Problems::default();
    let convention = parse_convention(&mut convention_problems, present("derivative_convention"));
    let sets = selected_sets(top, options.set.as_deref())?;
    let mut p = Problems::default();
    let mut parsed = Vec::with_capacity(sets.len());
    let mut table_needs_convention = false;
    for (name, spec) in &sets {
        let path = join("/derivatives", name);
        let given = present("derivative_convention").is_some();
        match parse_set(&mut p, spec, &path, convention, given) {
            Some(s) => parsed.push((name.as_str(), s)),
            None => table_needs_convention |= spec.get("table").is_some() && convention.is_none(),
        }
    }
    if parsed.len() < sets.len() {
        let mut problems = Vec::new();
        if table_needs_convention {
            problems.extend(convention_problems.list);
        }
        problems.extend(p.list);
        if problems.is_empty() {
            problems.push(crate::error::Problem::new(
                ErrorCode::InvalidInput,
                "/derivatives",
                "a derivative set could not be read",
            ));
        }
        return Err(Error { problems });
    }
    let reached = reached_span(top);
    let mut out_sets = Vec::with_capacity(parsed.len());
    for (name, source) in &parsed {
        out_sets.push(curves_of(name, source, convention, reached, options)?);
    }
    Ok(json!({
        "convention": convention.map(|c| c.to_json()),
        "reached": reached.map(|(lo, hi)| vec![lo, hi]),
        "sets": out_sets,
    }))
}

/// (name, set JSON) of the sets asked for.
fn selected_sets<'a>(
    top: &'a Map<String, Value>,
    only: Option<&str>,
) -> Result<Vec<(&'a String, &'a Value)>, Error> {
    let Some(v) = top.get("derivatives").filter(|v| !v.is_null()) else {
        return Err(Error::one(
            ErrorCode::MissingField,
            "/derivatives",
            "derivative sets (\"derivatives\") are required but missing",
        ));
    };
    let Some(map) = v.as_object() else {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "/derivatives",
            format!(
                "derivatives is {} ({}), expected an object of named sets",
                show(v),
                type_name(v)
            ),
        ));
    };
    let Some(only) = only else {
        return Ok(map.iter().collect());
    };
    match map.get_key_value(only) {
        Some(kv) => Ok(vec![kv]),
        None => {
            let names: Vec<String> = map.keys().map(|k| format!("\"{k}\"")).collect();
            Err(Error::one(
                ErrorCode::UnknownReference,
                "/options/set",
                format!(
                    "derivative set \"{only}\" is not in the case; its sets are {}",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    }
                ),
            ))
        }
    }
}

/// Reduced velocities the wind range reaches: (u_min/(f_max·B),
/// u_max/(f_min·B)), when deck width, wind and some frequency are valid.
fn reached_span(top: &Map<String, Value>) -> Option<(f64, f64)> {
    let mut scratch = Problems::default();
    let b = number(
        &mut scratch,
        top.get("deck_width")?,
        "/deck_width",
        "deck width",
        DECK_WIDTH_M,
    )?;
    let wind = parse_wind(&mut scratch, top.get("wind")?)?;
    if !scratch.is_empty() {
        return None;
    }
    let structure = top.get("structure")?.as_object()?;
    let frequencies = match structure.get("suspension_bridge") {
        Some(bridge) => bridge_frequencies(top, bridge)?,
        None => given_frequencies(structure)?,
    };
    let f_min = frequencies.iter().copied().reduce(f64::min)?;
    let f_max = frequencies.iter().copied().reduce(f64::max)?;
    Some((wind.u_min / (f_max * b), wind.u_max / (f_min * b)))
}

/// The computed frequencies of a valid `suspension_bridge`.
fn bridge_frequencies(top: &Map<String, Value>, bridge: &Value) -> Option<Vec<f64>> {
    let mut scratch = Problems::default();
    let names: Vec<String> = top
        .get("derivatives")?
        .as_object()?
        .keys()
        .cloned()
        .collect();
    let set_names = crate::case::set_names::SetNames { names: &names };
    let b = crate::case::parse_bridge::read(&mut scratch, bridge, "", &set_names)?;
    let modes = b.modes().ok()?;
    Some(modes.modes.iter().map(|m| m.frequency_hz).collect())
}

/// The frequencies given in a section, modal or frame structure.
fn given_frequencies(structure: &Map<String, Value>) -> Option<Vec<f64>> {
    let inner = ["section", "modal", "frame"]
        .iter()
        .find_map(|k| structure.get(*k).and_then(Value::as_object))?;
    let frequencies = inner
        .get("modes")?
        .as_array()?
        .iter()
        .filter_map(|m| m.get("frequency_hz")?.as_f64())
        .filter(|f| FREQUENCY_HZ.check(*f).is_ok())
        .collect();
    Some(frequencies)
}

/// `points` evenly spaced values over `span`, with `extra` added, sorted,
/// without repeats.
fn grid((lo, hi): (f64, f64), points: usize, extra: &[f64]) -> Vec<f64> {
    let clamp = |x: f64| x.clamp(1e-3, 1e4);
    let (lo, hi) = (clamp(lo), clamp(hi));
    let n = points.max(2);
    let mut out: Vec<f64> = (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .chain(extra.iter().copied())
        .collect();
    crate::sort::sort_by(&mut out, f64::total_cmp);
    out.dedup();
    out
}

fn union(a: (f64, f64), b: Option<(f64, f64)>) -> (f64, f64) {
    b.map_or(a, |b| (a.0.min(b.0), a.1.max(b.1)))
}

/// The curves of one set.
fn curves_of(
    name: &str,
    source: &Source,
    case_convention: Option<TableConvention>,
    reached: Option<(f64, f64)>,
    options: &CurveOptions,
) -> Result<Value, Error> {
    let shown = case_convention.unwrap_or(TableConvention::from(Convention::SimiuScanlan));
    let (kind, convention, table) = match source {
        Source::Table(t) => ("table", shown.form.reference(), Some(t)),
        Source::Theodorsen => ("theodorsen", shown.form.reference(), None),
        // quasi-steady theory gives H5*, P5*, A5*, which namini1992 lacks
        Source::QuasiSteady(_) => ("quasi_steady", Convention::SimiuScanlan, None),
    };
    let directions = shown.directions;
    let rv = match (&options.reduced_velocities, table) {
        (Some(rv), _) => rv.clone(),
        (None, Some(t)) => grid(
            union(t.range(), reached),
            options.points,
            &t.reduced_velocity,
        ),
        (None, None) => grid(reached.unwrap_or(FALLBACK_SPAN), options.points, &[]),
    };
    let evaluated: Vec<_> = rv
        .iter()
        .map(|&x| source.eval_reduced_velocity(x))
        .collect();
    let extrapolated: Vec<bool> = evaluated.iter().map(|e| e.extrapolated).collect();
    // from `simiu-scanlan` in pkflutter's directions to the shown values
    let to =
        |d: usize, x: f64| directions.sign(d) * Convention::SimiuScanlan.convert(convention, x);
    let mut derivatives = Vec::new();
    for (idx, d) in NAMES.iter().enumerate() {
        let values: Vec<f64> = evaluated.iter().map(|e| to(idx, e.values.0[idx])).collect();
        let present = match table {
            Some(t) => t.columns[idx].is_some(),
            None => convention.defines(d) && values.iter().any(|x| *x != 0.0),
        };
        if !present {
            continue;
        }
        if let Some(i) = values.iter().position(|x| !x.is_finite()) {
            return Err(Error::one(
                ErrorCode::InvalidInput,
                join("/derivatives", name),
                format!(
                    "derivative {d}* of set \"{name}\" is not finite at U/(NB) = {}; choose reduced velocities nearer the data",
                    rv[i]
                ),
            ));
        }
        derivatives.push(json!({"name": d, "values": values, "extrapolated": extrapolated}));
    }
    let tabulated = table.map(|t| {
        let mut values = Map::new();
        let rows: Vec<_> = t
            .reduced_velocity
            .iter()
            .map(|&x| t.eval_reduced_velocity(x).values)
            .collect();
        for (idx, d) in NAMES.iter().enumerate() {
            if let Some(col) = &t.columns[idx] {
                let col: Vec<f64> = match t.interpolation {
                    Interpolation::Linear => col.iter().map(|x| to(idx, *x)).collect(),
                    Interpolation::Polimi => rows.iter().map(|r| to(idx, r.0[idx])).collect(),
                };
                values.insert((*d).into(), json!(col));
            }
        }
        json!({"reduced_velocity": t.reduced_velocity, "values": values})
    });
    let direction_json = json!({
        "heave": if directions.heave_up { "up" } else { "down" },
        "sway": if directions.sway_upwind { "upwind" } else { "downwind" },
        "twist": if directions.twist_nose_down { "nose-down" } else { "nose-up" },
    });
    Ok(json!({
        "set": name,
        "kind": kind,
        "form": table.map(|_| shown.form.as_str()),
        "convention": convention.as_str(),
        "directions": direction_json,
        "reduced_velocity": rv,
        "table_range": table.map(|t| { let (a, b) = t.range(); vec![a, b] }),
        "derivatives": derivatives,
        "tabulated": tabulated,
    }))
}
