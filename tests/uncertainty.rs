//! Uncertainty of the flutter speed (docs/case-format.md, "Uncertainty"): the
//! Monte Carlo run's fast path against the full analysis, reproducibility
//! (seed, chunks), the summary against its definition, and the input checks.
//!
//! Tolerances: the fast path and the analysis refine the same bracket to
//! `flutter::SPEED_TOLERANCE` (1e-9 relative) each, from solvers whose
//! memories differ (the fast path's has not seen the roots above the
//! crossing), so they agree to 2e-9 relative; in practice to 1e-13.

mod common;

use common::{load, root};
use pkflutter::api::{uncertainty_samples, uncertainty_summary};
use pkflutter::case::{parse_case, Case};
use pkflutter::error::ErrorCode;
use pkflutter::solver::first_crossing::{first_crossing, FirstCrossing};
use pkflutter::solver::{flutter, sweep};
use pkflutter::uncertainty::{monte_carlo, perturbation, summarize};
use serde_json::{json, Value};

const AGREE: f64 = 2e-9;

/// Every example and validation case (file name, case JSON).
fn cases() -> Vec<(String, Value)> {
    let mut out = Vec::new();
    for dir in ["examples", "tests/data/validation"] {
        let mut names: Vec<String> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".json"))
            .collect();
        names.sort();
        for n in names {
            let rel = format!("{dir}/{n}");
            out.push((rel.clone(), load(&rel)));
        }
    }
    assert!(out.len() >= 8, "examples and validation cases found");
    out
}

fn with_uncertainty(v: &Value, u: Value) -> Case {
    let mut v = v.clone();
    v["uncertainty"] = u;
    parse_case(&v).unwrap_or_else(|e| panic!("{e}"))
}

/// The analysis's flutter speed of the main structure (None: no flutter).
fn analysed_speed(c: &Case) -> Option<f64> {
    let mut c = c.clone();
    c.uncertainty = None;
    pkflutter::analyze(&c, &Default::default())
        .map(|r| r.analysis)
        .unwrap()
        .main
        .flutter
        .map(|f| f.velocity_m_s)
}

fn speeds(c: &Case) -> Vec<f64> {
    sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step)
}

#[test]
fn fast_path_gives_the_analysis_flutter_speed_on_every_example() {
    let mut flutters = 0;
    for (name, v) in cases() {
        let c = parse_case(&v).unwrap();
        let sys = common::system(&c);
        let mut solver = c.method.solver(sys.m());
        let fast = first_crossing(&sys, &speeds(&c), solver.as_mut());
        match (analysed_speed(&c), fast) {
            (Some(u), FirstCrossing::Flutter(f)) => {
                flutters += 1;
                assert!(
                    (f - u).abs() <= AGREE * u,
                    "{name}: fast path {f} m/s, analysis {u} m/s"
                );
            }
            (None, FirstCrossing::Stable | FirstCrossing::BelowRange) => {}
            (u, f) => panic!("{name}: analysis {u:?}, fast path {f:?}"),
        }
    }
    assert!(flutters >= 6, "only {flutters} cases flutter");
}

#[test]
fn fast_path_agrees_with_the_full_sweep_on_perturbed_systems() {
    // the independent, slower method: the whole sweep, then locate, on the
    // same perturbed system
    for (name, v) in cases() {
        let c = with_uncertainty(&v, json!({ "samples": 12, "seed": 5 }));
        let spec = c.uncertainty.clone().unwrap();
        let base = common::system(&c);
        let sp = speeds(&c);
        for i in 0..12 {
            let sys = perturbation::apply(&base, &c, &perturbation::draw(&c, &spec, i));
            let mut s1 = c.method.solver(sys.m());
            let fast = first_crossing(&sys, &sp, s1.as_mut());
            let mut s2 = c.method.solver(sys.m());
            let sw = sweep::run(&sys, &sp, s2.as_mut());
            match (flutter::locate(&sys, &sw, s2.as_mut()), fast) {
                (flutter::Onset::Flutter(fp), FirstCrossing::Flutter(u)) => assert!(
                    (u - fp.velocity).abs() <= AGREE * fp.velocity,
                    "{name} sample {i}: fast {u}, full {}",
                    fp.velocity
                ),
                (flutter::Onset::Stable, FirstCrossing::Stable) => {}
                (flutter::Onset::UnstableAtStart { .. }, FirstCrossing::BelowRange) => {}
                (full, fast) => panic!("{name} sample {i}: full {full:?}, fast {fast:?}"),
            }
        }
    }
}

