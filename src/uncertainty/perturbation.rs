//! The Monte Carlo perturbation model (docs/case-format.md, "Uncertainty"):
//! every uncertain input of the main structure multiplied by its own factor
//! 1 + ε, ε normal with zero mean and the input's CoV, truncated at ±3σ
//! ([`super::sampler`]).
//!
//! - A derivative **table**: each of its 18 curves (H1*…A6*, the whole
//!   column) by its own factor; CoV `derivatives_cov`, or the curve's
//!   `per_derivative` entry. Scaling a column scales the linear
//!   interpolation between its rows, so the curve is scaled at every K.
//! - A **quasi-steady** set: its six static coefficients (CL, CD, CM and
//!   their slopes), each by its own factor, CoV `derivatives_cov` or the
//!   `per_derivative` entry of `cl` … `dcm_dalpha`. These are what is
//!   measured; the curves follow from them by quasi-steady theory
//!   (docs/case-format.md), so their scatter stays correlated the way the
//!   theory says (H1* = −(CL′ + CD)/K and H3* = −CL′/K² move together).
//! - A **Theodorsen** set is not perturbed: it is the exact flat-plate
//!   theory, not a measurement with scatter. (To give a flat plate scatter,
//!   tabulate it with `theodorsenTable` and use the table.)
//! - Each **mode**: natural frequency (`frequency_cov`), damping ratio
//!   (`damping_cov`, further truncated so that it stays above zero and
//!   below one) and generalized mass (`mass_cov`). A section model's modes take their
//!   masses from the section's `mass` (heave, sway) and `inertia` (torsion):
//!   those two get one factor each, shared by the modes that use them.
//!
//! The draws of a sample come in a fixed order from its own stream: the sets
//! in case order (18 per table, 6 per quasi-steady set, none for
//! Theodorsen), then per mode frequency, damping, mass, then (every
//! structure kind) the section's mass and inertia.

use super::sampler::SampleRng;
use crate::aero::FlutterSystem;
use crate::case::uncertainty::{UncertaintySpec, QUASI_STEADY_NAMES};
use crate::case::{Case, Dof, Structure};
use crate::derivatives::{QuasiSteady, Source, Table, NAMES};

/// The factors 1 + ε of one sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Perturbation {
    /// Per derivative set: 18 factors for a table (storage order of
    /// [`NAMES`]), 6 for a quasi-steady set ([`QUASI_STEADY_NAMES`]),
    /// none for Theodorsen.
    pub sets: Vec<Vec<f64>>,
    /// Per mode of the main structure: (frequency, damping ratio,
    /// generalized mass).
    pub modes: Vec<[f64; 3]>,
    /// A section model's (mass, inertia) factors (drawn for every structure
    /// kind; used by section models only).
    pub section: [f64; 2],
}

/// The perturbation of sample `index`.
pub fn draw(case: &Case, spec: &UncertaintySpec, index: u64) -> Perturbation {
    let mut rng = SampleRng::new(spec.seed, index);
    let free = (f64::NEG_INFINITY, f64::INFINITY);
    let mut factor = |cov: f64, (lo, hi): (f64, f64)| 1.0 + rng.factor(cov, lo, hi);
    let sets = case
        .sets
        .iter()
        .map(|s| match s {
            Source::Table(_) => NAMES.iter().map(|n| factor(spec.cov_of(n), free)).collect(),
            Source::QuasiSteady(_) => QUASI_STEADY_NAMES
                .iter()
                .map(|n| factor(spec.cov_of(n), free))
                .collect(),
            Source::Theodorsen => Vec::new(),
        })
        .collect();
    let modes = mode_dampings(&case.structure)
        .into_iter()
        .map(|zeta| {
            let f = factor(spec.frequency_cov, free);
            // positive damping: ζ(1 + ε) > 0; and below critical
            let hi = if zeta > 0.0 {
                1.0 / zeta - 1.0
            } else {
                f64::INFINITY
            };
            let d = factor(spec.damping_cov, (-1.0, hi));
            let m = factor(spec.mass_cov, free);
            [f, d, m]
        })
        .collect();
    let section = [factor(spec.mass_cov, free), factor(spec.mass_cov, free)];
    Perturbation {
        sets,
        modes,
        section,
    }
}

/// Each mode's damping ratio, in the order of the generalized system.
fn mode_dampings(s: &Structure) -> Vec<f64> {
    match s {
        Structure::Section(s) => s.modes.iter().map(|(h, _)| h.damping_ratio).collect(),
        Structure::Modal(m) => m.modes.iter().map(|x| x.header.damping_ratio).collect(),
        Structure::Frame(f) => f.modes.iter().map(|x| x.header.damping_ratio).collect(),
    }
}

/// `base` (the main structure's system, [`crate::structure::build`]) with
/// the perturbation applied. Sets that no deck portion uses are left as
/// they are.
pub fn apply(base: &FlutterSystem, case: &Case, p: &Perturbation) -> FlutterSystem {
    let mut sys = base.clone();
    for (s, f) in p.sets.iter().enumerate() {
        if f.is_empty() || !sys.groups.iter().any(|g| g.set == s) {
            continue;
        }
        sys.sets[s] = match &base.sets[s] {
            Source::Table(t) => Source::Table(Box::new(scaled_table(t, f))),
            Source::QuasiSteady(q) => Source::QuasiSteady(scaled_quasi_steady(q, f)),
            Source::Theodorsen => Source::Theodorsen,
        };
    }
    let section_dofs: Option<Vec<Dof>> = match &case.structure {
        Structure::Section(s) => Some(s.modes.iter().map(|(_, d)| *d).collect()),
        _ => None,
    };
    for (i, (mode, [f, d, m])) in sys.modes.iter_mut().zip(&p.modes).enumerate() {
        mode.frequency_hz *= f;
        mode.damping_ratio *= d;
        mode.generalized_mass *= match &section_dofs {
            Some(dofs) if dofs[i] == Dof::Torsion => p.section[1],
            Some(_) => p.section[0],
            None => *m,
        };
    }
    sys
}

/// A table with column n multiplied by `f[n]`.
pub fn scaled_table(t: &Table, f: &[f64]) -> Table {
    let mut columns = t.columns.clone();
    for (col, k) in columns.iter_mut().zip(f) {
        if let Some(c) = col {
            c.iter_mut().for_each(|x| *x *= k);
        }
    }
    t.with_columns(columns)
}

/// A quasi-steady set with its six coefficients multiplied by `f` (order of
/// [`QUASI_STEADY_NAMES`]).
pub fn scaled_quasi_steady(q: &QuasiSteady, f: &[f64]) -> QuasiSteady {
    QuasiSteady {
        cl: q.cl * f[0],
        cd: q.cd * f[1],
        cm: q.cm * f[2],
        dcl_dalpha: q.dcl_dalpha * f[3],
        dcd_dalpha: q.dcd_dalpha * f[4],
        dcm_dalpha: q.dcm_dalpha * f[5],
        rotation_lag: q.rotation_lag,
    }
}
