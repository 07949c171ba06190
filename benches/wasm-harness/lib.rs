//! Benchmark entry points compiled to wasm32 (see Cargo.toml). The case JSON
//! text is written into memory from `bench_alloc`, parsed once by
//! `bench_load`; each `bench_*` call then runs one unit of work on it.

use pkflutter::case::{parse_case, Case};
use pkflutter::solver::oracle;
use serde_json::Value;
use std::cell::RefCell;

thread_local! {
    static LOADED: RefCell<Option<(Value, Case)>> = const { RefCell::new(None) };
}

/// A buffer of `len` bytes for the case text (leaked; a benchmark loads few).
#[no_mangle]
pub extern "C" fn bench_alloc(len: usize) -> *mut u8 {
    Box::leak(vec![0u8; len].into_boxed_slice()).as_mut_ptr()
}

/// Parse the case text at `ptr`; 1 when it is a valid case.
///
/// # Safety
/// `ptr`/`len` must come from `bench_alloc`.
#[no_mangle]
pub unsafe extern "C" fn bench_load(ptr: *const u8, len: usize) -> i32 {
    let text = std::slice::from_raw_parts(ptr, len);
    let Ok(v) = serde_json::from_slice::<Value>(text) else {
        return 0;
    };
    let Ok(case) = parse_case(&v) else { return 0 };
    LOADED.with(|l| *l.borrow_mut() = Some((v, case)));
    1
}

fn with<R>(f: impl FnOnce(&Value, &Case) -> R) -> R {
    LOADED.with(|l| {
        let l = l.borrow();
        let (v, c) = l.as_ref().expect("bench_load first");
        f(v, c)
    })
}

/// `Case::system` (`pkflutter::structure::build`) of the main structure; the number of modes.
#[no_mangle]
pub extern "C" fn bench_assembly() -> usize {
    with(|_, c| std::hint::black_box(c.system(&c.structure, None)).m())
}

/// `pkflutter::api::analyze` on the case JSON (no JS conversion); the number
/// of top-level result fields, or 0 on error.
#[no_mangle]
pub extern "C" fn bench_analyze() -> usize {
    with(|v, _| pkflutter::api::analyze(v, &Default::default()).map_or(0, |r| r.as_object().map_or(0, |o| o.len())))
}

/// The exact oracle (`pkflutter::solver::oracle::lowest`) on every angle of
/// incidence; the number that flutter in the wind range.
#[no_mangle]
pub extern "C" fn bench_oracle() -> usize {
    with(|_, c| {
        c.incidence
            .iter()
            .filter(|inc| {
                let sys = c.system(&c.structure, Some(inc.set));
                oracle::lowest(&sys, c.wind.u_min, c.wind.u_max).is_some()
            })
            .count()
    })
}
