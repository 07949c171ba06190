//! Reading the wind range `wind` (docs/case-format.md).

use super::limits::{MAX_SPEED, MAX_SPEEDS, MIN_SPEED};
use super::reader::{Obj, Problems, Range};
use super::{SpeedUnit, Wind};
use crate::error::ErrorCode;
use serde_json::Value;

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
