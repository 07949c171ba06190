//! The flutter mechanism (docs/results.md, "Why it flutters: the flutter
//! mode"): participation, energy per derivative term, dof shares and deck
//! motion at the flutter point.

mod common;

use common::*;
use num_complex::Complex64;
use pkflutter::mechanism::Mechanism;
use pkflutter::result::{Analysis, Flutter};
use pkflutter::solver::{oracle, qep};
use serde_json::{json, Value};

const CASES: [&str; 9] = [
    "examples/flat-plate-section.json",
    "examples/frame-deck-stages.json",
    "examples/luling-like-profile.json",
    "examples/quasi-steady-box.json",
    "examples/table3-box-luling.json",
    "tests/data/validation/flat-plate-b.json",
    "tests/data/validation/modal-coupled.json",
    "tests/data/validation/single-torsion.json",
    "tests/data/validation/three-mode-sway-drag.json",
];

/// Every flutter point of a result: main, each profile angle, each stage.
fn flutter_points(a: &Analysis) -> Vec<&Flutter> {
    let mut out: Vec<&Flutter> = a.main.flutter.iter().collect();
    out.extend(
        a.profile
            .iter()
            .flatten()
            .filter_map(|p| p.flutter.as_ref()),
    );
    out.extend(
        a.stages
            .iter()
            .flatten()
            .filter_map(|s| s.result.flutter.as_ref()),
    );
    out
}

fn sum_work(m: &Mechanism) -> f64 {
    m.energy.terms.iter().map(|t| t.work).sum()
}

#[test]
fn energy_balance_on_every_example_and_validation_case_both_solvers() {
    let mut checked = 0;
    for rel in CASES {
        for method in ["pkf", "eigen"] {
            let a = run(&case_with_method(&load(rel), method));
            let points = flutter_points(&a);
            assert!(!points.is_empty(), "{rel} {method}: no flutter");
            for f in points {
                let m = &f.mechanism;
                let ws = m.energy.structural_damping;
                let sum = sum_work(m);
                let scale = m
                    .energy
                    .terms
                    .iter()
                    .map(|t| t.work.abs())
                    .fold(0.0, f64::max);
                if ws > 0.0 {
                    assert!(
                        (sum - ws).abs() <= 1e-8 * ws,
                        "{rel} {method}: Σ W_d = {sum}, W_s = {ws}"
                    );
                    for t in &m.energy.terms {
                        let share = t.share.expect("a share with damping");
                        assert!((share - t.work / ws).abs() <= 1e-15 * share.abs().max(1.0));
                    }
                } else {
                    // undamped structure: the terms cancel
                    assert!(sum.abs() <= 1e-8 * scale, "{rel} {method}: Σ W_d = {sum}");
                    assert!(m.energy.terms.iter().all(|t| t.share.is_none()));
                }
                // sorted by |work|, no zero terms
                let w: Vec<f64> = m.energy.terms.iter().map(|t| t.work.abs()).collect();
                assert!(w.windows(2).all(|p| p[0] >= p[1]), "{rel}: not sorted");
                assert!(w.iter().all(|x| *x > 0.0));
                // the eigenvector's largest component is 1 with phase 0
                let big = m
                    .participation
                    .iter()
                    .map(|p| p.amplitude)
                    .fold(0.0, f64::max);
                assert_eq!(big, 1.0);
                let top = m.participation.iter().find(|p| p.amplitude == 1.0).unwrap();
                assert_eq!(top.phase_deg, 0.0);
                let s = &m.dof_share;
                assert!((s.heave + s.sway + s.torsion - 1.0).abs() < 1e-12, "{rel}");
                let n = m.deck_motion.x.len();
                assert!(n >= 1);
                for arr in [
                    &m.deck_motion.heave.amplitude,
                    &m.deck_motion.heave.phase_deg,
                    &m.deck_motion.sway.amplitude,
                    &m.deck_motion.sway.phase_deg,
                    &m.deck_motion.torsion.amplitude,
                    &m.deck_motion.torsion.phase_deg,
                    &m.deck_motion.torsion.edge_amplitude_m,
                ] {
                    assert_eq!(arr.len(), n);
                }
                checked += 1;
            }
        }
    }
    assert!(checked >= 2 * CASES.len());
}

