//! Numerical edge cases, each with its expected behaviour: no flutter in the
//! range, unstable at the lowest speed, static divergence, equal natural
//! frequencies, zero damping, crossing frequencies, a point that does not
//! converge, and reduced velocities far outside the derivative table.

mod common;
use common::*;
use num_complex::Complex64;
use pkflutter::aero::FlutterSystem;
use pkflutter::case::parse_case;
use pkflutter::result::{Analysis, Warning};
use pkflutter::solver::flutter::{self, Onset};
use pkflutter::solver::oracle;
use pkflutter::solver::pkf::PkfSolver;
use pkflutter::solver::sweep::{self, Failure};
use pkflutter::solver::{PointFailure, PointSolver};
use serde_json::{json, Value};

fn analyse(v: &Value) -> Analysis {
    let c = parse_case(v).unwrap_or_else(|e| panic!("{e}"));
    let a = pkflutter::analyze(&c, &Default::default())
        .map(|r| r.analysis)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_finite(&a);
    a
}

fn warnings<'a>(a: &'a Analysis, code: &str) -> Vec<&'a Warning> {
    a.warnings.iter().filter(|w| w.code == code).collect()
}

fn codes(a: &Analysis) -> Vec<&'static str> {
    a.warnings.iter().map(|w| w.code).collect()
}

/// Every number of the result is finite, checked on the typed result
/// (`to_json` would have written a non-finite one as null).
fn assert_finite(a: &Analysis) {
    if let Err(e) = pkflutter::finite_value::to_finite_value(a) {
        panic!("{e}");
    }
}

fn flat_plate() -> Value {
    load("examples/flat-plate-section.json")
}

fn both_methods(v: &Value) -> [(&'static str, Value); 2] {
    let mut a = v.clone();
    a["method"] = json!("pkf");
    let mut b = v.clone();
    b["method"] = json!("eigen");
    [("pkf", a), ("eigen", b)]
}

// ---- the result's last line of defence: non-finite numbers ----------------

/// A non-finite number anywhere in a result is an error at its JSON pointer,
/// even where `serde_json::to_value` (and so any walk over `to_json`) sees
/// only a `null`. The analysis checks every result this way
/// (`analysis::analyze_checked` calls `finite_document(result, "")`).
#[test]
fn a_non_finite_number_in_a_result_is_reported_at_its_pointer() {
    use pkflutter::finite_value::finite_document;
    let a = analyse(&flat_plate());
    assert!(finite_document(&a, "").is_ok());
    type Poison = fn(&mut Analysis, f64);
    let places: [(&str, Poison); 4] = [
        ("/modes/1/curve/delta/5", |a, x| {
            a.main.modes[1].curve.delta[5] = x
        }),
        ("/flutter/frequency_hz", |a, x| {
            a.main.flutter.as_mut().unwrap().frequency_hz = x
        }),
        ("/flutter/participation/0/phase_deg", |a, x| {
            a.main.flutter.as_mut().unwrap().mechanism.participation[0].phase_deg = x
        }),
        ("/wind_m_s/2", |a, x| a.wind_m_s[2] = x),
    ];
    for (pointer, poison) in places {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut b = a.clone();
            poison(&mut b, x);
            assert_eq!(
                b.to_json().pointer(pointer),
                Some(&Value::Null),
                "{pointer}"
            );
            let e = finite_document(&b, "").unwrap_err();
            assert_eq!(e.problems.len(), 1);
            assert_eq!(e.problems[0].path, pointer);
            assert_eq!(e.problems[0].code.as_str(), "no_convergence");
        }
    }
}

// ---- no flutter / unstable at the start ----------------------------------

