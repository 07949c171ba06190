//! Never lose a mode: every mode starts at its own root, the one whose
//! eigenvector is dominated by the mode (docs/method.md §4 step 8), and the
//! pK-F curves are the eigen method's (§8), point by point, on the IABSE step
//! 2a bridge (`tests/data/tracking/`, test data for mode tracking, not a
//! validation), its variant with pairs 1 % apart, the suspension-bridge
//! example at B = 31 m, every example, and 2 000 generated cases with close
//! modes; `modes_merged` still fires where two modes are truly
//! indistinguishable.

mod common;
use common::*;
use pkflutter::aero::FlutterSystem;
use pkflutter::case::{parse_case, Case};
use pkflutter::solver::eigen::EigenSolver;
use pkflutter::solver::pkf::PkfSolver;
use pkflutter::solver::sweep::identity::{assigned_root, dominant, same_root, shares};
use pkflutter::solver::sweep::{self, Sweep};
use pkflutter::solver::PointSolver;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use serde_json::{json, Value};

/// pK-F against the eigen method, point by point: relative.
const SAME: f64 = 1e-9;

struct Swept {
    sys: FlutterSystem,
    speeds: Vec<f64>,
    pkf: Sweep,
    eigen: Sweep,
}

fn sweep_both(c: &Case) -> Swept {
    let sys = c.system(&c.structure, None);
    let speeds = sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step);
    let pkf = sweep::run(&sys, &speeds, &mut PkfSolver::new(sys.m()));
    let eigen = sweep::run(&sys, &speeds, &mut EigenSolver::new(sys.m()));
    Swept {
        sys,
        speeds,
        pkf,
        eigen,
    }
}

/// Pairs of modes on one root at a common speed (as `modes_merged`).
fn merged(sw: &Sweep) -> Vec<(usize, usize, f64)> {
    let mut out = Vec::new();
    for (i, a) in sw.curves.iter().enumerate() {
        for (j, b) in sw.curves.iter().enumerate().skip(i + 1) {
            for (x, &k) in a.index.iter().enumerate() {
                if let Some(y) = b.index.iter().position(|&l| l == k) {
                    if same_root(a.p[x], b.p[y]) {
                        out.push((i, j, a.velocity[x]));
                        break;
                    }
                }
            }
        }
    }
    out
}

/// Every pK-F point is the eigen method's to [`SAME`], at the same speeds.
fn pkf_is_eigen(s: &Swept) -> Result<f64, String> {
    let mut worst: f64 = 0.0;
    for (mode, (a, b)) in s.pkf.curves.iter().zip(&s.eigen.curves).enumerate() {
        if a.index != b.index {
            return Err(format!(
                "mode {mode}: pK-F has {} points, eigen {}",
                a.index.len(),
                b.index.len()
            ));
        }
        for ((&u, &p), &q) in a.velocity.iter().zip(&a.p).zip(&b.p) {
            let off = (p - q).norm() / q.norm();
            worst = worst.max(off);
            if off > SAME {
                return Err(format!(
                    "mode {mode} at {u} m/s: pK-F {p} vs eigen {q} ({off:e})"
                ));
            }
        }
    }
    Ok(worst)
}

/// At each mode's first point its root is its own (both methods): where
/// some root of eq. 15 there (all roots at K = Im p) has an eigenvector
/// dominated by the mode, the mode's root is such a root; where none has
/// (modes so mixed that no root is mostly this mode's), it is the root the
/// assignment by eigenvector gives it. The second kind are counted.
fn own_roots(s: &Swept) -> Result<usize, String> {
    let mut eig = EigenSolver::new(s.sys.m());
    let mut mixed = 0;
    for (name, sw) in [("pkf", &s.pkf), ("eigen", &s.eigen)] {
        for (mode, c) in sw.curves.iter().enumerate() {
            let (Some(&u), Some(&p)) = (c.velocity.first(), c.p.first()) else {
                return Err(format!("{name}: mode {mode} has no point"));
            };
            let (x, residual) = eig
                .vector_at(&s.sys, u, p)
                .map_err(|e| format!("{name}: mode {mode}: {e:?}"))?;
            if residual > 1e-7 {
                return Err(format!(
                    "{name}: mode {mode} at {u} m/s: {p} is no root ({residual:e})"
                ));
            }
            let d = dominant(&s.sys, &x);
            if d == mode {
                continue;
            }
            let roots = eig
                .roots_at(&s.sys, u, p.im)
                .map_err(|e| format!("{name}: mode {mode}: {e:?}"))?;
            let share: Vec<String> = shares(&s.sys, &x)
                .iter()
                .map(|w| format!("{w:.3}"))
                .collect();
            if roots
                .iter()
                .any(|(r, y)| r.im > 0.0 && dominant(&s.sys, y) == mode)
            {
                return Err(format!(
                    "{name}: mode {mode} at {u} m/s holds mode {d}'s root {p} (shares {share:?})"
                ));
            }
            let a = assigned_root(&mut eig, &s.sys, u, mode);
            if !a.is_some_and(|a| (a - p).norm() <= 1e-8 * p.norm()) {
                return Err(format!(
                    "{name}: mode {mode} at {u} m/s: {p} (shares {share:?}), assigned {a:?}"
                ));
            }
            mixed += 1;
        }
    }
    Ok(mixed)
}

