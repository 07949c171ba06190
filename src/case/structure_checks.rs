//! The checks of a structure that look at more than one field: unique mode
//! names, strictly increasing stations, the number of deck portions and the
//! geometry of a frame member.

use super::limits::MAX_PORTIONS;
use super::reader::{show, Problems};
use crate::error::{join, ErrorCode};
use crate::structure::frame::{horizontal_length, member_length};
use serde_json::Value;

/// Mode names must be unique (results and exports are keyed by them).
pub fn check_unique_names(p: &mut Problems, path: &str, names: &[&str]) {
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            p.push(
                ErrorCode::InvalidInput,
                join(&join(path, i), "name"),
                format!("mode name \"{n}\" is used twice; mode names must be unique"),
            );
        }
    }
}

/// Stations must increase strictly (the trapezoid rule needs intervals of
/// positive length); false after a problem.
pub fn check_increasing_stations(p: &mut Problems, spath: &str, stations: &[f64]) -> bool {
    let mut ok = true;
    for k in 1..stations.len() {
        if stations[k] <= stations[k - 1] {
            p.push(ErrorCode::InvalidInput, join(spath, k), format!("station x = {} m at index {k} is not greater than {} m before it; stations must be strictly increasing", stations[k], stations[k - 1]));
            ok = false;
        }
    }
    ok
}

/// At most [`MAX_PORTIONS`] distinct (derivative set, width) pairs, each an
/// aerodynamic group evaluated at every iteration; `what` gives them
/// ("segments", "members") and `advice` says how to have fewer. False after
/// a problem.
pub fn check_portions(
    p: &mut Problems,
    path: &str,
    pairs: impl Iterator<Item = (usize, f64)>,
    what: &str,
    advice: &str,
) -> bool {
    let portions = super::count_portions(pairs);
    if portions > MAX_PORTIONS {
        p.push(ErrorCode::TooLarge, path, format!("the {what} give {portions} deck portions with different derivative sets or widths; at most {MAX_PORTIONS} are supported: {advice}"));
        return false;
    }
    true
}

/// A deck member between the points `ends` must have a length and must not
/// be vertical (along global y: no lift, drag and moment axes); `member` is
/// its JSON object, for the message. False after a problem.
pub fn check_member_geometry(
    p: &mut Problems,
    path: &str,
    member: &Value,
    (a, b): ([f64; 3], [f64; 3]),
) -> bool {
    let len = member_length(a, b);
    if len <= 1e-9 {
        p.push(
            ErrorCode::InvalidInput,
            path,
            format!(
                "member from node {} to node {} has zero length",
                show(&member["i"]),
                show(&member["j"])
            ),
        );
        return false;
    }
    if horizontal_length(a, b) <= 1e-6 * len {
        p.push(ErrorCode::InvalidInput, path, "member is vertical (along global y); deck members carrying lift, drag and moment must not be vertical");
        return false;
    }
    true
}
