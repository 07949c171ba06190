//! Reading what every mode of a structure has: name, natural frequency and
//! damping ratio, and the list of modes itself.

use super::limits::MAX_MODES;
use super::ranges::FREQUENCY_HZ;
use super::reader::{Obj, Problems, Range};
use super::ModeHeader;
use crate::error::ErrorCode;
use serde_json::Value;

/// name, frequency_hz, damping_ratio of a mode object.
pub fn parse_header(p: &mut Problems, o: &Obj, index: usize) -> Option<ModeHeader> {
    let name = o
        .opt_str(p, "name", "mode name")?
        .map(str::to_string)
        .unwrap_or_else(|| format!("mode {}", index + 1));
    let f = o.req_number(p, "frequency_hz", "natural frequency in Hz", FREQUENCY_HZ);
    let z = o.req_number(
        p,
        "damping_ratio",
        "mechanical damping ratio (fraction of critical, e.g. 0.005 for 0.5 %)",
        Range::BetweenExclusiveHigh(0.0, 1.0),
    );
    Some(ModeHeader {
        name,
        frequency_hz: f?,
        damping_ratio: z?,
    })
}

pub fn mode_list<'a>(p: &mut Problems, o: &Obj<'a>) -> Option<&'a Vec<Value>> {
    let modes = o.req_array(p, "modes", "list of modes")?;
    if modes.is_empty() {
        p.push(
            ErrorCode::InvalidInput,
            o.path_of("modes"),
            "the structure has no modes; give at least one",
        );
        return None;
    }
    if modes.len() > MAX_MODES {
        p.push(
            ErrorCode::TooLarge,
            o.path_of("modes"),
            format!(
                "{} modes given; at most {MAX_MODES} are supported",
                modes.len()
            ),
        );
        return None;
    }
    Some(modes)
}
