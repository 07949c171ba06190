//! Reading a case from JSON: top level, derivative sets, wind, incidence and
//! stages. Every problem is collected with its JSON pointer.

use super::limits::*;
use super::parse_structure::{parse_structure, parse_structure_with_modes};
use super::reader::{number, number_array, show, type_name, Obj, Problems, Range};
use super::{Case, Incidence, SpeedUnit, Stage, Wind};
use crate::derivatives::{index_of, Convention, QuasiSteady, Source, Table, NAMES};
use crate::error::{join, Error, ErrorCode};
use crate::solver::Method;
use serde_json::Value;

/// Accepted deck widths B, m.
pub(crate) const DECK_WIDTH_M: Range = Range::Between(1e-3, 1e4);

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

/// Named derivative sets, looked up by structure fields.
pub struct SetNames<'a> {
    pub names: &'a [String],
}

impl SetNames<'_> {
    /// Resolve a set reference (a string naming a key of `derivatives`).
    pub fn lookup(&self, p: &mut Problems, v: &Value, path: &str) -> Option<usize> {
        let Some(name) = v.as_str() else {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "derivative set reference is {} ({}), expected the name of a set in \"derivatives\"",
                    show(v),
                    type_name(v)
                ),
            );
            return None;
        };
        let found = self.names.iter().position(|n| n == name);
        if found.is_none() {
            p.push(
                ErrorCode::UnknownReference,
                path,
                format!(
                    "derivative set \"{name}\" is not defined; \"derivatives\" has: {}",
                    if self.names.is_empty() {
                        "no sets".to_string()
                    } else {
                        self.names.join(", ")
                    }
                ),
            );
        }
        found
    }
}

/// Parse and validate a case. All problems found are returned together.
pub fn parse_case(v: &Value) -> Result<Case, Error> {
    let mut p = Problems::default();
    let case = parse_inner(&mut p, v);
    match case {
        Some(c) if p.is_empty() => check_run_size(&c)
            .and_then(|()| super::uncertainty::check_run_size(&c))
            .map(|()| c),
        _ => {
            if p.is_empty() {
                p.push(ErrorCode::InvalidInput, "", "the case is invalid");
            }
            Err(Error { problems: p.list })
        }
    }
}

/// Reject a case whose run as a whole would not finish in reasonable time,
/// even though each field is within its own limit (many modes × many speeds
/// × many angles or stages).
fn check_run_size(c: &Case) -> Result<(), Error> {
    let n = crate::solver::sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step).len();
    let secs = super::estimated_run_seconds(c, n);
    if secs <= MAX_RUN_SECONDS {
        return Ok(());
    }
    let counts: Vec<usize> = std::iter::once(c.structure.mode_count())
        .chain(c.stages.iter().map(|s| s.structure.mode_count()))
        .collect();
    let most = counts.iter().copied().max().unwrap_or(0);
    let modes = if counts.iter().all(|&m| m == most) {
        format!("{most} modes")
    } else {
        format!("up to {most} modes")
    };
    let mut parts = vec!["the main structure".to_string()];
    if !c.incidence.is_empty() {
        parts.push(format!("{} angles of incidence", c.incidence.len()));
    }
    if !c.stages.is_empty() {
        parts.push(format!("{} stages", c.stages.len()));
    }
    let analyses = 1 + c.incidence.len() + c.stages.len();
    let time = if secs >= 7200.0 {
        format!("{:.0} hours", secs / 3600.0)
    } else if secs >= 120.0 {
        format!("{:.0} minutes", secs / 60.0)
    } else {
        format!("{secs:.0} s")
    };
    let u = c.wind.unit;
    Err(Error::one(
        ErrorCode::TooLarge,
        "/wind/u_step",
        format!(
            "the run is too large: {n} speeds (u_step = {} {}) × {modes} × {analyses} structure analyses ({}) by method \"{}\" would take an estimated {time} of computation; at most about {MAX_RUN_SECONDS:.0} s are accepted: increase wind.u_step (the flutter speed is refined between steps anyway), narrow the wind range, or use fewer modes, angles of incidence or stages",
            c.wind.u_step / u.to_m_s(),
            u.as_str(),
            parts.join(", "),
            c.method.as_str(),
        ),
    ))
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
        None | Some("pkf") => Some(Method::Pkf),
        Some("eigen") => Some(Method::Eigen),
        Some(other) => {
            p.push(
                ErrorCode::InvalidInput,
                "/method",
                format!("method \"{other}\" is unknown; expected \"pkf\" (the paper's determinant iteration) or \"eigen\""),
            );
            None
        }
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
        incidence: incidence?,
        design_speed,
        stages: stages?,
        uncertainty,
    })
}

