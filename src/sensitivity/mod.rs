//! Sensitivities of the flutter speed (docs/results.md, `sensitivity`): exact
//! derivatives of U_f and of the flutter frequency with respect to every
//! input of a case, by implicit differentiation of the flutter determinant at
//! the flutter point (Namini et al. 1992, eq. 15 with p = iK; [`point`]).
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
//!
//! The analysis with its sensitivities (`pkflutter --sensitivity`, JS
//! `sensitivity`) is [`crate::analyze`], then
//! [`crate::analysis::add_sensitivity`], which calls [`at_flutter`]. This module imports nothing of the analysis.

pub mod curves;
pub mod inputs;
pub mod point;
pub mod slopes;
pub mod types;
pub mod widths;

pub use types::{CurveSensitivity, InputSensitivity, Sensitivity};

use crate::case::Case;
use point::Linearised;
use serde_json::Value;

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
