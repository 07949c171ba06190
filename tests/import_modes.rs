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

/// The block as the import writes it: every mode named by its number (the
/// j-th mode is number `step`·j + 1) and holding all three shapes.
fn renamed(modal: &Value, step: usize) -> Value {
    let mut m = modal.clone();
    let n = m["stations"].as_array().unwrap().len();
    for (j, mode) in m["modes"].as_array_mut().unwrap().iter_mut().enumerate() {
        mode["name"] = json!(format!("mode {}", step * j + 1));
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
    let want = renamed(&modal, 2);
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

/// A small two-girder deck: spine nodes S0..S4 (with rotations) and girder
/// nodes L0..L4, R0..R4 at ±6 m across, moving as the rigid section.
fn girder_deck(axes: &Axes) -> BTreeMap<String, String> {
    let vec3 = |s: f64, w: f64, u: f64| {
        let mut v = [0.0; 3];
        v[axes.span.index] += axes.span.sign * s;
        v[axes.wind.index] += axes.wind.sign * w;
        v[axes.up.index] += axes.up.sign * u;
        v
    };
    let mut nodes = String::from("node x y z\n");
    let mut shapes = String::from("node mode ux uy uz rx ry rz\n");
    for i in 0..5 {
        let s = 25.0 * i as f64;
        for (name, w) in [("S", 0.0), ("L", -6.0), ("R", 6.0)] {
            let x = vec3(s, w, 10.0);
            nodes += &format!("{name}{i} {:e} {:e} {:e}\n", x[0], x[1], x[2]);
            for mode in [1, 2] {
                let t = (mode as f64) * (s / 100.0 * std::f64::consts::PI).sin();
                // lift w (up), sway p, rotation θ about span (α = -θ)
                let (lift, p, theta) = (0.3 * t, 0.1 * t, 0.02 * t * mode as f64);
                let u = vec3(0.0, p, lift + theta * w);
                let r = vec3(theta, 0.0, 0.0);
                shapes += &format!(
                    "{name}{i} {mode} {:e} {:e} {:e} {:e} {:e} {:e}\n",
                    u[0], u[1], u[2], r[0], r[1], r[2]
                );
            }
        }
    }
    let modes = "mode frequency_hz\n1 0.2\n2 0.35\n".to_string();
    files(&[("nodes", nodes), ("shapes", shapes), ("modes", modes)])
}

#[test]
fn two_girder_torsion_equals_the_rotation_route() {
    for axes in Axes::all_proper() {
        let f = girder_deck(&axes);
        let base = json!({
            "format": "table",
            "axes": {"span": axes.span.name(), "wind": axes.wind.name(), "up": axes.up.name()},
            "damping_ratio": 0.005,
            "mass_normalized": true,
        });
        let mut spine = base.clone();
        spine["deck_nodes"] = json!(["S0", "S1", "S2", "S3", "S4"]);
        let mut girders = base.clone();
        girders["torsion_from"] = json!({"girders": (0..5).map(|i| [format!("L{i}"), format!("R{i}")]).collect::<Vec<_>>()});
        let a = import_modes(&f, &spine).unwrap();
        let b = import_modes(&f, &girders).unwrap();
        let d = max_rel_diff(&b.modal, &a.modal, "");
        assert!(
            d < 1e-12,
            "{}: {d:e}\n{}\n{}",
            axes.describe(),
            a.modal,
            b.modal
        );
        // the twist is the section's: α = -θ = -0.02 t per mode number
        let alpha = b.modal["modes"][1]["torsion"][2].as_f64().unwrap();
        assert!((alpha + 0.02 * 2.0 * 2.0).abs() < 1e-12, "{alpha}");
        assert_eq!(b.report.deck_nodes, 10);
    }
}

/// The first problem of importing `f` with `o`.
fn first_problem(f: &BTreeMap<String, String>, o: &Value) -> (String, String, String) {
    let e = import_modes(f, o).expect_err("an error");
    let p = e.first();
    (
        p.code.as_str().to_string(),
        p.path.clone(),
        p.message.clone(),
    )
}

fn small() -> (BTreeMap<String, String>, Value) {
    let nodes = "node,x,y,z\n1,0,0,0\n2,10,0,0\n3,20,0,0\n".to_string();
    let mut shapes = String::from("node,mode,ux,uy,uz,rx,ry,rz\n");
    for n in 1..=3 {
        for m in 1..=2 {
            shapes += &format!("{n},{m},0,0.1,{},0.01,0,0\n", 0.5 * n as f64);
        }
    }
    let modes = "mode,frequency_hz,generalized_mass\n1,0.2,1000\n2,0.3,2000\n".to_string();
    let o = json!({
        "format": "table",
        "files": {"nodes": "nodes.csv", "shapes": "shapes.csv", "modes": "modes.csv"},
        "axes": {"span": "+x", "wind": "+y", "up": "+z"},
        "damping_ratio": 0.005,
    });
    (
        files(&[("nodes", nodes), ("shapes", shapes), ("modes", modes)]),
        o,
    )
}

#[test]
fn a_small_table_export_imports() {
    let (f, o) = small();
    let got = import_modes(&f, &o).unwrap();
    assert_eq!(
        got.modal_document(),
        json!({"modal": {"stations": [0.0, 10.0, 20.0], "modes": [
            {"name": "mode 1", "frequency_hz": 0.2, "damping_ratio": 0.005, "generalized_mass": 1000.0,
             "heave": [-0.5, -1.0, -1.5], "sway": [0.1, 0.1, 0.1], "torsion": [-0.01, -0.01, -0.01]},
            {"name": "mode 2", "frequency_hz": 0.3, "damping_ratio": 0.005, "generalized_mass": 2000.0,
             "heave": [-0.5, -1.0, -1.5], "sway": [0.1, 0.1, 0.1], "torsion": [-0.01, -0.01, -0.01]}
        ]}})
    );
    let mut o2 = o.clone();
    o2["modes"] = json!([2]);
    o2["deck_nodes"] = json!([3, "1"]);
    o2["units"] = json!({"length": "mm", "mass": "t"});
    let got = import_modes(&f, &o2).unwrap();
    let m = &got.modal;
    assert_eq!(m["stations"], json!([0.0, 0.02]));
    assert_eq!(m["modes"].as_array().unwrap().len(), 1);
    assert_eq!(m["modes"][0]["name"], "mode 2");
    assert_eq!(
        m["modes"][0]["generalized_mass"],
        json!(2000.0 * 1e3 * 1e-6)
    );
    assert_eq!(m["modes"][0]["torsion"], json!([-0.01, -0.01]));
    let h = m["modes"][0]["heave"].as_array().unwrap();
    assert!((h[1].as_f64().unwrap() + 1.5e-3).abs() < 1e-18, "{h:?}");
    assert!(got.report.notes.is_empty(), "{:?}", got.report.notes);
    // a node 5 m across the deck line (of a 20 m deck): imported, and noted
    let mut g = f.clone();
    g.insert(
        "nodes".into(),
        "node,x,y,z\n1,0,0,0\n2,10,5,0\n3,20,0,0\n".into(),
    );
    let got = import_modes(&g, &o).unwrap();
    assert!(
        got.report.notes.len() == 1
            && got.report.notes[0].contains("off the deck line")
            && got.report.notes[0].contains("2 (+5)"),
        "{:?}",
        got.report.notes
    );
}

/// What is wrong, the files, the options, the path and words expected.
type BadCase = (
    &'static str,
    BTreeMap<String, String>,
    Value,
    &'static str,
    &'static str,
);

#[test]
fn bad_input_names_the_file_line_and_column() {
    let (f, o) = small();
    let with = |key: &str, text: &str| {
        let mut g = f.clone();
        g.insert(key.to_string(), text.to_string());
        g
    };
    let cases: Vec<BadCase> = vec![
        (
            "node without coordinates",
            with("shapes", &(f["shapes"].clone() + "4,1,0,0,0,0,0,0\n")),
            o.clone(),
            "/files/shapes/8",
            "node 4 has no coordinates",
        ),
        (
            "mode without a frequency",
            with("shapes", &(f["shapes"].clone() + "1,3,0,0,0,0,0,0\n")),
            o.clone(),
            "/files/shapes/8",
            "mode 3 has shapes but no frequency",
        ),
        (
            "NaN",
            with(
                "shapes",
                &f["shapes"].replace("2,1,0,0.1,1,", "2,1,0,NaN,1,"),
            ),
            o.clone(),
            "/files/shapes/4/uy",
            "line 4, column uy",
        ),
        (
            "duplicate shape row",
            with("shapes", &(f["shapes"].clone() + "2,2,0,0,0,0,0,0\n")),
            o.clone(),
            "/files/shapes/8",
            "node 2 in mode 2 is given twice (first at shapes file \"shapes.csv\", line 5)",
        ),
        (
            "duplicate node",
            with(
                "nodes",
                "node,x,y,z\n1,0,0,0\n2,10,0,0\n3,20,0,0\n2,30,0,0\n",
            ),
            o.clone(),
            "/files/nodes/5",
            "node 2 is given twice",
        ),
        (
            "duplicate mode",
            with(
                "modes",
                "mode,frequency_hz,generalized_mass\n1,0.2,1000\n2,0.3,2000\n1,0.25,1\n",
            ),
            o.clone(),
            "/files/modes/4",
            "mode 1 is given twice",
        ),
        (
            "a frequency missing in its cell",
            with(
                "modes",
                "mode,frequency_hz,generalized_mass\n1,,1000\n2,0.3,2000\n",
            ),
            o.clone(),
            "/files/modes/2/frequency_hz",
            "the cell is empty",
        ),
        (
            "no frequency column",
            with("modes", "mode,generalized_mass\n1,1000\n2,2000\n"),
            o.clone(),
            "/files/modes/1",
            "no column \"frequency_hz\"",
        ),
        (
            "axes not perpendicular",
            f.clone(),
            {
                let mut o = o.clone();
                o["axes"]["up"] = json!("-x");
                o
            },
            "/axes",
            "not mutually perpendicular",
        ),
        (
            "left-handed axes",
            f.clone(),
            {
                let mut o = o.clone();
                o["axes"]["up"] = json!("-z");
                o
            },
            "/axes",
            "left-handed",
        ),
        (
            "unit not known",
            f.clone(),
            {
                let mut o = o.clone();
                o["units"] = json!({"length": "in"});
                o
            },
            "/units/length",
            "the length unit \"in\" is not known",
        ),
        (
            "deck nodes matching nothing",
            f.clone(),
            {
                let mut o = o.clone();
                o["deck_nodes"] = json!([101, 102]);
                o
            },
            "/deck_nodes",
            "matches no node",
        ),
        (
            "two deck nodes at one station",
            with("nodes", "node,x,y,z\n1,0,0,0\n2,10,-5,0\n3,10,5,0\n"),
            o.clone(),
            "/files/nodes/4",
            "same station",
        ),
        (
            "generalized mass missing",
            with("modes", "mode,frequency_hz\n1,0.2\n2,0.3\n"),
            o.clone(),
            "/files/modes/1",
            "no column \"generalized_mass\"",
        ),
        (
            "a file missing",
            {
                let mut g = f.clone();
                g.remove("modes");
                g
            },
            o.clone(),
            "/files/modes",
            "the modes file is required",
        ),
        (
            "a mode asked for that is not there",
            f.clone(),
            {
                let mut o = o.clone();
                o["modes"] = json!([1, 5]);
                o
            },
            "/modes/1",
            "mode 5 has no frequency",
        ),
    ];
    for (what, f, o, path, words) in cases {
        let (code, p, message) = first_problem(&f, &o);
        // a file not given at all is a missing field of the call
        let want = if what == "a file missing" {
            "missing_field"
        } else {
            "invalid_input"
        };
        assert_eq!(
            (code.as_str(), p.as_str()),
            (want, path),
            "{what}: {message}"
        );
        assert!(message.contains(words), "{what}: {message}");
        if path.starts_with("/files/") && path.len() > "/files/modes".len() {
            assert!(message.contains(".csv\", line"), "{what}: {message}");
        }
    }
}

#[test]
fn bad_wawi_files_name_the_pointer() {
    let f = iabse_files();
    let o = load("tests/data/import/iabse-2a/options.json");
    let mut g = f.clone();
    g.insert(
        "modal".into(),
        f["modal"].replacen("17400000.0", "\"x\"", 1),
    );
    let (code, path, message) = first_problem(&g, &o);
    assert_eq!(
        (code.as_str(), path.as_str()),
        ("invalid_input", "/files/modal/m/0"),
        "{message}"
    );
    let mut g = f.clone();
    g.insert("element".into(), "{\"node_matrix\": [[1, 0, 0]".into());
    let (_, path, message) = first_problem(&g, &o);
    assert_eq!(path, "/files/element", "{message}");
    assert!(message.contains("not valid JSON"), "{message}");
}

/// Each mode's shapes divided by √Mg and Mg set to 1: the same modal model
/// whatever the normalization of the shapes.
fn mass_normalized(modal: &Value) -> Value {
    let mut m = modal.clone();
    for mode in m["modes"].as_array_mut().unwrap() {
        let s = mode["generalized_mass"].as_f64().unwrap().sqrt();
        for k in ["heave", "sway", "torsion"] {
            let v: Vec<f64> = mode[k]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap() / s)
                .collect();
            mode[k] = json!(v);
        }
        mode["generalized_mass"] = json!(1.0);
    }
    m
}

/// `modal` written as SAP2000 would export it, mass-normalized in units
/// (length L, mass M per unit), in global axes `axes`: the text database
/// form (one file, `CurrUnits` `units_name`, `_` continuations) when
/// `database`, else the spreadsheet form (one file per table, a units row).
fn write_sap2000(
    modal: &Value,
    axes: &Axes,
    length: f64,
    mass: f64,
    units_name: &str,
    database: bool,
) -> BTreeMap<String, String> {
    let stations: Vec<f64> = modal["stations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let n = stations.len();
    let vec3 = |s: f64, w: f64, u: f64| {
        let mut v = [0.0; 3];
        v[axes.span.index] += axes.span.sign * s;
        v[axes.wind.index] += axes.wind.sign * w;
        v[axes.up.index] += axes.up.sign * u;
        v
    };
    let (mut coords, mut disp, mut freqs) = (Vec::new(), Vec::new(), Vec::new());
    for (i, s) in stations.iter().enumerate().rev() {
        let x = vec3(*s, -1.5, 40.0);
        coords.push((
            format!("J{i}"),
            [x[0] / length, x[1] / length, x[2] / length],
        ));
    }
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
        let g_fe = m["generalized_mass"].as_f64().unwrap() / (mass * length * length);
        let c = 1.0 / g_fe.sqrt();
        for i in 0..n {
            let u = vec3(0.0, p[i] * c / length, -h[i] * c / length);
            let r = vec3(-a[i] * c, 0.0, 0.0);
            disp.push((format!("J{i}"), j + 1, [u[0], u[1], u[2], r[0], r[1], r[2]]));
        }
        freqs.push((j + 1, m["frequency_hz"].as_f64().unwrap()));
    }
    if database {
        let mut t = format!(
            "File C:\\\\model.$2k was saved on 12/24/26\n\nTABLE:  \"PROGRAM CONTROL\"\n   ProgramName=SAP2000   Version=24.0.0   CurrUnits=\"{units_name}, C\"   MergeTol=0.1\n\nTABLE:  \"JOINT COORDINATES\"\n"
        );
        for (id, x) in &coords {
            t += &format!(
                "   Joint={id}   CoordSys=GLOBAL   CoordType=Cartesian   XorR={:e}   Y={:e}   Z={:e}   SpecialJt=No _\n        GlobalX={:e}   GlobalY={:e}   GlobalZ={:e}\n",
                x[0], x[1], x[2], x[0], x[1], x[2]
            );
        }
        t += "\nTABLE:  \"JOINT DISPLACEMENTS\"\n";
        for (id, _, _) in disp.iter().take(n) {
            t += &format!("   Joint={id}   OutputCase=DEAD   CaseType=LinStatic   U1=1   U2=2   U3=3   R1=0   R2=0   R3=0\n");
        }
        for (id, mode, u) in &disp {
            t += &format!(
                "   Joint={id}   OutputCase=MODAL   CaseType=LinModal   StepType=Mode   StepNum={mode}   U1={:e}   U2={:e}   U3={:e}   R1={:e}   R2={:e}   R3={:e}\n",
                u[0], u[1], u[2], u[3], u[4], u[5]
            );
        }
        t += "\nTABLE:  \"MODAL PERIODS AND FREQUENCIES\"\n";
        for (mode, f) in &freqs {
            t += &format!(
                "   OutputCase=MODAL   StepType=Mode   StepNum={mode}   Period={:e}   Frequency={f:e}   CircFreq={:e}   Eigenvalue={:e}\n",
                1.0 / f,
                2.0 * std::f64::consts::PI * f,
                (2.0 * std::f64::consts::PI * f).powi(2)
            );
        }
        t += "\nEND TABLE DATA\n";
        files(&[("tables", t)])
    } else {
        let l = units_name.split(", ").nth(1).unwrap();
        let mut c = format!("TABLE:  Joint Coordinates\nJoint,CoordSys,CoordType,XorR,Y,Z,SpecialJt,GlobalX,GlobalY,GlobalZ\nText,Text,Text,{l},{l},{l},Yes/No,{l},{l},{l}\n");
        for (id, x) in &coords {
            c += &format!(
                "{id},GLOBAL,Cartesian,{:e},{:e},{:e},No,{:e},{:e},{:e}\n",
                x[0], x[1], x[2], x[0], x[1], x[2]
            );
        }
        let mut d = format!("TABLE:  Joint Displacements\nJoint,OutputCase,CaseType,StepType,StepNum,U1,U2,U3,R1,R2,R3\nText,Text,Text,Text,Unitless,{l},{l},{l},Radians,Radians,Radians\n");
        for (id, mode, u) in &disp {
            d += &format!(
                "{id},MODAL,LinModal,Mode,{mode},{:e},{:e},{:e},{:e},{:e},{:e}\n",
                u[0], u[1], u[2], u[3], u[4], u[5]
            );
        }
        let mut f = String::from("TABLE:  Modal Periods And Frequencies\nOutputCase,StepType,StepNum,Period,Frequency,CircFreq,Eigenvalue\nText,Text,Unitless,Sec,Cyc/sec,rad/sec,rad2/sec2\n");
        for (mode, fr) in &freqs {
            f += &format!("MODAL,Mode,{mode},{:e},{fr:e},0,0\n", 1.0 / fr);
        }
        files(&[("coordinates", c), ("displacements", d), ("frequencies", f)])
    }
}

#[test]
fn modes_round_trip_through_sap2000_exports_in_every_orientation() {
    for rel in [
        "examples/suspension-bridge-parameters.json",
        "examples/iabse-2a-bb3.json",
    ] {
        let v = load(rel);
        let modal = if v["structure"].get("modal").is_some() {
            v["structure"]["modal"].clone()
        } else {
            pkflutter::api::bridge_modes(&v).unwrap()["structure"]["modal"].clone()
        };
        let want = mass_normalized(&renamed(&modal, 1));
        let u0 = flutter_speed(&v, &renamed(&modal, 1));
        let set = modal["derivatives"].as_str().unwrap();
        for (k, axes) in Axes::all_proper().iter().enumerate() {
            for (database, units_name, length, mass, units) in [
                (true, "KN, mm", 1e-3, 1e6, json!(null)),
                (true, "N, m", 1.0, 1.0, json!(null)),
                (
                    false,
                    "KN, m",
                    1.0,
                    1e3,
                    json!({"length": "m", "mass": "t"}),
                ),
            ] {
                let f = write_sap2000(&modal, axes, length, mass, units_name, database);
                let mut o = table_options(axes, units, 0.0, set);
                o["format"] = json!("sap2000");
                o["damping_ratio"] = modal["modes"][0]["damping_ratio"].clone();
                o.as_object_mut().unwrap().remove("files");
                let got = import_modes(&f, &o)
                    .unwrap_or_else(|e| panic!("{rel} {} {units_name}: {e}", axes.describe()));
                let d = max_rel_diff(&mass_normalized(&got.modal), &want, "");
                assert!(d < 1e-12, "{rel} {} {units_name}: {d:e}", axes.describe());
                if k % 8 == 0 && database {
                    let u = flutter_speed(&v, &got.modal);
                    assert!(
                        rel_err(u, u0) < 1e-9,
                        "{rel} {}: {u} against {u0}",
                        axes.describe()
                    );
                }
            }
        }
    }
}

#[test]
fn bad_sap2000_exports_name_the_table_and_the_units() {
    let v = load("examples/iabse-2a-bb3.json");
    let modal = v["structure"]["modal"].clone();
    let axes = Axes::all_proper()[0];
    let mut o = table_options(&axes, json!(null), 0.003, "bb3");
    o["format"] = json!("sap2000");
    o["files"] = json!({"tables": "model.$2k"});
    let db = write_sap2000(&modal, &axes, 1e-3, 1e6, "KN, mm", true);
    // the options' units against CurrUnits
    let mut o2 = o.clone();
    o2["units"] = json!({"length": "m", "mass": "t"});
    let (code, path, message) = first_problem(&db, &o2);
    assert_eq!(
        (code.as_str(), path.as_str()),
        ("invalid_input", "/units"),
        "{message}"
    );
    assert!(message.contains("CurrUnits \"KN, mm, C\""), "{message}");
    // two modal cases
    let text = db["tables"].replacen(
        "OutputCase=MODAL   CaseType=LinModal",
        "OutputCase=RITZ   CaseType=LinModal",
        1,
    );
    let (_, path, message) = first_problem(&files(&[("tables", text)]), &o);
    assert_eq!(path, "/files/tables", "{message}");
    assert!(
        message.contains("several load cases (MODAL, RITZ)"),
        "{message}"
    );
    // a table left out
    let text = db["tables"].replace(
        "TABLE:  \"MODAL PERIODS AND FREQUENCIES\"",
        "TABLE:  \"SOMETHING ELSE\"",
    );
    let (_, path, message) = first_problem(&files(&[("tables", text)]), &o);
    assert_eq!(path, "/files", "{message}");
    assert!(
        message.contains("no table \"MODAL PERIODS AND FREQUENCIES\""),
        "{message}"
    );
    // a bad number names the line and the field
    let text = db["tables"].replacen("StepNum=1   U1=", "StepNum=1   U1=x", 1);
    let (_, path, message) = first_problem(&files(&[("tables", text)]), &o);
    assert!(
        path.starts_with("/files/tables/") && path.ends_with("/U1"),
        "{path}: {message}"
    );
    assert!(message.contains("model.$2k\", line"), "{message}");
    // the spreadsheet form states no force unit: the options must give the mass unit
    let sheets = write_sap2000(&modal, &axes, 1.0, 1e3, "KN, m", false);
    let (_, path, message) = first_problem(&sheets, &o);
    assert_eq!(path, "/units", "{message}");
    assert!(message.contains("not its force unit"), "{message}");
}

/// A small deterministic generator (no dependency): xorshift64*.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// `text` with one random edit: a character replaced, a range deleted, a
/// line repeated or a cell emptied.
fn mutate(rng: &mut Rng, text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    if b.is_empty() {
        return "x".into();
    }
    let i = rng.below(b.len());
    let pieces = [
        ",", "\t", " ", ";", "\"", "=", " _\n", "-", ".", "e", "NaN", "1e999", "0", "\n", "", "#",
        "TABLE:  ", "Joint=", "7",
    ];
    match rng.below(4) {
        0 => {
            let mut s: String = b[..i].iter().collect();
            s += pieces[rng.below(pieces.len())];
            s.extend(&b[i + 1..]);
            s
        }
        1 => {
            let j = (i + 1 + rng.below(40)).min(b.len());
            b[..i].iter().chain(&b[j..]).collect()
        }
        2 => {
            let lines: Vec<&str> = text.lines().collect();
            let k = rng.below(lines.len().max(1));
            let mut out: Vec<&str> = lines.clone();
            if let Some(l) = lines.get(k) {
                out.insert(k, l);
            }
            out.join("\n")
        }
        _ => {
            let mut s: String = b[..i].iter().collect();
            let rest: String = b[i..].iter().collect();
            let cut = rest.find([',', '\n', ' ']).unwrap_or(rest.len());
            s += &rest[cut..];
            s
        }
    }
}

#[test]
fn mutated_exports_and_options_never_panic_and_every_error_is_placed() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (small_files, small_options) = small();
    let modal = load("examples/iabse-2a-bb3.json")["structure"]["modal"].clone();
    let axes = Axes::all_proper()[5];
    let mut sap_options = table_options(&axes, json!(null), 0.003, "bb3");
    sap_options["format"] = json!("sap2000");
    sap_options.as_object_mut().unwrap().remove("files");
    // a few stations only, so that the run stays short
    let mut short = modal.clone();
    short["stations"] = json!(modal["stations"].as_array().unwrap()[..6].to_vec());
    for m in short["modes"].as_array_mut().unwrap() {
        for k in ["heave", "sway", "torsion"] {
            m[k] = json!(m[k].as_array().unwrap()[..6].to_vec());
        }
    }
    let sap = write_sap2000(&short, &axes, 1e-3, 1e6, "KN, mm", true);
    let sheets = write_sap2000(&short, &axes, 1.0, 1e3, "KN, m", false);
    let mut sheet_options = sap_options.clone();
    sheet_options["units"] = json!({"length": "m", "mass": "t"});
    let option_values = [
        json!(null),
        json!("+q"),
        json!(-1),
        json!([1, 1]),
        json!({"girders": [[1, 2]]}),
        json!("mm"),
        json!(true),
        json!([]),
        json!({}),
    ];
    let option_keys = [
        "axes",
        "damping_ratio",
        "deck_nodes",
        "modes",
        "units",
        "torsion_from",
        "mass_normalized",
        "format",
        "derivatives",
    ];
    let (mut ok, mut errors) = (0, 0);
    for round in 0..1500 {
        let (base_files, base_options) = match round % 3 {
            0 => (&small_files, &small_options),
            1 => (&sap, &sap_options),
            _ => (&sheets, &sheet_options),
        };
        let mut f = base_files.clone();
        let mut o = base_options.clone();
        for _ in 0..1 + rng.below(3) {
            if rng.below(5) == 0 {
                let k = option_keys[rng.below(option_keys.len())];
                o[k] = option_values[rng.below(option_values.len())].clone();
            } else {
                let keys: Vec<String> = f.keys().cloned().collect();
                let k = &keys[rng.below(keys.len())];
                let t = mutate(&mut rng, &f[k]);
                f.insert(k.clone(), t);
            }
        }
        let r = std::panic::catch_unwind(|| import_modes(&f, &o));
        let r = r.unwrap_or_else(|_| panic!("round {round} panicked: options {o}\nfiles {f:?}"));
        match r {
            Ok(got) => {
                ok += 1;
                let n = got.modal["stations"].as_array().unwrap().len();
                assert!(n >= 2, "round {round}");
            }
            Err(e) => {
                errors += 1;
                assert!(!e.problems.is_empty());
                for p in &e.problems {
                    assert!(
                        p.path.is_empty() || p.path.starts_with('/'),
                        "round {round}: {p}"
                    );
                    assert!(!p.message.is_empty(), "round {round}");
                }
            }
        }
    }
    assert!(ok > 100 && errors > 100, "{ok} imports, {errors} errors");
}

#[test]
fn the_text_api_takes_json_texts_and_names_bad_arguments() {
    use pkflutter::api::text::import_modes as text;
    let (f, o) = small();
    let files = serde_json::to_string(&f).unwrap();
    let out: Value =
        serde_json::from_str(&text(Some(&files), Some(&o.to_string())).unwrap()).unwrap();
    assert_eq!(out["modal"]["stations"], json!([0.0, 10.0, 20.0]));
    assert_eq!(out["report"]["deck_nodes"], json!(3));
    for (files, options, path) in [
        (None, Some(o.to_string()), "/files"),
        (Some("[1]".to_string()), Some(o.to_string()), "/files"),
        (
            Some("{\"nodes\": 3}".to_string()),
            Some(o.to_string()),
            "/files/nodes",
        ),
        (Some(files.clone()), None, ""),
        (Some(files.clone()), Some("{".to_string()), ""),
    ] {
        let e = text(files.as_deref(), options.as_deref()).unwrap_err();
        assert_eq!(e.first().path, path, "{e}");
    }
}