#[test]
fn no_flutter_in_range_says_up_to_which_speed_it_is_stable() {
    let mut v = flat_plate();
    v["wind"] = json!({"u_min": 1, "u_max": 30, "u_step": 0.5});
    for (method, v) in both_methods(&v) {
        let a = analyse(&v);
        assert!(a.main.flutter.is_none(), "{method}");
        let w = warnings(&a, "no_flutter_in_range");
        assert_eq!(w.len(), 1, "{method}: {:?}", a.warnings);
        assert_eq!(w[0].velocity_m_s, Some(30.0));
        assert_eq!(w[0].path.as_deref(), Some("/wind/u_max"));
        assert!(
            w[0].message.contains("30.000 m/s") && w[0].message.contains("108.00 km/h"),
            "{}",
            w[0].message
        );
        // every point converged and stays stable
        for m in &a.main.modes {
            assert_eq!(m.curve.velocity_m_s.len(), 59, "{method} {}", m.name);
            assert!(m.curve.delta.iter().all(|d| *d < 0.0));
        }
    }
}

#[test]
fn no_flutter_in_range_in_km_h() {
    let mut v = flat_plate();
    v["wind"] = json!({"u_min": 10, "u_max": 200, "u_step": 10, "unit": "km/h"});
    let a = analyse(&v);
    let w = warnings(&a, "no_flutter_in_range");
    assert_eq!(w.len(), 1);
    assert!(w[0].message.contains("200.00 km/h"), "{}", w[0].message);
}

#[test]
fn unstable_already_at_the_lowest_speed() {
    // the flat plate flutters at 76.69 m/s; start the sweep above it
    let mut v = flat_plate();
    v["wind"] = json!({"u_min": 90, "u_max": 120, "u_step": 1});
    for (method, v) in both_methods(&v) {
        let a = analyse(&v);
        assert!(a.main.flutter.is_none(), "{method}: {:?}", a.main.flutter);
        let w = warnings(&a, "unstable_at_lowest_speed");
        assert_eq!(w.len(), 1, "{method}: {:?}", a.warnings);
        assert_eq!(w[0].velocity_m_s, Some(90.0));
        assert_eq!(w[0].path.as_deref(), Some("/wind/u_min"));
        // the mode named is one whose first point is unstable
        let name = w[0].mode.as_deref().unwrap();
        let m = a.main.modes.iter().find(|m| m.name == name).unwrap();
        assert!(m.curve.delta[0] >= 0.0, "{method}");
        assert!(
            w[0].message.contains(&format!("\"{name}\"")),
            "{}",
            w[0].message
        );
        assert!(
            w[0].message.contains("lower wind.u_min"),
            "{}",
            w[0].message
        );
        assert!(warnings(&a, "no_flutter_in_range").is_empty());
    }
}

// ---- static divergence -----------------------------------------------------

/// One torsion mode whose quasi-steady moment slope removes its stiffness:
/// classical torsional divergence at U_d = √(2 I ω² / (ρ B² CM′)), with no
/// aerodynamic damping (rotation lag 0) and so no flutter.
fn divergence_case() -> (Value, f64) {
    let (rho, b, inertia, f, cm) = (1.25, 28.0, 2.0e6, 0.5, 1.2);
    let w = 2.0 * std::f64::consts::PI * f;
    let u_d = (2.0 * inertia * w * w / (rho * b * b * cm)).sqrt();
    let v = json!({
        "deck_width": b,
        "air_density": rho,
        "derivatives": {"qs": {"quasi_steady": {
            "cl": 0.0, "cd": 0.1, "cm": 0.0,
            "dcl_dalpha": 0.0, "dcd_dalpha": 0.0, "dcm_dalpha": cm}}},
        "structure": {"section": {"mass": 20000, "inertia": inertia, "derivatives": "qs",
            "modes": [{"name": "torsion", "dof": "torsion", "frequency_hz": f, "damping_ratio": 0.005}]}},
        "wind": {"u_min": 5, "u_max": 250, "u_step": 5}
    });
    (v, u_d)
}

