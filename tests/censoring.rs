//! Monte Carlo censoring (docs/results.md, `uncertainty`): a sample without
//! flutter up to u_max is counted, ranked above every flutter speed, and
//! bounds the quantiles it makes unknown; the mean and std are of the
//! `fluttered` samples. Checked against the samples themselves
//! (`uncertainty_samples`), not against numbers written here.

mod common;
use common::*;
use serde_json::{json, Value};

#[test]
fn samples_without_flutter_are_counted_and_bound_the_quantiles() {
    let mut v = load("examples/flat-plate-section.json");
    let u_f = run(&case("examples/flat-plate-section.json"))
        .main
        .flutter
        .unwrap()
        .velocity_m_s;
    // u_max just above the deterministic flutter speed: about half the
    // scattered samples flutter beyond it
    let u_max = (u_f + 0.5).round();
    v["wind"] = json!({"u_min": 40, "u_max": u_max, "u_step": 1});
    v["uncertainty"] = json!({"frequency_cov": 0.03, "samples": 40, "seed": 3});
    let doc = pkflutter::api::analyze(&v, &Default::default()).unwrap();
    let mc = &doc["uncertainty"]["monte_carlo"];
    let samples = pkflutter::api::uncertainty_samples(&v, &json!(0), &json!(40)).unwrap();
    let samples = samples["samples"].as_array().unwrap();
    let speeds: Vec<f64> = samples
        .iter()
        .filter(|s| s["outcome"] == "flutter")
        .map(|s| s["velocity_m_s"].as_f64().unwrap())
        .collect();
    let count = |o: &str| samples.iter().filter(|s| s["outcome"] == o).count();
    let (none, below) = (count("no_flutter"), count("below_range"));
    assert!(
        none > 0 && !speeds.is_empty(),
        "{none} without flutter, {} with",
        speeds.len()
    );
    assert_eq!(mc["fluttered"], json!(speeds.len()));
    assert_eq!(mc["no_flutter"], json!(none));
    assert_eq!(mc["below_range"], json!(below));
    assert_eq!(speeds.len() + none + below, 40);
    // the mean is of the samples that fluttered
    let mean = speeds.iter().sum::<f64>() / speeds.len() as f64;
    assert!((mc["mean_m_s"].as_f64().unwrap() - mean).abs() < 1e-9 * mean);
    // p95 needs samples above u_max: unknown, bounded below by the
    // interpolation to u_max
    assert_eq!(mc["quantiles"]["p95"], Value::Null);
    let p95 = &mc["quantiles_censored"]["p95"];
    assert_eq!(p95["side"], "above_u_max");
    let bound = p95["bound_m_s"].as_f64().unwrap();
    let top = speeds.iter().copied().fold(f64::MIN, f64::max);
    assert!(bound >= top - 1e-9 && bound <= u_max + 1e-9, "{bound}");
    // p05 is known (the low samples flutter in the range): no censoring
    if mc["quantiles"]["p05"].is_number() {
        assert_eq!(mc["quantiles_censored"]["p05"], Value::Null);
    }
    // every known quantile has no censoring entry, every null one has one
    for q in ["p05", "p50", "p95"] {
        assert_eq!(
            mc["quantiles"][q].is_null(),
            !mc["quantiles_censored"][q].is_null(),
            "{q}"
        );
    }
}
