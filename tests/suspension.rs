//! The `suspension_bridge` structure (src/structure/suspension): its finite
//! elements against closed-form results, mesh convergence, and the
//! equivalence with the modal case that `pkflutter --modes` prints.
//!
//! Tolerances: the closed forms are exact solutions of the same continuum
//! equations, so the only error is the mesh's (cubic Hermite elements:
//! eigenvalue error of order h⁴ for a beam, h⁶ for a string); 1e-4 with the
//! default 100 elements for the lowest four modes leaves a margin of about
//! 100 over what they achieve (printed with `--nocapture`).

mod common;
use common::*;
use pkflutter::structure::suspension::line::{Field, LineModel};
use pkflutter::structure::suspension::{family_modes, Bridge, Family};
use serde_json::{json, Value};
use std::f64::consts::PI;

const L: f64 = 446.0;

fn freqs(fields: Vec<Field>, count: usize, elements: usize) -> Vec<f64> {
    let model = LineModel {
        span: L,
        elements,
        fields,
        coupling: None,
    };
    family_modes(&model, count)
        .unwrap()
        .iter()
        .map(|(w2, _, _)| w2.sqrt() / (2.0 * PI))
        .collect()
}

/// Deck alone: a hinged beam, f_n = (n²π/2L²)√(EI/m).
#[test]
fn hinged_beam() {
    let (ei, m) = (1.4e11, 9000.0);
    let f = freqs(
        vec![Field {
            bending: ei,
            tension: 0.0,
            stretch: 0.0,
            mass: m,
        }],
        4,
        100,
    );
    for (i, got) in f.iter().enumerate() {
        let n = (i + 1) as f64;
        let want = n * n * PI / (2.0 * L * L) * (ei / m).sqrt();
        println!(
            "hinged beam f{}: {got} Hz vs {want} Hz, rel {:e}",
            i + 1,
            rel_err(*got, want)
        );
        assert!(
            rel_err(*got, want) < 1e-4,
            "mode {}: {got} vs {want}",
            i + 1
        );
    }
}

/// Taut string (EI → 0, stretching off): f_n = (n/2L)√(2H/m_total).
#[test]
fn taut_string() {
    let (two_h, m) = (1.2e8, 6166.0);
    let f = freqs(
        vec![Field {
            bending: 0.0,
            tension: two_h,
            stretch: 0.0,
            mass: m,
        }],
        4,
        100,
    );
    for (i, got) in f.iter().enumerate() {
        let want = (i + 1) as f64 / (2.0 * L) * (two_h / m).sqrt();
        println!(
            "taut string f{}: {got} Hz vs {want} Hz, rel {:e}",
            i + 1,
            rel_err(*got, want)
        );
        assert!(
            rel_err(*got, want) < 1e-4,
            "mode {}: {got} vs {want}",
            i + 1
        );
    }
}

fn cable_alone(area: f64) -> Bridge {
    Bridge {
        span: L,
        sag: 45.0,
        hanger_length_mid: 3.0,
        cable_spacing: 10.25,
        cable_area: area,
        cable_modulus: 1.8e11,
        cable_mass: 408.0,
        deck_mass: 5350.0,
        deck_inertia: 1.5e5,
        ei_vertical: 0.0,
        ei_lateral: 0.0,
        gj: 0.0,
        ei_warping: 0.0,
        modes: [4, 0, 0],
        damping_ratio: 0.005,
        elements: 100,
        set: 0,
        gravity: 9.81,
    }
}

/// Root θ in (π, 3π) of Irvine's tan(θ/2) = θ/2 − (4/λ²)(θ/2)³ (Irvine
/// & Caughey 1974; Irvine 1981), by bisection on the branch of tan between π and 3π.
fn irvine_theta(lambda2: f64) -> f64 {
    let g = |t: f64| (t / 2.0).tan() - (t / 2.0 - 4.0 / lambda2 * (t / 2.0).powi(3));
    let (mut a, mut b) = (PI + 1e-12, 3.0 * PI - 1e-12);
    for _ in 0..200 {
        let c = 0.5 * (a + b);
        if g(a) * g(c) <= 0.0 {
            b = c;
        } else {
            a = c;
        }
    }
    0.5 * (a + b)
}

/// One cable alone (its own weight only, no deck): the vertical family of
/// the element routines with the bridge's cable tension and stretching.
fn single_cable(b: &Bridge, count: usize) -> Vec<(f64, Vec<f64>)> {
    let h = b.cable_mass * b.gravity * L * L / (8.0 * b.sag);
    let c = 8.0 * b.sag / (L * L);
    let stretch = b.cable_area * b.cable_modulus / b.effective_cable_length() * c * c;
    let model = LineModel {
        span: L,
        elements: b.elements,
        fields: vec![Field {
            bending: 0.0,
            tension: h,
            stretch,
            mass: b.cable_mass,
        }],
        coupling: None,
    };
    family_modes(&model, count)
        .unwrap()
        .into_iter()
        .map(|(w2, s, _)| (w2.sqrt(), s))
        .collect()
}

