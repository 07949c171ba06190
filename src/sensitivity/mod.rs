//! Sensitivities of the flutter speed (issue 12): exact derivatives of U_f
//! and of the flutter frequency with respect to every input of a case, by
//! implicit differentiation of the flutter determinant at the flutter point
//! (Namini et al. 1992, eq. 15 with p = iK; [`point`]).
//!
//! - [`point`]: the polished flutter point, the right and left null
//!   vectors, g_U, g_K and the 2×2 solve;
//! - [`slopes`]: dd/dK of tables, the flat plate and quasi-steady sets;
//! - [`inputs`]: each input's path, value and ∂F/∂θ;
//! - [`curves`]: each derivative curve scaled by 1 + ε;
//! - [`widths`]: which deck portions take their width from `deck_width`;
//! - [`types`]: the records (pinned field names).
//!
//! Cost: the analysis, one more assembly of the main structure, a polish of
//! a few determinants, two null vectors and O(inputs) small contractions.
//! Only the main structure's flutter point is differentiated (not the
//! profile's angles, not the stages).

pub mod curves;
pub mod inputs;
pub mod point;
pub mod slopes;
pub mod types;
pub mod widths;

pub use types::{CurveSensitivity, InputSensitivity, Sensitivity};

use crate::case::{parse_case, Case};
use crate::error::Error;
use crate::result::Warning;
use point::Linearised;
use serde_json::Value;

/// The result document of the case given as JSON, with its `sensitivity`
/// (null, and a warning, when there is no flutter point to differentiate).
pub fn sensitivity(input: &Value) -> Result<Value, Error> {
    let case = parse_case(input)?;
    sensitivity_of_case(&case, input).map(|(doc, _)| doc)
}

/// [`sensitivity`] of a case already parsed from `input` (the JSON it was
/// read from: which widths and masses are given there, rather than taken
/// by default, decides what the deck width and the masses per length move,
/// and the values are reported as written). Returns the result document
/// (with `sensitivity`) and the sensitivities themselves.
pub fn sensitivity_of_case(
    case: &Case,
    input: &Value,
) -> Result<(Value, Option<Sensitivity>), Error> {
    let mut analysis = crate::analysis::analyze_case(case)?;
    let outcome = match &analysis.main.flutter {
        None => Err(
            "no sensitivities: there is no flutter point in the range to differentiate (see the other warnings)"
                .to_string(),
        ),
        Some(f) => at_flutter(case, input, f.velocity_m_s, f.reduced_frequency),
    };
    let s = match outcome {
        Ok(s) => Some(s),
        Err(message) => {
            analysis.warnings.push(Warning {
                code: "sensitivity_unavailable",
                message,
                path: None,
                velocity_m_s: analysis.main.flutter.as_ref().map(|f| f.velocity_m_s),
                mode: None,
            });
            None
        }
    };
    let mut doc = analysis.to_json();
    if let Value::Object(o) = &mut doc {
        o.insert(
            "sensitivity".into(),
            serde_json::to_value(&s).expect("finite numbers and strings"),
        );
    }
    Ok((doc, s))
}

/// The sensitivities at the main structure's flutter point near speed `u`
/// (m/s) and reduced frequency `k` (the result's `velocity_m_s` and
/// `reduced_frequency`); an explanation when they are not defined there.
pub fn at_flutter(case: &Case, input: &Value, u: f64, k: f64) -> Result<Sensitivity, String> {
    let (sys, follows_b) = widths::system_by_width(case, input);
    let lin = Linearised::at(&sys, u, k);
    if !lin.regular() {
        return Err(format!("no sensitivities: at the flutter point ({u:.6} m/s) the flutter determinant's derivatives in U and K are parallel (the stability boundary is tangent there), so U_f is not differentiable"));
    }
    let uf = lin.u;
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut list = Vec::new();
    for p in inputs::partials(case, input, &sys, &follows_b, &lin) {
        let (du, dk) = lin.solve(p.g).ok_or("no sensitivities: singular system")?;
        let domega = (lin.k * du + lin.u * dk) / sys.b + p.omega_direct;
        list.push(InputSensitivity {
            path: p.path,
            value: p.value,
            d_velocity: du,
            d_frequency: domega / two_pi,
            elasticity: p.value / uf * du,
        });
    }
    let mut curves = Vec::new();
    for (s, d, g) in curves::partials(&sys, &lin) {
        let (du, _) = lin.solve(g).ok_or("no sensitivities: singular system")?;
        curves.push(CurveSensitivity {
            set: sys.set_names[s].clone(),
            derivative: crate::derivatives::NAMES[d].to_string(),
            d_velocity: du,
            elasticity: du / uf,
        });
    }
    let finite = list.iter().all(|x| {
        [x.value, x.d_velocity, x.d_frequency, x.elasticity]
            .iter()
            .all(|v| v.is_finite())
    }) && curves
        .iter()
        .all(|c| c.d_velocity.is_finite() && c.elasticity.is_finite());
    if !finite {
        return Err("no sensitivities: the computation produced a non-finite number at the flutter point; please report this case".into());
    }
    crate::sort::sort_by(&mut list, |a, b| {
        b.elasticity
            .abs()
            .total_cmp(&a.elasticity.abs())
            .then_with(|| a.path.cmp(&b.path))
    });
    crate::sort::sort_by(&mut curves, |a, b| {
        b.elasticity
            .abs()
            .total_cmp(&a.elasticity.abs())
            .then_with(|| a.set.cmp(&b.set))
            .then_with(|| a.derivative.cmp(&b.derivative))
    });
    Ok(Sensitivity {
        inputs: list,
        curves,
    })
}
