//! The structure kind `suspension_bridge`: a single-span suspension bridge,
//! its deck hung from two main cables, described by a dozen parameters. A
//! finite-element model along the span ([`line`](mod@line), [`element`]) linearised
//! about the dead-load state gives the modes in three families that a
//! symmetric bridge keeps apart (vertical, torsional, lateral); their
//! shapes at the deck's nodes and generalized masses become a modal model
//! ([`crate::case::Modal`]), so the flutter analysis is that of the
//! equivalent `modal` structure, unchanged.
//!
//! Dead load (parabolic cable; Irvine 1981, *Cable Structures*, MIT Press,
//! the suspended cable and its linear free vibrations; Irvine & Caughey
//! 1974, Proc. R. Soc. Lond. A 341, 299-315): both
//! cables carry the deck and themselves, 2H = (m_deck + 2 m_cable) g L²/(8d).
//! A cable's additional tension from a deflection w is
//! h = (EA/L_e)(8d/L²) ∫ w dx with L_e = ∫ (ds/dx)³ dx (Irvine
//! 1981), which stiffens the symmetric vertical and torsional modes only;
//! Irvine's parameter λ² = (8d/L)² L/(H L_e/EA) (Irvine & Caughey 1974).
//!
//! - **Vertical**: deck EI_v; both cables' tension 2H; stretching
//!   2 (EA/L_e)(8d/L²)² (∫w)²/2; mass m_deck + 2 m_cable.
//! - **Torsional**: deck GJ and EI_w; cables at ±s/2 (s the spacing):
//!   tension 2H(s/2)², stretching 2(EA/L_e)(8d/L²)²(s/2)² (∫θ)²/2; mass
//!   moment of inertia I_deck + 2 m_cable (s/2)².
//! - **Lateral**: deck EI_l and mass m_deck; both cables as one string of
//!   tension 2H and mass 2 m_cable; hangers as pendulums between them,
//!   m_deck g/(2ℓ(x)) per cable and length, ℓ(x) = ℓ_mid + d(1 − 2x/L)².
//!
//! Deck and cables share the vertical displacement (inextensible hangers);
//! towers are rigid; the deck is hinged at the towers.

pub mod band;
pub mod document;
pub mod eigen;
pub mod element;
pub mod equivalent_modal;
pub mod line;
pub mod subspace;

use line::{Field, LineModel};

/// The parameters of `suspension_bridge` (SI units; see
/// `docs/case-format.md`).
#[derive(Debug, Clone, PartialEq)]
pub struct Bridge {
    /// Span L between the towers, m.
    pub span: f64,
    /// Cable sag d at mid-span, m.
    pub sag: f64,
    /// Hanger length at mid-span ℓ_mid, m (needed for lateral modes).
    pub hanger_length_mid: f64,
    /// Distance s between the two cables, m (needed for torsional modes).
    pub cable_spacing: f64,
    /// Cable cross-section area A, m² (each cable).
    pub cable_area: f64,
    /// Cable modulus E, Pa.
    pub cable_modulus: f64,
    /// Mass per length of one cable, kg/m.
    pub cable_mass: f64,
    /// Deck mass per length, kg/m.
    pub deck_mass: f64,
    /// Deck mass moment of inertia per length, kg·m²/m.
    pub deck_inertia: f64,
    pub ei_vertical: f64,
    pub ei_lateral: f64,
    pub gj: f64,
    pub ei_warping: f64,
    /// Modes kept per family: vertical, torsional, lateral.
    pub modes: [usize; 3],
    pub damping_ratio: f64,
    pub elements: usize,
    /// Derivative set of the deck.
    pub set: usize,
    /// g, m/s².
    pub gravity: f64,
}

/// The three families.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    Vertical,
    Torsional,
    Lateral,
}

