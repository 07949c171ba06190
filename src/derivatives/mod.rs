//! Flutter derivatives: where they come from (measured tables, Theodorsen's
//! flat plate, quasi-steady theory) and the two conventions they are quoted in.
//!
//! Internally every derivative is held in the `simiu-scanlan` convention
//! (forces referenced to ½ρU²B, 18 derivatives; docs/method.md §1). Heave h and
//! lift L are positive downward, sway p and drag D positive downwind, twist α
//! and moment M positive nose-up (Namini et al. 1992, Fig. 1 and eqs. 1-3).

pub mod convention;
pub mod quasi_steady;
pub mod table;
pub mod table_convention;
pub mod table_rules;
pub mod theodorsen;
pub mod values;

pub use convention::Convention;
pub use quasi_steady::QuasiSteady;
pub use table::{Interpolation, Origin, Table};
pub use table_convention::{Directions, Form, TableConvention};
pub use values::{index_of, Evaluated, Values, NAMES};

/// Where a derivative set comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// Tabulated against reduced velocity U/(NB), linear inter- and
    /// extrapolation as in the paper's program LEAF, or Polimi
    /// coefficients held constant beyond the table ([`Interpolation`]).
    Table(Box<Table>),
    /// Theodorsen's thin flat plate, computed exactly at any K.
    Theodorsen,
    /// Quasi-steady theory from static coefficients.
    QuasiSteady(QuasiSteady),
}

impl Source {
    /// Evaluate all 18 derivatives (`simiu-scanlan`) at reduced frequency
    /// K = Bω/U > 0.
    pub fn eval(&self, k: f64) -> Evaluated {
        match self {
            Source::Table(t) => t.eval(k),
            Source::Theodorsen => Evaluated {
                values: theodorsen::derivatives(k),
                extrapolated: false,
            },
            Source::QuasiSteady(q) => Evaluated {
                values: q.derivatives(k),
                extrapolated: false,
            },
        }
    }

    /// The derivatives `which` (storage order of `NAMES`) of [`Self::eval`]
    /// at K, bit for bit; a table interpolates only those columns.
    pub fn eval_columns<const N: usize>(&self, k: f64, which: &[usize; N]) -> [f64; N] {
        match self {
            Source::Table(t) => t.eval_columns(2.0 * std::f64::consts::PI / k, which),
            _ => {
                let d = self.eval(k).values.0;
                which.map(|c| d[c])
            }
        }
    }

    /// [`Self::eval`] at reduced velocity U/(NB) = 2π/K (K = Bω/U; Namini
    /// et al. 1992, step 7): a table is read at exactly `vr`, so its
    /// tabulated points come back exactly.
    pub fn eval_reduced_velocity(&self, vr: f64) -> Evaluated {
        match self {
            Source::Table(t) => t.eval_reduced_velocity(vr),
            _ => self.eval(2.0 * std::f64::consts::PI / vr),
        }
    }
}
