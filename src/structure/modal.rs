//! A modal model: shapes at deck stations, integrated by the trapezoid rule,
//! which is what lumping half of each member's load at its ends amounts to
//! (Namini et al. 1992, Fig. 2).

use super::groups::{props, GroupBuilder};
use crate::aero::{AeroGroup, ModeProps};
use crate::structure::model::Modal;

pub fn build(md: &Modal, set_override: Option<usize>) -> (Vec<ModeProps>, Vec<AeroGroup>) {
    let m = md.modes.len();
    let modes = md
        .modes
        .iter()
        .map(|mm| props(&mm.header, mm.generalized_mass))
        .collect();
    let mut g = GroupBuilder::new(m, set_override);
    let mut at = vec![[0.0; 3]; m];
    for k in 0..md.stations.len() - 1 {
        let half = 0.5 * (md.stations[k + 1] - md.stations[k]);
        let grp = g.group(md.interval_sets[k], md.interval_widths[k]);
        for end in [k, k + 1] {
            for (i, mm) in md.modes.iter().enumerate() {
                at[i] = mm.shape[end];
            }
            grp.add_point(half, &at);
        }
    }
    (modes, g.finish())
}
