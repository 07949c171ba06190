//! Native benchmarks (criterion): `cargo bench --bench flutter`.
//!
//! Cases (benches/support/cases.rs, also written to target/bench-cases/ for the
//! WebAssembly benchmark js/bench.mjs and for profiling the CLI):
//! (a) Luling-like profile, (b) 18-mode modal, (c) 12-mode modal,
//! (d) 2000-member frame (assembly alone and the whole run), (e) the exact
//! oracle on (a). Each whole run is `pkflutter::api::analyze(case, {threads: 1})` on the case
//! JSON (parse, build, sweep, refine, Scanlan), as the wasm `analyze` does.
//! The `sensitivity/` group runs `pkflutter::api::sensitivity` (the same
//! analysis plus the exact derivatives of its flutter point) on (a)-(d); the
//! summary prints each over its case's `analyze`.
//!
//! Extra modes (arguments after `--`):
//! - `--write-cases`: only write target/bench-cases/*.json and exit;
//! - `--scaling`: print the scaling table (median of repeated runs, not
//!   criterion) and write target/bench-results/native-scaling.json;
//! - `--large`: a space frame of 20 000 members and 24 modes (400 speeds),
//!   generated here (and written to target/bench-cases/l-frame-20000.json,
//!   not committed): reading, assembly and the whole analysis, on one
//!   thread (CPU time) and on every core (wall time);
//! - `--counts`: print the point solves and flutter-determinant evaluations
//!   of each headline case (exact counts, independent of the machine).
//!
//! Times are CPU time of the benchmark thread (see `cpu_ns`), not wall time:
//! the machine is shared. At the end the criterion medians are printed and written to
//! target/bench-results/native.json, which js/bench.mjs reads for the
//! wasm/native ratio. Runs are kept short (10 samples, ~4 s each).

#[path = "support/cases.rs"]
mod cases;
// the crate's own reader of the thread's CPU time (the sweep's thread
// report), included as a file so that the crate exports nothing for it
#[path = "../src/solver/sweep/cpu_time.rs"]
mod cpu_time;

use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::Criterion;
use num_complex::Complex64;
use pkflutter::aero::FlutterSystem;
use pkflutter::analysis::analyze_with_solvers;
use pkflutter::case::{parse_case, parse_case_text, Case};
use pkflutter::solver::pkf::PkfSolver;
use pkflutter::solver::{oracle, Method, PointFailure, PointSolver};
use serde_json::{json, Value};
use std::cell::Cell;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// CPU time of this thread (Linux: /proc/thread-self/schedstat, in ns,
/// [`cpu_time::thread_cpu_ns`]), so that the numbers hold on a shared
/// machine where other jobs take turns on the cores; wall time where that
/// file does not exist.
fn cpu_ns() -> u64 {
    static START: OnceLock<Instant> = OnceLock::new();
    cpu_time::thread_cpu_ns()
        .unwrap_or_else(|| START.get_or_init(Instant::now).elapsed().as_nanos() as u64)
}

/// Criterion measurement by [`cpu_ns`] (values in ns, shown as durations).
struct CpuTime;

impl Measurement for CpuTime {
    type Intermediate = u64;
    type Value = u64;
    fn start(&self) -> u64 {
        cpu_ns()
    }
    fn end(&self, i: u64) -> u64 {
        cpu_ns().saturating_sub(i)
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, v: &u64) -> f64 {
        *v as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        static WALL: WallTime = WallTime;
        WALL.formatter()
    }
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"))
}

fn write_json(dir: &Path, stem: &str, v: &Value) {
    std::fs::create_dir_all(dir).expect("create directory");
    std::fs::write(
        dir.join(format!("{stem}.json")),
        serde_json::to_string(v).unwrap(),
    )
    .expect("write file");
}

fn write_cases() -> PathBuf {
    let dir = target_dir().join("bench-cases");
    for (stem, v) in cases::headline() {
        write_json(&dir, stem, &v);
    }
    let list: Vec<Value> = cases::scaling()
        .into_iter()
        .map(|(stem, label, v)| {
            write_json(&dir, &stem, &v);
            json!({ "file": format!("{stem}.json"), "label": label })
        })
        .collect();
    write_json(&dir, "scaling-index", &json!(list));
    write_json(&dir, "p-peer-18-quasi-steady", &cases::peer_quasi_steady());
    dir
}

fn parsed(v: &Value) -> Case {
    parse_case(v).unwrap_or_else(|e| panic!("benchmark case is invalid: {e:?}"))
}

