//! Validation of both solvers against the exact oracle (docs/method.md §7).
//!
//! Tolerance 0.1 % in flutter speed and frequency, as the issue requires;
//! in practice the agreement is near 1e-8, since pK-F, eigen and oracle
//! solve the same equation (eq. 15) and differ only in how they iterate.
//! Cases are in tests/data/validation/ and examples/ (sources in README.md
//! there).

mod common;
use common::*;
use pkflutter::solver::oracle;

const TOL: f64 = 1e-3;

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