/// `derivative_convention` (`None` when absent or invalid; an invalid one is
/// a problem at `/derivative_convention`).
pub(crate) fn parse_convention(p: &mut Problems, v: Option<&Value>) -> Option<Convention> {
    match v {
        None => None,
        Some(Value::String(s)) => match Convention::parse(s) {
            Some(c) => Some(c),
            None => {
                p.push(
                    ErrorCode::InvalidInput,
                    "/derivative_convention",
                    format!("derivative convention \"{s}\" is unknown; expected \"namini1992\" (½ρU²(2B), the paper's 9 derivatives) or \"simiu-scanlan\" (½ρU²B, 18 derivatives)"),
                );
                None
            }
        },
        Some(other) => {
            p.push(
                ErrorCode::InvalidInput,
                "/derivative_convention",
                format!("derivative convention is {} ({}), expected \"namini1992\" or \"simiu-scanlan\"", show(other), type_name(other)),
            );
            None
        }
    }
}

fn parse_sets(
    p: &mut Problems,
    top: &Obj,
    convention: Option<Convention>,
    convention_given: bool,
) -> (Vec<String>, Option<Vec<Source>>) {
    let Some(v) = top.req(p, "derivatives", "derivative sets") else {
        return (Vec::new(), None);
    };
    let Some(map) = v.as_object() else {
        p.push(
            ErrorCode::InvalidInput,
            "/derivatives",
            format!(
                "derivatives is {} ({}), expected an object of named sets, e.g. {{\"deck\": {{\"theodorsen\": {{}}}}}}",
                show(v),
                type_name(v)
            ),
        );
        return (Vec::new(), None);
    };
    if map.is_empty() {
        p.push(
            ErrorCode::InvalidInput,
            "/derivatives",
            "derivatives has no sets; define at least one",
        );
    }
    if map.len() > MAX_SETS {
        p.push(
            ErrorCode::TooLarge,
            "/derivatives",
            format!(
                "{} derivative sets given; at most {MAX_SETS} are supported",
                map.len()
            ),
        );
    }
    let mut names = Vec::new();
    let mut sets = Vec::new();
    let mut ok = true;
    for (name, spec) in map {
        let path = join("/derivatives", name);
        names.push(name.clone());
        match parse_set(p, spec, &path, convention, convention_given) {
            Some(s) => sets.push(s),
            None => ok = false,
        }
    }
    (names, ok.then_some(sets))
}

/// One derivative set at `path` (`convention_given`: whether the case
/// states a convention at all, valid or not; a table without one is a
/// problem only when it is not stated).
pub(crate) fn parse_set(
    p: &mut Problems,
    v: &Value,
    path: &str,
    convention: Option<Convention>,
    convention_given: bool,
) -> Option<Source> {
    let obj = Obj::new(
        p,
        v,
        path,
        "a derivative set",
        &["table", "theodorsen", "quasi_steady"],
    )?;
    let kind = obj.exactly_one(
        p,
        "a derivative set",
        &["table", "theodorsen", "quasi_steady"],
    )?;
    match kind {
        "table" => {
            let Some(conv) = convention else {
                if !convention_given {
                    p.push(
                        ErrorCode::MissingField,
                        "/derivative_convention",
                        format!("a derivative table is given ({path}/table) but \"derivative_convention\" is missing; it is never guessed: state \"namini1992\" (½ρU²(2B)) or \"simiu-scanlan\" (½ρU²B)"),
                    );
                }
                return None;
            };
            parse_table(p, obj.get("table")?, &join(path, "table"), conv)
                .map(|t| Source::Table(Box::new(t)))
        }
        "theodorsen" => {
            let t = obj.get("theodorsen")?;
            Obj::new(p, t, &join(path, "theodorsen"), "the theodorsen set", &[])?;
            Some(Source::Theodorsen)
        }
        _ => parse_quasi_steady(p, obj.get("quasi_steady")?, &join(path, "quasi_steady"))
            .map(Source::QuasiSteady),
    }
}

