//! One flutter analysis from a case: build the generalized system, sweep the
//! wind speed with the chosen solver, locate and refine flutter, evaluate
//! Scanlan's criterion, and collect warnings.

use crate::aero::FlutterSystem;
use crate::case::{parse_case, Case, Structure};
use crate::criterion::scanlan::{self, Outcome};
use crate::derivatives::Source;
use crate::error::{join, Error, ErrorCode};
use crate::result::*;
use crate::solver::flutter::{self, Onset};
use crate::solver::sweep::{self, Sweep};
use crate::solver::{Method, PointFailure, PointSolver};
use crate::structure;
use serde_json::Value;

/// Analyse a case given as JSON; the result document as JSON. Natively on
/// every core ([`available_threads`]), as [`analyze_on`].
pub fn analyze(v: &Value) -> Result<Value, Error> {
    analyze_on(v, available_threads())
}

/// [`analyze`] on up to `threads` threads (the sweep's modes run in
/// parallel, [`sweep::run_threads`]): the same result, bit for bit, for any
/// number of threads. wasm32 always uses one.
pub fn analyze_on(v: &Value, threads: usize) -> Result<Value, Error> {
    let case = parse_case(v)?;
    analyze_checked(&case, &|method, m| method.solver(m), threads).map(|(_, json)| json)
}

/// Analyse a parsed case, natively on every core.
pub fn analyze_case(case: &Case) -> Result<Analysis, Error> {
    analyze_case_on(case, available_threads())
}

/// [`analyze_case`] on up to `threads` threads (same result for any number).
pub fn analyze_case_on(case: &Case, threads: usize) -> Result<Analysis, Error> {
    analyze_checked(case, &|method, m| method.solver(m), threads).map(|(a, _)| a)
}

/// Analyse a parsed case with point solvers made by `make_solver(method, m)`
/// for a structure of m modes (tests use it to inject a failing solver), on
/// one thread.
pub fn analyze_case_with(case: &Case, make_solver: &MakeSolver) -> Result<Analysis, Error> {
    analyze_checked(case, make_solver, 1).map(|(a, _)| a)
}

/// The cores of this machine (`std::thread::available_parallelism`), 1 when
/// unknown.
#[cfg(not(target_arch = "wasm32"))]
pub fn available_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// One: wasm32-unknown-unknown has no threads.
#[cfg(target_arch = "wasm32")]
pub fn available_threads() -> usize {
    1
}

/// Makes the point solver of a structure: `(method, number of modes)`.
pub type MakeSolver = dyn Fn(Method, usize) -> Box<dyn PointSolver>;

