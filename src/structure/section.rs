//! A section model per unit span: each mode moves one DOF with unit amplitude,
//! generalized mass m (heave, sway) or I (torsion).

use super::groups::{props, GroupBuilder};
use crate::aero::{AeroGroup, ModeProps};
use crate::structure::model::{Dof, Section};

pub fn build(
    s: &Section,
    deck_width: f64,
    set_override: Option<usize>,
) -> (Vec<ModeProps>, Vec<AeroGroup>) {
    let m = s.modes.len();
    let modes = s
        .modes
        .iter()
        .map(|(h, dof)| {
            props(
                h,
                if *dof == Dof::Torsion {
                    s.inertia
                } else {
                    s.mass
                },
            )
        })
        .collect();
    let shape: Vec<[f64; 3]> = s
        .modes
        .iter()
        .map(|(_, dof)| {
            let mut v = [0.0; 3];
            v[dof.index()] = 1.0;
            v
        })
        .collect();
    let mut g = GroupBuilder::new(m, set_override);
    g.group(s.set, deck_width).add_point(1.0, &shape);
    (modes, g.finish())
}
