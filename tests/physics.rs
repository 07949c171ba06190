//! Physical consistency checks of the engine (issue: correctness, §3).

mod common;
use common::*;
use pkflutter::aero::member;
use pkflutter::criterion::selberg;
use pkflutter::structure::frame::member_axes;
use serde_json::json;

/// Scanlan's criterion and pK-F solve the same condition for one uncoupled
/// mode (docs/method.md §5), so they agree to solver tolerance (refinement to
/// 1e-9 relative in pK-F, 1e-10 in the criterion).
#[test]
fn scanlan_equals_pkf_on_single_uncoupled_mode() {
    let a = run(&case("tests/data/validation/single-torsion.json"));
    let f = a.main.flutter.unwrap();
    let s = a.main.scanlan[0].clone().unwrap();
    assert!(
        rel_err(s.velocity_m_s, f.velocity_m_s) < 1e-7,
        "{} vs {}",
        s.velocity_m_s,
        f.velocity_m_s
    );
    assert!(rel_err(s.frequency_hz, f.frequency_hz) < 1e-7);
    assert_eq!(f.kind, "damping-driven");
}

/// In the Luling-like profile the modes are pure and uncoupled (no coupling
/// derivatives), so pK-F and the criterion coincide at every angle; the
/// paper's Table 2 shows them within about 2 %.
#[test]
fn scanlan_matches_pkf_across_profile_of_uncoupled_modes() {
    let a = run(&case("examples/luling-like-profile.json"));
    let profile = a.profile.unwrap();
    assert_eq!(profile.len(), 6);
    for p in &profile {
        let f = p.flutter.as_ref().unwrap();
        let s = p.scanlan[2].as_ref().unwrap();
        assert_eq!(f.mode, "torsion");
        assert_eq!(f.kind, "damping-driven");
        assert!(
            rel_err(s.velocity_m_s, f.velocity_m_s) < 1e-6,
            "angle {}: {} vs {}",
            p.angle_deg,
            s.velocity_m_s,
            f.velocity_m_s
        );
    }
    // flutter speed falls as the angle of incidence rises (paper Fig. 12 trend)
    for w in profile.windows(2) {
        assert!(
            w[1].flutter.as_ref().unwrap().velocity_m_s
                < w[0].flutter.as_ref().unwrap().velocity_m_s
        );
    }
}

/// Convert a case's namini1992 tables to simiu-scanlan (×2) and back.
fn to_simiu(v: &serde_json::Value) -> serde_json::Value {
    let mut v = v.clone();
    v["derivative_convention"] = json!("simiu-scanlan");
    for (_, set) in v["derivatives"].as_object_mut().unwrap() {
        if let Some(t) = set.get_mut("table").and_then(|t| t.as_object_mut()) {
            for (k, col) in t.iter_mut() {
                if k != "reduced_velocity" {
                    *col = json!(col
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|x| 2.0 * x.as_f64().unwrap())
                        .collect::<Vec<_>>());
                }
            }
        }
    }
    v
}

#[test]
fn same_case_in_both_conventions_gives_same_flutter_speed() {
    for rel in [
        "examples/table3-box-luling.json",
        "tests/data/validation/single-torsion.json",
    ] {
        let v = load(rel);
        let a = run(&pkflutter::case::parse_case(&v).unwrap())
            .main
            .flutter
            .unwrap();
        let b = run(&pkflutter::case::parse_case(&to_simiu(&v)).unwrap())
            .main
            .flutter
            .unwrap();
        assert!(
            rel_err(a.velocity_m_s, b.velocity_m_s) < 1e-9,
            "{rel}: {} vs {}",
            a.velocity_m_s,
            b.velocity_m_s
        );
        assert!(rel_err(a.frequency_hz, b.frequency_hz) < 1e-9);
    }
}

/// Selberg's formula (docs/method.md §7) within 3 % on flat-plate sections.
#[test]
fn selberg_within_three_percent_on_flat_plates() {
    for rel in [
        "examples/flat-plate-section.json",
        "tests/data/validation/flat-plate-b.json",
    ] {
        let c = case(rel);
        let pkflutter::case::Structure::Section(s) = &c.structure else {
            panic!()
        };
        let fh = s.modes[0].0.frequency_hz;
        let fa = s.modes[1].0.frequency_hz;
        let sel =
            selberg::flutter_speed(c.deck_width, c.air_density, s.mass, s.inertia, fh, fa).unwrap();
        let u = run(&c).main.flutter.unwrap().velocity_m_s;
        println!("{rel}: pK-F {u:.3} m/s, Selberg {sel:.3} m/s");
        assert!(rel_err(u, sel) < 0.03, "{rel}: pK-F {u} vs Selberg {sel}");
    }
}

