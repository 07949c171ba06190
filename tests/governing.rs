//! The verdict of a case (`governing`, docs/results.md): checked against
//! the flutter points of the individual structures of the same result, so
//! that a wrong choice of structure, a wrong unit or a wrong comparison
//! with the design speed fails.

mod common;
use common::*;
use pkflutter::result::{Analysis, Governing};
use serde_json::{json, Value};

fn analyse(v: &Value) -> Analysis {
    run(&pkflutter::case::parse_case(v).unwrap())
}

/// Every flutter speed of the result: (angle, stage, m/s).
fn flutter_speeds(a: &Analysis) -> Vec<(Option<f64>, Option<String>, f64)> {
    let mut out = vec![];
    if let Some(f) = &a.main.flutter {
        out.push((None, None, f.velocity_m_s));
    }
    for p in a.profile.iter().flatten() {
        if let Some(f) = &p.flutter {
            out.push((Some(p.angle_deg), None, f.velocity_m_s));
        }
    }
    for s in a.stages.iter().flatten() {
        if let Some(f) = &s.result.flutter {
            out.push((None, Some(s.name.clone()), f.velocity_m_s));
        }
    }
    out
}

/// The governing point is the lowest of the result's flutter speeds, named
/// by where it is, with the margin to the design speed.
fn assert_lowest(a: &Analysis) -> &Governing {
    let g = &a.governing;
    let all = flutter_speeds(a);
    let lowest = all
        .iter()
        .min_by(|x, y| x.2.total_cmp(&y.2))
        .expect("some flutter point");
    assert_eq!(g.velocity_m_s, Some(lowest.2), "{all:?}");
    assert_eq!(g.velocity_km_h, Some(lowest.2 * 3.6));
    assert_eq!((g.angle_deg, &g.stage), (lowest.0, &lowest.1), "{all:?}");
    assert_eq!(g.margin, a.design_speed_m_s.map(|d| lowest.2 / d));
    assert_eq!((g.stable_to_m_s, g.margin_at_least), (None, None));
    g
}

#[test]
fn the_luling_profile_fails_at_six_degrees() {
    let a = run(&case("examples/luling-like-profile.json"));
    let g = assert_lowest(&a);
    assert_eq!((g.verdict, g.passes), ("fails", Some(false)));
    assert_eq!(g.angle_deg, Some(6.0));
    let at6 = a.profile.as_ref().unwrap()[5].flutter.as_ref().unwrap();
    assert_eq!(g.velocity_m_s, Some(at6.velocity_m_s));
    assert_eq!(g.frequency_hz, Some(at6.frequency_hz));
    assert_eq!(g.mode.as_deref(), Some(at6.mode.as_str()));
    // the case's design speed is 241 km/h (its wind unit): 66.94 m/s
    let d = a.design_speed_m_s.unwrap();
    assert!((d - 241.0 / 3.6).abs() < 1e-12, "{d}");
    assert!(at6.velocity_m_s < d);
    // the main structure alone passes: the headline number is not the verdict
    assert!(a.main.flutter.as_ref().unwrap().velocity_m_s > d);
    assert!((g.margin.unwrap() - 0.5786).abs() < 1e-3);
}

#[test]
fn the_same_case_in_m_s_gives_the_same_verdict() {
    let mut v = load("examples/luling-like-profile.json");
    v["wind"] = json!({"u_min": 20.0 / 3.6, "u_max": 500.0 / 3.6, "u_step": 2.0 / 3.6});
    v["design_speed"] = json!(241.0 / 3.6);
    let km = run(&case("examples/luling-like-profile.json")).governing;
    let ms = analyse(&v).governing;
    assert_eq!((ms.verdict, ms.angle_deg), (km.verdict, km.angle_deg));
    assert!(rel_err(ms.velocity_m_s.unwrap(), km.velocity_m_s.unwrap()) < 1e-9);
    assert!(rel_err(ms.margin.unwrap(), km.margin.unwrap()) < 1e-9);
}

#[test]
fn a_design_speed_below_every_flutter_speed_passes() {
    let mut v = load("examples/luling-like-profile.json");
    v["design_speed"] = json!(130);
    let a = analyse(&v);
    let g = assert_lowest(&a);
    assert_eq!(
        (g.verdict, g.passes, g.angle_deg),
        ("passes", Some(true), Some(6.0))
    );
    assert!(g.margin.unwrap() > 1.0);
}

