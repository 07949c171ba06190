//! The benchmark cases, as case JSON: the one source of truth for both the
//! native benchmark (`cargo bench`, benches/flutter.rs) and the WebAssembly
//! benchmark in Node (`npm run bench`, js/bench.mjs), which reads the files
//! that `cargo bench --bench flutter -- --write-cases` writes to
//! `target/bench-cases/`.
//!
//! - (a) `a-luling-profile`: examples/luling-like-profile.json with 400 wind
//!   speeds (6 angles of incidence + the main structure, 3 modes each).
//! - (b) `b-modal-18`: modal model, 18 modes (6 heave, 6 sway, 6 torsion
//!   half-sine families), 100 stations, 400 speeds.
//! - (c) `c-modal-12`: modal model, 12 modes, 200 stations, 1000 speeds.
//! - (d) `d-frame-2000`: space frame, 2000 members (a cambered deck spine of
//!   2001 nodes), 12 modes, 400 speeds.
//! - `p-peer-18-quasi-steady` (written only, for the command-line timing of
//!   the comparison with FlutterBridge_FD): 18 modes, 101 stations,
//!   quasi-steady derivatives, 5-200 m/s by 0.5.
//!
//! Interacting aerodynamics: every derivative set has all 18 derivatives
//! (Theodorsen's H1-H4, A1-A4 plus illustrative sway and cross terms), and
//! the deck has two portions with different sets and widths, so that the
//! generalized aerodynamic matrices are full (the half-sine shapes would
//! otherwise be orthogonal and decouple modes of different order).
//! Illustrative numbers, close to a Great-Belt-like box (B = 31 m,
//! m = 22 740 kg/m, I = 2.47e6 kg·m²/m).

#![allow(dead_code)]

use serde_json::{json, Map, Value};
use std::f64::consts::PI;

pub const MASS: f64 = 22_740.0;
pub const INERTIA: f64 = 2.47e6;
pub const SPAN: f64 = 1000.0;
pub const B: f64 = 31.0;

/// examples/luling-like-profile.json with its wind range set to 400 speeds
/// (20 to 498.8 km/h by 1.2 km/h; the example itself has 241).
pub fn luling_profile(speeds: usize) -> Value {
    let mut v: Value =
        serde_json::from_str(include_str!("../../examples/luling-like-profile.json"))
            .expect("example parses");
    let (u_min, u_max) = (20.0, 500.0);
    let step = round_step((u_max - u_min) / (speeds as f64 - 1.0));
    v["wind"] = json!({
        "u_min": u_min,
        "u_max": u_min + step * (speeds as f64 - 1.0),
        "u_step": step,
        "unit": "km/h"
    });
    v
}

/// A step with few decimals so that `speeds` gives exactly the count asked.
fn round_step(s: f64) -> f64 {
    (s * 1e6).round() / 1e6
}

/// Wind range of `n` speeds from 2 m/s to about 122 m/s.
pub fn wind(n: usize) -> Value {
    let step = round_step(120.0 / (n as f64 - 1.0));
    json!({ "u_min": 2.0, "u_max": 2.0 + step * (n as f64 - 1.0), "u_step": step })
}

/// A derivative table in `simiu-scanlan` with all 18 derivatives: the flat
/// plate's H1-H4, A1-A4 (Theodorsen, tabulated at 24 reduced velocities),
/// scaled by `scale`, plus illustrative drag and cross terms.
pub fn table(scale: f64) -> Value {
    let vr: Vec<f64> = (0..24).map(|i| 0.5 + i as f64 * 1.0).collect();
    let t =
        pkflutter::api::theodorsen_table(&json!(vr), &json!("simiu-scanlan")).expect("theodorsen");
    let mut out = Map::new();
    out.insert("reduced_velocity".into(), json!(vr));
    for name in ["H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4"] {
        let col: Vec<f64> = t[name]
            .as_array()
            .map(|a| a.iter().map(|x| scale * x.as_f64().unwrap()).collect())
            .unwrap_or_else(|| vec![0.0; vr.len()]);
        out.insert(name.into(), json!(col));
    }
    // sway: drag damping and small cross terms (illustrative)
    let col = |f: &dyn Fn(f64) -> f64| json!(vr.iter().map(|&v| scale * f(v)).collect::<Vec<_>>());
    out.insert("P1".into(), col(&|v| -0.12 * v));
    out.insert("P2".into(), col(&|v| 0.01 * v));
    out.insert("P3".into(), col(&|v| 0.004 * v * v));
    out.insert("P4".into(), col(&|v| 0.01 * v));
    out.insert("P5".into(), col(&|v| -0.02 * v));
    out.insert("P6".into(), col(&|v| 0.002 * v));
    out.insert("H5".into(), col(&|v| 0.05 * v));
    out.insert("H6".into(), col(&|v| 0.01 * v));
    out.insert("A5".into(), col(&|v| -0.01 * v));
    out.insert("A6".into(), col(&|v| 0.002 * v));
    Value::Object(out)
}