#[test]
fn single_uncoupled_torsion_mode_only_a2_works() {
    let a = run(&case("tests/data/validation/single-torsion.json"));
    let m = &a.main.flutter.as_ref().unwrap().mechanism;
    assert_eq!(m.energy.terms.len(), 1, "{:?}", m.energy.terms);
    let t = &m.energy.terms[0];
    assert_eq!((t.set.as_str(), t.derivative), ("deck", "A2"));
    assert!((t.work - m.energy.structural_damping).abs() <= 1e-10 * t.work);
    assert_eq!(m.participation.len(), 1);
    assert_eq!(m.dof_share.torsion, 1.0);

    // the same torsion mode beside a heave mode, no coupling derivatives
    let mut v = load("tests/data/validation/single-torsion.json");
    v["derivatives"]["deck"]["table"]["A1"] = json!([0, 0, 0, 0, 0, 0]);
    v["derivatives"]["deck"]["table"]["H1"] = json!([-0.5, -1.0, -1.5, -2.0, -2.5, -3.0]);
    v["structure"]["section"]["modes"] = json!([
        {"name": "heave", "dof": "heave", "frequency_hz": 0.6, "damping_ratio": 0.005},
        {"name": "torsion", "dof": "torsion", "frequency_hz": 1.224, "damping_ratio": 0.005}
    ]);
    let a = run(&pkflutter::case::parse_case(&v).unwrap());
    let f = a.main.flutter.as_ref().unwrap();
    assert_eq!(f.mode, "torsion");
    let m = &f.mechanism;
    let names: Vec<_> = m.energy.terms.iter().map(|t| t.derivative).collect();
    assert_eq!(names, ["A2"]);
    assert!(
        (m.energy.terms[0].work - m.energy.structural_damping).abs()
            <= 1e-10 * m.energy.structural_damping
    );
    assert_eq!(m.participation[0].amplitude, 0.0, "heave takes no part");
    assert_eq!(m.participation[1].amplitude, 1.0);
    assert_eq!(
        (m.dof_share.heave, m.dof_share.torsion),
        (0.0, 1.0),
        "{:?}",
        m.dof_share
    );
}

/// An eigenvector computed independently: the oracle's flutter point
/// (λ = 1/U quadratic eigenproblem swept in K, docs/method.md §7) and the
/// null vector of its quadratic matrix.
fn oracle_vector(rel: &str) -> (oracle::OraclePoint, Vec<Complex64>) {
    let c = case(rel);
    let sys = system(&c);
    let pt = oracle::lowest(&sys, c.wind.u_min, c.wind.u_max).unwrap();
    let (m, k) = (sys.m(), pt.k);
    let aero = sys.aero(k);
    let kb = k / sys.b;
    let z = Complex64::new(0.0, 0.0);
    let (mut a2, mut a1, mut a0) = (vec![z; m * m], vec![z; m * m], vec![z; m * m]);
    for i in 0..m {
        let md = &sys.modes[i];
        a2[i * m + i] = Complex64::new(md.kg(), 0.0);
        a1[i * m + i] = Complex64::new(0.0, kb * md.dg());
        for j in 0..m {
            let e = i * m + j;
            a0[e] = Complex64::new(
                -0.5 * sys.rho * aero.qs[e],
                -0.5 * sys.rho * kb * aero.qd[e],
            );
        }
        a0[i * m + i] -= kb * kb * md.generalized_mass;
    }
    let lambda = Complex64::new(1.0 / pt.velocity, 0.0);
    (
        pt,
        qep::quadratic_eigenvector(&a2, &a1, &a0, m, lambda).unwrap(),
    )
}

fn participation_vector(m: &Mechanism) -> Vec<Complex64> {
    m.participation
        .iter()
        .map(|p| Complex64::from_polar(p.amplitude, p.phase_deg.to_radians()))
        .collect()
}

