//! From a structure description to the generalized system of eq. 9:
//! generalized masses, damping and stiffness (step 1) and the shape integrals
//! behind the generalized aerodynamic matrices (step 2).

pub mod frame;
pub mod groups;
pub mod mass;
pub mod modal;
pub mod model;
pub mod section;
pub mod suspension;

use crate::aero::FlutterSystem;
use crate::derivatives::Source;
use model::Structure;

/// What the aerodynamics adds to a structure: the air density ρ (kg/m³),
/// the reference width B (m) of K = Bω/U and of the derivatives, and the
/// derivative sets with their names (a case gives them: `Case::airflow`).
#[derive(Clone, Copy)]
pub struct Airflow<'a> {
    pub deck_width: f64,
    pub air_density: f64,
    pub sets: &'a [Source],
    pub set_names: &'a [String],
    /// The velocity the aerodynamic damping acts on (docs/method.md §3).
    pub damping: crate::aero::AeroDamping,
}

/// Build the generalized system of `structure` in the given air with the
/// given derivative sets. `set_override` replaces every derivative set (one
/// angle of incidence).
pub fn build(air: &Airflow, structure: &Structure, set_override: Option<usize>) -> FlutterSystem {
    let (modes, groups) = match structure {
        Structure::Section(s) => section::build(s, air.deck_width, set_override),
        Structure::Modal(m) => modal::build(m, set_override),
        Structure::Frame(f) => frame::build(f, set_override),
    };
    FlutterSystem {
        b: air.deck_width,
        rho: air.air_density,
        damping: air.damping,
        modes,
        sets: air.sets.to_vec(),
        set_names: air.set_names.to_vec(),
        groups,
    }
}