#[test]
fn static_divergence_is_reported_as_such() {
    let (v, u_d) = divergence_case();
    assert!((u_d - 183.1).abs() < 0.5, "{u_d}");
    for (method, v) in both_methods(&v) {
        let a = analyse(&v);
        println!("{method}: {:#?}", a.warnings);
        assert!(a.main.flutter.is_none(), "{method}");
        // the summary warning: mode, speed, and the words "static divergence"
        let w = warnings(&a, "static_divergence");
        assert_eq!(w.len(), 1, "{method}: {:?}", codes(&a));
        assert_eq!(w[0].mode.as_deref(), Some("torsion"));
        let at = w[0].velocity_m_s.unwrap();
        assert!(at > u_d && at <= u_d + 5.0, "{method}: {at} vs {u_d}");
        assert!(
            w[0].message.contains("static divergence"),
            "{}",
            w[0].message
        );
        // the per-point warnings are there too
        assert!(!warnings(&a, "frequency_collapsed").is_empty(), "{method}");
        // "no flutter" must not claim stability beyond the divergence
        let nf = warnings(&a, "no_flutter_in_range");
        assert_eq!(nf.len(), 1);
        let stable_to = nf[0].velocity_m_s.unwrap();
        assert!(stable_to < u_d, "{method}: stable up to {stable_to}");
        assert!(
            nf[0].message.contains("static divergence"),
            "{}",
            nf[0].message
        );
        // Scanlan's criterion sees it too
        assert_eq!(warnings(&a, "scanlan_divergence").len(), 1, "{method}");
        // the frequency falls towards zero before the divergence speed
        let c = &a.main.modes[0].curve;
        let last = *c.frequency_hz.last().unwrap();
        assert!(last < 0.2 * 0.5, "{method}: last frequency {last}");
        assert!(c.velocity_m_s.iter().all(|u| *u < u_d));
    }
}

// ---- equal frequencies, zero damping ---------------------------------------

fn equal_frequencies() -> Value {
    let mut v = flat_plate();
    v["structure"]["section"]["modes"][0]["frequency_hz"] = json!(0.2);
    v["structure"]["section"]["modes"][1]["frequency_hz"] = json!(0.2);
    v["wind"] = json!({"u_min": 1, "u_max": 200, "u_step": 1});
    v
}

/// Both modes start from the same guesses (eqs. 22-23); the sweep then looks
/// for a second root so that each mode has its own (src/solver/sweep.rs).
fn check_equal_frequencies(method: &str) {
    let mut v = equal_frequencies();
    v["method"] = json!(method);
    let c = parse_case(&v).unwrap();
    let exact = oracle::lowest(&system(&c), 1.0, 200.0);
    let a = analyse(&v);
    match (&a.main.flutter, &exact) {
        (None, None) => {}
        (Some(f), Some(e)) => {
            assert!(rel_err(f.velocity_m_s, e.velocity) < 1e-3, "{method}");
            assert!(rel_err(f.frequency_hz, e.frequency_hz) < 1e-3, "{method}");
        }
        (f, e) => panic!("{method}: flutter {f:?}, oracle {e:?}"),
    }
    assert!(
        warnings(&a, "modes_merged").is_empty(),
        "{method}: {:?}",
        codes(&a)
    );
    let (h, t) = (&a.main.modes[0].curve, &a.main.modes[1].curve);
    assert_eq!(h.velocity_m_s.len(), 200, "{method}");
    assert!((h.frequency_hz[0] - 0.2).abs() < 0.01 && (t.frequency_hz[0] - 0.2).abs() < 0.01);
    for k in 0..h.delta.len() {
        assert!(
            (h.delta[k] - t.delta[k]).abs() > 1e-6
                || (h.frequency_hz[k] - t.frequency_hz[k]).abs() > 1e-6,
            "{method}: both modes on one root at {} m/s",
            h.velocity_m_s[k]
        );
    }
}

#[test]
fn two_modes_with_the_same_natural_frequency_pkf() {
    check_equal_frequencies("pkf");
}

/// The eigen solver tells the two modes apart at their first point by their
/// shapes (each mode's unit vector in modal coordinates).
#[test]
fn two_modes_with_the_same_natural_frequency_eigen() {
    check_equal_frequencies("eigen");
}

