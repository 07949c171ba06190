//! Never a panic: seeded random corruptions of mode-shape text, frame files,
//! derivative-curve cases and result documents through the text API (what
//! the WebAssembly exports call) give an answer or a structured error.

mod common;
use pkflutter::api::text;
use pkflutter::error::Error;
use serde_json::{json, Value};

/// xorshift64*: a small PRNG with a fixed seed, so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// `base` with `edits` characters removed, inserted (one of `junk`) or
/// replaced, at random places.
fn corrupt(rng: &mut Rng, base: &str, junk: &[&str], edits: usize) -> String {
    let mut chars: Vec<String> = base.chars().map(String::from).collect();
    for _ in 0..edits {
        let k = rng.below(chars.len().max(1));
        let j = junk[rng.below(junk.len())].to_string();
        match rng.below(3) {
            0 if !chars.is_empty() => {
                chars.remove(k);
            }
            1 => chars.insert(k, j),
            _ if !chars.is_empty() => chars[k] = j,
            _ => {}
        }
    }
    chars.concat()
}

fn structured(r: Result<String, Error>, what: &str) {
    if let Err(e) = r {
        assert!(!e.problems.is_empty(), "{what}: an error without problems");
        let listed: Value = serde_json::from_str(&text::problems_json(&e)).unwrap();
        assert_eq!(listed.as_array().unwrap().len(), e.problems.len());
    }
}

#[test]
fn corrupted_shape_text_and_frame_files() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let shapes = "x\tbend1:heave\ttors1:torsion\n0\t0\t0\n250\t0.71\t\u{2212}0.7\n500\t1\t1\n";
    let frame = json!({"frame": {"nodes": [{"x": 0, "y": 0, "z": 0}], "members": [], "modes": []}})
        .to_string();
    let junk = [
        "\t", "\n", ";", ",", ".", "-", "+", "\u{2212}", "e", "#", "\"", ":", "(", ")", "1", "\r",
        " ", "\u{feff}", "α", "{", "}", "[", "]",
    ];
    for i in 0..2000 {
        let base = if i % 2 == 0 { shapes } else { frame.as_str() };
        let edits = 1 + rng.below(3);
        let s = corrupt(&mut rng, base, &junk, edits);
        let arg = serde_json::to_string(&s).unwrap();
        let options = [
            None,
            Some("{\"decimalComma\": true}"),
            Some("{\"decimalComma\": false}"),
        ][i % 3];
        structured(text::parse_shapes(Some(&arg), options), &s);
        structured(text::import_frame(Some(&arg)), &s);
    }
    assert!(text::parse_shapes(Some(&serde_json::to_string(shapes).unwrap()), None).is_ok());
}

/// Derivative tables as labs send them (every abscissa header, rows rising
/// or falling, the polimi names), corrupted: a table or a structured error
/// naming a row and column; a table read has one positive, strictly
/// monotonic abscissa column under its key and columns as long.
#[test]
fn corrupted_table_text_of_every_abscissa() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let tables = [
        "K\tH1*\tH4*\tA2*\n1.2\t-0.5\t0.1\t-0.1\n0.6\t-1.6\t0.2\t-0.2\n0.2\t\u{2212}2.9\t0.4\t-0.3\n",
        "U/(\u{3c9}B);H1;A2\n0,5;-0,1;0,01\n1,5;-0,3;0,02\n3;-0,9;0,05\n",
        "1/K,h1*,a2*,p1*\n8,1,2,3\n4,4,5,6\n2,7,8,9\n",
        "U/(fB) H1 A1\n2 -1 0.1\n4 -2 0.2\n",
        "U/(wB)\tA3\n12\t1\n6\t0.5\n",
    ];
    let junk = [
        "\t", "\n", ";", ",", ".", "-", "+", "\u{2212}", "e", "#", "\"", "/", "(", ")", "1", "0",
        "\r", " ", "K", "k", "\u{3c9}", "h", "H", "*",
    ];
    let options = [
        None,
        Some("{\"form\": \"polimi\"}"),
        Some("{\"form\": \"namini1992\", \"decimalComma\": true}"),
        Some("{\"form\": \"scanlan\", \"decimalComma\": false}"),
        Some("{\"form\": null}"),
    ];
    let mut read = 0;
    for i in 0..3000 {
        let base = tables[i % tables.len()];
        let edits = rng.below(3);
        let s = corrupt(&mut rng, base, &junk, edits);
        let arg = serde_json::to_string(&s).unwrap();
        let r = text::parse_table(Some(&arg), options[rng.below(options.len())]);
        match &r {
            Ok(out) => {
                read += 1;
                let v: Value = serde_json::from_str(out).unwrap();
                let key = v["abscissa"].as_str().unwrap();
                let t = v["table"].as_object().unwrap();
                let x: Vec<f64> = serde_json::from_value(t[key].clone()).unwrap();
                assert!(x.len() >= 2, "{s:?}");
                let rising = x[1] > x[0];
                for w in x.windows(2) {
                    assert!(w[0] > 0.0 && w[1] > 0.0, "{s:?}");
                    assert!(if rising { w[1] > w[0] } else { w[1] < w[0] }, "{s:?}");
                }
                let others = [
                    "reduced_velocity",
                    "reduced_velocity_omega",
                    "reduced_frequency",
                ];
                for (k, col) in t {
                    assert!(
                        k == key || !others.contains(&k.as_str()),
                        "{s:?}: two abscissas"
                    );
                    assert_eq!(col.as_array().unwrap().len(), x.len(), "{s:?}");
                }
            }
            Err(e) => {
                for p in &e.problems {
                    // a row's or a cell's problem names its line; a header
                    // cell's its column
                    if p.path.starts_with("/rows/") {
                        assert!(p.message.starts_with("line "), "{s:?}: {}", p.message);
                    }
                    if p.path.starts_with("/header/") {
                        assert!(p.message.contains("column "), "{s:?}: {}", p.message);
                    }
                }
            }
        }
        structured(r, &s);
    }
    assert!(read > 300, "only {read} of the corrupted tables were read");
}

