//! `derivative_curves`: the page's plots of every derivative set come from
//! the solver's own evaluation (tables' linear inter- and extrapolation,
//! Theodorsen, quasi-steady), in the right convention, over the reduced
//! velocities the wind range reaches; a case being edited still plots.

mod common;
use pkflutter::api::derivative_curves::{derivative_curves, CurveOptions};
use pkflutter::api::text;
use pkflutter::case::parse_case;
use pkflutter::derivatives::{index_of, Convention};
use pkflutter::error::ErrorCode;
use serde_json::{json, Value};

fn curves(case: &Value, options: Value) -> Value {
    let out = text::derivative_curves(Some(&case.to_string()), Some(&options.to_string()))
        .unwrap_or_else(|e| panic!("{e}"));
    serde_json::from_str(&out).unwrap()
}

fn error(case: &Value, options: Value) -> (ErrorCode, String) {
    let e = text::derivative_curves(Some(&case.to_string()), Some(&options.to_string()))
        .expect_err("an error");
    (e.first().code, e.first().path.clone())
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn derivative<'a>(set: &'a Value, name: &str) -> &'a Value {
    set["derivatives"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["name"] == name)
        .unwrap_or_else(|| panic!("no {name}"))
}

#[test]
fn a_table_is_interpolated_and_extrapolated_as_the_solver_does() {
    let case = common::load("examples/table3-box-luling.json");
    let table = &case["derivatives"]["box"]["table"];
    let rv = numbers(&table["reduced_velocity"]);
    let out = curves(&case, json!({}));
    assert_eq!(out["convention"], "namini1992");
    let set = &out["sets"][0];
    assert_eq!(
        (set["set"].as_str(), set["kind"].as_str()),
        (Some("box"), Some("table"))
    );
    assert_eq!(set["convention"], "namini1992");
    assert_eq!(numbers(&set["table_range"]), [rv[0], *rv.last().unwrap()]);
    let xs = numbers(&set["reduced_velocity"]);
    assert!(xs.windows(2).all(|w| w[0] < w[1]), "sorted, no repeats");
    // the grid spans the table and the reached range, tabulated points included
    let reached = numbers(&out["reached"]);
    assert_eq!(xs[0], rv[0].min(reached[0]));
    assert_eq!(*xs.last().unwrap(), rv.last().unwrap().max(reached[1]));
    assert!(rv.iter().all(|r| xs.contains(r)));
    assert!(xs.len() >= 100 && xs.len() <= 100 + rv.len());
    // one entry per tabulated column, values in the case's convention
    let columns: Vec<&str> = table
        .as_object()
        .unwrap()
        .keys()
        .filter(|k| index_of(k).is_some())
        .map(String::as_str)
        .collect();
    assert_eq!(set["derivatives"].as_array().unwrap().len(), columns.len());
    let parsed = parse_case(&case).unwrap();
    for name in columns {
        let ys = numbers(&table[name]);
        let d = derivative(set, name);
        let values = numbers(&d["values"]);
        let extrapolated: Vec<bool> = d["extrapolated"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b.as_bool().unwrap())
            .collect();
        assert_eq!(numbers(&set["tabulated"]["values"][name]), ys);
        for (k, &x) in xs.iter().enumerate() {
            // linear in U/(NB) on the segment holding x, end segments extended
            let i = rv.partition_point(|r| *r <= x).clamp(1, rv.len() - 1) - 1;
            let t = (x - rv[i]) / (rv[i + 1] - rv[i]);
            let want = (1.0 - t) * ys[i] + t * ys[i + 1];
            assert!(
                (values[k] - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{name} at {x}"
            );
            if let Some(j) = rv.iter().position(|r| *r == x) {
                assert_eq!(
                    values[k], ys[j],
                    "{name}: a tabulated point comes back exactly"
                );
            }
            assert_eq!(extrapolated[k], x < rv[0] || x > *rv.last().unwrap());
            // the solver's evaluation at K = 2π/x (simiu-scanlan inside)
            let solver = parsed.sets[0].eval(2.0 * std::f64::consts::PI / x);
            let s =
                Convention::SimiuScanlan.convert(Convention::Namini1992, solver.values.get(name));
            assert!(
                (values[k] - s).abs() <= 1e-12 * s.abs().max(1e-300),
                "{name} at {x}: {} vs {s}",
                values[k]
            );
        }
    }
}

#[test]
fn reached_range_is_u_over_n_b() {
    let case = common::load("examples/flat-plate-section.json");
    let b = case["deck_width"].as_f64().unwrap();
    let f: Vec<f64> = case["structure"]["section"]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    let (f_min, f_max) = (
        f.iter().copied().fold(f64::MAX, f64::min),
        f.iter().copied().fold(0.0, f64::max),
    );
    let out = curves(&case, json!({}));
    let reached = numbers(&out["reached"]);
    assert!((reached[0] - 1.0 / (f_max * b)).abs() < 1e-15);
    assert!((reached[1] - 80.0 / (f_min * b)).abs() < 1e-12);
    // km/h is converted
    let mut kmh = case.clone();
    kmh["wind"] = json!({"u_min": 3.6, "u_max": 288, "u_step": 1.8, "unit": "km/h"});
    let r2 = numbers(&curves(&kmh, json!({}))["reached"]);
    assert!((r2[1] - reached[1]).abs() < 1e-12 * reached[1]);
    // invalid deck width, wind or frequencies: no reached range, still curves
    for (key, bad) in [
        ("deck_width", json!(-1)),
        ("wind", json!({"u_min": 5, "u_max": 1})),
    ] {
        let mut c = case.clone();
        c[key] = bad;
        let out = curves(&c, json!({}));
        assert!(out["reached"].is_null(), "{key}");
        assert_eq!(numbers(&out["sets"][0]["reduced_velocity"]).len(), 100);
    }
    let mut c = case.clone();
    c["structure"]["section"]["modes"] = json!([{"frequency_hz": "x"}]);
    assert!(curves(&c, json!({}))["reached"].is_null());
}

#[test]
fn theodorsen_in_either_convention_and_quasi_steady_in_simiu_scanlan() {
    let case = common::load("examples/flat-plate-section.json");
    let rv = json!([0.5, 2.0, 8.0, 20.0]);
    let options = json!({"reduced_velocities": rv});
    for (conv, absent) in [("simiu-scanlan", "H5"), ("namini1992", "H4")] {
        let mut c = case.clone();
        c["derivative_convention"] = json!(conv);
        let set = &curves(&c, options.clone())["sets"][0];
        assert_eq!(
            (set["kind"].as_str(), set["convention"].as_str()),
            (Some("theodorsen"), Some(conv))
        );
        assert!(set["table_range"].is_null() && set["tabulated"].is_null());
        let table: Value = serde_json::from_str(
            &text::theodorsen_table(Some(&rv.to_string()), Some(&format!("\"{conv}\""))).unwrap(),
        )
        .unwrap();
        let names: Vec<&str> = set["derivatives"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["name"].as_str().unwrap())
            .collect();
        let mut want: Vec<&str> = table
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .filter(|k| *k != "reduced_velocity")
            .collect();
        let mut got = names.clone();
        want.sort();
        got.sort();
        assert_eq!(got, want, "{conv}");
        assert!(!names.contains(&absent));
        for n in names {
            assert_eq!(
                numbers(&derivative(set, n)["values"]),
                numbers(&table[n]),
                "{conv} {n}"
            );
        }
    }
    // no convention stated: theodorsen is given in simiu-scanlan
    assert_eq!(
        curves(&case, options.clone())["sets"][0]["convention"],
        "simiu-scanlan"
    );
    assert!(curves(&case, options.clone())["convention"].is_null());

    let qs = common::load("examples/quasi-steady-box.json");
    let q = &qs["derivatives"]["qs"]["quasi_steady"];
    let set = &curves(&qs, json!({"reduced_velocities": [4.0]}))["sets"][0];
    assert_eq!(
        (set["kind"].as_str(), set["convention"].as_str()),
        (Some("quasi_steady"), Some("simiu-scanlan"))
    );
    let k = 2.0 * std::f64::consts::PI / 4.0;
    let c = |n: &str| q[n].as_f64().unwrap_or(0.0);
    // docs/method.md §6: H1* = −(CL′ + CD)/K, A3* = CM′/K², P1* = −2CD/K
    for (name, want) in [
        ("H1", -(c("dcl_dalpha") + c("cd")) / k),
        ("A3", c("dcm_dalpha") / (k * k)),
        ("P1", -2.0 * c("cd") / k),
    ] {
        let got = numbers(&derivative(set, name)["values"])[0];
        assert!(
            (got - want).abs() <= 1e-14 * want.abs(),
            "{name}: {got} vs {want}"
        );
    }
    for d in set["derivatives"].as_array().unwrap() {
        assert!(
            numbers(&d["values"]).iter().any(|x| *x != 0.0),
            "{}: only non-zero derivatives",
            d["name"]
        );
    }
}

#[test]
fn one_set_of_a_case_being_edited() {
    let mut case = common::load("examples/luling-like-profile.json");
    case["structure"] = json!({"section": {"mass": "?"}});
    case["method"] = json!("nonsense");
    case["typo"] = json!(1);
    case["derivatives"]["angle -4.00 deg"]["table"]["A2"][3] = json!("0.1");
    let all = text::derivative_curves(Some(&case.to_string()), None).unwrap_err();
    assert_eq!(all.first().path, "/derivatives/angle -4.00 deg/table/A2/3");
    let out = curves(&case, json!({"set": "angle +2.00 deg", "points": 7}));
    assert_eq!(out["sets"].as_array().unwrap().len(), 1);
    assert_eq!(out["sets"][0]["set"], "angle +2.00 deg");
    let rows = case["derivatives"]["angle +2.00 deg"]["table"]["reduced_velocity"]
        .as_array()
        .unwrap()
        .len();
    assert!(numbers(&out["sets"][0]["reduced_velocity"]).len() <= 7 + rows);
    assert!(
        out["reached"].is_null(),
        "no valid structure, no reached range"
    );
}

#[test]
fn errors_name_the_field() {
    let case = common::load("examples/table3-box-luling.json");
    let mut bad = case.clone();
    bad["derivatives"]["box"]["table"]["A2"][3] = json!(null);
    assert_eq!(
        error(&bad, json!({})),
        (
            ErrorCode::InvalidInput,
            "/derivatives/box/table/A2/3".into()
        )
    );
    let mut no_conv = case.clone();
    no_conv
        .as_object_mut()
        .unwrap()
        .remove("derivative_convention");
    assert_eq!(
        error(&no_conv, json!({})),
        (ErrorCode::MissingField, "/derivative_convention".into())
    );
    let mut wrong_conv = case.clone();
    wrong_conv["derivative_convention"] = json!("scanlan");
    assert_eq!(
        error(&wrong_conv, json!({})),
        (ErrorCode::InvalidInput, "/derivative_convention".into())
    );
    assert_eq!(
        error(&case, json!({"set": "deck"})),
        (ErrorCode::UnknownReference, "/options/set".into())
    );
    assert_eq!(
        error(&case, json!({"set": 3})),
        (ErrorCode::InvalidInput, "/options/set".into())
    );
    assert_eq!(
        error(&case, json!({"points": 1})),
        (ErrorCode::InvalidInput, "/options/points".into())
    );
    assert_eq!(
        error(&case, json!({"points": 2.5})),
        (ErrorCode::InvalidInput, "/options/points".into())
    );
    assert_eq!(
        error(&case, json!({"reduced_velocities": []})),
        (
            ErrorCode::InvalidInput,
            "/options/reduced_velocities".into()
        )
    );
    assert_eq!(
        error(&case, json!({"reduced_velocities": [1, 0]})),
        (
            ErrorCode::InvalidInput,
            "/options/reduced_velocities/1".into()
        )
    );
    assert_eq!(
        error(&case, json!({"reduced_velocities": [1], "points": 5})),
        (ErrorCode::InvalidInput, "/options/points".into())
    );
    assert_eq!(
        error(&case, json!({"Set": "box"})),
        (ErrorCode::UnknownField, "/options/Set".into())
    );
    assert_eq!(
        error(&case, json!([1])),
        (ErrorCode::InvalidInput, "/options".into())
    );
    assert_eq!(
        error(&json!([1]), json!({})),
        (ErrorCode::InvalidInput, String::new())
    );
    assert_eq!(
        error(&json!({}), json!({})),
        (ErrorCode::MissingField, "/derivatives".into())
    );
    // the native entry point agrees
    let e = derivative_curves(&bad, &CurveOptions::default()).unwrap_err();
    assert_eq!(e.first().path, "/derivatives/box/table/A2/3");
}
