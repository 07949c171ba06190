//! Limits that keep a run interactive; larger inputs are rejected with a
//! `too_large` error naming the field.

pub const MAX_MODES: usize = 48;
pub const MAX_SPEEDS: usize = 20_000;
pub const MAX_STATIONS: usize = 100_000;
pub const MAX_MEMBERS: usize = 100_000;
pub const MAX_NODES: usize = 100_000;
pub const MAX_TABLE_ROWS: usize = crate::derivatives::table_rules::MAX_ROWS;
pub const MAX_SETS: usize = 64;
pub const MAX_ANGLES: usize = 64;
pub const MAX_STAGES: usize = 32;
/// Deck portions with distinct (derivative set, width) of one structure:
/// each is one aerodynamic group evaluated at every iteration.
pub const MAX_PORTIONS: usize = 256;
/// Lowest wind speed accepted (`wind.u_min`, `design_speed`), in the case's
/// `wind.unit`: 1 mm/s (0.001 km/h). No wind that matters to a bridge is
/// slower, and it keeps the reduced frequency K = Bω/U of every accepted case
/// (B ≤ 10⁴ m, f ≤ 1 000 Hz) below about 10¹¹; at speeds below about Bω/10³⁰⁸
/// (e.g. 1e-308) K and the roots p = K(δ + i) overflow to infinity (found by
/// fuzzing; tests/edge_cases.rs,
/// `tiny_wind_speeds_are_rejected_and_the_lowest_accepted_one_computes`).
pub const MIN_SPEED: f64 = 1e-3;
/// Highest wind speed accepted (`wind.u_min`, `u_max`, `design_speed`),
/// in the case's `wind.unit`.
pub const MAX_SPEED: f64 = 1e5;
