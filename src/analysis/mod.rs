//! One flutter analysis from a case: build the generalized system, sweep the
//! wind speed with the chosen solver, locate and refine flutter, evaluate
//! Scanlan's criterion, and collect warnings.
//!
//! This module is *the* route to an analysis: [`analyze`] takes a parsed
//! case and the run's [`Options`] (threads, method, time guard) and returns
//! the typed result with its JSON document. [`add_sensitivity`] then
//! differentiates the flutter point it found
//! ([`crate::sensitivity::at_flutter`]). `pkflutter::api` holds the same on
//! JSON ([`crate::api::analyze`], [`crate::api::sensitivity`]) for the
//! command-line program and the WebAssembly binding.
//!
//! Each structure of a case (the main one, each angle of incidence, each
//! stage) is a `solve::StructureJob`: `solve` solves it, `findings` and
//! [`warnings`] say what the solution means (every warning's code and text
//! is in [`warnings`]), and `assemble` writes the result document.

mod assemble;
mod findings;
mod governing;
mod options;
pub mod run_size;
mod solve;
pub mod solve_for;
pub mod warnings;

use crate::case::Case;
use crate::error::Error;
use crate::result::{Analysis, StageResult};
use crate::sensitivity::{at_flutter, Sensitivity};
use crate::solver::first_crossing::FirstCrossing;
use serde_json::Value;
use solve::StructureJob;

pub use options::{available_threads, Options, MAX_THREADS, PAGE_RUN_SECONDS};
pub use solve::MakeSolver;

/// A finished analysis: the typed result and its JSON document (built once:
/// the analysis builds it anyway to check that every number is finite).
#[derive(Debug, Clone)]
pub struct Analyzed {
    pub analysis: Analysis,
    pub document: Value,
}

/// Analyse a parsed case: the main structure, each angle of incidence, each
/// stage and the Monte Carlo samples, on `options`' threads with its method
/// (the case's by default), after its time guard. The same result, bit for
/// bit, for any number of threads.
pub fn analyze(case: &Case, options: &Options) -> Result<Analyzed, Error> {
    let samples = options.monte_carlo_samples.as_deref();
    if let Some(limit) = options.max_run_seconds {
        run_size::check(case, limit, samples.is_none())?;
    }
    let solvers: &MakeSolver = &|method, m| method.solver(m);
    let threads = options.thread_count();
    let (analysis, document) = match options.method {
        Some(method) if method != case.method => {
            let case = Case {
                method,
                ..case.clone()
            };
            analyze_checked(&case, solvers, threads, samples)?
        }
        _ => analyze_checked(case, solvers, threads, samples)?,
    };
    Ok(Analyzed { analysis, document })
}

/// [`analyze`] with point solvers made by `make_solver(method, m)` for a
/// structure of m modes, on one thread, without time guard: test support
/// (tests inject a failing solver, benchmarks count instructions), built
/// only with the `oracle` feature.
#[cfg(feature = "oracle")]
pub fn analyze_with_solvers(case: &Case, make_solver: &MakeSolver) -> Result<Analysis, Error> {
    analyze_checked(case, make_solver, 1, None).map(|(a, _)| a)
}

/// The main structure's flutter point (U_f in m/s, K) alone: the point of
/// [`analyze`]'s `flutter`, bit for bit, without the profile angles, stages
/// and Monte Carlo samples of the whole analysis; `None` without one. The
/// first-order uncertainty estimate is taken there
/// ([`crate::uncertainty::fosm::of_case`], `api::uncertainty_fosm`).
pub(crate) fn main_flutter_point_on(case: &Case, threads: usize) -> Option<(f64, f64)> {
    let speeds = crate::solver::sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let job = StructureJob {
        case,
        structure: &case.structure,
        set_override: None,
        speeds: &speeds,
        make_solver: &|method, m| method.solver(m),
        threads,
        label: String::new(),
    };
    let solved = solve::solve(&job);
    assemble::structure_result(&job, &solved)
        .flutter
        .map(|f| (f.velocity_m_s, f.reduced_frequency))
}

/// The sensitivities of the main structure's flutter point of `analysis`
/// (of `case`, read from `input`: which widths and masses are written there,
/// rather than taken by default, decides what the deck width and the masses
/// per length move, and the values are reported as written). Returns the
/// result document with `sensitivity` (null, and a warning, when there is
/// no flutter point to differentiate) and the sensitivities themselves.
/// Runs on the calling thread.
pub fn add_sensitivity(
    case: &Case,
    input: &Value,
    mut analysis: Analysis,
) -> Result<(Value, Option<Sensitivity>), Error> {
    let outcome = match &analysis.main.flutter {
        None => Err(warnings::NO_FLUTTER_TO_DIFFERENTIATE.to_string()),
        Some(f) => at_flutter(case, input, f.velocity_m_s, f.reduced_frequency),
    };
    let s = match outcome {
        Ok(s) => Some(s),
        Err(message) => {
            let at = analysis.main.flutter.as_ref().map(|f| f.velocity_m_s);
            analysis
                .warnings
                .push(warnings::sensitivity_unavailable(message, at));
            None
        }
    };
    let mut doc = analysis.to_json();
    if let Value::Object(o) = &mut doc {
        o.insert(
            "sensitivity".into(),
            crate::finite_value::finite_document(&s, "/sensitivity")?,
        );
    }
    Ok((doc, s))
}

/// The analysis and its result document (built once: the finiteness check
/// needs it anyway).
fn analyze_checked(
    case: &Case,
    make_solver: &MakeSolver,
    threads: usize,
    samples: Option<&[FirstCrossing]>,
) -> Result<(Analysis, Value), Error> {
    let speeds = crate::solver::sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step);
    let job = |structure, set_override, label: String| StructureJob {
        case,
        structure,
        set_override,
        speeds: &speeds,
        make_solver,
        threads,
        label,
    };
    let mut warnings = Vec::new();
    // each structure's result, and what its sweep showed for the verdict
    let mut standings = Vec::new();
    let mut run = |job: StructureJob, out: &mut Vec<_>| {
        let solved = solve::solve(&job);
        out.extend(warnings::for_structure(&job, &solved));
        standings.push(governing::standing(&job, &solved));
        assemble::structure_result(&job, &solved)
    };
    let main = run(job(&case.structure, None, String::new()), &mut warnings);
    let profile = (!case.incidence.is_empty()).then(|| {
        case.incidence
            .iter()
            .enumerate()
            .map(|(i, inc)| {
                let label = format!("angle {}°: ", inc.angle_deg);
                let mut own = Vec::new();
                let r = run(job(&case.structure, Some(inc.set), label), &mut own);
                warnings.extend(own.into_iter().map(|w| warnings::at_incidence(w, i)));
                assemble::profile_point(case, inc, r)
            })
            .collect::<Vec<_>>()
    });
    let stages = (!case.stages.is_empty()).then(|| {
        case.stages
            .iter()
            .map(|st| StageResult {
                name: st.name.clone(),
                result: run(
                    job(&st.structure, None, format!("stage {}: ", st.name)),
                    &mut warnings,
                ),
            })
            .collect::<Vec<_>>()
    });
    let analysis = assemble::analysis(case, main, profile, stages, &standings, warnings, samples);
    // last line of defence: a result never carries NaN or infinity; checked
    // on the typed result (serde_json::to_value would write it as null), an
    // error at the pointer of the first one
    let json = crate::finite_value::finite_document(&analysis, "")?;
    Ok((analysis, json))
}