#[test]
fn without_a_design_speed_there_is_no_verdict_but_the_lowest_point() {
    let a = run(&case("examples/flat-plate-section.json"));
    let g = assert_lowest(&a);
    assert_eq!(
        (g.verdict, g.passes, g.margin),
        ("no_design_speed", None, None)
    );
    assert_eq!((g.angle_deg, g.stage.as_deref()), (None, None));
    assert_eq!(g.mode.as_deref(), Some("torsion"));
}

#[test]
fn a_stage_that_flutters_first_is_named() {
    let a = run(&case("examples/frame-deck-stages.json"));
    let g = assert_lowest(&a);
    let stage = &a.stages.as_ref().unwrap()[0];
    assert_eq!(g.stage.as_deref(), Some(stage.name.as_str()));
    let main = a.main.flutter.as_ref().unwrap().velocity_m_s;
    assert!(g.velocity_m_s.unwrap() < main);
    assert_eq!(g.verdict, "no_design_speed");
    // with a design speed between the stage's and the main structure's
    // flutter speeds the stage makes it fail (the case's unit is km/h)
    let mut v = load("examples/frame-deck-stages.json");
    assert_eq!(v["wind"]["unit"], "km/h");
    let d = 0.5 * (g.velocity_m_s.unwrap() + main);
    v["design_speed"] = json!(d * 3.6);
    let b = analyse(&v);
    assert_eq!(b.governing.verdict, "fails");
    assert_eq!(b.governing.stage, g.stage);
    assert!(
        b.margin.unwrap() > 1.0,
        "the top-level margin leaves stages out"
    );
}

#[test]
fn no_flutter_in_range_passes_only_when_u_max_reaches_the_design_speed() {
    let mut v = load("examples/flat-plate-section.json");
    let u_f = run(&case("examples/flat-plate-section.json"))
        .main
        .flutter
        .unwrap()
        .velocity_m_s;
    let u_max = 60.0;
    assert!(u_max < u_f);
    v["wind"]["u_max"] = json!(u_max);
    for (design, passes) in [(50.0, true), (u_max, true), (70.0, false)] {
        v["design_speed"] = json!(design);
        let a = analyse(&v);
        assert!(a.main.flutter.is_none());
        let g = &a.governing;
        assert_eq!(
            (g.verdict, g.passes),
            ("no_flutter_in_range", Some(passes)),
            "{design}"
        );
        assert_eq!(g.stable_to_m_s, Some(u_max));
        assert_eq!(g.margin_at_least, Some(u_max / design));
        assert_eq!(
            (g.velocity_m_s, g.margin, g.mode.as_deref()),
            (None, None, None)
        );
    }
    v.as_object_mut().unwrap().remove("design_speed");
    let g = analyse(&v).governing;
    assert_eq!(
        (g.verdict, g.passes, g.margin_at_least),
        ("no_flutter_in_range", None, None)
    );
}

#[test]
fn flutter_below_the_range_is_not_a_pass() {
    let mut v = load("examples/flat-plate-section.json");
    v["wind"] = json!({"u_min": 78, "u_max": 90, "u_step": 1});
    v["design_speed"] = json!(80);
    let a = analyse(&v);
    assert!(a.main.flutter.is_none());
    let g = &a.governing;
    assert_eq!((g.verdict, g.passes), ("below_range", Some(false)));
    assert_eq!((g.velocity_m_s, g.margin), (None, None));
    assert!(g.mode.is_some());
    v["design_speed"] = json!(70);
    assert_eq!(
        analyse(&v).governing.passes,
        None,
        "below 78 m/s, perhaps above 70"
    );
}

#[test]
fn every_example_has_a_governing_point_as_low_as_any() {
    for rel in json_files("examples") {
        let a = run(&case(&rel));
        let g = &a.governing;
        let doc = a.to_json();
        for key in [
            "verdict",
            "passes",
            "velocity_m_s",
            "velocity_km_h",
            "frequency_hz",
            "mode",
            "angle_deg",
            "stage",
            "margin",
            "stable_to_m_s",
            "margin_at_least",
        ] {
            assert!(doc["governing"].get(key).is_some(), "{rel}: no {key}");
        }
        if !flutter_speeds(&a).is_empty() {
            assert_lowest(&a);
        }
        assert!(
            [
                "passes",
                "fails",
                "no_design_speed",
                "no_flutter_in_range",
                "below_range"
            ]
            .contains(&g.verdict),
            "{rel}"
        );
    }
}