/// The analysis and its result document (built once: the finiteness check
/// needs it anyway).
fn analyze_checked(
    case: &Case,
    make_solver: &MakeSolver,
    threads: usize,
) -> Result<(Analysis, Value), Error> {
    let speeds = sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let mut warnings = Vec::new();
    let main = analyze_structure(
        case,
        &case.structure,
        None,
        &speeds,
        &mut warnings,
        "",
        make_solver,
        threads,
    );
    let profile = (!case.incidence.is_empty()).then(|| {
        case.incidence
            .iter()
            .enumerate()
            .map(|(i, inc)| {
                let label = format!("angle {}°: ", inc.angle_deg);
                let mut w = Vec::new();
                let r = analyze_structure(
                    case,
                    &case.structure,
                    Some(inc.set),
                    &speeds,
                    &mut w,
                    &label,
                    make_solver,
                    threads,
                );
                for mut x in w {
                    x.path.get_or_insert_with(|| join("/incidence", i));
                    warnings.push(x);
                }
                ProfilePoint {
                    angle_deg: inc.angle_deg,
                    derivatives: case.set_names[inc.set].clone(),
                    margin: case
                        .design_speed
                        .zip(r.flutter.as_ref())
                        .map(|(d, f)| f.velocity_m_s / d),
                    flutter: r.flutter,
                    scanlan: r.scanlan,
                }
            })
            .collect::<Vec<_>>()
    });
    let stages = (!case.stages.is_empty()).then(|| {
        case.stages
            .iter()
            .map(|st| {
                let label = format!("stage {}: ", st.name);
                StageResult {
                    name: st.name.clone(),
                    result: analyze_structure(
                        case,
                        &st.structure,
                        None,
                        &speeds,
                        &mut warnings,
                        &label,
                        make_solver,
                        threads,
                    ),
                }
            })
            .collect::<Vec<_>>()
    });
    let lowest = main
        .flutter
        .iter()
        .chain(profile.iter().flatten().filter_map(|p| p.flutter.as_ref()))
        .map(|f| f.velocity_m_s)
        .fold(f64::INFINITY, f64::min);
    let margin = case
        .design_speed
        .filter(|_| lowest.is_finite())
        .map(|d| lowest / d);
    let main_point = main
        .flutter
        .as_ref()
        .map(|f| (f.velocity_m_s, f.reduced_frequency));
    let uncertainty = crate::uncertainty::for_case(case, main_point);
    let analysis = Analysis {
        name: case.name.clone(),
        method: case.method.as_str(),
        derivative_convention: case.convention.map(|c| c.as_str()),
        air_density: case.air_density,
        deck_width: case.deck_width,
        wind_m_s: [case.wind.u_min, case.wind.u_max, case.wind.u_step],
        main,
        profile,
        design_speed_m_s: case.design_speed,
        margin,
        stages,
        structure_modes: case.structure_modes.as_ref().map(|m| m.to_json()),
        uncertainty,
        warnings,
        version: env!("CARGO_PKG_VERSION"),
    };
    let json = check_finite(&analysis)?;
    Ok((analysis, json))
}

/// Last line of defence: a result never carries NaN or infinity. Returns the
/// result document.
fn check_finite(a: &Analysis) -> Result<Value, Error> {
    /// Whether some number is not finite; cheap (no path strings), so that
    /// the path is only built, by `walk`, when there is one to report.
    fn any_bad(v: &Value) -> bool {
        match v {
            Value::Number(n) => !n.as_f64().is_some_and(f64::is_finite),
            Value::Array(a) => a.iter().any(any_bad),
            Value::Object(o) => o.values().any(any_bad),
            _ => false,
        }
    }
    fn walk(v: &Value, path: &str) -> Option<String> {
        match v {
            Value::Null => None,
            Value::Number(n) if n.as_f64().is_some_and(f64::is_finite) => None,
            Value::Number(_) => Some(path.to_string()),
            Value::Array(a) => a
                .iter()
                .enumerate()
                .find_map(|(i, x)| walk(x, &join(path, i))),
            Value::Object(o) => o.iter().find_map(|(k, x)| walk(x, &join(path, k))),
            _ => None,
        }
    }
    // serde_json turns non-finite floats into null, so check the raw curves too
    let bad = a.main.modes.iter().any(|m| {
        let c = &m.curve;
        c.delta
            .iter()
            .chain(&c.frequency_hz)
            .chain(&c.damping_ratio)
            .any(|x| !x.is_finite())
    });
    let json = a.to_json();
    let found = if any_bad(&json) {
        walk(&json, "")
    } else {
        None
    };
    match found {
        Some(path) => Err(Error::one(
            ErrorCode::NoConvergence,
            path,
            "the computation produced a non-finite number; please report this case",
        )),
        None if bad => Err(Error::one(
            ErrorCode::NoConvergence,
            "/modes",
            "the computation produced a non-finite number; please report this case",
        )),
        None => Ok(json),
    }
}

fn warn(code: &'static str, message: String) -> Warning {
    Warning {
        code,
        message,
        path: None,
        velocity_m_s: None,
        mode: None,
    }
}