/// (e): the exact oracle on every angle of incidence of (a).
fn oracle_profile(case: &Case) -> usize {
    let (lo, hi) = (case.wind.u_min, case.wind.u_max);
    case.incidence
        .iter()
        .filter(|inc| {
            let sys = case.system(&case.structure, Some(inc.set));
            oracle::lowest(&sys, lo, hi).is_some()
        })
        .count()
}

/// On one thread: the times are the CPU time of this thread (and the
/// one-core numbers are what is compared with wasm).
fn analyze(v: &Value) -> Value {
    pkflutter::api::analyze(v, &on(1)).expect("analysis runs")
}

fn on(threads: usize) -> pkflutter::Options {
    pkflutter::Options {
        threads: Some(threads),
        ..Default::default()
    }
}

fn benches(c: &mut Criterion<CpuTime>) {
    let [(_, a), (_, b), (_, cc), (_, d)]: [(&str, Value); 4] =
        cases::headline().try_into().unwrap();
    let (a_case, d_case) = (parsed(&a), parsed(&d));

    c.bench_function("a_luling_profile/analyze", |bn| {
        bn.iter(|| analyze(black_box(&a)))
    });
    c.bench_function("b_modal_18/analyze", |bn| {
        bn.iter(|| analyze(black_box(&b)))
    });
    // the flutter mechanism alone, at (b)'s flutter point: the
    // part of "b_modal_18/analyze" that it adds
    let b_case = parsed(&b);
    let b_sys = b_case.system(&b_case.structure, None);
    let fb = analyze(&b)["flutter"].clone();
    let (bu, bk) = (
        fb["velocity_m_s"].as_f64().unwrap(),
        fb["reduced_frequency"].as_f64().unwrap(),
    );
    c.bench_function("b_modal_18/mechanism", |bn| {
        bn.iter(|| pkflutter::mechanism::compute(black_box(&b_sys), &b_case.structure, bu, bk))
    });
    // Monte Carlo samples of (b) by the fast path, 20 per
    // iteration (one chunk, as a worker computes it; the default CoVs);
    // per-sample cost = this / 20, target ≤ 0.5 × b_modal_18/analyze
    let mut b_unc = b.clone();
    b_unc["uncertainty"] = json!({ "samples": 1000 });
    let b_unc = parsed(&b_unc);
    let mut next = 0usize;
    c.bench_function(MC_CHUNK, |bn| {
        bn.iter(|| {
            let start = next % (1000 - MC_SAMPLES);
            next += MC_SAMPLES;
            pkflutter::uncertainty::monte_carlo::samples(black_box(&b_unc), start, MC_SAMPLES)
                .expect("samples run")
        })
    });
    c.bench_function("c_modal_12/analyze", |bn| {
        bn.iter(|| analyze(black_box(&cc)))
    });
    c.bench_function("d_frame_2000/assembly", |bn| {
        bn.iter(|| black_box(&d_case).system(&d_case.structure, None))
    });
    c.bench_function("d_frame_2000/analyze", |bn| {
        bn.iter(|| analyze(black_box(&d)))
    });
    c.bench_function("d_frame_2000/validate", |bn| {
        bn.iter(|| pkflutter::api::validate(black_box(&d)))
    });
    // from JSON text, as the wasm binding does when given a string
    let d_text = serde_json::to_string(&d).unwrap();
    c.bench_function("d_frame_2000/validate_text", |bn| {
        bn.iter(|| {
            let v: Value = serde_json::from_str(black_box(&d_text)).unwrap();
            pkflutter::api::validate(&v)
        })
    });
    c.bench_function("d_frame_2000/analyze_text", |bn| {
        bn.iter(|| analyze(&serde_json::from_str(black_box(&d_text)).unwrap()))
    });
    c.bench_function("e_oracle_profile/lowest", |bn| {
        bn.iter(|| oracle_profile(black_box(&a_case)))
    });
    // the sensitivity group: `api::sensitivity` on (a)-(d), the
    // analysis and the exact derivatives of its flutter point; the summary
    // prints each over the case's "analyze"
    for (stem, v) in [
        ("a_luling_profile", &a),
        ("b_modal_18", &b),
        ("c_modal_12", &cc),
        ("d_frame_2000", &d),
    ] {
        c.bench_function(&format!("sensitivity/{stem}"), |bn| {
            bn.iter(|| {
                pkflutter::api::sensitivity(black_box(v), &Default::default())
                    .expect("sensitivities run")
            })
        });
    }
}

/// The Monte Carlo chunk benchmark and its size.
const MC_CHUNK: &str = "b_modal_18/mc_20_samples";
const MC_SAMPLES: usize = 20;

