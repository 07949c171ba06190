//! Sensitivities of the flutter speed (docs/results.md, `sensitivity`)
//! against central finite differences of the program's own flutter speed.
//!
//! Every case of `examples/`, `tests/data/validation/` and
//! `tests/data/sensitivity/` (the directories are listed, so a new case is
//! covered) is run with `sensitivity`; then, for every reported input, the
//! case JSON is perturbed at the input's `path` by ±h and analysed again.
//!
//! - The flutter speed of a run is refined to 1e-9 relative
//!   (`SPEED_TOLERANCE`), which would swamp a difference over a small step.
//!   So each perturbed run's flutter point is polished further, in the
//!   test, to det F = 0 to round-off (`mechanism::harmonic::polish`, Newton
//!   on (U, K) from the run's point): U and f = UK/(2πB) of that root, about
//!   1e-13 relative.
//! - Steps, per input kind: h = 1e-4·|value| (frequencies, damping ratios,
//!   masses, air density, deck width, non-zero table cells and
//!   coefficients); a zero table cell 1e-4 times the largest |value| of its
//!   column; a zero coefficient or rotation lag 1e-4. The central
//!   difference's truncation error is then about h²·U‴/6 ≈ 1e-8 relative
//!   and the round-off 1e-13·U/h, far below the tolerance. Where value − h
//!   leaves the accepted range (a zero damping ratio, a zero drag) the
//!   one-sided second-order difference (−3U(0) + 4U(h) − U(2h))/(2h) is used.
//! - Tolerance: exact and difference agree to 1e-4 relative, or their
//!   difference times max(|value|, h·10⁴) (the change over a 100 % change
//!   of the input) is at most 1e-9 m/s (1e-9 Hz for the frequency).
//!
//! Incidence angles and stages are left out of the perturbed runs: only
//! the main structure's flutter point is differentiated.

mod common;

use common::*;
use pkflutter::case::parse_case;
use pkflutter::mechanism::harmonic;
use pkflutter::sensitivity::Sensitivity;
use serde_json::{json, Value};
use std::path::Path;

fn case_files() -> Vec<String> {
    let mut out = Vec::new();
    for dir in [
        "examples",
        "tests/data/validation",
        "tests/data/sensitivity",
    ] {
        let mut names: Vec<String> = std::fs::read_dir(root().join(dir))
            .unwrap_or_else(|e| panic!("{dir}: {e}"))
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".json"))
            .collect();
        names.sort();
        out.extend(names.into_iter().map(|n| format!("{dir}/{n}")));
    }
    out
}

/// The main structure's flutter point of `v`, polished: (U, f in Hz).
fn flutter_of(v: &Value) -> Option<(f64, f64)> {
    let case = parse_case(v).ok()?;
    let a = run(&case);
    let f = a.main.flutter?;
    let sys = system(&case);
    let (u, k) = harmonic::polish(&sys, f.velocity_m_s, f.reduced_frequency);
    Some((u, u * k / (sys.b * 2.0 * std::f64::consts::PI)))
}

fn set_at(v: &Value, path: &str, x: f64) -> Value {
    let mut w = v.clone();
    let mut p = String::new();
    let mut parts = path.split('/').skip(1).peekable();
    while let Some(key) = parts.next() {
        let key = key.replace("~1", "/").replace("~0", "~");
        let parent = if p.is_empty() {
            &mut w
        } else {
            w.pointer_mut(&p).unwrap()
        };
        if parts.peek().is_none() {
            match parent {
                Value::Array(a) => a[key.parse::<usize>().unwrap()] = json!(x),
                Value::Object(o) => {
                    o.insert(key, json!(x));
                }
                _ => panic!("{path}: not a container"),
            }
            break;
        }
        p.push('/');
        p.push_str(&key.replace('~', "~0").replace('/', "~1"));
    }
    w
}

/// Drop what does not enter the main flutter point (faster runs).
fn main_only(v: &Value) -> Value {
    let mut w = v.clone();
    if let Value::Object(o) = &mut w {
        o.remove("incidence");
        o.remove("stages");
    }
    w
}

/// (dU, df) by central difference (one-sided where the lower point is not
/// a valid case).
fn difference(v: &Value, path: &str, value: f64, h: f64) -> (f64, f64) {
    let at = |x: f64| flutter_of(&set_at(v, path, x));
    if let (Some(a), Some(b)) = (at(value + h), at(value - h)) {
        return ((a.0 - b.0) / (2.0 * h), (a.1 - b.1) / (2.0 * h));
    }
    let (Some(c0), Some(c1), Some(c2)) = (at(value), at(value + h), at(value + 2.0 * h)) else {
        panic!("{path}: perturbed runs lost the flutter point");
    };
    (
        (-3.0 * c0.0 + 4.0 * c1.0 - c2.0) / (2.0 * h),
        (-3.0 * c0.1 + 4.0 * c1.1 - c2.1) / (2.0 * h),
    )
}