#[allow(clippy::too_many_arguments)]
fn analyze_structure(
    case: &Case,
    structure_: &Structure,
    set_override: Option<usize>,
    speeds: &[f64],
    warnings: &mut Vec<Warning>,
    label: &str,
    make_solver: &MakeSolver,
    threads: usize,
) -> StructureResult {
    let sys = structure::build(case, structure_, set_override);
    let mut solver = make_solver(case.method, sys.m());
    let sw = sweep::run_threads(&sys, speeds, solver.as_mut(), threads);
    let (onset, crossings) = flutter::locate_with_crossings(&sys, &sw, solver.as_mut());
    // profile angles report no modes, so their other modes are not refined
    let curves_shown = set_override.is_none();
    let crossings = if curves_shown {
        flutter::mode_onsets(&sys, &sw, solver.as_mut(), crossings)
    } else {
        crossings
    };
    let divergence = first_divergence(&sw, case.wind.u_min);
    let u_max = *speeds.last().unwrap_or(&case.wind.u_max);
    let flutter = match onset {
        Onset::Flutter(fp) => {
            let f = flutter::frequency_hz(&sys, fp.velocity, fp.p);
            let k = fp.p.im;
            for set in extrapolated_sets(&sys, k) {
                let mut w = warn(
                    "flutter_extrapolated",
                    format!(
                        "{label}the flutter point (U/(NB) = {:.3}) lies outside the reduced-velocity range of derivative set \"{}\"; its derivatives there are linear extrapolations",
                        2.0 * std::f64::consts::PI / k,
                        sys.set_names[set]
                    ),
                );
                w.path = Some(join(&join("/derivatives", &sys.set_names[set]), "table"));
                w.velocity_m_s = Some(fp.velocity);
                warnings.push(w);
            }
            Some(Flutter {
                velocity_m_s: fp.velocity,
                velocity_km_h: km_h(fp.velocity),
                frequency_hz: f,
                reduced_velocity: 2.0 * std::f64::consts::PI / k,
                reduced_frequency: k,
                mode: sys.modes[fp.mode].name.clone(),
                kind: fp.kind.as_str(),
                mechanism: crate::mechanism::compute(&sys, structure_, fp.velocity, k),
            })
        }
        Onset::UnstableAtStart {
            mode,
            velocity,
            delta,
        } => {
            let mut w = warn(
                "unstable_at_lowest_speed",
                format!(
                    "{label}mode \"{}\" is already unstable (δ = {delta:.4}) at the lowest speed {velocity:.3} m/s ({:.2} km/h): flutter lies below the range; lower wind.u_min",
                    sys.modes[mode].name,
                    km_h(velocity)
                ),
            );
            w.path = Some("/wind/u_min".into());
            w.velocity_m_s = Some(velocity);
            w.mode = Some(sys.modes[mode].name.clone());
            warnings.push(w);
            None
        }
        Onset::Stable => {
            let converged: usize = sw.curves.iter().map(|c| c.p.len()).sum();
            let (stable_to, message) = if let Some((mode, u, before)) = divergence {
                let name = &sys.modes[mode].name;
                (
                    before,
                    format!(
                        "{label}no flutter in the range, but the frequency of mode \"{name}\" falls to zero at {u:.3} m/s (static divergence): the deck is stable only up to {before:.3} m/s ({:.2} km/h), the last speed before",
                        km_h(before)
                    ),
                )
            } else if converged == 0 {
                (
                    case.wind.u_min,
                    format!("{label}no flutter found, but no point of the sweep converged ({} points did not converge): the result says nothing about stability", sw.failures.len()),
                )
            } else if !sw.failures.is_empty() {
                (
                    u_max,
                    format!(
                        "{label}no flutter found in the range: δ < 0 at every converged point up to {u_max:.3} m/s ({:.2} km/h), but {} points did not converge (see the other warnings)",
                        km_h(u_max),
                        sw.failures.len()
                    ),
                )
            } else {
                (
                    u_max,
                    format!(
                        "{label}no flutter in the range: every computed mode stays stable up to {u_max:.3} m/s ({:.2} km/h)",
                        km_h(u_max)
                    ),
                )
            };
            let mut w = warn("no_flutter_in_range", message);
            w.path = Some("/wind/u_max".into());
            w.velocity_m_s = Some(stable_to);
            warnings.push(w);
            None
        }
    };
    if let Some((mode, u, before)) = divergence {
        let name = &sys.modes[mode].name;
        let below = match &flutter {
            Some(f) if f.velocity_m_s > u => format!(
                ", below the flutter speed {:.3} m/s: divergence comes first",
                f.velocity_m_s
            ),
            _ => String::new(),
        };
        let mut w = warn(
            "static_divergence",
            format!("{label}static divergence: the frequency of mode \"{name}\" falls to zero between {before:.3} and {u:.3} m/s ({:.2} km/h){below}; the aerodynamic stiffness (e.g. a large positive A3*) cancels the structural stiffness there", km_h(u)),
        );
        w.velocity_m_s = Some(u);
        w.mode = Some(name.clone());
        warnings.push(w);
    }
    // profile angles report no curves, so extrapolation along curves that are
    // not shown is not reported (flutter_extrapolated still is)
    sweep_warnings(&sys, &sw, case.method, warnings, label, curves_shown);
    let modes = sys
        .modes
        .iter()
        .zip(&sw.curves)
        .zip(&crossings)
        .map(|((md, c), crossing)| ModeResult {
            name: md.name.clone(),
            natural_frequency_hz: md.frequency_hz,
            mechanical_damping_ratio: md.damping_ratio,
            generalized_mass: md.generalized_mass,
            onset: crossing.map(|(u, p)| ModeOnset {
                velocity_m_s: u,
                velocity_km_h: km_h(u),
                frequency_hz: flutter::frequency_hz(&sys, u, p),
            }),
            curve: Curve {
                velocity_m_s: c.velocity.clone(),
                delta: c.p.iter().map(|p| flutter::delta(*p)).collect(),
                damping_ratio: c.p.iter().map(|p| flutter::damping_ratio(*p)).collect(),
                frequency_hz: c
                    .velocity
                    .iter()
                    .zip(&c.p)
                    .map(|(u, p)| flutter::frequency_hz(&sys, *u, *p))
                    .collect(),
            },
        })
        .collect();
    let scanlan = (0..sys.m())
        .map(|i| match scanlan::single_mode(&sys, i, speeds) {
            Outcome::Flutter(s) => Some(Scanlan {
                mode: sys.modes[i].name.clone(),
                velocity_m_s: s.velocity,
                velocity_km_h: km_h(s.velocity),
                frequency_hz: s.frequency_hz,
            }),
            Outcome::BelowRange => {
                let mut w = warn("scanlan_below_range", format!("{label}Scanlan's criterion finds mode \"{}\" already unstable at the lowest speed", sys.modes[i].name));
                w.mode = Some(sys.modes[i].name.clone());
                warnings.push(w);
                None
            }
            Outcome::Divergence { velocity } => {
                let mut w = warn("scanlan_divergence", format!("{label}Scanlan's criterion: the stiffness of mode \"{}\" vanishes at about {velocity:.3} m/s (static divergence) before any damping-driven flutter", sys.modes[i].name));
                w.mode = Some(sys.modes[i].name.clone());
                w.velocity_m_s = Some(velocity);
                warnings.push(w);
                None
            }
            Outcome::None => None,
        })
        .collect();
    StructureResult {
        flutter,
        modes,
        scanlan,
    }
}

