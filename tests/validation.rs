//! Validation of both solvers against two references.
//!
//! 1. The exact oracle (`pkflutter::solver::oracle`, docs/method.md §7, built
//!    only for tests and benches by the `oracle` feature): the λ = 1/U
//!    quadratic eigenproblem swept in K. It shares the crate's aerodynamic
//!    assembly and companion eigenvalue routine, so agreement checks the
//!    iteration strategy (secant/Broyden steps in U, per-mode iteration on K,
//!    refinement of the crossing), not those shared numerics.
//! 2. An independent implementation, `tests/reference/flutter_reference.py`
//!    (numpy/scipy; shares no code with the crate: its own derivative
//!    tables, Theodorsen function, trapezoid and member lumping, an
//!    eigenproblem in ω at fixed K solved by LAPACK's QZ, Brent's method on
//!    the crossing), whose committed output
//!    `tests/reference/flutter_reference.json` is read here. This checks
//!    the shared numerics as well.
//!
//! Tolerance 1e-8 relative in flutter speed and frequency for both: the
//! crate refines the crossing to 1e-9 relative (`solver::flutter`), and the
//! achieved agreement is listed in tests/reference/README.md (and printed
//! with `--nocapture`). Cases are in tests/data/validation/ and examples/
//! (sources in README.md there).

mod common;
use common::*;
use pkflutter::result::Flutter;
use pkflutter::solver::oracle;

const TOL: f64 = 1e-8;

fn check_against_oracle(rel: &str) {
    let v = load(rel);
    for method in ["pkf", "eigen"] {
        let c = case_with_method(&v, method);
        let sys = system(&c);
        let exact = oracle::lowest(&sys, c.wind.u_min, c.wind.u_max)
            .unwrap_or_else(|| panic!("{rel}: oracle finds no flutter"));
        let a = run(&c);
        let f =
            a.main.flutter.as_ref().unwrap_or_else(|| {
                panic!("{rel} ({method}): no flutter found, oracle has {exact:?}")
            });
        let (eu, ef) = (
            rel_err(f.velocity_m_s, exact.velocity),
            rel_err(f.frequency_hz, exact.frequency_hz),
        );
        println!("{rel:45} {method:5} U = {:.6} m/s (oracle {:.6}, err {eu:.1e}), f = {:.6} Hz (oracle {:.6}, err {ef:.1e})", f.velocity_m_s, exact.velocity, f.frequency_hz, exact.frequency_hz);
        assert!(
            eu < TOL,
            "{rel} {method}: U = {} vs oracle {}",
            f.velocity_m_s,
            exact.velocity
        );
        assert!(
            ef < TOL,
            "{rel} {method}: f = {} vs oracle {}",
            f.frequency_hz,
            exact.frequency_hz
        );
    }
}

#[test]
fn flat_plate_section_theodorsen() {
    check_against_oracle("examples/flat-plate-section.json");
    check_against_oracle("tests/data/validation/flat-plate-b.json");
}

#[test]
fn modal_model_with_coupled_shapes_along_span() {
    check_against_oracle("tests/data/validation/modal-coupled.json");
}

#[test]
fn table3_stiffness_driven() {
    check_against_oracle("examples/table3-box-luling.json");
}

#[test]
fn damping_driven_single_torsional_mode() {
    check_against_oracle("tests/data/validation/single-torsion.json");
}

#[test]
fn three_modes_with_sway_and_drag_terms() {
    check_against_oracle("tests/data/validation/three-mode-sway-drag.json");
}

#[test]
fn quasi_steady_case() {
    check_against_oracle("examples/quasi-steady-box.json");
}

/// The crate's flutter point of one analysis of a case: "main",
/// "incidence <angle>" or "stage <index>", as the reference labels them.
fn crate_flutter(a: &pkflutter::result::Analysis, label: &str) -> Option<Flutter> {
    if label == "main" {
        return a.main.flutter.clone();
    }
    if let Some(angle) = label.strip_prefix("incidence ") {
        let angle: f64 = angle.parse().unwrap();
        let profile = a.profile.as_ref().expect("the case has a profile");
        let point = profile.iter().find(|p| p.angle_deg == angle).unwrap();
        return point.flutter.clone();
    }
    let index: usize = label.strip_prefix("stage ").unwrap().parse().unwrap();
    a.stages.as_ref().expect("the case has stages")[index]
        .result
        .flutter
        .clone()
}

