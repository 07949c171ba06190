//! The computed modes as the case's `modal` structure: the deck's shapes at
//! the element nodes as stations, one derivative set and width along the
//! whole deck (docs/method.md §9). The flutter analysis of a suspension
//! bridge is that of this modal model.

use super::BridgeModes;
use crate::structure::model::{Modal, ModalMode, ModeHeader};

impl BridgeModes {
    /// The equivalent modal model, with derivative set `set` and deck width
    /// `width` on every interval.
    pub fn modal(&self, set: usize, width: f64, damping_ratio: f64) -> Modal {
        let n = self.stations.len();
        Modal {
            stations: self.stations.clone(),
            interval_sets: vec![set; n - 1],
            interval_widths: vec![width; n - 1],
            modes: self
                .modes
                .iter()
                .map(|bm| {
                    let mut shape = vec![[0.0; 3]; n];
                    for (k, v) in bm.shape.iter().enumerate() {
                        shape[k][bm.family.dof()] = *v;
                    }
                    ModalMode {
                        header: ModeHeader {
                            name: bm.name.clone(),
                            frequency_hz: bm.frequency_hz,
                            damping_ratio,
                        },
                        generalized_mass: bm.generalized_mass,
                        shape,
                    }
                })
                .collect(),
        }
    }
}
