//! The case: everything one flutter analysis needs, read from JSON
//! (`docs/case-format.md`, `schema/case.schema.json`).
//!
//! Units: SI throughout (m, kg, s, rad, Hz) except where a field says
//! otherwise (`wind.unit` may be `"km/h"`, incidence in degrees).

pub mod parse;
pub mod parse_bridge;
pub mod parse_frame;
pub mod parse_modal;
pub mod parse_modes;
pub mod parse_section;
pub mod parse_sets;
pub mod parse_structure;
pub mod parse_table;
pub mod parse_wind;
pub mod ranges;
pub mod reader;
pub mod set_names;
pub mod structure_checks;
pub mod uncertainty;

use crate::derivatives::{Convention, Source};
use crate::solver::Method;

pub use parse::{parse_case, parse_case_text};

/// Limits that keep a run interactive; larger inputs are rejected with a
/// `too_large` error naming the field.
pub mod limits {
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
    /// Largest estimated computing time of a whole run (every structure
    /// analysed: main, each angle of incidence, each stage), in seconds on a
    /// reference machine (see [`super::estimated_run_seconds`]).
    pub const MAX_RUN_SECONDS: f64 = 60.0;
    /// Lowest wind speed accepted (`wind.u_min`, `design_speed`), in the
    /// case's `wind.unit`: 1 mm/s (0.001 km/h). No wind that matters to a
    /// bridge is slower, and it keeps the reduced frequency K = Bω/U of every
    /// accepted case (B ≤ 10⁴ m, f ≤ 1 000 Hz) below about 10¹¹; at speeds
    /// below about Bω/10³⁰⁸ (e.g. 1e-308) K and the roots p = K(δ + i)
    /// overflow to infinity (issue 14).
    pub const MIN_SPEED: f64 = 1e-3;
    /// Highest wind speed accepted (`wind.u_min`, `u_max`, `design_speed`),
    /// in the case's `wind.unit`.
    pub const MAX_SPEED: f64 = 1e5;
}

impl Structure {
    /// Number of modes.
    pub fn mode_count(&self) -> usize {
        match self {
            Structure::Section(s) => s.modes.len(),
            Structure::Modal(m) => m.modes.len(),
            Structure::Frame(f) => f.modes.len(),
        }
    }

    /// Distinct deck portions (derivative set, width), i.e. aerodynamic
    /// groups; with `one_set` every set is taken as the same (an angle of
    /// incidence replaces them all).
    pub fn portions(&self, one_set: bool) -> usize {
        let pairs: Vec<(usize, f64)> = match self {
            Structure::Section(_) => return 1,
            Structure::Modal(m) => m
                .interval_sets
                .iter()
                .copied()
                .zip(m.interval_widths.iter().copied())
                .collect(),
            Structure::Frame(f) => f.members.iter().map(|b| (b.set, b.width)).collect(),
        };
        count_portions(
            pairs
                .into_iter()
                .map(|(s, w)| (if one_set { 0 } else { s }, w)),
        )
    }
}

/// Number of distinct (set, width) pairs.
pub fn count_portions(pairs: impl Iterator<Item = (usize, f64)>) -> usize {
    let mut v: Vec<(usize, u64)> = pairs.map(|(s, w)| (s, w.to_bits())).collect();
    crate::sort::sort_by(&mut v, Ord::cmp);
    v.dedup();
    v.len()
}

/// Estimated computing time in seconds of one mode at one wind speed (point
/// solve, its share of the flutter refinement and Scanlan's criterion) for a
/// structure of `m` modes and `portions` aerodynamic groups; fitted to
/// release-build timings (within a factor of about 2). `pkf` refitted on
/// 2026-12-15 to the native scaling series of BENCHMARKS.md (1.2-9.2 µs per
/// point at 2-24 modes), 1.0-1.5× above it, about what wasm takes.
pub fn point_seconds(method: Method, m: usize, portions: usize) -> f64 {
    let (m, g) = (m as f64, portions as f64);
    let micro = match method {
        Method::Pkf => 1.0 + 4.0e-4 * m.powi(3) + 0.004 * g * m * (m + 12.0),
        Method::Eigen => 40.0 + 0.12 * m.powi(3) + 0.05 * g * m * (m + 12.0),
    };
    micro * 1e-6
}

/// Estimated computing time in seconds of a whole case with `n_speeds`
/// speeds: the main structure, once more per angle of incidence, and each
/// stage.
pub fn estimated_run_seconds(case_: &Case, n_speeds: usize) -> f64 {
    let n = n_speeds as f64;
    let per = |s: &Structure, one_set: bool| {
        let m = s.mode_count();
        n * m as f64 * point_seconds(case_.method, m, s.portions(one_set))
    };
    per(&case_.structure, false)
        + case_.incidence.len() as f64 * per(&case_.structure, true)
        + case_
            .stages
            .iter()
            .map(|s| per(&s.structure, false))
            .sum::<f64>()
}

