//! The case's optional `uncertainty` block: the coefficients of variation of
//! the inputs and the Monte Carlo sample count and seed
//! (`docs/case-format.md`, "Uncertainty"). What is perturbed and how is
//! [`crate::uncertainty::perturbation`].

use super::reader::{show, type_name, Obj, Problems, Range};
use crate::derivatives::NAMES;
use crate::error::{join, ErrorCode};
use serde_json::Value;

/// Default CoV of every derivative curve (and quasi-steady coefficient).
pub const DEFAULT_DERIVATIVES_COV: f64 = 0.1;
/// Default CoV of every natural frequency.
pub const DEFAULT_FREQUENCY_COV: f64 = 0.02;
/// Default CoV of every mechanical damping ratio.
pub const DEFAULT_DAMPING_COV: f64 = 0.3;
/// Default CoV of every mass (generalized mass; a section's mass, inertia).
pub const DEFAULT_MASS_COV: f64 = 0.0;
/// Default number of Monte Carlo samples.
pub const DEFAULT_SAMPLES: usize = 1000;
/// Default seed.
pub const DEFAULT_SEED: u64 = 1;

/// Largest CoV of derivatives, frequencies and masses: truncated at ±3σ a
/// factor 1 + ε then stays at 0.1 or more, so that no curve changes sign
/// and no frequency or mass reaches zero.
pub const MAX_COV: f64 = 0.3;
/// Largest CoV of damping ratios ("uncertain by a factor of two"); the draw
/// is truncated to keep every damping ratio positive (and below 1).
pub const MAX_DAMPING_COV: f64 = 1.0;
/// Most samples a case may ask for (the run-time limit may allow fewer).
pub const MAX_SAMPLES: usize = 100_000;
/// Largest seed: 2⁵³, so that every accepted seed is an exact JSON number
/// in JavaScript too.
pub const MAX_SEED: u64 = 1 << 53;

/// Names accepted in `per_derivative` besides the 18 derivatives: the
/// static coefficients of a quasi-steady set.
pub const QUASI_STEADY_NAMES: [&str; 6] =
    ["cl", "cd", "cm", "dcl_dalpha", "dcd_dalpha", "dcm_dalpha"];

const KEYS: &[&str] = &[
    "derivatives_cov",
    "frequency_cov",
    "damping_cov",
    "mass_cov",
    "samples",
    "seed",
    "per_derivative",
];

/// The validated `uncertainty` block, every default filled in.
#[derive(Debug, Clone, PartialEq)]
pub struct UncertaintySpec {
    pub derivatives_cov: f64,
    pub frequency_cov: f64,
    pub damping_cov: f64,
    pub mass_cov: f64,
    pub samples: usize,
    pub seed: u64,
    /// CoV overrides by name (a derivative `H1`…`A6`, or a quasi-steady
    /// coefficient `cl`…`dcm_dalpha`), in the order written.
    pub per_derivative: Vec<(String, f64)>,
}

impl Default for UncertaintySpec {
    fn default() -> Self {
        UncertaintySpec {
            derivatives_cov: DEFAULT_DERIVATIVES_COV,
            frequency_cov: DEFAULT_FREQUENCY_COV,
            damping_cov: DEFAULT_DAMPING_COV,
            mass_cov: DEFAULT_MASS_COV,
            samples: DEFAULT_SAMPLES,
            seed: DEFAULT_SEED,
            per_derivative: Vec::new(),
        }
    }
}

impl UncertaintySpec {
    /// The CoV of the curve or coefficient `name`: its `per_derivative`
    /// override, else `derivatives_cov`.
    pub fn cov_of(&self, name: &str) -> f64 {
        self.per_derivative
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map_or(self.derivatives_cov, |(_, c)| *c)
    }
}

