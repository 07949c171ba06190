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

/// The columns of the data rows of table text `text` (src/io/table_text.rs,
/// "Format"), read with the delimiter and decimal separator the reader
/// reported: lines split at `\n`, `\r\n` or `\r`; blank lines, lines of
/// delimiters only and comment lines (`#`, `//`, `%`) skipped; the first
/// line left is the header, the others are rows; cells split at the
/// delimiter (runs of spaces for `' '`), outside double quotes, trimmed and
/// unquoted, empty cells at the end of the header and past its columns in
/// a row dropped; a Unicode minus read as `-`, a decimal comma as a point.
/// Written from the format's description, not from the reader, for texts
/// the reader accepted.
fn columns_as_written(text: &str, delimiter: char, decimal_comma: bool) -> Vec<Vec<f64>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let split = |line: &str| -> Vec<String> {
        if delimiter == ' ' {
            return line.split_whitespace().map(String::from).collect();
        }
        let (mut cells, mut cell, mut quoted) = (Vec::new(), String::new(), false);
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '"' if quoted && chars.peek() == Some(&'"') => {
                    chars.next();
                    cell.push('"');
                }
                '"' => quoted = !quoted,
                c if c == delimiter && !quoted => cells.push(std::mem::take(&mut cell)),
                c => cell.push(c),
            }
        }
        cells.push(cell);
        cells.iter().map(|c| c.trim().to_string()).collect()
    };
    let mut lines = text
        .split("\r\n")
        .flat_map(|l| l.split(['\r', '\n']))
        .filter(|l| {
            let t = l.trim();
            !(t.starts_with('#') || t.starts_with("//") || t.starts_with('%'))
                && split(l).iter().any(|c| !c.is_empty())
        });
    let mut header = split(lines.next().expect("a header"));
    while header.last().is_some_and(String::is_empty) {
        header.pop();
    }
    let mut columns = vec![Vec::new(); header.len()];
    for line in lines {
        let cells = split(line);
        assert!(
            cells.len() >= header.len() && cells[header.len()..].iter().all(String::is_empty),
            "{line:?} of {text:?}: not as many cells as the header {header:?}"
        );
        for (column, cell) in columns.iter_mut().zip(&cells) {
            let mut number = cell.replace('\u{2212}', "-");
            if decimal_comma {
                number = number.replace(',', ".");
            }
            let x: f64 = number
                .parse()
                .unwrap_or_else(|e| panic!("{cell:?} in {text:?}: {e}"));
            column.push(x);
        }
    }
    columns
}

/// The five [`TABLES`] as they are, under every option: read as written (the abscissa's key, every
/// column under its name in the form asked for, the delimiter, the decimal
/// separator), or refused where the option contradicts the text (a decimal
/// comma asked of a text with decimal points or comma-separated columns, a
/// decimal point of one with decimal commas).
#[test]
fn table_text_as_labs_send_it_reads_as_written() {
    let tables = [
        (
            TABLES[0],
            json!({"reduced_frequency": [1.2, 0.6, 0.2], "H1": [-0.5, -1.6, -2.9],
                   "H4": [0.1, 0.2, 0.4], "A2": [-0.1, -0.2, -0.3]}),
            "\t",
            false,
        ),
        (
            TABLES[1],
            json!({"reduced_velocity_omega": [0.5, 1.5, 3.0], "H1": [-0.1, -0.3, -0.9],
                   "A2": [0.01, 0.02, 0.05]}),
            ";",
            true,
        ),
        (
            TABLES[2],
            json!({"reduced_velocity_omega": [8.0, 4.0, 2.0], "H1": [1.0, 4.0, 7.0],
                   "A2": [2.0, 5.0, 8.0], "P1": [3.0, 6.0, 9.0]}),
            ",",
            false,
        ),
        (
            TABLES[3],
            json!({"reduced_velocity": [2.0, 4.0], "H1": [-1.0, -2.0], "A1": [0.1, 0.2]}),
            " ",
            false,
        ),
        (
            TABLES[4],
            json!({"reduced_velocity_omega": [12.0, 6.0], "A3": [1.0, 0.5]}),
            "\t",
            false,
        ),
    ];
    for (text, table, delimiter, comma) in tables {
        let arg = serde_json::to_string(text).unwrap();
        for options in TABLE_OPTIONS {
            let o: Value = options.map_or(json!({}), |o| serde_json::from_str(o).unwrap());
            let r = text::parse_table(Some(&arg), options);
            if o["decimalComma"]
                .as_bool()
                .is_some_and(|asked| asked != comma)
            {
                let e = r.expect_err(&format!("{text:?} {options:?}"));
                assert!(
                    e.problems
                        .iter()
                        .all(|p| p.code.as_str() == "invalid_table"),
                    "{text:?} {options:?}: {e}"
                );
                continue;
            }
            let v: Value =
                serde_json::from_str(&r.unwrap_or_else(|e| panic!("{text:?}: {e}"))).unwrap();
            // the polimi form names its derivatives in lower case
            let polimi = o["form"] == "polimi";
            let want: serde_json::Map<String, Value> = table
                .as_object()
                .unwrap()
                .iter()
                .map(|(k, x)| {
                    let name = if polimi && k.len() == 2 {
                        k.to_lowercase()
                    } else {
                        k.clone()
                    };
                    (name, x.clone())
                })
                .collect();
            let abscissa = table
                .as_object()
                .unwrap()
                .keys()
                .find(|k| k.len() > 2)
                .unwrap();
            assert_eq!(v["table"], Value::Object(want), "{text:?} {options:?}");
            assert_eq!(v["abscissa"], json!(abscissa), "{text:?} {options:?}");
            assert_eq!(v["delimiter"], json!(delimiter), "{text:?} {options:?}");
            assert_eq!(v["decimalComma"], json!(comma), "{text:?} {options:?}");
        }
    }
}