/// Speed unit of the wind range (and of `design_speed`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedUnit {
    MetresPerSecond,
    KilometresPerHour,
}

impl SpeedUnit {
    /// Factor from this unit to m/s.
    pub fn to_m_s(self) -> f64 {
        match self {
            SpeedUnit::MetresPerSecond => 1.0,
            SpeedUnit::KilometresPerHour => 1.0 / 3.6,
        }
    }
    pub fn as_str(self) -> &'static str {
        match self {
            SpeedUnit::MetresPerSecond => "m/s",
            SpeedUnit::KilometresPerHour => "km/h",
        }
    }
}

/// Wind-speed range, converted to m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wind {
    pub u_min: f64,
    pub u_max: f64,
    pub u_step: f64,
    /// The unit the user wrote (results are given in both).
    pub unit: SpeedUnit,
}

/// Degree of freedom of a section-model mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dof {
    Heave,
    Sway,
    Torsion,
}

impl Dof {
    /// Index in (h, p, α).
    pub fn index(self) -> usize {
        match self {
            Dof::Heave => 0,
            Dof::Sway => 1,
            Dof::Torsion => 2,
        }
    }
}

/// Name, natural frequency (Hz) and mechanical damping ratio of a mode.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeHeader {
    pub name: String,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
}

/// A section model per unit span: mass m (kg/m), mass moment of inertia
/// I (kg·m²/m), one mode per DOF.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    pub mass: f64,
    pub inertia: f64,
    pub set: usize,
    pub modes: Vec<(ModeHeader, Dof)>,
}

/// A mode of a modal model: shapes at the stations (m for heave down and sway
/// downwind, rad for twist nose-up).
#[derive(Debug, Clone, PartialEq)]
pub struct ModalMode {
    pub header: ModeHeader,
    pub generalized_mass: f64,
    /// (h, p, α) at each station.
    pub shape: Vec<[f64; 3]>,
}

/// A modal model: stations along the deck with mode shapes there.
#[derive(Debug, Clone, PartialEq)]
pub struct Modal {
    pub stations: Vec<f64>,
    /// Derivative set of each interval between consecutive stations.
    pub interval_sets: Vec<usize>,
    /// Deck width of each interval (m).
    pub interval_widths: Vec<f64>,
    pub modes: Vec<ModalMode>,
}

/// A space-frame deck member (Namini et al. 1992, Fig. 1).
#[derive(Debug, Clone, PartialEq)]
pub struct Member {
    pub i: usize,
    pub j: usize,
    pub width: f64,
    pub set: usize,
}

/// A mode of a frame model: six DOFs per node in global axes
/// (ux, uy, uz, rx, ry, rz), x along the span, y up, z lateral downwind.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameMode {
    pub header: ModeHeader,
    pub generalized_mass: f64,
    pub shape: Vec<[f64; 6]>,
}

/// The paper's space-frame deck.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub nodes: Vec<[f64; 3]>,
    pub members: Vec<Member>,
    pub modes: Vec<FrameMode>,
}

/// One of the three structure kinds.
#[derive(Debug, Clone, PartialEq)]
pub enum Structure {
    Section(Section),
    Modal(Modal),
    Frame(Frame),
}

/// One angle of incidence of a flutter profile (paper Fig. 12).
#[derive(Debug, Clone, PartialEq)]
pub struct Incidence {
    pub angle_deg: f64,
    pub set: usize,
}

/// A construction stage.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    pub name: String,
    pub structure: Structure,
}

/// A whole, validated case.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub name: Option<String>,
    /// ρ in kg/m³.
    pub air_density: f64,
    /// B in m: the reference width of K = Bω/U and of the derivatives.
    pub deck_width: f64,
    pub convention: Option<Convention>,
    pub set_names: Vec<String>,
    pub sets: Vec<Source>,
    pub structure: Structure,
    pub wind: Wind,
    pub method: Method,
    pub incidence: Vec<Incidence>,
    /// Design wind speed in m/s.
    pub design_speed: Option<f64>,
    pub stages: Vec<Stage>,
    /// The computed modes when the main structure is a `suspension_bridge`
    /// (then `structure` is its equivalent modal model).
    pub structure_modes: Option<crate::structure::suspension::BridgeModes>,
    /// The `uncertainty` block (issue 12), when the case has one.
    pub uncertainty: Option<uncertainty::UncertaintySpec>,
    /// The JSON the case was read from, kept only when it has an
    /// `uncertainty` block: the first-order estimate needs the
    /// sensitivities, which read from it which widths and masses were
    /// written out rather than defaulted ([`crate::sensitivity::at_flutter`]).
    pub source: Option<std::sync::Arc<serde_json::Value>>,
}