impl Family {
    pub const ALL: [Family; 3] = [Family::Vertical, Family::Torsional, Family::Lateral];
    pub fn as_str(self) -> &'static str {
        match self {
            Family::Vertical => "vertical",
            Family::Torsional => "torsional",
            Family::Lateral => "lateral",
        }
    }
    fn prefix(self) -> char {
        match self {
            Family::Vertical => 'V',
            Family::Torsional => 'T',
            Family::Lateral => 'L',
        }
    }
    /// Index in (h, p, α) of the deck DOF the family moves.
    fn dof(self) -> usize {
        match self {
            Family::Vertical => 0,
            Family::Lateral => 1,
            Family::Torsional => 2,
        }
    }
}

/// One computed mode.
#[derive(Debug, Clone, PartialEq)]
pub struct BridgeMode {
    /// `V1`, `V2`, …, `T1`, …, `L1`, … (lowest first in each family).
    pub name: String,
    pub family: Family,
    pub frequency_hz: f64,
    /// Φᵀ M Φ of the whole model (deck and cables) for the shape below.
    pub generalized_mass: f64,
    /// The deck's displacement at the stations (heave m down, sway m, or
    /// twist rad), largest magnitude 1 and positive.
    pub shape: Vec<f64>,
}

/// The modes of a bridge with the deck stations (the element nodes).
#[derive(Debug, Clone, PartialEq)]
pub struct BridgeModes {
    pub stations: Vec<f64>,
    pub modes: Vec<BridgeMode>,
    /// Horizontal tension of one cable under dead load, N.
    pub cable_tension: f64,
    /// Irvine's λ² of the cables (Irvine & Caughey 1974).
    pub irvine_lambda2: f64,
}

/// Why a bridge has no modes (a family's matrices not positive definite).
#[derive(Debug, Clone, PartialEq)]
pub struct ModesError {
    pub family: Family,
    pub message: String,
}

impl Bridge {
    /// Horizontal tension H of one cable under dead load, N.
    pub fn cable_tension(&self) -> f64 {
        (self.deck_mass + 2.0 * self.cable_mass) * self.gravity * self.span * self.span
            / (16.0 * self.sag)
    }

    /// L_e = ∫ (ds/dx)³ dx of the parabolic cable (Irvine 1981).
    pub fn effective_cable_length(&self) -> f64 {
        let (l, d) = (self.span, self.sag);
        let slope = |x: f64| 4.0 * d * (l - 2.0 * x) / (l * l);
        element::quadrature(|x| (1.0 + slope(x).powi(2)).powf(1.5), 0.0, l, 64)
    }

    /// Stretching coefficient of one cable per unit ∫w: (EA/L_e)(8d/L²)².
    fn stretch_per_cable(&self) -> f64 {
        let c = 8.0 * self.sag / (self.span * self.span);
        self.cable_area * self.cable_modulus / self.effective_cable_length() * c * c
    }

    /// Irvine's λ² = (8d/L)² L EA/(H L_e) (Irvine & Caughey 1974).
    pub fn irvine_lambda2(&self) -> f64 {
        let r = 8.0 * self.sag / self.span;
        r * r * self.span * self.cable_area * self.cable_modulus
            / (self.cable_tension() * self.effective_cable_length())
    }

    /// Hanger length ℓ(x) from the parabolic cable profile, m.
    pub fn hanger_length(&self, x: f64) -> f64 {
        let u = 1.0 - 2.0 * x / self.span;
        self.hanger_length_mid + self.sag * u * u
    }

    /// The fields of a family's model.
    pub fn fields(&self, family: Family) -> Vec<Field> {
        let h = self.cable_tension();
        let st = self.stretch_per_cable();
        let r2 = 0.25 * self.cable_spacing * self.cable_spacing;
        match family {
            Family::Vertical => vec![Field {
                bending: self.ei_vertical,
                tension: 2.0 * h,
                stretch: 2.0 * st,
                mass: self.deck_mass + 2.0 * self.cable_mass,
            }],
            Family::Torsional => vec![Field {
                bending: self.ei_warping,
                tension: self.gj + 2.0 * h * r2,
                stretch: 2.0 * st * r2,
                mass: self.deck_inertia + 2.0 * self.cable_mass * r2,
            }],
            Family::Lateral => vec![
                Field {
                    bending: self.ei_lateral,
                    tension: 0.0,
                    stretch: 0.0,
                    mass: self.deck_mass,
                },
                Field {
                    bending: 0.0,
                    tension: 2.0 * h,
                    stretch: 0.0,
                    mass: 2.0 * self.cable_mass,
                },
            ],
        }
    }

