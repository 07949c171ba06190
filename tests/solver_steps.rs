//! The solver's own steps, on real cases (moved here from the unit tests of
//! `solver/sweep/` and `solver/pkf.rs`: they read their cases with the
//! case reader, which sits above the solver, so that the solver imports
//! nothing of the case; `tests/module_cycles.rs`).

use num_complex::Complex64;
use pkflutter::aero::FlutterSystem;
use pkflutter::case::parse_case_text;
use pkflutter::solver::determinant::{fill_families, fill_matrix, flutter_determinant, Workspace};
use pkflutter::solver::pkf::PkfSolver;
use pkflutter::solver::sweep::{self, prorated_guesses, run, run_threads, speeds};
use pkflutter::solver::{PointFailure, PointSolver};
use std::any::Any;

/// The pK-F solver made to fail at chosen (mode, speed) points; it forks
/// as pK-F does.
#[derive(Clone)]
struct Failing {
    inner: PkfSolver,
    at: Vec<(usize, f64)>,
    forks: std::sync::Arc<std::sync::atomic::AtomicUsize>,
}

impl PointSolver for Failing {
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        if self.at.contains(&(mode, u)) {
            return Err(PointFailure::NoConvergence { iterations: 0 });
        }
        self.inner.solve(sys, u, mode, p1, p2)
    }
    fn keep(&mut self, mode: usize, u: f64, p: Complex64) {
        self.inner.keep(mode, u, p);
    }
    fn fork(&self) -> Option<Box<dyn PointSolver + Send>> {
        let mut f = self.clone();
        f.inner.evaluations = 0;
        self.forks
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        Some(Box::new(f))
    }
    fn take_mode(&mut self, mode: usize) -> Option<Box<dyn Any + Send>> {
        self.inner.take_mode(mode)
    }
    fn put_mode(&mut self, mode: usize, state: Box<dyn Any + Send>) {
        self.inner.put_mode(mode, state);
    }
}

/// Curves, failures (in their order) and the evaluation count are the
/// same on 1 to 4 threads, with failures at the first speeds (a mode
/// without a root keeps the modes together) and later on.
#[test]
fn threads_give_the_one_thread_sweep_bit_for_bit() {
    let text = include_str!("../examples/suspension-bridge-parameters.json");
    let case = parse_case_text(text).unwrap();
    let sys = case.system(&case.structure, None);
    let speeds = speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let m = sys.m();
    assert!(m >= 6 && speeds.len() > 40);
    let at = vec![
        (1, speeds[0]),
        (1, speeds[1]),
        (4, speeds[0]),
        (0, speeds[10]),
        (m - 1, speeds[10]),
        (2, speeds[11]),
        (3, speeds[30]),
    ];
    let solver = Failing {
        inner: PkfSolver::new(m),
        at,
        forks: Default::default(),
    };
    let mut one = solver.clone();
    let reference = run(&sys, &speeds, &mut one);
    assert_eq!(reference.failures.len(), 7);
    assert_eq!(reference.failures[0].mode, 1);
    for threads in 2..=4 {
        let mut one = one.clone();
        let mut s = solver.clone();
        let sw = run_threads(&sys, &speeds, &mut s, threads);
        assert!(sw == reference, "{threads} threads");
        // (really on threads: one fork per thread but the caller's)
        let forks = solver.forks.swap(0, std::sync::atomic::Ordering::Relaxed);
        assert_eq!(forks, threads - 1);
        assert_eq!(s.inner.evaluations, one.inner.evaluations);
        // and the memory came back: the same next solve
        let u = speeds[speeds.len() - 1] + 0.1;
        for mode in 0..m {
            let c = &sw.curves[mode];
            let p = c.p[c.p.len() - 1];
            let (g1, g2) = prorated_guesses(p, c.velocity[c.velocity.len() - 1], u);
            let a = one.inner.solve(&sys, u, mode, g1, g2);
            let b = s.inner.solve(&sys, u, mode, g1, g2);
            assert!(a == b, "mode {mode}");
        }
        assert_eq!(s.inner.evaluations, one.inner.evaluations);
    }
}

/// The Table 3 box (stiffness-driven, strong aerodynamic coupling) swept
/// twice: with the Broyden steps and with the paper's secant alone.
#[test]
fn broyden_steps_find_the_secants_roots_in_fewer_evaluations() {
    let text = include_str!("../examples/table3-box-luling.json");
    let case = parse_case_text(text).unwrap();
    let sys = case.system(&case.structure, None);
    let speeds = sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let mut fast = PkfSolver::new(sys.m());
    let mut plain = Secant(PkfSolver::new(sys.m()));
    let a = sweep::run(&sys, &speeds, &mut fast);
    let b = sweep::run(&sys, &speeds, &mut plain);
    assert!(a.failures.is_empty() && b.failures.is_empty());
    for (ca, cb) in a.curves.iter().zip(&b.curves) {
        assert_eq!(ca.velocity, cb.velocity);
        for (pa, pb) in ca.p.iter().zip(&cb.p) {
            // both converged to |Δp| ≤ 1e-12 |p|
            assert!((pa - pb).norm() <= 1e-10 * pb.norm(), "{pa} vs {pb}");
        }
    }
    // 917 against 1758 when written; the secant alone also gets the
    // sweep's cubic starting values, so this is the Broyden steps' share
    assert!(
        10 * fast.evaluations < 6 * plain.0.evaluations,
        "{} vs {}",
        fast.evaluations,
        plain.0.evaluations
    );
}

struct Secant(PkfSolver);

impl PointSolver for Secant {
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        self.0.iterate(sys, u, mode, (p1, p2), false)
    }
}

/// The family order (pure modes: sections, the bridge's modal model, the
/// frame example) gives the determinant of the modes' own order; modes
/// in several degrees of freedom (modal-coupled) take the general path.
#[test]
fn family_order_leaves_the_determinant_as_it_is() {
    let cases = [
        (include_str!("../examples/flat-plate-section.json"), true),
        (include_str!("../examples/luling-like-profile.json"), true),
        (
            include_str!("../tests/data/validation/modal-coupled.json"),
            false,
        ),
        (
            include_str!("../examples/suspension-bridge-parameters.json"),
            true,
        ),
        (
            include_str!("../tests/data/validation/three-mode-sway-drag.json"),
            true,
        ),
        (include_str!("../examples/frame-deck-stages.json"), true),
    ];
    for (text, pure) in cases {
        let case = parse_case_text(text).unwrap();
        let sys = case.system(&case.structure, None);
        let m = sys.m();
        let mut ws = Workspace::new(m);
        for (u, p) in [
            (20.0, Complex64::new(-0.01, 0.9)),
            (60.0, Complex64::new(0.02, 0.3)),
        ] {
            let p = p * (sys.modes[0].omega() * sys.b / u);
            fill_matrix(&sys, u, p, p.im, &mut ws);
            let want = ws.determinant(m);
            assert_eq!(
                fill_families(&sys, u, p, p.im, &mut ws),
                pure,
                "{:?}",
                case.name
            );
            let got = match pure {
                true => ws.determinant(m),
                false => want,
            };
            // and what the solver calls, on either path
            let solver = flutter_determinant(&sys, u, p, &mut ws);
            for d in [got, solver] {
                assert!((d - want).norm() <= 1e-12 * want.norm(), "{d} vs {want}");
            }
        }
    }
}
