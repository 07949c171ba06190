//! The shape integrals of one aerodynamic group when every mode moves in one
//! degree of freedom (pure heave, sway or torsion modes, as in most modal
//! models and every section model).
//!
//! Entry (i, j) of the generalized aerodynamic matrices is then one term,
//! c_ab(K)·∫φᵢᵃφⱼᵇ with a, b the families of modes i and j (eq. 9 with the
//! per-length coefficients of [`super::coefficients`]), so that row i of
//! the flutter matrix is, over all its columns at once, a row of
//! coefficients c_a·(family of each column) times a row of integrals:
//! [`crate::solver::determinant`] builds it that way, two columns at a
//! time, with no zero fill and no per-entry index.

use crate::lanes::padded;

/// The family of a mode with no aerodynamic shape integral in the group.
pub const NONE: u8 = 3;

/// One group's shape integrals, one number per entry.
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyBlocks {
    /// Family of each mode: 0 heave, 1 sway, 2 torsion (the index a of
    /// ∫φᵃφᵇ), [`NONE`] without integrals.
    pub family: Vec<u8>,
    /// X[i·n + j] = ∫φᵢᵃφⱼᵇ, a and b the families of modes i and j (0 when
    /// either has none), row stride n = [`padded`]`(m)`, the column past an
    /// odd m zero.
    pub values: Vec<f64>,
}

impl FamilyBlocks {
    /// The blocks of `ab` (`ab[a][b][i·m + j]` = ∫φᵢᵃφⱼᵇ) with the modes of
    /// `support[a]` (those with an a-component), or None when a mode has
    /// more than one degree of freedom.
    pub fn of(ab: &[[Vec<f64>; 3]; 3], support: &[Vec<usize>; 3], m: usize) -> Option<Self> {
        let mut family = vec![NONE; m];
        for (a, modes) in support.iter().enumerate() {
            for &i in modes {
                if family[i] != NONE {
                    return None;
                }
                family[i] = a as u8;
            }
        }
        let n = padded(m);
        let mut values = vec![0.0; m * n];
        for (i, &a) in family.iter().enumerate() {
            for (j, &b) in family.iter().enumerate() {
                if a != NONE && b != NONE {
                    values[i * n + j] = ab[a as usize][b as usize][i * m + j];
                }
            }
        }
        Some(FamilyBlocks { family, values })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::ShapeIntegrals;

    #[test]
    fn pure_modes_give_one_integral_per_entry_and_mixed_ones_none() {
        // modes: 0 torsion, 1 heave, 2 none
        let mut s = ShapeIntegrals::zeros(3);
        s.add_point(1.0, &[[0.0, 0.0, 2.0], [3.0, 0.0, 0.0], [0.0; 3]]);
        let b = FamilyBlocks::of(&s.ab, &s.support, 3).unwrap();
        assert_eq!(b.family, vec![2, 0, NONE]);
        // stride 4: ∫φᵅφᵅ = 4, ∫φᵅφʰ = 6, ∫φʰφʰ = 9; the padding column 0
        assert_eq!(
            b.values,
            [4.0, 6.0, 0.0, 0.0, 6.0, 9.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        );
        // a mode with heave and torsion
        let mut mixed = ShapeIntegrals::zeros(2);
        mixed.add_point(1.0, &[[1.0, 0.0, 1.0], [0.0, 1.0, 0.0]]);
        assert_eq!(FamilyBlocks::of(&mixed.ab, &mixed.support, 2), None);
    }
}