/// Read `/uncertainty` (`None` when absent or null; problems go to `p`).
pub fn parse_uncertainty(p: &mut Problems, v: Option<&Value>) -> Option<UncertaintySpec> {
    let v = v.filter(|v| !v.is_null())?;
    let obj = Obj::new(p, v, "/uncertainty", "the uncertainty block", KEYS)?;
    let d = UncertaintySpec::default();
    let cov = |p: &mut Problems, key: &str, what: &str, max: f64, default: f64| {
        obj.opt_number(p, key, what, Range::Between(0.0, max), default)
    };
    let derivatives_cov = cov(
        p,
        "derivatives_cov",
        "coefficient of variation of every derivative curve",
        MAX_COV,
        d.derivatives_cov,
    );
    let frequency_cov = cov(
        p,
        "frequency_cov",
        "coefficient of variation of every natural frequency",
        MAX_COV,
        d.frequency_cov,
    );
    let damping_cov = cov(
        p,
        "damping_cov",
        "coefficient of variation of every damping ratio",
        MAX_DAMPING_COV,
        d.damping_cov,
    );
    let mass_cov = cov(
        p,
        "mass_cov",
        "coefficient of variation of every mass",
        MAX_COV,
        d.mass_cov,
    );
    let samples = whole(
        p,
        obj.get("samples"),
        &obj.path_of("samples"),
        "number of Monte Carlo samples",
        1,
        MAX_SAMPLES as u64,
    )
    .map(|n| n.map_or(d.samples, |n| n as usize));
    let seed = whole(
        p,
        obj.get("seed"),
        &obj.path_of("seed"),
        "seed of the Monte Carlo samples",
        0,
        MAX_SEED,
    )
    .map(|n| n.unwrap_or(d.seed));
    let per_derivative = match obj.get("per_derivative") {
        None => Some(Vec::new()),
        Some(v) => parse_per_derivative(p, v, &obj.path_of("per_derivative")),
    };
    Some(UncertaintySpec {
        derivatives_cov: derivatives_cov?,
        frequency_cov: frequency_cov?,
        damping_cov: damping_cov?,
        mass_cov: mass_cov?,
        samples: samples?,
        seed: seed?,
        per_derivative: per_derivative?,
    })
}

/// An optional whole number in [lo, hi]: `Some(None)` when absent.
fn whole(
    p: &mut Problems,
    v: Option<&Value>,
    path: &str,
    what: &str,
    lo: u64,
    hi: u64,
) -> Option<Option<u64>> {
    let Some(v) = v else { return Some(None) };
    match v.as_f64() {
        Some(x) if x.fract() == 0.0 && x >= lo as f64 && x <= hi as f64 => Some(Some(x as u64)),
        _ => {
            let found = if v.is_number() {
                show(v)
            } else {
                format!("{} ({})", show(v), type_name(v))
            };
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!("{what} is {found}, expected a whole number from {lo} to {hi}"),
            );
            None
        }
    }
}

fn parse_per_derivative(p: &mut Problems, v: &Value, path: &str) -> Option<Vec<(String, f64)>> {
    let Some(map) = v.as_object() else {
        p.push(
            ErrorCode::InvalidInput,
            path,
            format!(
                "per_derivative is {} ({}), expected an object of CoVs by derivative name, e.g. {{\"A2\": 0.25}}",
                show(v),
                type_name(v)
            ),
        );
        return None;
    };
    let mut out = Vec::new();
    let mut ok = true;
    for (name, x) in map {
        let at = join(path, name);
        if !NAMES.contains(&name.as_str()) && !QUASI_STEADY_NAMES.contains(&name.as_str()) {
            p.push(
                ErrorCode::UnknownField,
                at,
                format!(
                    "unknown derivative \"{name}\" in per_derivative; expected one of: {}, {}",
                    NAMES.join(", "),
                    QUASI_STEADY_NAMES.join(", ")
                ),
            );
            ok = false;
            continue;
        }
        if x.is_null() {
            continue;
        }
        let what = format!("coefficient of variation of {name}");
        match super::reader::number(p, x, &at, &what, Range::Between(0.0, MAX_COV)) {
            Some(c) => out.push((name.clone(), c)),
            None => ok = false,
        }
    }
    ok.then_some(out)
}