/// (sensitivity, analysis) pairs whose ratio the summary prints.
const SENSITIVITY_RATIOS: [(&str, &str); 4] = [
    ("sensitivity/a_luling_profile", "a_luling_profile/analyze"),
    ("sensitivity/b_modal_18", "b_modal_18/analyze"),
    ("sensitivity/c_modal_12", "c_modal_12/analyze"),
    ("sensitivity/d_frame_2000", "d_frame_2000/analyze"),
];

const NAMES: [&str; 15] = [
    "a_luling_profile/analyze",
    "b_modal_18/analyze",
    "b_modal_18/mechanism",
    MC_CHUNK,
    "c_modal_12/analyze",
    "d_frame_2000/assembly",
    "d_frame_2000/analyze",
    "d_frame_2000/validate",
    "d_frame_2000/validate_text",
    "d_frame_2000/analyze_text",
    "e_oracle_profile/lowest",
    "sensitivity/a_luling_profile",
    "sensitivity/b_modal_18",
    "sensitivity/c_modal_12",
    "sensitivity/d_frame_2000",
];

/// Criterion's median point estimate in ms, from its saved estimates.
fn median_ms(name: &str) -> Option<f64> {
    let p = target_dir()
        .join("criterion")
        .join(name.replace('/', "_"))
        .join("new")
        .join("estimates.json");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(p).ok()?).ok()?;
    Some(v["median"]["point_estimate"].as_f64()? / 1e6)
}

fn summary() {
    let mut out = serde_json::Map::new();
    println!("\nmedians (ms):");
    for name in NAMES {
        if let Some(ms) = median_ms(name) {
            println!("  {name:<34} {ms:>10.3}");
            out.insert(name.into(), json!(ms));
        }
    }
    if let (Some(chunk), Some(one)) = (median_ms(MC_CHUNK), median_ms("b_modal_18/analyze")) {
        let per = chunk / MC_SAMPLES as f64;
        println!(
            "  Monte Carlo sample of (b): {per:.3} ms = {:.2} × one analysis (target ≤ 0.5)",
            per / one
        );
        out.insert("b_modal_18/mc_sample".into(), json!(per));
    }
    println!("\nsensitivity / analysis (target: at most 1.2):");
    for (sens, run) in SENSITIVITY_RATIOS {
        if let (Some(x), Some(y)) = (median_ms(sens), median_ms(run)) {
            println!("  {sens:<34} {:>10.3}", x / y);
        }
    }
    out.insert("machine".into(), json!(machine()));
    write_json(
        &target_dir().join("bench-results"),
        "native",
        &Value::Object(out),
    );
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_default();
    let n = std::thread::available_parallelism().map_or(0, |n| n.get());
    format!("{cpu}, {n} CPUs")
}

