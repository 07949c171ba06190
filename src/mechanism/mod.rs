//! Why it flutters: the flutter mode, its composition, the energy each
//! derivative term feeds into it, and the deck motion (docs/results.md, "Why
//! it flutters: the flutter mode").
//!
//! Everything is evaluated once, at the flutter point (p = iK, δ = 0,
//! Namini et al. 1992 eqs. 15-17), from the right null vector v of the
//! flutter matrix ([`harmonic`]), scaled so that its largest component is 1
//! with phase 0:
//!
//! - participation |vᵢ|, arg vᵢ of every structural mode;
//! - the deck motion q̂(x) = Φ(x) v ([`deck`]);
//! - the work per cycle W_d of every derivative term and the structural
//!   dissipation W_s ([`energy`]), Σ W_d = W_s at flutter;
//! - the kinetic-energy shares of heave, sway and twist ([`shares`]).

pub mod deck;
pub mod energy;
pub mod harmonic;
pub mod shares;

pub use shares::DofShare;

use crate::aero::FlutterSystem;
use crate::case::Structure;
use crate::derivatives::NAMES;
use num_complex::Complex64;
use serde::Serialize;

/// One structural mode's part in the flutter motion.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Participation {
    pub mode: String,
    /// |vᵢ|, the largest is 1.
    pub amplitude: f64,
    /// arg vᵢ in degrees, (−180, 180]; the largest component has phase 0.
    pub phase_deg: f64,
}

/// Work per cycle of one derivative term.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Term {
    /// Derivative set name.
    pub set: String,
    /// "H1" … "A6" (`simiu-scanlan`).
    pub derivative: &'static str,
    /// W_d; positive feeds energy into the motion.
    pub work: f64,
    /// W_d / W_s; null when the structure has no damping (W_s = 0).
    pub share: Option<f64>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Energy {
    /// W_s = π ω vᴴ Dg v, dissipated per cycle by the structural damping.
    pub structural_damping: f64,
    /// Sorted by |work|, largest first; zero terms left out.
    pub terms: Vec<Term>,
}

/// Amplitude and phase of one degree of freedom along the deck.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct Motion {
    pub amplitude: Vec<f64>,
    pub phase_deg: Vec<f64>,
}

/// The twist, and the twist times B/2 (m): the vertical motion of the deck
/// edges, comparable with heave and sway.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct Twist {
    pub amplitude: Vec<f64>,
    pub phase_deg: Vec<f64>,
    pub edge_amplitude_m: Vec<f64>,
}

#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct DeckMotion {
    /// Station or node positions along the deck in m (one 0 for a section).
    pub x: Vec<f64>,
    pub heave: Motion,
    pub sway: Motion,
    pub torsion: Twist,
}

/// The mechanism at the flutter point, serialised into `flutter`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Mechanism {
    pub participation: Vec<Participation>,
    pub energy: Energy,
    pub dof_share: DofShare,
    pub deck_motion: DeckMotion,
}

/// Terms whose |work| is below this fraction of the largest work (W_s or
/// any |W_d|) are zero up to rounding and left out.
pub const ZERO_WORK: f64 = 1e-12;

/// Components whose amplitude is at most this fraction of the largest one
/// are nodes: their amplitude and phase are round-off (they differed between
/// native and wasm at a 1.9e-14 node of the suspension-bridge example) and
/// are reported as 0.
pub const NODE_AMPLITUDE: f64 = 1e-9;

/// |z|, 0 when |z| ≤ [`NODE_AMPLITUDE`]·`largest` (round-off, which also
/// differed between native and wasm at 1.7e-14).
fn amplitude_or_node(z: Complex64, largest: f64) -> f64 {
    if z.norm() <= NODE_AMPLITUDE * largest {
        0.0
    } else {
        z.norm()
    }
}

/// The phase of `z`, 0 when |z| ≤ [`NODE_AMPLITUDE`]·`largest`.
fn phase_or_node(z: Complex64, largest: f64) -> f64 {
    if z.norm() <= NODE_AMPLITUDE * largest {
        0.0
    } else {
        phase_deg(z)
    }
}

fn phase_deg(z: Complex64) -> f64 {
    let d = z.arg().to_degrees();
    if d <= -180.0 {
        d + 360.0
    } else {
        d + 0.0 // no −0
    }
}

/// The mechanism of the flutter point at speed `u` (m/s) and reduced
/// frequency `k` of `sys`, built from `structure` (for the deck motion).
pub fn compute(sys: &FlutterSystem, structure: &Structure, u: f64, k: f64) -> Mechanism {
    let (u, k) = harmonic::polish(sys, u, k);
    let v = harmonic::eigenvector(sys, u, k);
    let omega = u * k / sys.b;
    let largest = v.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let participation = sys
        .modes
        .iter()
        .zip(&v)
        .map(|(md, z)| Participation {
            mode: md.name.clone(),
            amplitude: amplitude_or_node(*z, largest).min(1.0),
            phase_deg: phase_or_node(*z, largest),
        })
        .collect();
    let ws = energy::structural_damping(sys, &v, omega);
    let works = energy::term_works(sys, &v, u, k);
    let scale = works.iter().map(|t| t.work.abs()).fold(ws.abs(), f64::max);
    let mut kept: Vec<_> = works
        .into_iter()
        .filter(|t| t.work.is_finite() && t.work.abs() > ZERO_WORK * scale)
        .collect();
    // largest |work| first; ties in set, then derivative order
    crate::sort::sort_by(&mut kept, |a, b| {
        b.work
            .abs()
            .total_cmp(&a.work.abs())
            .then(a.set.cmp(&b.set))
            .then(a.derivative.cmp(&b.derivative))
    });
    let terms = kept
        .into_iter()
        .map(|t| Term {
            set: sys.set_names[t.set].clone(),
            derivative: NAMES[t.derivative],
            work: t.work,
            share: (ws > 0.0).then(|| t.work / ws),
        })
        .collect();
    let deck = deck::shapes(structure);
    let q = deck::motion(&deck, &v);
    let largest_of = |a: usize| q.iter().map(|z| z[a].norm()).fold(0.0, f64::max);
    let phases = |a: usize| {
        let largest = largest_of(a);
        q.iter().map(|z| phase_or_node(z[a], largest)).collect()
    };
    let amplitudes = |a: usize| {
        let largest = largest_of(a);
        q.iter()
            .map(|z| amplitude_or_node(z[a], largest))
            .collect::<Vec<f64>>()
    };
    let dof = |a: usize| Motion {
        amplitude: amplitudes(a),
        phase_deg: phases(a),
    };
    let half_b = 0.5 * sys.b;
    Mechanism {
        participation,
        energy: Energy {
            structural_damping: ws,
            terms,
        },
        dof_share: shares::dof_share(sys, &v),
        deck_motion: DeckMotion {
            x: deck.x,
            heave: dof(0),
            sway: dof(1),
            torsion: Twist {
                amplitude: amplitudes(2),
                phase_deg: phases(2),
                edge_amplitude_m: amplitudes(2).iter().map(|a| a * half_b).collect(),
            },
        },
    }
}