#[test]
fn zero_damping_is_accepted_and_lowers_the_flutter_speed() {
    let damped = analyse(&flat_plate()).main.flutter.unwrap().velocity_m_s;
    let mut v = flat_plate();
    for m in 0..2 {
        v["structure"]["section"]["modes"][m]["damping_ratio"] = json!(0);
    }
    for (method, v) in both_methods(&v) {
        let a = analyse(&v);
        let f = a.main.flutter.as_ref().unwrap();
        assert!(
            f.velocity_m_s < damped,
            "{method}: {} vs {damped}",
            f.velocity_m_s
        );
        assert!(f.velocity_m_s > 0.9 * damped, "{method}");
        for m in &a.main.modes {
            assert_eq!(m.mechanical_damping_ratio, 0.0);
        }
    }
}

#[test]
fn zero_damping_single_torsion_flutters_where_a2_changes_sign() {
    // A2* (namini1992) is -0.1, -0.05, 0, 0.06, ... at U/(NB) = 1, 2, 3, 4:
    // without mechanical damping the mode flutters exactly at U/(NB) = 3
    let mut v = load("tests/data/validation/single-torsion.json");
    v["structure"]["section"]["modes"][0]["damping_ratio"] = json!(0);
    for (method, v) in both_methods(&v) {
        let a = analyse(&v);
        let f = a.main.flutter.as_ref().unwrap();
        assert!(
            (f.reduced_velocity - 3.0).abs() < 1e-6,
            "{method}: U/(NB) = {}",
            f.reduced_velocity
        );
        assert_eq!(f.kind, "damping-driven");
        let s = a.main.scanlan[0].as_ref().unwrap();
        assert!(rel_err(s.velocity_m_s, f.velocity_m_s) < 1e-6, "{method}");
    }
}

// ---- crossing frequencies ----------------------------------------------------

/// A sway mode at 0.3 Hz and a torsion mode at 0.5 Hz whose frequency the
/// wind pulls down through the sway frequency (A3* ∝ (U/NB)², aerodynamically
/// uncoupled from sway), from 0.5 Hz to about 0.18 Hz at 70 m/s.
fn crossing_case() -> Value {
    let rv: Vec<f64> = (0..=40).map(|i| 0.25 + 0.5 * i as f64).collect();
    let a3: Vec<f64> = rv.iter().map(|x| 0.18 * x * x).collect();
    let a2: Vec<f64> = rv.iter().map(|x| -0.02 * x).collect();
    let p1: Vec<f64> = rv.iter().map(|x| -0.05 * x).collect();
    json!({
        "deck_width": 28.0,
        "derivative_convention": "simiu-scanlan",
        "derivatives": {"deck": {"table": {"reduced_velocity": rv, "A3": a3, "A2": a2, "P1": p1}}},
        "structure": {"section": {"mass": 20000, "inertia": 2.0e6, "derivatives": "deck", "modes": [
            {"name": "sway", "dof": "sway", "frequency_hz": 0.3, "damping_ratio": 0.005},
            {"name": "torsion", "dof": "torsion", "frequency_hz": 0.5, "damping_ratio": 0.005}]}},
        "wind": {"u_min": 2, "u_max": 70, "u_step": 1}
    })
}

#[test]
fn crossing_frequencies_keep_each_mode_identity() {
    let v = crossing_case();
    for (method, v) in both_methods(&v) {
        let a = analyse(&v);
        let sway = &a.main.modes[0].curve;
        let torsion = &a.main.modes[1].curve;
        assert_eq!(sway.velocity_m_s.len(), 69, "{method}: {:?}", codes(&a));
        assert_eq!(torsion.velocity_m_s.len(), 69, "{method}: {:?}", codes(&a));
        // sway has no aerodynamic stiffness: its frequency stays near 0.3 Hz
        for (u, f) in sway.velocity_m_s.iter().zip(&sway.frequency_hz) {
            assert!(
                (f - 0.3).abs() < 0.01,
                "{method}: sway at {u} m/s is {f} Hz"
            );
        }
        // torsion falls steadily through it
        for k in 1..torsion.frequency_hz.len() {
            assert!(
                torsion.frequency_hz[k] < torsion.frequency_hz[k - 1],
                "{method}: torsion frequency rises at {} m/s",
                torsion.velocity_m_s[k]
            );
        }
        assert!(torsion.frequency_hz[0] > 0.49);
        let last = *torsion.frequency_hz.last().unwrap();
        assert!(last < 0.25, "{method}: torsion ends at {last} Hz");
        // the damping of each stays its own: sway's δ from P1*, torsion's from A2*
        for k in 0..sway.delta.len() {
            assert!(sway.delta[k] < 0.0 && torsion.delta[k] < 0.0);
        }
        assert!(warnings(&a, "modes_merged").is_empty(), "{method}");
    }
}

