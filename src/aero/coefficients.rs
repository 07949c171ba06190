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
//! `−(L/2)·Cs[h][α]` with the namini H3*, h = −q2 (Namini et al. 1992, Fig. 1).

use crate::derivatives::Values;

/// Row/column index of heave, sway and torsion.
pub const H: usize = 0;
pub const P: usize = 1;
pub const A: usize = 2;

/// (Cs, Cd) per unit length at reduced frequency `k` for deck width `b`:
/// entry (a, b) is scale[3a + b]·derivative[3a + b] of
/// [`stiffness_scales`]/[`STIFFNESS_DERIVATIVES`] and
/// [`damping_scales`]/[`DAMPING_DERIVATIVES`] (the matrices of the module
/// comment).
pub fn per_length(v: &Values, k: f64, b: f64) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let d = &v.0;
    let (ss, sd) = (stiffness_scales(k, b), damping_scales(k, b));
    let cs = std::array::from_fn(|r| {
        std::array::from_fn(|c| ss[3 * r + c] * d[STIFFNESS_DERIVATIVES[3 * r + c]])
    });
    let cd = std::array::from_fn(|r| {
        std::array::from_fn(|c| sd[3 * r + c] * d[DAMPING_DERIVATIVES[3 * r + c]])
    });
    (cs, cd)
}

/// Derivative index (storage order of [`crate::derivatives::NAMES`]) of each
/// entry of Cs, pair (a, b) at 3a + b: H4 H6 H3 / P6 P4 P3 / A4 A6 A3.
pub const STIFFNESS_DERIVATIVES: [usize; 9] = [3, 5, 2, 11, 9, 8, 15, 17, 14];
/// Derivative index of each entry of Cd, pair (a, b) at 3a + b:
/// H1 H5 H2 / P5 P1 P2 / A1 A5 A2.
pub const DAMPING_DERIVATIVES: [usize; 9] = [0, 4, 1, 10, 6, 7, 12, 16, 13];

/// The factors of Cs at 3a + b (K², K²B, K²B²): `scale[e] * d[STIFFNESS_DERIVATIVES[e]]`
/// is [`per_length`]'s Cs entry bit for bit (same products, same order).
pub fn stiffness_scales(k: f64, b: f64) -> [f64; 9] {
    let (k2, b2) = (k * k, b * b);
    let (s0, s1, s2) = (k2, k2 * b, k2 * b2);
    [s0, s0, s1, s0, s0, s1, s1, s1, s2]
}

/// The factors of Cd at 3a + b (KB, KB², KB³): `scale[e] * d[DAMPING_DERIVATIVES[e]]`
/// is [`per_length`]'s Cd entry bit for bit.
pub fn damping_scales(k: f64, b: f64) -> [f64; 9] {
    let (b2, b3) = (b * b, b * b * b);
    let (s1, s2, s3) = (k * b, k * b2, k * b3);
    [s1, s1, s2, s1, s1, s2, s2, s2, s3]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The matrices of the module comment written out, entry by entry, as
    /// `per_length` computed them before it was built from the scales.
    fn written_out(d: &[f64; 18], k: f64, b: f64) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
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

    #[test]
    fn scales_times_derivatives_are_per_length_bit_for_bit() {
        let mut v = Values::default();
        for (i, x) in v.0.iter_mut().enumerate() {
            *x = (i as f64 * 0.731 - 4.3).sin() * 3.7;
        }
        for (k, b) in [(0.013, 31.0), (0.7, 1.0), (2.9, 0.37), (1.0 / 3.0, 12.7)] {
            let (cs, cd) = per_length(&v, k, b);
            let (ws, wd) = written_out(&v.0, k, b);
            let (ss, sd) = (stiffness_scales(k, b), damping_scales(k, b));
            for e in 0..9 {
                let s = ss[e] * v.0[STIFFNESS_DERIVATIVES[e]];
                let d = sd[e] * v.0[DAMPING_DERIVATIVES[e]];
                assert_eq!(s.to_bits(), cs[e / 3][e % 3].to_bits());
                assert_eq!(d.to_bits(), cd[e / 3][e % 3].to_bits());
                assert_eq!(ws[e / 3][e % 3].to_bits(), cs[e / 3][e % 3].to_bits());
                assert_eq!(wd[e / 3][e % 3].to_bits(), cd[e / 3][e % 3].to_bits());
            }
        }
    }
}