/// Parse a table object `{"reduced_velocity": [...], "H1": [...], ...}` given
/// in `convention`; the result is stored in `simiu-scanlan`.
pub fn parse_table(
    p: &mut Problems,
    v: &Value,
    path: &str,
    convention: Convention,
) -> Option<Table> {
    let mut allowed: Vec<&str> = vec!["reduced_velocity", "source"];
    allowed.extend(NAMES.iter());
    let Some(map) = v.as_object() else {
        p.push(ErrorCode::InvalidInput, path, format!("table is {} ({}), expected an object with \"reduced_velocity\" and derivative columns", show(v), type_name(v)));
        return None;
    };
    let before = p.list.len();
    for key in map.keys() {
        if !allowed.contains(&key.as_str()) {
            p.push(
                ErrorCode::UnknownField,
                join(path, key),
                format!("unknown derivative \"{key}\"; expected reduced_velocity and any of H1-H6, P1-P6, A1-A6 (without the star)"),
            );
        } else if index_of(key).is_some() && !convention.defines(key) {
            p.push(
                ErrorCode::InvalidInput,
                join(path, key),
                format!("derivative {key} is not part of the {} convention (the paper's nine: H1-H3, P1-P3, A1-A3); give the table in \"simiu-scanlan\" to use {key}", convention.as_str()),
            );
        }
    }
    let rv_path = join(path, "reduced_velocity");
    let Some(rv_v) = map.get("reduced_velocity") else {
        p.push(
            ErrorCode::MissingField,
            rv_path,
            "table needs \"reduced_velocity\" (U/(NB)), an increasing list of positive numbers",
        );
        return None;
    };
    let rv = number_array(
        p,
        rv_v,
        &rv_path,
        "reduced velocity U/(NB)",
        Range::Positive,
    )?;
    if rv.len() < 2 {
        p.push(
            ErrorCode::InvalidInput,
            rv_path.clone(),
            format!(
                "table has {} row(s); at least 2 reduced velocities are needed to interpolate",
                rv.len()
            ),
        );
    }
    if rv.len() > MAX_TABLE_ROWS {
        p.push(
            ErrorCode::TooLarge,
            rv_path.clone(),
            format!("table has {} rows; at most {MAX_TABLE_ROWS}", rv.len()),
        );
    }
    for i in 1..rv.len() {
        if rv[i] <= rv[i - 1] {
            p.push(
                ErrorCode::InvalidInput,
                join(&rv_path, i),
                format!(
                    "reduced velocity {} at row {i} is not greater than {} at row {}; the table must be strictly increasing{}",
                    rv[i], rv[i - 1], i - 1,
                    if rv[i] == rv[i - 1] { " (duplicate row)" } else { "" }
                ),
            );
        }
    }
    let mut columns: [Option<Vec<f64>>; 18] = Default::default();
    let factor = convention.to_simiu_scanlan();
    for (idx, name) in NAMES.iter().enumerate() {
        let Some(col_v) = map.get(*name) else {
            continue;
        };
        let cpath = join(path, name);
        let Some(col) = number_array(
            p,
            col_v,
            &cpath,
            &format!("derivative {name}*"),
            Range::Between(-1e6, 1e6),
        ) else {
            continue;
        };
        if col.len() != rv.len() {
            p.push(
                ErrorCode::InvalidInput,
                cpath,
                format!("column {name} has {} values but reduced_velocity has {}; every column needs one value per row", col.len(), rv.len()),
            );
            continue;
        }
        if convention.defines(name) {
            columns[idx] = Some(col.iter().map(|x| x * factor).collect());
        }
    }
    (p.list.len() == before).then(|| Table::new(rv, columns))
}

