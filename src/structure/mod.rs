//! From a structure description to the generalized system of eq. 9:
//! generalized masses, damping and stiffness (step 1) and the shape integrals
//! behind the generalized aerodynamic matrices (step 2).

pub mod frame;
pub mod mass;
pub mod modal;
pub mod model;
pub mod section;
pub mod suspension;

use crate::aero::{AeroGroup, FlutterSystem, ModeProps, ShapeIntegrals};
use crate::derivatives::Source;
use model::{ModeHeader, Structure};

/// What the aerodynamics adds to a structure: the air density ρ (kg/m³),
/// the reference width B (m) of K = Bω/U and of the derivatives, and the
/// derivative sets with their names (a case gives them: `Case::airflow`).
#[derive(Clone, Copy)]
pub struct Airflow<'a> {
    pub deck_width: f64,
    pub air_density: f64,
    pub sets: &'a [Source],
    pub set_names: &'a [String],
}

/// Collects shape-integral contributions per (derivative set, width).
pub struct GroupBuilder {
    m: usize,
    set_override: Option<usize>,
    groups: Vec<AeroGroup>,
}

impl GroupBuilder {
    pub fn new(m: usize, set_override: Option<usize>) -> Self {
        GroupBuilder {
            m,
            set_override,
            groups: Vec::new(),
        }
    }

    /// The group for derivative set `set` and deck width `width`.
    pub fn group(&mut self, set: usize, width: f64) -> &mut ShapeIntegrals {
        let set = self.set_override.unwrap_or(set);
        let pos = self
            .groups
            .iter()
            .position(|g| g.set == set && g.width == width);
        let idx = pos.unwrap_or_else(|| {
            self.groups.push(AeroGroup {
                set,
                width,
                integrals: ShapeIntegrals::zeros(self.m),
            });
            self.groups.len() - 1
        });
        &mut self.groups[idx].integrals
    }

    pub fn finish(self) -> Vec<AeroGroup> {
        self.groups
    }
}

fn props(h: &ModeHeader, generalized_mass: f64) -> ModeProps {
    ModeProps {
        name: h.name.clone(),
        frequency_hz: h.frequency_hz,
        damping_ratio: h.damping_ratio,
        generalized_mass,
    }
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
        modes,
        sets: air.sets.to_vec(),
        set_names: air.set_names.to_vec(),
        groups,
    }
}