fn step(v: &Value, path: &str, value: f64) -> f64 {
    if value != 0.0 {
        return 1e-4 * value.abs();
    }
    // a zero cell: the column's scale
    let parent = &path[..path.rfind('/').unwrap()];
    let col_scale = v
        .pointer(parent)
        .and_then(Value::as_array)
        .map(|c| {
            c.iter()
                .filter_map(Value::as_f64)
                .fold(0.0_f64, |m, x| m.max(x.abs()))
        })
        .unwrap_or(0.0);
    if col_scale > 0.0 {
        1e-4 * col_scale
    } else {
        1e-4
    }
}

fn agrees(exact: f64, fd: f64, scale: f64, abs: f64) -> bool {
    let d = (exact - fd).abs();
    d <= 1e-4 * fd.abs() || d * scale <= abs
}

fn sensitivity(v: &Value) -> (Value, Option<Sensitivity>) {
    let case = parse_case(v).unwrap();
    common::sensitivity_of(&case, v).unwrap()
}

#[test]
fn every_input_derivative_matches_a_central_difference_of_the_flutter_speed() {
    let mut checked = 0;
    let mut failures = Vec::new();
    // largest relative difference among derivatives that move U_f (f_f) by
    // more than 1e-4 m/s (Hz) over a 100 % change of the input
    let mut worst = 0.0_f64;
    for rel in case_files() {
        let v = load(&rel);
        let (doc, s) = sensitivity(&v);
        let s = s.unwrap_or_else(|| panic!("{rel}: no sensitivity ({:?})", doc["warnings"]));
        assert_eq!(doc["sensitivity"], serde_json::to_value(&s).unwrap());
        let base = main_only(&v);
        let (u0, _) = flutter_of(&base).unwrap();
        for x in &s.inputs {
            let h = step(&base, &x.path, x.value);
            let (du, df) = difference(&base, &x.path, x.value, h);
            let scale = x.value.abs().max(h * 1e4);
            for (e, fd) in [(x.d_velocity, du), (x.d_frequency, df)] {
                if fd.abs() * scale > 1e-4 {
                    worst = worst.max((e - fd).abs() / fd.abs());
                }
            }
            let ok_u = agrees(x.d_velocity, du, scale, 1e-9);
            let ok_f = agrees(x.d_frequency, df, scale, 1e-9);
            if !(ok_u && ok_f) {
                failures.push(format!(
                    "{rel} {}: dU exact {:e} vs difference {du:e}; df exact {:e} vs {df:e}",
                    x.path, x.d_velocity, x.d_frequency
                ));
            }
            assert!(
                (x.elasticity - x.value / u0 * x.d_velocity).abs()
                    <= 1e-6 * x.elasticity.abs() + 1e-15
            );
            checked += 1;
        }
        // sorted by |elasticity|
        let e: Vec<f64> = s.inputs.iter().map(|x| x.elasticity.abs()).collect();
        assert!(e.windows(2).all(|w| w[0] >= w[1]), "{rel}: not sorted");
    }
    eprintln!("{checked} inputs checked; largest relative difference {worst:e}");
    assert!(
        failures.is_empty(),
        "{} of {checked} derivatives disagree:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(checked > 100, "only {checked} derivatives checked");
}

/// A table's curve scaled by 1 ± h in the case JSON (h = 1e-4).
#[test]
fn table_curve_derivatives_match_a_central_difference() {
    let mut checked = 0;
    for rel in case_files() {
        let v = load(&rel);
        let (_, Some(s)) = sensitivity(&v) else {
            continue;
        };
        let base = main_only(&v);
        for c in &s.curves {
            let p = format!(
                "/derivatives/{}/table/{}",
                c.set.replace('~', "~0").replace('/', "~1"),
                c.derivative
            );
            let Some(col) = base.pointer(&p).and_then(Value::as_array).cloned() else {
                continue; // a computed set: see the identities below
            };
            let scaled = |f: f64| {
                let mut w = base.clone();
                *w.pointer_mut(&p).unwrap() = json!(col
                    .iter()
                    .map(|x| x.as_f64().unwrap() * f)
                    .collect::<Vec<_>>());
                flutter_of(&w).unwrap().0
            };
            let h = 1e-4;
            let fd = (scaled(1.0 + h) - scaled(1.0 - h)) / (2.0 * h);
            assert!(
                agrees(c.d_velocity, fd, 1.0, 1e-9),
                "{rel} {} {}: exact {} vs difference {fd}",
                c.set,
                c.derivative,
                c.d_velocity
            );
            checked += 1;
        }
    }
    assert!(checked > 20, "only {checked} curves checked");
}

fn elasticity_of(s: &Sensitivity, path: &str) -> f64 {
    s.inputs
        .iter()
        .find(|x| x.path == path)
        .unwrap_or_else(|| panic!("no input {path}"))
        .elasticity
}

/// Consistency where it holds exactly:
/// - a table curve is the sum of its cells' d_velocity·value (the cells
///   not reported have zero derivative);
/// - a quasi-steady set's curves together are its six static coefficients
///   together (the derivatives are linear in them);
/// - all curves together are the air density (ρ scales every derivative).
#[test]
fn curve_sensitivities_are_sums_of_their_inputs() {
    let mut checked = 0;
    for rel in case_files() {
        let v = load(&rel);
        let (_, Some(s)) = sensitivity(&v) else {
            continue;
        };
        let scale = s
            .curves
            .iter()
            .map(|c| c.d_velocity.abs())
            .fold(0.0, f64::max);
        for c in &s.curves {
            let set = c.set.replace('~', "~0").replace('/', "~1");
            let table = format!("/derivatives/{set}/table/{}/", c.derivative);
            if v.pointer(&table[..table.len() - 1]).is_none() {
                continue;
            }
            let sum: f64 = s
                .inputs
                .iter()
                .filter(|x| x.path.starts_with(&table))
                .map(|x| x.d_velocity * x.value)
                .sum();
            assert!(
                (sum - c.d_velocity).abs() <= 1e-9 * scale,
                "{rel} {} {}: curve {} vs cells {sum}",
                c.set,
                c.derivative,
                c.d_velocity
            );
            checked += 1;
        }
        for (name, set) in v["derivatives"].as_object().unwrap() {
            if set.get("quasi_steady").is_none() || !s.curves.iter().any(|c| &c.set == name) {
                continue;
            }
            let curves: f64 = s
                .curves
                .iter()
                .filter(|c| &c.set == name)
                .map(|c| c.elasticity)
                .sum();
            let base = format!(
                "/derivatives/{}/quasi_steady/",
                name.replace('~', "~0").replace('/', "~1")
            );
            let coefficients: f64 = ["cl", "cd", "cm", "dcl_dalpha", "dcd_dalpha", "dcm_dalpha"]
                .iter()
                .map(|c| elasticity_of(&s, &format!("{base}{c}")))
                .sum();
            assert!(
                (curves - coefficients).abs() <= 1e-9 * curves.abs().max(1e-3),
                "{rel} {name}: curves {curves} vs coefficients {coefficients}"
            );
            checked += 1;
        }
        let all: f64 = s.curves.iter().map(|c| c.elasticity).sum();
        let rho = elasticity_of(&s, "/air_density");
        assert!(
            (all - rho).abs() <= 1e-9 * rho.abs(),
            "{rel}: curves {all} vs air density {rho}"
        );
    }
    assert!(checked > 20, "only {checked} sums checked");
}

/// Only the rows a flutter point reads between carry a derivative: at most
/// two rows per column and deck portion.
#[test]
fn only_the_rows_around_the_flutter_point_are_reported() {
    let v = load("examples/table3-box-luling.json");
    let (doc, s) = sensitivity(&v);
    let s = s.unwrap();
    let vr = doc["flutter"]["reduced_velocity"].as_f64().unwrap();
    let rv: Vec<f64> =
        serde_json::from_value(v["derivatives"]["box"]["table"]["reduced_velocity"].clone())
            .unwrap();
    for x in s.inputs.iter().filter(|x| x.path.contains("/table/")) {
        let r: usize = x.path.rsplit('/').next().unwrap().parse().unwrap();
        let i = rv.iter().rposition(|&x| x <= vr).unwrap().min(rv.len() - 2);
        assert!(
            r == i || r == i + 1,
            "{} reported; flutter at U/(NB) = {vr}",
            x.path
        );
    }
}

#[test]
fn no_flutter_in_the_range_gives_null_and_a_warning() {
    let mut v = load("examples/flat-plate-section.json");
    v["wind"]["u_max"] = json!(20.0);
    let (doc, s) = sensitivity(&v);
    assert!(s.is_none());
    assert_eq!(doc["sensitivity"], Value::Null);
    let w = doc["warnings"].as_array().unwrap();
    assert!(
        w.iter().any(|w| w["code"] == "sensitivity_unavailable"),
        "{w:?}"
    );
    assert!(
        w.iter().any(|w| w["code"] == "no_flutter_in_range"),
        "{w:?}"
    );
}

#[test]
fn the_command_line_prints_the_document_with_its_sensitivity() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_pkflutter"))
        .arg("--sensitivity")
        .arg(Path::new(&root()).join("examples/flat-plate-section.json"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let (expected, _) = sensitivity(&load("examples/flat-plate-section.json"));
    assert_eq!(doc, expected);
    let first = &doc["sensitivity"]["inputs"][0];
    for key in ["path", "value", "d_velocity", "d_frequency", "elasticity"] {
        assert!(first.get(key).is_some(), "{key} missing");
    }
    let c = &doc["sensitivity"]["curves"][0];
    for key in ["set", "derivative", "d_velocity", "elasticity"] {
        assert!(c.get(key).is_some(), "{key} missing");
    }
}
