//! Self-excited forces per unit span as 3×3 matrices on (h, p, α).
//!
//! With u = (h, p, α) (h down, p downwind, α nose-up) and f = (L, D, M), the
//! `simiu-scanlan` forces of docs/method.md §1 read
//! f = ½ρU² (Cs u + (1/U) Cd u̇), where
//!
//! ```text
//! Cs = K² [ H4    H6    B·H3  ]      Cd = K [ B·H1   B·H5   B²·H2 ]
//!         [ P6    P4    B·P3  ]             [ B·P5   B·P1   B²·P2 ]
//!         [ B·A4  B·A6  B²·A3 ]             [ B²·A1  B²·A5  B³·A2 ]
//! ```
//!
//! In the paper's `namini1992` convention (eqs. 1-3) the same entries carry an
//! extra factor 2, which is how eqs. 5-6 arise: As(2,4) = −B L K² H3* is
//! −(L/2)·Cs[h][α] with the namini H3*, h = −q2 (Namini et al. 1992, Fig. 1).

use crate::derivatives::Values;

/// Row/column index of heave, sway and torsion.
pub const H: usize = 0;
pub const P: usize = 1;
pub const A: usize = 2;

/// (Cs, Cd) per unit length at reduced frequency `k` for deck width `b`.
pub fn per_length(v: &Values, k: f64, b: f64) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let d = &v.0;
    let (k2, b2, b3) = (k * k, b * b, b * b * b);
    let cs = [
        [k2 * d[3], k2 * d[5], k2 * b * d[2]],
        [k2 * d[11], k2 * d[9], k2 * b * d[8]],
        [k2 * b * d[15], k2 * b * d[17], k2 * b2 * d[14]],
    ];
    let cd = [
        [k * b * d[0], k * b * d[4], k * b2 * d[1]],
        [k * b * d[10], k * b * d[6], k * b2 * d[7]],
        [k * b2 * d[12], k * b2 * d[16], k * b3 * d[13]],
    ];
    (cs, cd)
}