#[test]
fn theodorsen_flat_plate_matches_an_independent_eigenvector_and_closed_form_works() {
    for rel in [
        "examples/flat-plate-section.json",
        "tests/data/validation/flat-plate-b.json",
    ] {
        let (pt, x) = oracle_vector(rel);
        let c = case(rel);
        for method in ["pkf", "eigen"] {
            let a = run(&case_with_method(&load(rel), method));
            let f = a.main.flutter.as_ref().unwrap();
            let m = &f.mechanism;
            let v = participation_vector(m);
            // heave is mode 0, torsion mode 1
            let (ours, theirs) = (v[1] / v[0], x[1] / x[0]);
            assert!(
                ((ours.norm() - theirs.norm()) / theirs.norm()).abs() <= 1e-6,
                "{rel} {method}: |α/h| {} vs {}",
                ours.norm(),
                theirs.norm()
            );
            // the phase difference in rad, to 1e-6
            let dphase = (ours / theirs).arg();
            println!(
                "{rel} {method}: |α/h| rel. error {:.1e}, phase error {dphase:.1e} rad",
                ((ours.norm() - theirs.norm()) / theirs.norm()).abs()
            );
            assert!(
                dphase.abs() <= 1e-6,
                "{rel} {method}: phase off by {dphase} rad"
            );

            // the works in closed form (section, unit shapes, simiu-scanlan):
            // W = π ½ρU² Im(q̂ᴴ f̂) with f̂ of docs/method.md §1
            let (u, k, b, rho) = (pt.velocity, pt.k, c.deck_width, c.air_density);
            let d = pkflutter::derivatives::theodorsen::derivatives(k);
            let q = std::f64::consts::PI * 0.5 * rho * u * u * k * k;
            // scale x like v: heave component 1
            let (h, al) = (Complex64::new(1.0, 0.0), x[1] / x[0]);
            let expected = [
                ("H1", q * d.get("H1") * h.norm_sqr()),
                ("A2", q * b * b * d.get("A2") * al.norm_sqr()),
                ("H3", q * b * d.get("H3") * (h.conj() * al).im),
                ("A4", q * b * d.get("A4") * (al.conj() * h).im),
                ("H2", q * b * d.get("H2") * (h.conj() * al).re),
                ("A1", q * b * d.get("A1") * (al.conj() * h).re),
            ];
            let scale = m
                .energy
                .terms
                .iter()
                .map(|t| t.work.abs())
                .fold(0.0, f64::max);
            let total: f64 = expected.iter().map(|e| e.1).sum();
            for (name, w) in expected {
                let got = m
                    .energy
                    .terms
                    .iter()
                    .find(|t| t.derivative == name)
                    .map_or(0.0, |t| t.work);
                assert!(
                    (got - w).abs() <= 1e-6 * scale,
                    "{rel} {method} {name}: {got} vs closed form {w}"
                );
            }
            let ws = m.energy.structural_damping;
            assert!(
                (total - ws).abs() <= 1e-6 * scale,
                "{rel}: closed form Σ {total} vs W_s {ws}"
            );
            // the classical coupled flutter: H1 and A2 absorb, the coupling feeds
            let work = |n: &str| {
                m.energy
                    .terms
                    .iter()
                    .find(|t| t.derivative == n)
                    .unwrap()
                    .work
            };
            assert!(work("H1") < 0.0 && work("A2") < 0.0);
            assert!(work("H3") + work("A1") > ws);
        }
    }
}

fn reversed_members(v: &Value) -> Value {
    let mut r = v.clone();
    let flip = |s: &mut Value| {
        let members = s["frame"]["members"].as_array_mut().unwrap();
        members.reverse();
        for mem in members {
            let (i, j) = (mem["i"].clone(), mem["j"].clone());
            mem["i"] = j;
            mem["j"] = i;
        }
    };
    flip(&mut r["structure"]);
    if let Some(stages) = r["stages"].as_array_mut() {
        for st in stages {
            flip(&mut st["structure"]);
        }
    }
    r
}

fn assert_same_mechanism(a: &Mechanism, b: &Mechanism, tol: f64, what: &str) {
    let (va, vb) = (participation_vector(a), participation_vector(b));
    for (x, y) in va.iter().zip(&vb) {
        assert!((x - y).norm() <= tol, "{what}: participation {x} vs {y}");
    }
    let scale = a.energy.structural_damping.max(1e-300);
    assert_eq!(a.energy.terms.len(), b.energy.terms.len(), "{what}");
    for (s, t) in a.energy.terms.iter().zip(&b.energy.terms) {
        assert_eq!((&s.set, s.derivative), (&t.set, t.derivative), "{what}");
        assert!(
            (s.work - t.work).abs() <= tol * scale,
            "{what}: {} {} vs {}",
            s.derivative,
            s.work,
            t.work
        );
    }
    let (da, db) = (&a.deck_motion, &b.deck_motion);
    assert_eq!(da.x, db.x, "{what}");
    for (x, y) in [
        (&da.heave.amplitude, &db.heave.amplitude),
        (&da.sway.amplitude, &db.sway.amplitude),
        (&da.torsion.amplitude, &db.torsion.amplitude),
    ] {
        for (p, q) in x.iter().zip(y) {
            assert!(
                (p - q).abs() <= tol * (1.0 + p.abs()),
                "{what}: deck motion {p} vs {q}"
            );
        }
    }
    let (sa, sb) = (&a.dof_share, &b.dof_share);
    for (p, q) in [
        (sa.heave, sb.heave),
        (sa.sway, sb.sway),
        (sa.torsion, sb.torsion),
    ] {
        assert!((p - q).abs() <= tol, "{what}: dof share {p} vs {q}");
    }
}

