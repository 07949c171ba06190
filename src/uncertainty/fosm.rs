//! First-order second-moment (FOSM) estimate of the flutter speed's mean
//! and standard deviation from the exact sensitivities (docs/results.md,
//! `uncertainty`): U_f(θ(1 + ε)) ≈ U_f + Σ eᵢ·U_f·εᵢ with eᵢ the elasticity
//! of input or curve i, so mean ≈ U_f and var ≈ Σ (eᵢ·U_f·σᵢ)², the εᵢ
//! independent.
//!
//! The inputs counted are those the Monte Carlo perturbation draws
//! ([`super::perturbation`]), so that the two estimate the same thing:
//! - curves (`Sensitivity::curves`) of the case's **table** sets, σ the
//!   curve's CoV (`per_derivative`, else `derivatives_cov`);
//! - the static coefficients of quasi-steady sets (inputs at
//!   `/derivatives/SET/quasi_steady/COEFFICIENT`), σ the coefficient's CoV;
//! - inputs of the main structure (`/structure/…`) whose path ends in
//!   `/frequency_hz` (`frequency_cov`), `/damping_ratio` (`damping_cov`),
//!   `/generalized_mass`, or a section's `/mass` and `/inertia`
//!   (`mass_cov`).
//!
//! Table cells, Theodorsen sets (not perturbed), stages, air density and
//! deck width are not uncertain in this model and are left out; so are
//! per-length masses (the Monte Carlo draws each mode's generalized mass
//! instead, an elasticity the sensitivities do not give when Mg is computed
//! from them). σᵢ is the standard deviation of the truncated deviate:
//! cov·√(1 − 6φ(3)/(2Φ(3) − 1)) = 0.98658·cov for truncation at ±3σ.

use super::model::UncertaintyModel;
use crate::case::Case;
use crate::sensitivity::Sensitivity;
use serde::Serialize;

/// Standard deviation of a standard normal truncated at ±3, to the
/// digits shown: √(1 − 6φ(3)/(2Φ(3) − 1)), φ(3) = 0.004431848,
/// Φ(3) = 0.998650102.
pub const TRUNCATED_STD: f64 = 0.986_578_392_558_108_6;

/// The `fosm` object of the result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fosm {
    pub mean_m_s: f64,
    pub std_m_s: f64,
}

/// The estimate of a case with an `uncertainty` block at its main
/// structure's flutter point `flutter` = (U_f in m/s, K) of the
/// deterministic analysis: the result's `uncertainty.fosm`. `None` without
/// a flutter point, without the block, or when the sensitivities are not
/// defined there (a stability boundary tangent to the speed axis).
pub fn of_case(case: &Case, flutter: Option<(f64, f64)>) -> Option<Fosm> {
    let (u, k) = flutter?;
    let source = case.source.as_deref()?;
    let model = UncertaintyModel::of(case)?;
    crate::sensitivity::at_flutter(case, source, u, k)
        .ok()
        .map(|s| fosm(&s, &model, u))
}

/// FOSM mean and standard deviation at flutter speed `u_f` (m/s).
pub fn fosm(s: &Sensitivity, model: &UncertaintyModel, u_f: f64) -> Fosm {
    let spec = &model.spec;
    let term = |elasticity: f64, cov: f64| (elasticity * u_f * cov * TRUNCATED_STD).powi(2);
    let curves: f64 = s
        .curves
        .iter()
        .filter(|c| model.table_sets.contains(&c.set))
        .map(|c| {
            term(
                c.elasticity,
                spec.cov_of(c.derivative.trim_end_matches('*')),
            )
        })
        .sum();
    let inputs: f64 = s
        .inputs
        .iter()
        .filter_map(|i| input_cov(model, &i.path).map(|cov| term(i.elasticity, cov)))
        .sum();
    Fosm {
        mean_m_s: u_f,
        std_m_s: (curves + inputs).sqrt(),
    }
}