fn derivatives() -> Value {
    json!({
        "main": { "table": table(1.0) },
        "ends": { "table": table(1.15) }
    })
}

/// Modes in three families of half-sines sin(nπx/L), n = 1..=per_family:
/// heave, sway, torsion (names V1.., L1.., T1..), with their frequency (Hz),
/// generalized mass (for the given span, shapes of unit amplitude) and the
/// DOF index 0 (h), 1 (p), 2 (α).
pub fn mode_list(n_modes: usize) -> Vec<(String, f64, f64, usize, usize)> {
    let per = n_modes.div_ceil(3);
    let mut out = Vec::new();
    for n in 1..=per {
        let nf = n as f64;
        out.push((
            format!("V{n}"),
            0.100 * nf.powf(1.2),
            0.5 * MASS * SPAN,
            0,
            n,
        ));
        out.push((
            format!("T{n}"),
            0.278 * nf.powf(1.1),
            0.5 * INERTIA * SPAN,
            2,
            n,
        ));
        out.push((
            format!("L{n}"),
            0.060 * nf.powf(1.3),
            0.5 * MASS * SPAN,
            1,
            n,
        ));
    }
    out.truncate(n_modes);
    out
}

/// Modal model with `n_modes` modes at `n_stations` equally spaced stations
/// over a 1000 m span; the outer 15 % at each end carry the "ends" set on a
/// 33 m width, the rest "main" on B = 31 m.
pub fn modal(n_modes: usize, n_stations: usize, n_speeds: usize) -> Value {
    let x: Vec<f64> = (0..n_stations)
        .map(|i| SPAN * i as f64 / (n_stations as f64 - 1.0))
        .collect();
    let modes: Vec<Value> = mode_list(n_modes)
        .into_iter()
        .map(|(name, f, mg, dof, n)| {
            let shape: Vec<f64> = x
                .iter()
                .map(|&xi| (n as f64 * PI * xi / SPAN).sin())
                .collect();
            let key = ["heave", "sway", "torsion"][dof];
            json!({
                "name": name, "frequency_hz": f, "damping_ratio": 0.005,
                "generalized_mass": mg, key: shape
            })
        })
        .collect();
    json!({
        "name": format!("benchmark: modal model, {n_modes} modes, {n_stations} stations, {n_speeds} speeds (illustrative)"),
        "air_density": 1.225,
        "deck_width": B,
        "derivative_convention": "simiu-scanlan",
        "derivatives": derivatives(),
        "structure": { "modal": {
            "stations": x,
            "segments": [
                { "from": 0.0, "to": 0.15 * SPAN, "derivatives": "ends", "width": 33.0 },
                { "from": 0.15 * SPAN, "to": 0.85 * SPAN, "derivatives": "main" },
                { "from": 0.85 * SPAN, "to": SPAN, "derivatives": "ends", "width": 33.0 }
            ],
            "modes": modes
        }},
        "wind": wind(n_speeds)
    })
}

