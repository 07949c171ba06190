//! What is uncertain in a case: its `uncertainty` block and which of its
//! derivative sets are tables and quasi-steady sets.

use crate::case::uncertainty::UncertaintySpec;
use crate::case::Case;
use crate::derivatives::Source;

/// The spec with what the model needs to know of the case's sets.
#[derive(Debug, Clone, PartialEq)]
pub struct UncertaintyModel {
    pub spec: UncertaintySpec,
    /// Names of the table sets (their curves are perturbed).
    pub table_sets: Vec<String>,
    /// Names of the quasi-steady sets (their coefficients are perturbed).
    pub quasi_steady_sets: Vec<String>,
}

impl UncertaintyModel {
    /// The model of a case with an `uncertainty` block.
    pub fn of(case: &Case) -> Option<Self> {
        let spec = case.uncertainty.clone()?;
        let named = |f: fn(&Source) -> bool| {
            case.set_names
                .iter()
                .zip(&case.sets)
                .filter(|(_, s)| f(s))
                .map(|(n, _)| n.clone())
                .collect()
        };
        Some(UncertaintyModel {
            spec,
            table_sets: named(|s| matches!(s, Source::Table(_))),
            quasi_steady_sets: named(|s| matches!(s, Source::QuasiSteady(_))),
        })
    }
}
