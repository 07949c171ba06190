//! Reading `derivative_convention` and the derivative sets of
//! `derivatives`: tables (in [`super::parse_table`]), Theodorsen's flat
//! plate and quasi-steady coefficients (docs/method.md §1, §6).

use super::limits::MAX_SETS;
use super::parse_table::parse_table;
use super::reader::{show, type_name, Obj, Problems, Range};
use crate::derivatives::{Convention, QuasiSteady, Source};
use crate::error::{join, ErrorCode};
use serde_json::Value;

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

pub(crate) fn parse_sets(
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