/// Median CPU time (ms, [`cpu_ns`]) of one call of `f`: at least 3 samples
/// and `min_time`, each a batch of calls of ≥ 100 ms (the CPU clock may tick
/// in steps of a few ms).
fn median_of(mut f: impl FnMut(), min_time: Duration) -> f64 {
    let w = Instant::now();
    f(); // warm-up
    let once = w.elapsed().as_secs_f64().max(1e-6);
    let reps = (0.1 / once).ceil().max(1.0) as usize;
    let mut t = Vec::new();
    let start = Instant::now();
    while t.len() < 3 || (start.elapsed() < min_time && t.len() < 50) {
        let s = cpu_ns();
        for _ in 0..reps {
            f();
        }
        t.push((cpu_ns() - s) as f64 * 1e-6 / reps as f64);
    }
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn scaling() {
    let mut rows = Vec::new();
    println!("| case | run (ms) | assembly (ms) | points | ms per mode-speed |");
    println!("|---|---:|---:|---:|---:|");
    for (stem, label, v) in cases::scaling() {
        let case = parsed(&v);
        let run = median_of(|| drop(black_box(analyze(&v))), Duration::from_secs(1));
        let asm = median_of(
            || drop(black_box(case.system(&case.structure, None))),
            Duration::from_millis(300),
        );
        let m = case.system(&case.structure, None).m();
        let n =
            pkflutter::solver::sweep::speeds(case.wind.u_min, case.wind.u_max, case.wind.u_step)
                .len();
        println!(
            "| {label} | {run:.3} | {asm:.3} | {} | {:.5} |",
            m * n,
            run / (m * n) as f64
        );
        rows.push(json!({ "file": format!("{stem}.json"), "label": label, "run_ms": run, "assembly_ms": asm, "modes": m, "speeds": n }));
    }
    write_json(
        &target_dir().join("bench-results"),
        "native-scaling",
        &json!(rows),
    );
}

/// A pK-F solver that adds its point solves and determinant evaluations to
/// shared counters.
struct Counting {
    inner: PkfSolver,
    totals: Rc<Cell<(u64, u64)>>,
}

impl Counting {
    fn count<T>(&mut self, solve: impl FnOnce(&mut PkfSolver) -> T) -> T {
        let before = self.inner.evaluations;
        let r = solve(&mut self.inner);
        let (solves, evals) = self.totals.get();
        self.totals
            .set((solves + 1, evals + self.inner.evaluations - before));
        r
    }
}

impl PointSolver for Counting {
    fn solve(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        self.count(|inner| inner.solve(sys, u, mode, p1, p2))
    }

    fn solve_precise(
        &mut self,
        sys: &FlutterSystem,
        u: f64,
        mode: usize,
        p1: Complex64,
        p2: Complex64,
    ) -> Result<Complex64, PointFailure> {
        self.count(|inner| inner.solve_precise(sys, u, mode, p1, p2))
    }

    fn keep(&mut self, mode: usize, u: f64, p: Complex64) {
        self.inner.keep(mode, u, p);
    }
}

/// `--large`: the 20 000-member, 24-mode frame. Medians of 3 (one warm-up).
fn large() {
    let v = cases::frame(24, 20_000, 400);
    let dir = target_dir().join("bench-cases");
    write_json(&dir, "l-frame-20000", &v);
    let text = serde_json::to_string(&v).unwrap();
    let case = parsed(&v);
    let median3 = |f: &mut dyn FnMut() -> f64| {
        f();
        let mut t: Vec<f64> = (0..3).map(|_| f()).collect();
        t.sort_by(f64::total_cmp);
        t[1]
    };
    let cpu = |f: &mut dyn FnMut()| {
        let s = cpu_ns();
        f();
        (cpu_ns() - s) as f64 * 1e-6
    };
    let wall = |f: &mut dyn FnMut()| {
        let s = Instant::now();
        f();
        s.elapsed().as_secs_f64() * 1e3
    };
    let read = median3(&mut || cpu(&mut || drop(black_box(parse_case_text(&text).unwrap()))));
    let asm = median3(&mut || cpu(&mut || drop(black_box(case.system(&case.structure, None)))));
    let one = median3(&mut || cpu(&mut || drop(black_box(analyze(&v)))));
    let text_one = median3(&mut || {
        cpu(&mut || {
            let c = parse_case_text(&text).unwrap();
            drop(black_box(pkflutter::analyze(&c, &on(1))))
        })
    });
    let threads = pkflutter::analysis::available_threads();
    let all = median3(&mut || {
        wall(&mut || {
            let c = parse_case_text(&text).unwrap();
            drop(black_box(pkflutter::analyze(&c, &on(threads))))
        })
    });
    println!(
        "frame, 20 000 members, 24 modes, 400 speeds ({} MB of case JSON)",
        text.len() / 1_000_000
    );
    println!("| step | ms |");
    println!("|---|---:|");
    println!("| reading the case text (CPU) | {read:.1} |");
    println!("| assembly, `structure::build` (CPU) | {asm:.1} |");
    println!("| analysis of the parsed JSON value, 1 thread (CPU) | {one:.1} |");
    println!("| from the case text, 1 thread (CPU) | {text_one:.1} |");
    println!("| from the case text, {threads} threads (wall) | {all:.1} |");
}

fn counts() {
    println!("| case | point solves | determinant evaluations | per solve |");
    println!("|---|---:|---:|---:|");
    for (stem, v) in cases::headline() {
        let case = parse_case(&v).expect("benchmark cases are valid");
        let totals = Rc::new(Cell::new((0, 0)));
        let t = totals.clone();
        let make = move |method: Method, m: usize| -> Box<dyn PointSolver> {
            match method {
                Method::Pkf => Box::new(Counting {
                    inner: PkfSolver::new(m),
                    totals: t.clone(),
                }),
                other => other.solver(m),
            }
        };
        analyze_with_solvers(&case, &make).expect("benchmark cases run");
        let (solves, evals) = totals.get();
        println!(
            "| {stem} | {solves} | {evals} | {:.2} |",
            evals as f64 / solves.max(1) as f64
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dir = write_cases();
    if args.iter().any(|a| a == "--write-cases") {
        println!("wrote {}", dir.display());
        return;
    }
    if args.iter().any(|a| a == "--scaling") {
        scaling();
        return;
    }
    if args.iter().any(|a| a == "--counts") {
        counts();
        return;
    }
    if args.iter().any(|a| a == "--large") {
        large();
        return;
    }
    let mut c = Criterion::default()
        .with_measurement(CpuTime)
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(4))
        .output_directory(&target_dir().join("criterion"))
        .configure_from_args();
    benches(&mut c);
    c.final_summary();
    summary();
}
