//! Derivative tables as labs send them (docs/method.md §1, "How a table is
//! read"): the same forces written in other directions, against another
//! abscissa, rows falling, or in the Polimi form give the same flutter
//! speed. Every expected sign and factor here is written out by hand from
//! the force equations of docs/method.md §1 and the Polimi relation, not
//! taken from the crate.

mod common;

use common::*;
use pkflutter::api;
use pkflutter::case::parse_case;
use serde_json::{json, Map, Value};
use std::f64::consts::PI;

/// The derivatives that change sign when heave and lift are reversed
/// (they couple heave with sway or twist), likewise sway and twist.
const HEAVE_FLIPS: [&str; 8] = ["H2", "H3", "H5", "H6", "P5", "P6", "A1", "A4"];
const SWAY_FLIPS: [&str; 8] = ["H5", "H6", "P2", "P3", "P5", "P6", "A5", "A6"];
const TWIST_FLIPS: [&str; 8] = ["H2", "H3", "P2", "P3", "A1", "A4", "A5", "A6"];

fn sway_case() -> Value {
    load("tests/data/validation/three-mode-sway-drag.json")
}

fn flutter_speed(v: &Value) -> f64 {
    let c = parse_case(v).unwrap_or_else(|e| panic!("{e}"));
    run(&c).main.flutter.expect("flutter").velocity_m_s
}

/// `table` with the columns of `names` negated (each once per list it is in).
fn negate(table: &Value, lists: &[&[&str]]) -> Value {
    let mut t = table.clone();
    for list in lists {
        for name in *list {
            if let Some(col) = t.get_mut(*name) {
                let c: Vec<f64> = col
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| -x.as_f64().unwrap())
                    .collect();
                *col = json!(c);
            }
        }
    }
    t
}

/// Every table set of `v` negated by `lists`.
fn negate_tables(v: &Value, lists: &[&[&str]]) -> Value {
    let mut w = v.clone();
    for (_, set) in w["derivatives"].as_object_mut().unwrap() {
        if let Some(t) = set.get_mut("table") {
            *t = negate(t, lists);
        }
    }
    w
}

/// A modal model whose torsional modes move in sway and in heave too, so
/// that the signs of the coupling derivatives matter when one set is
/// reversed and not the other (in a section model of one-DOF modes they do
/// not: negating a modal coordinate negates exactly those couplings).
fn coupled_case() -> Value {
    load("tests/data/validation/modal-coupled.json")
}

#[test]
fn the_same_forces_in_reversed_axes_give_the_same_flutter_speed() {
    for base in [coupled_case(), sway_case()] {
        let u0 = flutter_speed(&base);
        let cases: [(&str, &str, &str, Vec<&[&str]>); 5] = [
            ("up", "downwind", "nose-up", vec![&HEAVE_FLIPS]),
            ("down", "upwind", "nose-up", vec![&SWAY_FLIPS]),
            ("down", "downwind", "nose-down", vec![&TWIST_FLIPS]),
            (
                "up",
                "upwind",
                "nose-down",
                vec![&HEAVE_FLIPS, &SWAY_FLIPS, &TWIST_FLIPS],
            ),
            (
                "up",
                "downwind",
                "nose-down",
                vec![&HEAVE_FLIPS, &TWIST_FLIPS],
            ),
        ];
        for (heave, sway, twist, lists) in cases {
            let convention =
                json!({"form": "scanlan", "heave": heave, "sway": sway, "twist": twist});
            let mut v = negate_tables(&base, &lists);
            v["derivative_convention"] = convention.clone();
            // sign changes are exact, so the flutter speed is the same bit for bit
            assert_eq!(flutter_speed(&v), u0, "{heave} {sway} {twist}");
            // and the converter writes those very cells from the pkflutter tables
            for (name, set) in base["derivatives"].as_object().unwrap() {
                let Some(t) = set.get("table") else { continue };
                let converted =
                    api::convert_table(t, &json!("simiu-scanlan"), &convention).unwrap();
                assert_eq!(
                    converted, v["derivatives"][name]["table"],
                    "{heave} {sway} {twist}"
                );
            }
        }
    }
    // a reversed axis that the table does not state is another physical
    // case where modes couple heave, sway and twist: the speed changes
    let base = coupled_case();
    let u0 = flutter_speed(&base);
    for list in [&HEAVE_FLIPS, &SWAY_FLIPS, &TWIST_FLIPS] {
        let u = flutter_speed(&negate_tables(&base, &[list]));
        assert!(rel_err(u, u0) > 1e-4, "{list:?}: {u} vs {u0}");
    }
}