fn symmetric(shape: &[f64]) -> bool {
    let n = shape.len();
    (0..n).all(|k| (shape[k] - shape[n - 1 - k]).abs() < 1e-6)
}

/// Irvine's frequency equation for the first symmetric in-plane mode of a
/// cable, and antisymmetric modes independent of the cable area.
#[test]
fn irvine_cable() {
    for area in [0.002, 0.038] {
        let b = cable_alone(area);
        let h = b.cable_mass * b.gravity * L * L / (8.0 * b.sag);
        let le = b.effective_cable_length();
        let lambda2 = (8.0 * b.sag / L).powi(2) * L * b.cable_area * b.cable_modulus / (h * le);
        let modes = single_cable(&b, 4);
        let (w, _) = modes.iter().find(|(_, s)| symmetric(s)).unwrap();
        let theta = w * L / (h / b.cable_mass).sqrt();
        let want = irvine_theta(lambda2);
        println!(
            "Irvine λ² = {lambda2:.1}: θ = {theta} vs {want}, rel {:e}",
            rel_err(theta, want)
        );
        assert!(
            rel_err(theta, want) < 1e-3,
            "λ² {lambda2}: θ {theta} vs {want}"
        );
    }
    let anti = |area: f64| -> Vec<f64> {
        single_cable(&cable_alone(area), 4)
            .into_iter()
            .filter(|(_, s)| !symmetric(s))
            .map(|(w, _)| w)
            .collect()
    };
    let (a, b) = (anti(0.002), anti(0.038));
    assert!(!a.is_empty() && a.len() == b.len());
    for (x, y) in a.iter().zip(&b) {
        assert!(rel_err(*x, *y) < 1e-10, "antisymmetric {x} vs {y}");
    }
}

fn bridge_case() -> Value {
    load("examples/suspension-bridge-parameters.json")
}

fn structure_of(v: &Value) -> &Value {
    &v["structure"]["suspension_bridge"]
}

