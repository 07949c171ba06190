//! CPU time of the calling thread, for the thread report of the sweep
//! (`PKFLUTTER_THREAD_REPORT`) and, through `#[path]`, for the benchmarks
//! (benches/flutter.rs): one reader of the kernel's count, no public item.

/// CPU time of this thread so far (ns), where Linux reports it
/// (`/proc/thread-self/schedstat`); `None` elsewhere.
pub fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}