/// Space-frame deck spine of `n_members` members along +x over a 1000 m
/// span, cambered (y = 8 sin(πx/L), so the member axes rotate), with the
/// modes of [`mode_list`] as global DOFs: heave −uy, sway uz, twist rx. The
/// outer 15 % at each end carry the "ends" set on a 33 m width.
pub fn frame(n_modes: usize, n_members: usize, n_speeds: usize) -> Value {
    let nn = n_members + 1;
    let x: Vec<f64> = (0..nn)
        .map(|i| SPAN * i as f64 / n_members as f64)
        .collect();
    let nodes: Vec<Value> = x
        .iter()
        .enumerate()
        .map(|(i, &xi)| json!({ "id": i, "x": xi, "y": 8.0 * (PI * xi / SPAN).sin(), "z": 0.0 }))
        .collect();
    let members: Vec<Value> = (0..n_members)
        .map(|k| {
            let xm = 0.5 * (x[k] + x[k + 1]);
            if !(0.15 * SPAN..=0.85 * SPAN).contains(&xm) {
                json!({ "i": k, "j": k + 1, "derivatives": "ends", "width": 33.0 })
            } else {
                json!({ "i": k, "j": k + 1 })
            }
        })
        .collect();
    let modes: Vec<Value> = mode_list(n_modes)
        .into_iter()
        .map(|(name, f, mg, dof, n)| {
            let shape: Vec<[f64; 6]> = x
                .iter()
                .map(|&xi| {
                    let s = (n as f64 * PI * xi / SPAN).sin();
                    let mut r = [0.0; 6];
                    match dof {
                        0 => r[1] = -s,
                        1 => r[2] = s,
                        _ => r[3] = s,
                    }
                    r
                })
                .collect();
            json!({
                "name": name, "frequency_hz": f, "damping_ratio": 0.005,
                "generalized_mass": mg, "shape": shape
            })
        })
        .collect();
    json!({
        "name": format!("benchmark: space frame, {n_modes} modes, {n_members} members, {n_speeds} speeds (illustrative)"),
        "air_density": 1.225,
        "deck_width": B,
        "derivative_convention": "simiu-scanlan",
        "derivatives": derivatives(),
        "structure": { "frame": {
            "derivatives": "main",
            "nodes": nodes,
            "members": members,
            "modes": modes
        }},
        "wind": wind(n_speeds)
    })
}

/// The headline cases (a)-(d), by file stem.
pub fn headline() -> Vec<(&'static str, Value)> {
    vec![
        ("a-luling-profile", luling_profile(400)),
        ("b-modal-18", modal(18, 100, 400)),
        ("c-modal-12", modal(12, 200, 1000)),
        ("d-frame-2000", frame(12, 2000, 400)),
    ]
}

/// `p-peer-18-quasi-steady`: a case of the shape of the FlutterBridge_FD
/// comparison (BENCHMARKS.md; an 18-mode, 101-station bridge with
/// quasi-steady derivatives, 5-200 m/s by 0.5: 391 speeds): [`modal`] with
/// two quasi-steady sets (the static coefficients of
/// examples/quasi-steady-box.json, the ends' 15 % larger) in place of the
/// tables. Written by `--write-cases` for timing the command-line program;
/// not a criterion case.
pub fn peer_quasi_steady() -> Value {
    let qs = |k: f64| {
        json!({ "quasi_steady": {
            "cl": 0.15 * k, "cd": 0.09 * k, "cm": 0.02 * k,
            "dcl_dalpha": 4.2 * k, "dcd_dalpha": 0.1 * k, "dcm_dalpha": 1.1 * k
        }})
    };
    let mut v = modal(18, 101, 391);
    v["name"] = json!(
        "benchmark: modal model, 18 modes, 101 stations, quasi-steady derivatives, \
         5-200 m/s by 0.5 (illustrative)"
    );
    v["derivatives"] = json!({ "main": qs(1.0), "ends": qs(1.15) });
    v["wind"] = json!({ "u_min": 5.0, "u_max": 200.0, "u_step": 0.5 });
    v
}

/// The scaling series: (file stem, label, case). One parameter varies at a
/// time around a 12-mode, 100-station (or member), 400-speed base.
pub fn scaling() -> Vec<(String, String, Value)> {
    let mut out = Vec::new();
    for m in [2, 3, 6, 12, 18, 24] {
        out.push((
            format!("s-modes-{m}"),
            format!("modal, {m} modes, 100 stations, 400 speeds"),
            modal(m, 100, 400),
        ));
    }
    for n in [10, 100, 1000, 10_000] {
        out.push((
            format!("s-stations-{n}"),
            format!("modal, 12 modes, {n} stations, 400 speeds"),
            modal(12, n, 400),
        ));
    }
    for n in [10, 100, 1000, 10_000] {
        out.push((
            format!("s-members-{n}"),
            format!("frame, 12 modes, {n} members, 400 speeds"),
            frame(12, n, 400),
        ));
    }
    for n in [100, 1000, 10_000] {
        out.push((
            format!("s-speeds-{n}"),
            format!("modal, 12 modes, 100 stations, {n} speeds"),
            modal(12, 100, n),
        ));
    }
    out
}
