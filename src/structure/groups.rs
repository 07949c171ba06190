//! What every structure kind builds: the modes' properties and the shape
//! integrals per deck portion (derivative set, width), eqs. 4-9.

use crate::aero::{AeroGroup, ModeProps, ShapeIntegrals};
use crate::structure::model::ModeHeader;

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

pub fn props(h: &ModeHeader, generalized_mass: f64) -> ModeProps {
    ModeProps {
        name: h.name.clone(),
        frequency_hz: h.frequency_hz,
        damping_ratio: h.damping_ratio,
        generalized_mass,
    }
}
