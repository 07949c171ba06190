//! Modes of a `suspension_bridge` (docs/method.md §9):
//! `pkflutter::api::bridge_modes` on the example with 50, 100 and 200
//! elements and 12 modes (4 per family), median wall time of 15 runs.
//! `cargo bench --bench bridge`; the wasm figure is
//! `node js/bench-bridge.mjs`. Not a test: it asserts nothing.

use serde_json::{json, Value};
use std::time::Instant;

fn case(elements: usize) -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/suspension-bridge-parameters.json"
    ))
    .expect("example");
    let mut v: Value = serde_json::from_str(&text).expect("json");
    let s = &mut v["structure"]["suspension_bridge"];
    s["elements"] = json!(elements);
    s["modes"] = json!({"vertical": 4, "torsional": 4, "lateral": 4});
    v
}

fn median_ms(v: &Value) -> f64 {
    let mut times = Vec::new();
    for _ in 0..15 {
        let t = Instant::now();
        std::hint::black_box(pkflutter::api::bridge_modes(v).expect("modes"));
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    println!("| elements | modes | bridge_modes, native (median ms) |");
    println!("|---|---|---|");
    for e in [50, 100, 200] {
        println!("| {e} | 12 | {:.2} |", median_ms(&case(e)));
    }
}
