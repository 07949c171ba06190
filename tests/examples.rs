//! Every shipped example is also a test that asserts its headline number.
//! The numbers are this program's own results, each cross-checked in
//! tests/validation.rs against the exact oracle (to ~1e-13) and, for the
//! flat plate, in tests/physics.rs against Selberg's formula (within 3 %).
//! Tolerance 1e-6 relative: tight enough to catch any change of method.

mod common;
use common::*;
use serde_json::Value;

fn flutter_km_h(rel: &str) -> f64 {
    run(&case(rel))
        .main
        .flutter
        .unwrap_or_else(|| panic!("{rel}: no flutter"))
        .velocity_km_h
}

fn close(rel: &str, got: f64, want: f64) {
    assert!(rel_err(got, want) < 1e-6, "{rel}: {got} vs {want}");
}

/// The JSON pointer of the first node where `a` and `b` differ (in value,
/// type, keys or length), None when they are equal.
fn first_difference(a: &Value, b: &Value, at: String) -> Option<String> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            if x.keys().ne(y.keys()) {
                return Some(at);
            }
            x.iter()
                .zip(y.values())
                .find_map(|((k, u), v)| first_difference(u, v, format!("{at}/{k}")))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (u, v))| first_difference(u, v, format!("{at}/{i}"))),
        _ => (a != b).then_some(at),
    }
}

#[test]
fn every_example_runs_without_error() {
    let dir = root().join("examples");
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "json") {
            let rel = format!("examples/{}", p.file_name().unwrap().to_string_lossy());
            let a = run(&case(&rel));
            // the checked document (finite_value, the crate's own
            // serializer, which to_json shares) is serde_json's, node for
            // node: serde_json::to_value is the independent reference
            let own = serde_json::to_value(&a).unwrap();
            let checked = pkflutter::finite_value::to_finite_value(&a)
                .unwrap_or_else(|e| panic!("{rel}: {e}"));
            for (what, doc) in [("to_finite_value", checked), ("to_json", a.to_json())] {
                if let Some(at) = first_difference(&doc, &own, String::new()) {
                    panic!("{rel}: {what} differs from serde_json::to_value at {at:?}");
                }
            }
            n += 1;
        }
    }
    assert!(n >= 4);
}

/// Theodorsen flat plate with section properties close to those quoted for
/// the Great Belt East Bridge (e.g. Larsen & Walther 1998: B = 31 m,
/// m = 22 740 kg/m, I = 2.47e6 kg·m²/m), frequencies rounded to 0.100 and
/// 0.278 Hz; see the example's description.
#[test]
fn flat_plate_headline() {
    let a = run(&case("examples/flat-plate-section.json"));
    let f = a.main.flutter.unwrap();
    close("flat plate", f.velocity_m_s, 76.687523);
    close("flat plate", f.frequency_hz, 0.1930348);
    assert_eq!(f.kind, "stiffness-driven");
}

/// IABSE TG3.1 step 11a (its description; tests/iabse.rs holds it to the
/// benchmark).
#[test]
fn iabse_11a_headline() {
    let a = run(&case("examples/iabse-11a-flat-plate.json"));
    let f = a.main.flutter.unwrap();
    close("IABSE 11a", f.velocity_m_s, 77.242062);
    close("IABSE 11a", f.frequency_hz, 0.1935805);
}

/// IABSE TG3.1 steps 11c and 2a (their descriptions; tests/iabse.rs).
#[test]
fn iabse_11c_and_2a_headlines() {
    close(
        "IABSE 11c",
        run(&case("examples/iabse-11c-storebaelt.json"))
            .main
            .flutter
            .unwrap()
            .velocity_m_s,
        72.211790,
    );
    close(
        "IABSE 2a",
        run(&case("examples/iabse-2a-bb3.json"))
            .main
            .flutter
            .unwrap()
            .velocity_m_s,
        69.855053,
    );
}

#[test]
fn table3_headline() {
    close(
        "table 3",
        flutter_km_h("examples/table3-box-luling.json"),
        985.788440,
    );
}

#[test]
fn luling_like_profile_headline() {
    let a = run(&case("examples/luling-like-profile.json"));
    let got: Vec<f64> = a
        .profile
        .unwrap()
        .iter()
        .map(|p| p.flutter.as_ref().unwrap().velocity_km_h)
        .collect();
    let want = [437.6, 408.1, 390.4, 349.0, 247.7, 139.4];
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < 0.05, "profile {got:?}");
    }
    // at 6° the illustrative deck flutters below the 241 km/h design speed
    assert!(a.margin.unwrap() < 1.0);
}

#[test]
fn quasi_steady_headline() {
    let f = run(&case("examples/quasi-steady-box.json"))
        .main
        .flutter
        .unwrap();
    close("quasi-steady", f.velocity_m_s, 48.903727);
}

/// A 20-member frame with half-sine modes and generalized masses mL/2, IL/2
/// is the Table 3 section model integrated along the span: same flutter
/// speed (the trapezoid rule integrates sin² exactly here). The construction
/// stage with a lower torsion frequency flutters earlier.
#[test]
fn frame_deck_with_stages_headline() {
    let a = run(&case("examples/frame-deck-stages.json"));
    let frame = a.main.flutter.unwrap().velocity_km_h;
    close(
        "frame vs section",
        frame,
        flutter_km_h("examples/table3-box-luling.json"),
    );
    let stages = a.stages.unwrap();
    assert_eq!(stages.len(), 1);
    let stage = stages[0].result.flutter.as_ref().unwrap().velocity_km_h;
    close("stage", stage, 615.27672);
    assert!(stage < frame);
}

/// Tacoma Narrows from its published geometry with assumed masses and
/// stiffnesses and flat-plate derivatives (see the example's description):
/// torsional flutter of the antisymmetric T1, its modes computed by the
/// core (tests/suspension.rs checks the finite elements).
#[test]
fn suspension_bridge_parameters_headline() {
    let a = run(&case("examples/suspension-bridge-parameters.json"));
    let f = a.main.flutter.unwrap();
    close("suspension bridge", f.velocity_m_s, 25.923470897);
    assert_eq!(f.mode, "T1");
}
