//! The flutter motion of the deck, q̂(x) = Φ(x) v, at the stations of a modal
//! model, the deck nodes of a frame (in member axes: h down, p downwind, α
//! nose-up, Namini et al. 1992 Fig. 1), or the one point of a section model.

use crate::case::Structure;
use crate::structure::frame::{local_hpa, member_axes};
use num_complex::Complex64;

/// Positions along the deck (m) and the (h, p, α) of every mode there:
/// `shapes[station][mode]`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DeckShapes {
    pub x: Vec<f64>,
    pub shapes: Vec<Vec<[f64; 3]>>,
}

/// The deck shapes of `structure`. A frame node's (h, p, α) is the mean over
/// the members that meet there (their axes differ where the deck bends);
/// nodes in no member are left out, and nodes are ordered by x, then by
/// index, so the order of the members does not matter.
pub fn shapes(structure: &Structure) -> DeckShapes {
    match structure {
        Structure::Section(s) => DeckShapes {
            x: vec![0.0],
            shapes: vec![s
                .modes
                .iter()
                .map(|(_, dof)| {
                    let mut v = [0.0; 3];
                    v[dof.index()] = 1.0;
                    v
                })
                .collect()],
        },
        Structure::Modal(md) => DeckShapes {
            x: md.stations.clone(),
            shapes: (0..md.stations.len())
                .map(|k| md.modes.iter().map(|mm| mm.shape[k]).collect())
                .collect(),
        },
        other => match other {
            Structure::Frame(f) => {
                let n = f.nodes.len();
                let m = f.modes.len();
                let mut sum = vec![vec![[0.0; 3]; m]; n];
                let mut count = vec![0usize; n];
                for mem in &f.members {
                    let t = member_axes(f.nodes[mem.i], f.nodes[mem.j]);
                    for node in [mem.i, mem.j] {
                        count[node] += 1;
                        for (k, fm) in f.modes.iter().enumerate() {
                            let l = local_hpa(&t, &fm.shape[node]);
                            for a in 0..3 {
                                sum[node][k][a] += l[a];
                            }
                        }
                    }
                }
                let mut nodes: Vec<usize> = (0..n).filter(|&i| count[i] > 0).collect();
                crate::sort::sort_by(&mut nodes, |&a, &b| {
                    f.nodes[a][0].total_cmp(&f.nodes[b][0]).then(a.cmp(&b))
                });
                DeckShapes {
                    x: nodes.iter().map(|&i| f.nodes[i][0]).collect(),
                    shapes: nodes
                        .iter()
                        .map(|&i| {
                            let c = count[i] as f64;
                            sum[i]
                                .iter()
                                .map(|s| [s[0] / c, s[1] / c, s[2] / c])
                                .collect()
                        })
                        .collect(),
                }
            }
            // a structure kind without deck shapes here: no deck motion
            _ => DeckShapes::default(),
        },
    }
}

/// q̂ = Σᵢ vᵢ φᵢ at every station: `[station][h, p, α]`.
pub fn motion(deck: &DeckShapes, v: &[Complex64]) -> Vec<[Complex64; 3]> {
    deck.shapes
        .iter()
        .map(|at| {
            let mut q = [Complex64::new(0.0, 0.0); 3];
            for (phi, z) in at.iter().zip(v) {
                for a in 0..3 {
                    q[a] += *z * phi[a];
                }
            }
            q
        })
        .collect()
}