fn check_all(label: &str, c: &Case) -> f64 {
    let s = sweep_both(c);
    let mixed = own_roots(&s).unwrap_or_else(|e| panic!("{label}: {e}"));
    assert_eq!(mixed, 0, "{label}: every mode has a root of its own");
    let m = merged(&s.pkf);
    assert!(m.is_empty(), "{label}: pK-F merged {m:?}");
    pkf_is_eigen(&s).unwrap_or_else(|e| panic!("{label}: {e}"))
}

fn no_modes_merged_warning(label: &str, c: &Case) {
    let a = run(c);
    let w: Vec<_> = a
        .warnings
        .iter()
        .filter(|w| w.code == "modes_merged")
        .collect();
    assert!(w.is_empty(), "{label}: {w:?}");
}

#[test]
fn step_2a_keeps_every_mode() {
    let rel = "tests/data/tracking/iabse-2a-modal.json";
    let c = case(rel);
    no_modes_merged_warning(rel, &c);
    let worst = check_all(rel, &c);
    assert!(worst < SAME, "{worst:e}");
    // modes 5 and 6 (0.1317 and 0.1345 Hz) keep two roots at every speed
    let s = sweep_both(&c);
    for (p5, p6) in s.pkf.curves[4].p.iter().zip(&s.pkf.curves[5].p) {
        assert!((p5 - p6).norm() > 1e-3 * p5.norm(), "{p5} {p6}");
    }
}

#[test]
fn step_2a_with_pairs_one_per_cent_apart_keeps_every_mode() {
    let rel = "tests/data/tracking/iabse-2a-close-pairs.json";
    let c = case(rel);
    no_modes_merged_warning(rel, &c);
    check_all(rel, &c);
}

#[test]
fn the_suspension_bridge_at_b_31_keeps_every_mode() {
    let mut v = load("examples/suspension-bridge-parameters.json");
    v["deck_width"] = json!(31);
    let c = parse_case(&v).unwrap();
    no_modes_merged_warning("suspension bridge, B = 31 m", &c);
    check_all("suspension bridge, B = 31 m", &c);
}

#[test]
fn every_example_starts_each_mode_at_its_own_root() {
    let mut n = 0;
    for e in std::fs::read_dir(root().join("examples")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "json") {
            let rel = format!("examples/{}", p.file_name().unwrap().to_string_lossy());
            let c = case(&rel);
            let s = sweep_both(&c);
            let mixed = own_roots(&s).unwrap_or_else(|e| panic!("{rel}: {e}"));
            assert_eq!(mixed, 0, "{rel}: every mode has a root of its own");
            let m = merged(&s.pkf);
            assert!(m.is_empty(), "{rel}: pK-F merged {m:?}");
            n += 1;
        }
    }
    assert!(n >= 6, "{n} examples");
}

/// Two identical modes that do not interact (each moves its own half of
/// the deck, the halves mirror images): one double root, truly
/// indistinguishable; pK-F gives both modes that root and says so.
#[test]
fn modes_merged_still_fires_for_truly_indistinguishable_modes() {
    let half = |left: bool| -> Vec<f64> {
        (0..5)
            .map(|i| match (left, i) {
                (true, 1) | (false, 3) => 1.0,
                _ => 0.0,
            })
            .collect()
    };
    let v = json!({
        "deck_width": 20.0,
        "air_density": 1.25,
        "derivatives": {"plate": {"theodorsen": {}}},
        "structure": {"modal": {
            "stations": [0.0, 100.0, 200.0, 300.0, 400.0],
            "derivatives": "plate",
            "modes": [
                {"name": "left", "frequency_hz": 0.2, "damping_ratio": 0.005,
                 "generalized_mass": 1.0e6, "heave": half(true)},
                {"name": "right", "frequency_hz": 0.2, "damping_ratio": 0.005,
                 "generalized_mass": 1.0e6, "heave": half(false)},
            ]
        }},
        "wind": {"u_min": 2, "u_max": 20, "u_step": 2}
    });
    let c = parse_case(&v).unwrap();
    let a = run(&c);
    assert!(
        a.warnings.iter().any(|w| w.code == "modes_merged"),
        "{:?}",
        a.warnings
    );
    let s = sweep_both(&c);
    assert_eq!(merged(&s.pkf).first().map(|m| (m.0, m.1)), Some((0, 1)));
}