/// Derivative tables as labs send them (every abscissa header, rows rising
/// or falling, the polimi names).
const TABLES: [&str; 5] = [
    "K\tH1*\tH4*\tA2*\n1.2\t-0.5\t0.1\t-0.1\n0.6\t-1.6\t0.2\t-0.2\n0.2\t\u{2212}2.9\t0.4\t-0.3\n",
    "U/(\u{3c9}B);H1;A2\n0,5;-0,1;0,01\n1,5;-0,3;0,02\n3;-0,9;0,05\n",
    "1/K,h1*,a2*,p1*\n8,1,2,3\n4,4,5,6\n2,7,8,9\n",
    "U/(fB) H1 A1\n2 -1 0.1\n4 -2 0.2\n",
    "U/(wB)\tA3\n12\t1\n6\t0.5\n",
];

/// The options of [`text::parse_table`] the tables are read with.
const TABLE_OPTIONS: [Option<&str>; 5] = [
    None,
    Some("{\"form\": \"polimi\"}"),
    Some("{\"form\": \"namini1992\", \"decimalComma\": true}"),
    Some("{\"form\": \"scanlan\", \"decimalComma\": false}"),
    Some("{\"form\": null}"),
];

/// [`TABLES`] corrupted: a table or a structured error naming a row and
/// column; a table read holds the numbers of the text's data rows, column
/// for column ([`columns_as_written`]), and has one positive, strictly
/// monotonic abscissa column under its key and columns as long.
#[test]
fn corrupted_table_text_of_every_abscissa() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let tables = TABLES;
    let junk = [
        "\t", "\n", ";", ",", ".", "-", "+", "\u{2212}", "e", "#", "\"", "/", "(", ")", "1", "0",
        "\r", " ", "K", "k", "\u{3c9}", "h", "H", "*",
    ];
    let options = TABLE_OPTIONS;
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
                // the table holds the text's numbers, column for column
                let delimiter = v["delimiter"].as_str().unwrap().chars().next().unwrap();
                let comma = v["decimalComma"].as_bool().unwrap();
                let mut got: Vec<Vec<f64>> = t
                    .values()
                    .map(|c| serde_json::from_value(c.clone()).unwrap())
                    .collect();
                let mut want = columns_as_written(&s, delimiter, comma);
                got.sort_by(|a, b| a.partial_cmp(b).unwrap());
                want.sort_by(|a, b| a.partial_cmp(b).unwrap());
                assert_eq!(got, want, "{s:?}");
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
    .map(|f| pkflutter::api::analyze(&common::load(f), &Default::default()).unwrap())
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
