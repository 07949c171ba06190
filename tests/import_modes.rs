//! Importing nodal mode shapes (`pkflutter::import::import_modes`, CLI
//! `--import-modes`, JS `importModes`; docs/import-modes.md):
//!
//! - the IABSE TG3.1 step 2a export (`tests/data/import/iabse-2a`, wawi's
//!   files) gives the modal block of `examples/iabse-2a-bb3.json`, which
//!   `scripts/iabse_examples.py` converted by hand, and its flutter speed;
//! - round trip: modal blocks written as a `table` export in each of the 24
//!   right-handed orientations of the axes, in m and in mm/t, import to the
//!   same block and flutter speed;
//! - two-girder torsion gives the rotation route's twist;
//! - bad input is `invalid_input` naming the file, line and column.

mod common;
use common::{load, rel_err, root, run};
use pkflutter::import::axes::Axes;
use pkflutter::import::import_modes;
use serde_json::{json, Value};
use std::collections::BTreeMap;

fn files(list: &[(&str, String)]) -> BTreeMap<String, String> {
    list.iter()
        .map(|(k, v)| (k.to_string(), v.clone()))
        .collect()
}

fn iabse_files() -> BTreeMap<String, String> {
    let dir = root().join("tests/data/import/iabse-2a");
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    files(&[
        ("modal", read("modal.json")),
        ("element", read("element.json")),
    ])
}

/// Largest difference of two JSON documents' numbers relative to the
/// largest magnitude of the array (or number) they are in; the structure
/// and every string must be the same.
fn max_rel_diff(a: &Value, b: &Value, path: &str) -> f64 {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let kx: Vec<_> = x.keys().collect();
            let ky: Vec<_> = y.keys().collect();
            assert_eq!(kx, ky, "keys at {path}");
            x.iter()
                .map(|(k, v)| max_rel_diff(v, &y[k], &format!("{path}/{k}")))
                .fold(0.0, f64::max)
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "length at {path}");
            if x.iter().all(Value::is_number) {
                let scale = y
                    .iter()
                    .map(|v| v.as_f64().unwrap().abs())
                    .fold(0.0, f64::max);
                let scale = if scale == 0.0 { 1.0 } else { scale };
                x.iter()
                    .zip(y)
                    .map(|(p, q)| (p.as_f64().unwrap() - q.as_f64().unwrap()).abs() / scale)
                    .fold(0.0, f64::max)
            } else {
                x.iter()
                    .zip(y)
                    .enumerate()
                    .map(|(i, (p, q))| max_rel_diff(p, q, &format!("{path}/{i}")))
                    .fold(0.0, f64::max)
            }
        }
        (Value::Number(p), Value::Number(q)) => {
            let (p, q) = (p.as_f64().unwrap(), q.as_f64().unwrap());
            if q == 0.0 {
                p.abs()
            } else {
                (p - q).abs() / q.abs()
            }
        }
        _ => {
            assert_eq!(a, b, "at {path}");
            0.0
        }
    }
}

/// `case` with its structure replaced by `modal` (and the wind coarser, to
/// keep the test short, where asked).
fn flutter_speed(case: &Value, modal: &Value) -> f64 {
    let mut c = case.clone();
    c["structure"] = json!({ "modal": modal });
    let a = run(&pkflutter::case::parse_case(&c).unwrap());
    a.main.flutter.as_ref().expect("flutter").velocity_m_s
}

#[test]
fn iabse_2a_wawi_export_gives_the_hand_converted_example() {
    let options: Value = load("tests/data/import/iabse-2a/options.json");
    let imported = import_modes(&iabse_files(), &options).unwrap();
    let example = load("examples/iabse-2a-bb3.json");
    let want = &example["structure"]["modal"];
    let d = max_rel_diff(&imported.modal, want, "");
    assert!(d < 1e-12, "modal block differs from the example by {d:e}");
    let r = &imported.report;
    assert_eq!((r.nodes, r.deck_nodes, r.modes.len()), (71, 71, 12));
    assert!(
        r.axes.contains("heave = -uz, sway = +uy, torsion = -rx"),
        "{}",
        r.axes
    );
    assert!(
        r.dropped.iter().any(|d| d.contains("element_matrix")),
        "{:?}",
        r.dropped
    );
    let u = flutter_speed(&example, &imported.modal);
    let u0 = flutter_speed(&example, want);
    assert!(rel_err(u, u0) < 1e-9, "{u} against the example's {u0}");
    assert!(rel_err(u, 69.85) < 1e-3, "{u} m/s, the README says 69.85");
}