// ---- generated cases with close modes ---------------------------------------

/// Generated cases: 2-5 modes whose natural frequencies follow each other
/// by 1-3 % (a few by more), at 5-7 stations; mode i moves its own station
/// (i) in its own component (heave, sway, twist by turns) plus a coupling
/// part of up to 30 % in every component at every station (coupled
/// shapes), with Theodorsen or quasi-steady derivatives and generalized
/// masses 10-100 times the air's ρB²∫|φ|² (the wind shifts the frequencies
/// by more than the gaps between them, so that the guesses of eqs. 22-23
/// often lie nearer another mode's root), swept from U/(f₁B) = 1 to 6 in
/// 20 steps.
#[derive(Debug, Clone)]
struct Gen {
    f0: f64,
    gaps: Vec<f64>,
    coupling: f64,
    shapes: Vec<Vec<[f64; 3]>>,
    ratio: Vec<f64>,
    quasi: Option<[f64; 6]>,
    width: f64,
}

fn gen() -> impl Strategy<Value = Gen> {
    (2usize..=5, 5usize..=7).prop_flat_map(|(m, n)| {
        (
            0.08f64..0.5,
            prop::collection::vec(prop_oneof![4 => 0.01f64..0.03, 1 => 0.1f64..0.5], m - 1),
            0.0f64..0.3,
            prop::collection::vec(
                prop::collection::vec(
                    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0).prop_map(|(a, b, c)| [a, b, c]),
                    n,
                ),
                m,
            ),
            prop::collection::vec(ratio_range(), m),
            prop::option::of((
                -0.3f64..0.3,
                0.05f64..0.5,
                -0.1f64..0.1,
                3.0f64..6.0,
                -1.0f64..1.0,
                0.5f64..1.5,
            )),
            10.0f64..40.0,
        )
            .prop_map(|(f0, gaps, coupling, shapes, ratio, quasi, width)| Gen {
                f0,
                gaps,
                coupling,
                shapes,
                ratio,
                quasi: quasi.map(|(a, b, c, d, e, f)| [a, b, c, d, e, f]),
                width,
            })
    })
}

fn generated_case(g: &Gen) -> Value {
    let n = g.shapes[0].len();
    let span = 600.0;
    let stations: Vec<f64> = (0..n).map(|i| span * i as f64 / (n - 1) as f64).collect();
    let (b, rho) = (g.width, 1.25);
    let mut f = g.f0;
    let modes: Vec<Value> = g
        .shapes
        .iter()
        .enumerate()
        .map(|(i, shape)| {
            if i > 0 {
                f *= 1.0 + g.gaps[i - 1];
            }
            let part = |j: usize, c: usize| {
                let own = if j == i && c == i % 3 { 1.0 } else { 0.0 };
                own + g.coupling * shape[j][c]
            };
            let h: Vec<f64> = (0..n).map(|j| part(j, 0)).collect();
            let p: Vec<f64> = (0..n).map(|j| part(j, 1)).collect();
            // twist of the order of a heave of 1 m at the deck's edge
            let a: Vec<f64> = (0..n).map(|j| part(j, 2) * 2.0 / b).collect();
            // trapezoid ∫ (h² + p² + (Bα)²) dx
            let w = span / (n - 1) as f64;
            let s2: f64 = (0..n)
                .map(|j| {
                    let end = if j == 0 || j == n - 1 { 0.5 } else { 1.0 };
                    end * w * (h[j] * h[j] + p[j] * p[j] + b * b * a[j] * a[j])
                })
                .sum();
            json!({
                "name": format!("m{i}"),
                "frequency_hz": f,
                "damping_ratio": 0.005,
                "generalized_mass": g.ratio[i] * rho * b * b * s2,
                "heave": h, "sway": p, "torsion": a,
            })
        })
        .collect();
    let set = match g.quasi {
        None => json!({"theodorsen": {}}),
        Some([cl, cd, cm, dcl, dcd, dcm]) => json!({"quasi_steady": {
            "cl": cl, "cd": cd, "cm": cm, "dcl_dalpha": dcl, "dcd_dalpha": dcd,
            "dcm_dalpha": dcm, "rotation_lag": 0.25}}),
    };
    let (lo, hi) = (g.f0 * b, 6.0 * g.f0 * b);
    json!({
        "deck_width": b,
        "air_density": rho,
        "derivatives": {"deck": set},
        "structure": {"modal": {"stations": stations, "derivatives": "deck", "modes": modes}},
        "wind": {"u_min": lo, "u_max": hi, "u_step": (hi - lo) / 20.0},
    })
}