/// Table 3 box: stiffness-driven; the torsional frequency falls towards the
/// bending one (the paper: "the response frequencies coalesce").
#[test]
fn table3_is_stiffness_driven_with_frequencies_converging() {
    let a = run(&case("examples/table3-box-luling.json"));
    let f = a.main.flutter.unwrap();
    assert_eq!(f.kind, "stiffness-driven");
    assert_eq!(f.mode, "torsion");
    let bend = &a.main.modes[0].curve;
    let tors = &a.main.modes[1].curve;
    let gap0 = tors.frequency_hz[0] - bend.frequency_hz[0];
    let k = tors
        .velocity_m_s
        .iter()
        .position(|u| *u >= f.velocity_m_s)
        .unwrap();
    let j = bend
        .velocity_m_s
        .iter()
        .position(|u| *u >= f.velocity_m_s)
        .unwrap();
    let gap = tors.frequency_hz[k] - bend.frequency_hz[j];
    println!("frequency gap: {gap0:.4} Hz at u_min, {gap:.4} Hz at flutter");
    assert!(gap < 0.7 * gap0, "gap {gap} vs {gap0}");
    // the torsion mode alone stays damped: A2* < 0 throughout Table 3
    assert!(a.main.scanlan[1].is_none());
}

fn straight_deck(
    stations: &[f64],
    shapes: &[[Vec<f64>; 3]],
) -> (serde_json::Value, serde_json::Value) {
    let set = json!({"deck": {"theodorsen": {}}, "edge": {"quasi_steady": {"cl": 0.1, "cd": 0.08, "cm": 0.01, "dcl_dalpha": 3.5, "dcd_dalpha": 0.2, "dcm_dalpha": 0.9, "rotation_lag": 0.25}}});
    let modes_modal: Vec<_> = shapes.iter().enumerate().map(|(i, s)| json!({"name": format!("m{i}"), "frequency_hz": 0.2 + 0.1 * i as f64, "damping_ratio": 0.01, "generalized_mass": 1e6, "heave": s[0], "sway": s[1], "torsion": s[2]})).collect();
    let modal = json!({
        "deck_width": 20.0, "derivatives": set,
        "structure": {"modal": {"stations": stations, "segments": [{"from": stations[0], "to": 100.0, "derivatives": "edge"}, {"from": 100.0, "to": stations[stations.len() - 1], "derivatives": "deck"}], "modes": modes_modal}},
        "wind": {"u_min": 1, "u_max": 50, "u_step": 1}
    });
    let nodes: Vec<_> = stations
        .iter()
        .enumerate()
        .map(|(k, x)| json!({"id": k + 1, "x": x, "y": 0.0, "z": 0.0}))
        .collect();
    let members: Vec<_> = (0..stations.len() - 1).map(|k| {
        let mid = 0.5 * (stations[k] + stations[k + 1]);
        json!({"i": k + 1, "j": k + 2, "derivatives": if mid <= 100.0 { "edge" } else { "deck" }})
    }).collect();
    let modes_frame: Vec<_> = shapes.iter().enumerate().map(|(i, s)| {
        // global DOFs: uy up = −h, uz = p, rx = α; rotations about y, z are ignored by the aerodynamics
        let rows: Vec<_> = (0..stations.len()).map(|k| json!([0.3, -s[0][k], s[1][k], s[2][k], 0.1, -0.2])).collect();
        json!({"name": format!("m{i}"), "frequency_hz": 0.2 + 0.1 * i as f64, "damping_ratio": 0.01, "generalized_mass": 1e6, "shape": rows})
    }).collect();
    let frame = json!({
        "deck_width": 20.0, "derivatives": set,
        "structure": {"frame": {"nodes": nodes, "members": members, "modes": modes_frame}},
        "wind": {"u_min": 1, "u_max": 50, "u_step": 1}
    });
    (modal, frame)
}

fn sample_shapes(stations: &[f64]) -> Vec<[Vec<f64>; 3]> {
    let l = stations[stations.len() - 1];
    let s = |n: f64, a: f64| {
        stations
            .iter()
            .map(|x| a * (n * std::f64::consts::PI * x / l).sin())
            .collect::<Vec<_>>()
    };
    vec![
        [s(1.0, 1.0), s(1.0, 0.2), s(2.0, 0.01)],
        [s(2.0, 0.5), s(1.0, 1.0), s(1.0, 0.02)],
        [s(3.0, 0.1), s(2.0, 0.3), s(1.0, 0.05)],
    ]
}

/// The same deck as a straight frame along x and as modal stations gives the
/// same generalized aerodynamic matrices (lumping half of each member load at
/// its ends = trapezoid rule).
#[test]
fn straight_frame_equals_modal_stations() {
    let stations: Vec<f64> = (0..=30)
        .map(|k| 10.0 * k as f64 + if k % 2 == 1 { 1.5 } else { 0.0 })
        .collect();
    let (modal, frame) = straight_deck(&stations, &sample_shapes(&stations));
    let sm = system(&pkflutter::case::parse_case(&modal).unwrap());
    let sf = system(&pkflutter::case::parse_case(&frame).unwrap());
    for k in [0.05, 0.3, 1.0, 4.0] {
        let (a, b) = (sm.aero(k), sf.aero(k));
        let scale = a.qs.iter().chain(&a.qd).fold(0.0f64, |m, x| m.max(x.abs()));
        for (x, y) in a.qs.iter().chain(&a.qd).zip(b.qs.iter().chain(&b.qd)) {
            assert!((x - y).abs() <= 1e-12 * scale, "K = {k}: {x} vs {y}");
        }
    }
}