/// The lowest speed at which some mode's frequency collapsed (static
/// divergence): (mode, that speed, the mode's last converged speed before it).
fn first_divergence(sw: &Sweep, u_min: f64) -> Option<(usize, f64, f64)> {
    let f = sw
        .failures
        .iter()
        .filter(|f| f.reason == PointFailure::FrequencyCollapsed)
        .min_by(|a, b| a.velocity.total_cmp(&b.velocity))?;
    let before = sw.curves[f.mode]
        .velocity
        .iter()
        .copied()
        .filter(|u| *u < f.velocity)
        .fold(u_min, f64::max);
    Some((f.mode, f.velocity, before))
}

/// Table sets extrapolated at reduced frequency K (per group width).
fn extrapolated_sets(sys: &FlutterSystem, k: f64) -> Vec<usize> {
    let mut out = Vec::new();
    note_extrapolated(sys, k, &mut out);
    out
}

/// Whether some table set is extrapolated at K; adds each such set to `found`
/// once (no allocation once they are all there: called at every curve point).
fn note_extrapolated(sys: &FlutterSystem, k: f64, found: &mut Vec<usize>) -> bool {
    let mut any = false;
    for g in &sys.groups {
        if let Source::Table(t) = &sys.sets[g.set] {
            let vr = 2.0 * std::f64::consts::PI / (k * g.width / sys.b);
            let (lo, hi) = t.range();
            if vr < lo || vr > hi {
                any = true;
                if !found.contains(&g.set) {
                    found.push(g.set);
                }
            }
        }
    }
    any
}