/// The default mesh (100 elements) is within 0.1 % of the converged
/// frequencies (400 elements, the finest accepted) for every mode of the
/// example; the table is docs/case-format.md's mesh-convergence table.
#[test]
fn mesh_convergence() {
    let mut v = bridge_case();
    let mut by_mesh = Vec::new();
    for e in [25, 50, 100, 200, 400] {
        v["structure"]["suspension_bridge"]["elements"] = json!(e);
        let c = parse_case(&v);
        let modes = c.structure_modes.unwrap().modes;
        by_mesh.push((e, modes));
    }
    let fine = &by_mesh.last().unwrap().1;
    println!(
        "| mode | {} |",
        by_mesh
            .iter()
            .map(|(e, _)| format!("{e} el."))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    for (i, m) in fine.iter().enumerate() {
        let row: Vec<String> = by_mesh
            .iter()
            .map(|(_, ms)| {
                format!(
                    "{:.7} ({:.1e})",
                    ms[i].frequency_hz,
                    rel_err(ms[i].frequency_hz, m.frequency_hz)
                )
            })
            .collect();
        println!("| {} | {} |", m.name, row.join(" | "));
        let default = &by_mesh[2].1[i];
        let e = rel_err(default.frequency_hz, m.frequency_hz);
        assert!(
            e < 1e-3,
            "{}: 100 elements {} vs 400 {}",
            m.name,
            default.frequency_hz,
            m.frequency_hz
        );
    }
}

fn parse_case(v: &Value) -> pkflutter::case::Case {
    pkflutter::case::parse_case(v).unwrap_or_else(|e| panic!("{e}"))
}

/// The bridge case and the modal case printed by `--modes` give the same
/// flutter result (to 1e-12; in fact identical, since the shapes round-trip
/// exactly through JSON).
#[test]
fn modes_round_trip() {
    let v = bridge_case();
    let modal = pkflutter::api::bridge_modes(&v).unwrap();
    assert!(modal["structure"]["modal"].is_object());
    let a = run(&parse_case(&v));
    let b = run(&parse_case(&modal));
    let (ja, jb) = (a.to_json(), b.to_json());
    let (fa, fb) = (a.main.flutter.unwrap(), b.main.flutter.unwrap());
    assert!(rel_err(fa.velocity_m_s, fb.velocity_m_s) < 1e-12);
    assert!(rel_err(fa.frequency_hz, fb.frequency_hz) < 1e-12);
    assert_eq!(fa.mode, fb.mode);
    assert!(ja["structure_modes"].is_object());
    assert_eq!(ja["modes"], jb["modes"]);
}

#[test]
fn structure_modes_in_the_result() {
    let a = run(&parse_case(&bridge_case())).to_json();
    let sm = &a["structure_modes"];
    let case = bridge_case();
    let s = structure_of(&case);
    let n = s["elements"].as_u64().unwrap() as usize + 1;
    assert_eq!(sm["stations"].as_array().unwrap().len(), n);
    let names: Vec<&str> = sm["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(names[0], "V1");
    assert!(names.contains(&"T1") && names.contains(&"L1"));
    for m in sm["modes"].as_array().unwrap() {
        assert!(m["frequency_hz"].as_f64().unwrap() > 0.0);
        assert!(m["generalized_mass"].as_f64().unwrap() > 0.0);
        let key = match m["family"].as_str().unwrap() {
            "vertical" => "heave",
            "torsional" => "torsion",
            _ => "sway",
        };
        assert_eq!(m[key].as_array().unwrap().len(), n);
    }
}

/// Families in order of frequency and the dead-load tension.
#[test]
fn dead_load_and_family_order() {
    let c = parse_case(&bridge_case());
    let sm = c.structure_modes.unwrap();
    let case = bridge_case();
    let s = structure_of(&case);
    let (md, mc) = (
        s["deck"]["mass_per_length"].as_f64().unwrap(),
        s["cable"]["mass_per_length"].as_f64().unwrap(),
    );
    let (l, d) = (s["span"].as_f64().unwrap(), s["sag"].as_f64().unwrap());
    let want = (md + 2.0 * mc) * 9.81 * l * l / (16.0 * d);
    assert!(rel_err(sm.cable_tension, want) < 1e-14);
    for fam in Family::ALL {
        let f: Vec<f64> = sm
            .modes
            .iter()
            .filter(|m| m.family == fam)
            .map(|m| m.frequency_hz)
            .collect();
        assert!(
            f.windows(2).all(|w| w[0] <= w[1]),
            "{fam:?} not ascending: {f:?}"
        );
    }
}

/// Subspace iteration (the solver used above 64 DOFs) against the dense
/// reduction of the whole problem, on every family of the example: the same
/// lowest eigenvalues to 1e-8 (the dense Cholesky reduction loses a few
/// digits on the lateral family's wide spectrum; the subspace residual is
/// below 1e-11).
#[test]
fn subspace_matches_dense() {
    use pkflutter::structure::suspension::{eigen, subspace};
    let c = bridge_case();
    let s = structure_of(&c);
    let mut p = pkflutter::case::reader::Problems::default();
    let names = vec!["plate".to_string()];
    let set_names = pkflutter::case::parse::SetNames { names: &names };
    let b = pkflutter::case::parse_bridge::read(&mut p, s, "", &set_names).unwrap();
    let hanger = |x: f64| b.deck_mass * b.gravity / b.hanger_length(x);
    for fam in Family::ALL {
        let model = LineModel {
            span: b.span,
            elements: 100,
            fields: b.fields(fam),
            coupling: (fam == Family::Lateral).then_some(&hanger as &dyn Fn(f64) -> f64),
        };
        let mats = model.matrices();
        let sub = subspace::lowest(&mats, 6).unwrap();
        let (k, m) = mats.dense();
        let dense = eigen::lowest(k, m, 6).unwrap();
        for (a, d) in sub.iter().zip(&dense) {
            let e = rel_err(a.lambda, d.lambda);
            println!("{fam:?}: λ {} vs {}, rel {e:e}", a.lambda, d.lambda);
            assert!(e < 1e-8, "{fam:?}: {} vs {}", a.lambda, d.lambda);
        }
    }
}

/// `pkflutter --modes CASE.json` prints a modal case that analyses to the
/// same flutter point as the bridge case (1e-12).
#[test]
fn cli_modes_round_trip() {
    let exe = env!("CARGO_BIN_EXE_pkflutter");
    let path = root().join("examples/suspension-bridge-parameters.json");
    let out = std::process::Command::new(exe)
        .arg("--modes")
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let modal: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(modal["structure"]["modal"]["modes"].is_array());
    let a = run(&parse_case(&bridge_case())).main.flutter.unwrap();
    let b = run(&parse_case(&modal)).main.flutter.unwrap();
    assert!(rel_err(a.velocity_m_s, b.velocity_m_s) < 1e-12);
    assert!(rel_err(a.frequency_hz, b.frequency_hz) < 1e-12);
    let plain = root().join("examples/flat-plate-section.json");
    let out = std::process::Command::new(exe)
        .arg("--modes")
        .arg(&plain)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("invalid_input at /structure"));
}

/// A stage may be a suspension bridge too: `--modes` replaces it as well,
/// and the stage's flutter point is unchanged.
#[test]
fn stage_bridge_round_trip() {
    let mut v = bridge_case();
    let mut stage = v["structure"].clone();
    stage["suspension_bridge"]["deck"]["gj"] = json!(5e8);
    v["stages"] = json!([{ "name": "softer deck", "structure": stage }]);
    let modal = pkflutter::api::bridge_modes(&v).unwrap();
    assert!(modal["stages"][0]["structure"]["modal"].is_object());
    let a = run(&parse_case(&v)).stages.unwrap();
    let b = run(&parse_case(&modal)).stages.unwrap();
    let (fa, fb) = (
        a[0].result.flutter.as_ref().unwrap(),
        b[0].result.flutter.as_ref().unwrap(),
    );
    assert!(rel_err(fa.velocity_m_s, fb.velocity_m_s) < 1e-12);
}