// ---- a point that does not converge -----------------------------------------

/// The pK-F solver, crippled to one iteration for one mode at one speed.
struct FailOnce {
    inner: PkfSolver,
    crippled: PkfSolver,
    mode: usize,
    speed: f64,
}

impl PointSolver for FailOnce {
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        if mode == self.mode && u == self.speed {
            self.crippled.solve(sys, u, mode, p1, p2)
        } else {
            self.inner.solve(sys, u, mode, p1, p2)
        }
    }

    fn keep(&mut self, mode: usize, u: f64, p: Complex64) {
        self.inner.keep(mode, u, p);
    }
}

#[test]
fn a_point_that_does_not_converge_is_reported_and_the_sweep_goes_on() {
    let c = parse_case(&flat_plate()).unwrap();
    let sys = system(&c);
    let speeds = sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step);
    let mut crippled = PkfSolver::new(sys.m());
    crippled.max_iterations = 1;
    let mut solver = FailOnce {
        inner: PkfSolver::new(sys.m()),
        crippled,
        mode: 1,
        speed: 40.0,
    };
    let sw = sweep::run(&sys, &speeds, &mut solver);
    assert_eq!(
        sw.failures,
        vec![Failure {
            mode: 1,
            velocity: 40.0,
            reason: PointFailure::NoConvergence { iterations: 1 }
        }]
    );
    assert_eq!(sw.curves[0].velocity.len(), speeds.len());
    assert_eq!(sw.curves[1].velocity.len(), speeds.len() - 1);
    assert!(!sw.curves[1].velocity.contains(&40.0));
    assert!(sw.curves[1].velocity.contains(&40.5));
    // the rest of the sweep is what it would have been
    let mut plain = PkfSolver::new(sys.m());
    let reference = sweep::run(&sys, &speeds, &mut plain);
    let k = sw.curves[1]
        .index
        .iter()
        .position(|&i| speeds[i] == 40.5)
        .unwrap();
    let r = reference.curves[1]
        .index
        .iter()
        .position(|&i| speeds[i] == 40.5)
        .unwrap();
    assert!((sw.curves[1].p[k] - reference.curves[1].p[r]).norm() < 1e-9);
    // and the flutter point is unchanged
    let (Onset::Flutter(a), Onset::Flutter(b)) = (
        flutter::locate(&sys, &sw, &mut solver),
        flutter::locate(&sys, &reference, &mut plain),
    ) else {
        panic!("no flutter")
    };
    assert!(rel_err(a.velocity, b.velocity) < 1e-9);
}

#[test]
fn non_convergence_warnings_name_speed_and_mode() {
    let c = parse_case(&flat_plate()).unwrap();
    let make = |_m: pkflutter::solver::Method, m: usize| -> Box<dyn PointSolver> {
        let mut crippled = PkfSolver::new(m);
        crippled.max_iterations = 1;
        Box::new(FailOnce {
            inner: PkfSolver::new(m),
            crippled,
            mode: 1,
            speed: 40.0,
        })
    };
    let a = pkflutter::analysis::analyze_with_solvers(&c, &make).unwrap();
    let w = warnings(&a, "no_convergence");
    assert_eq!(w.len(), 1, "{:?}", a.warnings);
    assert_eq!(w[0].velocity_m_s, Some(40.0));
    assert_eq!(w[0].mode.as_deref(), Some("torsion"));
    assert!(
        w[0].message.contains("\"torsion\"")
            && w[0].message.contains("40.000 m/s")
            && w[0].message.contains("sweep goes on"),
        "{}",
        w[0].message
    );
    assert!(a.main.flutter.is_some());
}