fn sweep_warnings(
    sys: &FlutterSystem,
    sw: &Sweep,
    method: Method,
    warnings: &mut Vec<Warning>,
    label: &str,
    curves_shown: bool,
) {
    const MAX_LISTED: usize = 10;
    for (n, f) in sw.failures.iter().enumerate() {
        if n == MAX_LISTED {
            warnings.push(warn(
                "no_convergence",
                format!(
                    "{label}{} more points did not converge",
                    sw.failures.len() - MAX_LISTED
                ),
            ));
            break;
        }
        let name = &sys.modes[f.mode].name;
        let (code, msg) = match f.reason {
            PointFailure::NoConvergence { iterations } => (
                "no_convergence",
                format!("{label}mode \"{name}\" did not converge at {:.3} m/s ({iterations} iterations); the point is left out of its curve and the sweep goes on", f.velocity),
            ),
            PointFailure::FrequencyCollapsed => (
                "frequency_collapsed",
                format!("{label}the frequency of mode \"{name}\" fell to zero at {:.3} m/s: static divergence, or derivatives that remove all stiffness; the point is left out", f.velocity),
            ),
        };
        let mut w = warn(code, msg);
        w.velocity_m_s = Some(f.velocity);
        w.mode = Some(name.clone());
        warnings.push(w);
    }
    // extrapolation along the curves
    let mut n_extra = 0usize;
    let mut total = 0usize;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut sets = Vec::new();
    for c in sw.curves.iter().filter(|_| curves_shown) {
        for (u, p) in c.velocity.iter().zip(&c.p) {
            total += 1;
            if note_extrapolated(sys, p.im, &mut sets) {
                n_extra += 1;
                lo = lo.min(*u);
                hi = hi.max(*u);
            }
        }
    }
    if n_extra > 0 {
        let names: Vec<String> = sets
            .iter()
            .map(|&s| format!("\"{}\"", sys.set_names[s]))
            .collect();
        let mut w = warn(
            "curve_extrapolated",
            format!("{label}derivative tables ({}) were extrapolated linearly at {n_extra} of {total} computed points (speeds {lo:.2} to {hi:.2} m/s); the curves there rest on extrapolated derivatives", names.join(", ")),
        );
        w.path = Some(join(
            &join("/derivatives", &sys.set_names[sets[0]]),
            "table",
        ));
        warnings.push(w);
    }
    // pK-F cannot tell modes apart once their roots coincide (paper, Table 3 case)
    if method == Method::Pkf {
        'outer: for i in 0..sw.curves.len() {
            for j in i + 1..sw.curves.len() {
                let (ci, cj) = (&sw.curves[i], &sw.curves[j]);
                for (a, &ka) in ci.index.iter().enumerate() {
                    if let Ok(b) = cj.index.binary_search(&ka) {
                        let (pa, pb) = (ci.p[a], cj.p[b]);
                        if (pa - pb).norm() <= 1e-6 * pa.norm() {
                            let mut w = warn(
                                "modes_merged",
                                format!("{label}modes \"{}\" and \"{}\" converged to the same root from {:.3} m/s on; the pK-F iteration cannot tell them apart there (try method \"eigen\")", sys.modes[i].name, sys.modes[j].name, ci.velocity[a]),
                            );
                            w.velocity_m_s = Some(ci.velocity[a]);
                            warnings.push(w);
                            continue 'outer;
                        }
                    }
                }
            }
        }
    }
}