#[test]
fn both_solvers_agree_with_the_independent_reference() {
    let doc = load("tests/reference/flutter_reference.json");
    let rows = doc["results"].as_array().unwrap();
    assert!(rows.len() >= 16, "reference rows: {}", rows.len());
    let mut kinds = std::collections::BTreeSet::new();
    let mut worst: f64 = 0.0;
    for row in rows {
        let rel = row["case"].as_str().unwrap();
        let label = row["analysis"].as_str().unwrap();
        let v = load(rel);
        let kind = v["structure"].as_object().unwrap().keys().next().unwrap();
        kinds.insert(kind.clone());
        let (u_ref, f_ref) = (
            row["velocity_m_s"].as_f64().unwrap(),
            row["frequency_hz"].as_f64().unwrap(),
        );
        for method in ["pkf", "eigen"] {
            let a = run(&case_with_method(&v, method));
            let f = crate_flutter(&a, label).unwrap_or_else(|| {
                panic!("{rel} {label} ({method}): no flutter, reference {u_ref}")
            });
            let (eu, ef) = (
                rel_err(f.velocity_m_s, u_ref),
                rel_err(f.frequency_hz, f_ref),
            );
            worst = worst.max(eu).max(ef);
            println!(
                "{rel:45} {label:16} {method:5} U = {:.9} m/s (reference {u_ref:.9}, err {eu:.1e}), f = {:.9} Hz (reference {f_ref:.9}, err {ef:.1e})",
                f.velocity_m_s, f.frequency_hz
            );
            assert!(
                eu < TOL,
                "{rel} {label} {method}: U = {} vs {u_ref}",
                f.velocity_m_s
            );
            assert!(
                ef < TOL,
                "{rel} {label} {method}: f = {} vs {f_ref}",
                f.frequency_hz
            );
        }
    }
    println!("worst relative difference {worst:.1e}");
    for kind in ["section", "modal", "frame"] {
        assert!(kinds.contains(kind), "no {kind} case in the reference");
    }
}

/// The complex-root in-wind frequencies and damping ratios (docs/method.md
/// §3) against the independent reference's, which solves the in-wind
/// eigenproblem μ²Mg + μ(Dg − C_ae) + Kg − K_ae = 0 by QZ with K = B·Im μ/U
/// by fixed-point iteration, each branch followed from its still-air root
/// in steps of 0.25 m/s (`in_wind_curves` in tests/reference/): every mode
/// at every speed the IABSE benchmark quotes, both solvers, to 1e-7 in
/// frequency (relative) and damping ratio (absolute).
#[test]
fn complex_in_wind_values_agree_with_the_independent_reference() {
    let doc = load("tests/reference/flutter_reference.json");
    let rows = doc["results"].as_array().unwrap();
    let mut compared = 0;
    for row in rows.iter().filter(|r| r.get("in_wind").is_some()) {
        let rel = row["case"].as_str().unwrap();
        let v = load(rel);
        assert_eq!(v["aerodynamic_damping"], "complex", "{rel}");
        for method in ["pkf", "eigen"] {
            let a = run(&case_with_method(&v, method));
            for (mode, points) in a.main.modes.iter().zip(row["in_wind"].as_array().unwrap()) {
                for pt in points.as_array().unwrap() {
                    let u = pt["velocity_m_s"].as_f64().unwrap();
                    let c = &mode.curve;
                    let i = c
                        .velocity_m_s
                        .iter()
                        .position(|&x| x == u)
                        .unwrap_or_else(|| panic!("{rel} {}: no point at {u}", mode.name));
                    let (f_ref, z_ref) = (
                        pt["frequency_hz"].as_f64().unwrap(),
                        pt["damping_ratio"].as_f64().unwrap(),
                    );
                    let (ef, ez) = (
                        rel_err(c.frequency_hz[i], f_ref),
                        (c.damping_ratio[i] - z_ref).abs(),
                    );
                    assert!(
                        ef < 1e-7 && ez < 1e-7,
                        "{rel} {method} {} at {u} m/s: f {} vs {f_ref}, zeta {} vs {z_ref}",
                        mode.name,
                        c.frequency_hz[i],
                        c.damping_ratio[i]
                    );
                    compared += 1;
                }
            }
        }
    }
    assert!(
        compared >= 2 * (2 * 5 + 3 * 3 + 12 * 5),
        "{compared} points"
    );
}
