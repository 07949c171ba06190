//! The structure of a case as the analysis sees it: a section model, a modal
//! model or the paper's space frame, each with its modes (Namini et al.
//! 1992, Fig. 1). The case reader (`crate::case`) builds these from JSON;
//! everything here is already validated.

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