#[test]
fn a_sweep_where_nothing_converges_does_not_claim_stability() {
    let c = parse_case(&flat_plate()).unwrap();
    let make = |_m: pkflutter::solver::Method, m: usize| -> Box<dyn PointSolver> {
        let mut s = PkfSolver::new(m);
        s.max_iterations = 1;
        Box::new(s)
    };
    let a = pkflutter::analysis::analyze_with_solvers(&c, &make).unwrap();
    assert!(a.main.flutter.is_none());
    let n = warnings(&a, "no_convergence");
    assert!(!n.is_empty());
    // at most 10 listed, then a count
    assert!(n.len() <= 11);
    let nf = warnings(&a, "no_flutter_in_range");
    assert_eq!(nf.len(), 1, "{:?}", codes(&a));
    assert!(
        nf[0].message.contains("did not converge"),
        "{}",
        nf[0].message
    );
    assert_finite(&a);
}

// ---- outside the table -----------------------------------------------------------

#[test]
fn flutter_beyond_the_table_is_flagged_as_extrapolated() {
    // only the first two rows: A2* is extrapolated linearly through zero at U/(NB) = 3
    let mut v = load("tests/data/validation/single-torsion.json");
    let t = &mut v["derivatives"]["deck"]["table"];
    for col in ["reduced_velocity", "A1", "A2", "A3"] {
        let a = t[col].as_array().unwrap()[..2].to_vec();
        t[col] = Value::Array(a);
    }
    for (method, v) in both_methods(&v) {
        let a = analyse(&v);
        let f = a.main.flutter.as_ref().expect("flutter");
        assert!(f.reduced_velocity > 2.0, "{method}");
        let w = warnings(&a, "flutter_extrapolated");
        assert_eq!(w.len(), 1, "{method}: {:?}", codes(&a));
        assert_eq!(w[0].path.as_deref(), Some("/derivatives/deck/table"));
        assert!(w[0].message.contains("\"deck\""), "{}", w[0].message);
        assert!(!warnings(&a, "curve_extrapolated").is_empty(), "{method}");
    }
}

/// The flutter point of `v`, analysed with its wind range replaced by
/// `wind`, is the exact oracle's over that range (the λ = 1/U eigenproblem
/// swept in K: no wind-speed steps, tests/validation.rs) to 1e-8 relative,
/// in speed and frequency, and of the kind and mode given, for both
/// methods; every number of the result is finite ([`analyse`]) and the
/// curves span the whole range. The result, for more checks.
fn flutter_as_the_oracle_over(v: &Value, wind: Value, kind: &str, mode: &str) -> Vec<Analysis> {
    let mut v = v.clone();
    v["wind"] = wind;
    let (u_min, u_max) = (
        v["wind"]["u_min"].as_f64().unwrap(),
        v["wind"]["u_max"].as_f64().unwrap(),
    );
    both_methods(&v)
        .into_iter()
        .map(|(method, v)| {
            let exact = oracle::lowest(&system(&parse_case(&v).unwrap()), u_min, u_max)
                .unwrap_or_else(|| panic!("{method}: the oracle finds no flutter"));
            let a = analyse(&v);
            let f = a
                .main
                .flutter
                .as_ref()
                .unwrap_or_else(|| panic!("{method}: no flutter"));
            assert!(
                rel_err(f.velocity_m_s, exact.velocity) < 1e-8,
                "{method}: U = {} vs the oracle's {}",
                f.velocity_m_s,
                exact.velocity
            );
            assert!(
                rel_err(f.frequency_hz, exact.frequency_hz) < 1e-8,
                "{method}: f = {} vs the oracle's {}",
                f.frequency_hz,
                exact.frequency_hz
            );
            assert_eq!((f.kind, f.mode.as_str()), (kind, mode), "{method}");
            for m in &a.main.modes {
                let u = &m.curve.velocity_m_s;
                assert!(
                    u.first() == Some(&u_min) && u.last() == Some(&u_max),
                    "{method} {}: {:?} to {:?}",
                    m.name,
                    u.first(),
                    u.last()
                );
            }
            a
        })
        .collect()
}