/// The CoV of the input at JSON pointer `path`, `None` when the model does
/// not perturb it.
fn input_cov(model: &UncertaintyModel, path: &str) -> Option<f64> {
    let spec = &model.spec;
    if let Some(rest) = path.strip_prefix("/derivatives/") {
        let (set, tail) = rest.split_once('/')?;
        let coefficient = tail.strip_prefix("quasi_steady/")?;
        let set = set.replace("~1", "/").replace("~0", "~");
        return model
            .quasi_steady_sets
            .contains(&set)
            .then(|| spec.cov_of(coefficient));
    }
    let rest = path.strip_prefix("/structure/")?;
    let last = rest.rsplit('/').next()?;
    match last {
        "frequency_hz" => Some(spec.frequency_cov),
        "damping_ratio" => Some(spec.damping_cov),
        "generalized_mass" => Some(spec.mass_cov),
        "mass" | "inertia" if rest == format!("section/{last}") => Some(spec.mass_cov),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::uncertainty::UncertaintySpec;
    use crate::sensitivity::{CurveSensitivity, InputSensitivity};

    fn input(path: &str, elasticity: f64) -> InputSensitivity {
        InputSensitivity {
            path: path.into(),
            value: 1.0,
            d_velocity: 0.0,
            d_frequency: 0.0,
            elasticity,
        }
    }

    fn curve(set: &str, derivative: &str, elasticity: f64) -> CurveSensitivity {
        CurveSensitivity {
            set: set.into(),
            derivative: derivative.into(),
            d_velocity: 0.0,
            elasticity,
        }
    }

    fn model() -> UncertaintyModel {
        UncertaintyModel {
            spec: UncertaintySpec {
                derivatives_cov: 0.1,
                frequency_cov: 0.02,
                damping_cov: 0.3,
                mass_cov: 0.05,
                samples: 10,
                seed: 1,
                per_derivative: vec![("A2".into(), 0.25), ("dcm_dalpha".into(), 0.2)],
            },
            table_sets: vec!["deck".into()],
            quasi_steady_sets: vec!["qs/3".into()],
        }
    }

    #[test]
    fn sums_the_perturbed_inputs_only() {
        let s = Sensitivity {
            inputs: vec![
                input("/structure/section/modes/1/frequency_hz", 0.8),
                input("/structure/section/modes/1/damping_ratio", 0.01),
                input("/structure/section/mass", -0.1),
                input("/structure/section/inertia", 0.4),
                input("/derivatives/qs~13/quasi_steady/dcm_dalpha", -0.5),
                // not perturbed: table cells, air, width, stages, Theodorsen
                input("/derivatives/deck/table/A2/3", 9.0),
                input("/air_density", 9.0),
                input("/deck_width", 9.0),
                input("/stages/0/structure/section/modes/0/frequency_hz", 9.0),
                input("/structure/modal/mass_per_length", 9.0),
            ],
            curves: vec![
                curve("deck", "A2", -0.3),
                curve("deck", "H1*", 0.05),
                curve("plate", "A2", 9.0),
            ],
        };
        let u = 50.0;
        let t = TRUNCATED_STD;
        let expected = [
            0.8 * 0.02,
            0.01 * 0.3,
            -0.1 * 0.05,
            0.4 * 0.05,
            -0.5 * 0.2,
            -0.3 * 0.25,
            0.05 * 0.1,
        ]
        .iter()
        .map(|x: &f64| (x * u * t).powi(2))
        .sum::<f64>()
        .sqrt();
        let f = fosm(&s, &model(), u);
        assert_eq!(f.mean_m_s, u);
        assert!(
            (f.std_m_s - expected).abs() <= 1e-12 * expected,
            "{} vs {expected}",
            f.std_m_s
        );
    }

    #[test]
    fn one_input_gives_elasticity_times_cov() {
        let s = Sensitivity {
            inputs: vec![input("/structure/modal/modes/0/frequency_hz", 2.0)],
            curves: Vec::new(),
        };
        let f = fosm(&s, &model(), 40.0);
        assert!((f.std_m_s - 2.0 * 40.0 * 0.02 * TRUNCATED_STD).abs() < 1e-12);
        let none = Sensitivity {
            inputs: Vec::new(),
            curves: Vec::new(),
        };
        assert_eq!(fosm(&none, &model(), 40.0).std_m_s, 0.0);
    }

    #[test]
    fn truncated_std_matches_its_formula() {
        // φ(3) and Φ(3) from libm: erfc(3/√2)/2 = 1 − Φ(3)
        let phi = (-4.5f64).exp() / (2.0 * std::f64::consts::PI).sqrt();
        let tail = 0.5 * libm::erfc(3.0 / std::f64::consts::SQRT_2);
        let v = 1.0 - 6.0 * phi / (1.0 - 2.0 * tail);
        assert!((v.sqrt() - TRUNCATED_STD).abs() < 1e-12, "{}", v.sqrt());
    }
}
