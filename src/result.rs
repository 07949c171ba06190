//! The result document (JSON; its CSV forms are in [`crate::export`]). Field names are a fixed
//! contract shared by the command-line program, the JS API and the page.

use serde::Serialize;

/// Speeds are reported in m/s and km/h.
pub fn km_h(u: f64) -> f64 {
    u * 3.6
}

/// The flutter point: the lowest speed where some mode's δ crosses zero.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Flutter {
    pub velocity_m_s: f64,
    pub velocity_km_h: f64,
    pub frequency_hz: f64,
    /// U/(N·B) at flutter, N the flutter frequency.
    pub reduced_velocity: f64,
    /// Reduced frequency K = Bω/U at flutter.
    pub reduced_frequency: f64,
    /// Name of the critical mode.
    pub mode: String,
    /// "damping-driven" or "stiffness-driven".
    pub kind: &'static str,
    /// Why it flutters: `participation`, `energy`, `dof_share`,
    /// `deck_motion` ([`crate::mechanism`]).
    #[serde(flatten)]
    pub mechanism: crate::mechanism::Mechanism,
}

/// Pre- and postflutter curves of one mode (paper Figs. 13-16). Points that
/// did not converge are left out (and reported in `warnings`).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct Curve {
    pub velocity_m_s: Vec<f64>,
    /// The paper's "logarithmic decrement" δ = Re p / Im p (growth per radian).
    pub delta: Vec<f64>,
    /// ζ = −δ/√(1+δ²); negative means unstable.
    pub damping_ratio: Vec<f64>,
    pub frequency_hz: Vec<f64>,
}

/// Where one mode's δ first crosses zero in the range (eq. 18b), refined
/// as the flutter point is; the critical mode's onset is the flutter point.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ModeOnset {
    pub velocity_m_s: f64,
    pub velocity_km_h: f64,
    pub frequency_hz: f64,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ModeResult {
    pub name: String,
    pub natural_frequency_hz: f64,
    /// Mechanical damping ratio as given.
    pub mechanical_damping_ratio: f64,
    pub generalized_mass: f64,
    /// Null when the mode's δ never goes from negative to ≥ 0 in the range
    /// (or is ≥ 0 from the first speed on).
    pub onset: Option<ModeOnset>,
    pub curve: Curve,
}

/// Scanlan's single-mode criterion for one mode.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Scanlan {
    pub mode: String,
    pub velocity_m_s: f64,
    pub velocity_km_h: f64,
    pub frequency_hz: f64,
}

/// Something the user should know about the result.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Warning {
    pub code: &'static str,
    pub message: String,
    /// JSON pointer to the input it concerns, when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub path: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub velocity_m_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mode: Option<String>,
}

/// The analysis of one structure with one derivative assignment.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct StructureResult {
    pub flutter: Option<Flutter>,
    pub modes: Vec<ModeResult>,
    /// One entry per mode, in mode order; null where the criterion predicts
    /// no flutter in the range.
    pub scanlan: Vec<Option<Scanlan>>,
}

/// One angle of a flutter profile (paper Fig. 12, Table 2).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ProfilePoint {
    pub angle_deg: f64,
    pub derivatives: String,
    pub flutter: Option<Flutter>,
    pub scanlan: Vec<Option<Scanlan>>,
    /// Flutter speed / design speed, when a design speed is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub margin: Option<f64>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct StageResult {
    pub name: String,
    #[serde(flatten)]
    pub result: StructureResult,
}

/// The case's verdict (docs/results.md, `governing`): the lowest flutter
/// speed over the main structure, every angle of incidence and every
/// construction stage, and how it compares with the design speed. Every
/// field is always present, `null` where it does not apply.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Governing {
    /// `"passes"`, `"fails"`, `"no_design_speed"`, `"no_flutter_in_range"`
    /// or `"below_range"`.
    pub verdict: &'static str,
    /// Whether the case is shown free of flutter up to the design speed:
    /// true, false, or null when the result cannot say.
    pub passes: Option<bool>,
    /// The governing flutter point, null without one.
    pub velocity_m_s: Option<f64>,
    pub velocity_km_h: Option<f64>,
    pub frequency_hz: Option<f64>,
    /// The critical mode of the governing structure (for `below_range`, the
    /// mode already unstable at the lowest speed).
    pub mode: Option<String>,
    /// The angle of incidence that governs; null for the main structure
    /// and for stages.
    pub angle_deg: Option<f64>,
    /// The construction stage that governs; null otherwise.
    pub stage: Option<String>,
    /// Governing flutter speed / design speed.
    pub margin: Option<f64>,
    /// `no_flutter_in_range` only: every structure is stable up to this
    /// speed (u_max, unless a static divergence or a sweep without a
    /// converged point ends the knowledge lower).
    pub stable_to_m_s: Option<f64>,
    /// `no_flutter_in_range` with a design speed: `stable_to_m_s` / design
    /// speed, a lower bound of the margin.
    pub margin_at_least: Option<f64>,
}

/// The whole result document.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Analysis {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub method: &'static str,
    /// `"harmonic"` or `"complex"`: the velocity the aerodynamic damping
    /// acts on (docs/method.md §3).
    pub aerodynamic_damping: &'static str,
    /// `derivative_convention` as stated in the case (null when not
    /// stated): the name, or the object with every field spelt out.
    pub derivative_convention: Option<serde_json::Value>,
    pub air_density: f64,
    pub deck_width: f64,
    /// The swept range in m/s.
    pub wind_m_s: [f64; 3],
    #[serde(flatten)]
    pub main: StructureResult,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub profile: Option<Vec<ProfilePoint>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design_speed_m_s: Option<f64>,
    /// Lowest flutter speed (main and profile) / design speed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub margin: Option<f64>,
    /// The verdict over the main structure, the profile and the stages.
    pub governing: Governing,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stages: Option<Vec<StageResult>>,
    /// The modes computed from a `suspension_bridge` structure
    /// ([`crate::structure::suspension::BridgeModes::to_json`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub structure_modes: Option<serde_json::Value>,
    /// Monte Carlo (and first-order) uncertainty of the flutter speed when
    /// the case has an `uncertainty` block; absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<crate::uncertainty::UncertaintyResult>,
    pub warnings: Vec<Warning>,
    /// pkflutter version that computed this.
    pub version: &'static str,
}

impl Analysis {
    /// The result document, as `serde_json::to_value` gives it (a
    /// non-finite number as `null`: the analysis has refused those already,
    /// [`crate::finite_value::to_finite_value`]).
    pub fn to_json(&self) -> serde_json::Value {
        crate::finite_value::to_value_lenient(self)
    }
}
