//! What a caller chooses about a run besides the case: how many threads,
//! which solver, and whether to refuse a run that would take too long.
//! [`Options::default`] is every core, the case's own method and no limit;
//! the page sets a limit ([`PAGE_RUN_SECONDS`]) so that a tab never hangs.

use crate::case::reader::{number, Obj, Problems, Range};
use crate::error::{Error, ErrorCode};
use crate::solver::first_crossing::FirstCrossing;
use crate::solver::Method;
use serde_json::Value;

/// The time guard the page puts on each run, in estimated seconds of
/// computation (`analysis::run_size`): a run the estimate puts beyond it is
/// refused before it starts, with a message saying how to make it smaller.
pub const PAGE_RUN_SECONDS: f64 = 60.0;

/// Most threads accepted: far above any core count, low enough that a typo
/// (an extra digit or three) is not an attempt to start them.
pub const MAX_THREADS: usize = 1024;

/// The choices of one run (`analysis::analyze`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Options {
    /// Threads for the sweep's modes and Scanlan's criterion per mode;
    /// `None`: every core ([`available_threads`]). The result is the
    /// same, bit for bit, for any number; wasm32 always uses one.
    pub threads: Option<usize>,
    /// The solver, in place of the case's `method` (`None`: the case's).
    pub method: Option<Method>,
    /// Refuse the run (`too_large`, before any solving) when its estimated
    /// computing time exceeds this many seconds (`analysis::run_size`);
    /// `None`: no limit.
    pub max_run_seconds: Option<f64>,
    /// The Monte Carlo run's samples, computed elsewhere (the parts of a
    /// run split across machines, [`crate::uncertainty::parts::merge`]):
    /// summarized in place of computing them. `None`: the run computes
    /// every sample of the case's `uncertainty` block. Not read from JSON.
    pub monte_carlo_samples: Option<Vec<FirstCrossing>>,
}

impl Options {
    /// The threads the run uses.
    pub fn thread_count(&self) -> usize {
        self.threads.unwrap_or_else(available_threads).max(1)
    }

    /// The options as JSON (docs/api.md, "Run options"): an object with
    /// any of `threads` (1 to [`MAX_THREADS`]), `method` (`"pkf"` or
    /// `"eigen"`) and `max_run_seconds` (positive); `null` or absent is
    /// [`Options::default`]. Problems are located under `path`.
    pub fn from_json(v: Option<&Value>, path: &str) -> Result<Options, Error> {
        let Some(v) = v.filter(|v| !v.is_null()) else {
            return Ok(Options::default());
        };
        let mut p = Problems::default();
        let mut options = Options::default();
        if let Some(o) = Obj::new(
            &mut p,
            v,
            path,
            "the run options",
            &["threads", "method", "max_run_seconds"],
        ) {
            if let Some(t) = o.get("threads") {
                let at = format!("{path}/threads");
                options.threads = number(&mut p, t, &at, "number of threads", Range::Positive)
                    .and_then(|x| whole_threads(&mut p, x, &at));
            }
            if let Some(m) = o.opt_str(&mut p, "method", "method").flatten() {
                options.method = Method::parse(m).or_else(|| {
                    p.push(
                        ErrorCode::InvalidInput,
                        format!("{path}/method"),
                        format!("method \"{m}\" is unknown; expected \"pkf\" or \"eigen\""),
                    );
                    None
                });
            }
            if let Some(s) = o.get("max_run_seconds") {
                options.max_run_seconds = number(
                    &mut p,
                    s,
                    &format!("{path}/max_run_seconds"),
                    "largest estimated run time in s",
                    Range::Positive,
                );
            }
        }
        if p.is_empty() {
            Ok(options)
        } else {
            Err(p.into_error())
        }
    }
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

fn whole_threads(p: &mut Problems, x: f64, at: &str) -> Option<usize> {
    if x.fract() == 0.0 && (1.0..=MAX_THREADS as f64).contains(&x) {
        Some(x as usize)
    } else {
        p.push(
            ErrorCode::InvalidInput,
            at,
            format!("{x} threads: expected a whole number from 1 to {MAX_THREADS}"),
        );
        None
    }
}