#[test]
fn with_every_cov_zero_every_sample_is_the_deterministic_flutter_speed() {
    let zero = json!({
        "derivatives_cov": 0, "frequency_cov": 0, "damping_cov": 0, "mass_cov": 0,
        "samples": 4, "seed": 9
    });
    for (name, v) in cases() {
        let c = with_uncertainty(&v, zero.clone());
        let expected = analysed_speed(&c);
        for (i, s) in monte_carlo::samples(&c, 0, 4)
            .unwrap()
            .into_iter()
            .enumerate()
        {
            match (expected, s) {
                (Some(u), FirstCrossing::Flutter(f)) => {
                    assert!((f - u).abs() <= AGREE * u, "{name} sample {i}: {f} vs {u}")
                }
                (None, FirstCrossing::Stable | FirstCrossing::BelowRange) => {}
                (u, s) => panic!("{name} sample {i}: analysis {u:?}, sample {s:?}"),
            }
        }
    }
}

fn box_case(samples: usize, seed: u64) -> Case {
    let mut v = load("examples/table3-box-luling.json");
    // the paper's km/h range, narrowed to where the samples flutter
    v["wind"] = json!({ "u_min": 300, "u_max": 1400, "u_step": 10, "unit": "km/h" });
    v["design_speed"] = json!(850);
    with_uncertainty(
        &v,
        json!({ "samples": samples, "seed": seed, "per_derivative": {"A2": 0.25} }),
    )
}

#[test]
fn p_below_design_is_the_empirical_fraction() {
    let c = box_case(60, 3);
    let samples = monte_carlo::samples(&c, 0, 60).unwrap();
    let d = c.design_speed.unwrap();
    let below = samples
        .iter()
        .filter(|s| match s {
            FirstCrossing::Flutter(u) => *u < d,
            FirstCrossing::BelowRange => true,
            FirstCrossing::Stable => false,
        })
        .count();
    let m = summarize(&c, &samples).unwrap();
    assert!(
        below > 0 && below < 60,
        "{below} of 60 below: the test needs both"
    );
    assert_eq!(m.p_below_design, Some(below as f64 / 60.0));
    // and the mean is that of the flutter speeds
    let speeds: Vec<f64> = samples
        .iter()
        .filter_map(|s| match s {
            FirstCrossing::Flutter(u) => Some(*u),
            _ => None,
        })
        .collect();
    let mean = speeds.iter().sum::<f64>() / speeds.len() as f64;
    assert!((m.mean_m_s.unwrap() - mean).abs() <= 1e-12 * mean);
    assert_eq!(m.no_flutter + m.below_range + speeds.len(), 60);
}

