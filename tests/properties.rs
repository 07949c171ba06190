//! Property tests with a fixed seed (reproducible): generated and mutated
//! cases and random text never panic, always give a result or a structured
//! error, never a NaN or infinity; results do not depend on the order of the
//! modes nor on the convention the derivative table is written in.
//!
//! Counts (cases per test) are in the constants below; together well over
//! 100 000 cases in release mode (about 45 s on 2 cores), 10 000 in a debug
//! build.

mod common;

use pkflutter::api;
use pkflutter::case::{parse_case, parse_case_text, Case};
use pkflutter::error::{Error, ErrorCode};
use pkflutter::io::table_text::{table_from_text, TableTextOptions};
use pkflutter::result::{Analysis, Curve, StructureResult};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use serde_json::{json, Map, Value};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// 100 000 in the release run of the test command (about 45 s on 2 cores),
/// fewer in a debug build.
const MUTATED_CASES: u32 = if cfg!(debug_assertions) {
    4000
} else {
    100_000
};
const CASE_TEXTS: u32 = 2000;
const TABLE_TEXTS: u32 = 2500;
const PERMUTATIONS: u32 = 800;
const CONVENTIONS: u32 = 800;

fn runner(cases: u32) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 200,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[7u8; 32]))
}

fn run<S: Strategy>(cases: u32, strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>)
where
    S::Value: std::fmt::Debug,
{
    if let Err(e) = runner(cases).run(&strategy, test) {
        panic!("{e}");
    }
}

// ---- checks ------------------------------------------------------------------

/// A structured error: at least one problem, each with a pointer and a
/// message.
fn check_error(e: &Error, table: bool) -> Result<(), TestCaseError> {
    prop_assert!(!e.problems.is_empty());
    for p in &e.problems {
        prop_assert!(!p.message.trim().is_empty(), "empty message: {p:?}");
        prop_assert!(
            p.path.is_empty() || p.path.starts_with('/'),
            "path {:?}",
            p.path
        );
        if table {
            prop_assert_eq!(p.code, ErrorCode::InvalidTable);
        }
    }
    Ok(())
}

fn finite(x: f64, what: &str) -> Result<(), TestCaseError> {
    prop_assert!(x.is_finite(), "{what} = {x}");
    Ok(())
}

fn check_curve(c: &Curve) -> Result<(), TestCaseError> {
    let n = c.velocity_m_s.len();
    prop_assert!(c.delta.len() == n && c.damping_ratio.len() == n && c.frequency_hz.len() == n);
    for x in c
        .velocity_m_s
        .iter()
        .chain(&c.delta)
        .chain(&c.damping_ratio)
        .chain(&c.frequency_hz)
    {
        finite(*x, "curve value")?;
    }
    Ok(())
}

fn check_structure(r: &StructureResult) -> Result<(), TestCaseError> {
    if let Some(f) = &r.flutter {
        for x in [
            f.velocity_m_s,
            f.velocity_km_h,
            f.frequency_hz,
            f.reduced_velocity,
            f.reduced_frequency,
        ] {
            finite(x, "flutter")?;
        }
        prop_assert!(f.velocity_m_s > 0.0);
    }
    for m in &r.modes {
        finite(m.natural_frequency_hz, "natural frequency")?;
        finite(m.mechanical_damping_ratio, "damping")?;
        finite(m.generalized_mass, "generalized mass")?;
        check_curve(&m.curve)?;
    }
    for s in r.scanlan.iter().flatten() {
        for x in [s.velocity_m_s, s.velocity_km_h, s.frequency_hz] {
            finite(x, "scanlan")?;
        }
    }
    prop_assert_eq!(r.scanlan.len(), r.modes.len());
    Ok(())
}