const GENERATED: u32 = 2000;

/// Generalized masses over ρB²∫|φ|².
fn ratio_range() -> std::ops::Range<f64> {
    10.0..100.0
}

/// Whether the paper's iteration from each mode's own guesses (eqs. 22-23)
/// alone, at the lowest speed, would give some mode a root that is not its
/// own (another mode's, or one that two modes share): the cases that need
/// the eigenvector.
fn naive_loses_a_mode(s: &Swept) -> bool {
    let (sys, u) = (&s.sys, s.speeds[0]);
    let mut eig = EigenSolver::new(sys.m());
    let mut roots = Vec::new();
    for mode in 0..sys.m() {
        let (g1, g2) = sweep::initial_guesses(sys, mode, u);
        let Ok(p) = PkfSolver::new(sys.m()).solve(sys, u, mode, g1, g2) else {
            return true;
        };
        let own = matches!(eig.vector_at(sys, u, p),
            Ok((x, r)) if r <= 1e-7 && dominant(sys, &x) == mode);
        if !own || roots.iter().any(|&q| same_root(p, q)) {
            return true;
        }
        roots.push(p);
    }
    false
}

#[test]
fn generated_close_modes_pkf_is_the_eigen_method_and_no_mode_is_lost() {
    let config = Config {
        cases: GENERATED,
        failure_persistence: None,
        max_shrink_iters: 50,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[24u8; 32]),
    );
    let naive = std::cell::Cell::new(0u32);
    let mixed_modes = std::cell::Cell::new(0u32);
    let result = runner.run(&gen(), |g| {
        let v = generated_case(&g);
        let c = parse_case(&v).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        let s = sweep_both(&c);
        naive.set(naive.get() + u32::from(naive_loses_a_mode(&s)));
        let mixed = own_roots(&s).map_err(TestCaseError::fail)?;
        mixed_modes.set(mixed_modes.get() + mixed as u32);
        let m = merged(&s.pkf);
        prop_assert!(m.is_empty(), "pK-F merged {m:?}");
        pkf_is_eigen(&s).map_err(TestCaseError::fail)?;
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    eprintln!(
        "generated cases the iteration from eqs. 22-23 alone gets wrong: {}; first points with no root dominated by their mode: {}",
        naive.get(),
        mixed_modes.get()
    );
    // the cases exercise the assignment: without it, these would lose a mode
    assert!(naive.get() >= 100, "{} of {GENERATED}", naive.get());
}

/// Every pK-F point of a coarse sweep is the root of the same mode on a
/// sweep 20 times finer by the eigen method, to [`SAME`], at the common
/// speeds: followed speed to speed by its eigenvector (docs/method.md §4
/// step 8), a mode keeps its own branch even where a step of a fifth or a
/// tenth of the range takes the starting values (eqs. 20-23) nearer another
/// mode's root. Without the eigenvector check 11 of the 500 cases at 4
/// steps lost a mode (measured with the check taken out).
#[test]
fn generated_close_modes_on_coarse_steps_keep_their_branches() {
    for (steps, seed) in [(4.0, 4u8), (8.0, 8u8)] {
        let config = Config {
            cases: 500,
            failure_persistence: None,
            max_shrink_iters: 20,
            ..Config::default()
        };
        let mut runner = TestRunner::new_with_rng(
            config,
            TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
        );
        let result = runner.run(&gen(), |g| {
            let v = generated_case(&g);
            let c = parse_case(&v).map_err(|e| TestCaseError::fail(format!("{e}")))?;
            let sys = c.system(&c.structure, None);
            let (lo, hi) = (c.wind.u_min, c.wind.u_max);
            let coarse = sweep::speeds(lo, hi, (hi - lo) / steps);
            let fine = sweep::speeds(lo, hi, (hi - lo) / (20.0 * steps));
            let pkf = sweep::run(&sys, &coarse, &mut PkfSolver::new(sys.m()));
            let eigen = sweep::run(&sys, &fine, &mut EigenSolver::new(sys.m()));
            for (mode, (a, b)) in pkf.curves.iter().zip(&eigen.curves).enumerate() {
                for (&u, &p) in a.velocity.iter().zip(&a.p) {
                    let Some(j) = b.velocity.iter().position(|&w| (w - u).abs() <= 1e-9 * u) else {
                        continue;
                    };
                    let off = (p - b.p[j]).norm() / b.p[j].norm();
                    prop_assert!(
                        off <= SAME,
                        "{steps} steps, mode {mode} at {u} m/s: pK-F {p} vs eigen {} ({off:e})",
                        b.p[j]
                    );
                }
            }
            Ok(())
        });
        if let Err(e) = result {
            panic!("{e}");
        }
    }
}