#[test]
fn chunks_give_the_same_samples_and_summary_bit_for_bit() {
    let c = box_case(30, 11);
    let one = monte_carlo::samples(&c, 0, 30).unwrap();
    let two = [
        monte_carlo::samples(&c, 0, 15).unwrap(),
        monte_carlo::samples(&c, 15, 15).unwrap(),
    ]
    .concat();
    let three = [
        monte_carlo::samples(&c, 0, 7).unwrap(),
        monte_carlo::samples(&c, 7, 13).unwrap(),
        monte_carlo::samples(&c, 20, 10).unwrap(),
    ]
    .concat();
    let bits = |l: &[FirstCrossing]| -> Vec<Option<u64>> {
        l.iter()
            .map(|s| match s {
                FirstCrossing::Flutter(u) => Some(u.to_bits()),
                _ => None,
            })
            .collect()
    };
    assert_eq!(bits(&one), bits(&two));
    assert_eq!(bits(&one), bits(&three));
    assert_eq!(one, three);
    // and through the JSON API, against what analyze reports
    let mut v = load("examples/table3-box-luling.json");
    v["wind"] = json!({ "u_min": 300, "u_max": 1400, "u_step": 10, "unit": "km/h" });
    v["design_speed"] = json!(850);
    v["uncertainty"] = json!({ "samples": 30, "seed": 11, "per_derivative": {"A2": 0.25} });
    let mut list = Vec::new();
    for (start, count) in [(0, 7), (7, 13), (20, 10)] {
        let chunk = uncertainty_samples(&v, &json!(start), &json!(count)).unwrap();
        list.extend(chunk["samples"].as_array().unwrap().iter().cloned());
    }
    let summary = uncertainty_summary(&v, &Value::Array(list)).unwrap();
    let analysed = pkflutter::api::analyze(&v, &Default::default()).unwrap();
    assert_eq!(
        summary.to_string(),
        analysed["uncertainty"]["monte_carlo"].to_string()
    );
    // the first-order estimate is there, at the deterministic U_f
    let fosm = &analysed["uncertainty"]["fosm"];
    assert_eq!(fosm["mean_m_s"], analysed["flutter"]["velocity_m_s"]);
    assert!(fosm["std_m_s"].as_f64().is_some_and(|s| s > 0.0), "{fosm}");
}

#[test]
fn the_same_seed_gives_the_same_samples_and_another_seed_others() {
    let a = monte_carlo::samples(&box_case(8, 21), 0, 8).unwrap();
    let b = monte_carlo::samples(&box_case(8, 21), 0, 8).unwrap();
    let c = monte_carlo::samples(&box_case(8, 22), 0, 8).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
    // draws themselves, bit for bit
    let case = box_case(8, 21);
    let spec = case.uncertainty.clone().unwrap();
    let d1 = perturbation::draw(&case, &spec, 5);
    let d2 = perturbation::draw(&case, &spec, 5);
    assert_eq!(d1, d2);
    assert_ne!(d1, perturbation::draw(&case, &spec, 6));
}