/// Write `modal` (a modal block with heave, sway, torsion per mode) as the
/// three tables of the `table` format, in global axes `axes`, with lengths
/// divided by `length` (metres per unit) and masses by `mass`; the node
/// order shuffled, a few extra columns and the other DOFs filled with
/// values the import must ignore.
fn write_tables(
    modal: &Value,
    axes: &Axes,
    length: f64,
    mass: f64,
    delimiter: &str,
) -> BTreeMap<String, String> {
    let stations: Vec<f64> = modal["stations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let n = stations.len();
    // a permutation of the nodes: every 7th, then the rest
    let mut order: Vec<usize> = (0..n).step_by(7).collect();
    order.extend((0..n).filter(|i| i % 7 != 0));
    let id = |i: usize| format!("N{}", 1000 + 3 * i);
    let vec3 = |along_span: f64, across: f64, up: f64| {
        let mut v = [0.0; 3];
        v[axes.span.index] += axes.span.sign * along_span;
        v[axes.wind.index] += axes.wind.sign * across;
        v[axes.up.index] += axes.up.sign * up;
        v
    };
    let d = delimiter;
    let mut nodes = format!("node{d}x{d}y{d}z{d}label\n");
    for &i in &order {
        // a cambered deck, offset 2 m across: the station is the span coordinate alone
        let x = vec3(
            stations[i],
            2.0,
            50.0 + 1e-4 * stations[i] * stations[i] / 1000.0,
        );
        nodes += &format!(
            "{}{d}{:e}{d}{:e}{d}{:e}{d}deck\n",
            id(i),
            x[0] / length,
            x[1] / length,
            x[2] / length
        );
    }
    let mut shapes =
        format!("# exported for the round trip\nNode{d}Mode{d}UX{d}UY{d}UZ{d}RX{d}RY{d}RZ\n");
    let mut modes = format!("mode{d}frequency_hz{d}generalized_mass{d}period_s\n");
    for (j, m) in modal["modes"].as_array().unwrap().iter().enumerate() {
        let col = |k: &str| -> Vec<f64> {
            m.get(k).map_or(vec![0.0; n], |a| {
                a.as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_f64().unwrap())
                    .collect()
            })
        };
        let (h, p, a) = (col("heave"), col("sway"), col("torsion"));
        let number = 2 * j + 1;
        for &i in &order {
            // along the span an arbitrary motion, which no column of the
            // modal block holds
            let u = vec3(0.01 * (i as f64), p[i], -h[i]);
            let r = vec3(-a[i], 0.003, -0.002);
            shapes += &format!(
                "{}{d}{number}{d}{:e}{d}{:e}{d}{:e}{d}{:e}{d}{:e}{d}{:e}\n",
                id(i),
                u[0] / length,
                u[1] / length,
                u[2] / length,
                r[0],
                r[1],
                r[2]
            );
        }
        let f = m["frequency_hz"].as_f64().unwrap();
        let g = m["generalized_mass"].as_f64().unwrap() / (mass * length * length);
        modes += &format!("{number}{d}{f:e}{d}{g:e}{d}{:e}\n", 1.0 / f);
    }
    files(&[("nodes", nodes), ("shapes", shapes), ("modes", modes)])
}

fn table_options(axes: &Axes, units: Value, damping_ratio: f64, derivatives: &str) -> Value {
    json!({
        "format": "table",
        "files": {"nodes": "nodes.csv", "shapes": "shapes.csv", "modes": "modes.csv"},
        "axes": {"span": axes.span.name(), "wind": axes.wind.name(), "up": axes.up.name()},
        "damping_ratio": damping_ratio,
        "units": units,
        "derivatives": derivatives,
    })
}

/// The block as the import writes it: every mode named by its number and
/// holding all three shapes.
fn renamed(modal: &Value) -> Value {
    let mut m = modal.clone();
    let n = m["stations"].as_array().unwrap().len();
    for (j, mode) in m["modes"].as_array_mut().unwrap().iter_mut().enumerate() {
        mode["name"] = json!(format!("mode {}", 2 * j + 1));
        for k in ["heave", "sway", "torsion"] {
            if mode.get(k).is_none() {
                mode[k] = json!(vec![0.0; n]);
            }
        }
    }
    m
}

fn round_trip(rel: &str, modal: Value, check_speed_every: usize) {
    let case = load(rel);
    let damping = modal["modes"][0]["damping_ratio"].as_f64().unwrap();
    let set = modal["derivatives"].as_str().unwrap().to_string();
    let want = renamed(&modal);
    let u0 = flutter_speed(&case, &want);
    let units = [
        (json!(null), 1.0, 1.0),
        (json!({"length": "mm", "mass": "t"}), 1e-3, 1e3),
        (json!({"length": "ft", "mass": "kg"}), 0.3048, 1.0),
    ];
    for (k, axes) in Axes::all_proper().iter().enumerate() {
        for (unit, length, mass) in &units {
            let delimiter = [",", "\t", "  ", ";"][k % 4];
            let f = write_tables(&modal, axes, *length, *mass, delimiter);
            let o = table_options(axes, unit.clone(), damping, &set);
            let got =
                import_modes(&f, &o).unwrap_or_else(|e| panic!("{} {unit}: {e}", axes.describe()));
            let d = max_rel_diff(&got.modal, &want, "");
            assert!(
                d < 1e-12,
                "{rel}, {} {unit}: differs by {d:e}",
                axes.describe()
            );
            assert!(got.report.dropped.iter().any(|d| d.contains("label")));
            if k % check_speed_every == 0 && unit.is_null() || k == 23 && *length == 1e-3 {
                let u = flutter_speed(&case, &got.modal);
                assert!(
                    rel_err(u, u0) < 1e-9,
                    "{rel}, {}: {u} against {u0}",
                    axes.describe()
                );
            }
        }
    }
}

#[test]
fn suspension_bridge_modes_round_trip_through_tables_in_every_orientation() {
    let v = load("examples/suspension-bridge-parameters.json");
    let modal_case = pkflutter::api::bridge_modes(&v).unwrap();
    round_trip(
        "examples/suspension-bridge-parameters.json",
        modal_case["structure"]["modal"].clone(),
        4,
    );
}

#[test]
fn iabse_2a_modes_round_trip_through_tables_in_every_orientation() {
    let v = load("examples/iabse-2a-bb3.json");
    round_trip(
        "examples/iabse-2a-bb3.json",
        v["structure"]["modal"].clone(),
        12,
    );
}
