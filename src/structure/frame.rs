//! The space-frame deck (Namini et al. 1992, Figs. 1-2, eqs. 4-9).
//!
//! Global axes: x along the span, y vertical up, z lateral downwind (the
//! paper's member DOFs 1-3 for a member along x). Member axes: x' along the
//! member, y' the part of global y normal to x', z' = x' × y', with x' taken
//! from end i to end j or the reverse so that z' points downwind (z'·z ≥ 0):
//! the wind, not the order of the end nodes, decides which edge is upwind, so
//! a member listed j→i gives the same loads as i→j. In member
//! axes h = −q2, p = q3, α = q4, and the member matrices of eqs. 5-6 couple
//! only those; projecting TᵀAT with the mode shapes is therefore the same as
//! adding (L/2)·φᵃφᵇ at each end with the local (h, p, α) of each mode.

use super::groups::{props, GroupBuilder};
use crate::aero::{AeroGroup, ModeProps};
use crate::structure::model::Frame;

/// Rows of the rotation from global to member axes: [x', y', z'].
pub fn member_axes(a: [f64; 3], b: [f64; 3]) -> [[f64; 3]; 3] {
    let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let l = norm(d);
    let x = [d[0] / l, d[1] / l, d[2] / l];
    // y' = global Y minus its component along x'
    let y_raw = [-x[1] * x[0], 1.0 - x[1] * x[1], -x[1] * x[2]];
    let ny = norm(y_raw);
    let y = [y_raw[0] / ny, y_raw[1] / ny, y_raw[2] / ny];
    let z = [
        x[1] * y[2] - x[2] * y[1],
        x[2] * y[0] - x[0] * y[2],
        x[0] * y[1] - x[1] * y[0],
    ];
    if z[2] < 0.0 {
        // reversed member: flip x' and z' so that p is downwind and α nose-up
        return [[-x[0], -x[1], -x[2]], y, [-z[0], -z[1], -z[2]]];
    }
    [x, y, z]
}

/// Length of the member from `a` to `b`, m.
pub fn member_length(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([b[0] - a[0], b[1] - a[1], b[2] - a[2]])
}

/// Length of the member's projection on the horizontal plane (x, z), m:
/// zero for a vertical member, which carries no deck loads.
pub fn horizontal_length(a: [f64; 3], b: [f64; 3]) -> f64 {
    let (dx, dz) = (b[0] - a[0], b[2] - a[2]);
    (dx * dx + dz * dz).sqrt()
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn dot(a: &[f64; 3], b: &[f64]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// (h, p, α) in member axes from a node's six global DOFs.
pub fn local_hpa(t: &[[f64; 3]; 3], dofs: &[f64; 6]) -> [f64; 3] {
    [
        -dot(&t[1], &dofs[0..3]),
        dot(&t[2], &dofs[0..3]),
        dot(&t[0], &dofs[3..6]),
    ]
}

pub fn build(f: &Frame, set_override: Option<usize>) -> (Vec<ModeProps>, Vec<AeroGroup>) {
    let m = f.modes.len();
    let modes = f
        .modes
        .iter()
        .map(|fm| props(&fm.header, fm.generalized_mass))
        .collect();
    let mut g = GroupBuilder::new(m, set_override);
    let mut at = vec![[0.0; 3]; m];
    for mem in &f.members {
        let (a, b) = (f.nodes[mem.i], f.nodes[mem.j]);
        let t = member_axes(a, b);
        let half = 0.5 * member_length(a, b);
        let grp = g.group(mem.set, mem.width);
        for node in [mem.i, mem.j] {
            for (k, fm) in f.modes.iter().enumerate() {
                at[k] = local_hpa(&t, &fm.shape[node]);
            }
            grp.add_point(half, &at);
        }
    }
    (modes, g.finish())
}
