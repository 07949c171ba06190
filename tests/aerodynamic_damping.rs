//! The two in-wind damping definitions (`aerodynamic_damping`,
//! docs/method.md §3): the same flutter point either way, and with
//! `"complex"` the pK-F and eigen solvers agree point for point along the
//! curves. The complex curves themselves are checked against the
//! independent reference and the IABSE benchmark in tests/iabse.rs.

mod common;
use common::*;
use pkflutter::result::{Analysis, Flutter};
use serde_json::{json, Value};

/// Every example and validation case.
fn cases() -> Vec<(String, Value)> {
    ["examples", "tests/data/validation"]
        .into_iter()
        .flat_map(json_files)
        .map(|rel| {
            let v = load(&rel);
            (rel, v)
        })
        .collect()
}

fn analyze(v: &Value, method: &str, damping: &str) -> Analysis {
    let mut v = v.clone();
    v["aerodynamic_damping"] = json!(damping);
    run(&case_with_method(&v, method))
}

/// Every flutter point of an analysis: main, profile angles, stages.
fn flutter_points(a: &Analysis) -> Vec<(String, Option<Flutter>)> {
    let mut out = vec![("main".to_string(), a.main.flutter.clone())];
    for p in a.profile.iter().flatten() {
        out.push((format!("angle {}", p.angle_deg), p.flutter.clone()));
    }
    for s in a.stages.iter().flatten() {
        out.push((format!("stage {}", s.name), s.result.flutter.clone()));
    }
    out
}

#[test]
fn the_flutter_point_is_the_same_with_either_definition() {
    let mut compared = 0;
    for (rel, v) in cases() {
        for method in ["pkf", "eigen"] {
            let h = analyze(&v, method, "harmonic");
            let c = analyze(&v, method, "complex");
            assert_eq!(h.aerodynamic_damping, "harmonic");
            assert_eq!(c.aerodynamic_damping, "complex");
            for ((label, fh), (_, fc)) in flutter_points(&h).into_iter().zip(flutter_points(&c)) {
                match (fh, fc) {
                    (Some(fh), Some(fc)) => {
                        let du = rel_err(fc.velocity_m_s, fh.velocity_m_s);
                        let df = rel_err(fc.frequency_hz, fh.frequency_hz);
                        assert!(
                            du < 1e-9 && df < 1e-9,
                            "{rel} {method} {label}: U {} vs {}, f {} vs {}",
                            fc.velocity_m_s,
                            fh.velocity_m_s,
                            fc.frequency_hz,
                            fh.frequency_hz
                        );
                        assert_eq!(fc.mode, fh.mode, "{rel} {method} {label}");
                        assert_eq!(fc.kind, fh.kind, "{rel} {method} {label}");
                        compared += 1;
                    }
                    (None, None) => {}
                    (a, b) => panic!("{rel} {method} {label}: {a:?} vs {b:?}"),
                }
            }
        }
    }
    assert!(compared >= 20, "{compared} flutter points compared");
}

#[test]
fn complex_curves_differ_from_harmonic_ones_away_from_flutter() {
    // the flat plate's heave mode at 60 m/s: heavily damped, so the two
    // definitions differ clearly (the IABSE 11a numbers: 0.3034 complex)
    let v = load("examples/iabse-11a-flat-plate.json");
    let zeta_at = |a: &Analysis, u: f64| {
        let c = &a.main.modes[0].curve;
        let i = c.velocity_m_s.iter().position(|&x| x == u).unwrap();
        c.damping_ratio[i]
    };
    let h = analyze(&v, "pkf", "harmonic");
    let c = analyze(&v, "pkf", "complex");
    let (zh, zc) = (zeta_at(&h, 60.0), zeta_at(&c, 60.0));
    assert!(zc > 1.1 * zh, "complex {zc} vs harmonic {zh}");
}

/// Up to the flutter speed, where every mode is stable and its curve is the
/// one the in-wind values describe (past it, two roots of a mode can come
/// close and the two solvers may follow different ones).
#[test]
fn pkf_and_eigen_give_the_same_complex_curves_below_flutter() {
    let mut points = 0;
    for (rel, v) in cases() {
        let a = analyze(&v, "pkf", "complex");
        let b = analyze(&v, "eigen", "complex");
        let limit = a
            .main
            .flutter
            .as_ref()
            .map_or(f64::INFINITY, |f| f.velocity_m_s);
        for (ma, mb) in a.main.modes.iter().zip(&b.main.modes) {
            let (ca, cb) = (&ma.curve, &mb.curve);
            for (i, u) in ca.velocity_m_s.iter().enumerate() {
                if *u > limit {
                    break;
                }
                let Some(j) = cb.velocity_m_s.iter().position(|x| x == u) else {
                    continue;
                };
                // relative to the size of the root: |p| ∝ f·√(1 + δ²)
                let scale = ca.frequency_hz[i] * (1.0 + ca.delta[i] * ca.delta[i]).sqrt();
                let df = (ca.frequency_hz[i] - cb.frequency_hz[j]).abs() / scale;
                let dd = (ca.delta[i] - cb.delta[j]).abs() * ca.frequency_hz[i] / scale;
                assert!(
                    df < 1e-7 && dd < 1e-7,
                    "{rel} mode {} at {u} m/s: f {} vs {}, delta {} vs {}",
                    ma.name,
                    ca.frequency_hz[i],
                    cb.frequency_hz[j],
                    ca.delta[i],
                    cb.delta[j]
                );
                points += 1;
            }
        }
    }
    assert!(points > 1000, "{points} points compared");
}