#[test]
fn the_perturbation_follows_the_model() {
    let v = load("tests/data/validation/three-mode-sway-drag.json");
    let c = with_uncertainty(
        &v,
        json!({ "derivatives_cov": 0.2, "frequency_cov": 0.1, "damping_cov": 0.9, "mass_cov": 0.1, "samples": 2000, "per_derivative": {"A2": 0} }),
    );
    let spec = c.uncertainty.clone().unwrap();
    let base = common::system(&c);
    let mut freq = Vec::new();
    for i in 0..2000 {
        let p = perturbation::draw(&c, &spec, i);
        for (s, f) in c.sets.iter().zip(&p.sets) {
            if let pkflutter::derivatives::Source::Table(_) = s {
                assert_eq!(f[13], 1.0, "A2 has CoV 0");
                assert!(f.iter().all(|x| (x - 1.0).abs() <= 0.6 + 1e-12));
            }
        }
        let sys = perturbation::apply(&base, &c, &p);
        for (m, b) in sys.modes.iter().zip(&base.modes) {
            assert!(m.damping_ratio > 0.0 && m.damping_ratio < 1.0);
            assert!((m.frequency_hz / b.frequency_hz - 1.0).abs() <= 0.3 + 1e-12);
        }
        freq.push(p.modes[0][0] - 1.0);
    }
    let n = freq.len() as f64;
    let mean = freq.iter().sum::<f64>() / n;
    let std = (freq.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    // truncated at ±3σ: std 0.98658·0.1; standard error of the std ≈ 1.6 %
    assert!(mean.abs() < 0.01, "mean ε {mean}");
    assert!((std / 0.098658 - 1.0).abs() < 0.05, "std ε {std}");
}

fn problems(v: &Value) -> Vec<(ErrorCode, String, String)> {
    parse_case(v).map(|_| Vec::new()).unwrap_or_else(|e| {
        e.problems
            .into_iter()
            .map(|p| (p.code, p.path, p.message))
            .collect()
    })
}

#[test]
fn invalid_uncertainty_blocks_name_the_field_value_and_range() {
    let base = load("examples/flat-plate-section.json");
    let bad = |u: Value| {
        let mut v = base.clone();
        v["uncertainty"] = u;
        problems(&v)
    };
    for (u, code, path, words) in [
        (
            json!({"derivatives_cov": 0.5}),
            ErrorCode::InvalidInput,
            "/uncertainty/derivatives_cov",
            vec!["0.5", "from 0 to 0.3"],
        ),
        (
            json!({"frequency_cov": -0.01}),
            ErrorCode::InvalidInput,
            "/uncertainty/frequency_cov",
            vec!["-0.01", "from 0 to 0.3"],
        ),
        (
            json!({"damping_cov": 1.5}),
            ErrorCode::InvalidInput,
            "/uncertainty/damping_cov",
            vec!["1.5", "from 0 to 1"],
        ),
        (
            json!({"mass_cov": "5 %"}),
            ErrorCode::InvalidInput,
            "/uncertainty/mass_cov",
            vec!["\"5 %\"", "expected a number"],
        ),
        (
            json!({"samples": 0}),
            ErrorCode::InvalidInput,
            "/uncertainty/samples",
            vec!["is 0", "whole number from 1 to 100000"],
        ),
        (
            json!({"samples": 10.5}),
            ErrorCode::InvalidInput,
            "/uncertainty/samples",
            vec!["10.5", "whole number"],
        ),
        (
            json!({"seed": -1}),
            ErrorCode::InvalidInput,
            "/uncertainty/seed",
            vec!["-1", "from 0 to 9007199254740992"],
        ),
        (
            json!({"per_derivative": {"A7": 0.1}}),
            ErrorCode::UnknownField,
            "/uncertainty/per_derivative/A7",
            vec!["A7", "H1"],
        ),
        (
            json!({"per_derivative": {"A2": 0.4}}),
            ErrorCode::InvalidInput,
            "/uncertainty/per_derivative/A2",
            vec!["0.4", "from 0 to 0.3"],
        ),
        (
            json!({"per_derivative": [0.1]}),
            ErrorCode::InvalidInput,
            "/uncertainty/per_derivative",
            vec!["[0.1]", "object"],
        ),
        (
            json!({"sample": 10}),
            ErrorCode::UnknownField,
            "/uncertainty/sample",
            vec!["sample", "samples"],
        ),
        (
            json!(true),
            ErrorCode::InvalidInput,
            "/uncertainty",
            vec!["true", "object"],
        ),
    ] {
        let p = bad(u.clone());
        let hit = p.iter().find(|(_, at, _)| at == path);
        let Some((c, _, msg)) = hit else {
            panic!("{u}: no problem at {path}: {p:?}")
        };
        assert_eq!(*c, code, "{u}: {msg}");
        for w in words {
            assert!(msg.contains(w), "{u}: message {msg:?} lacks {w:?}");
        }
    }
    // every problem at once, with those elsewhere in the case
    let mut v = base.clone();
    v["deck_width"] = json!(-1);
    v["uncertainty"] = json!({"samples": 0, "seed": 0.5});
    let p = problems(&v);
    for path in ["/deck_width", "/uncertainty/samples", "/uncertainty/seed"] {
        assert!(p.iter().any(|(_, at, _)| at == path), "{path}: {p:?}");
    }
    // null is absent, and an empty block takes every default
    let mut v = base.clone();
    v["uncertainty"] = Value::Null;
    assert!(parse_case(&v).unwrap().uncertainty.is_none());
    v["uncertainty"] = json!({});
    let spec = parse_case(&v).unwrap().uncertainty.unwrap();
    assert_eq!(
        (
            spec.derivatives_cov,
            spec.frequency_cov,
            spec.damping_cov,
            spec.mass_cov,
            spec.samples,
            spec.seed
        ),
        (0.1, 0.02, 0.3, 0.0, 1000, 1)
    );
}

#[test]
fn the_api_checks_its_arguments() {
    let mut v = load("examples/flat-plate-section.json");
    let no_block = uncertainty_samples(&v, &json!(0), &json!(1)).unwrap_err();
    assert_eq!(no_block.first().code, ErrorCode::MissingField);
    assert_eq!(no_block.first().path, "/uncertainty");
    v["uncertainty"] = json!({"samples": 10});
    for (start, count, path) in [
        (json!(10), json!(1), "/start"),
        (json!(-1), json!(1), "/start"),
        (json!(4), json!(7), "/count"),
        (json!("0"), json!(1), "/start"),
        (json!(0), json!(0.5), "/count"),
    ] {
        let e = uncertainty_samples(&v, &start, &count).unwrap_err();
        assert_eq!(e.first().path, path, "{start} {count}: {e}");
        assert_eq!(e.first().code, ErrorCode::InvalidInput);
    }
    let ok = uncertainty_samples(&v, &json!(8), &json!(2)).unwrap();
    assert_eq!(ok["samples"].as_array().unwrap().len(), 2);
    for (samples, path) in [
        (json!([]), "/samples"),
        (json!({"samples": []}), "/samples"),
        (json!([{"outcome": "flutter"}]), "/samples/0"),
        (
            json!([{"outcome": "flutter", "velocity_m_s": 50}, {"outcome": "stable", "velocity_m_s": null}]),
            "/samples/1",
        ),
        (
            json!([{"outcome": "no_flutter", "velocity_m_s": 3}]),
            "/samples/0",
        ),
        (
            Value::Array(vec![
                json!({"outcome": "no_flutter", "velocity_m_s": null});
                11
            ]),
            "/samples",
        ),
    ] {
        let e = uncertainty_summary(&v, &samples).unwrap_err();
        assert_eq!(e.first().path, path, "{samples}: {e}");
    }
    // the text form reads its numbers as JSON
    let t = pkflutter::api::text::uncertainty_samples(Some(&v.to_string()), Some("0"), Some("2"))
        .unwrap();
    let t: Value = serde_json::from_str(&t).unwrap();
    assert_eq!(t["count"], json!(2));
    assert!(
        pkflutter::api::text::uncertainty_samples(Some(&v.to_string()), None, Some("2")).is_err()
    );
}

/// The sensitivities of the main flutter point, from the JSON the case was
/// read from (kept in `Case::source` when it has an uncertainty block).
fn sensitivity_of(case: &Case) -> Option<pkflutter::sensitivity::Sensitivity> {
    let source = case.source.as_deref()?;
    let mut c = case.clone();
    c.uncertainty = None;
    common::sensitivity_of(&c, source).ok()?.1
}

#[test]
fn monte_carlo_agrees_with_fosm_for_small_cov() {
    // every input at 1 % CoV: U_f is then nearly linear in them, so the
    // Monte Carlo mean and std agree with FOSM to well within 5 %; 4000
    // samples give the std to about 1/√(2·4000) = 1.1 %
    let one_percent = json!({
        "derivatives_cov": 0.01, "frequency_cov": 0.01, "damping_cov": 0.01, "mass_cov": 0.01,
        "samples": 4000, "seed": 2
    });
    for rel in [
        // not table3-box-luling: its flutter point sits just past a row of
        // its linearly interpolated table, where U_f has a kink in K, so at
        // 1 % CoV the samples straddle it and the Monte Carlo std is 17 %
        // above the (correct, one-sided) first-order slope; measured, kept
        // out of this test of the first-order estimate on smooth cases
        "examples/flat-plate-section.json",
        "examples/luling-like-profile.json",
        "examples/quasi-steady-box.json",
        "tests/data/validation/modal-coupled.json",
    ] {
        // the range reaches well past U_f (table3-box-luling's ends 1.5 %
        // above it), so that no sample leaves it
        let mut v = load(rel);
        let u_max = v["wind"]["u_max"].as_f64().unwrap();
        v["wind"]["u_max"] = json!(1.5 * u_max);
        let c = with_uncertainty(&v, one_percent.clone());
        let u_f = analysed_speed(&c).expect("the case flutters");
        let s = sensitivity_of(&c).expect("the sensitivity module is wired in");
        let model = pkflutter::uncertainty::UncertaintyModel::of(&c).unwrap();
        let f = pkflutter::uncertainty::fosm::fosm(&s, &model, u_f);
        // the analysis's own `uncertainty.fosm` is this estimate
        let mut small = c.clone();
        small.uncertainty.as_mut().unwrap().samples = 1;
        let analysed = pkflutter::analyze(&small, &Default::default())
            .map(|r| r.analysis)
            .unwrap();
        assert_eq!(
            analysed.uncertainty.as_ref().and_then(|u| u.fosm.clone()),
            Some(f.clone()),
            "{rel}"
        );
        let samples = monte_carlo::samples(&c, 0, 4000).unwrap();
        let m = summarize(&c, &samples).unwrap();
        assert_eq!(m.no_flutter + m.below_range, 0, "{rel}");
        let (mean, std) = (m.mean_m_s.unwrap(), m.std_m_s.unwrap());
        assert!(
            (mean - f.mean_m_s).abs() <= 0.05 * f.mean_m_s,
            "{rel}: mean {mean} vs {}",
            f.mean_m_s
        );
        assert!(
            (std - f.std_m_s).abs() <= 0.05 * f.std_m_s,
            "{rel}: std {std} vs {}",
            f.std_m_s
        );
    }
}

/// `uncertainty_fosm` solves the main structure alone and gives what the
/// whole analysis reports, bit for bit: the flutter speed, the design speed
/// and `uncertainty.fosm`, on every example and validation case with a
/// block (the profile case's main point too), and nulls without flutter.
#[test]
fn the_first_order_estimate_alone_is_analyze_s() {
    let mut checked = 0;
    for (file, v) in cases() {
        let mut v = v.clone();
        if v.get("uncertainty").is_none() {
            v["uncertainty"] = json!({"mass_cov": 0.05});
        }
        // a small run: the estimate does not depend on the samples
        v["uncertainty"]["samples"] = json!(2);
        let analysed = pkflutter::api::analyze(&v, &Default::default()).unwrap();
        let got = pkflutter::api::uncertainty_fosm(&v).unwrap_or_else(|e| panic!("{file}: {e}"));
        let want = json!({
            "flutter_velocity_m_s": analysed["flutter"]["velocity_m_s"],
            "design_speed_m_s": analysed.get("design_speed_m_s").cloned().unwrap_or(Value::Null),
            "fosm": analysed["uncertainty"]["fosm"],
        });
        assert_eq!(got.to_string(), want.to_string(), "{file}");
        checked += usize::from(got["fosm"].is_object());
    }
    assert!(checked >= 8, "{checked} cases with an estimate");
    // no flutter in the range: no estimate; no block: refused
    let mut v = load("examples/flat-plate-section.json");
    v["wind"] = json!({"u_min": 1, "u_max": 20, "u_step": 1});
    v["design_speed"] = json!(18);
    v["uncertainty"] = json!({});
    assert_eq!(
        pkflutter::api::uncertainty_fosm(&v).unwrap(),
        json!({"flutter_velocity_m_s": null, "design_speed_m_s": 18.0, "fosm": null})
    );
    let e =
        pkflutter::api::uncertainty_fosm(&load("examples/flat-plate-section.json")).unwrap_err();
    assert_eq!(
        (e.problems[0].code, e.problems[0].path.as_str()),
        (ErrorCode::MissingField, "/uncertainty")
    );
}
