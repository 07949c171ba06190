//! One flutter analysis from a case: build the generalized system, sweep the
//! wind speed with the chosen solver, locate and refine flutter, evaluate
//! Scanlan's criterion, and collect warnings.
//!
//! This module is *the* route to an analysis: [`analyze`] (JSON in, result
//! JSON out) and [`analyze_case`] (a parsed case in, the typed result out),
//! each also on a chosen number of threads; [`sensitivity`] and
//! [`sensitivity_of_case`] (on a chosen number of threads:
//! [`sensitivity_of_case_on`]) are the analysis with the sensitivities of
//! its flutter point ([`crate::sensitivity::at_flutter`]). `pkflutter::analyze`,
//! `pkflutter::analyze_case` and `pkflutter::api::analyze` are re-exports of
//! these same functions; `api::text::analyze` is [`analyze`] on JSON text.
//!
//! Each structure of a case (the main one, each angle of incidence, each
//! stage) is a `solve::StructureJob`: `solve` solves it, `findings` and
//! [`warnings`] say what the solution means (every warning's code and text
//! is in [`warnings`]), and `assemble` writes the result document.

mod assemble;
mod findings;
mod governing;
mod solve;
pub mod warnings;

use crate::case::{parse_case, Case};
use crate::error::Error;
use crate::result::{Analysis, StageResult};
use crate::sensitivity::{at_flutter, Sensitivity};
use serde_json::Value;
use solve::StructureJob;

pub use solve::MakeSolver;

/// Analyse a case given as JSON; the result document as JSON. Natively on
/// every core ([`available_threads`]), as [`analyze_on`].
pub fn analyze(v: &Value) -> Result<Value, Error> {
    analyze_on(v, available_threads())
}

/// [`analyze`] on up to `threads` threads (the sweep's modes and Scanlan's
/// criterion per mode run in parallel, [`crate::solver::sweep::run_threads_beside`]):
/// the same result, bit for bit, for any number of threads. wasm32 always
/// uses one.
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

/// [`analyze_case_on`] and the result document
/// ([`Analysis::to_json`](crate::result::Analysis::to_json)), built once:
/// the analysis builds it anyway to check that every number is finite, so
/// a caller that prints the JSON (the CLI) need not build it again.
pub fn analyze_case_document_on(case: &Case, threads: usize) -> Result<(Analysis, Value), Error> {
    analyze_checked(case, &|method, m| method.solver(m), threads)
}

/// Analyse a parsed case with point solvers made by `make_solver(method, m)`
/// for a structure of m modes (tests use it to inject a failing solver), on
/// one thread.
pub fn analyze_case_with(case: &Case, make_solver: &MakeSolver) -> Result<Analysis, Error> {
    analyze_checked(case, make_solver, 1).map(|(a, _)| a)
}

/// The main structure's flutter point (U_f in m/s, K) alone: the point of
/// [`analyze_case_on`]'s `flutter`, bit for bit, without the profile
/// angles, stages and Monte Carlo samples of the whole analysis; `None`
/// without one. The first-order uncertainty estimate is taken there
/// ([`crate::uncertainty::fosm::of_case`], `api::uncertainty_fosm`).
pub fn main_flutter_point_on(case: &Case, threads: usize) -> Option<(f64, f64)> {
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

/// The result document of the case given as JSON, with its `sensitivity`
/// (null, and a warning, when there is no flutter point to differentiate).
pub fn sensitivity(input: &Value) -> Result<Value, Error> {
    let case = parse_case(input)?;
    sensitivity_of_case(&case, input).map(|(doc, _)| doc)
}

/// [`sensitivity`] of a case already parsed from `input` (the JSON it was
/// read from: which widths and masses are given there, rather than taken
/// by default, decides what the deck width and the masses per length move,
/// and the values are reported as written). Returns the result document
/// (with `sensitivity`) and the sensitivities themselves. Natively on every
/// core, as [`sensitivity_of_case_on`].
pub fn sensitivity_of_case(
    case: &Case,
    input: &Value,
) -> Result<(Value, Option<Sensitivity>), Error> {
    sensitivity_of_case_on(case, input, available_threads())
}

/// [`sensitivity_of_case`] with the analysis on up to `threads` threads
/// (the differentiation at the flutter point runs on the calling thread):
/// the same result, bit for bit, for any number of threads.
pub fn sensitivity_of_case_on(
    case: &Case,
    input: &Value,
    threads: usize,
) -> Result<(Value, Option<Sensitivity>), Error> {
    let mut analysis = analyze_case_on(case, threads)?;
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

/// The analysis and its result document (built once: the finiteness check
/// needs it anyway).
fn analyze_checked(
    case: &Case,
    make_solver: &MakeSolver,
    threads: usize,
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
    let analysis = assemble::analysis(case, main, profile, stages, &standings, warnings);
    // last line of defence: a result never carries NaN or infinity; checked
    // on the typed result (serde_json::to_value would write it as null), an
    // error at the pointer of the first one
    let json = crate::finite_value::finite_document(&analysis, "")?;
    Ok((analysis, json))
}