#[test]
fn very_small_and_very_large_reduced_velocities_give_finite_numbers() {
    // U/(NB) from about 3e-4 (u_min = 0.01 m/s) to well beyond the table's 6
    let v = load("tests/data/validation/single-torsion.json");
    let wind = json!({"u_min": 0.01, "u_max": 3000, "u_step": 1});
    for a in flutter_as_the_oracle_over(&v, wind, "damping-driven", "torsion") {
        let w = warnings(&a, "curve_extrapolated");
        assert_eq!(w.len(), 1, "{:?}", codes(&a));
        assert!(w[0].message.contains("0.01"), "{}", w[0].message);
    }
}

#[test]
fn theodorsen_over_the_widest_wind_range_is_finite() {
    let wind = json!({"u_min": 0.001, "u_max": 100000, "u_step": 10});
    for a in flutter_as_the_oracle_over(&flat_plate(), wind, "stiffness-driven", "torsion") {
        // the example's own range (1 to 80 m/s by 0.5) finds the same point
        let f = a.main.flutter.unwrap();
        assert!(
            rel_err(f.velocity_m_s, 76.687523) < 1e-6,
            "{}",
            f.velocity_m_s
        );
    }
}

/// Found by fuzzing: a positive but tiny `wind.u_min` (1e-308, subnormal)
/// made K = Bω/U and the roots p = K(δ + i) overflow to infinity, and the run
/// ended with `no_convergence ... non-finite number`. Speeds are now at least
/// 0.001 (in `wind.unit`): below that the case is an `invalid_input` naming
/// the field and the range, and at that bound, with the widest deck and the
/// highest frequency accepted, the run is finite.
#[test]
fn tiny_wind_speeds_are_rejected_and_the_lowest_accepted_one_computes() {
    for f in [
        "examples/flat-plate-section.json",
        "examples/frame-deck-stages.json",
        "examples/luling-like-profile.json",
        "examples/quasi-steady-box.json",
        "examples/suspension-bridge-parameters.json",
        "examples/table3-box-luling.json",
    ] {
        for (u_min, unit) in [
            (1e-308, "m/s"),
            (1e-300, "km/h"),
            (9.99e-4, "m/s"),
            (0.0, "km/h"),
        ] {
            let mut v = load(f);
            v["wind"]["u_min"] = json!(u_min);
            v["wind"]["unit"] = json!(unit);
            let e = parse_case(&v).expect_err(f);
            let p = &e.problems[0];
            assert_eq!(p.code, pkflutter::error::ErrorCode::InvalidInput, "{f}");
            assert_eq!(p.path, "/wind/u_min", "{f}");
            assert!(p.message.contains("from 0.001 to 100000"), "{}", p.message);
        }
        let mut v = load(f);
        v["design_speed"] = json!(1e-308);
        let e = parse_case(&v).expect_err(f);
        assert_eq!(e.problems[0].path, "/design_speed", "{f}");
        assert!(e.problems[0].message.contains("from 0.001 to 100000"));
    }
    // the extremes of the accepted ranges together: B = 10 000 m, 1 000 Hz,
    // from 0.001 to 100 000 (K from about 6e10 down to 6e2)
    for unit in ["m/s", "km/h"] {
        let mut v = flat_plate();
        v["deck_width"] = json!(1e4);
        v["structure"]["section"]["modes"][0]["frequency_hz"] = json!(1000.0);
        v["structure"]["section"]["modes"][1]["frequency_hz"] = json!(999.0);
        v["wind"] = json!({"u_min": 0.001, "u_max": 1e5, "u_step": 5000, "unit": unit});
        v["design_speed"] = json!(0.001);
        for (method, v) in both_methods(&v) {
            let a = analyse(&v);
            assert!(a.margin.is_none_or(f64::is_finite), "{method} {unit}");
        }
    }
}