/// Every number of the result, in the structs (serde_json would turn a NaN
/// into null) and in the JSON.
fn check_analysis(a: &Analysis) -> Result<(), TestCaseError> {
    check_structure(&a.main)?;
    for p in a.profile.iter().flatten() {
        finite(p.angle_deg, "angle")?;
        if let Some(f) = &p.flutter {
            finite(f.velocity_m_s, "profile flutter")?;
            finite(f.frequency_hz, "profile flutter")?;
        }
        if let Some(m) = p.margin {
            finite(m, "profile margin")?;
        }
    }
    for s in a.stages.iter().flatten() {
        check_structure(&s.result)?;
    }
    for x in a
        .wind_m_s
        .iter()
        .chain(a.design_speed_m_s.iter())
        .chain(a.margin.iter())
    {
        finite(*x, "top-level")?;
    }
    for w in &a.warnings {
        prop_assert!(!w.message.is_empty());
        if let Some(u) = w.velocity_m_s {
            finite(u, "warning speed")?;
        }
    }
    // on the typed result: to_json's serde_json::to_value would have
    // written a non-finite number as null, where no walk can find it
    match pkflutter::finite_value::to_finite_value(a) {
        Ok(_) => Ok(()),
        Err(e) => Err(TestCaseError::fail(format!("{e}"))),
    }
}

/// Work of a run in point solves (speeds × modes over every structure).
fn work(c: &Case) -> usize {
    let n = pkflutter::solver::sweep::speeds(c.wind.u_min, c.wind.u_max, c.wind.u_step).len();
    let m = c.structure.mode_count();
    // a Monte Carlo run repeats the main structure's sweep once per sample
    let samples = c.uncertainty.as_ref().map_or(0, |u| u.samples);
    n * (m * (1 + c.incidence.len() + samples)
        + c.stages
            .iter()
            .map(|s| s.structure.mode_count())
            .sum::<usize>())
}

static ANALYSED: AtomicUsize = AtomicUsize::new(0);
static REJECTED: AtomicUsize = AtomicUsize::new(0);
static SKIPPED: AtomicUsize = AtomicUsize::new(0);
static WITH_FAILURES: AtomicUsize = AtomicUsize::new(0);

/// Parse, and analyse when the run is small; check whatever comes out.
fn parse_and_analyse(v: &Value) -> Result<(), TestCaseError> {
    let parsed = parse_case(v);
    let problems = api::validate(v);
    match parsed {
        Err(e) => {
            prop_assert_eq!(&problems, &e.problems);
            REJECTED.fetch_add(1, Relaxed);
            check_error(&e, false)
        }
        Ok(c) => {
            prop_assert!(problems.is_empty());
            if work(&c) > 3000 {
                SKIPPED.fetch_add(1, Relaxed);
                return Ok(());
            }
            ANALYSED.fetch_add(1, Relaxed);
            match pkflutter::analyze(&c, &Default::default()).map(|r| r.analysis) {
                Ok(a) => check_analysis(&a),
                Err(e) => {
                    // a valid case never ends in a non-finite number (issue
                    // 14: u_min = 1e-308 did): its ranges must prevent it
                    prop_assert!(
                        e.problems
                            .iter()
                            .all(|p| p.code != ErrorCode::NoConvergence),
                        "a valid case failed: {e}"
                    );
                    check_error(&e, false)
                }
            }
        }
    }
}

// ---- base cases --------------------------------------------------------------

/// The examples and test cases, with a coarse wind range (about 12 speeds).
fn bases() -> Vec<Value> {
    let mut out = Vec::new();
    for dir in ["examples", "tests/data/validation", "tests/js/cases"] {
        for f in common::json_files(dir) {
            let mut v: Value = common::load(&f);
            let (lo, hi) = (v["wind"]["u_min"].as_f64(), v["wind"]["u_max"].as_f64());
            if let (Some(lo), Some(hi)) = (lo, hi) {
                if hi > lo {
                    v["wind"]["u_step"] = json!((hi - lo) / 12.0);
                }
            }
            // a few Monte Carlo samples: the block is read and run under
            // mutation, at the cost of a few analyses
            if v["uncertainty"].is_object() {
                v["uncertainty"]["samples"] = json!(3);
            }
            out.push(v);
        }
    }
    assert!(out.len() >= 8);
    out
}

// ---- mutations -----------------------------------------------------------------

/// Every JSON pointer in a document (as token lists), the root excluded.
fn pointers(v: &Value, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                prefix.push(k.clone());
                out.push(prefix.clone());
                pointers(x, prefix, out);
                prefix.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                prefix.push(i.to_string());
                out.push(prefix.clone());
                pointers(x, prefix, out);
                prefix.pop();
            }
        }
        _ => {}
    }
}