const WEIRD: [&str; 14] = [
    "null",
    "true",
    "0",
    "-1",
    "1e300",
    "\"\"",
    "\"x\"",
    "[]",
    "[0]",
    "[1,2,3]",
    "{}",
    "{\"theodorsen\": {}}",
    "{\"table\": {}}",
    "5e-324",
];

fn paths(v: &Value, prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    out.push(prefix.clone());
    match v {
        Value::Object(o) => o.iter().for_each(|(k, x)| {
            let mut p = prefix.clone();
            p.push(k.clone());
            paths(x, p, out)
        }),
        Value::Array(a) => a.iter().enumerate().for_each(|(i, x)| {
            let mut p = prefix.clone();
            p.push(i.to_string());
            paths(x, p, out)
        }),
        _ => {}
    }
}

fn mutate(v: &Value, rng: &mut Rng) -> Value {
    let mut copy = v.clone();
    let mut all = Vec::new();
    paths(&copy, Vec::new(), &mut all);
    for _ in 0..1 + rng.below(3) {
        let p = &all[1 + rng.below(all.len() - 1)];
        let pointer = format!(
            "/{}",
            p.iter()
                .map(|t| t.replace('~', "~0").replace('/', "~1"))
                .collect::<Vec<_>>()
                .join("/")
        );
        if let Some(slot) = copy.pointer_mut(&pointer) {
            *slot = serde_json::from_str(WEIRD[rng.below(WEIRD.len())]).unwrap();
        }
    }
    copy
}

#[test]
fn corrupted_cases_and_results() {
    let mut rng = Rng(20_261_215);
    let cases: Vec<Value> = [
        "examples/table3-box-luling.json",
        "examples/quasi-steady-box.json",
        "examples/flat-plate-section.json",
        "examples/luling-like-profile.json",
    ]
    .iter()
    .map(|f| common::load(f))
    .collect();
    let results: Vec<Value> = [
        "examples/frame-deck-stages.json",
        "examples/luling-like-profile.json",
    ]
    .iter()
    .map(|f| pkflutter::api::analyze(&common::load(f)).unwrap())
    .collect();
    let options = [
        None,
        Some("{\"points\": 3}"),
        Some("{\"reduced_velocities\": [0.001, 1, 10000]}"),
        Some("{\"set\": \"box\"}"),
    ];
    for i in 0..600 {
        let c = mutate(&cases[i % cases.len()], &mut rng).to_string();
        structured(
            text::derivative_curves(Some(&c), options[i % options.len()]),
            &c,
        );
        let r = mutate(&results[i % results.len()], &mut rng).to_string();
        structured(text::curves_csv(Some(&r)), "curves");
        structured(text::summary_csv(Some(&r)), "summary");
    }
}
