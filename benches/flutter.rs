//! Placeholder replaced by the benchmark work (issue: performance).
fn main() {}