/// The shape-integral shortcut equals the explicit member matrices of
/// eqs. 5-6 rotated to global axes and projected, Φᵀ(TᵀAT)Φ, for members in
/// arbitrary horizontal and inclined directions.
#[test]
fn integrals_equal_explicit_rotated_member_matrices() {
    let nodes: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [30.0, 1.0, 4.0],
        [55.0, 3.0, -6.0],
        [70.0, 2.0, 20.0],
    ];
    let shapes: Vec<Vec<[f64; 6]>> = (0..3)
        .map(|m| {
            (0..4)
                .map(|n| {
                    let t = (m * 4 + n) as f64;
                    [
                        0.1 * t.sin(),
                        (0.7 * t).cos(),
                        0.3 * (1.3 * t).sin(),
                        0.01 * (0.5 * t).cos(),
                        0.02 * t.sin(),
                        -0.01 * t.cos(),
                    ]
                })
                .collect()
        })
        .collect();
    let v = json!({
        "deck_width": 25.0,
        "derivatives": {"plate": {"theodorsen": {}}},
        "structure": {"frame": {
            "nodes": nodes.iter().enumerate().map(|(i, n)| json!({"id": i, "x": n[0], "y": n[1], "z": n[2]})).collect::<Vec<_>>(),
            "members": [{"i": 0, "j": 1}, {"i": 1, "j": 2}, {"i": 2, "j": 3, "width": 18.0}],
            "derivatives": "plate",
            "modes": shapes.iter().enumerate().map(|(i, s)| json!({"name": format!("m{i}"), "frequency_hz": 0.3 + 0.1 * i as f64, "damping_ratio": 0.0, "generalized_mass": 1.0, "shape": s})).collect::<Vec<_>>()
        }},
        "wind": {"u_min": 1, "u_max": 2, "u_step": 1}
    });
    let sys = system(&pkflutter::case::parse_case(&v).unwrap());
    let m = 3;
    for k in [0.2, 1.5] {
        let fast = sys.aero(k);
        let mut qs = vec![0.0; m * m];
        let mut qd = vec![0.0; m * m];
        for (ends, width) in [((0, 1), 25.0), ((1, 2), 25.0), ((2, 3), 18.0)] {
            let (a, b) = (nodes[ends.0], nodes[ends.1]);
            let len =
                ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            let kk = k * width / 25.0;
            let vals = pkflutter::derivatives::Source::Theodorsen.eval(kk).values;
            let (a_s, a_d) = member::matrices(&vals, kk, width, len);
            let t = member_axes(a, b);
            // local 12-vector of each mode: T applied to each 3-block
            let local = |mode: usize| -> [f64; 12] {
                let mut out = [0.0; 12];
                for (e, node) in [ends.0, ends.1].into_iter().enumerate() {
                    let g = shapes[mode][node];
                    for blk in 0..2 {
                        for r in 0..3 {
                            out[6 * e + 3 * blk + r] =
                                (0..3).map(|c| t[r][c] * g[3 * blk + c]).sum();
                        }
                    }
                }
                out
            };
            for i in 0..m {
                for j in 0..m {
                    let (li, lj) = (local(i), local(j));
                    for r in 0..12 {
                        for c in 0..12 {
                            qs[i * m + j] += li[r] * a_s[r][c] * lj[c];
                            qd[i * m + j] += li[r] * a_d[r][c] * lj[c];
                        }
                    }
                }
            }
        }
        let scale = qs.iter().chain(&qd).fold(0.0f64, |s, x| s.max(x.abs()));
        for (x, y) in fast.qs.iter().chain(&fast.qd).zip(qs.iter().chain(&qd)) {
            assert!((x - y).abs() <= 1e-12 * scale, "K = {k}: {x} vs {y}");
        }
    }
}

/// The order of a member's end nodes does not matter: the wind decides which
/// edge is upwind (z' is taken downwind).
#[test]
fn reversed_members_give_the_same_matrices() {
    let stations: Vec<f64> = (0..=12).map(|k| 25.0 * k as f64).collect();
    let (_, frame) = straight_deck(&stations, &sample_shapes(&stations));
    let mut reversed = frame.clone();
    for m in reversed["structure"]["frame"]["members"]
        .as_array_mut()
        .unwrap()
    {
        let (i, j) = (m["i"].clone(), m["j"].clone());
        m["i"] = j;
        m["j"] = i;
    }
    let a = system(&pkflutter::case::parse_case(&frame).unwrap()).aero(0.7);
    let b = system(&pkflutter::case::parse_case(&reversed).unwrap()).aero(0.7);
    let scale = a.qs.iter().chain(&a.qd).fold(0.0f64, |m, x| m.max(x.abs()));
    for (x, y) in a.qs.iter().chain(&a.qd).zip(b.qs.iter().chain(&b.qd)) {
        assert!((x - y).abs() <= 1e-12 * scale, "{x} vs {y}");
    }
}
