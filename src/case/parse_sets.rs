//! Reading `derivative_convention` and the derivative sets of
//! `derivatives`: tables (in [`super::parse_table::read_case_table`]), Theodorsen's flat
//! plate and quasi-steady coefficients (docs/method.md §1, §6).

use super::limits::MAX_SETS;
use super::parse_table::read_case_table;
use super::reader::{show, type_name, Obj, Problems, Range};
use crate::derivatives::{Directions, Form, QuasiSteady, Source, TableConvention};
use crate::error::{join, ErrorCode};
use serde_json::Value;

/// What `derivative_convention` must be, for messages.
const CONVENTION_TEXT: &str = "\"namini1992\" (½ρU²(2B), the paper's 9 derivatives), \"simiu-scanlan\" (½ρU²B, 18 derivatives) or an object {\"form\": \"scanlan\" | \"namini1992\" | \"polimi\", \"heave\": \"down\" | \"up\", \"sway\": \"downwind\" | \"upwind\", \"twist\": \"nose-up\" | \"nose-down\"}";

/// `derivative_convention` (`None` when absent or invalid; an invalid one is
/// a problem at `/derivative_convention` or a field of it).
pub(crate) fn parse_convention(p: &mut Problems, v: Option<&Value>) -> Option<TableConvention> {
    read_convention(p, v?, "/derivative_convention", "derivative convention")
}

/// A convention at `path`: one of the two names, or the object of a
/// form and directions (docs/case-format.md, "The conventions"); an absent
/// direction is pkflutter's (heave down, sway downwind, twist nose-up).
pub(crate) fn read_convention(
    p: &mut Problems,
    v: &Value,
    path: &str,
    what: &str,
) -> Option<TableConvention> {
    match v {
        Value::String(s) => {
            let c = TableConvention::named(s);
            if c.is_none() {
                p.push(
                    ErrorCode::InvalidInput,
                    path,
                    format!("{what} \"{s}\" is unknown; expected {CONVENTION_TEXT}"),
                );
            }
            c
        }
        Value::Object(_) => {
            let o = Obj::new(
                p,
                v,
                path,
                "a convention",
                &["form", "heave", "sway", "twist"],
            )?;
            let form = match o.get("form") {
                None => {
                    p.push(
                        ErrorCode::MissingField,
                        join(path, "form"),
                        "a convention object needs \"form\": \"scanlan\" (½ρU²B, 18 derivatives H1-A6), \"namini1992\" (½ρU²(2B), the paper's nine) or \"polimi\" (Zasso's h1-h6, a1-a6, p1-p6)",
                    );
                    None
                }
                Some(f) => {
                    let form = f.as_str().and_then(Form::parse);
                    if form.is_none() {
                        p.push(
                            ErrorCode::InvalidInput,
                            join(path, "form"),
                            format!("form is {} ({}), expected \"scanlan\", \"namini1992\" or \"polimi\"", show(f), type_name(f)),
                        );
                    }
                    form
                }
            };
            let mut direction = |key: &str, pkflutter: &str, reversed: &str| -> Option<bool> {
                let Some(d) = o.get(key) else {
                    return Some(false);
                };
                match d.as_str() {
                    Some(s) if s == pkflutter => Some(false),
                    Some(s) if s == reversed => Some(true),
                    _ => {
                        p.push(
                            ErrorCode::InvalidInput,
                            join(path, key),
                            format!("{key} direction is {} ({}), expected \"{pkflutter}\" (pkflutter's, the default) or \"{reversed}\"", show(d), type_name(d)),
                        );
                        None
                    }
                }
            };
            let heave = direction("heave", "down", "up");
            let sway = direction("sway", "downwind", "upwind");
            let twist = direction("twist", "nose-up", "nose-down");
            Some(TableConvention {
                form: form?,
                directions: Directions {
                    heave_up: heave?,
                    sway_upwind: sway?,
                    twist_nose_down: twist?,
                },
            })
        }
        other => {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "{what} is {} ({}), expected {CONVENTION_TEXT}",
                    show(other),
                    type_name(other)
                ),
            );
            None
        }
    }
}

pub(crate) fn parse_sets(
    p: &mut Problems,
    top: &Obj,
    convention: Option<TableConvention>,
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
    convention: Option<TableConvention>,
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
                        format!("a derivative table is given ({path}/table) but \"derivative_convention\" is missing; it is never guessed: state \"namini1992\" (½ρU²(2B)), \"simiu-scanlan\" (½ρU²B) or an object {{\"form\", \"heave\", \"sway\", \"twist\"}} for the table's form and directions"),
                    );
                }
                return None;
            };
            read_case_table(p, obj.get("table")?, &join(path, "table"), &conv)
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