#[test]
fn reversing_the_member_order_of_a_frame_changes_nothing() {
    let rel = "examples/frame-deck-stages.json";
    let v = load(rel);
    for method in ["pkf", "eigen"] {
        let mut w = v.clone();
        w["method"] = json!(method);
        let a = run(&pkflutter::case::parse_case(&w).unwrap());
        let b = run(&pkflutter::case::parse_case(&reversed_members(&w)).unwrap());
        let (pa, pb) = (flutter_points(&a), flutter_points(&b));
        assert_eq!(pa.len(), pb.len());
        for (x, y) in pa.iter().zip(&pb) {
            assert_same_mechanism(&x.mechanism, &y.mechanism, 1e-9, method);
        }
    }
}

#[test]
fn modal_deck_motion_is_the_shapes_times_the_participations() {
    let rel = "tests/data/validation/modal-coupled.json";
    let c = case(rel);
    let a = run(&c);
    let m = &a.main.flutter.as_ref().unwrap().mechanism;
    let pkflutter::case::Structure::Modal(md) = &c.structure else {
        panic!("modal case expected")
    };
    assert_eq!(m.deck_motion.x, md.stations);
    let v = participation_vector(m);
    for (s, &x) in md.stations.iter().enumerate() {
        let _ = x;
        let h: Complex64 = md
            .modes
            .iter()
            .zip(&v)
            .map(|(mm, z)| z * mm.shape[s][0])
            .sum();
        let al: Complex64 = md
            .modes
            .iter()
            .zip(&v)
            .map(|(mm, z)| z * mm.shape[s][2])
            .sum();
        assert!((m.deck_motion.heave.amplitude[s] - h.norm()).abs() <= 1e-9);
        assert!((m.deck_motion.torsion.amplitude[s] - al.norm()).abs() <= 1e-9);
        let e = m.deck_motion.torsion.edge_amplitude_m[s];
        assert!((e - al.norm() * 0.5 * c.deck_width).abs() <= 1e-9 * (1.0 + e));
    }
}

#[test]
fn result_document_carries_the_pinned_fields() {
    let v = pkflutter::api::analyze(
        &load("examples/flat-plate-section.json"),
        &Default::default(),
    )
    .unwrap();
    let f = &v["flutter"];
    assert_eq!(f["participation"][0]["mode"], "heave");
    assert!(f["participation"][0]["amplitude"].is_number());
    assert!(f["participation"][0]["phase_deg"].is_number());
    assert!(f["energy"]["structural_damping"].is_number());
    let t = &f["energy"]["terms"][0];
    for key in ["set", "derivative", "work", "share"] {
        assert!(t.get(key).is_some(), "energy.terms[0].{key}");
    }
    for key in ["heave", "sway", "torsion"] {
        assert!(f["dof_share"][key].is_number());
        assert!(f["deck_motion"][key]["amplitude"].is_array());
        assert!(f["deck_motion"][key]["phase_deg"].is_array());
    }
    assert_eq!(f["deck_motion"]["x"], json!([0.0]));
}

#[test]
fn mechanism_csv_holds_every_value_of_every_flutter_point() {
    let v = pkflutter::api::analyze(
        &load("examples/frame-deck-stages.json"),
        &Default::default(),
    )
    .unwrap();
    let csv = pkflutter::export::mechanism_csv(&v).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "structure,angle_deg,quantity,set,name,x_m,value,phase_deg,share"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.iter().all(|r| r.len() == 9));
    let mut points = vec![("main".to_string(), &v["flutter"])];
    for st in v["stages"].as_array().unwrap() {
        if !st["flutter"].is_null() {
            points.push((st["name"].as_str().unwrap().to_string(), &st["flutter"]));
        }
    }
    let mut expected = 0;
    for (name, fl) in &points {
        let mine: Vec<&Vec<&str>> = rows.iter().filter(|r| r[0] == name).collect();
        let n = fl["deck_motion"]["x"].as_array().unwrap().len();
        let parts = fl["participation"].as_array().unwrap();
        let terms = fl["energy"]["terms"].as_array().unwrap();
        assert_eq!(
            mine.len(),
            parts.len() + 1 + terms.len() + 3 + 4 * n,
            "{name}"
        );
        expected += mine.len();
        // values read back exactly
        let works: Vec<f64> = mine
            .iter()
            .filter(|r| r[2] == "work")
            .map(|r| r[6].parse().unwrap())
            .collect();
        let json_works: Vec<f64> = terms.iter().map(|t| t["work"].as_f64().unwrap()).collect();
        assert_eq!(works, json_works);
        let twist: Vec<f64> = mine
            .iter()
            .filter(|r| r[2] == "torsion")
            .map(|r| r[6].parse().unwrap())
            .collect();
        let json_twist: Vec<f64> = fl["deck_motion"]["torsion"]["amplitude"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(twist, json_twist);
    }
    assert_eq!(expected, rows.len());
    // no exponent notation, like the other CSVs
    assert!(!csv.contains("e-") && !csv.contains("e+"));
}
