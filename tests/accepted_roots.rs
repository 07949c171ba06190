//! Every point of a sweep's curves is a root of the flutter determinant to
//! within the solver's curve tolerance: each accepted root, solved again
//! from itself by the paper's secant held to 1e-15, moves by less than
//! [`WITHIN`]·|p|.
//!
//! The case is benchmark (c) (benches/support/cases.rs): 12 modes through
//! tables with kinks at their knots, 1 000 speeds, and a torsional mode
//! within 0.45 % in frequency of a vertical one near 110 m/s, where two roots
//! nearly coincide. There a solve once took a step below the step test while
//! the iteration had stopped contracting, and accepted a point 6e-8·|p| off
//! its root (docs/benchmarks/2026-12-22.md, "One core: starting values that
//! respect the table's knots"); a small step is now accepted only from a
//! contracting iteration.

#[path = "../benches/support/cases.rs"]
mod cases;

use num_complex::Complex64;
use pkflutter::case::parse_case;
use pkflutter::solver::pkf::PkfSolver;
use pkflutter::solver::sweep;

/// The largest distance from an accepted curve point to its root,
/// relative to |p|: 1e-10 is the step test of a curve point
/// (`PkfSolver::curve_tol`), a test on the step and not a bound on the
/// error; the accepted roots of benchmarks (a)-(d) lie within 1.6e-10 of
/// theirs (docs/benchmarks/2026-12-18.md, "One core: one evaluation for a
/// smooth point"), so 1e-9
/// leaves a margin of six and fails by a factor of 60 on the point above.
const WITHIN: f64 = 1e-9;

#[test]
fn every_curve_point_of_benchmark_c_is_a_root_within_the_curve_tolerance() {
    let (_, v) = cases::headline()
        .into_iter()
        .find(|(name, _)| *name == "c-modal-12")
        .expect("benchmark (c) is a headline case");
    let case = parse_case(&v).expect("benchmark (c) is a valid case");
    let sys = case.system(&case.structure, None);
    let speeds = sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let mut solver = PkfSolver::new(sys.m());
    let swept = sweep::run(&sys, &speeds, &mut solver);
    let mut checked = 0;
    let mut worst = (0.0, 0, 0.0);
    for (mode, c) in swept.curves.iter().enumerate() {
        for (&u, &p) in c.velocity.iter().zip(&c.p) {
            let mut exact = PkfSolver::new(sys.m());
            exact.tol = 1e-15;
            let second = p * Complex64::new(1.0, 1e-6);
            let root = exact
                .iterate(&sys, u, mode, (p, second), false)
                .unwrap_or_else(|e| {
                    panic!("mode {mode} at {u} m/s: no root near the point ({e:?})")
                });
            let off = (p - root).norm() / root.norm();
            if off > worst.0 {
                worst = (off, mode, u);
            }
            checked += 1;
        }
    }
    assert!(checked > 11_000, "{checked} curve points");
    let (off, mode, u) = worst;
    assert!(
        off < WITHIN,
        "mode {mode} at {u} m/s: the accepted point lies {off:.1e}·|p| from its root"
    );
}