fn parse_quasi_steady(p: &mut Problems, v: &Value, path: &str) -> Option<QuasiSteady> {
    let keys = [
        "cl",
        "cd",
        "cm",
        "dcl_dalpha",
        "dcd_dalpha",
        "dcm_dalpha",
        "rotation_lag",
    ];
    let o = Obj::new(p, v, path, "the quasi_steady set", &keys)?;
    let coeff = Range::Between(-100.0, 100.0);
    let cl = o.req_number(
        p,
        "cl",
        "static lift coefficient CL (referenced to B)",
        coeff,
    );
    let cd = o.req_number(
        p,
        "cd",
        "static drag coefficient CD (referenced to B)",
        Range::Between(0.0, 100.0),
    );
    let cm = o.req_number(
        p,
        "cm",
        "static moment coefficient CM (referenced to B²)",
        coeff,
    );
    let dcl = o.req_number(p, "dcl_dalpha", "lift slope dCL/dα per radian", coeff);
    let dcd = o.req_number(p, "dcd_dalpha", "drag slope dCD/dα per radian", coeff);
    let dcm = o.req_number(p, "dcm_dalpha", "moment slope dCM/dα per radian", coeff);
    let lag = o.opt_number(
        p,
        "rotation_lag",
        "rotation lag as a fraction of B",
        Range::Between(-2.0, 2.0),
        0.0,
    );
    Some(QuasiSteady {
        cl: cl?,
        cd: cd?,
        cm: cm?,
        dcl_dalpha: dcl?,
        dcd_dalpha: dcd?,
        dcm_dalpha: dcm?,
        rotation_lag: lag?,
    })
}

/// The wind range at `/wind`, in m/s.
pub(crate) fn parse_wind(p: &mut Problems, v: &Value) -> Option<Wind> {
    let o = Obj::new(
        p,
        v,
        "/wind",
        "the wind range",
        &["u_min", "u_max", "u_step", "unit"],
    )?;
    let unit = match o.opt_str(p, "unit", "wind speed unit")? {
        None | Some("m/s") => SpeedUnit::MetresPerSecond,
        Some("km/h") => SpeedUnit::KilometresPerHour,
        Some(other) => {
            p.push(
                ErrorCode::InvalidInput,
                "/wind/unit",
                format!("wind speed unit \"{other}\" is unknown; expected \"m/s\" or \"km/h\""),
            );
            return None;
        }
    };
    let u = unit.as_str();
    let speed = Range::Between(0.0, MAX_SPEED);
    let u_min = o.req_number(
        p,
        "u_min",
        &format!("lowest wind speed u_min in {u}"),
        speed,
    );
    let u_max = o.req_number(
        p,
        "u_max",
        &format!("highest wind speed u_max in {u}"),
        speed,
    );
    let u_step = o.req_number(
        p,
        "u_step",
        &format!("wind speed step u_step in {u}"),
        Range::Positive,
    );
    let (u_min, u_max, u_step) = (u_min?, u_max?, u_step?);
    let mut ok = true;
    if u_min < MIN_SPEED {
        p.push(ErrorCode::InvalidInput, "/wind/u_min", format!("lowest wind speed u_min is {} {u}, expected a positive speed from {MIN_SPEED} to {MAX_SPEED} {u} (at U = 0 there is no aerodynamic force to start the iteration, the paper uses a small U_low; slower winds do not matter to a bridge, and there the reduced frequency K = Bω/U grows beyond what the computation can represent)", Value::from(u_min)));
        ok = false;
    }
    if u_max <= u_min {
        p.push(ErrorCode::InvalidInput, "/wind/u_max", format!("highest wind speed u_max = {u_max} {u} is not above u_min = {u_min} {u}; the range is reversed or empty"));
        ok = false;
    }
    if ok {
        let n = (u_max - u_min) / u_step + 1.0;
        if n > MAX_SPEEDS as f64 {
            p.push(
                ErrorCode::TooLarge,
                "/wind/u_step",
                format!("the wind range gives {:.0} speeds with u_step = {u_step} {u}; at most {MAX_SPEEDS} are allowed: increase u_step (the flutter speed is refined between steps anyway)", n.ceil()),
            );
            ok = false;
        }
    }
    let f = unit.to_m_s();
    ok.then_some(Wind {
        u_min: u_min * f,
        u_max: u_max * f,
        u_step: u_step * f,
        unit,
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