#[test]
fn names_are_the_objects_in_pkflutters_directions() {
    let base = sway_case();
    let u0 = flutter_speed(&base);
    let mut v = base.clone();
    v["derivative_convention"] = json!({"form": "scanlan"});
    assert_eq!(flutter_speed(&v), u0);
    let a = pkflutter::api::analyze(&v, &Default::default()).unwrap();
    assert_eq!(a["derivative_convention"], json!("simiu-scanlan"));
    v["derivative_convention"] = json!({"form": "scanlan", "heave": "up"});
    v["derivatives"]["deck"]["table"] =
        negate(&base["derivatives"]["deck"]["table"], &[&HEAVE_FLIPS]);
    let a = pkflutter::api::analyze(&v, &Default::default()).unwrap();
    assert_eq!(
        a["derivative_convention"],
        json!({"form": "scanlan", "heave": "up", "sway": "downwind", "twist": "nose-up"})
    );
}

/// The table's rows reversed.
fn reversed(table: &Value) -> Value {
    let mut t = table.clone();
    for (_, col) in t.as_object_mut().unwrap() {
        col.as_array_mut().unwrap().reverse();
    }
    t
}

#[test]
fn rows_may_fall_and_the_abscissa_may_be_k_or_u_over_omega_b() {
    let base = sway_case();
    let u0 = flutter_speed(&base);
    let table = &base["derivatives"]["deck"]["table"];
    // falling rows: the same table, bit for bit
    let mut v = base.clone();
    v["derivatives"]["deck"]["table"] = reversed(table);
    assert_eq!(flutter_speed(&v), u0);
    // K = 2π/(U/(NB)) and U/(ωB) = (U/(NB))/(2π), rising or falling: the
    // same table up to the rounding of the abscissa
    let rv: Vec<f64> = table["reduced_velocity"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let k: Vec<f64> = rv.iter().map(|x| 2.0 * PI / x).collect();
    let omega: Vec<f64> = rv.iter().map(|x| x / (2.0 * PI)).collect();
    for (key, xs) in [("reduced_frequency", k), ("reduced_velocity_omega", omega)] {
        for falling in [false, true] {
            let mut t = table.clone();
            let o = t.as_object_mut().unwrap();
            o.remove("reduced_velocity");
            o.insert(key.into(), json!(xs));
            let t = if falling { reversed(&t) } else { t };
            let mut v = base.clone();
            v["derivatives"]["deck"]["table"] = t;
            let u = flutter_speed(&v);
            assert!(
                rel_err(u, u0) < 1e-12,
                "{key} falling {falling}: {u} vs {u0}"
            );
        }
    }
}

/// Scanlan's derivatives in pkflutter's directions → the Polimi
/// coefficients of a lab with heave and lift positive UP, by hand: first
/// the heave flip, then the inverse of H1 = −v·h1, H2 = −v·h2, H3 = v²·h3,
/// H4 = (π/2)·h4, H5 = −v·h5, H6 = (π/2)·h6 (A likewise), P1 = −v·p5,
/// P2 = −v·p2, P3 = v²·p3, P4 = (π/2)·p6, P5 = −v·p1, P6 = (π/2)·p4.
fn polimi_heave_up(scanlan: &Map<String, Value>, v: f64) -> Map<String, Value> {
    let mut out = Map::new();
    for (name, x) in scanlan {
        let mut x = x.as_f64().unwrap();
        if HEAVE_FLIPS.contains(&name.as_str()) {
            x = -x;
        }
        let (letter, j) = (&name[..1], name[1..].parse::<usize>().unwrap());
        let coefficient = match j {
            1 | 2 | 5 => -x / v,
            3 => x / (v * v),
            _ => x / (PI / 2.0),
        };
        let polimi = match (letter, j) {
            ("P", 1) => "p5".to_string(),
            ("P", 5) => "p1".to_string(),
            ("P", 4) => "p6".to_string(),
            ("P", 6) => "p4".to_string(),
            _ => format!("{}{j}", letter.to_lowercase()),
        };
        out.insert(polimi, json!(coefficient));
    }
    out
}

/// Theodorsen's flat plate tabulated at `rows` U/(NB) (the crate's flat
/// plate, itself checked against published C(k) and the oracle).
fn plate_rows(rows: &[f64]) -> Vec<Map<String, Value>> {
    let t = api::theodorsen_table(&json!(rows), &json!("simiu-scanlan")).unwrap();
    (0..rows.len())
        .map(|r| {
            t.as_object()
                .unwrap()
                .iter()
                .filter(|(k, _)| *k != "reduced_velocity")
                .map(|(k, col)| (k.clone(), col[r].clone()))
                .collect()
        })
        .collect()
}

/// A Polimi table of the flat plate in the benchmark's form (heave up),
/// against K, rows falling in K (rising in U/(NB)).
fn polimi_plate(rows: &[f64]) -> Value {
    let mut t = Map::new();
    let mut cols: Map<String, Value> = Map::new();
    for (r, scanlan) in plate_rows(rows).iter().enumerate() {
        let v = rows[r] / (2.0 * PI);
        for (name, x) in polimi_heave_up(scanlan, v) {
            let col = cols.entry(name).or_insert_with(|| json!([]));
            col.as_array_mut().unwrap().push(x);
        }
    }
    t.insert(
        "reduced_frequency".into(),
        json!(rows.iter().map(|x| 2.0 * PI / x).collect::<Vec<_>>()),
    );
    t.extend(cols);
    Value::Object(t)
}

fn plate_case() -> Value {
    load("examples/flat-plate-section.json")
}

#[test]
fn a_polimi_table_of_the_flat_plate_flutters_as_the_flat_plate() {
    let base = plate_case();
    let u0 = flutter_speed(&base);
    // 400 rows over U/(NB) 1..21: linear interpolation of h1..a4 between
    // them is within ~1e-5 of the plate
    let rows: Vec<f64> = (0..400).map(|i| 1.0 + 20.0 * i as f64 / 399.0).collect();
    let mut v = base.clone();
    v["derivative_convention"] = json!({"form": "polimi", "heave": "up"});
    v["derivatives"] = json!({"plate": {"table": polimi_plate(&rows)}});
    let u = flutter_speed(&v);
    assert!(rel_err(u, u0) < 1e-5, "polimi {u} vs plate {u0}");
    // read as if heave were down (the default): in a section model of
    // one-DOF modes the sign of the couplings does not matter (see
    // coupled_case), so the speed is the same
    v["derivative_convention"] = json!({"form": "polimi"});
    let other = flutter_speed(&v);
    assert!(rel_err(other, u) < 1e-12, "heave down {other} vs {u}");
}

#[test]
fn a_polimi_plate_in_coupled_modes_needs_its_heave_direction() {
    // the coupled modal case's flat-plate set as the benchmark-form
    // Polimi table (heave up), its other set as it is
    let base = coupled_case();
    let u0 = flutter_speed(&base);
    let rows: Vec<f64> = (0..400).map(|i| 0.5 + 30.0 * i as f64 / 399.0).collect();
    let mut v = negate_tables(&base, &[&HEAVE_FLIPS]);
    v["derivative_convention"] = json!({"form": "polimi", "heave": "up"});
    // the edge table: Scanlan columns renamed to Polimi row by row
    let edge = &base["derivatives"]["edge"]["table"];
    let rv: Vec<f64> = edge["reduced_velocity"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let mut t = Map::new();
    t.insert("reduced_velocity".into(), json!(rv));
    for (r, &x) in rv.iter().enumerate() {
        let row: Map<String, Value> = edge
            .as_object()
            .unwrap()
            .iter()
            .filter(|(k, _)| *k != "reduced_velocity")
            .map(|(k, c)| (k.clone(), c[r].clone()))
            .collect();
        for (name, c) in polimi_heave_up(&row, x / (2.0 * PI)) {
            t.entry(name)
                .or_insert_with(|| json!([]))
                .as_array_mut()
                .unwrap()
                .push(c);
        }
    }
    v["derivatives"]["edge"]["table"] = Value::Object(t);
    v["derivatives"]["plate"] = json!({"table": polimi_plate(&rows)});
    let u = flutter_speed(&v);
    // the edge table is linear in its derivatives, the Polimi one in its
    // coefficients: the same only at the rows
    assert!(rel_err(u, u0) < 2e-2, "polimi {u} vs {u0}");
    // (read heave down, every set would be reversed alike: the same as
    // reversing the heave of every mode shape, which here moves U_f by
    // less than 1e-12, as only T2 mixes heave with twist, weakly; the
    // heave direction of a Polimi table is checked value by value in
    // a_polimi_table_is_exact_at_its_rows_and_held_beyond_them)
}

#[test]
fn a_polimi_table_is_exact_at_its_rows_and_held_beyond_them() {
    let rows = [2.0, 5.0, 9.0];
    let mut v = plate_case();
    v["derivative_convention"] = json!({"form": "polimi", "heave": "up"});
    v["derivatives"] = json!({"plate": {"table": polimi_plate(&rows)}});
    let case = parse_case(&v).unwrap();
    let set = &case.sets[0];
    let plate = plate_rows(&rows);
    for (r, &vr) in rows.iter().enumerate() {
        let e = set.eval_reduced_velocity(vr);
        assert!(!e.extrapolated);
        for (name, x) in &plate[r] {
            let got = e.values.get(name);
            let want = x.as_f64().unwrap();
            assert!(
                (got - want).abs() <= 1e-13 * want.abs().max(1.0),
                "{name} row {r}: {got} vs {want}"
            );
        }
    }
    // beyond the ends each coefficient is held: H1 = −v·h1 with h1 of the
    // end row, H4 = (π/2)·h4 constant
    let h = |vr: f64, name: &str| set.eval_reduced_velocity(vr).values.get(name);
    for (inside, outside) in [(2.0, 1.0), (9.0, 20.0)] {
        let ratio = outside / inside;
        assert!(set.eval_reduced_velocity(outside).extrapolated);
        assert!(rel_err(h(outside, "H1"), ratio * h(inside, "H1")) < 1e-14);
        assert!(rel_err(h(outside, "A3"), ratio * ratio * h(inside, "A3")) < 1e-14);
        assert_eq!(h(outside, "H4"), h(inside, "H4"));
    }
    // between rows the coefficients, not the derivatives, are linear
    let mid = 3.5;
    let h1 = |r: usize| -plate[r]["H1"].as_f64().unwrap() / (rows[r] / (2.0 * PI));
    let want = -(mid / (2.0 * PI)) * 0.5 * (h1(0) + h1(1));
    assert!(
        rel_err(h(mid, "H1"), want) < 1e-14,
        "{} vs {want}",
        h(mid, "H1")
    );
}

#[test]
fn the_converter_goes_between_any_two_conventions() {
    let base = sway_case();
    let table = &base["derivatives"]["deck"]["table"];
    let scanlan = json!("simiu-scanlan");
    let conventions = [
        json!("simiu-scanlan"),
        json!({"form": "scanlan", "heave": "up", "twist": "nose-down"}),
        json!({"form": "polimi"}),
        json!({"form": "polimi", "heave": "up", "sway": "upwind"}),
    ];
    let mut exact = 0usize;
    let mut cells = 0usize;
    for c in &conventions {
        let there = api::convert_table(table, &scanlan, c).unwrap();
        let back = api::convert_table(&there, c, &scanlan).unwrap();
        assert_eq!(back["reduced_velocity"], table["reduced_velocity"]);
        for (name, col) in table.as_object().unwrap() {
            for (x, y) in col
                .as_array()
                .unwrap()
                .iter()
                .zip(back[name].as_array().unwrap())
            {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                cells += 1;
                if x == y {
                    exact += 1;
                } else {
                    // polimi: one rounding of q = v, v² or π/2 each way
                    assert!(
                        (x - y).abs() <= 2.0 * f64::EPSILON * x.abs(),
                        "{c} {name}: {x} vs {y}"
                    );
                }
            }
        }
        // the flutter speed of a converted Scanlan table is the same; a
        // Polimi one is the same table only at its rows
        let mut v = base.clone();
        v["derivative_convention"] = c.clone();
        v["derivatives"]["deck"]["table"] = there;
        let (u, u0) = (flutter_speed(&v), flutter_speed(&base));
        if c.get("form") == Some(&json!("polimi")) {
            assert!(rel_err(u, u0) < 0.05, "{c}: {u} vs {u0}");
        } else {
            assert_eq!(u, u0, "{c}");
        }
    }
    eprintln!("round trip exact in {exact} of {cells} cells");
    // namini1992 has no H4: a non-zero one is refused, named by the
    // source table's column
    let e = api::convert_table(table, &scanlan, &json!("namini1992")).unwrap_err();
    assert_eq!(e.problems[0].path, "/H4");
    let polimi = api::convert_table(table, &scanlan, &json!({"form": "polimi"})).unwrap();
    let e = api::convert_table(
        &polimi,
        &json!({"form": "polimi"}),
        &json!({"form": "namini1992"}),
    )
    .unwrap_err();
    assert_eq!(e.problems[0].path, "/h4");
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn the_curves_show_a_table_in_its_own_convention_and_directions() {
    use pkflutter::api::derivative_curves::{derivative_curves, CurveOptions};
    let base = sway_case();
    let table = &base["derivatives"]["deck"]["table"];
    // heave up, twist nose-down, against K falling in U/(NB) order
    let convention = json!({"form": "scanlan", "heave": "up", "twist": "nose-down"});
    let mut v = negate_tables(&base, &[&HEAVE_FLIPS, &TWIST_FLIPS]);
    v["derivative_convention"] = convention.clone();
    let curves = derivative_curves(&v, &CurveOptions::default()).unwrap();
    assert_eq!(
        curves["convention"],
        json!({"form": "scanlan", "heave": "up", "sway": "downwind", "twist": "nose-down"})
    );
    let set = &curves["sets"][0];
    assert_eq!(set["form"], json!("scanlan"));
    assert_eq!(set["convention"], json!("simiu-scanlan"));
    assert_eq!(
        set["directions"],
        json!({"heave": "up", "sway": "downwind", "twist": "nose-down"})
    );
    // the tabulated points are the cells as given
    let given = &v["derivatives"]["deck"]["table"];
    assert_eq!(
        nums(&set["tabulated"]["reduced_velocity"]),
        nums(&table["reduced_velocity"])
    );
    for (name, col) in given.as_object().unwrap() {
        if name != "reduced_velocity" {
            assert_eq!(nums(&set["tabulated"]["values"][name]), nums(col), "{name}");
        }
    }
    // a Polimi table: the Scanlan derivatives of the relation at its rows,
    // in the table's directions
    let polimi = json!({"form": "polimi", "heave": "up"});
    let there = api::convert_table(table, &json!("simiu-scanlan"), &polimi).unwrap();
    let mut w = base.clone();
    w["derivative_convention"] = polimi;
    w["derivatives"]["deck"]["table"] = there;
    let curves = derivative_curves(&w, &CurveOptions::default()).unwrap();
    let set = &curves["sets"][0];
    assert_eq!(set["form"], json!("polimi"));
    let heave_up = negate(table, &[&HEAVE_FLIPS]);
    for (name, col) in heave_up.as_object().unwrap() {
        if name == "reduced_velocity" {
            continue;
        }
        for (x, y) in col
            .as_array()
            .unwrap()
            .iter()
            .zip(set["tabulated"]["values"][name].as_array().unwrap())
        {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 2.0 * f64::EPSILON * x.abs(),
                "{name}: {x} vs {y}"
            );
        }
    }
}