fn parent_mut<'a>(v: &'a mut Value, tokens: &[String]) -> Option<&'a mut Value> {
    let mut cur = v;
    for t in tokens {
        cur = match cur {
            Value::Object(o) => o.get_mut(t)?,
            Value::Array(a) => a.get_mut(t.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    Some(cur)
}

/// One mutation, from raw random numbers: where (`at`), what (`op`) and a
/// value to use (`x`, `n`).
#[derive(Debug, Clone)]
struct Mutation {
    at: usize,
    op: u8,
    x: f64,
    n: usize,
}

fn mutation() -> impl Strategy<Value = Mutation> {
    (
        any::<usize>(),
        0u8..24,
        prop_oneof![
            any::<f64>(),
            -10.0f64..10.0,
            -1e6f64..1e6,
            Just(0.0),
            Just(1e300),
            Just(-1e300),
            Just(f64::MIN_POSITIVE),
            Just(1e-300),
            Just(1e-308),
            // the ends of every documented range (docs/case-format.md), and
            // just beyond: speeds 0.001 to 1e5, frequencies 1e-4 to 1e3,
            // masses 1e-6 (1e-12 generalized) to 1e15, widths 0.001 to 1e4,
            // air 0.01 to 10, damping 0 to < 1, coefficients ±100, lag ±2,
            // table and shape values ±1e6, angles ±90, bridge ranges
            prop::sample::select(vec![
                1e-3, 9.99e-4, 1e5, 1.0001e5, 1e-4, 9.99e-5, 1e3, 1.001e3, 1e-6, 1e-12, 1e15,
                1.01e15, 1e4, 1e-2, 10.0, 0.999_999, 1.0, 100.0, -100.0, 2.0, -2.0, 1e6, -1e6,
                90.0, -90.0, 0.25, 0.1, 1e7, 1e13, 400.0, 8.0, 48.0,
            ]),
        ],
        0usize..64,
    )
        .prop_map(|(at, op, x, n)| Mutation { at, op, x, n })
}

fn number(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

fn apply(doc: &mut Value, m: &Mutation) {
    let mut all = Vec::new();
    pointers(doc, &mut Vec::new(), &mut all);
    if all.is_empty() {
        *doc = json!({});
        return;
    }
    let path = &all[m.at % all.len()];
    let (last, parent_path) = path.split_last().unwrap();
    let Some(parent) = parent_mut(doc, parent_path) else {
        return;
    };
    let target: Option<&mut Value> = match parent {
        Value::Object(o) => o.get_mut(last),
        Value::Array(a) => a.get_mut(last.parse::<usize>().unwrap()),
        _ => None,
    };
    let Some(target) = target else { return };
    let old = target.clone();
    let replacement = match m.op {
        0 | 1 => {
            // delete the field or the element
            match parent {
                Value::Object(o) => {
                    o.remove(last);
                }
                Value::Array(a) => {
                    a.remove(last.parse::<usize>().unwrap());
                }
                _ => {}
            }
            return;
        }
        2 => Value::Null,
        3 => json!("NaN"),
        4 => json!(format!("{}", old)),
        5 => json!(1e300),
        6 => json!(-1e300),
        7 => match old.as_f64() {
            Some(x) => number(-x),
            None => json!(-1),
        },
        8 => json!(0),
        9 => number(m.x),
        10 => match old.as_f64() {
            Some(x) => number(x * m.x),
            None => number(m.x),
        },
        11 => json!(true),
        12 => json!([]),
        13 => json!({}),
        14 => match old {
            // truncate an array
            Value::Array(mut a) => {
                a.truncate(m.n % (a.len() + 1));
                Value::Array(a)
            }
            other => Value::Array(vec![other]),
        },
        15 => match old {
            // shuffle (rotate) an array, or reverse it
            Value::Array(mut a) if !a.is_empty() => {
                let k = m.n % a.len();
                if m.n.is_multiple_of(2) {
                    a.rotate_left(k);
                } else {
                    a.reverse();
                }
                Value::Array(a)
            }
            other => other,
        },
        16 => match old {
            // duplicate an element
            Value::Array(mut a) if !a.is_empty() => {
                let e = a[m.n % a.len()].clone();
                a.insert(m.n % a.len(), e);
                Value::Array(a)
            }
            other => other,
        },
        17 => match old {
            // add an unknown field
            Value::Object(mut o) => {
                o.insert(format!("extra{}", m.n), json!(m.n));
                Value::Object(o)
            }
            other => other,
        },
        18 => json!("heave"),
        19 => json!("deck"),
        20 => match old.as_f64() {
            // a nearby value (small perturbation: stays valid often)
            Some(x) => number(x * (1.0 + 1e-3 * (m.n as f64 - 32.0))),
            None => old,
        },
        21 => json!(m.n),
        22 => json!(-(m.n as i64)),
        _ => json!(format!("x{}", m.n)),
    };
    *target = replacement;
}

#[test]
fn mutated_cases_give_a_result_or_a_structured_error() {
    let bases = bases();
    let n = bases.len();
    run(
        MUTATED_CASES,
        (0..n, prop::collection::vec(mutation(), 1..5)),
        |(b, muts)| {
            let mut v = bases[b].clone();
            for m in &muts {
                apply(&mut v, m);
            }
            parse_and_analyse(&v)?;
            // and the same document as text
            if let Err(e) = parse_case_text(&v.to_string()) {
                check_error(&e, false)?;
            }
            Ok(())
        },
    );
    println!(
        "mutated cases: {} rejected, {} analysed, {} valid but too long to analyse here",
        REJECTED.load(Relaxed),
        ANALYSED.load(Relaxed),
        SKIPPED.load(Relaxed)
    );
    assert!(
        ANALYSED.load(Relaxed) > 200,
        "too few mutated cases were valid"
    );
    assert!(REJECTED.load(Relaxed) > 1000);
}

// ---- random text -------------------------------------------------------------

/// Byte-level edits of a case's JSON text.
fn edited_text(base: &str, edits: &[(usize, u8, char)]) -> String {
    let mut chars: Vec<char> = base.chars().collect();
    for &(at, op, c) in edits {
        if chars.is_empty() {
            chars.push(c);
            continue;
        }
        let i = at % chars.len();
        match op % 4 {
            0 => {
                chars.remove(i);
            }
            1 => chars.insert(i, c),
            2 => chars[i] = c,
            _ => chars.truncate(i),
        }
    }
    chars.into_iter().collect()
}

#[test]
fn random_text_into_parse_case_text_never_panics() {
    let bases: Vec<String> = bases().iter().map(|v| v.to_string()).collect();
    let n = bases.len();
    let edits = prop::collection::vec(
        (
            any::<usize>(),
            any::<u8>(),
            prop_oneof![
                any::<char>(),
                prop::sample::select(vec![
                    '{', '}', '[', ']', ',', ':', '"', '-', '0', '.', 'e', 'n', ' ', '\\'
                ]),
            ],
        ),
        0..6,
    );
    let text = prop_oneof![
        any::<String>(),
        "[ -~\\t\\n]{0,200}",
        (0..n, edits).prop_map(move |(b, e)| edited_text(&bases[b], &e)),
    ];
    run(CASE_TEXTS, text, |t| {
        match parse_case_text(&t) {
            Ok(c) => {
                // a valid edit: analyse it when small
                if work(&c) <= 3000 {
                    match pkflutter::analyze(&c, &Default::default()).map(|r| r.analysis) {
                        Ok(a) => check_analysis(&a)?,
                        Err(e) => check_error(&e, false)?,
                    }
                }
            }
            Err(e) => check_error(&e, false)?,
        }
        Ok(())
    });
}

/// Table-like text: a header and rows made of plausible and implausible
/// tokens and delimiters.
fn table_text() -> impl Strategy<Value = String> {
    let header = prop::sample::select(vec![
        "U/NB",
        "U/(NB)",
        "Ur",
        "reduced velocity",
        "H1*",
        "H1",
        "A2*",
        "a2",
        "A_3",
        "A*1",
        "P4star",
        "H7",
        "",
        "x",
        "A2^*",
        "h1*",
        "\"A2\"",
        "U/(N B)",
    ]);
    let cell = prop::sample::select(vec![
        "1", "2", "3.5", "-0.5", "0,25", "1e5", "1e400", "NaN", "inf", "#N/A", "", "\"2\"", "−1",
        "1.234,5", "1,234.5", "+4", "0", "-0", "1e-300", "abc", "4.", ".5", "1e", "--1",
    ]);
    let delim = prop::sample::select(vec!["\t", ";", ",", " ", "  ", "\t\t"]);
    let eol = prop::sample::select(vec!["\n", "\r\n", "\r"]);
    (
        prop::collection::vec(header, 0..6),
        prop::collection::vec(prop::collection::vec(cell, 0..7), 0..8),
        delim,
        eol,
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(h, rows, d, e, bom, comment)| {
            let mut s = String::new();
            if bom {
                s.push('\u{feff}');
            }
            if comment {
                s.push_str("# wind tunnel");
                s.push_str(e);
            }
            s.push_str(&h.join(d));
            for r in rows {
                s.push_str(e);
                s.push_str(&r.join(d));
            }
            s
        })
}

/// A valid table as text, then possibly one cell replaced.
fn good_table_text() -> impl Strategy<Value = String> {
    let names = prop::sample::subsequence(
        vec![
            "H1*", "H2", "H3*", "H4", "A1*", "A2", "A3*", "A4", "P1", "P2*",
        ],
        1..5,
    );
    let rv_name = prop::sample::select(vec!["U/NB", "Ur", "reduced velocity", "U/(NB)"]);
    let delim = prop::sample::select(vec!["\t", ";", ","]);
    (
        rv_name,
        names,
        delim,
        2usize..10,
        prop::collection::vec(-10.0f64..10.0, 40),
        prop::option::of((any::<prop::sample::Index>(), "[-+0-9a-z.,e#/ ]{0,6}")),
    )
        .prop_map(|(rv, names, d, rows, values, bad)| {
            let mut lines = vec![std::iter::once(rv)
                .chain(names.iter().copied())
                .collect::<Vec<_>>()
                .join(d)];
            for r in 0..rows {
                let mut cells = vec![format!("{}", 1.0 + r as f64)];
                for c in 0..names.len() {
                    cells.push(format!("{}", values[(r * 4 + c) % values.len()]));
                }
                lines.push(cells.join(d));
            }
            if let Some((i, text)) = bad {
                let r = 1 + i.index(rows);
                let mut cells: Vec<String> = lines[r].split(d).map(str::to_string).collect();
                let c = i.index(cells.len());
                cells[c] = text;
                lines[r] = cells.join(d);
            }
            lines.join("\n")
        })
}

#[test]
fn random_text_into_table_from_text_never_panics() {
    let ok = AtomicUsize::new(0);
    let text = prop_oneof![
        any::<String>(),
        "[ -~\\t\\n\\r]{0,120}",
        table_text(),
        good_table_text(),
    ];
    let options = prop_oneof![Just(None), Just(Some(true)), Just(Some(false))];
    run(TABLE_TEXTS, (text, options), |(t, dc)| {
        let opts = TableTextOptions {
            decimal_comma: dc,
            ..TableTextOptions::default()
        };
        match table_from_text(&t, &opts) {
            Ok(table) => {
                ok.fetch_add(1, Relaxed);
                let n = table.abscissa_values.len();
                prop_assert!(n >= 2);
                // strictly rising or strictly falling, positive
                let x = &table.abscissa_values;
                let rising = x[1] > x[0];
                for w in x.windows(2) {
                    prop_assert!(w[0] > 0.0 && w[1] > 0.0);
                    let monotonic = if rising { w[1] > w[0] } else { w[1] < w[0] };
                    prop_assert!(monotonic);
                }
                for (_, col) in &table.columns {
                    prop_assert_eq!(col.len(), n);
                    for x in col {
                        finite(*x, "cell")?;
                    }
                }
                // the case format accepts what the table reader returns
                // (within its limits on magnitudes)
                let j = table.to_json();
                let mut p = pkflutter::case::reader::Problems::default();
                let _ = pkflutter::case::parse_table::read_case_table(
                    &mut p,
                    &j,
                    "",
                    &pkflutter::derivatives::Convention::SimiuScanlan.into(),
                );
            }
            Err(e) => check_error(&e, true)?,
        }
        Ok(())
    });
    println!("table texts read: {}", ok.load(Relaxed));
    assert!(
        ok.load(Relaxed) > 10,
        "the generator should produce some valid tables"
    );
}

// ---- invariance ---------------------------------------------------------------

/// A random valid section or modal case with 2 or 3 modes and a short sweep.
#[derive(Debug, Clone)]
struct Generated {
    case: Value,
}

fn table_set(convention: &str) -> Value {
    // the paper's Table 3 (namini1992); halved/doubled as needed elsewhere
    let mut t = json!({
        "reduced_velocity": [2, 4, 6, 8, 10, 12],
        "A1": [0, 0, 0.75, 0.70, 0.68, 0.70],
        "A2": [0, -0.03, -0.05, -0.10, -0.14, -0.16],
        "A3": [0, 0, 0.50, 1.00, 1.46, 1.69],
        "H1": [-0.67, -1.50, -2.05, -3.25, -4.25, -5.50],
        "H2": [0, 0, 0.70, 2.25, 4.25, 8.90],
        "H3": [0, -0.05, -1.25, -3.35, -4.00, -5.00],
        "P1": [-0.1, -0.2, -0.3, -0.4, -0.5, -0.6]
    });
    if convention == "simiu-scanlan" {
        t = api::convert_table(&t, &json!("namini1992"), &json!("simiu-scanlan")).unwrap();
    }
    t
}

fn generated() -> impl Strategy<Value = Generated> {
    let mode = (
        prop::sample::select(vec!["heave", "sway", "torsion"]),
        0.05f64..1.5,
        0.0f64..0.03,
    );
    (
        prop::collection::vec(mode, 2..=3),
        1e3f64..5e4,
        1e5f64..1e7,
        10.0f64..40.0,
        prop::sample::select(vec!["theodorsen", "table", "quasi_steady"]),
        any::<bool>(),
        1.0f64..20.0,
        prop::sample::select(vec!["pkf", "eigen"]),
    )
        .prop_map(|(modes, mass, inertia, b, kind, modal, u0, method)| {
            let set = match kind {
                "theodorsen" => json!({"theodorsen": {}}),
                "table" => json!({"table": table_set("namini1992")}),
                _ => json!({"quasi_steady": {"cl": 0.1, "cd": 0.08, "cm": 0.02,
                    "dcl_dalpha": 4.5, "dcd_dalpha": 0.2, "dcm_dalpha": 1.2, "rotation_lag": 0.25}}),
            };
            let structure = if modal {
                let x = [0.0, 100.0, 200.0, 300.0, 400.0];
                let shape = |k: usize| -> Vec<f64> {
                    x.iter()
                        .map(|xi| (std::f64::consts::PI * (k + 1) as f64 * xi / 400.0).sin())
                        .collect()
                };
                let ms: Vec<Value> = modes
                    .iter()
                    .enumerate()
                    .map(|(i, (dof, f, z))| {
                        let mut o = Map::new();
                        o.insert("name".into(), json!(format!("m{i}")));
                        o.insert("frequency_hz".into(), json!(f));
                        o.insert("damping_ratio".into(), json!(z));
                        o.insert((*dof).into(), json!(shape(i % 2)));
                        Value::Object(o)
                    })
                    .collect();
                json!({"modal": {"stations": x, "derivatives": "deck", "mass_per_length": mass,
                    "inertia_per_length": inertia, "modes": ms}})
            } else {
                let ms: Vec<Value> = modes
                    .iter()
                    .enumerate()
                    .map(|(i, (dof, f, z))| {
                        json!({"name": format!("m{i}"), "dof": dof, "frequency_hz": f, "damping_ratio": z})
                    })
                    .collect();
                json!({"section": {"mass": mass, "inertia": inertia, "derivatives": "deck", "modes": ms}})
            };
            let mut case = json!({
                "deck_width": b,
                "derivatives": {"deck": set},
                "structure": structure,
                "wind": {"u_min": u0, "u_max": u0 + 100.0, "u_step": 10.0},
                "method": method
            });
            if kind == "table" {
                case["derivative_convention"] = json!("namini1992");
            }
            Generated { case }
        })
}

fn modes_of(v: &mut Value) -> &mut Vec<Value> {
    let s = &mut v["structure"];
    let kind = if s.get("section").is_some() {
        "section"
    } else {
        "modal"
    };
    s[kind]["modes"].as_array_mut().unwrap()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1e-300)
}

fn same_curves(a: &Analysis, b: &Analysis, tol: f64) -> Result<(), TestCaseError> {
    prop_assert_eq!(a.main.modes.len(), b.main.modes.len());
    for ma in &a.main.modes {
        let mb = b.main.modes.iter().find(|m| m.name == ma.name).unwrap();
        let (ca, cb) = (&ma.curve, &mb.curve);
        prop_assert_eq!(&ca.velocity_m_s, &cb.velocity_m_s, "mode {}", ma.name);
        for (x, y) in ca
            .delta
            .iter()
            .zip(&cb.delta)
            .chain(ca.frequency_hz.iter().zip(&cb.frequency_hz))
        {
            // δ is compared on the scale of the root, not relative to itself
            prop_assert!(
                (x - y).abs() <= tol * (1.0 + x.abs().max(y.abs())),
                "mode {}: {x} vs {y}",
                ma.name
            );
        }
    }
    Ok(())
}

fn same_flutter(a: &Analysis, b: &Analysis, tol: f64) -> Result<(), TestCaseError> {
    match (&a.main.flutter, &b.main.flutter) {
        (None, None) => {}
        (Some(fa), Some(fb)) => {
            prop_assert!(
                close(fa.velocity_m_s, fb.velocity_m_s, tol),
                "{} vs {}",
                fa.velocity_m_s,
                fb.velocity_m_s
            );
            prop_assert!(close(fa.frequency_hz, fb.frequency_hz, 1e3 * tol));
        }
        (x, y) => prop_assert!(false, "flutter {x:?} vs {y:?}"),
    }
    Ok(())
}

/// The flutter mechanism agrees: participations matched by mode name (the
/// eigenvector compared after scaling both on the same mode), the work of
/// every (set, derivative) term, the dof shares.
fn same_mechanism(a: &Analysis, b: &Analysis, tol: f64) -> Result<(), TestCaseError> {
    use num_complex::Complex64;
    let (Some(fa), Some(fb)) = (&a.main.flutter, &b.main.flutter) else {
        return Ok(());
    };
    let (ma, mb) = (&fa.mechanism, &fb.mechanism);
    let vec_of = |m: &pkflutter::mechanism::Mechanism, name: &str| {
        let p = m.participation.iter().find(|p| p.mode == name).unwrap();
        Complex64::from_polar(p.amplitude, p.phase_deg.to_radians())
    };
    let top = &ma
        .participation
        .iter()
        .find(|p| p.amplitude == 1.0)
        .unwrap()
        .mode;
    let (ra, rb) = (vec_of(ma, top), vec_of(mb, top));
    for p in &ma.participation {
        let (x, y) = (vec_of(ma, &p.mode) / ra, vec_of(mb, &p.mode) / rb);
        prop_assert!(
            (x - y).norm() <= tol,
            "participation {}: {x} vs {y}",
            p.mode
        );
    }
    let scale = ma.energy.structural_damping.max(
        ma.energy
            .terms
            .iter()
            .map(|t| t.work.abs())
            .fold(0.0, f64::max),
    );
    // scale of b's works relative to a's (the eigenvector may be scaled on another mode)
    let r = (rb.norm() / ra.norm()).powi(2);
    let work_of = |m: &pkflutter::mechanism::Mechanism, t: &pkflutter::mechanism::Term| {
        m.energy
            .terms
            .iter()
            .find(|u| u.set == t.set && u.derivative == t.derivative)
            .map_or(0.0, |u| u.work)
    };
    for t in ma.energy.terms.iter().chain(&mb.energy.terms) {
        let (x, y) = (work_of(ma, t), work_of(mb, t) / r);
        prop_assert!(
            (x - y).abs() <= tol * scale,
            "work {}: {x} vs {y}",
            t.derivative
        );
    }
    let (sa, sb) = (&ma.dof_share, &mb.dof_share);
    for (x, y) in [
        (sa.heave, sb.heave),
        (sa.sway, sb.sway),
        (sa.torsion, sb.torsion),
    ] {
        prop_assert!((x - y).abs() <= tol, "dof share {x} vs {y}");
    }
    Ok(())
}

#[test]
fn results_do_not_depend_on_the_order_of_the_modes() {
    let compared = AtomicUsize::new(0);
    run(
        PERMUTATIONS,
        (generated(), any::<prop::sample::Index>()),
        |(g, rot)| {
            let c = parse_case(&g.case).map_err(|e| TestCaseError::fail(e.to_string()))?;
            let a = pkflutter::analyze(&c, &Default::default())
                .map(|r| r.analysis)
                .map_err(|e| TestCaseError::fail(e.to_string()))?;
            check_analysis(&a)?;
            let mut p = g.case.clone();
            let modes = modes_of(&mut p);
            let n = modes.len();
            let k = 1 + rot.index(n - 1);
            modes.rotate_left(k);
            if k.is_multiple_of(2) {
                modes.reverse();
            }
            let cp = parse_case(&p).unwrap();
            let b = pkflutter::analyze(&cp, &Default::default())
                .map(|r| r.analysis)
                .unwrap();
            // past a point that failed (a frequency that collapsed: static
            // divergence), which root a mode restarts on is a matter of
            // rounding, and so of the order; compare only runs without
            let failed = |x: &Analysis| {
                x.warnings
                    .iter()
                    .any(|w| w.code == "frequency_collapsed" || w.code == "no_convergence")
            };
            if failed(&a) || failed(&b) {
                WITH_FAILURES.fetch_add(1, Relaxed);
                return Ok(());
            }
            // modes that merged onto one root (pK-F) may be listed in either order
            let merged = a.warnings.iter().any(|w| w.code == "modes_merged");
            same_flutter(&a, &b, 1e-9)?;
            if let (Some(fa), Some(fb), false) = (&a.main.flutter, &b.main.flutter, merged) {
                prop_assert_eq!(&fa.mode, &fb.mode);
            }
            // the curves to 1e-7: a root near collapse (Im p → 0, |δ| large)
            // is ill-conditioned, and the LU pivots differ with the order
            same_curves(&a, &b, 1e-7)?;
            if !merged {
                same_mechanism(&a, &b, 1e-6)?;
            }
            compared.fetch_add(1, Relaxed);
            Ok(())
        },
    );
    println!(
        "permutations compared: {}, not compared (a point failed): {}",
        compared.load(Relaxed),
        WITH_FAILURES.load(Relaxed)
    );
    assert!(compared.load(Relaxed) as u32 > PERMUTATIONS / 2);
}

#[test]
fn results_do_not_depend_on_the_derivative_convention() {
    run(CONVENTIONS, (generated(), any::<bool>()), |(g, via_api)| {
        let mut v = g.case.clone();
        v["derivatives"]["deck"] = json!({"table": table_set("namini1992")});
        v["derivative_convention"] = json!("namini1992");
        let a = pkflutter::analyze(&parse_case(&v).unwrap(), &Default::default())
            .unwrap()
            .analysis;
        check_analysis(&a)?;
        let mut w = v.clone();
        let t = &v["derivatives"]["deck"]["table"];
        w["derivatives"]["deck"]["table"] = if via_api {
            api::convert_table(t, &json!("namini1992"), &json!("simiu-scanlan")).unwrap()
        } else {
            // by hand: every simiu-scanlan derivative is twice the namini1992 one
            let mut o = t.as_object().unwrap().clone();
            for (k, col) in o.iter_mut() {
                if k != "reduced_velocity" {
                    let c: Vec<f64> = col
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|x| 2.0 * x.as_f64().unwrap())
                        .collect();
                    *col = json!(c);
                }
            }
            Value::Object(o)
        };
        w["derivative_convention"] = json!("simiu-scanlan");
        let b = pkflutter::analyze(&parse_case(&w).unwrap(), &Default::default())
            .unwrap()
            .analysis;
        same_flutter(&a, &b, 1e-9)?;
        same_curves(&a, &b, 1e-9)?;
        same_mechanism(&a, &b, 1e-6)?;
        // and back
        let back = api::convert_table(
            &w["derivatives"]["deck"]["table"],
            &json!("simiu-scanlan"),
            &json!("namini1992"),
        )
        .unwrap();
        let orig = &v["derivatives"]["deck"]["table"];
        for (k, col) in back.as_object().unwrap() {
            let (x, y) = (col.as_array().unwrap(), orig[k].as_array().unwrap());
            prop_assert_eq!(x.len(), y.len());
            for (x, y) in x.iter().zip(y) {
                prop_assert_eq!(x.as_f64(), y.as_f64(), "{}", k);
            }
        }
        Ok(())
    });
}
