//! The case's own types: the wind range, the profile's angles, the
//! stages and the whole validated case. The structures are the model of
//! [`crate::structure::model`].

use super::uncertainty::UncertaintySpec;
use crate::aero::FlutterSystem;
use crate::derivatives::{Source, TableConvention};
use crate::solver::Method;
use crate::structure::model::Structure;
use crate::structure::Airflow;

/// Speed unit of the wind range (and of `design_speed`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedUnit {
    MetresPerSecond,
    KilometresPerHour,
}

impl SpeedUnit {
    /// Factor from this unit to m/s.
    pub fn to_m_s(self) -> f64 {
        match self {
            SpeedUnit::MetresPerSecond => 1.0,
            SpeedUnit::KilometresPerHour => 1.0 / 3.6,
        }
    }
    pub fn as_str(self) -> &'static str {
        match self {
            SpeedUnit::MetresPerSecond => "m/s",
            SpeedUnit::KilometresPerHour => "km/h",
        }
    }
}

/// Wind-speed range, converted to m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wind {
    pub u_min: f64,
    pub u_max: f64,
    pub u_step: f64,
    /// The unit the user wrote (results are given in both).
    pub unit: SpeedUnit,
}

/// One angle of incidence of a flutter profile (paper Fig. 12).
#[derive(Debug, Clone, PartialEq)]
pub struct Incidence {
    pub angle_deg: f64,
    pub set: usize,
}

/// A construction stage.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    pub name: String,
    pub structure: Structure,
}

/// A whole, validated case.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub name: Option<String>,
    /// ρ in kg/m³.
    pub air_density: f64,
    /// B in m: the reference width of K = Bω/U and of the derivatives.
    pub deck_width: f64,
    pub convention: Option<TableConvention>,
    pub set_names: Vec<String>,
    pub sets: Vec<Source>,
    pub structure: Structure,
    pub wind: Wind,
    pub method: Method,
    /// The velocity the aerodynamic damping acts on (`aerodynamic_damping`;
    /// docs/method.md §3).
    pub aerodynamic_damping: crate::aero::AeroDamping,
    pub incidence: Vec<Incidence>,
    /// Design wind speed in m/s.
    pub design_speed: Option<f64>,
    pub stages: Vec<Stage>,
    /// The computed modes when the main structure is a `suspension_bridge`
    /// (then `structure` is its equivalent modal model).
    pub structure_modes: Option<crate::structure::suspension::BridgeModes>,
    /// The `uncertainty` block (docs/case-format.md, "Uncertainty"), when the
    /// case has one.
    pub uncertainty: Option<UncertaintySpec>,
    /// The JSON the case was read from, kept only when it has an
    /// `uncertainty` block: the first-order estimate needs the
    /// sensitivities, which read from it which widths and masses were
    /// written out rather than defaulted ([`crate::sensitivity::at_flutter`]).
    pub source: Option<std::sync::Arc<serde_json::Value>>,
}

impl Case {
    /// The air, reference width and derivative sets of the case: what the
    /// aerodynamics adds to a structure ([`crate::structure::build`]).
    pub fn airflow(&self) -> Airflow<'_> {
        Airflow {
            deck_width: self.deck_width,
            air_density: self.air_density,
            sets: &self.sets,
            set_names: &self.set_names,
            damping: self.aerodynamic_damping,
        }
    }

    /// The generalized system (eq. 9) of `structure` (the main one or a
    /// stage's) in this case's air; `set_override` replaces every derivative
    /// set (one angle of incidence).
    pub fn system(&self, structure: &Structure, set_override: Option<usize>) -> FlutterSystem {
        crate::structure::build(&self.airflow(), structure, set_override)
    }
}