    /// The modes of all three families.
    pub fn modes(&self) -> Result<BridgeModes, ModesError> {
        let mut modes = Vec::new();
        let hanger = |x: f64| self.deck_mass * self.gravity / self.hanger_length(x);
        for (fi, family) in Family::ALL.into_iter().enumerate() {
            let count = self.modes[fi];
            if count == 0 {
                continue;
            }
            let model = LineModel {
                span: self.span,
                elements: self.elements,
                fields: self.fields(family),
                coupling: (family == Family::Lateral).then_some(&hanger as &dyn Fn(f64) -> f64),
            };
            let found = family_modes(&model, count).map_err(|e| ModesError {
                family,
                message: match e {
                    eigen::Failure::MassNotPositive => format!("the {} model has no mass", family.as_str()),
                    eigen::Failure::NotStable | eigen::Failure::NotConverged => format!("the {} model is not stable (a zero or negative stiffness: give a positive stiffness or tension)", family.as_str()),
                },
            })?;
            for (n, (omega2, shape, gm)) in found.into_iter().enumerate() {
                modes.push(BridgeMode {
                    name: format!("{}{}", family.prefix(), n + 1),
                    family,
                    frequency_hz: omega2.sqrt() / (2.0 * std::f64::consts::PI),
                    generalized_mass: gm,
                    shape,
                });
            }
        }
        let h = self.span / self.elements as f64;
        Ok(BridgeModes {
            stations: (0..=self.elements).map(|i| i as f64 * h).collect(),
            modes,
            cable_tension: self.cable_tension(),
            irvine_lambda2: self.irvine_lambda2(),
        })
    }
}

/// Models with fewer DOFs than this are solved densely (nalgebra's
/// `SymmetricEigen` on the whole problem), others by subspace iteration,
/// falling back to the dense solver if it fails.
pub const DENSE_BELOW: usize = 64;

/// The `count` lowest modes of a line model: (ω², deck shape at the nodes
/// normalised to largest magnitude 1 and positive, generalized mass for
/// that shape). In the lateral family the normalisation is over the deck
/// and the cables together, so a mode of the cables alone keeps a small
/// deck shape instead of a huge one.
pub fn family_modes(
    model: &LineModel,
    count: usize,
) -> Result<Vec<(f64, Vec<f64>, f64)>, eigen::Failure> {
    let mats = model.matrices();
    let pairs = match subspace::lowest(&mats, count) {
        Ok(p) if mats.k.n > DENSE_BELOW => p,
        _ => {
            let (k, m) = mats.dense();
            eigen::lowest(k, m, count)?
        }
    };
    Ok(pairs
        .into_iter()
        .map(|p| {
            let deck = model.nodal_values(&p.phi, 0);
            let mut peak = 0.0f64;
            let mut sign = 1.0;
            for f in 0..model.fields.len() {
                for v in model.nodal_values(&p.phi, f) {
                    if v.abs() > peak.abs() {
                        peak = v.abs();
                        sign = v.signum();
                    }
                }
            }
            let a = sign * peak;
            // φᵀMφ = 1, so the shape φ/a has generalized mass 1/a²
            let shape = deck.iter().map(|v| v / a).collect();
            (p.lambda, shape, 1.0 / (a * a))
        })
        .collect())
}

impl BridgeModes {
    /// Key of a family's shape in a modal mode (`heave`, `sway`, `torsion`).
    pub fn shape_key(family: Family) -> &'static str {
        ["heave", "sway", "torsion"][family.dof()]
    }
}
